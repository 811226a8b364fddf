"""The learning benchmark's record: one small committed file per finished run (a cell of the matrix: task, recipe,
algorithm, seed), so that the report survives its run folders.

The run folders (``logs/learning/``) hold models, replay buffers and checkpoints: far too large to commit, and
gone on a fresh clone. Before this record the table was rebuilt from them alone, so the first ``make learn`` on a
fresh clone rewrote ``learning.md`` with every earlier row "not started". Now each finished and scored run leaves
``benchmarks/results/learning_runs/<task>/<recipe>/<algo>/seed_<k>.yml``: its harness scores per row (held-out
seeds), wall time, wall time to the target, env steps, policy label and its reward curve (running mean, at most
:data:`CURVE_POINTS` points). The report reads a run folder where there is one (and records it), and the record
where there is none; the scheduler skips a recorded run (delete its record file to train it again).

A record holds the ``budget`` (env steps) its run was trained to, and counts as a setting's result only where
that is the setting's budget (:func:`is_complete`); records without the field (written before it) have their
``total`` as budget. Every record is checked as it is read (:func:`check_record`): an empty, truncated or
non-YAML file, or a field of the wrong type, is a :class:`RecordError` naming the file, never a traceback or a
silent "not started".
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tasks.training.run_folder import atomic_write_text
from tasks.yaml_io import safe_load

RECORD_DIR = "learning_runs"
REFERENCES_FILE = "learning_references.yml"
CURVE_POINTS = 200  # points kept of a run's reward curve: the figure's band resamples onto 100


def record_path(results: Path, task: str, recipe: str, algo: str, seed: int) -> Path:
    """``<results>/learning_runs/<task>/<recipe>/<algo>/seed_<seed>.yml``."""
    return Path(results) / RECORD_DIR / task / recipe / algo / f"seed_{seed}.yml"


class RecordError(ValueError):
    """A record (or the references file) that cannot be used: one line naming the file and what is wrong."""


def read_record(results: Path, task: str, recipe: str, algo: str, seed: int) -> dict[str, Any] | None:
    """The record of (task, recipe, algo, seed), checked (:func:`check_record`); None when there is no file,
    :class:`RecordError` when there is one that is not a valid record (an empty file included)."""
    path = record_path(results, task, recipe, algo, seed)
    return None if not path.exists() else check_record(_read_mapping(path), path)


def budget_of(record: dict[str, Any]) -> int:
    """The env steps the record's run was trained to (``total`` for records written before ``budget``)."""
    return int(record.get("budget", record["total"]))


def is_complete(record: dict[str, Any] | None, budget: int | None = None) -> bool:
    """Whether a record holds a final model of the steps its run was trained for, and (``budget`` given) whether
    that is ``budget``: a run trained to another budget is not that budget's result."""
    if not record or int(record["steps"]) < int(record["total"]):
        return False
    return budget is None or budget_of(record) == int(budget)


