"""Hyperparameter sweeps on Optuna: grids (the source's algorithm x architecture x seeds comparison) and
sampled searches, each trial scored over several seeds, shared by any number of workers through one storage.

Spec (YAML)::

    study: position-arch          # name of the Optuna study (and of logs/sweeps/<study>/)
    task: position                # a catalogue task
    recipe: scratch               # whose zoo entries the trials start from (default scratch: zoo_configs/<algo>.yml)
    n_timesteps: 20000            # per seed
    seeds: [0, 1, 2]
    eval_episodes: 5
    hyperparams: {learning_starts: 1000}     # fixed overrides of the recipe's entry
    grid:                         # either a grid ...
      algo: [sac, ddpg]           # any of sac, ddpg, tqc, crossq (tasks.catalogue.configs.ALGOS)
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
many machines), given as ``--storage`` or in the environment as ``MAGMAN_STORAGE`` (``make sweep STORAGE=...``
passes it so, and workers get it so: a password stays off printed and ``ps`` command lines). A worker runs a
grid point only after claiming it in the shared job queue (:mod:`tasks.sweeps.scheduler`, queue ``sweep:<study>``, in
the study's own database; the learning benchmark's cells are claimed the same way), so two workers never run
the same point. A worker stamps its point's heartbeat while it runs it, and Optuna's trial heartbeat too: a
killed worker's trial goes stale and is marked FAIL by the next worker that looks, and its point is taken over
once its stamp is older than the grace period, and run again (up to 3 attempts a point); sampled trials are
retried by Optuna's ``RetryHeartbeatStaleTrialCallback``.

The spec is read with :mod:`tasks.yaml_io` (``1e-3`` is a number) and checked before the first trial: the types
and ranges of the search space, hyperparameter names against the algorithm, every value a trial can get (each
grid point, each categorical choice, both ends of a range) against the hyperparameter's type and bounds
(:func:`tasks.catalogue.configs.check_value`: a learning rate > 0, an integer batch size, ...), step counts, seeds, a
study name that is a plain name. A failed trial is one line on stderr (``trial N {params} failed: ...``, no
traceback) and counts toward ``n_trials``; a study stops after ``max_failures`` (default 3) failed trials in a
row, showing the first trial's error, and a sweep that ends with no complete trial exits with status 2 and one
line summing up the trials' errors. Each worker process uses ``threads`` torch threads (default 1).
"""

from __future__ import annotations

import itertools
import json
import os
import re
import signal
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
from optuna.storages import RDBStorage, fail_stale_trials
from optuna.trial import TrialState

from tasks.catalogue.configs import (
    NUMBERS,
    algo_class,
    allowed_hyperparams,
    check_value,
    number_ok,
    number_rule_text,
    read_yaml,
    validate_hyperparams,
)
from tasks.catalogue.recipes import SCRATCH, get_recipe, recipe_conf_file
from tasks.catalogue.tasks import get_task
from tasks.errors import Parser, UsageError, one_line
from tasks.sweeps.scheduler import FAILED, RUNNING, Heartbeat, JobQueue, worker_id
from tasks.training.threads import DEFAULT_THREADS, set_threads, thread_env
from tasks.training.train import LOG_DIR, train
from tasks.yaml_io import load_file

try:  # optuna >= 4.9; RetryFailedTrialCallback is deprecated there
    from optuna.storages import RetryHeartbeatStaleTrialCallback as RetryCallback
except ImportError:  # pragma: no cover - older optuna
    from optuna.storages import RetryFailedTrialCallback as RetryCallback

warnings.filterwarnings("ignore", category=ExperimentalWarning)  # heartbeats and stale-trial retries
SPEC_KEYS = {"study", "task", "recipe", "n_timesteps", "seeds", "eval_episodes", "hyperparams", "grid", "algo",
             "sampler", "n_trials", "pruner", "search_space", "eval_freq", "max_failures"}
SAMPLERS = ("tpe", "random")
PRUNERS = ("median", "none")
DIST_KEYS = {"float": {"type", "low", "high", "log", "step"}, "int": {"type", "low", "high", "log", "step"},
             "categorical": {"type", "choices"}}
STUDY_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,127}")
MAX_FAILURES = 3
HEARTBEAT_S = int(os.environ.get("MAGMAN_SWEEP_HEARTBEAT", "5"))  # s between a worker's heartbeats
GRACE_S = int(os.environ.get("MAGMAN_SWEEP_GRACE", "15"))  # s without a heartbeat before a trial is stale
MAX_RETRY = 3
STORAGE_ENV = "MAGMAN_STORAGE"  # the storage URL when --storage is not given


