"""The numba kernels behind :mod:`magman_env.physics.kernels` (imported, so compiled or loaded from numba's
cache, on first use only). Each is a loop over balls (and coils) that writes into arrays its caller owns.

Units are SI throughout (m, s, N, T, A).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from magman_env.physics.constants import F_GAIN_LINEAR, F_GAIN_QUADRATIC, F_GAIN_SCALE, FIELD_A

PHI_SERIES_BELOW = 1e-3  # z below which phi1, phi2 use their series to z^3 (as RigidEngine's _phi)
REVERSE_LINEAR_BELOW = 1e-8  # beta s / |a_u| below which the stopping time is s / |a_u| (as _reverse)


# --- the kernels --------------------------------------
@njit(cache=True, inline="always")
def _gain(i: float) -> float:
    """f(i) of model.md 1, dimensionless."""
    a = abs(i)
    g = F_GAIN_SCALE * math.atan(F_GAIN_LINEAR * a + F_GAIN_QUADRATIC * a * a)
    return g if i > 0.0 else (-g if i < 0.0 else 0.0)


@njit(cache=True, error_model="numpy")
def field_gain(currents: np.ndarray, out: np.ndarray) -> None:
    for m in range(currents.shape[0]):
        out[m] = _gain(currents[m])


SCRATCH_ROWS = 14  # rows of coil_drive's scratch array


@njit(cache=True, error_model="numpy")
def coil_drive(balls: np.ndarray, coils: np.ndarray, gain: np.ndarray, c: np.ndarray, d: np.ndarray,
               weight: np.ndarray, with_field: bool, force: np.ndarray, fz: np.ndarray, normal: np.ndarray,
               grad: np.ndarray, scratch: np.ndarray) -> None:
    """Planar force (N, 2) N, vertical force (N,) N, normal force weight + |F_z| (N,) N and grad |B| (N, 2)
    T/m of coils with gains ``gain`` on balls (model.md 2-3), into the given arrays.

    grad |B| = J^T B / |B| with J^T B = hsum B_xy - (S B_xy + d Bz S_1), h_m = a f_m / s_m^1.5, q_m = 3 h_m /
    s_m, S = sum_m q_m r_m r_m^T, S_1 = sum_m q_m r_m. Coils with zero gain add nothing and are skipped.
    The loop over coils is outside, the loop over balls inside with per-ball sums in ``scratch``
    (SCRATCH_ROWS, N): the inner loops have no reduction and compile to SIMD (the field's sums take a second
    inner loop; one loop with all sums does not vectorise). ``grad`` is untouched when ``with_field`` is False.
    """
    nb = balls.shape[0]
    x, y, d2 = scratch[0], scratch[1], scratch[2]
    ws, wx, wy, hs, bx, by = scratch[3], scratch[4], scratch[5], scratch[6], scratch[7], scratch[8]
    sxx, sxy, syy, sx, sy = scratch[9], scratch[10], scratch[11], scratch[12], scratch[13]
    for n in range(nb):
        x[n] = balls[n, 0]
        y[n] = balls[n, 1]
        d2[n] = d[n] * d[n]
        for k in range(3, SCRATCH_ROWS):
            scratch[k, n] = 0.0
    for m in range(coils.shape[0]):
        g = gain[m]
        if g == 0.0:
            continue
        cx, cy = coils[m, 0], coils[m, 1]
        g2, ga = g * g, FIELD_A * g
        for n in range(nb):
            dx = x[n] - cx
            dy = y[n] - cy
            inv_s = 1.0 / (dx * dx + dy * dy + d2[n])
            s15 = inv_s * math.sqrt(inv_s)
            w = c[n] * g2 * s15 * s15
            ws[n] += w
            wx[n] += w * dx
            wy[n] += w * dy
            if with_field:
                h = ga * s15
                hs[n] += h
                bx[n] += h * dx
                by[n] += h * dy
        if with_field:
            for n in range(nb):
                dx = x[n] - cx
                dy = y[n] - cy
                inv_s = 1.0 / (dx * dx + dy * dy + d2[n])
                q = 3.0 * ga * inv_s * math.sqrt(inv_s) * inv_s
                qx = q * dx
                qy = q * dy
                sxx[n] += qx * dx
                sxy[n] += qx * dy
                syy[n] += qy * dy
                sx[n] += qx
                sy[n] += qy
    for n in range(nb):
        dn = d[n]
        force[n, 0] = wx[n]
        force[n, 1] = wy[n]
        fz[n] = dn * ws[n]
        normal[n] = weight[n] + abs(dn * ws[n])
        if with_field:
            bz = dn * hs[n]
            norm = math.sqrt(bx[n] * bx[n] + by[n] * by[n] + bz * bz)
            if norm > 0.0:
                grad[n, 0] = (hs[n] * bx[n] - (sxx[n] * bx[n] + sxy[n] * by[n] + dn * sx[n] * bz)) / norm
                grad[n, 1] = (hs[n] * by[n] - (sxy[n] * bx[n] + syy[n] * by[n] + dn * sy[n] * bz)) / norm
            else:
                grad[n, 0] = 0.0
                grad[n, 1] = 0.0


@njit(cache=True, error_model="numpy")
def coil_interaction(balls: np.ndarray, coils: np.ndarray, gain: np.ndarray, c: np.ndarray, d: np.ndarray,
                      force: np.ndarray, fz: np.ndarray, field: np.ndarray, jac: np.ndarray) -> None:
    """Force (N, 2), F_z (N,), the total field B (N, 3) T and its Jacobian dB/d(x, y) (N, 3, 2) T/m
    (model.md 2-3), into the given arrays."""
    for n in range(balls.shape[0]):
        x, y, dn, cn = balls[n, 0], balls[n, 1], d[n], c[n]
        d2 = dn * dn
        wsum = wx = wy = hsum = bx = by = sxx = sxy = syy = sx = sy = 0.0
        for m in range(coils.shape[0]):
            g = gain[m]
            if g == 0.0:
                continue
            dx = x - coils[m, 0]
            dy = y - coils[m, 1]
            inv_s = 1.0 / (dx * dx + dy * dy + d2)
            s15 = inv_s * math.sqrt(inv_s)
            w = cn * g * g * s15 * s15
            wsum += w
            wx += w * dx
            wy += w * dy
            h = FIELD_A * g * s15
            hsum += h
            bx += h * dx
            by += h * dy
            q = 3.0 * h * inv_s
            qx = q * dx
            qy = q * dy
            sxx += qx * dx
            sxy += qx * dy
            syy += qy * dy
            sx += qx
            sy += qy
        force[n, 0] = wx
        force[n, 1] = wy
        fz[n] = dn * wsum
        field[n, 0] = bx
        field[n, 1] = by
        field[n, 2] = dn * hsum
        jac[n, 0, 0] = hsum - sxx
        jac[n, 0, 1] = -sxy
        jac[n, 1, 0] = -sxy
        jac[n, 1, 1] = hsum - syy
        jac[n, 2, 0] = -dn * sx
        jac[n, 2, 1] = -dn * sy


@njit(cache=True, inline="always")
def _phi(z: float) -> tuple[float, float, float]:
    """phi1(z) = (1 - e^-z) / z, phi2(z) = (z - 1 + e^-z) / z^2 and e^-z (the series below 1e-3)."""
    decay = math.exp(-z)
    if z < PHI_SERIES_BELOW:
        z2 = z * z
        return (1.0 - z / 2.0 + z2 / 6.0 - z2 * z / 24.0, 0.5 - z / 6.0 + z2 / 24.0 - z2 * z / 120.0, decay)
    phi1 = (1.0 - decay) / z
    return phi1, (1.0 - phi1) / z, decay


@njit(cache=True, inline="always")
def _mean_abs_linear(mid: float, prev: float) -> float:
    """Mean of |sigma| over a sub-step where sigma is linear through ``mid`` with the slope from ``prev``."""
    delta = mid - prev
    s0 = mid - 0.5 * delta
    s1 = mid + 0.5 * delta
    if s0 * s1 < 0.0:
        return (s0 * s0 + s1 * s1) / (2.0 * abs(delta))
    return abs(mid)


@njit(cache=True, error_model="numpy")
def advance(v: np.ndarray, w: np.ndarray, force: np.ndarray, torque: np.ndarray, normal: np.ndarray,
             grad: np.ndarray, g_prev: np.ndarray, use_prev: bool, ratio: float, dt: float, body: np.ndarray,
             with_eddy: bool, v_end: np.ndarray, w_end: np.ndarray, v_avg: np.ndarray,
             w_avg: np.ndarray) -> None:
    """RigidEngine._advance (and _reverse) body by body: end and mean velocities of one sub-step with the
    drive held. ``body`` (n, 5) holds 1/m (1/kg), 1/I (1/(kg m^2), 0 for balls), C_rr, the casing rate k
    (1/s) and the eddy rate C_eddy / m (m/(T s): times |u . grad|B|| in T/m gives 1/s); see the engine's
    docstrings for the scheme. ``g_prev`` (grad|B| one sub-step earlier) is read only when ``use_prev``;
    ``ratio`` = 2 dt / (dt_prev + dt) rescales its difference where the two sub-steps differ (1: equal)."""
    for i in range(v.shape[0]):
        im, iinert, rolling, casing, eddy = body[i, 0], body[i, 1], body[i, 2], body[i, 3], body[i, 4]
        vx, vy = v[i, 0], v[i, 1]
        ax, ay = force[i, 0] * im, force[i, 1] * im
        speed = math.hypot(vx, vy)
        moving = speed > 0.0
        hx = vx + ax * (0.5 * dt)
        hy = vy + ay * (0.5 * dt)
        hs = math.hypot(hx, hy)
        ahead = (hx * vx + hy * vy > 0.0) or not moving
        if ahead and hs > 0.0:
            ux, uy = hx / hs, hy / hs
        elif moving:
            ux, uy = vx / speed, vy / speed
        else:
            ux, uy = vx, vy  # zero
        resist = rolling * normal[i] * im
        beta = casing
        if with_eddy:
            sigma = ux * grad[i, 0] + uy * grad[i, 1]
            if use_prev:
                prev = ux * g_prev[i, 0] + uy * g_prev[i, 1]
                if ratio != 1.0:
                    prev = sigma + (prev - sigma) * ratio
                beta += eddy * _mean_abs_linear(sigma, prev)
            else:
                beta += eddy * abs(sigma)
        atx = ax - resist * ux
        aty = ay - resist * uy
        phi1, phi2, decay = _phi(beta * dt)
        ex = vx * decay + atx * (dt * phi1)
        ey = vy * decay + aty * (dt * phi1)
        mx = vx * phi1 + atx * (dt * phi2)
        my = vy * phi1 + aty * (dt * phi2)
        weak = math.hypot(ax, ay) <= resist
        if not moving and weak:
            ex = ey = mx = my = 0.0
        if moving and ex * ux + ey * uy < 0.0:
            # turned back within the sub-step (RigidEngine._reverse)
            decel = max(-(atx * ux + aty * uy), 1e-300)
            xr = beta * speed / decel
            if xr < REVERSE_LINEAR_BELOW:
                t_s = speed / decel
            else:
                t_s = math.log1p(xr) / (beta if beta > 0.0 else 1.0)
            t_s = min(t_s, dt)
            rest = dt - t_s
            q1, q2, _ = _phi(beta * rest)
            kx = (2.0 * resist * rest) * ux
            ky = (2.0 * resist * rest) * uy
            ex += kx * q1
            ey += ky * q1
            mx += kx * (rest * q2 / dt)
            my += ky * (rest * q2 / dt)
            if weak:
                p1, p2, _ = _phi(beta * t_s)
                ex = ey = 0.0
                mx = (vx * p1 + atx * (t_s * p2)) * (t_s / dt)
                my = (vy * p1 + aty * (t_s * p2)) * (t_s / dt)
        v_end[i, 0] = ex
        v_end[i, 1] = ey
        v_avg[i, 0] = mx
        v_avg[i, 1] = my
        alpha = torque[i] * iinert
        w_end[i] = w[i] * decay + alpha * (dt * phi1)
        w_avg[i] = w[i] * phi1 + alpha * (dt * phi2)


@njit(cache=True, error_model="numpy")
def midpoint(positions: np.ndarray, angles: np.ndarray, v: np.ndarray, w: np.ndarray, half: float,
              pos_out: np.ndarray, ang_out: np.ndarray) -> None:
    """Predicted half-step pose x + v dt/2, angle + omega dt/2 (``half`` = dt / 2, s)."""
    for i in range(positions.shape[0]):
        pos_out[i, 0] = positions[i, 0] + half * v[i, 0]
        pos_out[i, 1] = positions[i, 1] + half * v[i, 1]
        ang_out[i] = angles[i] + half * w[i]


@njit(cache=True, error_model="numpy")
def scatter_motion(motion: np.ndarray, rows: np.ndarray, vcol: int, wcol: int, v_avg: np.ndarray,
                    w_avg: np.ndarray) -> None:
    """Mean velocities into pymunk's batch record (one row per body; other rows untouched)."""
    for i in range(rows.shape[0]):
        r = rows[i]
        motion[r, vcol] = v_avg[i, 0]
        motion[r, vcol + 1] = v_avg[i, 1]
        motion[r, wcol] = w_avg[i]


