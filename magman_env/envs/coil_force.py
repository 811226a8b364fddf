"""Coil control (SPEC 8; seed 4.3): find the currents that exert a desired force on each ball."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from magman_env.core import MagManEnv, xy
from rewards.coil_force import CoilForceReward, force_errors

# Decision: the desired-force columns of the observation are bounded by +-max(desired_force_max,
# DESIRED_FORCE_BOUND) N per axis, so a user-given desired force up to 1 N (four times the 0.24 N peak of one
# coil on a 15 mm ball, SPEC 2) fits the space; a larger one is refused at reset.
DESIRED_FORCE_BOUND = 1.0  # N per axis


class CoilForceEnv(MagManEnv):
    """Coil control: the action is every coil's current; the goal is a desired planar force on each ball.

    Registered as ``MagMan/CoilForce-v0`` (coils mode, 1 ball, 100 steps).

    ## Observation
    Per ball: (x, y, [vx, vy,] Fx*, Fy*): position (m), velocity (m/s), desired force (N).

    ## Reward (``rewards.coil_force.CoilForceReward``, ``reward_type`` "L1" or "L2")
    L1: -sum_i |F_i - F_i*|; L2: sum_i cos(phi_i) + (cos(phi_i) - 1.5) |F_i - F_i*|, with F_i the coil force
    of this step's currents at the ball's position at the start of the step (``info["coil_forces"]``).

    ## Start
    Uniform in the arena, or normal about the centre with ``start_std`` m (the source's curriculum; the
    ``StartCurriculum`` wrapper widens it). Desired forces uniform in a disc of ``desired_force_max`` N,
    resampled at reset (``reset(options={"desired_forces": (N, 2)})`` fixes them; a component beyond
    +-max(desired_force_max, 1 N), the observation's bound, raises ``ValueError``).

    ## Success
    ``is_success`` while the force error, averaged over the episode so far and over the balls, is below
    ``success_tolerance`` (fraction, default 0.2) of the desired force magnitude. No termination; truncated
    after 100 steps.
    """

    task_columns: ClassVar[tuple[str, ...]] = ("desired_fx", "desired_fy")

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {**super().default_config(), "simulation_mode": "coils", "reward_type": "L1",
                "desired_force_max": 0.1, "start_std": None, "success_tolerance": 0.2}

    def __init__(self, render_mode: str | None = None, **config: Any) -> None:
        super().__init__(render_mode=render_mode, **config)
        self.start_std = self.config["start_std"]

    def _default_reward(self) -> object:
        return CoilForceReward(self.config["reward_type"])

    def _task_column_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        b = self._desired_bound()
        return np.full(2, -b), np.full(2, b)

    def _desired_bound(self) -> float:
        """N per axis: the observation bound of a desired force."""
        return max(float(self.config["desired_force_max"]), DESIRED_FORCE_BOUND)

    def _task_option_names(self) -> tuple[str, ...]:
        return ("desired_forces",)

    def _task_reset(self, options: Mapping[str, Any]) -> None:
        self._relative_sum = 0.0
        n = len(self.active_idx)
        if "desired_forces" in options:
            self.desired = self._rows(options["desired_forces"], "desired_forces")
            b = self._desired_bound()
            bad = np.flatnonzero((np.abs(self.desired) > b).any(axis=1))
            if bad.size:
                k = int(bad[0])
                raise ValueError(
                    f"reset option 'desired_forces': object {int(self.active_idx[k])} asks for "
                    f"{xy(self.desired[k])} N; allowed: each component within +-{b} N "
                    "(max(desired_force_max, 1 N), the observation's bound)")
        else:
            r = float(self.config["desired_force_max"]) * np.sqrt(self.np_random.uniform(size=n))
            t = self.np_random.uniform(-np.pi, np.pi, size=n)
            self.desired = np.stack([r * np.cos(t), r * np.sin(t)], axis=1)

    def _task_columns(self) -> np.ndarray:
        return self.desired

    def _reward_context(self, action: np.ndarray) -> dict[str, Any]:
        ctx = super()._reward_context(action)
        ctx["desired_forces"] = self.desired
        return ctx

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        exerted = self._last_coil_forces[self.active_idx]
        if self._steps == 0:
            return False, False
        err = force_errors(exerted, self.desired)
        target = np.hypot(self.desired[:, 0], self.desired[:, 1])
        self._relative_sum += float(np.mean(err / np.maximum(target, 1e-9)))
        return False, bool(self._relative_sum / self._steps <= self.config["success_tolerance"])

    def render_desired_forces(self) -> np.ndarray:
        return self.desired
