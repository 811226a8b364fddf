"""Residual RL on a classical teacher (issue 29): the env's action is the teacher's plus a learned, scaled residual.

``ResidualAction(env, teacher="gradient", scale=0.25)`` runs the teacher (a :mod:`magman_env.control.registry`
controller) inside the wrapper, on the observations of the env it wraps. Every step::

    a = clip(a_teacher(obs) + scale * (high - low) / 2 * r, low, high)       r in [-1, 1]^A, the agent's action

so an agent whose residual is zero *is* the teacher, and the recorder, the evaluation harness and ``make
evaluate`` all see the composed controller. The agent observes the env's observation and the teacher's action,
scaled to [-1, 1] by the action bounds (``observe_teacher=True``): per object as two more columns
``teacher_x, teacher_y`` when the action is two numbers per object and the observation one frame (so the set
policies see it per object), else appended as an action block of the layout.

The residual is in units of the action's half-range: ``scale=0.25`` in forces mode (+-0.2 N) lets the agent move
each force by at most 0.05 N from the teacher's. ``residual_cost`` c > 0 subtracts c x mean(r^2) from every
reward (``info["reward_terms"]["residual"]`` holds the unweighted mean(r^2)): a pull toward the teacher that the
critic sees, so the actor leaves the teacher only where the critic expects more than it costs.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import RecordConstructorArgs

from magman_env.control.registry import make_controller
from magman_env.core import checked_action
from magman_env.layout import ObservationLayout, observation_layout

TEACHER_COLUMNS = ("teacher_x", "teacher_y")


class ResidualAction(gym.Wrapper, RecordConstructorArgs):
    """The teacher's action plus ``scale`` x half-range x the agent's residual in [-1, 1] (see the module).

    Args:
        env: the task's env (its last wrapper: the teacher acts on what this env observes and does).
        teacher: a controller name of :data:`magman_env.control.registry.CONTROLLERS` acting on ``env``.
        scale: the residual's bound as a fraction of the action's half-range, in (0, 1].
        observe_teacher: whether the observation also holds the teacher's action (scaled to [-1, 1]).
        residual_cost: reward subtracted per unit of mean(r^2) (reward units per step; 0: none).
    """

    def __init__(self, env: gym.Env, teacher: str = "gradient", scale: float = 0.25,
                 observe_teacher: bool = True, residual_cost: float = 0.0) -> None:
        RecordConstructorArgs.__init__(self, teacher=teacher, scale=scale, observe_teacher=observe_teacher,
                                       residual_cost=residual_cost)
        gym.Wrapper.__init__(self, env)
        if not isinstance(env.action_space, gym.spaces.Box) or not isinstance(env.observation_space, gym.spaces.Box):
            raise ValueError("ResidualAction needs Box action and observation spaces")
        if not (isinstance(scale, int | float) and 0.0 < float(scale) <= 1.0):
            raise ValueError(f"ResidualAction scale must be in (0, 1], got {scale!r}")
        if not (isinstance(residual_cost, int | float) and np.isfinite(residual_cost) and residual_cost >= 0):
            raise ValueError(f"ResidualAction residual_cost must be a finite number >= 0, got {residual_cost!r}")
        self.residual_cost = float(residual_cost)
        self.teacher_name = teacher
        self.teacher = make_controller(teacher)
        self.scale = float(scale)
        self.observe_teacher = bool(observe_teacher)
        low = env.action_space.low.astype(np.float64)
        high = env.action_space.high.astype(np.float64)
        self._low, self._high = low, high
        self._mid, self._half = (high + low) / 2.0, (high - low) / 2.0
        self._shape = env.action_space.shape
        self.action_space = gym.spaces.Box(-1.0, 1.0, self._shape, np.float32)
        self._teacher_action = np.zeros(self._shape)
        inner = observation_layout(env)
        self._per_object = (self.observe_teacher and inner.n_frames == 1 and not inner.action_blocks
                            and int(np.prod(self._shape)) == 2 * inner.n_objects)
        space = env.observation_space
        if not self.observe_teacher:
            self.observation_layout = inner
        elif self._per_object:
            n, c = inner.n_objects, inner.per_object
            lo = np.concatenate([space.low.reshape(n, c), -np.ones((n, 2))], axis=1).reshape(-1)
            hi = np.concatenate([space.high.reshape(n, c), np.ones((n, 2))], axis=1).reshape(-1)
            self.observation_space = gym.spaces.Box(lo.astype(np.float32), hi.astype(np.float32), dtype=np.float32)
            self.observation_layout = ObservationLayout.frame(n, inner.columns + TEACHER_COLUMNS)
        else:
            size = int(np.prod(self._shape))
            lo = np.concatenate([space.low.reshape(-1), -np.ones(size)])
            hi = np.concatenate([space.high.reshape(-1), np.ones(size)])
            self.observation_space = gym.spaces.Box(lo.astype(np.float32), hi.astype(np.float32), dtype=np.float32)
            self.observation_layout = replace(inner, action_blocks=inner.action_blocks + ((inner.size, size),),
                                              size=inner.size + size)

    # --- the composed controller -------------------------------------------------------------------------
    @property
    def teacher_action(self) -> np.ndarray:
        """The teacher's action for the current observation, in the env's units (a copy)."""
        return self._teacher_action.copy()

    def compose(self, residual: Any) -> np.ndarray:
        """The env's action for the agent's ``residual`` (checked: shape, finite), saturated to the bounds."""
        r = np.clip(checked_action(residual, self._shape), -1.0, 1.0)
        self._last_cost = float(np.mean(r * r))
        return np.clip(self._teacher_action + self.scale * self._half * r, self._low, self._high)

    def _observe(self, obs: np.ndarray) -> np.ndarray:
        self._teacher_action = np.asarray(self.teacher(obs), dtype=np.float64).reshape(self._shape)
        if not self.observe_teacher:
            return obs
        t = np.clip((self._teacher_action - self._mid) / np.where(self._half > 0, self._half, 1.0), -1.0, 1.0)
        if self._per_object:
            n = len(t.reshape(-1)) // 2
            rows = np.concatenate([np.asarray(obs, np.float64).reshape(n, -1), t.reshape(n, 2)], axis=1)
            return rows.reshape(-1).astype(np.float32)
        return np.concatenate([np.asarray(obs, np.float64).reshape(-1), t.reshape(-1)]).astype(np.float32)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):  # type: ignore[override]
        obs, info = self.env.reset(seed=seed, options=options)
        self.teacher.reset(self.env)
        return self._observe(obs), info

    def step(self, action: Any):  # type: ignore[override]
        composed = self.compose(action)
        obs, reward, terminated, truncated, info = self.env.step(composed.astype(self.env.action_space.dtype))
        terms = {**info.get("reward_terms", {}), "residual": self._last_cost}
        info = {**info, "teacher_action": self._teacher_action.copy(), "reward_terms": terms}
        if self.residual_cost:
            reward = float(reward) - self.residual_cost * self._last_cost
        return self._observe(obs), reward, terminated, truncated, info
