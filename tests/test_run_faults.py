"""Faults that lost or corrupted a run's data (issue #27): the monitor file and the evaluations cut back to the
resumed checkpoint, the evaluation schedule on the run's steps, one process per run folder, no temporary
files left, a truncated ``evaluations.npz`` or a corrupted checkpoint that no longer blocks a resume; and the
command line's bad inputs and exit statuses (numbers in ``--hyperparams``, a resume with another seed,
``--threads -1``, Ctrl-C, SIGTERM).

The runs are tiny (a few hundred env steps of ``coil``, whose episodes last 100 steps) and learn nothing
(``learning_starts`` above the budget): what is tested is the run folder, not the policy."""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from tasks import cli  # noqa: E402
from tasks.errors import UsageError  # noqa: E402
from tasks.training.run_folder import RunFolder  # noqa: E402
from tasks.training.train import parse_hyperparams, train  # noqa: E402
from tasks.yaml_io import load_file  # noqa: E402

#: no gradient step within these budgets: only the run folder's bookkeeping is exercised
FAST = {"learning_starts": 100_000, "batch_size": 16, "buffer_size": 2000, "policy_kwargs": {"net_arch": [16]}}
QUIET = {"progress_bar": False, "rerun": False}


def new_run(log_dir: Path, steps: int, checkpoint: int = 0, eval_freq: int = 100_000, task: str = "coil") -> Path:
    return train(task, "sac", steps=steps, log_dir=log_dir, eval_freq=eval_freq, eval_episodes=1,
                 hyper_overrides=FAST, checkpoint_freq=checkpoint, recipe="scratch", **QUIET)


def resume(run: Path, steps: int, checkpoint: int = 0, eval_freq: int = 100_000) -> Path:
    return train(None, steps=steps, resume=run, eval_freq=eval_freq, checkpoint_freq=checkpoint, **QUIET)


def monitor_rows(run: Path) -> np.ndarray:
    """(reward, length, t) of every episode row of ``0.monitor.csv``."""
    return np.genfromtxt(run / "0.monitor.csv", delimiter=",", skip_header=2, usecols=(0, 1, 2), ndmin=2)


def kill_before(run: Path, steps: int) -> None:
    """What a ``kill -9`` just before the checkpoint at ``steps`` leaves: the files written up to the kill,
    without that checkpoint."""
    import shutil

    shutil.rmtree(run / "checkpoints" / f"{steps:010d}")


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() if p.is_file() else b"<dir>"
            for p in sorted(folder.rglob("*"))}


def temporaries(run: Path) -> list[str]:
    return sorted(str(p.relative_to(run)) for p in run.rglob("*") if ".tmp-" in p.name)


def resumes(run: Path) -> list[dict[str, Any]]:
    return RunFolder.open(run).read_args()["resumes"]


def test_resume_cuts_the_monitor_back_to_the_checkpoint_and_its_clock_goes_on(tmp_path: Path) -> None:
    run = new_run(tmp_path, steps=200, checkpoint=100)
    kill_before(run, 200)  # the second episode (steps 100-200) is in the monitor file, not in a checkpoint
    first = monitor_rows(run)
    assert first[:, 1].sum() == 200
    time.sleep(1.0)
    resumed_at = time.time()
    resume(run, steps=200)
    rows = monitor_rows(run)
    assert rows[:, 1].sum() == 200  # 100 steps from the first session, 100 from the resumed one: none twice
    np.testing.assert_array_equal(rows[:1], first[:1])
    assert np.all(np.diff(rows[:, 2]) >= 0)  # `t` keeps growing across the resume
    start = RunFolder.open(run).monitor_start()
    assert start is not None and start + rows[-1, 2] >= resumed_at  # and counts from the run's start


def test_the_evaluation_schedule_goes_on_across_resumes(tmp_path: Path) -> None:
    run = new_run(tmp_path, steps=60, eval_freq=100)  # evaluated at its end (60)
    resume(run, steps=130, eval_freq=100)
    resume(run, steps=200, eval_freq=100)  # sessions shorter than eval_freq: still evaluated at 100 and 200
    evaluations = np.load(run / "evaluations.npz")
    assert list(evaluations["timesteps"]) == [60, 100, 200]
    assert evaluations["results"].shape == (3, 1) and evaluations["successes"].shape == (3, 1)
    assert (run / "best_model.zip").exists()


