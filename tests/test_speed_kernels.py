"""The fast paths of issue 30 that are not kernels: the engine's fused sub-step against its per-kernel
fallback, the direct pymunk calls' fallback, and the scene built when first read."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from conftest import make
from tolerance import assert_same

from magman_env.engines import rigid
from magman_env.physics import kernels

pytestmark = pytest.mark.skipif(not kernels._NUMBA, reason="numba is not installed")


def _track(env: object, steps: int, fallback: bool, options: dict[str, Any] | None = None,
           after_reset: Callable[[Any], None] | None = None) -> np.ndarray:
    """True positions and velocities of a seeded rollout (reset ``options``); ``fallback`` runs the engine
    without the fused sub-step (as with a pymunk whose internals _BatchIO does not know); ``after_reset`` is
    called with the engine the reset built."""
    env.reset(seed=3, options=options)
    if fallback:
        env.unwrapped.engine._io = None
    if after_reset is not None:
        after_reset(env.unwrapped.engine)
    rng = np.random.default_rng(4)
    low, high = env.action_space.low, env.action_space.high
    out = []
    for k in range(steps):
        if k % 5 == 0:
            action = rng.uniform(low, high).astype(np.float32)
        *_, info = env.step(action)
        out.append(np.concatenate([info["true_positions"].ravel(), info["true_velocities"].ravel()]))
    return np.array(out)


@pytest.mark.parametrize("kwargs", [
    {"simulation_mode": "coils", "objects": ["ball15", "ball20", "ball10"]},
    {"simulation_mode": "coils", "objects": ["ball15", "triangle"]},
    {"simulation_mode": "forces", "n_objects": 3},
])
def test_fused_substep_matches_the_per_kernel_loop(kwargs: dict[str, object]) -> None:
    with kernels.backend("numba"):
        env = make(**kwargs)
        fused = _track(env, 30, fallback=False)
        assert env.unwrapped.engine._io is not None
        loop = _track(env, 30, fallback=True)
    assert np.abs(fused[-1] - fused[0]).max() > 1e-3  # the bodies moved
    np.testing.assert_allclose(fused, loop, rtol=0.0, atol=1e-12 * np.abs(loop).max())


class _CountedKernels:
    """The compiled kernels' module as an engine's ``_kernels``, counting the calls of the one-call sub-steps
    (``substeps``, and ``engine_step``, which calls it within a whole control step) and saying whether
    one is running (so a pymunk callback can tell it was called from within them)."""

    def __init__(self, module: Any) -> None:
        self._module, self.calls, self.inside, self.names = module, 0, False, set()

    def __getattr__(self, name: str) -> Any:
        return getattr(self._module, name)

    def _counted(self, kernel: Callable[..., Any], args: tuple[Any, ...]) -> Any:
        self.calls += 1
        self.names.add(kernel.__name__)
        self.inside = True
        try:
            return kernel(*args)
        finally:
            self.inside = False

    def substeps(self, *args: Any) -> None:
        self._counted(self._module.substeps, args)

    def engine_step(self, *args: Any) -> int:
        return self._counted(self._module.engine_step, args)


def _use(counted: _CountedKernels, python_loop: bool) -> Callable[[Any], None]:
    """An ``after_reset`` for :func:`_track`: the engine's kernels counted and, with ``python_loop``, its fused
    sub-steps driven from Python (one compiled call and ``_BatchIO.advance`` per sub-step, as when pymunk has
    bookkeeping to do) in place of one compiled call per control step."""
    def setup(engine: Any) -> None:
        engine._kernels = counted
        if python_loop:
            engine._io.plain = lambda: False

    return setup


# a ball driven into the triangle, the triangle towards the bottom wall: both pre_solve handlers fire
TOUCHING = {"starting_positions": np.array([[0.05, 0.1], [0.1, 0.04]]),
            "starting_velocities": np.array([[0.4, 0.0], [0.0, -0.1]])}


@pytest.mark.parametrize(("kwargs", "options"), [
    ({"simulation_mode": "coils", "objects": ["ball15", "ball20", "ball10"]}, None),
    ({"simulation_mode": "coils", "objects": ["ball15", "triangle"]}, TOUCHING),  # pymunk calls our pre_solve
    ({"simulation_mode": "forces", "n_objects": 3}, None),
])
def test_one_call_sub_steps_match_the_python_loop(kwargs: dict[str, object], options: dict[str, Any] | None,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """compiled.substeps (pymunk's C functions called from compiled code) gives the per-sub-step loop's
    trajectory (to rounding, tests/tolerance.py; bit for bit on the machine it was written on): every control
    step after the first (whose Space.step checks the new bodies) is one call, and the polygons' pre_solve
    callbacks (here the Python ones) run from within it."""
    monkeypatch.setattr(rigid, "C_PRE_SOLVE", False)
    steps = 60
    fired = {"one call": 0, "python": 0}
    counted = _CountedKernels(kernels.kernels())

    def counting(handler: Callable[[Any, Any, Any], None]) -> Callable[[Any, Any, Any], None]:
        def counted_handler(arbiter: Any, space: Any, data: Any) -> None:
            fired["one call" if counted.inside else "python"] += 1
            handler(arbiter, space, data)

        return counted_handler

    for name in ("_higher_restitution", "_polygon_against_wall"):  # the handlers an engine's space gets
        monkeypatch.setattr(rigid, name, counting(getattr(rigid, name)))
    with kernels.backend("numba"):
        env = make(**kwargs)
        one_call = _track(env, steps, fallback=False, options=options, after_reset=_use(counted, False))
        assert counted.calls == steps - 1
        assert counted.names == {"engine_step"}  # the whole control step in one call
        from_one_call = dict(fired)
        loop = _track(env, steps, fallback=False, options=options, after_reset=_use(counted, True))
        assert counted.calls == steps - 1  # none in the Python loop
    assert np.abs(one_call[-1] - one_call[0]).max() > 1e-3
    assert_same(one_call, loop, "one call against the loop")  # bit-equal here; the same code inlined elsewhere
    in_one_call = sum(from_one_call.values())
    assert sum(fired.values()) - in_one_call == in_one_call  # the same contacts in the Python loop
    if "triangle" in kwargs.get("objects", ()):
        assert from_one_call["one call"] >= 5  # called back from within compiled.substeps
    else:
        assert in_one_call == 0


@pytest.mark.parametrize(("kwargs", "options"), [
    ({"simulation_mode": "coils", "objects": ["ball15", "ball20", "ball10"]}, None),
    ({"simulation_mode": "coils", "objects": ["ball15", "triangle"]}, TOUCHING),  # contacts through pre_solve
    ({"simulation_mode": "forces", "n_objects": 3},  # two balls towards each other, one towards a wall
     {"starting_positions": np.array([[0.05, 0.1], [0.08, 0.1], [0.03, 0.04]]),
      "starting_velocities": np.array([[0.4, 0.0], [-0.4, 0.0], [0.0, -0.4]])}),
])
def test_in_place_exchange_with_pymunk_matches_its_batched_getter_and_setter(
        kwargs: dict[str, object], options: dict[str, Any] | None, monkeypatch: pytest.MonkeyPatch) -> None:
    """The one-call step reads and writes pymunk's bodies in place (compiled.read_bodies / write_bodies at the
    offsets rigid.body_offsets finds): the trajectory of pymunk's batched getter and setter, bit for bit (the
    same doubles move; no arithmetic differs), through contacts with balls, polygons and walls."""
    offsets = rigid.body_offsets()
    assert offsets is not None and len(set(offsets.tolist())) == 4 and not (offsets % 8).any()
    tracks = {}
    with kernels.backend("numba"):
        env = make(**kwargs)
        seen: list[bool] = []
        for direct in (True, False):
            monkeypatch.setattr(rigid, "DIRECT_BODY_ACCESS", direct)
            tracks[direct] = _track(env, 60, fallback=False, options=options,
                                    after_reset=lambda engine: seen.append(engine._direct))
        assert seen == [True, False]
    assert np.abs(tracks[True][-1] - tracks[True][0]).max() > 1e-3
    np.testing.assert_array_equal(tracks[True], tracks[False])


def test_in_place_exchange_needs_a_space_that_never_sleeps_and_the_getters_values() -> None:
    """rigid.direct_access refuses a space whose bodies may sleep (there setting a velocity also wakes bodies)
    and offsets whose doubles are not what pymunk's getter reads; the engine then keeps the getter and setter."""
    with kernels.backend("numba"):
        env = make(simulation_mode="coils", n_objects=3)
        env.reset(seed=1)
        for _ in range(5):  # moving: no field reads the same as another
            env.step(env.action_space.high)
        engine = env.unwrapped.engine
        assert engine._direct
        io = engine._io
        io.read()
        args = (engine._ptrs, engine._offsets, io.state, engine._rows, engine._stride, engine._k_cols)
        assert rigid.direct_access(engine.space, *args)
        assert not rigid.direct_access(engine.space, engine._ptrs, engine._offsets[[0, 2, 1, 3]], *args[2:])
        engine.space.sleep_time_threshold = 0.5
        assert not rigid.direct_access(engine.space, *args)


