"""The identified coil model of MagMan as vectorised pure functions (model.md 1-3).

Shapes: N balls, M coils. Positions in metres, currents in amperes, forces in newtons, fields in tesla.
Nothing here loops in Python over balls or coils. :func:`coil_interaction` and :func:`coil_drive` run the
compiled kernels of :mod:`magman_env.physics.kernels` unless the numpy path is selected (``MAGMAN_KERNELS``);
the numpy code below is that path and the reference the compiled one is tested against.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from magman_env.physics import kernels
from magman_env.physics.constants import (
    F_GAIN_LINEAR,
    F_GAIN_QUADRATIC,
    F_GAIN_SCALE,
    FIELD_A,
)

FloatArray = NDArray[np.float64]


def field_gain(current: NDArray[np.floating] | float) -> FloatArray:
    """f(i) = 0.889 atan(2.51 |i| + 5.38 i^2) sgn(i), dimensionless; i in amperes (model.md 1)."""
    i = np.asarray(current, dtype=np.float64)
    a = np.abs(i)
    return F_GAIN_SCALE * np.arctan(F_GAIN_LINEAR * a + F_GAIN_QUADRATIC * a * a) * np.sign(i)


def field_gain_inverse(gain: NDArray[np.floating] | float) -> FloatArray:
    """The current in amperes whose field gain is ``gain`` (inverse of :func:`field_gain`).

    ``|gain|`` must lie below 0.889 pi / 2, the asymptote of f.
    """
    g = np.asarray(gain, dtype=np.float64)
    t = np.tan(np.abs(g) / F_GAIN_SCALE)
    root = (-F_GAIN_LINEAR + np.sqrt(F_GAIN_LINEAR**2 + 4.0 * F_GAIN_QUADRATIC * t)) / (2.0 * F_GAIN_QUADRATIC)
    return root * np.sign(g)


@dataclass
class CoilInteraction:
    """What a set of coils does to N balls.

    Attributes:
        force: (N, 2) planar force in newtons (model.md 2, summed over coils).
        force_z: (N,) vertical force in newtons; negative pulls the ball onto the glass.
        field: (N, 3) total flux density B in tesla at each ball, or None when not asked for.
        jacobian: (N, 3, 2) dB/d(x, y) in T/m, or None.
    """

    force: FloatArray
    force_z: FloatArray
    field: FloatArray | None = None
    jacobian: FloatArray | None = None


def coil_interaction(
    balls: FloatArray,
    coils: FloatArray,
    currents: FloatArray,
    c: FloatArray,
    d: FloatArray,
    with_field: bool = True,
) -> CoilInteraction:
    """Forces (model.md 2) and, optionally, the total monopole field and its exact Jacobian (model.md 3).

    Args:
        balls: (N, 2) ball centres, m.
        coils: (M, 2) coil centres, m.
        currents: (M,) coil currents, A.
        c: (N,) force constant of each ball, N m^5.
        d: (N,) monopole depth of each ball, m.
        with_field: also compute B and dB/dx (needed by eddy damping).
    """
    f = field_gain(currents)
    if kernels.compiled():
        return _coil_interaction_compiled(balls, coils, f, c, d, with_field)
    dx = balls[:, 0:1] - coils[None, :, 0]
    dy = balls[:, 1:2] - coils[None, :, 1]
    s = dx * dx + dy * dy + (d * d)[:, None]
    inv_s = 1.0 / s
    inv_s3 = inv_s * inv_s * inv_s
    w = (c[:, None] * (f * f)[None, :]) * inv_s3  # N/m^6 * m^... : F = w * r
    wsum = w.sum(axis=1)
    force = np.empty((balls.shape[0], 2))
    force[:, 0] = wsum * balls[:, 0] - w @ coils[:, 0]
    force[:, 1] = wsum * balls[:, 1] - w @ coils[:, 1]
    force_z = d * wsum
    if not with_field:
        return CoilInteraction(force, force_z)
    h = (FIELD_A * f)[None, :] * inv_s * np.sqrt(inv_s)  # a f / s^1.5
    q = 3.0 * h * inv_s  # 3 a f / s^2.5
    hsum = h.sum(axis=1)
    field = np.empty((balls.shape[0], 3))
    field[:, 0] = (h * dx).sum(axis=1)
    field[:, 1] = (h * dy).sum(axis=1)
    field[:, 2] = d * hsum
    qdx = q * dx
    qdy = q * dy
    jac = np.empty((balls.shape[0], 3, 2))
    jac[:, 0, 0] = hsum - (qdx * dx).sum(axis=1)
    jac[:, 0, 1] = -(qdx * dy).sum(axis=1)
    jac[:, 1, 0] = jac[:, 0, 1]
    jac[:, 1, 1] = hsum - (qdy * dy).sum(axis=1)
    jac[:, 2, 0] = -d * qdx.sum(axis=1)
    jac[:, 2, 1] = -d * qdy.sum(axis=1)
    return CoilInteraction(force, force_z, field, jac)


def field_magnitude_gradient(field: FloatArray, jacobian: FloatArray) -> FloatArray:
    """grad |B| = J^T B / |B| in T/m, shape (N, 2); zero where |B| = 0 (model.md 3)."""
    norm = np.sqrt((field * field).sum(axis=1))
    safe = np.where(norm > 0.0, norm, 1.0)
    grad = np.einsum("nij,ni->nj", jacobian, field) / safe[:, None]
    grad[norm == 0.0] = 0.0
    return grad


def potential_energy(balls: FloatArray, coils: FloatArray, currents: FloatArray, c: FloatArray,
                     d: FloatArray) -> FloatArray:
    """Potential U of each ball in the coils' force field, J, such that F_xy = -grad U.

    U = sum_m f_m^2 c / (4 s_m^2), s = x^2 + y^2 + d^2 (integral of model.md 2's planar force).
    """
    f = field_gain(currents)
    dx = balls[:, 0:1] - coils[None, :, 0]
    dy = balls[:, 1:2] - coils[None, :, 1]
    s = dx * dx + dy * dy + (d * d)[:, None]
    return (c[:, None] * (f * f)[None, :] / (4.0 * s * s)).sum(axis=1)


def coil_drive(balls: FloatArray, coils: FloatArray, gain: FloatArray, c: FloatArray, d: FloatArray,
               with_field: bool = True, cg2: FloatArray | None = None
               ) -> tuple[FloatArray, FloatArray, FloatArray | None]:
    """Planar force (N, 2) N, vertical force (N,) N and grad |B| (N, 2) T/m in one pass (model.md 2-3).

    The same quantities as :func:`coil_interaction` followed by :func:`field_magnitude_gradient`, with the
    field gains ``gain = f(i)`` (M,) given (they are fixed over a control step) and without forming the
    Jacobian: with h_m = a f_m / s_m^1.5, B = sum_m h_m (dx_m, dy_m, d) and
    J^T B = hsum (Bx, By) - sum_m 3 h_m / s_m (dx_m, dy_m) (dx_m Bx + dy_m By + d Bz).
    Sums over coils of k_m dx_m are written as x hsum_k - k @ coil_x (matrix products, no (N, M) product).
    ``cg2`` optionally gives the (N, M) products c_n f_m^2 (fixed over a control step).
    ``grad`` is None when ``with_field`` is False.
    """
    if kernels.compiled():
        return _coil_drive_compiled(balls, coils, gain, c, d, with_field)
    # Every (N, M) quantity comes from matrix products with the coils' (x, y, 1) (numpy's per-call overhead
    # is the cost at these sizes): s = |p|^2 + d^2 + |c|^2 - 2 p . c; sums of k_m (1, x_m, y_m) as k @ C1.
    c1 = np.empty((coils.shape[0], 3))
    c1[:, 0:2] = coils
    c1[:, 2] = 1.0
    x, y = balls[:, 0], balls[:, 1]
    s = balls @ (-2.0 * coils.T)
    s += (x * x + y * y + d * d)[:, None]
    s += (coils * coils).sum(axis=1)
    inv_s = np.reciprocal(s, out=s)
    h = np.sqrt(inv_s)
    h *= inv_s  # s^-1.5
    w = h * h  # s^-3
    w *= cg2 if cg2 is not None else (gain * gain) * c[:, None]  # F_xy = w r
    wc = w @ c1  # (sum w x_m, sum w y_m, sum w)
    wsum = wc[:, 2]
    force = np.empty((balls.shape[0], 2))
    force[:, 0] = wsum * x - wc[:, 0]
    force[:, 1] = wsum * y - wc[:, 1]
    force_z = d * wsum
    if not with_field:
        return force, force_z, None
    h *= FIELD_A * gain
    hc = h @ c1
    hsum = hc[:, 2]
    bx = hsum * x - hc[:, 0]
    by = hsum * y - hc[:, 1]
    bz = d * hsum
    # (dx bx + dy by + d bz) = (x bx + y by + d bz) - (bx x_m + by y_m)
    qp = np.column_stack((bx, by)) @ (-coils.T)
    qp += (x * bx + y * by + d * bz)[:, None]
    qp *= h
    qp *= inv_s
    qc = qp @ c1
    qsum = 3.0 * qc[:, 2]
    jtb = np.empty((balls.shape[0], 2))
    jtb[:, 0] = hsum * bx - (qsum * x - 3.0 * qc[:, 0])
    jtb[:, 1] = hsum * by - (qsum * y - 3.0 * qc[:, 1])
    norm = np.sqrt(bx * bx + by * by + bz * bz)
    grad = jtb / np.where(norm > 0.0, norm, np.inf)[:, None]
    return force, force_z, grad


def _f64(a: NDArray[np.floating]) -> FloatArray:
    return np.ascontiguousarray(a, dtype=np.float64)


def _coil_interaction_compiled(balls: FloatArray, coils: FloatArray, gain: FloatArray, c: FloatArray,
                               d: FloatArray, with_field: bool) -> CoilInteraction:
    """:func:`coil_interaction` by the compiled kernel, with the field gains ``gain`` given."""
    balls, c, d = _f64(balls), _f64(c), _f64(d)
    n = balls.shape[0]
    force, fz = np.empty((n, 2)), np.empty(n)
    field, jac = np.empty((n, 3)), np.empty((n, 3, 2))
    kernels.kernels().coil_interaction(balls, _f64(coils), _f64(gain), c, d, force, fz, field, jac)
    return CoilInteraction(force, fz, field, jac) if with_field else CoilInteraction(force, fz)


def _coil_drive_compiled(balls: FloatArray, coils: FloatArray, gain: FloatArray, c: FloatArray, d: FloatArray,
                         with_field: bool) -> tuple[FloatArray, FloatArray, FloatArray | None]:
    """:func:`coil_drive` by the compiled kernel (new arrays; the engine's hot path passes its own)."""
    balls, c, d = _f64(balls), _f64(c), _f64(d)
    n = balls.shape[0]
    force, fz, normal = np.empty((n, 2)), np.empty(n), np.empty(n)
    grad = np.empty((n, 2))
    gain = _f64(gain)
    kernels.kernels().coil_drive(balls, _f64(coils.T), gain, len(gain), c, d, np.zeros(n), with_field, force, fz,
                                 normal, grad)
    return force, fz, grad if with_field else None
