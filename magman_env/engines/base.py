"""What every engine holds and does: the true state of the bodies, advanced one control step at a time."""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np
from numpy.typing import NDArray

from magman_env.actuation import Actuation
from magman_env.world import World

FloatArray = NDArray[np.float64]


class Engine(ABC):
    """True state of n bodies: positions (n, 2) m, angles (n,) rad, velocities (n, 2) m/s, angular
    velocities (n,) rad/s; ``time`` in s."""

    def __init__(self, world: World, width: float, height: float) -> None:
        self.world = world
        self.width = width
        self.height = height
        self.positions = np.zeros((world.n, 2))
        self.angles = np.zeros(world.n)
        self.velocities = np.zeros((world.n, 2))
        self.angular_velocities = np.zeros(world.n)
        self.time = 0.0

    def reset(self, positions: FloatArray, velocities: FloatArray, angles: FloatArray | None = None) -> None:
        """Place the bodies; angles default to zero, angular velocities are zero."""
        self.positions = np.array(positions, dtype=np.float64).reshape(self.world.n, 2)
        self.velocities = np.array(velocities, dtype=np.float64).reshape(self.world.n, 2)
        self.angles = np.zeros(self.world.n) if angles is None else np.array(angles, dtype=np.float64)
        self.angular_velocities = np.zeros(self.world.n)
        self.time = 0.0

    @abstractmethod
    def step(self, actuation: Actuation, duration: float) -> FloatArray:
        """Advance the state by ``duration`` seconds (one control step) under ``actuation``.

        Returns the (n, 2) planar actuator force on each body at the start of the step, N.
        """
