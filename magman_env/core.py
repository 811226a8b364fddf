"""MagManEnv: the simulator's Gymnasium face (model.md 1-7).

One control step, as data: the action is validated and saturated -> the actuation turns it into forces on the
bodies -> the engine integrates its sub-steps -> the task updates its state from the true state -> the true
state is measured (noise, delay) -> the task's reward terms and outcome are computed from it -> ``info``
carries the true state, the coil forces, the reward terms and ``is_success``; ``scene`` the step's
:class:`~magman_env.scene.Scene` for viewers. Tasks subclass :class:`MagManEnv` and fill in the hooks below.

Task hooks, and when each runs (each has one job; only the two marked *state* may change the task's state):

- ``_default_reward()``: once, in ``__init__``: the reward object when the ``reward`` parameter is None.
- ``_task_column_bounds()``: once, in ``__init__``: the bounds of the task's observation columns.
- ``_task_option_names()``: the reset options the task takes besides the platform's.
- ``_task_subset(n)``: once per reset with a random count (``min_objects`` / ``max_objects``): which ``n``
  of the objects take part (the platform's: any ``n``, uniformly, from ``self.np_random``).
- ``_task_start_placement()``: once per reset: start positions and angles (reads the start distribution,
  see :meth:`MagManEnv.set_start_distribution`).
- ``_task_reset(options)`` (*state*): once per reset, after the bodies are placed: the episode's task
  state (goals, groups, accumulators).
- ``_task_update()`` (*state*): once per reset right after ``_task_reset`` and once per step right after
  the physics: everything the task derives from the new true state (done flags, coverage, errors).
- ``_task_columns()``: reads only: the task's per-object observation columns (called by each measurement).
- ``_reward_context(action)``: reads only: what the reward object reads (the platform's entries; tasks add
  theirs and call ``super()``).
- ``_task_outcome(terms)``: reads only: (terminated, is_success) from this step's terms; per-episode
  baselines are in :attr:`MagManEnv.initial_terms` (the terms at reset, see :meth:`MagManEnv.improved`).
- ``_task_scene()``: reads only: the task's part of the :class:`~magman_env.scene.Scene` (goals, desired
  forces, groups, density target), at most once per reset and step: when ``env.scene`` is first read after it.

Order in ``reset``: placement -> ``_task_reset`` -> ``_task_update`` -> measurement (``_task_columns``) ->
terms (``_reward_context``) -> ``_task_outcome`` (-> ``_task_scene``). In ``step``: action -> physics ->
``_task_update`` -> measurement -> terms -> ``_task_outcome`` (-> ``_task_scene``). Reset's ``info`` carries
the initial reward terms (computed with the idle action).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
import shapely
from numpy.typing import NDArray

from magman_env.actuation import CoilActuation, ForceActuation
from magman_env.actuators import ActuatorArray, parse_actuators
from magman_env.bodies import Ball, Body, check_room, parse_object, parse_objects
from magman_env.config import merge_config, platform_defaults
from magman_env.engines import Engine, KinematicEngine, RigidEngine
from magman_env.layout import ABSENT, POSITION_COLUMNS, VELOCITY_COLUMNS, ObservationLayout
from magman_env.palette import rotate
from magman_env.physics import kernels
from magman_env.physics.constants import (
    CONTROL_PERIOD,
    FORCES_PHYSICS_DT,
    MAX_STARTING_SPEED,
)
from magman_env.scene import Scene
from magman_env.sensing import DelayLine, noisy_positions
from magman_env.world import World
from rewards import Reward, load_reward, weighted_sum

FloatArray = NDArray[np.float64]
# Decision: user-given positions may touch a wall or each other to within float rounding of values typed
# in millimetres (0.2 - 0.0075 is not 0.1925 in binary); 1 nm is far below any physical scale here.
PLACEMENT_TOLERANCE = 1e-9  # m
PLACEMENT_TRIES = 10_000  # random draws per body before the start placement gives up ("too crowded")
ACTION_KINDS = "biuf"  # numpy dtype kinds accepted as an action: bool, integers, floats (not complex)
#: The reset options of every env; a task adds its own with ``_task_option_names``.
PLATFORM_OPTIONS = ("min_objects", "max_objects", "starting_positions", "starting_velocities", "starting_angles")
DEFAULT_BALL = parse_object("ball15")  # the body of ``n_objects`` (a 15 mm ball, the platform's)


#: Segments per quarter circle of a ball's outline in the random placement (a regular 32-gon, its vertices on the
#: circle: it lies inside the disc of radius r and holds the disc of radius r cos(pi / 32)).
PLACEMENT_QUAD_SEGS = 8
PLACEMENT_INSCRIBED = math.cos(math.pi / (4 * PLACEMENT_QUAD_SEGS))  # inradius / radius of that polygon
#: Relative margin of the disc tests in :func:`outlines_clash`: a pair within it of either bound goes to shapely
#: (the outlines' vertices are rounded at 1e-16 relative; 1e-9 leaves room for any such error).
DISC_TEST_MARGIN = 1e-9


def ball_outline(centre: FloatArray, radius: float) -> shapely.Geometry:
    """The outline of a ball (m) that the random placement tests for overlap: shapely's buffer polygon."""
    return shapely.Point(centre).buffer(radius, quad_segs=PLACEMENT_QUAD_SEGS)


def outlines_clash(distance: float, reach: float, both_balls: bool) -> bool | None:
    """Whether two outlines in the random placement intersect, from their centres' ``distance`` and ``reach``,
    the sum of their bounding radii (m), where that decides it: False when the bounding discs are apart (each
    outline lies in its disc), True for two balls whose outlines' inscribed discs (radius x
    ``PLACEMENT_INSCRIBED``) overlap; None in between (ask shapely)."""
    if distance > reach * (1.0 + DISC_TEST_MARGIN):
        return False
    if both_balls and distance < reach * PLACEMENT_INSCRIBED * (1.0 - DISC_TEST_MARGIN):
        return True
    return None


