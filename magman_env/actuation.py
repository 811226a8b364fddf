"""Turn an action into the forces on the bodies, with the resistive inputs each mode implies (model.md 2, 3, 6).

An actuation is asked for a :class:`Drive` at each physics sub-step (coils mode: the force depends on where
the balls are) and tells the engine everything it needs: the driving force and torque on each body, the
normal force and the field-magnitude gradient that set rolling resistance and eddy damping of free balls.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from magman_env.actuators import ActuatorArray
from magman_env.physics import kernels
from magman_env.physics.coil_model import coil_drive, coil_interaction, field_gain, field_magnitude_gradient
from magman_env.physics.constants import FIELD_A, GRAVITY, VIRTUAL_COIL_DISTANCE
from magman_env.world import World

FloatArray = NDArray[np.float64]


@dataclass
class Drive:
    """Inputs of one physics sub-step, per body (n bodies).

    Attributes:
        force: (n, 2) planar driving force, N.
        torque: (n,) driving torque about the centre of mass, N m.
        normal: (n,) normal force m g + sum |F_z|, N (rolling resistance of free balls).
        grad_b: (n, 2) gradient of the total field magnitude, T/m (eddy damping of free balls).
    """

    force: FloatArray
    torque: FloatArray
    normal: FloatArray
    grad_b: FloatArray


class CoilActuation:
    """Coils mode: the action is every coil's current in amperes (model.md 6)."""

    def __init__(self, arrays: list[ActuatorArray], world: World, with_eddy: bool = True) -> None:
        self.arrays = arrays
        self.world = world
        self.with_eddy = with_eddy
        self.split = np.cumsum([len(a) for a in arrays])[:-1]
        self.currents: list[FloatArray] = [np.zeros(len(a)) for a in arrays]
        self._weight = world.gravity_mass * GRAVITY
        # The identified law on every array: one fused pass over all coils (coil_drive), gains cached per step.
        self._fused = all(a.force_function is coil_interaction for a in arrays)
        self._coils = np.concatenate([a.positions for a in arrays])
        self._gain = np.zeros(len(self._coils))
        self._cg2: FloatArray | None = None
        self._no_torque = np.zeros(world.n)
        # Compiled path (physics.kernels): drive() writes into these buffers and returns the same Drive.
        self._kernels = kernels.kernels() if self._fused and kernels.compiled() else None
        if self._kernels is not None:
            nb, n, m = len(world.c), world.n, len(self._coils)
            self._coils_t = np.zeros((2, m))  # m, the powered coils' centres first (compact_gains)
            self._active_gain = np.zeros(m)
            self._m_active = 0
            # per magnetic ball c, d, offset; per body weight and free-ball flag (physics.compiled's tables)
            self._ball_table = np.ascontiguousarray(np.column_stack([world.c, world.d, world.offset]))
            self._body_table = np.ascontiguousarray(np.stack([self._weight, world.is_ball.astype(np.float64)]))
            self._mvec, self._msca = np.zeros((3, nb, 2)), np.zeros((2, nb))
            self._buf_drive = Drive(np.zeros((n, 2)), np.zeros(n), np.zeros(n), np.zeros((n, 2)))
            self._start = Drive(np.zeros((n, 2)), np.zeros(n), np.zeros(n), np.zeros((n, 2)))
            self._ball_force, self._ball_fz = np.zeros((nb, 2)), np.zeros(nb)
            self._ball_normal, self._ball_grad, self._ball_weight = np.zeros(nb), np.zeros((nb, 2)), np.zeros(nb)

    @property
    def compiled(self) -> bool:
        """True when :meth:`drive` runs the compiled kernel (and reuses its arrays from call to call)."""
        return self._kernels is not None

    def set_action(self, currents: FloatArray) -> None:
        """Currents (M,) in amperes, already saturated to each coil's range."""
        self.currents = np.split(currents, self.split) if len(self.split) else [currents]
        if self._kernels is not None:
            self._gain = np.empty(len(self._coils))  # a new array: engines keep the previous one to compare
            self._m_active = self._kernels.compact_gains(np.ascontiguousarray(currents, dtype=np.float64),
                                                         self._coils, self._gain, self._coils_t, self._active_gain)
            return
        self._gain = field_gain(currents)
        self._cg2 = self.world.c[:, None] * (self._gain * self._gain)[None, :] if self._fused else None

    @property
    def coils(self) -> FloatArray:
        """(M, 2) centres of every coil of every array, m, in action order."""
        return self._coils

    @property
    def current_vector(self) -> FloatArray:
        """(M,) current of every coil, A, in action order."""
        return np.concatenate(self.currents)

    @property
    def gain(self) -> FloatArray:
        """Field gains f(i) of every coil for the current action (M,), dimensionless."""
        return self._gain

    def magnetic_force(self, positions: FloatArray, angles: FloatArray) -> FloatArray:
        """(n, 2) planar coil force on each body, N (no resistances)."""
        w = self.world
        if self._kernels is not None:
            d = self._start
            self._kernels.coil_bodies(positions, angles, w.all_balls, False, self._coils_t, self._active_gain,
                                      self._m_active, self._ball_table, w.owner, self._body_table, self._mvec,
                                      self._msca, d.force, d.torque, d.normal, d.grad_b)
            return d.force.copy()
        mag = w.magnetic_positions(positions, angles)
        if self._fused:
            return w.gather(coil_drive(mag, self._coils, self._gain, w.c, w.d, False, self._cg2)[0])
        force = sum(a.force_function(mag, a.positions, i, w.c, w.d, False).force
                    for a, i in zip(self.arrays, self.currents, strict=True))
        return w.gather(force)

    def force_and_stiffness(self, positions: FloatArray, angles: FloatArray) -> tuple[FloatArray, FloatArray]:
        """:meth:`magnetic_force` and the (n,) stiffness scale of the coil force on each body, N/m, from one
        pass over the coils: sum over coils of f^2 |c| / s^3 = |F_z| / d (model.md 2; the exact stiffness over
        a lone coil's centre). The stiffness is zero for custom force laws (no refinement)."""
        w = self.world
        if not self._fused:
            return self.magnetic_force(positions, angles), np.zeros(w.n)
        mag = w.magnetic_positions(positions, angles)
        if self._kernels is not None:
            force, fz = self._compiled_force(mag).copy(), self._ball_fz
        else:
            force, fz, _ = coil_drive(mag, self._coils, self._gain, w.c, w.d, False, self._cg2)
        return w.gather(force), w.gather(np.abs(fz) / w.d)

    def _compiled_force(self, mag: FloatArray) -> FloatArray:
        """Planar force (B, 2) N on the magnetic balls at ``mag`` (and F_z into its buffer) by the compiled
        kernel, without the field; the returned array is a buffer, overwritten by the next call."""
        w = self.world
        self._kernels.coil_drive(mag, self._coils_t, self._active_gain, self._m_active, w.c, w.d, self._ball_weight,
                                 False, self._ball_force, self._ball_fz, self._ball_normal, self._ball_grad)
        return self._ball_force

    def kernel_inputs(self) -> tuple[Any, ...]:
        """What :func:`magman_env.physics.compiled.substep` needs of the coils on the compiled path, for the
        present action: powered coils (2, M) m, their gains, their count, the balls' and bodies' tables, the
        magnetic balls' scratch and the Drive its results go into (the one :meth:`drive` returns)."""
        return (self._coils_t, self._active_gain, self._m_active, self._ball_table, self.world.owner,
                self._body_table, self._mvec, self._msca, self._buf_drive)

    @property
    def start_drive(self) -> Drive:
        """The Drive :meth:`magnetic_force` fills on the compiled path (the force at a control step's start;
        compiled engines fill it too, :func:`magman_env.physics.compiled.engine_step`), overwritten by the next."""
        return self._start

    def drive(self, positions: FloatArray, angles: FloatArray) -> Drive:
        """Forces of all coils on all bodies at this configuration.

        On the compiled path (:attr:`compiled`) the Drive and its arrays are the same objects at every call,
        overwritten by the next one: copy what must outlive it.
        """
        w = self.world
        if self._kernels is not None:
            d = self._buf_drive
            self._kernels.coil_bodies(positions, angles, w.all_balls, self.with_eddy, self._coils_t,
                                      self._active_gain, self._m_active, self._ball_table, w.owner,
                                      self._body_table, self._mvec, self._msca, d.force, d.torque, d.normal,
                                      d.grad_b)
            return d
        mag = w.magnetic_positions(positions, angles)
        if self._fused:
            force, fz, grad_or_none = coil_drive(mag, self._coils, self._gain, w.c, w.d, self.with_eddy,
                                                 self._cg2)
            grad = grad_or_none if grad_or_none is not None else np.zeros_like(mag)
            return self._assemble(angles, force, fz, grad)
        force = np.zeros_like(mag)
        fz = np.zeros(len(mag))
        field = np.zeros((len(mag), 3))
        jac = np.zeros((len(mag), 3, 2))
        have_field = False
        for arr, cur in zip(self.arrays, self.currents, strict=True):
            inter = arr.force_function(mag, arr.positions, cur, w.c, w.d, self.with_eddy)
            force += inter.force
            fz += inter.force_z
            if inter.field is not None and inter.jacobian is not None:
                field += inter.field
                jac += inter.jacobian
                have_field = True
        grad = field_magnitude_gradient(field, jac) if have_field else np.zeros_like(mag)
        return self._assemble(angles, force, fz, grad)

    def _assemble(self, angles: FloatArray, force: FloatArray, fz: FloatArray, grad: FloatArray) -> Drive:
        """Per-magnetic-ball force, vertical force and grad|B| gathered onto the bodies."""
        w = self.world
        if w.all_balls:
            return Drive(force, self._no_torque, self._weight + np.abs(fz), grad)
        arm = w.rotated_offsets(angles)
        torque = w.gather(arm[:, 0] * force[:, 1] - arm[:, 1] * force[:, 0])
        # Resistances of carried balls are folded into the polygon's casing damping (model.md 4).
        normal = self._weight + np.where(w.is_ball, np.abs(w.gather(fz)), 0.0)
        return Drive(w.gather(force), torque, normal, np.where(w.is_ball[:, None], w.gather(grad), 0.0))


