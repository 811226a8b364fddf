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

from magman_env.core import checked_action
from magman_env.layout import ABSENT, ObservationLayout, observation_layout


def find_wrapper(env: gym.Env, kind: type) -> Any:
    """The outermost wrapper of type ``kind`` on ``env``'s stack, or None."""
    e: Any = env
    while isinstance(e, gym.Wrapper):
        if isinstance(e, kind):
            return e
        e = e.env
    return None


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


class CoilPatch(gym.Wrapper, RecordConstructorArgs):
    """Coil control with the coils that matter: the action is the currents (A) of the ``size`` x ``size``
    coils around the ball, the patch following the ball over the whole grid; every other coil is off.

    The source's coil control drove a fixed 4 x 4 patch in the centre (seed 4.3). The force of a coil falls
    off within a few pitches, so the allocator restricted to the 2 x 2 coils around the ball already reaches
    a median relative force error of 2e-4 on ``coil-arena``'s questions (4 x 4: 1.4e-4, all 64 coils:
    1.4e-4). A patch that moves with the ball keeps the action small and makes the question the same at
    every cell (the force law is translation invariant away from the walls).

    Patch: for even ``size`` the coils around the grid cell that holds the ball, for odd ``size`` those around
    the nearest coil, shifted inwards at the grid's edges. Chosen from the newest measured position in the
    observation (what a controller on the platform knows).

    Observation (4,): ``patch_dx``, ``patch_dy`` (m), the ball's measured position minus the patch's centre,
    then the desired force ``desired_fx``, ``desired_fy`` (N). The patch's coils sit at fixed offsets from
    its centre (:attr:`coil_offsets`), so these four numbers are the whole question.

    Needs ``MagMan/CoilForce-v0`` in coils mode with one ball, one regular coil grid and no stacked frames or
    actions (no delay, no history).
    """

    def __init__(self, env: gym.Env, size: int = 4) -> None:
        RecordConstructorArgs.__init__(self, size=size)
        gym.Wrapper.__init__(self, env)
        base = env.unwrapped
        layout = observation_layout(env)
        if not getattr(base, "coils_mode", False) or "desired_fx" not in layout.columns:
            raise ValueError("CoilPatch wraps MagMan/CoilForce-v0 in coils mode")
        if base.n_total != 1 or layout.n_frames != 1 or layout.action_blocks:
            raise ValueError("CoilPatch needs one ball and no delay or history (one frame, no stacked actions)")
        if len(base.arrays) != 1:
            raise ValueError("CoilPatch needs one coil array (a regular grid)")
        coils = base.arrays[0].positions
        xs, ys = np.unique(coils[:, 0]), np.unique(coils[:, 1])
        self._cols, self._rows = len(xs), len(ys)
        if self._cols * self._rows != len(coils) or not np.allclose(
                coils, np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)):
            raise ValueError("CoilPatch needs the coils on a regular grid, numbered row by row")
        pitch = float(xs[1] - xs[0]) if len(xs) > 1 else 1.0
        if not 1 <= int(size) <= min(self._cols, self._rows) or not np.allclose(np.diff(xs), pitch):
            raise ValueError(f"size must be in 1..{min(self._cols, self._rows)} on an evenly spaced grid")
        self.size = int(size)
        self._origin, self._pitch = coils[0], pitch
        self._row, self._col = np.divmod(np.arange(self.size * self.size), self.size)  # action order, row by row
        #: (size^2, 2) m: the patch's coils relative to its centre, in action order (row by row).
        self.coil_offsets = self._pitch * (np.stack([self._col, self._row], axis=1) - (self.size - 1) / 2.0)
        self._layout = layout
        self._columns = [layout.column(k) for k in ("x", "y", "desired_fx", "desired_fy")]
        a = base.arrays[0]
        self.action_space = gym.spaces.Box(a.current_min, a.current_max, (self.size * self.size,), dtype=np.float32)
        reach = self._pitch * self.size
        bound = float(base.observation_space.high[self._columns[2]])
        high = np.array([reach, reach, bound, bound], dtype=np.float32)
        self.observation_space = gym.spaces.Box(-high, high, dtype=np.float32)
        self.observation_layout = ObservationLayout.frame(1, ("patch_dx", "patch_dy", "desired_fx", "desired_fy"))
        self._idle = np.clip(np.zeros(len(coils)), a.current_min, a.current_max).astype(np.float32)
        self.patch = np.zeros(self.size * self.size, dtype=np.intp)

    def _first(self, position: float, n: int) -> int:
        """The patch's first coil index along one axis for a ball at ``position`` (m from the first coil)."""
        u = position / self._pitch
        start = np.floor(u) - (self.size // 2 - 1) if self.size % 2 == 0 else np.round(u) - self.size // 2
        return int(np.clip(start, 0, n - self.size))

    def _observe(self, obs: np.ndarray) -> np.ndarray:
        """Chooses the patch for the newest measurement and returns the patch-relative observation."""
        row = self._layout.latest_frame(obs)[0]
        x, y, fx, fy = (row[k] for k in self._columns)
        rel = np.array([x, y]) - self._origin
        i, j = self._first(rel[0], self._cols), self._first(rel[1], self._rows)
        self.patch = ((j + self._row) * self._cols + i + self._col).astype(np.intp)
        centre = self._origin + self._pitch * (np.array([i, j]) + (self.size - 1) / 2.0)
        return np.array([x - centre[0], y - centre[1], fx, fy], dtype=np.float32)

    def currents(self, action: Any) -> np.ndarray:
        """All coils' currents (A) for a patch action: the patch's coils get it, the others are off."""
        full = self._idle.copy()
        full[self.patch] = np.clip(np.asarray(action, dtype=np.float32).reshape(-1), self.action_space.low,
                                   self.action_space.high)
        return full

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):  # type: ignore[override]
        obs, info = self.env.reset(seed=seed, options=options)
        return self._observe(obs), info

    def step(self, action: Any):  # type: ignore[override]
        a = checked_action(action, self.action_space.shape)  # the patch's own entries named, not the grid's
        obs, reward, terminated, truncated, info = self.env.step(self.currents(a))
        info["coil_patch"] = self.patch.copy()
        return self._observe(obs), reward, terminated, truncated, info


