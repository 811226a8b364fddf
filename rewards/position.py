"""Position control (model.md 8, seed eq. 4.1-4.2).

L = (1/N) sum_i (|x_i - goal_i| + |a_i|^2); a ball is done when |x_i - goal_i| < 5 mm and |v_i| < 0.01 m/s;
+1 for each done ball each step, +10 and the episode ends when all are done. Positions in metres,
velocities in m/s, actions in the env's action units (newtons in forces mode).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rewards import squared_sum, total

GOAL_TOLERANCE = 0.005  # m (model.md 8)
SPEED_TOLERANCE = 0.01  # m/s (model.md 8)
BALL_DONE_BONUS = 1.0  # per done ball per step (model.md 8)
ALL_DONE_BONUS = 10.0  # when every ball is done (model.md 8)


def goal_distances(positions: NDArray[np.float64], goals: NDArray[np.float64]) -> NDArray[np.float64]:
    """|x_i - goal_i| in metres, shape (N,)."""
    delta = positions - goals
    return np.hypot(delta[:, 0], delta[:, 1])


def balls_done(positions: NDArray[np.float64], velocities: NDArray[np.float64], goals: NDArray[np.float64],
               tolerance: float = GOAL_TOLERANCE, speed_tolerance: float = SPEED_TOLERANCE,
               distances: NDArray[np.float64] | None = None) -> NDArray[np.bool_]:
    """Which balls are within ``tolerance`` m of their goal and slower than ``speed_tolerance`` m/s;
    ``distances`` (N,) m, when given, are :func:`goal_distances` already computed."""
    dist = goal_distances(positions, goals) if distances is None else distances
    done = dist < tolerance
    done &= np.hypot(velocities[:, 0], velocities[:, 1]) < speed_tolerance
    return done


class PositionReward:
    """Terms: ``distance`` (mean goal distance, m), ``action`` (mean squared action per ball), ``ball_done``
    (number of done balls), ``all_done`` (1 when all are done), ``finish_closeness`` (when all are done,
    1 - mean distance / tolerance: 1 at the goal, 0 at the tolerance; else 0). Default reward = -distance -
    action + ball_done + 10 all_done (``finish_closeness`` weighted 0: the source's reward).

    ``ctx`` keys: positions (N, 2), velocities (N, 2), goals (N, 2), action_per_object (N, k); optional
    balls_done (N,) bool, the task's own done test, and goal_distances (N,) m, the task's
    :func:`goal_distances` of this state, used instead of recomputing them; with those, optional
    goal_distance_total (m, their :func:`rewards.total`) and balls_done_count (int, the done balls).
    """

    TERMS = ("distance", "action", "ball_done", "all_done", "finish_closeness")
    DEFAULT_WEIGHTS: Mapping[str, float] = {"distance": -1.0, "action": -1.0, "ball_done": BALL_DONE_BONUS,
                                            "all_done": ALL_DONE_BONUS}

    def __init__(self, tolerance: float = GOAL_TOLERANCE, speed_tolerance: float = SPEED_TOLERANCE) -> None:
        self.tolerance = tolerance
        self.speed_tolerance = speed_tolerance

    def terms(self, ctx: Mapping[str, Any]) -> dict[str, float]:
        pos, vel, goals, act = ctx["positions"], ctx["velocities"], ctx["goals"], ctx["action_per_object"]
        dist = ctx.get("goal_distances")
        if dist is None:
            dist = goal_distances(pos, goals)
        done = ctx.get("balls_done")
        if done is None:
            done = balls_done(pos, vel, goals, self.tolerance, self.speed_tolerance, dist)
        dist_total, n_done = ctx.get("goal_distance_total"), ctx.get("balls_done_count")
        n = len(pos)
        distance = (total(dist) if dist_total is None else dist_total) / n
        if n_done is None:
            n_done = np.count_nonzero(done)
        all_done = float(n_done == done.size)
        return {
            "distance": distance,
            "action": squared_sum(act) / n,
            "ball_done": float(n_done),
            "all_done": all_done,
            "finish_closeness": all_done * max(0.0, 1.0 - distance / self.tolerance),
        }
