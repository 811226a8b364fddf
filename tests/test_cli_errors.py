"""Every bad input the issue lists gets one line on stderr naming the problem (and the valid values), exit
status 2, no traceback and no run folder left behind."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytest.importorskip("stable_baselines3")

from tasks import cli  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TINY = ["--hyperparams", "learning_starts=20", "batch_size=8", "buffer_size=500", "policy_kwargs=dict(net_arch=[8])"]


def fails(capsys: pytest.CaptureFixture, argv: list[str], *words: str) -> str:
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    err = capsys.readouterr().err
    assert exc.value.code == 2, err
    assert len(err.strip().splitlines()) == 1, err
    assert "Traceback" not in err
    for word in words:
        assert word in err, err
    return err


def no_runs(log_dir: Path) -> None:
    assert not list(log_dir.rglob("args.yml")) and not list(log_dir.glob("*/*"))


def test_train_inputs(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    log = ["--log-dir", str(tmp_path), "--no-rerun", "--no-progress"]
    fails(capsys, ["train", "--task", "position", "--seed", "-1", *log], "seed must be", "from 0")
    fails(capsys, ["train", "--task", "position", "--steps", "-5", *log], "steps", ">= 1", "-5")
    fails(capsys, ["train", "--task", "positon", *log], "valid tasks", "position-delay")
    fails(capsys, ["train", "--task", "position", "--algo", "ppo", *log], "valid: sac, ddpg")
    fails(capsys, ["train", "--task", "position", *log, "--hyperparams", "policy_kwargs=dict(net_arc=[8])"],
          "net_arc", "net_arch")
    conf = tmp_path / "conf.yml"
    conf.write_text(yaml.safe_dump({"MagMan/Position-v0": {"policy": "MlpPolicy", "n_timesteps": 100,
                                                           "policy_kwargs": "dict(net_arc=[8])"}}))
    fails(capsys, ["train", "--task", "position", "--conf-file", str(conf), *log], "net_arc", "valid")
    fails(capsys, ["train", "--task", "position", "--checkpoint", "-3", *log], "checkpoint")
    no_runs(tmp_path)


def test_resume_inputs(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    fails(capsys, ["train", "--resume", str(tmp_path / "missing")], "no run folder", "missing")
    junk = tmp_path / "junk"
    junk.mkdir()
    (junk / "x.zip").write_text("not a model")
    fails(capsys, ["train", "--resume", str(junk)], "not a run folder")
    meta = tmp_path / "sac" / "MagManTask-position-v0_1" / "MagManTask-position-v0"
    meta.mkdir(parents=True)
    (meta / "args.yml").write_text(yaml.safe_dump({"task": "position", "algo": "sac", "steps": 100}))
    (meta / "config.yml").write_text(yaml.safe_dump({"MagManTask/position-v0": {"policy": "MlpPolicy"}}))
    fails(capsys, ["train", "--resume", str(meta.parent)], "nothing to resume", "no complete checkpoint")


def test_report_baseline_and_view_inputs(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    fails(capsys, ["report", "--study", "nope", "--log-dir", str(tmp_path)], "no study 'nope'", "studies there")
    assert not (tmp_path / "sweeps" / "nope").exists()  # no empty database made on the way
    fails(capsys, ["report", "--study", "../etc", "--log-dir", str(tmp_path)], "study name")
    fails(capsys, ["report", "--runs", str(tmp_path / "missing"), "--log-dir", str(tmp_path)], "no run folder")
    fails(capsys, ["baseline", "--task", "position", "--episodes", "0"], "--episodes", ">= 1")
    fails(capsys, ["view", "--run", str(tmp_path / "missing"), "--web"], "no run folder")


def test_unreachable_postgresql(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    spec = tmp_path / "s.yml"
    spec.write_text(yaml.safe_dump({"study": "pg", "task": "position", "n_timesteps": 10, "seeds": [0],
                                    "grid": {"algo": ["sac"]}}))
    url = "postgresql+psycopg2://user:secret@127.0.0.1:1/nodb"
    err = fails(capsys, ["sweep", "--spec", str(spec), "--storage", url, "--log-dir", str(tmp_path)],
                "cannot open the storage", "127.0.0.1:1")
    assert "secret" not in err
    fails(capsys, ["report", "--study", "pg", "--storage", url], "cannot open the storage")


def test_sweep_launcher_after_a_killed_worker(tmp_path: Path, capsys: pytest.CaptureFixture,
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    import tasks.sweeps.sweep as sweep

    class Dead:
        def __init__(self, *args: object, **kwargs: object) -> None:
            self.code = -9 if kwargs["env"]["MAGMAN_WORKER"] == "1" else 0  # type: ignore[index]

        def wait(self) -> int:
            return self.code

    monkeypatch.setattr(sweep.subprocess, "Popen", Dead)
    spec = tmp_path / "s.yml"
    spec.write_text(yaml.safe_dump({"study": "k", "task": "position", "n_timesteps": 10, "seeds": [0],
                                    "grid": {"algo": ["sac"]}}))
    fails(capsys, ["sweep", "--spec", str(spec), "--workers", "2", "--log-dir", str(tmp_path)],
          "worker 1 was killed by SIGKILL", "run the same command")


def test_debug_shows_the_traceback_and_a_real_process_exits_2(tmp_path: Path) -> None:
    cmd = [sys.executable, "-m", "tasks.cli", "train", "--task", "position", "--steps", "-5", "--log-dir",
           str(tmp_path)]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and done.stderr.strip().splitlines() == [
        "train: error: steps (the run's total env steps) must be an integer >= 1 (got -5)"]
    done = subprocess.run([*cmd, "--debug"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "Traceback" in done.stderr
    no_runs(tmp_path)


def test_env_params_and_agent_records_read_exponent_numbers_as_numbers(tmp_path: Path) -> None:
    """``--param position_error_std=7e-4`` (``PARAMS=``) and a hand-written agent record's ``7e-4`` are the
    float 0.0007 (YAML 1.2), not the string "7e-4" that PyYAML's YAML 1.1 gave and the env refused."""
    from tasks.training.agent import Agent, parse_params

    params = parse_params(["position_error_std=7e-4", "delay=2", "objects=[ball20]"])
    assert params == {"position_error_std": 7e-4, "delay": 2, "objects": ["ball20"]}
    agent = Agent.open(ROOT / "benchmarks" / "agents" / "position" / "scratch" / "sac")
    assert agent.factory(None, parse_params(["position_error_std=7e-4"])).env_overrides["position_error_std"] == 7e-4
    folder = tmp_path / "agent"
    folder.mkdir()
    (folder / "model.zip").write_bytes(b"")
    (folder / "config.yml").write_text("MagManTask/position-v0: {policy: MlpPolicy, learning_rate: 3e-4}\n")
    (folder / "args.yml").write_text("task: position\nalgo: sac\nenv_overrides: {position_error_std: 7e-4}\n")
    hand = Agent.open(folder)
    assert hand.env_overrides == {"position_error_std": 7e-4} and hand.hyper["learning_rate"] == 3e-4
