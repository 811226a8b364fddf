"""The one env factory: training, evaluation, the Rerun recorder and the evaluation harness all build a task's
env here, so the task's wrappers, the zoo's ``env_wrapper`` and ``frame_stack`` and the VecNormalize statistics
are the same everywhere.

``EnvFactory(task, hyper, env_overrides).make()`` is one env (task wrappers, zoo wrappers, frame stack);
``make_vec(seed, monitor_dir)`` the training VecEnv of them, each in a Monitor (a ``DummyVecEnv``, or several worlds
in one batched env where the task's env runs batched, :mod:`tasks.training.vec_env`); ``normalized(venv)``
wraps it in VecNormalize when the hyperparameters ask for it. :class:`ModelPolicy` turns an SB3 model and
those statistics into a policy on the single env's raw observations.
"""

from __future__ import annotations

import importlib
import os
import pickle
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from tasks.catalogue.configs import parse_python_literal
from tasks.catalogue.legacy import current_path
from tasks.catalogue.tasks import get_task

WRAPPER_PACKAGES = ("magman_env.", "gymnasium.", "stable_baselines3.", "sb3_contrib.")
MONITOR_KEYWORDS = ("is_success",)  # the step info entries every monitor row records
VEC_ENV_VARIABLE = "MAGMAN_VEC_ENV"  # "dummy": make_vec builds a DummyVecEnv even where the batched env runs


def zoo_classes(spec: Any, key: str, packages: tuple[str, ...]) -> list[tuple[type, dict[str, Any]]]:
    """A zoo key naming classes (``env_wrapper``, ``callback``): a dotted path, or a list of paths / {path:
    kwargs}, as rl_zoo3 reads them; classes from ``packages`` only (``ValueError`` in one line otherwise)."""
    if not spec:
        return []
    out = []
    for item in spec if isinstance(spec, list) else [spec]:
        path, kwargs = (next(iter(item.items())) if isinstance(item, dict) else (item, {}))
        path = current_path(str(path))  # an old run folder's tasks.callbacks.X is tasks.training.callbacks.X
        if not str(path).startswith(packages):
            raise ValueError(f"{key} {path!r}: only classes from {', '.join(packages)} are allowed")
        module, _, name = str(path).rpartition(".")
        try:
            cls = getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError):
            raise ValueError(f"{key} {path!r}: no such class") from None
        out.append((cls, dict(kwargs or {})))
    return out


def zoo_wrappers(spec: Any) -> list[tuple[type, dict[str, Any]]]:
    """The zoo's ``env_wrapper``: classes from magman_env, gymnasium, stable_baselines3 or sb3_contrib only."""
    return zoo_classes(spec, "env_wrapper", WRAPPER_PACKAGES)


def normalize_kwargs(value: Any) -> dict[str, Any] | None:
    """The zoo's ``normalize``: false, true, or a dict of VecNormalize arguments (strings parsed safely)."""
    if isinstance(value, str):
        value = parse_python_literal(value)
    if not value:
        return None
    return {} if value is True else dict(value)


