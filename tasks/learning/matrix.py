"""The learning benchmark's matrix: rows of (task, recipe, algorithms, seeds, target) read from one data file,
``benchmarks/learning_matrix.yml`` (its header documents every key).

A :class:`Row` is what a row of the report measures; a :class:`Cell` is one training run, (task, recipe,
algorithm, seed): several rows may share a cell (one policy scored at several object counts). Errors in the file
are one :class:`tasks.errors.UsageError` line naming the row and the key.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tasks.errors import UsageError
from tasks.paths import ROOT

MATRIX_FILE = ROOT / "benchmarks" / "learning_matrix.yml"
KINDS = ("success", "force", "score")
ROW_KEYS = {"name", "task", "recipe", "label", "target", "thesis", "algos", "seeds", "eval_params", "n_objects",
            "reference", "variant", "records"}
TARGET_KEYS = {"kind", "threshold", "every_seed", "max_median_error"}
RECORD_SOURCES = ("learning", "residual")


@dataclass(frozen=True)
class Row:
    """One row: ``task`` learned with ``recipe`` by each of ``algos`` over seeds ``0 .. seeds-1``, scored on
    ``eval_params`` (``n_objects`` present) against the target. ``name`` keys its scores in the records and its
    reference in ``learning_references.yml``. Target: ``kind`` ``success`` (success rate >= ``threshold``),
    ``force`` (median relative force error <= ``threshold``) or ``score`` (normalised score >= ``threshold``);
    ``every_seed``: the worst seed decides; ``max_median_error``: also the median final distance (m) at most this.
    ``reference``: (task, env parameters) the classical controller is scored on. ``records``: ``learning`` (this
    benchmark trains and records it) or ``residual`` (``benchmarks/residual.py`` does)."""

    name: str
    task: str
    recipe: str
    label: str
    kind: str
    threshold: float
    thesis: str = "-"
    algos: tuple[str, ...] = ("sac", "ddpg")
    seeds: int = 3
    eval_params: dict[str, Any] = field(default_factory=dict)
    n_objects: int | None = None
    every_seed: bool = False
    max_median_error: float | None = None
    reference: tuple[str, dict[str, Any]] | None = None
    variant: bool = False
    records: str = "learning"

    def target_text(self) -> str:
        if self.kind == "force":
            text = f"median relative force error <= {self.threshold:.0%}"
        elif self.kind == "score":
            text = f"normalised score >= {self.threshold:g}"
        else:
            text = f"success >= {self.threshold:.0%}"
        if self.every_seed:
            text += " over every seed"
        if self.max_median_error is not None:
            text += f", median final error <= {self.max_median_error * 1e3:g} mm"
        return text

    def cells(self, algos: list[str] | None = None, seeds: int | None = None) -> list[Cell]:
        """The row's cells (of ``algos`` and ``seeds`` where given), seed-major."""
        return [Cell(self.task, self.recipe, algo, seed) for seed in range(self.seeds if seeds is None else seeds)
                for algo in self.algos if algos is None or algo in algos]


@dataclass(frozen=True, order=True)
class Cell:
    """One training run of the matrix."""

    task: str
    recipe: str
    algo: str
    seed: int

    @property
    def key(self) -> str:
        """``task|recipe|algo|seed``: its job's key in the scheduler's queue."""
        return f"{self.task}|{self.recipe}|{self.algo}|{self.seed}"

    @classmethod
    def from_key(cls, key: str) -> Cell:
        task, recipe, algo, seed = key.split("|")
        return cls(task, recipe, algo, int(seed))

    def __str__(self) -> str:
        return f"{self.task} {self.recipe} {self.algo} seed {self.seed}"


def _check(where: str, ok: bool, what: str) -> None:
    if not ok:
        raise UsageError(f"{where}: {what}")


