"""The residual benchmark's committed table is what its committed records give (benchmarks/residual.py)."""

from __future__ import annotations

from pathlib import Path

import pytest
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
    # a pilot seed's run: a row of its own, out of the declared seeds' mean and verdict
    rec = yaml.safe_load((tmp_path / "shaping-sac-1.yml").read_text())
    (tmp_path / "shaping-sac-2000.yml").write_text(yaml.safe_dump({**rec, "seed": 2000, "score": 0.5}))
    lines = bench.report().splitlines()
    row = next(line for line in lines if line.startswith("| shaping | sac |"))
    assert "| 0, 1 |" in row and "**0.970**" in row and "met on the mean" in row
    pilot = next(line for line in lines if line.startswith("| shaping | sac (pilot) |"))
    assert "| 2000 |" in pilot and "0.500" in pilot and "pilot seeds: not judged" in pilot


def test_a_run_measured_again_on_more_callback_episodes_is_kept_apart_and_reported_beside_the_first(
        tmp_path: Path, monkeypatch) -> None:  # noqa: ANN001
    """--callback-episodes N (issue 29's no-collapse rule at a finer resolution): the rerun's record and run
    folder sit in callback-N/ of its recipe's, and the recipe's section lists each rerun's held-out score beside
    the first run's with the worst periodic evaluation below the teacher at both resolutions."""
    bench = _bench()
    monkeypatch.setattr(bench, "RECORDS", tmp_path)
    assert bench.record_path("mixing-hier", "ddpg", 1, "residual-mined", 20) == \
        tmp_path / "residual-mined" / "callback-20" / "mixing-hier-ddpg-1.yml"
    assert bench.run_dir("mixing-hier", "ddpg", 1, "residual-mined", 20).parent.name == "callback-20"
    assert bench.record_path("mixing-hier", "ddpg", 1, "residual-mined") == \
        tmp_path / "residual-mined" / "mixing-hier-ddpg-1.yml"
    for callback, scores in ((5, [0.85, 0.78, 0.86]), (20, [0.85, 0.835, 0.86])):
        rec = {"task": "mixing-hier", "algo": "ddpg", "seed": 1, "steps": 60000, "score": 0.852,
               "teacher": "arrangement-planner", "teacher_score": 0.84, "classical": "planner",
               "classical_score": 0.70, "wall_s": 600.0, "callback_episodes": callback,
               "curve": {"timesteps": [5000, 30000, 60000], "mean_return": [-1.0] * 3, "mean_score": scores,
                         "teacher_score": 0.85}}
        if callback == 20:  # four of its episodes kept: the worst evaluation after 10 % (30,000) lost 2, won 1
            rec["curve"]["episode_scores"] = [[0.85] * 4, [0.80, 0.825, 0.865, 0.85], [0.86] * 4]
            rec["curve"]["teacher_episode_scores"] = [0.85] * 4
        path = bench.record_path("mixing-hier", "ddpg", 1, "residual-mined", callback)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(yaml.safe_dump(rec))
    assert [r["callback_episodes"] for r in bench._records("residual-mined")] == [5]
    row = next(line for line in bench.remeasured_section("residual-mined").splitlines()
               if line.startswith("| mixing-hier | ddpg | 1 |"))
    assert row.split(" | ")[3:9] == ["0.8520", "0.8520", "+0.015", "2 / 1", "+0.070", "held"]
    first = bench._records("residual-mined")[0]
    assert bench.worst_churn(first) is None  # kept each evaluation's mean only
    assert bench.remeasured_section("residual") == ""


