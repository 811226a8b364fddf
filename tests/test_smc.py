"""Spectral multiscale coverage (magman_env.control.coverage) on the Brownian-motion task."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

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
    from tasks.evaluation.evaluate import CONTROLLERS, evaluate

    assert "smc" in CONTROLLERS and "smc-wander" in CONTROLLERS
    s = evaluate("brownian", "smc", seeds=range(1000, 1001), max_episode_steps=100)
    assert s["policy"] == "smc" and s["episodes"] == 1


def test_descent_is_the_normalised_negative_gradient_of_the_path_coefficients() -> None:
    """descent(x) = -grad h / |grad h| with h(x) = sum_k Lambda_k S_k f_k(x), by central differences of the
    basis (the linearised change of the metric when the path's next sample is at x)."""
    cov = ErgodicCoverage(0.2, 0.2, 8)
    rng = np.random.default_rng(3)
    for p in 0.2 * rng.random((30, 3, 2)):
        cov.update(p)
    at = 0.02 + 0.16 * rng.random((3, 2))

    def h(x: np.ndarray) -> np.ndarray:
        return (cov.weights[None] * cov.sums * cov.basis(x)).sum(axis=(1, 2))

    eps = 1e-6
    grad = np.stack([(h(at + eps * e) - h(at - eps * e)) / (2 * eps) for e in np.eye(2)], axis=1)
    expected = -grad / np.hypot(grad[:, 0], grad[:, 1])[:, None]
    np.testing.assert_allclose(cov.descent(at), expected, atol=1e-6)


def test_observe_coverage_adds_the_descent_direction_and_metric_of_each_ball() -> None:
    from gymnasium.utils.env_checker import check_env

    from magman_env.layout import observation_layout

    env = gym.make("MagMan/Brownian-v0", observe_coverage=True)
    check_env(env.unwrapped)
    layout = observation_layout(env)
    assert layout.columns[-3:] == ("coverage_ux", "coverage_uy", "ergodic")
    obs, _ = env.reset(seed=4)
    base = env.unwrapped
    for _ in range(20):
        obs, _, _, _, info = env.step(env.action_space.sample())
    rows = layout.latest_frame(obs)
    ux, uy, e = (layout.column(c) for c in ("coverage_ux", "coverage_uy", "ergodic"))
    np.testing.assert_allclose(rows[:, [ux, uy]], base.coverage.descent(base.engine.positions), atol=1e-6)
    np.testing.assert_allclose(np.hypot(rows[:, ux], rows[:, uy]), 1.0, atol=1e-5)
    assert np.mean(rows[:, e]) == pytest.approx(info["reward_terms"]["ergodic"], rel=1e-5)
    assert gym.make("MagMan/Brownian-v0").unwrapped.observation_space.shape == (5 * 4,)  # the source's: none
