"""Gaussian kernels and their exact integrals over the arena box (model.md 8, distribution shaping).

A "Gaussian set" is a sum of terms amp_i exp(-alpha_ix (x - a_ix)^2 - alpha_iy (y - a_iy)^2). Ball kernels
(g_i = k exp(-|x - x_i|^2 / sigma^2)), normal targets and mixtures are all Gaussian sets, and the integral of
the product of two of them over [0, W] x [0, H] is separable: a product of two 1-D integrals, each
closed-form in erf. That gives every shaping and mixing loss exactly, in O(N^2), with its gradient.
Lengths in metres; densities in 1/m^2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.special import erf

FloatArray = NDArray[np.float64]
LN10 = np.log(10.0)
SQRT_PI = np.sqrt(np.pi)


def kernel_width(n: int, area: float) -> tuple[float, float]:
    """(sigma m, k 1/m^2) of the ball kernels: N pi R^2 = S, sigma = R / sqrt(ln 10), k = 1 / (N pi sigma^2)."""
    radius = np.sqrt(area / (n * np.pi))
    sigma = radius / np.sqrt(LN10)
    return float(sigma), float(1.0 / (n * np.pi * sigma**2))


@dataclass(frozen=True)
class GaussianSet:
    """sum_i amp_i exp(-alpha_i . (x - centre_i)^2): centres (N, 2) m, alpha (N, 2) 1/m^2, amp (N,) 1/m^2."""

    centres: FloatArray
    alpha: FloatArray
    amp: FloatArray

    @classmethod
    def balls(cls, positions: FloatArray, area: float, n: int | None = None) -> GaussianSet:
        """The shaping kernels of ``positions`` (normalised so their sum integrates to 1 over the plane)."""
        pos = np.asarray(positions, dtype=np.float64).reshape(-1, 2)
        sigma, k = kernel_width(n or len(pos), area)
        return cls(pos, np.full((len(pos), 2), 1.0 / sigma**2), np.full(len(pos), k))

    @classmethod
    def normal(cls, mean: FloatArray, std: FloatArray | float, weight: float = 1.0) -> GaussianSet:
        """An axis-aligned normal density N(mean, diag(std^2)) (std may be a scalar: isotropic)."""
        s = np.broadcast_to(np.asarray(std, dtype=np.float64), (2,))
        return cls(np.asarray(mean, dtype=np.float64).reshape(1, 2), (1.0 / (2.0 * s**2)).reshape(1, 2),
                   np.array([weight / (2.0 * np.pi * s[0] * s[1])]))

    def concat(self, other: GaussianSet) -> GaussianSet:
        return GaussianSet(np.concatenate([self.centres, other.centres]), np.concatenate([self.alpha, other.alpha]),
                           np.concatenate([self.amp, other.amp]))

    def evaluate(self, x: FloatArray, y: FloatArray) -> FloatArray:
        """Density on the grid x (nx,) by y (ny,), shape (ny, nx), separably."""
        gx = np.exp(-self.alpha[:, 0:1] * (x[None, :] - self.centres[:, 0:1]) ** 2)  # (N, nx)
        gy = np.exp(-self.alpha[:, 1:2] * (y[None, :] - self.centres[:, 1:2]) ** 2)
        return (gy * self.amp[:, None]).T @ gx


def _box_1d(alpha: FloatArray, mu: FloatArray, beta: FloatArray, a: FloatArray, length: float,
            with_grad: bool) -> tuple[FloatArray, FloatArray | None]:
    """J = int_0^L exp(-alpha (x - mu)^2 - beta (x - a)^2) dx, broadcast; and dJ/da when asked."""
    p = alpha + beta
    gamma = alpha * beta / p
    c = (alpha * mu + beta * a) / p
    sp = np.sqrt(p)
    envelope = np.exp(-gamma * (mu - a) ** 2)
    half = 0.5 * SQRT_PI / sp
    span = erf(sp * (length - c)) + erf(sp * c)
    j = envelope * half * span
    if not with_grad:
        return j, None
    dj = 2.0 * gamma * (mu - a) * j + envelope * (beta / p) * (np.exp(-p * c * c) - np.exp(-p * (length - c) ** 2))
    return j, dj


def cross_integral(first: GaussianSet, second: GaussianSet, width: float, height: float,
                   with_grad: bool = False) -> tuple[float, FloatArray | None]:
    """int_box first * second, and its gradient (M, 2) with respect to ``second``'s centres."""
    al, mu, amp1 = first.alpha, first.centres, first.amp
    be, a, amp2 = second.alpha, second.centres, second.amp
    jx, djx = _box_1d(al[:, None, 0], mu[:, None, 0], be[None, :, 0], a[None, :, 0], width, with_grad)
    jy, djy = _box_1d(al[:, None, 1], mu[:, None, 1], be[None, :, 1], a[None, :, 1], height, with_grad)
    w = amp1[:, None] * amp2[None, :]
    value = float((w * jx * jy).sum())
    if not with_grad:
        return value, None
    grad = np.stack([(w * djx * jy).sum(axis=0), (w * jx * djy).sum(axis=0)], axis=1)
    return value, grad


