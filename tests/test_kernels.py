"""The compiled kernels (magman_env.physics.kernels, issue 30) against the pure-numpy path they replace."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from conftest import make
from tolerance import RTOL_64

from magman_env.actuation import Drive
from magman_env.physics import coil_model, kernels
from magman_env.physics.constants import BALL_SPECS

pytestmark = pytest.mark.skipif(not kernels._NUMBA, reason="numba is not installed")
#: the tests' tolerance for two code paths (tests/tolerance.py). Was 1e-12, which failed on an AVX-512 CPU
#: (2026-12-24): numpy's X86_V4 ``exp`` kernels round differently from numba's libm, and the advance kernel's
#: exponential update amplifies that to 4e-12 of scale on one call (1.4e-13 with NPY_DISABLE_CPU_FEATURES="X86_V4")
RTOL = RTOL_64


def random_setup(rng: np.random.Generator, n: int = 20, m: int = 64) -> tuple[np.ndarray, ...]:
    """Balls anywhere over the arena (some right over a coil), coils on a jittered grid, a third switched off."""
    coils = np.array([[0.0125 + 0.025 * (k % 8), 0.0125 + 0.025 * (k // 8)] for k in range(m)])
    coils += rng.normal(0.0, 1e-3, coils.shape)
    balls = rng.uniform(0.0, 0.2, (n, 2))
    balls[:3] = coils[:3]  # over a coil's centre: the planar force vanishes, grad |B| turns round
    currents = rng.uniform(0.0, 0.44, m) * (rng.random(m) > 0.3)
    specs = [BALL_SPECS[k] for k in rng.choice([10, 15, 20, 30], n)]
    c = np.array([s.c for s in specs])
    d = np.array([s.d for s in specs])
    return balls, coils, currents, c, d


def assert_close(got: np.ndarray, want: np.ndarray) -> None:
    """Equal to RTOL of the array's scale (elements that cancel to ~0 are judged against the scale)."""
    np.testing.assert_allclose(got, want, rtol=0.0, atol=RTOL * float(np.abs(want).max()))


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("with_field", [True, False])
def test_coil_drive_kernel_matches_numpy(seed: int, with_field: bool) -> None:
    balls, coils, currents, c, d = random_setup(np.random.default_rng(seed))
    gain = coil_model.field_gain(currents)
    with kernels.backend("numpy"):
        want = coil_model.coil_drive(balls, coils, gain, c, d, with_field)
    with kernels.backend("numba"):
        got = coil_model.coil_drive(balls, coils, gain, c, d, with_field)
    for g, w in zip(got, want, strict=True):
        if w is None:
            assert g is None
        else:
            assert_close(g, w)


@pytest.mark.parametrize("seed", range(3))
def test_coil_interaction_kernel_matches_numpy(seed: int) -> None:
    balls, coils, currents, c, d = random_setup(np.random.default_rng(seed), n=7, m=16)
    with kernels.backend("numpy"):
        want = coil_model.coil_interaction(balls, coils, currents, c, d)
    with kernels.backend("numba"):
        got = coil_model.coil_interaction(balls, coils, currents, c, d)
    for name in ("force", "force_z", "field", "jacobian"):
        assert_close(getattr(got, name), getattr(want, name))


def test_field_gain_kernel_matches_numpy() -> None:
    currents = np.concatenate([np.linspace(-0.44, 0.44, 101), [0.0, -0.0]])
    out = np.empty_like(currents)
    kernels.kernels().field_gain(currents, out)
    assert_close(out, coil_model.field_gain(currents))


def _advance_inputs(rng: np.random.Generator, n: int) -> tuple[np.ndarray, ...]:
    """Velocities (a quarter at rest), forces (a quarter below the rolling threshold, some opposing v so the
    body turns back within the sub-step), grad |B| now and one sub-step earlier (some with opposite sign)."""
    v = rng.normal(0.0, 0.05, (n, 2)) * (rng.random((n, 1)) > 0.25)
    force = rng.normal(0.0, 0.05, (n, 2))
    force[::4] *= 1e-6
    force[1::4] = -60.0 * v[1::4]
    grad = rng.normal(0.0, 2.0, (n, 2))
    g_prev = grad + rng.normal(0.0, 2.0, (n, 2))
    return v, force, grad, g_prev


