"""The Gymnasium face: checkers on every id, spaces and types, parameters, options, bad input."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from conftest import make
from gymnasium.utils.env_checker import check_env

import magman_env
from magman_env import ActuatorArray, Ball10mm, Ball15mm, Ball20mm, Polygon, grid_positions
from magman_env.palette import STEEL
from magman_env.physics.coil_model import CoilInteraction
from magman_env.physics.constants import BALL_15MM

VARIANTS = [
    {},
    {"simulation_mode": "coils"},
    {"simulate_dynamics": False},
    {"simulate_dynamics": False, "simulation_mode": "coils"},
    {"delay": 2, "share_velocity": False, "position_error_std": 0.0007},
    {"objects": ["ball10", "ball20", "triangle"], "simulation_mode": "coils"},
]


EPISODE_STEPS = {"MagMan/Position-v0": 500, "MagMan/CoilForce-v0": 100, "MagMan/Shaping-v0": 200,
                 "MagMan/Mixing-v0": 200, "MagMan/Brownian-v0": 1000}


def test_every_id_truncates_after_its_documented_length(env_id: str) -> None:
    """gym.make gives the task's class, and the episode is truncated exactly at the documented length."""
    env = gym.make(env_id, simulate_dynamics=False)
    assert type(env.unwrapped).__name__ == env_id.split("/")[1].split("-")[0] + "Env"
    env.reset(seed=0)
    idle = np.clip(np.zeros(env.action_space.shape), env.action_space.low, env.action_space.high)
    for k in range(EPISODE_STEPS[env_id]):
        _, _, terminated, truncated, _ = env.step(idle)
        assert truncated == (k == EPISODE_STEPS[env_id] - 1) or terminated
        if terminated:
            break
    assert set(magman_env.ENV_IDS) == set(EPISODE_STEPS)


@pytest.mark.parametrize("kwargs", VARIANTS, ids=lambda k: ",".join(f"{a}={b}" for a, b in k.items()) or "default")
def test_gymnasium_env_checker(env_id: str, kwargs: dict) -> None:
    if env_id == "MagMan/Mixing-v0" and "objects" in kwargs:
        kwargs = {**kwargs, "objects": [Ball10mm(0), Ball20mm(1), Ball15mm(1)]}  # mixing takes grouped balls
    env = make(env_id, render_mode="rgb_array", **kwargs)
    check_env(env.unwrapped, skip_render_check=False)


def test_sb3_env_checker(env_id: str) -> None:
    sb3_checker = pytest.importorskip("stable_baselines3.common.env_checker")
    sb3_checker.check_env(make(env_id), warn=True)


def test_step_types(env_id: str) -> None:
    env = make(env_id)
    obs, info = env.reset(seed=0)
    assert obs.dtype == np.float32 and env.observation_space.contains(obs)
    obs2, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert obs2.dtype == np.float32 and obs2 is not obs
    assert type(reward) is float and type(terminated) is bool and type(truncated) is bool
    assert type(info["is_success"]) is bool
    for key in ("true_positions", "true_velocities", "coil_forces"):
        assert info[key].shape == (env.unwrapped.n_total, 2)
    assert isinstance(info["reward_terms"], dict) and info["reward_terms"]


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_action_is_refused_naming_the_element(env_id: str, bad: float) -> None:
    env = make(env_id)
    env.reset(seed=0)
    a = np.zeros(env.action_space.shape, dtype=np.float32)
    a[1] = bad
    with pytest.raises(ValueError, match="element 1"):
        env.step(a)


def test_wrong_action_shape_is_refused(env_id: str) -> None:
    env = make(env_id)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(env.action_space.shape[0] + 1))


def test_out_of_range_action_saturates() -> None:
    env = make().unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.1, 0.1]]})
    _, _, _, _, info = env.step(np.array([5.0, -5.0]))
    np.testing.assert_allclose(info["coil_forces"][0], [0.2, -0.2])
    coils = make(simulation_mode="coils").unwrapped
    coils.reset(seed=0)
    coils.step(np.full(64, 2.0))
    assert np.all(coils._last_action == pytest.approx(0.44, rel=1e-6))


def test_unknown_parameter_fails_loudly(env_id: str) -> None:
    with pytest.raises(ValueError, match="simulation_mod.*did you mean 'simulation_mode'"):
        make(env_id, simulation_mod="coils")


@pytest.mark.parametrize(("key", "value"), [("simulation_mode", "currents"), ("delay", -1), ("width", 0.0),
                                            ("position_error_std", -0.1), ("n_objects", 0)])
def test_bad_parameter_values_fail_loudly(key: str, value: object) -> None:
    with pytest.raises(ValueError, match=key):
        make(**{key: value})


def test_unknown_reset_option_fails_loudly() -> None:
    env = make()
    with pytest.raises(ValueError, match="starting_position"):
        env.reset(options={"starting_position": [[0.1, 0.1]]})


