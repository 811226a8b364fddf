"""Planner -> PID -> (allocator): a hierarchical action for the dynamics env (seed 3.2.5 and 4.4.2's proposal).

:class:`HierarchicalAction` turns an env with dynamics into one a *planner* acts on: the agent's action is a
target displacement per object, held for ``hold`` control steps while a :class:`PIDController` tracks the
target, in forces mode directly and in coils mode through the force-to-current allocator
(:class:`~magman_env.control.allocation.ForceToCurrent`, applied by the wrapper).

The action space is the no-dynamics env's (forces mode, ``simulate_dynamics=False``): a "force" a in
[-force_limit, force_limit] N per axis (default +-0.2 N), which the no-dynamics env turns into the displacement
``kinematic_gain`` x a (default 0.025 m/N, so +-5 mm per axis per decision). The wrapper uses the same mapping,

    target_i = clip(x_i + KINEMATIC_GAIN x a_i, wall margins),

with x_i the PID's estimate of ball i's present position at the decision (the latest measurement, rolled
through the loop delay), so a planner trained on the no-dynamics env runs unchanged on top of the dynamics env:
after the hold the balls stand about where the no-dynamics env would have put them (tests/test_hierarchy.py).

Decisions (documented here, tested in tests/test_hierarchy.py):

* Reward: the task's reward summed over the held control steps (``reward="sum"``, default), or their mean
  (``reward="mean"``: one decision's reward on the no-dynamics env's per-step scale, which a critic trained
  there expects when it is fine-tuned here; summed, its targets are ``hold`` times larger). The control
  steps' terms are in ``info["reward_terms"]`` of the last one, as the task reports them;
  ``info["hold_steps"]`` counts them.
  The hold ends early when the inner episode terminates or is truncated.
* Observation: the newest frame of the inner observation (the delay line's stack of frames and actions is the
  PID's business, not the planner's), so its layout is the no-dynamics env's whatever the delay. With
  ``velocities="kinematic"`` (default) the velocity columns read what the no-dynamics env reports: the
  displacement since the previous decision / CONTROL_PERIOD (m/s), clipped to the action's reach
  (+-KINEMATIC_GAIN x force_limit / CONTROL_PERIOD, 0.25 m/s); ``"measured"`` keeps the env's velocities.
* Targets: ``show_targets=True`` appends per-object columns ``target_x``, ``target_y`` (m, :data:`ABSENT` for
  absent objects) and publishes the new layout. The catalogue's hierarchical tasks leave them out
  (``show_targets=False``) so that a planner trained on the no-dynamics env, whose observation has no such
  columns, is evaluated and fine-tuned unchanged; after a hold of 10 steps the targets are within about a
  millimetre of the positions anyway. ``info["targets"]`` always holds them ((N, 2) m, ABSENT when absent).
* Absent objects (``VariableObjects``) are ignored: their action entries are dropped, their force is zero.
* Actions are checked as the base env checks its own (:func:`~magman_env.core.checked_action`): a shape
  other than (2N,), a non-numeric dtype or NaN/inf raises ``ValueError`` naming it, before any control step.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import RecordConstructorArgs
from numpy.typing import NDArray

from magman_env.control.allocation import DEFAULT_EFFORT, ForceToCurrent
from magman_env.control.pid import PIDController
from magman_env.control.planners import loss_gradient
from magman_env.core import checked_action
from magman_env.layout import ABSENT, VELOCITY_COLUMNS, ObservationLayout, observation_layout
from magman_env.physics.constants import CONTROL_PERIOD, KINEMATIC_GAIN
from magman_env.wrappers import find_wrapper

FloatArray = NDArray[np.float64]
__all__ = ["KINEMATIC_GAIN", "GradientFlowPlanner", "HierarchicalAction"]
DEFAULT_HOLD = 10  # control steps per decision (200 ms)
#: The PID of the hierarchy: bandwidth 15 rad/s (twice the position tasks' 7 rad/s) so a 5 mm step settles
#: within the 200 ms hold (critically damped: 20 % left after 0.2 s at 15 rad/s, 59 % at 7 rad/s).
HIERARCHY_PID = {"bandwidth": 15.0, "damping": 1.0, "ki": 0.02}
TARGET_COLUMNS = ("target_x", "target_y")
REWARD_REDUCTIONS = ("sum", "mean")


class HierarchicalAction(gym.Wrapper, RecordConstructorArgs):
    """The agent's action: a target displacement per object (KINEMATIC_GAIN x action, m), held for ``hold``
    control steps while a PID tracks it (see the module docstring for the mapping, reward and observation).

    Args:
        env: an env with forces per object (forces mode) or coil currents (coils mode: wrapped in
            :class:`ForceToCurrent` here unless it already is); balls only in coils mode.
        hold: control steps per decision (>= 1).
        show_targets: append ``target_x``, ``target_y`` columns to the observation.
        velocities: "kinematic" (the no-dynamics env's meaning, default) or "measured".
        pid: keyword arguments of the :class:`PIDController` (default :data:`HIERARCHY_PID`).
        effort: the allocator's effort weight (coils mode).
        reward: "sum" (default) or "mean" of the task's reward over the held steps.
    """

    def __init__(self, env: gym.Env, hold: int = DEFAULT_HOLD, show_targets: bool = False,
                 velocities: str = "kinematic", pid: dict[str, float] | None = None,
                 effort: float = DEFAULT_EFFORT, reward: str = "sum") -> None:
        RecordConstructorArgs.__init__(self, hold=hold, show_targets=show_targets, velocities=velocities,
                                       pid=pid, effort=effort, reward=reward)
        base = env.unwrapped
        if base.coils_mode and find_wrapper(env, ForceToCurrent) is None:
            env = ForceToCurrent(env, effort=effort)
        gym.Wrapper.__init__(self, env)
        if int(hold) < 1:
            raise ValueError(f"hold must be >= 1 control step (got {hold})")
        if velocities not in ("kinematic", "measured"):
            raise ValueError(f"velocities must be 'kinematic' or 'measured' (got {velocities!r})")
        if reward not in REWARD_REDUCTIONS:
            raise ValueError(f"reward must be one of {', '.join(REWARD_REDUCTIONS)} (got {reward!r})")
        self.reward = reward
        self.hold = int(hold)
        self.show_targets = bool(show_targets)
        self.velocities = velocities
        self.base = base
        self.allocator = find_wrapper(env, ForceToCurrent)
        self.gain = float(base.config["kinematic_gain"])  # m/N: the no-dynamics env's displacement per force
        limit = float(base.config["force_limit"])  # N per axis: the no-dynamics env's action bound
        self.limit = limit
        n = base.n_total
        self.action_space = gym.spaces.Box(-limit, limit, (2 * n,), dtype=np.float32)
        self.pid = PIDController(**(pid if pid is not None else HIERARCHY_PID))
        inner = observation_layout(env)
        self.inner_layout = inner
        columns = inner.columns + (TARGET_COLUMNS if self.show_targets else ())
        self.observation_layout: ObservationLayout = ObservationLayout.frame(n, columns)
        space = env.observation_space
        assert isinstance(space, gym.spaces.Box)
        s = inner.frame_offsets[-1]
        low = space.low[s:s + inner.frame_size].astype(np.float64).reshape(n, inner.per_object)
        high = space.high[s:s + inner.frame_size].astype(np.float64).reshape(n, inner.per_object)
        self._vel_cols = [inner.column(c) for c in VELOCITY_COLUMNS] if inner.has(*VELOCITY_COLUMNS) else []
        self.max_speed = self.gain * limit / CONTROL_PERIOD  # m/s, the largest kinematic velocity
        if self.show_targets:
            low = np.hstack([low, np.full((n, 2), ABSENT)])
            high = np.hstack([high, np.tile([base.width, base.height], (n, 1))])
        self.observation_space = gym.spaces.Box(low.reshape(-1).astype(np.float32),
                                                high.reshape(-1).astype(np.float32), dtype=np.float32)
        self.targets = np.full((n, 2), ABSENT)
        self._obs: NDArray[np.floating] | None = None
        self._decision_positions = np.zeros((n, 2))

    # --- the planner's view ---------------------------------------------------------------------------------
    def _observation(self, inner_obs: NDArray[np.floating], first: bool) -> NDArray[np.float32]:
        """The newest frame of ``inner_obs``, kinematic velocities and target columns as configured."""
        frame = self.inner_layout.latest_frame(inner_obs).copy()
        present = frame[:, 0] != ABSENT
        if self._vel_cols and self.velocities == "kinematic":
            pos = frame[:, :2]
            v = np.zeros_like(pos) if first else (pos - self._decision_positions) / CONTROL_PERIOD
            v = np.clip(v, -self.max_speed, self.max_speed)
            frame[:, self._vel_cols] = np.where(present[:, None], v, ABSENT)
        self._decision_positions = frame[:, :2].copy()
        if self.show_targets:
            frame = np.hstack([frame, np.where(present[:, None], self.targets, ABSENT)])
        return frame.reshape(-1).astype(np.float32)

    def _margins(self) -> tuple[FloatArray, FloatArray]:
        """Lowest and highest target per object (N, 2), m: a radius from the walls."""
        n = self.base.n_total
        r = np.zeros((n, 1))
        r[self.base.active_idx, 0] = self.base.world.radius
        return np.broadcast_to(r, (n, 2)), np.array([self.base.width, self.base.height]) - r

    def target_of(self, action: Any) -> FloatArray:
        """The targets (N, 2) m an action sets now: the PID's present estimate + KINEMATIC_GAIN x action."""
        assert self.pid.predicted is not None
        a = np.clip(checked_action(action, self.action_space.shape).reshape(self.base.n_total, 2),
                    -self.limit, self.limit)
        low, high = self._margins()
        return np.clip(self.pid.predicted + self.gain * a, low, high)

    # --- gym API ------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):  # type: ignore[override]
        obs, info = self.env.reset(seed=seed, options=options)
        self.pid.reset(self.env)
        self._obs = obs
        self.pid.observe(obs)  # the filter starts at the first measurement
        present = self.inner_layout.present(obs)
        self.targets = np.where(present[:, None], self.pid.predicted, ABSENT)
        self._observed = True
        info = {**info, "targets": self.targets.copy()}
        return self._observation(obs, first=True), info

    def step(self, action: Any):  # type: ignore[override]
        assert self._obs is not None, "call reset() first"
        action = checked_action(action, self.action_space.shape)  # before any control step is taken
        obs = self._obs
        total = 0.0
        terminated = truncated = False
        info: dict[str, Any] = {}
        steps = 0
        for k in range(self.hold):
            if not self._observed:
                self.pid.observe(obs)
            self._observed = False
            if k == 0:
                present = self.inner_layout.present(obs)
                self.targets = np.where(present[:, None], self.target_of(action), ABSENT)
                self.pid.targets = np.where(present[:, None], self.targets, 0.0)
            force = self.pid.command()
            if self.allocator is not None:
                self.allocator.positions_hint = self.pid.predicted_active()
            obs, reward, terminated, truncated, info = self.env.step(force)
            total += float(reward)
            steps += 1
            if terminated or truncated:
                break
        self._obs = obs
        info = {**info, "targets": self.targets.copy(), "hold_steps": steps}
        reward_out = total / steps if self.reward == "mean" else total
        return self._observation(obs, first=False), reward_out, terminated, truncated, info


def displacement_action(step: NDArray[np.float64], base: Any, step_max: float, gain: float,
                        limit: float) -> NDArray[np.float32]:
    """The planner action (2 n_total,) asking the active balls to move by ``step`` (n_active, 2) m, each move
    shortened to at most ``step_max`` m, through ``gain`` m/N and clipped to +-``limit`` N; absent balls 0."""
    scale = np.minimum(1.0, step_max / np.maximum(np.hypot(step[:, 0], step[:, 1]), 1e-12))
    action = np.zeros((base.n_total, 2))
    action[base.active_idx] = np.clip(step * scale[:, None] / gain, -limit, limit)
    return action.reshape(-1).astype(np.float32)


class GradientFlowPlanner:
    """Gradient flow on the task's loss as a *planner*: on an env whose action is a displacement per object
    through KINEMATIC_GAIN (the no-dynamics env in forces mode, or :class:`HierarchicalAction`), each decision
    asks every ball to move by -eta grad L(x) from its measured position x, eta fixed at the first decision so
    the largest move is ``max_step`` m (default the action's reach, KINEMATIC_GAIN x force_limit = 5 mm), every
    move clipped to ``max_step``. The loss is the scene's (mixing groups, else the density target), as for
    :class:`~magman_env.control.planners.GradientFlowController`; it reads positions from the observation's
    layout, so it runs on either env unchanged (the classical stand-in for a planner trained without dynamics).
    """

    def __init__(self, max_step: float | None = None) -> None:
        self.max_step = max_step

    def reset(self, env: gym.Env) -> None:
        base = env.unwrapped
        self.base = base
        self.layout = observation_layout(env)
        self.gain = float(base.config["kinematic_gain"])
        self.limit = float(base.config["force_limit"])
        self.step_max = self.max_step if self.max_step is not None else self.gain * self.limit
        self.grad = loss_gradient(base)
        self.eta: float | None = None

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        pos = self.layout.positions(obs)
        idx = self.base.active_idx
        g = self.grad(pos[idx])
        if self.eta is None:
            self.eta = self.step_max / max(float(np.hypot(g[:, 0], g[:, 1]).max()), 1e-12)
        return displacement_action(-self.eta * g, self.base, self.step_max, self.gain, self.limit)


class ArrangementPlanner(GradientFlowPlanner):
    """The planned arrangement of :class:`~magman_env.control.planners.ArrangementController` as a *planner*:
    on the first decision each ball is given its place (the arrangement, the symmetry and the assignment with
    the least travel); every decision then asks each ball to move toward its place, at most ``max_step`` m
    (default the action's reach, KINEMATIC_GAIN x force_limit = 5 mm), as a displacement through the gain. For
    :class:`HierarchicalAction` (mixing-hier) and the no-dynamics envs, where the action is a displacement."""

    def reset(self, env: gym.Env) -> None:
        from magman_env.control.planners import ArrangementController

        super().reset(env)  # layout, gain, limit, step_max (the gradient it also reads goes unused)
        self.arrangement = ArrangementController()
        self.arrangement.base = self.base  # plan() reads the env's scene, radii and arena only
        self.places: NDArray[np.float64] | None = None

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        pos = self.layout.positions(obs)
        idx = self.base.active_idx
        if self.places is None:
            self.places = self.arrangement.plan(np.asarray(pos[idx], dtype=np.float64))
        return displacement_action(self.places - pos[idx], self.base, self.step_max, self.gain, self.limit)
