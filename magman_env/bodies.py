"""The objects MagMan moves: steel balls and convex plastic polygons carrying balls (model.md 2, 4).

Geometry is in metres, in the body frame whose origin is the centre of mass. Polygons are checked with
shapely: a non-convex outline, or a ball not inside its polygon, raises ``ValueError``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import shapely
from numpy.typing import NDArray

from magman_env.physics.constants import (
    BALL_10MM,
    BALL_15MM,
    BALL_20MM,
    BALL_30MM,
    BALL_SPECS,
    PLASTIC_AREAL_DENSITY,
    ROLLING_MASS_FACTOR,
    TRIANGLE_DAMPING,
    TRIANGLE_LEG,
    BallSpec,
)


@dataclass(frozen=True)
class Ball:
    """A free steel ball rolling on the glass.

    Attributes:
        spec: the identified constants of its size (diameter, mass, c, d).
        group: an integer label (the mixing task's red = 0, blue = 1); -1 for none.
    """

    spec: BallSpec = BALL_15MM
    group: int = -1

    @property
    def radius(self) -> float:
        """m."""
        return self.spec.radius

    @property
    def effective_mass(self) -> float:
        """7/5 m in kg: the translational inertia of a rolling solid sphere (model.md 3)."""
        return ROLLING_MASS_FACTOR * self.spec.mass

    @property
    def bounding_radius(self) -> float:
        """Radius of the smallest disc about the centre of mass that holds the body, m."""
        return self.spec.radius


def Ball10mm(group: int = -1) -> Ball:  # noqa: N802 - the source's class names (seed 3.2.2)
    """A 10 mm steel ball."""
    return Ball(BALL_10MM, group)


def Ball15mm(group: int = -1) -> Ball:  # noqa: N802
    """A 15 mm steel ball (the platform's default)."""
    return Ball(BALL_15MM, group)


def Ball20mm(group: int = -1) -> Ball:  # noqa: N802
    """A 20 mm steel ball."""
    return Ball(BALL_20MM, group)


def Ball30mm(group: int = -1) -> Ball:  # noqa: N802
    """A 30 mm steel ball."""
    return Ball(BALL_30MM, group)


@dataclass(frozen=True)
class Polygon:
    """A convex plastic polygon carrying steel balls (model.md 4).

    Args:
        vertices: (K, 2) outline in metres, any frame; re-expressed about the centre of mass.
        balls: (position (2,), spec) pairs, positions in the same frame as ``vertices``; each ball's disc
            must lie inside the outline.
        damping: k in 1/s of the casing friction dv/dt = -k v, d(omega)/dt = -k omega.
        areal_density: kg/m^2 of the plastic plate (default 3 mm PLA, see constants).
        group: integer label, -1 for none.
    """

    vertices: NDArray[np.float64]
    balls: tuple[tuple[tuple[float, float], BallSpec], ...]
    damping: float = TRIANGLE_DAMPING
    areal_density: float = PLASTIC_AREAL_DENSITY
    group: int = -1
    # Derived in __post_init__ (body frame, centre of mass at the origin):
    local_vertices: NDArray[np.float64] = field(init=False, repr=False)
    local_balls: NDArray[np.float64] = field(init=False, repr=False)
    mass: float = field(init=False)
    moment: float = field(init=False)

    def __post_init__(self) -> None:
        verts = np.asarray(self.vertices, dtype=np.float64)
        if verts.ndim != 2 or verts.shape[1] != 2 or verts.shape[0] < 3:
            raise ValueError(f"polygon vertices must have shape (K>=3, 2), got {verts.shape}")
        outline = shapely.Polygon(verts)
        if not outline.is_valid or outline.area <= 0.0:
            raise ValueError("polygon outline is not a valid simple polygon")
        if outline.convex_hull.area - outline.area > 1e-12 * max(outline.area, 1e-30):
            raise ValueError("polygon must be convex (pymunk and the source's Box2D need convex shapes)")
        if not self.balls:
            raise ValueError("a polygon must carry at least one steel ball, or no coil can move it")
        tolerant = outline.buffer(1e-9)
        for k, (pos, spec) in enumerate(self.balls):
            disc = shapely.Point(pos).buffer(spec.radius, quad_segs=32)
            if not tolerant.contains(disc):
                raise ValueError(
                    f"ball {k} at {tuple(pos)} (radius {spec.radius} m) is not inside its polygon"
                )
        ball_xy = np.array([p for p, _ in self.balls], dtype=np.float64)
        ball_m = np.array([s.mass for _, s in self.balls])
        plate_m = self.areal_density * outline.area
        centroid = np.array(outline.centroid.coords[0])
        mass = plate_m + ball_m.sum()
        com = (plate_m * centroid + (ball_m[:, None] * ball_xy).sum(axis=0)) / mass
        local_v = verts - com
        if shapely.Polygon(local_v).exterior.is_ccw is False:
            local_v = local_v[::-1].copy()
        local_b = ball_xy - com
        # Moment about the centre of mass: plate (polygon second moment) + balls (solid spheres).
        plate_i = _polygon_moment(local_v, plate_m)
        balls_i = (ball_m * ((local_b**2).sum(axis=1) + 0.4 * np.array([s.radius for _, s in self.balls]) ** 2)).sum()
        object.__setattr__(self, "local_vertices", local_v)
        object.__setattr__(self, "local_balls", local_b)
        object.__setattr__(self, "mass", float(mass))
        object.__setattr__(self, "moment", float(plate_i + balls_i))

    @property
    def ball_specs(self) -> list[BallSpec]:
        """The specs of the carried balls, in order."""
        return [s for _, s in self.balls]

    @property
    def bounding_radius(self) -> float:
        """Radius of the smallest disc about the centre of mass that holds the body, m."""
        return float(np.sqrt((self.local_vertices**2).sum(axis=1)).max())


def _polygon_moment(vertices: NDArray[np.float64], mass: float) -> float:
    """Moment of inertia (kg m^2) of a uniform plate about the origin, vertices counter-clockwise."""
    x, y = vertices[:, 0], vertices[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area2 = cross.sum()
    j = (cross * (x * x + x * xn + xn * xn + y * y + y * yn + yn * yn)).sum() / 12.0
    return float(mass * j / (area2 / 2.0))


def _inset_vertices(vertices: NDArray[np.float64], inset: float) -> list[tuple[float, float]]:
    """Vertices of the outline shrunk by ``inset`` metres (a ball of that radius in each corner)."""
    inner = shapely.Polygon(vertices).buffer(-inset, join_style="mitre")
    coords = np.asarray(inner.exterior.coords)[:-1]
    return [tuple(map(float, p)) for p in coords]


def Triangle(  # noqa: N802 - the source's class name (seed 3.2.2)
    leg: float = TRIANGLE_LEG, ball: BallSpec = BALL_15MM, damping: float = TRIANGLE_DAMPING, group: int = -1
) -> Polygon:
    """The right isosceles triangle of MagMan with a steel ball in each corner (model.md 4).

    Args:
        leg: length of each leg, m.
        ball: the size of the three balls.
        damping: casing friction k, 1/s (0.58 identified for this triangle).
    """
    verts = np.array([[0.0, 0.0], [leg, 0.0], [0.0, leg]])
    centres = _inset_vertices(verts, ball.radius + 1e-6)
    return Polygon(verts, tuple((c, ball) for c in centres), damping=damping, group=group)


def RegularPolygon(  # noqa: N802
    sides: int, radius: float, ball: BallSpec = BALL_15MM, damping: float = TRIANGLE_DAMPING, group: int = -1
) -> Polygon:
    """A regular polygon of circumradius ``radius`` m with a ball in each corner (seed fig. 3.4)."""
    if sides < 3:
        raise ValueError(f"a regular polygon needs at least 3 sides, got {sides}")
    t = 2.0 * np.pi * np.arange(sides) / sides
    verts = radius * np.stack([np.cos(t), np.sin(t)], axis=1)
    centres = _inset_vertices(verts, ball.radius + 1e-6)
    return Polygon(verts, tuple((c, ball) for c in centres), damping=damping, group=group)


Body = Ball | Polygon


def parse_object(obj: object) -> Body:
    """A body from a Ball/Polygon, or from a YAML-friendly name: ``"ball10"``, ``"ball15"``, ``"ball20"``,
    ``"ball30"``, ``"triangle"``, or ``"ngon5"`` (regular pentagon of circumradius 30 mm)."""
    if isinstance(obj, Ball | Polygon):
        return obj
    if isinstance(obj, str):
        name = obj.lower().replace("_", "").replace("mm", "")
        if name.startswith("ball") and name[4:].isdigit() and int(name[4:]) in BALL_SPECS:
            return Ball(BALL_SPECS[int(name[4:])])
        if name == "triangle":
            return Triangle()
        if name.startswith("ngon") and name[4:].isdigit():
            return RegularPolygon(int(name[4:]), 0.03)
    raise ValueError(
        f"unknown object {obj!r}: give a Ball or Polygon, or one of 'ball10', 'ball15', 'ball20', 'ball30', "
        "'triangle', 'ngonK'"
    )


def parse_objects(objects: Sequence[object]) -> list[Body]:
    """Validate a list of objects (see :func:`parse_object`)."""
    if len(objects) == 0:
        raise ValueError("objects must hold at least one body")
    return [parse_object(o) for o in objects]


# --- how many bodies an arena holds -------------------------------------------------------------------------
#: Decision (issue 27): a set of bodies whose footprints exceed the arena's area is refused before anything is
#: built (10**4 balls took gigabytes and crashed pymunk). The footprint is the least area a body takes in any
#: packing: for balls of one size 2 sqrt(3) r^2, the hexagon around the disc, since no packing of equal discs
#: in a convex region is denser than the hexagonal one, pi / sqrt(12) = 0.9069 (Thue; L. Fejes Toth, for n
#: discs in a convex hexagon, which a rectangle is); for balls of several sizes only pi r^2 (small discs fill
#: the gaps of large ones, the density can approach 1), for a polygon its area. The bound is necessary, never
#: too strict: 205 balls of 15 mm in the 0.2 m square, where a hexagonal arrangement fits 188.
HEX_PACKING_DENSITY = float(np.pi / np.sqrt(12.0))


def footprint(body: Body, equal_discs: bool) -> float:
    """The least area (m^2) ``body`` takes in a packing: a ball's disc over :data:`HEX_PACKING_DENSITY` when
    every ball has its size (``equal_discs``), else its disc; a polygon's outline."""
    if isinstance(body, Ball):
        disc = float(np.pi * body.radius ** 2)
        return disc / HEX_PACKING_DENSITY if equal_discs else disc
    return float(shapely.Polygon(body.local_vertices).area)


def max_count(ball: Ball, width: float, height: float) -> int:
    """The most balls of ``ball``'s size a ``width`` x ``height`` m arena can hold by :func:`footprint`."""
    return int(np.floor(width * height / footprint(ball, equal_discs=True) * (1.0 + 1e-12)))


def check_room(counts: Sequence[tuple[Body, int]], width: float, height: float, what: str) -> None:
    """``ValueError`` naming ``what`` (e.g. "parameter 'n_objects' = 1000") unless the bodies, ``counts`` of
    each (body, count), fit the arena (m) by their footprints (:data:`HEX_PACKING_DENSITY`); runs on counts, so
    a huge one is refused before a list of bodies is built."""
    n = sum(int(k) for _, k in counts)
    radii = {b.radius for b, _ in counts if isinstance(b, Ball)}
    equal = all(isinstance(b, Ball) for b, _ in counts) and len(radii) == 1
    area = width * height
    if equal:
        ball = counts[0][0]
        assert isinstance(ball, Ball)
        most = max_count(ball, width, height)
        if n > most:
            raise ValueError(
                f"{what}: {n} balls of {2e3 * ball.radius:.4g} mm do not fit in the {width:.6g} m x {height:.6g} m "
                f"arena; allowed: at most {most} (each takes at least 2 sqrt(3) r^2 = "
                f"{footprint(ball, True):.4g} m^2, the densest packing of equal discs)")
        return
    need = sum(footprint(b, equal_discs=False) * int(k) for b, k in counts)
    if need > area * (1.0 + 1e-12):
        raise ValueError(
            f"{what}: {n} bodies do not fit in the {width:.6g} m x {height:.6g} m arena: their footprints sum to "
            f"{need:.4g} m^2, more than its {area:.4g} m^2; allowed: footprints (a ball's disc, a polygon's "
            "outline) up to the arena's area")