def test_default_platform() -> None:
    env = make().unwrapped
    assert (env.width, env.height) == (0.2, 0.2)
    np.testing.assert_allclose(env.coil_positions[9], [0.0375, 0.0375])
    np.testing.assert_allclose(env.coil_positions[8 * 7 + 7], [0.1875, 0.1875])
    assert env.objects[0].spec == BALL_15MM
    coils = make(simulation_mode="coils")
    assert coils.action_space.shape == (64,)
    assert float(coils.action_space.high[0]) == pytest.approx(0.44)
    forces = make(n_objects=3)
    assert forces.action_space.shape == (6,) and float(forces.action_space.high[0]) == pytest.approx(0.2)


def test_position_observation_layout_and_options() -> None:
    env = make(n_objects=2)
    goals = [[0.05, 0.06], [0.15, 0.14]]
    start = [[0.1, 0.1], [0.03, 0.17]]
    obs, info = env.reset(seed=0, options={"goals": goals, "starting_positions": start,
                                           "starting_velocities": [[0.01, 0.0], [0.0, -0.02]]})
    expected = [0.1, 0.1, 0.01, 0.0, 0.05, 0.06, 0.03, 0.17, 0.0, -0.02, 0.15, 0.14]
    np.testing.assert_allclose(obs, expected, atol=1e-7)
    np.testing.assert_allclose(info["true_positions"], start)


def test_variable_number_of_objects_reads_minus_one() -> None:
    env = make(n_objects=5)
    counts = set()
    for seed in range(12):
        obs, info = env.reset(seed=seed, options={"min_objects": 2, "max_objects": 4})
        n = int(info["active"].sum())
        counts.add(n)
        frame = obs.reshape(5, 6)
        assert np.all(frame[~info["active"]] == -1.0)
        assert np.all(frame[info["active"], :2] >= 0.0)
        assert np.all(info["true_positions"][~info["active"]] == -1.0)
        assert env.observation_space.shape == (30,)
        _, _, _, _, info = env.step(env.action_space.sample())
        assert int(info["active"].sum()) == n
    assert counts <= {2, 3, 4} and len(counts) > 1


def test_noise_has_the_configured_statistics() -> None:
    env = make(position_error_std=0.0007, position_error_mean=0.0001, simulate_dynamics=False).unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.1, 0.1]]})
    errors = []
    for _ in range(3000):
        obs, _, _, _, info = env.step(np.zeros(2))
        errors.append(obs[:2] - info["true_positions"][0])
    errors = np.array(errors)
    assert errors.mean() == pytest.approx(0.0001, abs=3e-5)
    assert errors.std() == pytest.approx(0.0007, rel=0.05)
    assert obs[2] == 0.0  # velocities are not noisy


def test_delay_stacks_lagged_frames_and_actions() -> None:
    k = 2
    env = make(delay=k, share_velocity=False, simulate_dynamics=False)
    obs, info = env.reset(seed=0, options={"starting_positions": [[0.1, 0.1]], "goals": [[0.05, 0.05]]})
    frame, act = 4, 2
    assert obs.shape == ((k + 1) * frame + k * act,)
    positions = [info["true_positions"][0].copy()]
    actions = [np.array([0.1, 0.0]), np.array([0.0, 0.2]), np.array([-0.1, 0.1]), np.array([0.05, 0.05])]
    for a in actions:
        obs, _, _, _, info = env.step(a)
        positions.append(info["true_positions"][0].copy())
    n = len(actions)
    # obs = (w_{n-k}, a_{n-k}, w_{n-k+1}, a_{n-k+1}, w_n) with w_j measuring the state of step j - k
    w = [obs[0:4], obs[6:10], obs[12:16]]
    a = [obs[4:6], obs[10:12]]
    for j, wj in enumerate(w):
        np.testing.assert_allclose(wj[:2], positions[n - k + j - k], atol=1e-7)
        np.testing.assert_allclose(wj[2:], [0.05, 0.05], atol=1e-7)
    np.testing.assert_allclose(a[0], actions[n - k], atol=1e-7)
    np.testing.assert_allclose(a[1], actions[n - 1], atol=1e-7)
    assert env.observation_space.contains(obs)


def test_position_reward_and_success() -> None:
    env = make(n_objects=2)
    goals = np.array([[0.05, 0.05], [0.15, 0.15]])
    env.reset(seed=0, options={"goals": goals, "starting_positions": [[0.05, 0.05], [0.1, 0.15]]})
    a = np.array([0.0, 0.0, 0.03, -0.04])
    _, reward, terminated, _, info = env.step(a)
    pos = info["true_positions"]
    dist = np.linalg.norm(pos - goals, axis=1)
    expected = -(dist.sum() + 0.05**2) / 2 + 1.0  # ball 1 sits on its goal: +1
    assert reward == pytest.approx(expected, rel=1e-9)
    assert info["reward_terms"]["ball_done"] == 1.0 and not terminated and not info["is_success"]
    env.reset(seed=0, options={"goals": goals, "starting_positions": goals})
    _, reward, terminated, _, info = env.step(np.zeros(4))
    assert terminated and info["is_success"]
    assert reward == pytest.approx(-0.0 + 2.0 + 10.0)


