"""Sweeps: grids complete exactly once with several workers (SQLite and PostgreSQL), a killed worker's trial
is retried, and the report renders."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest
import yaml

optuna = pytest.importorskip("optuna")
from optuna.trial import TrialState  # noqa: E402

from tasks.evaluation.report import render, runs_from_study  # noqa: E402
from tasks.sweeps.sweep import arch_label, launch, load_spec  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TINY = {"learning_starts": 20, "batch_size": 8, "buffer_size": 500}


def spec_file(tmp_path: Path, name: str, steps: int = 40, **extra: object) -> Path:
    spec = {"study": name, "task": "shaping-nodyn", "n_timesteps": steps, "seeds": [0, 1], "eval_episodes": 1,
            "hyperparams": TINY, "grid": {"algo": ["sac", "ddpg"], "net_arch": [[8], [8, 8]]}, **extra}
    path = tmp_path / f"{name}.yml"
    path.write_text(yaml.safe_dump(spec))
    return path


def assert_grid_done_once(study: optuna.Study, algos: tuple[str, ...] = ("sac", "ddpg"), seeds: int = 2) -> None:
    """Every point of spec_file's grid (over ``algos``) completed once, each with a run and a score per seed."""
    done = study.get_trials(states=(TrialState.COMPLETE,))
    points = sorted((t.params["algo"], t.params["net_arch"]) for t in done)
    assert points == sorted([(a, n) for a in algos for n in ("8", "8-8")])
    for t in done:
        assert len(t.user_attrs["runs"]) == seeds and len(t.user_attrs["scores"]) == seeds


def test_two_workers_on_sqlite_run_every_grid_point_once(tmp_path: Path) -> None:
    path = spec_file(tmp_path, "grid-sqlite")
    study = launch(str(path), 2, None, tmp_path)
    assert_grid_done_once(study)
    assert (tmp_path / "sweeps" / "grid-sqlite" / "study.db").exists()
    table = render(runs_from_study("grid-sqlite", None, tmp_path), tmp_path / "report", "grid-sqlite")
    text = table.read_text()
    assert "SAC (1x8)" in text and "DDPG (2x8)" in text
    assert "normalised score" in text
    rows = [line for line in text.splitlines() if line.startswith("| SAC (1x8)")]
    cells = [c.strip() for c in rows[0].strip("|").split("|")]
    assert cells[-1] != "-" and 0.0 <= float(cells[-3].rstrip("%")) <= 100.0  # the harness scored the models
    for png in ("rewards.png", "success.png"):
        assert (tmp_path / "report" / png).stat().st_size > 5000


def test_two_workers_on_postgresql(tmp_path: Path) -> None:
    url = os.environ.get("MAGMAN_POSTGRES_URL")
    if not url:
        pytest.skip("MAGMAN_POSTGRES_URL not set (.ci/run starts a server on loopback and sets it)")
    name = f"grid-pg-{uuid.uuid4().hex[:8]}"
    study = launch(str(spec_file(tmp_path, name)), 2, url, tmp_path)
    assert_grid_done_once(study)


def test_a_killed_worker_leaves_the_study_consistent(tmp_path: Path) -> None:
    """A worker killed (SIGKILL) in a trial: the next worker fails that trial after the heartbeat's grace and
    runs the point again. Two grid points and one seed, enough for a trial to be running when the kill comes."""
    path = spec_file(tmp_path, "grid-kill", steps=400, seeds=[0])
    grid = yaml.safe_load(path.read_text())
    grid["grid"]["algo"] = ["sac"]
    path.write_text(yaml.safe_dump(grid))
    env = {**os.environ, "MAGMAN_SWEEP_HEARTBEAT": "1", "MAGMAN_SWEEP_GRACE": "3"}
    spec = load_spec(path)
    url = f"sqlite:///{tmp_path / 'kill.db'}"
    cmd = [sys.executable, "-m", "tasks.cli", "sweep-worker", "--spec", str(path), "--storage", url,
           "--log-dir", str(tmp_path)]
    victim = subprocess.Popen(cmd, cwd=ROOT, env=env)
    deadline = time.time() + 120
    while time.time() < deadline:
        try:
            study = optuna.load_study(study_name=spec["study"], storage=url)
            if study.get_trials(states=(TrialState.RUNNING,)):
                break
        except KeyError:
            pass
        time.sleep(0.3)
    time.sleep(1.0)
    victim.send_signal(signal.SIGKILL)
    victim.wait()
    done = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    study = optuna.load_study(study_name=spec["study"], storage=url)
    assert_grid_done_once(study, ("sac",), seeds=1)
    failed = study.get_trials(states=(TrialState.FAIL,))
    assert len(failed) == 1  # the killed trial, retried as a new one
    assert not study.get_trials(states=(TrialState.RUNNING, TrialState.WAITING))


