"""The run folder: one object owns the layout that training, evaluation, reports and sweeps read.

logs/<algo>/<TaskId>_<n>/           TaskId: the task's own id made path-safe, e.g. MagManTask-position-delay-v0
    <TaskId>.zip                    the newest model (a hard link to the newest checkpoint's)
    replay_buffer.pkl               its replay buffer (same)
    best_model.zip                  best evaluation so far
    evaluations.npz                 SB3's EvalCallback record (timesteps, results, successes)
    0.monitor.csv                   episode rewards and lengths (SB3 Monitor; a resume appends)
    timing.yml                      env steps and wall time, all sessions together
    recording.rrd                   Rerun: evaluation episodes and training scalars (``make view RUN=...``)
    tb/                             TensorBoard
    checkpoints/<steps>/            model.zip, replay_buffer.pkl, vecnormalize.pkl, state.yml (written last)
    <TaskId>/config.yml, args.yml   the hyperparameters and the command's arguments
    <TaskId>/vecnormalize.pkl       VecNormalize statistics (where the zoo keeps them)

A checkpoint is written into a temporary folder and renamed into ``checkpoints/`` only when complete, so a
kill at any moment leaves the previous checkpoint intact; ``state.yml`` records each file's size, so a
truncated file is recognised rather than loaded.
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from tasks.errors import UsageError

LOG_DIR = Path("logs")
CHECKPOINTS = "checkpoints"
KEEP_CHECKPOINTS = 2


def env_folder_name(env_id: str) -> str:
    """``MagManTask/position-v0`` -> ``MagManTask-position-v0`` (a path-safe id)."""
    return re.sub(r"[^A-Za-z0-9_.-]", "-", env_id)


def atomic_write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and a rename."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)


def _link_or_copy(src: Path, dst: Path) -> None:
    """Make ``dst`` the content of ``src`` atomically (a hard link where the file system allows)."""
    tmp = dst.with_name(f".{dst.name}.tmp-{os.getpid()}")
    with contextlib.suppress(FileNotFoundError):
        tmp.unlink()
    try:
        os.link(src, tmp)
    except OSError:
        shutil.copy2(src, tmp)
    os.replace(tmp, dst)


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

    def problem(self) -> str | None:
        """Why this checkpoint cannot be loaded (a missing or truncated file), or None."""
        for name, size in (self.state.get("files") or {}).items():
            path = self.path / name
            if not path.exists():
                return f"{path} is missing"
            if path.stat().st_size != size:
                return f"{path} is truncated or corrupt ({path.stat().st_size} of {size} bytes)"
        return None


class RunFolder:
    """A training run's folder (see the module docstring for the layout)."""

    def __init__(self, path: str | Path, name: str) -> None:
        self.path = Path(path)
        self.name = name

    def __repr__(self) -> str:
        return f"RunFolder({str(self.path)!r})"

    def __fspath__(self) -> str:
        return str(self.path)

    # -- finding and creating -------------------------------------------------------------------------------
    @staticmethod
    def name_for(task: str) -> str:
        """The folder-name stem of ``task``'s runs (its own id, path-safe)."""
        from tasks.catalogue import get_task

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

    def recordings(self) -> list[Path]:
        """The run's Rerun recordings (``recording.rrd``, then one more per resumed session)."""
        return sorted(self.path.glob("recording*.rrd"), key=lambda p: (len(p.name), p.name))

    def next_recording(self) -> Path:
        """Where this session's recording goes: ``recording.rrd``, or ``recording-<k>.rrd`` on a resume."""
        existing = self.recordings()
        return self.path / ("recording.rrd" if not existing else f"recording-{len(existing) + 1}.rrd")

    # -- metadata -------------------------------------------------------------------------------------------
    def _read_yaml(self, path: Path) -> Any:
        try:
            return yaml.safe_load(path.read_text())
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
                    state = yaml.safe_load((path / "state.yml").read_text())
                except yaml.YAMLError:
                    continue
                if isinstance(state, dict):
                    out.append(Checkpoint(path, int(path.name), state))
        return sorted(out, key=lambda c: c.steps)

    def latest_checkpoint(self) -> Checkpoint:
        """The newest complete checkpoint; a run from before checkpoints resumes from its root files.
        :class:`UsageError` when there is none (naming the newest one's problem)."""
        problems = []
        for ckpt in reversed(self.checkpoints()):
            problem = ckpt.problem()
            if problem is None:
                return ckpt
            problems.append(problem)
        if not problems and self.model.exists():  # a run folder from before checkpoints
            stats = self.vecnormalize if self.vecnormalize.exists() else None
            return Checkpoint(self.path, -1, {"legacy": True, "model": str(self.model),
                                              "replay_buffer": str(self.replay_buffer),
                                              "vecnormalize": str(stats) if stats else None})
        detail = f": {problems[0]}" if problems else f" (no {CHECKPOINTS}/ and no {self.model.name})"
        raise UsageError(f"nothing to resume in {self.path}: no complete checkpoint{detail}")

    def save_checkpoint(self, model: Any, vecnormalize: Any, state: dict[str, Any]) -> Checkpoint:
        """Write model, replay buffer and VecNormalize statistics as checkpoint ``model.num_timesteps``
        (atomically: a temporary folder renamed when complete), point the zoo's root files at it, and keep
        only the newest :data:`KEEP_CHECKPOINTS`."""
        steps = int(model.num_timesteps)
        self.checkpoint_dir.mkdir(exist_ok=True)
        final = self.checkpoint_dir / f"{steps:010d}"
        if not (final / "state.yml").exists():
            tmp = self.checkpoint_dir / f".tmp-{steps}-{os.getpid()}"
            shutil.rmtree(tmp, ignore_errors=True)
            tmp.mkdir()
            model.save(tmp / "model.zip")
            if hasattr(model, "save_replay_buffer") and getattr(model, "replay_buffer", None) is not None:
                model.save_replay_buffer(tmp / "replay_buffer.pkl")
            if vecnormalize is not None:
                vecnormalize.save(str(tmp / "vecnormalize.pkl"))
            files = {p.name: p.stat().st_size for p in sorted(tmp.iterdir())}
            state = {**state, "num_timesteps": steps, "saved_at": time.time(), "files": files}
            for p in tmp.iterdir():
                with open(p, "rb") as fh:
                    os.fsync(fh.fileno())
            (tmp / "state.yml").write_text(yaml.safe_dump(state))
            shutil.rmtree(final, ignore_errors=True)  # a partial one of a killed session
            os.replace(tmp, final)
        ckpt = Checkpoint(final, steps, yaml.safe_load((final / "state.yml").read_text()))
        _link_or_copy(ckpt.model, self.model)
        if ckpt.replay_buffer.exists():
            _link_or_copy(ckpt.replay_buffer, self.replay_buffer)
        if ckpt.vecnormalize is not None:
            self.meta.mkdir(exist_ok=True)
            _link_or_copy(ckpt.vecnormalize, self.vecnormalize)
        for old in self.checkpoints()[:-KEEP_CHECKPOINTS]:
            shutil.rmtree(old.path, ignore_errors=True)
        for tmp in self.checkpoint_dir.glob(".tmp-*"):
            if not tmp.name.endswith(f"-{os.getpid()}"):
                shutil.rmtree(tmp, ignore_errors=True)  # left by a killed session
        return ckpt
