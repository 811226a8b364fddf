"""Coil arrays: where the coils are, what current they take, and the force law they follow (model.md 1-3).

An :class:`ActuatorArray` holds M coils that share one force law, evaluated for all coils and all balls at
once (the source's ``ActuatorArray``, seed 3.2.3). Several arrays may be used together; their currents are
concatenated in the action, their forces add and their fields add as vectors.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from magman_env.physics.coil_model import CoilInteraction, coil_interaction
from magman_env.physics.constants import COIL_OFFSET, COIL_PITCH, CURRENT_MAX, CURRENT_MIN, GRID_SIZE

#: ``force_function(balls (N,2) m, coils (M,2) m, currents (M,) A, c (N,), d (N,), with_field) ->
#: CoilInteraction``. A custom function may return ``field=None``; eddy damping is then zero.
ForceFunction = Callable[..., CoilInteraction]


@dataclass
class ActuatorArray:
    """M coils sharing one force law.

    Args:
        positions: (M, 2) coil centres in metres.
        current_min, current_max: A; the action range of each coil (hardware: 0 .. 0.44 A).
        force_function: the force law; default the identified MagMan coil (model.md 2-3).
    """

    positions: NDArray[np.float64]
    current_min: float = CURRENT_MIN
    current_max: float = CURRENT_MAX
    force_function: ForceFunction = coil_interaction

    def __post_init__(self) -> None:
        self.positions = np.ascontiguousarray(self.positions, dtype=np.float64)
        if self.positions.ndim != 2 or self.positions.shape[1] != 2 or len(self.positions) == 0:
            raise ValueError(f"actuator positions must have shape (M>=1, 2), got {self.positions.shape}")
        if not self.current_max > self.current_min:
            raise ValueError("current_max must exceed current_min")

    def __len__(self) -> int:
        return len(self.positions)


def grid_positions(rows: int = GRID_SIZE, cols: int = GRID_SIZE, pitch: float = COIL_PITCH,
                   offset: tuple[float, float] = (COIL_OFFSET, COIL_OFFSET)) -> NDArray[np.float64]:
    """Coil centres of a rectangular grid: coil k at (x0 + pitch (k mod cols), y0 + pitch (k div cols))."""
    k = np.arange(rows * cols)
    return np.stack([offset[0] + pitch * (k % cols), offset[1] + pitch * (k // cols)], axis=1).astype(np.float64)


def magman_grid() -> ActuatorArray:
    """The real platform: 8 x 8 coils, pitch 25 mm, the first centred 12.5 mm from the walls (model.md 1)."""
    return ActuatorArray(grid_positions())


def parse_actuators(actuators: object) -> list[ActuatorArray]:
    """``None`` (the MagMan grid), one array, a list of arrays, or an (M, 2) list of coil positions."""
    if actuators is None:
        return [magman_grid()]
    if isinstance(actuators, ActuatorArray):
        return [actuators]
    if isinstance(actuators, Sequence | np.ndarray) and len(actuators) > 0:
        if all(isinstance(a, ActuatorArray) for a in actuators):
            return list(actuators)  # type: ignore[arg-type]
        arr = np.asarray(actuators, dtype=np.float64)
        return [ActuatorArray(arr)]
    raise ValueError(
        "actuators must be None (the 8 x 8 MagMan grid), an ActuatorArray, a list of them, or an (M, 2) "
        f"list of coil positions in metres; got {actuators!r}"
    )
