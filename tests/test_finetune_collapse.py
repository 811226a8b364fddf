"""The fine-tuning-collapse ablation (benchmarks/finetune_collapse.py) on a smoke budget: each variant's
hyperparameters reach the run, the record scores it beside the unchanged transfer, and the table is written."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("stable_baselines3")

from benchmarks import finetune_collapse as fc  # noqa: E402
from tasks.errors import UsageError  # noqa: E402
from tasks.training.run_folder import RunFolder  # noqa: E402


def test_a_variant_is_trained_scored_and_tabled(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(fc, "STEPS", 40)
    monkeypatch.setattr(fc, "EVAL_FREQ", 20)
    monkeypatch.setattr(fc, "EVAL_EPISODES", 1)
    monkeypatch.setattr(fc, "PILOT_EPISODES", 1)
    monkeypatch.setattr(fc, "LOG_DIR", tmp_path / "logs")
    monkeypatch.setattr(fc, "RECORDS", tmp_path / "records")
    monkeypatch.setitem(fc.VARIANTS, "ent-0.01", {"ent_coef": "auto_0.01", "learning_starts": 10,
                                                  "actor_warmup": 10, "batch_size": 8})
    record = fc.run_variant("ent-0.01", 2000)
    run = RunFolder.find(tmp_path / "logs" / "ent-0.01-2000", "sac", fc.TASK)[-1]
    assert run.read_timing()["num_timesteps"] >= 40
    assert 0.0 < record["final_ent_coef"] < 0.02  # started at 0.01, not at the agent's 0.0506
    assert 0.0 <= record["transfer_score"] <= 1.0 and len(record["curve"]["mean_score"]) == 2
    assert fc.run_variant("ent-0.01", 2000) == record  # recorded: skipped
    table = fc.report()
    assert "| ent-0.01 | ent_coef=auto_0.01" in table and f"| {record['score']:.3f} |" in table


def test_held_out_seeds_are_refused() -> None:
    with pytest.raises(UsageError, match="pilot seeds"):
        fc.run_variant("recipe", 1000)
