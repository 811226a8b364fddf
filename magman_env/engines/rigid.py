"""Rigid-body dynamics on pymunk (SPEC 3-5): masses, rolling resistance, eddy damping, polygon casing
friction, restitution, friction and walls.

One physics sub-step of length dt:

1. the actuation gives the drive at the current configuration (coils mode: at the balls' positions);
2. velocities take the driving impulse: v += dt F / m, omega += dt tau / I;
3. dissipation, applied exactly so it can only remove energy:
   free balls: eddy damping is linear in v (F = -C_eddy |v_hat . grad|B|| v), integrated as
   v *= exp(-beta dt); rolling resistance then removes C_rr F_N dt / m_eff of speed, never reversing it,
   so a ball at rest stays at rest while the net force is below C_rr F_N (static friction, SPEC 3);
   polygons: v, omega *= exp(-k dt) (SPEC 4);
4. pymunk resolves contacts and walls and integrates positions.

State moves in and out of pymunk through ``pymunk.batch``; nothing loops in Python over bodies.
"""

from __future__ import annotations

import math

import numpy as np
import pymunk
import pymunk.batch as pb

from magman_env.actuation import Actuation
from magman_env.bodies import Ball
from magman_env.engines.base import Engine
from magman_env.physics.constants import (
    BALL_FRICTION,
    BALL_RESTITUTION,
    C_EDDY,
    COLLISION_SLOP,
    POLYGON_FRICTION,
    POLYGON_RESTITUTION,
)
from magman_env.world import World

_STATE = pb.BodyFields.POSITION | pb.BodyFields.ANGLE | pb.BodyFields.VELOCITY | pb.BodyFields.ANGULAR_VELOCITY
_MOTION = pb.BodyFields.VELOCITY | pb.BodyFields.ANGULAR_VELOCITY
_WALL_THICKNESS = 0.5  # m; walls far thicker than any step can cross, so nothing tunnels out
COLLISION_BIAS = 1e-6  # fraction of an overlap left after 1 s (pymunk default 0.9 ** 60 = 1.8e-3)
# Decision (SPEC 5 is silent on the walls): the frame behaves like a ball in contacts.
WALL_RESTITUTION = BALL_RESTITUTION
WALL_FRICTION = BALL_FRICTION
BALL_TYPE, POLYGON_TYPE, WALL_TYPE = 1, 2, 3


def _material(shape: pymunk.Shape, restitution: float, friction: float, kind: int) -> None:
    """pymunk multiplies the two shapes' values; storing square roots makes a contact of equal materials get
    exactly their restitution, and every contact Box2D's friction sqrt(f_a f_b) (the source's engine)."""
    shape.elasticity = math.sqrt(restitution)
    shape.friction = math.sqrt(friction)
    shape.collision_type = kind


