"""magman_env: the MagMan magnetic manipulation platform as Gymnasium environments.

``import magman_env`` registers every id; :data:`ENV_IDS` lists them. ``gym.make(id, **parameters)`` takes
the source's parameter names (see :class:`magman_env.core.MagManEnv`).
"""

from __future__ import annotations

import gymnasium as gym

from magman_env.actuators import ActuatorArray, grid_positions, magman_grid
from magman_env.bodies import (
    Ball,
    Ball10mm,
    Ball15mm,
    Ball20mm,
    Ball30mm,
    Polygon,
    RegularPolygon,
    Triangle,
)
from magman_env.core import MagManEnv

# id -> (entry point, max_episode_steps, default kwargs)
_REGISTRY: dict[str, tuple[str, int, dict[str, object]]] = {
    "MagMan/Position-v0": ("magman_env.envs.position:PositionEnv", 500, {}),
    "MagMan/CoilForce-v0": ("magman_env.envs.coil_force:CoilForceEnv", 100, {}),
    "MagMan/Shaping-v0": ("magman_env.envs.shaping:ShapingEnv", 200, {}),
    "MagMan/Mixing-v0": ("magman_env.envs.mixing:MixingEnv", 200, {}),
    "MagMan/Brownian-v0": ("magman_env.envs.brownian:BrownianEnv", 1000, {}),
}

for _id, (_entry, _steps, _kwargs) in _REGISTRY.items():
    if _id not in gym.registry:
        gym.register(id=_id, entry_point=_entry, max_episode_steps=_steps, kwargs=_kwargs)

ENV_IDS: tuple[str, ...] = tuple(_REGISTRY)

__all__ = [
    "ENV_IDS",
    "ActuatorArray",
    "Ball",
    "Ball10mm",
    "Ball15mm",
    "Ball20mm",
    "Ball30mm",
    "MagManEnv",
    "Polygon",
    "RegularPolygon",
    "Triangle",
    "grid_positions",
    "magman_grid",
]