def env_storage() -> str | None:
    """The storage URL of the environment (``MAGMAN_STORAGE``), None when unset or empty."""
    return os.environ.get(STORAGE_ENV) or None


def _number(where: str, value: Any, kind: str) -> float:
    ok = isinstance(value, int | float) and not isinstance(value, bool) and np.isfinite(value)
    if not ok or (kind == "int" and int(value) != value):
        raise UsageError(f"{where} must be {'an integer' if kind == 'int' else 'a number'} (got {value!r})")
    return float(value)


def check_search_space(space: Any, algo: str, where: str) -> None:
    """Each entry ``{type: float|int|categorical, ...}`` with its keys, numbers, ``low < high`` (``low > 0``
    with ``log``) and non-empty ``choices``; names are the algorithm's hyperparameters (or ``net_arch``)."""
    if not isinstance(space, dict) or not space:
        raise UsageError(f"{where}search_space must be a non-empty mapping of hyperparameter names to "
                         "{type: float|int|categorical, ...}")
    names = allowed_hyperparams(algo) | {"net_arch"}
    for name, dist in space.items():
        at = f"{where}search_space.{name}"
        if name not in names:
            raise UsageError(f"{at}: unknown hyperparameter for {algo}; valid: {sorted(names)}")
        if not isinstance(dist, dict) or dist.get("type") not in DIST_KEYS:
            raise UsageError(f"{at}: type must be one of {', '.join(DIST_KEYS)} (got "
                             f"{dist.get('type') if isinstance(dist, dict) else dist!r})")
        kind = dist["type"]
        bad = sorted(set(dist) - DIST_KEYS[kind])
        if bad:
            raise UsageError(f"{at}: unknown key(s) {bad} for type {kind}; valid: {sorted(DIST_KEYS[kind])}")
        if kind == "categorical":
            if not isinstance(dist.get("choices"), list) or not dist["choices"]:
                raise UsageError(f"{at}: choices must be a non-empty list")
            for choice in dist["choices"]:
                _check_value(name, choice, at)
            continue
        for key in ("low", "high"):
            if key not in dist:
                raise UsageError(f"{at}: missing {key!r} (a {kind} range needs low and high)")
        low, high = _number(f"{at}.low", dist["low"], kind), _number(f"{at}.high", dist["high"], kind)
        if not low < high:
            raise UsageError(f"{at}: low ({dist['low']}) must be below high ({dist['high']})")
        if dist.get("log") and low <= 0:
            raise UsageError(f"{at}: a log range needs low > 0 (got {dist['low']})")
        if not isinstance(dist.get("log", False), bool):
            raise UsageError(f"{at}: log must be true or false")
        _check_range(name, kind, dist, at)


def _check_value(name: str, value: Any, at: str) -> None:
    try:
        check_value(name, value, at)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def _check_range(name: str, kind: str, dist: dict[str, Any], at: str) -> None:
    """Both ends of a float / int range are values ``name`` takes; an integer hyperparameter needs type int."""
    if name not in NUMBERS:
        return
    if NUMBERS[name][0] and kind == "float":
        raise UsageError(f"{at}: {name} is an integer: give type int (got type float)")
    for key in ("low", "high"):
        if not number_ok(name, dist[key]):
            raise UsageError(f"{at}.{key}: {name} must be {number_rule_text(name)} (got {dist[key]!r})")


def check_study_name(name: Any, where: str = "") -> str:
    """A plain name (letters, digits, ``_.-``; no path separators or ``..``): it names a folder."""
    if not isinstance(name, str) or not STUDY_NAME.fullmatch(name) or ".." in name:
        raise UsageError(f"{where}study {name!r}: a study name is letters, digits, '_', '.' and '-' "
                         "(no '/', no '..'), at most 128 characters")
    return name


