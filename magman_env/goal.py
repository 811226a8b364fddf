"""Position control as a goal-conditioned env (Gymnasium-Robotics' ``GoalEnv`` convention), for hindsight
experience replay (SB3's ``HerReplayBuffer``).

:class:`GoalPosition` wraps a Position env (``MagMan/Position-v0`` or a catalogue task on it, 1 ball or N)
and splits its observation into a dict: what the policy observes besides the goal, the goal the balls have
reached and the goal they are asked for. ``compute_reward(achieved_goal, desired_goal, info)`` is the env's
own reward recomputed for any goal, one transition or a batch, so a replay buffer can relabel a transition
with a goal reached later in its episode.

The zoo recipe ``zoo_configs/recipes/her/`` applies it through the zoo key ``env_wrapper:
magman_env.goal.GoalPosition`` on the position tasks (no task id of its own).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import RecordConstructorArgs
from numpy.typing import NDArray

from magman_env.envs.position import PositionEnv
from magman_env.layout import ObservationLayout, observation_layout
from magman_env.wrappers import MeasurementNoise
from rewards.position import GOAL_TOLERANCE, SPEED_TOLERANCE, PositionReward

FloatArray = NDArray[np.float64]
GOAL_COLUMNS = ("goal_x", "goal_y")
#: the keys of ``info`` that :meth:`GoalPosition.compute_reward` reads besides the goals
INFO_KEYS = ("true_velocities", "reward_terms")
HER_HINT = ("give the env's info of each transition (SB3: HerReplayBuffer with replay_buffer_kwargs "
            "copy_info_dict=True)")


def strip_columns(layout: ObservationLayout, drop: Sequence[str]) -> tuple[NDArray[np.bool_], ObservationLayout]:
    """(keep mask over the flat vector, the layout of the kept entries) with columns ``drop`` removed from every
    frame (stacked actions stay)."""
    idx = [layout.column(c) for c in drop]
    row = np.ones((layout.n_objects, layout.per_object), dtype=bool)
    row[:, idx] = False
    keep = np.ones(layout.size, dtype=bool)
    for s in layout.frame_offsets:
        keep[s:s + layout.frame_size] = row.reshape(-1)
    before = np.concatenate([[0], np.cumsum(keep)])  # kept entries before each index
    columns = tuple(c for c in layout.columns if c not in drop)
    frames = tuple(int(before[s]) for s in layout.frame_offsets)
    actions = tuple((int(before[s]), n) for s, n in layout.action_blocks)
    return keep, ObservationLayout(layout.n_objects, columns, frames, actions, int(keep.sum()))


class GoalPosition(gym.Wrapper, RecordConstructorArgs):
    """A Position env as a goal env: Dict observation and a batched ``compute_reward``.

    ## Observation (``Dict``)
    | key | shape | dtype | content |
    |---|---|---|---|
    | ``observation`` | (K,) | float32 | the wrapped env's observation without the goal columns (``goal_x``,
      ``goal_y``) of any frame: per ball x, y (m) [, vx, vy (m/s)], and with ``HistoryStack`` the past frames
      and actions as there; :attr:`observation_layout` describes it |
    | ``achieved_goal`` | (2N,) | float64 | every ball's true position (x_1, y_1, x_2, ...), m |
    | ``desired_goal`` | (2N,) | float64 | every ball's goal, same order, m |

    ``observation`` leaves the goal out so that a relabelled ``desired_goal`` is the only goal the policy
    sees. The goals are float64, the env's own numbers, so the reward recomputed from them is the env's to
    the last bit. The observation is exact here (no delay, no camera noise; refused otherwise): the achieved
    goal equals the measured positions in ``observation`` and shows the policy nothing the env hides.

    ## Reward (``compute_reward``)
    The env's reward (:class:`rewards.position.PositionReward` with the env's ``reward_weights``, the task's
    -10 on ``distance`` included), for ``achieved_goal`` a and ``desired_goal`` g, d_i = |a_i - g_i| (m):
    ``w_distance * mean_i d_i + w_action * action + w_ball_done * #done + w_all_done * [all done] +
    w_finish_closeness * [all done] * max(0, 1 - mean_i d_i / tolerance)``, a ball done when d_i < 5 mm and
    its true speed < 0.01 m/s. The speed and the ``action`` term (mean squared action per ball) are not
    functions of the goals: they come from ``info`` (``info["true_velocities"]``,
    ``info["reward_terms"]["action"]``, the env's own info of that transition). So SB3's
    ``HerReplayBuffer`` needs ``copy_info_dict=True``; without an info (its default passes ``{}``) the
    reward raises ``ValueError`` rather than silently dropping terms. ``compute_reward(a, g, info)`` on a
    step's ``achieved_goal``, ``desired_goal`` and ``info`` returns that step's reward; with arrays of
    shape (B, 2N) and B infos (a list or an object array) it returns (B,) float64.

    ## Episode end
    The env's: terminated (``is_success``) when every ball is done for the episode's goals, truncated by the
    time limit (500 steps, 10 s). ``compute_terminated`` gives the same test for any goal;
    ``compute_truncated`` is always False (the limit is the ``TimeLimit``'s). A relabelled transition keeps
    the stored termination of its episode (SB3's HER does): only an episode's final, successful transition
    is affected.

    ## Refused (``ValueError``, one line)
    An env that is not a Position env, a reward other than ``PositionReward``, ``delay`` > 0, camera noise
    (``position_error_mean`` / ``_std`` not 0, or a ``MeasurementNoise`` wrapper inside): then the achieved
    goal (the true position the reward reads) would tell the policy what the observation hides. An episode
    with absent balls (``min_objects``, ``VariableObjects``) fails at its reset.
    """

    def __init__(self, env: gym.Env) -> None:
        RecordConstructorArgs.__init__(self)
        gym.Wrapper.__init__(self, env)
        base = env.unwrapped
        if not isinstance(base, PositionEnv):
            raise ValueError(f"GoalPosition wraps a Position env (MagMan/Position-v0), got {type(base).__name__}")
        if not isinstance(base.reward_fn, PositionReward):
            raise ValueError(f"GoalPosition recomputes PositionReward; this env's reward is "
                             f"{type(base.reward_fn).__name__}")
        c = base.config
        hidden = [f"{k}={c[k]}" for k in ("delay", "position_error_mean", "position_error_std") if c[k]]
        inner: gym.Env = env
        while isinstance(inner, gym.Wrapper):
            if isinstance(inner, MeasurementNoise):
                hidden.append("a MeasurementNoise wrapper")
            inner = inner.env
        if hidden:
            raise ValueError(f"GoalPosition needs an exact observation (no delay, no camera noise), got "
                             f"{', '.join(hidden)}: the achieved goal, the true position the reward reads, would "
                             "show the policy what the observation hides")
        space = env.observation_space
        if not isinstance(space, gym.spaces.Box):
            raise ValueError(f"GoalPosition expects a Box observation, got {type(space).__name__}")
        self._keep, self.observation_layout = strip_columns(observation_layout(env), GOAL_COLUMNS)
        self.n_balls = int(base.n_total)
        upper = np.tile([base.width, base.height], self.n_balls).astype(np.float64)
        goal_space = gym.spaces.Box(np.zeros_like(upper), upper, dtype=np.float64)
        self.observation_space = gym.spaces.Dict({
            "observation": gym.spaces.Box(space.low[self._keep], space.high[self._keep], dtype=np.float32),
            "achieved_goal": goal_space,
            "desired_goal": goal_space,
        })
        self.reward_weights: dict[str, float] = dict(base.reward_weights)
        self.finish_tolerance = float(base.reward_fn.tolerance)  # finish_closeness' (the done test's is 5 mm)

    # --- the env's steps as dicts ----------------------------------------------------------------------
    def _goal_obs(self, obs: Any, info: Mapping[str, Any]) -> dict[str, np.ndarray]:
        if not np.all(info["active"]):
            raise ValueError("GoalPosition needs every ball present; this episode has absent ones "
                             "(min_objects / VariableObjects)")
        return {
            "observation": np.asarray(obs, dtype=np.float32)[self._keep],
            "achieved_goal": np.array(info["true_positions"], dtype=np.float64).reshape(-1),
            "desired_goal": np.array(self.env.unwrapped.goals, dtype=np.float64).reshape(-1),
        }

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):  # type: ignore[override]
        obs, info = self.env.reset(seed=seed, options=options)
        return self._goal_obs(obs, info), info

    def step(self, action: Any):  # type: ignore[override]
        obs, reward, terminated, truncated, info = self.env.step(action)
        return self._goal_obs(obs, info), reward, terminated, truncated, info

    # --- goal-conditioned reward and termination -------------------------------------------------------
    def _done(self, achieved_goal: Any, desired_goal: Any, info: Any) -> tuple[FloatArray, NDArray[np.bool_],
                                                                               FloatArray, bool]:
        """(distances (B, N) m, done (B, N), action terms (B,), batched?) of a transition or a batch."""
        a = np.asarray(achieved_goal, dtype=np.float64)
        g = np.asarray(desired_goal, dtype=np.float64)
        batched = a.ndim > 1
        width = 2 * self.n_balls
        if a.shape[-1:] != (width,) or g.shape != a.shape or a.ndim > 2:
            raise ValueError(f"achieved_goal and desired_goal must both have shape ({width},) or (B, {width}), "
                             f"got {a.shape} and {g.shape}")
        infos = list(info) if batched else [info]
        if len(infos) != (a.shape[0] if batched else 1):
            raise ValueError(f"one info per transition: {a.shape[0]} goals, {len(infos)} infos")
        try:
            velocities = np.array([i["true_velocities"] for i in infos], dtype=np.float64).reshape(len(infos), -1, 2)
            action = np.array([i["reward_terms"]["action"] for i in infos], dtype=np.float64)
        except (KeyError, TypeError, IndexError):
            raise ValueError(f"GoalPosition.compute_reward reads {', '.join(INFO_KEYS)} from info: "
                             f"{HER_HINT}") from None
        delta = a.reshape(len(infos), self.n_balls, 2) - g.reshape(len(infos), self.n_balls, 2)
        distances = np.hypot(delta[..., 0], delta[..., 1])
        speeds = np.hypot(velocities[..., 0], velocities[..., 1])
        return distances, (distances < GOAL_TOLERANCE) & (speeds < SPEED_TOLERANCE), action, batched

    def compute_reward(self, achieved_goal: Any, desired_goal: Any, info: Any) -> float | FloatArray:
        """The env's reward for ``achieved_goal`` and ``desired_goal`` (m, (2N,) or (B, 2N)) with the
        transition's ``info`` (one dict, or B of them): a float, or (B,) float64 (see the class docstring)."""
        distances, done, action, batched = self._done(achieved_goal, desired_goal, info)
        distance = distances.sum(axis=-1) / self.n_balls
        all_done = done.all(axis=-1).astype(np.float64)
        terms = {"distance": distance, "action": action, "ball_done": done.sum(axis=-1).astype(np.float64),
                 "all_done": all_done,
                 "finish_closeness": all_done * np.maximum(0.0, 1.0 - distance / self.finish_tolerance)}
        reward = np.zeros(len(distance))
        for k, w in self.reward_weights.items():  # the env's order (rewards.weighted_sum)
            reward = reward + w * terms[k]
        return reward if batched else float(reward[0])

    def compute_terminated(self, achieved_goal: Any, desired_goal: Any, info: Any) -> bool | NDArray[np.bool_]:
        """Whether every ball is done (within 5 mm of its goal, slower than 0.01 m/s): the env's termination."""
        _, done, _, batched = self._done(achieved_goal, desired_goal, info)
        out = done.all(axis=-1)
        return out if batched else bool(out[0])

    def compute_truncated(self, achieved_goal: Any, desired_goal: Any, info: Any) -> bool | NDArray[np.bool_]:
        """Always False: the episode's time limit is the ``TimeLimit``'s, not the goals'."""
        n = np.asarray(achieved_goal).shape[0] if np.ndim(achieved_goal) > 1 else None
        return False if n is None else np.zeros(n, dtype=bool)
