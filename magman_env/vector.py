"""Many worlds in one call: :class:`MagManVectorEnv`, B independent worlds of one task behind Gymnasium's
``VectorEnv``, their physics in one :class:`~magman_env.engines.batched.BatchedRigidEngine` and their
observation, reward terms, termination and autoreset as numpy over all of them (issue 30).

World k is the env ``gym.make(env_id, **kwargs)`` that ``reset(seed=s_k)`` and the same actions give: the
same observations, rewards, terminations, truncations (``max_episode_steps``) and ``info`` entries (as arrays
over the worlds, Gymnasium's vector convention, with their ``_key`` masks). Each world keeps that single env
(:attr:`MagManVectorEnv.envs`) for its resets (placement, goals, its random generator, a fresh pymunk space);
between resets only the batch steps, so those envs' own state is the reset's. Seeds: ``reset(seed=s)`` gives
world k the seed s + k (a list gives one per world), as Gymnasium's ``SyncVectorEnv`` does; later episodes
draw from each world's own generator. :meth:`MagManVectorEnv.reset_worlds` resets every world with its own seed
and options (what a list of single envs reset one by one gives, SB3's ``DummyVecEnv`` after ``set_options``).
Autoreset: ``autoreset_mode`` NEXT_STEP (Gymnasium's default: the step
after an episode's end resets that world and returns its first observation with reward 0), SAME_STEP (the
step that ends an episode resets it at once; its last observation and info are in ``info["final_obs"]``,
``info["final_info"]``) or DISABLED (``reset(options={"reset_mask": mask})`` resets the worlds named).

Batched tasks: ``MagMan/Position-v0`` (:class:`~magman_env.envs.position.PositionEnv` with its
:class:`~rewards.position.PositionReward`), coils or forces mode with dynamics, any ``delay``, camera noise
and ``share_velocity``. :func:`vector_support` says why another configuration is not (error-controlled or
kinematic physics, custom force laws or rewards, wrappers other than the registry's, rendering, other tasks);
the constructor raises :class:`NotBatched` (a ``ValueError``) with that reason in one line; a bad parameter
raises the env's own one-line ``ValueError``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space
from numpy.typing import NDArray

from magman_env.core import ACTION_KINDS, MagManEnv, checked_action
from magman_env.engines.batched import BatchedRigidEngine, batch_support
from magman_env.envs.position import PositionEnv
from magman_env.physics.constants import CONTROL_PERIOD
from rewards.position import PositionReward

FloatArray = NDArray[np.float64]
#: The wrappers ``gym.make`` adds, which change nothing a world computes.
REGISTRY_WRAPPERS = (gym.wrappers.TimeLimit, gym.wrappers.OrderEnforcing, gym.wrappers.PassiveEnvChecker)
#: The reset options that choose a subset of the objects: a world of fewer bodies does not fit the batch.
SUBSET_OPTIONS = ("min_objects", "max_objects")
INFO_KEYS = ("true_positions", "true_velocities", "true_angles", "coil_forces", "active", "time", "is_success",
             "reward_terms")


class NotBatched(ValueError):
    """The env's configuration does not run batched (:func:`vector_support` says why); a ``ValueError``."""


def _unwrap(env: gym.Env) -> tuple[MagManEnv | None, int | None, str | None]:
    """The base env under ``gym.make``'s wrappers, TimeLimit's ``max_episode_steps`` (None without one) and why
    the wrapper chain is not batched (None when it is)."""
    steps = None
    while isinstance(env, gym.Wrapper):
        if not isinstance(env, REGISTRY_WRAPPERS):
            return None, None, f"is wrapped in {type(env).__name__}; only gym.make's own wrappers are batched"
        if isinstance(env, gym.wrappers.TimeLimit):
            steps = int(env._max_episode_steps)
        env = env.env
    if not isinstance(env, MagManEnv):
        return None, None, f"is a {type(env).__name__}, not a MagMan env"
    return env, steps, None


