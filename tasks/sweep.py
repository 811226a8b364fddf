"""Hyperparameter sweeps on Optuna: grids (the source's algorithm x architecture x seeds comparison) and
sampled searches, each trial scored over several seeds, shared by any number of workers through one storage.

Spec (YAML)::

    study: position-arch          # name of the Optuna study (and of logs/sweeps/<study>/)
    task: position                # a catalogue task
    n_timesteps: 20000            # per seed
    seeds: [0, 1, 2]
    eval_episodes: 5
    hyperparams: {learning_starts: 1000}     # fixed overrides of zoo_configs/<algo>.yml
    grid:                         # either a grid ...
      algo: [sac, ddpg]
      net_arch: [[32, 64, 32], [256, 256, 256]]
    # ... or a sampler:
    # algo: sac
    # sampler: tpe                # tpe | random
    # n_trials: 20
    # pruner: median              # median | none
    # search_space:
    #   learning_rate: {type: float, low: 1.0e-5, high: 1.0e-2, log: true}
    #   batch_size: {type: categorical, choices: [64, 128, 256]}

Storage: a local SQLite file ``logs/sweeps/<study>/study.db`` by default, or any SQLAlchemy URL (PostgreSQL for
many machines). A worker runs a grid point only after claiming it in a claims table beside the study
(:mod:`tasks.claims`), so two workers never run the same point. Workers send heartbeats: a killed worker's
trial goes stale and is marked FAIL by the next worker that looks; its point is released and run again (up to
3 failures a point); sampled trials are retried by Optuna's ``RetryFailedTrialCallback``.
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import subprocess
import sys
import time
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import optuna
import yaml
from optuna.exceptions import ExperimentalWarning
from optuna.storages import RDBStorage, RetryFailedTrialCallback, fail_stale_trials
from optuna.trial import TrialState

from tasks.catalogue import get_task
from tasks.claims import Claims
from tasks.configs import algo_class
from tasks.train import LOG_DIR, train

warnings.filterwarnings("ignore", category=ExperimentalWarning)  # heartbeats and stale-trial retries
SPEC_KEYS = {"study", "task", "n_timesteps", "seeds", "eval_episodes", "hyperparams", "grid", "algo", "sampler",
             "n_trials", "pruner", "search_space", "eval_freq"}
HEARTBEAT_S = int(os.environ.get("MAGMAN_SWEEP_HEARTBEAT", "5"))  # s between a worker's heartbeats
GRACE_S = int(os.environ.get("MAGMAN_SWEEP_GRACE", "15"))  # s without a heartbeat before a trial is stale
MAX_RETRY = 3


def load_spec(path: str | Path) -> dict[str, Any]:
    """Read and validate a sweep spec (safe YAML)."""
    with open(path) as fh:
        spec = yaml.safe_load(fh)
    if not isinstance(spec, dict):
        raise ValueError(f"{path}: a sweep spec is a mapping")
    unknown = sorted(set(spec) - SPEC_KEYS)
    if unknown:
        raise ValueError(f"{path}: unknown key(s) {unknown}; valid: {sorted(SPEC_KEYS)}")
    for key in ("study", "task", "n_timesteps"):
        if key not in spec:
            raise ValueError(f"{path}: missing {key!r}")
    get_task(spec["task"])
    if ("grid" in spec) == ("search_space" in spec):
        raise ValueError(f"{path}: give exactly one of 'grid' or 'search_space'")
    spec.setdefault("seeds", [0])
    spec.setdefault("eval_episodes", 5)
    spec.setdefault("hyperparams", {})
    for algo in spec.get("grid", {}).get("algo", [spec.get("algo", "sac")]):
        algo_class(algo)
    return spec


def encode(value: Any) -> Any:
    """Optuna's categorical choices must be scalars: a list like [64, 64] becomes "64-64"."""
    if isinstance(value, list | tuple):
        return "-".join(str(v) for v in value)
    return value


def decode(name: str, value: Any) -> Any:
    if name == "net_arch" and isinstance(value, str):
        return [int(v) for v in value.split("-")]
    return value


def grid_points(spec: dict[str, Any]) -> list[dict[str, Any]]:
    grid = spec["grid"]
    names = sorted(grid)
    return [dict(zip(names, (encode(v) for v in combo), strict=True))
            for combo in itertools.product(*(grid[n] for n in names))]


def arch_label(algo: str, net_arch: list[int] | None) -> str:
    """The source's run names: "SAC (3x256)", "DDPG (32-64-32)"."""
    if not net_arch:
        return algo.upper()
    if len(set(net_arch)) == 1:
        return f"{algo.upper()} ({len(net_arch)}x{net_arch[0]})"
    return f"{algo.upper()} ({'-'.join(map(str, net_arch))})"


def storage_url(spec: dict[str, Any], url: str | None, log_dir: Path) -> str:
    if url is not None:
        return url
    folder = log_dir / "sweeps" / spec["study"]
    folder.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{(folder / 'study.db').resolve()}"


