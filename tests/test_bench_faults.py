"""Issue 27's faults of the learning benchmark and the Makefile, on the matrix and the job queue of issue 28: corrupt
records are one line naming the file (the report lists them and goes on; a worker leaves them alone and exits 1),
STEPS < 1 is refused, a record counts only at the row's budget, a claim whose heartbeat went stale is taken over,
two workers and a kill -9 lose no cell and run none twice (SQLite, and PostgreSQL where a server is given), workers
die with their scheduler and give their cell back, SIGTERM exits 143 and Ctrl-C 130, and make prints no storage
password."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest
import yaml

from tasks.learning import cli
from tasks.learning.matrix import Cell, load_matrix
from tasks.learning.records import RecordError, is_complete, read_record, record_path, write_record
from tasks.learning.report import write_report
from tasks.learning.runner import recorded, status_of
from tasks.sweeps.scheduler import Heartbeat, JobQueue, sqlite_url

ROOT = Path(__file__).resolve().parent.parent
BUDGET = 300
HYPER = json.dumps({"learning_starts": 100, "batch_size": 16, "buffer_size": 2000,
                    "policy_kwargs": {"net_arch": [16, 16]}, "n_timesteps": BUDGET})
CELL = Cell("position", "scratch", "sac", 0)
ROW = load_matrix()["position"]


def _record(results: Path, steps: int, seed: int = 0) -> Path:
    """A valid record of position / scratch / sac trained to ``steps``."""
    score = {"setting": "position", "steps": steps, "episodes": 2, "first_seed": 1000, "params": {},
             "n_objects": None, "success_rate": 1.0, "final_loss": 0.001, "final_loss_median": 0.001,
             "normalised_score": None, "to_target_s": None}
    fields = {"steps": steps, "total": steps, "budget": steps, "demo_steps": 0, "policy": "SAC (2x16)",
              "wall_s": 12.0, "source": "test", "curve": {"steps": [100, 200], "reward": [-3.0, -1.0]}}
    write_record(results, "position", "scratch", "sac", seed, fields, {"position": score})
    return record_path(results, "position", "scratch", "sac", seed)


def _references(results: Path) -> None:
    """The classical reference the report needs, so that no test scores the PID."""
    results.mkdir(parents=True, exist_ok=True)
    key = "position|position|{}|2|1000"
    (results / "learning_references.yml").write_text(yaml.safe_dump(
        {key: {"policy": "pid", "success_rate": 1.0, "final_loss_median": 0.001, "normalised_score": None}}))


def _argv(base: Path, *extra: str, hyper: str = HYPER, seeds: int = 1) -> list[str]:
    return ["--settings", "position", "--recipes", "scratch", "--algos", "sac", "--seeds", str(seeds), "--workers", "1",
            "--episodes", "2",
            "--log-dir", str(base / "logs"), "--results", str(base / "results"), "--agents", str(base / "agents"),
            "--hyperparams", hyper, "--poll", "0.2", "--no-figures", *extra]


def _row(base: Path) -> str:
    """The position row of the position task's page."""
    page = (base / "results" / "learning" / "position.md").read_text()
    return next(line for line in page.splitlines() if line.startswith("| position, 1 ball"))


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
        read_record(tmp_path, "position", "scratch", "sac", 0)
    message = str(info.value)
    assert str(path) in message and "\n" not in message and ("corrupt" in message or "not valid YAML" in message)


@pytest.mark.parametrize("kind", ["steps: lots", "empty"])
def test_the_report_lists_a_corrupt_record_and_goes_on(tmp_path: Path, kind: str,
                                                       capsys: pytest.CaptureFixture) -> None:
    _references(tmp_path / "results")
    path = _record(tmp_path / "results", BUDGET)
    path.write_text(CORRUPT[kind](path))
    assert cli.main(_argv(tmp_path, "--report-only", "--no-score")) == 0
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert [line for line in err.splitlines() if line.strip()] == [
        line for line in err.splitlines() if line.startswith("warning: ") and str(path) in line]
    assert "0/1 done; seed 0 corrupt record" in _row(tmp_path) and "not started" not in _row(tmp_path)


def test_the_worker_leaves_a_corrupt_record_alone_and_exits_1(tmp_path: Path, capfd: pytest.CaptureFixture) -> None:
    _references(tmp_path / "results")
    path = _record(tmp_path / "results", BUDGET)
    path.write_text("steps: [1, 2\n")
    assert cli.main(_argv(tmp_path)) == 1
    err = capfd.readouterr().err
    assert "Traceback" not in err and str(path) in err
    assert path.read_text() == "steps: [1, 2\n"  # not overwritten, nothing trained
    assert not list((tmp_path / "logs").glob("seed_0/scratch/sac/MagManTask-*"))
    job = JobQueue(sqlite_url(tmp_path / "logs" / "queue.db"), cli.QUEUE).jobs()[CELL.key]
    assert job.state == "failed" and str(path) in (job.error or "")