def test_compiled_pre_solve_matches_the_python_callbacks(monkeypatch: pytest.MonkeyPatch) -> None:
    """The compiled pre-solve callbacks (callbacks.restitution_pre_solve) give the Python callbacks' trajectory
    (to rounding, tests/tolerance.py), with a ball and a triangle bouncing into each other and the triangle into
    a wall; pymunk calls no Python handler while they are installed (both handlers fire without them); each one's
    restitution moves the bodies; a world of balls alone keeps the Python ones (they never fire there)."""
    names = {"_higher_restitution": (rigid.BALL_TYPE, rigid.POLYGON_TYPE),
             "_polygon_against_wall": (rigid.POLYGON_TYPE, rigid.WALL_TYPE)}
    calls = dict.fromkeys(names, 0)

    def counting(name: str, handler: Callable[[Any, Any, Any], None]) -> Callable[[Any, Any, Any], None]:
        def counted_handler(arbiter: Any, space: Any, data: Any) -> None:
            calls[name] += 1
            handler(arbiter, space, data)

        return counted_handler

    for name in names:
        monkeypatch.setattr(rigid, name, counting(name, getattr(rigid, name)))
    with kernels.backend("numba"):
        env = make(simulation_mode="coils", objects=["ball15", "triangle"])
        compiled = _track(env, 80, fallback=False, options=TOUCHING)
        assert env.unwrapped.engine._c_pre_solve == rigid.PRE_SOLVE_RESTITUTION
        assert sum(calls.values()) == 0
        monkeypatch.setattr(rigid, "C_PRE_SOLVE", False)
        python = _track(env, 80, fallback=False, options=TOUCHING)
        assert env.unwrapped.engine._c_pre_solve is None and min(calls.values()) >= 3  # both pairs touched
        assert make(simulation_mode="coils", n_objects=2).unwrapped.engine._c_pre_solve is None
    assert np.abs(compiled[-1] - compiled[0]).max() > 1e-3
    assert_same(compiled, python, "compiled against Python callbacks")  # bit-equal on this machine
    # each compiled callback's value reaches the contacts: changing either one moves the bodies elsewhere
    monkeypatch.setattr(rigid, "C_PRE_SOLVE", True)
    for pair in names.values():
        changed = {**rigid.PRE_SOLVE_RESTITUTION, pair: 0.45}
        monkeypatch.setattr(rigid, "PRE_SOLVE_RESTITUTION", changed)
        with kernels.backend("numba"):
            other = _track(env, 80, fallback=False, options=TOUCHING)
        assert env.unwrapped.engine._c_pre_solve == changed
        assert np.abs(other - compiled).max() > 1e-5, pair
    monkeypatch.undo()


