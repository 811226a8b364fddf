"""``rgb_array`` frames of the arena (seed 3.2.6): coils shaded by current, balls at their true size,
polygons with their outline and rotation, force arrows and goals. Drawn with Pillow, y up."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray
from PIL import Image, ImageDraw

from magman_env.bodies import Ball, Polygon

if TYPE_CHECKING:
    from magman_env.core import MagManEnv

GLASS = (235, 238, 242)
WALL = (60, 60, 70)
COIL_IDLE = (200, 200, 205)
STEEL = (110, 115, 125)
GROUP_COLOURS = {0: (210, 50, 50), 1: (50, 90, 210)}
PLASTIC = (240, 200, 90)
FORCE = (20, 120, 220)
DESIRED = (0, 0, 0)
GOAL = (40, 170, 80)
ARROW_SCALE = 0.15  # m of arrow per newton (0.2 N -> 30 mm)


class ArenaRenderer:
    """Draws one env; ``draw()`` returns an (H, W, 3) uint8 frame."""

    def __init__(self, env: MagManEnv, size: int) -> None:
        self.env = env
        longest = max(env.width, env.height)
        self.scale = size / (longest * 1.06)  # px per metre, with a margin for the walls
        self.margin = 0.03 * longest * self.scale
        self.w = int(round(env.width * self.scale + 2 * self.margin))
        self.h = int(round(env.height * self.scale + 2 * self.margin))
        self._figure: Any = None

    def px(self, xy: NDArray[np.float64]) -> NDArray[np.float64]:
        """Metres -> pixel coordinates (x right, y up)."""
        xy = np.asarray(xy, dtype=np.float64)
        out = np.empty_like(xy)
        out[..., 0] = self.margin + xy[..., 0] * self.scale
        out[..., 1] = self.h - (self.margin + xy[..., 1] * self.scale)
        return out

    def draw(self) -> NDArray[np.uint8]:
        env = self.env
        img = Image.new("RGB", (self.w, self.h), WALL)
        d = ImageDraw.Draw(img, "RGBA")
        (x0, y1), (x1, y0) = self.px(np.array([0.0, 0.0])), self.px(np.array([env.width, env.height]))
        d.rectangle([x0, y0, x1, y1], fill=GLASS)
        self._coils(d)
        goals = env.render_goals()
        if goals is not None:
            r = 0.005 * self.scale
            for g in self.px(goals):
                d.ellipse([g[0] - r, g[1] - r, g[0] + r, g[1] + r], fill=GOAL + (110,), outline=GOAL)
        self._bodies(d)
        forces = env._last_coil_forces[env.active_idx]
        self._arrows(d, env.engine.positions, forces, FORCE)
        extra = env.render_desired_forces() if hasattr(env, "render_desired_forces") else None
        if extra is not None:
            self._arrows(d, env.engine.positions, extra, DESIRED)
        return np.asarray(img, dtype=np.uint8)

    def _coils(self, d: ImageDraw.ImageDraw) -> None:
        env = self.env
        half = 0.009 * self.scale
        if env.coils_mode:
            low, high = env.action_space.low.astype(np.float64), env.action_space.high.astype(np.float64)
            peak = np.maximum(np.abs(low), np.abs(high))
            level = np.clip(env._last_action / np.where(peak > 0, peak, 1.0), -1.0, 1.0)
        else:
            level = np.zeros(len(env.coil_positions))
        for (cx, cy), v in zip(self.px(env.coil_positions), level, strict=True):
            if v > 0:
                colour = (int(200 + 55 * v), int(200 * (1 - v)), int(205 * (1 - v)))
            elif v < 0:
                colour = (int(200 * (1 + v)), int(200 * (1 + v)), int(205 + 50 * -v))
            else:
                colour = COIL_IDLE
            d.rectangle([cx - half, cy - half, cx + half, cy + half], fill=colour, outline=(150, 150, 155))

    def _bodies(self, d: ImageDraw.ImageDraw) -> None:
        env = self.env
        eng = env.engine
        for body, pos, angle in zip(env.world.bodies, eng.positions, eng.angles, strict=True):
            if isinstance(body, Polygon):
                c, s = np.cos(angle), np.sin(angle)
                rot = np.array([[c, -s], [s, c]])
                verts = self.px(body.local_vertices @ rot.T + pos)
                d.polygon([tuple(v) for v in verts], fill=PLASTIC + (200,), outline=(120, 90, 20))
                for off, spec in zip(body.local_balls, body.ball_specs, strict=True):
                    self._ball(d, rot @ off + pos, spec.radius, STEEL)
            elif isinstance(body, Ball):
                self._ball(d, pos, body.radius, GROUP_COLOURS.get(body.group, STEEL))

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
