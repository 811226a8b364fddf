"""One task's algorithms, recipes or run folders on one figure, and rliable's aggregate across tasks (issue 28).

``python -m tasks.cli compare --task shaping`` reads every run folder under ``logs/`` and every committed record of
the task (``benchmarks/results/residual_runs/*.yml``, ``benchmarks/results/learning_runs/...``), groups them by
recipe and algorithm (``residual / sac``), and writes ``benchmarks/results/compare/compare_<task>.png`` and
``compare_<task>.md``:

* the figure's left panel: each group's periodic-evaluation curve (x: env steps; y: the normalised score where every
  group has one, else the mean return, else the success rate), the mean over seeds with a min-max band over seeds,
  and, on a score axis, the teacher's and the classical controller's lines as recorded; its right panel: each
  seed's final score (dots), the group's IQM with its 95 % interval, and the classical controller's (and teachers')
  held-out score as horizontal lines;
* the table: per group its seeds, env steps, final score per seed, IQM with its 95 % stratified bootstrap interval
  (:mod:`tasks.evaluation.aggregate`), the classical controller's score, how many seeds beat it, the probability of
  improvement over the first group (seeds as runs) and the wall time per run.

``--runs RUN_OR_GLOB ...`` compares those run folders (or records) only (with ``--task``, those of the task),
grouped by what differs among them (recipe, algorithm, hyperparameters), or one group per run with ``--by run``.
``--across-tasks`` aggregates the committed records of every task: the IQM of the normalised final scores per
(recipe, algorithm) and the probability of improvement between every two of one recipe or one algorithm that share
a task. ``--records-only``: the committed records without the run folders (what a fresh clone shows).

Decisions: nothing is scored here; every number is read from what a run or a record holds. The final score of a
run is its held-out score (20 episodes, seeds 1000-1019, deterministic) where a record holds one, else its last
periodic evaluation (the run's callback seeds, not held out; marked ``*``). A run folder and a record are one run
when their task, recipe, algorithm and seed agree and so does the record's curve (or, without one, its env steps);
a run folder whose hyperparameters differ from its group's (a pilot, an ablation) is a group of its own, labelled
by what differs.
"""

from __future__ import annotations

import glob
import itertools
import json
import math
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from tasks.catalogue.legacy import LEGACY_TASKS, split_legacy
from tasks.errors import Parser, UsageError
from tasks.training.run_folder import LOG_DIR, RunFolder
from tasks.training.seeds import is_pilot
from tasks.yaml_io import safe_load

RESULTS = Path("benchmarks") / "results"
OUT_DIR = RESULTS / "compare"
RESIDUAL_DIR, LEARNING_DIR, REFERENCES_FILE = "residual_runs", "learning_runs", "learning_references.yml"
#: curve and final metrics, in the order the figure falls back through them
METRICS = ("score", "return", "success", "error")
METRIC_TEXT = {"score": "normalised score", "return": "mean return", "success": "success rate",
               "error": "median final error"}
#: the metrics where lower is better: "error" is the harness's median final loss (the task's distance in m, or
#: coil tasks' relative force error), the metric of the learning rows whose target is an error (kind ``force``)
LOWER_IS_BETTER = ("error",)
ERROR_TARGETS = ("force",)
BY = ("algo", "recipe", "run")
#: the recipe of a run folder whose args.yml has none (trained before recipes were recorded)
UNRECORDED = "unrecorded"
#: hyperparameters that are a run's budget rather than its recipe
BUDGET_KEYS = ("n_timesteps",)
#: the variant of every run on a pilot seed
PILOT_VARIANT = "pilot seed"
#: differing hyperparameters named in a variant's label
VARIANT_KEYS = 3
#: env parameters that change a setting's object count
COUNT_KEYS = {"n_objects", "n_red", "n_blue"}
HELD_OUT = "held-out normalised score (20 episodes, seeds 1000-1019, deterministic)"


@dataclass(frozen=True)
class Run:
    """One training run as this tool sees it: a run folder, a committed record, or both.

    ``curves``: metric -> (env steps, value of each periodic evaluation, mean over its episodes). ``final``:
    metric -> (value, held out?) of the final model. ``teacher``/``classical``: (controller, held-out score) as
    the record holds them; ``curve_teacher``: the teacher's score on the curve's own episodes. ``wall_s``: wall time
    of the whole run (s); ``config``: the hyperparameters it trained with (run folders only)."""

    task: str
    recipe: str
    algo: str
    seed: int
    source: str
    curves: dict[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)
    final: dict[str, tuple[float, bool]] = field(default_factory=dict)
    teacher: tuple[str, float] | None = None
    classical: tuple[str, float] | None = None
    curve_teacher: tuple[str, float] | None = None
    wall_s: float | None = None
    steps: int | None = None
    config: dict[str, Any] | None = None
    variant: str = ""
    recorded: bool = False

    @property
    def key(self) -> tuple[str, str, str, int]:
        return self.task, self.recipe, self.algo, self.seed


# --- reading runs --------------------------------------------------------------------------------------------
def _is_run(meta: Path) -> bool:
    """Whether ``meta`` (an ``args.yml``) is the args file of a run folder ``<TaskId>_<n>/<TaskId>/args.yml``."""
    return meta.parent.name == meta.parent.parent.name.rsplit("_", 1)[0]


def run_folders_under(root: Path) -> list[RunFolder]:
    """The run folders at or below ``root`` (any depth: ``logs/<algo>/...``, ``logs/residual/<run>/<algo>/...``,
    ``logs/learning/seed_<k>/<algo>/...``), in path order."""
    metas = sorted(p for p in Path(root).rglob("args.yml") if _is_run(p) and "checkpoints" not in p.parts)
    return [RunFolder(m.parent.parent, m.parent.name) for m in metas]


