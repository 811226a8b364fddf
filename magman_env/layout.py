"""The observation's layout, as data: which columns belong to which object, and how frames are stacked.

A *frame* is one measurement of every object: N rows of the same named columns (``x``, ``y`` in m, then
``vx``, ``vy`` in m/s when velocities are shared, then the task's columns such as ``goal_x``, ``goal_y``),
flattened row by row. An absent object reads :data:`ABSENT` in all its columns (positions are never
negative, so the marker cannot be a measurement).

An observation is one frame, or a *stack* of them interleaved with the actions taken between them:
(w_0, a_0, w_1, a_1, ..., w_k), oldest first (the delay line of :mod:`magman_env.sensing` with ``delay=k``,
and :class:`~magman_env.wrappers.HistoryStack`, which stacks whole observations, so stacks nest). The
layout records the offset of every frame and action block in the flat vector, so the newest frame, an
object's row or the mask of present objects can be read without knowing the task or the wrappers.

Every env publishes its layout as ``observation_layout``; a wrapper that changes the observation publishes
the new one. :func:`observation_layout` finds it on any wrapped env.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
ABSENT = -1.0  # the value of every column of an absent object (in the observation and in ``info``)
POSITION_COLUMNS = ("x", "y")
VELOCITY_COLUMNS = ("vx", "vy")


@dataclass(frozen=True)
class ObservationLayout:
    """Where everything is in a flat observation vector.

    Attributes:
        n_objects: N, rows per frame (every object of the env, present or not).
        columns: the names of each row's columns, e.g. ("x", "y", "vx", "vy", "goal_x", "goal_y").
        frame_offsets: start index of every frame in the vector, oldest first (one entry: no stack).
        action_blocks: (start, size) of every stacked action, oldest first.
        size: length of the vector.
    """

    n_objects: int
    columns: tuple[str, ...]
    frame_offsets: tuple[int, ...] = (0,)
    action_blocks: tuple[tuple[int, int], ...] = ()
    size: int = -1

    def __post_init__(self) -> None:
        if self.size < 0:
            object.__setattr__(self, "size", self.frame_offsets[-1] + self.frame_size)

    @classmethod
    def frame(cls, n_objects: int, columns: Sequence[str]) -> ObservationLayout:
        """The layout of a single frame of ``n_objects`` rows of ``columns``."""
        return cls(int(n_objects), tuple(columns))

    # --- sizes -----------------------------------------------------------------------------------------
    @property
    def per_object(self) -> int:
        """Columns per object."""
        return len(self.columns)

    @property
    def frame_size(self) -> int:
        """Entries of one frame: N x columns."""
        return self.n_objects * self.per_object

    @property
    def n_frames(self) -> int:
        """Frames in the observation (1 without a stack)."""
        return len(self.frame_offsets)

    def column(self, name: str) -> int:
        """Index of column ``name`` within an object's row; ``KeyError`` naming the columns there are."""
        try:
            return self.columns.index(name)
        except ValueError:
            raise KeyError(f"no column {name!r}; this layout's columns: {self.columns}") from None

    def has(self, *names: str) -> bool:
        """Whether every one of ``names`` is a column."""
        return all(n in self.columns for n in names)

    # --- stacking ----------------------------------------------------------------------------------------
    def stacked(self, k: int, action_size: int) -> ObservationLayout:
        """The layout of (o_0, a_0, ..., a_{k-1}, o_k): k + 1 observations of this layout with k actions of
        ``action_size`` entries between them (``k = 0``: this layout)."""
        if k == 0:
            return self
        period = self.size + action_size
        frames = tuple(j * period + f for j in range(k + 1) for f in self.frame_offsets)
        actions = tuple(blk for j in range(k + 1) for blk in ((j * period + s, n) for s, n in self.action_blocks))
        actions = tuple(sorted(actions + tuple((j * period + self.size, action_size) for j in range(k))))
        return ObservationLayout(self.n_objects, self.columns, frames, actions, k * period + self.size)

    @staticmethod
    def interleave(observations: Sequence[NDArray[Any]], actions: Sequence[NDArray[Any]]) -> NDArray[Any]:
        """(o_0, a_0, ..., a_{k-1}, o_k) as one vector, in the dtype numpy gives the parts (also the bounds of
        a stacked space: pass the lows, or the highs)."""
        if not actions:
            return np.array(observations[-1], copy=True)
        parts: list[NDArray[Any]] = []
        for o, a in zip(observations[:-1], actions, strict=True):
            parts += [o, a]
        parts.append(observations[-1])
        return np.concatenate(parts)

    # --- reading an observation ----------------------------------------------------------------------------
    def objects(self, frame: NDArray[np.floating]) -> FloatArray:
        """A flat frame as (N, columns), float64."""
        return np.asarray(frame, dtype=np.float64).reshape(self.n_objects, self.per_object)

    def frames(self, obs: NDArray[np.floating]) -> FloatArray:
        """Every frame of ``obs``, oldest first: (n_frames, N, columns)."""
        flat = np.asarray(obs, dtype=np.float64).reshape(-1)
        return np.stack([self.objects(flat[s:s + self.frame_size]) for s in self.frame_offsets])

    def latest_frame(self, obs: NDArray[np.floating]) -> FloatArray:
        """The newest frame of ``obs`` as (N, columns), float64."""
        s = self.frame_offsets[-1]
        return self.objects(np.asarray(obs).reshape(-1)[s:s + self.frame_size])

    def actions(self, obs: NDArray[np.floating]) -> list[FloatArray]:
        """The stacked actions of ``obs``, oldest first."""
        flat = np.asarray(obs, dtype=np.float64).reshape(-1)
        return [flat[s:s + n].copy() for s, n in self.action_blocks]

    def positions(self, obs: NDArray[np.floating]) -> FloatArray:
        """(N, 2) measured positions of the newest frame, m (:data:`ABSENT` for absent objects)."""
        return self.latest_frame(obs)[:, :2]

    def present(self, obs: NDArray[np.floating]) -> NDArray[np.bool_]:
        """(N,) mask of the objects present in the newest frame."""
        return present(self.latest_frame(obs))

    def position_mask(self) -> NDArray[np.bool_]:
        """(size,) mask of the x and y entries of every frame of the vector."""
        mask = np.zeros(self.size, dtype=bool)
        row = np.zeros((self.n_objects, self.per_object), dtype=bool)
        row[:, [self.column(c) for c in POSITION_COLUMNS]] = True
        for s in self.frame_offsets:
            mask[s:s + self.frame_size] = row.reshape(-1)
        return mask


def present(rows: NDArray[np.floating]) -> NDArray[np.bool_]:
    """(N,) mask of present objects from (N, columns) rows: an absent object reads :data:`ABSENT` in x."""
    return np.asarray(rows)[:, 0] != ABSENT


def observation_layout(env: Any) -> ObservationLayout:
    """The layout of the observations ``env`` returns, whatever wraps it (the outermost wrapper that
    publishes ``observation_layout``, else the base env's)."""
    return env.get_wrapper_attr("observation_layout")
