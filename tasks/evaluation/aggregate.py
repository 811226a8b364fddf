"""Aggregates over seeds and tasks, the way ``rliable`` (Agarwal et al., 2021) reports them: the interquartile
mean (IQM) with a 95 % stratified bootstrap interval, and the probability of improvement of one method over
another. Scores are whatever the caller passes (normalised scores, success rates): one value per run.

Decision: the bootstrap is seeded (0) and uses 2,000 repetitions (rliable's default
50,000 takes seconds per cell on this machine and moves the interval's ends by less than 0.002 on our tables),
so a table regenerated from the same records is the same table.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence

import numpy as np

#: bootstrap repetitions and confidence of every interval
REPS, CONFIDENCE = 2_000, 0.95


def _matrix(scores: Sequence[float] | np.ndarray) -> np.ndarray:
    """``(runs, tasks)`` float array: one task when ``scores`` is 1-D."""
    arr = np.asarray(scores, dtype=float)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2 or arr.shape[0] < 1 or not np.all(np.isfinite(arr)):
        raise ValueError(f"scores must be a non-empty (runs,) or (runs, tasks) array of finite values (got shape "
                         f"{arr.shape})")
    return arr


def _iqm_of(x: np.ndarray) -> float:
    """rliable's ``aggregate_iqm`` of ``x`` (``scipy.stats.trim_mean(x, 0.25, axis=None)``) without scipy's
    argument-checking wrapper, which took 0.5 ms of each of the bootstrap's 2,000 resamples: the same partition
    and the same mean of the same slice, so the same float (tested against rliable)."""
    a = np.ravel(x)
    low = int(0.25 * a.size)
    high = a.size - low
    return float(np.mean(np.partition(a, (low, high - 1))[low:high]))


def _poi_of(x: np.ndarray, y: np.ndarray) -> float:
    """rliable's ``probability_of_improvement`` of ``x`` over ``y`` ((runs, tasks) each) without scipy: per task,
    0.5 where the two columns are equal, else the Mann-Whitney U of x (the pairs x > y plus half the ties, which
    is what scipy's rank sum gives, exactly: both are small multiples of 0.5) over the pair count; then the mean
    over tasks. The same floats (tested against rliable)."""
    probs = []
    for t in range(x.shape[1]):
        a, b = x[:, t], y[:, t]
        if np.array_equal(a, b):
            probs.append(0.5)
        else:
            u = np.sum(a[:, None] > b[None, :]) + 0.5 * np.sum(a[:, None] == b[None, :])
            probs.append(float(u) / (len(a) * len(b)))
    return float(np.mean(probs))


def iqm(scores: Sequence[float] | np.ndarray) -> float:
    """The interquartile mean of all values of ``scores`` (rliable's ``aggregate_iqm``)."""
    from rliable import metrics

    return float(metrics.aggregate_iqm(_matrix(scores)))


def _bootstrap(score_dict: dict, func, reps: int = REPS) -> tuple[float, float]:  # type: ignore[type-arg, no-untyped-def]
    """The 95 % interval of ``func`` over ``score_dict``'s one entry (rliable's stratified bootstrap). rliable
    1.2 draws its resamples from NumPy's global generator whatever ``random_state`` says, so the global state is
    seeded with 0 for the call and put back after it; arch's warning that ``random_state`` is deprecated is
    silenced."""
    from rliable import library as rly

    state = np.random.get_state()  # noqa: NPY002  (rliable draws from the global generator)
    try:
        np.random.seed(0)  # noqa: NPY002
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FutureWarning)
            _, ci = rly.get_interval_estimates(score_dict, func, reps=reps, confidence_interval_size=CONFIDENCE)
    finally:
        np.random.set_state(state)  # noqa: NPY002
    low, high = next(iter(ci.values()))
    return float(low[0]), float(high[0])


def iqm_interval(scores: Sequence[float] | np.ndarray) -> tuple[float, float, float]:
    """``(iqm, low, high)``: the IQM of ``scores`` ((runs,) or (runs, tasks)) and its 95 % stratified bootstrap
    interval. One run gives a zero-width interval."""
    from rliable import metrics

    arr = _matrix(scores)
    point = float(metrics.aggregate_iqm(arr))
    if arr.shape[0] < 2:
        return point, point, point
    return (point, *_bootstrap({"x": arr}, lambda x: np.array([_iqm_of(x)])))


def probability_of_improvement(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray, reps: int = REPS
                               ) -> tuple[float, float, float]:
    """``(P(X > Y), low, high)``: the probability that a run of ``x`` scores above a run of ``y`` on the same
    task (ties count half), averaged over tasks, with its 95 % bootstrap interval. ``x`` and ``y``: (runs,) or
    (runs, tasks) with the same tasks; their run counts may differ."""
    from rliable import metrics

    a, b = _matrix(x), _matrix(y)
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"x and y must cover the same tasks (got {a.shape[1]} and {b.shape[1]} columns)")
    point = float(metrics.probability_of_improvement(a, b))
    if min(a.shape[0], b.shape[0]) < 2:
        return point, point, point
    def poi(s: np.ndarray, t: np.ndarray) -> np.ndarray:
        return np.array([_poi_of(s, t)])

    return (point, *_bootstrap({"xy": [a, b]}, poi, reps))


def summary(groups: Mapping[str, Sequence[float]]) -> dict[str, tuple[float, float, float]]:
    """:func:`iqm_interval` of each group's scores."""
    return {name: iqm_interval(values) for name, values in groups.items()}
