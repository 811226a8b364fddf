"""``compare`` (tasks/evaluation/compare.py): small fake run folders and records, no training; one smoke test on the
committed residual records of shaping."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from tasks.errors import UsageError
from tasks.evaluation import compare
from tasks.evaluation.aggregate import iqm_interval, probability_of_improvement
from tasks.training.run_folder import RunFolder

ROOT = Path(__file__).resolve().parent.parent
CONFIG = {"learning_rate": 0.0003, "policy_kwargs": {"net_arch": [64, 64]}, "n_timesteps": 30000.0}


def make_run(root: Path, task: str, algo: str, seed: int, recipe: str | None, returns: list[float],
             scores: list[float] | None = None, config: dict | None = None, wall_s: float = 120.0) -> Path:
    """A run folder ``root/<algo>/<TaskId>_1`` with args.yml, config.yml, evaluations.npz (5 episodes per
    evaluation, every 1,000 steps) and timing.yml."""
    name = RunFolder.name_for(task)
    path = root / algo / f"{name}_1"
    (path / name).mkdir(parents=True)
    args = {"task": task, "algo": algo, "seed": seed, "steps": 1000 * len(returns)}
    if recipe is not None:
        args["recipe"] = recipe
    (path / name / "args.yml").write_text(yaml.safe_dump(args))
    (path / name / "config.yml").write_text(yaml.safe_dump({f"MagManTask/{task}-v0": config or CONFIG}))
    t = 1000 * np.arange(1, len(returns) + 1)
    arrays = {"timesteps": t, "results": np.repeat(np.asarray(returns, float)[:, None], 5, axis=1),
              "ep_lengths": np.full((len(t), 5), 100)}
    if scores is not None:
        arrays["scores"] = np.repeat(np.asarray(scores, float)[:, None], 5, axis=1)
    np.savez(path / "evaluations.npz", **arrays)
    (path / "timing.yml").write_text(yaml.safe_dump({"num_timesteps": int(t[-1]), "wall_s": wall_s,
                                                     "segments": []}))
    return path


def residual_record(results: Path, task: str, algo: str, seed: int, score: float, returns: list[float],
                    classical: float = 0.9) -> Path:
    path = results / "residual_runs" / f"{task}-{algo}-{seed}.yml"
    path.parent.mkdir(parents=True, exist_ok=True)
    t = [1000 * (k + 1) for k in range(len(returns))]
    path.write_text(yaml.safe_dump({
        "task": task, "algo": algo, "seed": seed, "recipe": "residual", "steps": t[-1], "wall_s": 600.0,
        "score": score, "teacher": "arrangement", "teacher_score": 0.95, "classical": "gradient",
        "classical_score": classical, "episode_scores": [score] * 4,
        "curve": {"timesteps": t, "mean_return": returns}}, sort_keys=False))
    return path


def learning_record(path: Path, task: str, scores: dict[str, dict]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump({"task": task, "algo": path.parent.name, "seed": int(path.stem[5:]),
                                    "steps": 1000, "total": 1000, "wall_s": 300.0, "curve": None,
                                    "scores": scores}))
    return path


def setting(score: float | None, success: float | None = 1.0, **extra: object) -> dict:
    return {"steps": 1000, "episodes": 20, "first_seed": 1000, "params": {}, "success_rate": success,
            "normalised_score": score, **extra}


def run_main(*argv: str | Path) -> None:
    compare.main([str(a) for a in argv])


@pytest.fixture
def dirs(tmp_path: Path) -> tuple[Path, Path, Path]:
    logs, results, out = tmp_path / "logs", tmp_path / "results", tmp_path / "out"
    logs.mkdir()
    results.mkdir()
    return logs, results, out


# --- one task ------------------------------------------------------------------------------------------------
SAC_FINALS = [0.50, 0.61, 0.70, 0.95]
DDPG_FINALS = [0.55, 0.80, 0.81]


def two_algos(logs: Path) -> None:
    for seed, final in enumerate(SAC_FINALS):
        make_run(logs / f"s{seed}", "shaping", "sac", seed, "residual", [-10.0, -8.0 + seed], [0.3, final])
    for seed, final in enumerate(DDPG_FINALS):
        make_run(logs / f"d{seed}", "shaping", "ddpg", seed, "residual", [-9.0, -7.0], [0.4, final])


def test_figure_and_table_and_their_iqm_from_run_folders(dirs):
    logs, results, out = dirs
    two_algos(logs)
    runs = compare.runs_of_task("shaping", logs, results)
    _, figure, rows = compare.compare_task(runs, "shaping", None, None, out, results, False)
    assert figure == out / "compare_shaping.png"
    assert figure.stat().st_size > 10_000 and figure.read_bytes()[:4] == b"\x89PNG"
    text = (out / "compare_shaping.md").read_text()
    by = {r.label: r for r in rows}
    assert list(by) == ["residual / sac", "residual / ddpg"]  # the default recipe, algorithms in ALGOS order
    for label, finals in (("residual / sac", SAC_FINALS), ("residual / ddpg", DDPG_FINALS)):
        point, low, high = iqm_interval(finals)
        assert by[label].iqm == pytest.approx((point, low, high), abs=1e-12)
        row = next(line for line in text.splitlines() if line.startswith(f"| {label} |"))
        assert f"| {point:.4f} [{low:.4f}, {high:.4f}] |" in row
        assert ", ".join(f"{v:.4f}*" for v in finals) in row  # last periodic evaluations, not held out
    assert by["residual / sac"].seeds == [0, 1, 2, 3] and by["residual / sac"].wall_min == pytest.approx(2.0)
    # P(ddpg > sac) over the seeds, sac (the first group) the reference
    poi = probability_of_improvement(DDPG_FINALS, SAC_FINALS)
    assert f"{poi[0]:.3f} [{poi[1]:.3f}, {poi[2]:.3f}]" in text and "| reference |" in text


def test_a_record_and_its_folder_are_one_run_and_a_pilot_is_its_own_group(dirs):
    logs, results, out = dirs
    returns = [-10.0, -9.5]
    make_run(logs / "residual" / "shaping-sac-0", "shaping", "sac", 0, "residual", returns)
    residual_record(results, "shaping", "sac", 0, 0.97, returns, classical=0.93)
    residual_record(results, "shaping", "sac", 1, 0.99, [-11.0, -9.0], classical=0.93)
    pilot = dict(CONFIG, learning_rate=0.001)
    make_run(logs / "pilot", "shaping", "sac", 0, "residual", [-12.0, -20.0], config=pilot)  # same key, other run
    runs = compare.assign_variants(compare.runs_of_task("shaping", logs, results))
    assert len(runs) == 3
    merged = next(r for r in runs if " + " in r.source)
    assert merged.final["score"] == (0.97, True) and merged.config is not None
    groups = compare.group_runs(runs, None, False)
    assert sorted(groups) == ["residual / sac", "residual / sac [learning_rate=0.001]"]
    assert [r.seed for r in groups["residual / sac"]] == [0, 1]
    text, _, rows = compare.compare_task(runs, "shaping", None, None, out, results, False)
    assert rows[0].label == "residual / sac" and rows[0].iqm == iqm_interval([0.97, 0.99])
    assert rows[0].above_classical == 2 and "gradient 0.9300, held out" in text
    assert "0 (no final)" in text  # the pilot: no held-out score, its return is not a score


def test_a_pilot_seeds_record_is_a_group_of_its_own(dirs):
    """Same recipe and hyperparameters, seed 2000: not one of the declared seeds' runs."""
    logs, results, out = dirs
    for seed, score in ((0, 0.97), (1, 0.99), (2000, 0.5)):
        residual_record(results, "shaping", "sac", seed, score, [-10.0, -9.0])
    runs = compare.assign_variants(compare.runs_of_task("shaping", logs, results))
    groups = compare.group_runs(runs, None, False)
    assert sorted(groups) == ["residual / sac", "residual / sac [pilot seed]"]
    assert [r.seed for r in groups["residual / sac"]] == [0, 1]
    _, _, rows = compare.compare_task(runs, "shaping", None, None, out, results, False)
    assert rows[0].label == "residual / sac" and rows[0].iqm == iqm_interval([0.97, 0.99])
    (method,) = compare.methods_of(compare.committed_records(results))
    assert method.scores == {"shaping": [0.97, 0.99]}  # across tasks: the declared seeds only


