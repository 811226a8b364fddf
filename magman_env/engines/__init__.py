"""Two engines behind one interface: :class:`KinematicEngine` (no dynamics) and :class:`RigidEngine`."""

from magman_env.engines.base import Engine
from magman_env.engines.kinematic import KinematicEngine
from magman_env.engines.rigid import RigidEngine

__all__ = ["Engine", "KinematicEngine", "RigidEngine"]
