"""Coverage of the arena by wandering objects (model.md 8, feedback-controlled Brownian motion).

Ergodic metric (Mathew and Mezic 2011): with the cosine basis f_k(x) = prod_d cos(k_d pi x_d / L_d) / h_k
(normalised on the arena), the time-averaged coefficients of a trajectory c_k(t) = (1/t) int_0^t f_k(x(s)) ds
and those of the target mu_k, the metric is E = sum_k Lambda_k (c_k - mu_k)^2 with Lambda_k =
(1 + |k|^2)^(-3/2). E -> 0 exactly when the trajectory's time averages match the target, i.e. it covers the
arena as the target density says. The uniform target has mu_k = 0 for every k != 0 (k = 0 cancels).

Independence of the paths: ``proximity``, the mean over pairs of exp(-|x_i - x_j|^2 / rho^2), is high while
objects travel together and ~pi rho^2 / S for independent uniform paths.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rewards import squared_sum

FloatArray = NDArray[np.float64]
DEFAULT_MODES = 8
DEFAULT_PROXIMITY_SCALE = 0.02  # m, rho


class ErgodicCoverage:
    """Running ergodic metric of N trajectories against the uniform density on [0, W] x [0, H]."""

    def __init__(self, width: float, height: float, modes: int = DEFAULT_MODES) -> None:
        self.width, self.height = width, height
        k = np.arange(modes)
        self.kx, self.ky = np.meshgrid(k, k, indexing="ij")
        norm_x = np.where(k == 0, 1.0, np.sqrt(0.5))  # ||cos(k pi x / L)|| on [0, L], per unit length
        self.h = np.outer(norm_x, norm_x)
        self.weights = (1.0 + self.kx**2 + self.ky**2) ** -1.5
        self.weights[0, 0] = 0.0  # uniform target: the mean term is matched by construction
        self.wx, self.wy = np.pi * k / width, np.pi * k / height  # rad/m, the basis' wavenumbers
        self.sums: FloatArray | None = None
        self.count = 0

    def reset(self, n: int) -> None:
        self.sums = np.zeros((n, *self.weights.shape))
        self.count = 0

    def basis(self, positions: FloatArray) -> FloatArray:
        """f_k at each position, (N, K, K)."""
        k = np.arange(self.weights.shape[0])
        cx = np.cos(np.pi * k[None, :] * positions[:, 0:1] / self.width)  # (N, K)
        cy = np.cos(np.pi * k[None, :] * positions[:, 1:2] / self.height)
        return cx[:, :, None] * cy[:, None, :] / self.h[None]

    def update(self, positions: FloatArray) -> FloatArray:
        """Add one sample of every trajectory; returns each object's metric (N,)."""
        if self.sums is None or len(self.sums) != len(positions):
            self.reset(len(positions))
        assert self.sums is not None
        self.sums += self.basis(positions)
        self.count += 1
        return self.metric()

    def descent(self, at: FloatArray) -> FloatArray:
        """The first-order SMC direction of every object's path at the points ``at`` (N, 2) m: -B / |B| with
        B = sum_k Lambda_k S_k grad f_k(at), S_k the path's unnormalised coefficient sums (the uniform target
        has mu_k = 0 wherever Lambda_k != 0); unit vectors (N, 2), zero where B vanishes (Mathew and Mezic 2011,
        eq. 21: the direction that lowers the metric fastest for a speed-limited agent)."""
        assert self.sums is not None
        wx, wy = self.wx, self.wy
        cx, sx = np.cos(wx[None] * at[:, 0:1]), np.sin(wx[None] * at[:, 0:1])  # (N, K)
        cy, sy = np.cos(wy[None] * at[:, 1:2]), np.sin(wy[None] * at[:, 1:2])
        a = self.weights[None] * self.sums / self.h[None]  # (N, K, K)
        bx = -np.einsum("nij,ni,nj->n", a, wx[None] * sx, cy)
        by = -np.einsum("nij,ni,nj->n", a, cx, wy[None] * sy)
        b = np.stack([bx, by], axis=1)
        norm = np.hypot(bx, by)[:, None]
        return np.where(norm > 1e-12, -b / np.maximum(norm, 1e-12), 0.0)

    def metric(self) -> FloatArray:
        """E of each object's trajectory so far, (N,); dimensionless."""
        assert self.sums is not None and self.count > 0
        c = self.sums / self.count
        return (self.weights[None] * c * c).sum(axis=(1, 2))


