"""PID position control with position prediction for the loop delay (the real platform's scheme; seed 4.2).

The controller sees only what the real platform has: the measured positions in the observation (noisy and
``delay`` frames old) and its own past actions. Per ball it keeps an alpha-beta filter (position, velocity)
at the measurement time, rolls it forward through the actions applied since with the double-integrator model
of the ball (m_eff = 7/5 m), and applies F = m_eff (w^2 e - 2 zeta w v) + K_i int e to the predicted state,
saturated to the force limit. Without dynamics the env moves a ball by ``kinematic_gain`` m/N, so the law is
dead-beat: F = e / gain.

Goals closer than two radii cannot all be reached: the balls meet and push each other to a standstill
short of both goals (seed 2020 of ``position-5``: goals 8.2 mm apart, both balls stuck 11 mm off). The
controller therefore tracks goals moved apart by :func:`separate_targets` -- each pair at least a contact
distance apart, each target within the goal tolerance of its goal -- and turns touching balls that push
head-on toward each other's side around each other (:func:`pass_around`). Goals less than 2 r - 2 x 5 mm
apart (5 mm for 15 mm balls; 3.5 % of ``position-5``'s seeds) cannot all be done by any controller.
"""

from __future__ import annotations

from collections import deque

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from magman_env.layout import observation_layout, present
from magman_env.physics.constants import CONTROL_PERIOD
from rewards.position import GOAL_TOLERANCE

FloatArray = NDArray[np.float64]
CONTACT_CLEARANCE = 0.0005  # m: the gap left between two balls whose goals are closer than their radii allow
GOAL_SLACK = 0.001  # m: a moved target stays this far inside the goal tolerance (room for tracking error)
UNRESOLVED_OVERLAP = 1e-5  # m: overlap left after the sweeps that marks goals too close to reach at once
SEPARATION_PASSES = 20  # projection sweeps of separate_targets (a handful of balls converge in a few)
CONTACT_ZONE = 0.001  # m: two balls closer than r_i + r_j + this count as touching for pass_around
PASS_GAIN = 1.0  # sideways force of pass_around per newton of the pair's head-on push (dimensionless)


def separate_targets(goals: FloatArray, radius: FloatArray, present: NDArray[np.bool_],
                     reach: float = GOAL_TOLERANCE - GOAL_SLACK,
                     clearance: float = CONTACT_CLEARANCE) -> FloatArray:
    """Targets (n, 2) m near ``goals`` (n, 2) m that the present balls can hold at once: every present pair
    at least r_i + r_j + ``clearance`` apart, every target within ``reach`` m of its goal. Alternating
    projections: push each overlapping pair apart symmetrically along the line between them, then pull each
    target back within ``reach`` of its goal. Goals already far enough apart are returned unchanged; where no
    such targets exist (goals closer than r_i + r_j + clearance - 2 reach) the balls involved keep their goals
    (pressed straight for them, the soft contact may still let both get within the tolerance)."""
    targets = np.array(goals, dtype=np.float64)
    idx = np.flatnonzero(present)
    if len(idx) < 2:
        return targets
    t, g, r = targets[idx], targets[idx], radius[idx]
    need = r[:, None] + r[None, :] + clearance
    np.fill_diagonal(need, 0.0)
    for _ in range(SEPARATION_PASSES):
        delta = t[:, None, :] - t[None, :, :]  # (i, j): from j to i
        dist = np.hypot(delta[..., 0], delta[..., 1])
        overlap = np.maximum(need - dist, 0.0)
        if not overlap.any():
            break
        # coincident targets: separate along a fixed direction, by index order
        unit = np.where(dist[..., None] > 1e-12, delta / np.maximum(dist, 1e-12)[..., None],
                        np.sign(np.arange(len(t))[:, None] - np.arange(len(t))[None, :])[..., None] * [1.0, 0.0])
        t = t + 0.5 * (overlap[..., None] * unit).sum(axis=1)
        off = t - g
        norm = np.hypot(off[:, 0], off[:, 1])
        t = g + off * np.minimum(1.0, reach / np.maximum(norm, 1e-12))[:, None]
    delta = t[:, None, :] - t[None, :, :]
    stuck = (need - np.hypot(delta[..., 0], delta[..., 1]) > UNRESOLVED_OVERLAP).any(axis=1)
    t[stuck] = g[stuck]  # no room within reach: press straight for the goals (as if they were reachable)
    targets[idx] = t
    return targets