def _curves_of_npz(path: Path) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The periodic evaluations of SB3's ``evaluations.npz``: mean return, success rate and normalised score
    (where recorded) per evaluation."""
    if not path.exists():
        return {}
    with np.load(path) as ev:
        t = np.asarray(ev["timesteps"], dtype=float)
        out = {"return": (t, np.asarray(ev["results"], dtype=float).mean(axis=1))} if len(t) else {}
        for key, metric in (("successes", "success"), ("scores", "score")):
            if key in ev.files and ev[key].ndim == 2 and len(ev[key]) == len(t) and ev[key].size:
                out[metric] = (t, np.nanmean(np.asarray(ev[key], dtype=float), axis=1))
    return out


def _last(curves: dict[str, tuple[np.ndarray, np.ndarray]]) -> dict[str, tuple[float, bool]]:
    """Each curve's last value, as a final that is not held out."""
    return {m: (float(v[-1]), False) for m, (_, v) in curves.items() if len(v)}


def run_of_folder(folder: RunFolder) -> Run:
    """A run folder as a :class:`Run` (finals: its last periodic evaluation)."""
    args = folder.read_args()
    task, recipe = split_legacy(str(args["task"]), args.get("recipe"))
    timing = folder.read_timing()
    try:
        config = folder.read_hyper()
    except UsageError:
        config = None
    curves = _curves_of_npz(folder.evaluations)
    return Run(task, recipe or UNRECORDED, str(args["algo"]), int(args.get("seed", 0)), str(folder.path), curves,
               _last(curves), wall_s=_float(timing.get("wall_s")), steps=int(timing.get("num_timesteps", 0)) or None,
               config=config)


def _float(value: Any) -> float | None:
    return None if value is None else float(value)


def _read_yaml(path: Path) -> dict[str, Any]:
    try:
        data = safe_load(path.read_text())
    except Exception as exc:  # a YAML or decoding error: one line naming the file
        raise UsageError(f"{path} is not a readable record ({type(exc).__name__})") from None
    if not isinstance(data, dict):
        raise UsageError(f"{path} is not a record (not a mapping)")
    return data


def run_of_residual_record(path: Path) -> Run:
    """A record of ``benchmarks/residual.py`` (``residual_runs/<task>-<algo>-<seed>.yml``) as a :class:`Run`."""
    r = _read_yaml(path)
    try:
        curves: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        c = r.get("curve") or {}
        if c.get("timesteps"):
            t = np.asarray(c["timesteps"], dtype=float)
            curves["return"] = (t, np.asarray(c["mean_return"], dtype=float))
            if c.get("mean_score"):
                curves["score"] = (t, np.asarray(c["mean_score"], dtype=float))
        final = {**_last(curves), "score": (float(r["score"]), True)}
        teacher = (str(r["teacher"]), float(r["teacher_score"])) if r.get("teacher_score") is not None else None
        classical = (str(r["classical"]), float(r["classical_score"])) if r.get("classical_score") is not None \
            else None
        curve_teacher = (str(r.get("teacher")), float(c["teacher_score"])) if c.get("teacher_score") is not None \
            else None
        return Run(str(r["task"]), str(r.get("recipe") or "residual"), str(r["algo"]), int(r["seed"]), str(path),
                   curves, final, teacher, classical, curve_teacher, _float(r.get("wall_s")), int(r["steps"]),
                   recorded=True)
    except (KeyError, TypeError, ValueError) as exc:
        raise UsageError(f"{path}: not a residual record ({type(exc).__name__}: {exc})") from None


def _legacy_name(task: str, recipe: str) -> str | None:
    return next((old for old, pair in LEGACY_TASKS.items() if pair == (task, recipe)), None)


def headline_setting(record: dict[str, Any], names: Iterable[str]) -> dict[str, Any] | None:
    """The score of the setting that is the record's task as trained: of the settings scored at the task's own
    object counts (no ``n_objects``, no count in ``params``; an evaluation condition such as sensor noise is
    kept), the one named in ``names`` (the record's task and its old method-task name), else the only one; None
    for a record scored at other object counts only."""
    own = {k: v for k, v in (record.get("scores") or {}).items() if isinstance(v, dict) and v.get("n_objects") is None
           and not set(v.get("params") or {}) & COUNT_KEYS}
    for name in names:
        if name in own:
            return own[name]
    return next(iter(own.values())) if len(own) == 1 else None


def learning_record_key(path: Path, root: Path) -> tuple[str, str, str, int]:
    """(task, recipe, algo, seed) of a learning record from its path: ``<task>/<algo>/seed_<k>.yml`` (``<task>``
    possibly an old method-task name) or ``<task>/<recipe>/<algo>/seed_<k>.yml``."""
    parts = path.relative_to(root).parts
    seed = int(path.stem.removeprefix("seed_"))
    if len(parts) == 4:
        return parts[0], parts[1], parts[2], seed
    task, recipe = split_legacy(parts[0])
    return task, recipe or "scratch", parts[1], seed


