"""Impossible states and parameters are refused with one ValueError naming the value (issue 9), and the
observation space holds for every state the env can reach (noise, delay, absent objects)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import make

from magman_env import ActuatorArray, Ball10mm, Ball20mm, Triangle, grid_positions
from magman_env.layout import ABSENT
from magman_env.physics.constants import BALL_15MM, MAX_STARTING_SPEED
from magman_env.wrappers import VariableObjects

R15 = BALL_15MM.radius  # m


# --- starting positions -----------------------------------------------------------------------------------
@pytest.mark.parametrize(("x", "y"), [(-0.01, 0.1), (0.25, 0.1), (0.1, 0.2), (0.005, 0.1), (0.1, 0.195)])
def test_starting_position_outside_the_arena_or_in_the_wall_margin_is_refused(x: float, y: float) -> None:
    env = make()
    with pytest.raises(ValueError, match=rf"'starting_positions': object 0 at \({x}, {y}\) m .*allowed: 0\.0075"):
        env.reset(seed=0, options={"starting_positions": [[x, y]]})


def test_starting_position_on_the_wall_margin_is_accepted() -> None:
    env = make().unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.0075, 0.1925]]})
    np.testing.assert_array_equal(env.engine.positions, [[R15, 0.2 - R15]])


def test_wall_margin_is_each_ball_s_own_radius() -> None:
    env = make(objects=["ball10", "ball30"])
    env.reset(seed=0, options={"starting_positions": [[0.005, 0.1], [0.1, 0.1]]})  # 10 mm ball: r = 5 mm
    with pytest.raises(ValueError, match=r"object 1 at \(0\.01, 0\.1\) m .*radius 0\.015 m"):
        env.reset(seed=0, options={"starting_positions": [[0.05, 0.1], [0.01, 0.1]]})


def test_polygon_crossing_a_wall_is_refused_by_its_outline() -> None:
    env = make(objects=["triangle"], simulation_mode="coils")
    # at angle 0 the right triangle's legs run along +x and +y from its right-angle corner: with that corner
    # 0.1 mm from the lower-left corner of the arena its outline fits (its bounding disc would not); turned
    # by pi it does not
    com_to_corner = -Triangle().local_vertices[0]
    fits = com_to_corner + 1e-4
    env.reset(seed=0, options={"starting_positions": [fits], "starting_angles": [0.0]})
    with pytest.raises(ValueError, match=r"'starting_positions': object 0 at .* crosses a wall.*starting_angles"):
        env.reset(seed=0, options={"starting_positions": [fits], "starting_angles": [np.pi]})
    with pytest.raises(ValueError, match=r"'starting_positions': object 0 at \(0\.005, 0\.1\) m"):
        env.reset(seed=0, options={"starting_positions": [[0.005, 0.1]], "starting_angles": [0.0]})


def test_starting_positions_with_nan_name_the_row() -> None:
    env = make(n_objects=2)
    with pytest.raises(ValueError, match=r"'starting_positions': row 1 is \(nan, 0\.1\)"):
        env.reset(seed=0, options={"starting_positions": [[0.1, 0.1], [np.nan, 0.1]]})


@pytest.mark.parametrize("angles", [[np.nan], [0.0, 0.0]])
def test_bad_starting_angles_are_refused(angles: list[float]) -> None:
    env = make(objects=["triangle"], simulation_mode="coils")
    with pytest.raises(ValueError, match="'starting_angles'"):
        env.reset(seed=0, options={"starting_angles": angles})


# --- overlaps ---------------------------------------------------------------------------------------------
def test_overlapping_balls_are_refused() -> None:
    env = make(n_objects=2)
    with pytest.raises(ValueError, match=r"objects 0 at \(0\.1, 0\.1\) and 1 at \(0\.11, 0\.1\) m overlap"):
        env.reset(seed=0, options={"starting_positions": [[0.1, 0.1], [0.11, 0.1]]})


def test_touching_balls_are_accepted() -> None:
    env = make(n_objects=2).unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.1, 0.1], [0.1 + 2 * R15, 0.1]]})
    assert env.engine.positions[1, 0] == pytest.approx(0.1 + 2 * R15)


def test_overlap_with_different_radii_uses_the_sum_of_radii() -> None:
    env = make(objects=[Ball10mm(), Ball20mm()])
    env.reset(seed=0, options={"starting_positions": [[0.1, 0.1], [0.1151, 0.1]]})  # 5 + 10 mm: clear
    with pytest.raises(ValueError, match="objects 0 at .* and 1 at .* overlap"):
        env.reset(seed=0, options={"starting_positions": [[0.1, 0.1], [0.1149, 0.1]]})


def test_ball_overlapping_a_polygon_is_refused() -> None:
    env = make(objects=["ball15", "triangle"], simulation_mode="coils")
    with pytest.raises(ValueError, match="objects 0 at .* and 1 at .* overlap .*outlines intersect"):
        env.reset(seed=0, options={"starting_positions": [[0.1, 0.1], [0.1, 0.1]], "starting_angles": [0.0, 0.0]})
    env.reset(seed=0, options={"starting_positions": [[0.03, 0.03], [0.15, 0.15]], "starting_angles": [0.0, 0.0]})


def test_overlap_is_checked_among_the_active_subset_given_for_every_object() -> None:
    env = make(n_objects=3)
    rows = [[0.1, 0.1], [0.1, 0.1], [0.1, 0.1]]  # all on one spot
    with pytest.raises(ValueError, match="overlap"):
        env.reset(seed=0, options={"starting_positions": rows})


# --- speeds -----------------------------------------------------------------------------------------------
def test_starting_speed_above_the_bound_is_refused() -> None:
    env = make()
    too_fast = MAX_STARTING_SPEED / np.sqrt(2.0) + 0.01
    with pytest.raises(ValueError, match=r"'starting_velocities': object 0 .*allowed: .*MAX_STARTING_SPEED = 1\.0"):
        env.reset(seed=0, options={"starting_positions": [[0.1, 0.1]],
                                   "starting_velocities": [[too_fast, too_fast]]})


def test_starting_speed_at_the_bound_is_accepted() -> None:
    env = make().unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.1, 0.1]], "starting_velocities": [[0.0, -1.0]]})
    assert env.engine.velocities[0, 1] == -1.0


def test_starting_velocities_with_inf_are_refused() -> None:
    with pytest.raises(ValueError, match=r"'starting_velocities': row 0 is \(inf, 0\)"):
        make().reset(seed=0, options={"starting_velocities": [[np.inf, 0.0]]})


# --- goals ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("goal", [(-0.02, 0.1), (0.1, 0.3), (0.005, 0.1), (0.1, 0.195)])
def test_goal_outside_the_arena_or_in_the_wall_margin_is_refused(goal: tuple[float, float]) -> None:
    env = make("MagMan/Position-v0")
    with pytest.raises(ValueError, match=rf"'goals': object 0 at \({goal[0]}, {goal[1]}\) m .*allowed"):
        env.reset(seed=0, options={"goals": [goal]})


def test_goal_on_the_wall_margin_is_accepted() -> None:
    env = make("MagMan/Position-v0").unwrapped
    env.reset(seed=0, options={"goals": [[R15, 0.2 - R15]]})
    np.testing.assert_array_equal(env.goals, [[R15, 0.2 - R15]])


@pytest.mark.parametrize("margin", [0.1, 0.15, 1.0])
def test_goal_margin_that_leaves_no_room_is_refused(margin: float) -> None:
    no_room = rf"'goal_margin' = {margin} m leaves no room.*allowed: 0 <= goal_margin < 0\.1"
    with pytest.raises(ValueError, match=no_room):
        make("MagMan/Position-v0", goal_margin=margin)


@pytest.mark.parametrize("margin", [-0.01, np.nan, np.inf])
def test_goal_margin_must_be_a_non_negative_number(margin: float) -> None:
    with pytest.raises(ValueError, match="'goal_margin' must be a non-negative number"):
        make("MagMan/Position-v0", goal_margin=margin)


def test_sampled_goals_keep_the_ball_s_radius_from_the_walls() -> None:
    env = make("MagMan/Position-v0", goal_margin=0.0, objects=["ball30"] * 4).unwrapped
    for seed in range(20):
        env.reset(seed=seed)
        assert np.all(env.goals >= 0.015) and np.all(env.goals <= 0.2 - 0.015)


def test_body_that_cannot_fit_is_refused() -> None:
    with pytest.raises(ValueError, match=r"object 0 \(Ball, wall margin 0\.015 m\) does not fit"):
        make(objects=["ball30"], width=0.02)


# --- parameters -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_coil_position_is_refused(bad: float) -> None:
    coils = grid_positions(2, 2)
    coils[3, 1] = bad
    with pytest.raises(ValueError, match=rf"'actuators': coil 3 of array 0 is at \(0\.0375, {bad}\).*finite"):
        make(simulation_mode="coils", actuators=coils)
    with pytest.raises(ValueError, match=r"'actuators': coil 3 of array 1"):
        make(simulation_mode="coils", actuators=[ActuatorArray(grid_positions(2, 2)), ActuatorArray(coils)])


def test_non_finite_current_bound_is_refused() -> None:
    with pytest.raises(ValueError, match="'actuators': array 0 has current_max=inf"):
        make(simulation_mode="coils", actuators=ActuatorArray(grid_positions(2, 2), current_max=np.inf))


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf, "heavy"])
def test_non_finite_reward_weight_is_refused(bad: object) -> None:
    with pytest.raises(ValueError, match=r"'reward_weights' must be None or a mapping term -> finite number.*distance"):
        make("MagMan/Position-v0", reward_weights={"distance": bad})


def test_numpy_reward_weight_is_accepted() -> None:
    env = make("MagMan/Position-v0", reward_weights={"distance": np.float32(-2.0)}).unwrapped
    assert env.reward_weights["distance"] == -2.0


@pytest.mark.parametrize(("key", "value"), [("desired_force_max", 0.0), ("start_std", -0.01),
                                            ("success_tolerance", np.nan)])
def test_bad_coil_force_parameters_are_refused(key: str, value: float) -> None:
    with pytest.raises(ValueError, match=rf"parameter '{key}' must be"):
        make("MagMan/CoilForce-v0", **{key: value})


@pytest.mark.parametrize("value", [0.0, 1.5])
def test_start_region_must_be_a_fraction(value: float) -> None:
    with pytest.raises(ValueError, match=r"parameter 'start_region' must be a fraction in \(0, 1\]"):
        make("MagMan/Shaping-v0", start_region=value)


def test_desired_force_outside_the_observation_bound_is_refused() -> None:
    env = make("MagMan/CoilForce-v0")
    with pytest.raises(ValueError, match=r"'desired_forces': object 0 asks for \(1\.5, 0\) N; allowed: .*1\.0 N"):
        env.reset(seed=0, options={"desired_forces": [[1.5, 0.0]]})


def test_kinematic_law_must_be_known() -> None:
    with pytest.raises(ValueError, match=r"parameter 'kinematic_law' must be one of \('model', 'seed'\), got 'exact'"):
        make(simulate_dynamics=False, kinematic_law="exact")


@pytest.mark.parametrize("law", ["model", "seed"])
def test_kinematic_law_reaches_the_engine(law: str) -> None:
    env = make(simulate_dynamics=False, simulation_mode="coils", kinematic_law=law).unwrapped
    assert env.config["kinematic_law"] == law
    assert env.engine.law == law


# --- actions ----------------------------------------------------------------------------------------------
def test_action_of_the_right_size_but_wrong_shape_is_refused() -> None:
    env = make(n_objects=2)  # forces mode: 4 entries
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action must have shape \(4,\), got \(2, 2\).*same size"):
        env.step(np.zeros((2, 2)))
    coils = make(simulation_mode="coils")
    coils.reset(seed=0)
    with pytest.raises(ValueError, match=r"action must have shape \(64,\), got \(8, 8\)"):
        coils.step(np.zeros((8, 8)))
    with pytest.raises(ValueError, match=r"action must have shape \(64,\), got \(1, 64\)"):
        coils.step(np.zeros((1, 64)))


@pytest.mark.parametrize("dtype", [np.complex64, np.complex128])
def test_complex_action_is_refused(dtype: type) -> None:
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action must be real numbers .*got dtype complex.*complex current or force"):
        env.step(np.zeros(2, dtype=dtype))
    with pytest.raises(ValueError, match="complex"):
        env.step([0.1 + 0.0j, 0.0])


def test_non_numeric_action_is_refused() -> None:
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action must be real numbers"):
        env.step(np.array(["0.1", "0.0"]))


def test_integer_and_float32_actions_are_accepted() -> None:
    env = make()
    env.reset(seed=0)
    env.step(np.zeros(2, dtype=np.int64))
    env.step(np.zeros(2, dtype=np.float32))


# --- the observation space holds for every reachable state ------------------------------------------------
@pytest.mark.parametrize("kwargs", [
    {"position_error_std": 0.01, "position_error_mean": 0.002, "delay": 2},
    {"position_error_std": 0.005, "delay": 1, "share_velocity": False, "simulation_mode": "coils"},
    {"position_error_std": 0.003, "delay": 3, "simulate_dynamics": False},
], ids=["forces-noise-delay2", "coils-noise-delay1", "kinematic-noise-delay3"])
def test_observation_space_holds_over_random_rollouts(env_id: str, kwargs: dict) -> None:
    """Large noise (up to 10x the camera's) near the walls, delay stacks and absent objects (-1)."""
    env = VariableObjects(make(env_id, **kwargs), min_objects=1)
    space = env.observation_space
    env.action_space.seed(0)
    for episode in range(2):
        obs, _ = env.reset(seed=episode)
        assert space.contains(obs), _outside(space, obs)
        for _ in range(25):
            obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
            assert space.contains(obs), _outside(space, obs)
            if terminated or truncated:
                break


def test_observation_holds_for_a_ball_on_the_wall_with_large_noise() -> None:
    env = make(position_error_std=0.05, position_error_mean=-0.02, delay=2)
    for seed in range(5):
        obs, _ = env.reset(seed=seed, options={"starting_positions": [[R15, 0.2 - R15]]})
        assert env.observation_space.contains(obs)
        obs, *_ = env.step(np.array([-0.2, 0.2]))
        assert env.observation_space.contains(obs)


def test_missing_marker_is_inside_the_space(env_id: str) -> None:
    env = make(env_id, delay=1).unwrapped
    frame_low = env.observation_layout.latest_frame(env.observation_space.low)  # the newest frame w_n
    assert np.all(frame_low <= ABSENT)
    n = env.n_total
    if n > 1:
        obs, _ = env.reset(seed=0, options={"min_objects": 1, "max_objects": 1})
        assert np.any(obs == ABSENT) and env.observation_space.contains(obs)


def test_every_registered_id_passes_the_checker_with_noise_and_delay(env_id: str) -> None:
    from gymnasium.utils.env_checker import check_env

    check_env(make(env_id, position_error_std=0.01, delay=2).unwrapped, skip_render_check=True)


def _outside(space: object, obs: np.ndarray) -> str:
    low, high = space.low, space.high  # type: ignore[attr-defined]
    bad = np.flatnonzero((obs < low) | (obs > high))
    return f"entries {bad.tolist()} = {obs[bad].tolist()} outside [{low[bad].tolist()}, {high[bad].tolist()}]"

