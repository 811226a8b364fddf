"""The classical reference of each row: its task's default controller (PID, allocator, gradient flow) scored by
the harness on the row's held-out episodes, cached in ``benchmarks/results/learning_references.yml`` under
``<row name>|<task>|<params JSON>|<episodes>|<first seed>``. A residual row's reference is the teacher its
records name, with the score they hold (same episodes), so nothing is evaluated for it. Rows of one task at the
same settings (a recipe's variants) have the same reference: it is evaluated once and copied under each row's
key (the harness is deterministic: the same controller on the same episodes)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from tasks.learning.matrix import Row
from tasks.learning.records import read_references, read_residual, write_references


def reference_key(row: Row, episodes: int, first_seed: int) -> str:
    task, params = row.reference or (row.task, row.eval_params)
    return f"{row.name}|{task}|{json.dumps(params, sort_keys=True)}|{episodes}|{first_seed}"


def _residual_reference(row: Row, results: Path) -> dict[str, Any] | None:
    for algo in row.algos:
        for seed in range(row.seeds):
            record = read_residual(results, row.task, algo, seed, row.name, row.recipe)
            if record is not None and record["teacher"].get("normalised_score") is not None:
                return {"policy": record["teacher"]["policy"], "success_rate": None, "final_loss_median": None,
                        "normalised_score": float(record["teacher"]["normalised_score"]),
                        "source": "the residual records' teacher score"}
    return None


def reference(row: Row, results: Path, episodes: int, first_seed: int) -> dict[str, Any] | None:
    """The row's classical reference (scored and cached when missing; None for a residual row with no record
    yet)."""
    cache = read_references(results)
    key = reference_key(row, episodes, first_seed)
    if key in cache:
        return cache[key]
    if row.records == "residual":
        return _residual_reference(row, results)
    settings = key.split("|", 1)[1]
    same = next((v for k, v in cache.items() if k.split("|", 1)[1] == settings), None)
    if same is not None:
        cache[key] = dict(same)
        write_references(results, cache)
        return cache[key]
    from tasks.evaluation.evaluate import evaluate

    task, params = row.reference or (row.task, row.eval_params)
    s = evaluate(task, seeds=range(first_seed, first_seed + episodes), **params)
    finals = [float(e["final_loss"]) for e in s["episodes_detail"]]
    cache[key] = {"policy": s["policy"], "success_rate": float(s["success_rate"]),
                  "final_loss_median": float(np.median(finals)),
                  "normalised_score": float(s["normalised_score"]) if "normalised_score" in s else None}
    write_references(results, cache)
    return cache[key]
