"""The learning benchmark (issue 14): train every setting of the seed's chapter 4 with SAC and DDPG (or TQC and
CrossQ, ``--algos``) over several seeds, score each final model with the evaluation harness on held-out
episodes, and write the table ``benchmarks/results/learning.md`` with one curve figure per setting
(``learning_<setting>.png``).

Run: ``make learn [TASKS="position coil-arena"] [ALGOS="sac ddpg"] [SEEDS=3] [WORKERS=2] [STEPS=N]``, or
``.venv/bin/python benchmarks/learning.py --settings ... --seeds 3 --workers 2``; ``--report-only`` writes the
table (partial: unfinished runs are listed as running / stopped / not started) from whatever runs exist.

- **Runs.** Each (setting's task, algorithm, seed) is one run of :func:`tasks.train.train` with the task's zoo
  hyperparameters (``zoo_configs/<algo>.yml``; ``n_timesteps`` unless ``--steps``), one torch / OpenMP thread,
  in ``logs/learning/seed_<k>/<algo>/MagManTask-<task>-v0_1``. At most ``--workers`` runs go at once, each a
  subprocess (``OMP_NUM_THREADS=1``) whose output goes to ``logs/learning/seed_<k>/<algo>/<task>.log``.
  Progress is in the run folder: ``0.monitor.csv`` (every episode), ``evaluations.npz`` (every 5000 steps,
  10 episodes), ``timing.yml``, ``checkpoints/``.
- **Record.** Each finished, scored run leaves a small committed file,
  ``benchmarks/results/learning_runs/<task>/<algo>/seed_<k>.yml`` (:mod:`learning_record`): its scores, wall
  times, steps, policy and reward curve. The table is built from the run folders where they exist and from these
  records where they do not, so a fresh clone (no ``logs/``) keeps every row; a recorded run is not trained again
  (delete its record to train it again).
- **Resume.** Running it again skips every complete or recorded run (its newest checkpoint holds the steps asked for),
  resumes an incomplete one from its newest checkpoint (a kill loses at most 10000 steps; SIGTERM saves
  first), and starts afresh one that died before its first checkpoint. Scores are cached in the run folder
  (``learning_score.yml``), so a rerun only scores what is new.
- **Held-out scoring.** Every final model is scored by the harness (:func:`tasks.agent.evaluate_agent`) on 20
  episodes reset with seeds 1000-1019. No training or evaluation episode used one of them: the training env of
  seed k is reset once with seed k (its later episodes continue that generator), the periodic evaluation env
  once with 10000 + k, the recorder with 20000 + k, and a resume at step s adds s, moved off 1000-1999 if it
  would land there (:func:`tasks.train.env_seed`).
- **Shipped agents.** When the seed-0 run of a setting is complete and scored, its final model (not the best
  seed's), VecNormalize statistics, config and score are copied to ``benchmarks/agents/<task>/<algo>/``.
- **Budget.** A setting's budget is its zoo ``n_timesteps`` (``--hyperparams '{"n_timesteps": N}'`` in tests).
  ``--steps N`` (``make learn STEPS=N``, N >= 1) trains to N instead; a run trained to anything but the budget is
  scored in its folder but neither recorded nor shipped, and the table lists it as not counted. A record holds
  the budget it was trained to, so a short run never passes for the setting's result.
- **Bad records.** A record that does not read (empty, truncated, not YAML, a missing or mistyped field) is one
  line on stderr naming the file: the table lists that seed as "corrupt record" and goes on (``--report-only``
  exits 0), the scheduler leaves that run alone and exits 1. A corrupt ``learning_references.yml`` is one line
  and exit status 2.
- **Processes.** Each worker gets SIGTERM when the scheduler dies, even by ``kill -9`` (Linux's parent-death
  signal; elsewhere the worker polls its parent), and saves a checkpoint as on any SIGTERM. A worker's
  ``<task>.pid`` holds its pid and start time; one whose process is gone (or is another process by now) is
  removed as stale. After SIGTERM (Ctrl-C) the scheduler stops its workers and exits 143 (130).
- **References.** The classical controller of each setting (PID, allocator, gradient flow) is scored by the
  same harness on the same seeds (kept in ``benchmarks/results/learning_references.yml``).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

sys.path.insert(0, str(Path(__file__).resolve().parent))

from learning_record import (  # noqa: E402
    RECORD_DIR,
    RecordError,
    budget_of,
    curve_of,
    is_complete,
    read_record,
    read_references,
    record_path,
    thin_curve,
    write_record,
    write_references,
)

from magman_env.physics.constants import LOOP_DELAY_FRAMES_REAL, POSITION_NOISE_STD_REAL  # noqa: E402
from tasks.configs import algo_name  # noqa: E402
from tasks.yaml_io import safe_load  # noqa: E402

LOG_DIR = ROOT / "logs" / "learning"
RESULTS = ROOT / "benchmarks" / "results"
AGENTS = ROOT / "benchmarks" / "agents"
FIRST_SEED = 1000
EPISODES = 20
EVAL_FREQ = 5000
EVAL_EPISODES = 10
SCORE_FILE = "learning_score.yml"
SCHEDULER_ENV = "MAGMAN_LEARN_SCHEDULER"  # a worker's scheduler pid: the worker dies with it
PR_SET_PDEATHSIG = 1  # linux/prctl.h


@dataclass(frozen=True)
class Setting:
    """One row of the issue's targets: the task trained, how its final models are scored, and the target.

    kind: ``success`` (harness success rate >= threshold), ``force`` (median relative force error <=
    threshold) or ``score`` (normalised score >= threshold). ``every_seed``: the target holds for the worst
    seed, not the mean. ``max_median_error``: also the median final distance (m) at most this.
    ``eval_params``: env parameters of the scoring episodes only (the training env is the task's).
    ``n_objects``: every scoring episode has exactly that many objects present (an object-set policy's count;
    shaping's normalised score against the optimum of that many balls).
    ``reference``: (task, env parameters) the classical controller is scored on (its default controller).
    """

    name: str
    task: str
    label: str
    kind: str
    threshold: float
    seed_result: str
    eval_params: dict[str, Any] = field(default_factory=dict)
    n_objects: int | None = None
    every_seed: bool = False
    max_median_error: float | None = None
    reference: tuple[str, dict[str, Any]] | None = None

    def target_text(self) -> str:
        if self.kind == "force":
            text = f"median relative force error <= {self.threshold:.0%}"
        elif self.kind == "score":
            text = f"normalised score >= {self.threshold:g}"
        else:
            text = f"success >= {self.threshold:.0%}" + (" over every seed" if self.every_seed else "")
        if self.max_median_error is not None:
            text += f", median final error <= {self.max_median_error * 1e3:g} mm"
        return text


_REAL = {"share_velocity": False, "delay": LOOP_DELAY_FRAMES_REAL, "position_error_std": POSITION_NOISE_STD_REAL}
SETTINGS: dict[str, Setting] = {s.name: s for s in [
    Setting("position", "position", "position, 1 ball, velocities", "success", 0.95, "learned",
            max_median_error=0.002),
    Setting("position-precise", "position-precise", "position, 1 ball, velocities, finish bonus graded by "
            "closeness", "success", 0.95, "learned", max_median_error=0.002, reference=("position", {})),
    Setting("position-delay", "position-delay", "position, 40 ms delay, evaluated with 0.7 mm noise", "success",
            0.90, "learned (no noise)", eval_params={"position_error_std": POSITION_NOISE_STD_REAL},
            reference=("position", {"delay": LOOP_DELAY_FRAMES_REAL, "position_error_std": POSITION_NOISE_STD_REAL})),
    Setting("position-novel", "position-novel", "position without velocities (past frames and actions)", "success",
            0.95, "failed", every_seed=True, reference=("position", {"share_velocity": False})),
    Setting("position-real", "position-real", "position as the real platform senses it: no velocities, 40 ms "
            "delay, 0.7 mm noise", "success", 0.90, "never tried", reference=("position", _REAL)),
    Setting("position-5", "position-5", "position, 5 balls", "success", 0.90, '"significantly greater challenge"'),
    Setting("coil-arena", "coil-arena", "coil control over the whole 8 x 8 arena (the 2 x 2 coils around the "
            "ball)", "force", 0.10,
            "failed (centre only)"),
    Setting("shaping-nodyn", "shaping-nodyn", "shaping, 10 balls, no dynamics", "score", 0.9, "learned"),
    Setting("shaping-nodyn-set", "shaping-nodyn-set", "shaping, 10 balls, no dynamics, object-set policy "
            "(issue 12: the MLP's final score in half its steps)", "score", 0.9, "learned (flat MLP)"),
    Setting("shaping-nodyn-set-relation", "shaping-nodyn-set-relation", "shaping, 10 balls, no dynamics, "
            "object-set policy with the relation pool (issue 12)", "score", 0.9, "learned (flat MLP)"),
    Setting("shaping-nodyn-dagger", "shaping-nodyn-dagger", "shaping, 10 balls, no dynamics, learned from the "
            "gradient planner (DAgger; no RL update)", "score", 0.9, "learned (RL)"),
    Setting("shaping-nodyn-dagger-mlp", "shaping-nodyn-dagger-mlp", "shaping, 10 balls, no dynamics, DAgger on "
            "the gradient planner: the flat MLP (issue 12's architecture comparison)", "score", 0.9, "learned (RL)"),
    Setting("shaping-nodyn-dagger-meanmax", "shaping-nodyn-dagger-meanmax", "shaping, 10 balls, no dynamics, "
            "DAgger on the gradient planner: the mean/max set policy (issue 12's architecture comparison)", "score",
            0.9, "learned (RL)"),
    *[Setting(f"position-1to5-dagger-n{n}", "position-1to5-dagger", f"position, {n} of 5 balls present, one "
              "policy for 1-5 balls taught by DAgger on the PID (issue 12; at 5 also issue 14's position-5)",
              "success", 0.90, '"significantly greater challenge"' if n == 5 else "-", n_objects=n,
              reference=("position", {"n_objects": n})) for n in range(1, 6)],
    *[Setting(f"shaping-nodyn-dagger-n{n}", "shaping-nodyn-dagger", f"shaping, {n} balls, no dynamics: the "
              "10-ball DAgger policy unchanged (issue 12: one policy, >= 0.8 at every count)", "score", 0.8,
              "failed for N != 10", eval_params={"n_objects": n}, reference=("shaping-nodyn", {"n_objects": n}))
      for n in (5, 15, 20)],
    Setting("shaping-nodyn-dagger-half", "shaping-nodyn-dagger-half", "shaping, 10 balls, no dynamics, the "
            "relation set policy with half the DAgger budget (issue 12's sample efficiency: the flat MLP's "
            "shaping-nodyn-dagger-mlp score with 48,000 labelled steps)", "score", 0.9, "learned (RL)"),
    *[Setting(f"shaping-5to20-nodyn-dagger-n{n}", "shaping-5to20-nodyn-dagger", f"shaping, {n} of 20 balls "
              "present, no dynamics, one policy taught by DAgger over 5-20 balls (issue 12"
              + ("; at 20 also issue 14's 20-ball row, target 0.85)" if n == 20 else ")"), "score", 0.8,
              "failed for N != 10", n_objects=n, reference=("shaping-nodyn", {"n_objects": n}))
      for n in (5, 10, 15, 20)],
    Setting("shaping-5to15-nodyn-dagger-n20", "shaping-5to15-nodyn-dagger", "shaping, 20 balls, no dynamics: "
            "the policy taught by DAgger over 5-15 balls, at a count it never saw (issue 12)", "score", 0.7, "-",
            eval_params={"n_objects": 20}, reference=("shaping-nodyn", {"n_objects": 20})),
    *[Setting(f"mixing-4to20-nodyn-dagger-n{n}", "mixing-4to20-nodyn-dagger", f"mixing, {n // 2} + {n // 2} of "
              "20 balls present, no dynamics, one pair-message policy taught by DAgger over 4-20 balls (issue 12)",
              "score", 0.6, "-", n_objects=n, reference=("mixing-nodyn", {"n_red": n // 2, "n_blue": n // 2}))
      for n in range(4, 21, 2)],
    Setting("shaping", "shaping", "shaping, 10 balls, dynamics, forces mode: end-to-end RL (issue 13's "
            "comparison row, reported at 300k steps)", "score", 0.85, "failed"),
    Setting("shaping-hier-ft", "shaping-hier-ft", "shaping, 10 balls, dynamics, coils mode: the shipped "
            "shaping-nodyn planner fine-tuned through PID + allocator (issue 13)", "score", 0.85, "failed"),
    Setting("shaping-hier-dagger", "shaping-hier-dagger", "shaping, 10 balls, dynamics, coils mode: the "
            "shaping-nodyn-dagger planner taught again by DAgger through PID + allocator (issue 13)", "score", 0.85,
            "failed"),
    Setting("mixing-hier-dagger", "mixing-hier-dagger", "mixing, 5 + 5, dynamics, coils mode: the "
            "mixing-nodyn-dagger planner taught again by DAgger through PID + allocator (issue 13)", "score", 0.65,
            "failed"),
    Setting("mixing-hier-dagger-pairs", "mixing-hier-dagger-pairs", "mixing, 5 + 5, dynamics, coils mode: the "
            "mixing-nodyn-dagger-pairs planner (pair messages) taught again by DAgger through PID + allocator "
            "(issue 13)", "score", 0.65, "failed"),
    Setting("shaping-20-nodyn", "shaping-20-nodyn", "shaping, 20 balls, no dynamics", "score", 0.85, "learned"),
    Setting("mixing-nodyn", "mixing-nodyn", "mixing, 5 + 5, no dynamics", "score", 0.7,
            "learned (gradient controller 0.78)"),
    Setting("mixing-nodyn-dagger", "mixing-nodyn-dagger", "mixing, 5 + 5, no dynamics, learned from the "
            "gradient planner (DAgger; no RL update)", "score", 0.7, "learned (RL; gradient controller 0.78)"),
    Setting("mixing-nodyn-dagger-pairs", "mixing-nodyn-dagger-pairs", "mixing, 5 + 5, no dynamics, learned from "
            "the gradient planner (DAgger; set policy with two-layer pair messages)", "score", 0.7,
            "learned (RL; gradient controller 0.78)"),
    *[Setting(f"{task}-n{2 * k}", task, f"mixing, {k} + {k}, no dynamics: the 5 + 5 DAgger policy{pool} "
              "unchanged (issue 12: one policy, >= 0.6 at every count)", "score", 0.6, "-",
              eval_params={"n_red": k, "n_blue": k}, reference=("mixing-nodyn", {"n_red": k, "n_blue": k}))
      for task, pool in (("mixing-nodyn-dagger", ""), ("mixing-nodyn-dagger-pairs", " (pair messages)"))
      for k in (2, 10)],
    Setting("brownian-coverage", "brownian-coverage", "Brownian motion, 5 balls, 20 s, the coverage so far in "
            "the observation (issue 13; reference SMC)", "success", 0.70, "-"),
]}


# --- where things are ---------------------------------------------------------------------------------------
def seed_dir(log_dir: Path, seed: int) -> Path:
    return Path(log_dir) / f"seed_{seed}"


def find_run(log_dir: Path, task: str, algo: str, seed: int) -> Any:
    """The run folder of (task, algo, seed), or None."""
    from tasks.run_folder import RunFolder

    runs = RunFolder.find(seed_dir(log_dir, seed), algo, task)
    return runs[0] if runs else None


def job_log(log_dir: Path, task: str, algo: str, seed: int) -> Path:
    return seed_dir(log_dir, seed) / algo / f"{task}.log"


def job_pid(log_dir: Path, task: str, algo: str, seed: int) -> Path:
    return seed_dir(log_dir, seed) / algo / f"{task}.pid"


def setting_budget(task: str, algo: str, hyper: dict[str, Any] | None = None) -> int:
    """The env steps a run of (task, algo) is trained to for the table: the zoo's ``n_timesteps``, or
    ``hyper``'s (the ``--hyperparams`` of tests)."""
    from tasks.configs import task_hyperparams

    if hyper and "n_timesteps" in hyper:
        return int(hyper["n_timesteps"])
    return int(task_hyperparams(algo, task, None)["n_timesteps"])


def target_steps(task: str, algo: str, steps: int | None, hyper: dict[str, Any] | None = None) -> int:
    """The env steps to train (task, algo) to: ``steps`` (an integer >= 1) when given, else the budget."""
    from tasks.errors import positive_int

    return positive_int("steps (STEPS)", steps) if steps is not None else setting_budget(task, algo, hyper)


def checkpoint_steps(run: Any) -> int:
    """Env steps of the run's newest complete checkpoint (0 when it has none)."""
    from tasks.errors import UsageError

    if run is None:
        return 0
    try:
        return max(0, run.latest_checkpoint().steps)
    except UsageError:
        return 0


def _proc_stat(pid: int) -> tuple[str, str] | None:
    """(state, start time in clock ticks since boot) of process ``pid`` from /proc; None where unknown."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        return fields[0], fields[19]
    except (OSError, IndexError):
        return None


def _start_time(pid: int) -> str | None:
    """The start time of process ``pid`` (clock ticks since boot, from /proc), None where unknown."""
    stat = _proc_stat(pid)
    return stat[1] if stat else None


def write_pid(pid_file: Path, pid: int) -> None:
    """``<pid> <start time>``: the start time tells the worker from a later process that got its pid."""
    start = _start_time(pid)
    pid_file.write_text(f"{pid} {start}\n" if start else f"{pid}\n")


def _alive(pid_file: Path) -> bool:
    """Whether the worker of ``pid_file`` is running. A stale file (no such process, a zombie nobody reaped,
    another process by now, or unreadable) is removed."""
    try:
        fields = pid_file.read_text().split()
    except FileNotFoundError:
        return False
    except OSError:
        fields = []
    try:
        pid = int(fields[0])
        os.kill(pid, 0)
        stat = _proc_stat(pid)
        alive = stat is None or (stat[0] not in ("Z", "X") and (len(fields) < 2 or stat[1] == fields[1]))
    except PermissionError:  # a process of another user: not our worker
        alive = False
    except (OSError, ValueError, IndexError):
        alive = False
    if not alive:
        pid_file.unlink(missing_ok=True)
    return alive


def die_with_scheduler(scheduler: int) -> None:
    """Make this worker get SIGTERM (and save, as on any SIGTERM) when the scheduler ``scheduler`` that started
    it dies, however it dies: Linux's parent-death signal, elsewhere a thread polling the parent pid. Exits 143
    at once when the scheduler is already gone."""
    if sys.platform.startswith("linux"):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
    else:  # pragma: no cover - not Linux
        import threading

        def watch() -> None:
            while os.getppid() == scheduler:
                time.sleep(1.0)
            os.kill(os.getpid(), signal.SIGTERM)

        threading.Thread(target=watch, daemon=True).start()
    if os.getppid() != scheduler:
        print(f"the scheduler (pid {scheduler}) is gone: not starting", flush=True)
        raise SystemExit(143)


# --- one worker: train (or resume, or skip), score, ship ---------------------------------------------------
def run_job(task: str, algo: str, seed: int, steps: int | None, log_dir: Path, settings: list[Setting],
            episodes: int = EPISODES, first_seed: int = FIRST_SEED, agents: Path | None = AGENTS,
            hyper_overrides: dict[str, Any] | None = None, eval_freq: int = EVAL_FREQ,
            eval_episodes: int = EVAL_EPISODES, rerun: bool = False, results: Path | None = None) -> Path:
    """Train (task, algo, seed) to ``steps`` (default: the setting's budget; resuming or skipping what exists),
    score its final model for each setting of that task and, when it was trained to the budget, record it
    under ``results`` (none when None) and ship the seed-0 model. Returns the run folder (the record, for a
    recorded run whose folder is gone: it is not trained again)."""
    from tasks.demonstrations import has_state
    from tasks.train import train

    budget = setting_budget(task, algo, hyper_overrides)
    total = target_steps(task, algo, steps, hyper_overrides)
    run = find_run(log_dir, task, algo, seed)
    if run is None and results is not None and recorded(results, task, algo, seed, budget):
        print(skip_message(results, task, algo, seed), flush=True)
        return record_path(results, task, algo, seed)
    done = checkpoint_steps(run)
    if run is not None and done == 0 and not has_state(run.path):
        print(f"{run.path}: no complete checkpoint, starting afresh", flush=True)
        run.remove()
        run = None
    if run is None:
        path = train(task, algo, seed=seed, steps=total, log_dir=seed_dir(log_dir, seed), eval_freq=eval_freq,
                     eval_episodes=eval_episodes, progress_bar=False, rerun=rerun, threads=1,
                     hyper_overrides=hyper_overrides)
    elif done < total:  # from its newest checkpoint, or (none yet) from its last finished DAgger iteration
        print(f"{run.path}: " + (f"resuming from {done} to {total} env steps" if done else
                                 "stopped during its demonstrations, continuing them"), flush=True)
        path = train(None, steps=total, resume=run.path, eval_freq=eval_freq, progress_bar=False, rerun=rerun,
                     threads=1)
    else:
        print(f"{run.path}: complete ({done} env steps), skipped", flush=True)
        path = run.path
    run = find_run(log_dir, task, algo, seed)
    if checkpoint_steps(run) < total:  # stopped by a signal: resumed next time
        return Path(path)
    scores = {setting.name: score_run(run, setting, episodes, first_seed) for setting in settings}
    trained = run_total(run, total)
    if trained != budget:
        print(f"{run.path}: trained to {trained:,} env steps, not the setting's budget of {budget:,}: scored "
              "in its folder, not recorded nor shipped", flush=True)
        return Path(path)
    if results is not None:
        record_run(run, task, algo, seed, scores, settings, results)
    own = [scores[s.name] for s in settings if s.task == task]
    if seed == 0 and agents is not None and own:
        # Shipped once per run, with the score of its task's last setting (a task scored at several counts has
        # one setting per count), and only when that differs from the shipped one: re-saving the same model
        # would rewrite model.zip (its pickled addresses) for nothing.
        from tasks.agent import ship

        dest = Path(agents) / task / algo
        if _read_cache(dest / "score.yml") != own[-1]:
            ship(run, dest, own[-1])
            print(f"shipped {dest}", flush=True)
    return Path(path)


def score_run(run: Any, setting: Setting, episodes: int = EPISODES, first_seed: int = FIRST_SEED) -> dict[str, Any]:
    """The harness's figures of the run's final model for ``setting`` (cached in the run folder)."""
    from tasks.agent import evaluate_agent
    from tasks.run_folder import atomic_write_text

    steps = checkpoint_steps(run)
    key = {"setting": setting.name, "steps": steps, "episodes": episodes, "first_seed": first_seed,
           "params": dict(setting.eval_params), "n_objects": setting.n_objects}
    cache_file = run.path / SCORE_FILE
    cache = _read_cache(cache_file)
    hit = cache.get(setting.name)
    if hit and all(hit.get(k) == v for k, v in key.items()):
        return hit
    summary = evaluate_agent(run.path, None, episodes, first_seed, dict(setting.eval_params),
                             n_objects=setting.n_objects)
    finals = [float(e["final_loss"]) for e in summary["episodes_detail"]]
    score = {**key, "success_rate": float(summary["success_rate"]), "final_loss": float(summary["final_loss"]),
             "final_loss_median": float(np.median(finals)), "final_losses": finals,
             "normalised_score": (float(summary["normalised_score"]) if "normalised_score" in summary else None)}
    cache[setting.name] = score
    atomic_write_text(cache_file, yaml.safe_dump(cache, sort_keys=False))
    return score


def _read_cache(path: Path) -> dict[str, Any]:
    """A YAML mapping the benchmark keeps for itself (scores cache, a shipped score): {} when the file is missing
    or does not read (it is then computed again)."""
    try:
        data = safe_load(path.read_text()) if path.exists() else None
    except (yaml.YAMLError, UnicodeDecodeError):
        return {}
    return data if isinstance(data, dict) else {}


def recorded(results: Path, task: str, algo: str, seed: int, budget: int) -> bool:
    """Whether (task, algo, seed) is recorded complete at ``budget`` (the setting's): a final model of the steps
    its run was trained to, and that is the budget. :class:`RecordError` for a corrupt record."""
    return is_complete(read_record(results, task, algo, seed), budget)


def skip_message(results: Path, task: str, algo: str, seed: int) -> str:
    return (f"{task} {algo} seed {seed}: recorded in {record_path(results, task, algo, seed)}, skipped (delete "
            "that file to train it again)")


def record_run(run: Any, task: str, algo: str, seed: int, scores: dict[str, dict[str, Any]],
               settings: list[Setting], results: Path) -> dict[str, Any]:
    """Write the record of a complete, scored run (:mod:`learning_record`): ``scores`` per setting name, each
    with its wall time to the target (s, None when not reached or a score target)."""
    import warnings

    from tasks.report import monitor_curve

    steps = checkpoint_steps(run)
    by_name = {s.name: s for s in settings}
    curve = None
    if run.monitor.exists():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a monitor file without a finished episode
            curve = thin_curve(*monitor_curve(run.path))
    fields = {"steps": steps, "total": run_total(run, steps), "budget": run_total(run, steps),
              "demo_steps": demonstration_steps(run),
              "policy": policy_label(algo, run, task), "wall_s": float(run.read_timing().get("wall_s", 0.0)),
              "source": f"run folder {run.path.parent.parent.name}/{algo}/{run.path.name}", "curve": curve}
    kept = {name: {k: v for k, v in score.items() if k != "final_losses"} | {
        "to_target_s": time_to_target(run, by_name[name])} for name, score in scores.items()}
    return write_record(results, task, algo, seed, fields, kept)


def value_of(setting: Setting, score: dict[str, Any]) -> float:
    """The figure the target is about: success rate, median relative force error or normalised score."""
    if setting.kind == "force":
        return float(score["final_loss_median"])
    if setting.kind == "score":
        return float(score["normalised_score"])
    return float(score["success_rate"])


# --- the classical references ---------------------------------------------------------------------------
def reference(setting: Setting, results: Path, episodes: int, first_seed: int) -> dict[str, Any]:
    """The default classical controller of the setting, scored by the harness on the same seeds (kept in
    ``<results>/learning_references.yml``)."""
    from tasks.evaluate import evaluate

    cache = read_references(results)
    task, params = setting.reference or (setting.task, setting.eval_params)
    key = f"{setting.name}|{task}|{json.dumps(params, sort_keys=True)}|{episodes}|{first_seed}"
    if key not in cache:
        s = evaluate(task, seeds=range(first_seed, first_seed + episodes), **params)
        finals = [float(e["final_loss"]) for e in s["episodes_detail"]]
        cache[key] = {"policy": s["policy"], "success_rate": float(s["success_rate"]),
                      "final_loss_median": float(np.median(finals)),
                      "normalised_score": float(s["normalised_score"]) if "normalised_score" in s else None}
        write_references(results, cache)
    return cache[key]


# --- the report ------------------------------------------------------------------------------------------
def fmt_value(setting: Setting, value: float) -> str:
    if setting.kind == "success":
        return f"{value:.0%}"
    if setting.kind == "force":
        return f"{value:.2%}"
    return f"{value:.3f}"


def fmt_wall(seconds: float | None) -> str:
    if seconds is None:
        return "-"
    return f"{seconds / 60:.1f} min" if seconds < 3600 else f"{seconds / 3600:.2f} h"


def wall_at(timing: dict[str, Any], step: float) -> float:
    """Wall time (s, every session together) at env step ``step``, linear within each session."""
    wall = 0.0
    for seg in timing.get("segments", []):
        start, end, seg_wall = seg["start_step"], seg["end_step"], seg["wall_s"]
        if step <= end:
            return wall + seg_wall * (step - start) / max(end - start, 1)
        wall += seg_wall
    return wall


def time_to_target(run: Any, setting: Setting) -> float | None:
    """Wall time at the first periodic evaluation (10 episodes, the callback's own seeds) that meets the
    target: success rate >= threshold (coil control: half the episodes' median error within it, i.e. the
    median episode meets it). None for score targets (the callback does not compute the normalised score)
    or when it was not reached."""
    if setting.kind == "score" or not run.evaluations.exists():
        return None
    data = np.load(run.evaluations)
    if "successes" not in data or not len(data["successes"]):
        return None
    need = 0.5 if setting.kind == "force" else setting.threshold
    rates = np.asarray(data["successes"], dtype=float).mean(axis=1)
    hits = np.flatnonzero(rates >= need - 1e-9)
    if not hits.size:
        return None
    return wall_at(run.read_timing(), float(data["timesteps"][hits[0]]))


def policy_label(algo: str, run: Any, task: str) -> str:
    """"SAC (2x256)", "SAC set (2x64)", "SAC set (2x64, relation)": the run's networks, else the zoo's for
    ``task``."""
    from tasks.configs import parse_python_literal, task_hyperparams
    from tasks.sweep import arch_label

    hyper = run.read_hyper() if run is not None else task_hyperparams(algo, task, None)
    arch_hyper = hyper
    if hyper.get("trained_agent"):  # a fine-tuned run has its agent's networks, whatever its policy_kwargs say
        from tasks.errors import UsageError
        from tasks.train import open_trained_agent

        with contextlib.suppress(UsageError, OSError):
            arch_hyper = open_trained_agent(hyper["trained_agent"], algo).hyper
    kwargs = arch_hyper.get("policy_kwargs") or {}
    kwargs = parse_python_literal(kwargs) if isinstance(kwargs, str) else kwargs
    kwargs = kwargs if isinstance(kwargs, dict) else {}
    net = kwargs.get("net_arch")
    label = arch_label(algo, net if isinstance(net, list | dict) else None)
    taught = ""
    if hyper.get("demonstrations"):
        from tasks.demonstrations import Demonstrations

        demo = Demonstrations.parse(hyper["demonstrations"])  # a dict: validated hyperparameters
        taught = f" + DAgger on {demo.expert} ({demo.iterations * demo.episodes} episodes)"
    if arch_hyper.get("policy") != "SetPolicy":
        return label + taught
    pooling = kwargs.get("pooling", "meanmax")
    arch = label[len(algo_name(algo)) + 1:].strip("()")  # "2x64", or "" without a net_arch
    inside = ", ".join(part for part in (arch, "" if pooling == "meanmax" else pooling) if part)
    return f"{algo_name(algo)} set" + (f" ({inside})" if inside else "") + taught


def demonstration_steps(run: Any) -> int:
    """The env steps of ``run``'s demonstrations (``demonstrations.yml``; 0 when it had none)."""
    path = None if run is None else run.path / "demonstrations.yml"
    if path is None or not path.exists():
        return 0
    return int((safe_load(path.read_text()) or {}).get("env_steps", 0))


def run_total(run: Any, default: int) -> int:
    """The env steps ``run`` was started (or last resumed) for."""
    try:
        return int(run.read_args().get("steps", default))
    except Exception:  # an unreadable args file: the benchmark's own target
        return default


def on_disk(log_dir: Path, results: Path | None = None) -> tuple[set[str], set[str], int]:
    """(tasks, algorithms, number of seeds) of the run folders under ``log_dir`` and of the records under
    ``results``."""
    from tasks.run_folder import RunFolder

    tasks, algos, n_seeds = set(), set(), 0
    for folder in Path(log_dir).glob("seed_*"):
        runs = RunFolder.find(folder)
        if runs and folder.name.split("_", 1)[1].isdigit():
            n_seeds = max(n_seeds, int(folder.name.split("_", 1)[1]) + 1)
            algos.update(run.path.parent.name for run in runs)
            tasks.update(run.read_args()["task"] for run in runs)
    if results is not None:
        for path in (Path(results) / RECORD_DIR).glob("*/*/seed_*.yml"):
            if path.stem.split("_", 1)[1].isdigit():
                n_seeds = max(n_seeds, int(path.stem.split("_", 1)[1]) + 1)
                algos.add(path.parent.name)
                tasks.add(path.parent.parent.name)
    return tasks, algos, n_seeds


def status_of(log_dir: Path, task: str, algo: str, seed: int, budget: int,
              results: Path | None = None) -> tuple[str, Any]:
    """('complete' | 'running' | 'stopped' | 'recorded' | 'off budget' | 'recorded off budget' | 'not started',
    run folder or None). A run is complete when it holds the steps it was trained for and that is the setting's
    ``budget`` (else 'off budget': not the setting's result); recorded when its folder is gone (or off budget)
    and ``results`` holds its record at the budget. A stale pid file is removed; a corrupt record is a
    :class:`RecordError`."""
    run = find_run(log_dir, task, algo, seed)
    finished = run is not None and checkpoint_steps(run) >= run_total(run, budget)
    if finished and run_total(run, budget) == budget:
        return "complete", run
    if _alive(job_pid(log_dir, task, algo, seed)):
        return "running", run
    record = read_record(results, task, algo, seed) if results is not None and (run is None or finished) else None
    if is_complete(record, budget):
        return "recorded", None
    if finished:
        return "off budget", run
    if run is None and record is not None:
        return "recorded off budget", None
    return ("stopped" if run is not None else "not started"), run


def meets(setting: Setting, value: float, median_error: float) -> bool:
    """Whether a result (one seed's, or the mean over seeds) meets the setting's target: a force error at most
    the threshold, a success rate or score at least it, and the median final error (m) at most its bound."""
    met = value <= setting.threshold if setting.kind == "force" else value >= setting.threshold - 1e-9
    return met and (setting.max_median_error is None or np.isnan(median_error)
                    or median_error <= setting.max_median_error)


def verdict(setting: Setting, seeds: list[int], values: list[float], errors: list[float], n_seeds: int) -> str:
    """The table's "met" cell for the seeds done (``values`` and median final ``errors`` in m, in seed order):
    met or missed on the mean (on the worst seed where the setting asks every seed), "so far" while seeds are
    missing, and the seeds that miss when the others meet (a mean that hides a seed's miss says so)."""
    known = [e for e in errors if not np.isnan(e)]
    met = meets(setting, min(values) if setting.every_seed else float(np.mean(values)),
                float(np.mean(known)) if known else float("nan"))
    text = "met" if met else "missed"
    if len(seeds) < n_seeds:
        text += f" so far ({len(seeds)} of {n_seeds} seeds)"
    missed = [s for s, v, e in zip(seeds, values, errors, strict=True) if not meets(setting, v, e)]
    if missed and len(missed) < len(seeds):
        text += f"; seed{'s' if len(missed) > 1 else ''} {', '.join(map(str, missed))} missed"
    return text


def write_report(settings: list[Setting], algos: list[str], seeds: list[int], budget: int | None, log_dir: Path,
                 results: Path, episodes: int = EPISODES, first_seed: int = FIRST_SEED, figures: bool = True,
                 score_missing: bool = True, name: str = "learning") -> Path:
    """``<results>/<name>.md`` and one ``<name>_<setting>.png`` per setting from whatever runs exist: each seed
    from its run folder (recorded on the way) or, where the folder is gone, from its record. Only runs trained to
    the setting's budget (``budget``, default the zoo's ``n_timesteps``) count; others are listed as not
    counted, a corrupt record as such (one line on stderr naming it). A figure is redrawn only when it has every
    finished seed's curve (a record imported from a table has none) or does not exist."""
    import warnings

    from tasks.demonstrations import iterations_done
    from tasks.report import WINDOW, band, monitor_curve

    rows = ["# Learning benchmark (issue 14)\n",
            f"Final models scored by the evaluation harness on {episodes} episodes, seeds {first_seed}-"
            f"{first_seed + episodes - 1} (no training or evaluation-callback episode used them), deterministic "
            "policy. Value: mean over the seeds done (min - max; each seed's value in seed order). Wall time "
            "with one thread per run, two runs at a time on 2 cores; to the target: the first periodic "
            "evaluation meeting it, mean over the seeds that reached it. Reference: the classical "
            "controller on the same episodes. Curves: `" + name + "_<setting>.png`.\n",
            "| setting | task | algorithm | policy | env steps | wall to target | wall total | result | "
            "classical reference | seed (thesis) | target | met | runs |",
            "|---|---|---|---|---:|---:|---:|---|---|---|---|---|---|"]
    for setting in settings:
        ref = reference(setting, results, episodes, first_seed)
        ref_value = ref["final_loss_median"] if setting.kind == "force" else (
            ref["normalised_score"] if setting.kind == "score" else ref["success_rate"])
        ref_text = f"{ref['policy']}: {fmt_value(setting, ref_value)}" + (
            f", median error {ref['final_loss_median'] * 1e3:.1f} mm" if setting.max_median_error else "")
        curves: dict[str, list[Any]] = {}
        labels: dict[str, str] = {}
        curves_missing = False
        for algo in algos:
            total = setting_budget(setting.task, algo, None) if budget is None else int(budget)
            values, errors, walls, to_target, states = [], [], [], [], []
            label_run, label_record = None, None
            done_seeds: list[int] = []
            for seed in seeds:
                try:
                    state, run = status_of(log_dir, setting.task, algo, seed, total, results)
                except RecordError as exc:
                    print(f"warning: {exc}", file=sys.stderr, flush=True)
                    states.append(f"seed {seed} corrupt record ({record_path(results, setting.task, algo, seed)})")
                    continue
                if state == "off budget":
                    states.append(f"seed {seed} trained to {run_total(run, total):,} steps, not the budget of "
                                  f"{total:,}: not counted")
                    continue
                if state == "recorded off budget":
                    other = budget_of(read_record(results, setting.task, algo, seed) or {"total": 0})
                    states.append(f"seed {seed} recorded at {other:,} steps, not the budget of {total:,}: "
                                  "not counted")
                    continue
                label_run = label_run or run
                record = read_record(results, setting.task, algo, seed) if state == "recorded" else None
                curve = None
                if run is not None and run.monitor.exists():
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")  # a monitor file without a finished episode yet
                        curve = monitor_curve(run.path)
                elif record is not None:
                    curve = curve_of(record)
                if curve is not None:
                    curves.setdefault(algo, []).append(curve)
                if state == "complete":
                    score = _read_cache(run.path / SCORE_FILE).get(setting.name)
                    if score is None or score.get("steps") != checkpoint_steps(run) or \
                            score.get("episodes") != episodes:
                        if not score_missing:
                            states.append(f"seed {seed} not scored")
                            continue
                        score = score_run(run, setting, episodes, first_seed)
                    try:
                        record = read_record(results, setting.task, algo, seed)  # rewritten only when it lacks it
                    except RecordError:  # the complete run folder writes it again
                        record = None
                    kept = (record or {}).get("scores", {}).get(setting.name) or {}
                    if any(kept.get(k) != score[k] for k in ("steps", "episodes", "first_seed")):
                        record = record_run(run, setting.task, algo, seed, {setting.name: score}, [setting],
                                            results)
                elif state == "recorded":
                    kept = record.get("scores", {}).get(setting.name)
                    if kept is None or (kept.get("episodes"), kept.get("first_seed")) != (episodes, first_seed):
                        states.append(f"seed {seed} recorded without this setting's scores on these episodes "
                                      "(its run folder is gone)")
                        continue
                else:
                    done = checkpoint_steps(run)
                    dagger = iterations_done(run.path) if run is not None and not done else 0
                    states.append(f"seed {seed} {state}" + (f" ({done:,} steps)" if done else "")
                                  + (f" (DAgger iteration {dagger} done)" if dagger else ""))
                    continue
                label_record = label_record or record
                score = record["scores"][setting.name]
                curves_missing = curves_missing or curve is None
                values.append(value_of(setting, score))
                error = score.get("final_loss_median")
                errors.append(float("nan") if error is None else float(error))
                done_seeds.append(seed)
                walls.append(record.get("wall_s"))
                to_target.append(score.get("to_target_s"))
            done_n = len(values)
            if values:
                per_seed = ", ".join(fmt_value(setting, v) for v in values)
                result = (f"{fmt_value(setting, float(np.mean(values)))} ({fmt_value(setting, min(values))} - "
                          f"{fmt_value(setting, max(values))}; {per_seed})")
                if setting.max_median_error is not None:
                    result += f"; median error {mean_error_text(done_seeds, errors)}"
                met_text = verdict(setting, done_seeds, values, errors, len(seeds))
                reached = [t for t in to_target if t is not None]
                target_wall = "-" if setting.kind == "score" else (
                    f"{fmt_wall(float(np.mean(reached)))} ({len(reached)}/{done_n})" if reached else "not reached")
                timed = [w for w in walls if w is not None]
                wall = f"{fmt_wall(float(np.mean(timed)))} per run" if timed else "-"
            else:
                result, met_text, target_wall, wall = "-", "-", "-", "-"
            runs_text = f"{done_n}/{len(seeds)} done" + (f"; {'; '.join(states)}" if states else "")
            steps_text = f"{total:,}"
            # a finished seed's policy and demonstrations (a run in its DAgger phase has no demonstrations.yml yet)
            demo_steps = int(label_record.get("demo_steps", 0)) if label_record else demonstration_steps(label_run)
            if demo_steps:
                steps_text = f"{demo_steps:,} labelled + {steps_text} RL"
            policy = str(label_record["policy"]) if label_record else policy_label(algo, label_run, setting.task)
            labels[algo] = policy
            rows.append(f"| {setting.label} | {setting.task} | {algo_name(algo)} | {policy} | "
                        f"{steps_text} | {target_wall} | {wall} | {result} | {ref_text} | {setting.seed_result} | "
                        f"{setting.target_text()} | {met_text} | {runs_text} |")
        figure = results / f"{name}_{setting.name}.png"
        if figures and curves and (not curves_missing or not figure.exists()):
            _figure(setting, curves, labels, figure, WINDOW, band)
    results.mkdir(parents=True, exist_ok=True)
    out = results / f"{name}.md"
    out.write_text("\n".join(rows) + "\n")
    return out


def mean_error_text(seeds: list[int], errors: list[float]) -> str:
    """The mean median final error (mm) of the seeds that have one (a record imported from a table may not),
    naming those seeds when some lack it."""
    known = [s for s, e in zip(seeds, errors, strict=True) if not np.isnan(e)]
    if not known:
        return "not kept"
    text = f"{np.nanmean(errors) * 1e3:.2f} mm"
    if len(known) < len(seeds):
        text += f" (seed{'s' if len(known) > 1 else ''} {', '.join(map(str, known))}; the others' not kept)"
    return text


def _figure(setting: Setting, curves: dict[str, list[Any]], labels: dict[str, str], path: Path, window: int,
            band: Any) -> None:
    """Each algorithm's reward curves (steps, running mean) as a seed band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.2))
    for algo, data in sorted(curves.items()):
        x, mean, low, high = band(data)
        if len(x):
            (line,) = ax.plot(x, mean, label=f"{labels.get(algo, algo_name(algo))}, {len(data)} seeds")
            ax.fill_between(x, low, high, color=line.get_color(), alpha=0.25, linewidth=0)
    ax.set_xlabel("environment steps")
    ax.set_ylabel(f"episode reward (running mean of {window})")
    ax.set_title(f"{setting.label} ({setting.task})", fontsize=9)
    ax.grid(alpha=0.3)
    if ax.lines:
        ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


# --- the scheduler ---------------------------------------------------------------------------------------
def jobs_for(settings: list[Setting], algos: list[str], seeds: list[int]) -> list[tuple[str, str, int]]:
    """(task, algo, seed), seed-major (every setting's seed 0 first, so agents ship early), no duplicates."""
    out: list[tuple[str, str, int]] = []
    for seed in seeds:
        for s in settings:
            for algo in algos:
                if (s.task, algo, seed) not in out:
                    out.append((s.task, algo, seed))
    return out


def schedule(args: argparse.Namespace, settings: list[Setting]) -> int:
    """Run every job in a subprocess, at most ``args.workers`` at once; the report after each one ends.
    Returns the exit status: 0, 1 when a job failed (or has a corrupt record, left alone), 143 after SIGTERM and
    130 after Ctrl-C, which stop the workers (they save a checkpoint) first. The workers die with the
    scheduler (:func:`die_with_scheduler`)."""
    seeds = list(range(args.seeds))
    pending = [j for j in jobs_for(settings, args.algos, seeds)]
    running: dict[tuple[str, str, int], subprocess.Popen] = {}
    failed: list[str] = []
    stop: dict[str, int] = {}

    def _stop(signum: int, frame: Any) -> None:
        stop["signal"] = signum

    previous = signal.signal(signal.SIGTERM, _stop)
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
           "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
           SCHEDULER_ENV: str(os.getpid())}
    try:
        while (pending or running) and not stop:
            while pending and len(running) < args.workers and not stop:
                task, algo, seed = job = pending.pop(0)
                budget = setting_budget(task, algo, args.hyper)
                try:
                    state, run = status_of(args.log_dir, task, algo, seed, budget, args.results)
                except RecordError as exc:
                    print(f"{task} {algo} seed {seed}: left alone: {exc}", file=sys.stderr, flush=True)
                    failed.append(f"{task} {algo} seed {seed} (corrupt record)")
                    continue
                if state == "running":
                    print(f"{task} {algo} seed {seed}: already running elsewhere, left to it", flush=True)
                    continue
                if state == "recorded":
                    print(skip_message(args.results, task, algo, seed), flush=True)
                    continue
                log = job_log(args.log_dir, task, algo, seed)
                log.parent.mkdir(parents=True, exist_ok=True)
                cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", task, algo, str(seed),
                       "--log-dir", str(args.log_dir), "--results", str(args.results), "--episodes",
                       str(args.episodes), "--first-seed", str(args.first_seed), "--agents", str(args.agents),
                       "--eval-freq", str(args.eval_freq), "--eval-episodes", str(args.eval_episodes),
                       "--settings", *[s.name for s in settings]]
                if args.steps is not None:
                    cmd += ["--steps", str(args.steps)]
                if args.hyperparams:
                    cmd += ["--hyperparams", args.hyperparams]
                if args.rerun:
                    cmd.append("--rerun")
                with open(log, "a") as fh:
                    fh.write(f"\n--- {time.strftime('%Y-%m-%d %H:%M:%S')} {task} {algo} seed {seed} ---\n")
                    fh.flush()
                    proc = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, env=env, cwd=ROOT)
                write_pid(job_pid(args.log_dir, task, algo, seed), proc.pid)
                running[job] = proc
                print(f"started {task} {algo} seed {seed} (pid {proc.pid}, log {log})", flush=True)
            time.sleep(args.poll)
            for job, proc in list(running.items()):
                if proc.poll() is None:
                    continue
                del running[job]
                job_pid(args.log_dir, *job).unlink(missing_ok=True)
                task, algo, seed = job
                if proc.returncode:
                    failed.append(f"{task} {algo} seed {seed} (exit {proc.returncode}, "
                                  f"see {job_log(args.log_dir, *job)})")
                print(f"finished {task} {algo} seed {seed} (exit {proc.returncode})", flush=True)
                if not stop:
                    report(args, settings)
    except KeyboardInterrupt:
        stop["signal"] = signal.SIGINT
    finally:
        for proc in running.values():
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)  # train saves a checkpoint, then exits
        for job, proc in running.items():
            try:
                proc.wait(timeout=120)
            except subprocess.TimeoutExpired:
                proc.kill()
            job_pid(args.log_dir, *job).unlink(missing_ok=True)
        signal.signal(signal.SIGTERM, previous)
    for line in failed:
        print(f"failed: {line}", file=sys.stderr)
    if stop:
        print(f"stopped by {signal.Signals(stop['signal']).name}; run the same command again to resume", flush=True)
        return 128 + int(stop["signal"])
    return 1 if failed else 0


def report(args: argparse.Namespace, settings: list[Setting]) -> Path:
    """The table of this invocation's settings and of every other setting with runs on disk or recorded (so that
    two schedulers on different settings, a run of one setting, or a fresh clone never drop the others' rows)."""
    tasks, algos, n_seeds = on_disk(args.log_dir, args.results)
    names = {s.name for s in settings}
    settings = [s for s in SETTINGS.values() if s.name in names or s.task in tasks]
    from tasks.configs import ALGOS

    algos = [a for a in ALGOS if a in set(args.algos) | algos]
    out = write_report(settings, algos, list(range(max(args.seeds, n_seeds))), args.budget, args.log_dir, args.results,
                       args.episodes, args.first_seed, figures=not args.no_figures,
                       score_missing=not args.no_score, name=args.name)
    print(f"table: {out}", flush=True)
    return out


def parse(argv: list[str] | None) -> tuple[argparse.Namespace, list[Setting]]:
    """The command line (errors: one line, exit status 2); ``args.hyper`` is ``--hyperparams`` parsed and
    ``args.budget`` its ``n_timesteps`` (None: each setting's zoo budget)."""
    from tasks.errors import Parser

    parser = Parser(prog="learning.py", description=__doc__.split("\n\n")[0],
                    formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--settings", nargs="*", default=None, help=f"default all: {', '.join(SETTINGS)}")
    parser.add_argument("--algos", nargs="*", default=["sac", "ddpg"],
                        help="default sac ddpg; any of sac, ddpg, tqc, crossq")
    parser.add_argument("--seeds", type=int, default=3, help="seeds 0 .. N-1")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--steps", type=int, default=None, help="every run's total env steps (default: zoo's)")
    parser.add_argument("--episodes", type=int, default=EPISODES, help="held-out scoring episodes")
    parser.add_argument("--first-seed", type=int, default=FIRST_SEED)
    parser.add_argument("--eval-freq", type=int, default=EVAL_FREQ)
    parser.add_argument("--eval-episodes", type=int, default=EVAL_EPISODES)
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    parser.add_argument("--results", type=Path, default=RESULTS)
    parser.add_argument("--agents", type=Path, default=AGENTS)
    parser.add_argument("--name", default="learning", help="table and figure file stem")
    parser.add_argument("--hyperparams", default=None, help="JSON dict over the zoo's (new runs only; tests)")
    parser.add_argument("--rerun", action="store_true", help="write Rerun recordings of the evaluations")
    parser.add_argument("--report-only", action="store_true", help="write the table from the runs there are")
    parser.add_argument("--no-score", action="store_true", help="with --report-only: do not score, list as such")
    parser.add_argument("--no-figures", action="store_true")
    parser.add_argument("--poll", type=float, default=5.0, help=argparse.SUPPRESS)
    parser.add_argument("--worker", nargs=3, metavar=("TASK", "ALGO", "SEED"), default=None, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    unknown = [s for s in (args.settings or []) if s not in SETTINGS]
    if unknown:
        parser.error(f"unknown setting(s) {unknown}; valid: {', '.join(SETTINGS)}")
    if args.episodes < 1 or args.seeds < 1 or args.workers < 1:
        parser.error("--episodes, --seeds and --workers must be >= 1")
    if args.steps is not None and args.steps < 1:
        parser.error(f"--steps (STEPS) is every run's total of env steps, an integer >= 1 (got {args.steps})")
    args.hyper = _hyper_arg(parser, args.hyperparams)
    args.budget = args.hyper.get("n_timesteps") if args.hyper else None
    from tasks.configs import ALGOS

    bad = [a for a in args.algos if a not in ALGOS]
    if bad:
        parser.error(f"unknown algorithm(s) {bad}; valid: {', '.join(ALGOS)}")
    args.log_dir, args.results, args.agents = args.log_dir.resolve(), args.results.resolve(), args.agents.resolve()
    settings = [SETTINGS[s] for s in (args.settings or SETTINGS)]
    return args, settings


def _hyper_arg(parser: argparse.ArgumentParser, text: str | None) -> dict[str, Any] | None:
    """``--hyperparams``: a JSON mapping whose ``n_timesteps``, when given, is an integer >= 1."""
    if text is None:
        return None
    try:
        hyper = json.loads(text)
    except json.JSONDecodeError as exc:
        parser.error(f"--hyperparams is not JSON: {exc}")
    if not isinstance(hyper, dict):
        parser.error(f"--hyperparams must be a JSON mapping (got {text!r})")
    steps = hyper.get("n_timesteps", 1)
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
        parser.error(f"--hyperparams n_timesteps must be an integer >= 1 (got {steps!r})")
    return hyper


def main(argv: list[str] | None = None) -> int:
    """The scheduler (exit status: :func:`schedule`'s), ``--report-only``, or one worker (``--worker``). A
    corrupt references file is one line and exit status 2."""
    args, settings = parse(argv)
    try:
        if args.worker:
            scheduler = os.environ.get(SCHEDULER_ENV)
            if scheduler:
                die_with_scheduler(int(scheduler))
            task, algo, seed = args.worker
            run_job(task, algo, int(seed), args.steps, args.log_dir, [s for s in settings if s.task == task],
                    args.episodes, args.first_seed, args.agents, args.hyper, args.eval_freq, args.eval_episodes,
                    args.rerun, args.results)
            return 0
        code = schedule(args, settings) if not args.report_only else 0
        if code < 128:  # not after a signal: the report (it may score) waits for the next run
            report(args, settings)
        return code
    except RecordError as exc:
        print(f"learning.py: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
