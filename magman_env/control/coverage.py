"""Spectral multiscale coverage (SMC; Mathew and Mezic 2011) for feedback-controlled Brownian motion.

Each ball covers the arena on its own: with the cosine basis f_k, weights Lambda_k and (uniform) target
coefficients mu_k of :class:`rewards.coverage.ErgodicCoverage` (the metric the task scores), ball j keeps
S_k,j(t) = sum_{s <= t} (f_k(x_j(s)) - mu_k), the unnormalised coverage error of its own path, and its reference
point r_j moves at a constant ``speed`` along the SMC feedback direction

    u_j = -B_j / |B_j|,   B_j = sum_k Lambda_k S_k,j grad f_k(r_j),

the first-order SMC law (Mathew and Mezic 2011, eq. 21: the direction that decreases the ergodic metric fastest
for a speed-limited agent). The PID (forces mode; coils mode through ForceToCurrent) tracks the reference; the
path sums use the PID's estimate of the ball's present position (what the platform knows), so the feedback is
on the path the ball actually takes. Every ball's sums are its own, so the paths are as independent as their
start positions make them (``benchmarks/baselines.py`` reports their mean pairwise correlation).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from magman_env.control.pid import PIDController
from magman_env.physics.constants import CONTROL_PERIOD
from rewards.coverage import DEFAULT_MODES, ErgodicCoverage

FloatArray = NDArray[np.float64]
DEFAULT_SPEED = 0.2  # m/s, the reference point's speed (4 m of path in the task's 20 s)


class SpectralCoverageController:
    """SMC reference per ball (``speed`` m/s, ``margin`` m from the walls beyond the ball's radius), tracked by
    the PID. The basis has ``modes`` x ``modes`` terms (default the env's ``coverage_modes``)."""

    def __init__(self, speed: float = DEFAULT_SPEED, margin: float = 0.0, modes: int | None = None,
                 wander: float = 0.0, wander_time: float = 0.5, seed: int = 0,
                 pid: PIDController | None = None) -> None:
        self.speed, self.margin, self.modes = float(speed), float(margin), modes
        self.wander, self.wander_time, self.seed = float(wander), float(wander_time), int(seed)
        self.pid = pid or PIDController()

    def reset(self, env: gym.Env) -> None:
        self.pid.reset(env)
        base = env.unwrapped
        self.base = base
        modes = self.modes if self.modes is not None else int(base.config.get("coverage_modes", DEFAULT_MODES))
        self.coverage = ErgodicCoverage(base.width, base.height, modes)
        self.coverage.reset(len(base.active_idx))
        r = base.world.radius[:, None] + self.margin
        self.low, self.high = r, np.array([base.width, base.height]) - r
        self.reference: FloatArray | None = None
        self.rng = np.random.default_rng(self.seed)
        self.seed += 1
        self.noise = np.zeros((len(base.active_idx), 2))

    def direction(self, at: FloatArray) -> FloatArray:
        """-B / |B| at the reference points ``at`` (n_active, 2): unit vectors (zero where B vanishes)."""
        return self.coverage.descent(at)

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        idx = self.base.active_idx
        est = self.pid.observe(obs)
        here = est[idx]
        self.coverage.update(here)
        if self.reference is None:
            self.reference = here.copy()
        u = self.direction(self.reference)
        if self.wander > 0:  # an Ornstein-Uhlenbeck heading perturbation per ball (unit variance per axis)
            a = CONTROL_PERIOD / self.wander_time
            self.noise += -a * self.noise + np.sqrt(2 * a) * self.rng.standard_normal(self.noise.shape)
            u = u + self.wander * self.noise
            u /= np.maximum(np.hypot(u[:, 0], u[:, 1]), 1e-12)[:, None]
        step = self.speed * CONTROL_PERIOD * u
        self.reference = np.clip(self.reference + step, self.low, self.high)
        targets = est.copy()
        targets[idx] = self.reference
        self.pid.targets = targets
        return self.pid.command()


def path_correlation(paths: FloatArray) -> tuple[float, float]:
    """Independence of the balls' paths: the Pearson correlation over time of x_i(t) with x_j(t), and of
    y_i(t) with y_j(t), for every pair i < j of the (T, n, 2) ``paths`` (m); returns (mean, mean absolute),
    dimensionless. Independent paths give a mean near 0; balls travelling together near 1."""
    p = np.asarray(paths, dtype=np.float64)
    n = p.shape[1]
    if n < 2:
        return 0.0, 0.0
    values = []
    for axis in range(2):
        c = np.corrcoef(p[:, :, axis].T)  # (n, n)
        values.append(c[np.triu_indices(n, 1)])
    v = np.nan_to_num(np.concatenate(values))  # a ball at rest has no variance: count it as uncorrelated
    return float(v.mean()), float(np.abs(v).mean())
