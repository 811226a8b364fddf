"""The numba kernels behind :mod:`magman_env.physics.kernels` (imported, so compiled or loaded from numba's
cache, on first use only). Each is a loop over balls (and coils) that writes into arrays its caller owns.

The coil sums (:func:`_force_sums`, :func:`_field_sums`) may reorder their additions (``SUM_FASTMATH``) so
that they vectorise; everything else keeps the numpy path's order of operations. :func:`substep` is one whole
sub-step of the rigid engine's fixed scheme up to pymunk, on the engine's state arrays (rows ``V_*``, ``S_*``),
:func:`substeps` a control step's sub-steps with pymunk's C functions called by address, :func:`engine_step` a
whole control step of one engine (start force, sub-step count, :func:`substeps`) and :func:`control_step` one of
many worlds (the batched engine, calling :func:`substeps` on each world's slices).

Units are SI throughout (m, s, N, T, A).
"""

from __future__ import annotations

import math

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

from magman_env.physics.constants import F_GAIN_LINEAR, F_GAIN_QUADRATIC, F_GAIN_SCALE, FIELD_A

PHI_SERIES_BELOW = 1e-3  # z below which phi1, phi2 use their series to z^3 (as RigidEngine's _phi)
REVERSE_LINEAR_BELOW = 1e-8  # beta s / |a_u| below which the stopping time is s / |a_u| (as _reverse)


# --- pymunk's C functions called by address -------------------------------------------------------------
# Addresses arrive as integers (``magman_env.engines.rigid.space_functions``): numba unboxes a ctypes function
# object through ``ctypes.cast`` at every call, about 1.5 us each, more than a sub-step's pymunk call costs.
_VOID_P = ir.IntType(8).as_pointer()


@intrinsic
def _space_step(typingctx, fn, space, dt):  # noqa: ANN001, ANN202 (numba's intrinsic protocol)
    """``cpSpaceStep(space, dt)`` through the function at address ``fn`` (``space`` an address, ``dt`` s)."""
    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        f, sp, step = args
        fnty = ir.FunctionType(ir.VoidType(), [_VOID_P, ir.DoubleType()])
        builder.call(builder.inttoptr(f, fnty.as_pointer()), [builder.inttoptr(sp, _VOID_P), step])
        return context.get_dummy_value()

    return types.void(fn, space, types.float64), codegen


@intrinsic
def _each_body(typingctx, fn, space, func, data):  # noqa: ANN001, ANN202 (numba's intrinsic protocol)
    """``cpSpaceEachBody(space, func, data)`` through the function at address ``fn`` (all addresses)."""
    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        f, sp, it, rec = args
        fnty = ir.FunctionType(ir.VoidType(), [_VOID_P, _VOID_P, _VOID_P])
        builder.call(builder.inttoptr(f, fnty.as_pointer()),
                     [builder.inttoptr(sp, _VOID_P), builder.inttoptr(it, _VOID_P), builder.inttoptr(rec, _VOID_P)])
        return context.get_dummy_value()

    return types.void(fn, space, func, data), codegen


# pymunk's bodies read and written in place: chipmunk's cpBody holds its position, angle, velocity and angular
# velocity as doubles at fixed byte offsets (``magman_env.engines.rigid.body_offsets`` finds and checks them), so a
# sub-step's exchange with pymunk is a few loads and stores instead of two cpSpaceEachBody calls (about 1 us each
# at 20 bodies, with a call through pymunk's batched getter or setter per body).
_F64_P = ir.DoubleType().as_pointer()


@intrinsic
def _load_f64(typingctx, addr):  # noqa: ANN001, ANN202 (numba's intrinsic protocol)
    """The double at address ``addr`` (an integer)."""
    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.load(builder.inttoptr(args[0], _F64_P))

    return types.float64(addr), codegen


@intrinsic
def _store_f64(typingctx, addr, value):  # noqa: ANN001, ANN202 (numba's intrinsic protocol)
    """Store the double ``value`` at address ``addr`` (an integer)."""
    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        builder.store(args[1], builder.inttoptr(args[0], _F64_P))
        return context.get_dummy_value()

    return types.void(addr, types.float64), codegen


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


# Only the order of the coil sums and fused multiply-adds may change: the coils' sums vectorise (four coils a
# SIMD lane) and the results differ from the ordered sums by rounding (~1e-16 of their size); no flag that
# assumes finite numbers or changes a division or a square root.
SUM_FASTMATH = {"reassoc", "contract", "nsz"}


@njit(cache=True, fastmath=SUM_FASTMATH, error_model="numpy")
def _force_sums(x: float, y: float, d2: float, cx: np.ndarray, cy: np.ndarray, gain: np.ndarray,
                m_active: int) -> tuple[float, float, float]:
    """sum_m f_m^2 / s_m^3 and its first moments in dx, dy over the first ``m_active`` coils at (cx, cy)
    (without c)."""
    ws = wx = wy = 0.0
    for m in range(m_active):
        g = gain[m]
        dx = x - cx[m]
        dy = y - cy[m]
        inv_s = 1.0 / (dx * dx + dy * dy + d2)
        w = g * g * (inv_s * inv_s * inv_s)
        ws += w
        wx += w * dx
        wy += w * dy
    return ws, wx, wy