def test_a_task_with_runs_before_and_after_the_score_curves_keeps_every_run_in_its_figures(
        tmp_path: Path, monkeypatch) -> None:  # noqa: ANN001
    """Runs recorded before the periodic evaluations kept the normalised score stay in the return figure
    (residual_<task>.png); the ones with a score curve are drawn again against the no-collapse band in
    residual_<task>_score.png. A task whose runs all have the score gets the score figure only."""
    bench = _bench()
    monkeypatch.setattr(bench, "RECORDS", tmp_path / "records")
    monkeypatch.setattr(bench, "TABLE", tmp_path / "out" / "residual.md")
    (tmp_path / "records").mkdir()
    (tmp_path / "out").mkdir()
    curve = {"timesteps": [5000, 30000], "mean_return": [-1.0, -0.9]}
    for algo, extra in (("sac", {}), ("tqc", {"mean_score": [0.98, 0.97], "teacher_score": 0.98})):
        rec = {"task": "shaping", "algo": algo, "seed": 0, "steps": 30000, "score": 0.97, "teacher": "gradient",
               "teacher_score": 0.97, "classical": "gradient", "classical_score": 0.97, "wall_s": 60.0,
               "curve": {**curve, **extra}}
        (tmp_path / "records" / f"shaping-{algo}-0.yml").write_text(yaml.safe_dump(rec))
    assert bench.figure("shaping") == tmp_path / "out" / "residual_shaping.png"
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["residual_shaping.png",
                                                                    "residual_shaping_score.png"]
    (tmp_path / "records" / "shaping-sac-0.yml").unlink()
    (tmp_path / "out" / "residual_shaping_score.png").unlink()
    bench.figure("shaping")
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["residual_shaping.png"]


def test_a_rerun_of_a_resumed_first_run_is_reported_as_another_training() -> None:
    bench = _bench()
    first = {"task": "mixing-hier", "algo": "sac", "seed": 1, "score": 0.8634}
    assert bench.reproduced("residual-mined", {"score": 0.8634}, first) == "yes"
    assert bench.reproduced("residual-mined", {"score": 0.87}, first) == "no (the first run was resumed)"
    assert bench.reproduced("residual-mined", {"score": 0.87}, {**first, "algo": "ddpg"}) == "**no**"
    assert bench.reproduced("residual-mined", {"score": 0.87}, None) == "-"
    older = {"task": "shaping", "algo": "sac", "seed": 0, "score": 0.976}  # a record of 3 decimals
    assert bench.reproduced("residual", {"score": 0.9762}, older) == "yes"
    assert bench.reproduced("residual", {"score": 0.9768}, older) == "**no**"
    at_4 = {"task": "shaping-hier-real", "algo": "ddpg", "seed": 2, "score": 0.9972}  # before the key: 4 sub-steps
    assert bench.reproduced("residual", {"score": 0.9978, "coils_substeps": 16}, at_4) == \
        "no (first run at 4 sub-steps, this one at 16)"
    assert bench.reproduced("residual", {"score": 0.9972, "coils_substeps": 4}, at_4) == "yes"
    assert bench.reproduced("residual", {"score": 0.9768, "coils_substeps": 16}, older) == "**no**"  # forces mode


def test_the_wide_comparison_pairs_episodes_and_counts_the_lost_ones() -> None:
    """benchmarks/residual_wide.py: the paired difference and its interval from the per-episode differences, and
    the episodes lost or won by more than the jam gap."""
    import numpy as np

    from benchmarks import residual_wide

    agent, teacher = [0.99, 0.90, 0.995, 0.97], [0.98, 0.99, 0.995, 0.95]
    d = np.array(agent) - np.array(teacher)
    p = residual_wide.paired(agent, teacher)
    assert p["mean"] == pytest.approx(d.mean())
    assert p["half_width"] == pytest.approx(1.96 * d.std(ddof=1) / 2.0)
    assert residual_wide.losses(agent, teacher, 5000) == ([5001], [5003])
    assert residual_wide.paired([0.5], [0.4])["half_width"] == 0.0


def test_the_wide_comparison_refuses_the_held_out_seeds(monkeypatch, capsys) -> None:  # noqa: ANN001
    from benchmarks import residual_wide

    for first, episodes in ((990, 20), (1999, 5), (1500, 2)):
        monkeypatch.setattr("sys.argv", ["residual_wide.py", "--first-seed", str(first), "--episodes", str(episodes)])
        with pytest.raises(SystemExit):
            residual_wide.main()
        assert "held-out seeds 1000-1999" in capsys.readouterr().err
