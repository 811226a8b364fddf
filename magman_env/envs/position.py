"""Position control (SPEC 8; seed 4.2): drive each ball to its goal."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from magman_env.core import MagManEnv
from rewards.position import PositionReward, balls_done


class PositionEnv(MagManEnv):
    """Position control: move every ball to its goal and stop there.

    Registered as ``MagMan/Position-v0`` (forces mode, 1 ball, 500 steps = 10 s).

    ## Observation
    Per ball: (x, y, [vx, vy,] goal_x, goal_y), metres and m/s (seed eq. 4.3-4.4).

    ## Reward (``rewards.position.PositionReward``)
    -(1/N) sum_i (|x_i - goal_i| + |a_i|^2) + 1 per done ball + 10 when all are done; a ball is done within
    5 mm of its goal and slower than 0.01 m/s.

    ## Start and goals
    Balls placed at random without overlap, at rest; goals uniform in the arena at least ``goal_margin`` m
    from the walls. ``reset(options={"goals": (N, 2)})`` fixes them.

    ## Episode end
    Terminated with success when every ball is done; truncated after 500 steps.

    ## Arguments
    Every platform parameter (see :class:`MagManEnv`) plus ``goal_margin`` (m, default 0.02).
    """

    default_reward: ClassVar[object] = PositionReward
    task_columns: ClassVar[tuple[str, ...]] = ("goal_x", "goal_y")

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {**super().default_config(), "goal_margin": 0.02}

    def _task_option_names(self) -> tuple[str, ...]:
        return ("goals",)

    _done: np.ndarray

    def _task_reset(self, options: Mapping[str, Any]) -> None:
        if "goals" in options:
            self.goals = self._rows(options["goals"], "goals")
        else:
            m = float(self.config["goal_margin"])
            self.goals = self.np_random.uniform([m, m], [self.width - m, self.height - m],
                                                size=(len(self.active_idx), 2))

    def _task_columns(self) -> np.ndarray:
        return self.goals

    def _reward_context(self, action: np.ndarray) -> dict[str, Any]:
        ctx = super()._reward_context(action)
        ctx["goals"] = self.goals
        self._done = balls_done(self.engine.positions, self.engine.velocities, self.goals)
        ctx["balls_done"] = self._done
        return ctx

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        """Success (and termination) when every ball is within 5 mm of its goal and slower than 1 cm/s."""
        done = bool(self._done.all())
        return done, done

    def render_goals(self) -> np.ndarray | None:
        return self.goals
