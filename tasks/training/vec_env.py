"""SB3's ``VecEnv`` over :class:`magman_env.vector.MagManVectorEnv`: B worlds stepped in one call, with what
``DummyVecEnv`` of Monitor-wrapped envs gives SB3 (issue 30, many worlds in one call).

World k is the ``DummyVecEnv``'s env k: seeded ``seed + k`` at the first reset (:meth:`VecEnv.seed`), given its
own ``set_options`` entry at the next reset (:meth:`~magman_env.vector.MagManVectorEnv.reset_worlds`), reset as
soon as its episode ends (``terminal_observation`` and ``TimeLimit.truncated`` in its info), and followed by a
Monitor equivalent: its episode's return, length and wall time in ``info["episode"]`` (``r``, ``l``, ``t``, and
the ``info_keywords``), one row per episode in ``<rank>.monitor.csv`` (SB3's ``ResultsWriter``: the same header
and columns), ``t_start`` readable and settable per world (``get_attr`` / ``set_attr``, as a resumed run sets
it). A step's per-world info holds ``is_success`` and ``TimeLimit.truncated`` (plus the episode's entries at its
end), not the single env's state arrays; the batched env's arrays are :attr:`BatchedVecEnv.last_info`.
``get_attr``, ``set_attr`` and ``env_method`` reach each world's single env, which makes that world's resets
(so a start distribution set there applies from its next episode).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from copy import deepcopy
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from stable_baselines3.common.env_util import is_wrapped
from stable_baselines3.common.monitor import Monitor, ResultsWriter
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices, VecEnvStepReturn

from magman_env.vector import MagManVectorEnv

#: Attributes of the adapter's own Monitor equivalents (one value per world), not of the worlds' envs.
MONITOR_ATTRS = ("t_start",)


class BatchedVecEnv(VecEnv):
    """``venv`` (SAME_STEP autoreset) as an SB3 ``VecEnv``; ``monitor_files`` one path (or None) per world,
    opened fresh or, where ``append[k]``, appended to; ``info_keywords`` the step info entries each episode row
    records (Monitor's)."""

    def __init__(self, venv: MagManVectorEnv, monitor_files: Sequence[str | None] | None = None,
                 append: Sequence[bool] | None = None, info_keywords: tuple[str, ...] = ("is_success",)) -> None:
        if venv.autoreset_mode is not AutoresetMode.SAME_STEP:
            raise ValueError("BatchedVecEnv needs a MagManVectorEnv with autoreset_mode=SAME_STEP (SB3 resets a "
                             "world in the step that ends its episode)")
        self.venv = venv
        B = venv.num_envs
        self.info_keywords = tuple(info_keywords)
        now = time.time()
        self.t_start = [now] * B
        files = list(monitor_files) if monitor_files is not None else [None] * B
        modes = list(append) if append is not None else [False] * B
        if len(files) != B or len(modes) != B:
            raise ValueError(f"BatchedVecEnv: one monitor file and append flag per world ({B}), got {len(files)}, "
                             f"{len(modes)}")
        env_id = venv.spec.id if venv.spec is not None else None
        self.writers: list[ResultsWriter | None] = [
            None if f is None else ResultsWriter(f, header={"t_start": now, "env_id": str(env_id)},
                                                 extra_keys=self.info_keywords, override_existing=not a)
            for f, a in zip(files, modes, strict=True)]
        self._returns = np.zeros(B)
        self._lengths = np.zeros(B, dtype=np.int64)
        self.episode_returns: list[list[float]] = [[] for _ in range(B)]
        self.episode_lengths: list[list[int]] = [[] for _ in range(B)]
        self.last_info: dict[str, Any] = {}
        self._actions: np.ndarray | None = None
        super().__init__(B, venv.single_observation_space, venv.single_action_space)

    # --- the VecEnv interface ----------------------------------------------------------------------
    def reset(self) -> np.ndarray:
        """Every world reset with its seed (:meth:`seed`) and options (:meth:`set_options`), as DummyVecEnv
        resets each env (:meth:`MagManVectorEnv.reset_worlds`); both are used once, then cleared."""
        B = self.num_envs
        obs, info = self.venv.reset_worlds(list(self._seeds), [o or None for o in self._options])
        self.last_info = info
        self.reset_infos = [{"is_success": bool(info["is_success"][k])} for k in range(B)]
        self._returns[:] = 0.0
        self._lengths[:] = 0
        self._reset_seeds()
        self._reset_options()
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = actions

    def step_wait(self) -> VecEnvStepReturn:
        obs, rewards, terminated, truncated, info = self.venv.step(self._actions)
        self.last_info = info
        self._returns += rewards
        self._lengths += 1
        dones = terminated | truncated
        success = info["is_success"]
        timeout = truncated & ~terminated
        infos: list[dict[str, Any]] = [{"is_success": bool(s), "TimeLimit.truncated": bool(t)}
                                       for s, t in zip(success.tolist(), timeout.tolist(), strict=True)]
        if dones.any():
            final, final_obs = info["final_info"], info["final_obs"]
            now = time.time()
            for k in np.flatnonzero(dones).tolist():
                ep = infos[k]
                ep["is_success"] = bool(final["is_success"][k])
                ep["terminal_observation"] = final_obs[k]
                ret, length = float(self._returns[k]), int(self._lengths[k])
                record: dict[str, Any] = {"r": round(ret, 6), "l": length, "t": round(now - self.t_start[k], 6)}
                for key in self.info_keywords:
                    record[key] = ep[key]
                self.episode_returns[k].append(ret)
                self.episode_lengths[k].append(length)
                writer = self.writers[k]
                if writer is not None:
                    writer.write_row(record)
                ep["episode"] = record
                self._returns[k] = 0.0
                self._lengths[k] = 0
            self.reset_infos = [{"is_success": bool(s)} for s in success.tolist()]
        return obs, rewards.astype(np.float32), dones, infos

    def close(self) -> None:
        self.venv.close()
        for writer in self.writers:
            if writer is not None:
                writer.close()

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [None] * self.num_envs

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        if attr_name in MONITOR_ATTRS:
            return [getattr(self, attr_name)[k] for k in self._get_indices(indices)]
        if attr_name == "render_mode":
            return [None for _ in self._get_indices(indices)]
        return [self.venv.envs[k].get_wrapper_attr(attr_name) for k in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        for k in self._get_indices(indices):
            if attr_name in MONITOR_ATTRS:
                getattr(self, attr_name)[k] = value
            else:
                setattr(self.venv.envs[k], attr_name, deepcopy(value))

    def env_method(self, method_name: str, *method_args: Any, indices: VecEnvIndices = None,
                   **method_kwargs: Any) -> list[Any]:
        return [self.venv.envs[k].get_wrapper_attr(method_name)(*method_args, **method_kwargs)
                for k in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        """Monitor: True (this adapter is every world's Monitor); else whether the world's env has it."""
        if wrapper_class is Monitor:
            return [True for _ in self._get_indices(indices)]
        return [is_wrapped(self.venv.envs[k], wrapper_class) for k in self._get_indices(indices)]
