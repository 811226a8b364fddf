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

TOLERANCE_M = 1e-3  # the bound on the 1 s position error


@functools.cache
def reference(name: str, diameter: int) -> np.ndarray:
    scenario = next(s for s in ref.SCENARIOS if s.name == name)
    return ref.rk4_trajectory(np.array(scenario.start), scenario.schedule, ref.Ball(diameter), scenario.steps,
                              substeps=50)


def engine_trajectory(name: str, diameter: int, **params: object) -> np.ndarray:
    return ref.engine_trajectory(next(s for s in ref.SCENARIOS if s.name == name), diameter, **params)


def test_reference_is_converged() -> None:
    s = ref.SCENARIOS[0]
    coarse = ref.rk4_trajectory(np.array(s.start), s.schedule, ref.Ball(15), s.steps, substeps=25)
    assert np.abs(coarse - reference(s.name, 15)).max() < 1e-6


CASES = [(s.name, d) for s in ref.SCENARIOS for d in (10, 15)]
# The one case the default step misses: two neighbouring coils toggled near the ball's resonance amplify a
# 1 um perturbation of the start ~160 times (benchmarks/results/fidelity.md), so the default 1/200 s step's
# ~30 um local error grows to ~6 mm; substep_tolerance brings it under 1 mm.
HARD = ("neighbours toggled every 100 ms", 15)


@pytest.mark.parametrize(("name", "diameter"), [
    pytest.param(*c, marks=pytest.mark.xfail(strict=True, reason="ill-conditioned; needs substep_tolerance"))
    if c == HARD else c for c in CASES])
def test_default_step_follows_the_model_within_1_mm(name: str, diameter: int) -> None:
    error = np.hypot(*(engine_trajectory(name, diameter) - reference(name, diameter)).T).max()
    assert error <= TOLERANCE_M


def test_adaptive_step_follows_the_ill_conditioned_case_within_1_mm() -> None:
    error = np.hypot(*(engine_trajectory(*HARD, substep_tolerance=2e-7) - reference(*HARD)).T).max()
    assert error <= TOLERANCE_M


def test_error_shrinks_at_second_order() -> None:
    name = ref.SCENARIOS[0].name
    errors = [np.hypot(*(engine_trajectory(name, 15, physics_substeps=n) - reference(name, 15)).T).max()
              for n in (4, 8)]
    assert errors[1] < errors[0] / 3.0  # second order: / 4 per halving of the step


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
    env = gym.make("MagMan/Position-v0", force_limit=0.2).unwrapped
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
