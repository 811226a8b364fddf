"""Issue 27's faults of the learning benchmark and the Makefile: corrupt records are one line naming the file
(the table lists them and goes on; the scheduler leaves them alone and exits 1), STEPS < 1 is refused, a record
counts only at the setting's budget, workers die with their scheduler, stale pid files go, SIGTERM exits 143,
and make prints no storage password."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

import learning  # noqa: E402
from learning_record import RecordError, read_record, record_path, write_record  # noqa: E402

BUDGET = 300
HYPER = json.dumps({"learning_starts": 100, "batch_size": 16, "buffer_size": 2000,
                    "policy_kwargs": {"net_arch": [16, 16]}, "n_timesteps": BUDGET})


def _record(results: Path, steps: int, seed: int = 0) -> Path:
    """A valid record of position / sac trained to ``steps``."""
    score = {"setting": "position", "steps": steps, "episodes": 2, "first_seed": 1000, "params": {},
             "n_objects": None, "success_rate": 1.0, "final_loss": 0.001, "final_loss_median": 0.001,
             "normalised_score": None, "to_target_s": None}
    fields = {"steps": steps, "total": steps, "budget": steps, "demo_steps": 0, "policy": "SAC (2x16)",
              "wall_s": 12.0, "source": "test", "curve": {"steps": [100, 200], "reward": [-3.0, -1.0]}}
    write_record(results, "position", "sac", seed, fields, {"position": score})
    return record_path(results, "position", "sac", seed)


def _references(results: Path) -> None:
    """The classical reference the table needs, so that no test scores the PID."""
    results.mkdir(parents=True, exist_ok=True)
    key = "position|position|{}|2|1000"
    (results / "learning_references.yml").write_text(yaml.safe_dump(
        {key: {"policy": "pid", "success_rate": 1.0, "final_loss_median": 0.001, "normalised_score": None}}))


def _argv(base: Path, *extra: str) -> list[str]:
    return ["--settings", "position", "--algos", "sac", "--seeds", "1", "--workers", "1", "--episodes", "2",
            "--log-dir", str(base / "logs"), "--results", str(base / "results"), "--agents", str(base / "agents"),
            "--hyperparams", HYPER, "--poll", "0.2", "--no-figures", *extra]


def _row(base: Path) -> str:
    table = (base / "results" / "learning.md").read_text()
    return next(line for line in table.splitlines() if line.startswith("| position, 1 ball"))


# --- corrupt records -----------------------------------------------------------------------------------------
def _truncated(path: Path) -> str:
    text = path.read_text()
    return text[: text.index("curve:") + len("curve:\n  steps: [100, 200]")]  # cut inside the curve


CORRUPT = {
    "invalid YAML": lambda path: "steps: [1, 2\ntotal: 3\n",
    "truncated": _truncated,
    "missing steps": lambda path: path.read_text().replace("steps: 300\n", "", 1),
    "steps: lots": lambda path: path.read_text().replace("steps: 300\n", "steps: lots\n", 1),
    "empty": lambda path: "",
}


@pytest.mark.parametrize("kind", list(CORRUPT))
def test_a_corrupt_record_is_one_line_naming_its_file(tmp_path: Path, kind: str) -> None:
    path = _record(tmp_path, BUDGET)
    path.write_text(CORRUPT[kind](path))
    with pytest.raises(RecordError) as info:
        read_record(tmp_path, "position", "sac", 0)
    message = str(info.value)
    assert str(path) in message and "\n" not in message and ("corrupt" in message or "not valid YAML" in message)


@pytest.mark.parametrize("kind", ["steps: lots", "empty"])
def test_the_report_lists_a_corrupt_record_and_goes_on(tmp_path: Path, kind: str,
                                                       capsys: pytest.CaptureFixture) -> None:
    _references(tmp_path / "results")
    path = _record(tmp_path / "results", BUDGET)
    path.write_text(CORRUPT[kind](path))
    assert learning.main(_argv(tmp_path, "--report-only", "--no-score")) == 0
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert [line for line in err.splitlines() if line.strip()] == [
        line for line in err.splitlines() if line.startswith("warning: ") and str(path) in line]
    assert "0/1 done; seed 0 corrupt record" in _row(tmp_path) and "not started" not in _row(tmp_path)


def test_the_scheduler_leaves_a_corrupt_record_alone_and_exits_1(tmp_path: Path,
                                                                 capsys: pytest.CaptureFixture) -> None:
    _references(tmp_path / "results")
    path = _record(tmp_path / "results", BUDGET)
    path.write_text("steps: [1, 2\n")
    assert learning.main(_argv(tmp_path)) == 1
    err = capsys.readouterr().err
    assert "Traceback" not in err and str(path) in err
    assert path.read_text() == "steps: [1, 2\n"  # not overwritten, nothing trained
    assert not list((tmp_path / "logs").glob("seed_0/sac/MagManTask-*"))


def test_a_corrupt_references_file_is_one_line_and_status_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "learning_references.yml").write_text("- just\n- a list\n")
    assert learning.main(_argv(tmp_path, "--report-only", "--no-score")) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("learning.py: error: ") and "learning_references.yml" in err and "\n" not in err


# --- STEPS and the budget --------------------------------------------------------------------------------------
@pytest.mark.parametrize("steps", ["0", "-5"])
def test_steps_below_one_are_refused(tmp_path: Path, steps: str, capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as info:
        learning.main(_argv(tmp_path, "--steps", steps))
    assert info.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err == ("learning.py: error: --steps (STEPS) is every run's total of env steps, an integer >= 1 "
                   f"(got {steps})")
    assert not (tmp_path / "logs").exists() and not (tmp_path / "agents").exists()


def test_make_learn_refuses_steps_0(tmp_path: Path) -> None:
    proc = subprocess.run(["make", "-s", "-o", ".venv/.installed", "learn", "STEPS=0", "TASKS=position", "SEEDS=1"],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert "learning.py: error: --steps (STEPS)" in proc.stderr and "Traceback" not in proc.stderr


def test_a_record_of_another_budget_is_not_the_settings_result(tmp_path: Path) -> None:
    """A run trained with STEPS=200 records its budget: it is complete at 200, but not for a setting of 300 (the
    scheduler trains that again, the table does not count it)."""
    from learning_record import is_complete

    results = tmp_path / "results"
    _record(results, 200)
    record = read_record(results, "position", "sac", 0)
    assert record["budget"] == 200 and is_complete(record, 200) and not is_complete(record, BUDGET)
    assert not learning.recorded(results, "position", "sac", 0, BUDGET)
    assert learning.status_of(tmp_path / "logs", "position", "sac", 0, BUDGET, results) == ("recorded off budget",
                                                                                          None)
    _references(results)
    learning.write_report([learning.SETTINGS["position"]], ["sac"], [0], BUDGET, tmp_path / "logs", results, 2,
                          figures=False, score_missing=False)
    row = _row(tmp_path)
    assert "0/1 done; seed 0 recorded at 200 steps, not the budget of 300: not counted" in row
    assert row.split(" | ")[4:8] == ["300", "-", "-", "-"]  # steps, walls, result
    _record(results, BUDGET)  # at the budget it counts
    learning.write_report([learning.SETTINGS["position"]], ["sac"], [0], BUDGET, tmp_path / "logs", results, 2,
                          figures=False, score_missing=False)
    assert "1/1 done" in _row(tmp_path) and _row(tmp_path).split(" | ")[7].startswith("100% (100% - 100%")


def test_an_old_record_without_a_budget_has_its_total(tmp_path: Path) -> None:
    path = _record(tmp_path, BUDGET)
    path.write_text(path.read_text().replace("budget: 300\n", ""))
    assert learning.recorded(tmp_path, "position", "sac", 0, BUDGET)
    assert not learning.recorded(tmp_path, "position", "sac", 0, 2 * BUDGET)


# --- processes --------------------------------------------------------------------------------------------------
def _gone(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return True
    return state in ("Z", "X")  # a zombie nobody reaped yet has stopped


def test_a_stale_pid_file_is_removed(tmp_path: Path) -> None:
    pid_file = learning.job_pid(tmp_path, "position", "sac", 0)
    pid_file.parent.mkdir(parents=True)
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    pid_file.write_text(f"{dead.pid}\n")
    assert learning.status_of(tmp_path, "position", "sac", 0, BUDGET) == ("not started", None)
    assert not pid_file.exists()
    pid_file.write_text(f"{os.getpid()} 1\n")  # a live pid that is another process than the one started
    assert not learning._alive(pid_file) and not pid_file.exists()
    learning.write_pid(pid_file, os.getpid())  # this very process: alive, kept
    assert learning._alive(pid_file) and pid_file.exists()
    zombie = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(0.5)"])
    learning.write_pid(pid_file, zombie.pid)
    while not _gone(zombie.pid):  # it ends, and nobody reaps it yet (as when its scheduler was killed)
        time.sleep(0.05)
    assert not learning._alive(pid_file) and not pid_file.exists()
    zombie.wait()


def _scheduler(tmp_path: Path) -> tuple[subprocess.Popen, int]:
    """A scheduler with one long worker; returns it and its worker's pid once the worker runs."""
    hyper = HYPER.replace(f'"n_timesteps": {BUDGET}', '"n_timesteps": 1000000')
    argv = [a if a != HYPER else hyper for a in _argv(tmp_path)]
    proc = subprocess.Popen([sys.executable, str(ROOT / "benchmarks" / "learning.py"), *argv], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    pid_file = learning.job_pid(tmp_path / "logs", "position", "sac", 0)
    deadline = time.time() + 120
    while not pid_file.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.1)
    assert pid_file.exists(), proc.communicate()[0]
    time.sleep(1.0)  # the worker is past its start
    return proc, int(pid_file.read_text().split()[0])