@njit(cache=True, error_model="numpy")
def gather_state(rec: np.ndarray, stride: int, rows: np.ndarray, cols: np.ndarray, v_end: np.ndarray,
                  w_end: np.ndarray, v_avg: np.ndarray, w_avg: np.ndarray, positions: np.ndarray,
                  angles: np.ndarray, velocities: np.ndarray, angular: np.ndarray, v: np.ndarray,
                  w: np.ndarray) -> None:
    """State read back from pymunk's flat record ``rec`` (``stride`` floats a row; ``cols`` the columns of
    position, angle, velocity, angular velocity) and the carried-over end velocities: pymunk moved the bodies
    by dt v_avg and resolved contacts, so v = v_end + (pymunk's velocity - v_avg)."""
    p, a, vc, wc = cols[0], cols[1], cols[2], cols[3]
    for i in range(rows.shape[0]):
        base = rows[i] * stride
        positions[i, 0] = rec[base + p]
        positions[i, 1] = rec[base + p + 1]
        angles[i] = rec[base + a]
        velocities[i, 0] = rec[base + vc]
        velocities[i, 1] = rec[base + vc + 1]
        angular[i] = rec[base + wc]
        v[i, 0] = (velocities[i, 0] - v_avg[i, 0]) + v_end[i, 0]
        v[i, 1] = (velocities[i, 1] - v_avg[i, 1]) + v_end[i, 1]
        w[i] = w_end[i] + (angular[i] - w_avg[i])


