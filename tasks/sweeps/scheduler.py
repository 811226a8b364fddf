"""One scheduler for the sweeps and the learning benchmark: jobs claimed in a shared database, kept by heartbeats.

A *queue* is a named set of jobs (string keys) in one table, ``magman_jobs``, of any SQLAlchemy database: a local
SQLite file on one machine (the default), PostgreSQL for workers on many machines (the same storage the sweeps'
Optuna studies use). A sweep's queue holds its grid points (``sweep:<study>``), the learning benchmark's its cells
``task|recipe|algo|seed`` (``learning``).

- **Claims.** A worker takes a job with one conditional ``UPDATE`` (pending, or running with a heartbeat older than
  ``stale_s``); the database applies it for one worker only, on SQLite and PostgreSQL alike, so no job runs twice.
- **Heartbeats.** While it runs a job, a worker's thread (:class:`Heartbeat`) stamps the job every ``every_s``
  seconds. A worker killed by ``kill -9`` stops stamping; once its stamp is older than ``stale_s`` the next worker
  that looks takes the job over (resuming its run folder where that folder is on the same machine, or a shared
  disk), so no job is lost.
- **Results.** A finished job is ``done`` with an optional ``result`` text (the learning benchmark stores its
  record's YAML there, so that a worker on another machine hands its result to whoever writes the report); a job
  that failed with an error goes back to ``pending`` until it has failed ``max_attempts`` times, then is
  ``failed``; a job a worker gives back (SIGTERM) is ``pending`` again.
- **Local workers.** :func:`run_workers` starts N worker processes on this machine, each getting SIGTERM when the
  process that started them dies, however it dies (Linux's parent-death signal), and forwards SIGTERM / Ctrl-C.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import sqlalchemy as sa

TABLE = "magman_jobs"
PENDING, RUNNING, DONE, FAILED = "pending", "running", "done", "failed"
PR_SET_PDEATHSIG = 1  # linux/prctl.h


def worker_id() -> str:
    """``host:pid``: who holds a claim (a worker on another machine has another host)."""
    return f"{socket.gethostname()}:{os.getpid()}"


def sqlite_url(path: Path) -> str:
    """The SQLAlchemy URL of a SQLite file (its folder created)."""
    path = Path(path).resolve()
    path.parent.mkdir(parents=True, exist_ok=True)
    return f"sqlite:///{path}"


@dataclass(frozen=True)
class Job:
    """A job's row: its key, state, who holds it, its last heartbeat (s since the epoch), attempts, result."""

    key: str
    state: str
    worker: str | None
    heartbeat: float | None
    attempts: int
    result: str | None
    error: str | None


