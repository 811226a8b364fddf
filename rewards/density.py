"""Distribution shaping loss (model.md 8): L = int_arena (f - sum_i g_i)^2 for a target density f.

Closed form for the analytic targets (uniform, normal, axis-aligned normal, mixtures of normals), O(N^2) erf
terms; exact too for a target given on a grid (taken as constant on each cell, each kernel integrated exactly
over each cell). Targets are normalised to integrate to 1 over the arena, as the kernels' sum does over the
plane. Positions in metres; the loss has units 1/m^2.

``target`` may be ``"uniform"``, ``{"type": "normal", "mean": [x, y], "std": s or [sx, sy]}``,
``{"type": "mixture", "components": [{"mean": ..., "std": ..., "weight": w}, ...]}``,
``{"type": "grid", "density": (ny, nx) array}`` (cells span the arena), or a :class:`Target`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rewards import squared_sum
from rewards.kernels import GaussianSet, cell_integrals, cross_integral, self_integral, uniform_integral

FloatArray = NDArray[np.float64]


class Target:
    """A target density over the arena [0, W] x [0, H]."""

    def self_integral(self, width: float, height: float) -> float:
        """int f^2."""
        raise NotImplementedError

    def with_kernels(self, kernels: GaussianSet, width: float, height: float,
                     with_grad: bool) -> tuple[float, FloatArray | None]:
        """int f * sum g, and its gradient with respect to the kernel centres."""
        raise NotImplementedError

    def evaluate(self, x: FloatArray, y: FloatArray, width: float, height: float) -> FloatArray:
        """f on the grid x by y, shape (ny, nx)."""
        raise NotImplementedError


class UniformTarget(Target):
    """f = 1 / S."""

    def self_integral(self, width: float, height: float) -> float:
        return 1.0 / (width * height)

    def with_kernels(self, kernels, width, height, with_grad):  # type: ignore[no-untyped-def]
        return uniform_integral(kernels, width, height, with_grad)

    def evaluate(self, x, y, width, height):  # type: ignore[no-untyped-def]
        return np.full((len(y), len(x)), 1.0 / (width * height))


class GaussianTarget(Target):
    """A weighted sum of axis-aligned normals, rescaled to integrate to 1 over the arena."""

    def __init__(self, gaussians: GaussianSet) -> None:
        self.gaussians = gaussians
        self._scale: dict[tuple[float, float], float] = {}

    def _normalised(self, width: float, height: float) -> GaussianSet:
        key = (width, height)
        if key not in self._scale:
            mass, _ = uniform_integral(self.gaussians, width, height)
            self._scale[key] = 1.0 / (mass * width * height)
        g = self.gaussians
        return GaussianSet(g.centres, g.alpha, g.amp * self._scale[key])

    def self_integral(self, width: float, height: float) -> float:
        g = self._normalised(width, height)
        return cross_integral(g, g, width, height)[0]

    def with_kernels(self, kernels, width, height, with_grad):  # type: ignore[no-untyped-def]
        return cross_integral(self._normalised(width, height), kernels, width, height, with_grad)

    def evaluate(self, x, y, width, height):  # type: ignore[no-untyped-def]
        return self._normalised(width, height).evaluate(x, y)


class GridTarget(Target):
    """A density given as cell values on a regular (ny, nx) grid spanning the arena."""

    def __init__(self, density: FloatArray) -> None:
        d = np.asarray(density, dtype=np.float64)
        if d.ndim != 2 or np.any(d < 0) or not np.all(np.isfinite(d)) or d.sum() <= 0:
            raise ValueError("a grid target must be a 2-D array of finite non-negative values, not all zero")
        self.density = d

    def _cells(self, width: float, height: float) -> tuple[FloatArray, float]:
        ny, nx = self.density.shape
        cell = (width / nx) * (height / ny)
        return self.density / (self.density.sum() * cell), cell

    def self_integral(self, width: float, height: float) -> float:
        f, cell = self._cells(width, height)
        return float((f * f).sum() * cell)

    def with_kernels(self, kernels, width, height, with_grad):  # type: ignore[no-untyped-def]
        f, _ = self._cells(width, height)
        ny, nx = f.shape
        xe, ye = np.linspace(0.0, width, nx + 1), np.linspace(0.0, height, ny + 1)
        ex, ey = cell_integrals(kernels, xe, ye)  # (N, nx), (N, ny)
        fy = ey @ f  # (N, nx): sum over rows
        value = float((kernels.amp * (fy * ex).sum(axis=1)).sum())
        if not with_grad:
            return value, None
        # d/dc of int_cell exp(-alpha (x - c)^2) = exp(-alpha (lo - c)^2) - exp(-alpha (hi - c)^2)
        def d_axis(alpha: FloatArray, c: FloatArray, edges: FloatArray) -> FloatArray:
            e = np.exp(-alpha[:, None] * (edges[None, :] - c[:, None]) ** 2)
            return e[:, :-1] - e[:, 1:]

        dex = d_axis(kernels.alpha[:, 0], kernels.centres[:, 0], xe)
        dey = d_axis(kernels.alpha[:, 1], kernels.centres[:, 1], ye)
        gx = kernels.amp * (fy * dex).sum(axis=1)
        gy = kernels.amp * ((dey @ f) * ex).sum(axis=1)
        return value, np.stack([gx, gy], axis=1)

    def evaluate(self, x, y, width, height):  # type: ignore[no-untyped-def]
        f, _ = self._cells(width, height)
        ny, nx = f.shape
        ix = np.clip((x / width * nx).astype(int), 0, nx - 1)
        iy = np.clip((y / height * ny).astype(int), 0, ny - 1)
        return f[np.ix_(iy, ix)]


def make_target(target: Any) -> Target:
    """A :class:`Target` from a name or a mapping (see the module docstring)."""
    if isinstance(target, Target):
        return target
    if target == "uniform":
        return UniformTarget()
    if isinstance(target, Mapping):
        kind = target.get("type")
        if kind == "normal":
            return GaussianTarget(GaussianSet.normal(target["mean"], target["std"]))
        if kind == "mixture":
            comps = [GaussianSet.normal(c["mean"], c["std"], float(c.get("weight", 1.0))) for c in target["components"]]
            g = comps[0]
            for c in comps[1:]:
                g = g.concat(c)
            return GaussianTarget(g)
        if kind == "grid":
            return GridTarget(np.asarray(target["density"]))
    raise ValueError(f"unknown density target {target!r}: use 'uniform' or a mapping with type normal, mixture "
                     "or grid")


def density_loss(positions: FloatArray, width: float, height: float, target: Any = "uniform") -> float:
    """int over the arena of (f - sum_i g_i)^2, closed form (1/m^2)."""
    return density_loss_and_grad(positions, width, height, target, with_grad=False)[0]


def density_loss_and_grad(positions: FloatArray, width: float, height: float, target: Any = "uniform",
                          with_grad: bool = True) -> tuple[float, FloatArray | None]:
    """The loss and its gradient (N, 2) with respect to the ball positions (1/m^3)."""
    t = make_target(target)
    kernels = GaussianSet.balls(positions, width * height)
    ff = t.self_integral(width, height)
    fg, dfg = t.with_kernels(kernels, width, height, with_grad)
    gg, dgg = self_integral(kernels, width, height, with_grad)
    value = ff - 2.0 * fg + gg
    if not with_grad:
        return value, None
    assert dfg is not None and dgg is not None
    return value, -2.0 * dfg + dgg


def density_loss_quadrature(positions: FloatArray, width: float, height: float, target: Any = "uniform",
                            n: int = 256, pointwise: bool = False) -> float:
    """The same integral by the midpoint rule on an n x n grid; ``pointwise`` evaluates every kernel at every
    grid point the straightforward way, otherwise the kernels are evaluated separably (outer products)."""
    t = make_target(target)
    x = (np.arange(n) + 0.5) * (width / n)
    y = (np.arange(n) + 0.5) * (height / n)
    kernels = GaussianSet.balls(positions, width * height)
    if pointwise:
        gx, gy = np.meshgrid(x, y)
        pts = np.stack([gx.ravel(), gy.ravel()], axis=1)
        d2 = ((pts[:, None, :] - kernels.centres[None, :, :]) ** 2).sum(axis=2)
        g = (kernels.amp[None, :] * np.exp(-kernels.alpha[None, :, 0] * d2)).sum(axis=1).reshape(n, n)
    else:
        g = kernels.evaluate(x, y)
    diff = t.evaluate(x, y, width, height) - g
    return float((diff * diff).sum() * (width / n) * (height / n))


class ShapingReward:
    """Terms: ``density`` (the loss above, 1/m^2) and ``action`` (mean squared action per ball);
    reward = -density - action (model.md 8). ``ctx``: positions, action_per_object, width, height."""

    TERMS = ("density", "action")
    DEFAULT_WEIGHTS: Mapping[str, float] = {"density": -1.0, "action": -1.0}

    def __init__(self, target: Any = "uniform") -> None:
        self.target = make_target(target)

    def terms(self, ctx: Mapping[str, Any]) -> dict[str, float]:
        act = ctx["action_per_object"]
        return {
            "density": density_loss(ctx["positions"], ctx["width"], ctx["height"], self.target),
            "action": squared_sum(act) / len(act),
        }