@njit(cache=True, error_model="numpy")
def fastest_reach(velocities: np.ndarray, force: np.ndarray, inv_mass: np.ndarray, duration: float) -> float:
    """max over bodies of |v| + |F| / m * duration, m/s: the fastest a body can move over the step."""
    out = 0.0
    for i in range(velocities.shape[0]):
        vx, vy, fx, fy = velocities[i, 0], velocities[i, 1], force[i, 0], force[i, 1]
        speed = math.sqrt(vx * vx + vy * vy) + math.sqrt(fx * fx + fy * fy) * inv_mass[i] * duration
        out = max(out, speed)
    return out


@njit(cache=True, error_model="numpy")
def substep_error(a0: np.ndarray, am: np.ndarray, a1: np.ndarray, al0: np.ndarray, alm: np.ndarray,
                  al1: np.ndarray, radius: np.ndarray) -> float:
    """rigid._substep_error body by body: max over bodies of max(|a0 - am|, |a0 - 2 am + a1|) (m/s^2) and
    the radius (m) times the same terms of the angular accelerations (rad/s^2)."""
    out = 0.0
    for i in range(a0.shape[0]):
        d1x = a0[i, 0] - am[i, 0]
        d1y = a0[i, 1] - am[i, 1]
        d2x = d1x + (a1[i, 0] - am[i, 0])
        d2y = d1y + (a1[i, 1] - am[i, 1])
        e1 = al0[i] - alm[i]
        e2 = e1 + (al1[i] - alm[i])
        out = max(out, math.hypot(d1x, d1y), math.hypot(d2x, d2y), radius[i] * max(abs(e1), abs(e2)))
    return out