def _wait_gone(pid: int, seconds: float = 60.0) -> bool:
    deadline = time.time() + seconds
    while not _gone(pid) and time.time() < deadline:
        time.sleep(0.2)
    return _gone(pid)


def test_a_worker_dies_with_its_killed_scheduler_and_its_pid_file_goes(tmp_path: Path) -> None:
    proc, worker = _scheduler(tmp_path)
    try:
        proc.kill()  # kill -9: no chance to stop its worker itself
        proc.wait(timeout=30)
        assert _wait_gone(worker), "the worker outlived its scheduler"
    finally:
        if not _gone(worker):
            os.kill(worker, signal.SIGKILL)
    pid_file = learning.job_pid(tmp_path / "logs", "position", "sac", 0)
    assert pid_file.exists()  # left by the killed scheduler ...
    assert learning.status_of(tmp_path / "logs", "position", "sac", 0, BUDGET)[0] != "running"
    assert not pid_file.exists()  # ... and removed as stale
    assert not (tmp_path / "agents").exists()


def test_sigterm_stops_the_workers_and_the_scheduler_exits_143(tmp_path: Path) -> None:
    proc, worker = _scheduler(tmp_path)
    try:
        proc.send_signal(signal.SIGTERM)
        out, _ = proc.communicate(timeout=150)
        assert proc.returncode == 143, out
        assert "stopped by SIGTERM" in out and "Traceback" not in out
        assert _wait_gone(worker, 10.0)
    finally:
        if proc.poll() is None:
            proc.kill()
        if not _gone(worker):
            os.kill(worker, signal.SIGKILL)
    assert not learning.job_pid(tmp_path / "logs", "position", "sac", 0).exists()