def test_a_corrupt_references_file_is_one_line_and_status_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "learning_references.yml").write_text("- just\n- a list\n")
    assert cli.main(_argv(tmp_path, "--report-only", "--no-score")) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("learning.py: error: ") and "learning_references.yml" in err and "\n" not in err


# --- STEPS and the budget --------------------------------------------------------------------------------------
@pytest.mark.parametrize("steps", ["0", "-5"])
def test_steps_below_one_are_refused(tmp_path: Path, steps: str, capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as info:
        cli.main(_argv(tmp_path, "--steps", steps))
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


def test_a_record_of_another_budget_is_not_the_rows_result(tmp_path: Path) -> None:
    """A run trained with STEPS=200 records its budget: it is complete at 200, but not for a row of 300 (the
    scheduler trains that again, the report does not count it)."""
    results = tmp_path / "results"
    _record(results, 200)
    record = read_record(results, "position", "scratch", "sac", 0)
    assert record["budget"] == 200 and is_complete(record, 200) and not is_complete(record, BUDGET)
    assert not recorded(results, CELL, BUDGET)
    assert status_of(tmp_path / "logs", CELL, BUDGET, results) == ("recorded off budget", None)
    _references(results)
    write_report([ROW], ["sac"], 1, BUDGET, tmp_path / "logs", results, 2, figures=False, score_missing=False)
    row = _row(tmp_path)
    assert "0/1 done; seed 0 recorded at 200 steps, not the budget of 300: not counted" in row
    assert row.split(" | ")[4:8] == ["300", "-", "-", "-"]  # steps, walls, result
    summary = (results / "learning.md").read_text()
    assert "| [position](learning/position.md) |" in summary and "not run" in summary
    _record(results, BUDGET)  # at the budget it counts
    write_report([ROW], ["sac"], 1, BUDGET, tmp_path / "logs", results, 2, figures=False, score_missing=False)
    assert "1/1 done" in _row(tmp_path) and _row(tmp_path).split(" | ")[7].startswith("100% (100% - 100%")


def test_an_old_record_without_a_budget_has_its_total(tmp_path: Path) -> None:
    path = _record(tmp_path, BUDGET)
    path.write_text(path.read_text().replace("budget: 300\n", ""))
    assert recorded(tmp_path, CELL, BUDGET)
    assert not recorded(tmp_path, CELL, 2 * BUDGET)


# --- claims, heartbeats, take-over ------------------------------------------------------------------------------
def test_a_stale_heartbeat_is_taken_over(tmp_path: Path) -> None:
    """What replaced the pid files: a cell is held while its worker's heartbeat is fresh (the report says
    running), and taken over by another worker once the heartbeat is older than ``stale_s``; the first worker's
    heartbeat then finds its claim lost."""
    queue = JobQueue(sqlite_url(tmp_path / "queue.db"), "learning")
    assert queue.add([CELL.key, "other"]) == 2 and queue.add([CELL.key]) == 0
    stale_s = 0.6
    assert queue.claim("a:1", stale_s, [CELL.key]) == CELL.key
    with Heartbeat(queue, CELL.key, "a:1", every_s=0.1) as beat:
        time.sleep(3 * stale_s)  # alive: its stamps keep the cell
        assert queue.claim("b:2", stale_s, [CELL.key]) is None
        assert queue.running(stale_s) == {CELL.key}
        assert status_of(tmp_path / "logs", CELL, BUDGET, running=queue.running(stale_s))[0] == "running"
        assert not beat.lost.is_set()
    time.sleep(1.5 * stale_s)  # its worker stopped stamping (killed)
    assert queue.running(stale_s) == set()
    assert status_of(tmp_path / "logs", CELL, BUDGET, running=queue.running(stale_s)) == ("not started", None)
    assert queue.claim("b:2", stale_s, [CELL.key]) == CELL.key
    job = queue.jobs()[CELL.key]
    assert (job.state, job.worker, job.attempts) == ("running", "b:2", 2)
    assert not queue.beat(CELL.key, "a:1") and queue.beat(CELL.key, "b:2")
    with Heartbeat(queue, CELL.key, "a:1", every_s=0.05) as beat:
        assert beat.lost.wait(2.0)  # the old worker, were it alive after all, learns the cell is not its own
    queue.finish(CELL.key, "b:2", "result")
    assert queue.claim("c:3", 0.0, [CELL.key]) is None  # a done cell is never claimed again, however old its stamp
    assert queue.claim("c:3", 60.0) == "other" and queue.claim("d:4", 60.0) is None


def _worker_pid(job: object) -> int:
    return int(str(job.worker).rsplit(":", 1)[1])  # type: ignore[attr-defined]


def _two_workers_and_a_kill(tmp_path: Path, url: str) -> None:
    """Two workers on two cells of 200 steps; one is killed (SIGKILL) while it holds a cell. The other finishes its
    own and takes the killed one's over once its heartbeat is stale: at the end every cell is done and recorded,
    each finished once."""
    budget = 200
    hyper = json.dumps({**json.loads(HYPER), "learning_starts": 50, "n_timesteps": budget})
    queue_name = f"learning-test-{uuid.uuid4().hex[:8]}"
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MAGMAN_LEARN_HEARTBEAT": "0.5", "MAGMAN_LEARN_STALE": "3",
           "MAGMAN_LEARN_QUEUE": queue_name}
    env.pop("MAGMAN_WORKER_PARENT", None)
    cmd = [sys.executable, "-m", "tasks.learning.cli", "--worker", *_argv(tmp_path, "--episodes", "1", hyper=hyper,
                                                                          seeds=2), "--storage", url]
    outs = [tmp_path / f"worker_{k}.out" for k in range(2)]
    procs = [subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=out.open("w"), stderr=subprocess.STDOUT)
             for out in outs]
    queue = JobQueue(url, queue_name)
    keys = [Cell("position", "scratch", "sac", seed).key for seed in range(2)]
    victim, held = procs[0], None
    try:
        deadline = time.time() + 120
        while held is None and time.time() < deadline and victim.poll() is None:
            mine = [k for k, j in queue.jobs().items()
                    if j.state == "running" and j.worker == f"{socket.gethostname()}:{victim.pid}"]
            held = mine[0] if mine else None
            time.sleep(0.05)
        assert held is not None, outs[0].read_text()
        time.sleep(1.0)  # inside its run
        victim.send_signal(signal.SIGKILL)
        victim.wait()
        assert procs[1].wait(timeout=240) == 0, outs[1].read_text()
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
    jobs = queue.jobs()
    assert sorted(jobs) == sorted(keys)
    assert {k: j.state for k, j in jobs.items()} == dict.fromkeys(keys, "done")  # none lost
    survivor = str(procs[1].pid)
    assert jobs[held].attempts == 2 and jobs[held].worker.endswith(f":{survivor}")  # taken over once
    text = [out.read_text() for out in outs]
    for seed, key in enumerate(keys):
        cell = str(Cell.from_key(key))
        assert sum(t.count(f" finished {cell}\n") for t in text) == 1, text  # run to its end once
        assert sum(t.count(f" started {cell} ") for t in text) == (2 if key == held else 1), text
        assert record_path(tmp_path / "results", "position", "scratch", "sac", seed).exists()
        assert jobs[key].result and yaml.safe_load(jobs[key].result)["steps"] == budget
    assert f" started {Cell.from_key(held)} " in text[0]  # the killed worker held it first