def run_of_learning_record(path: Path, root: Path) -> Run:
    """A learning-benchmark record as a :class:`Run` (no periodic-evaluation curve: the record keeps none)."""
    task, recipe, algo, seed = learning_record_key(path, root)
    r = _read_yaml(path)
    names = [n for n in (path.relative_to(root).parts[0], r.get("task"), _legacy_name(task, recipe), task) if n]
    score = headline_setting(r, names)
    final: dict[str, tuple[float, bool]] = {}
    if score is not None:
        for metric, key in (("score", "normalised_score"), ("success", "success_rate"), ("error", "final_loss_median")):
            if score.get(key) is not None:
                final[metric] = (float(score[key]), True)
    steps = r.get("steps")
    return Run(task, str(r.get("recipe") or recipe), algo, seed, str(path), final=final,
               wall_s=_float(r.get("wall_s")), steps=int(steps) if steps else None, recorded=True)


def committed_records(results: Path) -> list[Run]:
    """Every committed record: ``residual_runs/*.yml`` and ``learning_runs/**/seed_<k>.yml`` (both layouts)."""
    runs = [run_of_residual_record(p) for p in sorted((Path(results) / RESIDUAL_DIR).glob("*.yml"))]
    root = Path(results) / LEARNING_DIR
    for path in sorted(root.rglob("seed_*.yml")) if root.is_dir() else []:
        if len(path.relative_to(root).parts) in (3, 4):
            runs.append(run_of_learning_record(path, root))
    return runs


def record_of_path(path: Path) -> Run:
    """A record file named in ``--runs``: a residual record, or a learning record (under ``learning_runs/``)."""
    if LEARNING_DIR in path.parts:
        root = Path(*path.parts[: len(path.parts) - path.parts[::-1].index(LEARNING_DIR)])
        return run_of_learning_record(path, root)
    return run_of_residual_record(path)


# --- one run from a folder and a record ----------------------------------------------------------------------
def _same_curve(a: Run, b: Run) -> bool:
    """Whether two views of a run are the same run: the record's curve is the folder's (to the record's
    precision), or, without a curve, the same env steps."""
    ca, cb = a.curves.get("return"), b.curves.get("return")
    if ca is not None and cb is not None:
        return len(ca[0]) == len(cb[0]) and np.array_equal(ca[0], cb[0]) and np.allclose(ca[1], cb[1], atol=0.01)
    return a.steps is not None and a.steps == b.steps


def merge(folders: Sequence[Run], records: Sequence[Run]) -> list[Run]:
    """Records and run folders, a folder that is a record's run merged into it (the record's held-out finals,
    teacher and classical scores; the folder's curves, hyperparameters and wall time)."""
    out, used = [], set()
    for rec in records:
        match = next((i for i, f in enumerate(folders) if i not in used and f.key == rec.key and _same_curve(f, rec)),
                     None)
        if match is None:
            out.append(rec)
            continue
        used.add(match)
        f = folders[match]
        out.append(replace(rec, source=f"{f.source} + {rec.source}", curves={**rec.curves, **f.curves},
                           final={**f.final, **rec.final}, config=f.config, wall_s=rec.wall_s or f.wall_s))
    return out + [f for i, f in enumerate(folders) if i not in used]


# --- variants: run folders whose hyperparameters differ ------------------------------------------------------
def _flat(value: Any, prefix: str = "") -> dict[str, Any]:
    """Nested hyperparameters as ``{dotted.key: value}``; a zoo string like ``dict(norm_obs=True)`` read as the
    mapping it is."""
    if isinstance(value, str) and value.startswith("dict("):
        from tasks.catalogue.configs import parse_python_literal

        try:
            value = parse_python_literal(value)
        except (ValueError, SyntaxError):
            pass
    if isinstance(value, dict):
        items: Iterable[tuple[Any, Any]] = value.items()
    elif isinstance(value, list) and any(isinstance(v, dict | list) for v in value):
        items = enumerate(value)
    else:
        return {prefix: tuple(value) if isinstance(value, list) else value}
    out: dict[str, Any] = {}
    for k, v in items:
        out.update(_flat(v, f"{prefix}.{k}" if prefix else str(k)))
    return out


def _hyper(run: Run) -> tuple[tuple[str, Any], ...] | None:
    if run.config is None:
        return None
    flat = _flat(run.config)
    return tuple(sorted((k, repr(v)) for k, v in flat.items() if k not in BUDGET_KEYS))


def _variant_label(config: dict[str, str], reference: dict[str, str]) -> str:
    keys = sorted(set(config) | set(reference), key=lambda k: k.rsplit(".", 1)[-1])
    diff = [k for k in keys if config.get(k) != reference.get(k)]
    text = ", ".join(f"{k.rsplit('.', 1)[-1]}={config.get(k, '-')}" for k in diff[:VARIANT_KEYS])
    return text + (f" +{len(diff) - VARIANT_KEYS} more" if len(diff) > VARIANT_KEYS else "")


def assign_variants(runs: Sequence[Run]) -> list[Run]:
    """Each run folder whose hyperparameters differ from its (task, recipe, algorithm)'s reference gets a
    ``variant`` naming what differs. The reference: the hyperparameters of the recorded runs (the most common),
    else the most common of all (the first run's on a tie). Records without a folder train the committed
    recipe: the reference. A run on a pilot seed (:func:`tasks.training.seeds.is_pilot`) is a variant of its own,
    ``pilot seed``, whatever its hyperparameters (with theirs named after it where they differ), so it never
    joins the declared seeds' aggregates."""
    out = list(runs)
    groups: dict[tuple[str, str, str], list[int]] = {}
    for i, r in enumerate(runs):
        groups.setdefault((r.task, r.recipe, r.algo), []).append(i)
    for idx in groups.values():
        hypers = {i: h for i in idx if (h := _hyper(runs[i])) is not None}
        if len(set(hypers.values())) < 2:
            continue
        recorded = [h for i, h in hypers.items() if runs[i].recorded]
        ref = Counter(recorded or list(hypers.values())).most_common(1)[0][0]
        for i, h in hypers.items():
            if h != ref:
                out[i] = replace(runs[i], variant=_variant_label(dict(h), dict(ref)))
    for i, r in enumerate(out):
        if is_pilot(r.seed):
            out[i] = replace(r, variant=PILOT_VARIANT + (f", {r.variant}" if r.variant else ""))
    return out


