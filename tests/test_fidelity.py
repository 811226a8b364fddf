"""The engine's trajectories against an independent reference of the spec's model (physics-accuracy issue).

``reference_model`` integrates model.md 2-3 by RK4 from its own formulas; forces mode is checked against the
closed form of m_eff v' = F - C_rr F_N - C_eddy |grad B| v for a constant force (model.md 3, 6).
"""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
import pytest

import magman_env  # noqa: F401
from benchmarks import reference_model as ref
from magman_env.physics.constants import DEFAULT_COILS_SUBSTEPS, SUBSTEP_TOLERANCE

TOLERANCE_M = 1e-3  # the bound on the 1 s position error


@functools.cache
def reference(name: str, diameter: int) -> np.ndarray:
    """RK4 of the model at 0.4 ms for a free ball; the engine 100 x finer than its default where balls touch."""
    return ref.reference(scenario(name), diameter, substeps=50)


def scenario(name: str) -> ref.Scenario:
    return next(s for s in ref.SCENARIOS if s.name == name)


def error(name: str, diameter: int, **params: object) -> float:
    return ref.max_error(ref.engine_trajectory(scenario(name), diameter, **params), reference(name, diameter))


def test_reference_is_converged() -> None:
    s = ref.SCENARIOS[0]
    coarse = ref.reference(s, 15, substeps=25)
    assert np.abs(coarse - reference(s.name, 15)).max() < 1e-6


OLD_FIXED = {"physics_substeps": 4, "substep_tolerance": None}  # the source's fixed 1/200 s sub-step (the old default)
#: the error control at its tolerance (magman_env.physics.constants.SUBSTEP_TOLERANCE): an option, not the default
ACCURATE = {"substep_tolerance": SUBSTEP_TOLERANCE}
# Two neighbouring coils toggled near the ball's resonance amplify a 1 um perturbation of the start ~160 times
# (benchmarks/results/fidelity.md): the old fixed 1/200 s step ends 6 mm away there.
HARD = ("neighbours toggled every 100 ms", 15)
# A fast subset of benchmarks/fidelity.py's table (which has every scenario at every size): the ill-conditioned
# case, a coil walking, a ball crossing a coil's centre, ball-ball and ball-wall contact, the three sizes.
DEFAULT_CASES = [HARD, ("coil walking along a row", 20), ("rolling over a powered coil's centre", 15),
                 ("two balls colliding over a coil", 15), ("pulled into a wall", 10), ("pulled 14 mm by one coil", 30)]


@pytest.mark.parametrize(("name", "diameter"), DEFAULT_CASES)
def test_default_follows_the_model_within_1_mm(name: str, diameter: int) -> None:
    """Accurate by default (issue 30): no step parameter given."""
    assert error(name, diameter) <= TOLERANCE_M


def test_default_is_the_fixed_contact_sub_step() -> None:
    env = gym.make("MagMan/Position-v0", simulation_mode="coils").unwrapped
    env.reset(seed=0)
    env.step(env.action_space.sample())
    assert env.engine.last_substeps == DEFAULT_COILS_SUBSTEPS == 16
    env.close()


@pytest.mark.parametrize(("name", "diameter"), DEFAULT_CASES)
def test_error_control_follows_the_model_within_1_mm(name: str, diameter: int) -> None:
    assert error(name, diameter, **ACCURATE) <= TOLERANCE_M


def test_old_fixed_step_misses_the_ill_conditioned_case() -> None:
    """The check above can fail: the fixed 4 sub-steps of before are millimetres off in the hard case."""
    assert error(*HARD, **OLD_FIXED) > 2 * TOLERANCE_M


def test_fixed_step_error_shrinks_at_second_order() -> None:
    name = ref.SCENARIOS[0].name
    errors = [error(name, 15, physics_substeps=n, substep_tolerance=None) for n in (4, 8)]
    assert errors[1] < errors[0] / 3.0  # second order: / 4 per halving of the step


def test_tighter_tolerance_is_closer_to_the_model() -> None:
    name = "rolling over a powered coil's centre"
    loose, tight = error(name, 15, substep_tolerance=1e-5), error(name, 15, substep_tolerance=1e-7)
    assert tight < loose / 4.0


def _substeps(env_params: dict[str, object], start: tuple[float, float], schedule, steps: int = 20) -> list[int]:
    env = gym.make("MagMan/Position-v0", simulation_mode="coils", **env_params).unwrapped
    env.reset(seed=0, options={"starting_positions": [start]})
    counts = []
    for k in range(steps):
        env.step(schedule(k).astype(np.float32))
        counts.append(env.engine.last_substeps)
    return counts


def test_error_control_shrinks_steps_where_the_force_changes_fast() -> None:
    """A ball at rest over a powered coil's centre (no force, nothing changes) takes the whole control step
    in one sub-step; the same ball with two neighbours toggled under it takes many more, most right after a
    switch; and never more than the bound of 64."""
    centre = tuple(ref.COILS[ref.coil_index(3, 3)])
    still = _substeps(ACCURATE, centre, lambda k: ref._one_hot(ref.coil_index(3, 3)))
    toggled = _substeps(ACCURATE, scenario(HARD[0]).start, scenario(HARD[0]).schedule)
    assert still[2:] == [1] * (len(still) - 2)  # grown to 20 ms once the first guess (5 ms) is passed
    assert np.mean(toggled) > 4 * np.mean(still)
    assert max(toggled) > 4  # finer than the old fixed scheme where it matters
    tiny = _substeps({"substep_tolerance": 1e-15}, scenario(HARD[0]).start, scenario(HARD[0]).schedule, steps=5)
    assert 60 <= max(tiny) <= 64  # the bound (the last sub-step may absorb a rounding-sized remainder)


