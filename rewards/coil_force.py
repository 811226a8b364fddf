"""Coil control (model.md 8, seed eq. 4.6-4.8): reach a desired planar force on each ball.

L1 = sum_i |F_i - F_i*| (N). L2 = sum_i cos(phi_i) + (cos(phi_i) - 1.5) |F_i - F_i*|, phi_i the angle between
the exerted and the desired force. Decision: the source calls L2 a loss, but its first term rewards
alignment and its second is always a penalty (cos - 1.5 < 0), so L2 is used as a reward (maximised), and
L1 as a loss (reward = -L1).

``relative_error`` = sum_i |F_i - F_i*| / |F_i*| (dimensionless) is the coil-control metric's own term (the
task catalogue's median relative force error); a task weights it instead of L1 where forces of every size
should count alike (``coil-arena``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from rewards import squared_sum, total

FloatArray = NDArray[np.float64]
REWARD_TYPES = ("L1", "L2")


def force_errors(exerted: FloatArray, desired: FloatArray) -> FloatArray:
    """|F_i - F_i*| in newtons, (N,)."""
    d = exerted - desired
    return np.hypot(d[:, 0], d[:, 1])


def cosines(exerted: FloatArray, desired: FloatArray) -> FloatArray:
    """cos of the angle between exerted and desired force, (N,); 0 where either is zero."""
    dot = (exerted * desired).sum(axis=1)
    norm = np.hypot(exerted[:, 0], exerted[:, 1]) * np.hypot(desired[:, 0], desired[:, 1])
    return np.where(norm > 0, dot / np.where(norm > 0, norm, 1.0), 0.0)


class CoilForceReward:
    """Terms: ``force_error`` (L1, N), ``relative_error`` (sum |dF| / |F*|, dimensionless; 0 where F* = 0
    exactly), ``cos_angle`` (sum of cosines), ``angle_weighted_error`` (sum (cos - 1.5) |dF|), ``action`` (sum
    of squared currents, A^2).

    ``reward_type="L1"``: reward = -force_error; ``"L2"``: reward = cos_angle + angle_weighted_error.
    ``ctx``: coil_forces (N, 2) exerted at the start of the step, desired_forces (N, 2), action.
    """

    TERMS = ("force_error", "relative_error", "cos_angle", "angle_weighted_error", "action")

    def __init__(self, reward_type: str = "L1") -> None:
        if reward_type not in REWARD_TYPES:
            raise ValueError(f"reward_type must be one of {REWARD_TYPES}, got {reward_type!r}")
        self.reward_type = reward_type
        self.DEFAULT_WEIGHTS: Mapping[str, float] = (
            {"force_error": -1.0} if reward_type == "L1" else {"cos_angle": 1.0, "angle_weighted_error": 1.0})

    def terms(self, ctx: Mapping[str, Any]) -> dict[str, float]:
        exerted, desired, action = ctx["coil_forces"], ctx["desired_forces"], ctx["action"]
        err = force_errors(exerted, desired)
        cos = cosines(exerted, desired)
        size = np.hypot(desired[:, 0], desired[:, 1])
        return {
            "force_error": total(err),
            "relative_error": total(np.where(size > 0, err / np.where(size > 0, size, 1.0), 0.0)),
            "cos_angle": total(cos),
            "angle_weighted_error": total((cos - 1.5) * err),
            "action": squared_sum(action),
        }
