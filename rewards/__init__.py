"""Reward terms for the MagMan tasks: pure numpy, no simulator import (model.md 8).

A reward is an object with ``TERMS`` (names), ``DEFAULT_WEIGHTS`` (name -> weight) and
``terms(ctx) -> dict[name, float]``; the task's reward is the weighted sum of the terms, and every term
goes into ``info["reward_terms"]``. :func:`load_reward` takes such an object, a class, or a dotted path
(``"rewards.position:PositionReward"``) that a YAML config can name.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from typing import Any, Protocol, runtime_checkable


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
    return float(sum(w * terms[k] for k, w in weights.items()))
