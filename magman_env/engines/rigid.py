"""Rigid-body dynamics on pymunk (model.md 3-5): masses, rolling resistance, eddy damping, polygon casing
friction, restitution, friction and walls.

One control step is n sub-steps of an exponential midpoint scheme (second order; see
benchmarks/results/fidelity.md for its error against an independent RK4 of the model):

1. the actuation gives the drive (force, torque, normal force, grad|B|) at the sub-step's predicted
   midpoint x + v dt/2 (forces mode: the requested force, which does not depend on the pose);
2. with the drive held, every body's velocity equation is linear, m dv/dt = F - R u - m beta v (u the
   direction of motion taken at the half step, R = C_rr F_N the rolling resistance of free balls, beta their
   eddy rate C_eddy |u . grad|B|| / m, model.md 3, or a polygon's casing rate k, model.md 4), and is solved exactly
   for the end velocity and the mean velocity over the sub-step. So a constant requested force gives the
   closed-form response at any step length (forces mode is exact and continuous in the starting speed), and
   the resistances only dissipate. Where rolling resistance would turn a ball back within the sub-step the
   sub-step is split at the stop; a ball at rest stays at rest while |F| <= R (static friction, model.md 3).
   Where a ball passes the field maximum, |u . grad|B|| has a kink; its mean over the sub-step is taken from
   the linear variation between two midpoints instead of the midpoint value;
3. pymunk moves the bodies by dt times the mean velocity, resolves contacts and walls; the contact impulse is
   carried over to the end velocity.

n is the nominal dt's count (``physics_substeps``, 16 per control step by default in coils mode; 1 in forces
mode), raised so no body travels
more than half the smallest radius in a sub-step (model.md 6: bodies cannot pass through each other) and, with
``tolerance``, so the midpoint scheme's position error per sub-step, |v| dt^3 omega^2 / 24 with omega^2 the
coil stiffness over the mass, stays below it.

State moves in and out of pymunk through ``pymunk.batch`` (the compiled one-call step reads and writes the bodies
in place, below); nothing loops in Python over bodies.

Two implementations of the same arithmetic: the compiled kernels of :mod:`magman_env.physics.kernels`
(default; every per-body array of a sub-step in buffers the engine owns, written in place) and the numpy
code of :meth:`RigidEngine._advance` (``MAGMAN_KERNELS=numpy``), which tests/test_kernels.py compares them to.
On the compiled path the fixed-step sub-steps of a control step are one compiled call
(:func:`magman_env.physics.compiled.substeps`): per sub-step, read back pymunk's state, the drive at the
midpoint, the velocity update, the motion record (:func:`~magman_env.physics.compiled.substep`; no allocation),
then pymunk's exchange and step through its C functions, called from the compiled code by address
(:class:`_BatchIO`); so is the whole control step, the sub-step count included
(:func:`magman_env.physics.compiled.engine_step`; in coils mode the start force too), whose exchange reads and
writes pymunk's bodies in place where :func:`direct_access` allows (the doubles pymunk's batched getter and
setter would copy, at the ``cpBody`` offsets :func:`body_offsets` finds; a space that never sleeps); custom force
laws and the error-controlled steps call the kernels one by one (:meth:`RigidEngine._substeps_compiled`,
:meth:`RigidEngine._step_adaptive`).
"""

from __future__ import annotations

import math
from functools import cache
from typing import Any

import numpy as np
import pymunk
import pymunk.batch as pb

from magman_env.actuation import Actuation, CoilActuation, Drive
from magman_env.bodies import Ball
from magman_env.engines.base import Engine
from magman_env.physics import kernels
from magman_env.physics.constants import (
    BALL_FRICTION,
    BALL_RESTITUTION,
    C_EDDY,
    COLLISION_SLOP,
    CONTACT_SUBSTEPS,
    MAX_SUBSTEPS,
    POLYGON_FRICTION,
    POLYGON_RESTITUTION,
)
from magman_env.world import World

_STATE = pb.BodyFields.POSITION | pb.BodyFields.ANGLE | pb.BodyFields.VELOCITY | pb.BodyFields.ANGULAR_VELOCITY
_MOTION = pb.BodyFields.VELOCITY | pb.BodyFields.ANGULAR_VELOCITY
_WALL_THICKNESS = 0.5  # m; walls far thicker than any step can cross, so nothing tunnels out
COLLISION_BIAS = 1e-6  # fraction of an overlap left after 1 s (pymunk default 0.9 ** 60 = 1.8e-3)
# Decision (model.md 5 is silent on the walls): the frame has the balls' friction and restitution, and a contact
# with it takes the body's own restitution (balls 0.7, polygons 0.1; see _polygon_against_wall).
WALL_RESTITUTION = BALL_RESTITUTION
WALL_FRICTION = BALL_FRICTION
BALL_TYPE, POLYGON_TYPE, WALL_TYPE = 1, 2, 3


def _material(shape: pymunk.Shape, restitution: float, friction: float, kind: int) -> None:
    """pymunk multiplies the two shapes' values; storing square roots makes a contact of equal materials get
    exactly their restitution, and every contact Box2D's friction sqrt(f_a f_b) (the source's engine)."""
    shape.elasticity = math.sqrt(restitution)
    shape.friction = math.sqrt(friction)
    shape.collision_type = kind


# Every shape of a ball has the balls' material and every shape of a polygon the polygons' (_material), so the
# higher restitution of a ball-polygon contact is one number: what max(a.elasticity, b.elasticity) ** 2 of the
# two stored values gives (reading the shapes back at every contact cost more than the rest of a sub-step).
BALL_POLYGON_RESTITUTION = max(math.sqrt(BALL_RESTITUTION), math.sqrt(POLYGON_RESTITUTION)) ** 2


