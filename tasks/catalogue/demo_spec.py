"""The zoo key ``demonstrations`` (DAgger's settings) as data: parsed and checked without importing DAgger,
torch or the envs, so validating a zoo entry (:func:`tasks.catalogue.configs.validate_hyperparams`) stays light."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from magman_env.control.registry import CONTROLLERS
from tasks.errors import UsageError


@dataclass(frozen=True)
class Demonstrations:
    """The zoo key ``demonstrations``: expert (controller name), DAgger iterations, episodes per iteration,
    Adam steps per iteration, batch size, learning rate."""

    expert: str
    iterations: int = 10
    episodes: int = 20
    grad_steps: int = 3000
    batch_size: int = 256
    learning_rate: float = 1e-3

    @classmethod
    def parse(cls, value: Any) -> Demonstrations:
        """From the zoo value (a dict); a :class:`UsageError` naming the bad field otherwise."""
        if not isinstance(value, dict) or "expert" not in value:
            raise UsageError(f"demonstrations takes dict(expert=..., iterations=..., ...), got {value!r}")
        fields = set(cls.__dataclass_fields__)
        unknown = sorted(set(value) - fields)
        if unknown:
            raise UsageError(f"demonstrations: unknown field(s) {', '.join(unknown)}; "
                             f"valid: {', '.join(sorted(fields))}")
        if value["expert"] not in CONTROLLERS:
            raise UsageError(f"demonstrations expert {value['expert']!r}: valid: {', '.join(CONTROLLERS)}")
        for key in ("iterations", "episodes", "grad_steps", "batch_size"):
            v = value.get(key, 1)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise UsageError(f"demonstrations {key} must be an integer >= 1, got {v!r}")
        lr = value.get("learning_rate", 1e-3)
        if isinstance(lr, bool) or not isinstance(lr, int | float) or not lr > 0:
            raise UsageError(f"demonstrations learning_rate must be a number > 0, got {lr!r}")
        return cls(**value)
