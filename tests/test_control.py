"""Classical controllers, the allocator and the evaluation harness."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import make
from gymnasium.utils.env_checker import check_env

from magman_env.actuators import magman_grid
from magman_env.control import CurrentAllocator, ForceToCurrent, GradientFlowController
from magman_env.physics.coil_model import coil_interaction
from magman_env.physics.constants import BALL_15MM
from tasks.evaluation.evaluate import evaluate, grid_start, optimal_loss


def test_allocator_reproduces_reachable_forces() -> None:
    rng = np.random.default_rng(0)
    alloc = CurrentAllocator([magman_grid()])
    c, d = np.full(4, BALL_15MM.c), np.full(4, BALL_15MM.d)
    coils = magman_grid().positions
    errors = []
    for _ in range(20):
        pos = rng.uniform(0.02, 0.18, (4, 2))
        truth = rng.uniform(0, 0.44, 64) * (rng.random(64) < 0.3)
        wanted = coil_interaction(pos, coils, truth, c, d, with_field=False).force
        currents = alloc.currents(pos, wanted, c, d)
        assert currents.min() >= 0.0 and currents.max() <= 0.44 + 1e-12
        got = coil_interaction(pos, coils, currents, c, d, with_field=False).force
        errors.append(np.linalg.norm(got - wanted, axis=1) / np.linalg.norm(wanted, axis=1))
    assert np.median(np.concatenate(errors)) < 0.05


def test_allocator_returns_zero_for_zero_force() -> None:
    alloc = CurrentAllocator([magman_grid()])
    c, d = np.array([BALL_15MM.c]), np.array([BALL_15MM.d])
    currents = alloc.currents(np.array([[0.1, 0.1]]), np.zeros((1, 2)), c, d)
    assert np.all(currents == 0.0)


def test_force_to_current_wrapper() -> None:
    env = ForceToCurrent(make(simulation_mode="coils", n_objects=2))
    assert env.action_space.shape == (4,)
    check_env(env)
    with pytest.raises(ValueError, match="coils-mode"):
        ForceToCurrent(make())


@pytest.mark.parametrize("via_allocator", [False, True])
def test_pid_reaches_the_goal_with_delay_and_noise(via_allocator: bool) -> None:
    summary = evaluate("position", seeds=range(4), via_allocator=via_allocator, delay=2, position_error_std=0.0007)
    assert summary["success_rate"] == 1.0
    assert summary["time_to_success_s"] < 6.0


def test_pid_does_not_cheat_with_velocities() -> None:
    """The PID reads only measured positions: hiding velocities changes nothing."""
    results = [evaluate("position", seeds=range(2), share_velocity=v)["episodes_detail"] for v in (True, False)]
    assert [r["steps"] for r in results[0]] == [r["steps"] for r in results[1]]


def test_gradient_flow_spreads_the_balls() -> None:
    summary = evaluate("shaping-nodyn", seeds=range(2))
    assert summary["normalised_score"] > 0.9 and summary["success_rate"] == 1.0


def test_gradient_flow_descends_the_loss_of_the_task_it_is_given() -> None:
    """The plan's first move is down the gradient of the loss of the scene's target, by at most max_step."""
    from rewards.density import density_loss

    corner = {"type": "normal", "mean": [0.15, 0.15], "std": 0.04}
    centroid_moves = []
    for target in (corner, "uniform"):
        env = make("MagMan/Shaping-v0", simulate_dynamics=False, target=target)
        obs, _ = env.reset(seed=0)
        controller = GradientFlowController()
        controller.reset(env)
        start = env.unwrapped.engine.positions.copy()
        controller(obs)
        plan = controller.plan[env.unwrapped.active_idx]
        assert density_loss(plan, 0.2, 0.2, target) < density_loss(start, 0.2, 0.2, target)
        moves = plan - start
        assert np.hypot(*moves.T).max() == pytest.approx(controller.max_step, rel=1e-6)
        centroid_moves.append(moves.mean(axis=0))
    # the balls start lower-left: both targets pull the centroid up and right, the corner one further
    assert np.all(centroid_moves[0] > 0) and np.all(centroid_moves[1] > 0)
    assert np.linalg.norm(centroid_moves[0]) > np.linalg.norm(centroid_moves[1])


def test_optimal_loss_is_below_a_regular_arrangement() -> None:
    import json

    from rewards.density import density_loss

    l_opt = optimal_loss("MagMan/Shaping-v0", 10, 0, json.dumps("uniform"), 0.2, 0.2, 0.0075, starts=2)
    assert l_opt <= density_loss(grid_start(10, 0, 0.2, 0.2), 0.2, 0.2) + 1e-9


def test_harness_figures_agree_with_its_episodes() -> None:
    """The summary is what its episodes say: rates, means and the normalised score recomputed from them,
    and each episode's initial loss is the metric of reset's reward terms."""
    s = evaluate("mixing-nodyn", seeds=range(2))
    eps = s["episodes_detail"]
    assert s["success_rate"] == np.mean([e["success"] for e in eps])
    assert s["final_loss"] == pytest.approx(np.mean([e["final_loss"] for e in eps]), rel=1e-12)
    scores = [(e["initial_loss"] - e["final_loss"]) / (e["initial_loss"] - s["l_opt"]) for e in eps]
    assert s["normalised_score"] == pytest.approx(np.mean(scores), rel=1e-12)
    assert 0.0 < s["l_opt"] < min(e["final_loss"] for e in eps) + 1e-9
    times = [e["time_to_success"] for e in eps if e["time_to_success"] is not None]
    assert s["time_to_success_s"] == (pytest.approx(np.mean(times)) if times else None)
    env = make("MagMan/Mixing-v0", simulate_dynamics=False)
    for e in eps:
        _, info = env.reset(seed=e["seed"])
        assert info["reward_terms"]["mixing"] == pytest.approx(e["initial_loss"], rel=1e-12)
    with pytest.raises(ValueError, match="unknown controller"):
        evaluate("position", controller="lqr", seeds=range(1))
