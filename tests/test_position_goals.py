"""Position goals (issue 27): two balls' goals are at least their radii together apart, so every pair can rest on
its goals. (One ball draws the goals it drew before: tests/test_regression.py's single-ball cases are unchanged.)"""

from __future__ import annotations

import gymnasium as gym
import numpy as np


def test_goals_of_five_balls_are_apart() -> None:
    env = gym.make("MagMan/Position-v0", n_objects=5).unwrapped
    for seed in range(200):
        env.reset(seed=seed)
        g, r = env.goals, env.world.radius
        gap = np.hypot(*(g[:, None] - g[None]).transpose(2, 0, 1))
        need = r[:, None] + r[None]
        np.fill_diagonal(gap, np.inf)
        assert np.all(gap >= need), f"seed {seed}: goals {gap.min():.4f} m apart, need {need.max():.4f} m"


def test_given_goals_are_kept_even_when_close() -> None:
    env = gym.make("MagMan/Position-v0", n_objects=2).unwrapped
    env.reset(seed=0, options={"goals": [[0.1, 0.1], [0.1, 0.101]]})
    np.testing.assert_array_equal(env.goals, [[0.1, 0.1], [0.1, 0.101]])
