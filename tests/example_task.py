"""An example of a new task in one small file: gather every ball near one shared point.

Registered by the test that uses it (``gym.register("MagManExample/Gather-v0",
entry_point="example_task:GatherEnv", max_episode_steps=200)``); the renderers, the Rerun recorder and the
PID need no edit: the goals reach them through the scene and the observation layout.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from magman_env.core import MagManEnv


class GatherReward:
    """Term ``distance``: mean distance of the balls to the shared point, m."""

    TERMS = ("distance",)
    DEFAULT_WEIGHTS: ClassVar[dict[str, float]] = {"distance": -1.0}

    def terms(self, ctx: Mapping[str, Any]) -> dict[str, float]:
        return {"distance": float(np.hypot(*(ctx["positions"] - ctx["point"]).T).mean())}


class GatherEnv(MagManEnv):
    """Gather: every ball to within 3 cm (on average) of one point drawn at reset. Observation per ball:
    (x, y, [vx, vy,] goal_x, goal_y), the goal being the shared point."""

    default_reward: ClassVar[object] = GatherReward
    task_columns: ClassVar[tuple[str, ...]] = ("goal_x", "goal_y")

    def _task_reset(self, options: Mapping[str, Any]) -> None:
        self.point = self.np_random.uniform(0.05, 0.15, 2)

    def _goals(self) -> np.ndarray:
        return np.tile(self.point, (len(self.active_idx), 1))

    def _task_columns(self) -> np.ndarray:
        return self._goals()

    def _reward_context(self, action: np.ndarray) -> dict[str, Any]:
        return {**super()._reward_context(action), "point": self.point}

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        return False, terms["distance"] < 0.03

    def _task_scene(self) -> dict[str, Any]:
        return {"goals": self._goals()}
