"""Feedback-controlled Brownian motion (model.md 8; guideline 3 of the source): every ball wanders the arena."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from magman_env.core import MagManEnv
from rewards.coverage import CoverageReward, ErgodicCoverage

COVERAGE_COLUMNS = ("coverage_ux", "coverage_uy", "ergodic")


class BrownianEnv(MagManEnv):
    """Brownian motion: each ball travels (pseudo)randomly all over the surface, independently of the others.

    Registered as ``MagMan/Brownian-v0`` (forces mode, 5 balls, 1000 steps = 20 s).

    ## Observation
    Per ball: (x, y, [vx, vy]); with ``observe_coverage=True`` also (coverage_ux, coverage_uy, ergodic): the
    unit direction that lowers this ball's ergodic metric fastest from where it is (the first-order SMC
    direction of its path so far, ``ErgodicCoverage.descent``) and the metric itself. The metric depends on
    the whole path, so without these the task is not Markov in the observation; the source's task has none.

    ## Reward (``rewards.coverage.CoverageReward``)
    1000 x the decrease this step of the mean ergodic metric of the balls' paths (Mathew and Mezic 2011,
    against the uniform density) - the mean pairwise proximity of the balls - mean |a_i|^2. The term
    ``coverage_growth`` (the growth this step of n^2 E, n the samples so far; its episode sum is T^2 times the
    final metric) is computed too; ``reward_weights={"coverage_gain": 0, "coverage_growth": -1, ...}`` rewards
    it instead (the catalogue's brownian-coverage does).

    ## Success
    ``is_success`` while every ball's ergodic metric is below ``success_metric`` (default 0.2). For scale,
    over 1000 steps: a ball parked anywhere scores 0.7 to 1.3, random actions about 0.6, the PID tracking
    uniform random waypoints about 0.15, and 1000 independent uniform samples (no continuity) about 0.002.
    Truncated after 1000 steps.
    """

    default_reward: ClassVar[object] = CoverageReward

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {**super().default_config(), "n_objects": 5, "coverage_modes": 8, "success_metric": 0.2,
                "observe_coverage": False}

    @property
    def task_columns(self) -> tuple[str, ...]:  # type: ignore[override]
        """The coverage columns where ``observe_coverage`` is set, else none."""
        return COVERAGE_COLUMNS if self.config["observe_coverage"] else ()

    def _task_column_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        k = len(self.task_columns)  # the direction's components within +-1, the metric >= 0 (absent: -1)
        return np.array([-1.0, -1.0, -1.0])[:k], np.array([1.0, 1.0, np.inf])[:k]

    def _task_columns(self) -> np.ndarray:
        """(n_active, 3): the SMC descent direction at each ball's true position and its metric."""
        here = self.engine.positions
        return np.concatenate([self.coverage.descent(here), self.ergodic[:, None]], axis=1)

    def _task_reset(self, options: Mapping[str, Any]) -> None:
        self.coverage = ErgodicCoverage(self.width, self.height, int(self.config["coverage_modes"]))
        self.coverage.reset(len(self.active_idx))

    def _task_update(self) -> None:
        """Add this state to the paths: the ergodic metric now and before it (equal at reset)."""
        ergodic = self.coverage.update(self.engine.positions)
        self.ergodic_before = self.ergodic if self.coverage.count > 1 else ergodic
        self.ergodic = ergodic

    def _reward_context(self, action: np.ndarray) -> dict[str, Any]:
        return {**super()._reward_context(action), "ergodic": self.ergodic, "ergodic_before": self.ergodic_before,
                "samples": self.coverage.count}

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        return False, bool(np.all(self.ergodic < self.config["success_metric"]))