def _higher_restitution(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
    """Mixed-material contacts use the higher restitution of the two (model.md 5)."""
    arbiter.restitution = BALL_POLYGON_RESTITUTION


def _polygon_against_wall(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
    """A wall is not a body of model.md 5's pairs: a polygon bounces off it with its own restitution (0.1,
    seed 3.1.1), as a ball does with its own 0.7 (equal to the walls' stored value)."""
    arbiter.restitution = POLYGON_RESTITUTION


#: the restitution each pre-solve handler of an engine's space sets, by its pair of collision types
PRE_SOLVE_RESTITUTION = {(BALL_TYPE, POLYGON_TYPE): BALL_POLYGON_RESTITUTION,
                         (POLYGON_TYPE, WALL_TYPE): POLYGON_RESTITUTION}
#: False: the compiled path keeps the Python callbacks (tests compare the two)
C_PRE_SOLVE = True


#: the pymunk releases whose arbiter layout the compiled callback was checked against (constraints.txt pins 7.4)
C_PRE_SOLVE_PYMUNK = "7."


@cache
def _c_pre_solve_works() -> bool:
    """True when a compiled pre-solve callback (:func:`magman_env.physics.callbacks.restitution_pre_solve`),
    installed on a pymunk handler, sets the restitution pymunk reads back (``cpArbiter.e`` is the struct's first
    field, as in pymunk 7.4): checked once per process, on pymunk 7 only, on two touching circles; otherwise,
    or when numba fails to build the callback, the engines keep the Python callbacks."""
    if not pymunk.version.startswith(C_PRE_SOLVE_PYMUNK):
        return False
    space = pymunk.Space()
    bodies = []
    for x, kind in ((0.0, BALL_TYPE), (1.5, POLYGON_TYPE)):
        body = pymunk.Body(1.0, 1.0)
        body.position = (x, 0.0)
        shape = pymunk.Circle(body, 1.0)
        shape.collision_type = kind
        space.add(body, shape)
        bodies.append(body)
    space.on_collision(BALL_TYPE, POLYGON_TYPE, pre_solve=_higher_restitution)
    try:
        _set_c_pre_solve(space, (BALL_TYPE, POLYGON_TYPE), 0.123)
    except Exception:  # noqa: BLE001 -- another pymunk's internals, or numba unable to build the callback
        return False
    space.step(1e-3)
    seen: list[float] = []
    bodies[0].each_arbiter(lambda arbiter: seen.append(arbiter.restitution))
    return seen == [0.123]


def _set_c_pre_solve(space: pymunk.Space, pair: tuple[int, int], restitution: float) -> None:
    """Point ``space``'s handler for ``pair`` at the compiled callback setting ``restitution`` (the handler's
    data, pymunk's handle for its other callbacks, is left as it is)."""
    from pymunk._chipmunk_cffi import ffi

    from magman_env.physics import callbacks

    handler = space._handlers[pair]._handler
    handler.preSolveFunc = ffi.cast(ffi.typeof(handler.preSolveFunc),
                                    callbacks.restitution_pre_solve(restitution).address)


def install_c_pre_solve(space: pymunk.Space) -> dict[tuple[int, int], float] | None:
    """Replace the Python pre-solve callbacks of an engine's ``space`` (``_higher_restitution``,
    ``_polygon_against_wall``) by compiled ones setting the same restitutions (:data:`PRE_SOLVE_RESTITUTION`);
    returns what was installed, or None where the check fails or ``C_PRE_SOLVE`` is off. A handler set again
    later through ``space.on_collision(..., pre_solve=...)`` takes that Python callback back; ``Space.copy``
    and pickling restore the Python callbacks."""
    if not C_PRE_SOLVE or not _c_pre_solve_works():
        return None
    for pair, restitution in PRE_SOLVE_RESTITUTION.items():
        _set_c_pre_solve(space, pair, restitution)
    return dict(PRE_SOLVE_RESTITUTION)


def _columns(fields: pb.BodyFields) -> tuple[int, dict[pb.BodyFields, int]]:
    layout = pb.get_body_layout(fields)
    names = [pb.BodyFields.POSITION, pb.BodyFields.ANGLE, pb.BodyFields.VELOCITY, pb.BodyFields.ANGULAR_VELOCITY]
    return layout.float_stride, {f: layout[f][0] for f in names if f in fields}


def pending(space: pymunk.Space) -> bool:
    """True when ``Space.step``'s Python bookkeeping has something to do on ``space`` (pymunk 7.4): bodies
    added since its last step to check, shapes removed, additions or removals deferred during a step, post-step
    callbacks. Direct calls of ``cpSpaceStep`` (:class:`_BatchIO`, the batched engine) are only right while
    this is False, before and after the step."""
    return bool(space._bodies_to_check or space._removed_shapes or space._add_later or space._remove_later
                or space._post_step_callbacks)


def address(ptr: object) -> int:
    """The address of a cffi pointer of pymunk's (its C data or a C function) as an integer."""
    from pymunk._chipmunk_cffi import ffi

    return int(ffi.cast("uintptr_t", ptr))


#: False: the compiled sub-steps exchange state with pymunk through its batched getter and setter (tests compare)
DIRECT_BODY_ACCESS = True
#: bytes of a cpBody that :func:`body_offsets` searches (chipmunk 7's cpBody is about 280 bytes; its position,
#: velocity, angle and angular velocity lie in the first 128)
BODY_SCAN_BYTES = 160
#: the distinct values :func:`body_offsets` writes through pymunk's API and looks for (exact in binary)
_PROBE = {"position": (1234.5678125, -8765.4321875), "angle": (0.6180339887,), "velocity": (-4321.03125, 2468.015625),
          "angular_velocity": (97.53125,)}


@cache
def body_offsets() -> np.ndarray | None:
    """Byte offsets of a pymunk body's position (x, y), angle, velocity (x, y) and angular velocity in chipmunk's
    ``cpBody`` (int64 (4,)), for the compiled sub-steps to read and write them in place
    (:func:`magman_env.physics.compiled.read_bodies`, ``write_bodies``); None where they are not found.

    Found once per process on a throwaway body: distinct values set through pymunk's API are looked for among the
    struct's first :data:`BODY_SCAN_BYTES` (each must occur once, and position x and y, velocity x and y side by
    side), then other values written at the offsets found must read back through the API."""
    from pymunk._chipmunk_cffi import ffi

    body = pymunk.Body(1.0, 1.0)
    for name, value in _PROBE.items():
        setattr(body, name, value if len(value) > 1 else value[0])
    base = ffi.cast("char *", body._body)
    raw = np.frombuffer(ffi.buffer(base, BODY_SCAN_BYTES), dtype=np.float64).copy()
    offsets = []
    for value in _PROBE.values():
        hits = [i for i in range(len(raw) - len(value) + 1)
                if all(raw[i + j] == x for j, x in enumerate(value))]
        if len(hits) != 1:
            return None
        offsets.append(8 * hits[0])
    slots = {name: ffi.cast("double *", base + off) for name, off in zip(_PROBE, offsets, strict=True)}
    slots["velocity"][0], slots["velocity"][1], slots["angular_velocity"][0] = 3.25, -7.5, 0.125
    if tuple(body.velocity) != (3.25, -7.5) or body.angular_velocity != 0.125:
        return None
    return np.array(offsets, dtype=np.int64)


def body_addresses(bodies: list[pymunk.Body]) -> np.ndarray:
    """The addresses of the bodies' ``cpBody`` structs (int64)."""
    return np.array([address(b._body) for b in bodies], dtype=np.int64)


def direct_access(space: pymunk.Space, ptrs: np.ndarray, offsets: np.ndarray | None, state: np.ndarray,
                  rows: np.ndarray, stride: int, cols: np.ndarray) -> bool:
    """Whether the compiled sub-steps may exchange state with the bodies at ``ptrs`` in place: the offsets were
    found (:func:`body_offsets`), the space never puts bodies to sleep (so setting a velocity through pymunk
    only writes it), and what the offsets read equals pymunk's batched getter's record ``state`` (rows
    ``rows``, ``stride`` floats each, columns ``cols`` of position, angle, velocity, angular velocity)."""
    from pymunk._chipmunk_cffi import ffi

    if not DIRECT_BODY_ACCESS or offsets is None or space.sleep_time_threshold != math.inf:
        return False
    p, a, v, w = (int(c) for c in cols)
    op, oa, ov, ow = (int(o) // 8 for o in offsets)  # in doubles
    for ptr, row in zip(ptrs.tolist(), rows.tolist(), strict=True):
        mem, rec = ffi.cast("double *", ptr), state[row * stride:(row + 1) * stride]
        if [mem[op], mem[op + 1], mem[oa], mem[ov], mem[ov + 1], mem[ow]] != \
                [rec[p], rec[p + 1], rec[a], rec[v], rec[v + 1], rec[w]]:
            return False
    return True


@cache
def space_functions() -> tuple[int, int]:
    """The addresses of pymunk's ``cpSpaceStep(space, dt)`` and ``cpSpaceEachBody(space, func, data)``, which
    compiled code calls (:func:`magman_env.physics.compiled.substeps`); looked up once."""
    from pymunk._chipmunk_cffi import ffi, lib

    return address(ffi.addressof(lib, "cpSpaceStep")), address(ffi.addressof(lib, "cpSpaceEachBody"))


class _BatchIO:
    """Velocities into and state out of pymunk through the C functions behind ``pymunk.batch``, with their
    call records built once (``pymunk.batch``'s functions build them, and a cffi buffer, at every call: at
    20 bodies that costs more than the copying). ``state`` is a numpy view of pymunk's own record array,
    filled in place by :meth:`read`: the array only grows when a read has more to store than it holds, and
    every read stores the same bodies, so after the first one it stays where it is (checked by :meth:`check`
    once per control step). :meth:`step` is ``Space.step`` without its Python bookkeeping, which has
    nothing to do here (our collision handlers add or remove nothing); the space's first step and any step
    with something to add, remove or call back go through ``Space.step``.

    Raises ``AttributeError`` or ``ImportError`` where pymunk's internals differ from those of pymunk 7.4
    (constraints.txt; the engine then uses ``pymunk.batch``)."""

    def __init__(self, space: pymunk.Space, motion: pb.Buffer, count: int) -> None:
        from pymunk._chipmunk_cffi import ffi, lib

        self._ffi, self._lib, self.space, self._ptr = ffi, lib, space, space._space
        self._get = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
        self._set = ffi.addressof(lib, "pmSpaceBodySetIteratorFuncBatched")
        self._buffer = pb.Buffer()
        self._read_rec = self._record(_STATE, self._buffer)
        self._motion = motion
        self._write_rec = self._record(_MOTION, motion)
        self._floats = self._buffer._float_arr
        self._out = motion._float_arr
        self._count = count
        for name in ("_bodies_to_check", "_add_later", "_remove_later", "_post_step_callbacks", "_locked"):
            getattr(space, name)
        self._native_pointers()
        self.read()
        self.check()

    def _native_pointers(self) -> None:
        """What :func:`magman_env.physics.compiled.substeps` needs to drive pymunk from compiled code: its C
        functions' addresses (``cpSpaceStep``, ``cpSpaceEachBody``), the addresses of the space, the batched
        getter and setter and their records, and int32 views of the ``num`` fields of the buffers' arrays
        (pymunk's ``pmFloatArray``/``pmIntArray``: ``num`` first)."""
        ffi = self._ffi

        def num_field(array: object) -> np.ndarray:
            item = ffi.typeof(array).item
            if ffi.offsetof(item, "num") != 0 or ffi.sizeof(dict(item.fields)["num"].type) != 4:
                raise AttributeError("pymunk's batch arrays are not laid out as in pymunk 7.4")
            return np.frombuffer(ffi.buffer(ffi.cast("char *", array), 4), dtype=np.int32)

        self.cp_step, self.cp_each = space_functions()
        self.space_addr, self.get_addr, self.set_addr = address(self._ptr), address(self._get), address(self._set)
        self.read_addr, self.write_addr = address(self._read_rec), address(self._write_rec)
        self.read_fnum, self.read_inum = num_field(self._floats), num_field(self._buffer._int_arr)
        self.out_num = num_field(self._out)

    def plain(self) -> bool:
        """True when a step has nothing for ``Space.step``'s Python bookkeeping to do (:func:`pending`)."""
        return not pending(self.space)

    def _record(self, fields: pb.BodyFields, buffer: pb.Buffer) -> object:
        rec = self._ffi.new("pmBatchedData *")
        rec.fields = fields.value
        rec.floatArray = buffer._float_arr
        rec.intArray = buffer._int_arr
        return rec

    def check(self) -> None:
        """Rebuild :attr:`state` if pymunk's record array moved (it does not after the first read)."""
        if getattr(self, "_at", None) != self._floats.arr:
            self._at = self._floats.arr
            self.state = np.frombuffer(self._ffi.buffer(self._floats.arr, 8 * self._count), dtype=np.float64)

    def read(self) -> None:
        """Position, angle, velocity and angular velocity of every body into :attr:`state` (in place)."""
        self._floats.num = 0
        self._buffer._int_arr.num = 0
        self._lib.cpSpaceEachBody(self._ptr, self._get, self._read_rec)

    def write(self) -> None:
        """The motion buffer's velocities and angular velocities into every body."""
        num = self._out.num
        self._out.num = 0
        self._lib.cpSpaceEachBody(self._ptr, self._set, self._write_rec)
        self._out.num = num

    def advance(self, dt: float) -> None:
        """:meth:`write`, :meth:`step` and :meth:`read` in one call (one sub-step's exchange with pymunk)."""
        self.write()
        self.step(dt)
        self.read()

    def step(self, dt: float) -> None:
        """``space.step(dt)``."""
        space = self.space
        if pending(space):
            space.step(dt)
            return
        space._locked = True
        try:
            self._lib.cpSpaceStep(self._ptr, dt)
        finally:
            space._locked = False
        if pending(space):
            raise RuntimeError("a collision handler changed the space during a step; RigidEngine's direct "
                               "step does not handle that")


class RigidEngine(Engine):
    """pymunk engine with ``dt`` the nominal physics step (s).

    Args:
        world: the bodies.
        width, height: arena in metres; walls on all four sides.
        dt: nominal physics step, s (coils mode: 20 ms / physics_substeps, 1.25 ms by default; 1/50 forces mode).
        max_travel: fraction of the smallest body radius a body may travel in one sub-step; faster motion
            splits the step further so that bodies cannot pass through each other (model.md 6).
        with_eddy: apply eddy-current damping (on by default).
    """

    def __init__(self, world: World, width: float, height: float, dt: float, max_travel: float = 0.5,
                 with_eddy: bool = True, max_substeps: int = MAX_SUBSTEPS, tolerance: float | None = None) -> None:
        super().__init__(world, width, height)
        self.dt = dt
        self.with_eddy = with_eddy
        self.max_travel = max_travel * float(world.radius.min())
        self.max_substeps = max_substeps
        self.space = pymunk.Space()
        self.space.collision_slop = COLLISION_SLOP
        self.space.iterations = 10
        # Overlap left after one second of correction; pymunk's default (0.9^60) lets bodies pressed into a
        # wall by a steady force sink millimetres deep.
        self.space.collision_bias = COLLISION_BIAS
        self._add_walls()
        self._bodies = [self._make_body(b) for b in world.bodies]
        self._ball = world.is_ball
        self._poly = ~world.is_ball
        self._inv_mass = 1.0 / world.mass
        self._inv_moment = np.where(np.isinf(world.moment), 0.0, 1.0 / world.moment)
        self._inv_mass_col = self._inv_mass[:, None]
        self._no_spin = np.zeros(world.n)  # rad/s^2, angular acceleration of a world of free balls
        self._radius = np.ascontiguousarray(world.radius, dtype=np.float64)  # m, bounding radius of each body
        self.tolerance = tolerance
        self.last_substeps = 0  # sub-steps the last control step took (accepted ones)
        self.last_rejected = 0  # sub-steps the error control tried and refused in the last control step
        self._h_next: float | None = None  # s, the error control's proposal for the next sub-step
        self._g_prev: np.ndarray | None = None
        self._gain_prev: np.ndarray | None = None
        self._dt_prev = 0.0
        self._all_balls = world.all_balls
        self._rolling = world.rolling  # C_rr of free balls, 0 for polygons
        self._casing = np.where(world.is_ball, 0.0, world.damping)  # 1/s, polygons' k (model.md 4)
        self._eddy_rate = np.where(world.is_ball, C_EDDY * self._inv_mass, 0.0)  # 1/(T/m s)... see _advance
        # per body: 1/m, 1/I, C_rr, casing rate, eddy rate (the compiled kernels' table; error control's too)
        self._body = np.ascontiguousarray(np.stack(
            [self._inv_mass, self._inv_moment, self._rolling, self._casing, self._eddy_rate], axis=1))
        self._buf = pb.Buffer()  # state read back from pymunk
        self._out = pb.Buffer()  # velocities written into pymunk
        self._stride, self._col = _columns(_STATE)
        self._mstride, self._mcol = _columns(_MOTION)
        self._rows = self._body_rows()
        self._state_cols = tuple(self._col[f] for f in (pb.BodyFields.POSITION, pb.BodyFields.ANGLE,
                                                        pb.BodyFields.VELOCITY, pb.BodyFields.ANGULAR_VELOCITY))
        self._motion = np.zeros((self._n_rows, self._mstride))  # rows of static bodies stay zero
        self._kernels = kernels.kernels() if kernels.compiled() else None
        self._io: _BatchIO | None = None  # pymunk's C functions (compiled path; see _init_compiled)
        self._direct = False  # the one-call step's exchange with pymunk in place (see _init_compiled)
        self._c_pre_solve: dict[tuple[int, int], float] | None = None  # the compiled pre-solve callbacks' values
        if self._kernels is not None:
            self._init_compiled()
            if not world.all_balls:  # only polygons' contacts have pre-solve handlers
                self._c_pre_solve = install_c_pre_solve(self.space)

    # --- construction ------------------------------------------------------------------------------
    def _add_walls(self) -> None:
        w, h, t = self.width, self.height, _WALL_THICKNESS
        static = self.space.static_body
        boxes = [((-t, -t), (w + t, 0.0)), ((-t, h), (w + t, h + t)), ((-t, 0.0), (0.0, h)), ((w, 0.0), (w + t, h))]
        for (x0, y0), (x1, y1) in boxes:
            wall = pymunk.Poly(static, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
            _material(wall, WALL_RESTITUTION, WALL_FRICTION, WALL_TYPE)
            self.space.add(wall)
        self.space.on_collision(BALL_TYPE, POLYGON_TYPE, pre_solve=_higher_restitution)
        self.space.on_collision(POLYGON_TYPE, WALL_TYPE, pre_solve=_polygon_against_wall)

    def _make_body(self, body: object) -> pymunk.Body:
        if isinstance(body, Ball):
            b = pymunk.Body(body.effective_mass, math.inf)
            shape = pymunk.Circle(b, body.radius)
            _material(shape, BALL_RESTITUTION, BALL_FRICTION, BALL_TYPE)
            self.space.add(b, shape)
            return b
        b = pymunk.Body(body.mass, body.moment)
        shapes: list[pymunk.Shape] = [pymunk.Poly(b, [tuple(v) for v in body.local_vertices])]
        shapes += [pymunk.Circle(b, s.radius, tuple(o)) for o, s in zip(body.local_balls, body.ball_specs,
                                                                       strict=True)]
        for s in shapes:
            _material(s, POLYGON_RESTITUTION, POLYGON_FRICTION, POLYGON_TYPE)
        self.space.add(b, *shapes)
        return b

    # --- state -------------------------------------------------------------------------------------
    def reset(self, positions, velocities, angles=None) -> None:  # type: ignore[no-untyped-def]
        super().reset(positions, velocities, angles)
        self._g_prev = self._gain_prev = None
        self._h_next = None
        for b, p, v, a in zip(self._bodies, self.positions, self.velocities, self.angles, strict=True):
            b.position = (float(p[0]), float(p[1]))
            b.velocity = (float(v[0]), float(v[1]))
            b.angle = float(a)
            b.angular_velocity = 0.0
            self.space.reindex_shapes_for_body(b)
        if self._direct:  # checked again on the placed bodies (at build they sat at the origin)
            self._direct = self._check_direct()

    def _body_rows(self) -> np.ndarray:
        """Row of each of our bodies in pymunk's batch records. The batch also holds the static body that
        carries the walls; writing velocities must leave its row at zero, or the walls start to move."""
        self._buf.clear()
        pb.get_space_bodies(self.space, pb.BodyFields.BODY_ID, self._buf)
        ids = list(memoryview(self._buf.int_buf()).cast("P"))
        self._n_rows = len(ids)
        row = {body_id: k for k, body_id in enumerate(ids)}
        rows = np.array([row[b.id] for b in self._bodies], dtype=np.intp)
        return rows

    def _read(self) -> None:
        self._buf.clear()
        pb.get_space_bodies(self.space, _STATE, self._buf)
        rec = np.frombuffer(self._buf.float_buf(), dtype=np.float64,
                            count=self._n_rows * self._stride).reshape(self._n_rows, -1)[self._rows]
        p, a, v, w = self._state_cols
        self.positions = rec[:, p:p + 2]
        self.angles = rec[:, a]
        self.velocities = rec[:, v:v + 2]
        self.angular_velocities = rec[:, w]

    def _write_motion(self, velocities: np.ndarray, angular: np.ndarray) -> None:
        v, w = self._mcol[pb.BodyFields.VELOCITY], self._mcol[pb.BodyFields.ANGULAR_VELOCITY]
        self._motion[self._rows, v:v + 2] = velocities
        self._motion[self._rows, w] = angular
        self._out.set_float_buf(self._motion.reshape(-1))
        pb.set_space_bodies(self.space, _MOTION, self._out)

    def _init_compiled(self) -> None:
        """Buffers of the compiled path (physics.kernels): one set per engine, reused by every sub-step."""
        n = self.world.n
        self._k_cols = np.array(self._state_cols, dtype=np.intp)
        self._k_vcol = self._mcol[pb.BodyFields.VELOCITY]
        self._k_wcol = self._mcol[pb.BodyFields.ANGULAR_VELOCITY]
        self._out.set_float_buf(self._motion.reshape(-1))  # pymunk reads our array in place
        self._k_state = [np.zeros((n, 2)), np.zeros(n), np.zeros((n, 2)), np.zeros(n)]  # x, angle, v, omega
        self._k_mid = [np.zeros((n, 2)), np.zeros(n)]
        self._k_out = [np.zeros((n, 2)), np.zeros(n), np.zeros((n, 2)), np.zeros(n)]  # v_end, w_end, v_avg, w_avg
        self._k_vw = [np.zeros((n, 2)), np.zeros(n)]  # carried end velocities
        self._k_gprev = np.zeros((n, 2))
        k = self._kernels
        self._vec, self._sca = np.zeros((k.VEC_ROWS, n, 2)), np.zeros((k.SCA_ROWS, n))  # the fused sub-step's state
        # stand-ins for the coils' inputs where the drive does not depend on the pose (forces mode)
        self._no_coils = (np.zeros((2, 0)), np.zeros(0), 0, np.zeros((0, 4)), np.zeros(0, dtype=np.intp),
                          np.zeros((2, n)), np.zeros((3, 0, 2)), np.zeros((2, 0)))
        try:
            self._io = _BatchIO(self.space, self._out, self._n_rows * self._stride)
        except (AttributeError, ImportError):  # another pymunk: pymunk.batch's functions
            self._io = None
        # the one-call step's exchange with pymunk in place (compiled.read_bodies / write_bodies), where it reads
        # what pymunk's getter reads (checked again at each reset, on the placed bodies)
        self._ptrs = body_addresses(self._bodies)
        found = body_offsets()
        self._offsets = found if found is not None else np.zeros(4, dtype=np.int64)
        self._direct = self._check_direct()

    def _check_direct(self) -> bool:
        """Whether the one-call step may exchange state with the bodies in place (:func:`direct_access` on a fresh
        read of pymunk's state)."""
        if self._io is None or body_offsets() is None:
            return False
        self._io.read()
        return direct_access(self.space, self._ptrs, self._offsets, self._io.state, self._rows, self._stride,
                             self._k_cols)

    # --- dynamics ----------------------------------------------------------------------------------
    def _same(self, a: np.ndarray, b: np.ndarray) -> bool:
        """``np.array_equal`` of two gain vectors (compiled: numpy's costs microseconds at 64 entries)."""
        if self._kernels is not None and a.dtype == b.dtype == np.float64 and a.ndim == b.ndim == 1:
            return bool(self._kernels.same_values(a, b))
        return bool(np.array_equal(a, b))

    def _fastest(self, duration: float, force: np.ndarray) -> float:
        """max over bodies of |v| + |F| / m duration, m/s: the fastest a body can move over the step."""
        if self._kernels is not None:
            return float(self._kernels.fastest_reach(self.velocities, force, self._inv_mass, duration))
        return float((np.sqrt((self.velocities**2).sum(axis=1))
                      + np.sqrt((force**2).sum(axis=1)) * self._inv_mass * duration).max())

    def substep_plan(self, duration: float) -> tuple[int, int]:
        """(base, cap): the nominal sub-steps of a control step of ``duration`` s (at least 1) and how many times
        as many :meth:`substeps_for` may take (``max_substeps`` in all)."""
        base = max(1, round(duration / self.dt))
        return base, max(1, self.max_substeps // base)

    def substeps_for(self, duration: float, force: np.ndarray) -> int:
        """Sub-steps needed so no body travels more than ``max_travel`` in one (at least duration / dt)."""
        base, cap = self.substep_plan(duration)
        if self._kernels is not None:  # the batched engine's count too
            return int(self._kernels.substep_count(self.velocities, force, self._inv_mass, duration, base,
                                                   self.max_travel, cap))
        fastest = self._fastest(duration, force)
        travel = fastest * duration / base
        extra = math.ceil(travel / self.max_travel) if travel > self.max_travel else 1
        return base * min(extra, cap)

    def step(self, actuation: Actuation, duration: float) -> np.ndarray:
        """One control step of ``duration`` s as n sub-steps of the exponential midpoint scheme (module doc)."""
        io, moves = self._io, isinstance(actuation, CoilActuation)
        if io is not None and io.plain() and (not moves or (actuation.compiled and self.tolerance is None)):
            return self._one_call_step(actuation, duration, io, moves)  # (forces mode has no error control)
        start_force = actuation.magnetic_force(self.positions, self.angles)
        if self.tolerance is not None and moves:
            self._step_adaptive(actuation, duration, start_force)
            self.time += duration
            return start_force
        n = self.substeps_for(duration, start_force)
        self.last_substeps, self.last_rejected = n, 0
        dt = duration / n
        v, w = self.velocities, self.angular_velocities  # forces mode (not moves): the drive ignores the pose
        # grad|B| at the previous sub-step's midpoint, while the currents (so the field) are unchanged
        same_field = moves and self._gain_prev is not None and self._same(self._gain_prev, actuation.gain)
        g_prev = self._g_prev if same_field and self._dt_prev == dt else None
        if self._kernels is not None:
            fused = self._io is not None and (not moves or actuation.compiled)
            g_prev = (self._substeps_fused if fused else self._substeps_compiled)(actuation, n, dt, moves, g_prev)
            if moves:
                self._g_prev, self._gain_prev, self._dt_prev = g_prev, actuation.gain, dt
            self.time += duration
            return start_force
        balls = self._all_balls  # no angles or spins to carry
        for _ in range(n):
            if not moves:
                drive = actuation.drive(self.positions, self.angles)
            elif balls:
                drive = actuation.drive(self.positions + (0.5 * dt) * v, self.angles)
            else:
                drive = actuation.drive(self.positions + (0.5 * dt) * v, self.angles + (0.5 * dt) * w)
            v_end, w_end, v_avg, w_avg = self._advance(v, w, drive, dt, g_prev)
            g_prev = drive.grad_b if moves else None
            self._write_motion(v_avg, w_avg)
            self.space.step(dt)
            self._read()
            # pymunk moved the bodies by dt * v_avg and then resolved contacts; carry their impulse over to
            # the end-of-step velocity.
            v = self.velocities - v_avg
            v += v_end
            if not balls:
                w = w_end + (self.angular_velocities - w_avg)
        self.velocities, self.angular_velocities = v, w
        if moves:
            self._g_prev, self._gain_prev, self._dt_prev = g_prev, actuation.gain, dt
        self.time += duration
        return start_force

    # --- error-controlled sub-steps (coils mode with ``tolerance``) ---------------------------------------
    def _accelerations(self, actuation: CoilActuation, positions: np.ndarray, angles: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray]:
        """Coil acceleration F / m (n, 2) m/s^2 and angular acceleration tau / I (n,) rad/s^2 of every body
        at this pose (new arrays; the angular one is zero for a world of free balls)."""
        if self._all_balls:
            return actuation.magnetic_force(positions, angles) * self._inv_mass_col, self._no_spin
        drive = actuation.drive(positions, angles)
        return drive.force * self._inv_mass_col, drive.torque * self._inv_moment

    def _may_touch(self, duration: float, force: np.ndarray) -> bool:
        """True when some body can reach another body or a wall within ``duration`` s: the gap between their
        bounding circles (m) is below what their speeds and forces can cover (|v| + |F| / m duration) duration."""
        reach = (np.hypot(self.velocities[:, 0], self.velocities[:, 1])
                 + np.hypot(force[:, 0], force[:, 1]) * self._inv_mass * duration) * duration + COLLISION_SLOP
        x, y, r = self.positions[:, 0], self.positions[:, 1], self._radius
        walls = np.minimum(np.minimum(x, self.width - x), np.minimum(y, self.height - y)) - r
        if (walls < reach).any():
            return True
        if len(r) < 2:
            return False
        gap = np.sqrt(((self.positions[:, None, :] - self.positions[None, :, :]) ** 2).sum(axis=-1)) \
            - (r[:, None] + r[None, :]) - (reach[:, None] + reach[None, :])
        np.fill_diagonal(gap, np.inf)
        return bool((gap < 0.0).any())

    def _step_adaptive(self, actuation: CoilActuation, duration: float, start_force: np.ndarray) -> None:
        """One control step as error-controlled sub-steps of the exponential midpoint scheme (module doc).

        A sub-step of length h is first computed without moving anything: the drive at the midpoint gives the
        end and mean velocities (as in the fixed scheme) and so the predicted end pose. The coil acceleration
        F / m there, a1, with those at the start, a0, and the midpoint, am, gives the estimate

            err = h^2 / 6 * max(|a0 - am|, |a0 - 2 am + a1|)     (m, the worst body)

        the first term the position change by which Simpson's rule on (a0, am) differs from the midpoint
        rule (x(h) = x + v h + h^2 (a0 / 6 + am / 3) for an acceleration quadratic in time, against the
        scheme's x + v h + h^2 am / 2), the second h times the same difference of the velocity change
        (h (a0 + 4 am + a1) / 6 against h am). Polygons add their radius times the same terms of the angular
        acceleration. Where err > ``tolerance`` the sub-step is refused and retried shorter, h (tol /
        err)^(1/3) 0.9, at least halved; otherwise pymunk moves the bodies and resolves contacts as in the
        fixed scheme and the next sub-step is h (tol / err)^(1/3) 0.9, at most 4 h. Sub-steps stay between
        duration / max_substeps and the travel bound max_travel / (|v| + |F| / m duration) (and
        duration / CONTACT_SUBSTEPS while a body may touch another or a wall, :meth:`_may_touch`), the last
        one ends the control step, and the proposal carries over to the next control step. a1 becomes the
        next sub-step's a0 (one evaluation of the force per sub-step besides the drive) unless a contact
        moved a body off its predicted pose.
        """
        tol = float(self.tolerance)  # type: ignore[arg-type]
        fastest = self._fastest(duration, start_force)
        h_cap = duration if fastest * duration <= self.max_travel else max(self.max_travel / fastest,
                                                                           duration / self.max_substeps)
        h_min = duration / self.max_substeps
        if self._may_touch(duration, start_force):
            h_cap = min(h_cap, duration / min(CONTACT_SUBSTEPS, self.max_substeps))
        h = min(self._h_next if self._h_next is not None else self.dt, h_cap)
        same_field = self._gain_prev is not None and self._same(self._gain_prev, actuation.gain)
        g_prev = self._g_prev if same_field else None
        h_prev = self._dt_prev
        pos, ang = self.positions.copy(), self.angles.copy()
        v, w = self.velocities.copy(), self.angular_velocities.copy()
        a0 = start_force * self._inv_mass_col
        al0 = self._no_spin if self._all_balls else self._accelerations(actuation, pos, ang)[1]
        k = self._kernels
        if k is not None:
            mid, mid_ang = self._k_mid
            v_end, w_end, v_avg, w_avg = self._k_out
        t, accepted, rejected = 0.0, 0, 0
        while duration - t > 1e-12 * duration:
            remaining = duration - t
            h_try = min(h, remaining)
            floor = h <= h_min * (1.0 + 1e-9)  # at the shortest sub-step: accepted whatever the estimate
            if remaining - h_try < h_min:  # no sliver of a sub-step at the end
                h_try = remaining
            ratio = 2.0 * h_try / (h_prev + h_try) if g_prev is not None else 1.0
            if k is not None:
                k.midpoint(pos, ang, v, w, 0.5 * h_try, mid, mid_ang)
                drive = actuation.drive(mid, ang if self._all_balls else mid_ang)
                use_prev = g_prev is not None
                k.advance(v, w, drive.force, drive.torque, drive.normal, drive.grad_b,
                          g_prev if use_prev else self._k_gprev, use_prev, ratio, h_try, self._body,
                          self.with_eddy, v_end, w_end, v_avg, w_avg)
            else:
                mid_ang = ang if self._all_balls else ang + (0.5 * h_try) * w
                drive = actuation.drive(pos + (0.5 * h_try) * v, mid_ang)
                v_end, w_end, v_avg, w_avg = self._advance(v, w, drive, h_try, g_prev, ratio)
            am = drive.force * self._inv_mass_col
            alm = self._no_spin if self._all_balls else drive.torque * self._inv_moment
            grad = drive.grad_b.copy()
            end = pos + h_try * v_avg
            end_ang = ang if self._all_balls else ang + h_try * w_avg
            a1, al1 = self._accelerations(actuation, end, end_ang)
            if k is not None:
                worst = k.substep_error(a0, am, a1, al0, alm, al1, self._radius)
            else:
                worst = _substep_error(a0, am, a1, al0, alm, al1, self._radius)
            err = h_try * h_try / 6.0 * worst
            if err > tol and not floor:
                rejected += 1
                h = max(h_min, h_try * min(0.5, 0.9 * (tol / err) ** (1.0 / 3.0)))
                continue
            # accepted: pymunk moves the bodies by h v_avg and resolves contacts
            if k is not None:
                k.scatter_motion(self._motion, self._rows, self._k_vcol, self._k_wcol, v_avg, w_avg)
                pb.set_space_bodies(self.space, _MOTION, self._out)
                self.space.step(h_try)
                self._buf.clear()
                pb.get_space_bodies(self.space, _STATE, self._buf)
                rec = np.frombuffer(self._buf.float_buf(), dtype=np.float64, count=self._n_rows * self._stride)
                k.gather_state(rec, self._stride, self._rows, self._k_cols, v_end, w_end, v_avg, w_avg, pos,
                               ang, *self._k_state[2:], v, w)
            else:
                self._write_motion(v_avg, w_avg)
                self.space.step(h_try)
                self._read()
                pos, ang = self.positions, self.angles
                v = self.velocities - v_avg + v_end
                if not self._all_balls:
                    w = w_end + (self.angular_velocities - w_avg)
            accepted += 1
            t += h_try
            g_prev, h_prev = grad, h_try
            if np.abs(pos - end).max() <= 1e-12 and (self._all_balls or np.abs(ang - end_ang).max() <= 1e-12):
                a0, al0 = a1, al1
            else:  # a contact moved a body: the force at its actual pose
                a0, al0 = self._accelerations(actuation, pos, ang)
            grow = 4.0 if err <= 0.0 else min(4.0, 0.9 * (tol / err) ** (1.0 / 3.0))
            h = min(h_cap, max(h_min, h_try * grow, h if h_try < h else 0.0))
        self._h_next = h
        self.positions, self.angles = pos.copy(), ang.copy()
        self.velocities = v.copy()
        if not self._all_balls:
            self.angular_velocities = w.copy()
        self.last_substeps, self.last_rejected = accepted, rejected
        self._g_prev, self._gain_prev, self._dt_prev = g_prev, actuation.gain, h_prev

    def _one_call_step(self, actuation: Actuation, duration: float, io: _BatchIO, moves: bool) -> np.ndarray:
        """:meth:`step` on the compiled path with one-call sub-steps, as one compiled call
        (:func:`magman_env.physics.compiled.engine_step`: in coils mode the start force, then the sub-step count,
        the carried grad|B|, the sub-steps with pymunk's exchange and step, the state read back): the same
        arithmetic and pymunk calls as :meth:`_substeps_fused` after :meth:`substeps_for`, without a Python call
        between them (``moves``: coils mode). Returns the planar coil force at the step's start (N; coils mode a
        new array, forces mode the requested forces, as :meth:`step`)."""
        k, vec, sca = self._kernels, self._vec, self._sca
        base, cap = self.substep_plan(duration)
        coils_t, gain, m_active, balls, owner, bodies, mvec, msca, drive = self._kernel_drive(actuation, moves)
        if moves:
            assert isinstance(actuation, CoilActuation)
            start, gains = actuation.start_drive, actuation.gain
            has_prev = self._g_prev is not None and self._gain_prev is not None
        else:
            start, gains, has_prev = drive, gain, False
        io.check()
        space = io.space
        space._locked = True
        try:
            n = k.engine_step(moves, duration, base, self.max_travel, cap, self._inv_mass, has_prev, gains,
                              self._gain_prev if has_prev else gains, self._dt_prev,
                              self.positions, self.angles, self.velocities, self.angular_velocities,
                              self._g_prev if has_prev else self._k_gprev, start.force, start.torque, start.normal,
                              start.grad_b, io.cp_step, io.cp_each, io.space_addr, io.get_addr, io.read_addr,
                              io.set_addr, io.write_addr, io.read_fnum, io.read_inum, io.out_num,
                              int(io.out_num[0]), io.state, self._stride, self._rows, self._k_cols, vec, sca,
                              self._all_balls, self.with_eddy, coils_t, gain, m_active, balls, owner, bodies, mvec,
                              msca, drive.force, drive.torque, drive.normal, drive.grad_b, self._body, self._motion,
                              self._k_vcol, self._k_wcol, self._direct, self._ptrs, self._offsets)
        finally:
            space._locked = False
        if pending(space):
            raise RuntimeError("a collision handler changed the space during a step; RigidEngine's compiled "
                               "sub-steps do not handle that")
        self.last_substeps, self.last_rejected = n, 0
        self._take_state()
        if moves:
            self._g_prev, self._gain_prev, self._dt_prev = vec[k.V_GPREV].copy(), gains, duration / n
        self.time += duration
        return start.force.copy() if moves else start.force

    def _substeps_fused(self, actuation: Actuation, n: int, dt: float, moves: bool,
                        g_prev: np.ndarray | None) -> np.ndarray | None:
        """:meth:`_substeps_compiled` with each sub-step's arithmetic in one compiled call
        (:func:`magman_env.physics.compiled.substep`: the last sub-step's state read back from pymunk, the
        drive at the midpoint, the end and mean velocities, the motion record) and pymunk driven from Python
        through :class:`_BatchIO` (``Space.step`` where it has bookkeeping to do, as at a space's first step;
        otherwise :meth:`step` makes the whole control step one compiled call, :meth:`_one_call_step`); the
        same scheme and arithmetic. Returns grad|B| at the last sub-step's midpoint (a new array) in coils mode,
        else None."""
        k, io = self._kernels, self._io
        vec, sca = self._vec, self._sca
        use_prev = g_prev is not None
        k.load_state(self.positions, self.angles, self.velocities, self.angular_velocities,
                     g_prev if use_prev else self._k_gprev, use_prev, vec, sca)
        coils_t, gain, m_active, balls, owner, bodies, mvec, msca, drive = self._kernel_drive(actuation, moves)
        force, torque, normal, grad = drive.force, drive.torque, drive.normal, drive.grad_b
        io.check()
        rec, stride, rows, cols = io.state, self._stride, self._rows, self._k_cols
        all_balls, eddy, body, motion, vcol, wcol = (self._all_balls, self.with_eddy, self._body, self._motion,
                                                     self._k_vcol, self._k_wcol)
        for s in range(n):
            k.substep(s > 0, rec, stride, rows, cols, vec, sca, moves, use_prev, all_balls, eddy, dt, coils_t, gain,
                      m_active, balls, owner, bodies, mvec, msca, force, torque, normal, grad, body, motion, vcol,
                      wcol)
            use_prev = use_prev or moves
            io.advance(dt)
        k.gather_rows(rec, stride, rows, cols, vec, sca)
        self._take_state()
        return vec[k.V_GPREV].copy() if moves else None

    def _kernel_drive(self, actuation: Actuation, moves: bool) -> tuple[Any, ...]:
        """What the compiled sub-step reads of the actuation: coils mode (``moves``) the powered coils, their
        gains and count, the bodies' tables, scratch and the Drive its results go into
        (:meth:`CoilActuation.kernel_inputs`); forces mode stand-ins for those and the step's constant drive."""
        if moves:
            return actuation.kernel_inputs()
        return (*self._no_coils, actuation.drive(self.positions, self.angles))

    def _take_state(self) -> None:
        """The pose and velocities the compiled sub-steps left in the state arrays, as the engine's own (new
        arrays: they outlive the next step, which overwrites the state arrays)."""
        k, vec, sca = self._kernels, self._vec, self._sca
        self.positions, self.angles = vec[k.V_POS].copy(), sca[k.S_ANG].copy()
        self.velocities = vec[k.V_V].copy()
        if not self._all_balls:
            self.angular_velocities = sca[k.S_W].copy()

    def _substeps_compiled(self, actuation: Actuation, n: int, dt: float, moves: bool,
                           g_prev: np.ndarray | None) -> np.ndarray | None:
        """The sub-step loop of :meth:`step` on the compiled kernels: the same scheme and arithmetic as the
        numpy loop, with every per-body array in buffers owned by the engine. Returns grad|B| at the last
        sub-step's midpoint (a new array) in coils mode, else None."""
        k = self._kernels
        pos, ang, vel, omg = self._k_state
        mid, mid_ang = self._k_mid
        v_end, w_end, v_avg, w_avg = self._k_out
        v, w = self._k_vw
        np.copyto(pos, self.positions)
        np.copyto(ang, self.angles)
        np.copyto(v, self.velocities)
        np.copyto(w, self.angular_velocities)
        use_prev = g_prev is not None
        if use_prev:
            np.copyto(self._k_gprev, g_prev)
        rows, stride, count = self._rows, self._stride, self._n_rows * self._stride
        for _ in range(n):
            if moves:
                k.midpoint(pos, ang, v, w, 0.5 * dt, mid, mid_ang)
                drive = actuation.drive(mid, ang if self._all_balls else mid_ang)
            else:
                drive = actuation.drive(pos, ang)
            k.advance(v, w, drive.force, drive.torque, drive.normal, drive.grad_b, self._k_gprev, use_prev, 1.0, dt,
                      self._body, self.with_eddy, v_end, w_end, v_avg, w_avg)
            if moves:
                np.copyto(self._k_gprev, drive.grad_b)
                use_prev = True
            k.scatter_motion(self._motion, rows, self._k_vcol, self._k_wcol, v_avg, w_avg)
            pb.set_space_bodies(self.space, _MOTION, self._out)
            self.space.step(dt)
            self._buf.clear()
            pb.get_space_bodies(self.space, _STATE, self._buf)
            rec = np.frombuffer(self._buf.float_buf(), dtype=np.float64, count=count)
            k.gather_state(rec, stride, rows, self._k_cols, v_end, w_end, v_avg, w_avg, pos, ang, vel, omg, v, w)
        self.positions, self.angles = pos.copy(), ang.copy()
        self.velocities = v.copy()
        self.angular_velocities = w.copy() if not self._all_balls else self.angular_velocities
        return self._k_gprev.copy() if moves else None

    def _advance(self, v: np.ndarray, w: np.ndarray, drive: Drive, dt: float, g_prev: np.ndarray | None = None,
                 ratio: float = 1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Velocities at the end of a sub-step and the mean velocities over it, for a drive held constant.

        Every body obeys dv/dt = (F - R u) / m - beta v (and d(omega)/dt = tau / I - beta omega), with
        u the direction of motion (of F from rest), R the rolling resistance C_rr F_N of free balls and beta
        their eddy rate C_eddy |u . grad|B|| / m (model.md 3) or a polygon's casing rate k (model.md 4). With the
        drive, u and beta constant this is linear and solved exactly:
        v(dt) = v e^{-beta dt} + a dt phi1, mean velocity v phi1 + a dt phi2,
        phi1 = (1 - e^{-z}) / z, phi2 = (z - 1 + e^{-z}) / z^2, z = beta dt.
        u and beta are taken at the half step (predicted by an explicit half step; the direction needs only
        first order for the scheme to be second order), keeping the starting direction where the ball would
        already have turned back. A ball at rest stays at rest while |F| <= R (static friction); balls that
        turn back within the sub-step go to :meth:`_reverse`. ``g_prev`` is grad|B| at the previous
        sub-step's midpoint; ``ratio`` = 2 dt / (dt_prev + dt) rescales its difference to this one's where the
        two sub-steps differ in length (error control). Written per component: these are (n,) arrays
        and numpy's per-call overhead, not arithmetic, is the cost.
        """
        vt, gt = v.T, drive.grad_b.T  # (2, n) views: one numpy call does both components
        im = self._inv_mass
        af = drive.force.T * im  # m/s^2
        speed = np.sqrt(vt[0] * vt[0] + vt[1] * vt[1])  # not np.hypot: the compiled path's sqrt, 2x faster
        moving = speed > 0.0
        # direction at the half step: eddy damping and rolling resistance act along v and cannot turn it,
        # so v + (F / m) dt / 2 predicts it to first order, which is all a second-order scheme needs
        ht = vt + af * (0.5 * dt)
        hs = np.sqrt(ht[0] * ht[0] + ht[1] * ht[1])
        ahead = ((ht * vt).sum(axis=0) > 0.0) | ~moving
        if ahead.all() and (hs > 0.0).all():
            ut = ht / hs
        else:
            # a ball that turns back within the first half keeps its starting direction (see _reverse)
            use_h = ahead & (hs > 0.0)
            ut = np.where(use_h, ht / np.where(use_h, hs, 1.0), vt / np.where(moving, speed, 1.0))
        resist = self._rolling * drive.normal * im  # m/s^2, zero for polygons
        if self.with_eddy:
            sigma = (ut * gt).sum(axis=0)
            if g_prev is None:
                mean_abs = np.abs(sigma)
            else:
                prev = (ut * g_prev.T).sum(axis=0)
                if ratio != 1.0:
                    prev = sigma + (prev - sigma) * ratio
                mean_abs = _mean_abs_linear(sigma, prev)
            beta = self._casing + self._eddy_rate * mean_abs
        else:
            beta = self._casing
        at = af - resist * ut
        phi1, phi2, decay = _phi(beta * dt)
        et = vt * decay + at * (dt * phi1)
        mt = vt * phi1 + at * (dt * phi2)
        weak = np.sqrt(af[0] * af[0] + af[1] * af[1]) <= resist
        held = ~moving & weak
        if held.any():
            et = np.where(held, 0.0, et)
            mt = np.where(held, 0.0, mt)
        turned = moving & ((et * ut).sum(axis=0) < 0.0)
        if turned.any():
            et, mt = self._reverse(turned, vt, et, mt, ut, at, speed, beta, resist, weak, dt)
        if self._all_balls:
            return et.T, w, mt.T, w
        alpha = drive.torque * self._inv_moment
        return et.T, w * decay + alpha * (dt * phi1), mt.T, w * phi1 + alpha * (dt * phi2)

    @staticmethod
    def _reverse(turned: np.ndarray, vt: np.ndarray, et: np.ndarray, mt: np.ndarray, ut: np.ndarray,
                 at: np.ndarray, speed: np.ndarray, beta: np.ndarray, resist: np.ndarray, weak: np.ndarray,
                 dt: float) -> tuple[np.ndarray, np.ndarray]:
        """End and mean velocities ((2, n)) of bodies whose motion along u turns back within the sub-step.

        The motion along u stops at t_s = ln(1 + beta s / |a_u|) / beta (s the speed, a_u = a . u < 0);
        from there rolling resistance R pushes along +u instead of -u, so the rest of the sub-step gains
        2 R / m u over the one-law solution (exact for motion along a line; eddy damping, even in v, is
        unchanged). A ball whose drive is below the rolling threshold stays stopped after t_s (static
        friction): its end velocity is zero and its mean velocity covers the path up to t_s.
        """
        decel = np.maximum(-(at * ut).sum(axis=0), 1e-300)
        x = beta * speed / decel
        t_s = np.minimum(np.where(x < 1e-8, speed / decel, np.log1p(x) / np.where(beta > 0.0, beta, 1.0)), dt)
        rest = np.where(turned, dt - t_s, 0.0)
        q1, q2, _ = _phi(beta * rest)
        kick = (2.0 * resist * rest) * ut
        et = et + kick * q1
        mt = mt + kick * (rest * q2 / dt)
        stop = turned & weak
        if stop.any():
            ts = np.where(stop, t_s, 0.0)
            p1, p2, _ = _phi(beta * ts)
            et = np.where(stop, 0.0, et)
            mt = np.where(stop, (vt * p1 + at * (ts * p2)) * (ts / dt), mt)
        return et, mt


def _substep_error(a0: np.ndarray, am: np.ndarray, a1: np.ndarray, al0: np.ndarray, alm: np.ndarray,
                   al1: np.ndarray, radius: np.ndarray) -> float:
    """max over bodies of max(|a0 - am|, |a0 - 2 am + a1|), m/s^2, with the angular accelerations' terms
    (rad/s^2) times the body's radius (m): the error estimate of :meth:`RigidEngine._step_adaptive` without
    its factor h^2 / 6."""
    d1 = a0 - am
    d2 = d1 + (a1 - am)
    lin = np.maximum(np.hypot(d1[:, 0], d1[:, 1]), np.hypot(d2[:, 0], d2[:, 1]))
    e1 = al0 - alm
    e2 = e1 + (al1 - alm)
    spin = radius * np.maximum(np.abs(e1), np.abs(e2))
    return float(np.maximum(lin, spin).max())


def _mean_abs_linear(mid: np.ndarray, prev: np.ndarray) -> np.ndarray:
    """Mean of |sigma| over a sub-step where sigma varies linearly through ``mid`` at its centre, with the
    slope from ``prev`` one sub-step earlier. Where sigma crosses zero (a ball passing the field maximum,
    where grad|B| turns round) the mean is (s0^2 + s1^2) / (2 |s1 - s0|) instead of the midpoint's |mid|,
    which would miss the kink of |u . grad|B||; elsewhere it is |mid| (exact for linear sigma)."""
    delta = mid - prev
    s0 = mid - 0.5 * delta
    s1 = mid + 0.5 * delta
    cross = s0 * s1 < 0.0
    if not cross.any():
        return np.abs(mid)
    return np.where(cross, (s0 * s0 + s1 * s1) / (2.0 * np.where(cross, np.abs(delta), 1.0)), np.abs(mid))


def _phi(z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """phi1(z) = (1 - e^{-z}) / z, phi2(z) = (z - 1 + e^{-z}) / z^2 and e^{-z}, accurate down to z = 0.

    Below z = 1e-3 the series to z^3 is used (its truncation error, z^4 / 120, is below 1e-14); above it
    1 - e^{-z} loses at most 1e-13 of its value."""
    decay = np.exp(-z)
    if z.min() >= 1e-3:
        em1 = 1.0 - decay
        phi1 = em1 / z
        return phi1, (1.0 - phi1) / z, decay
    z2 = z * z
    series1 = 1.0 - z / 2.0 + z2 / 6.0 - z2 * z / 24.0
    series2 = 0.5 - z / 6.0 + z2 / 24.0 - z2 * z / 120.0
    if z.max() < 1e-3:
        return series1, series2, decay
    small = z < 1e-3
    zs = np.where(small, 1.0, z)
    phi1 = (1.0 - decay) / zs
    return np.where(small, series1, phi1), np.where(small, series2, (1.0 - phi1) / zs), decay