def error_growth(now: FloatArray, before: FloatArray, samples: int) -> float:
    """Mean over objects of n^2 E(n) - (n - 1)^2 E(n - 1), n = ``samples`` (the first sample: E(1)); the growth
    of the unnormalised coverage error sum_k Lambda_k S_k^2 with this sample, dimensionless."""
    return float(np.mean(samples**2 * np.asarray(now) - (samples - 1) ** 2 * np.asarray(before)))


def ergodic_metric(trajectory: FloatArray, width: float, height: float, modes: int = DEFAULT_MODES) -> float:
    """E of one trajectory (T, 2) against the uniform density."""
    cov = ErgodicCoverage(width, height, modes)
    cov.reset(1)
    assert cov.sums is not None
    cov.sums += cov.basis(np.asarray(trajectory, dtype=np.float64)).sum(axis=0, keepdims=True)
    cov.count = len(trajectory)
    return float(cov.metric()[0])


def proximity(positions: FloatArray, scale: float = DEFAULT_PROXIMITY_SCALE) -> float:
    """Mean over pairs of exp(-|x_i - x_j|^2 / scale^2); 0 for fewer than two objects."""
    n = len(positions)
    if n < 2:
        return 0.0
    d = positions[:, None, :] - positions[None, :, :]
    e = np.exp(-(d * d).sum(axis=2) / scale**2)
    return float((e.sum() - n) / (n * (n - 1)))


class CoverageReward:
    """Terms: ``ergodic`` (mean metric E of the objects' paths so far), ``coverage_gain`` (its decrease this
    step, x1000), ``coverage_growth`` (the growth this step of the unnormalised error n^2 E, x GROWTH_SCALE),
    ``proximity`` and ``action`` (mean squared action per object).
    Default reward = coverage_gain - proximity - action. ``ctx``: ergodic (N,) now, ergodic_before (N,),
    samples (n, the path's samples so far, now), positions, action_per_object.

    ``coverage_growth``: with S_k(n) = sum_{s <= n} (f_k(x_s) - mu_k), the SMC objective (Mathew and Mezic
    2011) is Phi(n) = sum_k Lambda_k S_k(n)^2 = n^2 E(n). Its growth this step, Phi(n) - Phi(n - 1), depends on
    the new sample through 2 S_k(n - 1) f_k(x_n), and its sum over an episode of T samples telescopes to
    T^2 E(T): weighted -1, the undiscounted return is the final metric the task is judged by (times -T^2
    GROWTH_SCALE), and the per-step term does not shrink as 1/n as ``coverage_gain`` does."""

    TERMS = ("ergodic", "coverage_gain", "coverage_growth", "proximity", "action")
    DEFAULT_WEIGHTS: Mapping[str, float] = {"coverage_gain": 1.0, "proximity": -1.0, "action": -1.0}
    GAIN_SCALE = 1000.0
    GROWTH_SCALE = 1e-3  # per sample^2: a 1000-step path with E = 0.2 (success) sums to 200

    def __init__(self, proximity_scale: float = DEFAULT_PROXIMITY_SCALE) -> None:
        self.proximity_scale = proximity_scale

    def terms(self, ctx: Mapping[str, Any]) -> dict[str, float]:
        now, before, act = ctx["ergodic"], ctx["ergodic_before"], ctx["action_per_object"]
        return {
            "ergodic": float(np.mean(now)),
            "coverage_gain": float(self.GAIN_SCALE * (np.mean(before) - np.mean(now))),
            "coverage_growth": float(self.GROWTH_SCALE * error_growth(now, before, int(ctx["samples"]))),
            "proximity": proximity(ctx["positions"], self.proximity_scale),
            "action": squared_sum(act) / len(act),
        }