@dataclass(frozen=True)
class EnvFactory:
    """How to build ``task``'s env under hyperparameters ``hyper`` (zoo keys ``env_wrapper``, ``frame_stack``,
    ``normalize``, ``n_envs``) and parameter overrides ``env_overrides``."""

    task: str
    hyper: dict[str, Any] = field(default_factory=dict)
    env_overrides: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_run(cls, run: Any) -> EnvFactory:
        """The factory a run folder (:class:`tasks.training.run_folder.RunFolder`) trained with."""
        args = run.read_args()
        return cls(args["task"], run.read_hyper(), dict(args.get("env_overrides") or {}))

    @property
    def frame_stack(self) -> int:
        return int(self.hyper.get("frame_stack") or 0)

    @property
    def normalize(self) -> dict[str, Any] | None:
        """VecNormalize arguments, or None without normalisation."""
        return normalize_kwargs(self.hyper.get("normalize"))

    @property
    def n_envs(self) -> int:
        return int(self.hyper.get("n_envs", 1) or 1)

    def make(self, **extra: Any) -> gym.Env:
        """One env: the task's (parameters, wrappers), then the zoo's ``env_wrapper`` and ``frame_stack``."""
        env = get_task(self.task).make(**{**self.env_overrides, **extra})
        for wrapper, kwargs in zoo_wrappers(self.hyper.get("env_wrapper")):
            env = wrapper(env, **kwargs)
        if self.frame_stack > 1:
            env = gym.wrappers.FrameStackObservation(env, self.frame_stack)
        return env

    def make_vec(self, seed: int, monitor_dir: Path | None = None, n_envs: int | None = None,
                 append: bool = False):  # type: ignore[no-untyped-def]
        """The training VecEnv of :meth:`make`, each env in a Monitor writing ``<monitor_dir>/<rank>.monitor.csv``
        (appended to with ``append``), seeded with ``seed`` (env k with ``seed + k``). With more than one env,
        a task whose env runs batched (:func:`magman_env.vector.vector_support`; no zoo ``env_wrapper`` or
        ``frame_stack``, no task wrappers) gets all of them in one :class:`~tasks.training.vec_env.BatchedVecEnv`
        (the same episodes, one call per step; ``MAGMAN_VEC_ENV=dummy`` turns it off); otherwise a
        ``DummyVecEnv``."""
        from stable_baselines3.common.monitor import Monitor
        from stable_baselines3.common.vec_env import DummyVecEnv

        count = n_envs or self.n_envs
        files = [None if monitor_dir is None else str(Path(monitor_dir) / f"{rank}.monitor.csv")
                 for rank in range(count)]
        batched = self._batched(count, files, append) if count > 1 else None
        if batched is not None:
            batched.seed(seed)
            return batched

        def build(rank: int):  # type: ignore[no-untyped-def]
            def thunk():  # type: ignore[no-untyped-def]
                filename = files[rank]
                override = not (append and filename is not None and Path(filename).exists())
                return Monitor(self.make(), filename, info_keywords=MONITOR_KEYWORDS, override_existing=override)

            return thunk

        venv = DummyVecEnv([build(k) for k in range(count)])
        venv.seed(seed)
        return venv

    def _batched(self, count: int, files: list[str | None], append: bool) -> Any:
        """``count`` worlds of the task's env in one :class:`~tasks.training.vec_env.BatchedVecEnv`, or None
        where they cannot run batched (a zoo or task wrapper, a frame stack, an env configuration the batched
        env does not take, or ``MAGMAN_VEC_ENV=dummy``)."""
        if os.environ.get(VEC_ENV_VARIABLE, "batched").strip().lower() == "dummy":
            return None
        spec = get_task(self.task)
        if spec.wrappers or zoo_wrappers(self.hyper.get("env_wrapper")) or self.frame_stack > 1:
            return None
        from gymnasium.vector import AutoresetMode

        from magman_env.vector import MagManVectorEnv, NotBatched
        from tasks.training.vec_env import BatchedVecEnv

        try:
            venv = MagManVectorEnv(spec.env_id, count, autoreset_mode=AutoresetMode.SAME_STEP,
                                   **{**spec.env_kwargs, **self.env_overrides})
        except NotBatched:
            return None
        return BatchedVecEnv(venv, files, [append and f is not None and Path(f).exists() for f in files],
                             info_keywords=MONITOR_KEYWORDS)

    def normalized(self, venv: Any, training: bool = True, stats: Any = None):  # type: ignore[no-untyped-def]
        """``venv`` in VecNormalize when the hyperparameters ask for it (``stats``: statistics to continue
        from, an unpickled VecNormalize); evaluation envs (``training=False``) do not update them and see
        raw rewards."""
        norm = self.normalize
        if norm is None:
            return venv
        from stable_baselines3.common.vec_env import VecNormalize

        if stats is not None:
            stats.set_venv(venv)
            stats.training = training
            return stats
        if not training:
            return VecNormalize(venv, training=False, norm_reward=False,
                                **{k: v for k, v in norm.items() if k != "norm_reward"})
        return VecNormalize(venv, **norm)


def load_normalizer(path: Path) -> Any:
    """Unpickled VecNormalize statistics (no env attached), for :class:`ModelPolicy`."""
    with open(path, "rb") as fh:
        stats = pickle.load(fh)
    stats.training = False
    return stats


class ModelPolicy:
    """An SB3 model as a policy on an :class:`EnvFactory` env's raw observations: deterministic actions,
    observations normalised with the run's VecNormalize statistics when it trained with them."""

    def __init__(self, model: Any, normalizer: Any = None) -> None:
        self.model = model
        self.normalizer = normalizer

    def reset(self, env: gym.Env) -> None:
        pass

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        normalizer = self.normalizer
        if normalizer is None and hasattr(self.model, "get_vec_normalize_env"):
            normalizer = self.model.get_vec_normalize_env()  # training: the live statistics
        if normalizer is not None:
            obs = normalizer.normalize_obs(obs)
        return self.model.predict(obs, deterministic=True)[0]