class _Placed:
    """The bodies the random placement has kept: centres, bounding radii and outlines (a ball's built on the
    first test that needs it)."""

    def __init__(self) -> None:
        self.centres: list[FloatArray] = []
        self.xy: list[tuple[float, float]] = []
        self.radii: list[float] = []
        self.balls: list[bool] = []
        self.shapes: list[shapely.Geometry | None] = []  # None: a ball whose outline is not built yet

    def add(self, centre: FloatArray, radius: float, shape: shapely.Geometry | None) -> None:
        """Keep a body: its centre (m), bounding radius (m) and outline (None for a ball)."""
        self.centres.append(centre)
        self.xy.append((float(centre[0]), float(centre[1])))
        self.radii.append(radius)
        self.balls.append(shape is None)
        self.shapes.append(shape)

    def clash(self, centre: FloatArray, radius: float, shape: shapely.Geometry | None) -> bool:
        """Whether a candidate (a ball when ``shape`` is None, else that polygon outline) intersects a kept body:
        ``any(outline.intersects(q) for q in kept outlines)``, with the disc tests first."""
        x, y = float(centre[0]), float(centre[1])
        ball = shape is None
        for k, (qx, qy) in enumerate(self.xy):
            hit = outlines_clash(math.hypot(x - qx, y - qy), radius + self.radii[k], ball and self.balls[k])
            if hit is None:
                q = self.shapes[k]
                if shape is None:
                    shape = ball_outline(centre, radius)
                if q is None:
                    q = self.shapes[k] = ball_outline(self.centres[k], self.radii[k])
                hit = bool(shape.intersects(q))
            if hit:
                return True
        return False


def _copy(value: Any) -> Any:
    """An array copied (the scene is a snapshot); anything else as it is."""
    return np.array(value, copy=True) if isinstance(value, np.ndarray) else value


def xy(v: NDArray[np.floating]) -> str:
    """A 2-vector for an error message, "(x, y)" with 6 significant digits (what the user typed)."""
    return f"({float(v[0]):.6g}, {float(v[1]):.6g})"


def checked_action(action: Any, shape: tuple[int, ...]) -> FloatArray:
    """``action`` as float64, not saturated; ``ValueError`` on a shape other than ``shape`` (also one of the
    right size, e.g. (2, 2) for 4: which entry is which coil would be a guess), a complex or non-numeric
    dtype, or NaN/inf (naming the first such element). Every env and every wrapper that changes the action
    space checks its actions with this."""
    raw = np.asarray(action)
    if raw.dtype.kind not in ACTION_KINDS:
        raise ValueError(f"action must be real numbers (bool, int or float), got dtype {raw.dtype}"
                         + (" (a complex current or force has no meaning)" if raw.dtype.kind == "c" else ""))
    if raw.shape != tuple(shape):
        raise ValueError(f"action must have shape {tuple(shape)}, got {raw.shape}"
                         + (" (same size: flatten it yourself if the order is right)"
                            if raw.size == int(np.prod(shape)) else ""))
    a = raw.astype(np.float64, copy=False)
    finite = np.isfinite(a)
    if not finite.all():
        bad = int(np.flatnonzero(~finite.reshape(-1))[0])
        raise ValueError(f"action element {bad} is {a.reshape(-1)[bad]} (NaN or inf is not a current or a force)")
    return a