def validate_spec(spec: Any, where: str = "") -> dict[str, Any]:
    """Check a whole spec before any trial runs (see the module docstring); returns it with defaults."""
    if not isinstance(spec, dict):
        raise UsageError(f"{where}a sweep spec is a mapping")
    unknown = sorted(set(spec) - SPEC_KEYS)
    if unknown:
        raise UsageError(f"{where}unknown key(s) {unknown}; valid: {sorted(SPEC_KEYS)}")
    for key in ("study", "task", "n_timesteps"):
        if key not in spec:
            raise UsageError(f"{where}missing {key!r}")
    check_study_name(spec["study"], where)
    get_task(spec["task"])
    if ("grid" in spec) == ("search_space" in spec):
        raise UsageError(f"{where}give exactly one of 'grid' or 'search_space'")
    spec = {"seeds": [0], "eval_episodes": 5, "hyperparams": {}, "max_failures": MAX_FAILURES, "recipe": SCRATCH,
            **spec}
    get_recipe(str(spec["recipe"]))
    for key, minimum in (("n_timesteps", 1), ("eval_episodes", 1), ("eval_freq", 1), ("n_trials", 1),
                         ("max_failures", 1)):
        if key in spec:
            value = spec[key]
            if isinstance(value, bool) or not isinstance(value, int | float) or int(value) != value \
                    or value < minimum:
                raise UsageError(f"{where}{key} must be an integer >= {minimum} (got {value!r})")
    seeds = spec["seeds"]
    if not isinstance(seeds, list) or not seeds or not all(
            isinstance(x, int) and not isinstance(x, bool) and 0 <= x < 2**32 - 10_000 for x in seeds) \
            or len(set(seeds)) != len(seeds):
        raise UsageError(f"{where}seeds must be a non-empty list of distinct integers >= 0 (got {seeds!r})")
    if not isinstance(spec["hyperparams"], dict):
        raise UsageError(f"{where}hyperparams must be a mapping of hyperparameter names to values")
    if spec.get("sampler", "tpe") not in SAMPLERS:
        raise UsageError(f"{where}sampler {spec['sampler']!r}; valid: {', '.join(SAMPLERS)}")
    if spec.get("pruner", "none") not in PRUNERS:
        raise UsageError(f"{where}pruner {spec['pruner']!r}; valid: {', '.join(PRUNERS)}")
    if "grid" in spec:
        grid = spec["grid"]
        if not isinstance(grid, dict) or not grid or not all(isinstance(v, list) and v for v in grid.values()):
            raise UsageError(f"{where}grid must map names to non-empty lists of values")
        if "sampler" in spec or "n_trials" in spec or "pruner" in spec:
            raise UsageError(f"{where}sampler, n_trials and pruner belong to a search_space spec, not a grid")
        algos = grid.get("algo", [spec.get("algo", "sac")])
        for algo in algos:
            algo_class(algo)
            names = allowed_hyperparams(algo) | {"net_arch", "algo"}
            bad = sorted(set(grid) - names)
            if bad:
                raise UsageError(f"{where}grid: unknown hyperparameter(s) {bad} for {algo}; valid: {sorted(names)}")
        points = grid_points(spec)
    else:
        algo = spec.get("algo", "sac")
        algo_class(algo)
        check_search_space(spec["search_space"], algo, where)
        points = search_points(spec["search_space"])
    for point in points:  # every trial's hyperparameters are valid for its algorithm
        params = {k: decode(k, v) for k, v in point.items()}
        algo = params.pop("algo", spec.get("algo", "sac"))
        from tasks.catalogue.configs import task_hyperparams

        conf = recipe_conf_file(spec["task"], algo, spec["recipe"])[1]
        hyper = {**task_hyperparams(algo, spec["task"], conf), **trial_hyper(spec, params)}
        validate_hyperparams(algo, hyper, f"{where}the trial {point}")
    return spec


def search_points(space: dict[str, Any]) -> list[dict[str, Any]]:
    """Trial points that between them hold every value a checked search space can give: the first choice and
    low end of each entry, then each other choice and each high end in turn."""
    first = {name: (dist["choices"][0] if dist["type"] == "categorical" else dist["low"])
             for name, dist in space.items()}
    points = [first]
    for name, dist in space.items():
        others = dist["choices"][1:] if dist["type"] == "categorical" else [dist["high"]]
        points += [{**first, name: value} for value in others]
    return points


def load_spec(path: str | Path) -> dict[str, Any]:
    """Read (safe YAML) and validate a sweep spec; :class:`UsageError` naming the problem."""
    spec = read_yaml(path, f"no sweep spec {str(path)!r}", UsageError)  # tasks.yaml_io: 1e-3 is a number
    return validate_spec(spec, f"{path}: ")