@njit(cache=True, fastmath=SUM_FASTMATH, error_model="numpy")
def _field_sums(x: float, y: float, d2: float, cx: np.ndarray, cy: np.ndarray, gain: np.ndarray, m_active: int
                ) -> tuple[float, float, float, float, float, float, float, float, float, float, float]:
    """The force sums of :func:`_force_sums` and the field's (without a): hsum = sum f / s^1.5, (bx, by) =
    sum f / s^1.5 (dx, dy) and the sums of q = 3 f / s^2.5 times dx dx, dx dy, dy dy, dx, dy."""
    ws = wx = wy = hs = bx = by = sxx = sxy = syy = sx = sy = 0.0
    for m in range(m_active):
        g = gain[m]
        dx = x - cx[m]
        dy = y - cy[m]
        inv_s = 1.0 / (dx * dx + dy * dy + d2)
        s15 = inv_s * math.sqrt(inv_s)
        w = g * g * (s15 * s15)
        ws += w
        wx += w * dx
        wy += w * dy
        h = g * s15
        hs += h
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
    return ws, wx, wy, hs, bx, by, sxx, sxy, syy, sx, sy


@njit(cache=True, error_model="numpy")
def coil_drive(balls: np.ndarray, coils_t: np.ndarray, gain: np.ndarray, m_active: int, c: np.ndarray,
               d: np.ndarray, weight: np.ndarray, with_field: bool, force: np.ndarray, fz: np.ndarray,
               normal: np.ndarray, grad: np.ndarray) -> None:
    """Planar force (N, 2) N, vertical force (N,) N, normal force weight + |F_z| (N,) N and grad |B| (N, 2)
    T/m of the first ``m_active`` coils of ``coils_t`` ((2, M) m, x row and y row) with gains ``gain`` on
    ``balls`` (model.md 2-3), into the given arrays.

    grad |B| = J^T B / |B| with J^T B = hsum B_xy - (S B_xy + d Bz S_1), h_m = a f_m / s_m^1.5, q_m = 3 h_m /
    s_m, S = sum_m q_m r_m r_m^T, S_1 = sum_m q_m r_m. Coils with zero gain add nothing: callers pass the
    powered ones first (:func:`compact_gains`), or all of them. One loop over balls, the coils' sums inside
    (:func:`_force_sums`, :func:`_field_sums`). ``grad`` is untouched when ``with_field`` is False.
    """
    cx, cy = coils_t[0], coils_t[1]
    for n in range(balls.shape[0]):
        x, y, dn = balls[n, 0], balls[n, 1], d[n]
        cn = c[n]
        if not with_field:
            ws, wx, wy = _force_sums(x, y, dn * dn, cx, cy, gain, m_active)
            force[n, 0] = cn * wx
            force[n, 1] = cn * wy
            fz[n] = cn * dn * ws
            normal[n] = weight[n] + abs(fz[n])
            continue
        ws, wx, wy, hs, bx, by, sxx, sxy, syy, sx, sy = _field_sums(x, y, dn * dn, cx, cy, gain, m_active)
        force[n, 0] = cn * wx
        force[n, 1] = cn * wy
        fz[n] = cn * dn * ws
        normal[n] = weight[n] + abs(fz[n])
        hs *= FIELD_A
        bx *= FIELD_A
        by *= FIELD_A
        bz = dn * hs
        norm = math.sqrt(bx * bx + by * by + bz * bz)
        if norm > 0.0:
            grad[n, 0] = (hs * bx - FIELD_A * (sxx * bx + sxy * by + dn * sx * bz)) / norm
            grad[n, 1] = (hs * by - FIELD_A * (sxy * bx + syy * by + dn * sy * bz)) / norm
        else:
            grad[n, 0] = 0.0
            grad[n, 1] = 0.0


