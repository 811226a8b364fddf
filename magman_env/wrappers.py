"""Wrappers the source's experiments used (seed 4.1-4.3). Gymnasium's own (TimeLimit, RescaleAction,
FrameStackObservation, RecordVideo, ...) are used as they are; these add what they do not cover.

A wrapper that changes the observation's layout publishes the new one as ``observation_layout``
(:func:`magman_env.layout.observation_layout` finds the outermost one on any stack)."""

from __future__ import annotations

from collections import deque
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import RecordConstructorArgs

from magman_env.layout import ABSENT, ObservationLayout, observation_layout


class VariableObjects(gym.Wrapper, RecordConstructorArgs):
    """Every reset uses a random number of objects in [min_objects, max_objects]; the observation keeps the
    size of the full set and absent objects read -1 (padding, seed 4.1.1)."""

    def __init__(self, env: gym.Env, min_objects: int, max_objects: int | None = None) -> None:
        RecordConstructorArgs.__init__(self, min_objects=min_objects, max_objects=max_objects)
        gym.Wrapper.__init__(self, env)
        total = env.unwrapped.n_total
        self.min_objects = int(min_objects)
        self.max_objects = int(max_objects if max_objects is not None else total)
        if not 1 <= self.min_objects <= self.max_objects <= total:
            raise ValueError(f"need 1 <= min_objects <= max_objects <= {total}")

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):  # type: ignore[override]
        opts = {"min_objects": self.min_objects, "max_objects": self.max_objects, **(options or {})}
        return self.env.reset(seed=seed, options=opts)


class HistoryStack(gym.Wrapper, RecordConstructorArgs):
    """Observation (w_{n-k}, a_{n-k}, ..., w_{n-1}, a_{n-1}, w_n): the last k + 1 observations interleaved
    with the k actions between them, so a policy without velocities can infer them (seed 4.2.2, "past three
    observations and actions" for k = 2). Before the first step the history repeats the first observation
    with zero (or the nearest in-range) actions."""

    def __init__(self, env: gym.Env, k: int = 2) -> None:
        RecordConstructorArgs.__init__(self, k=k)
        gym.Wrapper.__init__(self, env)
        if k < 1:
            raise ValueError("HistoryStack needs k >= 1")
        self.k = k
        obs_space, act_space = env.observation_space, env.action_space
        assert isinstance(obs_space, gym.spaces.Box) and isinstance(act_space, gym.spaces.Box)
        low = ObservationLayout.interleave([obs_space.low] * (k + 1), [act_space.low] * k)
        high = ObservationLayout.interleave([obs_space.high] * (k + 1), [act_space.high] * k)
        self.observation_space = gym.spaces.Box(low.astype(np.float32), high.astype(np.float32), dtype=np.float32)
        self.observation_layout: ObservationLayout = observation_layout(env).stacked(k, act_space.shape[0])
        self._obs: deque[np.ndarray] = deque(maxlen=k + 1)
        self._act: deque[np.ndarray] = deque(maxlen=k)
        self._idle = np.clip(np.zeros(act_space.shape), act_space.low, act_space.high).astype(np.float32)

    def _stack(self) -> np.ndarray:
        return ObservationLayout.interleave(list(self._obs), list(self._act)).astype(np.float32)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):  # type: ignore[override]
        obs, info = self.env.reset(seed=seed, options=options)
        for _ in range(self.k + 1):
            self._obs.append(np.asarray(obs, dtype=np.float32))
        for _ in range(self.k):
            self._act.append(self._idle)
        return self._stack(), info

    def step(self, action: Any):  # type: ignore[override]
        obs, reward, terminated, truncated, info = self.env.step(action)
        act_space = self.env.action_space
        self._act.append(np.clip(np.asarray(action, dtype=np.float32), act_space.low, act_space.high))
        self._obs.append(np.asarray(obs, dtype=np.float32))
        return self._stack(), reward, terminated, truncated, info


class MeasurementNoise(gym.ObservationWrapper, RecordConstructorArgs):
    """Gaussian error N(mean, std) (m) on the measured positions of the observation, outside the env.

    Only the (x, y) columns of present objects change; absent objects keep reading -1. Draws from the env's
    ``np_random``, so a seeded reset makes it repeatable.
    """

    def __init__(self, env: gym.Env, std: float = 0.0007, mean: float = 0.0) -> None:
        RecordConstructorArgs.__init__(self, std=std, mean=mean)
        gym.ObservationWrapper.__init__(self, env)
        base = env.unwrapped
        layout = observation_layout(env)
        if layout.n_frames > 1:  # each frame would get new noise in every observation it appears in
            raise ValueError("MeasurementNoise expects an env without delay; use position_error_std there")
        self._mask = layout.position_mask()
        self._upper = np.tile([base.width, base.height], layout.n_objects)
        self.std, self.mean = float(std), float(mean)

    def observation(self, observation: np.ndarray) -> np.ndarray:
        obs = np.asarray(observation, dtype=np.float64).copy()
        pos = obs[self._mask]
        present = pos != ABSENT
        noisy = np.clip(pos + self.unwrapped.np_random.normal(self.mean, self.std, pos.shape), 0.0, self._upper)
        obs[self._mask] = np.where(present, noisy, pos)
        return obs.astype(np.float32)


class StartCurriculum(gym.Wrapper, RecordConstructorArgs):
    """Start distribution normal about ``centre`` (m, default the env's ``start_centre``) with a standard
    deviation ``sigma`` (m) that widens: by ``growth`` each time ``successes_to_widen`` successful episodes
    have ended, or when a training callback calls :meth:`set_sigma` (the source's coil-control curriculum,
    seed 4.3.2). Sets the env's start distribution through ``MagManEnv.set_start_distribution``."""

    def __init__(self, env: gym.Env, sigma: float = 0.005, sigma_max: float = 0.1, growth: float = 1.25,
                 successes_to_widen: int = 5, centre: tuple[float, float] | None = None) -> None:
        RecordConstructorArgs.__init__(self, sigma=sigma, sigma_max=sigma_max, growth=growth,
                                       successes_to_widen=successes_to_widen, centre=centre)
        gym.Wrapper.__init__(self, env)
        self.centre = np.asarray(centre if centre is not None else env.unwrapped.start_centre, dtype=np.float64)
        self.sigma_max, self.growth, self.successes_to_widen = sigma_max, growth, successes_to_widen
        self._successes = 0
        self.set_sigma(sigma)

    @property
    def sigma(self) -> float:
        """The start standard deviation now, m."""
        return self._sigma

    def set_sigma(self, sigma: float) -> None:
        """Set the start standard deviation (m), capped at ``sigma_max``; from the next reset on."""
        if not sigma > 0:
            raise ValueError("sigma must be positive")
        self._sigma = float(min(sigma, self.sigma_max))
        self.env.unwrapped.set_start_distribution(self.centre, self._sigma)

    def step(self, action: Any):  # type: ignore[override]
        obs, reward, terminated, truncated, info = self.env.step(action)
        if (terminated or truncated) and info.get("is_success"):
            self._successes += 1
            if self._successes >= self.successes_to_widen:
                self._successes = 0
                self.set_sigma(self.sigma * self.growth)
        info["start_sigma"] = self.sigma
        return obs, reward, terminated, truncated, info