@pytest.mark.parametrize("objects", [["ball15"] * 16, ["ball10", "ball30"] * 4 + ["triangle", "triangle"]])
@pytest.mark.parametrize(("use_prev", "ratio"), [(True, 1.0), (True, 0.4), (False, 1.0)])
def test_advance_kernel_matches_numpy(objects: list[str], use_prev: bool, ratio: float) -> None:
    with kernels.backend("numba"):
        env = make(simulation_mode="coils", objects=objects).unwrapped
        env.reset(seed=0)
    engine = env.engine
    n = env.world.n
    rng = np.random.default_rng(len(objects) + use_prev)
    for _ in range(5):
        v, force, grad, g_prev = _advance_inputs(rng, n)
        w = rng.normal(0.0, 1.0, n) * ~env.world.is_ball
        torque = rng.normal(0.0, 1e-4, n) * ~env.world.is_ball
        normal = env.world.gravity_mass * 9.81 + rng.uniform(0.0, 1.0, n)
        dt = rng.choice([0.005, 0.02, 1e-4])
        want = engine._advance(v, w, Drive(force, torque, normal, grad), dt, g_prev if use_prev else None, ratio)
        got = [np.zeros((n, 2)), np.zeros(n), np.zeros((n, 2)), np.zeros(n)]
        kernels.kernels().advance(v, w, force, torque, normal, grad, g_prev, use_prev, ratio, dt, engine._body, True,
                                  *got)
        for g, wa in zip(got, want, strict=True):
            assert_close(g, wa)


def test_substep_error_kernel_matches_numpy() -> None:
    from magman_env.engines.rigid import _substep_error

    rng = np.random.default_rng(7)
    for n in (1, 5, 20):
        a0, am, a1 = (rng.normal(0.0, 3.0, (n, 2)) for _ in range(3))
        al0, alm, al1 = (rng.normal(0.0, 30.0, n) for _ in range(3))
        radius = rng.uniform(0.005, 0.04, n)
        want = _substep_error(a0, am, a1, al0, alm, al1, radius)
        assert kernels.kernels().substep_error(a0, am, a1, al0, alm, al1, radius) == pytest.approx(want, rel=RTOL)
        assert want > 0.0


@pytest.mark.parametrize(("kwargs", "steps"), [
    ({"simulation_mode": "coils", "objects": ["ball15"]}, 60),
    ({"simulation_mode": "coils", "objects": ["ball15"], "substep_tolerance": None}, 60),
    ({"simulation_mode": "coils", "objects": ["ball15"] * 3 + ["triangle"], "substep_tolerance": 1e-8}, 20),
    ({"simulation_mode": "coils", "objects": ["ball10", "ball20", "ball30"]}, 30),
    ({"simulation_mode": "coils", "objects": ["triangle"]}, 30),
    ({"simulation_mode": "forces", "n_objects": 3}, 30),
])
def test_rollout_on_compiled_kernels_matches_numpy(kwargs: dict[str, object], steps: int) -> None:
    """A whole rollout through gym.make: positions and velocities agree to RTOL of their scale (no contacts,
    which would amplify rounding chaotically)."""
    results = []
    for name in ("numba", "numpy"):
        with kernels.backend(name):
            env = make(**kwargs)
            _, info = env.reset(seed=4)
            assert (env.unwrapped.engine._kernels is not None) == (name == "numba")
            assert (env.unwrapped.engine._io is not None) == (name == "numba")  # the fused sub-step
            rng = np.random.default_rng(1)
            low, high = env.action_space.low, env.action_space.high
            track = []
            for k in range(steps):
                if k % 10 == 0:
                    action = rng.uniform(low, high).astype(np.float32) * 0.5
                *_, info = env.step(action)
                track.append(np.concatenate([info["true_positions"].ravel(), info["true_velocities"].ravel()]))
            results.append(np.array(track))
    assert np.abs(results[1][-1] - results[1][0]).max() > 1e-3  # the bodies did move
    # 1e-11 of the arena: the error control's sub-step lengths are smooth functions of its estimate, so the
    # paths' last-bit differences also shift sub-steps by ~1e-16 of their length (measured: up to 3e-13 m)
    np.testing.assert_allclose(results[0], results[1], rtol=0.0, atol=1e-11 * 0.2)