def _count(value: Any, minimum: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= minimum


def _number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _number_or_none(value: Any) -> bool:
    return value is None or _number(value)


SCORE_NUMBERS = ("success_rate", "final_loss", "final_loss_median", "normalised_score", "to_target_s")


def _problem(record: dict[str, Any]) -> str | None:
    """What is wrong with a parsed record (None when nothing is)."""
    for key in ("steps", "total", "scores"):
        if key not in record:
            return f"missing {key!r}"
    for key, minimum in (("steps", 1), ("total", 1), ("budget", 1), ("demo_steps", 0)):
        if key in record and not _count(record[key], minimum):
            return f"{key} must be an integer >= {minimum} (got {record[key]!r})"
    if not _number_or_none(record.get("wall_s")):
        return f"wall_s must be a number (got {record['wall_s']!r})"
    if not isinstance(record.get("policy", ""), str):
        return f"policy must be a text (got {record['policy']!r})"
    scores = record.get("scores")
    if not isinstance(scores, dict) or not all(isinstance(v, dict) for v in scores.values()):
        return f"scores must map setting names to scores (got {scores!r})"[:200]
    for name, score in scores.items():
        bad = [k for k in SCORE_NUMBERS if not _number_or_none(score.get(k))]
        if bad or not _count(score.get("steps"), 1):
            return f"the score of {name} has a bad {bad[0] if bad else 'steps'} value"
    curve = record.get("curve")
    if curve is not None:
        if not isinstance(curve, dict) or not all(isinstance(curve.get(k), list) for k in ("steps", "reward")) \
                or len(curve["steps"]) != len(curve["reward"]) \
                or not all(_number(v) for v in curve["steps"] + curve["reward"]):
            return "curve must hold lists steps and reward of numbers, of one length"
    return None


def check_record(record: Any, path: Path) -> dict[str, Any]:
    """``record`` when it is a valid record, else :class:`RecordError` naming ``path``."""
    problem = _problem(record) if isinstance(record, dict) else (
        "the file is empty" if record is None else f"not a mapping (a {type(record).__name__})")
    if problem:
        raise RecordError(f"{path}: corrupt learning record: {problem} (restore it with git, or delete it to "
                          "train the run again)")
    return record


def write_record(results: Path, task: str, recipe: str, algo: str, seed: int, fields: dict[str, Any],
                 scores: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """Write (atomically) the record of a run: ``fields`` replace the old ones, ``scores`` (setting name ->
    score) are merged into the old scores of the same final model (a record of other steps, or a corrupt one,
    is replaced)."""
    try:
        old = read_record(results, task, recipe, algo, seed) or {}
    except RecordError:
        old = {}
    kept = old.get("scores", {}) if old.get("steps") == fields.get("steps") else {}
    record = {"task": task, "recipe": recipe, "algo": algo, "seed": seed, **fields, "scores": {**kept, **scores}}
    write_record_text(results, task, recipe, algo, seed, record_text(record))
    return record


def record_text(record: dict[str, Any]) -> str:
    """A record as the YAML text its file holds (what a remote worker stores in the job queue, too)."""
    return yaml.safe_dump(_plain(record), sort_keys=False, width=120, default_flow_style=None)


def write_record_text(results: Path, task: str, recipe: str, algo: str, seed: int, text: str) -> Path:
    """Write (atomically) a record's YAML ``text``, checked first (:class:`RecordError` when it is not one)."""
    path = record_path(results, task, recipe, algo, seed)
    check_record(_parse(text, path), path)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, text)
    return path


def thin_curve(steps: np.ndarray, reward: np.ndarray, points: int = CURVE_POINTS) -> dict[str, list[float]]:
    """A reward curve cut to at most ``points`` points, evenly spaced in episodes, the last one kept."""
    steps, reward = np.asarray(steps, dtype=float), np.asarray(reward, dtype=float)
    if len(steps) > points:
        keep = np.unique(np.linspace(0, len(steps) - 1, points).round().astype(int))
        steps, reward = steps[keep], reward[keep]
    return {"steps": [int(s) for s in steps], "reward": [round(float(r), 6) for r in reward]}


def curve_of(record: dict[str, Any]) -> tuple[np.ndarray, np.ndarray] | None:
    """(env steps, running mean reward) of a record's curve; None when it has none (imported from a table)."""
    curve = record.get("curve")
    if curve is None:
        return None
    return np.asarray(curve["steps"], dtype=float), np.asarray(curve["reward"], dtype=float)


def read_references(results: Path) -> dict[str, Any]:
    """The classical references ({} when there is no file); :class:`RecordError` when the file is not a
    mapping."""
    path = Path(results) / REFERENCES_FILE
    if not path.exists():
        return {}
    data = _read_mapping(path)
    if not isinstance(data, dict) or not all(isinstance(v, dict) for v in data.values()):
        raise RecordError(f"{path}: corrupt references file: not a mapping of keys to scores (restore it with git, "
                          "or delete it to score the classical controllers again)")
    return data


def write_references(results: Path, references: dict[str, Any]) -> None:
    _write_mapping(Path(results) / REFERENCES_FILE, references)


def _read_mapping(path: Path) -> Any:
    """The YAML in ``path`` (:mod:`tasks.yaml_io`); :class:`RecordError` naming it when it is not YAML."""
    try:
        return _parse(path.read_text(), path)
    except UnicodeDecodeError as exc:
        raise RecordError(f"{path}: not valid YAML ({exc}) (restore it with git, or delete it)") from None


def _parse(text: str, path: Path) -> Any:
    try:
        return safe_load(text)
    except yaml.YAMLError as exc:
        raise RecordError(f"{path}: not valid YAML ({' '.join(str(exc).split())[:160]}) (restore it with git, or "
                          "delete it)") from None


def _write_mapping(path: Path, data: dict[str, Any], **dump: Any) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, yaml.safe_dump(_plain(data), sort_keys=False, width=120, **dump))