def storage_for(spec: dict[str, Any], url: str | None, log_dir: Path) -> RDBStorage:
    """The study's storage with heartbeats; a stale grid trial releases its claim, a stale sampled trial is
    re-enqueued."""
    url = storage_url(spec, url, log_dir)
    if "grid" in spec:
        claims = Claims(url, spec["study"])

        def release(study: optuna.Study, trial: optuna.trial.FrozenTrial) -> None:
            claims.release_trial(trial.number)

        callback: Any = release
    else:
        callback = RetryFailedTrialCallback(max_retry=MAX_RETRY)
    return RDBStorage(url, heartbeat_interval=HEARTBEAT_S, grace_period=GRACE_S,
                      heartbeat_stale_trial_callback=callback,
                      engine_kwargs={"pool_pre_ping": True} if url.startswith("postgresql") else None)


def create_study(spec: dict[str, Any], storage: RDBStorage) -> optuna.Study:
    """Create (or load) the study."""
    sampler: optuna.samplers.BaseSampler = (optuna.samplers.RandomSampler(seed=0) if spec.get("sampler") == "random"
                                            else optuna.samplers.TPESampler(seed=0))
    pruner: optuna.pruners.BasePruner = (optuna.pruners.MedianPruner(n_warmup_steps=0)
                                         if spec.get("pruner", "none") == "median" else optuna.pruners.NopPruner())
    study = optuna.create_study(study_name=spec["study"], storage=storage, direction="maximize", sampler=sampler,
                                pruner=pruner, load_if_exists=True)
    study.set_user_attr("task", spec["task"])
    return study


def suggest(trial: optuna.Trial, spec: dict[str, Any]) -> dict[str, Any]:
    if "grid" in spec:
        return {name: trial.suggest_categorical(name, [encode(v) for v in values])
                for name, values in sorted(spec["grid"].items())}
    params: dict[str, Any] = {}
    for name, dist in spec["search_space"].items():
        kind = dist.get("type")
        if kind == "float":
            params[name] = trial.suggest_float(name, float(dist["low"]), float(dist["high"]),
                                               log=bool(dist.get("log", False)))
        elif kind == "int":
            params[name] = trial.suggest_int(name, int(dist["low"]), int(dist["high"]), log=bool(dist.get("log")))
        elif kind == "categorical":
            params[name] = trial.suggest_categorical(name, [encode(v) for v in dist["choices"]])
        else:
            raise ValueError(f"search_space.{name}: type must be float, int or categorical")
    return params


def final_score(run: Path) -> float:
    """Mean evaluation reward at the last evaluation of a run."""
    data = np.load(run / "evaluations.npz")
    return float(np.mean(data["results"][-1]))


def point_key(point: dict[str, Any]) -> str:
    return json.dumps(point, sort_keys=True)