class JobQueue:
    """The jobs of one queue in the database at ``url``."""

    def __init__(self, url: str, queue: str) -> None:
        kwargs: dict[str, Any] = {"pool_pre_ping": True}
        if url.startswith("sqlite"):
            kwargs["connect_args"] = {"timeout": 60}  # s a writer waits for another's lock
            if url.startswith("sqlite:///") and len(url) > len("sqlite:///"):
                Path(url.removeprefix("sqlite:///")).parent.mkdir(parents=True, exist_ok=True)
        elif url.startswith("postgresql"):
            kwargs["connect_args"] = {"connect_timeout": 10}
        self.engine = sa.create_engine(url, **kwargs)
        self.queue = queue
        meta = sa.MetaData()
        self.table = sa.Table(
            TABLE, meta,
            sa.Column("queue", sa.String(256), primary_key=True),
            sa.Column("key", sa.String(512), primary_key=True),
            sa.Column("position", sa.Integer, nullable=False),
            sa.Column("state", sa.String(16), nullable=False),
            sa.Column("worker", sa.String(256), nullable=True),
            sa.Column("heartbeat", sa.Float, nullable=True),
            sa.Column("attempts", sa.Integer, nullable=False),
            sa.Column("result", sa.Text, nullable=True),
            sa.Column("error", sa.Text, nullable=True),
        )
        try:
            meta.create_all(self.engine, checkfirst=True)
        except sa.exc.DBAPIError:
            # two workers starting on a new database: both checked, the other created the table first
            if not sa.inspect(self.engine).has_table(TABLE):
                raise

    def _where(self, key: str) -> Any:
        return sa.and_(self.table.c.queue == self.queue, self.table.c.key == key)

    def add(self, keys: Iterable[str]) -> int:
        """Add the jobs not in the queue yet (pending, in this order after the others); returns how many."""
        have = set(self.jobs())
        with self.engine.begin() as conn:
            start = conn.execute(sa.select(sa.func.count()).select_from(self.table)
                                 .where(self.table.c.queue == self.queue)).scalar_one()
        added = 0
        for key in keys:
            if key in have:
                continue
            try:
                with self.engine.begin() as conn:
                    conn.execute(self.table.insert().values(queue=self.queue, key=key, position=start + added,
                                                            state=PENDING, worker=None, heartbeat=None, attempts=0))
                added += 1
            except sa.exc.IntegrityError:  # another worker added it first
                pass
            have.add(key)
        return added

    def _claimable(self, stale_s: float) -> Any:
        c = self.table.c
        return sa.or_(c.state == PENDING, sa.and_(c.state == RUNNING, c.heartbeat < time.time() - stale_s))

    def claim(self, worker: str, stale_s: float, keys: Iterable[str] | None = None) -> str | None:
        """Take the first pending job (or one whose worker's heartbeat is older than ``stale_s`` s), among
        ``keys`` when given; None when there is none. One worker wins each job."""
        allowed = None if keys is None else set(keys)
        c = self.table.c
        with self.engine.connect() as conn:
            rows = conn.execute(sa.select(c.key).where(c.queue == self.queue, self._claimable(stale_s))
                                .order_by(c.position)).all()
        for (key,) in rows:
            if allowed is not None and key not in allowed:
                continue
            with self.engine.begin() as conn:
                taken = conn.execute(self.table.update().where(self._where(key), self._claimable(stale_s))
                                     .values(state=RUNNING, worker=worker, heartbeat=time.time(),
                                             attempts=c.attempts + 1)).rowcount
            if taken == 1:
                return key
        return None

    def beat(self, key: str, worker: str) -> bool:
        """Stamp ``worker``'s heartbeat on ``key``; False when it no longer holds the job (taken over)."""
        with self.engine.begin() as conn:
            return conn.execute(self.table.update().where(self._where(key), self.table.c.worker == worker,
                                                          self.table.c.state == RUNNING)
                                .values(heartbeat=time.time())).rowcount == 1

    def finish(self, key: str, worker: str, result: str | None = None) -> None:
        """``key`` is done (with ``result``, e.g. a record's YAML)."""
        with self.engine.begin() as conn:
            conn.execute(self.table.update().where(self._where(key))
                         .values(state=DONE, worker=worker, heartbeat=time.time(), result=result, error=None))

    def fail(self, key: str, worker: str, error: str, max_attempts: int = 3) -> str:
        """``key`` failed with ``error``: pending again, or ``failed`` after ``max_attempts``; returns its state."""
        c = self.table.c
        with self.engine.begin() as conn:
            attempts = conn.execute(sa.select(c.attempts).where(self._where(key))).scalar_one()
            state = FAILED if attempts >= max_attempts else PENDING
            conn.execute(self.table.update().where(self._where(key), c.worker == worker)
                         .values(state=state, error=error, heartbeat=None))
        return state

    def release(self, key: str, worker: str) -> None:
        """Give ``key`` back (pending, the attempt not counted): a worker stopped by a signal."""
        c = self.table.c
        with self.engine.begin() as conn:
            conn.execute(self.table.update().where(self._where(key), c.worker == worker, c.state == RUNNING)
                         .values(state=PENDING, worker=None, heartbeat=None, attempts=c.attempts - 1))

    def reset(self, key: str) -> None:
        """Make ``key`` pending again whatever its state (its result was deleted: run it again)."""
        with self.engine.begin() as conn:
            conn.execute(self.table.update().where(self._where(key))
                         .values(state=PENDING, worker=None, heartbeat=None, attempts=0, result=None, error=None))

    def jobs(self) -> dict[str, Job]:
        """Every job of the queue by key."""
        c = self.table.c
        with self.engine.connect() as conn:
            rows = conn.execute(sa.select(c.key, c.state, c.worker, c.heartbeat, c.attempts, c.result, c.error)
                                .where(c.queue == self.queue).order_by(c.position)).all()
        return {r[0]: Job(*r) for r in rows}

    def running(self, stale_s: float) -> set[str]:
        """Keys held by a worker whose heartbeat is fresh (younger than ``stale_s`` s)."""
        now = time.time()
        return {k for k, j in self.jobs().items()
                if j.state == RUNNING and j.heartbeat is not None and j.heartbeat >= now - stale_s}


