"""Reward terms for the MagMan tasks: pure numpy, no simulator import (model.md 8).

A reward is an object with ``TERMS`` (names), ``DEFAULT_WEIGHTS`` (name -> weight) and
``terms(ctx) -> dict[name, float]``; the task's reward is the weighted sum of the terms, and every term
goes into ``info["reward_terms"]``. :func:`load_reward` takes such an object, a class, or a dotted path
(``"rewards.position:PositionReward"``) that a YAML config can name. :func:`total` and :func:`squared_sum` are
the sums the terms use: a reward is computed every control step on arrays of a few dozen entries, where a numpy
reduction's fixed cost (1-2 us) is most of the step's time outside the engine (issue 30).
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

#: Up to this many entries :func:`total` adds a Python list (a numpy reduction costs about 1-2 us a call
#: whatever its size; summing 20 floats in Python, a fraction of that); above it numpy's pairwise sum.
SMALL_SUM = 64
_FLOAT64 = np.dtype(np.float64)


@runtime_checkable
class Reward(Protocol):
    """The reward interface. ``ctx`` holds the true state (see each task's docstring for its keys)."""

    TERMS: tuple[str, ...]
    DEFAULT_WEIGHTS: Mapping[str, float]

    def terms(self, ctx: Mapping[str, Any]) -> dict[str, float]: ...


def load_reward(spec: object, **kwargs: Any) -> Reward:
    """A reward object from an instance, a class, or a ``"package.module:Name"`` / ``"package.module.Name"``
    path; ``kwargs`` go to the class."""
    obj = spec
    if isinstance(spec, str):
        module, sep, name = spec.partition(":")
        if not sep:
            module, _, name = spec.rpartition(".")
        try:
            obj = getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError, ValueError) as exc:
            raise ValueError(f"cannot load reward {spec!r}: {exc}") from exc
    if isinstance(obj, type):
        obj = obj(**kwargs)
    if not isinstance(obj, Reward):
        raise ValueError(f"{spec!r} is not a reward: it needs TERMS, DEFAULT_WEIGHTS and terms(ctx)")
    return obj


def weighted_sum(terms: Mapping[str, float], weights: Mapping[str, float]) -> float:
    """sum_k w_k * term_k over the weighted terms, as a Python float."""
    out = 0.0
    for k, w in weights.items():  # a loop, not sum() over a generator: the same additions, in the same order
        out += w * terms[k]
    return float(out)


def total(values: NDArray[np.floating]) -> float:
    """sum of ``values`` as a Python float: ``float(values.sum())`` up to rounding (the order of the additions
    differs for a small array, added in turn; a larger one goes to numpy)."""
    if values.size <= SMALL_SUM:
        return float(sum(values.reshape(-1).tolist()))
    return float(values.sum())


def squared_sum(values: NDArray[np.floating]) -> float:
    """sum of the squares of ``values`` (any shape) as a Python float: ``float((values * values).sum())`` up to
    rounding, without the temporary (a dot product, for float64)."""
    a = np.asarray(values)
    if a.dtype is _FLOAT64:
        return float(np.vdot(a, a))
    return float((a * a).sum())