def test_resume_cuts_the_evaluations_back_to_the_checkpoint(tmp_path: Path) -> None:
    run = new_run(tmp_path, steps=200, checkpoint=100, eval_freq=100)
    kill_before(run, 200)
    assert list(np.load(run / "evaluations.npz")["timesteps"]) == [100, 200]
    resume(run, steps=150, eval_freq=100)  # no evaluation in this session
    assert list(np.load(run / "evaluations.npz")["timesteps"]) == [100]  # the one at 200 was never trained


def test_a_truncated_evaluations_file_does_not_block_resume(tmp_path: Path,
                                                            capsys: pytest.CaptureFixture) -> None:
    run = new_run(tmp_path, steps=100, eval_freq=100)
    evaluations = run / "evaluations.npz"
    evaluations.write_bytes(evaluations.read_bytes()[:200])  # a kill while SB3 wrote it in place
    resume(run, steps=120, eval_freq=100)
    assert list(np.load(evaluations)["timesteps"]) == [100]  # rebuilt from the checkpoint's copy
    assert len(resumes(run)) == 1
    # a checkpoint without a copy (written before copies were taken): the corrupt file is named and set aside
    folder = RunFolder.open(run)
    ckpt = folder.latest_checkpoint()
    state = load_file(ckpt.path / "state.yml")
    for key in ("files", "sha256"):
        del state[key]["evaluations.npz"]
    import yaml

    (ckpt.path / "state.yml").write_text(yaml.safe_dump(state))
    (ckpt.path / "evaluations.npz").unlink()
    evaluations.write_bytes(evaluations.read_bytes()[:200])
    capsys.readouterr()
    resume(run, steps=140, eval_freq=100)
    err = capsys.readouterr().err
    assert f"{evaluations} is truncated or corrupt" in err and len(err.strip().splitlines()) == 1, err
    assert (run / "evaluations.npz.corrupt").exists() and not evaluations.exists()
    assert len(resumes(run)) == 2