# --- choosing and grouping -----------------------------------------------------------------------------------
def task_of(name: str) -> tuple[str, str | None]:
    """(task, recipe) of ``--task`` (an old method-task name gives its recipe too); a :class:`UsageError` naming
    the valid tasks otherwise."""
    from tasks.catalogue.tasks import get_task

    task, recipe = split_legacy(name)
    try:
        get_task(task)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    return task, recipe


def runs_of_task(task: str, log_dir: Path | None, results: Path, recipe: str | None = None) -> list[Run]:
    """Every run folder under ``log_dir`` (none when None or missing) and every committed record of ``task`` (of
    ``recipe`` only when given), a folder that is a record's run merged into it."""
    folders = [r for f in run_folders_under(log_dir) if (r := _task_run(f, task)) is not None] \
        if log_dir is not None and Path(log_dir).is_dir() else []
    records = [r for r in committed_records(results) if r.task == task]
    runs = merge(folders, records)
    return [r for r in runs if recipe is None or r.recipe == recipe]


def _task_run(folder: RunFolder, task: str) -> Run | None:
    """The run of ``folder`` when it trained ``task`` (a folder with corrupt args is skipped)."""
    try:
        args = folder.read_args()
    except UsageError:
        return None
    return run_of_folder(folder) if split_legacy(str(args["task"]))[0] == task else None


def expand_runs(patterns: Sequence[str]) -> list[Path]:
    """Each ``--runs`` pattern's paths (globs expanded, in order; duplicates once); a :class:`UsageError` for a
    glob that matches nothing."""
    out: list[Path] = []
    for pattern in patterns:
        paths = sorted(glob.glob(pattern)) if glob.has_magic(pattern) else [pattern]
        if not paths:
            raise UsageError(f"--runs {pattern!r} matches nothing")
        out += [Path(p) for p in paths if Path(p) not in out]
    return out


def runs_of_paths(paths: Sequence[Path], results: Path) -> list[Run]:
    """The runs named by ``--runs``: run folders (or folders holding run folders) and record files; a folder that
    holds no run and a missing path are :class:`UsageError`. A run folder that is a committed record's run is
    merged into it."""
    folders: list[Run] = []
    records: list[Run] = []
    for path in paths:
        if path.is_file() and path.suffix in (".yml", ".yaml"):
            records.append(record_of_path(path))
            continue
        if not path.is_dir():
            raise UsageError(f"no run folder {str(path)!r}")
        found = run_folders_under(path)
        if not found:
            raise UsageError(f"{path} is not a run folder (no <TaskId>_<n>/<TaskId>/args.yml in it or below it)")
        folders += [run_of_folder(f) for f in found if str(f.path) not in {r.source for r in folders}]
    tasks = {r.task for r in folders}
    committed = [r for r in committed_records(results) if r.task in tasks] if folders else []
    merged = merge(folders, committed)
    keep = {r.source for r in folders}
    runs = [r for r in merged if any(part in keep for part in r.source.split(" + "))]
    return runs + [r for r in records if r.source not in {x.source for x in runs}]


def label_of(run: Run, fields: Sequence[str]) -> str:
    """``recipe / algo [variant]``, of the fields named."""
    parts = [getattr(run, f) for f in fields if f in ("recipe", "algo")]
    text = " / ".join(parts)
    return f"{text} [{run.variant}]" if "variant" in fields and run.variant else text


def group_runs(runs: Sequence[Run], by: str | None, differing_only: bool) -> dict[str, list[Run]]:
    """Runs in groups, labelled. ``by``: ``algo``, ``recipe``, ``run`` (one per run, labelled by its folder) or
    None (recipe, algorithm and variant). ``differing_only``: label by the fields that differ among the runs
    (``--runs``), all of them otherwise."""
    if by == "run":
        return {_short(r.source): [r] for r in runs}
    fields = [by] if by else ["recipe", "algo", "variant"]
    if differing_only and not by:
        varying = [f for f in fields if len({getattr(r, f) for r in runs}) > 1]
        fields = varying or ["recipe", "algo"]
        if fields == ["variant"]:
            fields = ["recipe", "algo", "variant"]
    groups: dict[str, list[Run]] = {}
    for r in runs:
        groups.setdefault(label_of(r, fields) or r.variant or "(base)", []).append(r)
    return {k: sorted(v, key=lambda r: (r.seed, r.source)) for k, v in groups.items()}


def _short(source: str) -> str:
    """A run's folder (or record) path, as a label."""
    return source.split(" + ")[0]


def order_groups(groups: dict[str, list[Run]], task: str) -> dict[str, list[Run]]:
    """The task's default recipe first, then recipes by name; algorithms in the project's order; variants after
    their base."""
    from tasks.catalogue.configs import ALGOS
    from tasks.catalogue.recipes import default_recipe

    first = default_recipe(task)

    def rank(item: tuple[str, list[Run]]) -> tuple[Any, ...]:
        r = item[1][0]
        algo = ALGOS.index(r.algo) if r.algo in ALGOS else len(ALGOS)
        return (r.recipe != first, r.recipe, algo, r.algo, bool(r.variant), item[0])

    return dict(sorted(groups.items(), key=rank))


