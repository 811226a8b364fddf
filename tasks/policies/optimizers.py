"""The optimiser settings the project's training runs with (issue 31): torch's fused Adam unless told otherwise.

SB3 builds every policy's optimiser as ``optimizer_class(params, lr, **optimizer_kwargs)``, ``th.optim.Adam`` by
default, and on CPU torch's Adam then runs one loop of small operations per parameter tensor. ``fused=True``
does the same update (Adam's formula; the floats differ in rounding only, tested) in one kernel per tensor:
``benchmarks/results/update_levers.md`` measured the step of SAC's [256, 256] critics 0.79 -> 0.23 ms and a
whole SAC update of that MLP on shaping-nodyn 0.92-0.94x the time (one thread, same process), and ``make train
TASK=shaping`` on seeds 0-2 0.92x (SAC) and 0.93x (DDPG) the wall time with held-out scores within 0.0006
(``benchmarks/results/optimizer_check.md``).

``make train`` (:func:`tasks.training.train.model_params`) and the set policies ask for it through SB3's own
extension point, ``policy_kwargs["optimizer_kwargs"]``; a zoo entry that gives ``foreach`` or ``fused`` there keeps
its choice, and another optimiser class gets ``foreach=True`` where it takes it. ``python -m rl_zoo3.train`` on the
same entries runs SB3's default Adam (the same learning, slower).
"""

from __future__ import annotations

import inspect
from typing import Any

import torch as th

__all__ = ["FUSED_OPTIMIZERS", "fast_optimizer_kwargs", "with_fast_optimizer"]

#: the optimisers given ``fused=True`` by default (torch's fused CPU kernels exist for these)
FUSED_OPTIMIZERS: tuple[type[th.optim.Optimizer], ...] = (th.optim.Adam, th.optim.AdamW)


def fast_optimizer_kwargs(optimizer_class: type[th.optim.Optimizer], kwargs: dict[str, Any] | None) -> dict[str, Any]:
    """``kwargs`` with ``fused=True`` for Adam / AdamW, else ``foreach=True`` where the optimiser takes it (one
    multi-tensor op per step part), unless ``kwargs`` already chooses ``fused`` or ``foreach`` (or the class is not
    a class: SB3 will say what is wrong with it)."""
    out = dict(kwargs or {})
    if "fused" in out or "foreach" in out or not isinstance(optimizer_class, type):
        return out
    if optimizer_class in FUSED_OPTIMIZERS:
        out["fused"] = True
    elif "foreach" in inspect.signature(optimizer_class).parameters:
        out["foreach"] = True
    return out


def with_fast_optimizer(policy_kwargs: dict[str, Any] | None) -> dict[str, Any]:
    """``policy_kwargs`` (SB3's) with :func:`fast_optimizer_kwargs` applied to its ``optimizer_class`` (default
    Adam) and ``optimizer_kwargs``."""
    out = dict(policy_kwargs or {})
    out["optimizer_kwargs"] = fast_optimizer_kwargs(out.get("optimizer_class", th.optim.Adam),
                                                    out.get("optimizer_kwargs"))
    return out
