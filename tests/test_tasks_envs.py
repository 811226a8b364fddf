"""The task envs: starts, observation columns, reward terms and success as their docstrings say."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import make

from magman_env.physics.coil_model import coil_interaction
from rewards.density import density_loss
from rewards.mixing import mixing_loss
from tasks.catalogue.tasks import TASKS, get_task


def test_coil_force_observation_reward_and_exerted_force() -> None:
    env = make("MagMan/CoilForce-v0")
    obs, _ = env.reset(seed=0, options={"desired_forces": [[0.05, -0.02]], "starting_positions": [[0.1, 0.1]]})
    np.testing.assert_allclose(obs[4:6], [0.05, -0.02], rtol=1e-6)
    currents = np.zeros(64, dtype=np.float32)
    currents[36] = 0.3
    _, reward, _, _, info = env.step(currents)
    u = env.unwrapped
    ball = u.world
    expected = coil_interaction(np.array([[0.1, 0.1]]), u.coil_positions, currents.astype(float), ball.c, ball.d).force
    np.testing.assert_allclose(info["coil_forces"], expected, rtol=1e-9)
    assert reward == pytest.approx(-np.hypot(*(expected[0] - [0.05, -0.02])))
    l2 = make("MagMan/CoilForce-v0", reward_type="L2")
    l2.reset(seed=0, options={"desired_forces": [[0.05, -0.02]], "starting_positions": [[0.1, 0.1]]})
    _, reward2, _, _, info2 = l2.step(currents)
    assert reward2 == pytest.approx(info2["reward_terms"]["cos_angle"] + info2["reward_terms"]["angle_weighted_error"])


def test_coil_force_success_when_the_force_is_met() -> None:
    env = make("MagMan/CoilForce-v0", simulate_dynamics=False).unwrapped
    start = np.array([[0.1, 0.1]])
    currents = np.zeros(64)
    currents[36] = 0.3
    exerted = coil_interaction(start, env.coil_positions, currents, env.world.c, env.world.d).force
    env.reset(seed=0, options={"desired_forces": exerted * 1.1, "starting_positions": start})
    _, _, _, _, info = env.step(currents)
    assert info["is_success"]
    env.reset(seed=0, options={"desired_forces": -exerted, "starting_positions": start})
    _, _, _, _, info = env.step(currents)
    assert not info["is_success"]


def test_shaping_starts_concentrated_and_rewards_spreading() -> None:
    env = make("MagMan/Shaping-v0", simulate_dynamics=False)
    obs, info = env.reset(seed=0)
    assert np.all(info["true_positions"] <= 0.1)
    _, reward, _, _, info = env.step(np.zeros(20, dtype=np.float32))
    assert reward == pytest.approx(-density_loss(info["true_positions"], 0.2, 0.2))
    assert not info["is_success"]
    g = (np.arange(5) + 0.5) * 0.04
    spread = np.stack(np.meshgrid(g, [0.05, 0.15]), axis=-1).reshape(-1, 2)
    env.unwrapped.engine.positions = spread.copy()
    _, _, _, _, info = env.step(np.zeros(20, dtype=np.float32))
    assert info["is_success"]


def test_mixing_starts_separated_and_tells_the_groups() -> None:
    env = make("MagMan/Mixing-v0", simulate_dynamics=False)
    obs, info = env.reset(seed=0)
    frame = obs.reshape(10, 5)
    np.testing.assert_array_equal(frame[:, 4], [0] * 5 + [1] * 5)
    assert np.all(info["true_positions"][:5, 0] <= 0.1) and np.all(info["true_positions"][5:, 0] >= 0.1)
    _, reward, _, _, info = env.step(np.zeros(20, dtype=np.float32))
    pos = info["true_positions"]
    assert reward == pytest.approx(-mixing_loss(pos[:5], pos[5:], 0.2, 0.2))
    assert not info["is_success"]
    g = (np.arange(5) + 0.5) * 0.04
    cells = np.stack(np.meshgrid(g, [0.05, 0.15]), axis=-1).reshape(-1, 2)
    checker = (np.add.outer(np.arange(2), np.arange(5)) % 2).ravel()
    env.unwrapped.engine.positions = np.concatenate([cells[checker == 0], cells[checker == 1]])
    _, _, _, _, info = env.step(np.zeros(20, dtype=np.float32))
    assert info["is_success"]


def test_brownian_rewards_covering_new_ground() -> None:
    env = make("MagMan/Brownian-v0", simulate_dynamics=False, n_objects=1)
    env.reset(seed=0, options={"starting_positions": [[0.05, 0.05]]})
    gains = []
    for k in range(60):
        _, _, _, _, info = env.step(np.array([0.2, 0.2 if k < 30 else -0.2], dtype=np.float32))
        gains.append(info["reward_terms"]["coverage_gain"])
    still = make("MagMan/Brownian-v0", simulate_dynamics=False, n_objects=1)
    still.reset(seed=0, options={"starting_positions": [[0.05, 0.05]]})
    for _ in range(60):
        _, _, _, _, info_still = still.step(np.zeros(2, dtype=np.float32))
    assert info["reward_terms"]["ergodic"] < info_still["reward_terms"]["ergodic"]
    assert sum(gains) > 0


@pytest.mark.parametrize("task", sorted(TASKS))
def test_every_catalogue_task_passes_the_env_checker(task: str) -> None:
    """Each task's env with its wrappers (as training builds it) passes Gymnasium's checker and steps with its
    own action space's samples inside its observation space."""
    from gymnasium.utils.env_checker import check_env

    env = get_task(task).make()
    check_env(env, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    env.action_space.seed(0)
    for _ in range(2):
        obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs) and isinstance(reward, float)
        if terminated or truncated:
            obs, _ = env.reset()


