"""The coil model against model.md 1-3's formulas and check values."""

from __future__ import annotations

import numpy as np
import pytest

from magman_env.physics.coil_model import (
    coil_interaction,
    field_gain,
    field_gain_inverse,
    field_magnitude_gradient,
    potential_energy,
)
from magman_env.physics.constants import BALL_10MM, BALL_15MM, BALL_20MM, BALL_30MM, BALL_SPECS, C_RR_15MM

ORIGIN = np.zeros((1, 2))


def one(ball: np.ndarray, spec=BALL_15MM, current: float = 0.44, coils: np.ndarray = ORIGIN):
    balls = np.atleast_2d(np.asarray(ball, dtype=float))
    n = len(balls)
    return coil_interaction(balls, coils, np.full(len(coils), current), np.full(n, spec.c), np.full(n, spec.d))


def test_field_gain_check_value() -> None:
    assert field_gain(0.44) == pytest.approx(1.00877, abs=5e-6)
    assert field_gain(0.0) == 0.0
    assert field_gain(-0.2) == pytest.approx(-field_gain(0.2))


def test_field_gain_inverse_round_trip() -> None:
    i = np.linspace(-0.44, 0.44, 41)
    np.testing.assert_allclose(field_gain_inverse(field_gain(i)), i, atol=1e-12)


def test_peak_planar_force_of_one_coil() -> None:
    rho = BALL_15MM.d / np.sqrt(5.0)
    assert rho == pytest.approx(6.395e-3, abs=1e-6)
    f = one([rho, 0.0]).force[0]
    assert np.hypot(*f) == pytest.approx(0.2381, abs=1e-4)
    assert f[0] < 0.0  # attracts towards the coil
    # and it is the maximum over distance
    r = np.linspace(1e-4, 0.05, 2001)
    mags = np.hypot(*one(np.stack([r, np.zeros_like(r)], axis=1)).force.T)
    assert r[np.argmax(mags)] == pytest.approx(rho, abs=5e-5)


def test_vertical_force_above_the_coil() -> None:
    inter = one([0.0, 0.0])
    assert inter.force_z[0] == pytest.approx(-0.920, abs=1e-3)
    np.testing.assert_allclose(inter.force[0], 0.0, atol=1e-15)


TABLE = [(10, 4.09e-3, -2.041e-10, 0.0133), (15, 13.76e-3, -5.407e-10, 0.0143),
         (20, 32.64e-3, -16.60e-10, 0.0166), (30, 110e-3, -18.5e-10, 0.0216)]


@pytest.mark.parametrize(("mm", "mass", "c", "d"), TABLE)
def test_ball_table(mm: int, mass: float, c: float, d: float) -> None:
    spec = BALL_SPECS[mm]
    assert spec.diameter == pytest.approx(mm / 1000)
    assert (spec.mass, spec.c, spec.d) == (mass, c, d)
    assert spec.rolling_resistance == pytest.approx(C_RR_15MM * 15 / mm)


def test_steel_density_confirms_diameters() -> None:
    """The table's masses are those of steel balls of that diameter (model.md 2's decision)."""
    for spec in (BALL_10MM, BALL_15MM, BALL_20MM, BALL_30MM):
        density = spec.mass / (np.pi / 6 * spec.diameter**3)
        assert 7500 < density < 8000


def test_superposition_of_two_coils() -> None:
    rng = np.random.default_rng(1)
    balls = rng.uniform(0, 0.2, (7, 2))
    coils = np.array([[0.0625, 0.0875], [0.0875, 0.0875]])
    c, d = np.full(7, BALL_20MM.c), np.full(7, BALL_20MM.d)
    both = coil_interaction(balls, coils, np.array([0.3, 0.1]), c, d)
    a = coil_interaction(balls, coils[:1], np.array([0.3]), c, d)
    b = coil_interaction(balls, coils[1:], np.array([0.1]), c, d)
    np.testing.assert_allclose(both.force, a.force + b.force, rtol=1e-12)
    np.testing.assert_allclose(both.force_z, a.force_z + b.force_z, rtol=1e-12)
    np.testing.assert_allclose(both.field, a.field + b.field, rtol=1e-12)  # fields add as vectors
    # ... but |B| does not: the eddy gradient cannot be computed coil by coil
    g_both = field_magnitude_gradient(both.field, both.jacobian)
    g_sum = field_magnitude_gradient(a.field, a.jacobian) + field_magnitude_gradient(b.field, b.jacobian)
    assert np.abs(g_both - g_sum).max() > 1e-3 * np.abs(g_both).max()


def test_monopole_field_formula() -> None:
    inter = one([0.003, -0.004], current=0.3)
    x, y, d = 0.003, -0.004, BALL_15MM.d
    expected = 3.565e-5 * field_gain(0.3) * np.array([x, y, d]) / (x * x + y * y + d * d) ** 1.5
    np.testing.assert_allclose(inter.field[0], expected, rtol=1e-12)


def central_difference(fn, balls: np.ndarray, k: int, h: float = 1e-7) -> np.ndarray:  # type: ignore[no-untyped-def]
    """d fn(balls) / d balls[:, k] by central differences, every ball moved at once (fn is per ball)."""
    step = np.zeros(2)
    step[k] = h
    return (fn(balls + step) - fn(balls - step)) / (2 * h)


def test_gradient_of_field_magnitude_matches_finite_differences() -> None:
    rng = np.random.default_rng(2)
    coils = rng.uniform(0, 0.2, (9, 2))
    currents = rng.uniform(0, 0.44, 9)
    balls = rng.uniform(0, 0.2, (6, 2))
    c, d = np.full(6, BALL_15MM.c), np.full(6, BALL_15MM.d)
    inter = coil_interaction(balls, coils, currents, c, d)
    grad = field_magnitude_gradient(inter.field, inter.jacobian)
    for k in range(2):
        numeric = central_difference(lambda p: np.linalg.norm(coil_interaction(p, coils, currents, c, d).field,
                                                               axis=1), balls, k)
        np.testing.assert_allclose(grad[:, k], numeric, rtol=1e-5, atol=1e-9)


def test_force_is_minus_gradient_of_potential() -> None:
    rng = np.random.default_rng(3)
    coils = rng.uniform(0, 0.2, (5, 2))
    currents = rng.uniform(0, 0.44, 5)
    balls = rng.uniform(0, 0.2, (4, 2))
    c, d = np.full(4, BALL_15MM.c), np.full(4, BALL_15MM.d)
    force = coil_interaction(balls, coils, currents, c, d, with_field=False).force
    for k in range(2):
        du = central_difference(lambda p: potential_energy(p, coils, currents, c, d), balls, k)
        np.testing.assert_allclose(force[:, k], -du, rtol=1e-6, atol=1e-12)


def test_zero_current_zero_field() -> None:
    inter = one([0.01, 0.0], current=0.0)
    assert np.all(inter.force == 0.0) and np.all(inter.field == 0.0)
    assert np.all(field_magnitude_gradient(inter.field, inter.jacobian) == 0.0)
