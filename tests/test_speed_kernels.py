"""The fast paths of issue 30 that are not kernels: the engine's fused sub-step against its per-kernel
fallback, the direct pymunk calls' fallback, and the scene built when first read."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import make

from magman_env.physics import kernels

pytestmark = pytest.mark.skipif(not kernels._NUMBA, reason="numba is not installed")


def _track(env: object, steps: int, fallback: bool) -> np.ndarray:
    """True positions and velocities of a seeded rollout; ``fallback`` runs the engine without the fused
    sub-step (as with a pymunk whose internals _BatchIO does not know)."""
    env.reset(seed=3)
    if fallback:
        env.unwrapped.engine._io = None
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


def _track_python_loop(env: object, steps: int) -> np.ndarray:
    """:func:`_track` with the fused sub-steps driven from Python (one compiled call and ``_BatchIO.advance``
    per sub-step), as when pymunk has bookkeeping to do, in place of one compiled call per control step."""
    reset = env.reset

    def reset_python(*args: object, **kwargs: object) -> object:
        out = reset(*args, **kwargs)
        env.unwrapped.engine._io.plain = lambda: False
        return out

    env.reset = reset_python
    try:
        return _track(env, steps, fallback=False)
    finally:
        env.reset = reset


@pytest.mark.parametrize("kwargs", [
    {"simulation_mode": "coils", "objects": ["ball15", "ball20", "ball10"]},
    {"simulation_mode": "coils", "objects": ["ball15", "triangle"]},  # pymunk calls our pre_solve in a step
    {"simulation_mode": "forces", "n_objects": 3},
])
def test_one_call_sub_steps_match_the_python_loop(kwargs: dict[str, object]) -> None:
    """compiled.substeps (pymunk's C functions called from compiled code) gives the per-sub-step loop's
    trajectory exactly."""
    with kernels.backend("numba"):
        env = make(**kwargs)
        one_call = _track(env, 60, fallback=False)
        loop = _track_python_loop(env, 60)
    assert np.abs(one_call[-1] - one_call[0]).max() > 1e-3
    np.testing.assert_array_equal(one_call, loop)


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