# --- numbers -------------------------------------------------------------------------------------------------
def table_metric(runs: Sequence[Run], metric: str | None, task: str | None = None) -> str:
    """``metric``, else ``error`` for a task whose learning row's target is an error (coil-arena's relative force
    error) where a run has one, else the first of score, success, return that a run has a final of."""
    if metric:
        return metric
    if task is not None and _target_kind(task) in ERROR_TARGETS and any("error" in r.final for r in runs):
        return "error"
    return next((m for m in ("score", "success", "return") if any(m in r.final for r in runs)), "score")


def _target_kind(task: str) -> str | None:
    """The target kind of ``task``'s own row in the learning matrix (None where it has none)."""
    from tasks.learning.matrix import load_matrix

    row = load_matrix().get(task)
    return row.kind if row is not None and row.task == task else None


def curve_metric(groups: dict[str, list[Run]], metric: str | None) -> str | None:
    """The figure's y: ``metric`` when a group has its curve, else the first of :data:`METRICS` that the most
    groups have a curve of (None when no run has a curve)."""
    counts = {m: sum(any(m in r.curves for r in rs) for rs in groups.values()) for m in METRICS}
    if metric and counts[metric]:
        return metric
    best = max(counts.values())
    return next(m for m in METRICS if counts[m] == best) if best else None


@dataclass(frozen=True)
class GroupRow:
    """One group's row of the table."""

    label: str
    seeds: list[int]
    finals: list[tuple[float, bool]]
    iqm: tuple[float, float, float] | None
    #: seeds better than the classical controller: above it, or below it for a metric in LOWER_IS_BETTER
    above_classical: int | None
    poi: tuple[float, float, float] | None
    steps: list[int]
    wall_min: float | None


def classical_of(task: str, runs: Sequence[Run], results: Path, metric: str) -> tuple[str, float, str] | None:
    """The classical controller's held-out (name, score, where it is recorded): the records' ``classical_score``
    (normalised score), else ``learning_references.yml``'s entry for the task (its normalised score or success
    rate): the task's own row at its defaults first, then a row whose reference is the task's at its defaults,
    then the task's own row whose reference is another task's or has other env parameters at the task's object
    counts (position-precise's is the PID on position: the same episodes, only the finish bonus differs;
    position-delay's the PID with the delay and the noise its agents are scored with)."""
    if metric == "score":
        for r in runs:
            if r.classical is not None:
                return r.classical[0], r.classical[1], "/".join(Path(r.source.split(" + ")[-1]).parts[-2:])
    path = Path(results) / REFERENCES_FILE
    refs = _read_yaml(path) if path.exists() else {}
    key = {"score": "normalised_score", "success": "success_rate", "error": "final_loss_median"}.get(metric)
    if key is None:
        return None
    matches = []
    for name, ref in refs.items():
        fields = str(name).split("|")
        if len(fields) < 3 or not isinstance(ref, dict) or ref.get(key) is None:
            continue
        try:
            params = json.loads(fields[2])
        except json.JSONDecodeError:
            continue
        own, referred, defaults = fields[0] == task, split_legacy(fields[1])[0] == task, params == {}
        if referred and defaults or own and isinstance(params, dict) and not COUNT_KEYS & set(params):
            matches.append((0 if own and referred and defaults else 1 if referred and defaults else 2,
                            str(ref.get("policy", "classical")), float(ref[key])))
    if not matches:
        return None
    _, policy, value = min(matches, key=lambda m: m[0])
    return policy, value, REFERENCES_FILE


def summarise(groups: dict[str, list[Run]], metric: str, classical: float | None) -> list[GroupRow]:
    """Each group's row: finals of ``metric`` per seed, their IQM and interval
    (:func:`tasks.evaluation.aggregate.iqm_interval`), seeds better than ``classical`` (above it; below it for a
    metric in :data:`LOWER_IS_BETTER`), the probability of improvement over the first group's finals
    (:func:`tasks.evaluation.aggregate.probability_of_improvement`, seeds as runs; on the negated values where
    lower is better, so it is the probability of a lower error)."""
    from tasks.evaluation.aggregate import iqm_interval, probability_of_improvement

    rows, first = [], None
    sign = -1.0 if metric in LOWER_IS_BETTER else 1.0
    for label, runs in groups.items():
        scored = [r for r in runs if metric in r.final]
        finals = [r.final[metric] for r in scored]
        values = [v for v, _ in finals]
        if values and first is None:
            first = values
        walls = [r.wall_s for r in runs if r.wall_s]
        rows.append(GroupRow(
            label, [r.seed for r in scored] + [r.seed for r in runs if metric not in r.final], finals,
            iqm_interval(values) if values else None,
            sum(sign * v > sign * classical for v in values) if values and classical is not None else None,
            probability_of_improvement([sign * v for v in values], [sign * v for v in first])
            if values and first is not None else None,
            sorted({r.steps for r in runs if r.steps}), float(np.mean(walls)) / 60 if walls else None))
    return rows