@njit(cache=True, error_model="numpy")
def compact_gains(currents: np.ndarray, coils: np.ndarray, gain: np.ndarray, coils_t: np.ndarray,
                  active_gain: np.ndarray) -> int:
    """Field gains f(i) of every coil into ``gain`` (M,), and the powered coils (f != 0) first: their centres
    into ``coils_t`` (2, M) m and their gains into ``active_gain`` (M,). Returns how many are powered."""
    k = 0
    for m in range(currents.shape[0]):
        g = _gain(currents[m])
        gain[m] = g
        if g != 0.0:
            coils_t[0, k] = coils[m, 0]
            coils_t[1, k] = coils[m, 1]
            active_gain[k] = g
            k += 1
    return k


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
    ``ratio`` = 2 dt / (dt_prev + dt) rescales its difference where the two sub-steps differ (1: equal).
    Lengths are sqrt(x^2 + y^2), as on the numpy path (libm's hypot, which guards against overflow and underflow
    no speed or force here comes near, took 40 % of this kernel's time)."""
    for i in range(v.shape[0]):
        im, iinert, rolling, casing, eddy = body[i, 0], body[i, 1], body[i, 2], body[i, 3], body[i, 4]
        vx, vy = v[i, 0], v[i, 1]
        ax, ay = force[i, 0] * im, force[i, 1] * im
        speed = math.sqrt(vx * vx + vy * vy)
        moving = speed > 0.0
        hx = vx + ax * (0.5 * dt)
        hy = vy + ay * (0.5 * dt)
        hs = math.sqrt(hx * hx + hy * hy)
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
        weak = math.sqrt(ax * ax + ay * ay) <= resist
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
        _carry(i, velocities, angular, v_end, w_end, v_avg, w_avg, v, w)


@njit(cache=True, inline="always")
def _carry(i: int, velocities: np.ndarray, angular: np.ndarray, v_end: np.ndarray, w_end: np.ndarray,
           v_avg: np.ndarray, w_avg: np.ndarray, v: np.ndarray, w: np.ndarray) -> None:
    """Body i's carried end velocities v = v_end + (pymunk's velocity - v_avg), likewise w (m/s, rad/s)."""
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



# --- the fused sub-step of the rigid engine -------------------------------------------------------
# Rows of the engine's state arrays: ``vec`` (VEC_ROWS, n, 2) and ``sca`` (SCA_ROWS, n), one row per quantity.
V_POS, V_VEL, V_V, V_END, V_AVG, V_MID, V_GPREV = range(7)  # m; pymunk's m/s; carried, end, mean m/s; m; T/m
VEC_ROWS = 7
S_ANG, S_OMEGA, S_W, S_WEND, S_WAVG, S_MIDANG = range(6)  # rad; pymunk's rad/s; carried, end, mean rad/s; rad
SCA_ROWS = 6
# Columns of a magnetic ball's table ``balls`` (B, 4): c (N m^5), d (m), body-frame offset x, y (m).
B_C, B_D, B_OX, B_OY = range(4)
# Rows of the bodies' table ``bodies`` (2, n) of the coil drive: weight m g (N), 1.0 for a free ball.
D_WEIGHT, D_FREE = range(2)


@njit(cache=True, error_model="numpy")
def gather_rows(rec: np.ndarray, stride: int, rows: np.ndarray, cols: np.ndarray, vec: np.ndarray,
                sca: np.ndarray) -> None:
    """:func:`gather_state` on the engine's state arrays: pose and velocities read back from pymunk's flat
    record, the carried end velocities v = v_end + (pymunk's velocity - v_avg)."""
    gather_state(rec, stride, rows, cols, vec[V_END], sca[S_WEND], vec[V_AVG], sca[S_WAVG], vec[V_POS],
                 sca[S_ANG], vec[V_VEL], sca[S_OMEGA], vec[V_V], sca[S_W])


@njit(cache=True, error_model="numpy")
def read_bodies(ptrs: np.ndarray, offsets: np.ndarray, vec: np.ndarray, sca: np.ndarray) -> None:
    """:func:`gather_rows` from pymunk's bodies in place: body i's position, angle, velocity and angular
    velocity read at address ``ptrs[i]`` plus ``offsets`` (bytes: p, a, v, w of chipmunk's cpBody), the
    same doubles pymunk's batched getter copies, then the carried end velocities."""
    pos, ang, vel, omg = vec[V_POS], sca[S_ANG], vec[V_VEL], sca[S_OMEGA]
    op, oa, ov, ow = offsets[0], offsets[1], offsets[2], offsets[3]
    for i in range(ptrs.shape[0]):
        b = ptrs[i]
        pos[i, 0] = _load_f64(b + op)
        pos[i, 1] = _load_f64(b + op + 8)
        ang[i] = _load_f64(b + oa)
        vel[i, 0] = _load_f64(b + ov)
        vel[i, 1] = _load_f64(b + ov + 8)
        omg[i] = _load_f64(b + ow)
        _carry(i, vel, omg, vec[V_END], sca[S_WEND], vec[V_AVG], sca[S_WAVG], vec[V_V], sca[S_W])


@njit(cache=True, error_model="numpy")
def write_bodies(ptrs: np.ndarray, offsets: np.ndarray, v_avg: np.ndarray, w_avg: np.ndarray) -> None:
    """The mean velocities (m/s) and angular velocities (rad/s) into pymunk's bodies in place (what pymunk's
    batched setter does through cpBodySetVelocity and cpBodySetAngularVelocity, whose only other effect, waking
    the body, does nothing in a space that never sleeps)."""
    ov, ow = offsets[2], offsets[3]
    for i in range(ptrs.shape[0]):
        b = ptrs[i]
        _store_f64(b + ov, v_avg[i, 0])
        _store_f64(b + ov + 8, v_avg[i, 1])
        _store_f64(b + ow, w_avg[i])


@njit(cache=True, error_model="numpy")
def coil_bodies(pos: np.ndarray, ang: np.ndarray, all_balls: bool, with_field: bool, coils_t: np.ndarray,
                gain: np.ndarray, m_active: int, balls: np.ndarray, owner: np.ndarray, bodies: np.ndarray,
                mvec: np.ndarray, msca: np.ndarray, force: np.ndarray, torque: np.ndarray, normal: np.ndarray,
                grad: np.ndarray) -> None:
    """CoilActuation.drive of bodies at pose (``pos`` (n, 2) m, ``ang`` (n,) rad) into force (n, 2) N,
    torque (n,) N m, normal (n,) N and grad|B| (n, 2) T/m: the magnetic balls' positions, :func:`coil_drive`
    on them, summed onto the owners with the torque of the offsets; a carried ball's normal force and field
    are the casing's (model.md 4: zero here). ``mvec`` (3, B, 2) and ``msca`` (2, B) are scratch (the balls'
    positions, forces and grad|B|; F_z and normal force). A world of free balls is one ball per body at the
    body's centre (no offsets, no torque); ``torque`` is then untouched, as ``grad`` without the field."""
    c, d = balls[:, B_C], balls[:, B_D]
    weight = bodies[D_WEIGHT]
    if all_balls:
        coil_drive(pos, coils_t, gain, m_active, c, d, weight, with_field, force, msca[0], normal, grad)
        return
    mag, bforce, bgrad = mvec[0], mvec[1], mvec[2]
    bfz = msca[0]
    nb = balls.shape[0]
    for b in range(nb):
        i = owner[b]
        cs, sn = math.cos(ang[i]), math.sin(ang[i])
        ox, oy = balls[b, B_OX], balls[b, B_OY]
        mag[b, 0] = pos[i, 0] + (cs * ox - sn * oy)
        mag[b, 1] = pos[i, 1] + (sn * ox + cs * oy)
    coil_drive(mag, coils_t, gain, m_active, c, d, msca[1], with_field, bforce, bfz, msca[1], bgrad)
    for i in range(force.shape[0]):
        force[i, 0] = force[i, 1] = torque[i] = normal[i] = grad[i, 0] = grad[i, 1] = 0.0
    for b in range(nb):
        i = owner[b]
        cs, sn = math.cos(ang[i]), math.sin(ang[i])
        ox, oy = balls[b, B_OX], balls[b, B_OY]
        ax, ay = cs * ox - sn * oy, sn * ox + cs * oy
        fx, fy = bforce[b, 0], bforce[b, 1]
        force[i, 0] += fx
        force[i, 1] += fy
        torque[i] += ax * fy - ay * fx
        normal[i] += bfz[b]
        if with_field:
            grad[i, 0] += bgrad[b, 0]
            grad[i, 1] += bgrad[b, 1]
    for i in range(force.shape[0]):
        free = bodies[D_FREE, i] != 0.0
        normal[i] = weight[i] + (abs(normal[i]) if free else 0.0)
        if not free:
            grad[i, 0] = grad[i, 1] = 0.0


@njit(cache=True, error_model="numpy")
def substep(gather: bool, rec: np.ndarray, stride: int, rows: np.ndarray, cols: np.ndarray, vec: np.ndarray,
            sca: np.ndarray, moves: bool, use_prev: bool, all_balls: bool, with_eddy: bool, dt: float,
            coils_t: np.ndarray, gain: np.ndarray, m_active: int, balls: np.ndarray, owner: np.ndarray,
            bodies: np.ndarray, mvec: np.ndarray, msca: np.ndarray, force: np.ndarray, torque: np.ndarray,
            normal: np.ndarray, grad: np.ndarray, body: np.ndarray, motion: np.ndarray, vcol: int,
            wcol: int) -> None:
    """One sub-step of RigidEngine's fixed scheme up to pymunk: (``gather``) the state pymunk left in ``rec``
    (:func:`gather_rows`); (``moves``, coils mode) the drive at the predicted midpoint x + v dt/2 by
    :func:`coil_bodies` into force, torque, normal, grad (else those hold the drive: forces mode); the
    end and mean velocities (:func:`advance`, with grad|B| of the previous sub-step where ``use_prev``);
    grad|B| kept for the next sub-step; the mean velocities into pymunk's ``motion`` record."""
    if gather:
        gather_rows(rec, stride, rows, cols, vec, sca)
    if moves:
        midpoint(vec[V_POS], sca[S_ANG], vec[V_V], sca[S_W], 0.5 * dt, vec[V_MID], sca[S_MIDANG])
        coil_bodies(vec[V_MID], sca[S_ANG] if all_balls else sca[S_MIDANG], all_balls, with_eddy, coils_t, gain,
                    m_active, balls, owner, bodies, mvec, msca, force, torque, normal, grad)
    advance(vec[V_V], sca[S_W], force, torque, normal, grad, vec[V_GPREV], use_prev, 1.0, dt, body, with_eddy,
            vec[V_END], sca[S_WEND], vec[V_AVG], sca[S_WAVG])
    if moves:
        gp = vec[V_GPREV]
        for i in range(gp.shape[0]):
            gp[i, 0] = grad[i, 0]
            gp[i, 1] = grad[i, 1]
    scatter_motion(motion, rows, vcol, wcol, vec[V_AVG], sca[S_WAVG])


@njit(cache=True, error_model="numpy")
def substeps(n: int, space_step: int, each_body: int, space: int, get_fn: int, read_rec: int, set_fn: int,
             write_rec: int,
             read_fnum: np.ndarray, read_inum: np.ndarray, out_num: np.ndarray, out_count: int, rec: np.ndarray,
             stride: int,
             rows: np.ndarray, cols: np.ndarray, vec: np.ndarray, sca: np.ndarray, moves: bool, use_prev: bool,
             all_balls: bool, with_eddy: bool, dt: float, coils_t: np.ndarray, gain: np.ndarray, m_active: int,
             balls: np.ndarray, owner: np.ndarray, bodies: np.ndarray, mvec: np.ndarray, msca: np.ndarray,
             force: np.ndarray, torque: np.ndarray, normal: np.ndarray, grad: np.ndarray, body: np.ndarray,
             motion: np.ndarray, vcol: int, wcol: int, direct: bool, ptrs: np.ndarray, offsets: np.ndarray
             ) -> None:
    """``n`` sub-steps of RigidEngine's fixed scheme in one call: each is :func:`substep` and then pymunk's own
    exchange and step through its C functions (what ``_BatchIO.advance`` does from Python): the mean velocities
    into the bodies (``cpSpaceEachBody`` with pymunk's batched setter on ``write_rec``), ``cpSpaceStep``, the
    state back into ``rec`` (the batched getter on ``read_rec``). ``direct``: the exchange in place instead
    (:func:`write_bodies` before the step, :func:`read_bodies` at the next sub-step's start; the bodies at
    ``ptrs``, their fields at ``offsets``): the same doubles in and out, and ``rec`` is left as it was.

    ``space_step`` and ``each_body`` are the addresses of ``cpSpaceStep`` and ``cpSpaceEachBody``; ``space``,
    ``get_fn``, ``set_fn``, ``read_rec`` and ``write_rec`` are addresses too (integers).
    ``read_fnum`` and ``read_inum`` view the ``num`` fields of the read buffer's float and int arrays (reset to 0
    before a read), ``out_num`` that of the motion buffer (0 while pymunk reads it, then ``out_count`` again)."""
    for s in range(n):
        if direct and s > 0:
            read_bodies(ptrs, offsets, vec, sca)
        substep(s > 0 and not direct, rec, stride, rows, cols, vec, sca, moves, use_prev or (moves and s > 0),
                all_balls, with_eddy, dt, coils_t, gain, m_active, balls, owner, bodies, mvec, msca, force, torque,
                normal, grad, body, motion, vcol, wcol)
        if direct:
            write_bodies(ptrs, offsets, vec[V_AVG], sca[S_WAVG])
            _space_step(space_step, space, dt)
            continue
        out_num[0] = 0
        _each_body(each_body, space, set_fn, write_rec)
        out_num[0] = out_count
        _space_step(space_step, space, dt)
        read_fnum[0] = 0
        read_inum[0] = 0
        _each_body(each_body, space, get_fn, read_rec)


@njit(cache=True, error_model="numpy")
def engine_step(moves: bool, duration: float, base: int, max_travel: float, cap: int, inv_mass: np.ndarray,
                has_prev: bool, gain: np.ndarray, gain_prev: np.ndarray, dt_prev: float, positions: np.ndarray,
                angles: np.ndarray, velocities: np.ndarray, angular: np.ndarray, g_prev: np.ndarray,
                start_force: np.ndarray, start_torque: np.ndarray, start_normal: np.ndarray, start_grad: np.ndarray,
                space_step: int, each_body: int, space: int, get_fn: int, read_rec: int, set_fn: int,
                write_rec: int, read_fnum: np.ndarray, read_inum: np.ndarray, out_num: np.ndarray, out_count: int,
                rec: np.ndarray, stride: int, rows: np.ndarray, cols: np.ndarray, vec: np.ndarray, sca: np.ndarray,
                all_balls: bool, with_eddy: bool, coils_t: np.ndarray, active_gain: np.ndarray, m_active: int,
                balls: np.ndarray, owner: np.ndarray, bodies: np.ndarray, mvec: np.ndarray, msca: np.ndarray,
                force: np.ndarray, torque: np.ndarray, normal: np.ndarray, grad: np.ndarray, body: np.ndarray,
                motion: np.ndarray, vcol: int, wcol: int, direct: bool, ptrs: np.ndarray, offsets: np.ndarray
                ) -> int:
    """One control step of ``duration`` s of RigidEngine on the compiled path, in one call (what
    ``RigidEngine.step`` does with one-call sub-steps, the same arithmetic and pymunk calls in the same order).
    Coils mode (``moves``): the coil force at the start (:func:`coil_bodies` without the field, into
    ``start_*``) sets the sub-step count (:func:`substep_count`), and grad|B| of the last sub-step (``g_prev``,
    T/m) carries over where ``has_prev``, the gains ``gain`` equal ``gain_prev`` and the last step's sub-step
    ``dt_prev`` (s) is this one's; forces mode: ``force``, ``torque``, ``normal``, ``grad`` hold the drive
    (the requested forces set the count; ``start_*``, the gains and ``g_prev`` are not read). Then the state
    loaded (:func:`load_state`), :func:`substeps`, the state pymunk left read back (:func:`gather_rows`; with
    ``direct`` from the bodies in place, :func:`read_bodies`). Returns the number of sub-steps; the new state is
    in ``vec``, ``sca``."""
    if moves:
        coil_bodies(positions, angles, all_balls, False, coils_t, active_gain, m_active, balls, owner, bodies,
                    mvec, msca, start_force, start_torque, start_normal, start_grad)
        first = start_force
    else:
        first = force
    n = substep_count(velocities, first, inv_mass, duration, base, max_travel, cap)
    dt = duration / n
    use_prev = moves and has_prev and same_values(gain_prev, gain) and dt_prev == dt
    load_state(positions, angles, velocities, angular, g_prev, use_prev, vec, sca)
    substeps(n, space_step, each_body, space, get_fn, read_rec, set_fn, write_rec, read_fnum, read_inum, out_num,
             out_count, rec, stride, rows, cols, vec, sca, moves, use_prev, all_balls, with_eddy, dt, coils_t,
             active_gain, m_active, balls, owner, bodies, mvec, msca, force, torque, normal, grad, body, motion,
             vcol, wcol, direct, ptrs, offsets)
    if direct:
        read_bodies(ptrs, offsets, vec, sca)
    else:
        gather_rows(rec, stride, rows, cols, vec, sca)
    return n


@njit(cache=True, error_model="numpy")
def force_drive(forces: np.ndarray, free: np.ndarray, c: np.ndarray, d: np.ndarray, weight: np.ndarray,
                distance: float, normal: np.ndarray, grad: np.ndarray) -> None:
    """ForceActuation.drive's normal force (n,) N and grad|B| (n, 2) T/m of requested ``forces`` (n, 2) N
    from the virtual coil at ``distance`` l (m): F_z = (d / l) |F|, f^2 = |F| s^3 / (|c| l),
    grad|B| = 2 a f l / s^2 along F, s = l^2 + d^2; polygons (``free`` 0) only their weight."""
    for i in range(forces.shape[0]):
        fx, fy = forces[i, 0], forces[i, 1]
        mag = math.hypot(fx, fy)
        if free[i] == 0.0:
            normal[i] = weight[i]
            grad[i, 0] = grad[i, 1] = 0.0
            continue
        di = d[i]
        s = distance * distance + di * di
        f = math.sqrt(mag * s * s * s / (c[i] * distance))
        g = 2.0 * FIELD_A * f * distance / (s * s)
        scale = g / mag if mag > 0.0 else 0.0
        normal[i] = weight[i] + (di / distance) * mag
        grad[i, 0] = fx * scale
        grad[i, 1] = fy * scale


@njit(cache=True, error_model="numpy")
def load_state(positions: np.ndarray, angles: np.ndarray, velocities: np.ndarray, angular: np.ndarray,
               g_prev: np.ndarray, use_prev: bool, vec: np.ndarray, sca: np.ndarray) -> None:
    """The engine's state (m, rad, m/s, rad/s) and, where ``use_prev``, grad|B| of the last sub-step (T/m)
    into the fused sub-step's arrays."""
    for i in range(positions.shape[0]):
        vec[V_POS, i, 0] = positions[i, 0]
        vec[V_POS, i, 1] = positions[i, 1]
        vec[V_V, i, 0] = velocities[i, 0]
        vec[V_V, i, 1] = velocities[i, 1]
        sca[S_ANG, i] = angles[i]
        sca[S_W, i] = angular[i]
        if use_prev:
            vec[V_GPREV, i, 0] = g_prev[i, 0]
            vec[V_GPREV, i, 1] = g_prev[i, 1]


@njit(cache=True, error_model="numpy")
def same_values(a: np.ndarray, b: np.ndarray) -> bool:
    """``np.array_equal`` of two 1-d arrays (NaN equal to nothing, -0.0 equal to 0.0)."""
    if a.shape[0] != b.shape[0]:
        return False
    for i in range(a.shape[0]):
        if a[i] != b[i]:
            return False
    return True


@njit(cache=True, error_model="numpy")
def kinematic_move(positions: np.ndarray, force: np.ndarray, stiffness: np.ndarray, limited: bool, gain: float,
                   low: np.ndarray, high: np.ndarray, duration: float, new: np.ndarray,
                   velocity: np.ndarray) -> None:
    """KinematicEngine's step: displacement gain F (m/N times N), divided by max(1, gain k) where
    ``limited`` (k the stiffness, N/m), the new positions clipped to [low, high] (m) and the velocity
    (new - old) / duration (m/s)."""
    for i in range(positions.shape[0]):
        scale = gain / max(1.0, gain * stiffness[i]) if limited else gain
        for j in range(2):
            p = positions[i, j]
            q = min(max(p + scale * force[i, j], low[i, j]), high[i, j])
            new[i, j] = q
            velocity[i, j] = (q - p) / duration


@njit(cache=True, error_model="numpy")
def saturate(action: np.ndarray, low: np.ndarray, high: np.ndarray) -> bool:
    """``action`` (1-d, a current in A or a force in N each) clipped in place to [low, high]; False, with
    ``action`` partly clipped, where an element is NaN or infinite (the caller then reports it)."""
    for i in range(action.shape[0]):
        x = action[i]
        if not math.isfinite(x):
            return False
        # np.minimum(np.maximum(x, low), high), ties included: each returns its second argument unless the
        # first is strictly beyond it (so -0.0 against a bound of 0.0 becomes 0.0)
        x = x if x > low[i] else low[i]
        action[i] = x if x < high[i] else high[i]
    return True


@njit(cache=True, error_model="numpy")
def goal_progress(positions: np.ndarray, velocities: np.ndarray, goals: np.ndarray, tolerance: float,
                  speed_tolerance: float, distances: np.ndarray, done: np.ndarray) -> tuple[float, int]:
    """The position task's per-step test (``rewards.position.goal_distances`` and ``balls_done``): each ball's
    distance to its goal (m) into ``distances`` and, into ``done``, whether it is under ``tolerance`` m with a
    speed under ``speed_tolerance`` m/s. Returns the distances' sum (m; added in turn from the first, as
    ``rewards.total`` adds a small array) and the number of done balls."""
    total = 0.0
    count = 0
    for i in range(positions.shape[0]):
        d = math.hypot(positions[i, 0] - goals[i, 0], positions[i, 1] - goals[i, 1])
        distances[i] = d
        total += d
        ok = d < tolerance and math.hypot(velocities[i, 0], velocities[i, 1]) < speed_tolerance
        done[i] = ok
        count += ok
    return total, count


@njit(cache=True, error_model="numpy")
def measured_frame(positions: np.ndarray, noise: np.ndarray, noisy: bool, upper: np.ndarray, velocities: np.ndarray,
                   with_velocities: bool, columns: np.ndarray, out: np.ndarray) -> None:
    """``MagManEnv._measure``'s frame of objects all present, as one (n, c) block in ``out``: the positions plus
    ``noise`` (where ``noisy``) clipped to [0, upper] (m; ``sensing.noisy_positions``), then the velocities
    (m/s, where ``with_velocities``), then the task's ``columns``. The clip is numpy's: ``np.maximum`` and
    ``np.minimum`` keep their first argument on a tie or a NaN."""
    k = 4 if with_velocities else 2
    for i in range(positions.shape[0]):
        for j in range(2):
            x = positions[i, j] + noise[i, j] if noisy else positions[i, j]
            x = x if (x >= 0.0 or math.isnan(x)) else 0.0
            h = upper[i, j]
            out[i, j] = x if (x <= h or math.isnan(x)) else h
            if with_velocities:
                out[i, 2 + j] = velocities[i, j]
        for j in range(columns.shape[1]):
            out[i, k + j] = columns[i, j]


# --- many worlds in one call (the batched rigid engine, magman_env.engines.batched) ---------------------
# Here, not in a module of their own: numba's on-disk cache of a function is keyed to its own file only, and
# these compile the kernels above into themselves, so they must be invalidated whenever those change.
@njit(cache=True, error_model="numpy")
def substep_count(velocities: np.ndarray, force: np.ndarray, inv_mass: np.ndarray, duration: float, base: int,
                  max_travel: float, cap: int) -> int:
    """RigidEngine.substeps_for: ``base`` sub-steps (``duration`` s over the nominal dt) raised so no body
    travels more than ``max_travel`` m in one (at |v| + |F| / m ``duration``, :func:`fastest_reach`; m/s, N,
    1/kg), at most ``cap`` times as many. ``math.ceil`` of the ratio only below ``cap``: the same count as
    ``base * min(ceil(ratio), cap)`` wherever that is finite, and ``cap`` (not an overflow) for an infinite
    speed."""
    travel = fastest_reach(velocities, force, inv_mass, duration) * duration / base
    if not travel > max_travel:
        return base
    ratio = travel / max_travel
    return base * (cap if ratio >= cap else int(math.ceil(ratio)))


@njit(cache=True, error_model="numpy")
def saturate_rows(actions: np.ndarray, low: np.ndarray, high: np.ndarray) -> int:
    """Every row of ``actions`` (B, A) clipped in place to [low, high] (:func:`saturate`); the first row
    holding NaN or inf (then left partly clipped), or -1 when there is none."""
    for k in range(actions.shape[0]):
        if not saturate(actions[k], low, high):
            return k
    return -1


@njit(cache=True, error_model="numpy")
def control_step(sel: np.ndarray, actions: np.ndarray, moves: bool, duration: float, base: int, max_travel: float,
                 cap: int, inv_mass: np.ndarray, coils: np.ndarray, gain: np.ndarray, gain_prev: np.ndarray,
                 coils_t: np.ndarray, active_gain: np.ndarray, m_active: np.ndarray, balls: np.ndarray,
                 owner: np.ndarray, bodies: np.ndarray, mvec: np.ndarray, msca: np.ndarray, start_force: np.ndarray,
                 start_torque: np.ndarray, start_normal: np.ndarray, start_grad: np.ndarray, free: np.ndarray,
                 c: np.ndarray, d: np.ndarray, weight: np.ndarray, distance: float, prev_valid: np.ndarray,
                 dt_prev: np.ndarray, n_sub: np.ndarray, dt_out: np.ndarray, time: np.ndarray, space_step: int,
                 each_body: int, spaces: np.ndarray, get_fn: int, read_recs: np.ndarray,
                 read_fnum: np.ndarray, read_inum: np.ndarray, set_fn: int, write_recs: np.ndarray,
                 out_num: np.ndarray, out_count: int, state: np.ndarray, stride: int, rows: np.ndarray,
                 cols: np.ndarray, vec: np.ndarray, sca: np.ndarray, all_balls: bool, with_eddy: bool,
                 force: np.ndarray, torque: np.ndarray, normal: np.ndarray, grad: np.ndarray, body: np.ndarray,
                 motion: np.ndarray, vcol: int, wcol: int, direct: bool, ptrs: np.ndarray, offsets: np.ndarray
                 ) -> None:
    """One control step of ``duration`` s of every world named in ``sel`` (indices into the leading axis of
    every per-world array) under its saturated ``actions`` (B, A): what RigidEngine.step does on the compiled
    path with one-call sub-steps, on that world's slices, so world k does exactly its single engine's
    arithmetic and pymunk calls.

    Coils mode (``moves``): the gains of the currents (:func:`compact_gains` into ``gain``, ``coils_t``,
    ``active_gain``, ``m_active``); forces mode: the requested forces (actions as (n, 2) N) into ``force`` and
    their drive (:func:`force_drive`) into ``normal``, ``grad``. Then the single engine's :func:`engine_step` on
    world k's slices: in coils mode the coil force at the start (into ``start_*``), the sub-step count (into
    ``n_sub``, their length into ``dt_out``), grad|B| of the last sub-step carried over where the gains equal
    ``gain_prev`` (valid where ``prev_valid``) and ``dt_prev`` is the same; the sub-steps are
    :func:`substeps` on world k's space ``spaces[k]``, records ``read_recs[k]``, ``write_recs[k]`` and ``num``
    fields ``read_fnum[k]``, ``read_inum[k]``, ``out_num[k]`` (``out_count`` the motion record's floats);
    addresses are integers (``direct``: the exchange in place, world k's bodies at ``ptrs[k]``, see
    :func:`substeps`). At the end the state pymunk left (:func:`gather_rows`), the gains and dt grad|B|
    was taken with, and ``time`` (B,) s advanced.

    Per-world arrays: ``vec`` (B, VEC_ROWS, n, 2) and ``sca`` (B, SCA_ROWS, n), ``state`` (B, capacity)
    pymunk's state records, ``motion`` (B, rows, stride) the velocities pymunk reads, ``force``/``grad`` (B, n,
    2) N, T/m, ``torque``/``normal`` (B, n) N m, N, coil tables (B, 2, M) m and (B, M). Nothing allocates."""
    n_bodies = force.shape[1]
    for k in sel:
        if moves:
            m_active[k] = compact_gains(actions[k], coils, gain[k], coils_t[k], active_gain[k])
        else:
            fk = force[k]
            for i in range(n_bodies):
                fk[i, 0] = actions[k, 2 * i]
                fk[i, 1] = actions[k, 2 * i + 1]
            force_drive(fk, free, c, d, weight, distance, normal[k], grad[k])
        # the single engine's step on world k's slices (its state loaded from where it already is)
        n = engine_step(moves, duration, base, max_travel, cap, inv_mass, prev_valid[k], gain[k], gain_prev[k],
                        dt_prev[k], vec[k, V_POS], sca[k, S_ANG], vec[k, V_V], sca[k, S_W], vec[k, V_GPREV],
                        start_force[k], start_torque[k], start_normal[k], start_grad[k], space_step, each_body,
                        spaces[k], get_fn, read_recs[k], set_fn, write_recs[k], read_fnum[k:k + 1],
                        read_inum[k:k + 1], out_num[k:k + 1], out_count, state[k], stride, rows[k], cols, vec[k],
                        sca[k], all_balls, with_eddy, coils_t[k], active_gain[k], m_active[k], balls, owner,
                        bodies, mvec, msca, force[k], torque[k], normal[k], grad[k], body, motion[k], vcol, wcol,
                        direct, ptrs[k], offsets)
        dt = duration / n
        n_sub[k] = n
        dt_out[k] = dt
        if moves:
            gain_prev[k, :] = gain[k, :]
            prev_valid[k] = True
            dt_prev[k] = dt
        time[k] += duration
