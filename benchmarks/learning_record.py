"""The learning benchmark's record: one small committed file per finished run, so that the table survives its run
folders.

The run folders (``logs/learning/``) hold models, replay buffers and checkpoints: far too large to commit, and
gone on a fresh clone. Before this record the table was rebuilt from them alone, so the first ``make learn`` on a
fresh clone rewrote ``learning.md`` with every earlier row "not started". Now each finished and scored run leaves
``benchmarks/results/learning_runs/<task>/<algo>/seed_<k>.yml``: its harness scores per setting (held-out seeds),
wall time, wall time to the target, env steps, policy label and its reward curve (running mean, at most
:data:`CURVE_POINTS` points). The report reads a run folder where there is one (and records it), and the record
where there is none; the scheduler skips a recorded run (delete its record file to train it again).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tasks.run_folder import atomic_write_text

RECORD_DIR = "learning_runs"
REFERENCES_FILE = "learning_references.yml"
CURVE_POINTS = 200  # points kept of a run's reward curve: the figure's band resamples onto 100


def record_path(results: Path, task: str, algo: str, seed: int) -> Path:
    return Path(results) / RECORD_DIR / task / algo / f"seed_{seed}.yml"


def read_record(results: Path, task: str, algo: str, seed: int) -> dict[str, Any] | None:
    """The record of (task, algo, seed), or None when there is none (or it does not parse as a mapping)."""
    return _read_mapping(record_path(results, task, algo, seed))


def is_complete(record: dict[str, Any] | None) -> bool:
    """Whether a record holds a final model of the steps its run was started for."""
    return bool(record) and int(record["steps"]) >= int(record["total"])


def write_record(results: Path, task: str, algo: str, seed: int, fields: dict[str, Any],
                 scores: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """Write (atomically) the record of a run: ``fields`` replace the old ones, ``scores`` (setting name ->
    score) are merged into the old scores of the same final model (a record of other steps is replaced)."""
    old = read_record(results, task, algo, seed) or {}
    kept = old.get("scores", {}) if old.get("steps") == fields.get("steps") else {}
    record = {"task": task, "algo": algo, "seed": seed, **fields, "scores": {**kept, **scores}}
    _write_mapping(record_path(results, task, algo, seed), record, default_flow_style=None)
    return record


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
    return _read_mapping(Path(results) / REFERENCES_FILE) or {}


def write_references(results: Path, references: dict[str, Any]) -> None:
    _write_mapping(Path(results) / REFERENCES_FILE, references)


def _read_mapping(path: Path) -> dict[str, Any] | None:
    """The YAML mapping in ``path``; None when there is no file or it holds no mapping."""
    data = yaml.safe_load(path.read_text()) if path.exists() else None
    return data if isinstance(data, dict) else None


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
