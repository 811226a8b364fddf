"""The run folder: one object owns the layout that training, evaluation, reports and sweeps read.

logs/<algo>/<TaskId>_<n>/           TaskId: the task's own id made path-safe, e.g. MagManTask-position-delay-v0
    <TaskId>.zip                    the newest model (a hard link to the newest checkpoint's)
    replay_buffer.pkl               its replay buffer (same)
    best_model.zip                  best evaluation so far
    evaluations.npz                 SB3's EvalCallback record (timesteps, results, successes)
    0.monitor.csv                   episode rewards and lengths (SB3 Monitor; a resume cuts it back to
                                    the checkpoint and appends; ``t`` counts from the run's start)
    timing.yml                      env steps and wall time, all sessions together
    recording.rrd                   Rerun: evaluation episodes and training scalars (``make view RUN=...``)
    demonstrations.yml, dagger/     DAgger's record and its state per iteration (runs with ``demonstrations``)
    learning_score.yml              the learning benchmark's cached held-out scores
    tb/                             TensorBoard
    checkpoints/<steps>/            model.zip, replay_buffer.pkl, vecnormalize.pkl, evaluations.npz (a copy),
                                    state.yml (written last)
    <TaskId>/config.yml, args.yml   the hyperparameters and the command's arguments
    <TaskId>/vecnormalize.pkl       VecNormalize statistics (where the zoo keeps them)
    .lock                           only while a process trains in the folder: its pid (see :class:`RunLock`)

A checkpoint is written into a temporary folder and renamed into ``checkpoints/`` only when complete, so a
kill at any moment leaves the previous checkpoint intact; ``state.yml`` records each file's size and SHA-256,
so a truncated or corrupted file is recognised rather than loaded, and the number of rows each monitor file
had, so a resume cuts the episodes logged after the checkpoint (:meth:`RunFolder.trim_monitors`). Rotation
keeps the newest :data:`KEEP_CHECKPOINTS` intact checkpoints, never a corrupt one in place of an intact one.
Every file of the folder is replaced atomically (a hidden ``.<name>.tmp-<pid>`` renamed over it); one process
at a time trains in a folder (:meth:`RunFolder.lock`), and it removes the temporary files a killed one left.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import os
import re
import shutil
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from tasks.errors import UsageError
from tasks.yaml_io import safe_load

LOG_DIR = Path("logs")
CHECKPOINTS = "checkpoints"
KEEP_CHECKPOINTS = 2
LOCK_FILE = ".lock"
#: the files of a run that other modules write (each through the run folder's methods)
RECORDING_NAME = "recording.rrd"       # Rerun (tasks.training.callbacks.RerunCallback); recording-<k>.rrd per resume
DEMONSTRATIONS_FILE = "demonstrations.yml"   # DAgger's record (tasks.policies.demonstrations)
DAGGER_DIR = "dagger"                  # DAgger's state per finished iteration
SCORE_FILE = "learning_score.yml"      # the learning benchmark's score cache (tasks.learning.runner)
#: the two header lines of an SB3 monitor file (``#{"t_start": ...}`` and the column names)
MONITOR_HEADER = 2
#: SHA-256 digests already computed in this process, by (path, inode, size, mtime in ns)
_DIGESTS: dict[tuple[str, int, int, int], str] = {}


def env_folder_name(env_id: str) -> str:
    """``MagManTask/position-v0`` -> ``MagManTask-position-v0`` (a path-safe id)."""
    return re.sub(r"[^A-Za-z0-9_.-]", "-", env_id)


def temporary_for(path: Path, suffix: str = "") -> Path:
    """The hidden temporary a file is written to before it is renamed over ``path``: ``.<name>.tmp-<pid>``
    (``suffix`` appended where the writer needs one, e.g. numpy's ``.npz``). :meth:`RunFolder.remove_temporaries`
    removes those a killed process left."""
    return path.with_name(f".{path.name}.tmp-{os.getpid()}{suffix}")


@contextlib.contextmanager
def atomic_path(path: Path, suffix: str = "") -> Iterator[Path]:
    """``with atomic_path(p) as tmp:`` write ``tmp``; on leaving, it is renamed over ``p`` (atomic on POSIX), or
    removed when the block raised. The one temp-file-and-rename of the suite."""
    path = Path(path)
    tmp = temporary_for(path, suffix)
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename (:func:`atomic_path`)."""
    with atomic_path(Path(path)) as tmp:
        tmp.write_text(text)


def _link_or_copy(src: Path, dst: Path) -> None:
    """Make ``dst`` the content of ``src`` atomically (a hard link where the file system allows). Nothing is
    left behind: when ``dst`` already is ``src`` (a second save at the same step) rename(2) would keep the
    temporary link, so it is not made, and a temporary that survives the rename is removed."""
    if dst.exists() and os.path.samefile(src, dst):
        return
    tmp = dst.with_name(f".{dst.name}.tmp-{os.getpid()}")
    with contextlib.suppress(FileNotFoundError):
        tmp.unlink()
    try:
        try:
            os.link(src, tmp)
        except OSError:
            shutil.copy2(src, tmp)
        os.replace(tmp, dst)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


def sha256(path: Path, fresh: bool = False) -> str:
    """The SHA-256 of the file ``path`` (hex). Computed once per process for a file whose inode, size and
    modification time are unchanged, unless ``fresh``."""
    st = path.stat()
    key = (str(path), st.st_ino, st.st_size, st.st_mtime_ns)
    if fresh or key not in _DIGESTS:
        digest = hashlib.sha256()
        with open(path, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                digest.update(block)
        _DIGESTS[key] = digest.hexdigest()
    return _DIGESTS[key]


def complete_lines(path: Path) -> list[str]:
    """The lines of ``path`` that end in a newline (a kill mid-write leaves a partial last line)."""
    lines = path.read_text().splitlines(keepends=True)
    return lines[:-1] if lines and not lines[-1].endswith("\n") else lines


class RunLock:
    """The exclusive lock of a run folder (``flock`` on ``<run>/.lock``, which holds the owner's pid): one
    process at a time trains or resumes in a folder. The lock goes with the process (a ``kill -9`` frees it);
    the file is removed on release."""

    def __init__(self, folder: Path) -> None:
        self.path = folder / LOCK_FILE
        self._fd: int | None = None

    def acquire(self) -> RunLock:
        """Take the lock; a :class:`UsageError` naming the process that holds it."""
        while True:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = os.read(fd, 32).decode(errors="replace").strip() or "unknown"
                os.close(fd)
                raise UsageError(f"{self.path.parent} is in use by process {holder} (a train or resume of it "
                                 "is running; one process per run folder): wait for it or stop it") from None
            try:
                same = os.fstat(fd).st_ino == os.stat(self.path).st_ino
            except FileNotFoundError:  # released (and removed) by its owner between our open and flock
                same = False
            if same:
                break
            os.close(fd)
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        self._fd = fd
        return self

    def release(self) -> None:
        """Remove the lock file and free the lock (a no-op when not held)."""
        if self._fd is None:
            return
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()
        os.close(self._fd)
        self._fd = None

    def __enter__(self) -> RunLock:
        return self if self._fd is not None else self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


@dataclass(frozen=True)
class Checkpoint:
    """One complete checkpoint: its folder, the env steps it holds and its ``state.yml``."""

    path: Path
    steps: int
    state: dict[str, Any]

    @property
    def model(self) -> Path:
        return Path(self.state.get("model", self.path / "model.zip"))

    @property
    def replay_buffer(self) -> Path:
        return Path(self.state.get("replay_buffer", self.path / "replay_buffer.pkl"))

    @property
    def vecnormalize(self) -> Path | None:
        if "vecnormalize" in self.state:
            return Path(self.state["vecnormalize"]) if self.state["vecnormalize"] else None
        path = self.path / "vecnormalize.pkl"
        return path if "vecnormalize.pkl" in self.state.get("files", {}) else None

    @property
    def evaluations(self) -> Path | None:
        """The copy of the run's ``evaluations.npz`` as of this checkpoint (None: none was taken)."""
        return self.path / "evaluations.npz" if "evaluations.npz" in self.state.get("files", {}) else None

    @property
    def monitor_rows(self) -> dict[str, int] | None:
        """Episode rows of each monitor file when the checkpoint was written (None: not recorded)."""
        rows = self.state.get("monitor_rows")
        return {str(k): int(v) for k, v in rows.items()} if isinstance(rows, dict) else None

    def problem(self, fresh: bool = False) -> str | None:
        """Why this checkpoint cannot be loaded (a missing, truncated or corrupted file: its size or SHA-256 is
        not the one in ``state.yml``), or None. ``fresh``: recompute every checksum (see :func:`sha256`)."""
        digests = self.state.get("sha256") or {}
        for name, size in (self.state.get("files") or {}).items():
            path = self.path / name
            if not path.exists():
                return f"{path} is missing"
            if path.stat().st_size != size:
                return f"{path} is truncated or corrupt ({path.stat().st_size} of {size} bytes)"
            if name in digests and sha256(path, fresh) != digests[name]:
                return f"{path} is corrupt (its SHA-256 is not the one in state.yml)"
        return None


class RunFolder:
    """A training run's folder (see the module docstring for the layout)."""

    def __init__(self, path: str | Path, name: str) -> None:
        self.path = Path(path)
        self.name = name
        self._written: set[Path] = set()  # the checkpoints this object wrote (intact when written)

    def __repr__(self) -> str:
        return f"RunFolder({str(self.path)!r})"

    def __fspath__(self) -> str:
        return str(self.path)

    # -- finding and creating -------------------------------------------------------------------------------
    @staticmethod
    def name_for(task: str) -> str:
        """The folder-name stem of ``task``'s runs (its own id, path-safe)."""
        from tasks.catalogue.tasks import get_task

        return env_folder_name(get_task(task).gym_id)

    @classmethod
    def create(cls, log_dir: str | Path, algo: str, task: str) -> RunFolder:
        """A new, empty ``<log_dir>/<algo>/<TaskId>_<n>`` (n one above the highest; safe against a concurrent
        run taking the same number)."""
        base = Path(log_dir) / algo
        base.mkdir(parents=True, exist_ok=True)
        name = cls.name_for(task)
        pattern = re.compile(re.escape(name) + r"_(\d+)")
        while True:
            ids = [int(m.group(1)) for p in base.iterdir() if (m := pattern.fullmatch(p.name))]
            path = base / f"{name}_{max(ids, default=0) + 1}"
            try:
                path.mkdir()
                return cls(path, name)
            except FileExistsError:
                continue

    @classmethod
    def open(cls, path: str | Path) -> RunFolder:
        """An existing run folder; a :class:`UsageError` naming what is wrong (and the runs there are)."""
        path = Path(path)
        if not path.is_dir():
            near = sorted(str(p.parent) for p in path.parent.glob("*/*/args.yml"))[:8] if path.parent.is_dir() \
                else []
            hint = f"; runs in {path.parent}: {', '.join(near)}" if near else ""
            raise UsageError(f"no run folder {str(path)!r}{hint}")
        metas = sorted(path.glob("*/args.yml"))
        if not metas:
            raise UsageError(f"{path} is not a run folder (no <TaskId>/args.yml in it)")
        run = cls(path, metas[0].parent.name)
        run.read_args()
        return run

    @classmethod
    def find(cls, log_dir: str | Path = LOG_DIR, algo: str | None = None, task: str | None = None) -> list[RunFolder]:
        """Every run folder under ``log_dir`` (optionally of one algorithm or task), oldest first."""
        name = cls.name_for(task) if task else None
        out = []
        for meta in sorted(Path(log_dir).glob(f"{algo or '*'}/*/*/args.yml")):
            run = meta.parent.parent
            if meta.parent.name == run.name.rsplit("_", 1)[0] and (name is None or meta.parent.name == name):
                out.append(cls(run, meta.parent.name))
        return out

    def remove(self) -> None:
        """Delete the folder (a new run that failed before it trained)."""
        shutil.rmtree(self.path, ignore_errors=True)

    def lock(self) -> RunLock:
        """Take the folder's exclusive lock (``with run.lock(): ...``); a :class:`UsageError` naming the pid of
        the process that holds it."""
        return RunLock(self.path).acquire()

    def remove_temporaries(self) -> None:
        """Remove the temporary files and folders (``.<name>.tmp-<pid>``, ``checkpoints/.tmp-*``) a killed
        session left. Only under :meth:`lock`: then no other process is writing them."""
        for tmp in [*self.path.glob(".*.tmp-*"), *self.meta.glob(".*.tmp-*"), *self.checkpoint_dir.glob(".tmp-*")]:
            if tmp.is_dir():
                shutil.rmtree(tmp, ignore_errors=True)
            else:
                with contextlib.suppress(FileNotFoundError):
                    tmp.unlink()

    # -- the layout -----------------------------------------------------------------------------------------
    @property
    def meta(self) -> Path:
        return self.path / self.name

    @property
    def model(self) -> Path:
        return self.path / f"{self.name}.zip"

    @property
    def replay_buffer(self) -> Path:
        return self.path / "replay_buffer.pkl"

    @property
    def best_model(self) -> Path:
        return self.path / "best_model.zip"

    @property
    def vecnormalize(self) -> Path:
        return self.meta / "vecnormalize.pkl"

    @property
    def evaluations(self) -> Path:
        return self.path / "evaluations.npz"

    @property
    def monitor(self) -> Path:
        return self.path / "0.monitor.csv"

    @property
    def timing_file(self) -> Path:
        return self.path / "timing.yml"

    @property
    def tb(self) -> Path:
        return self.path / "tb"

    @property
    def args_file(self) -> Path:
        return self.meta / "args.yml"

    @property
    def config_file(self) -> Path:
        return self.meta / "config.yml"

    @property
    def checkpoint_dir(self) -> Path:
        return self.path / CHECKPOINTS

    @property
    def demonstrations_file(self) -> Path:
        """DAgger's record (:func:`tasks.policies.demonstrations.learn_from_expert`): settings, labelled env
        steps, wall."""
        return self.path / DEMONSTRATIONS_FILE

    @property
    def dagger_dir(self) -> Path:
        """DAgger's state after each finished iteration (a stopped run continues from it)."""
        return self.path / DAGGER_DIR

    @property
    def score_file(self) -> Path:
        """The learning benchmark's cache of this run's held-out scores."""
        return self.path / SCORE_FILE

    def write_demonstrations(self, record: dict[str, Any]) -> None:
        atomic_write_text(self.demonstrations_file, yaml.safe_dump(record, sort_keys=False))

    def read_demonstrations(self) -> dict[str, Any] | None:
        """The DAgger record, or None for a run without demonstrations."""
        return self._read_yaml(self.demonstrations_file) if self.demonstrations_file.exists() else None

    def recordings(self) -> list[Path]:
        """The run's Rerun recordings (``recording.rrd``, then one more per resumed session)."""
        stem, ext = RECORDING_NAME.rsplit(".", 1)
        return sorted(self.path.glob(f"{stem}*.{ext}"), key=lambda p: (len(p.name), p.name))

    def next_recording(self) -> Path:
        """Where this session's recording goes: ``recording.rrd``, or ``recording-<k>.rrd`` on a resume."""
        existing = self.recordings()
        stem, ext = RECORDING_NAME.rsplit(".", 1)
        return self.path / (RECORDING_NAME if not existing else f"{stem}-{len(existing) + 1}.{ext}")

    # -- monitor files --------------------------------------------------------------------------------------
    def monitor_files(self) -> list[Path]:
        """The SB3 monitor files (``<rank>.monitor.csv``, one per training env)."""
        return sorted(self.path.glob("*.monitor.csv"))

    def monitor_rows(self) -> dict[str, int]:
        """Complete episode rows in each monitor file now (recorded in every checkpoint)."""
        return {p.name: max(0, len(complete_lines(p)) - MONITOR_HEADER) for p in self.monitor_files()}

    def monitor_start(self, rank: int = 0) -> float | None:
        """The ``t_start`` (Unix time, s) in the header of monitor file ``rank``; None without one. A resumed
        Monitor counts its ``t`` column from it, so ``t`` keeps growing across sessions."""
        import json

        path = self.path / f"{rank}.monitor.csv"
        try:
            with open(path) as fh:
                first = fh.readline()
            return float(json.loads(first[1:])["t_start"]) if first.startswith("#") else None
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def trim_monitors(self, rows: dict[str, int] | None, steps_per_env: int) -> None:
        """Cut every monitor file back to a checkpoint: to its recorded ``rows`` (:attr:`Checkpoint.monitor_rows`)
        or, for a checkpoint that has none, to the episodes whose lengths add up to at most ``steps_per_env``.
        The episodes a killed session logged after its last checkpoint (and a partial last line) go; each file
        is rewritten atomically, and only when it changes."""
        for path in self.monitor_files():
            lines = path.read_text().splitlines(keepends=True)
            head, body = lines[:MONITOR_HEADER], complete_lines(path)[MONITOR_HEADER:]
            if rows is not None:
                keep = body[: rows.get(path.name, 0)]
            else:
                keep, total = [], 0
                for line in body:
                    total += int(float(line.split(",")[1]))
                    if total > steps_per_env:
                        break
                    keep.append(line)
            if len(head) + len(keep) != len(lines):
                atomic_write_text(path, "".join(head + keep))

    # -- metadata -------------------------------------------------------------------------------------------
    def _read_yaml(self, path: Path) -> Any:
        try:
            return safe_load(path.read_text())
        except FileNotFoundError:
            raise UsageError(f"{self.path} is not a complete run folder: {path} is missing") from None
        except yaml.YAMLError:
            raise UsageError(f"{path} is corrupt (not YAML)") from None

    def read_args(self) -> dict[str, Any]:
        """``args.yml``: task, algo, seed, steps (the run's total), env overrides, resumes."""
        args = self._read_yaml(self.args_file)
        if not isinstance(args, dict) or not {"task", "algo"} <= set(args):
            raise UsageError(f"{self.args_file} is corrupt (no task and algo in it)")
        return args

    def read_hyper(self) -> dict[str, Any]:
        """The hyperparameters the run trained with (``config.yml``)."""
        config = self._read_yaml(self.config_file)
        if not isinstance(config, dict) or len(config) != 1:
            raise UsageError(f"{self.config_file} is corrupt (one env id with its hyperparameters expected)")
        return dict(next(iter(config.values())))

    def write_meta(self, gym_id: str, hyper: dict[str, Any], args: dict[str, Any]) -> None:
        self.meta.mkdir(exist_ok=True)
        atomic_write_text(self.config_file, yaml.safe_dump({gym_id: hyper}))
        atomic_write_text(self.args_file, yaml.safe_dump(args))

    def read_timing(self) -> dict[str, Any]:
        """``timing.yml``: ``num_timesteps``, ``wall_s`` (all sessions) and ``segments``."""
        if not self.timing_file.exists():
            return {"num_timesteps": 0, "wall_s": 0.0, "segments": []}
        return self._read_yaml(self.timing_file)

    def write_timing(self, timing: dict[str, Any]) -> None:
        atomic_write_text(self.timing_file, yaml.safe_dump(timing))

    # -- checkpoints ----------------------------------------------------------------------------------------
    def checkpoints(self) -> list[Checkpoint]:
        """Every checkpoint with a ``state.yml`` (complete when written), oldest first."""
        out = []
        if self.checkpoint_dir.is_dir():
            for path in self.checkpoint_dir.iterdir():
                if not path.name.isdigit() or not (path / "state.yml").exists():
                    continue
                try:
                    state = safe_load((path / "state.yml").read_text())
                except yaml.YAMLError:
                    continue
                if isinstance(state, dict):
                    out.append(Checkpoint(path, int(path.name), state))
        return sorted(out, key=lambda c: c.steps)

    def scan_checkpoints(self, fresh: bool = False) -> tuple[list[Checkpoint], list[tuple[Checkpoint, str]]]:
        """The intact checkpoints, oldest first, and the others with their problem (:meth:`Checkpoint.problem`;
        ``fresh``: every checksum recomputed)."""
        intact, broken = [], []
        for ckpt in self.checkpoints():
            problem = ckpt.problem(fresh)
            if problem is None:
                intact.append(ckpt)
            else:
                broken.append((ckpt, problem))
        return intact, broken

    def latest_checkpoint(self, fresh: bool = False) -> Checkpoint:
        """The newest intact checkpoint (a newer corrupt one is passed over); a run from before checkpoints
        resumes from its root files. :class:`UsageError` when there is none (naming the newest one's problem)."""
        intact, broken = self.scan_checkpoints(fresh)
        if intact:
            return intact[-1]
        if not broken and self.model.exists():  # a run folder from before checkpoints
            return self.legacy_checkpoint()
        detail = f": {broken[-1][1]}" if broken else f" (no {CHECKPOINTS}/ and no {self.model.name})"
        raise UsageError(f"nothing to resume in {self.path}: no complete checkpoint{detail}")

    def has_model_or_checkpoint(self) -> bool:
        """Whether the run has an intact checkpoint (or a model of before checkpoints) to go on from."""
        try:
            self.latest_checkpoint()
        except UsageError:
            return self.model.exists()
        return True

    def legacy_checkpoint(self) -> Checkpoint:
        """The root files of a run folder from before checkpoints, as a checkpoint."""
        stats = self.vecnormalize if self.vecnormalize.exists() else None
        return Checkpoint(self.path, -1, {"legacy": True, "model": str(self.model),
                                          "replay_buffer": str(self.replay_buffer),
                                          "vecnormalize": str(stats) if stats else None})

    def save_checkpoint(self, model: Any, vecnormalize: Any, state: dict[str, Any]) -> Checkpoint:
        """Write model, replay buffer, VecNormalize statistics and a copy of ``evaluations.npz`` as checkpoint
        ``model.num_timesteps`` (atomically: a temporary folder renamed when complete; ``state.yml`` with each
        file's size and SHA-256 and the monitor files' row counts), point the zoo's root files at it, and keep
        the newest :data:`KEEP_CHECKPOINTS` intact ones. A checkpoint at the same step that this object did
        not write (a killed session's) is replaced."""
        steps = int(model.num_timesteps)
        self.checkpoint_dir.mkdir(exist_ok=True)
        final = self.checkpoint_dir / f"{steps:010d}"
        if final not in self._written:
            self._write_checkpoint(final, model, vecnormalize, state)
            self._written.add(final)
        ckpt = Checkpoint(final, steps, safe_load((final / "state.yml").read_text()))
        _link_or_copy(ckpt.model, self.model)
        if ckpt.replay_buffer.exists():
            _link_or_copy(ckpt.replay_buffer, self.replay_buffer)
        if ckpt.vecnormalize is not None:
            self.meta.mkdir(exist_ok=True)
            _link_or_copy(ckpt.vecnormalize, self.vecnormalize)
        self._rotate(ckpt)
        for tmp in self.checkpoint_dir.glob(".tmp-*"):
            if not tmp.name.endswith(f"-{os.getpid()}"):
                shutil.rmtree(tmp, ignore_errors=True)  # left by a killed session
        return ckpt

    def _write_checkpoint(self, final: Path, model: Any, vecnormalize: Any, state: dict[str, Any]) -> None:
        steps = int(model.num_timesteps)
        tmp = self.checkpoint_dir / f".tmp-{steps}-{os.getpid()}"
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir()
        model.save(tmp / "model.zip")
        if hasattr(model, "save_replay_buffer") and getattr(model, "replay_buffer", None) is not None:
            model.save_replay_buffer(tmp / "replay_buffer.pkl")
        if vecnormalize is not None:
            vecnormalize.save(str(tmp / "vecnormalize.pkl"))
        if self.evaluations.exists():
            shutil.copy2(self.evaluations, tmp / "evaluations.npz")
        for p in tmp.iterdir():
            with open(p, "rb") as fh:
                os.fsync(fh.fileno())
        paths = sorted(tmp.iterdir())
        state = {**state, "num_timesteps": steps, "saved_at": time.time(),
                 "files": {p.name: p.stat().st_size for p in paths},
                 "sha256": {p.name: sha256(p, fresh=True) for p in paths},
                 "monitor_rows": self.monitor_rows()}
        (tmp / "state.yml").write_text(yaml.safe_dump(state))
        shutil.rmtree(final, ignore_errors=True)  # a partial one, or another session's at this step
        os.replace(tmp, final)

    def _rotate(self, newest: Checkpoint) -> None:
        """Keep ``newest`` and the intact checkpoints before it, :data:`KEEP_CHECKPOINTS` in all; remove the
        rest (older ones, corrupt ones, and any after ``newest``: a killed session's, that it replaces)."""
        intact, _ = self.scan_checkpoints()
        older = [c.path for c in intact if c.steps < newest.steps]
        keep = {newest.path, *(older[-(KEEP_CHECKPOINTS - 1):] if KEEP_CHECKPOINTS > 1 else [])}
        for ckpt in self.checkpoints():
            if ckpt.path not in keep:
                shutil.rmtree(ckpt.path, ignore_errors=True)
