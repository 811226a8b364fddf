"""Numba kernels of the batched rigid engine (:mod:`magman_env.engines.batched`): B worlds of the same bodies,
a whole control step of all of them in one compiled call.

:func:`control_step` loops over the worlds named in ``sel`` (indices into the leading axis of every per-world
array) and runs, for each, what a single :class:`~magman_env.engines.rigid.RigidEngine` runs for one control
step on the compiled path, calling the single engine's own kernels (:mod:`magman_env.physics.compiled`) on that
world's slices: the coil gains and the force at the start of the step (coils mode) or the virtual coil's drive
(forces mode), the sub-step count, then per sub-step :func:`compiled.substep` and pymunk's exchange and step
through its C functions, called by address (as :func:`compiled.substeps` does), and the state read back at the
end. So world k does exactly the arithmetic, and makes exactly the pymunk calls, of its single engine.

Per-world arrays: ``vec`` (B, VEC_ROWS, n, 2) and ``sca`` (B, SCA_ROWS, n) (the rows of ``compiled``), ``state``
(B, capacity) pymunk's state records, ``motion`` (B, rows, stride) the velocities pymunk reads, ``force``/``grad``
(B, n, 2) N, T/m, ``torque``/``normal`` (B, n) N m, N, coil tables (B, 2, M) m and (B, M). Nothing allocates.
Units are SI throughout (m, s, N, T, A).

numba's on-disk cache of a function is keyed to its own file only, and these kernels compile ``compiled``'s into
themselves: :func:`drop_stale_cache` (run at import) removes this module's cache files when ``compiled.py`` is
newer than them, so a change there is never run against an old copy here.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from numba import njit

from magman_env.physics import compiled
from magman_env.physics.compiled import (
    S_ANG,
    V_POS,
    V_V,
    coil_bodies,
    compact_gains,
    fastest_reach,
    force_drive,
    gather_rows,
    same_values,
    saturate,
    substep,
)


def drop_stale_cache(folder: Path | None = None) -> None:
    """Remove this module's numba cache files (``compiled_batch.*.nbi|nbc`` in ``folder``, by default where numba
    keeps them: ``__pycache__`` or under ``NUMBA_CACHE_DIR``) that are older than ``compiled.py``: they hold
    machine code compiled from an earlier version of its kernels."""
    here, source = Path(__file__), Path(compiled.__file__)
    if folder is None:
        folder = Path(getattr(getattr(control_step, "_cache", None), "_cache_path", here.parent / "__pycache__"))
    try:
        changed = source.stat().st_mtime
    except OSError:
        return
    for path in folder.glob(f"{here.stem}.*.nb[ic]"):
        try:
            if path.stat().st_mtime < changed:
                path.unlink()
        except OSError:  # another process removed it first
            pass


@njit(cache=True, error_model="numpy")
def saturate_rows(actions: np.ndarray, low: np.ndarray, high: np.ndarray) -> int:
    """Every row of ``actions`` (B, A) clipped in place to [low, high] (:func:`compiled.saturate`); the first
    row holding NaN or inf (then left partly clipped), or -1 when there is none."""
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
                 dt_prev: np.ndarray, n_sub: np.ndarray, dt_out: np.ndarray, time: np.ndarray, space_step,  # noqa: ANN001
                 each_body, spaces: np.ndarray, get_fn: int, read_recs: np.ndarray,  # noqa: ANN001
                 read_num: np.ndarray, set_fn: int, write_recs: np.ndarray, write_num: np.ndarray, state: np.ndarray,
                 stride: int, rows: np.ndarray, cols: np.ndarray, vec: np.ndarray, sca: np.ndarray, all_balls: bool,
                 with_eddy: bool, force: np.ndarray, torque: np.ndarray, normal: np.ndarray, grad: np.ndarray,
                 body: np.ndarray, motion: np.ndarray, vcol: int, wcol: int) -> None:
    """One control step of ``duration`` s of every selected world under its saturated ``actions`` (B, A):
    RigidEngine.step on the compiled path (see the module doc).

    Coils mode (``moves``): the gains of the currents (:func:`compiled.compact_gains` into ``gain``,
    ``coils_t``, ``active_gain``, ``m_active``) and the coil force at the start of the step
    (:func:`compiled.coil_bodies` without the field into ``start_*``); forces mode: the requested forces
    (actions as (n, 2) N) into ``force`` and their drive (:func:`compiled.force_drive`) into ``normal``,
    ``grad``. Then the sub-step count ``n_sub`` (``base`` raised so no body travels more than ``max_travel`` m in
    one, at most ``cap`` times) and length ``dt_out``; grad|B| of the last sub-step carries over where the gains
    equal ``gain_prev`` (valid where ``prev_valid``) and ``dt_prev`` is the same. Each sub-step is
    :func:`compiled.substep` and then pymunk's exchange: ``each_body`` (``cpSpaceEachBody``) with the setter
    ``set_fn`` on ``write_recs[k]`` (its float array's ``num`` field ``write_num[k]`` set to 0 first),
    ``space_step`` (``cpSpaceStep``) on ``spaces[k]``, ``each_body`` with the getter ``get_fn`` on
    ``read_recs[k]`` (``read_num[k]`` set to 0 first); addresses are integers. At the end the state pymunk left
    (:func:`compiled.gather_rows`), the gains and dt grad|B| was taken with, and ``time`` (B,) advanced."""
    n_bodies = force.shape[1]
    for k in sel:
        if moves:
            m_active[k] = compact_gains(actions[k], coils, gain[k], coils_t[k], active_gain[k])
            coil_bodies(vec[k, V_POS], sca[k, S_ANG], all_balls, False, coils_t[k], active_gain[k], m_active[k],
                        balls, owner, bodies, mvec, msca, start_force[k], start_torque[k], start_normal[k],
                        start_grad[k])
            first = start_force[k]
        else:
            fk = force[k]
            for i in range(n_bodies):
                fk[i, 0] = actions[k, 2 * i]
                fk[i, 1] = actions[k, 2 * i + 1]
            force_drive(fk, free, c, d, weight, distance, normal[k], grad[k])
            first = fk
        # RigidEngine.substeps_for
        fastest = fastest_reach(vec[k, V_V], first, inv_mass, duration)
        travel = fastest * duration / base
        extra = int(math.ceil(travel / max_travel)) if travel > max_travel else 1
        n = base * min(extra, cap)
        dt = duration / n
        n_sub[k] = n
        dt_out[k] = dt
        use_prev = moves and prev_valid[k] and same_values(gain_prev[k], gain[k]) and dt_prev[k] == dt
        space, read_rec, write_rec = spaces[k], read_recs[k], write_recs[k]
        rec, rk, vk, sk, mk = state[k], rows[k], vec[k], sca[k], motion[k]
        for s in range(n):
            substep(s > 0, rec, stride, rk, cols, vk, sk, moves, use_prev or (moves and s > 0), all_balls,
                    with_eddy, dt, coils_t[k], active_gain[k], m_active[k], balls, owner, bodies, mvec, msca,
                    force[k], torque[k], normal[k], grad[k], body, mk, vcol, wcol)
            write_num[k] = 0
            each_body(space, set_fn, write_rec)
            space_step(space, dt)
            read_num[k] = 0
            each_body(space, get_fn, read_rec)
        gather_rows(rec, stride, rk, cols, vk, sk)
        if moves:
            gain_prev[k, :] = gain[k, :]
            prev_valid[k] = True
            dt_prev[k] = dt
        time[k] += duration


drop_stale_cache()  # before the first call loads the cache

__all__ = ["control_step", "drop_stale_cache", "saturate_rows"]
