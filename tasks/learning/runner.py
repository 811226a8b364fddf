"""One cell of the learning benchmark: train (or resume, or skip) a (task, recipe, algorithm, seed) run, score
its final model for each row that needs it, record it and ship seed 0's agent.

Run folders: ``<log_dir>/seed_<k>/<recipe>/<algo>/<TaskId>_<n>`` (one per cell; a run started before issue 28,
``<log_dir>/seed_<k>/<algo>/MagManTask-<old name>-v0_<n>``, is found through :func:`tasks.catalogue.legacy.split_legacy`
and resumed where it is). Scores are cached in the run folder (``learning_score.yml``).
"""

from __future__ import annotations

import contextlib
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tasks.catalogue.legacy import split_legacy
from tasks.learning.matrix import Cell, Row
from tasks.learning.records import (
    RecordError,
    is_complete,
    read_record,
    read_residual,
    record_path,
    thin_curve,
    write_record,
)
from tasks.paths import AGENTS_DIR, RESULTS_DIR, ROOT
from tasks.training.run_folder import SCORE_FILE  # noqa: F401  (re-exported: the run folder's score cache)
from tasks.yaml_io import safe_load

LOG_DIR = ROOT / "logs" / "learning"
RESULTS = RESULTS_DIR
AGENTS = AGENTS_DIR
FIRST_SEED = 1000
EPISODES = 20
EVAL_FREQ = 5000
EVAL_EPISODES = 10


# --- where things are ---------------------------------------------------------------------------------------
def seed_dir(log_dir: Path, seed: int) -> Path:
    return Path(log_dir) / f"seed_{seed}"


def cell_dir(log_dir: Path, cell: Cell) -> Path:
    """The folder ``train`` makes the cell's run under (``<log_dir>/seed_<k>/<recipe>``)."""
    return seed_dir(log_dir, cell.seed) / cell.recipe


def _cell_of(run: Any) -> tuple[str, str] | None:
    """(task, recipe) a run folder trained, old names split; None when its args do not read."""
    try:
        args = run.read_args()
    except Exception:  # an unreadable args file: not a run of any cell
        return None
    return split_legacy(str(args.get("task")), args.get("recipe") or "scratch")  # type: ignore[return-value]


def find_run(log_dir: Path, cell: Cell) -> Any:
    """The run folder of ``cell`` (the newest layout first, then a run of an old method-task name), or None."""
    from tasks.training.run_folder import RunFolder

    for base in (cell_dir(log_dir, cell), seed_dir(log_dir, cell.seed)):
        for run in RunFolder.find(base, cell.algo):
            if _cell_of(run) == (cell.task, cell.recipe):
                return run
    return None


def job_log(log_dir: Path, cell: Cell) -> Path:
    return cell_dir(log_dir, cell) / cell.algo / f"{cell.task}.log"


def conf_file(cell: Cell) -> Path:
    """The zoo file of the cell's recipe for its algorithm."""
    from tasks.catalogue.recipes import recipe_conf_file

    return recipe_conf_file(cell.task, cell.algo, cell.recipe)[1]


def budget_of_cell(cell: Cell, hyper: dict[str, Any] | None = None) -> int:
    """The env steps a run of the cell is trained to for the report: its recipe's ``n_timesteps``, or
    ``hyper``'s (``--hyperparams`` of tests)."""
    from tasks.catalogue.configs import task_hyperparams

    if hyper and "n_timesteps" in hyper:
        return int(hyper["n_timesteps"])
    return int(task_hyperparams(cell.algo, cell.task, conf_file(cell))["n_timesteps"])


def target_steps(cell: Cell, steps: int | None, hyper: dict[str, Any] | None = None) -> int:
    """The env steps to train the cell to: ``steps`` (an integer >= 1) when given, else the budget."""
    from tasks.errors import positive_int

    return positive_int("steps (STEPS)", steps) if steps is not None else budget_of_cell(cell, hyper)


def checkpoint_steps(run: Any) -> int:
    """Env steps of the run's newest complete checkpoint (0 when it has none)."""
    from tasks.errors import UsageError

    if run is None:
        return 0
    try:
        return max(0, run.latest_checkpoint().steps)
    except UsageError:
        return 0


def run_total(run: Any, default: int) -> int:
    """The env steps ``run`` was started (or last resumed) for (a run stopped at its target: the steps it
    stopped at)."""
    try:
        return int(run.read_args().get("steps", default))
    except Exception:  # an unreadable args file: the benchmark's own target
        return default


