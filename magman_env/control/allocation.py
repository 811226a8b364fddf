"""Force-to-current allocation: the coil currents that exert desired planar forces on the balls.

With u_k = f(i_k)^2 the coil force on ball j is linear in u (model.md 2): F_j = sum_k u_k c_j r_jk / s_jk^3. The
allocator solves the box-constrained least-squares problem min |A u - F*|^2 + effort |u|^2 with
0 <= u <= f(i_max)^2 by non-negative least squares (scipy's NNLS) on the effort-augmented system, clamping
and re-solving the coils that would exceed their maximum, then i = f^-1(sqrt(u)). It assumes the identified
MagMan force law (not a custom ``force_function``).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import nnls

from magman_env.actuators import ActuatorArray
from magman_env.layout import observation_layout
from magman_env.physics.coil_model import field_gain, field_gain_inverse
from magman_env.wrappers import CoilPatch, find_wrapper

FloatArray = NDArray[np.float64]
DEFAULT_EFFORT = 1e-4  # effort weight relative to the largest squared entry of A (dimensionless)


class CurrentAllocator:
    """Currents (A) for desired forces (N) on balls at given positions (m)."""

    def __init__(self, arrays: list[ActuatorArray], effort: float = DEFAULT_EFFORT, max_passes: int = 8) -> None:
        self.coils = np.concatenate([a.positions for a in arrays])
        self.u_max = np.concatenate([np.full(len(a), field_gain(a.current_max) ** 2) for a in arrays])
        self.i_max = np.concatenate([np.full(len(a), a.current_max) for a in arrays])
        if any(a.current_min < 0 for a in arrays):
            raise ValueError("the allocator handles coils with current_min >= 0 (u = f(i)^2 >= 0) only")
        self.effort = effort
        self.max_passes = max_passes

    def force_matrix(self, positions: FloatArray, c: FloatArray, d: FloatArray) -> FloatArray:
        """A (2N, M) with (A u) = (Fx_1, Fy_1, Fx_2, ...) for u = f(i)^2, N."""
        dx = positions[:, 0:1] - self.coils[None, :, 0]
        dy = positions[:, 1:2] - self.coils[None, :, 1]
        s = dx * dx + dy * dy + (d * d)[:, None]
        w = c[:, None] / (s * s * s)
        a = np.empty((2 * len(positions), len(self.coils)))
        a[0::2] = w * dx
        a[1::2] = w * dy
        return a

    def solve_u(self, a: FloatArray, forces: FloatArray) -> FloatArray:
        """The box-constrained least-squares u (M,)."""
        m = a.shape[1]
        lam = self.effort * float(np.abs(a).max()) ** 2
        aug = np.vstack([a, np.sqrt(lam) * np.eye(m)])
        rhs = np.concatenate([np.asarray(forces, dtype=np.float64).reshape(-1), np.zeros(m)])
        at_max = np.zeros(m, dtype=bool)
        u = np.zeros(m)
        for _ in range(self.max_passes):
            free = ~at_max
            u_free, _ = nnls(aug[:, free], rhs - aug[:, at_max] @ self.u_max[at_max])
            u[free], u[at_max] = u_free, self.u_max[at_max]
            over = u_free > self.u_max[free]
            if not over.any():
                break
            at_max[np.flatnonzero(free)[over]] = True
        return np.minimum(u, self.u_max)

    def currents(self, positions: FloatArray, forces: FloatArray, c: FloatArray, d: FloatArray) -> FloatArray:
        """Currents (M,) in amperes that best exert ``forces`` (N, 2) on balls at ``positions`` (N, 2)."""
        u = self.solve_u(self.force_matrix(positions, c, d), forces)
        return np.minimum(field_gain_inverse(np.sqrt(u)), self.i_max)


class ForceToCurrent(gym.ActionWrapper, gym.utils.RecordConstructorArgs):
    """Lets a forces-mode policy drive a coils-mode env: the action is the desired planar force per object
    (N, ordered Fx_1, Fy_1, ...), turned into currents by :class:`CurrentAllocator` at the balls' positions
    (the source's hierarchy: planner -> force controller -> current allocator).

    The positions are the latest measurement in the observation (what the real platform has), or
    ``positions_hint`` ((n_active, 2) m) when a controller with a better estimate sets it before stepping.
    Balls only (polygons need torque allocation).
    """

    def __init__(self, env: gym.Env, force_limit: float | None = None, effort: float = DEFAULT_EFFORT) -> None:
        gym.utils.RecordConstructorArgs.__init__(self, force_limit=force_limit, effort=effort)
        gym.ActionWrapper.__init__(self, env)
        base = env.unwrapped
        if not base.coils_mode:
            raise ValueError("ForceToCurrent wraps a coils-mode env (simulation_mode='coils')")
        if not base.world.is_ball.all():
            raise ValueError("ForceToCurrent allocates forces on balls only")
        limit = float(force_limit if force_limit is not None else base.config["force_limit"])
        self.action_space = gym.spaces.Box(-limit, limit, (2 * base.n_total,), dtype=np.float32)
        self.allocator = CurrentAllocator(base.arrays, effort)
        self.positions_hint: FloatArray | None = None

    def action(self, action: Any) -> NDArray[np.float32]:
        base = self.env.unwrapped
        forces = np.clip(np.asarray(action, dtype=np.float64).reshape(base.n_total, 2), self.action_space.low[0],
                         self.action_space.high[0])[base.active_idx]
        positions = self.positions_hint if self.positions_hint is not None else base.measured_positions()
        w = base.world
        return self.allocator.currents(positions, forces, w.c, w.d).astype(np.float32)


class CoilForceAllocator:
    """The classical answer to coil control: read each ball's position and desired force from the
    observation of ``MagMan/CoilForce-v0`` and allocate the currents directly.

    Under :class:`~magman_env.wrappers.CoilPatch` it answers with the patch's currents, the ball's offset
    from the patch centre and the patch's coil offsets being the whole question."""

    def reset(self, env: gym.Env) -> None:
        self.base = env.unwrapped
        self.layout = observation_layout(env)
        self.patch = find_wrapper(env, CoilPatch)
        if self.patch is None:
            self.columns = [self.layout.column(c) for c in ("x", "y", "desired_fx", "desired_fy")]
            self.allocator = CurrentAllocator(self.base.arrays)
            return
        self.columns = [self.layout.column(c) for c in ("patch_dx", "patch_dy", "desired_fx", "desired_fy")]
        a = self.base.arrays[0]
        self.allocator = CurrentAllocator([ActuatorArray(self.patch.coil_offsets, a.current_min, a.current_max)])

    def __call__(self, obs: NDArray[np.floating]) -> NDArray[np.float32]:
        base = self.base
        block = self.layout.latest_frame(obs)
        if self.patch is None:
            block = block[base.active_idx]
        w = base.world
        c, d = w.c[base.active_idx], w.d[base.active_idx]
        x, y, fx, fy = self.columns
        return self.allocator.currents(block[:, [x, y]], block[:, [fx, fy]], c, d).astype(np.float32)