def test_two_workers_and_a_kill_on_sqlite(tmp_path: Path) -> None:
    _two_workers_and_a_kill(tmp_path, sqlite_url(tmp_path / "queue.db"))


def test_two_workers_and_a_kill_on_postgresql(tmp_path: Path) -> None:
    url = os.environ.get("MAGMAN_POSTGRES_URL")
    if not url:
        pytest.skip("MAGMAN_POSTGRES_URL not set (.ci/run starts a server on loopback and sets it)")
    _two_workers_and_a_kill(tmp_path, url)


# --- processes --------------------------------------------------------------------------------------------------
def _gone(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return True
    return state in ("Z", "X")  # a zombie nobody reaped yet has stopped


def _queue(tmp_path: Path) -> JobQueue:
    return JobQueue(sqlite_url(tmp_path / "logs" / "queue.db"), cli.QUEUE)


def _scheduler(tmp_path: Path) -> tuple[subprocess.Popen, int]:
    """A scheduler with one long worker; returns it and its worker's pid once the worker trains its cell."""
    hyper = HYPER.replace(f'"n_timesteps": {BUDGET}', '"n_timesteps": 1000000')
    # SIGINT's default disposition, as from a terminal: pytest run as a background job has it ignored, children
    # inherit that, and Python then installs no KeyboardInterrupt handler (as in test_training's Ctrl-C test)
    proc = subprocess.Popen([sys.executable, str(ROOT / "benchmarks" / "learning.py"), *_argv(tmp_path, hyper=hyper)],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    log = tmp_path / "logs" / "seed_0" / "scratch" / "sac" / "position.log"
    deadline = time.time() + 120
    worker = None
    while time.time() < deadline and proc.poll() is None:
        if (tmp_path / "logs" / "queue.db").exists():
            job = _queue(tmp_path).jobs().get(CELL.key)
            if job is not None and job.state == "running" and log.exists() and "training position" in log.read_text():
                worker = _worker_pid(job)
                break
        time.sleep(0.1)
    assert worker is not None, proc.communicate()[0] if proc.poll() is not None else "no worker"
    time.sleep(1.0)  # the worker is past its start
    return proc, worker


def _wait_gone(pid: int, seconds: float = 60.0) -> bool:
    deadline = time.time() + seconds
    while not _gone(pid) and time.time() < deadline:
        time.sleep(0.2)
    return _gone(pid)


def _given_back(tmp_path: Path) -> None:
    """The cell is pending again, its attempt not counted: whoever runs the benchmark next resumes it."""
    job = _queue(tmp_path).jobs()[CELL.key]
    assert (job.state, job.worker, job.attempts) == ("pending", None, 0)
    assert status_of(tmp_path / "logs", CELL, BUDGET, running=_queue(tmp_path).running(cli.STALE_S))[0] != "running"


def test_a_sigterm_inside_code_that_catches_exception_still_stops_the_worker(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The signal can land anywhere before the training session takes it over, in a library's ``except
    Exception`` too (the rigid engine's capability probe has one): the worker still stops and gives its cell
    back, instead of training on with the cell held until its scheduler kills it."""
    def run_job(*args: object, **kwargs: object) -> None:
        try:
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(5.0)  # the handler runs here
        except Exception:
            pass
        raise AssertionError("the worker's stop was swallowed")

    monkeypatch.setattr(cli, "run_job", run_job)
    monkeypatch.delenv("MAGMAN_WORKER_PARENT", raising=False)
    assert cli.main([*_argv(tmp_path), "--worker"]) == 143
    _given_back(tmp_path)


def test_a_worker_dies_with_its_killed_scheduler_and_gives_its_cell_back(tmp_path: Path) -> None:
    proc, worker = _scheduler(tmp_path)
    try:
        proc.kill()  # kill -9: no chance to stop its worker itself
        proc.wait(timeout=30)
        assert _wait_gone(worker, 180.0), "the worker outlived its scheduler"  # it saves a checkpoint first
    finally:
        if not _gone(worker):
            os.kill(worker, signal.SIGKILL)
    _given_back(tmp_path)
    assert not (tmp_path / "agents").exists()


@pytest.mark.parametrize("signum, code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_sigterm_and_ctrl_c_stop_the_workers_and_the_scheduler_exits_128_plus_the_signal(
        tmp_path: Path, signum: signal.Signals, code: int) -> None:
    proc, worker = _scheduler(tmp_path)
    try:
        proc.send_signal(signum)
        out, _ = proc.communicate(timeout=150)
        assert proc.returncode == code, out
        assert f"stopped by {signum.name}" in out and "Traceback" not in out
        assert _wait_gone(worker, 180.0)  # it saves a checkpoint and gives its cell back first (slow under load)
    finally:
        if proc.poll() is None:
            proc.kill()
        if not _gone(worker):
            os.kill(worker, signal.SIGKILL)
    _given_back(tmp_path)
    assert "Traceback" not in (tmp_path / "logs" / "seed_0" / "scratch" / "sac" / "position.log").read_text()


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


def test_two_workers_creating_a_new_queue_table_at_once(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Two workers on a new database both find no table and both create it: the second one's CREATE fails (SQLite:
    'table magman_jobs already exists'); it then uses the table the first made, and a real error still raises."""
    import sqlalchemy as sa

    url = sqlite_url(tmp_path / "queue.db")
    first = JobQueue(url, "learning")
    first.add(["a", "b"])
    original = sa.MetaData.create_all

    def late_check(self, bind, tables=None, checkfirst=True) -> None:  # noqa: ANN001  (the other's table appeared after the check)
        original(self, bind, tables=tables, checkfirst=False)

    monkeypatch.setattr(sa.MetaData, "create_all", late_check)
    with pytest.raises(sa.exc.OperationalError, match="already exists"):
        late_check(first.table.metadata, first.engine)  # what the second worker's CREATE meets
    second = JobQueue(url, "learning")
    assert second.claim("w2", stale_s=60.0) == "a" and set(second.jobs()) == {"a", "b"}
    monkeypatch.setattr(sa.inspect(first.engine).__class__, "has_table", lambda self, name, schema=None: False)
    with pytest.raises(sa.exc.OperationalError):
        JobQueue(url, "learning")  # the CREATE failed and there is no table: not swallowed
