"""Rerun recordings of MagMan episodes: the arena (walls, coils shaded by current or requested-force arrows,
balls at their true size in group colours, polygons with outline and rotation, goals, desired and exerted
forces), the coil-current heat map, the density field beside its target (shaping, mixing) and every reward
term as a time series. Time runs on a ``step`` timeline and on simulated seconds (``sim_time``).

Entity layout (under an optional root such as ``eval``)::

    arena/walls  arena/coils  arena/balls  arena/polygons  arena/polygon_balls  arena/goals
    arena/forces/exerted  arena/forces/requested  arena/forces/desired
    coil_currents (image)  density/current  density/target (images)  reward/total  reward/<term>

Everything is read from the env's :class:`~magman_env.scene.Scene` (``env.unwrapped.scene``), drawn in the
colours of :mod:`magman_env.palette`, and y up like the model: the arena entity carries a y-flip transform that
the arena view (whose origin is the arena's parent, so the transform applies) draws with, and the images are
stored top row first (y = height).

``rerun-sdk`` is imported only here, and only when a recorder is made.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from magman_env.bodies import Ball, Polygon
from magman_env.palette import (
    ARROW_SCALE,
    COIL_HALF_SIZE,
    COIL_IDLE,
    DENSITY_PIXELS,
    FORCE_COLOURS,
    GOAL,
    GOAL_RADIUS,
    STEEL,
    WALL,
    WALL_WIDTH,
    body_colour,
    heat,
)
from rewards.kernels import GaussianSet

if TYPE_CHECKING:
    import rerun as rr

    from magman_env.scene import Scene


def blueprint(root: str = "", env: Any = None, training: bool = False) -> Any:
    """Arena view beside the coil-current heat map (coils mode), the density beside its target (shaping,
    mixing), the reward-term plots and, for a training run, the training scalars."""
    import rerun.blueprint as rrb

    base = f"/{root}" if root else "/"
    join = (lambda p: f"{base}/{p}".replace("//", "/"))  # noqa: E731
    unwrapped = env.unwrapped if env is not None else None
    scene: Scene | None = unwrapped.scene if unwrapped is not None else None
    coils = unwrapped is None or unwrapped.coils_mode
    density = scene is None or scene.density_target is not None  # before a reset the env cannot tell
    panels: list[Any] = []
    if coils:
        panels.append(rrb.Spatial2DView(origin=join("coil_currents"), name="coil currents"))
    if density:
        panels.append(rrb.Horizontal(rrb.Spatial2DView(origin=join("density/current"), name="density"),
                                     rrb.Spatial2DView(origin=join("density/target"), name="target")))
    panels.append(rrb.TimeSeriesView(origin=join("reward"), name="reward terms"))
    if training:
        panels.append(rrb.TimeSeriesView(origin="/train", name="training"))
    return rrb.Blueprint(
        # the view's origin is the arena's parent, so the arena's own (y-up) transform applies
        rrb.Horizontal(rrb.Spatial2DView(origin=base, contents=join("arena/**"), name="arena"), rrb.Vertical(*panels),
                       column_shares=[3, 2]),
        collapse_panels=True,
    )


def new_stream(path: str | Path | None = None, application_id: str = "magman", root: str = "",
               url: str | None = None, env: Any = None, training: bool = False) -> rr.RecordingStream:
    """A recording stream saving to ``path`` (an .rrd file) or streaming to a viewer at ``url``, with the
    default blueprint for ``env``."""
    import rerun as rr

    stream = rr.RecordingStream(application_id)
    layout = blueprint(root, env, training)
    if path is not None:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        stream.save(str(path), default_blueprint=layout)
    else:
        stream.connect_grpc(url or "rerun+http://127.0.0.1:9876/proxy", default_blueprint=layout)
    return stream


class EpisodeRecorder:
    """Logs the steps of one env into a Rerun stream, cheaply: :meth:`record` only buffers arrays, and
    :meth:`flush` (called at the end of an episode, or every step for a live viewer) sends each entity's whole
    series in one columnar message. ``frame`` counts logged steps across episodes. Images (density, coil
    heat map) are sent every ``density_every`` steps."""

    def __init__(self, env: Any, stream: rr.RecordingStream, root: str = "", timeline: str = "step",
                 density_every: int = 10) -> None:
        self.env = env
        self.stream = stream
        self.root = root
        self.timeline = timeline
        self.density_every = density_every
        self.frame = 0
        self._clear()

    def path(self, name: str) -> str:
        return f"{self.root}/{name}" if self.root else name

    def _clear(self) -> None:
        self._steps: list[int] = []
        self._times: list[float] = []
        self._extra: dict[str, list[int]] = {}
        self._series: dict[str, list[Any]] = {}

    def _add(self, name: str, value: Any) -> None:
        self._series.setdefault(name, []).append(value)

    def _scene(self) -> Scene:
        scene = self.env.unwrapped.scene
        if scene is None:
            raise RuntimeError("reset the env before recording it")
        return scene

    def begin(self) -> None:
        """The static scene of the episode just reset: walls, coils, the target density."""
        import rerun as rr

        sc = self._scene()
        w, h = sc.width, sc.height
        s = self.stream
        s.log(self.path("arena/walls"), rr.LineStrips2D([[[0, 0], [w, 0], [w, h], [0, h], [0, 0]]],
                                                        colors=[WALL], radii=[WALL_WIDTH]), static=True)
        m = len(sc.coil_positions)
        # static data win over temporal ones in Rerun: in coils mode the colours are logged per step
        idle = None if sc.coils_mode else np.tile([COIL_IDLE], (m, 1)).astype(np.uint8)
        s.log(self.path("arena/coils"), rr.Boxes2D(centers=sc.coil_positions,
                                                   half_sizes=np.full((m, 2), COIL_HALF_SIZE), colors=idle),
              static=True)
        # Rerun draws 2-D space y-down; this transform (y -> h - y) shows the arena y-up while the data stay in
        # metres. It applies because the arena view's origin is this entity's parent (see :func:`blueprint`).
        s.log(self.path("arena"), rr.Transform3D(translation=[0.0, h, 0.0], scale=[1.0, -1.0, 1.0]), static=True)
        self._coil_grid = self._grid_shape(sc.coil_positions)
        self._is_ball = sc.is_ball
        balls = [o for o in sc.bodies if isinstance(o, Ball)]
        self._ball_radii = np.array([b.radius for b in balls])
        self._ball_colours = np.array([body_colour(b) for b in balls], dtype=np.uint8)
        self._polygons = [o for o in sc.bodies if isinstance(o, Polygon)]
        self._density_target = self._target_image(sc)
        if self._density_target is not None:
            s.log(self.path("density/target"), rr.Image(self._density_target[1]), static=True)

    @staticmethod
    def _grid_shape(coils: np.ndarray) -> tuple[int, int] | None:
        xs, ys = np.unique(coils[:, 0]), np.unique(coils[:, 1])
        return (len(ys), len(xs)) if len(xs) * len(ys) == len(coils) else None

    def record(self, info: dict[str, Any], reward: float, extra_times: dict[str, int] | None = None) -> None:
        """Buffer one step: call right after ``env.step`` with its ``info`` and reward (the bodies, forces,
        goals and currents come from the step's scene, the reward terms from ``info``)."""
        sc = self._scene()
        self._steps.append(self.frame)
        self._times.append(float(sc.time))
        for name, value in (extra_times or {}).items():
            self._extra.setdefault(name, []).append(int(value))
        self.frame += 1
        pos = sc.positions
        if self._is_ball.any():
            self._add("arena/balls", pos[self._is_ball])
        if self._polygons:
            self._add("arena/polygons", [np.vstack([v, v[:1]]) for v in sc.outlines()])
            self._add("arena/polygon_balls", np.concatenate(sc.carried_balls()))
        self._add("arena/forces/exerted", (pos, ARROW_SCALE * sc.exerted_forces))
        if sc.coil_currents is not None:
            self._add("coils", sc.coil_currents)
        if sc.requested_forces is not None:
            self._add("arena/forces/requested", (pos, ARROW_SCALE * sc.requested_forces))
        if sc.goals is not None:
            self._add("arena/goals", sc.goals)
        if sc.desired_forces is not None:
            self._add("arena/forces/desired", (pos, ARROW_SCALE * sc.desired_forces))
        if self._density_target is not None and (self.frame - 1) % self.density_every == 0:
            self._add("density", (self.frame - 1, float(info["time"]), pos.copy()))
        self._add("reward/total", float(reward))
        for name, value in info["reward_terms"].items():
            self._add(f"reward/{name}", float(value))

    def flush(self) -> None:
        """Send everything buffered since the last flush."""
        import rerun as rr

        if not self._steps:
            return
        s = self.stream
        idx = [rr.TimeColumn(self.timeline, sequence=self._steps), rr.TimeColumn("sim_time", duration=self._times)]
        idx += [rr.TimeColumn(name, sequence=v) for name, v in self._extra.items()]

        def send(name: str, columns: Any) -> None:
            s.send_columns(self.path(name), indexes=idx, columns=columns)

        for name, values in self._series.items():
            if name.startswith("reward/"):
                send(name, rr.Scalars.columns(scalars=values))
            elif name in ("arena/balls", "arena/polygon_balls", "arena/goals"):
                lengths = [len(v) for v in values]
                flat = np.concatenate(values)
                if name == "arena/balls":
                    cols = rr.Points2D.columns(positions=flat, radii=np.tile(self._ball_radii, len(values)),
                                               colors=np.tile(self._ball_colours, (len(values), 1)))
                elif name == "arena/goals":
                    cols = rr.Points2D.columns(positions=flat, radii=np.full(len(flat), GOAL_RADIUS),
                                               colors=np.tile([[*GOAL, 140]], (len(flat), 1)).astype(np.uint8))
                else:
                    radii = np.concatenate([[b.radius for b in o.ball_specs] for o in self._polygons])
                    cols = rr.Points2D.columns(positions=flat, radii=np.tile(radii, len(values)),
                                               colors=np.tile(np.array(STEEL, np.uint8), (len(flat), 1)))
                send(name, cols.partition(lengths))
            elif name.startswith("arena/forces/"):
                colour = FORCE_COLOURS[name.rsplit("/", 1)[1]]
                origins = np.concatenate([o for o, _ in values])
                vectors = np.concatenate([v for _, v in values])
                cols = rr.Arrows2D.columns(vectors=vectors, origins=origins,
                                           colors=np.tile(np.array(colour, np.uint8), (len(origins), 1)))
                send(name, cols.partition([len(o) for o, _ in values]))
            elif name == "arena/polygons":
                for k in range(len(self._polygons)):
                    send(f"arena/polygons/{k}", rr.LineStrips2D.columns(strips=[v[k] for v in values]))
            elif name == "coils":
                self._send_coils(values, send)
            elif name == "density":
                self._send_density(values)
        s.flush()
        self._clear()

    def _send_coils(self, values: list[np.ndarray], send: Any) -> None:
        import rerun as rr

        sc = self._scene()
        high = float(sc.current_high.max())
        currents = np.array(values)
        colours = heat(currents, 0.0, high).reshape(-1, 3)
        m = currents.shape[1]
        send("arena/coils", rr.Boxes2D.columns(colors=colours).partition([m] * len(values)))
        if self._coil_grid is not None:
            coils = sc.coil_positions
            order = np.lexsort((coils[:, 0], coils[:, 1]))
            keep = [i for i, step in enumerate(self._steps) if step % self.density_every == 0]
            if keep:  # the heat map, like the density images, every density_every steps
                grids = currents[keep][:, order].reshape(len(keep), *self._coil_grid)[:, ::-1]  # y up
                self._send_images("coil_currents", [self._steps[i] for i in keep], [self._times[i] for i in keep],
                                  heat(grids, 0.0, high))

    def _target_image(self, sc: Scene) -> tuple[float, np.ndarray] | None:
        """(colour-scale top, image) of the scene's density target, or None; rows from y = height down."""
        if sc.density_target is None:
            return None
        n = DENSITY_PIXELS
        self._x = (np.arange(n) + 0.5) * sc.width / n
        self._y = (np.arange(n) + 0.5) * sc.height / n
        self._area = sc.width * sc.height
        target = sc.density_target.evaluate(self._x, self._y, sc.width, sc.height)
        top = 3.0 * float(target.max())  # the same colour scale for state and target
        return top, heat(target[::-1], 0.0, top)

    def density_image(self, positions: np.ndarray) -> np.ndarray:
        """(ny, nx) kernel density (1/m^2) of balls at ``positions`` (n, 2) m, the shaping reward's kernels
        (:meth:`rewards.kernels.GaussianSet.balls`), on the image grid; row 0 is the top (y = height)."""
        return GaussianSet.balls(positions, self._area).evaluate(self._x, self._y)[::-1]

    def _send_density(self, values: list[tuple[int, float, np.ndarray]]) -> None:
        """The kernel density of the state beside the target (shaping, mixing), same colour scale, the
        buffered frames sent as one column."""
        assert self._density_target is not None
        top = self._density_target[0]
        current = np.stack([self.density_image(p) for _, _, p in values])
        self._send_images("density/current", [v[0] for v in values], [v[1] for v in values],
                          heat(current, 0.0, top))

    def _send_images(self, name: str, steps: list[int], times: list[float], images: np.ndarray) -> None:
        """(T, H, W, 3) uint8 images as one columnar message."""
        import rerun as rr

        t, h, w, _ = images.shape
        fmt = rr.components.ImageFormat(width=w, height=h, color_model="RGB", channel_datatype="U8")
        self.stream.send_columns(self.path(name),
                                 indexes=[rr.TimeColumn(self.timeline, sequence=steps),
                                          rr.TimeColumn("sim_time", duration=times)],
                                 columns=rr.Image.columns(buffer=[im.tobytes() for im in images], format=[fmt] * t))


def record_episode(env: Any, policy: Any, path: str | Path, seed: int = 0, root: str = "",
                   options: dict[str, Any] | None = None) -> list[float]:
    """Run one episode of ``policy(obs) -> action`` (or random actions for None) from ``reset(seed=seed,
    options=options)`` and save it to ``path``. Returns the rewards."""
    obs, _ = env.reset(seed=seed, options=options)
    stream = new_stream(path, root=root, env=env)  # after the reset: the blueprint reads the scene
    recorder = EpisodeRecorder(env, stream, root)
    if hasattr(policy, "reset"):
        policy.reset(env)
    recorder.begin()
    rewards = []
    while True:
        action = env.action_space.sample() if policy is None else policy(obs)
        obs, reward, terminated, truncated, info = env.step(action)
        recorder.record(info, reward)
        rewards.append(reward)
        if terminated or truncated:
            break
    recorder.flush()
    stream.disconnect()
    return rewards


def read_recording(path: str | Path) -> dict[str, list[dict[str, Any]]]:
    """Every row of every entity in an .rrd file: entity path -> rows (column name -> value), in step order."""
    import pyarrow as pa
    from rerun.chunk import RrdReader

    rows: dict[str, list[dict[str, Any]]] = {}
    for chunk in RrdReader(str(path)).store().stream():
        batch = chunk.to_record_batch()
        table = {}
        for field, column in zip(batch.schema, batch.columns, strict=True):
            if pa.types.is_timestamp(field.type) or pa.types.is_duration(field.type):
                column = column.cast(pa.int64())  # log_time, sim_time: nanoseconds
            table[field.name] = column.to_pylist()
        n = chunk.num_rows
        rows.setdefault(chunk.entity_path, []).extend({k: v[i] for k, v in table.items()} for i in range(n))
    for items in rows.values():
        key = next((k for k in ("step", "eval_step", "train_step") if any(k in r for r in items)), None)
        if key is not None:
            items.sort(key=lambda r: (r.get(key) is None, r.get(key) or 0))
    return rows