def _plain(value: Any) -> Any:
    """numpy scalars and tuples as the YAML-safe Python values they are."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def score_time_to_target(record: dict[str, Any], threshold: float) -> float | None:
    """Wall time (s) at the first periodic evaluation of ``record``'s ``score_curve`` whose mean normalised score
    is at least ``threshold``, the run's wall time taken as linear in its env steps; None when the record has no
    score curve or the curve never reaches it."""
    curve = record.get("score_curve")
    if not curve:
        return None
    steps, score = np.asarray(curve["steps"], dtype=float), np.asarray(curve["score"], dtype=float)
    hits = np.flatnonzero(score >= threshold - 1e-9)
    if not hits.size or not record.get("total"):
        return None
    return float(record["wall_s"]) * float(steps[hits[0]]) / float(record["total"])


# --- residual RL's records (benchmarks/residual.py), read as they are -----------------------------------------
RESIDUAL_DIR = "residual_runs"


def residual_path(results: Path, task: str, algo: str, seed: int, recipe: str = "residual") -> Path:
    """``<results>/residual_runs/<task>-<algo>-<seed>.yml``: where ``benchmarks/residual.py`` records a run of the
    residual recipe (another recipe's, such as ``residual-mined``: in ``residual_runs/<recipe>/``)."""
    folder = Path(results) / RESIDUAL_DIR
    return (folder if recipe == "residual" else folder / recipe) / f"{task}-{algo}-{seed}.yml"


def read_residual(results: Path, task: str, algo: str, seed: int, key: str,
                  recipe: str = "residual") -> dict[str, Any] | None:
    """A residual run's record (``benchmarks/residual.py``'s format) as a learning record whose one score is
    ``key``'s (a normalised score on its held-out episodes); its curve is the periodic evaluations' mean return,
    and ``score_curve`` their mean normalised score (the callback's scored episodes; None for runs recorded before
    the callback kept it), which :func:`score_time_to_target` reads. None when there is none; :class:`RecordError`
    when it does not read or lacks a field."""
    path = residual_path(results, task, algo, seed, recipe)
    if not path.exists():
        return None
    raw = _read_mapping(path)
    try:
        episodes_text = str(raw["episodes"])  # "20 (seeds 1000-1019)"
        episodes = int(episodes_text.split()[0])
        first_seed = int(episodes_text.split("seeds ")[1].split("-")[0]) if "seeds " in episodes_text else 1000
        steps, score = int(raw["steps"]), float(raw["score"])
        curve = raw.get("curve") or {}
        record = {"task": task, "recipe": recipe, "algo": algo, "seed": seed, "steps": steps, "total": steps,
                  "budget": steps, "demo_steps": 0, "policy": f"residual on {raw.get('teacher', '?')}",
                  "wall_s": float(raw["wall_s"]), "source": str(path.relative_to(Path(results).parent.parent))
                  if Path(results).parent.parent in path.parents else str(path),
                  "curve": {"steps": [int(s) for s in curve["timesteps"]],
                            "reward": [float(r) for r in curve["mean_return"]]} if curve else None,
                  "curve_kind": "evaluation mean return",
                  "score_curve": {"steps": [int(s) for s in curve["timesteps"]],
                                  "score": [float(x) for x in curve["mean_score"]]} if "mean_score" in curve else None,
                  "teacher": {"policy": str(raw.get("teacher", "?")), "normalised_score": raw.get("teacher_score")},
                  "scores": {key: {"setting": key, "steps": steps, "episodes": episodes, "first_seed": first_seed,
                                   "params": {}, "n_objects": None, "success_rate": None, "final_loss": None,
                                   "final_loss_median": None, "normalised_score": score, "to_target_s": None}}}
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise RecordError(f"{path}: not a residual record ({type(exc).__name__}: {exc})") from None
    return check_record(record, path)