def vector_support(env: gym.Env) -> str | None:
    """Why ``env`` (a ``gym.make`` env, reset or not) cannot run as a world of :class:`MagManVectorEnv`, or None
    when it can."""
    base, _, reason = _unwrap(env)
    if reason is not None:
        return reason
    assert base is not None
    if type(base) not in TASKS:
        return f"is a {type(base).__name__}; batched tasks: {', '.join(t.__name__ for t in TASKS)}"
    if base.render_mode is not None:
        return f"renders (render_mode={base.render_mode!r}), which is not batched"
    reason = TASKS[type(base)].support(base)
    if reason is not None:
        return reason
    reason = batch_support(base.engine, base.actuation)
    return None if reason is None else f"{reason}"


class _PositionTask:
    """Position's per-step logic (:class:`~magman_env.envs.position.PositionEnv`, its reward) on B worlds."""

    @staticmethod
    def support(env: MagManEnv) -> str | None:
        if type(env.reward_fn) is not PositionReward:
            return f"has the reward {type(env.reward_fn).__name__}; only PositionReward is batched"
        return None

    def __init__(self, env: MagManEnv, count: int) -> None:
        reward = env.reward_fn
        assert isinstance(reward, PositionReward)
        self.tolerance, self.speed_tolerance = float(reward.tolerance), float(reward.speed_tolerance)
        self.weights = dict(env.reward_weights)
        self.coils_mode = env.coils_mode
        self.n = env.n_total
        self.goals = np.zeros((count, self.n, 2))  # m
        self.distances = np.zeros((count, self.n))  # m
        self.done = np.zeros((count, self.n), dtype=bool)
        self.all_done = np.zeros(count, dtype=bool)
        self.terms = {name: np.zeros(count) for name in PositionReward.TERMS}

    def reset_world(self, k: int, env: MagManEnv) -> None:
        """World ``k`` after its single env's reset: its goals and its reset's reward terms."""
        assert isinstance(env, PositionEnv)
        self.goals[k] = env.goals
        self.distances[k] = env.distances
        self.done[k] = env.done

    def columns(self) -> FloatArray:
        """(B, N, 2) the task's observation columns: the goals, m."""
        return self.goals

    def update(self, positions: FloatArray, velocities: FloatArray) -> None:
        """PositionEnv._task_update on every world: goal distances (B, N) m and the done balls."""
        delta = positions - self.goals
        self.distances = np.hypot(delta[..., 0], delta[..., 1])
        done = self.distances < self.tolerance
        done &= np.hypot(velocities[..., 0], velocities[..., 1]) < self.speed_tolerance
        self.done = done

    def step_terms(self, action: FloatArray) -> dict[str, FloatArray]:
        """PositionReward.terms of every world (B,) each, for the saturated ``action`` (B, A)."""
        n = self.n
        # the distances added ball by ball in order (as rewards.total adds a small array)
        distance = np.add.reduce(np.ascontiguousarray(self.distances.T), axis=0) / n
        if self.coils_mode:  # every current spread evenly over the balls (MagManEnv.action_per_object)
            spread = action / math.sqrt(n)
            act = np.add.reduce(spread * spread, axis=1)
        else:
            act = np.add.reduce(action * action, axis=1) / n
        n_done = np.add.reduce(self.done, axis=1, dtype=np.float64)
        self.all_done = n_done == n
        all_done = self.all_done.astype(np.float64)
        return {"distance": distance, "action": act, "ball_done": n_done, "all_done": all_done,
                "finish_closeness": all_done * np.maximum(0.0, 1.0 - distance / self.tolerance)}

    def reward(self, terms: Mapping[str, FloatArray]) -> FloatArray:
        """rewards.weighted_sum of every world: the same additions in the same order."""
        out = np.zeros(len(self.goals))
        for key, w in self.weights.items():
            out = out + w * terms[key]
        return out

    def outcome(self, terms: Mapping[str, FloatArray]) -> NDArray[np.bool_]:
        """(B,) terminated = succeeded: every ball done (as :meth:`step_terms` found)."""
        return self.all_done