#: where :class:`ReplayStarts` draws its fresh episodes' seeds: [FRESH_SEEDS_FROM, FRESH_SEEDS_FROM + 10**9), far
#: from the seeds kept for scoring (1000-1019) and for periodic checks (3000-3019)
FRESH_SEEDS_FROM = 10**7


class ReplayStarts(gym.Wrapper, RecordConstructorArgs):
    """Hard-episode mining: a ``share`` of the resets that give no seed start one of the episodes of ``seeds`` again
    (the env reset with that seed: the same start, goals and groups), the others a fresh episode (reset with a seed
    drawn from [``FRESH_SEEDS_FROM``, + 10**9)). A reset that gives a seed is passed on as it is and seeds the
    wrapper's own draws, so a scoring harness that resets with its seeds sees exactly the task's episodes, and a
    seeded training run draws the same sequence every time.

    For a training set rich in the episodes where a teacher fails (``benchmarks/jam_seeds.py`` finds those of the
    arrangement planner on mixing-hier); the ``seeds`` must be disjoint from the scoring seeds (1000-1019)."""

    def __init__(self, env: gym.Env, seeds: list[int], share: float = 0.5) -> None:
        RecordConstructorArgs.__init__(self, seeds=seeds, share=share)
        gym.Wrapper.__init__(self, env)
        if not seeds or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds):
            raise ValueError(f"ReplayStarts seeds must be a non-empty list of integers >= 0, got {seeds!r}")
        if not (isinstance(share, int | float) and 0.0 <= float(share) <= 1.0):
            raise ValueError(f"ReplayStarts share must be in [0, 1], got {share!r}")
        self.seeds = [int(s) for s in seeds]
        self.share = float(share)
        self._rng: np.random.Generator | None = None
        self.replayed: int | None = None  # the seed the current episode replays (None: a fresh one or a given seed)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):  # type: ignore[override]
        self.replayed = None
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            return self.env.reset(seed=seed, options=options)
        if self._rng is None:  # never seeded: the wrapper's draws from fresh entropy
            self._rng = np.random.default_rng()
        if self._rng.random() < self.share:
            self.replayed = self.seeds[int(self._rng.integers(len(self.seeds)))]
            episode = self.replayed
        else:
            episode = FRESH_SEEDS_FROM + int(self._rng.integers(10**9))
        obs, info = self.env.reset(seed=episode, options=options)
        info["replayed_seed"] = self.replayed
        return obs, info
