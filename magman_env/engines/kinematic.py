"""No dynamics (``simulate_dynamics=False``, seed 3.2.5, SPEC 6): each step moves each ball by a
displacement proportional to the force it would feel, clipped to the arena. Balls only, no collisions."""

from __future__ import annotations

import numpy as np

from magman_env.actuation import Actuation
from magman_env.engines.base import Engine
from magman_env.physics.constants import KINEMATIC_GAIN
from magman_env.world import World


class KinematicEngine(Engine):
    """Displacement = ``gain`` (m/N) * force per control step; the velocity reported is displacement / step."""

    def __init__(self, world: World, width: float, height: float, gain: float = KINEMATIC_GAIN) -> None:
        if not world.is_ball.all():
            raise ValueError("simulate_dynamics=False supports balls only (seed 3.2.5); remove the polygons")
        super().__init__(world, width, height)
        self.gain = gain
        r = world.radius[:, None]
        self._low = np.broadcast_to(r, (world.n, 2)).copy()
        self._high = np.stack([width - world.radius, height - world.radius], axis=1)

    def step(self, actuation: Actuation, duration: float) -> np.ndarray:
        force = actuation.magnetic_force(self.positions, self.angles)
        new = np.minimum(np.maximum(self.positions + self.gain * force, self._low), self._high)
        self.velocities = (new - self.positions) / duration
        self.positions = new
        self.time += duration
        return force