def test_bad_specs_are_refused(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yml"
    bad.write_text(yaml.safe_dump({"study": "x", "task": "position", "n_timesteps": 10, "gird": {}}))
    with pytest.raises(ValueError, match="gird"):
        load_spec(bad)
    both = tmp_path / "both.yml"
    both.write_text(yaml.safe_dump({"study": "x", "task": "position", "n_timesteps": 10}))
    with pytest.raises(ValueError, match="exactly one"):
        load_spec(both)


SAMPLED = {"study": "s", "task": "shaping-nodyn", "algo": "sac", "n_timesteps": 40, "seeds": [0], "n_trials": 50,
           "eval_episodes": 1, "hyperparams": TINY,
           "search_space": {"learning_rate": {"type": "float", "low": 1e-4, "high": 1e-2, "log": True}}}
GRID = {"study": "g", "task": "shaping-nodyn", "n_timesteps": 40, "seeds": [0], "hyperparams": TINY,
        "grid": {"algo": ["sac"], "net_arch": [[8]]}}


@pytest.mark.parametrize("change, match", [
    ({"search_space": {"learnin_rate": {"type": "float", "low": 1e-4, "high": 1e-2}}}, "learnin_rate.*valid"),
    ({"search_space": {"learning_rate": {"type": "float", "low": 1e-2, "high": 1e-4}}}, "low .* below high"),
    ({"search_space": {"learning_rate": {"type": "floot", "low": 1e-4, "high": 1e-2}}}, "float, int, categorical"),
    ({"search_space": {"learning_rate": {"type": "float", "low": 0, "high": 1e-2, "log": True}}}, "low > 0"),
    ({"search_space": {"batch_size": {"type": "categorical", "choices": []}}}, "non-empty"),
    ({"search_space": {"learning_rate": {"type": "float", "lo": 1e-4, "high": 1e-2}}}, "unknown key"),
    ({"sampler": "grid"}, "valid: tpe, random"),
    ({"hyperparams": {"policy_kwargs": {"net_arc": [8]}}}, "net_arc"),
    ({"n_timesteps": -300}, "n_timesteps must be"),
    ({"seeds": []}, "seeds must be"),
    ({"seeds": [0, 0]}, "distinct"),
    ({"n_trials": 0}, "n_trials must be"),
    ({"study": "../outside"}, "no '/'"),
    ({"study": "a/b"}, "no '/'"),
])
def test_each_bad_sampled_spec_is_refused_before_any_trial(tmp_path: Path, change: dict, match: str) -> None:
    path = tmp_path / "bad.yml"
    path.write_text(yaml.safe_dump({**SAMPLED, **change}))
    with pytest.raises(ValueError, match=match):
        launch(str(path), 1, None, tmp_path)
    assert not (tmp_path / "sweeps").exists()  # nothing was created


@pytest.mark.parametrize("change, match", [
    ({"grid": {"algo": ["sac"], "net_arhc": [[8]]}}, "net_arhc"),
    ({"grid": {"algo": ["sac", "ppo"]}}, "valid: sac, ddpg"),
    ({"grid": {"algo": []}}, "non-empty lists"),
    ({"n_timesteps": -300}, "n_timesteps must be"),
    ({"seeds": []}, "seeds must be"),
    ({"recipe": "scrach"}, "unknown recipe 'scrach'"),
    ({"recipe": "finetune"}, "recipe 'finetune' has no sac entry for task 'shaping-nodyn'"),
])
def test_each_bad_grid_spec_is_refused(tmp_path: Path, change: dict, match: str) -> None:
    path = tmp_path / "bad.yml"
    path.write_text(yaml.safe_dump({**GRID, **change}))
    with pytest.raises(ValueError, match=match):
        launch(str(path), 1, None, tmp_path)
    assert not (tmp_path / "sweeps").exists()


def _failing_train(*args: object, **kwargs: object) -> Path:
    raise RuntimeError("the simulator broke")


def test_a_sampled_sweep_whose_trials_fail_stops_by_itself(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A valid spec, but every trial fails as it runs: the study stops after three failed trials in a row, with
    the first trial's error, and the failures count toward n_trials."""
    import tasks.sweeps.sweep

    monkeypatch.setattr(tasks.sweeps.sweep, "train", _failing_train)
    path = tmp_path / "failing.yml"
    path.write_text(yaml.safe_dump(SAMPLED))
    with pytest.raises(ValueError, match="3 trials in a row failed.*trial 0.*the simulator broke"):
        launch(str(path), 1, None, tmp_path)
    study = optuna.load_study(study_name="s", storage=f"sqlite:///{tmp_path / 'sweeps' / 's' / 'study.db'}")
    assert len(study.get_trials(states=(TrialState.FAIL,))) == 3
    from tasks.sweeps.sweep import failed_with_error, work

    spec = load_spec(path)
    spec["max_failures"] = 100
    spec["n_trials"] = 4
    from tasks.sweeps.sweep import storage_for

    work(spec, storage_for(spec, None, tmp_path), tmp_path)  # the budget: failed trials count
    assert len(failed_with_error(study)) == 4


def test_labels_follow_the_source() -> None:
    assert arch_label("sac", [256, 256, 256]) == "SAC (3x256)"
    assert arch_label("ddpg", [32, 64, 32]) == "DDPG (32-64-32)"


def test_sampled_search_with_pruning(tmp_path: Path) -> None:
    spec = {"study": "sampled", "task": "shaping-nodyn", "algo": "sac", "n_timesteps": 40, "seeds": [0, 1],
            "eval_episodes": 1, "sampler": "tpe", "n_trials": 3, "pruner": "median", "hyperparams": TINY,
            "search_space": {"learning_rate": {"type": "float", "low": 1e-4, "high": 1e-2, "log": True},
                             "batch_size": {"type": "categorical", "choices": [8, 16]}}}
    path = tmp_path / "sampled.yml"
    path.write_text(yaml.safe_dump(spec))
    study = launch(str(path), 1, None, tmp_path)
    finished = study.get_trials(states=(TrialState.COMPLETE, TrialState.PRUNED))
    assert len(finished) == 3
    assert all(1e-4 <= t.params["learning_rate"] <= 1e-2 and t.params["batch_size"] in (8, 16) for t in finished)
    assert isinstance(study.pruner, optuna.pruners.MedianPruner)


# --- issue 27: numbers as numbers, every value checked, a sweep with no complete trial fails ---------------------
SAMPLED_TEXT = """study: s
task: shaping-nodyn
algo: sac
n_timesteps: 40
seeds: [0]
eval_episodes: 1
n_trials: 2
hyperparams: {learning_starts: 20, batch_size: 8, buffer_size: 500, learning_rate: 1e-3}
search_space:
  %s
"""


def test_yaml_numbers_without_a_dot_are_numbers(tmp_path: Path) -> None:
    from tasks.catalogue.configs import read_yaml

    path = tmp_path / "spec.yml"
    path.write_text(SAMPLED_TEXT % "tau: {type: float, low: 5e-3, high: 2E-2}")
    spec = load_spec(path)
    assert spec["hyperparams"]["learning_rate"] == 1e-3
    assert spec["search_space"]["tau"] == {"type": "float", "low": 5e-3, "high": 2e-2}
    assert read_yaml(path, "missing")["hyperparams"]["learning_rate"] == 1e-3


@pytest.mark.parametrize("entry, match", [
    ("learning_rate: {type: float, low: -1.0, high: -0.5}", r"learning_rate.low: learning_rate must be a number > 0"),
    ("learning_rate: {type: float, low: 0, high: 1e-3}", r"learning_rate.low: learning_rate must be a number > 0"),
    ("tau: {type: float, low: 0.5, high: 2.0}", r"tau.high: tau must be a number in \(0, 1\]"),
    ("batch_size: {type: float, low: 8, high: 64}", "batch_size is an integer: give type int"),
    ("batch_size: {type: int, low: 8.5, high: 64}", "batch_size.low must be an integer"),
    ("learning_rate: {type: categorical, choices: [1e-3, fast]}", "learning_rate in .* number > 0, got 'fast'"),
    ("gamma: {type: categorical, choices: [0.99, 1.5]}", r"gamma in .* must be a number in \[0, 1\], got 1.5"),
    ("batch_size: {type: categorical, choices: [8, 0]}", "batch_size in .* must be an integer >= 1, got 0"),
])
def test_every_value_a_trial_can_get_is_checked_with_the_spec(tmp_path: Path, entry: str, match: str) -> None:
    path = tmp_path / "bad.yml"
    path.write_text(SAMPLED_TEXT % entry)
    with pytest.raises(ValueError, match=match):
        launch(str(path), 1, None, tmp_path)
    assert not (tmp_path / "sweeps").exists()


@pytest.mark.parametrize("change, match", [
    ({"hyperparams": {**TINY, "learning_rate": "fast"}}, "learning_rate in .* must be a number > 0, got 'fast'"),
    ({"grid": {"algo": ["sac"], "learning_rate": [1e-3, -1.0]}}, "learning_rate in .* must be a number > 0"),
    ({"grid": {"algo": ["sac"], "train_freq": [[1, "epsiode"]]}}, r"train_freq in .* 'step' \| 'episode'"),
])
def test_each_fixed_value_and_grid_value_is_checked(tmp_path: Path, change: dict, match: str) -> None:
    path = tmp_path / "bad.yml"
    path.write_text(yaml.safe_dump({**GRID, **change}))
    with pytest.raises(ValueError, match=match):
        launch(str(path), 1, None, tmp_path)


def test_a_sweep_with_no_complete_trial_fails_in_one_line_per_trial(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                                    capfd: pytest.CaptureFixture) -> None:
    """Every trial fails as it runs (fewer than max_failures): one line per trial, no traceback, and the command
    exits 2 with one line summing up the errors rather than 0 with "0 complete trials"."""
    import tasks.sweeps.sweep
    from tasks.cli import main

    monkeypatch.setattr(tasks.sweeps.sweep, "train", _failing_train)
    path = tmp_path / "failing.yml"
    path.write_text(yaml.safe_dump({**SAMPLED, "n_trials": 2}))
    with pytest.raises(SystemExit) as exit_info:
        main(["sweep", "--spec", str(path), "--log-dir", str(tmp_path)])
    assert exit_info.value.code == 2
    out, err = capfd.readouterr()
    assert "Traceback" not in out + err and "complete trials" not in out
    lines = [line for line in err.splitlines() if line.strip() and "Warning" not in line]
    assert [line.split(" {")[0] for line in lines[:2]] == ["trial 0", "trial 1"]
    assert all(line.endswith("failed: RuntimeError: the simulator broke") for line in lines[:2])
    assert lines[2:] == ["sweep: error: study s: no trial completed, 2 failed (trials 0, 1: RuntimeError: the "
                         "simulator broke)"]


def test_the_storage_url_can_come_from_the_environment(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                       capfd: pytest.CaptureFixture) -> None:
    """``MAGMAN_STORAGE`` (how ``make sweep STORAGE=...`` passes it, off the printed command line) is the storage of
    ``sweep``, ``sweep-worker`` and the report's study lookup when no --storage is given."""
    import tasks.sweeps.sweep
    from tasks.cli import main
    from tasks.sweeps.sweep import load_study_checked

    monkeypatch.setattr(tasks.sweeps.sweep, "train", _failing_train)
    url = f"sqlite:///{tmp_path / 'elsewhere.db'}"
    monkeypatch.setenv("MAGMAN_STORAGE", url)
    path = tmp_path / "failing.yml"
    path.write_text(yaml.safe_dump({**SAMPLED, "n_trials": 1}))
    with pytest.raises(SystemExit):  # its one trial failed
        main(["sweep", "--spec", str(path), "--log-dir", str(tmp_path)])
    assert optuna.get_all_study_names(url) == ["s"] and not (tmp_path / "sweeps" / "s" / "study.db").exists()
    path.write_text(yaml.safe_dump({**SAMPLED, "n_trials": 2}))
    main(["sweep-worker", "--spec", str(path), "--log-dir", str(tmp_path)])  # one more trial, in the same study
    assert len(optuna.load_study(study_name="s", storage=url).trials) == 2
    assert load_study_checked("s", None, tmp_path).study_name == "s"
    monkeypatch.delenv("MAGMAN_STORAGE")
    with pytest.raises(SystemExit) as exit_info:
        main(["sweep-worker", "--spec", str(path), "--log-dir", str(tmp_path)])
    assert exit_info.value.code == 2 and "give --storage URL (or set MAGMAN_STORAGE)" in capfd.readouterr().err