class MagManEnv(gym.Env[NDArray[np.float32], NDArray[np.float32]]):
    """The MagMan platform: an array of coils rolling steel balls and ball-carrying polygons on glass.

    ## Action space
    - ``simulation_mode="coils"``: ``Box(current_min, current_max, (M,))``, the current of every coil in
      amperes (MagMan: 0 .. 0.44 A, M = 64), arrays concatenated in order.
    - ``simulation_mode="forces"``: ``Box(-force_limit, force_limit, (2N,))``, the desired planar force on every
      object in newtons, ordered (Fx_1, Fy_1, Fx_2, ...). Entries of absent objects are ignored.
    Out-of-range values saturate like the hardware; NaN, inf, a wrong shape (also one of the right size,
    e.g. (2, 2) for 4 entries) or a complex or non-numeric dtype raise ``ValueError``.

    ## Observation space
    ``Box`` of float32. Per object, in a fixed order: x, y (m, measured with noise) [, vx, vy (m/s, true)]
    followed by the task's columns (e.g. the goal). An absent object reads -1 in all its columns. With
    ``delay=k`` the observation is (w_{n-k}, a_{n-k}, ..., a_{n-1}, w_n), w_j measuring the state of step
    j - k (see :mod:`magman_env.sensing`). Every reachable observation is inside the space: measured
    positions are clipped to [0, width] x [0, height] (a camera never reports a point off the glass, so
    noise near a wall cannot leave the bounds; the space is not widened), the -1 marker is the low bound
    of every column, the stacked actions are the saturated ones, and velocities are unbounded.

    ## Reward
    The task's reward object (``reward``) gives named terms; the reward is their weighted sum
    (``reward_weights``), each term is in ``info["reward_terms"]``. The bare platform has no reward (0).

    ## Starting state
    Bodies are placed uniformly at random in the arena without overlap, at rest, unless ``reset(options=...)``
    gives ``starting_positions`` / ``starting_velocities`` ((n_active, 2) or (N, 2) arrays, m and m/s) or
    ``starting_angles`` ((n_active,) or (N,), rad; polygons only, default the sampled ones).
    ``min_objects`` / ``max_objects`` choose a random subset of the objects. A task may take options of its
    own (Position's ``goals``, CoilForce's ``desired_forces``); any option the env does not take (``goals``
    on Shaping) raises ``ValueError`` listing the ones it does.
    Impossible user-given states raise ``ValueError`` naming the value: a ball of radius r must have
    r <= x <= width - r and r <= y <= height - r; a polygon's actual outline (shapely) at its starting
    angle must lie inside the arena; no two bodies may overlap (balls: centres closer than the sum of
    the radii; polygons: their outlines, shapely); no body may start faster than
    :data:`~magman_env.physics.constants.MAX_STARTING_SPEED` (1 m/s, above anything the actuators produce).

    ## Episode end
    The task's termination (e.g. all balls at their goals); truncation by ``TimeLimit`` at registration.

    ## Info
    ``true_positions``, ``true_velocities`` ((N, 2), -1 for absent objects, as in the observation),
    ``true_angles`` (N,), ``coil_forces`` ((N, 2) N: the planar coil force from this step's action at the start
    of the step; in forces mode, the requested force), ``active`` (N,) bool, ``time`` (s),
    ``is_success``, ``reward_terms``.

    ## Arguments
    See :func:`magman_env.config.platform_defaults` (``width``, ``height``, ``simulation_mode``,
    ``simulate_dynamics``, ``actuators``, ``objects``, ``n_objects``, ``position_error_mean``,
    ``position_error_std``, ``delay``, ``share_velocity``, ...) and each task's additions.

    ## Version history
    - v0: first release.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array", "human", "rerun"], "render_fps": 50}
    default_reward: ClassVar[object | None] = None
    task_columns: ClassVar[tuple[str, ...]] = ()  # per-object observation columns the task adds

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        """The parameters this env takes, with their defaults (tasks extend it)."""
        return platform_defaults()

    def __init__(self, render_mode: str | None = None, **config: Any) -> None:
        self.config = merge_config(self.default_config(), config, type(self).__name__)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.render_mode = render_mode
        c = self.config
        self.width: float = float(c["width"])
        self.height: float = float(c["height"])
        self.coils_mode = c["simulation_mode"] == "coils"
        self.objects: list[Body] = self._parse_bodies()
        if not c["simulate_dynamics"] and not all(isinstance(o, Ball) for o in self.objects):
            raise ValueError("simulate_dynamics=False supports balls only (seed 3.2.5); remove the polygons")
        self.arrays: list[ActuatorArray] = parse_actuators(c["actuators"])
        self._check_actuators()
        self.coil_positions = np.concatenate([a.positions for a in self.arrays])
        self.n_total = len(self.objects)
        self._check_bodies_fit()
        self.reward_fn: Reward | None = None
        self.reward_weights: dict[str, float] = {}
        reward_spec = c["reward"] if c["reward"] is not None else self._default_reward()
        if reward_spec is not None:
            self.reward_fn = load_reward(reward_spec)
            self.reward_weights = dict(self.reward_fn.DEFAULT_WEIGHTS)
            for k, w in (c["reward_weights"] or {}).items():
                if k not in self.reward_fn.TERMS:
                    raise ValueError(f"unknown reward term {k!r}; this reward's terms: {self.reward_fn.TERMS}")
                self.reward_weights[k] = float(w)
        self.action_space = self._make_action_space()
        self._low = self.action_space.low.astype(np.float64)
        self._high = self.action_space.high.astype(np.float64)
        self._action_shape = tuple(self.action_space.shape)
        self._bounds_flat = (self._low.reshape(-1), self._high.reshape(-1))
        self._saturate = kernels.kernels().saturate if kernels.compiled() else None
        self._frame_kernel = kernels.kernels().measured_frame if kernels.compiled() else None
        self._upper = np.array([self.width, self.height])
        columns = POSITION_COLUMNS + (VELOCITY_COLUMNS if c["share_velocity"] else ()) + tuple(self.task_columns)
        frame = ObservationLayout.frame(self.n_total, columns)
        self.observation_layout: ObservationLayout = frame.stacked(int(c["delay"]), self.action_space.shape[0])
        self.observation_space = self._make_observation_space()
        self._delay = DelayLine(int(c["delay"]))
        self.active = np.ones(self.n_total, dtype=bool)
        self._build_episode(np.arange(self.n_total))
        self._last_action = np.zeros(self.action_space.shape, dtype=np.float64)
        self._last_coil_forces = np.zeros((self.n_total, 2))
        self._steps = 0
        self._renderer: Any = None
        self._recorder: Any = None
        self._rerun_begin = False
        self.initial_terms: dict[str, float] = {}
        self.scene: Scene | None = None
        self.start_centre = self._upper / 2.0
        self.start_std: float | None = None
        self.set_start_distribution(c["start_centre"], c["start_std"])

    # --- validation of parameters and user-given states ------------------------------------------
    def _parse_bodies(self) -> list[Body]:
        """The ``objects`` parameter's bodies, or ``n_objects`` default balls; ``ValueError`` where they cannot
        fit the arena together (:func:`~magman_env.bodies.check_room`), checked before the list is built."""
        c, owner = self.config, type(self).__name__
        if c["objects"] is None:
            n = int(c["n_objects"])
            check_room([(DEFAULT_BALL, n)], self.width, self.height, f"{owner}: parameter 'n_objects' = {n}")
            return [DEFAULT_BALL] * n
        objects = parse_objects(c["objects"])
        check_room([(o, 1) for o in objects], self.width, self.height, f"{owner}: parameter 'objects'")
        return objects

    def _check_actuators(self) -> None:
        """Every coil position and current bound finite (NaN/inf would poison every force)."""
        owner = type(self).__name__
        for j, arr in enumerate(self.arrays):
            bad = np.flatnonzero(~np.isfinite(arr.positions).all(axis=1))
            if bad.size:
                k = int(bad[0])
                raise ValueError(f"{owner}: parameter 'actuators': coil {k} of array {j} is at "
                                 f"{xy(arr.positions[k])}; coil positions must be finite metres")
            for name in ("current_min", "current_max"):
                value = getattr(arr, name)
                if not np.isfinite(value):
                    raise ValueError(f"{owner}: parameter 'actuators': array {j} has {name}={value}; "
                                     "current bounds must be finite amperes")

    def _check_bodies_fit(self) -> None:
        """Every body fits between the walls: twice its :meth:`wall_margin` at most min(width, height) (a
        ball's diameter; for a polygon a necessary condition, its narrowest width is at least that)."""
        for k, body in enumerate(self.objects):
            m = self.wall_margin(body)
            if 2.0 * m > min(self.width, self.height) + PLACEMENT_TOLERANCE:
                raise ValueError(f"{type(self).__name__}: object {k} ({type(body).__name__}, wall margin {m} m) "
                                 f"does not fit in the {self.width} m x {self.height} m arena; allowed: "
                                 f"2 x margin <= min(width, height)")

    @staticmethod
    def wall_margin(body: Body) -> float:
        """The closest its centre (of mass) can come to a wall, m: a ball's radius; a convex polygon's
        smallest distance from its centre of mass to an edge line (its best orientation against one wall)."""
        if isinstance(body, Ball):
            return float(body.radius)
        v = body.local_vertices
        edges = np.roll(v, -1, axis=0) - v
        normals = np.stack([edges[:, 1], -edges[:, 0]], axis=1) / np.hypot(edges[:, 0], edges[:, 1])[:, None]
        return float(np.abs((v * normals).sum(axis=1)).min())

    def check_inside(self, points: FloatArray, name: str, margins: FloatArray | None = None,
                     margin_name: str = "wall margin") -> None:
        """``ValueError`` unless each active body's point (m) is at least its margin from every wall:
        ``margins[k] <= x <= width - margins[k]`` (same for y); default margins :meth:`wall_margin`."""
        if margins is None:
            margins = np.array([self.wall_margin(self.objects[i]) for i in self.active_idx])
        lo = margins[:, None] - PLACEMENT_TOLERANCE
        hi = self._upper[None, :] - margins[:, None] + PLACEMENT_TOLERANCE
        bad = np.flatnonzero(((points < lo) | (points > hi)).any(axis=1))
        if bad.size:
            k = int(bad[0])
            m = float(margins[k])
            raise ValueError(
                f"reset option {name!r}: object {int(self.active_idx[k])} at {xy(points[k])} m is "
                f"outside the arena or within its {margin_name} {m:.6g} m of a wall; allowed: {m:.6g} <= x <= "
                f"{self.width - m:.6g} and {m:.6g} <= y <= {self.height - m:.6g} m")

    def _outline(self, k: int, position: FloatArray, angle: float) -> shapely.Geometry:
        """Active body k's outline at ``position`` (m) and ``angle`` (rad): a disc or the rotated polygon."""
        body = self.world.bodies[k]
        if isinstance(body, Ball):
            return shapely.Point(position).buffer(body.radius, quad_segs=16)
        return shapely.Polygon(rotate(body.local_vertices, angle, position))

    def _check_placement(self, pos: FloatArray, angles: FloatArray, name: str) -> None:
        """User-given starting positions: inside the walls (balls by radius, polygons by their outline at
        their starting angle) and without overlap; ``ValueError`` naming the first offending object."""
        w = self.world
        if w.all_balls:
            self.check_inside(pos, name, w.radius, "radius")
        else:
            arena = shapely.box(0.0, 0.0, self.width, self.height).buffer(PLACEMENT_TOLERANCE, join_style="mitre")
            for k in range(w.n):
                inside = (self._ball_inside(pos[k], float(w.radius[k])) if w.is_ball[k]
                          else arena.contains(self._outline(k, pos[k], float(angles[k]))))
                if not inside:
                    r = float(w.radius[k])
                    where = f"object {int(self.active_idx[k])} at {xy(pos[k])} m"
                    if w.is_ball[k]:
                        raise ValueError(
                            f"reset option {name!r}: {where} is outside the arena or within its radius {r:.6g} m "
                            f"of a wall; allowed: {r:.6g} <= x <= {self.width - r:.6g} and {r:.6g} <= y <= "
                            f"{self.height - r:.6g} m")
                    raise ValueError(
                        f"reset option {name!r}: {where} (polygon at angle {float(angles[k]):.4g} rad) crosses a "
                        f"wall; allowed: its whole outline inside [0, {self.width}] x [0, {self.height}] m "
                        "(give 'starting_angles' to fix the angle)")
        # overlaps: two balls by their centres' distance (all pairs at once), anything with a polygon by the
        # outlines (shapely, shrunk by the tolerance so that touching is allowed)
        dist = np.hypot(*(pos[:, None, :] - pos[None, :, :]).transpose(2, 0, 1))
        reach = w.radius[:, None] + w.radius[None, :]
        both_balls = w.is_ball[:, None] & w.is_ball[None, :]
        clash = np.triu(both_balls & (dist < reach - PLACEMENT_TOLERANCE), k=1)
        found: tuple[int, int, str] | None = None
        if clash.any():
            a, b = (int(i) for i in np.argwhere(clash)[0])
            found = (a, b, f"centres {dist[a, b]:.6g} m apart, radii sum {reach[a, b]:.6g} m")
        elif not w.all_balls:
            shapes = [self._outline(k, pos[k], float(angles[k])).buffer(-PLACEMENT_TOLERANCE) for k in range(w.n)]
            pairs = ((a, b) for a in range(w.n) for b in range(a + 1, w.n) if not both_balls[a, b])
            found = next(((a, b, "their outlines intersect") for a, b in pairs
                          if shapes[a].intersects(shapes[b])), None)
        if found is not None:
            a, b, what = found
            ia, ib = int(self.active_idx[a]), int(self.active_idx[b])
            raise ValueError(f"reset option {name!r}: objects {ia} at {xy(pos[a])} and {ib} at {xy(pos[b])} m "
                             f"overlap ({what}); allowed: bodies that at most touch")

    def _ball_inside(self, p: FloatArray, r: float) -> bool:
        lo, hi = r - PLACEMENT_TOLERANCE, self._upper - r + PLACEMENT_TOLERANCE
        return bool(np.all(p >= lo) and np.all(p <= hi))

    def _check_speeds(self, vel: FloatArray, name: str) -> None:
        """No body faster than :data:`MAX_STARTING_SPEED` m/s."""
        speed = np.hypot(vel[:, 0], vel[:, 1])
        bad = np.flatnonzero(speed > MAX_STARTING_SPEED)
        if bad.size:
            k = int(bad[0])
            raise ValueError(
                f"reset option {name!r}: object {int(self.active_idx[k])} starts at {xy(vel[k])} m/s "
                f"(speed {float(speed[k]):.4g} m/s); allowed: speeds up to MAX_STARTING_SPEED = "
                f"{MAX_STARTING_SPEED} m/s (the actuators never drive a body faster)")

    # --- spaces ------------------------------------------------------------------------------------
    def _make_action_space(self) -> gym.spaces.Box:
        if self.coils_mode:
            low = np.concatenate([np.full(len(a), a.current_min) for a in self.arrays])
            high = np.concatenate([np.full(len(a), a.current_max) for a in self.arrays])
            return gym.spaces.Box(low.astype(np.float32), high.astype(np.float32), dtype=np.float32)
        lim = float(self.config["force_limit"])
        return gym.spaces.Box(-lim, lim, (2 * self.n_total,), dtype=np.float32)

    def _task_column_bounds(self) -> tuple[FloatArray, FloatArray]:
        """Low and high of the task's per-object columns; goals are positions by default."""
        k = len(self.task_columns)
        return np.full(k, ABSENT), np.tile([self.width, self.height], (k + 1) // 2)[:k]

    def _make_observation_space(self) -> gym.spaces.Box:
        low = [ABSENT, ABSENT]
        high = [self.width, self.height]
        if self.config["share_velocity"]:
            low += [-np.inf, -np.inf]
            high += [np.inf, np.inf]
        tl, th = self._task_column_bounds()
        frame_low = np.tile(np.concatenate([low, tl]), self.n_total)
        frame_high = np.tile(np.concatenate([high, th]), self.n_total)
        k = int(self.config["delay"])
        a_low, a_high = self.action_space.low.astype(np.float64), self.action_space.high.astype(np.float64)
        stack_low = ObservationLayout.interleave([frame_low] * (k + 1), [a_low] * k)
        stack_high = ObservationLayout.interleave([frame_high] * (k + 1), [a_high] * k)
        return gym.spaces.Box(stack_low.astype(np.float32), stack_high.astype(np.float32), dtype=np.float32)

    # --- episode construction ----------------------------------------------------------------------
    def _build_episode(self, active_idx: NDArray[np.intp]) -> None:
        self.active = np.zeros(self.n_total, dtype=bool)
        self.active[active_idx] = True
        self.active_idx = active_idx
        self._all_active = len(active_idx) == self.n_total  # read at every step
        self.world = World.build([self.objects[i] for i in active_idx])
        # the arena's upper corner per active body: a bound of the bodies' shape clips without broadcasting
        self._upper_rows = np.tile(np.array([self.width, self.height]), (len(active_idx), 1))
        self._no_columns = np.zeros((len(active_idx), 0))
        c = self.config
        self.actuation: CoilActuation | ForceActuation
        if self.coils_mode:
            self.actuation = CoilActuation(self.arrays, self.world, with_eddy=c["eddy_damping"])
        else:
            self.actuation = ForceActuation(self.world)
        self.engine: Engine
        if not c["simulate_dynamics"]:
            self.engine = KinematicEngine(self.world, self.width, self.height, c["kinematic_gain"],
                                          law=c["kinematic_law"])
        else:
            dt = CONTROL_PERIOD / c["physics_substeps"] if self.coils_mode else FORCES_PHYSICS_DT
            self.engine = RigidEngine(self.world, self.width, self.height, dt, with_eddy=c["eddy_damping"],
                                      tolerance=c["substep_tolerance"])

    def _rows(self, value: Any, name: str) -> FloatArray:
        """An option given per active object ((n_active, 2)) or for every object ((N, 2))."""
        arr = np.asarray(value, dtype=np.float64)
        n = len(self.active_idx)
        if arr.shape == (self.n_total, 2) and n != self.n_total:
            arr = arr[self.active_idx]
        if arr.shape != (n, 2):
            raise ValueError(f"reset option {name!r} must have shape ({n}, 2) or ({self.n_total}, 2), "
                             f"got {arr.shape}")
        if not np.isfinite(arr).all():
            k = int(np.flatnonzero(~np.isfinite(arr).all(axis=1))[0])
            raise ValueError(f"reset option {name!r}: row {k} is {xy(arr[k])}; allowed: finite numbers")
        return arr

    def _angles_option(self, value: Any) -> FloatArray:
        """``starting_angles`` given per active object ((n_active,)) or for every object ((N,)), rad."""
        arr = np.asarray(value, dtype=np.float64)
        n = len(self.active_idx)
        if arr.shape == (self.n_total,) and n != self.n_total:
            arr = arr[self.active_idx]
        if arr.shape != (n,):
            raise ValueError(f"reset option 'starting_angles' must have shape ({n},) or ({self.n_total},), "
                             f"got {arr.shape}")
        if not np.isfinite(arr).all():
            k = int(np.flatnonzero(~np.isfinite(arr))[0])
            raise ValueError(f"reset option 'starting_angles': entry {k} is {arr[k]}; allowed: finite radians")
        return arr

    def sample_placement(self, region: Any = None) -> tuple[FloatArray, FloatArray]:
        """Random non-overlapping positions (m) and angles (rad, polygons only) of the active bodies.

        Balls are uniform in ``region`` ((low corner, high corner) in m, for all bodies, or an (n_active, 2, 2)
        array of one region per body; default the arena), or normal about
        ``self.start_centre`` with ``self.start_std`` m when that is set (the start curriculum).
        Largest bodies first; each is drawn uniformly where it fits inside the walls and is kept when its
        outline (shapely; a ball's, its ``PLACEMENT_QUAD_SEGS`` polygon) touches none already placed. Two
        bodies whose bounding discs are apart, or two balls whose polygons' inscribed discs overlap, are decided
        without shapely (:func:`outlines_clash` gives the same answer), and a ball's outline is built only
        when a test needs it.
        """
        w = self.world
        order = np.argsort(-w.radius)
        pos = np.zeros((w.n, 2))
        angles = np.zeros(w.n)
        placed = _Placed()
        arena = shapely.box(0.0, 0.0, self.width, self.height)
        bounds = np.broadcast_to(np.array([[0.0, 0.0], self._upper]) if region is None
                                 else np.asarray(region, dtype=np.float64), (w.n, 2, 2))
        for i in order:
            lo, hi = bounds[i]
            body, r = w.bodies[i], float(w.radius[i])
            # where a ball's centre is drawn, per axis: two scalar draws give the numbers one draw of the (2,)
            # bounds gives (the same doubles, low + (high - low) u, in the same order) at a fraction of its cost
            (x_low, y_low), (x_high, y_high) = (lo + r).tolist(), (hi - r).tolist()
            for _ in range(PLACEMENT_TRIES):
                shape: shapely.Geometry | None = None  # a ball's outline: built when a test needs it
                if isinstance(body, Ball) and self.start_std is not None:
                    p = np.clip(self.np_random.normal(self.start_centre, self.start_std), [r, r],
                                [self.width - r, self.height - r])
                    a = 0.0
                elif isinstance(body, Ball):
                    rng = self.np_random
                    p = np.array([rng.uniform(x_low, x_high), rng.uniform(y_low, y_high)])
                    a = 0.0
                else:
                    p = self.np_random.uniform([0.0, 0.0], [self.width, self.height])
                    a = float(self.np_random.uniform(-np.pi, np.pi))
                    shape = shapely.Polygon(rotate(body.local_vertices, a, p))
                    if not arena.contains(shape):
                        continue
                if not placed.clash(p, r, shape):
                    break
            else:
                raise ValueError(f"could not place the {w.n} objects at random without overlap ({PLACEMENT_TRIES} "
                                 "tries for one of them): the arena or the task's start region is too crowded; give "
                                 "fewer objects or the reset option 'starting_positions'")
            pos[i], angles[i] = p, a
            placed.add(p, r, shape)
        return pos, angles

    def reset(self, *, seed: int | None = None, options: Mapping[str, Any] | None = None):  # type: ignore[override]
        super().reset(seed=seed)
        options = dict(options or {})
        known = set(PLATFORM_OPTIONS) | set(self._task_option_names())
        unknown = set(options) - known
        if unknown:  # also a task's option on a task without it (goals on Shaping): it would be ignored
            raise ValueError(f"unknown reset option(s) {sorted(unknown)} for {type(self).__name__}; "
                             f"valid: {sorted(known)}")
        lo = int(options.get("min_objects", self.n_total))
        hi = int(options.get("max_objects", self.n_total))
        if not 1 <= lo <= hi <= self.n_total:
            raise ValueError(f"need 1 <= min_objects <= max_objects <= {self.n_total}, got {lo}, {hi}")
        if lo == hi == self.n_total:
            idx = np.arange(self.n_total)
        else:
            idx = np.sort(self._task_subset(int(self.np_random.integers(lo, hi + 1))))
        self._build_episode(idx)  # a fresh pymunk space: no contact cache leaks between episodes
        pos, angles = self._start_placement("starting_positions" in options)
        if "starting_angles" in options:
            angles = np.where(self.world.is_ball, 0.0, self._angles_option(options["starting_angles"]))
        if "starting_positions" in options:
            pos = self._rows(options["starting_positions"], "starting_positions")
        if "starting_positions" in options or "starting_angles" in options:
            self._check_placement(pos, angles, "starting_positions" if "starting_positions" in options
                                  else "starting_angles")
        vel = np.zeros((self.world.n, 2))
        if "starting_velocities" in options:
            vel = self._rows(options["starting_velocities"], "starting_velocities")
            self._check_speeds(vel, "starting_velocities")
        self.engine.reset(pos, vel, angles)
        self._steps = 0
        self._last_action = self._idle_action()
        self._last_coil_forces = np.zeros((self.n_total, 2))
        self._task_reset(options)
        self._task_update()
        self._delay.reset(self._measure(), self._last_action.astype(np.float64))
        obs = self._delay.observation()
        terms = self._reward_terms(self._last_action)
        self.initial_terms = dict(terms)
        info = self._info(self._task_outcome(terms)[1], terms)
        self._scene_due()
        if self.render_mode == "human":
            self.render()
        elif self.render_mode == "rerun":
            self._rerun_begin = True  # the stream opens at the first step, not at a reset that never steps
        return obs, info

    def _start_placement(self, given: bool) -> tuple[FloatArray, FloatArray]:
        """The task's start placement (m, rad); where the positions are ``given`` and random placement finds
        no room (a dense arrangement the sampler cannot reach), zeros for the given ones to replace (angles 0
        unless ``starting_angles`` are given). The sampler still runs first, so a seeded episode draws the same
        numbers whether or not positions are given."""
        try:
            return self._task_start_placement()
        except ValueError:
            if not given:
                raise
            return np.zeros((self.world.n, 2)), np.zeros(self.world.n)

    def _idle_action(self) -> FloatArray:
        return np.clip(np.zeros(self.action_space.shape), self.action_space.low, self.action_space.high)

    # --- step --------------------------------------------------------------------------------------
    def validate_action(self, action: Any) -> FloatArray:
        """The action as float64 saturated to the action space (:func:`checked_action`, then clipped). On the
        compiled path an array of the right shape and a real dtype is checked and clipped in one kernel
        (``saturate``); anything else, and any NaN or inf, goes through :func:`checked_action`."""
        if self._saturate is not None:
            raw = np.asarray(action)
            if raw.shape == self._action_shape and raw.dtype.kind in ACTION_KINDS:
                a = raw.astype(np.float64)  # a copy, clipped in place
                if self._saturate(a.reshape(-1), *self._bounds_flat):
                    return a
        return np.minimum(np.maximum(checked_action(action, self.action_space.shape), self._low), self._high)

    def _apply(self, action: FloatArray) -> None:
        if self.coils_mode:
            self.actuation.set_action(action)
        elif self._all_active:
            self.actuation.set_action(action.reshape(self.n_total, 2))  # a view: ``action`` is this step's own
        else:
            self.actuation.set_action(action.reshape(self.n_total, 2)[self.active_idx])

    def action_per_object(self, action: FloatArray) -> FloatArray:
        """(n_active, k) action attributed to each active object (forces: its force; coils: all currents
        spread evenly, so sum over objects of |a_i|^2 is the sum of squared currents)."""
        if self.coils_mode:
            n = len(self.active_idx)
            spread = np.empty((n, action.shape[0]))
            spread[...] = action / math.sqrt(n)
            return spread
        if self._all_active:
            return action.reshape(self.n_total, 2).copy()
        return action.reshape(self.n_total, 2)[self.active_idx]

    def step(self, action: Any):  # type: ignore[override]
        a = self.validate_action(action)
        self._apply(a)
        coil_forces = self.engine.step(self.actuation, CONTROL_PERIOD)
        self._steps += 1
        self._last_action = a
        if self._all_active:
            forces = np.array(coil_forces, dtype=np.float64)  # a copy: the engine's array is its own
        else:
            forces = np.full((self.n_total, 2), ABSENT)
            forces[self.active_idx] = coil_forces
        self._last_coil_forces = forces
        self._task_update()
        self._delay.push(self._measure(), a)
        obs = self._delay.observation()
        terms = self._reward_terms(a)
        reward = weighted_sum(terms, self.reward_weights) if self.reward_fn is not None else 0.0
        terminated, success = self._task_outcome(terms)
        info = self._info(success, terms)
        self._scene_due()
        if self.render_mode == "human":
            self.render()
        elif self.render_mode == "rerun":
            recorder = self._rerun_recorder()
            if self._rerun_begin:
                recorder.begin()
                self._rerun_begin = False
            recorder.record(info, reward)
            recorder.flush()  # live: every step
        return obs, reward, bool(terminated), False, info

    # --- observation -------------------------------------------------------------------------------
    def _measure(self) -> FloatArray:
        """One raw frame w: every object's columns, -1 for absent ones (flat, float64)."""
        c = self.config
        if self._frame_kernel is not None and self._all_active:  # one compiled call
            true = self.engine.positions
            mean, std = c["position_error_mean"], c["position_error_std"]
            noisy = not (std == 0.0 and mean == 0.0)  # noisy_positions' draw, the same numbers
            noise = self.np_random.normal(mean, std, size=true.shape) if noisy else true
            columns = self._task_columns() if self.task_columns else self._no_columns
            out = np.empty((self.n_total, self.observation_layout.per_object))
            self._frame_kernel(true, noise, noisy, self._upper_rows, self.engine.velocities, c["share_velocity"],
                               columns, out)
            return out.reshape(-1)
        pos = noisy_positions(self.engine.positions, c["position_error_mean"], c["position_error_std"],
                              self._upper_rows, self.np_random)
        if c["share_velocity"]:
            block = np.concatenate((pos, self.engine.velocities, self._task_columns()) if self.task_columns
                                   else (pos, self.engine.velocities), axis=1)
        elif self.task_columns:
            block = np.concatenate((pos, self._task_columns()), axis=1)
        else:
            block = pos
        if self._all_active:
            return block.reshape(-1)
        frame = np.full((self.n_total, self.observation_layout.per_object), ABSENT)
        frame[self.active_idx] = block
        return frame.reshape(-1)

    def measured_positions(self) -> FloatArray:
        """(n_active, 2) positions of the latest measurement in the observation (noisy, ``delay`` frames old), m."""
        frame = self.observation_layout.objects(self._delay.latest())
        return frame[self.active_idx, :2].copy()

    def _full(self, rows: FloatArray) -> FloatArray:
        if self._all_active:
            return rows.copy()
        out = np.full((self.n_total,) + rows.shape[1:], ABSENT)
        out[self.active_idx] = rows
        return out

    def _info(self, success: bool, terms: Mapping[str, float]) -> dict[str, Any]:
        e = self.engine
        return {
            "true_positions": self._full(e.positions),
            "true_velocities": self._full(e.velocities),
            "true_angles": self._full(e.angles),
            "coil_forces": self._last_coil_forces.copy(),
            "active": self.active.copy(),
            "time": self.engine.time,
            "is_success": bool(success),
            "reward_terms": dict(terms),
        }

    # --- task hooks (overridden by tasks) -----------------------------------------------------------
    def _default_reward(self) -> object | None:
        """The reward used when the ``reward`` parameter is None (may read ``self.config``)."""
        return self.default_reward

    def _task_option_names(self) -> tuple[str, ...]:
        return ()

    def _task_subset(self, n: int) -> np.ndarray:
        """Indices of the ``n`` objects taking part in this episode; the platform's: any ``n``, uniformly."""
        return self.np_random.choice(self.n_total, size=n, replace=False)

    def _task_start_placement(self) -> tuple[FloatArray, FloatArray]:
        """Start positions (n_active, 2) m and angles (n_active,) rad; the platform's is uniform."""
        return self.sample_placement()

    def _task_reset(self, options: Mapping[str, Any]) -> None:
        """*State*, once per reset: the episode's task state, e.g. its goals (``options["goals"]`` may fix
        them); the bodies are placed, the measurement is not taken yet."""

    def _task_update(self) -> None:
        """*State*, once per reset (after ``_task_reset``) and once per step (after the physics): what the task
        derives from the new true state. The only hook that may change task state during an episode."""

    def _task_columns(self) -> FloatArray:
        """Reads only: (n_active, len(task_columns)) per-object observation columns."""
        return np.zeros((len(self.active_idx), 0))

    def _reward_context(self, action: FloatArray) -> dict[str, Any]:
        """Reads only: what the reward reads, the true state of the active objects and the action (tasks add
        their entries to ``super()``'s)."""
        everyone = self._all_active
        return {
            "positions": self.engine.positions,
            "velocities": self.engine.velocities,
            "angles": self.engine.angles,
            "action": action,
            "action_per_object": (action.reshape(self.n_total, 2) if everyone and not self.coils_mode
                                  else self.action_per_object(action)),  # a view where that is all it is
            # all active: the step's own array (a new one every step, never written after)
            "coil_forces": self._last_coil_forces if everyone else self._last_coil_forces[self.active_idx],
            "width": self.width,
            "height": self.height,
            "time": self.engine.time,
        }

    def _reward_terms(self, action: FloatArray | None = None) -> dict[str, float]:
        """The reward object's named terms for ``action`` (default the last) in the present state; computes
        only (``info["reward_terms"]`` has them, at reset too)."""
        a = self._last_action if action is None else action
        return {} if self.reward_fn is None else self.reward_fn.terms(self._reward_context(a))

    def _task_outcome(self, terms: Mapping[str, float]) -> tuple[bool, bool]:
        """Reads only: (terminated, is_success) from this step's reward terms."""
        return False, False

    def _task_scene(self) -> dict[str, Any]:
        """Reads only: the task's fields of the :class:`~magman_env.scene.Scene`: any of ``goals`` (n_active, 2)
        m, ``desired_forces`` (n_active, 2) N, ``groups`` (n_active,), ``density_target`` (a
        :class:`rewards.density.Target`)."""
        return {}

    def improved(self, terms: Mapping[str, float], term: str) -> bool:
        """Whether loss term ``term`` is at most ``success_fraction`` of its value at the episode's start
        (:attr:`initial_terms`, the terms at reset; False when the reward has no such term)."""
        loss, initial = terms.get(term), self.initial_terms.get(term)
        if loss is None or initial is None:
            return False
        return bool(loss <= self.config["success_fraction"] * initial)

    # --- start distribution ------------------------------------------------------------------------
    def set_start_distribution(self, centre: Any = None, std: float | None = None) -> None:
        """Where balls start (the ``start_centre`` and ``start_std`` parameters; a start curriculum such as
        :class:`~magman_env.wrappers.StartCurriculum` calls this between episodes): ``std`` None for the
        task's own placement (uniform), else normal about ``centre`` ((x, y) m, None: the arena's centre) with
        ``std`` m per axis, clipped to where a ball fits. Takes effect at the next reset."""
        if std is not None and not (np.isfinite(std) and std > 0):
            raise ValueError(f"start_std must be None or a positive number of metres, got {std}")
        self.start_centre = self._upper / 2.0 if centre is None else np.asarray(centre, dtype=np.float64)
        self.start_std = None if std is None else float(std)

    # --- scene -------------------------------------------------------------------------------------
    @property
    def scene(self) -> Scene | None:
        """This step's :class:`~magman_env.scene.Scene` (None before the first reset). Built at its first
        read after each reset and step, from the state that step left (nothing changes it before the next),
        so an env whose scene nobody reads does not pay for its copies."""
        if self._scene is None and self._scene_pending:
            self._scene = self._make_scene()
            self._scene_pending = False
        return self._scene

    @scene.setter
    def scene(self, value: Scene | None) -> None:
        self._scene = value
        self._scene_pending = False

    def _scene_due(self) -> None:
        """A reset or step has ended: the scene is this one's, built when first read (:attr:`scene`)."""
        self._scene = None
        self._scene_pending = True

    def _make_scene(self) -> Scene:
        """This step's :class:`~magman_env.scene.Scene`: the platform's part and the task's (``_task_scene``)."""
        idx = self.active_idx
        requested = None if self.coils_mode else self._last_action.reshape(self.n_total, 2)[idx].copy()
        return Scene(
            width=self.width, height=self.height, time=float(self.engine.time), step=self._steps,
            coil_positions=self.coil_positions, coil_currents=self._last_action.copy() if self.coils_mode else None,
            current_low=self._low if self.coils_mode else np.zeros(len(self.coil_positions)),
            current_high=self._high if self.coils_mode else np.zeros(len(self.coil_positions)),
            bodies=tuple(self.world.bodies), active_idx=idx.copy(), n_total=self.n_total,
            positions=self.engine.positions.copy(), angles=self.engine.angles.copy(),
            velocities=self.engine.velocities.copy(), exerted_forces=self._last_coil_forces[idx].copy(),
            requested_forces=requested, **{k: _copy(v) for k, v in self._task_scene().items()})

    # --- rendering ---------------------------------------------------------------------------------
    def _rerun_recorder(self) -> Any:
        """``render_mode="rerun"``: stream to the viewer at ``rerun_url`` or save to ``rerun_save``."""
        if self._recorder is None:
            from magman_env.rerun_view import EpisodeRecorder, new_stream

            stream = new_stream(self.config["rerun_save"], url=self.config["rerun_url"], env=self)
            self._recorder = EpisodeRecorder(self, stream)
        return self._recorder

    def render(self) -> NDArray[np.uint8] | None:
        if self.render_mode == "rerun":
            return None  # frames are streamed as the env steps
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array'")
            return None
        from magman_env.render import ArenaRenderer

        if self._renderer is None:
            self._renderer = ArenaRenderer(self, int(self.config["render_size"]))
        frame = self._renderer.draw()
        if self.render_mode == "human":
            self._renderer.show(frame)
            return None
        return frame

    def close(self) -> None:
        if self._recorder is not None:
            self._recorder.flush()
            self._recorder.stream.disconnect()
            self._recorder = None
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
