"""What every view of the arena shares: the colours, the force-arrow scale, the sizes of drawn marks, and
the one rotation of body outlines (the rgb frames of :mod:`magman_env.render`, the Rerun recordings of
:mod:`magman_env.rerun_view`, and the placement checks of :mod:`magman_env.core` all use it)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from magman_env.bodies import Ball, Body, Polygon

FloatArray = NDArray[np.float64]
RGB = tuple[int, int, int]

GLASS: RGB = (235, 238, 242)
WALL: RGB = (60, 60, 70)
COIL_IDLE: RGB = (200, 200, 205)
COIL_OUTLINE: RGB = (150, 150, 155)
STEEL: RGB = (120, 125, 135)  # a ball without a group, and the balls a polygon carries
GROUP_COLOURS: dict[int, RGB] = {0: (210, 50, 50), 1: (50, 90, 210)}  # mixing: red, blue
PLASTIC: RGB = (240, 200, 90)
PLASTIC_OUTLINE: RGB = (120, 90, 20)
GOAL: RGB = (40, 170, 80)
FORCE_COLOURS: dict[str, RGB] = {"exerted": (20, 120, 220), "requested": (230, 120, 20), "desired": (0, 0, 0)}

ARROW_SCALE = 0.15  # m of arrow per newton (0.2 N -> 30 mm)
GOAL_RADIUS = 0.005  # m, a goal's drawn disc
COIL_HALF_SIZE = 0.009  # m, half the side of a coil's drawn square
WALL_WIDTH = 0.002  # m, the walls' line in the Rerun arena
DENSITY_PIXELS = 48  # side of the density images, pixels


def rotation(angle: float) -> FloatArray:
    """The matrix M with ``points @ M`` = the points rotated by ``angle`` rad counter-clockwise (y up)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, s], [-s, c]])


def rotate(points: FloatArray, angle: float, offset: FloatArray | None = None) -> FloatArray:
    """(n, 2) body-frame points (m) rotated by ``angle`` rad counter-clockwise, then moved by ``offset`` m."""
    out = np.asarray(points, dtype=np.float64) @ rotation(angle)
    return out if offset is None else out + offset


def body_colour(body: Body) -> RGB:
    """A ball's colour: its group's, else steel; a polygon's fill."""
    if isinstance(body, Polygon):
        return PLASTIC
    return GROUP_COLOURS.get(body.group, STEEL) if isinstance(body, Ball) else STEEL


def heat(values: NDArray[np.floating], low: float, high: float) -> NDArray[np.uint8]:
    """Values -> RGB uint8: white (low) to red (high), for coil currents and densities."""
    t = np.clip((np.asarray(values, dtype=np.float64) - low) / max(high - low, 1e-12), 0.0, 1.0)
    return np.stack([np.full_like(t, 255), 255 * (1 - t), 255 * (1 - t)], axis=-1).astype(np.uint8)


def coil_colour(level: float) -> RGB:
    """A coil's fill for a current level in [-1, 1] of its range: red for positive, blue for negative."""
    if level > 0:
        return (int(200 + 55 * level), int(200 * (1 - level)), int(205 * (1 - level)))
    if level < 0:
        return (int(200 * (1 + level)), int(200 * (1 + level)), int(205 + 50 * -level))
    return COIL_IDLE
