"""Checkpoints: kill -9 mid-run then resume loses at most one checkpoint interval, SIGTERM saves, a failed
resume leaves the run folder byte for byte as it was, and a resume appends to the history."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

pytest.importorskip("stable_baselines3")

from tasks import cli  # noqa: E402
from tasks.training.run_folder import RunFolder  # noqa: E402
from tasks.training.train import train  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
TINY = {"learning_starts": 40, "batch_size": 16, "buffer_size": 3000, "policy_kwargs": {"net_arch": [16]}}
TINY_ARGS = ["--hyperparams", "learning_starts=40", "batch_size=16", "buffer_size=3000",
             "policy_kwargs=dict(net_arch=[16])"]
INTERVAL = 300


def start_training(log_dir: Path) -> subprocess.Popen:
    """A long CLI run of the coil task (episodes of at most 100 steps) checkpointing every INTERVAL steps."""
    cmd = [sys.executable, "-m", "tasks.cli", "train", "--task", "coil", "--steps", "100000", "--checkpoint",
           str(INTERVAL), "--eval-freq", "100000", "--log-dir", str(log_dir), "--no-rerun", "--no-progress",
           *TINY_ARGS]
    return subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def wait_for_checkpoint(run: Path, steps: int, proc: subprocess.Popen, timeout: float = 180.0) -> None:
    deadline = time.time() + timeout
    while not (run / "checkpoints" / f"{steps:010d}" / "state.yml").exists():
        assert proc.poll() is None, proc.communicate()[0][-2000:]
        assert time.time() < deadline, "no checkpoint in time"
        time.sleep(0.2)


def monitor_steps(run: Path) -> int:
    rows = np.genfromtxt(run / "0.monitor.csv", delimiter=",", skip_header=2, usecols=(1,), ndmin=1)
    return int(np.sum(rows))


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() if p.is_file() else b"<dir>"
            for p in sorted(folder.rglob("*"))}


def newest_checkpoint_steps(run: Path) -> int:
    done = [int(p.parent.name) for p in (run / "checkpoints").glob("*/state.yml")]
    return max(done, default=0)


def test_kill_9_then_resume_loses_at_most_one_checkpoint_interval(tmp_path: Path) -> None:
    from tasks.errors import UsageError

    proc = start_training(tmp_path)
    run = tmp_path / "sac" / "MagManTask-coil-v0_1"
    wait_for_checkpoint(run, 2 * INTERVAL, proc)
    # one process per run folder: a resume while the run trains is refused, naming the process
    with pytest.raises(UsageError, match=f"in use by process {proc.pid}"):
        train(None, steps=2 * INTERVAL + 50, resume=run, progress_bar=False, rerun=False)
    deadline = time.time() + 120
    while monitor_steps(run) <= newest_checkpoint_steps(run):  # an episode logged after the newest checkpoint
        assert proc.poll() is None and time.time() < deadline
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=60)
    finished = monitor_steps(run)  # env steps of the episodes that ended before the kill
    before = (run / "0.monitor.csv").read_text().splitlines()
    folder = RunFolder.open(run)
    ckpt = folder.latest_checkpoint()
    # the kill came after `finished` and before `finished + 100` steps (episodes of at most 100 steps), and
    # checkpoints fall on multiples of INTERVAL: the newest is at most one interval behind the kill
    assert ckpt.steps % INTERVAL == 0 and ckpt.steps >= 2 * INTERVAL
    assert ckpt.steps + INTERVAL >= finished + 100 and finished > ckpt.steps
    run2 = train(None, steps=ckpt.steps + 100, resume=run, progress_bar=False, rerun=False)
    assert run2 == run
    from stable_baselines3 import SAC

    model = SAC.load(folder.model)
    assert model.num_timesteps == ckpt.steps + 100
    model.load_replay_buffer(folder.replay_buffer)
    assert model.replay_buffer.size() == ckpt.steps + 100  # the buffer came back with the model
    after = (run / "0.monitor.csv").read_text().splitlines()
    kept = 2 + ckpt.monitor_rows["0.monitor.csv"]  # the header and the episodes up to the checkpoint
    assert after[:kept] == before[:kept] and len(after) > kept  # the killed session's later episodes are cut
    assert monitor_steps(run) <= ckpt.steps + 100  # the monitor file counts no step twice
    t = np.genfromtxt(run / "0.monitor.csv", delimiter=",", skip_header=2, usecols=(2,), ndmin=1)
    assert np.all(np.diff(t) >= 0)  # its clock goes on across the resume
    timing = folder.read_timing()
    assert timing["num_timesteps"] == ckpt.steps + 100 and len(timing["segments"]) == 2
    assert [c.steps for c in folder.checkpoints()][-1] == ckpt.steps + 100
    assert not [p for p in run.rglob("*") if ".tmp-" in p.name] and not (run / ".lock").exists()


def test_sigterm_saves_a_checkpoint_and_exits_143(tmp_path: Path) -> None:
    proc = start_training(tmp_path)
    run = tmp_path / "sac" / "MagManTask-coil-v0_1"
    wait_for_checkpoint(run, INTERVAL, proc)
    time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    out, _ = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGTERM, out[-2000:]  # a stopped run is not a finished one
    assert "terminated (SIGTERM)" in out and "exit status 143" in out and "Traceback" not in out
    folder = RunFolder.open(run)
    steps = folder.read_timing()["num_timesteps"]
    assert steps > INTERVAL and folder.latest_checkpoint().steps == steps  # saved at the signal, not before
    assert not list(folder.checkpoint_dir.glob(".tmp-*"))


def test_a_failed_resume_leaves_the_folder_as_it_was(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    run = train("position", "sac", steps=60, log_dir=tmp_path, eval_freq=50, eval_episodes=1, progress_bar=False,
                hyper_overrides=TINY, rerun=False, checkpoint_freq=0, recipe="scratch")
    folder = RunFolder.open(run)

    def refused(*args: str, match: str) -> None:
        before = snapshot(run)
        with pytest.raises(SystemExit) as exc:
            cli.main(["train", "--resume", str(run), "--no-rerun", "--no-progress", *args])
        err = capsys.readouterr().err
        assert exc.value.code == 2 and len(err.strip().splitlines()) == 1 and match in err, err
        assert "Traceback" not in err
        assert snapshot(run) == before

    refused("--algo", "ddpg", match="was trained with algo 'sac'")
    refused("--task", "coil", match="was trained with task 'position'")
    refused("--steps", "60", match="already has 60 env steps")
    buffer = folder.latest_checkpoint().replay_buffer
    buffer.write_bytes(buffer.read_bytes()[:1000])  # truncated
    refused("--steps", "100", match="truncated")
    folder.args_file.write_text("{not yaml")
    refused("--steps", "100", match="corrupt")


def test_resume_takes_the_newest_complete_checkpoint(tmp_path: Path) -> None:
    run = train("position", "sac", steps=120, log_dir=tmp_path, eval_freq=1000, eval_episodes=1,
                progress_bar=False, hyper_overrides=TINY, rerun=False, checkpoint_freq=50, recipe="scratch")
    folder = RunFolder.open(run)
    assert [c.steps for c in folder.checkpoints()] == [100, 120]  # the newest two are kept
    newest = folder.checkpoints()[-1]
    newest.replay_buffer.write_bytes(b"")  # a kill mid-copy, say
    assert folder.latest_checkpoint().steps == 100
    train(None, steps=150, resume=run, progress_bar=False, rerun=False)
    state = yaml.safe_load((folder.checkpoints()[-1].path / "state.yml").read_text())
    assert state["num_timesteps"] == 150 and state["segments"][-1]["start_step"] == 100