def test_compact_gains_lists_the_powered_coils_in_order() -> None:
    _, coils, currents, _, _ = random_setup(np.random.default_rng(3))
    m = len(coils)
    gain, coils_t, active = np.empty(m), np.full((2, m), np.nan), np.full(m, np.nan)
    count = kernels.kernels().compact_gains(currents, coils, gain, coils_t, active)
    want = coil_model.field_gain(currents)
    on = want != 0.0
    assert 0 < count == on.sum() < m
    assert_close(gain, want)
    np.testing.assert_array_equal(coils_t[:, :count], coils[on].T)
    assert_close(active[:count], want[on])


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("with_field", [True, False])
def test_coil_drive_on_powered_coils_matches_numpy(seed: int, with_field: bool) -> None:
    """The compiled drive over the compacted powered coils equals the numpy drive over all of them."""
    balls, coils, currents, c, d = random_setup(np.random.default_rng(seed))
    m, n = len(coils), len(balls)
    gain, coils_t, active = np.empty(m), np.zeros((2, m)), np.zeros(m)
    k = kernels.kernels()
    count = k.compact_gains(currents, coils, gain, coils_t, active)
    weight = np.random.default_rng(seed).uniform(0.01, 0.1, n)
    force, fz, normal, grad = np.zeros((n, 2)), np.zeros(n), np.zeros(n), np.zeros((n, 2))
    k.coil_drive(balls, coils_t, active, count, c, d, weight, with_field, force, fz, normal, grad)
    with kernels.backend("numpy"):
        want_force, want_fz, want_grad = coil_model.coil_drive(balls, coils, gain, c, d, with_field)
    assert_close(force, want_force)
    assert_close(fz, want_fz)
    assert_close(normal, weight + np.abs(want_fz))
    if with_field:
        assert_close(grad, want_grad)
    else:
        assert not grad.any()  # untouched


def _actuations(objects: list[str], mode: str = "coils", seed: int = 0) -> tuple[object, object, object]:
    """The same episode's actuation on each path, and the numba env."""
    out = []
    for name in ("numba", "numpy"):
        with kernels.backend(name):
            env = make(simulation_mode=mode, objects=objects).unwrapped
            env.reset(seed=seed)
        out.append(env)
    return out[0].actuation, out[1].actuation, out[0]


@pytest.mark.parametrize("objects", [["ball15"] * 12, ["ball10", "ball30", "triangle", "ball20", "triangle"]])
@pytest.mark.parametrize("with_eddy", [True, False])
def test_coil_bodies_kernel_matches_numpy_drive(objects: list[str], with_eddy: bool) -> None:
    """CoilActuation.drive and magnetic_force on the compiled path (coil_bodies: magnetic balls of polygons,
    torque, normal force, grad |B|) against the numpy path, at random poses and currents."""
    fast, slow, env = _actuations(objects)
    assert fast.compiled and not slow.compiled
    fast.with_eddy = slow.with_eddy = with_eddy
    rng = np.random.default_rng(len(objects) + with_eddy)
    n = env.world.n
    for _ in range(4):
        currents = rng.uniform(0.0, 0.44, len(fast.coils)) * (rng.random(len(fast.coils)) > 0.5)
        fast.set_action(currents)
        slow.set_action(currents)
        pos = rng.uniform(0.02, 0.18, (n, 2))
        ang = rng.uniform(-np.pi, np.pi, n) * ~env.world.is_ball
        got, want = fast.drive(pos, ang), slow.drive(pos, ang)
        for name in ("force", "torque", "normal", "grad_b"):
            assert_close(getattr(got, name), getattr(want, name))
        assert got is fast.drive(pos, ang)  # the same buffers every call
        assert_close(fast.magnetic_force(pos, ang), slow.magnetic_force(pos, ang))
        for g, w in zip(fast.force_and_stiffness(pos, ang), slow.force_and_stiffness(pos, ang), strict=True):
            assert_close(g, w)
    if not env.world.all_balls:
        assert np.abs(want.torque).max() > 0.0
    assert (np.abs(want.grad_b[env.world.is_ball]).max() > 0.0) == with_eddy


