"""Reward terms: the closed-form density loss against quadrature, its gradient, mixing and coverage."""

from __future__ import annotations

import numpy as np
import pytest

from rewards import load_reward
from rewards.coil_force import CoilForceReward
from rewards.coverage import ergodic_metric, proximity
from rewards.density import ShapingReward, density_loss, density_loss_and_grad, density_loss_quadrature
from rewards.kernels import GaussianSet, kernel_width
from rewards.mixing import mixing_loss
from rewards.position import PositionReward

W = H = 0.2
TARGETS = {
    "uniform": "uniform",
    "normal": {"type": "normal", "mean": [0.1, 0.08], "std": 0.04},
    "axis-normal": {"type": "normal", "mean": [0.05, 0.12], "std": [0.03, 0.06]},
    "mixture": {"type": "mixture", "components": [{"mean": [0.05, 0.05], "std": 0.03, "weight": 1.0},
                                                  {"mean": [0.15, 0.12], "std": [0.02, 0.04], "weight": 2.0}]},
}


def quadrature(positions: np.ndarray, target: object) -> float:
    """Richardson-extrapolated midpoint rule (1024 and 2048 points per side): O(h^4), far below 1e-6."""
    fine = density_loss_quadrature(positions, W, H, target, n=2048)
    coarse = density_loss_quadrature(positions, W, H, target, n=1024)
    return (4.0 * fine - coarse) / 3.0


def ball_sets() -> list[np.ndarray]:
    rng = np.random.default_rng(7)
    corner = np.array([[0.002, 0.002], [0.198, 0.003], [0.1, 0.199], [0.0, 0.1]])
    return [rng.uniform(0, W, (1, 2)), rng.uniform(0, W, (10, 2)), rng.uniform(0, W, (20, 2)), corner,
            rng.uniform(0, 0.05, (10, 2))]


def test_kernels_integrate_to_one_over_the_plane() -> None:
    sigma, k = kernel_width(10, W * H)
    radius = np.sqrt(W * H / (10 * np.pi))
    assert sigma == pytest.approx(radius / np.sqrt(np.log(10)))
    assert 10 * k * np.pi * sigma**2 == pytest.approx(1.0)


@pytest.mark.parametrize("name", list(TARGETS))
def test_closed_form_matches_quadrature(name: str) -> None:
    for pos in ball_sets():
        exact = density_loss(pos, W, H, TARGETS[name])
        assert exact == pytest.approx(quadrature(pos, TARGETS[name]), rel=1e-6)


def test_grid_target_is_exact_for_cell_constant_density() -> None:
    grid = {"type": "grid", "density": np.random.default_rng(3).random((8, 8))}
    for pos in ball_sets()[:3]:
        assert density_loss(pos, W, H, grid) == pytest.approx(quadrature(pos, grid), rel=1e-6)


@pytest.mark.parametrize("name", [*TARGETS, "grid"])
def test_gradient_matches_finite_differences(name: str) -> None:
    target = TARGETS.get(name, {"type": "grid", "density": np.random.default_rng(4).random((6, 5))})
    pos = np.random.default_rng(5).uniform(0.0, W, (8, 2))
    pos[0] = [0.003, 0.197]
    _, grad = density_loss_and_grad(pos, W, H, target)
    h = 1e-7
    numeric = np.zeros_like(pos)
    for i in range(len(pos)):
        for k in range(2):
            step = np.zeros_like(pos)
            step[i, k] = h
            numeric[i, k] = (density_loss(pos + step, W, H, target) - density_loss(pos - step, W, H, target)) / (2 * h)
    np.testing.assert_allclose(grad, numeric, rtol=1e-5, atol=1e-6 * np.abs(numeric).max())


def test_loss_is_invariant_to_swapping_balls() -> None:
    pos = np.random.default_rng(6).uniform(0, W, (10, 2))
    swapped = pos.copy()
    swapped[[2, 7]] = swapped[[7, 2]]
    assert density_loss(pos, W, H) == density_loss(swapped, W, H)


def test_spread_balls_beat_concentrated_ones() -> None:
    g = (np.arange(4) + 0.5) * 0.05
    grid = np.stack(np.meshgrid(g, g), axis=-1).reshape(-1, 2)[:10]
    bunched = np.random.default_rng(0).uniform(0, 0.05, (10, 2))
    assert density_loss(grid, W, H) < density_loss(bunched, W, H)


