"""The learning benchmark (:mod:`tasks.learning`), shipped agents and ``evaluate`` (issues 14 and 28), on smoke
budgets: one cell of the matrix (position, scratch, SAC) trained for two seeds by two workers sharing the job queue,
resumed (skipped when complete), scored, recorded and reported (the summary and the task's page); an agent folder
scored with the harness, env parameters passed through, one-line errors; the new tasks (position-real, coil control
over the arena)."""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from magman_env.physics.constants import LOOP_DELAY_FRAMES_REAL, POSITION_NOISE_STD_REAL  # noqa: E402
from tasks.catalogue.tasks import get_task  # noqa: E402
from tasks.learning.matrix import Cell, load_matrix  # noqa: E402
from tasks.learning.records import read_references, record_path, thin_curve  # noqa: E402
from tasks.learning.report import mean_error_text, verdict, write_report  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TINY = '{"learning_starts": 100, "batch_size": 16, "buffer_size": 2000, "policy_kwargs": {"net_arch": [16, 16]}'
ROWS = load_matrix()
RUN = "MagManTask-position-v0"


def _learn(base: Path, *extra: str, budget: int = 300) -> subprocess.CompletedProcess:
    """The benchmark on ``base``; the row's budget is ``budget`` env steps (the hyperparameters' n_timesteps)."""
    cmd = [sys.executable, str(ROOT / "benchmarks" / "learning.py"), "--settings", "position", "--recipes", "scratch",
           "--algos", "sac", "--seeds", "2", "--workers", "2", "--episodes", "2", "--eval-freq", "200",
           "--eval-episodes", "1", "--log-dir", str(base / "logs"), "--results", str(base / "results"),
           "--agents", str(base / "agents"), "--poll", "0.5", "--hyperparams", TINY + f', "n_timesteps": {budget}}}',
           *extra]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, cwd=ROOT)


def _runs(base: Path, seed: int) -> list[Path]:
    """The run folders of position / scratch / sac, seed ``seed``, under ``base/logs``."""
    return sorted((base / "logs" / f"seed_{seed}" / "scratch" / "sac").glob(f"{RUN}_*"))


def _page_row(results: Path, start: str = "| position, 1 ball", name: str = "learning", task: str = "position") -> str:
    """The line of ``task``'s page (``<results>/<name>/<task>.md``) that starts with ``start``."""
    page = results / name / f"{task}.md"
    return next(line for line in page.read_text().splitlines() if line.startswith(start))


def _summary_row(results: Path, task: str = "position", name: str = "learning") -> str:
    return next(line for line in (results / f"{name}.md").read_text().splitlines()
                if line.startswith(f"| [{task}]("))


@pytest.fixture(scope="module")
def bench(tmp_path_factory: pytest.TempPathFactory) -> Path:
    base = tmp_path_factory.mktemp("learning")
    proc = _learn(base)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return base