def _stop_of(run: Any) -> dict[str, Any] | None:
    """The run's ``stopped_at_target`` entry (step and budget; None when it did not stop at its target)."""
    try:
        return run.read_args().get("stopped_at_target") or None
    except Exception:  # an unreadable args file
        return None


def stopped_at_target(run: Any) -> bool:
    """Whether ``run`` ended at its target before its budget (:class:`tasks.training.callbacks.StopAtTarget`):
    complete, not to be resumed."""
    return _stop_of(run) is not None


def run_budget(run: Any, default: int) -> int:
    """The env steps ``run`` was given: :func:`run_total`, or the budget of a run stopped at its target."""
    stop = _stop_of(run)
    return int(stop["budget"]) if stop else run_total(run, default)


# --- one job ------------------------------------------------------------------------------------------------
def run_job(cell: Cell, steps: int | None, log_dir: Path, rows: list[Row], episodes: int = EPISODES,
            first_seed: int = FIRST_SEED, agents: Path | None = AGENTS, hyper_overrides: dict[str, Any] | None = None,
            eval_freq: int = EVAL_FREQ, eval_episodes: int = EVAL_EPISODES, rerun: bool = False,
            results: Path | None = None) -> Path:
    """Train ``cell`` to ``steps`` (default: its budget; resuming or skipping what exists), score its final model
    for each of ``rows`` and, when it was trained to the budget, record it under ``results`` (none when None) and
    ship the seed-0 model to ``agents/<task>/<recipe>/<algo>/``. Returns the run folder (the record, for a recorded
    run whose folder is gone: it is not trained again)."""
    from tasks.policies.demonstrations import has_state
    from tasks.training.train import train

    budget = budget_of_cell(cell, hyper_overrides)
    total = target_steps(cell, steps, hyper_overrides)
    run = find_run(log_dir, cell)
    if run is None and results is not None and recorded(results, cell, budget):
        print(skip_message(results, cell), flush=True)
        return record_path(results, cell.task, cell.recipe, cell.algo, cell.seed)
    done = checkpoint_steps(run)
    if run is not None and done == 0 and not has_state(run.path):
        print(f"{run.path}: no complete checkpoint, starting afresh", flush=True)
        run.remove()
        run = None
    if run is None:
        path = train(cell.task, cell.algo, seed=cell.seed, steps=total, log_dir=cell_dir(log_dir, cell),
                     eval_freq=eval_freq, eval_episodes=eval_episodes, progress_bar=False, rerun=rerun, threads=1,
                     hyper_overrides=hyper_overrides, recipe=cell.recipe)
    elif done < total and not stopped_at_target(run):  # from its newest checkpoint, or its last DAgger iteration
        print(f"{run.path}: " + (f"resuming from {done} to {total} env steps" if done else
                                 "stopped during its demonstrations, continuing them"), flush=True)
        path = train(None, steps=total, resume=run.path, eval_freq=eval_freq, progress_bar=False, rerun=rerun,
                     threads=1)
    else:
        print(f"{run.path}: complete ({done} env steps), skipped", flush=True)
        path = run.path
    run = find_run(log_dir, cell)
    if checkpoint_steps(run) < total and not stopped_at_target(run):  # stopped by a signal: resumed next time
        return Path(path)
    scores = {row.name: score_run(run, row, episodes, first_seed) for row in rows}
    trained = run_budget(run, total)
    if trained != budget:
        print(f"{run.path}: trained to {trained:,} env steps, not the setting's budget of {budget:,}: scored "
              "in its folder, not recorded nor shipped", flush=True)
        return Path(path)
    if results is not None:
        record_run(run, cell, scores, rows, results)
    own = [scores[r.name] for r in rows if (r.task, r.recipe) == (cell.task, cell.recipe)]
    if cell.seed == 0 and agents is not None and own:
        # Shipped once per run, with the score of its last row (a policy scored at several counts has one row
        # per count), and only when that differs from the shipped one: re-saving the same model would rewrite
        # model.zip (its pickled addresses) for nothing.
        from tasks.training.agent import agent_dir, ship

        dest = agent_dir(cell.task, cell.recipe, cell.algo, Path(agents))
        if read_cache(dest / "score.yml") != own[-1]:
            ship(run, dest, own[-1])
            print(f"shipped {dest}", flush=True)
    return Path(path)