def objective_for(spec: dict[str, Any], log_dir: Path, claims: Claims | None = None,
                  point: dict[str, Any] | None = None):  # type: ignore[no-untyped-def]
    def objective(trial: optuna.Trial) -> float:
        if claims is not None and point is not None:
            claims.attach(point_key(point), trial.number)
            trial.set_user_attr("grid_point", point_key(point))
        params = {k: decode(k, v) for k, v in suggest(trial, spec).items()}
        algo = params.pop("algo", spec.get("algo", "sac"))
        hyper = dict(spec["hyperparams"])
        if "net_arch" in params:
            hyper["policy_kwargs"] = {**hyper.get("policy_kwargs", {}), "net_arch": params.pop("net_arch")}
        hyper.update(params)
        label = arch_label(algo, hyper.get("policy_kwargs", {}).get("net_arch"))
        trial.set_user_attr("label", label)
        trial.set_user_attr("algo", algo)
        scores, runs, steps, wall = [], [], 0, 0.0
        folder = log_dir / "sweeps" / spec["study"] / f"trial_{trial.number}"
        for k, seed in enumerate(spec["seeds"]):
            run = train(spec["task"], algo, int(seed), int(spec["n_timesteps"]), log_dir=folder,
                        eval_freq=int(spec.get("eval_freq", max(1, int(spec["n_timesteps"]) // 4))),
                        eval_episodes=int(spec["eval_episodes"]), progress_bar=False, hyper_overrides=hyper)
            timing = yaml.safe_load((run / "timing.yml").read_text())
            steps += timing["num_timesteps"]
            wall += timing["wall_s"]
            scores.append(final_score(run))
            runs.append(str(run))
            trial.set_user_attr("runs", runs)
            trial.set_user_attr("scores", scores)
            trial.report(float(np.mean(scores)), step=k)
            if trial.should_prune():
                raise optuna.TrialPruned()
        trial.set_user_attr("steps_per_s", steps / wall if wall else None)
        trial.set_user_attr("wall_s", wall)
        return float(np.mean(scores))

    return objective


def count(study: optuna.Study, *states: TrialState) -> int:
    return len(study.get_trials(deepcopy=False, states=states))


def work_grid(spec: dict[str, Any], storage: RDBStorage, log_dir: Path, poll_s: float = 1.0) -> None:
    """One grid worker: claim a free point, run it, until every point is complete (or failed 3 times)."""
    study = create_study(spec, storage)
    claims = Claims(storage.url, spec["study"])
    base_sampler = study.sampler
    points = grid_points(spec)
    while True:
        fail_stale_trials(study)  # a dead worker's trial: FAIL, and its claim is released
        claims.release_orphans(GRACE_S + 30.0)
        trials = study.get_trials(deepcopy=False)
        complete = {point_key(t.params) for t in trials if t.state == TrialState.COMPLETE}
        failures: dict[str, int] = {}
        for t in trials:
            if t.state == TrialState.FAIL:
                failures[point_key(t.params)] = failures.get(point_key(t.params), 0) + 1
        todo = [p for p in points if point_key(p) not in complete and failures.get(point_key(p), 0) < MAX_RETRY]
        if not todo:
            return
        held = claims.held()
        free = [p for p in todo if point_key(p) not in held]
        if not free:
            time.sleep(poll_s)  # others are busy; their trials may yet go stale and come back
            continue
        point = free[0]
        if not claims.claim(point_key(point)):
            continue  # another worker was faster
        study.sampler = optuna.samplers.PartialFixedSampler(point, base_sampler)
        study.optimize(objective_for(spec, log_dir, claims, point), n_trials=1, catch=(Exception,))
        last = study.get_trials(deepcopy=False)[-1]
        if last.state == TrialState.FAIL and last.user_attrs.get("grid_point") == point_key(point):
            claims.release(point_key(point))  # an error, not a crash: free the point for another try


def work(spec: dict[str, Any], storage: RDBStorage, log_dir: Path, poll_s: float = 1.0) -> None:
    """One worker: a grid worker, or take sampled trials until ``n_trials`` have finished, retrying stale ones."""
    if "grid" in spec:
        work_grid(spec, storage, log_dir, poll_s)
        return
    study = create_study(spec, storage)
    objective = objective_for(spec, log_dir)
    while True:
        fail_stale_trials(study)
        running = count(study, TrialState.RUNNING)
        done = count(study, TrialState.COMPLETE, TrialState.PRUNED)
        if done + running >= int(spec.get("n_trials", 10)):
            if running == 0:
                return
            time.sleep(poll_s)
            continue
        study.optimize(objective, n_trials=1, catch=(Exception,))


def launch(spec_path: str, workers: int, url: str | None, log_dir: Path,
           task: str | None = None) -> optuna.Study:
    """Create the study, then run ``workers`` worker processes (1: in this process) until it is done.
    ``task`` overrides the spec's task (the study name then gets the task as a suffix)."""
    spec = load_spec(spec_path)
    if task and task != spec["task"]:
        get_task(task)
        spec_path = str(Path(log_dir) / "sweeps" / f"{spec['study']}-{task}.yml")
        Path(spec_path).parent.mkdir(parents=True, exist_ok=True)
        spec = {**spec, "task": task, "study": f"{spec['study']}-{task}"}
        Path(spec_path).write_text(yaml.safe_dump(spec))
    storage = storage_for(spec, url, log_dir)
    study = create_study(spec, storage)
    if workers <= 1:
        work(spec, storage, log_dir)
        return study
    url = storage.url
    cmd = [sys.executable, "-m", "tasks.cli", "sweep-worker", "--spec", str(spec_path), "--storage", str(url),
           "--log-dir", str(log_dir)]
    # one machine's cores shared by its workers: torch in each uses its share, not all of them
    threads = str(max(1, (os.cpu_count() or 1) // workers))
    env = {**os.environ, "OMP_NUM_THREADS": threads, "MKL_NUM_THREADS": threads}
    procs = [subprocess.Popen(cmd, env={**env, "MAGMAN_WORKER": str(k)}) for k in range(workers)]
    codes = [p.wait() for p in procs]
    if any(codes):
        raise RuntimeError(f"sweep workers exited with {codes}")
    return study


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description="Run a hyperparameter sweep (Optuna).")
    parser.add_argument("--spec", required=True)
    parser.add_argument("--task", default=None, help="run the spec on this task instead of its own")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--storage", default=None, help="SQLAlchemy URL; default SQLite under logs/sweeps/")
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    args = parser.parse_args(argv)
    try:
        study = launch(args.spec, args.workers, args.storage, args.log_dir, args.task)
    except ValueError as exc:
        parser.error(str(exc))
    done = study.get_trials(states=(TrialState.COMPLETE,))
    print(f"study {study.study_name}: {len(done)} complete trials")
    for t in sorted(done, key=lambda t: -(t.value or 0)):
        print(f"  {t.user_attrs.get('label', '')} {t.params} score {t.value:.3f}")


def worker_main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description="One sweep worker.")
    parser.add_argument("--spec", required=True)
    parser.add_argument("--storage", required=True)
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    args = parser.parse_args(argv)
    spec = load_spec(args.spec)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    work(spec, storage_for(spec, args.storage, args.log_dir), args.log_dir)
