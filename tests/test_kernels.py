"""The compiled kernels (magman_env.physics.kernels, issue 30) against the pure-numpy path they replace."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from conftest import make

from magman_env.actuation import Drive
from magman_env.physics import coil_model, kernels
from magman_env.physics.constants import BALL_SPECS

pytestmark = pytest.mark.skipif(not kernels._NUMBA, reason="numba is not installed")
RTOL = 1e-12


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