def _row(data: Any, defaults: dict[str, Any], where: str) -> Row:
    from tasks.catalogue.configs import ALGOS

    _check(where, isinstance(data, dict), "a row is a mapping")
    unknown = sorted(set(data) - ROW_KEYS)
    _check(where, not unknown, f"unknown key(s) {unknown}; valid: {sorted(ROW_KEYS)}")
    for key in ("name", "task", "recipe", "label", "target"):
        _check(where, key in data, f"missing {key!r}")
    where = f"{where} ({data['name']})"
    target = data["target"]
    _check(where, isinstance(target, dict) and not set(target) - TARGET_KEYS and target.get("kind") in KINDS
           and isinstance(target.get("threshold"), int | float), f"target must be {{kind: {'|'.join(KINDS)}, "
           "threshold: number[, every_seed, max_median_error]}")
    algos = data.get("algos", defaults.get("algos", ["sac", "ddpg"]))
    _check(where, isinstance(algos, list) and algos and all(a in ALGOS for a in algos),
           f"algos must be a list of {', '.join(ALGOS)}")
    seeds = data.get("seeds", defaults.get("seeds", 3))
    _check(where, isinstance(seeds, int) and not isinstance(seeds, bool) and seeds >= 1, "seeds must be >= 1")
    _check(where, data.get("records", "learning") in RECORD_SOURCES,
           f"records must be one of {', '.join(RECORD_SOURCES)}")
    ref = data.get("reference")
    _check(where, ref is None or (isinstance(ref, dict) and isinstance(ref.get("task"), str)),
           "reference must be {task: ..., params: {...}}")
    return Row(name=str(data["name"]), task=str(data["task"]), recipe=str(data["recipe"]), label=str(data["label"]),
               kind=target["kind"], threshold=float(target["threshold"]), thesis=str(data.get("thesis", "-")),
               algos=tuple(algos), seeds=seeds, eval_params=dict(data.get("eval_params") or {}),
               n_objects=data.get("n_objects"), every_seed=bool(target.get("every_seed", False)),
               max_median_error=target.get("max_median_error"),
               reference=(ref["task"], dict(ref.get("params") or {})) if ref else None,
               variant=bool(data.get("variant", False)), records=str(data.get("records", "learning")))


def load_matrix(path: Path = MATRIX_FILE, check_catalogue: bool = True) -> dict[str, Row]:
    """The rows of the matrix file by name, checked: keys, targets, algorithms, unique names and (with
    ``check_catalogue``) every task and recipe in the catalogues."""
    from tasks.yaml_io import load_file

    try:
        data = load_file(path)
    except FileNotFoundError:
        raise UsageError(f"no learning matrix {path}") from None
    _check(str(path), isinstance(data, dict) and isinstance(data.get("rows"), list),
           "the matrix is a mapping with a list of rows")
    defaults = data.get("defaults") or {}
    rows: dict[str, Row] = {}
    for k, item in enumerate(data["rows"]):
        row = _row(item, defaults, f"{path}: row {k + 1}")
        _check(f"{path}: row {k + 1}", row.name not in rows, f"name {row.name!r} is given twice")
        rows[row.name] = row
    if check_catalogue:
        from tasks.catalogue.recipes import RECIPES
        from tasks.catalogue.tasks import TASKS

        for row in rows.values():
            _check(f"{path}: {row.name}", row.task in TASKS, f"unknown task {row.task!r}")
            _check(f"{path}: {row.name}", row.recipe in RECIPES, f"unknown recipe {row.recipe!r}")
    return rows


def cells_of(rows: list[Row], algos: list[str] | None = None, seeds: int | None = None) -> list[Cell]:
    """The cells the rows need, seed-major (every row's seed 0 first, so that agents ship early), once each;
    rows whose records come from elsewhere (``records: residual``) are left out."""
    out: dict[Cell, None] = {}
    n = max([seeds or r.seeds for r in rows], default=0)
    for seed in range(n):
        for row in rows:
            if row.records != "learning" or seed >= (seeds or row.seeds):
                continue
            for algo in row.algos:
                if algos is None or algo in algos:
                    out.setdefault(Cell(row.task, row.recipe, algo, seed), None)
    return list(out)