#: base env class -> its batched logic
TASKS: dict[type, type] = {PositionEnv: _PositionTask}


def _masked(info: Mapping[str, Any], mask: NDArray[np.bool_]) -> dict[str, Any]:
    """``info``'s entries (nested dicts too) kept for the worlds of ``mask`` and zero elsewhere, each with its
    ``_key`` mask: what Gymnasium's vector envs give as ``final_info``."""
    out: dict[str, Any] = {}
    for key, value in info.items():
        if key.startswith("_"):
            continue
        if isinstance(value, dict):
            out[key] = _masked(value, mask)
        else:
            out[key] = np.where(mask.reshape((-1,) + (1,) * (value.ndim - 1)), value, np.zeros((), value.dtype))
        out[f"_{key}"] = mask.copy()
    return out


class MagManVectorEnv(gym.vector.VectorEnv):
    """``num_envs`` worlds of ``gym.make(env_id, **kwargs)`` stepped together (module doc).

    Args:
        env_id: a registered MagMan id with a batched task (``MagMan/Position-v0``).
        num_envs: B, the number of worlds.
        autoreset_mode: an :class:`~gymnasium.vector.AutoresetMode` (or its value), NEXT_STEP by default.
        **kwargs: the env's parameters, as ``gym.make`` takes them (``max_episode_steps`` included), validated
            by the env itself (an unknown or bad one raises its one-line ``ValueError``).
    """

    def __init__(self, env_id: str = "MagMan/Position-v0", num_envs: int = 1,
                 autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP, **kwargs: Any) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, int | np.integer) or num_envs < 1:
            raise ValueError(f"MagManVectorEnv: num_envs must be an integer >= 1, got {num_envs!r}")
        try:
            self.autoreset_mode = AutoresetMode(autoreset_mode)
        except ValueError:
            raise ValueError(f"MagManVectorEnv: autoreset_mode must be one of {[m.value for m in AutoresetMode]}, "
                             f"got {autoreset_mode!r}") from None
        first = gym.make(env_id, **kwargs)
        reason = vector_support(first)
        if reason is not None:
            first.close()
            raise NotBatched(f"MagManVectorEnv: {env_id} with these parameters {reason}")
        B = self.num_envs = int(num_envs)
        self.envs: list[gym.Env] = [first] + [gym.make(env_id, **kwargs) for _ in range(B - 1)]
        base, steps, _ = _unwrap(first)
        assert base is not None
        self.env_id, self.spec = env_id, first.spec
        self.max_episode_steps = steps
        self.single_observation_space = first.observation_space
        self.single_action_space = first.action_space
        self.observation_space = batch_space(self.single_observation_space, B)
        self.action_space = batch_space(self.single_action_space, B)
        self.metadata = {"autoreset_mode": self.autoreset_mode, "render_modes": []}
        self.render_mode = None
        self.observation_layout = base.observation_layout
        c = base.config
        self.n_total = base.n_total
        self._delay_k = int(c["delay"])
        self._share_velocity = bool(c["share_velocity"])
        self._noise = (float(c["position_error_mean"]), float(c["position_error_std"]))
        self._upper = np.array([base.width, base.height])
        self._low = base._low.reshape(-1)
        self._high = base._high.reshape(-1)
        self._action_shape = (B, *base.action_space.shape)
        self.engine = BatchedRigidEngine(base.engine, base.actuation, B, CONTROL_PERIOD)
        self.task = TASKS[type(base)](base, B)
        frame = base.observation_layout.frame_size
        self._frames = np.zeros((B, 2 * self._delay_k + 1, frame))  # the delay line's raw frames, oldest first
        self._actions = np.zeros((B, self._delay_k, base.action_space.shape[0]))  # its actions, oldest first
        self._obs = np.zeros((B, *self.single_observation_space.shape), dtype=np.float32)
        self._coil_forces = np.zeros((B, self.n_total, 2))  # N, at the start of each world's last step
        self._success = np.zeros(B, dtype=bool)
        self._elapsed = np.zeros(B, dtype=np.int64)
        self._autoreset = np.zeros(B, dtype=bool)
        self._rngs: list[np.random.Generator] = [base.np_random] * B
        self._all = np.arange(B, dtype=np.intp)
        self._ones = np.ones(B, dtype=bool)
        self._ones.flags.writeable = False
        self._active = np.ones((B, self.n_total), dtype=bool)  # every object takes part (no subsets)
        self._ready = False

    # --- reset -------------------------------------------------------------------------------------
    def reset(self, *, seed: int | Sequence[int | None] | None = None,
              options: Mapping[str, Any] | None = None) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Reset every world (or those of ``options["reset_mask"]``, a (B,) bool array): world k with seed
        ``seed + k`` (an int), ``seed[k]`` (a list) or unseeded (None); ``options`` go to every world's reset."""
        B = self.num_envs
        if seed is None:
            seeds: list[int | None] = [None] * B
        elif isinstance(seed, int | np.integer) and not isinstance(seed, bool):
            seeds = [int(seed) + k for k in range(B)]
        else:
            seeds = list(seed)
            if len(seeds) != B:
                raise ValueError(f"MagManVectorEnv.reset: seed must be an int or one per world ({B}), got {len(seeds)}")
        opts = dict(options or {})
        mask = opts.pop("reset_mask", None)
        if mask is None:
            mask = self._ones
        else:
            mask = np.asarray(mask)
            if mask.shape != (B,) or mask.dtype != np.bool_:
                raise ValueError(f"MagManVectorEnv.reset: options['reset_mask'] must be a ({B},) bool array, got "
                                 f"shape {mask.shape}, dtype {mask.dtype}")
            if not self._ready and not mask.all():
                raise ValueError("MagManVectorEnv.reset: the first reset resets every world (no reset_mask)")
        return self._reset(mask, seeds, [opts] * B, "reset")

    def reset_worlds(self, seeds: Sequence[int | None],
                     options: Sequence[Mapping[str, Any] | None]) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Reset every world, world k with its own seed ``seeds[k]`` (None: unseeded) and reset options
        ``options[k]`` (None or empty: none): what single envs reset one by one with those arguments give (SB3's
        ``DummyVecEnv`` after ``set_options``). The first reset may be this one; no ``reset_mask`` (every world
        resets). Returns the observations and info of :meth:`reset`."""
        B = self.num_envs
        seeds, options = list(seeds), list(options)
        if len(seeds) != B or len(options) != B:
            raise ValueError(f"MagManVectorEnv.reset_worlds: one seed and one options entry per world ({B}), got "
                             f"{len(seeds)} and {len(options)}")
        per_world = [dict(o or {}) for o in options]
        for k, opts in enumerate(per_world):
            if "reset_mask" in opts:
                raise ValueError(f"MagManVectorEnv.reset_worlds: world {k}'s options hold 'reset_mask'; every world "
                                 "resets here (reset(options={'reset_mask': mask}) resets some)")
        return self._reset(self._ones, seeds, per_world, "reset_worlds")

    def _reset(self, mask: NDArray[np.bool_], seeds: Sequence[int | None], options: Sequence[Mapping[str, Any]],
               caller: str) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """The worlds of ``mask`` reset, world k with ``seeds[k]`` and ``options[k]`` (checked first: none may
        choose a subset of the objects); the batch ready to step, their autoresets done."""
        for opts in options:
            for name in SUBSET_OPTIONS:
                if name in opts and opts[name] != self.n_total:
                    raise ValueError(f"MagManVectorEnv.{caller}: option {name!r} = {opts[name]!r} would leave fewer "
                                     f"bodies than the batch's {self.n_total}; a random subset of the objects is not "
                                     "batched")
        for k in np.flatnonzero(mask).tolist():
            self._reset_world(k, seeds[k], options[k])
        self._ready = True
        self._autoreset[mask] = False
        return self._obs.copy(), self._info()

    def _reset_world(self, k: int, seed: int | None, options: Mapping[str, Any] | None) -> None:
        """World ``k``'s single env reset (placement, goals, generator, a new space), taken into the batch."""
        obs, _ = self.envs[k].reset(seed=seed, options=dict(options) if options else None)
        base = self.envs[k].unwrapped
        assert isinstance(base, MagManEnv)
        self.engine.attach(k, base.engine)
        self.task.reset_world(k, base)
        frames, actions = base._delay.frames, base._delay.actions
        for j in range(self._frames.shape[1]):
            self._frames[k, j] = frames[j]
        for j in range(self._delay_k):
            self._actions[k, j] = actions[j]
        self._obs[k] = obs
        terms = base.initial_terms
        for name, arr in self.task.terms.items():
            arr[k] = terms[name]
        self._success[k] = base._task_outcome(terms)[1]
        self._coil_forces[k] = 0.0
        self._elapsed[k] = 0
        self._rngs[k] = base.np_random

    # --- step --------------------------------------------------------------------------------------
    def _saturated(self, actions: Any) -> FloatArray:
        """(B, A) float64 actions clipped to the action space (a copy), each world's as its env's
        ``validate_action``; ``ValueError`` naming the world on a bad shape, dtype, NaN or inf."""
        raw = np.asarray(actions)
        if raw.shape != self._action_shape or raw.dtype.kind not in ACTION_KINDS:
            if raw.ndim == len(self._action_shape) and raw.shape[:1] == (self.num_envs,):
                for k in range(self.num_envs):
                    try:
                        checked_action(raw[k], self._action_shape[1:])
                    except ValueError as exc:
                        raise ValueError(f"world {k}: {exc}") from None
            raise ValueError(f"actions must have shape {self._action_shape} (one row per world), got {raw.shape}")
        a = raw.astype(np.float64)
        bad = self.engine._k.saturate_rows(a, self._low, self._high)
        if bad >= 0:
            try:
                checked_action(raw[bad], self._action_shape[1:])
            except ValueError as exc:
                raise ValueError(f"world {bad}: {exc}") from None
        return a

    def step(self, actions: Any) -> tuple[NDArray[np.float32], FloatArray, NDArray[np.bool_], NDArray[np.bool_],
                                          dict[str, Any]]:
        if not self._ready:
            raise RuntimeError("MagManVectorEnv.step: call reset() first")
        a = self._saturated(actions)
        B = self.num_envs
        resetting: NDArray[np.bool_] | None = None
        sel = self._all
        if self._autoreset.any():
            if self.autoreset_mode is AutoresetMode.DISABLED:
                raise RuntimeError(f"MagManVectorEnv.step: worlds {np.flatnonzero(self._autoreset).tolist()} ended; "
                                   "reset them first (reset(options={'reset_mask': mask}))")
            if self.autoreset_mode is AutoresetMode.NEXT_STEP:
                resetting = self._autoreset.copy()
                sel = np.flatnonzero(~resetting).astype(np.intp)
        rewards = np.zeros(B)
        terminated = np.zeros(B, dtype=bool)
        truncated = np.zeros(B, dtype=bool)
        if sel.size:
            rewards, terminated, truncated = self._step_worlds(a, sel)
        if resetting is not None:
            for k in np.flatnonzero(resetting).tolist():
                self._reset_world(k, None, None)
            rewards[resetting] = 0.0
            terminated[resetting] = truncated[resetting] = False
        info = self._info()
        ended = terminated | truncated
        if self.autoreset_mode is AutoresetMode.SAME_STEP and ended.any():
            final_obs = np.full(B, None, dtype=object)  # Gymnasium's: the ended worlds' own arrays, None elsewhere
            for k in np.flatnonzero(ended).tolist():
                final_obs[k] = self._obs[k].copy()
            info.update({"final_obs": final_obs, "_final_obs": ended.copy(), "final_info": _masked(info, ended),
                         "_final_info": ended.copy()})
            for k in np.flatnonzero(ended).tolist():
                self._reset_world(k, None, None)
            fresh = self._info()
            for key in INFO_KEYS:
                info[key] = fresh[key]
        self._autoreset = ended if self.autoreset_mode is not AutoresetMode.SAME_STEP else np.zeros(B, dtype=bool)
        return self._obs.copy(), rewards, terminated, truncated, info

    def _step_worlds(self, a: FloatArray, sel: NDArray[np.intp]) -> tuple[FloatArray, NDArray[np.bool_],
                                                                              NDArray[np.bool_]]:
        """One control step of the worlds ``sel`` (all of them but those an autoreset resets now)."""
        e, task = self.engine, self.task
        everyone = sel is self._all
        start = e.step(a, sel)
        if everyone:
            np.copyto(self._coil_forces, start)
        else:
            self._coil_forces[sel] = start[sel]
        pos, vel = e.positions, e.velocities
        task.update(pos, vel)
        frame = self._measure(pos, vel, sel)
        if self._delay_k:
            self._frames[:, :-1] = self._frames[:, 1:]
            self._actions[:, :-1] = self._actions[:, 1:]
            self._actions[:, -1] = a
        self._frames[:, -1] = frame
        obs = self._observation()
        terms = task.step_terms(a)
        reward = task.reward(terms)
        done = task.outcome(terms)
        self._elapsed[sel] += 1
        limit = self.max_episode_steps
        truncated = (self._elapsed >= limit) if limit is not None else np.zeros(self.num_envs, dtype=bool)
        if everyone:
            self._obs[...] = obs
            for name, arr in task.terms.items():
                arr[...] = terms[name]
            self._success[...] = done
            return reward, done, truncated
        self._obs[sel] = obs[sel]
        for name, arr in task.terms.items():
            arr[sel] = terms[name][sel]
        self._success[sel] = done[sel]
        return reward, done, truncated

    def _measure(self, pos: FloatArray, vel: FloatArray, sel: NDArray[np.intp]) -> FloatArray:
        """(B, frame) raw frames: measured positions (camera noise from each world's generator, clipped to the
        arena), [velocities,] the task's columns; MagManEnv._measure on every world."""
        mean, std = self._noise
        if std == 0.0 and mean == 0.0:
            noisy = pos
        else:
            noisy = pos.copy()
            for k in sel.tolist():
                noisy[k] += self._rngs[k].normal(mean, std, size=noisy[k].shape)
        measured = np.maximum(noisy, 0.0)
        np.minimum(measured, self._upper, out=measured)
        parts = (measured, vel, self.task.columns()) if self._share_velocity else (measured, self.task.columns())
        return np.concatenate(parts, axis=2).reshape(self.num_envs, -1)

    def _observation(self) -> NDArray[np.float32]:
        """The delay line's observation of every world (sensing.DelayLine.observation)."""
        k = self._delay_k
        if not k:
            return self._frames[:, 0].astype(np.float32)
        parts: list[FloatArray] = []
        for j in range(k):
            parts += [self._frames[:, j], self._actions[:, j]]
        parts.append(self._frames[:, k])
        return np.concatenate(parts, axis=1, dtype=np.float32)

    def _info(self) -> dict[str, Any]:
        """Every world's ``info`` as arrays (B, ...) with Gymnasium's ``_key`` masks (all True)."""
        e = self.engine
        terms = {name: arr.copy() for name, arr in self.task.terms.items()}
        terms.update({f"_{name}": self._ones for name in self.task.terms})
        info = {"true_positions": e.positions.copy(), "true_velocities": e.velocities.copy(),
                "true_angles": e.angles.copy(), "coil_forces": self._coil_forces.copy(),
                "active": self._active.copy(), "time": e.time.copy(),
                "is_success": self._success.copy(), "reward_terms": terms}
        info.update({f"_{key}": self._ones for key in INFO_KEYS})
        return info

    def close_extras(self, **kwargs: Any) -> None:
        for env in self.envs:
            env.close()
