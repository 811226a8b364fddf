"""B worlds of the same bodies advanced together (issue 30: many worlds in one call).

Each world keeps its OWN pymunk space, the one its single env's :class:`~magman_env.engines.rigid.RigidEngine`
built at reset (:meth:`BatchedRigidEngine.attach`), so world k follows exactly what that engine would do: the
same fixed scheme of exponential-midpoint sub-steps (rigid.py's module doc), the same compiled arithmetic and the
same pymunk calls. What is batched is everything around them: a whole control step of all B worlds is one
compiled call (:func:`magman_env.physics.compiled.control_step`: per world the coil gains and start force, the
sub-step count, then the single engine's one-call sub-steps, :func:`~magman_env.physics.compiled.substeps`, on
that world's slices: per sub-step the arithmetic up to pymunk over its n bodies, driven by its own currents, and
pymunk's exchange and ``cpSpaceStep`` on its own space through pymunk's C functions called by address, then the
state read back). pymunk reads the velocities from, and writes the state into, arrays this engine owns (one row
per world, batch arrays of its own pointing at them), so no copy goes between the kernels and pymunk, nothing is
allocated and nothing runs in Python per sub-step.

Supported: the fixed sub-step scheme (``substep_tolerance=None``) on the compiled kernels, coils mode with the
identified coil law (any ``physics_substeps``) and forces mode, balls and polygons. Anything else
(error control, custom force laws, ``MAGMAN_KERNELS=numpy``, a pymunk whose internals differ from 7.4's, no
dynamics) raises ``ValueError`` in one line at construction; :func:`batch_support` says which, without raising.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from magman_env.actuation import Actuation, CoilActuation, ForceActuation
from magman_env.engines.base import Engine
from magman_env.engines.rigid import _MOTION, _STATE, RigidEngine, address, pending, space_functions

#: Floats of room past a world's state record: pymunk grows (reallocates) a record array when a push comes
#: within two floats of its end, which must never happen to memory numpy owns.
RECORD_MARGIN = 8


def batch_support(engine: Engine, actuation: Actuation) -> str | None:
    """Why ``engine`` (a single env's, after a reset) cannot run batched, or None when it can."""
    if not isinstance(engine, RigidEngine):
        return "has no dynamics (simulate_dynamics=False), which is not batched"
    if engine.tolerance is not None:
        return "uses error-controlled sub-steps (substep_tolerance), which are not batched"
    if engine._kernels is None:
        return "runs the numpy kernels (MAGMAN_KERNELS=numpy); only the compiled path is batched"
    if engine._io is None:
        return "runs on a pymunk whose internals differ from 7.4's (no direct C calls)"
    if isinstance(actuation, CoilActuation) and not actuation.compiled:
        return "has a custom coil force law; only the identified law is batched"
    if not isinstance(actuation, CoilActuation | ForceActuation):
        return f"has an actuation of type {type(actuation).__name__}, which is not batched"
    return None


class BatchedRigidEngine:
    """``count`` worlds of the bodies of ``engine`` (a single env's RigidEngine after a reset; every world
    attached later must have the same bodies and settings), advanced one control step of ``duration`` s at a time.

    State per world (views into this engine's arrays, overwritten by the next step): :attr:`positions` (B, n, 2)
    m, :attr:`angles` (B, n) rad, :attr:`velocities` (B, n, 2) m/s, :attr:`angular_velocities` (B, n) rad/s,
    :attr:`time` (B,) s.
    """

    def __init__(self, engine: Engine, actuation: Actuation, count: int, duration: float) -> None:
        reason = batch_support(engine, actuation)
        if reason is not None:
            raise ValueError(f"BatchedRigidEngine: the engine {reason}")
        if not isinstance(count, int) or count < 1:
            raise ValueError(f"BatchedRigidEngine: count must be an integer >= 1, got {count!r}")
        assert isinstance(engine, RigidEngine)
        from magman_env.physics import kernels

        self._k = kernels.kernels()
        k = self._k
        B, n = count, engine.world.n
        self.count, self.n, self.duration = B, n, float(duration)
        self.coils_mode = isinstance(actuation, CoilActuation)
        self.all_balls, self.with_eddy = engine._all_balls, engine.with_eddy
        # the single engine's settings (RigidEngine.substeps_for, compiled.substep_count)
        self._base, self._cap = engine.substep_plan(duration)
        self._max_travel = float(engine.max_travel)
        self._inv_mass = np.ascontiguousarray(engine._inv_mass, dtype=np.float64)
        self._body = engine._body
        self._n_rows, self._stride, self._mstride = engine._n_rows, engine._stride, engine._mstride
        self._cols, self._vcol, self._wcol = engine._k_cols, engine._k_vcol, engine._k_wcol
        self._template = engine
        # state: the fused sub-step's rows (physics.compiled), one block per world
        self._vec = np.zeros((B, k.VEC_ROWS, n, 2))
        self._sca = np.zeros((B, k.SCA_ROWS, n))
        self._time = np.zeros(B)
        # pymunk's records: the state it writes (one row per world, with room to spare) and the velocities it reads
        self._count_floats = self._n_rows * self._stride
        self._state = np.zeros((B, self._count_floats + RECORD_MARGIN))
        self._motion = np.zeros((B, self._n_rows, self._mstride))
        self._motion_floats = self._n_rows * self._mstride
        self._rows = np.zeros((B, n), dtype=np.intp)
        # each world's bodies in place (the single engine's exchange, rigid.direct_access), where every world's
        # engine allows it
        self._ptrs = np.zeros((B, n), dtype=np.int64)
        self._direct = self._template._direct
        self._offsets = self._template._offsets
        # the drive of the sub-steps and of the step's start (force N, torque N m, normal N, grad|B| T/m)
        self._drive = (np.zeros((B, n, 2)), np.zeros((B, n)), np.zeros((B, n)), np.zeros((B, n, 2)))
        self._start = (np.zeros((B, n, 2)), np.zeros((B, n)), np.zeros((B, n)), np.zeros((B, n, 2)))
        # sub-step plan and the carried grad|B|'s validity (RigidEngine._g_prev, _gain_prev, _dt_prev)
        self._n_sub = np.zeros(B, dtype=np.intp)
        self._dt = np.zeros(B)
        self._dt_prev = np.zeros(B)
        self._prev_valid = np.zeros(B, dtype=bool)
        if self.coils_mode:
            assert isinstance(actuation, CoilActuation)
            m = len(actuation.coils)
            self._coils = np.ascontiguousarray(actuation.coils, dtype=np.float64)
            self._ball_table, self._owner = actuation._ball_table, actuation.world.owner
            self._body_table = actuation._body_table
            nb = len(self._ball_table)
            self._mvec, self._msca = np.zeros((3, nb, 2)), np.zeros((2, nb))
            self._free, self._c, self._d, self._weight = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
            self._distance = 0.0  # (forces mode's virtual coil: unused)
        else:
            assert isinstance(actuation, ForceActuation)
            m = 0
            self._coils = np.zeros((0, 2))
            self._ball_table, self._owner = np.zeros((0, 4)), np.zeros(0, dtype=np.intp)
            self._body_table = np.zeros((2, n))
            self._mvec, self._msca = np.zeros((3, 0, 2)), np.zeros((2, 0))
            self._free, self._c, self._d = actuation._free, actuation._c, actuation._d
            self._weight, self._distance = actuation._weight, float(actuation.distance)
        self._gain = np.zeros((B, m))  # f(i) of every coil (compared with the last step's)
        self._gain_prev = np.zeros((B, m))
        self._coils_t = np.zeros((B, 2, m))  # m, the powered coils first
        self._active_gain = np.zeros((B, m))
        self._m_active = np.zeros(B, dtype=np.intp)
        self._all = np.arange(B, dtype=np.intp)
        self._init_pymunk()

    # --- pymunk ------------------------------------------------------------------------------------
    def _init_pymunk(self) -> None:
        """Per world, built once (a world's space changes at every attach, these do not): pymunk's batch
        arrays (``pmFloatArray``: num, max, data) on its state row (read; pymunk appends from num = 0, never
        past the end) and on its motion row (write; pymunk reads from num = 0), their call records, and the
        addresses and ``num`` fields the compiled step needs; pymunk's C functions as the single engine's
        compiled sub-steps call them (:func:`magman_env.engines.rigid.space_functions`)."""
        from pymunk._chipmunk_cffi import ffi, lib

        self._ffi, self._lib = ffi, lib
        B = self.count
        if ffi.sizeof("int") != 4 or any(ffi.offsetof(t, "num") != 0 or ffi.sizeof(t) % 4
                                         for t in ("pmFloatArray", "pmIntArray")):
            raise ValueError("BatchedRigidEngine: pymunk's batch arrays are not laid out as in pymunk 7.4")
        self._arrays = ffi.new("pmFloatArray[]", 2 * B)  # read arrays, then write arrays
        self._ints = ffi.new("pmIntArray[]", 2 * B)  # stay empty: no field of ours is an integer
        self._recs = ffi.new("pmBatchedData[]", 2 * B)
        for k in range(B):
            for j, (fields, data, size) in enumerate(((_STATE, self._state[k], self._state.shape[1]),
                                                      (_MOTION, self._motion[k], self._motion[k].size))):
                arr = self._arrays[j * B + k]
                arr.num, arr.max = 0, size
                arr.arr = ffi.cast("cpFloat *", data.ctypes.data)
                rec = self._recs[j * B + k]
                rec.fields = fields.value
                rec.floatArray = ffi.addressof(self._arrays, j * B + k)
                rec.intArray = ffi.addressof(self._ints, j * B + k)
        nums = np.frombuffer(ffi.buffer(self._arrays), dtype=np.int32).reshape(2 * B, -1)[:, 0]
        self._read_num, self._write_num = nums[:B], nums[B:]
        self._read_inum = np.frombuffer(ffi.buffer(self._ints), dtype=np.int32).reshape(2 * B, -1)[:B, 0]
        self._read_recs = np.array([address(ffi.addressof(self._recs, k)) for k in range(B)], dtype=np.uint64)
        self._write_recs = np.array([address(ffi.addressof(self._recs, B + k)) for k in range(B)], dtype=np.uint64)
        self._spaces = np.zeros(B, dtype=np.uint64)
        getter = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
        setter = ffi.addressof(lib, "pmSpaceBodySetIteratorFuncBatched")
        self._getter, self._get_fn, self._set_fn = getter, address(getter), address(setter)
        self._cp_step, self._cp_each = space_functions()
        self._engines: list[RigidEngine | None] = [None] * B
        self._spaces_py: list[Any] = [None] * B
        self._attached = 0  # worlds attached so far (each must be before a step)
        self._args = self._kernel_args()

    def attach(self, k: int, engine: Engine) -> None:
        """World ``k`` is now ``engine``'s (a single env's RigidEngine right after its reset, with the bodies of
        this engine's): its space, pose and velocities; the carried grad|B| starts afresh, as a new engine's.
        What ``Space.step`` checks before a fresh space's first step (its bodies' masses) is checked here."""
        t = self._template
        if not isinstance(engine, RigidEngine) or engine.world.n != self.n or engine._n_rows != self._n_rows \
                or not np.array_equal(engine._body, t._body) or engine.dt != t.dt or engine.tolerance is not None \
                or engine.with_eddy != t.with_eddy:
            raise ValueError(f"BatchedRigidEngine.attach: world {k}'s engine has other bodies or settings than the "
                             "batch's; every world needs the same")
        space = engine.space
        _first_step_checks(space)
        self._motion[k] = 0.0  # the static body's row stays zero (the walls must not move)
        self._rows[k] = engine._rows
        if engine._direct != self._direct or not np.array_equal(engine._offsets, self._offsets):
            raise ValueError(f"BatchedRigidEngine.attach: world {k}'s engine exchanges state with pymunk otherwise "
                             "than the batch's (rigid.direct_access)")
        self._ptrs[k] = engine._ptrs
        self._read_num[k] = 0
        self._lib.cpSpaceEachBody(space._space, self._getter, self._ffi.addressof(self._recs, k))
        if self._read_num[k] != self._count_floats:
            raise RuntimeError(f"BatchedRigidEngine.attach: world {k}'s space holds other bodies than expected")
        k_ = self._k
        self._vec[k, k_.V_POS] = engine.positions
        self._vec[k, k_.V_V] = engine.velocities
        self._sca[k, k_.S_ANG] = engine.angles
        self._sca[k, k_.S_W] = engine.angular_velocities
        self._prev_valid[k] = False
        self._dt_prev[k] = 0.0
        self._time[k] = engine.time
        self._attached += self._engines[k] is None
        self._engines[k] = engine
        self._spaces_py[k] = space
        self._spaces[k] = address(space._space)

    # --- state -------------------------------------------------------------------------------------
    @property
    def positions(self) -> np.ndarray:
        """(B, n, 2) m (a view)."""
        return self._vec[:, self._k.V_POS]

    @property
    def velocities(self) -> np.ndarray:
        """(B, n, 2) m/s, the carried end velocities (a view)."""
        return self._vec[:, self._k.V_V]

    @property
    def angles(self) -> np.ndarray:
        """(B, n) rad (a view)."""
        return self._sca[:, self._k.S_ANG]

    @property
    def angular_velocities(self) -> np.ndarray:
        """(B, n) rad/s (a view)."""
        return self._sca[:, self._k.S_W]

    @property
    def time(self) -> np.ndarray:
        """(B,) s since each world's reset."""
        return self._time

    @property
    def substeps(self) -> np.ndarray:
        """(B,) sub-steps each world took in its last control step."""
        return self._n_sub

    # --- dynamics ----------------------------------------------------------------------------------
    def step(self, actions: np.ndarray, sel: np.ndarray | None = None) -> np.ndarray:
        """One control step of the worlds ``sel`` (indices, default all) under ``actions`` (B, A) float64,
        saturated: currents (A = M, A) in coils mode, forces (A = 2n, N) in forces mode; one compiled call
        (:func:`magman_env.physics.compiled.control_step`). Returns the (B, n, 2) planar coil force on each
        body at the start of the step, N (a buffer this engine overwrites; rows outside ``sel`` are stale).

        As RigidEngine's one-call sub-steps: only where no space has bookkeeping for ``Space.step`` pending
        (:func:`~magman_env.engines.rigid.pending`; ``RuntimeError`` otherwise), the spaces locked during the
        step as ``Space.step`` locks them for the collision handlers pymunk calls back (the polygons' pre-solve),
        and ``RuntimeError`` where a handler left something pending."""
        sel = self._all if sel is None else sel
        if self._attached < self.count:
            raise RuntimeError("BatchedRigidEngine.step: attach every world before stepping it")
        spaces = self._spaces_py if sel is self._all else [self._spaces_py[k] for k in sel.tolist()]
        try:
            for space in spaces:
                if pending(space):
                    raise RuntimeError(f"BatchedRigidEngine.step: world {self._spaces_py.index(space)}'s space has "
                                       "changes pending that only Space.step makes")
                space._locked = True
            self._k.control_step(sel, actions, *self._args)
        finally:
            for space in spaces:
                space._locked = False
        for space in spaces:
            if pending(space):
                raise RuntimeError(f"a collision handler changed the space during a step (world "
                                   f"{self._spaces_py.index(space)}); BatchedRigidEngine's compiled step does not "
                                   "handle that")
        return self._start[0] if self.coils_mode else self._drive[0]

    def _kernel_args(self) -> tuple[Any, ...]:
        """The arguments of :func:`magman_env.physics.compiled.control_step` after ``sel`` and ``actions``:
        this engine's settings and arrays (written in place, so built once)."""
        force, torque, normal, grad = self._drive
        f0, t0, n0, g0 = self._start
        return (self.coils_mode, self.duration, self._base, self._max_travel, self._cap, self._inv_mass, self._coils,
                self._gain, self._gain_prev, self._coils_t, self._active_gain, self._m_active, self._ball_table,
                self._owner, self._body_table, self._mvec, self._msca, f0, t0, n0, g0, self._free, self._c, self._d,
                self._weight, self._distance, self._prev_valid, self._dt_prev, self._n_sub, self._dt, self._time,
                self._cp_step, self._cp_each, self._spaces, self._get_fn, self._read_recs, self._read_num,
                self._read_inum, self._set_fn, self._write_recs, self._write_num, self._motion_floats, self._state,
                self._stride, self._rows, self._cols, self._vec, self._sca, self.all_balls, self.with_eddy, force,
                torque, normal, grad, self._body, self._motion, self._vcol, self._wcol, self._direct, self._ptrs,
                self._offsets)


def _first_step_checks(space: Any) -> None:
    """What ``Space.step`` does before a space's first ``cpSpaceStep`` (pymunk 7.4): every dynamic body added
    since has a positive finite mass and a positive moment; then nothing is left for its Python bookkeeping
    (:func:`~magman_env.engines.rigid.pending`; ``ValueError`` / ``RuntimeError`` otherwise)."""
    import pymunk

    for b in space._bodies_to_check:
        if b.body_type == pymunk.Body.DYNAMIC and not (0.0 < b.mass < math.inf and b.moment > 0.0):
            raise ValueError(f"Dynamic bodies must have a mass > 0 and < inf and moment > 0. {b} has mass {b.mass}, "
                             f"moment {b.moment}.")
    space._bodies_to_check.clear()
    if pending(space):
        raise RuntimeError("BatchedRigidEngine.attach: the space has changes pending that only Space.step makes")