def test_brownian_coverage_growth_sums_to_the_final_metric_times_samples_squared() -> None:
    """The episode sum of ``coverage_growth`` telescopes to T^2 E(T) - E(1) (x GROWTH_SCALE), E(T) recomputed
    from the recorded true path by ``ergodic_metric`` (an independent evaluation of the same formula)."""
    from rewards.coverage import CoverageReward, ergodic_metric

    env = make("MagMan/Brownian-v0", n_objects=2, max_episode_steps=120)
    env.reset(seed=3)
    base = env.unwrapped
    paths = [base.engine.positions.copy()]
    growth = 0.0
    rng = np.random.default_rng(0)
    for _ in range(119):
        _, _, _, _, info = env.step(rng.uniform(-0.2, 0.2, 4).astype(np.float32))
        growth += info["reward_terms"]["coverage_growth"]
        paths.append(base.engine.positions.copy())
    p = np.array(paths)  # (T, 2, 2)
    t = len(p)
    final = np.array([ergodic_metric(p[:, i], base.width, base.height) for i in range(2)])
    first = np.array([ergodic_metric(p[:1, i], base.width, base.height) for i in range(2)])
    expected = CoverageReward.GROWTH_SCALE * np.mean(t**2 * final - first)
    assert np.isclose(growth, expected, rtol=1e-9)
    assert np.isclose(info["reward_terms"]["ergodic"], final.mean(), rtol=1e-9)


def test_brownian_coverage_task_rewards_the_error_growth() -> None:
    """The catalogue's brownian-coverage weights: reward = -coverage_growth - proximity - action."""
    env = get_task("brownian-coverage").make()
    env.reset(seed=0)
    _, reward, _, _, info = env.step(env.action_space.sample())
    t = info["reward_terms"]
    assert np.isclose(reward, -t["coverage_growth"] - t["proximity"] - t["action"])


def test_position_precise_pays_more_for_a_closer_finish() -> None:
    """position-precise: a ball placed at rest 1 mm from its goal ends the episode with 8 more reward than one
    placed 4 mm away (10 x (0.8 - 0.2)), less the distance term's 10 x 3 mm."""
    rewards = []
    for offset in (0.001, 0.004):
        env = get_task("position-precise").make()
        env.reset(seed=0, options={"goals": [[0.1, 0.1]], "starting_positions": [[0.1 + offset, 0.1]]})
        _, reward, terminated, _, info = env.step(np.zeros(2, dtype=np.float32))
        assert terminated and info["reward_terms"]["all_done"] == 1.0
        rewards.append(reward)
    assert np.isclose(rewards[0] - rewards[1], 10 * 0.6 + 10 * 0.003, atol=2e-3)