class Heartbeat:
    """A thread stamping ``worker``'s claim on ``key`` every ``every_s`` seconds while the ``with`` block runs.
    ``lost`` is set when the claim was taken over (the worker was presumed dead)."""

    def __init__(self, queue: JobQueue, key: str, worker: str, every_s: float) -> None:
        self.queue, self.key, self.worker, self.every_s = queue, key, worker, every_s
        self.lost = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True, name=f"heartbeat {key}")

    def _run(self) -> None:
        while not self._stop.wait(self.every_s):
            try:
                if not self.queue.beat(self.key, self.worker):
                    self.lost.set()
            except sa.exc.OperationalError:  # the database is away for a moment: try again next time
                continue

    def __enter__(self) -> Heartbeat:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(timeout=10)


def die_with_parent(parent: int) -> None:
    """Make this process get SIGTERM when ``parent`` (the process that started it) dies, however it dies: Linux's
    parent-death signal, elsewhere a thread polling the parent pid. Exits 143 at once when it is gone already."""
    if sys.platform.startswith("linux"):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
    else:  # pragma: no cover - not Linux
        def watch() -> None:
            while os.getppid() == parent:
                time.sleep(1.0)
            os.kill(os.getpid(), signal.SIGTERM)

        threading.Thread(target=watch, daemon=True).start()
    if os.getppid() != parent:
        print(f"the process that started this worker (pid {parent}) is gone: not starting", flush=True)
        raise SystemExit(143)


PARENT_ENV = "MAGMAN_WORKER_PARENT"  # a local worker's parent pid: the worker dies with it


def run_workers(cmd: list[str], n: int, env: dict[str, str], cwd: Path | None = None,
                log: Path | None = None) -> tuple[list[int], int | None]:
    """Run ``n`` copies of the worker command ``cmd`` (each with ``MAGMAN_WORKER=<k>`` and the parent pid in
    ``MAGMAN_WORKER_PARENT``) and wait for them. SIGTERM or Ctrl-C is passed on to the workers (they give their
    job back after saving); returns (their exit codes, the signal that stopped this process or None)."""
    stop: dict[str, int] = {}

    def _stop(signum: int, frame: Any) -> None:
        stop["signal"] = signum

    previous = signal.signal(signal.SIGTERM, _stop)
    out = open(log, "a") if log is not None else None  # noqa: SIM115  (closed below)
    procs = [subprocess.Popen(cmd, env={**env, "MAGMAN_WORKER": str(k), PARENT_ENV: str(os.getpid())}, cwd=cwd,
                              stdout=out, stderr=subprocess.STDOUT if out else None) for k in range(n)]
    try:
        while any(p.poll() is None for p in procs) and not stop:
            time.sleep(0.2)
    except KeyboardInterrupt:
        stop["signal"] = signal.SIGINT
    finally:
        for p in procs:
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in procs:
            try:
                p.wait(timeout=120)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        signal.signal(signal.SIGTERM, previous)
        if out is not None:
            out.close()
    return [p.returncode for p in procs], stop.get("signal")