def test_benchmark_trains_two_seeds_scores_them_and_writes_the_table(bench: Path) -> None:
    from tasks.sweeps.scheduler import JobQueue, sqlite_url

    row = _page_row(bench / "results")
    assert "| scratch | SAC | SAC (2x16) | 300 |" in row and "2/2 done" in row
    result = row.split(" | ")[7]
    assert result.count("%") >= 5  # mean (min - max; seed 0, seed 1)
    assert "pid: 100%" in row and "learned" in row and "success >= 95%" in row
    # the summary: the task's row, the recipe's column with the IQM and its bootstrap interval over the 2 seeds
    summary = (bench / "results" / "learning.md").read_text()
    recipes = next(line for line in summary.splitlines() if line.startswith("| task |")).strip("| ").split(" | ")
    cells = _summary_row(bench / "results").strip("| ").split(" | ")
    scratch = cells[recipes.index("scratch")]
    assert scratch.startswith("SAC ") and scratch.count("%") == 3 and "[" in scratch and "seeds)" not in scratch
    assert cells[recipes.index("teacher (classical)")].startswith("pid: 100%")
    for seed in (0, 1):
        (run,) = _runs(bench, seed)
        score = yaml.safe_load((run / "learning_score.yml").read_text())["position"]
        assert score["first_seed"] == 1000 and score["episodes"] == 2 and score["steps"] == 300
        assert (run / "0.monitor.csv").exists() and (run / "evaluations.npz").exists()
        args = yaml.safe_load((run / RUN / "args.yml").read_text())
        assert args["seed"] == seed and args["recipe"] == "scratch"
        assert record_path(bench / "results", "position", "scratch", "sac", seed).exists()
    # no 300-step run finishes an episode: no curve has a point, and the page draws (and links) no figure
    assert not (bench / "results" / "learning" / "position.png").exists()
    assert "![curves" not in (bench / "results" / "learning" / "position.md").read_text()
    # each cell was claimed once, by one of the two workers, and is done
    jobs = JobQueue(sqlite_url(bench / "logs" / "queue.db"), "learning").jobs()
    assert {k: (j.state, j.attempts) for k, j in jobs.items()} == {
        "position|scratch|sac|0": ("done", 1), "position|scratch|sac|1": ("done", 1)}
    agent = bench / "agents" / "position" / "scratch" / "sac"
    assert {p.name for p in agent.iterdir()} >= {"model.zip", "config.yml", "args.yml", "score.yml"}
    assert yaml.safe_load((agent / "args.yml").read_text())["seed"] == 0  # seed 0, not the best seed
    # the shipped model acts exactly as the run's final model
    from stable_baselines3 import SAC

    (run,) = _runs(bench, 0)
    obs = get_task("position").make().reset(seed=1000)[0]
    shipped = SAC.load(agent / "model.zip").predict(obs, deterministic=True)[0]
    final = SAC.load(run / f"{RUN}.zip").predict(obs, deterministic=True)[0]
    np.testing.assert_array_equal(shipped, final)


def test_the_task_figure_draws_a_band_per_recipe_and_algorithm(tmp_path: Path) -> None:
    from tasks.learning.figures import task_figure

    steps = np.arange(1000, 11000, 1000, dtype=float)
    curves = {("scratch", "sac"): [(steps, -5 + steps / 2e3), (steps, -6 + steps / 2e3)],
              ("dagger", "sac"): [(steps, -1 + 0 * steps)]}
    path = tmp_path / "learning" / "position.png"
    assert task_figure("position", curves, {("scratch", "sac"): "SAC (2x16)"}, path, 10)
    assert path.stat().st_size > 5000
    assert not task_figure("position", {("scratch", "sac"): [(steps[:0], steps[:0])]}, {}, tmp_path / "no.png", 10)
    assert not (tmp_path / "no.png").exists()


def test_a_complete_run_is_skipped_and_the_report_is_partial_without_runs(bench: Path, tmp_path: Path) -> None:
    (run,) = _runs(bench, 0)
    stamp = (run / f"{RUN}.zip").stat().st_mtime_ns
    proc = _learn(bench)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert (run / f"{RUN}.zip").stat().st_mtime_ns == stamp
    assert proc.stdout.count("skipped (delete that file to train it again)") == 2  # done in the queue, complete
    assert len(_runs(bench, 0)) == 1
    # a report from no runs at all: every seed listed as not started
    proc = _learn(tmp_path, "--report-only", "--no-figures")
    assert proc.returncode == 0, proc.stderr
    assert "0/2 done; seed 0 not started; seed 1 not started" in _page_row(tmp_path / "results")
    assert "| not run |" in _summary_row(tmp_path / "results")
    # the report of another task keeps the rows of the runs on disk (two schedulers never drop each other's)
    proc = _learn(bench, "--report-only", "--no-figures", "--no-score", "--settings", "brownian-coverage")
    assert proc.returncode == 0, proc.stderr
    assert "2/2 done" in _page_row(bench / "results")
    _summary_row(bench / "results", "position")
    _summary_row(bench / "results", "brownian-coverage")


def test_resume_continues_an_incomplete_run(bench: Path, tmp_path: Path) -> None:
    """A budget raised to 400: each 300-step run resumes to 400, is scored and recorded at 400 (on a copy)."""
    base = tmp_path / "bench"
    shutil.copytree(bench, base)
    proc = _learn(base, "--settings", "position", budget=400)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    log = (base / "logs" / "seed_1" / "scratch" / "sac" / "position.log").read_text()
    assert "resuming from 300 to 400 env steps" in log
    (run,) = _runs(base, 1)
    assert yaml.safe_load((run / "learning_score.yml").read_text())["position"]["steps"] == 400
    record = yaml.safe_load(record_path(base / "results", "position", "scratch", "sac", 1).read_text())
    assert (record["steps"], record["budget"]) == (400, 400)