def trial_hyper(spec: dict[str, Any], params: dict[str, Any]) -> dict[str, Any]:
    """The spec's fixed ``hyperparams`` with a trial's parameters (``net_arch`` into ``policy_kwargs``)."""
    params = dict(params)
    hyper = dict(spec["hyperparams"])
    if "net_arch" in params:
        hyper["policy_kwargs"] = {**hyper.get("policy_kwargs", {}), "net_arch": params.pop("net_arch")}
    hyper.update(params)
    return hyper


def encode(value: Any) -> Any:
    """Optuna's categorical choices must be scalars: a list of layer sizes like [64, 64] becomes "64-64", any
    other list its JSON text (``train_freq: [1, "episode"]`` -> '[1, "episode"]')."""
    if isinstance(value, list | tuple):
        if all(isinstance(v, int) and not isinstance(v, bool) for v in value):
            return "-".join(str(v) for v in value)
        return json.dumps(list(value))
    return value


def decode(name: str, value: Any) -> Any:
    """The value :func:`encode` made a scalar of."""
    if isinstance(value, str) and value.startswith("["):
        return json.loads(value)
    if name == "net_arch" and isinstance(value, str):
        return [int(v) for v in value.split("-")]
    return value


def grid_points(spec: dict[str, Any]) -> list[dict[str, Any]]:
    grid = spec["grid"]
    names = sorted(grid)
    return [dict(zip(names, (encode(v) for v in combo), strict=True))
            for combo in itertools.product(*(grid[n] for n in names))]


def arch_label(algo: str, net_arch: list[int] | dict[str, list[int]] | None) -> str:
    """The source's run names: "SAC (3x256)", "DDPG (32-64-32)"; separate actor and critic networks as
    "CrossQ (pi 2x256, qf 2x1024)"."""
    from tasks.catalogue.configs import algo_name

    def layers(arch: list[int]) -> str:
        return f"{len(arch)}x{arch[0]}" if len(set(arch)) == 1 else "-".join(map(str, arch))

    if not net_arch:
        return algo_name(algo)
    if isinstance(net_arch, dict):
        return f"{algo_name(algo)} ({', '.join(f'{k} {layers(v)}' for k, v in net_arch.items() if v)})"
    return f"{algo_name(algo)} ({layers(net_arch)})"


def storage_url(spec: dict[str, Any], url: str | None, log_dir: Path) -> str:
    if url is not None:
        return url
    folder = log_dir / "sweeps" / check_study_name(spec["study"])
    folder.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{(folder / 'study.db').resolve()}"


def masked(url: str) -> str:
    """``url`` without its password."""
    return re.sub(r"(://[^:/@]*):[^@]*@", r"\1:***@", url)


def _storage_error(url: str, exc: Exception) -> UsageError:
    cause = getattr(exc, "orig", None) or exc
    first = next((line for line in str(cause).splitlines() if line.strip()), type(cause).__name__)
    return UsageError(f"cannot open the storage {masked(url)}: {first.strip()} (check the URL, and that the "
                      "database server is running and reachable)")


def storage_for(spec: dict[str, Any], url: str | None, log_dir: Path) -> RDBStorage:
    """The study's storage with heartbeats: a stale trial is marked FAIL (a grid point's job is then taken over
    through the job queue, :func:`work_grid`), a stale sampled trial re-enqueued. An unreachable or bad URL is one
    :class:`UsageError` line."""
    url = storage_url(spec, url, log_dir)
    try:
        callback: Any = None if "grid" in spec else RetryCallback(max_retry=MAX_RETRY)
        engine_kwargs: dict[str, Any] | None = None
        if url.startswith("postgresql"):
            engine_kwargs = {"pool_pre_ping": True, "connect_args": {"connect_timeout": 10}}
        return RDBStorage(url, heartbeat_interval=HEARTBEAT_S, grace_period=GRACE_S,
                          heartbeat_stale_trial_callback=callback, engine_kwargs=engine_kwargs)
    except UsageError:
        raise
    except Exception as exc:  # sqlalchemy's OperationalError, ArgumentError, a missing driver
        raise _storage_error(url, exc) from None