def test_force_drive_kernel_matches_numpy() -> None:
    fast, slow, env = _actuations(["ball10", "triangle", "ball30", "ball15"], mode="forces")
    rng = np.random.default_rng(5)
    for _ in range(3):
        forces = rng.normal(0.0, 0.01, (env.world.n, 2))
        forces[0] = 0.0  # no force: no field gradient, the weight alone
        fast.set_action(forces)
        slow.set_action(forces)
        got, want = fast.drive(None, None), slow.drive(None, None)
        for name in ("force", "torque", "normal", "grad_b"):
            assert_close(getattr(got, name), getattr(want, name))
        assert np.abs(want.grad_b).max() > 0.0


@pytest.mark.parametrize("objects", [["ball15"] * 10, ["ball10", "triangle", "ball30", "triangle"]])
def test_substep_kernel_matches_numpy_substep(objects: list[str]) -> None:
    """One fused sub-step (gather from pymunk's record, midpoint, drive, end and mean velocities, motion
    record) against the numpy engine's arithmetic for the same state."""
    from magman_env.physics import compiled as k

    fast, slow, env = _actuations(objects)
    engine, world = env.engine, env.world
    n = world.n
    rng = np.random.default_rng(11)
    currents = rng.uniform(0.0, 0.44, len(fast.coils))
    fast.set_action(currents)
    slow.set_action(currents)
    dt = 0.005
    pos = engine.positions + rng.normal(0.0, 1e-3, (n, 2))
    ang = rng.uniform(-1.0, 1.0, n) * ~world.is_ball
    vel = rng.normal(0.0, 0.05, (n, 2))
    omega = rng.normal(0.0, 1.0, n) * ~world.is_ball
    v_end, w_end = rng.normal(0.0, 0.05, (n, 2)), rng.normal(0.0, 1.0, n) * ~world.is_ball
    v_avg, w_avg = rng.normal(0.0, 0.05, (n, 2)), rng.normal(0.0, 1.0, n) * ~world.is_ball
    g_prev = rng.normal(0.0, 2.0, (n, 2))
    # pymunk's record as the last sub-step left it
    stride, rows, cols = engine._stride, engine._rows, engine._k_cols
    rec = np.zeros(engine._n_rows * stride)
    table = rec.reshape(engine._n_rows, stride)
    table[rows, cols[0]:cols[0] + 2], table[rows, cols[1]] = pos, ang
    table[rows, cols[2]:cols[2] + 2], table[rows, cols[3]] = vel, omega
    vec, sca = np.zeros((k.VEC_ROWS, n, 2)), np.zeros((k.SCA_ROWS, n))
    vec[k.V_END], sca[k.S_WEND], vec[k.V_AVG], sca[k.S_WAVG], vec[k.V_GPREV] = v_end, w_end, v_avg, w_avg, g_prev
    motion = np.zeros_like(engine._motion)
    coils_t, gain, m_active, balls, owner, bodies, mvec, msca, drive = fast.kernel_inputs()
    k.substep(True, rec, stride, rows, cols, vec, sca, True, True, world.all_balls, True, dt, coils_t, gain,
              m_active, balls, owner, bodies, mvec, msca, drive.force, drive.torque, drive.normal, drive.grad_b,
              engine._body, motion, engine._k_vcol, engine._k_wcol)
    # numpy: the carried velocity, the midpoint's drive, RigidEngine._advance
    v = vel - v_avg + v_end
    w = w_end + (omega - w_avg)
    mid_ang = ang if world.all_balls else ang + 0.5 * dt * w
    want_drive = slow.drive(pos + 0.5 * dt * v, mid_ang)
    want = engine._advance(v, w, want_drive, dt, g_prev)
    assert_close(vec[k.V_POS], pos)
    assert_close(vec[k.V_V], v)
    assert_close(vec[k.V_GPREV], want_drive.grad_b)
    for got, wa in zip((vec[k.V_END], sca[k.S_WEND], vec[k.V_AVG], sca[k.S_WAVG]), want, strict=True):
        assert_close(got, wa)
    assert_close(motion[rows, engine._k_vcol:engine._k_vcol + 2], want[2])
    assert_close(motion[rows, engine._k_wcol], want[3])
    assert not np.delete(motion, rows, axis=0).any()  # the walls' static body stays at rest


