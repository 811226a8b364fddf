"""The aggregates over seeds (tasks/evaluation/aggregate.py) against direct computations."""

import numpy as np
import pytest
from scipy import stats

from tasks.evaluation import aggregate
from tasks.evaluation.aggregate import iqm, iqm_interval, probability_of_improvement


def test_iqm_is_the_scipy_trimmed_mean_of_the_middle_half():
    values = np.random.default_rng(3).normal(size=40)
    assert iqm(values) == pytest.approx(stats.trim_mean(values, 0.25))


def test_the_bootstraps_iqm_is_rliables_float_for_float():
    """The bootstrap's own IQM (no scipy wrapper) gives rliable's floats: sizes 1-13, ties, several tasks."""
    from rliable import metrics

    rng = np.random.default_rng(7)
    for shape in [(n,) for n in range(1, 14)] + [(3, 2), (4, 3), (5, 7), (2, 1)]:
        for values in (rng.normal(size=shape), rng.integers(0, 3, size=shape).astype(float)):
            assert aggregate._iqm_of(values) == float(metrics.aggregate_iqm(values)), shape


def test_the_bootstraps_probability_of_improvement_is_rliables_float_for_float():
    """Ties within and across the two, equal columns, run counts that differ, one to four tasks."""
    from rliable import metrics

    rng = np.random.default_rng(9)
    for nx, ny, tasks in ((3, 3, 1), (2, 5, 3), (4, 4, 2), (1, 3, 4), (5, 2, 1)):
        for ties in (False, True):
            x, y = ((rng.integers(0, 3, size=(n, tasks)) / 2 if ties else rng.uniform(size=(n, tasks)))
                    for n in (nx, ny))
            assert aggregate._poi_of(x, y) == float(metrics.probability_of_improvement(x, y)), (nx, ny, tasks)
    same = rng.uniform(size=(3, 2))
    assert aggregate._poi_of(same, same.copy()) == float(metrics.probability_of_improvement(same, same)) == 0.5


def test_the_intervals_are_rliables_with_its_own_functions(monkeypatch):
    """The same intervals as the bootstraps with rliable's (slow) aggregate_iqm and probability of improvement."""
    from rliable import metrics

    values, other = np.random.default_rng(8).uniform(size=(6, 2)), np.random.default_rng(10).uniform(size=(4, 2))
    fast, fast_poi = iqm_interval(values), probability_of_improvement(values, other, reps=300)
    monkeypatch.setattr(aggregate, "_iqm_of", lambda x: float(metrics.aggregate_iqm(x)))
    monkeypatch.setattr(aggregate, "_poi_of", lambda x, y: float(metrics.probability_of_improvement(x, y)))
    assert iqm_interval(values) == fast
    assert probability_of_improvement(values, other, reps=300) == fast_poi


def test_interval_brackets_the_point_and_is_reproducible():
    values = np.random.default_rng(4).uniform(size=10)
    point, low, high = iqm_interval(values)
    assert low <= point <= high and high - low > 0
    assert iqm_interval(values) == (point, low, high)
    assert iqm_interval([0.7]) == (0.7, 0.7, 0.7)


def test_probability_of_improvement_counts_pairs_and_ties_half():
    x, y = np.array([1.0, 2.0, 3.0]), np.array([2.0, 2.0])
    # pairs (x_i, y_j): 1<2 twice, 2=2 twice (half each), 3>2 twice -> (0 + 1 + 2) / 6
    assert probability_of_improvement(x, y, reps=100)[0] == pytest.approx(0.5)
    a, b = np.random.default_rng(5).uniform(size=(4, 3)), np.random.default_rng(6).uniform(size=(5, 3))
    assert (probability_of_improvement(a, b, reps=100)[0] + probability_of_improvement(b, a, reps=100)[0]
            == pytest.approx(1.0))


def test_bad_scores_are_one_line_errors():
    with pytest.raises(ValueError, match="finite"):
        iqm([0.5, float("nan")])
    with pytest.raises(ValueError, match="same tasks"):
        probability_of_improvement(np.zeros((2, 2)), np.zeros((2, 3)))


def test_the_bootstrap_leaves_numpy_global_generator_alone():
    np.random.seed(11)  # noqa: NPY002
    want = np.random.random()  # noqa: NPY002
    np.random.seed(11)  # noqa: NPY002
    iqm_interval([0.1, 0.5, 0.9])
    assert np.random.random() == want  # noqa: NPY002
