"""Measurement noise and frame delay of the camera loop (model.md 1, 7).

The camera reports positions with Gaussian error N(mean, std) per axis, clipped to the arena (a camera
never reports a point off the glass). Decision (issue 9): clip rather than widen the observation space, so
``observation_space.contains`` holds for any noise, and clip even without noise (a body pressed into a
wall by pymunk's soft contacts can never report a centre off the glass either).

With a delay of k frames, the measurement w_n available at step n
describes the state of step n - k, and the observation is the stack
(w_{n-k}, a_{n-k}, ..., w_{n-1}, a_{n-1}, w_n): the last k + 1 measurements interleaved with the k actions
taken since the oldest of them, so a policy (or a predictor) can roll the latest measurement forward.
:class:`~magman_env.layout.ObservationLayout` (``env.observation_layout``) says where each frame, action and
object's column is in that stack.
"""

from __future__ import annotations

from collections import deque

import numpy as np
from numpy.typing import NDArray

from magman_env.layout import ObservationLayout

FloatArray = NDArray[np.float64]


def noisy_positions(true: FloatArray, mean: float, std: float, upper: FloatArray,
                    rng: np.random.Generator) -> FloatArray:
    """true + N(mean, std) per coordinate, clipped to [0, upper]; metres. No draw when both are zero. ``upper``
    is (2,) or, cheaper to apply, already of ``true``'s shape."""
    # np.minimum(np.maximum(.)) is np.clip's arithmetic without its Python-level dispatch (microseconds a call)
    noisy = true if std == 0.0 and mean == 0.0 else true + rng.normal(mean, std, size=true.shape)
    out = np.maximum(noisy, 0.0)
    return np.minimum(out, upper, out=out)


class DelayLine:
    """Keeps the last 2k + 1 raw frames and the last k actions; ``stack()`` builds the delayed observation."""

    def __init__(self, delay: int) -> None:
        self.delay = delay
        self.frames: deque[FloatArray] = deque(maxlen=2 * delay + 1)
        self.actions: deque[FloatArray] = deque(maxlen=max(delay, 1))

    def reset(self, frame: FloatArray, idle_action: FloatArray) -> None:
        """Before the first step the platform has sat still: every past frame is the first one."""
        self.frames.clear()
        self.actions.clear()
        for _ in range(2 * self.delay + 1):
            self.frames.append(frame)
        for _ in range(self.delay):
            self.actions.append(idle_action)

    def push(self, frame: FloatArray, action: FloatArray) -> None:
        """Record the action just applied and the frame measured after it."""
        if self.delay:
            self.actions.append(action)
        self.frames.append(frame)

    def latest(self) -> FloatArray:
        """w_n, the newest frame in the observation (the raw frame of step n - k)."""
        return self.frames[self.delay]

    def observation(self) -> NDArray[np.float32]:
        """:meth:`stack` as a new float32 array (the observation an env returns), cast in one copy."""
        k = self.delay
        if not k:
            return self.frames[0].astype(np.float32)
        parts: list[FloatArray] = []
        for j in range(k):  # ObservationLayout.interleave's order, cast as it is joined
            parts += [self.frames[j], self.actions[j]]
        parts.append(self.frames[k])
        return np.concatenate(parts, dtype=np.float32)

    def stack(self) -> FloatArray:
        """(w_{n-k}, a_{n-k}, ..., a_{n-1}, w_n) with w_j the raw frame of step j - k, laid out as
        ``ObservationLayout.stacked(k, action_size)``."""
        k = self.delay
        return ObservationLayout.interleave([self.frames[j] for j in range(k + 1)],
                                            [self.actions[j] for j in range(k)])