def test_small_kernels_match_numpy() -> None:
    from magman_env.physics import compiled as k

    rng = np.random.default_rng(2)
    n = 6
    pos, vel, g = rng.normal(size=(n, 2)), rng.normal(size=(n, 2)), rng.normal(size=(n, 2))
    ang, omega = rng.normal(size=n), rng.normal(size=n)
    vec, sca = np.zeros((k.VEC_ROWS, n, 2)), np.zeros((k.SCA_ROWS, n))
    k.load_state(pos, ang, vel, omega, g, False, vec, sca)
    np.testing.assert_array_equal(vec[k.V_POS], pos)
    np.testing.assert_array_equal(vec[k.V_V], vel)
    np.testing.assert_array_equal(sca[k.S_ANG], ang)
    np.testing.assert_array_equal(sca[k.S_W], omega)
    assert not vec[k.V_GPREV].any()
    k.load_state(pos, ang, vel, omega, g, True, vec, sca)
    np.testing.assert_array_equal(vec[k.V_GPREV], g)
    a = rng.normal(size=8)
    for b, same in ((a.copy(), True), (np.where(a == a[3], -0.0, a), False), (a[:7].copy(), False)):
        assert k.same_values(a, b) == np.array_equal(a, b) == same
    z = np.zeros(3)
    assert k.same_values(z, -z) and not k.same_values(np.array([np.nan]), np.array([np.nan]))


def test_position_progress_kernel_matches_the_reward_functions() -> None:
    from magman_env.physics import compiled as k
    from rewards import total
    from rewards.position import GOAL_TOLERANCE, SPEED_TOLERANCE, balls_done, goal_distances

    rng = np.random.default_rng(3)
    n = 40
    goals = rng.uniform(0.0, 0.2, size=(n, 2))
    pos = goals + rng.normal(0.0, 0.006, size=(n, 2))  # about half within the 5 mm
    vel = rng.normal(0.0, 0.01, size=(n, 2))
    pos[0] = goals[0] + [GOAL_TOLERANCE, 0.0]  # exactly at the tolerance: not done
    vel[1] = [SPEED_TOLERANCE, 0.0]
    dist, done = np.empty(n), np.empty(n, dtype=bool)
    got_total, count = k.goal_progress(pos, vel, goals, GOAL_TOLERANCE, SPEED_TOLERANCE, dist, done)
    want = goal_distances(pos, goals)
    np.testing.assert_allclose(dist, want, rtol=1e-15, atol=0.0)
    np.testing.assert_array_equal(done, balls_done(pos, vel, goals, distances=want))
    assert got_total == total(dist) and count == int(done.sum())  # the reward's own sum of these distances
    assert 0 < done.sum() < n and not done[0] and not done[1]


@pytest.mark.parametrize("noisy", [False, True])
@pytest.mark.parametrize("with_velocities", [False, True])
def test_measured_frame_kernel_matches_noisy_positions_and_the_join(noisy: bool, with_velocities: bool) -> None:
    from magman_env.physics import compiled as k
    from magman_env.sensing import noisy_positions

    rng = np.random.default_rng(5)
    n = 7
    upper = np.tile([0.2, 0.15], (n, 1))
    pos = rng.uniform(-0.01, 0.21, size=(n, 2))  # some off the glass either side: clipped
    pos[0, 0], pos[1, 1], pos[2, 0] = 0.0, 0.15, np.nan  # ties with the bounds, a NaN kept
    vel, cols = rng.normal(size=(n, 2)), rng.normal(size=(n, 3))
    noise = rng.normal(0.0, 0.001, size=(n, 2))
    width = 2 + 2 * with_velocities + 3
    out = np.empty((n, width))
    k.measured_frame(pos, noise, noisy, upper, vel, with_velocities, cols, out)

    class Fixed:  # the draw noisy_positions makes, as the numbers above
        def normal(self, mean: float, std: float, size: tuple[int, int]) -> np.ndarray:
            return noise

    clipped = noisy_positions(pos, 0.0, 0.001 if noisy else 0.0, upper, Fixed())  # type: ignore[arg-type]
    want = np.concatenate([clipped, vel, cols] if with_velocities else [clipped, cols], axis=1)
    np.testing.assert_array_equal(out, want)


