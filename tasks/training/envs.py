"""The one env factory: training, evaluation, the Rerun recorder and the evaluation harness all build a task's
env here, so the task's wrappers, the zoo's ``env_wrapper`` and ``frame_stack`` and the VecNormalize statistics
are the same everywhere.

``EnvFactory(task, hyper, env_overrides).make()`` is one env (task wrappers, zoo wrappers, frame stack);
``make_vec(seed, monitor_dir)`` the training ``DummyVecEnv`` of them, each in a Monitor; ``normalized(venv)``
wraps it in VecNormalize when the hyperparameters ask for it. :class:`ModelPolicy` turns an SB3 model and
those statistics into a policy on the single env's raw observations.
"""

from __future__ import annotations

import importlib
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
        """A ``DummyVecEnv`` of :meth:`make`, each env in a Monitor writing ``<monitor_dir>/<rank>.monitor.csv``
        (appended to with ``append``), seeded with ``seed``."""
        from stable_baselines3.common.monitor import Monitor
        from stable_baselines3.common.vec_env import DummyVecEnv

        def build(rank: int):  # type: ignore[no-untyped-def]
            def thunk():  # type: ignore[no-untyped-def]
                filename = None
                override = True
                if monitor_dir is not None:
                    filename = str(Path(monitor_dir) / f"{rank}.monitor.csv")
                    override = not (append and Path(filename).exists())
                return Monitor(self.make(), filename, info_keywords=("is_success",), override_existing=override)

            return thunk

        venv = DummyVecEnv([build(k) for k in range(n_envs or self.n_envs)])
        venv.seed(seed)
        return venv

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
