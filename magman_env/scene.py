"""The scene: everything a viewer, a planner or a harness may want to see of one step, as one frozen value.

The env builds a :class:`Scene` after every reset and step (``env.unwrapped.scene``): the platform fills
in the arena, coils, bodies and forces, and the task adds its part through ONE hook,
``MagManEnv._task_scene`` (goals, desired forces, groups, density target). Views read only this, so a new
task shows up in the rgb frames and the Rerun recordings without an edit to either.

All arrays are copies, in model coordinates: metres, x right, y up, origin at the arena's lower-left corner.
Per-body arrays have one row per *active* body, in the order of ``active_idx``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from magman_env.bodies import Ball, Body, Polygon
from magman_env.palette import rotate

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Scene:
    """One step of the arena.

    Attributes:
        width, height: the arena, m.
        time: simulated time, s. step: control steps since reset.
        coil_positions: (M, 2) m. coil_currents: (M,) A of this step's action in coils mode, else None.
        current_low, current_high: (M,) A, the range of each coil's current.
        bodies: the active bodies (:class:`~magman_env.bodies.Ball` or :class:`~magman_env.bodies.Polygon`).
        active_idx: (n,) their indices among all N objects; n_total: N.
        positions: (n, 2) m, true centres (of mass). angles: (n,) rad. velocities: (n, 2) m/s.
        exerted_forces: (n, 2) N, the coil force of this step's action (forces mode: the requested one).
        requested_forces: (n, 2) N, the forces-mode action, else None.
        goals: (n, 2) m or None. desired_forces: (n, 2) N or None. groups: (n,) int or None.
        density_target: a :class:`rewards.density.Target` the balls' kernel density should match, or None.
    """

    width: float
    height: float
    time: float
    step: int
    coil_positions: FloatArray
    coil_currents: FloatArray | None
    current_low: FloatArray
    current_high: FloatArray
    bodies: tuple[Body, ...]
    active_idx: NDArray[np.intp]
    n_total: int
    positions: FloatArray
    angles: FloatArray
    velocities: FloatArray
    exerted_forces: FloatArray
    requested_forces: FloatArray | None = None
    goals: FloatArray | None = None
    desired_forces: FloatArray | None = None
    groups: NDArray[np.int_] | None = None
    density_target: Any = None

    # --- what views derive from it ------------------------------------------------------------------
    @property
    def coils_mode(self) -> bool:
        return self.coil_currents is not None

    @property
    def is_ball(self) -> NDArray[np.bool_]:
        """(n,) True for balls, False for polygons."""
        return np.array([isinstance(b, Ball) for b in self.bodies], dtype=bool)

    def ball_positions(self) -> FloatArray:
        """(balls, 2) m: the free balls' centres."""
        return self.positions[self.is_ball]

    def outlines(self) -> list[FloatArray]:
        """Each polygon's outline, (vertices, 2) m, in body order."""
        return [rotate(b.local_vertices, float(a), p) for b, p, a in self._polygons()]

    def carried_balls(self) -> list[FloatArray]:
        """Each polygon's carried balls' centres, (balls, 2) m, in body order."""
        return [rotate(b.local_balls, float(a), p) for b, p, a in self._polygons()]

    def _polygons(self) -> list[tuple[Polygon, FloatArray, FloatArray]]:
        return [(b, p, a) for b, p, a in zip(self.bodies, self.positions, self.angles, strict=True)
                if isinstance(b, Polygon)]

    def current_levels(self) -> FloatArray:
        """(M,) each coil's current as a fraction of its largest magnitude, in [-1, 1] (0 in forces mode)."""
        if self.coil_currents is None:
            return np.zeros(len(self.coil_positions))
        peak = np.maximum(np.abs(self.current_low), np.abs(self.current_high))
        return np.clip(self.coil_currents / np.where(peak > 0, peak, 1.0), -1.0, 1.0)