def test_runs_are_grouped_by_what_differs(dirs):
    logs, results, out = dirs
    for seed in range(2):
        make_run(logs / "a" / f"r{seed}", "shaping", "sac", seed, "residual", [-10.0, -9.0], [0.5, 0.8 + seed / 10])
        make_run(logs / "b" / f"r{seed}", "shaping", "sac", seed, "scratch", [-20.0, -19.0], [0.1, 0.3 + seed / 10])
    runs = compare.runs_of_paths(compare.expand_runs([str(logs / "*" / "r*")]), results)
    assert len(runs) == 4
    assert sorted(compare.group_runs(runs, None, True)) == ["residual", "scratch"]  # the algorithm is the same
    assert list(compare.group_runs(runs, "algo", True)) == ["sac"]
    assert len(compare.group_runs(runs, "run", True)) == 4
    run_main("--runs", logs / "a" / "r0", logs / "b", "--by", "recipe", "--results", results, "--out", out)
    text = (out / "compare_shaping.md").read_text()
    assert "| residual | 0 |" in text and "| scratch | 0, 1 |" in text


def test_learning_records_in_both_layouts(dirs):
    _, results, _ = dirs
    root = results / "learning_runs"
    learning_record(root / "shaping-nodyn-dagger" / "sac" / "seed_0.yml", "shaping-nodyn-dagger",
                    {"shaping-nodyn-dagger": setting(0.93), "shaping-nodyn-dagger-n5": setting(0.5, None,
                                                                                              params={"n_objects": 5})})
    learning_record(root / "shaping-nodyn" / "dagger" / "sac" / "seed_1.yml", "shaping-nodyn",
                    {"shaping-nodyn-dagger": setting(0.91)})
    learning_record(root / "shaping-nodyn" / "scratch" / "sac" / "seed_0.yml", "shaping-nodyn",
                    {"shaping-nodyn": setting(0.75, 0.95)})
    learning_record(root / "shaping-5to20-nodyn" / "dagger" / "sac" / "seed_0.yml", "shaping-5to20-nodyn",
                    {"shaping-5to20-nodyn-dagger-n5": setting(0.9, n_objects=5)})
    runs = {(r.task, r.recipe, r.seed): r for r in compare.committed_records(results)}
    assert runs["shaping-nodyn", "dagger", 0].final["score"] == (0.93, True)
    assert runs["shaping-nodyn", "dagger", 1].final["score"] == (0.91, True)
    assert runs["shaping-nodyn", "scratch", 0].final == {"score": (0.75, True), "success": (0.95, True)}
    assert runs["shaping-5to20-nodyn", "dagger", 0].final == {}  # scored at other counts only