def uniform_integral(kernels: GaussianSet, width: float, height: float,
                     with_grad: bool = False) -> tuple[float, FloatArray | None]:
    """int_box (1 / S) * kernels, and its gradient (N, 2) with respect to the kernel centres."""
    s = np.sqrt(kernels.alpha)
    c = kernels.centres
    lengths = np.array([width, height])
    j = (0.5 * SQRT_PI) / s * (erf(s * (lengths - c)) + erf(s * c))
    jx, jy = j[:, 0], j[:, 1]
    scale = kernels.amp / (width * height)
    if not with_grad:
        return float((scale * jx * jy).sum()), None
    dj = np.exp(-kernels.alpha * c * c) - np.exp(-kernels.alpha * (lengths - c) ** 2)
    djx, djy = dj[:, 0], dj[:, 1]
    value = float((scale * jx * jy).sum())
    return value, np.stack([scale * djx * jy, scale * jx * djy], axis=1)


def cell_integrals(kernels: GaussianSet, x_edges: FloatArray, y_edges: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Per-axis exact integrals of each kernel over grid cells: (N, nx) and (N, ny), amplitude excluded."""

    def axis(alpha: FloatArray, centre: FloatArray, edges: FloatArray) -> FloatArray:
        s = np.sqrt(alpha)[:, None]
        e = erf(s * (edges[None, :] - centre[:, None]))
        return 0.5 * SQRT_PI / s * np.diff(e, axis=1)

    return axis(kernels.alpha[:, 0], kernels.centres[:, 0], x_edges), axis(kernels.alpha[:, 1],
                                                                               kernels.centres[:, 1], y_edges)


def self_integral(kernels: GaussianSet, width: float, height: float,
                  with_grad: bool = False) -> tuple[float, FloatArray | None]:
    """int_box (sum_i g_i)^2 for isotropic kernels of one width, and its gradient (N, 2).

    The fast path of :func:`cross_integral` for a kernel set with itself: with equal widths the two 1-D
    envelopes merge into one exp(-alpha |x_i - x_j|^2 / 2).
    """
    alpha = float(kernels.alpha[0, 0])
    pos = kernels.centres
    amp = kernels.amp
    p = 2.0 * alpha
    sp = np.sqrt(p)
    dx = pos[:, None, 0] - pos[None, :, 0]
    dy = pos[:, None, 1] - pos[None, :, 1]
    envelope = np.exp(-0.5 * alpha * (dx * dx + dy * dy))
    mx = 0.5 * (pos[:, None, 0] + pos[None, :, 0])
    my = 0.5 * (pos[:, None, 1] + pos[None, :, 1])
    half = 0.5 * SQRT_PI / sp
    sx = half * (erf(sp * (width - mx)) + erf(sp * mx))
    sy = half * (erf(sp * (height - my)) + erf(sp * my))
    w = envelope * (amp[:, None] * amp[None, :])
    value = float((w * sx * sy).sum())
    if not with_grad:
        return value, None
    # d/dx_j of envelope * sx(m) * sy(m), m = (x_i + x_j) / 2; summed over i and doubled (i and j both move)
    ex = 0.5 * (np.exp(-p * mx * mx) - np.exp(-p * (width - mx) ** 2))
    ey = 0.5 * (np.exp(-p * my * my) - np.exp(-p * (height - my) ** 2))
    gx = (w * (alpha * dx * sx + ex) * sy).sum(axis=0)
    gy = (w * (alpha * dy * sy + ey) * sx).sum(axis=0)
    return value, 2.0 * np.stack([gx, gy], axis=1)
