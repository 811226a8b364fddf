"""Planners that hand targets to the PID: gradient flow on the shaping or mixing loss, a planned arrangement
(the loss minimised once over physically separate ball positions, each ball sent to its place), and random
waypoints for Brownian motion. Each acts on an env whose action is a force per object (forces mode, or coils mode
through :class:`~magman_env.control.allocation.ForceToCurrent`)."""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment, minimize

from magman_env.control.pid import PIDController
from rewards.density import UniformTarget, density_loss_and_grad
from rewards.mixing import mixing_loss_and_grad

FloatArray = NDArray[np.float64]
GradientFn = Callable[[FloatArray], FloatArray]
LossFn = Callable[[FloatArray], tuple[float, FloatArray]]

#: m: the gap between any two balls of a planned arrangement (the loss alone would put a red ball on a blue one)
ARRANGEMENT_CLEARANCE = 0.001
#: 1/m^3 (loss per squared metre of overlap): the penalty schedule on overlaps below the clearance, raised in
#: turn (a stiff penalty from the start makes L-BFGS crawl)
OVERLAP_PENALTIES = (1e4, 1e6)
ARRANGEMENT_MAX_ITER = 500  # L-BFGS-B iterations per penalty


def loss_and_gradient(base: gym.Env) -> LossFn:
    """The episode's loss (1/m, mixing; 1/m^2, density) and its gradient (n_active, 2) at the active balls'
    positions (n_active, 2) m, read from ``base``'s :class:`~magman_env.scene.Scene` just after reset: the mixing
    loss when it has groups, else the density loss against its density target (uniform when it has none)."""
    w, h = base.width, base.height
    scene = base.scene  # the episode just reset: its groups (mixing) or density target (shaping)
    if scene.groups is not None:
        g = scene.groups

        def mixing(p: FloatArray) -> tuple[float, FloatArray]:
            out = np.zeros_like(p)
            value, out[g == 0], out[g == 1] = mixing_loss_and_grad(p[g == 0], p[g == 1], w, h)
            return value, out
        return mixing
    target = scene.density_target if scene.density_target is not None else "uniform"

    def density(p: FloatArray) -> tuple[float, FloatArray]:
        value, grad = density_loss_and_grad(p, w, h, target)
        assert grad is not None
        return value, grad
    return density


def loss_gradient(base: gym.Env) -> GradientFn:
    """The gradient (n_active, 2) of the episode's loss (see :func:`loss_and_gradient`) at the active balls'
    positions (n_active, 2) m."""
    loss = loss_and_gradient(base)

    def grad(p: FloatArray) -> FloatArray:
        return loss(p)[1]
    return grad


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


def checkerboard(groups: NDArray[np.integer], width: float, height: float) -> FloatArray:
    """A regular arrangement (n, 2) m of ``len(groups)`` balls on a near-square grid of the arena, group 0 and
    group 1 on alternating cells (one group throughout: every cell in order)."""
    n = len(groups)
    rows = max(1, int(np.floor(np.sqrt(n * height / width))))
    cols = int(np.ceil(n / rows))
    cells = np.array([((c + 0.5) * width / cols, (r + 0.5) * height / rows) for r in range(rows) for c in range(cols)])
    parity = np.array([(r + c) % 2 for r in range(rows) for c in range(cols)])
    order = np.argsort(parity, kind="stable")  # even cells first
    out = np.empty((n, 2))
    if len(np.unique(groups)) < 2:
        out[:] = cells[:n]
        return out
    red, blue = np.flatnonzero(groups == 0), np.flatnonzero(groups == 1)
    out[red] = cells[order[:len(red)]]
    out[blue] = cells[order[len(red):len(red) + len(blue)]]
    return out


def overlap_penalty(p: FloatArray, gap: FloatArray) -> tuple[float, FloatArray]:
    """(1/2) sum over pairs of max(gap_ij - |p_i - p_j|, 0)^2 (m^2) and its gradient (n, 2) m, for positions
    (n, 2) m and the least centre distances ``gap`` (n, n) m (diagonal ignored)."""
    d = p[:, None, :] - p[None, :, :]
    dist = np.hypot(d[..., 0], d[..., 1])
    np.fill_diagonal(dist, np.inf)
    over = np.maximum(gap - dist, 0.0)
    grad = -2.0 * ((over / np.maximum(dist, 1e-12))[..., None] * d).sum(axis=1)  # each pair counted once in value
    return 0.5 * float((over * over).sum()), grad


def plan_arrangement(loss: LossFn, start: FloatArray, radius: FloatArray, width: float, height: float,
                     clearance: float = ARRANGEMENT_CLEARANCE) -> FloatArray:
    """Positions (n, 2) m, inside the walls, that minimise ``loss`` with every pair at least r_i + r_j +
    ``clearance`` apart: L-BFGS-B from ``start`` (n, 2) m on the loss plus a quadratic overlap penalty raised
    through :data:`OVERLAP_PENALTIES`, in variables scaled to the arena."""
    n = len(start)
    scale = max(width, height)
    gap = radius[:, None] + radius[None, :] + clearance
    bounds = [b for i in range(n) for b in ((radius[i] / scale, (width - radius[i]) / scale),
                                             (radius[i] / scale, (height - radius[i]) / scale))]
    z = np.clip(start, radius[:, None], np.array([width, height]) - radius[:, None]).ravel() / scale
    for weight in OVERLAP_PENALTIES:
        def fun(v: FloatArray, weight: float = weight) -> tuple[float, FloatArray]:
            p = v.reshape(n, 2) * scale
            value, grad = loss(p)
            pen, pen_grad = overlap_penalty(p, gap)
            return value + weight * pen, (grad + weight * pen_grad).ravel() * scale
        z = minimize(fun, z, jac=True, method="L-BFGS-B", bounds=bounds,
                     options={"maxiter": ARRANGEMENT_MAX_ITER}).x
    return z.reshape(n, 2) * scale