def test_the_classical_line_comes_from_the_records_or_the_references(dirs):
    logs, results, _ = dirs
    (results / "learning_references.yml").write_text(yaml.safe_dump({
        "shaping-nodyn|shaping-nodyn|{}|20|1000": {"policy": "gradient", "normalised_score": 0.98,
                                                   "success_rate": None},
        "shaping-nodyn-n5|shaping-nodyn|{\"n_objects\": 5}|20|1000": {"policy": "gradient",
                                                                      "normalised_score": 0.5}}))
    assert compare.classical_of("shaping-nodyn", [], results, "score") == ("gradient", 0.98,
                                                                            "learning_references.yml")
    assert compare.classical_of("shaping-nodyn", [], results, "success") is None
    # a row whose reference is another task's at its defaults: found under the row's own name
    (results / "learning_references.yml").write_text(yaml.safe_dump({
        "position-precise|position|{}|20|1000": {"policy": "pid", "success_rate": 1.0, "normalised_score": None},
        "position-real|position|{\"delay\": 2}|20|1000": {"policy": "pid", "success_rate": 0.5}}))
    assert compare.classical_of("position-precise", [], results, "success") == ("pid", 1.0,
                                                                                "learning_references.yml")
    assert compare.classical_of("position", [], results, "success") == ("pid", 1.0, "learning_references.yml")
    # the task's own row scored with other env parameters (the delay its agents are scored with): its own line
    assert compare.classical_of("position-real", [], results, "success") == ("pid", 0.5, "learning_references.yml")
    (results / "learning_references.yml").write_text(yaml.safe_dump({
        "shaping-nodyn|shaping-nodyn|{\"n_objects\": 5}|20|1000": {"policy": "gradient", "normalised_score": 0.5}}))
    assert compare.classical_of("shaping-nodyn", [], results, "score") is None  # at another object count
    residual_record(results, "shaping", "sac", 0, 0.97, [-1.0], classical=0.91)
    runs = compare.committed_records(results)
    assert compare.classical_of("shaping", runs, results, "score")[:2] == ("gradient", 0.91)


