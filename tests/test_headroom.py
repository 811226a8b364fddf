"""benchmarks/headroom.py (issue 29): the arrangement search behind the headroom table."""

from __future__ import annotations

import numpy as np

from benchmarks import headroom
from magman_env.control.planners import ARRANGEMENT_CLEARANCE


def test_overlap_check_counts_only_pairs_closer_than_their_radii() -> None:
    radius = np.array([0.01, 0.01])
    assert headroom._overlaps(np.array([[0.0, 0.0], [0.019, 0.0]]), radius)
    assert not headroom._overlaps(np.array([[0.0, 0.0], [0.0201, 0.0]]), radius)


def test_the_search_includes_the_teachers_arrangement_so_it_finds_no_worse() -> None:
    """The search starts from the planner's own start (the checkerboard), so its best loss is at most the
    teacher's planned arrangement's; every arrangement it keeps is free of overlaps."""
    planned, best, valid = headroom.best_arrangement("mixing-nodyn", starts=1, clearance=ARRANGEMENT_CLEARANCE)
    assert valid >= 1 and np.isfinite(best)
    assert best <= planned + 1e-9 * abs(planned)