def load_study_checked(name: str, storage: str | None, log_dir: Path) -> optuna.Study:
    """The study ``name`` in ``storage`` (default: ``MAGMAN_STORAGE``, else ``logs/sweeps/<name>/study.db``);
    :class:`UsageError` listing the studies there are when it does not exist. Creates nothing."""
    check_study_name(name)
    storage = storage or env_storage()
    if storage is None:
        db = log_dir / "sweeps" / name / "study.db"
        if not db.exists():
            have = sorted(p.parent.name for p in (log_dir / "sweeps").glob("*/study.db"))
            raise UsageError(f"no study {name!r} under {log_dir / 'sweeps'}; studies there: "
                             f"{', '.join(have) if have else 'none (run make sweep first)'}")
        storage = f"sqlite:///{db.resolve()}"
    try:
        names = optuna.get_all_study_names(storage)
    except Exception as exc:
        raise _storage_error(storage, exc) from None
    if name not in names:
        raise UsageError(f"no study {name!r} in {masked(storage)}; studies there: {', '.join(sorted(names)) or 'none'}")
    return optuna.load_study(study_name=name, storage=storage)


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


def objective_for(spec: dict[str, Any], log_dir: Path, point: dict[str, Any] | None = None,
                  threads: int = DEFAULT_THREADS):  # type: ignore[no-untyped-def]
    def objective(trial: optuna.Trial) -> float:
        try:
            return run_trial(trial)
        except optuna.TrialPruned:
            raise
        except Exception as exc:
            error = one_line(exc)
            trial.set_user_attr("error", error)  # shown when the study stops on failures
            print(f"trial {trial.number} {trial.params} failed: {error}", file=sys.stderr, flush=True)
            raise

    def run_trial(trial: optuna.Trial) -> float:
        if point is not None:
            trial.set_user_attr("grid_point", point_key(point))
        params = {k: decode(k, v) for k, v in suggest(trial, spec).items()}
        algo = params.pop("algo", spec.get("algo", "sac"))
        hyper = trial_hyper(spec, params)
        label = arch_label(algo, hyper.get("policy_kwargs", {}).get("net_arch"))
        trial.set_user_attr("label", label)
        trial.set_user_attr("algo", algo)
        scores, runs, steps, wall = [], [], 0, 0.0
        folder = log_dir / "sweeps" / spec["study"] / f"trial_{trial.number}"
        for k, seed in enumerate(spec["seeds"]):
            run = train(spec["task"], algo, int(seed), int(spec["n_timesteps"]), log_dir=folder,
                        eval_freq=int(spec.get("eval_freq", max(1, int(spec["n_timesteps"]) // 4))),
                        eval_episodes=int(spec["eval_episodes"]), progress_bar=False, hyper_overrides=hyper,
                        threads=threads, recipe=spec["recipe"])
            timing = load_file(run / "timing.yml")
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


def optimize_one(study: optuna.Study, objective: Any) -> None:
    """Run one trial. A failure is the objective's one line on stderr: Optuna's own warning of it, which
    carries the traceback, is kept quiet for the trial's length."""
    level = optuna.logging.get_verbosity()
    optuna.logging.set_verbosity(max(level, optuna.logging.ERROR))
    try:
        study.optimize(objective, n_trials=1, catch=(Exception,))
    finally:
        optuna.logging.set_verbosity(level)


def count(study: optuna.Study, *states: TrialState) -> int:
    return len(study.get_trials(deepcopy=False, states=states))


def failed_with_error(study: optuna.Study) -> list[optuna.trial.FrozenTrial]:
    """Trials that failed with an error (not those whose worker died, which are retried)."""
    return [t for t in study.get_trials(deepcopy=False, states=(TrialState.FAIL,)) if "error" in t.user_attrs]


def failure_streak(study: optuna.Study, limit: int) -> str | None:
    """The stop message when the last ``limit`` finished trials all failed with an error, else None."""
    finished = sorted(study.get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.PRUNED,
                                                               TrialState.FAIL)), key=lambda t: t.number)
    streak: list[optuna.trial.FrozenTrial] = []
    for t in reversed(finished):
        if t.state != TrialState.FAIL:
            break
        if "error" in t.user_attrs:
            streak.insert(0, t)
    if len(streak) < limit:
        return None
    first = streak[0]
    return (f"study {study.study_name} stopped: {len(streak)} trials in a row failed; the first (trial "
            f"{first.number}, {first.params}): {first.user_attrs['error']}")


def _check_failures(study: optuna.Study, spec: dict[str, Any]) -> None:
    message = failure_streak(study, int(spec.get("max_failures", MAX_FAILURES)))
    if message:
        raise UsageError(message)


def grid_queue(spec: dict[str, Any], url: str) -> JobQueue:
    """The job queue of the study's grid points (``sweep:<study>``, keys :func:`point_key`) in its database."""
    return JobQueue(url, f"sweep:{spec['study']}")


def work_grid(spec: dict[str, Any], storage: RDBStorage, log_dir: Path, poll_s: float = 1.0,
              threads: int = DEFAULT_THREADS) -> None:
    """One grid worker: claim a point in the job queue (:mod:`tasks.sweeps.scheduler`), run its trial under a heartbeat,
    until no point is pending or held by a live worker. A point whose trial failed with an error goes back to the
    queue until it has been tried :data:`MAX_RETRY` times; a point whose worker died (its heartbeat older than the
    grace period) is taken over. :class:`UsageError` when points are left failed."""
    study = create_study(spec, storage)
    queue = grid_queue(spec, str(storage.url))
    base_sampler = study.sampler
    keys = [point_key(p) for p in grid_points(spec)]
    queue.add(keys)
    me = worker_id()
    while True:
        _check_failures(study, spec)
        fail_stale_trials(study)  # a dead worker's trial: FAIL (its point is taken over below, once stale)
        key = queue.claim(me, float(GRACE_S), keys)
        if key is None:
            jobs = queue.jobs()
            if any(jobs[k].state == RUNNING for k in keys):
                time.sleep(poll_s)  # others are busy; a dead one's point comes back once its heartbeat is stale
                continue
            given_up = [k for k in keys if jobs[k].state == FAILED]
            if given_up:
                errors = failed_with_error(study)
                first = f"; the first error: {errors[0].user_attrs['error']}" if errors else ""
                raise UsageError(f"study {spec['study']}: {len(given_up)} grid point(s) failed {MAX_RETRY} times "
                                 f"({given_up[0]}, ...){first}")
            return
        complete = [t for t in study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
                    if point_key(t.params) == key]
        if complete:  # run before the queue knew it (a study older than its queue)
            queue.finish(key, me, str(complete[0].number))
            continue
        point = json.loads(key)
        study.sampler = optuna.samplers.PartialFixedSampler(point, base_sampler)
        with Heartbeat(queue, key, me, float(HEARTBEAT_S)):
            optimize_one(study, objective_for(spec, log_dir, point, threads))
        mine = [t for t in study.get_trials(deepcopy=False) if t.user_attrs.get("grid_point") == key]
        last = mine[-1] if mine else None
        if last is not None and last.state == TrialState.COMPLETE:
            queue.finish(key, me, str(last.number))
        else:  # an error, not a crash: the point back in the queue for another try
            error = last.user_attrs.get("error", "no trial") if last is not None else "no trial"
            queue.fail(key, me, str(error), max_attempts=MAX_RETRY)


def work(spec: dict[str, Any], storage: RDBStorage, log_dir: Path, poll_s: float = 1.0,
         threads: int = DEFAULT_THREADS) -> None:
    """One worker: a grid worker, or take sampled trials until ``n_trials`` have finished (failed ones
    included), retrying stale ones; stops after ``max_failures`` failed trials in a row."""
    if "grid" in spec:
        work_grid(spec, storage, log_dir, poll_s, threads)
        return
    study = create_study(spec, storage)
    objective = objective_for(spec, log_dir, threads=threads)
    while True:
        _check_failures(study, spec)
        fail_stale_trials(study)
        running = count(study, TrialState.RUNNING)
        done = count(study, TrialState.COMPLETE, TrialState.PRUNED) + len(failed_with_error(study))
        if done + running >= int(spec.get("n_trials", 10)):
            if running == 0:
                return
            time.sleep(poll_s)
            continue
        optimize_one(study, objective)


def _exit_reason(code: int) -> str:
    if code < 0:
        try:
            return f"was killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"was killed by signal {-code}"
    return f"exited with status {code}"


def launch(spec_path: str, workers: int, url: str | None, log_dir: Path, task: str | None = None,
           threads: int = DEFAULT_THREADS) -> optuna.Study:
    """Check the spec, create the study, then run ``workers`` worker processes (1: in this process) until it
    is done, each with ``threads`` torch threads. ``task`` overrides the spec's task (the study name then gets
    the task as a suffix). Errors are :class:`UsageError` lines."""
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise UsageError(f"workers must be an integer >= 1 (got {workers!r})")
    spec = load_spec(spec_path)
    if task and task != spec["task"]:
        get_task(task)
        spec = validate_spec({**spec, "task": task, "study": f"{spec['study']}-{task}"}, f"{spec_path}: ")
        spec_path = str(Path(log_dir) / "sweeps" / f"{spec['study']}.yml")
        Path(spec_path).parent.mkdir(parents=True, exist_ok=True)
        Path(spec_path).write_text(yaml.safe_dump(spec))
    storage = storage_for(spec, url, log_dir)
    study = create_study(spec, storage)
    if workers <= 1:
        work(spec, storage, log_dir, threads=threads)
        return study
    cmd = [sys.executable, "-m", "tasks.cli", "sweep-worker", "--spec", str(spec_path), "--log-dir", str(log_dir),
           "--threads", str(threads)]
    # each worker gets its threads before torch is imported in it (no OpenMP spinning against each other), and
    # the storage URL in its environment (a password is not shown by ps)
    env = {**{k: v for k, v in os.environ.items() if not k.endswith("_NUM_THREADS")}, **thread_env(threads),
           STORAGE_ENV: str(storage.url)}
    procs = [subprocess.Popen(cmd, env={**env, "MAGMAN_WORKER": str(k)}) for k in range(workers)]
    codes = [p.wait() for p in procs]
    if any(codes):
        message = failure_streak(study, int(spec.get("max_failures", MAX_FAILURES)))
        if message:
            raise UsageError(message)
        bad = ", ".join(f"worker {k} {_exit_reason(c)}" for k, c in enumerate(codes) if c)
        raise UsageError(f"study {spec['study']}: {bad}; its finished trials are kept and a killed worker's "
                         "trial is run again: run the same command to continue")
    return study


def main(argv: list[str] | None = None) -> None:
    """``python -m tasks.cli sweep --spec SPEC [--workers N] [--task T] [--storage URL] [--threads 1]``."""
    parser = Parser(prog="sweep", description="Run a hyperparameter sweep (Optuna).")
    parser.add_argument("--spec", required=True)
    parser.add_argument("--task", default=None, help="run the spec on this task instead of its own")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--storage", default=None, help=f"SQLAlchemy URL (or ${STORAGE_ENV}); default SQLite under "
                        "logs/sweeps/")
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    parser.add_argument("--threads", type=int, default=DEFAULT_THREADS, help="torch threads per worker")
    args = parser.parse_args(argv)
    if args.workers < 1:
        parser.error(f"--workers (WORKERS=) must be an integer >= 1 (got {args.workers})")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = launch(args.spec, args.workers, args.storage or env_storage(), args.log_dir, args.task, args.threads)
    done = study.get_trials(states=(TrialState.COMPLETE,))
    failed = failed_with_error(study)
    if not done and failed:
        raise UsageError(all_failed_summary(study.study_name, failed))
    print(f"study {study.study_name}: {len(done)} complete trials" + (f", {len(failed)} failed" if failed else ""))
    for t in sorted(done, key=lambda t: -(t.value or 0)):
        print(f"  {t.user_attrs.get('label', '')} {t.params} score {t.value:.3f}")


