"""The tests' comparison of two code paths (tests/tolerance.py): rounding passes, a change of behaviour does not."""

from __future__ import annotations

import numpy as np
import pytest
from tolerance import assert_same, difference


def test_rounding_passes_and_a_real_change_fails() -> None:
    rng = np.random.default_rng(0)
    x = rng.normal(size=(30, 4, 2))
    assert_same(np.nextafter(x, np.inf), x)  # one ulp everywhere
    assert_same(x.astype(np.float32), x.astype(np.float32) * np.float32(1 + 2**-23))
    assert difference(x * (1 + 1e-6), x) > 50.0
    with pytest.raises(AssertionError, match="trajectory: off by"):
        assert_same(x * (1 + 1e-6), x, "trajectory")


def test_exact_entries_stay_exact() -> None:
    flags = np.array([True, False, True])
    assert_same(flags, flags.copy())
    assert difference(~flags, flags) == float("inf")
    assert difference(np.arange(3), np.arange(1, 4)) == float("inf")
    assert difference(np.zeros(3), np.zeros(4)) == float("inf")  # shapes
    assert difference(np.array([np.nan, 1.0]), np.array([1.0, 1.0])) == float("inf")  # NaN places
    assert_same(np.array([np.nan, 1.0]), np.array([np.nan, 1.0]))


def test_an_entry_through_zero_is_judged_against_its_scale() -> None:
    """An entry that passes through zero: a rounding-sized error at the crossing passes (scaled by the entry's
    largest magnitude, not by the value there)."""
    x = np.linspace(-1.0, 1.0, 11)
    y = x.copy()
    y[5] = 1e-12  # x[5] is 0
    assert_same(y, x)
    y[5] = 1e-6
    assert difference(y, x) > 1.0