def test_compiled_pre_solve_falls_back_where_pymunk_differs(monkeypatch: pytest.MonkeyPatch) -> None:
    """Where the check cannot install the callback (another pymunk's internals), where it installs one whose
    value pymunk does not read back (another arbiter layout), or on another pymunk release, the engine keeps
    the Python callbacks."""
    def missing(*args: object) -> None:
        raise AttributeError("no such pymunk internal")

    def reads_back_wrong(space: Any, pair: tuple[int, int], restitution: float) -> None:
        pass  # the Python callback stays: pymunk reads back _higher_restitution's value, not the probe's

    for patch in ({"_set_c_pre_solve": missing}, {"_set_c_pre_solve": reads_back_wrong},
                  {"C_PRE_SOLVE_PYMUNK": "6."}):
        with monkeypatch.context() as m:
            for name, value in patch.items():
                m.setattr(rigid, name, value)
            rigid._c_pre_solve_works.cache_clear()
            try:
                assert not rigid._c_pre_solve_works()
                with kernels.backend("numba"):
                    env = make(simulation_mode="coils", objects=["ball15", "triangle"])
                    env.reset(seed=0)
                    assert env.unwrapped.engine._c_pre_solve is None
            finally:
                rigid._c_pre_solve_works.cache_clear()
    assert rigid._c_pre_solve_works()