# --- the figure ----------------------------------------------------------------------------------------------
def mean_curve(curves: Sequence[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                                          np.ndarray]:
    """(x, mean, min, max) over seeds of curves with possibly different evaluation steps: each interpolated onto
    the union of their steps, kept where every curve covers (or, when they do not overlap, where any does)."""
    x = np.unique(np.concatenate([c[0] for c in curves]))
    ys = np.full((len(curves), len(x)), np.nan)
    for i, (t, v) in enumerate(curves):
        inside = (x >= t.min()) & (x <= t.max())
        ys[i, inside] = np.interp(x[inside], t, v)
    every = ~np.isnan(ys).any(axis=0)
    keep = every if every.sum() >= 1 else ~np.isnan(ys).all(axis=0)
    ys = ys[:, keep]
    return x[keep], np.nanmean(ys, axis=0), np.nanmin(ys, axis=0), np.nanmax(ys, axis=0)


def _lines(runs: Iterable[Run], metric: str, classical: tuple[str, float, str] | None, curve: bool
           ) -> list[tuple[str, float]]:
    """The horizontal lines of a panel: the classical controller's and each distinct teacher's score (on the
    curve's episodes for the curve panel where recorded, else held out). Scores only."""
    if metric != "score" and not (metric in ("success", "error") and classical):
        return []
    out: dict[str, float] = {}
    if classical is not None:
        out[f"classical {classical[0]} (held out) {_fmt(classical[1], metric)}"] = classical[1]
    if metric == "score":
        for r in runs:
            teacher, where = (r.curve_teacher, "curve episodes") if curve and r.curve_teacher else (r.teacher,
                                                                                                     "held out")
            if teacher is not None and not (classical and teacher[0] == classical[0] and where == "held out"):
                out[f"teacher {teacher[0]} ({where}) {teacher[1]:.3f}"] = teacher[1]
    return list(out.items())


def plot(task: str, groups: dict[str, list[Run]], rows: Sequence[GroupRow], metric: str, ymetric: str | None,
         classical: tuple[str, float, str] | None, path: Path) -> Path:
    """The figure (see the module docstring), saved to ``path`` (matplotlib, Agg)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [3, 2]})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (label, runs) in enumerate(groups.items()):
        c = colours[k % len(colours)]
        curves = [r.curves[ymetric] for r in runs if ymetric and ymetric in r.curves]
        if curves:
            x, mean, low, high = mean_curve(curves)
            left.plot(x, mean, color=c, marker="o", ms=3, label=f"{label} ({len(curves)} seeds)")
            if len(curves) > 1:
                left.fill_between(x, low, high, color=c, alpha=0.2, lw=0)
    for k, (name, value) in enumerate(_lines((r for rs in groups.values() for r in rs), ymetric or "", classical,
                                             True)):
        left.axhline(value, color="k", ls=("--", ":", "-.")[k % 3], lw=1, label=name)
    left.set_xlabel("env steps")
    left.set_ylabel(f"{METRIC_TEXT.get(ymetric or '', '-')}, periodic evaluation" if ymetric else "no curve recorded")
    left.set_title("mean over seeds, band: min-max over seeds", fontsize=9)
    if left.get_legend_handles_labels()[0]:
        left.legend(fontsize=7)
    _final_panel(right, rows, metric, groups, classical, colours)
    fig.suptitle(f"{task}: {len(groups)} groups, {sum(len(v) for v in groups.values())} runs")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _final_panel(ax: Any, rows: Sequence[GroupRow], metric: str, groups: dict[str, list[Run]],
                 classical: tuple[str, float, str] | None, colours: Sequence[str]) -> None:
    """Each seed's final (dots; hollow: the last periodic evaluation, not held out), the group's IQM and its
    interval, and the classical controller's and teachers' held-out lines."""
    for k, row in enumerate(rows):
        c = colours[k % len(colours)]
        for v, held in row.finals:
            ax.plot(k, v, "o", color=c, mfc=c if held else "none", alpha=0.8)
        if row.iqm is not None:
            point, low, high = row.iqm
            ax.errorbar(k + 0.2, point, yerr=[[point - low], [high - point]], fmt="D", color=c, capsize=4)
    for k, (name, value) in enumerate(_lines((r for rs in groups.values() for r in rs), metric, classical, False)):
        ax.axhline(value, color="k", ls=("--", ":", "-.")[k % 3], lw=1, label=name)
    ax.set_xticks(range(len(rows)), [r.label for r in rows], rotation=20, ha="right", fontsize=7)
    ax.set_ylabel(f"final {METRIC_TEXT[metric]}")
    ax.set_title("final per seed (hollow: last periodic evaluation), IQM with 95 % CI", fontsize=9)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)


# --- the table -----------------------------------------------------------------------------------------------
def _fmt(value: float, metric: str) -> str:
    return f"{value:,.0f}" if metric == "return" else f"{value:.4f}" if metric in ("score", "error") else \
        f"{value:.3f}"


def _interval(triple: tuple[float, float, float] | None, metric: str) -> str:
    if triple is None:
        return "-"
    point, low, high = triple
    return f"{_fmt(point, metric)} [{_fmt(low, metric)}, {_fmt(high, metric)}]"


def render_table(task: str, rows: Sequence[GroupRow], metric: str, classical: tuple[str, float, str] | None,
                 ymetric: str | None, figure: Path) -> str:
    """The markdown page: what the numbers are, then one row per group."""
    ref = next((r.label for r in rows if r.iqm is not None), "-")
    cl = f"classical ({classical[0]})" if classical else "classical"
    better, cmp = ("below", "<") if metric in LOWER_IS_BETTER else ("above", ">")
    head = [f"# {task}: {len(rows)} groups", "",
            f"Final: {HELD_OUT if metric == 'score' else METRIC_TEXT[metric]} as recorded; `*` = the run's last "
            "periodic evaluation (its callback seeds, not held out). IQM with its 95 % stratified bootstrap "
            "interval over seeds (tasks.evaluation.aggregate, 2,000 resamples, seeded). P(> first): the probability of "
            f"improvement over the first group's seeds (**{ref}**), seeds as runs"
            + (" (P(< first) for an error: the probability of a lower one)" if metric in LOWER_IS_BETTER else "")
            + ". Classical: "
            + (f"{classical[0]} {_fmt(classical[1], metric)}, held out, from {classical[2]}." if classical else
               "none recorded.")
            + f" Figure `{figure.name}`: {METRIC_TEXT.get(ymetric or '', 'no curve')}"
            + (", mean over seeds with a min-max band." if ymetric else "."), "",
            f"| group | seeds | env steps | final {METRIC_TEXT[metric]} per seed | IQM [95 % CI] | {cl} | "
            f"seeds {better} classical | P({cmp} {ref}) [95 % CI] | wall per run |",
            "|---|---|---:|---|---|---:|---:|---|---:|"]
    body = []
    for r in rows:
        finals = ", ".join(_fmt(v, metric) + ("" if held else "*") for v, held in r.finals) or "-"
        above = "-" if r.above_classical is None else f"{r.above_classical} of {len(r.finals)}"
        wall = "-" if r.wall_min is None else f"{r.wall_min:.1f} min"
        scored, unscored = r.seeds[:len(r.finals)], r.seeds[len(r.finals):]
        seeds, rest = ", ".join(map(str, scored)), ", ".join(map(str, unscored))
        if unscored:
            seeds = f"{seeds} (+ {rest}: no final)" if scored else f"{rest} (no final)"
        poi = "reference" if r.label == ref else _interval(r.poi, "poi")
        body.append(f"| {r.label} | {seeds} | {', '.join(f'{s:,}' for s in r.steps) or '-'}"
                    f" | {finals} | {_interval(r.iqm, metric)} | "
                    f"{_fmt(classical[1], metric) if classical else '-'} | {above} | {poi} | "
                    f"{wall} |")
    return "\n".join(head + body) + "\n"


# --- across tasks --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Method:
    """One (recipe, algorithm) across tasks: task -> its runs' normalised final scores (by seed)."""

    label: str
    scores: dict[str, list[float]]

    def matrix(self, tasks: Sequence[str]) -> np.ndarray | None:
        """(runs, tasks) of ``tasks`` when every one has the same number of runs, else None."""
        counts = {len(self.scores[t]) for t in tasks}
        return np.array([self.scores[t] for t in tasks]).T if len(counts) == 1 else None

    @property
    def runs(self) -> int:
        return sum(len(v) for v in self.scores.values())


def methods_of(runs: Sequence[Run]) -> list[Method]:
    """Held-out normalised final scores of ``runs`` per (recipe, algorithm) and task (runs without one, and
    runs on pilot seeds, left out)."""
    table: dict[str, dict[str, list[tuple[int, float]]]] = {}
    for r in runs:
        if "score" in r.final and r.final["score"][1] and not is_pilot(r.seed):
            table.setdefault(f"{r.recipe} / {r.algo}", {}).setdefault(r.task, []).append((r.seed, r.final["score"][0]))
    return [Method(label, {t: [v for _, v in sorted(s)] for t, s in sorted(by.items())})
            for label, by in table.items()]


def method_iqm(m: Method) -> tuple[tuple[float, float, float], str]:
    """IQM and interval over all of ``m``'s (run, task) scores: rliable's (runs, tasks) matrix, stratified by
    task, when every task has as many runs; pooled into one column otherwise (said in the note)."""
    from tasks.evaluation.aggregate import iqm_interval

    tasks = sorted(m.scores)
    mat = m.matrix(tasks)
    if mat is not None:
        return iqm_interval(mat), "stratified by task" if len(mat) > 1 else "one run per task: no interval"
    return iqm_interval([v for t in tasks for v in m.scores[t]]), "pooled (runs per task differ)"


def pair_poi(a: Method, b: Method) -> tuple[list[str], tuple[float, float, float] | None, str]:
    """P(a > b) over the tasks both have: rliable's over (runs, tasks) matrices, with its interval, when each
    method has as many runs on every common task; else the mean over tasks of each task's probability (no
    interval)."""
    from tasks.evaluation.aggregate import probability_of_improvement

    common = sorted(set(a.scores) & set(b.scores))
    if not common:
        return common, None, ""
    ma, mb = a.matrix(common), b.matrix(common)
    if ma is not None and mb is not None:
        return common, probability_of_improvement(ma, mb), ""
    point = float(np.mean([probability_of_improvement(a.scores[t], b.scores[t])[0] for t in common]))
    return common, (point, math.nan, math.nan), "mean over tasks, no interval (runs per task differ)"


def comparable(a: str, b: str) -> bool:
    """Whether two ``recipe / algo`` labels differ in one of the two only (a pair the table lists)."""
    (ra, aa), (rb, ab) = a.split(" / ", 1), b.split(" / ", 1)
    return (ra == rb) != (aa == ab)


def render_across(methods: Sequence[Method]) -> str:
    """The across-tasks page: IQM per (recipe, algorithm), then P(A > B) for every two sharing a task."""
    ranked = sorted(((m, *method_iqm(m)) for m in methods), key=lambda x: -x[1][0])
    out = ["# Across tasks: recipes and algorithms (rliable)", "",
           f"Each run's {HELD_OUT}, from the committed records (benchmarks/results/residual_runs, learning_runs); "
           "tasks without a normalised score (position, coil-arena, brownian-coverage), records scored at other "
           "object counts only and runs on pilot seeds (2000 and up) are left out. IQM over (run, task) with its "
           "95 % stratified bootstrap interval (tasks.evaluation.aggregate); the rows cover different tasks, so "
           "compare them through the second table: the probability that a run of A scores above a run of B on "
           "the same task, averaged over the tasks both have, for every two of one recipe (algorithms) or of one "
           "algorithm (recipes).", "",
           "| recipe / algo | tasks | runs | IQM [95 % CI] | note |", "|---|---|---:|---|---|"]
    out += [f"| {m.label} | {', '.join(f'{t} ({len(v)})' for t, v in m.scores.items())} | {m.runs} | "
            f"{_interval(iqm, 'score')} | {note} |" for m, iqm, note in ranked]
    out += ["", "| A | B | common tasks | P(A > B) [95 % CI] | note |", "|---|---|---|---|---|"]
    for (a, *_), (b, *_) in itertools.combinations(ranked, 2):
        if not comparable(a.label, b.label):
            continue
        common, poi, note = pair_poi(a, b)
        if poi is not None:
            text = f"{poi[0]:.3f}" if math.isnan(poi[1]) else _interval(poi, "poi")
            out.append(f"| {a.label} | {b.label} | {', '.join(common)} | {text} | {note} |")
    return "\n".join(out) + "\n"


# --- the command ---------------------------------------------------------------------------------------------
def compare_task(runs: Sequence[Run], task: str, by: str | None, metric: str | None, out: Path,
                 results: Path, differing_only: bool) -> tuple[str, Path, list[GroupRow]]:
    """Group, summarise, plot and render one task's runs; (markdown, figure path, rows). Writes
    ``<out>/compare_<task>.png`` and ``.md``."""
    runs = assign_variants(runs)
    groups = order_groups(group_runs(runs, by, differing_only), task) if by != "run" else \
        group_runs(runs, by, differing_only)
    metric = table_metric(runs, metric, task)
    classical = classical_of(task, runs, results, metric)
    rows = summarise(groups, metric, classical[1] if classical else None)
    ymetric = curve_metric(groups, metric if metric != "success" or any("success" in r.curves for r in runs)
                           else None)
    figure = plot(task, groups, rows, metric, ymetric, classical, Path(out) / f"compare_{task}.png")
    text = render_table(task, rows, metric, classical, ymetric, figure)
    (Path(out) / f"compare_{task}.md").write_text(text)
    return text, figure, rows


def across_tasks(results: Path, out: Path) -> tuple[str, Path]:
    """The across-tasks page from every committed record, written to ``<out>/compare_across_tasks.md``."""
    methods = methods_of(committed_records(results))
    if not methods:
        raise UsageError(f"no committed record with a held-out normalised score under {results}")
    text = render_across(methods)
    path = Path(out) / "compare_across_tasks.md"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return text, path


def _parser() -> Parser:
    p = Parser(prog="compare", description="One task's algorithms, recipes or runs on one figure and table, or "
                                           "rliable's aggregate across tasks.")
    p.add_argument("--task", default=None, help="a task of the catalogue (python -m tasks.cli tasks)")
    p.add_argument("--runs", nargs="+", default=None, metavar="RUN_OR_GLOB",
                   help="run folders, folders holding them, or record files (globs allowed)")
    p.add_argument("--by", choices=BY, default=None, help="group by algorithm, recipe, or one group per run")
    p.add_argument("--metric", choices=sorted(METRICS), default=None,
                   help="the table's final value and the figure's y (default: error where the task's target is an "
                        "error, else score, else success, else return)")
    p.add_argument("--across-tasks", action="store_true", help="rliable's aggregate over every task's records")
    p.add_argument("--out", type=Path, default=OUT_DIR)
    p.add_argument("--log-dir", type=Path, default=LOG_DIR, help="where run folders are looked for (no --runs)")
    p.add_argument("--results", type=Path, default=RESULTS, help="where the committed records are")
    p.add_argument("--records-only", action="store_true",
                   help="the committed records only, no run folder (what a fresh clone shows)")
    return p


def main(argv: list[str] | None = None) -> None:
    args = _parser().parse_args(argv)
    if args.across_tasks:
        if args.task or args.runs:
            raise UsageError("--across-tasks takes every task's records: give it without --task and --runs")
        text, path = across_tasks(args.results, args.out)
        print(text + f"\ntable: {path}")
        return
    if not args.task and not args.runs:
        raise UsageError("give --task TASK (and optionally --runs RUN ...), --runs RUN ..., or --across-tasks")
    if args.records_only and args.runs:
        raise UsageError("--records-only reads no run folder: give it without --runs")
    task, recipe = task_of(args.task) if args.task else (None, None)
    if args.runs:
        runs = runs_of_paths(expand_runs(args.runs), args.results)
        tasks = sorted({r.task for r in runs})
        if task is None and len(tasks) > 1:
            raise UsageError(f"the runs are of {len(tasks)} tasks ({', '.join(tasks)}): compare one task at a time "
                             "(--task TASK)")
        if task is not None:
            runs = [r for r in runs if r.task == task]
            if not runs:
                raise UsageError(f"none of the runs is of {task} (they are of {', '.join(tasks)})")
        task = task or tasks[0]
    else:
        assert task is not None
        runs = runs_of_task(task, None if args.records_only else args.log_dir, args.results, recipe)
        if not runs:
            raise UsageError(f"nothing to compare for {task}: no run folder under {args.log_dir} and no committed "
                             f"record in {args.results} (train one: make train TASK={task})")
    text, figure, _ = compare_task(runs, task, args.by, args.metric, args.out, args.results, bool(args.runs))
    print(text + f"\nfigure: {figure}\ntable: {Path(args.out) / f'compare_{task}.md'}")


if __name__ == "__main__":
    import sys

    from tasks.errors import one_line

    try:
        main()
    except UsageError as exc:
        print(f"compare: error: {one_line(exc)}", file=sys.stderr)
        raise SystemExit(2) from None