class ForceActuation:
    """Forces mode: the action is the desired planar force on every body (model.md 6).

    The resistances need F_z and grad|B|, which a bare force does not give. As the source does (seed
    eq. 3.4-3.16), they are taken from one virtual coil at distance l = pitch / 2 in the direction of the
    force: F_z = (d / l) |F|; with s = l^2 + d^2 and f^2 = |F| s^3 / (|c| l), |B| = a f / s and
    grad|B| = 2 a f l / s^2 along the force.
    """

    def __init__(self, world: World, distance: float = VIRTUAL_COIL_DISTANCE) -> None:
        self.world = world
        self.distance = distance
        # A body's "ball constants" for the virtual coil: the free ball's own; for polygons unused.
        first = np.searchsorted(world.owner, np.arange(world.n))
        self._c = np.abs(world.c[first])
        self._d = world.d[first]
        self._weight = world.gravity_mass * GRAVITY
        self.forces = np.zeros((world.n, 2))
        self._drive: Drive | None = None
        # Compiled path (physics.kernels): drive() fills these buffers (the same Drive arrays every step).
        self._kernels = kernels.kernels() if kernels.compiled() else None
        if self._kernels is not None:
            self._free = world.is_ball.astype(np.float64)
            self._no_torque = np.zeros(world.n)
            self._normal, self._grad = np.zeros(world.n), np.zeros((world.n, 2))

    def set_action(self, forces: FloatArray) -> None:
        """Forces (n, 2) in newtons, already saturated."""
        self.forces = forces if self._kernels is None else np.ascontiguousarray(forces, dtype=np.float64)
        self._drive = None

    def magnetic_force(self, positions: FloatArray, angles: FloatArray) -> FloatArray:
        """The requested force, N: forces mode assumes the coils deliver it."""
        return self.forces

    def drive(self, positions: FloatArray, angles: FloatArray) -> Drive:
        """The same drive at every sub-step of the control step (the force is held constant). On the compiled
        path its normal and grad|B| arrays are reused by the next control step's drive."""
        if self._drive is None and self._kernels is not None:
            self._kernels.force_drive(self.forces, self._free, self._c, self._d, self._weight, self.distance,
                                      self._normal, self._grad)
            self._drive = Drive(self.forces, self._no_torque, self._normal, self._grad)
        if self._drive is None:
            forces = self.forces
            mag = np.hypot(forces[:, 0], forces[:, 1])
            l_, d = self.distance, self._d
            s = l_ * l_ + d * d
            f = np.sqrt(mag * s**3 / (self._c * l_))
            grad_mag = 2.0 * FIELD_A * f * l_ / (s * s)
            unit = forces / np.where(mag > 0.0, mag, 1.0)[:, None]
            ball = self.world.is_ball
            self._drive = Drive(
                force=forces,
                torque=np.zeros(self.world.n),
                normal=self._weight + np.where(ball, (d / l_) * mag, 0.0),
                grad_b=np.where(ball[:, None], unit * grad_mag[:, None], 0.0),
            )
        return self._drive


Actuation = CoilActuation | ForceActuation
__all__ = ["Actuation", "CoilActuation", "Drive", "ForceActuation"]