def all_failed_summary(name: str, failed: list[optuna.trial.FrozenTrial]) -> str:
    """One line for a study none of whose trials completed: how many failed, and each distinct error with the
    trials that had it (the first error first)."""
    by_error: dict[str, list[int]] = {}
    for t in sorted(failed, key=lambda t: t.number):
        by_error.setdefault(t.user_attrs["error"], []).append(t.number)
    parts = [f"trial{'s' if len(n) > 1 else ''} {', '.join(map(str, n))}: {e}" for e, n in by_error.items()]
    return f"study {name}: no trial completed, {len(failed)} failed ({'; '.join(parts)})"


def worker_main(argv: list[str] | None = None) -> None:
    """One sweep worker (started by :func:`launch`, or by hand on another machine)."""
    parser = Parser(prog="sweep-worker", description="One sweep worker.")
    parser.add_argument("--spec", required=True)
    parser.add_argument("--storage", default=None, help=f"SQLAlchemy URL (default ${STORAGE_ENV})")
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    parser.add_argument("--threads", type=int, default=DEFAULT_THREADS)
    args = parser.parse_args(argv)
    url = args.storage or env_storage()
    if url is None:
        parser.error(f"give --storage URL (or set {STORAGE_ENV}): the study's storage")
    set_threads(args.threads)
    spec = load_spec(args.spec)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    work(spec, storage_for(spec, url, args.log_dir), args.log_dir, threads=args.threads)