def test_a_resume_that_fails_after_the_checkpoint_loaded_changes_nothing(tmp_path: Path,
                                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    from stable_baselines3.common import callbacks

    run = new_run(tmp_path, steps=100, eval_freq=100)
    before = snapshot(run)

    def broken(*args: Any, **kwargs: Any) -> None:
        raise RuntimeError("no evaluation env")

    monkeypatch.setattr(callbacks.EvalCallback, "__init__", broken)
    with pytest.raises(RuntimeError, match="no evaluation env"):
        resume(run, steps=120)
    assert snapshot(run) == before  # no `resumes` entry for an attempt that did not start
    assert resumes(run) == []


def test_one_process_per_run_folder(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    run = new_run(tmp_path, steps=50)
    with RunFolder.open(run).lock():  # another training process holds it
        before = snapshot(run)
        with pytest.raises(SystemExit) as exc:
            cli.main(["train", "--resume", str(run), "--steps", "80", "--no-rerun", "--no-progress"])
        err = capsys.readouterr().err
        assert exc.value.code == 2 and len(err.strip().splitlines()) == 1, err
        assert f"in use by process {os.getpid()}" in err and "Traceback" not in err
        assert snapshot(run) == before
    assert not (run / ".lock").exists()  # released: the lock file goes with its holder
    resume(run, steps=80)
    assert RunFolder.open(run).latest_checkpoint().steps == 80


def test_no_temporary_file_is_left_behind(tmp_path: Path) -> None:
    run = new_run(tmp_path, steps=100, checkpoint=50, eval_freq=50)  # ends on a checkpoint multiple
    assert temporaries(run) == []
    (run / ".0.monitor.csv.tmp-999999").write_text("left by a killed session")
    (run / "checkpoints" / ".tmp-120-999999").mkdir()
    resume(run, steps=150, checkpoint=50)
    assert temporaries(run) == []
    folder = RunFolder.open(run)
    assert os.path.samefile(folder.model, folder.latest_checkpoint().model)


def corrupt(path: Path) -> None:
    """Flip bytes in the middle of ``path``, keeping its size."""
    data = bytearray(path.read_bytes())
    middle = len(data) // 2
    data[middle: middle + 64] = bytes(b ^ 0xFF for b in data[middle: middle + 64])
    path.write_bytes(bytes(data))


def test_a_corrupt_checkpoint_falls_back_to_the_intact_one(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    run = new_run(tmp_path, steps=120, checkpoint=50)
    folder = RunFolder.open(run)
    assert [c.steps for c in folder.checkpoints()] == [100, 120]
    newest = folder.checkpoints()[-1]
    corrupt(newest.model)  # same size: only the checksum tells
    assert "SHA-256" in (newest.problem() or "") and folder.latest_checkpoint().steps == 100
    capsys.readouterr()
    resume(run, steps=150, checkpoint=50)
    err = capsys.readouterr().err
    assert "model.zip is corrupt" in err and "resuming from the previous intact checkpoint" in err, err
    assert len(err.strip().splitlines()) == 1
    # rotation kept the intact one and dropped the corrupt one
    assert [c.steps for c in folder.checkpoints()] == [100, 150]
    assert all(c.problem(fresh=True) is None for c in folder.checkpoints())
    state = folder.latest_checkpoint().state
    assert state["segments"][-1]["start_step"] == 100


def test_a_corrupt_checkpoint_at_the_step_reached_again_is_rewritten(tmp_path: Path) -> None:
    from stable_baselines3 import SAC

    run = new_run(tmp_path, steps=120, checkpoint=50)
    folder = RunFolder.open(run)
    corrupt(folder.checkpoints()[-1].replay_buffer)
    resume(run, steps=120)  # from 100, back to 120: the corrupt checkpoint at 120 is replaced
    ckpt = folder.latest_checkpoint(fresh=True)
    assert ckpt.steps == 120 and ckpt.problem(fresh=True) is None and ckpt.state["segments"][-1]["start_step"] == 100
    model = SAC.load(folder.model)
    model.load_replay_buffer(folder.replay_buffer)
    assert model.num_timesteps == 120 and model.replay_buffer.size() == 120


def test_hyperparams_read_numbers_as_numbers() -> None:
    from tasks.catalogue.configs import task_hyperparams, validate_hyperparams

    parsed = parse_hyperparams(["learning_rate=1e-3", "batch_size=16", "tau=5E-3", "gamma=.99", "policy=MlpPolicy"])
    assert parsed == {"learning_rate": 0.001, "batch_size": 16, "tau": 0.005, "gamma": 0.99, "policy": "MlpPolicy"}
    assert isinstance(parsed["batch_size"], int)
    validate_hyperparams("sac", {**task_hyperparams("sac", "position"), **parsed}, "test")


def refused(capsys: pytest.CaptureFixture, argv: list[str], match: str) -> str:
    with pytest.raises(SystemExit) as exc:
        cli.main(argv)
    err = capsys.readouterr().err
    assert exc.value.code == 2 and len(err.strip().splitlines()) == 1 and match in err, err
    assert "Traceback" not in err
    return err


def test_a_resume_with_another_seed_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    run = train("coil", "sac", seed=3, steps=20, log_dir=tmp_path, hyper_overrides=FAST, **QUIET)
    before = snapshot(run)
    refused(capsys, ["train", "--resume", str(run), "--seed", "5", "--steps", "40"],
            match="was trained with seed 3, not 5")
    refused(capsys, ["train", "--resume", str(run), "--seed", "3", "--steps", "20"],
            match="already has 20 env steps")  # its own seed may be given
    assert snapshot(run) == before
    with pytest.raises(UsageError, match="seed 3, not 0"):
        train(None, seed=0, steps=40, resume=run, **QUIET)


def test_negative_threads_are_refused(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from tasks.training.threads import set_threads, thread_env

    for argv in (["train", "--task", "coil", "--threads", "-1"], ["train", "--task", "coil", "--threads=-2"]):
        refused(capsys, [*argv, "--steps", "1", "--log-dir", str(tmp_path), "--no-rerun", "--no-progress"],
                match="must be an integer >= 0")
    assert list(tmp_path.iterdir()) == []
    for call in (set_threads, thread_env):
        with pytest.raises(UsageError, match="must be an integer >= 0"):
            call(-1)
    assert thread_env(0) == {}


@pytest.mark.parametrize("command", ["evaluate", "train", "report"])
def test_ctrl_c_in_any_command_is_one_line_and_exit_130(command: str, capsys: pytest.CaptureFixture,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    def interrupted(argv: list[str]) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "_command", lambda name: interrupted)
    code = None
    try:
        cli.main([command, "--agent", "benchmarks/agents/position/scratch/sac"])
    except SystemExit as exc:
        code = exc.code
    except KeyboardInterrupt:  # what a user saw as a traceback
        pytest.fail("KeyboardInterrupt escaped the command line")
    err = capsys.readouterr().err
    assert code == 130 and err.strip() == f"{command}: interrupted", err