def test_mixing_prefers_interleaved_groups() -> None:
    g = (np.arange(4) + 0.5) * 0.05
    cells = np.stack(np.meshgrid(g, g), axis=-1).reshape(-1, 2)
    checker = (np.add.outer(np.arange(4), np.arange(4)) % 2).ravel()
    interleaved = mixing_loss(cells[checker == 0], cells[checker == 1], W, H)
    left = cells[:, 0] < 0.1
    separated = mixing_loss(cells[left], cells[~left], W, H)
    assert interleaved < 0.8 * separated
    # the red-blue distance of identical groups is zero
    same = mixing_loss(cells[:8], cells[:8], W, H)
    assert same == pytest.approx(2 * np.sqrt(density_loss(cells[:8], W, H)), rel=1e-9)


def test_coverage_metric_falls_as_a_trajectory_covers_the_arena() -> None:
    rng = np.random.default_rng(0)
    parked = np.tile([[0.05, 0.05]], (500, 1))
    corner = rng.uniform(0, 0.1, (500, 2))
    everywhere = rng.uniform(0, W, (500, 2))
    sweep = np.stack([np.linspace(0.01, 0.19, 500), 0.1 + 0.09 * np.sin(np.linspace(0, 40, 500))], axis=1)
    e = [ergodic_metric(t, W, H) for t in (parked, corner, sweep, everywhere)]
    assert e[0] > e[1] > e[3] and e[2] < e[1]
    growing = [ergodic_metric(everywhere[:n], W, H) for n in (10, 100, 500)]
    assert growing[0] > growing[1] > growing[2]


def test_proximity_separates_shared_and_independent_paths() -> None:
    rng = np.random.default_rng(1)
    together = np.full((5, 2), 0.1) + rng.normal(0, 0.002, (5, 2))
    apart = rng.uniform(0, W, (5, 2))
    assert proximity(together) > 0.9 > 0.2 > proximity(apart)


def test_coil_force_rewards() -> None:
    desired = np.array([[0.1, 0.0]])
    ctx = {"coil_forces": np.array([[0.05, 0.05]]), "desired_forces": desired, "action": np.zeros(3)}
    l1 = CoilForceReward("L1").terms(ctx)
    assert l1["force_error"] == pytest.approx(np.hypot(0.05, 0.05))
    assert l1["cos_angle"] == pytest.approx(np.cos(np.pi / 4))
    assert l1["angle_weighted_error"] == pytest.approx((np.cos(np.pi / 4) - 1.5) * np.hypot(0.05, 0.05))
    assert l1["relative_error"] == pytest.approx(np.hypot(0.05, 0.05) / 0.1)
    two = {**ctx, "coil_forces": np.array([[0.05, 0.05], [0.0, 0.0]]), "desired_forces": np.array([[0.1, 0.0],
                                                                                                     [0.0, 0.0]])}
    assert CoilForceReward("L1").terms(two)["relative_error"] == pytest.approx(np.hypot(0.05, 0.05) / 0.1)
    with pytest.raises(ValueError, match="reward_type"):
        CoilForceReward("L3")


def test_load_reward_from_a_dotted_path() -> None:
    assert isinstance(load_reward("rewards.position:PositionReward"), PositionReward)
    assert isinstance(load_reward("rewards.density.ShapingReward"), ShapingReward)
    with pytest.raises(ValueError, match="cannot load"):
        load_reward("rewards.nowhere:Nothing")


def test_gaussian_set_evaluates_separably() -> None:
    pos = np.array([[0.05, 0.1], [0.12, 0.04]])
    g = GaussianSet.balls(pos, W * H)
    x, y = np.array([0.05, 0.1]), np.array([0.1, 0.04, 0.0])
    direct = np.array([[sum(g.amp[i] * np.exp(-g.alpha[i, 0] * ((xx - pos[i, 0]) ** 2 + (yy - pos[i, 1]) ** 2))
                            for i in range(2)) for xx in x] for yy in y])
    np.testing.assert_allclose(g.evaluate(x, y), direct, rtol=1e-12)


def test_position_finish_closeness_grades_the_finish_by_distance() -> None:
    """1 - d / tolerance when every ball is done (1 at the goal, 0 at the edge), 0 otherwise; weighted 0 by
    default, so the source's reward is unchanged."""
    r = PositionReward()
    goals = np.array([[0.1, 0.1]])
    still = np.zeros((1, 2))
    act = np.zeros((1, 2))

    def closeness(offset: float, vel: np.ndarray = still) -> float:
        ctx = {"positions": goals + [[offset, 0.0]], "velocities": vel, "goals": goals, "action_per_object": act}
        return r.terms(ctx)["finish_closeness"]

    assert closeness(0.0) == 1.0
    assert np.isclose(closeness(0.001), 0.8)
    assert np.isclose(closeness(0.004), 0.2)
    assert closeness(0.006) == 0.0  # outside the tolerance: not done
    assert closeness(0.001, np.array([[0.02, 0.0]])) == 0.0  # too fast: not done
    assert PositionReward.DEFAULT_WEIGHTS.get("finish_closeness", 0.0) == 0.0