def test_a_task_whose_target_is_an_error_is_compared_on_it_lower_better(dirs):
    """coil-arena (target: the median relative force error): the table's metric is the error, the IQM of each
    group's errors, the seeds below the classical controller's and the probability of a lower error."""
    logs, results, out = dirs
    root = results / "learning_runs" / "coil-arena" / "scratch"
    for algo, errors in (("sac", [0.04, 0.05, 0.06]), ("ddpg", [0.03, 0.035, 0.07])):
        for seed, error in enumerate(errors):
            learning_record(root / algo / f"seed_{seed}.yml", "coil-arena",
                            {"coil-arena": setting(None, None, final_loss_median=error)})
    (results / "learning_references.yml").write_text(yaml.safe_dump({
        "coil-arena|coil-arena|{}|20|1000": {"policy": "allocator", "success_rate": None,
                                             "final_loss_median": 0.045, "normalised_score": None}}))
    runs = compare.runs_of_task("coil-arena", None, results)
    assert compare.table_metric(runs, None, "coil-arena") == "error"
    assert compare.table_metric(runs, None) == "score"  # no task given: the first metric that a run has
    text, _, rows = compare.compare_task(runs, "coil-arena", None, None, out, results, False)
    by = {r.label: r for r in rows}
    assert by["scratch / sac"].iqm == iqm_interval([0.04, 0.05, 0.06])
    assert by["scratch / sac"].above_classical == 1 and by["scratch / ddpg"].above_classical == 2  # below 0.045
    # P(DDPG's error < SAC's): pairs (d, s) with d < s: 0.03 and 0.035 beat all three, 0.07 none -> 6 / 9
    assert by["scratch / ddpg"].poi[0] == pytest.approx(6 / 9)
    assert "seeds below classical" in text and "P(< scratch / sac)" in text and "allocator 0.0450" in text


def test_mean_curve_over_seeds_with_other_evaluation_steps():
    x, mean, low, high = compare.mean_curve([(np.array([0.0, 10, 20]), np.array([1.0, 2, 3])),
                                             (np.array([0.0, 10]), np.array([3.0, 4]))])
    assert x.tolist() == [0, 10] and mean.tolist() == [2, 3] and low.tolist() == [1, 2] and high.tolist() == [3, 4]


# --- across tasks --------------------------------------------------------------------------------------------
def test_across_tasks_iqm_and_probability_of_improvement(dirs):
    _, results, out = dirs
    sac = {"shaping": [0.90, 0.95, 0.97], "mixing": [0.70, 0.80, 0.85]}
    ddpg = {"shaping": [0.91, 0.92, 0.99], "mixing": [0.60, 0.88, 0.89]}
    for algo, table in (("sac", sac), ("ddpg", ddpg)):
        for task, values in table.items():
            for seed, v in enumerate(values):
                residual_record(results, task, algo, seed, v, [-1.0])
    learning_record(results / "learning_runs" / "mixing" / "scratch" / "ddpg" / "seed_0.yml", "mixing",
                    {"mixing": setting(0.5)})
    run_main("--across-tasks", "--results", results, "--out", out)
    text = (out / "compare_across_tasks.md").read_text()
    tasks = ["mixing", "shaping"]
    a, b = (np.array([t[k] for k in tasks]).T for t in (sac, ddpg))
    for label, mat in (("residual / sac", a), ("residual / ddpg", b)):
        point, low, high = iqm_interval(mat)
        assert f"| {label} | mixing (3), shaping (3) | 6 | {point:.4f} [{low:.4f}, {high:.4f}] |" in text
    pair = next(line for line in text.splitlines() if line.count("residual /") == 2)
    first, second = pair.split(" | ")[0].strip("| "), pair.split(" | ")[1]
    poi = probability_of_improvement(*((a, b) if first == "residual / sac" else (b, a)))
    assert second != first and f"| {poi[0]:.3f} [{poi[1]:.3f}, {poi[2]:.3f}] |" in pair
    # scratch / ddpg against residual / ddpg (one algorithm), never against residual / sac (both differ)
    assert "| residual / ddpg | scratch / ddpg | mixing |" in text or "| scratch / ddpg | residual / ddpg |" in text
    assert "residual / sac | scratch / ddpg" not in text and "scratch / ddpg | residual / sac" not in text


