"""Planners that hand targets to the PID: gradient flow on the shaping or mixing loss, and random waypoints
for Brownian motion. Each acts on an env whose action is a force per object (forces mode, or coils mode
through :class:`~magman_env.control.allocation.ForceToCurrent`)."""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from magman_env.control.pid import PIDController
from rewards.density import density_loss_and_grad
from rewards.mixing import mixing_loss_and_grad

FloatArray = NDArray[np.float64]
GradientFn = Callable[[FloatArray], FloatArray]


def loss_gradient(base: gym.Env) -> GradientFn:
    """The gradient (n_active, 2) of the episode's loss at the active balls' positions (n_active, 2) m, read
    from ``base``'s :class:`~magman_env.scene.Scene` just after reset: the mixing loss when it has groups, else
    the density loss against its density target (uniform when it has none)."""
    w, h = base.width, base.height
    scene = base.scene  # the episode just reset: its groups (mixing) or density target (shaping)
    if scene.groups is not None:
        g = scene.groups

        def grad(p: FloatArray) -> FloatArray:
            out = np.zeros_like(p)
            _, out[g == 0], out[g == 1] = mixing_loss_and_grad(p[g == 0], p[g == 1], w, h)
            return out
        return grad
    target = scene.density_target if scene.density_target is not None else "uniform"

    def density_grad(p: FloatArray) -> FloatArray:
        return density_loss_and_grad(p, w, h, target)[1]
    return density_grad


class GradientFlowController:
    """Moves the balls down the gradient of the task's loss. A plan starts at the first estimated positions
    and flows each step by -eta grad L(plan) (eta fixed at the first step so the largest move is ``max_step``
    m, every move clipped to ``max_step``); the PID tracks the plan. Planning on the plan rather than on the
    measured positions keeps tracking errors and noise out of the descent. Uses the PID's estimates only; the
    loss is read from the env's :class:`~magman_env.scene.Scene` (groups: mixing, else the density target)."""

    def __init__(self, max_step: float = 0.01, pid: PIDController | None = None) -> None:
        self.max_step = max_step
        self.pid = pid or PIDController()

    def reset(self, env: gym.Env) -> None:
        self.pid.reset(env)
        base = env.unwrapped
        self.base = base
        self.eta: float | None = None
        self.plan: FloatArray | None = None
        self.grad: GradientFn = loss_gradient(base)
        self.margin = base.world.radius[:, None]

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        pos, present, _ = self.pid._latest(obs)
        idx = self.base.active_idx
        if self.plan is None:
            self.plan = pos.copy()
        est = self.plan
        g = self.grad(est[idx])
        norm = np.hypot(g[:, 0], g[:, 1])
        if self.eta is None:
            self.eta = self.max_step / max(float(norm.max()), 1e-12)
        step = -self.eta * g
        scale = np.minimum(1.0, self.max_step / np.maximum(np.hypot(step[:, 0], step[:, 1]), 1e-12))
        targets = est.copy()
        upper = np.array([self.base.width, self.base.height])
        targets[idx] = np.clip(est[idx] + step * scale[:, None], self.margin, upper - self.margin)
        self.plan = targets
        self.pid.targets = targets
        return self.pid(obs)


class BrownianController:
    """Random waypoints, uniform over the arena (``margin`` m from the walls), one per ball, tracked by the
    PID; a ball gets a new waypoint within ``reach`` m of its current one. Seeded by ``seed``."""

    def __init__(self, reach: float = 0.01, margin: float = 0.015, seed: int = 0,
                 pid: PIDController | None = None) -> None:
        self.reach, self.margin, self.seed = reach, margin, seed
        self.pid = pid or PIDController()

    def reset(self, env: gym.Env) -> None:
        self.pid.reset(env)
        self.base = env.unwrapped
        self.rng = np.random.default_rng(self.seed)
        self.seed += 1
        self.low = np.array([self.margin, self.margin])
        self.high = np.array([self.base.width, self.base.height]) - self.margin
        self.waypoints = self.rng.uniform(self.low, self.high, (self.base.n_total, 2))

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        pos, _, _ = self.pid._latest(obs)
        est = self.pid.x if self.pid.x is not None else pos
        reached = np.hypot(*(est - self.waypoints).T) < self.reach
        if reached.any():
            self.waypoints[reached] = self.rng.uniform(self.low, self.high, (int(reached.sum()), 2))
        self.pid.targets = self.waypoints
        return self.pid(obs)
