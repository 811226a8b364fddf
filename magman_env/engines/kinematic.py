"""No dynamics (``simulate_dynamics=False``, seed 3.2.5, model.md 6): each step moves each ball by a
displacement proportional to the force it would feel, clipped to the arena. Balls only, no collisions.

Two laws (``kinematic_law``):

- ``"model"`` (default): displacement = gain * F / max(1, gain * k) with F the force of model.md 2 (coils mode)
  or the requested force (forces mode) and k the local coil stiffness (sum over coils of f^2 |c| / s^3, the
  exact stiffness over a lone coil's centre and an upper bound of the radial stiffness elsewhere). Far from
  a powered coil gain * k < 1 and the step is the plain gain * F; near one the step is at most a Newton step
  towards the coil's centre, so every ball size settles over a powered coil without overshooting. (With the
  plain gain the 20 mm ball has gain * k = 2.0 over a coil at 0.44 A and hops around it forever.)
- ``"seed"``: the source's eq. 3.28, displacement = -K sum_m i_m (x - x_m) / |x - x_m|^3 with the currents
  i_m in amperes (attracting, as the coils do; the printed sign would repel), K = SEED_KINEMATIC_GAIN, and
  the displacement's length clipped to KINEMATIC_MAX_STEP. The rule is singular over a coil: a ball there
  hops around it, as in the source. Forces mode has no such rule and uses the requested force either way.

On the compiled path (:mod:`magman_env.physics.kernels`) the model's law and forces mode move the balls in one
kernel (:func:`magman_env.physics.compiled.kinematic_move`, the same arithmetic).
"""

from __future__ import annotations

import numpy as np

from magman_env.actuation import Actuation, CoilActuation
from magman_env.engines.base import Engine
from magman_env.physics import kernels
from magman_env.physics.constants import KINEMATIC_GAIN, KINEMATIC_MAX_STEP, SEED_KINEMATIC_GAIN
from magman_env.world import World

KINEMATIC_LAWS = ("model", "seed")


class KinematicEngine(Engine):
    """Displacement = ``gain`` (m/N) * force per control step (see the module docstring for the stiffness
    limit and the seed's law); the velocity reported is displacement / step."""

    def __init__(self, world: World, width: float, height: float, gain: float = KINEMATIC_GAIN,
                 law: str = "model") -> None:
        if not world.is_ball.all():
            raise ValueError("simulate_dynamics=False supports balls only (seed 3.2.5); remove the polygons")
        if law not in KINEMATIC_LAWS:
            raise ValueError(f"kinematic_law must be one of {KINEMATIC_LAWS}, got {law!r}")
        super().__init__(world, width, height)
        self.gain = gain
        self.law = law
        r = world.radius[:, None]
        self._low = np.broadcast_to(r, (world.n, 2)).copy()
        self._high = np.stack([width - world.radius, height - world.radius], axis=1)
        # compiled path (physics.kernels): the move of the model's law (and of forces mode) in one kernel
        self._kernels = kernels.kernels() if kernels.compiled() else None
        self._no_stiffness = np.zeros(world.n)

    def displacement(self, actuation: Actuation) -> tuple[np.ndarray, np.ndarray]:
        """(n, 2) displacement of this step, m, and the force it answers, N."""
        if not isinstance(actuation, CoilActuation):
            force = actuation.magnetic_force(self.positions, self.angles)
            return self.gain * force, force
        if self.law == "model":
            force, stiffness = actuation.force_and_stiffness(self.positions, self.angles)
            return (self.gain / np.maximum(1.0, self.gain * stiffness))[:, None] * force, force
        # the seed's eq. 3.28
        force = actuation.magnetic_force(self.positions, self.angles)
        rel = self.positions[:, None, :] - actuation.coils[None, :, :]
        dist = np.maximum(np.sqrt((rel * rel).sum(axis=2)), 1e-9)
        step = -SEED_KINEMATIC_GAIN * np.einsum("m,nmk->nk", actuation.current_vector, rel / dist[..., None] ** 3)
        length = np.sqrt((step * step).sum(axis=1))
        scale = np.minimum(1.0, KINEMATIC_MAX_STEP / np.where(length > 0.0, length, 1.0))
        return step * scale[:, None], force

    def step(self, actuation: Actuation, duration: float) -> np.ndarray:
        coils = isinstance(actuation, CoilActuation)
        if self._kernels is not None and (not coils or self.law == "model"):
            if coils:
                force, stiffness = actuation.force_and_stiffness(self.positions, self.angles)
            else:
                force, stiffness = actuation.magnetic_force(self.positions, self.angles), self._no_stiffness
            new, velocity = np.empty((self.world.n, 2)), np.empty((self.world.n, 2))
            self._kernels.kinematic_move(self.positions, force, stiffness, coils, self.gain, self._low, self._high,
                                         duration, new, velocity)
            self.positions, self.velocities = new, velocity
            self.time += duration
            return force
        step, force = self.displacement(actuation)
        new = np.minimum(np.maximum(self.positions + step, self._low), self._high)
        self.velocities = (new - self.positions) / duration
        self.positions = new
        self.time += duration
        return force