# --- the Makefile -------------------------------------------------------------------------------------------------
def _fake_python(tmp_path: Path) -> Path:
    fake = tmp_path / "fake-python"
    fake.write_text('#!/bin/sh\necho "storage=$MAGMAN_STORAGE args=$*"\n')
    fake.chmod(0o755)
    return fake


@pytest.mark.parametrize("target", [["sweep"], ["report", "STUDY=s"]])
def test_make_prints_no_storage_password(tmp_path: Path, target: list[str]) -> None:
    url = "postgresql://magman:s3cret-pw@db.example:5432/optuna"
    proc = subprocess.run(["make", "-o", ".venv/.installed", *target, f"STORAGE={url}",
                           f"PY={_fake_python(tmp_path)}"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    printed = [line for line in proc.stdout.splitlines() if "tasks.cli" in line and not line.startswith("storage=")]
    ran = [line for line in proc.stdout.splitlines() if line.startswith("storage=")]
    assert printed and "s3cret" not in "\n".join(printed) + proc.stderr
    assert ran == [f"storage={url} args=-m tasks.cli {target[0]}" + ran[0].split(target[0], 1)[1]]
    assert "--storage" not in ran[0]


@pytest.mark.parametrize("given, seed", [(["RESUME=logs/sac/x_1"], None), (["RESUME=logs/sac/x_1", "SEED=5"], "5"),
                                         ([], "0"), (["SEED=3"], "3")])
def test_make_train_passes_the_seed_only_when_given_or_new(given: list[str], seed: str | None) -> None:
    proc = subprocess.run(["make", "-n", "-o", ".venv/.installed", "train", *given], cwd=ROOT, capture_output=True,
                          text=True, timeout=60)
    line = " ".join(proc.stdout.replace("\\\n", " ").split())
    assert "tasks.cli train" in line
    assert ("--seed" not in line) if seed is None else (f"--seed {seed}" in line)