def score_run(run: Any, row: Row, episodes: int = EPISODES, first_seed: int = FIRST_SEED) -> dict[str, Any]:
    """The harness's figures of the run's final model for ``row`` (cached in the run folder)."""
    from tasks.training.agent import evaluate_agent
    from tasks.training.run_folder import atomic_write_text

    steps = checkpoint_steps(run)
    key = {"setting": row.name, "steps": steps, "episodes": episodes, "first_seed": first_seed,
           "params": dict(row.eval_params), "n_objects": row.n_objects}
    cache_file = run.score_file
    cache = read_cache(cache_file)
    hit = cache.get(row.name)
    if hit and all(hit.get(k) == v for k, v in key.items()):
        return hit
    summary = evaluate_agent(run.path, None, episodes, first_seed, dict(row.eval_params), n_objects=row.n_objects)
    finals = [float(e["final_loss"]) for e in summary["episodes_detail"]]
    score = {**key, "success_rate": float(summary["success_rate"]), "final_loss": float(summary["final_loss"]),
             "final_loss_median": float(np.median(finals)), "final_losses": finals,
             "normalised_score": (float(summary["normalised_score"]) if "normalised_score" in summary else None)}
    cache[row.name] = score
    atomic_write_text(cache_file, yaml.safe_dump(cache, sort_keys=False))
    return score


def read_cache(path: Path) -> dict[str, Any]:
    """A YAML mapping the benchmark keeps for itself (scores cache, a shipped score): {} when the file is missing
    or does not read (it is then computed again)."""
    try:
        data = safe_load(path.read_text()) if path.exists() else None
    except (yaml.YAMLError, UnicodeDecodeError):
        return {}
    return data if isinstance(data, dict) else {}


def cell_record(results: Path, cell: Cell, row: Row | None = None) -> dict[str, Any] | None:
    """The cell's record: the learning record, or (a ``records: residual`` row) the residual run's, adapted."""
    if row is not None and row.records == "residual":
        return read_residual(results, cell.task, cell.algo, cell.seed, row.name, row.recipe)
    return read_record(results, cell.task, cell.recipe, cell.algo, cell.seed)


def recorded(results: Path, cell: Cell, budget: int) -> bool:
    """Whether the cell is recorded complete at ``budget``: a final model of the steps its run was trained to,
    and that is the budget. :class:`RecordError` for a corrupt record."""
    return is_complete(read_record(results, cell.task, cell.recipe, cell.algo, cell.seed), budget)


def skip_message(results: Path, cell: Cell) -> str:
    return (f"{cell}: recorded in {record_path(results, cell.task, cell.recipe, cell.algo, cell.seed)}, skipped "
            "(delete that file to train it again)")


def record_run(run: Any, cell: Cell, scores: dict[str, dict[str, Any]], rows: list[Row],
               results: Path) -> dict[str, Any]:
    """Write the record of a complete, scored run (:mod:`tasks.learning.records`): ``scores`` per row name, each
    with its wall time to the target (s, None when not reached or a score target)."""
    from tasks.evaluation.report import monitor_curve

    steps = checkpoint_steps(run)
    by_name = {r.name: r for r in rows}
    curve = None
    if run.monitor.exists():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a monitor file without a finished episode
            curve = thin_curve(*monitor_curve(run.path))
    fields = {"steps": steps, "total": run_total(run, steps), "budget": run_budget(run, steps),
              "demo_steps": demonstration_steps(run), "policy": policy_label(cell, run),
              "wall_s": float(run.read_timing().get("wall_s", 0.0)),
              "source": f"run folder {'/'.join(run.path.parts[-4:])}",
              "curve": curve}
    kept = {name: {k: v for k, v in score.items() if k != "final_losses"} | {
        "to_target_s": time_to_target(run, by_name[name])} | (
        {ERROR_TIMED: True} if by_name[name].max_median_error is not None else {}) for name, score in scores.items()}
    return write_record(results, cell.task, cell.recipe, cell.algo, cell.seed, fields, kept)


def wall_at(timing: dict[str, Any], step: float) -> float:
    """Wall time (s, every session together) at env step ``step``, linear within each session."""
    wall = 0.0
    for seg in timing.get("segments", []):
        start, end, seg_wall = seg["start_step"], seg["end_step"], seg["wall_s"]
        if step <= end:
            return wall + seg_wall * (step - start) / max(end - start, 1)
        wall += seg_wall
    return wall


