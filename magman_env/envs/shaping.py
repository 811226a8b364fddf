"""Distribution shaping (model.md 8; seed 4.4): spread the balls into a target density."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from magman_env.core import MagManEnv
from rewards.density import ShapingReward, make_target


class ShapingEnv(MagManEnv):
    """Distribution shaping: move the balls so their kernel density matches a target density.

    Registered as ``MagMan/Shaping-v0`` (forces mode, 10 balls, 200 steps).

    ## Observation
    Per ball: (x, y, [vx, vy]). Swapping two balls does not change the state's value.

    ## Reward (``rewards.density.ShapingReward``)
    -int_arena (f - sum_i g_i)^2 - mean |a_i|^2, closed form; ``target`` is "uniform" (default) or a normal,
    a mixture or a grid (see :mod:`rewards.density`).

    ## Start
    Balls concentrated in the lower-left ``start_region`` fraction of each side (default 0.5), at rest.

    ## Success
    ``is_success`` while the density loss is at most ``success_fraction`` (default 0.4) of the loss at the
    start of the episode (10 balls on a regular 5 x 2 grid score 0.3 of a corner start; the kernels' overlap
    and the walls keep any arrangement above 0). No termination; truncated after 200 steps.

    ## Arguments
    Every platform parameter; ``n_objects`` (default 10), ``target``, ``start_region``, ``success_fraction``.
    """

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {**super().default_config(), "n_objects": 10, "target": "uniform", "start_region": 0.5,
                "success_fraction": 0.4}

    def _default_reward(self) -> object:
        return ShapingReward(self.config["target"])

    def __init__(self, render_mode: str | None = None, **config: Any) -> None:
        super().__init__(render_mode=render_mode, **config)
        self.target = make_target(self.config["target"])

    def _task_start_placement(self) -> tuple[np.ndarray, np.ndarray]:
        f = float(self.config["start_region"])
        return self.sample_placement(((0.0, 0.0), (f * self.width, f * self.height)))

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        return False, self.improved(terms, "density")

    def _task_scene(self) -> dict[str, Any]:
        return {"density_target": self.target}