def _higher_restitution(arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
    """Mixed-material contacts use the higher restitution of the two (SPEC 5)."""
    a, b = arbiter.shapes
    arbiter.restitution = max(a.elasticity, b.elasticity) ** 2


def _columns(fields: pb.BodyFields) -> tuple[int, dict[pb.BodyFields, int]]:
    layout = pb.get_body_layout(fields)
    names = [pb.BodyFields.POSITION, pb.BodyFields.ANGLE, pb.BodyFields.VELOCITY, pb.BodyFields.ANGULAR_VELOCITY]
    return layout.float_stride, {f: layout[f][0] for f in names if f in fields}


class RigidEngine(Engine):
    """pymunk engine with ``dt`` the nominal physics step (s).

    Args:
        world: the bodies.
        width, height: arena in metres; walls on all four sides.
        dt: nominal physics step, s (1/200 coils mode, 1/50 forces mode).
        max_travel: fraction of the smallest body radius a body may travel in one sub-step; faster motion
            splits the step further so that bodies cannot pass through each other (SPEC 6).
        with_eddy: apply eddy-current damping (on by default).
    """

    def __init__(self, world: World, width: float, height: float, dt: float, max_travel: float = 0.5,
                 with_eddy: bool = True, max_substeps: int = 64) -> None:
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
        self._buf = pb.Buffer()  # state read back from pymunk
        self._out = pb.Buffer()  # velocities written into pymunk
        self._stride, self._col = _columns(_STATE)
        self._mstride, self._mcol = _columns(_MOTION)
        self._rows = self._body_rows()
        self._motion = np.zeros((self._n_rows, self._mstride))  # rows of static bodies stay zero

    # --- construction ------------------------------------------------------------------------------
    def _add_walls(self) -> None:
        w, h, t = self.width, self.height, _WALL_THICKNESS
        static = self.space.static_body
        boxes = [((-t, -t), (w + t, 0.0)), ((-t, h), (w + t, h + t)), ((-t, 0.0), (0.0, h)), ((w, 0.0), (w + t, h))]
        for (x0, y0), (x1, y1) in boxes:
            wall = pymunk.Poly(static, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
            _material(wall, WALL_RESTITUTION, WALL_FRICTION, WALL_TYPE)
            self.space.add(wall)
        for pair in ((BALL_TYPE, POLYGON_TYPE), (POLYGON_TYPE, WALL_TYPE)):
            self.space.on_collision(*pair, pre_solve=_higher_restitution)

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
        for b, p, v, a in zip(self._bodies, self.positions, self.velocities, self.angles, strict=True):
            b.position = (float(p[0]), float(p[1]))
            b.velocity = (float(v[0]), float(v[1]))
            b.angle = float(a)
            b.angular_velocity = 0.0
            self.space.reindex_shapes_for_body(b)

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
        p, a, v, w = (self._col[f] for f in (pb.BodyFields.POSITION, pb.BodyFields.ANGLE,
                                             pb.BodyFields.VELOCITY, pb.BodyFields.ANGULAR_VELOCITY))
        self.positions = rec[:, p:p + 2].copy()
        self.angles = rec[:, a].copy()
        self.velocities = rec[:, v:v + 2].copy()
        self.angular_velocities = rec[:, w].copy()

    def _write_motion(self, velocities: np.ndarray, angular: np.ndarray) -> None:
        v, w = self._mcol[pb.BodyFields.VELOCITY], self._mcol[pb.BodyFields.ANGULAR_VELOCITY]
        self._motion[self._rows, v:v + 2] = velocities
        self._motion[self._rows, w] = angular
        self._out.set_float_buf(self._motion.reshape(-1))
        pb.set_space_bodies(self.space, _MOTION, self._out)

    # --- dynamics ----------------------------------------------------------------------------------
    def substeps_for(self, duration: float, force: np.ndarray) -> int:
        """Sub-steps needed so no body travels more than ``max_travel`` in one (at least duration / dt)."""
        base = max(1, round(duration / self.dt))
        speed = np.sqrt((self.velocities**2).sum(axis=1)) + np.sqrt((force**2).sum(axis=1)) * self._inv_mass * duration
        travel = float(speed.max()) * duration / base
        extra = math.ceil(travel / self.max_travel) if travel > self.max_travel else 1
        return base * min(extra, max(1, self.max_substeps // base))

    def step(self, actuation: Actuation, duration: float) -> np.ndarray:
        drive = actuation.drive(self.positions, self.angles)
        start_force = drive.force
        n = self.substeps_for(duration, drive.force)
        dt = duration / n
        for k in range(n):
            if k > 0:
                drive = actuation.drive(self.positions, self.angles)
            v = self.velocities + (dt * drive.force) * self._inv_mass[:, None]
            w = self.angular_velocities + dt * drive.torque * self._inv_moment
            v = self._dissipate(v, drive.normal, drive.grad_b, dt)
            if self._poly.any():
                decay = np.exp(-self.world.damping * dt)
                v = np.where(self._poly[:, None], v * decay[:, None], v)
                w = w * decay
            self._write_motion(v, w)
            self.space.step(dt)
            self._read()
        self.time += duration
        return start_force

    def _dissipate(self, v: np.ndarray, normal: np.ndarray, grad_b: np.ndarray, dt: float) -> np.ndarray:
        """Eddy damping and rolling resistance of free balls (SPEC 3); polygons pass through unchanged."""
        speed = np.sqrt((v * v).sum(axis=1))
        moving = speed > 0.0
        unit = v / np.where(moving, speed, 1.0)[:, None]
        new_speed = speed
        if self.with_eddy:
            beta = C_EDDY * np.abs((unit * grad_b).sum(axis=1)) * self._inv_mass
            new_speed = new_speed * np.exp(-beta * dt)
        new_speed = np.maximum(new_speed - self.world.rolling * normal * self._inv_mass * dt, 0.0)
        new_speed = np.where(self._ball, new_speed, speed)
        return unit * new_speed[:, None]
