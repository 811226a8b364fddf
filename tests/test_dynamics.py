"""Ball and polygon dynamics against SPEC 3-6."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import make, rollout

from magman_env.physics.coil_model import potential_energy
from magman_env.physics.constants import BALL_15MM, C_RR_15MM, GRAVITY, KINEMATIC_GAIN, ROLLING_MASS_FACTOR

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
    """A ball at rest does not move while the net force is below C_rr F_N (SPEC 3)."""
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
        # every ball of every body stays inside the walls; pymunk resolves contacts softly, so a body pressed
        # into a wall at full force may sink up to ~1.6 mm (measured) for a step before it is pushed back
        mag = w.magnetic_positions(env.engine.positions, env.engine.angles)
        r = np.array([s.radius for b in w.bodies for s in ([b.spec] if hasattr(b, "spec") else b.ball_specs)])
        assert np.all(mag - r[:, None] > -2e-3) and np.all(mag + r[:, None] < 0.2 + 2e-3)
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