#: A score's flag: its ``to_target_s`` is to the whole target, median final error included (records written
#: before the periodic evaluations kept final errors timed such targets by the success rate alone).
ERROR_TIMED = "to_target_with_error"


def time_to_target(run: Any, row: Row) -> float | None:
    """Wall time at the first periodic evaluation (10 episodes, the callback's own seeds) that meets the
    target: success rate >= threshold (coil control: half the episodes' median error within it, i.e. the
    median episode meets it); for score targets, the mean normalised score of the callback's scored episodes
    >= threshold; with a ``max_median_error``, also the median of the episodes' final metric (``final_losses``,
    m) at most it. None when it was not reached, or the run's evaluations do not keep what the target reads."""
    if not run.evaluations.exists():
        return None
    data = np.load(run.evaluations)
    key = "scores" if row.kind == "score" else "successes"
    if key not in data or not len(data[key]):
        return None
    need = 0.5 if row.kind == "force" else row.threshold
    met = np.asarray(data[key], dtype=float).mean(axis=1) >= need - 1e-9
    if row.max_median_error is not None:
        if "final_losses" not in data or len(data["final_losses"]) != len(met):
            return None
        met &= np.median(np.asarray(data["final_losses"], dtype=float), axis=1) <= row.max_median_error
    hits = np.flatnonzero(met)
    if not hits.size:
        return None
    return wall_at(run.read_timing(), float(data["timesteps"][hits[0]]))


def policy_label(cell: Cell, run: Any) -> str:
    """"SAC (2x256)", "SAC set (2x64)", "SAC set (2x64, relation)": the run's networks, else the recipe's."""
    from tasks.catalogue.configs import algo_name, parse_python_literal, task_hyperparams
    from tasks.sweeps.sweep import arch_label

    algo = cell.algo
    hyper = run.read_hyper() if run is not None else task_hyperparams(algo, cell.task, conf_file(cell))
    arch_hyper = hyper
    if hyper.get("trained_agent"):  # a fine-tuned run has its agent's networks, whatever its policy_kwargs say
        from tasks.errors import UsageError
        from tasks.training.train import open_trained_agent

        with contextlib.suppress(UsageError, OSError):
            arch_hyper = open_trained_agent(hyper["trained_agent"], algo).hyper
    kwargs = arch_hyper.get("policy_kwargs") or {}
    kwargs = parse_python_literal(kwargs) if isinstance(kwargs, str) else kwargs
    kwargs = kwargs if isinstance(kwargs, dict) else {}
    net = kwargs.get("net_arch")
    label = arch_label(algo, net if isinstance(net, list | dict) else None)
    taught = ""
    if hyper.get("demonstrations"):
        from tasks.policies.demonstrations import Demonstrations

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


def status_of(log_dir: Path, cell: Cell, budget: int, results: Path | None = None,
              running: set[str] | None = None, row: Row | None = None) -> tuple[str, Any]:
    """('complete' | 'running' | 'stopped' | 'recorded' | 'off budget' | 'recorded off budget' | 'not started',
    run folder or None). A run is complete when it holds the steps it was trained for and that is the
    ``budget`` (else 'off budget': not the row's result); running when a worker holds its job with a fresh
    heartbeat (``running``: the keys the scheduler's queue says so); recorded when its folder is gone (or off
    budget) and ``results`` holds its record at the budget. A corrupt record is a :class:`RecordError`."""
    if row is not None and row.records == "residual":
        record = cell_record(results, cell, row) if results is not None else None
        return ("recorded" if record is not None else "not started"), None
    run = find_run(log_dir, cell)
    finished = run is not None and checkpoint_steps(run) >= run_total(run, budget)
    if finished and run_budget(run, budget) == budget:
        return "complete", run
    if running and cell.key in running:
        return "running", run
    record = read_record(results, cell.task, cell.recipe, cell.algo, cell.seed) \
        if results is not None and (run is None or finished) else None
    if is_complete(record, budget):
        return "recorded", None
    if finished:
        return "off budget", run
    if run is None and record is not None:
        return "recorded off budget", None
    return ("stopped" if run is not None else "not started"), run


__all__ = ["RecordError", "run_job", "status_of", "find_run", "score_run", "record_run", "cell_record"]
