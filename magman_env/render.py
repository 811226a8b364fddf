"""``rgb_array`` frames of the arena (seed 3.2.6): coils shaded by current, balls at their true size,
polygons with their outline and rotation, force arrows and goals. Drawn with Pillow from the env's
:class:`~magman_env.scene.Scene`, y up (the model's coordinates), in the colours of :mod:`magman_env.palette`."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray
from PIL import Image, ImageDraw

from magman_env.bodies import Ball, Polygon
from magman_env.palette import (
    ARROW_SCALE,
    COIL_HALF_SIZE,
    COIL_OUTLINE,
    FORCE_COLOURS,
    GLASS,
    GOAL,
    GOAL_RADIUS,
    PLASTIC,
    PLASTIC_OUTLINE,
    STEEL,
    WALL,
    body_colour,
    coil_colour,
    rotate,
)
from magman_env.scene import Scene

if TYPE_CHECKING:
    from magman_env.core import MagManEnv


class ArenaRenderer:
    """Draws the env's :class:`~magman_env.scene.Scene`; ``draw()`` returns an (H, W, 3) uint8 frame, y up:
    row 0 is the top of the arena (y = height), the last rows its bottom (y = 0)."""

    def __init__(self, env: MagManEnv, size: int) -> None:
        self.env = env
        longest = max(env.width, env.height)
        self.scale = size / (longest * 1.06)  # px per metre, with a margin for the walls
        self.margin = 0.03 * longest * self.scale
        self.w = int(round(env.width * self.scale + 2 * self.margin))
        self.h = int(round(env.height * self.scale + 2 * self.margin))
        self._figure: Any = None

    def px(self, xy: NDArray[np.float64]) -> NDArray[np.float64]:
        """Metres (x right, y up) -> pixel coordinates (column right, row down): y = 0 is the bottom row."""
        xy = np.asarray(xy, dtype=np.float64)
        out = np.empty_like(xy)
        out[..., 0] = self.margin + xy[..., 0] * self.scale
        out[..., 1] = self.h - (self.margin + xy[..., 1] * self.scale)
        return out

    def draw(self, scene: Scene | None = None) -> NDArray[np.uint8]:
        """The frame of ``scene`` (default the env's latest)."""
        sc = scene if scene is not None else self.env.scene
        if sc is None:
            raise RuntimeError("reset the env before rendering")
        img = Image.new("RGB", (self.w, self.h), WALL)
        d = ImageDraw.Draw(img, "RGBA")
        (x0, y1), (x1, y0) = self.px(np.array([0.0, 0.0])), self.px(np.array([sc.width, sc.height]))
        d.rectangle([x0, y0, x1, y1], fill=GLASS)
        self._coils(d, sc)
        if sc.goals is not None:
            r = GOAL_RADIUS * self.scale
            for g in self.px(sc.goals):
                d.ellipse([g[0] - r, g[1] - r, g[0] + r, g[1] + r], fill=GOAL + (110,), outline=GOAL)
        self._bodies(d, sc)
        self._arrows(d, sc.positions, sc.exerted_forces, FORCE_COLOURS["exerted"])
        if sc.desired_forces is not None:
            self._arrows(d, sc.positions, sc.desired_forces, FORCE_COLOURS["desired"])
        return np.asarray(img, dtype=np.uint8)

    def _coils(self, d: ImageDraw.ImageDraw, sc: Scene) -> None:
        half = COIL_HALF_SIZE * self.scale
        for (cx, cy), v in zip(self.px(sc.coil_positions), sc.current_levels(), strict=True):
            d.rectangle([cx - half, cy - half, cx + half, cy + half], fill=coil_colour(float(v)),
                        outline=COIL_OUTLINE)

    def _bodies(self, d: ImageDraw.ImageDraw, sc: Scene) -> None:
        for body, pos, angle in zip(sc.bodies, sc.positions, sc.angles, strict=True):
            if isinstance(body, Polygon):
                verts = self.px(rotate(body.local_vertices, float(angle), pos))
                d.polygon([tuple(v) for v in verts], fill=PLASTIC + (200,), outline=PLASTIC_OUTLINE)
                for centre, spec in zip(rotate(body.local_balls, float(angle), pos), body.ball_specs, strict=True):
                    self._ball(d, centre, spec.radius, STEEL)
            elif isinstance(body, Ball):
                self._ball(d, pos, body.radius, body_colour(body))

    def _ball(self, d: ImageDraw.ImageDraw, pos: NDArray[np.float64], radius: float,
              colour: tuple[int, int, int]) -> None:
        cx, cy = self.px(pos)
        r = radius * self.scale
        d.ellipse([cx - r, cy - r, cx + r, cy + r], fill=colour, outline=(30, 30, 30))

    def _arrows(self, d: ImageDraw.ImageDraw, origins: NDArray[np.float64], forces: NDArray[np.float64],
                colour: tuple[int, int, int]) -> None:
        for o, f in zip(origins, forces, strict=True):
            if not np.all(np.isfinite(f)) or np.hypot(*f) < 1e-6:
                continue
            a, b = self.px(o), self.px(o + ARROW_SCALE * f)
            d.line([tuple(a), tuple(b)], fill=colour, width=2)
            direction = (b - a) / max(np.hypot(*(b - a)), 1e-9)
            normal = np.array([-direction[1], direction[0]])
            head = 6.0
            d.polygon([tuple(b), tuple(b - head * direction + 0.5 * head * normal),
                       tuple(b - head * direction - 0.5 * head * normal)], fill=colour)

    def show(self, frame: NDArray[np.uint8]) -> None:
        """``render_mode="human"``: a matplotlib window."""
        import matplotlib.pyplot as plt

        if self._figure is None:
            plt.ion()
            self._figure = plt.figure("MagMan")
            self._image = self._figure.gca().imshow(frame)
            self._figure.gca().axis("off")
        else:
            self._image.set_data(frame)
        self._figure.canvas.draw_idle()
        plt.pause(1.0 / 50.0)

    def close(self) -> None:
        if self._figure is not None:
            import matplotlib.pyplot as plt

            plt.close(self._figure)
            self._figure = None