def test_cli_evaluate_prints_the_harness_lines(bench: Path, capsys: pytest.CaptureFixture) -> None:
    from tasks.cli import main

    main(["evaluate", "--agent", str(bench / "agents" / "position" / "scratch" / "sac"), "--episodes", "2",
          "--param", "position_error_std=0.0007"])
    out = capsys.readouterr().out
    for key in ("success_rate:", "final_loss:", "normalised_score:"):
        assert sum(line.strip().startswith(key) for line in out.splitlines()) == 1, out


def test_params_reach_the_env_and_a_run_folder_is_an_agent(bench: Path) -> None:
    from tasks.training.agent import Agent, parse_params

    agent = Agent.open(bench / "agents" / "position" / "scratch" / "sac")
    params = parse_params(["position_error_std=0.0007", "delay=2", "objects=[ball20]"])
    assert params == {"position_error_std": 0.0007, "delay": 2, "objects": ["ball20"]}
    env = agent.factory(None, params).make()
    config = env.unwrapped.config
    assert config["position_error_std"] == 0.0007 and config["delay"] == 2 and config["objects"] == ["ball20"]
    assert env.unwrapped.reward_weights["distance"] == -10.0  # the task's own parameters stay
    env.close()
    (run,) = _runs(bench, 0)
    assert Agent.open(run).task == "position"


@pytest.mark.parametrize("argv, needle", [
    (["--agent", "no/such/agent"], "no agent folder"),
    (["--agent", "AGENT", "--param", "no_such_param=1", "--episodes", "1"], "no_such_param"),
    (["--agent", "AGENT", "--param", "delay"], "key=value"),
    (["--agent", "AGENT", "--episodes", "0"], "--episodes"),
    (["--agent", "AGENT", "--param", "delay=2", "--episodes", "1"], "shape"),
])
def test_one_line_errors(bench: Path, argv: list[str], needle: str, capsys: pytest.CaptureFixture) -> None:
    from tasks.cli import main

    agent = str(bench / "agents" / "position" / "scratch" / "sac")
    with pytest.raises(SystemExit) as exc:
        main(["evaluate", *[agent if a == "AGENT" else a for a in argv]])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err, err


