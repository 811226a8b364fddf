"""Spectral multiscale coverage (magman_env.control.coverage) on the Brownian-motion task."""

from __future__ import annotations

import gymnasium as gym
import numpy as np

import magman_env  # noqa: F401
from magman_env.control import BrownianController
from magman_env.control.coverage import SpectralCoverageController, path_correlation
from rewards.coverage import ErgodicCoverage


def _metric_curve(controller: object, steps: int, seed: int = 7) -> np.ndarray:
    env = gym.make("MagMan/Brownian-v0")
    obs, _ = env.reset(seed=seed)
    controller.reset(env)  # type: ignore[attr-defined]
    curve = []
    for _ in range(steps):
        obs, _, _, _, info = env.step(controller(obs))  # type: ignore[operator]
        curve.append(info["reward_terms"]["ergodic"])
    return np.array(curve)


def test_smc_lowers_the_ergodic_metric_faster_than_random_waypoints() -> None:
    smc = _metric_curve(SpectralCoverageController(), 500)
    way = _metric_curve(BrownianController(), 500)
    assert smc[-1] < 0.5 * way[-1]
    assert np.all(smc[[199, 349, 499]] < way[[199, 349, 499]])
    assert smc[-1] < 0.1


def test_direction_descends_the_metric() -> None:
    """A small step of a reference along the SMC direction lowers the metric of the path extended by it."""
    env = gym.make("MagMan/Brownian-v0")
    env.reset(seed=0)
    c = SpectralCoverageController()
    c.reset(env)
    rng = np.random.default_rng(0)
    path = 0.05 + 0.05 * rng.random((40, 5, 2))  # paths confined to one corner
    for p in path:
        c.coverage.update(p)
    here = path[-1]
    u = c.direction(here)
    np.testing.assert_allclose(np.hypot(u[:, 0], u[:, 1]), 1.0)
    def metric_after(step: np.ndarray) -> np.ndarray:
        cov = ErgodicCoverage(0.2, 0.2)
        cov.reset(5)
        assert cov.sums is not None and c.coverage.sums is not None
        cov.sums += c.coverage.sums
        cov.count = c.coverage.count
        return cov.update(here + step)
    along = metric_after(0.005 * u)
    against = metric_after(-0.005 * u)
    assert np.all(along < against)


def test_path_correlation() -> None:
    t = np.linspace(0, 1, 200)
    together = np.stack([np.stack([t, t], 1), np.stack([t, t], 1) + 0.01], 1)  # (T, 2, 2), same path
    assert path_correlation(together)[0] > 0.99
    rng = np.random.default_rng(0)
    apart = rng.random((2000, 4, 2))
    mean, mean_abs = path_correlation(apart)
    assert abs(mean) < 0.05 and mean_abs < 0.05


def test_smc_is_a_harness_controller() -> None:
    from tasks.evaluate import CONTROLLERS, evaluate

    assert "smc" in CONTROLLERS and "smc-wander" in CONTROLLERS
    s = evaluate("brownian", "smc", seeds=range(1000, 1001), max_episode_steps=100)
    assert s["policy"] == "smc" and s["episodes"] == 1
