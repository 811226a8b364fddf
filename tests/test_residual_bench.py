"""The residual benchmark's committed table is what its committed records give (benchmarks/residual.py)."""

from __future__ import annotations

from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


def _bench():  # noqa: ANN202
    from benchmarks import residual

    return residual


def test_the_committed_table_is_what_the_records_give() -> None:
    bench = _bench()
    assert bench.TABLE.read_text() == bench.report(), "run benchmarks/residual.py --report and commit the table"


def test_a_row_lists_every_seed_and_the_target(tmp_path: Path, monkeypatch) -> None:  # noqa: ANN001
    bench = _bench()
    monkeypatch.setattr(bench, "RECORDS", tmp_path)
    for seed, score in ((0, 0.98), (1, 0.96)):
        rec = {"task": "shaping", "algo": "sac", "seed": seed, "steps": 30000, "score": score, "teacher": "gradient",
               "teacher_score": 0.97, "classical": "gradient", "classical_score": 0.97, "wall_s": 60.0,
               "curve": {"timesteps": [5000], "mean_return": [-1.0]}}
        (tmp_path / f"shaping-sac-{seed}.yml").write_text(yaml.safe_dump(rec))
    row = next(line for line in bench.report().splitlines() if line.startswith("| shaping | sac"))
    assert "0.980, 0.960" in row and "above it: 1 of 2" in row and "met on the mean" in row