# --- bad input -----------------------------------------------------------------------------------------------
def test_bad_inputs_are_one_line_usage_errors(dirs, tmp_path):
    logs, results, out = dirs
    common = ["--log-dir", logs, "--results", results, "--out", out]
    with pytest.raises(UsageError, match="unknown task 'shapin'; valid tasks: .*shaping"):
        run_main("--task", "shapin", *common)
    with pytest.raises(UsageError, match="matches nothing"):
        run_main("--runs", str(logs / "nothing-*"), *common)
    (tmp_path / "empty").mkdir()
    with pytest.raises(UsageError, match="is not a run folder"):
        run_main("--runs", tmp_path / "empty", *common)
    with pytest.raises(UsageError, match="no run folder"):
        run_main("--runs", tmp_path / "missing", *common)
    with pytest.raises(UsageError, match="nothing to compare for mixing"):
        run_main("--task", "mixing", *common)
    make_run(logs / "x", "shaping", "sac", 0, "residual", [-1.0])
    make_run(logs / "y", "mixing", "sac", 0, "residual", [-1.0])
    with pytest.raises(UsageError, match="2 tasks"):
        run_main("--runs", logs / "x", logs / "y", *common)
    with pytest.raises(UsageError, match=r"none of the runs is of mixing \(they are of shaping\)"):
        run_main("--task", "mixing", "--runs", logs / "x", *common)
    with pytest.raises(UsageError, match="--records-only reads no run folder"):
        run_main("--task", "shaping", "--records-only", "--runs", logs / "x", *common)
    with pytest.raises(UsageError, match="without --task"):
        run_main("--across-tasks", "--task", "shaping", *common)


def test_the_cli_prints_one_line_and_exits_2(dirs, capsys):
    from tasks.cli import main

    logs, results, out = dirs
    with pytest.raises(SystemExit) as exit_info:
        main(["compare", "--runs", str(logs / "none-*"), "--results", str(results), "--out", str(out)])
    err = capsys.readouterr().err
    assert exit_info.value.code == 2 and err.count("\n") == 1 and err.startswith("compare: error: --runs")


# --- the committed records -----------------------------------------------------------------------------------
def test_smoke_on_the_committed_shaping_records(tmp_path):
    results = ROOT / "benchmarks" / "results"
    runs = compare.runs_of_task("shaping", None, results)  # --records-only
    text, figure, rows = compare.compare_task(runs, "shaping", None, None, tmp_path, results, False)
    by = {r.label: r for r in rows}
    for label in ("residual / sac", "residual / ddpg"):
        assert by[label].seeds == [0, 1, 2] and all(held for _, held in by[label].finals)
    assert rows[0].label == "residual / sac" and figure.exists() and "| residual / ddpg | 0, 1, 2 |" in text


def test_the_committed_across_tasks_page_is_what_the_committed_records_give(tmp_path):
    """benchmarks/results/compare/compare_across_tasks.md as `make compare` (no TASK) writes it from the records
    under benchmarks/results: a record added without the page written again fails here."""
    results = ROOT / "benchmarks" / "results"
    _, path = compare.across_tasks(results, tmp_path)
    assert path.read_text() == (results / "compare" / "compare_across_tasks.md").read_text(), \
        "run `make compare` and commit benchmarks/results/compare/compare_across_tasks.md"