def test_a_handler_that_changes_the_space_is_refused() -> None:
    """A collision handler that leaves something for Space.step's bookkeeping (here a post-step callback)
    during the one-call sub-steps raises instead of being silently skipped."""
    with kernels.backend("numba"):
        env = make(simulation_mode="forces", n_objects=1)
        radius = float(env.unwrapped.world.radius[0])
        # 1 cm from the left wall at 0.4 m/s: it touches the wall in the second control step (the first goes
        # through Space.step, which would run the callback)
        env.reset(seed=0, options={"starting_positions": np.array([[radius + 0.01, 0.1]]),
                                   "starting_velocities": np.array([[-0.4, 0.0]])})
        calls = []

        def changes_the_space(arbiter: Any, space: Any, data: Any) -> None:
            calls.append(len(calls))
            space.add_post_step_callback(lambda s: None, "later")

        env.unwrapped.engine.space.on_collision(rigid.BALL_TYPE, rigid.WALL_TYPE, pre_solve=changes_the_space)
        idle = np.zeros(env.action_space.shape, dtype=np.float32)
        with pytest.raises(RuntimeError, match="a collision handler changed the space during a step"):
            for _ in range(5):
                env.step(idle)
        assert calls and not env.unwrapped.engine.space._locked


def test_engine_without_pymunk_internals_uses_pymunk_batch(monkeypatch: pytest.MonkeyPatch) -> None:
    """Where pymunk lacks what _BatchIO reads (another pymunk version) the engine falls back, same results."""
    from magman_env.engines import rigid

    def missing(*args: object, **kwargs: object) -> None:
        raise AttributeError("no such pymunk internal")

    with kernels.backend("numba"):
        env = make(simulation_mode="coils", n_objects=2)
        want = _track(env, 10, fallback=False)
        monkeypatch.setattr(rigid._BatchIO, "__init__", missing)
        got = _track(env, 10, fallback=False)
        assert env.unwrapped.engine._io is None
    np.testing.assert_allclose(got, want, rtol=0.0, atol=1e-12 * np.abs(want).max())


def test_scene_is_built_when_first_read_and_is_that_steps() -> None:
    env = make(simulation_mode="coils", n_objects=3).unwrapped
    assert env.scene is None  # before the first reset
    env.reset(seed=0)
    calls = []
    build = env._make_scene

    def counted() -> object:
        calls.append(env._steps)
        return build()

    env._make_scene = counted
    for _ in range(3):
        env.step(env.action_space.sample())
    assert calls == []  # nobody read it: never built
    scene = env.scene
    assert scene is env.scene and calls == [3]  # built once, at the first read, for the latest step
    assert scene.step == 3
    np.testing.assert_array_equal(scene.positions, env.engine.positions)
    env.step(env.action_space.sample())
    assert env.scene is not scene and env.scene.step == 4 and calls == [3, 4]