def test_position_reward_weights_are_configurable() -> None:
    env = make(reward_weights={"ball_done": 0.0, "all_done": 0.0})
    env.reset(seed=0, options={"goals": [[0.1, 0.1]], "starting_positions": [[0.1, 0.1]]})
    _, reward, _, _, _ = env.step(np.zeros(2))
    assert reward == pytest.approx(0.0)
    with pytest.raises(ValueError, match="unknown reward term"):
        make(reward_weights={"speed": 1.0})


def test_episode_is_truncated_after_500_steps() -> None:
    env = make(simulate_dynamics=False)
    env.reset(seed=0, options={"goals": [[0.02, 0.02]], "starting_positions": [[0.18, 0.18]]})
    for k in range(500):
        _, _, terminated, truncated, _ = env.step(np.zeros(2))
        assert not terminated
        assert truncated == (k == 499)


def test_custom_actuators() -> None:
    four = ActuatorArray(grid_positions(4, 4, pitch=0.05, offset=(0.025, 0.025)))
    env = make(simulation_mode="coils", actuators=four)
    assert env.action_space.shape == (16,)
    check_env(env.unwrapped)
    two = make(simulation_mode="coils", actuators=[four, ActuatorArray(np.array([[0.1, 0.1]]), current_max=1.0)])
    assert two.action_space.shape == (17,) and float(two.action_space.high[-1]) == 1.0
    listed = make(simulation_mode="coils", actuators=[[0.05, 0.05], [0.15, 0.15]])
    assert listed.action_space.shape == (2,)

    def linear(balls, coils, currents, c, d, with_field):  # a spring towards each coil, no field
        pull = currents.sum() * 0.0 + (coils.mean(axis=0) - balls) * currents.sum()
        return CoilInteraction(pull, np.zeros(len(balls)))

    custom = make(simulation_mode="coils", actuators=ActuatorArray(np.array([[0.1, 0.1]]), force_function=linear))
    custom.reset(seed=0, options={"starting_positions": [[0.05, 0.1]]})
    _, _, _, _, info = custom.step(np.array([0.4]))
    np.testing.assert_allclose(info["coil_forces"][0], [0.02, 0.0])


def test_bad_polygons_are_refused() -> None:
    with pytest.raises(ValueError, match="convex"):
        Polygon(np.array([[0, 0], [0.06, 0], [0.02, 0.02], [0, 0.06]]), (((0.01, 0.01), BALL_15MM),))
    with pytest.raises(ValueError, match="not inside its polygon"):
        Polygon(np.array([[0, 0], [0.05, 0], [0, 0.05]]), (((0.04, 0.04), BALL_15MM),))
    with pytest.raises(ValueError, match="unknown object"):
        make(objects=["marble"])


def test_rgb_array_render() -> None:
    env = make(simulation_mode="coils", objects=["ball15", "triangle"], render_mode="rgb_array")
    env.reset(seed=0)
    env.step(env.action_space.sample())
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 5  # coils, balls, polygon, glass, walls


def test_rgb_frame_draws_y_up() -> None:
    """A ball in the lower-left corner is in the frame's lower-left (high row, low column), in its colour,
    and nothing is drawn at the mirrored (upper-left) place."""
    env = make(n_objects=1, render_mode="rgb_array")
    env.reset(seed=0, options={"starting_positions": [[0.04, 0.03]], "goals": [[0.16, 0.16]]})
    frame = env.render()
    h, w, _ = frame.shape
    is_steel = (np.abs(frame.astype(int) - np.array(STEEL)).max(axis=2) <= 2)
    rows, cols = np.nonzero(is_steel)
    assert len(rows) > 50
    scale = w / (0.2 * 1.06)
    assert abs(cols.mean() - (0.03 * 0.2 * scale + 0.04 * scale)) < 2  # x right from the left wall
    assert abs(rows.mean() - (h - 0.03 * 0.2 * scale - 0.03 * scale)) < 2  # y up from the bottom wall
    assert rows.min() > h / 2 and cols.max() < w / 2


def test_record_video_writes_an_mp4(tmp_path) -> None:
    pytest.importorskip("moviepy")
    env = gym.wrappers.RecordVideo(make(render_mode="rgb_array"), str(tmp_path), episode_trigger=lambda e: True,
                                   disable_logger=True)
    env.reset(seed=0)
    for _ in range(10):
        env.step(env.action_space.sample())
    env.close()
    videos = list(tmp_path.glob("*.mp4"))
    assert videos and videos[0].stat().st_size > 1000
