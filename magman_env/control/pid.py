"""PID position control with position prediction for the loop delay (the real platform's scheme; seed 4.2).

The controller sees only what the real platform has: the measured positions in the observation (noisy and
``delay`` frames old) and its own past actions. Per ball it keeps an alpha-beta filter (position, velocity)
at the measurement time, rolls it forward through the actions applied since with the double-integrator model
of the ball (m_eff = 7/5 m), and applies F = m_eff (w^2 e - 2 zeta w v) + K_i int e to the predicted state,
saturated to the force limit. Without dynamics the env moves a ball by ``kinematic_gain`` m/N, so the law is
dead-beat: F = e / gain.
"""

from __future__ import annotations

from collections import deque

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from magman_env.layout import observation_layout, present
from magman_env.physics.constants import CONTROL_PERIOD

FloatArray = NDArray[np.float64]


class PIDController:
    """Drives every ball to a target: its goal (position task) or ``targets`` set by a planner.

    Args:
        bandwidth: w in rad/s of the closed loop. damping: zeta. ki: integral gain, N/(m s).
        alpha, beta: gains of the measurement filter (position, velocity).
    """

    def __init__(self, bandwidth: float = 7.0, damping: float = 1.0, ki: float = 0.02, alpha: float = 0.6,
                 beta: float = 0.25, integral_limit: float = 0.02) -> None:
        self.w, self.zeta, self.ki = bandwidth, damping, ki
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
        self.x: FloatArray | None = None
        self.v = np.zeros((self.n, 2))
        self.integral = np.zeros((self.n, 2))
        self.history: deque[FloatArray] = deque([np.zeros((self.n, 2))] * (self.k + 1), maxlen=self.k + 1)
        self.targets = None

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
        target = self.targets if self.targets is not None else goals
        if target is None:
            raise ValueError("PIDController needs goals in the observation or targets set by a planner")
        e = target - x
        if self.dynamic:
            self.integral = np.clip(self.integral + e * dt, -self.integral_limit, self.integral_limit)
            force = self.mass[:, None] * (self.w**2 * e - 2.0 * self.zeta * self.w * v) + self.ki * self.integral
        else:
            force = e / self.gain
        force = np.clip(force, -self.limit, self.limit)
        force[~present] = 0.0
        self.history.append(force)
        return force.reshape(-1).astype(np.float32)

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        self.observe(obs)
        return self.command()

    def predicted_active(self) -> FloatArray | None:
        """Predicted present positions of the active balls, (n_active, 2) m."""
        if self.predicted is None:
            return None
        return self.predicted[self.base.active_idx]