def test_view_records_one_episode_of_an_agent(bench: Path, tmp_path: Path, capsys: pytest.CaptureFixture,
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    import tasks.evaluation.view as view
    from tasks.cli import main

    monkeypatch.setattr(view, "VIEW_DIR", tmp_path)
    main(["view", "--agent", str(bench / "agents" / "position" / "scratch" / "sac"), "--dry-run"])
    out = capsys.readouterr().out
    assert "recorded one episode" in out
    assert list(tmp_path.glob("*.rrd"))


def test_position_real_is_the_platforms_sensing() -> None:
    env = get_task("position-real").make()
    c = env.unwrapped.config
    assert c["delay"] == LOOP_DELAY_FRAMES_REAL and c["position_error_std"] == POSITION_NOISE_STD_REAL
    assert not c["share_velocity"]
    assert env.unwrapped.reward_weights["distance"] == -10.0
    import gymnasium as gym

    assert gym.make("MagMan/Position-v0").unwrapped.reward_weights["distance"] == -1.0  # the source's default


def test_coil_arena_asks_a_fresh_reachable_question_every_step_and_the_allocator_answers_it() -> None:
    from magman_env.control.allocation import CoilForceAllocator

    env = get_task("coil-arena").make()
    policy = CoilForceAllocator()
    obs, _ = env.reset(seed=1000)
    policy.reset(env)
    base = env.unwrapped
    f_max = base.config["desired_force_max"]
    positions, desired = [], []
    while True:
        positions.append(base.engine.positions[0].copy())
        desired.append(base.desired[0].copy())
        np.testing.assert_allclose(obs[-2:], base.desired[0], rtol=1e-6)  # the observation shows the question
        obs, _, terminated, truncated, info = env.step(policy(obs))
        if terminated or truncated:
            break
    positions, desired = np.array(positions), np.array(desired)
    assert len(positions) == 100
    assert np.ptp(positions, axis=0).min() > 0.12  # spread over the arena, not the centre
    assert len(np.unique(positions[:, 0])) == 100  # a fresh position every step
    magnitude = np.hypot(desired[:, 0], desired[:, 1])
    assert magnitude.max() <= f_max + 1e-12 and np.mean(magnitude >= 0.1 * f_max - 1e-12) >= 0.9
    assert magnitude.min() > 0.0
    # reachable: the allocator meets them (issue 14: ~0.25 % over 10 balls)
    assert info["reward_terms"]["median_relative_force_error"] < 0.01
    assert info["is_success"]


def test_the_met_cell_names_the_seeds_a_mean_hides() -> None:
    score = ROWS["mixing-hier-dagger"]  # normalised score >= 0.65 on the mean
    assert verdict(score, [0, 1, 2], [0.657, 0.645, 0.664], [0.0] * 3, 3) == "met; seed 1 missed"
    assert verdict(score, [0, 1, 2], [0.66, 0.70, 0.68], [0.0] * 3, 3) == "met"
    assert verdict(score, [0, 1], [0.60, 0.61], [0.0] * 2, 3) == "missed so far (2 of 3 seeds)"
    assert verdict(score, [0, 2], [0.70, 0.55], [0.0] * 2, 3) == "missed so far (2 of 3 seeds); seed 2 missed"
    novel = ROWS["position-novel"]  # success >= 95 % on every seed: the worst seed decides
    assert verdict(novel, [0, 1, 2], [1.0, 0.9, 1.0], [0.001] * 3, 3) == "missed; seed 1 missed"
    precise = ROWS["position"]  # success >= 95 % and a median final error <= 2 mm
    assert verdict(precise, [0, 1, 2], [1.0, 1.0, 1.0], [0.0015, 0.0030, 0.0019], 3) == "missed; seed 1 missed"
    force = ROWS["coil-arena"]  # median relative force error <= 10 %
    assert verdict(force, [0, 1], [0.04, 0.12], [0.04, 0.12], 2) == "met; seed 1 missed"  # mean 8 %
    assert verdict(force, [0, 1], [0.04, 0.18], [0.04, 0.18], 2) == "missed; seed 1 missed"
    assert verdict(force, [0], [0.04], [0.04], 1) == "met"


def test_a_task_scored_at_several_settings_is_shipped_once(bench: Path, tmp_path: Path,
                                                            monkeypatch: pytest.MonkeyPatch,
                                                            capsys: pytest.CaptureFixture) -> None:
    import tasks.learning.runner as runner
    import tasks.training.agent

    first = ROWS["position"]
    rows = [first, dataclasses.replace(first, name="position-noisy", eval_params={"position_error_std": 7e-4})]
    monkeypatch.setattr(runner, "score_run", lambda run, row, *a: {"setting": row.name, "steps": 300})
    shipped: list[Path] = []
    real_ship = tasks.training.agent.ship
    monkeypatch.setattr(tasks.training.agent, "ship",
                        lambda run, dest, score: shipped.append(real_ship(run, dest, score)))
    for _ in range(2):  # the complete run is skipped; the second pass finds the agent shipped and leaves it
        runner.run_job(Cell("position", "scratch", "sac", 0), None, bench / "logs", rows, agents=tmp_path,
                       hyper_overrides={"n_timesteps": 300})
    assert capsys.readouterr().out.count("complete (300 env steps), skipped") == 2
    dest = tmp_path / "position" / "scratch" / "sac"
    assert shipped == [dest]
    assert yaml.safe_load((dest / "score.yml").read_text())["setting"] == "position-noisy"


def test_a_run_trained_to_another_budget_is_neither_recorded_nor_shipped(bench: Path, tmp_path: Path,
                                                                        capsys: pytest.CaptureFixture) -> None:
    """STEPS=300 where the row's budget is 400: the run is scored in its folder, but no record says it is the
    row's result and no agent ships (issue 27)."""
    from tasks.learning.runner import run_job

    run_job(Cell("position", "scratch", "sac", 0), 300, bench / "logs", [ROWS["position"]], episodes=2,
            agents=tmp_path / "agents", hyper_overrides={"n_timesteps": 400}, results=tmp_path / "results")
    assert "trained to 300 env steps, not the setting's budget of 400: scored in its folder, not recorded nor " \
           "shipped" in capsys.readouterr().out
    assert not (tmp_path / "results").exists() and not (tmp_path / "agents").exists()


def test_a_fresh_clone_keeps_every_row_and_skips_the_recorded_runs(bench: Path, tmp_path: Path) -> None:
    from tasks.evaluation.report import monitor_curve

    proc = _learn(bench, "--report-only", "--no-figures")  # the report as the runs on disk give it
    assert proc.returncode == 0, proc.stderr
    for seed in (0, 1):  # each finished run is recorded: its harness scores, wall times and reward curve
        record = yaml.safe_load(record_path(bench / "results", "position", "scratch", "sac", seed).read_text())
        (run,) = _runs(bench, seed)
        score = yaml.safe_load((run / "learning_score.yml").read_text())["position"]
        kept = record["scores"]["position"]
        assert kept["success_rate"] == score["success_rate"] and kept["steps"] == score["steps"] == record["steps"]
        assert kept["final_loss_median"] == score["final_loss_median"]
        assert record["wall_s"] == yaml.safe_load((run / "timing.yml").read_text())["wall_s"]
        assert record["curve"] == thin_curve(*monitor_curve(run))
        assert (record["task"], record["recipe"], record["algo"], record["seed"]) == ("position", "scratch", "sac",
                                                                                      seed)
    # a clone: what is committed (results, agents), no logs/; the benchmark's own command trains nothing
    clone = tmp_path / "clone"
    shutil.copytree(bench / "results", clone / "results")
    proc = _learn(clone)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for seed in (0, 1):  # each worker's cell log says why it trained nothing
        log = (clone / "logs" / f"seed_{seed}" / "scratch" / "sac" / "position.log").read_text()
        assert "recorded in" in log and "skipped (delete that file to train it again)" in log
        assert not _runs(clone, seed)
    assert _page_row(clone / "results") == _page_row(bench / "results")
    assert _summary_row(clone / "results") == _summary_row(bench / "results")
    assert "2/2 done" in _page_row(bench / "results")


def test_a_table_imported_back_into_records_gives_its_rows_again(bench: Path, tmp_path: Path) -> None:
    from benchmarks.learning_import import import_table

    page = bench / "results" / "learning" / "position.md"
    written, _ = import_table(page.read_text(), "test", tmp_path, bench / "agents", known_errors={})
    assert written >= 2
    write_report([ROWS["position"]], ["sac"], 2, 300, tmp_path / "no-logs", tmp_path, 2, figures=False,
                 score_missing=False, name="again")
    old = _page_row(bench / "results").split(" | ")
    new = _page_row(tmp_path, name="again").split(" | ")
    assert new[:7] == old[:7] and new[8:] == old[8:]  # every cell but the result's median error
    assert new[7].split("; median error")[0] == old[7].split("; median error")[0]  # the seeds' values
    agent = bench / "agents" / "position" / "scratch" / "sac"
    seed0 = yaml.safe_load((agent / "score.yml").read_text())["final_loss_median"]
    assert new[7].endswith(f"median error {seed0 * 1e3:.2f} mm (seed 0; the others' not kept)")


def test_rows_of_one_task_at_the_same_settings_share_one_evaluated_reference(tmp_path: Path,
                                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    from tasks.evaluation import evaluate as harness
    from tasks.learning.references import reference, reference_key

    calls: list[str] = []
    real = harness.evaluate

    def counted(task: str, **kwargs: object) -> dict:
        calls.append(task)
        return real(task, **kwargs)

    monkeypatch.setattr(harness, "evaluate", counted)
    first = ROWS["position"]
    other = dataclasses.replace(first, name="position-other-recipe", recipe="her")
    a, b = reference(first, tmp_path, 1, 1000), reference(other, tmp_path, 1, 1000)
    assert calls == ["position"] and a == b and a["success_rate"] in (0.0, 1.0)
    reference(other, tmp_path, 1, 1001)  # other episodes: evaluated
    assert calls == ["position", "position"]
    assert set(read_references(tmp_path)) == {reference_key(first, 1, 1000), reference_key(other, 1, 1000),
                                              reference_key(other, 1, 1001)}


def test_an_error_that_was_not_kept_is_not_judged() -> None:
    precise = ROWS["position"]
    nan = float("nan")
    assert verdict(precise, [0, 1], [1.0, 1.0], [0.0015, nan], 2) == "met"
    assert verdict(precise, [0, 1], [1.0, 1.0], [0.0025, nan], 2) == "missed; seed 0 missed"
    assert mean_error_text([0, 1, 2], [0.00039, nan, nan]) == "0.39 mm (seed 0; the others' not kept)"
    assert mean_error_text([0, 1], [0.001, 0.002]) == "1.50 mm"


def _committed_results(dest: Path) -> Path:
    """A copy of benchmarks/results as git holds it (the files git tracks, as they are in the working tree; the
    whole folder where there is no git), so that records a running benchmark is writing do not count."""
    src = ROOT / "benchmarks" / "results"
    listed = subprocess.run(["git", "ls-files", "-z", "benchmarks/results"], cwd=ROOT, capture_output=True)
    if listed.returncode != 0 or not listed.stdout:
        shutil.copytree(src, dest)
        return dest
    for name in listed.stdout.decode().split("\0"):
        if name and (ROOT / name).is_file():
            target = dest / Path(name).relative_to("benchmarks/results")
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, target)
    return dest


def test_the_committed_report_is_what_the_committed_records_give(tmp_path: Path) -> None:
    """The summary and every task page (all but the runs column, which names runs in progress) come from the
    records under benchmarks/results: a fresh clone rebuilds the same report."""
    results = _committed_results(tmp_path / "results")
    write_report(list(ROWS.values()), None, None, None, tmp_path / "no-logs", results, figures=False,
                 score_missing=False, name="rebuilt")
    committed = (results / "learning.md").read_text().replace("](learning/", "](rebuilt/")
    assert (results / "rebuilt.md").read_text() == committed
    pages = sorted(p.name for p in (results / "learning").glob("*.md"))
    assert pages == sorted(p.name for p in (results / "rebuilt").glob("*.md")) and len(pages) == len(
        {r.task for r in ROWS.values()})
    for name in pages:
        committed, rebuilt = ([line.rsplit(" | ", 1)[0] for line in path.read_text().splitlines()
                               if line.startswith("| ")] for path in (results / "learning" / name,
                                                                      results / "rebuilt" / name))
        assert rebuilt == committed, name


def test_fastest_to_target_names_the_quickest_result_whose_seeds_all_met_it() -> None:
    """The summary's "fastest to target" cell (issue 31): among results that meet the target with every seed
    timed, the least mean wall time; a result with a seed that never reached it is not ranked; DAgger is timed
    by its whole run; score targets are timed where every seed has a score curve."""
    from tasks.learning.matrix import Row
    from tasks.learning.report import Result, fastest_text

    def result(algo: str, to_target: list[float | None], demo_steps: int = 0, recipe: str = "scratch") -> Result:
        r = Result(Row("r", "coil-arena", recipe, "label", "force", 0.1), algo, 3, 100,
                   values=[0.04, 0.05, 0.04], errors=[np.nan] * 3, seeds=[0, 1, 2], walls=[600.0] * 3,
                   to_target=to_target)
        r.demo_steps = demo_steps
        return r

    fast_but_one_missed = result("tqc", [60.0, None, 60.0])
    text = fastest_text([result("sac", [300.0, 360.0, 330.0]), result("ddpg", [240.0, 300.0, 270.0]),
                         fast_but_one_missed])
    assert text == "DDPG scratch 4.5 min, 3/3 seeds; then SAC scratch 5.5 min"
    assert fastest_text([result("sac", [30.0] * 3, demo_steps=1000, recipe="dagger")]) == \
        "SAC dagger 10.0 min (whole run), 3/3 seeds"
    assert fastest_text([fast_but_one_missed]) == "none"
    score = Result(Row("s", "shaping", "scratch", "label", "score", 0.9), "sac", 3, 100, values=[0.95],
                   errors=[np.nan], seeds=[0], walls=[600.0], to_target=[None])
    assert fastest_text([score]) == "not timed (no score curve)"
    timed = Result(Row("s", "shaping", "residual", "label", "score", 0.9), "ddpg", 3, 100, values=[0.95] * 3,
                   errors=[np.nan] * 3, seeds=[0, 1, 2], walls=[600.0] * 3, to_target=[90.0, 120.0, 150.0])
    assert fastest_text([score, timed]) == "DDPG residual 2.0 min, 3/3 seeds"
    precise_row = Row("p", "position", "scratch", "label", "success", 0.95, max_median_error=0.002)
    untimed = Result(precise_row, "sac", 3, 100, values=[1.0] * 3, errors=[0.001] * 3, seeds=[0, 1, 2],
                     to_target=[None] * 3)  # records whose curves kept no final errors
    assert fastest_text([untimed]) == "not timed (median error target)"
    precise = Result(precise_row, "ddpg", 3, 100, values=[1.0] * 3, errors=[0.001] * 3, seeds=[0, 1, 2],
                     to_target=[60.0, 90.0, 120.0])
    assert fastest_text([untimed, precise]) == "DDPG scratch 1.5 min, 3/3 seeds"
    assert fastest_text([Result(row=score.row, algo="sac", n_seeds=3, budget=100)]) == "not run"


def test_the_fastest_cell_falls_back_to_a_stricter_target_of_the_same_kind_and_says_so() -> None:
    """Where no result with the task's own target is timed, the cell times the results of a stricter target of the
    same kind (a result meeting it meets the task's too) and names that target; a laxer target, another kind or
    a median-error condition is never used."""
    from tasks.learning.matrix import Row
    from tasks.learning.report import Result, fastest_cell, stricter_target

    def result(threshold: float, to_target: list[float | None], kind: str = "score") -> Result:
        return Result(Row("s", "shaping", "residual", "label", kind, threshold, every_seed=True), "crossq", 3, 100,
                      values=[0.98] * 3, errors=[np.nan] * 3, seeds=[0, 1, 2], walls=[600.0] * 3,
                      to_target=to_target)

    own = result(0.85, [None] * 3)
    strict = result(0.97, [100.0, 110.0, 120.0])
    assert stricter_target(strict.row, own.row) and not stricter_target(own.row, strict.row)
    assert not stricter_target(result(0.97, [1.0] * 3, kind="success").row, own.row)
    assert not stricter_target(Row("p", "position", "scratch", "label", "success", 0.99, max_median_error=0.002),
                               Row("q", "position", "scratch", "label", "success", 0.95))
    assert fastest_cell([own], [strict]) == ("CrossQ residual 1.8 min, 3/3 seeds (to normalised score >= 0.97 over "
                                             "every seed, stricter than the task's)")
    assert fastest_cell([own], [result(0.97, [None] * 3)]) == "not timed (no score curve)"
    assert fastest_cell([own], []) == "not timed (no score curve)"
    timed_own = result(0.85, [300.0] * 3)
    assert fastest_cell([timed_own], [strict]) == "CrossQ residual 5.0 min, 3/3 seeds"


def test_a_residual_record_is_timed_to_a_score_target_from_its_score_curve(tmp_path: Path) -> None:
    """A residual run's record (benchmarks/residual.py) keeps its periodic evaluations' mean normalised score;
    the learning table times a score target at the first that reaches it, the run's wall time taken as linear in
    its steps, and a record without a score curve (or one that never reaches it) is not timed."""
    import yaml

    from tasks.learning.records import read_residual, residual_path, score_time_to_target

    raw = {"task": "mixing-hier", "algo": "ddpg", "seed": 0, "steps": 60000, "wall_s": 1200.0,
           "episodes": "20 (seeds 1000-1019)", "score": 0.86, "teacher": "arrangement-planner",
           "teacher_score": 0.84, "curve": {"timesteps": [5000, 10000, 15000], "mean_return": [-1.0, -1.0, -0.5],
                                            "mean_score": [0.79, 0.78, 0.83]}}
    path = residual_path(tmp_path, "mixing-hier", "ddpg", 0, "residual-mined")
    path.parent.mkdir(parents=True)
    path.write_text(yaml.safe_dump(raw))
    record = read_residual(tmp_path, "mixing-hier", "ddpg", 0, "mixing-hier-residual-mined", "residual-mined")
    assert record["score_curve"] == {"steps": [5000, 10000, 15000], "score": [0.79, 0.78, 0.83]}
    assert score_time_to_target(record, 0.8) == pytest.approx(1200.0 * 15000 / 60000)
    assert score_time_to_target(record, 0.79) == pytest.approx(100.0)
    assert score_time_to_target(record, 0.9) is None
    del raw["curve"]["mean_score"]
    path.write_text(yaml.safe_dump(raw))
    record = read_residual(tmp_path, "mixing-hier", "ddpg", 0, "mixing-hier-residual-mined", "residual-mined")
    assert record["score_curve"] is None and score_time_to_target(record, 0.5) is None