def pass_around(x: FloatArray, force: FloatArray, targets: FloatArray, radius: FloatArray,
                present: NDArray[np.bool_], gain: float = PASS_GAIN, zone: float = CONTACT_ZONE) -> FloatArray:
    """Sideways forces (n, 2) N that let touching balls pass each other instead of pushing head-on.

    Two balls at ``x`` (n, 2) m whose targets lie past each other ((t_i - t_j) . (x_i - x_j) < 0) and whose
    ``force`` (n, 2) N presses them together meet in a standstill: each blocks the other's straight path (seed
    2102 of ``position-5``: two balls held 11 mm off their goals for 9 s). For each such pair touching (within
    ``zone`` m of contact) this adds +-``gain`` x the head-on push, perpendicular to the line of centres and
    opposite on the two, so the pair turns about its centre toward the targets' order; it vanishes once the
    balls are in that order or apart. Pairs whose targets are in their current order get nothing (they are
    where they want to be, or their goals are too close to reach at once)."""
    on = np.asarray(present, dtype=bool)
    d = x[:, None, :] - x[None, :, :]  # (i, j): from j to i
    dist = np.hypot(d[..., 0], d[..., 1])
    near = (dist <= radius[:, None] + radius[None, :] + zone) & (dist > 1e-12) & on[:, None] & on[None, :]
    if not near.any():
        return np.zeros_like(force)
    n = d / np.where(near, dist, 1.0)[..., None]
    wanted = targets[:, None, :] - targets[None, :, :]
    push = -0.5 * ((force[:, None, :] - force[None, :, :]) * n).sum(axis=-1)  # > 0: pressed together
    crossing = (wanted * n).sum(axis=-1) < 0.0
    t = np.stack([-n[..., 1], n[..., 0]], axis=-1)
    side = np.where((wanted * t).sum(axis=-1) >= 0.0, 1.0, -1.0)  # turn the line of centres toward wanted
    amount = np.where(near & crossing & (push > 0.0), gain * push * side, 0.0)  # symmetric in (i, j)
    return (amount[..., None] * t).sum(axis=1)


