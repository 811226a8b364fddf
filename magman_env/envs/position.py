"""Position control (model.md 8; seed 4.2): drive each ball to its goal."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from magman_env.core import MagManEnv
from magman_env.physics import kernels
from rewards import total
from rewards.position import GOAL_TOLERANCE, SPEED_TOLERANCE, PositionReward, balls_done, goal_distances

#: Decision (issue 27): goals of different balls are at least their two radii apart, so every pair can rest on
#: its goals (seed 4.2 draws them uniformly; 3.5 % of 5-ball episodes had two goals under 5 mm apart, which no
#: controller can finish: two 15 mm balls cannot both be within 5 mm of them). Redraws per goal, then it stays.
GOAL_TRIES = 100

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
    from the walls, and never closer to a wall than the body's centre can come (a ball's radius, see
    :meth:`MagManEnv.wall_margin`), and two balls' goals at least their radii together apart (redrawn, see
    ``GOAL_TRIES``). ``reset(options={"goals": (N, 2)})`` fixes them; a goal the body cannot
    reach (outside the arena, or within that margin of a wall) raises ``ValueError``. A ``goal_margin`` of
    half the arena's smaller side or more leaves no room for goals and raises ``ValueError``.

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

    def __init__(self, render_mode: str | None = None, **config: Any) -> None:
        self._progress_kernel = kernels.kernels().goal_progress if kernels.compiled() else None
        super().__init__(render_mode=render_mode, **config)
        m = float(self.config["goal_margin"])
        if not 2.0 * m < min(self.width, self.height):
            raise ValueError(
                f"{type(self).__name__}: parameter 'goal_margin' = {m} m leaves no room for goals in the "
                f"{self.width} m x {self.height} m arena; allowed: 0 <= goal_margin < "
                f"{min(self.width, self.height) / 2.0} m (half the smaller side)")
        # per object: the larger of goal_margin and the closest its centre can come to a wall
        self._goal_margins = np.array([max(m, self.wall_margin(o)) for o in self.objects])

    def _task_option_names(self) -> tuple[str, ...]:
        return ("goals",)

    def _task_reset(self, options: Mapping[str, Any]) -> None:
        if "goals" in options:
            self.goals = self._rows(options["goals"], "goals")
            self.check_inside(self.goals, "goals")
        else:
            m = self._goal_margins[self.active_idx][:, None]
            self.goals = self.np_random.uniform(m, self._upper - m, size=(len(self.active_idx), 2))
            self._separate_goals(m)

    def _separate_goals(self, margins: np.ndarray) -> None:
        """Redraw each goal closer to an earlier one than the two bodies' radii together (they could not both
        rest on them), up to GOAL_TRIES times; a goal with no such room after that stays. One ball, or goals
        already apart, draw nothing more (the same episodes as before)."""
        radius = self.world.radius  # the episode's bodies, in active_idx order
        rng = self.np_random
        for i in range(1, len(self.goals)):
            reach = radius[:i] + radius[i]
            # per axis: two scalar draws give the doubles one draw of the (2,) bounds gives, in the same order
            low = float(margins[i, 0])  # margins: (n_active, 1)
            x_high, y_high = (self._upper - margins[i]).tolist()
            for _ in range(GOAL_TRIES):
                delta = self.goals[:i] - self.goals[i]
                if not np.count_nonzero(np.hypot(delta[:, 0], delta[:, 1]) < reach):  # all apart (no NaN here)
                    break
                self.goals[i] = (rng.uniform(low, x_high), rng.uniform(low, y_high))

    def _task_update(self) -> None:
        """Which balls are done: within 5 mm of their goal and slower than 1 cm/s (and the goal distances, m,
        which the reward reads too)."""
        if self._progress_kernel is not None:  # the same test in one compiled call (new arrays each step)
            n = len(self.goals)
            self.distances, self.done = np.empty(n), np.empty(n, dtype=bool)
            self.distance_total, self.n_done = self._progress_kernel(
                self.engine.positions, self.engine.velocities, self.goals, GOAL_TOLERANCE, SPEED_TOLERANCE,
                self.distances, self.done)
            return
        self.distances = goal_distances(self.engine.positions, self.goals)
        self.done = balls_done(self.engine.positions, self.engine.velocities, self.goals, distances=self.distances)
        self.distance_total, self.n_done = total(self.distances), int(np.count_nonzero(self.done))

    def _task_columns(self) -> np.ndarray:
        return self.goals

    def _reward_context(self, action: np.ndarray) -> dict[str, Any]:
        ctx = super()._reward_context(action)
        ctx["goals"], ctx["balls_done"], ctx["goal_distances"] = self.goals, self.done, self.distances
        ctx["goal_distance_total"], ctx["balls_done_count"] = self.distance_total, self.n_done
        return ctx

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        """Success (and termination) when every ball is done."""
        done = self.n_done == self.done.size
        return done, done

    def _task_scene(self) -> dict[str, Any]:
        return {"goals": self.goals}