def symmetries(width: float, height: float) -> list[Callable[[FloatArray], FloatArray]]:
    """The maps (n, 2) -> (n, 2) m of the arena onto itself: identity and the mirror images (and, in a square
    arena, the rotations), under which the uniform-target losses are unchanged."""
    maps: list[Callable[[FloatArray], FloatArray]] = [
        lambda p: p, lambda p: np.c_[width - p[:, 0], p[:, 1]], lambda p: np.c_[p[:, 0], height - p[:, 1]],
        lambda p: np.c_[width - p[:, 0], height - p[:, 1]]]
    if np.isclose(width, height):
        maps += [lambda p, m=m: m(p[:, ::-1].copy()) for m in list(maps)]
    return maps


def assign(start: FloatArray, places: FloatArray, groups: NDArray[np.integer]) -> tuple[FloatArray, float]:
    """Each ball's place (n, 2) m, taken from ``places`` of its own group (a group's places are
    interchangeable), minimising the total squared travel from ``start`` (n, 2) m; and that total (m^2)."""
    out, cost = np.empty_like(places), 0.0
    for g in np.unique(groups):
        idx = np.flatnonzero(groups == g)
        d = start[idx, None, :] - places[None, idx, :]
        c = (d * d).sum(axis=-1)
        rows, cols = linear_sum_assignment(c)
        out[idx[rows]] = places[idx[cols]]
        cost += float(c[rows, cols].sum())
    return out, cost


_ARRANGEMENTS: dict[tuple[object, ...], FloatArray] = {}


class ArrangementController:
    """Mixing (or uniform shaping) by a planned arrangement, tracked by the PID.

    Gradient flow stops in a local minimum of the loss and, with dynamics, tracks a plan that keeps moving
    (``mixing``: normalised score 0.76 on seeds 2000-2019, floor 0.80). This controller instead minimises the
    episode's loss once over ball positions -- L-BFGS-B from a checkerboard, every pair of balls at least their
    radii plus :data:`ARRANGEMENT_CLEARANCE` apart (the loss alone would stack a red ball on a blue one, which no
    ball can follow) -- then sends each ball to a place of its own group: the arena symmetry and the
    assignment (Hungarian, per group) with the least total squared travel from the first measured positions.
    The PID holds the places, passing touching balls around each other
    (:func:`~magman_env.control.pid.pass_around`). The arrangement depends only on the groups, the radii and
    the arena, so it is computed once per such setting (a few seconds) and reused.

    Uses the PID's measurements only; the loss is read from the env's :class:`~magman_env.scene.Scene`. For
    density targets other than uniform the arrangement is recomputed each episode and the mirror images are
    not used (they change such a loss).
    """

    def __init__(self, clearance: float = ARRANGEMENT_CLEARANCE, pid: PIDController | None = None) -> None:
        self.clearance = clearance
        self.pid = pid or PIDController(pass_planned=True)

    def reset(self, env: gym.Env) -> None:
        self.pid.reset(env)
        self.base = env.unwrapped
        self.targets: FloatArray | None = None

    def _places(self) -> tuple[FloatArray, NDArray[np.integer], bool]:
        """The planned arrangement (n_active, 2) m, the active balls' groups, and whether the loss is
        symmetric under the arena's mirror images (uniform targets)."""
        base = self.base
        scene = base.scene
        idx = base.active_idx
        groups = scene.groups if scene.groups is not None else np.zeros(len(idx), dtype=int)
        target = scene.density_target
        uniform = scene.groups is not None or target is None or target == "uniform" or isinstance(target,
                                                                                                   UniformTarget)
        radius = base.world.radius
        key = (tuple(int(g) for g in groups), tuple(float(r) for r in radius), base.width, base.height,
               self.clearance, scene.groups is not None)
        if uniform and key in _ARRANGEMENTS:
            return _ARRANGEMENTS[key], groups, uniform
        start = checkerboard(groups, base.width, base.height)
        places = plan_arrangement(loss_and_gradient(base), start, radius, base.width, base.height,
                                  self.clearance)
        if uniform:
            _ARRANGEMENTS[key] = places
        return places, groups, uniform

    def plan(self, positions: FloatArray) -> FloatArray:
        """Each active ball's place (n_active, 2) m for balls measured at ``positions`` (n_active, 2) m."""
        places, groups, uniform = self._places()
        maps = symmetries(self.base.width, self.base.height) if uniform else [lambda p: p]
        best, best_cost = places, np.inf
        for m in maps:
            placed, cost = assign(positions, m(places), groups)
            if cost < best_cost:
                best, best_cost = placed, cost
        return best

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        pos, _, _ = self.pid._latest(obs)
        if self.targets is None:
            idx = self.base.active_idx
            self.targets = np.array(pos, dtype=np.float64)
            self.targets[idx] = self.plan(self.targets[idx])
        self.pid.targets = self.targets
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