def test_error_control_is_deterministic() -> None:
    a = ref.engine_trajectory(scenario(HARD[0]), 15, **ACCURATE)
    b = ref.engine_trajectory(scenario(HARD[0]), 15, **ACCURATE)
    np.testing.assert_array_equal(a, b)


# --- forces mode: the closed form of a constant force ------------------------------------------------------
def _virtual_coil_rate(force: float, ball: ref.Ball) -> tuple[float, float]:
    """Eddy rate b (1/s) and normal force (N) of model.md 6's virtual coil at l = pitch / 2 that produces
    ``force``: its gain from model.md 2's force law, grad |B| by finite differences of the reference's field."""
    l_ = ref.PITCH / 2.0
    s = l_ * l_ + ball.d**2
    gain = np.sqrt(force * s**3 / (abs(ball.c) * l_))
    coil = np.array([0.1, 0.1])
    field = np.zeros(64)
    saved = ref.COILS.copy()
    try:
        ref.COILS[:] = 1e3  # every coil far away but one
        ref.COILS[0] = coil
        field[0] = gain
        h = 1e-7
        at = coil + [l_, 0.0]
        grad = (ref._field_norm(at + [h, 0.0], field, ball.d) - ref._field_norm(at - [h, 0.0], field, ball.d)) / (2 * h)
    finally:
        ref.COILS[:] = saved
    normal = ball.mass * ref.G + (ball.d / l_) * force
    return ref.C_EDDY * abs(grad) / ball.m_eff, normal


@pytest.mark.parametrize("force", [0.02, 0.1, 0.2])
def test_forces_mode_step_from_rest_is_the_closed_form(force: float) -> None:
    ball = ref.Ball(15)
    b, normal = _virtual_coil_rate(force, ball)
    a = (force - ball.c_rr * normal) / ball.m_eff
    dt = ref.CONTROL_DT
    v = a * (1 - np.exp(-b * dt)) / b
    x = a / b * (dt - (1 - np.exp(-b * dt)) / b)
    env = gym.make("MagMan/Position-v0").unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.05, 0.1]]})
    env.step(np.array([force, 0.0], dtype=np.float32))
    assert env.engine.velocities[0, 0] == pytest.approx(v, rel=1e-6)
    assert env.engine.positions[0, 0] - 0.05 == pytest.approx(x, rel=1e-6)
    assert env.engine.velocities[0, 1] == 0.0


def test_forces_mode_is_continuous_in_the_starting_speed() -> None:
    """Exact for every starting speed, including across the speed where a step splits into sub-steps."""
    ball = ref.Ball(15)
    force = 0.1
    b, normal = _virtual_coil_rate(force, ball)
    a = (force - ball.c_rr * normal) / ball.m_eff
    dt = ref.CONTROL_DT
    env = gym.make("MagMan/Position-v0", force_limit=0.2, **ACCURATE).unwrapped
    assert env.config["substep_tolerance"] is not None  # the error control leaves forces mode exact
    substeps = set()
    for v0 in np.linspace(0.0, 0.6, 61):
        env.reset(seed=0, options={"starting_positions": [[0.02, 0.1]], "starting_velocities": [[v0, 0.0]]})
        substeps.add(env.engine.substeps_for(dt, np.array([[force, 0.0]])))
        env.step(np.array([force, 0.0], dtype=np.float32))
        exact = v0 * np.exp(-b * dt) + a * (1 - np.exp(-b * dt)) / b
        assert env.engine.velocities[0, 0] == pytest.approx(exact, rel=1e-6)  # float32 action: 1.5e-8
    assert len(substeps) >= 2  # the sweep did cross a split


def test_forces_mode_reaches_the_terminal_speed() -> None:
    ball = ref.Ball(15)
    force = 0.05
    b, normal = _virtual_coil_rate(force, ball)
    terminal = (force - ball.c_rr * normal) / (ball.m_eff * b)
    env = gym.make("MagMan/Position-v0").unwrapped
    env.reset(seed=0, options={"starting_positions": [[0.02, 0.1]]})
    for _ in range(15):
        env.step(np.array([force, 0.0], dtype=np.float32))
    assert env.engine.velocities[0, 0] == pytest.approx(terminal, rel=1e-3)


def test_forces_mode_ignores_the_error_control() -> None:
    """The drive does not depend on the pose in forces mode: the same trajectory with and without it."""
    runs = []
    for tol in (None, 1e-9):
        env = gym.make("MagMan/Position-v0", n_objects=3, substep_tolerance=tol)
        env.reset(seed=2)
        rng = np.random.default_rng(0)
        runs.append([env.step(rng.uniform(-0.2, 0.2, 6).astype(np.float32))[4]["true_positions"]
                     for _ in range(20)])
    np.testing.assert_array_equal(runs[0], runs[1])