class PIDController:
    """Drives every ball to a target: its goal (position task; goals too close for two balls moved apart by
    :func:`separate_targets`) or ``targets`` set by a planner (tracked as given).

    Args:
        bandwidth: w in rad/s of the closed loop. damping: zeta. ki: integral gain, N/(m s).
        alpha, beta: gains of the measurement filter (position, velocity). integral_limit: bound of the
        integral of the error, m s. pass_planned: let touching balls pass each other (:func:`pass_around`)
        on a planner's ``targets`` too (always on the goals).
    """

    def __init__(self, bandwidth: float = 7.0, damping: float = 1.0, ki: float = 0.02, alpha: float = 0.6,
                 beta: float = 0.25, integral_limit: float = 0.02, pass_planned: bool = False) -> None:
        self.w, self.zeta, self.ki = bandwidth, damping, ki
        self.pass_planned = pass_planned
        self.alpha, self.beta = alpha, beta
        self.integral_limit = integral_limit
        self.targets: FloatArray | None = None
        self.predicted: FloatArray | None = None

    def reset(self, env: gym.Env) -> None:
        """Read the layout of ``env``'s observation (whatever wraps it) and the balls' masses."""
        base = env.unwrapped
        self.base = base
        self.layout = observation_layout(env)
        self.n = self.layout.n_objects
        self.k = int(base.config["delay"])
        self.goal_cols = ([self.layout.column("goal_x"), self.layout.column("goal_y")]
                          if self.layout.has("goal_x", "goal_y") else None)
        self.dynamic = bool(base.config["simulate_dynamics"])
        self.gain = float(base.config["kinematic_gain"])
        self.limit = float(base.config["force_limit"])
        self.mass = np.full(self.n, base.world.mass[0] if base.world.n else 0.02)
        self.mass[base.active_idx] = base.world.mass
        self.radius = np.full(self.n, base.world.radius[0] if base.world.n else 0.0075)
        self.radius[base.active_idx] = base.world.radius
        self.x: FloatArray | None = None
        self.v = np.zeros((self.n, 2))
        self.integral = np.zeros((self.n, 2))
        self.history: deque[FloatArray] = deque([np.zeros((self.n, 2))] * (self.k + 1), maxlen=self.k + 1)
        self.targets = None
        self._goal_key: bytes | None = None
        self._separated: FloatArray | None = None

    def _latest(self, obs: NDArray[np.floating]) -> tuple[FloatArray, FloatArray, FloatArray | None]:
        """Latest measured positions (n, 2), presence mask (n,), goals (n, 2) or None."""
        block = self.layout.latest_frame(obs)
        goals = block[:, self.goal_cols] if self.goal_cols is not None else None
        return block[:, :2], present(block), goals

    def observe(self, obs: NDArray[np.floating]) -> FloatArray:
        """Update the filter with this measurement and return the predicted present positions (n, 2), m
        (absent objects: whatever the filter holds). Call once per control step, before :meth:`command`."""
        z, present, goals = self._latest(obs)
        dt = CONTROL_PERIOD
        applied = self.history[0]  # the action that acted between the previous and this measurement
        if self.x is None:
            self.x = z.copy()
        else:
            acc = applied / self.mass[:, None]
            v_prior = self.v + acc * dt
            x_prior = self.x + v_prior * dt
            r = z - x_prior
            self.x = x_prior + self.alpha * r
            self.v = v_prior + (self.beta / dt) * r
        x, v = self.x.copy(), self.v.copy()
        for a in list(self.history)[1:]:  # roll forward through the actions taken since the measurement
            v = v + a / self.mass[:, None] * dt
            x = x + v * dt
        self.predicted = x
        self._v_predicted, self._present, self._goals = v, present, goals
        return x

    def command(self) -> NDArray[np.float32]:
        """The force (N, flat Fx_1, Fy_1, ...) toward ``targets`` (else the goals) from the state :meth:`observe`
        predicted; recorded as applied (the delay prediction rolls through it)."""
        assert self.predicted is not None, "call observe() first"
        x, v, present, goals = self.predicted, self._v_predicted, self._present, self._goals
        dt = CONTROL_PERIOD
        if self.targets is not None:
            target = self.targets
        elif goals is not None:
            target = self._goal_targets(goals, present)
        else:
            raise ValueError("PIDController needs goals in the observation or targets set by a planner")
        e = target - x
        if self.dynamic:
            self.integral = np.clip(self.integral + e * dt, -self.integral_limit, self.integral_limit)
            force = self.mass[:, None] * (self.w**2 * e - 2.0 * self.zeta * self.w * v) + self.ki * self.integral
        else:
            force = e / self.gain
        if self.targets is None or self.pass_planned:
            force = force + pass_around(x, force, target, self.radius, present)
        force = np.clip(force, -self.limit, self.limit)
        force[~present] = 0.0
        self.history.append(force)
        return force.reshape(-1).astype(np.float32)

    def _goal_targets(self, goals: FloatArray, present: NDArray[np.bool_]) -> FloatArray:
        """:func:`separate_targets` of the observed goals, recomputed only when the goals or the present set
        change (once per episode on the position tasks)."""
        key = goals.tobytes() + present.tobytes()
        if key != self._goal_key:
            self._goal_key, self._separated = key, separate_targets(goals, self.radius, present)
        return self._separated

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        self.observe(obs)
        return self.command()

    def predicted_active(self) -> FloatArray | None:
        """Predicted present positions of the active balls, (n_active, 2) m."""
        if self.predicted is None:
            return None
        return self.predicted[self.base.active_idx]

