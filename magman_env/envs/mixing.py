"""Mixing of two groups (model.md 8; seed 4.5): interleave a red and a blue group evenly over the arena."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from magman_env.bodies import Ball, check_room, parse_object
from magman_env.config import merge_config
from magman_env.core import MagManEnv
from rewards.density import UniformTarget
from rewards.mixing import MixingReward


class MixingEnv(MagManEnv):
    """Mixing: two groups of balls, red (0) and blue (1), start on opposite halves and must mix.

    Registered as ``MagMan/Mixing-v0`` (forces mode, 5 red + 5 blue balls, 200 steps).

    ## Observation
    Per ball: (x, y, [vx, vy,] group) with group 0 (red) or 1 (blue).

    ## Reward (``rewards.mixing.MixingReward``)
    -(||G_r - u|| + ||G_b - u|| + ||G_r - G_b||) - mean |a_i|^2, closed form.

    ## Start
    Red balls uniform in the left half, blue in the right half, at rest.

    ## Success
    ``is_success`` while the mixing loss is at most ``success_fraction`` (default 0.6) of its value at the
    start of the episode (5 + 5 balls in a 5 x 2 checkerboard score 0.48 of a separated start).
    No termination; truncated after 200 steps.

    ## Arguments
    Every platform parameter; ``n_red``, ``n_blue`` (integers >= 1, default 5 each, together no more than the
    arena holds; ``objects`` may instead list balls with ``group`` set), ``success_fraction``.
    """

    task_columns: ClassVar[tuple[str, ...]] = ("group",)
    default_reward: ClassVar[object] = MixingReward

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {**super().default_config(), "n_red": 5, "n_blue": 5, "success_fraction": 0.6}

    def __init__(self, render_mode: str | None = None, **config: Any) -> None:
        if config.get("objects") is None:
            c = merge_config(self.default_config(), config, type(self).__name__)  # n_red, n_blue >= 1, arena
            n_red, n_blue = int(c["n_red"]), int(c["n_blue"])
            red, blue = Ball(group=0), Ball(group=1)
            check_room([(red, n_red), (blue, n_blue)], float(c["width"]), float(c["height"]),
                       f"{type(self).__name__}: parameters 'n_red' + 'n_blue' = {n_red} + {n_blue}")
            config["objects"] = [red] * n_red + [blue] * n_blue
        objects = [parse_object(o) for o in config["objects"]]
        groups = {getattr(o, "group", -1) for o in objects}
        if not all(isinstance(o, Ball) for o in objects) or not groups <= {0, 1} or len(groups) < 2:
            raise ValueError("Mixing objects must be balls with group 0 (red) or 1 (blue), both groups present")
        config["objects"] = objects
        super().__init__(render_mode=render_mode, **config)
        self.all_groups = np.array([o.group for o in self.objects])

    def _task_column_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        return np.array([-1.0]), np.array([1.0])

    def _task_start_placement(self) -> tuple[np.ndarray, np.ndarray]:
        """Red in the left half, blue in the right half."""
        half = self.width / 2.0
        halves = np.array([[[0.0, 0.0], [half, self.height]], [[half, 0.0], [self.width, self.height]]])
        return self.sample_placement(halves[self.all_groups[self.active_idx]])

    def subset_counts(self, n: int) -> tuple[int, int]:
        """(red, blue) of an episode with ``n`` balls present: half each, red the smaller half of an odd
        count, a group with too few balls giving its shortfall to the other."""
        n_red_all = int((self.all_groups == 0).sum())
        n_red = min(max(n // 2, n - (len(self.all_groups) - n_red_all)), n_red_all)
        return n_red, n - n_red

    def _task_subset(self, n: int) -> np.ndarray:
        """:meth:`subset_counts` of each group, each group's balls chosen uniformly (so both groups take part
        whenever n >= 2)."""
        red, blue = np.flatnonzero(self.all_groups == 0), np.flatnonzero(self.all_groups == 1)
        n_red, _ = self.subset_counts(n)
        return np.concatenate([self.np_random.choice(red, size=n_red, replace=False),
                               self.np_random.choice(blue, size=n - n_red, replace=False)])

    def _task_reset(self, options: Mapping[str, Any]) -> None:
        self.groups = self.all_groups[self.active_idx]
        self._group_column = self.groups[:, None].astype(np.float64)  # fixed for the episode

    def _task_columns(self) -> np.ndarray:
        return self._group_column

    def _reward_context(self, action: np.ndarray) -> dict[str, Any]:
        return {**super()._reward_context(action), "groups": self.groups}

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        return False, self.improved(terms, "mixing")

    def _task_scene(self) -> dict[str, Any]:
        """Both groups' density against the uniform one (what each group's mixing term compares to)."""
        return {"groups": self.groups, "density_target": UniformTarget()}
