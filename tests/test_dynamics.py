"""Ball and polygon dynamics against model.md 3-6."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import make, rollout

from magman_env.bodies import Polygon
from magman_env.physics.coil_model import potential_energy
from magman_env.physics.constants import (
    BALL_15MM,
    BALL_RESTITUTION,
    C_RR_15MM,
    COLLISION_SLOP,
    GRAVITY,
    KINEMATIC_GAIN,
    KINEMATIC_MAX_STEP,
    POLYGON_RESTITUTION,
    ROLLING_MASS_FACTOR,
    SEED_KINEMATIC_GAIN,
)

CENTRE_COIL = 27  # (87.5 mm, 87.5 mm)


def coil_env(**kwargs: object):
    return make(simulation_mode="coils", **kwargs).unwrapped


def test_ball_is_pulled_to_a_powered_coil_and_rests_there() -> None:
    env = coil_env()
    coil = env.coil_positions[CENTRE_COIL]
    env.reset(seed=0, options={"starting_positions": [coil + [0.012, 0.004]]})
    currents = np.zeros(64)
    currents[CENTRE_COIL] = 0.44
    w = env.world
    energy = []
    for _ in range(300):  # 6 s
        env.step(currents)
        p, v = env.engine.positions, env.engine.velocities
        potential = potential_energy(p, env.coil_positions, currents, w.c, w.d).sum()
        energy.append(0.5 * w.mass[0] * (v**2).sum() + potential)
    energy = np.array(energy)
    assert np.hypot(*(env.engine.positions[0] - coil)) < 1e-4
    assert np.hypot(*env.engine.velocities[0]) < 1e-6
    dissipated = energy[0] - energy.min()
    assert dissipated > 0
    # Eddy damping and rolling resistance only remove energy; what rises is the explicit integrator's
    # O(dt^2) error at dt = 5 ms, bounded far below what the resistances take out.
    assert np.diff(energy).max() < 0.01 * dissipated
    # over each oscillation period (~0.11 s, 6 steps) the energy never rises
    assert np.diff(energy[::6]).max() <= 0.0


def test_ball_rolls_to_a_stop_by_rolling_resistance_alone() -> None:
    env = coil_env()
    v0 = 0.2
    env.reset(seed=0, options={"starting_positions": [[0.02, 0.1]], "starting_velocities": [[v0, 0.0]]})
    speeds = []
    for _ in range(40):
        _, _, _, _, info = env.step(np.zeros(64))
        speeds.append(info["true_velocities"][0, 0])
    decel = C_RR_15MM * GRAVITY / ROLLING_MASS_FACTOR  # C_rr m g / (7/5 m)
    t = 0.02 * np.arange(1, 41)
    np.testing.assert_allclose(speeds, np.maximum(v0 - decel * t, 0.0), atol=1e-9)
    assert info["true_velocities"][0, 1] == 0.0


def test_static_friction_holds_a_ball_below_the_threshold() -> None:
    """A ball at rest does not move while the net force is below C_rr F_N (model.md 3)."""
    env = make().unwrapped  # forces mode
    env.reset(seed=0, options={"starting_positions": [[0.1, 0.1]]})
    # F_N = m g + (d / l) |F|; below the threshold C_rr F_N the ball stays
    f = 0.9 * C_RR_15MM * BALL_15MM.mass * GRAVITY / (1 - C_RR_15MM * BALL_15MM.d / 0.0125)
    for _ in range(20):
        env.step(np.array([f, 0.0]))
    assert np.all(env.engine.velocities == 0.0)
    env.step(np.array([0.01, 0.0]))
    assert env.engine.velocities[0, 0] > 0.0


def test_forces_mode_accelerates_by_force_over_effective_mass() -> None:
    env = make(eddy_damping=False).unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.05, 0.1]]})
    f = 0.1
    env.step(np.array([f, 0.0]))
    m_eff = ROLLING_MASS_FACTOR * BALL_15MM.mass
    normal = BALL_15MM.mass * GRAVITY + BALL_15MM.d / 0.0125 * f
    expected = (f - C_RR_15MM * normal) / m_eff * 0.02
    assert env.engine.velocities[0, 0] == pytest.approx(expected, rel=1e-9)


def test_eddy_damping_slows_a_ball_in_forces_mode() -> None:
    speeds = {}
    for eddy in (False, True):
        env = make(eddy_damping=eddy).unwrapped
        env.reset(seed=0, options={"starting_positions": [[0.03, 0.1]]})
        for _ in range(10):
            env.step(np.array([0.1, 0.0]))
        speeds[eddy] = env.engine.velocities[0, 0]
    assert 0.0 < speeds[True] < speeds[False]


@pytest.mark.parametrize("mode", ["coils", "forces"])
def test_no_body_leaves_the_arena_under_maximal_random_actuation(mode: str) -> None:
    env = make(simulation_mode=mode, objects=["ball15"] * 8 + ["ball30", "ball10", "triangle", "triangle"]).unwrapped
    env.reset(seed=3)
    rng = np.random.default_rng(3)
    low, high = env.action_space.low, env.action_space.high
    fastest = 0.0
    for k in range(600):
        if k % 5 == 0:  # bang-bang: every actuator at a bound, switching every 100 ms
            action = np.where(rng.random(low.shape) < 0.5, low, high)
        env.step(action)
        w = env.world
        fastest = max(fastest, float(np.abs(env.engine.velocities).max()))
        # every ball of every body stays inside the walls; pymunk resolves contacts after it has moved the
        # bodies, so a body may sink into a wall by at most one sub-step's travel (the engine's max_travel,
        # half the smallest radius: 2.5 mm here) plus pymunk's allowed overlap before it is pushed back
        sink = env.engine.max_travel + COLLISION_SLOP
        mag = w.magnetic_positions(env.engine.positions, env.engine.angles)
        r = np.array([s.radius for b in w.bodies for s in ([b.spec] if hasattr(b, "spec") else b.ball_specs)])
        assert np.all(mag - r[:, None] > -sink) and np.all(mag + r[:, None] < 0.2 + sink)
        assert np.all(np.isfinite(env.engine.velocities))
    assert fastest > 0.1  # the test did drive the bodies hard


def test_same_seed_same_trajectory() -> None:
    env = make(simulation_mode="coils", objects=["ball15"] * 4 + ["triangle"], position_error_std=0.0007)
    actions = np.random.default_rng(0).uniform(0, 0.44, (100, 64))
    obs_a, pos_a = rollout(env, actions, seed=5)
    obs_b, pos_b = rollout(make(simulation_mode="coils", objects=["ball15"] * 4 + ["triangle"],
                                position_error_std=0.0007), actions, seed=5)
    np.testing.assert_array_equal(obs_a, obs_b)
    np.testing.assert_array_equal(pos_a, pos_b)
    obs_c, _ = rollout(env, actions, seed=6)
    assert not np.array_equal(obs_a[0], obs_c[0])


def test_kinematic_engine_moves_proportionally_to_force() -> None:
    env = make(simulate_dynamics=False, n_objects=2).unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.05, 0.05], [0.19, 0.1]]})
    _, _, _, _, info = env.step(np.array([0.1, -0.2, 0.2, 0.0]))
    np.testing.assert_allclose(info["true_positions"][0], [0.05 + KINEMATIC_GAIN * 0.1, 0.05 - KINEMATIC_GAIN * 0.2])
    assert info["true_positions"][1, 0] == pytest.approx(0.2 - BALL_15MM.radius)  # clipped at the wall


def test_kinematic_coils_mode_follows_the_coil_force_law() -> None:
    env = make(simulate_dynamics=False, simulation_mode="coils").unwrapped
    coil = env.coil_positions[CENTRE_COIL]
    start = coil + np.array([BALL_15MM.d / np.sqrt(5.0), 0.0])
    env.reset(seed=0, options={"starting_positions": [start]})
    currents = np.zeros(64)
    currents[CENTRE_COIL] = 0.44
    _, _, _, _, info = env.step(currents)
    assert info["coil_forces"][0, 0] == pytest.approx(-0.2381, abs=1e-4)
    np.testing.assert_allclose(info["true_positions"][0], start + KINEMATIC_GAIN * info["coil_forces"][0])


def test_kinematic_mode_refuses_polygons() -> None:
    with pytest.raises(ValueError, match="balls only"):
        make(simulate_dynamics=False, objects=["ball15", "triangle"])


def test_triangle_turns_under_an_off_centre_force() -> None:
    env = make(simulation_mode="coils", objects=["triangle"]).unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.1, 0.1]]})
    carried = env.world.magnetic_positions(env.engine.positions, env.engine.angles)
    nearest = int(np.argmin(np.linalg.norm(env.coil_positions - carried[0], axis=1)))
    currents = np.zeros(64)
    currents[nearest] = 0.44
    _, _, _, _, info = env.step(currents)
    assert env.engine.angular_velocities[0] != 0.0
    assert np.hypot(*info["coil_forces"][0]) > 0.0


def test_polygon_casing_friction_decays_exponentially() -> None:
    env = make(objects=["triangle"], simulation_mode="coils").unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.1, 0.1]], "starting_velocities": [[0.05, 0.0]]})
    env.engine.angular_velocities[:] = 0.0
    # far from coils' influence? no: all coils are off, so only casing friction acts
    env.step(np.zeros(64))
    assert env.engine.velocities[0, 0] == pytest.approx(0.05 * np.exp(-0.58 * 0.02), rel=1e-9)


@pytest.mark.parametrize("diameter", [10, 15, 20, 30])
def test_kinematic_coils_mode_settles_every_ball_size_over_a_powered_coil(diameter: int) -> None:
    env = make(simulate_dynamics=False, simulation_mode="coils", objects=[f"ball{diameter}"]).unwrapped
    coil = env.coil_positions[CENTRE_COIL]
    env.reset(seed=0, options={"starting_positions": [coil + [0.012, 0.005]]})
    currents = np.zeros(64)
    currents[CENTRE_COIL] = 0.44
    path = []
    for _ in range(60):
        env.step(currents)
        path.append(env.engine.positions[0].copy())
    path = np.array(path)
    assert np.hypot(*(path[-1] - coil)) < 1e-6
    assert np.abs(np.diff(path[-10:], axis=0)).max() < 1e-9  # at rest, no hopping
    # the distance to the coil never grows: no overshoot at any size
    distance = np.hypot(*(path - coil).T)
    assert np.all(np.diff(distance) <= 1e-12)


def test_kinematic_seed_law_is_eq_3_28() -> None:
    env = make(simulate_dynamics=False, simulation_mode="coils", kinematic_law="seed").unwrapped
    coil = env.coil_positions[CENTRE_COIL]
    start = coil + np.array([0.03, 0.04])  # 50 mm away
    env.reset(seed=0, options={"starting_positions": [start]})
    currents = np.zeros(64)
    currents[CENTRE_COIL] = 0.3
    env.step(currents)
    r = start - coil
    expected = start - SEED_KINEMATIC_GAIN * 0.3 * r / np.hypot(*r) ** 3
    np.testing.assert_allclose(env.engine.positions[0], expected, rtol=0, atol=1e-12)
    # next to the coil the singular rule is clipped to KINEMATIC_MAX_STEP
    env.reset(seed=0, options={"starting_positions": [coil + [0.001, 0.0]]})
    currents[CENTRE_COIL] = 0.44
    before = env.engine.positions[0].copy()
    env.step(currents)
    assert np.hypot(*(env.engine.positions[0] - before)) == pytest.approx(KINEMATIC_MAX_STEP)


def _bounce_ratio(body: object) -> float:
    """-v_after / v_before of a body coasting flat into the right wall at 0.3 m/s (forces mode, no force)."""
    env = make(objects=[body], eddy_damping=False).unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.15, 0.1]], "starting_velocities": [[0.3, 0.0]],
                               "starting_angles": [0.0]})
    speeds = []
    for _ in range(30):
        env.step(np.zeros(2))
        speeds.append(env.engine.velocities[0, 0])
    k = int(np.argmax(np.array(speeds) < 0.0))
    assert k > 0  # it bounced
    # flat: the spin the contact gives moves a corner (<= 30 mm from the centre) by under 1 % of the speed
    assert abs(env.engine.angular_velocities[0]) * 0.03 < 0.01 * abs(speeds[k])
    return -speeds[k] / speeds[k - 1]


def test_polygon_bounces_off_a_wall_with_its_own_restitution() -> None:
    half = 0.02
    square = Polygon(np.array([[-half, -half], [half, -half], [half, half], [-half, half]]),
                     (((0.0, 0.0), BALL_15MM),))
    # within 10 %: pymunk's contact bias and the step the impact falls in blur the ratio (measured 0.106);
    # walls with the balls' material, the first build's choice, gave 0.7
    assert _bounce_ratio(square) == pytest.approx(POLYGON_RESTITUTION, rel=0.1)
    assert _bounce_ratio("ball15") == pytest.approx(BALL_RESTITUTION, rel=0.01)