@pytest.mark.parametrize("objects", [["ball15"] * 6, ["ball15", "ball15", "triangle"]])
def test_direct_pymunk_io_matches_pymunk_batch(objects: list[str]) -> None:
    """RigidEngine's _BatchIO (pymunk's C functions, records built once) reads, writes and steps as
    pymunk.batch and Space.step do: two copies of an episode stay bit-identical."""
    import pymunk.batch as pb

    from magman_env.engines.rigid import _MOTION, _STATE

    engines = []
    for _ in range(2):
        with kernels.backend("numba"):
            env = make(simulation_mode="coils", objects=objects).unwrapped
            env.reset(seed=1)
        engines.append(env.engine)
    fast, slow = engines
    assert fast._io is not None
    rng = np.random.default_rng(0)
    for k in range(6):
        motion = rng.normal(0.0, 0.05, fast._motion.shape)
        motion[np.delete(np.arange(len(motion)), fast._rows)] = 0.0
        for e in engines:
            np.copyto(e._motion, motion)
        if k % 2:
            fast._io.advance(0.005)
        else:
            fast._io.write()
            fast._io.step(0.005)
            fast._io.read()
        pb.set_space_bodies(slow.space, _MOTION, slow._out)
        slow.space.step(0.005)
        fast._io.check()
        slow._buf.clear()
        pb.get_space_bodies(slow.space, _STATE, slow._buf)
        want = np.frombuffer(slow._buf.float_buf(), dtype=np.float64)
        np.testing.assert_array_equal(fast._io.state, want)
    assert np.abs(want).max() > 0.0


@pytest.mark.parametrize("kwargs", [
    {"simulate_dynamics": False, "n_objects": 4},
    {"simulate_dynamics": False, "simulation_mode": "coils", "objects": ["ball10", "ball15", "ball30"]},
    {"simulate_dynamics": False, "simulation_mode": "coils", "n_objects": 3, "kinematic_law": "seed"},
    {"simulate_dynamics": False, "n_objects": 4, "position_error_std": 0.0007, "position_error_mean": 0.0002,
     "delay": 2},
    {"simulate_dynamics": False, "n_objects": 4, "share_velocity": False},
])
def test_kinematic_rollout_on_compiled_kernels_matches_numpy(kwargs: dict[str, object]) -> None:
    """No dynamics: the compiled move (kinematic_move) and the numpy one give the same trajectory, walls
    included (large actions push balls into them), and the same observations (the measured frame, noise and
    delay included)."""
    results, observations = [], []
    for name in ("numba", "numpy"):
        with kernels.backend(name):
            env = make(**kwargs)
            env.reset(seed=2)
            assert (env.unwrapped.engine._kernels is not None) == (name == "numba")
            rng = np.random.default_rng(3)
            low, high = env.action_space.low, env.action_space.high
            track, seen = [], []
            for _ in range(40):
                obs, *_, info = env.step(rng.uniform(low, high).astype(np.float32))
                track.append(np.concatenate([info["true_positions"].ravel(), info["true_velocities"].ravel()]))
                seen.append(obs)
            results.append(np.array(track))
            observations.append(np.array(seen))
    assert np.abs(results[1][-1] - results[1][0]).max() > 1e-3
    np.testing.assert_allclose(results[0], results[1], rtol=0.0, atol=RTOL * np.abs(results[1]).max())
    np.testing.assert_allclose(observations[0], observations[1], rtol=0.0, atol=RTOL * np.abs(results[1]).max())


def test_import_does_not_load_numba() -> None:
    code = "import sys, magman_env; print('numba' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_unknown_backend_is_refused_in_one_line() -> None:
    with pytest.raises(ValueError, match=r"^kernels must be one of \('numba', 'numpy'\), got 'fortran'$"):
        kernels.use("fortran")
    code = "import magman_env"
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env={"MAGMAN_KERNELS": "fortran", "PATH": ""})
    assert proc.returncode != 0 and "MAGMAN_KERNELS must be one of" in proc.stderr