@pytest.mark.parametrize("mode", ["coils", "forces"])
def test_compiled_saturation_matches_numpy(mode: str) -> None:
    """validate_action on the compiled path (saturate) gives the numpy path's array and its errors."""
    envs = []
    for name in ("numba", "numpy"):
        with kernels.backend(name):
            envs.append(make(simulation_mode=mode, n_objects=3).unwrapped)
    fast, slow = envs
    assert fast._saturate is not None and slow._saturate is None
    low, high = slow.action_space.low, slow.action_space.high
    rng = np.random.default_rng(0)
    span = high - low
    for action in (rng.uniform(low - span, high + span).astype(np.float32), rng.uniform(low - span, high + span),
                   np.zeros(low.shape, dtype=np.int64), np.ones(low.shape, dtype=bool), list(high * 2.0), -0.0 * low):
        got, want = fast.validate_action(action), slow.validate_action(action)
        assert got.dtype == want.dtype == np.float64
        np.testing.assert_array_equal(got, want)
        assert np.array_equal(np.signbit(got), np.signbit(want))
    assert (got is not action) and fast.validate_action(high)[0] == high[0]
    for bad in (np.full(low.shape, np.nan), np.where(np.arange(low.size) == 1, np.inf, 0.0), np.zeros(low.size + 1),
                np.zeros(low.shape, dtype=complex), np.zeros(low.shape, dtype=object)):
        with pytest.raises(ValueError) as fast_error:
            fast.validate_action(bad)
        with pytest.raises(ValueError) as slow_error:
            slow.validate_action(bad)
        assert str(fast_error.value) == str(slow_error.value)


def test_substep_count_matches_the_numpy_path() -> None:
    """compiled.substep_count (the single engine's and the batch's count) gives RigidEngine.substeps_for's
    numpy arithmetic: the nominal count, raised by the travel bound (at its edge too), capped at max_substeps."""
    engines = []
    for name in ("numba", "numpy"):
        with kernels.backend(name):
            env = make(simulation_mode="coils", n_objects=3)
            env.reset(seed=0)
            engines.append(env.unwrapped.engine)
    fast, slow = engines
    assert fast._kernels is not None and slow._kernels is None
    rng = np.random.default_rng(1)
    counts = set()
    for duration in (0.02, 0.013):
        base = max(1, round(duration / fast.dt))
        edge = fast.max_travel * base / duration  # m/s at which a body travels max_travel in a nominal sub-step
        for speed in (0.0, 0.01, 0.3, edge, np.nextafter(edge, np.inf), 1.5 * edge, 3.0, 1e3):
            v = rng.uniform(-0.5, 0.5, size=(3, 2)) * speed
            v[0] = (speed, 0.0)
            force = np.zeros((3, 2)) if speed == edge else rng.uniform(-1e-3, 1e-3, size=(3, 2))
            fast.velocities, slow.velocities = v, v.copy()
            got, want = fast.substeps_for(duration, force), slow.substeps_for(duration, force)
            assert got == want, (duration, speed)
            counts.add((duration, got))
    assert {(0.02, 16), (0.02, 32), (0.02, fast.max_substeps), (0.013, 10), (0.013, 20)} <= counts


def test_engine_cost_benchmark_replays_the_same_step() -> None:
    """benchmarks/engine_cost.py times one captured ``engine_step`` call again and again: each replay (pymunk's
    bodies put back first) does the same work, the same sub-steps to the same end state."""
    from benchmarks import engine_cost
    from magman_env.physics import compiled

    env, engine, call = engine_cost.capture({"simulation_mode": "coils", "n_objects": 3})
    put_back = engine_cost.pose_keeper(engine)
    vec = call[engine_cost._PARAMS.index("vec")]
    ends, counts = [], []
    for _ in range(2):
        put_back()
        counts.append(compiled.engine_step(*call))
        ends.append(vec.copy())
    env.close()
    assert counts[0] == counts[1] == engine.last_substeps > 1
    np.testing.assert_array_equal(ends[0], ends[1])
