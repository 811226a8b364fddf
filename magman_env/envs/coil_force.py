"""Coil control (model.md 8; seed 4.3): find the currents that exert a desired force on each ball."""

from __future__ import annotations

import bisect
from collections.abc import Mapping
from typing import Any, ClassVar

import numpy as np

from magman_env.core import MagManEnv, xy
from rewards.coil_force import CoilForceReward, force_errors

# Decision: the desired-force columns of the observation are bounded by +-max(desired_force_max,
# DESIRED_FORCE_BOUND) N per axis, so a user-given desired force up to 1 N (four times the 0.24 N peak of one
# coil on a 15 mm ball, model.md 2) fits the space; a larger one is refused at reset.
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

    ## The allocator's question (``resample_every_step=True``)
    Posed as the source posed it, the ball rolls off under the force it asked for and the task cannot be
    solved, not even by the allocator. With ``resample_every_step`` every step asks a fresh question: after
    the step is scored the balls are placed anew (uniform over the arena, at rest) and a new reachable desired
    force is drawn, so the observation is always (position, desired force) of the question the next action
    answers. Reachable: the forces of random currents (each coil on with probability 0.3, uniform current),
    all scaled by one factor so the largest has a magnitude drawn like a uniform disc of radius
    ``desired_force_max`` (at least a tenth of it; where no draw reaches that magnitude, the largest drawn
    force); forces are linear in f(i)^2 (model.md 2), so the scaled forces
    are exerted by real currents, jointly for all balls. Success: the median relative error over the
    episode so far is below ``success_tolerance``.

    ## Extra terms (``info["reward_terms"]``, not weighted)
    ``relative_force_error``: this step's |F - F*| / |F*|, mean over balls; ``median_relative_force_error``:
    the median of it over the episode so far (the coil-control metric of the task catalogue).
    """

    task_columns: ClassVar[tuple[str, ...]] = ("desired_fx", "desired_fy")

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        return {**super().default_config(), "simulation_mode": "coils", "reward_type": "L1",
                "desired_force_max": 0.1, "success_tolerance": 0.2, "resample_every_step": False}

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
        self._relative_errors: list[float] = []
        self._sorted_errors: list[float] = []  # the same, in increasing order (the running median)
        self._counted_step = -1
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
        elif self.config["resample_every_step"]:
            self.desired = self._reachable_forces()
        else:
            r = float(self.config["desired_force_max"]) * np.sqrt(self.np_random.uniform(size=n))
            t = self.np_random.uniform(-np.pi, np.pi, size=n)
            self.desired = np.stack([r * np.cos(t), r * np.sin(t)], axis=1)

    def _reachable_forces(self, tries: int = 100) -> np.ndarray:
        """(n_active, 2) desired forces that real currents exert at the balls' present positions (see the
        class docstring), N."""
        w, rng = self.world, self.np_random
        pos = self.engine.positions
        f_max = float(self.config["desired_force_max"])
        r = f_max * np.sqrt(rng.uniform(0.01, 1.0))
        best, best_size = np.zeros((w.n, 2)), 0.0
        for _ in range(tries):
            forces = np.zeros((w.n, 2))
            for a in self.arrays:
                currents = rng.uniform(max(a.current_min, 0.0), a.current_max, len(a)) * (rng.random(len(a)) < 0.3)
                forces += a.force_function(pos, a.positions, currents, w.c, w.d, with_field=False).force
            largest = float(np.hypot(forces[:, 0], forces[:, 1]).max())
            if largest >= r:
                return forces * (r / largest)
            if largest > best_size:
                best, best_size = forces, largest
        return best  # r is out of reach here: the largest force drawn

    def _resample(self) -> None:
        """A fresh question: balls placed anew at rest (uniform), new reachable desired forces."""
        pos, angles = self.sample_placement()
        t = self.engine.time
        self.engine.reset(pos, np.zeros_like(pos), angles)
        self.engine.time = t  # the clock runs on
        self.desired = self._reachable_forces()

    def step(self, action: Any):  # type: ignore[override]
        obs, reward, terminated, truncated, info = super().step(action)
        if self.config["resample_every_step"]:
            self._resample()
            self._delay.frames[-1] = self._measure()  # the newest frame shows the next question
            obs = self._delay.observation()
        return obs, reward, terminated, truncated, info

    def median_relative_error(self) -> float:
        """The median of this episode's per-step relative errors so far (``np.median`` of them: the middle one,
        or the mean of the two middle ones), read off the sorted record instead of sorting it every step."""
        s = self._sorted_errors
        m = len(s) // 2
        return float(s[m]) if len(s) % 2 else float((s[m - 1] + s[m]) / 2.0)

    def _relative_error(self) -> float:
        """This step's |F - F*| / |F*|, mean over the balls."""
        err = force_errors(self._last_coil_forces[self.active_idx], self.desired)
        target = np.hypot(self.desired[:, 0], self.desired[:, 1])
        return float(np.mean(err / np.maximum(target, 1e-9)))

    def _task_update(self) -> None:
        """After the physics: this step's relative error joins the episode's record (not at reset)."""
        if self._steps:
            rel = self._relative_error()
            self._relative_sum += rel
            self._relative_errors.append(rel)
            bisect.insort(self._sorted_errors, rel)

    def _reward_terms(self, action: np.ndarray | None = None) -> dict[str, float]:
        """The reward's terms and, unweighted, this step's and the episode's median relative error."""
        terms = super()._reward_terms(action)
        if self._steps:
            terms["relative_force_error"] = self._relative_errors[-1]
            terms["median_relative_force_error"] = self.median_relative_error()
        else:
            terms["relative_force_error"] = terms["median_relative_force_error"] = self._relative_error()
        return terms

    def _task_columns(self) -> np.ndarray:
        return self.desired

    def _reward_context(self, action: np.ndarray) -> dict[str, Any]:
        ctx = super()._reward_context(action)
        ctx["desired_forces"] = self.desired
        return ctx

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        if self._steps == 0:
            return False, False
        if self.config["resample_every_step"]:
            return False, bool(self.median_relative_error() <= self.config["success_tolerance"])
        return False, bool(self._relative_sum / self._steps <= self.config["success_tolerance"])

    def _task_scene(self) -> dict[str, Any]:
        return {"desired_forces": self.desired}
