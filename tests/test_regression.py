"""Behaviour pinned: every registered id and a few parameter variants roll out a fixed, seeded action
sequence, and the observations, rewards, end flags and ``info`` entries must match the recorded ones in
``tests/data/trajectories.npz``.

Flags, counts and other integers must be equal. Floats are compared to a tolerance that separates rounding from
behaviour (issue 27): the fixture was recorded on another CPU, whose SIMD ``arctan``/``exp``/``sqrt`` differ from
this one's in the last bits, so a bit-for-bit check fails on a fresh clone elsewhere. Each float entry must
satisfy ``max |got - want| <= RTOL * max |want| + ATOL`` (the error scaled by the entry's own magnitude over the
trajectory, so a value that passes through zero does not demand an impossible relative accuracy):

- float64 entries (SI units: metres, m/s, newtons, rewards): ``RTOL_64 = 1e-8``. Measured (2026-12-17, an x86
  CPU other than the recording's): this machine against the fixture, at most 0.003 of the tolerance; every
  constant one ulp larger, at most 0.003 (float32 obs 0.13); a 1e-6 relative change of the constants, 230x the
  tolerance and more in every perturbed case (``test_tolerance_catches_a_real_change``). Other compilations
  of the same code (2026-12-23, ``tests/tolerance.py``, which holds the constants): at most 0.18 of it.
- float32 observations: four float32 ulps of scale (``RTOL_32 = 4 * 2**-23``), the resolution they are stored at.

The horizon is ``STEPS`` control steps, shorter for the polygon case (``Case.steps``): with a triangle among the
balls, a contact decision flips under rounding after ~19 steps and the difference jumps from 1e-13 to 1e-9 of
scale, chaos rather than behaviour.

Re-record (only when a change of behaviour is intended, and say so in the commit)::

    .venv/bin/python tests/test_regression.py --record [CASE ...]    # every case, or only those named

Re-recorded on purpose: position-polygons and position-variable (2026-12-17, issue 27), whose goals are now
redrawn where two lay closer than the balls' radii together. The 12 coils-mode cases (2026-12-17, issue 30):
the default is now 16 sub-steps per control step in place of 4 (``physics_substeps=4`` reproduces the old
recording to 5e-14 m). Over the 30 steps of random currents the positions moved by up to 2.5 mm
(position-coils, coilforce-*); against the same cases at 64 sub-steps the error fell from 7.6 to 5.3 mm
(position-coils), 1.9 to 0.16 mm (coilforce-allocator), 2.4 to 1.4 mm (position-polygons), 0.36 to 0.05 mm
(shaping-coils).
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from tolerance import RTOL_64, difference  # the tests' one tolerance for rounding (tests/tolerance.py)

import magman_env
from magman_env.control import BrownianController, ForceToCurrent, GradientFlowController, PIDController
from magman_env.control.allocation import CoilForceAllocator
from magman_env.wrappers import HistoryStack, MeasurementNoise, StartCurriculum, VariableObjects

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "trajectories.npz"
STEPS = 30
INFO_ARRAYS = ("true_positions", "true_velocities", "true_angles", "coil_forces", "active")
INFO_SCALARS = ("time", "is_success")



@dataclass(frozen=True)
class Case:
    """One recorded rollout: the env, an optional wrapper, reset options and a controller (default: seeded
    uniform random actions)."""

    env_id: str
    kwargs: dict[str, Any] = field(default_factory=dict)
    wrap: Callable[[gym.Env], gym.Env] | None = None
    options: dict[str, Any] | None = None
    controller: Callable[[], Any] | None = None
    steps: int = STEPS


def _objects(env_id: str, n: int) -> dict[str, Any]:
    """``n`` objects, and for Mixing groups of both colours."""
    if env_id == "MagMan/Mixing-v0":
        return {"n_red": n // 2, "n_blue": n - n // 2}
    return {"n_objects": n}


def cases() -> dict[str, Case]:
    """name -> (env id, parameters, wrapper): the ids with their defaults, in coils mode, with a delay of two
    frames and noise, with a variable number of objects, and a few wrapper stacks and polygons."""
    out: dict[str, Case] = {}
    for env_id in magman_env.ENV_IDS:
        short = env_id.split("/")[1].split("-")[0].lower()
        out[f"{short}-default"] = Case(env_id)
        out[f"{short}-coils"] = Case(env_id, {"simulation_mode": "coils", **_objects(env_id, 2)})
        out[f"{short}-delay-noise"] = Case(env_id, {"delay": 2, "position_error_std": 0.0007,
                                                    "share_velocity": False, **_objects(env_id, 3)})
        out[f"{short}-variable"] = Case(env_id, _objects(env_id, 4), lambda e: VariableObjects(e, 1, 3))
    position, nodyn = "MagMan/Position-v0", {"simulate_dynamics": False}
    out["position-polygons"] = Case(position, {"simulation_mode": "coils", "objects": ["ball10", "ball20", "triangle"]},
                                 steps=15)
    out["position-stack"] = Case(position, {"n_objects": 3, "share_velocity": False},
                                 lambda e: HistoryStack(MeasurementNoise(VariableObjects(e, 1, 3), std=0.001), k=2))
    out["position-at-goal"] = Case(position, {"n_objects": 2}, options={
        "goals": [[0.05, 0.05], [0.15, 0.12]], "starting_positions": [[0.05, 0.05], [0.15, 0.12]]},
        controller=PIDController)
    out["position-pid-delay"] = Case(position, {"n_objects": 2, "delay": 2, "position_error_std": 0.0007},
                                     controller=PIDController)
    out["position-pid-allocator"] = Case(position, {"simulation_mode": "coils"},
                                         lambda e: ForceToCurrent(e), controller=PIDController)
    out["coilforce-curriculum"] = Case("MagMan/CoilForce-v0", {}, lambda e: StartCurriculum(e, sigma=0.01))
    out["coilforce-allocator"] = Case("MagMan/CoilForce-v0", {"n_objects": 2}, controller=CoilForceAllocator)
    out["shaping-nodyn"] = Case("MagMan/Shaping-v0", nodyn)
    out["shaping-gradient"] = Case("MagMan/Shaping-v0", nodyn, controller=GradientFlowController)
    out["mixing-gradient"] = Case("MagMan/Mixing-v0", nodyn, controller=GradientFlowController)
    out["brownian-waypoints"] = Case("MagMan/Brownian-v0", nodyn, controller=BrownianController)
    return out


def rollout(case: Case, seed: int = 3) -> dict[str, np.ndarray]:
    """The recorded quantities of one case: reset (row 0) and ``case.steps`` steps (an episode that ends is followed
    by a reset with ``seed + 1``, recorded as a row)."""
    env = gym.make(case.env_id, **case.kwargs)
    if case.wrap is not None:
        env = case.wrap(env)
    rng = np.random.default_rng(seed)
    low, high = env.action_space.low.astype(np.float64), env.action_space.high.astype(np.float64)
    obs, info = env.reset(seed=seed, options=case.options)
    policy = case.controller() if case.controller is not None else None
    if policy is not None:
        policy.reset(env)
    rows: dict[str, list[Any]] = {"obs": [obs], "reward": [0.0], "terminated": [False], "truncated": [False]}
    infos = [info]
    for _ in range(case.steps):
        action = rng.uniform(low, high).astype(np.float32) if policy is None else policy(obs)
        obs, reward, terminated, truncated, info = env.step(action)
        rows["obs"].append(obs)
        rows["reward"].append(reward)
        rows["terminated"].append(terminated)
        rows["truncated"].append(truncated)
        infos.append(info)
        if terminated or truncated:
            obs, info = env.reset(seed=seed + 1)
            if policy is not None:
                policy.reset(env)
            rows["obs"].append(obs)
            rows["reward"].append(0.0)
            rows["terminated"].append(False)
            rows["truncated"].append(False)
            infos.append(info)
    env.close()
    out = {k: np.asarray(v) for k, v in rows.items()}
    for key in INFO_ARRAYS + INFO_SCALARS:
        out[f"info/{key}"] = np.asarray([i[key] for i in infos])
    names = sorted({t for i in infos for t in i["reward_terms"]})
    for t in names:  # the reset row has no terms before this change: NaN marks a missing term
        out[f"terms/{t}"] = np.asarray([i["reward_terms"].get(t, np.nan) for i in infos], dtype=np.float64)
    return out


def record(names: list[str] | None = None) -> None:
    """Record every case, or only ``names`` (the other cases' recordings kept as they are)."""
    DATA.parent.mkdir(exist_ok=True)
    chosen = {n: c for n, c in cases().items() if not names or n in names}
    unknown = set(names or ()) - set(cases())
    if unknown:
        raise SystemExit(f"no such case(s) {sorted(unknown)}; cases: {', '.join(sorted(cases()))}")
    arrays: dict[str, np.ndarray] = {}
    if names and DATA.exists():
        with np.load(DATA) as data:
            arrays = {k: data[k] for k in data.files if k.split("|", 1)[0] not in chosen}
    arrays.update({f"{name}|{k}": v for name, case in chosen.items() for k, v in rollout(case).items()})
    np.savez_compressed(DATA, **arrays)
    print(f"wrote {DATA} ({DATA.stat().st_size} bytes, {len(chosen)} of {len(cases())} cases recorded)")


def recorded(name: str) -> dict[str, np.ndarray]:
    with np.load(DATA) as data:
        return {k.split("|", 1)[1]: data[k] for k in data.files if k.split("|", 1)[0] == name}


def mismatches(name: str, got: dict[str, np.ndarray], want: dict[str, np.ndarray]) -> list[str]:
    """Each entry of the recording ``want`` (truncated to the rollout's rows) that ``got`` does not match within
    the module's tolerance, as one line naming the entry and the scaled error; empty when all match."""
    out: list[str] = []
    for key, value in want.items():
        if key not in got:
            out.append(f"{name}: {'reward term ' + key[6:] if key.startswith('terms/') else key} is gone")
            continue
        new, old = np.asarray(got[key]), np.asarray(value)[: len(got[key])]
        if key.startswith("terms/"):  # a term may now also be given at reset (row 0): compare the steps
            keep = ~np.isnan(old)
            new, old = new[keep], old[keep]
        if new.shape != old.shape:
            out.append(f"{name}: {key} has shape {new.shape}, recorded {old.shape}")
        elif old.dtype.kind != "f":
            if not np.array_equal(new, old):
                out.append(f"{name}: {key} differs at {np.argwhere(new != old)[:3].tolist()}")
        elif not np.array_equal(np.isnan(new), np.isnan(old)):
            out.append(f"{name}: {key} has NaN where the recording has none (or the reverse)")
        elif (share := difference(new, old)) > 1.0:
            out.append(f"{name}: {key} off by {share:.3g} of the tolerance (float64 {RTOL_64:g} of its scale, "
                       "float32 4 ulps)")
    new_keys = {k for k in got if not k.startswith("terms/")} - set(want)
    if new_keys:
        out.append(f"{name}: unrecorded entries {sorted(new_keys)}")
    return out


@pytest.mark.parametrize("name", sorted(cases()))
def test_trajectory_is_unchanged(name: str) -> None:
    want = recorded(name)
    assert want, f"no recording for {name}: run python tests/test_regression.py --record"
    problems = mismatches(name, rollout(cases()[name]), want)
    assert not problems, "\n".join(problems)


#: One case per engine and actuation: coils and forces mode with dynamics, no dynamics, polygons, coil control.
PERTURBED_CASES = ("position-coils", "position-default", "shaping-default", "shaping-nodyn", "position-polygons",
                   "coilforce-default", "mixing-gradient")


def _scale_constants(monkeypatch: pytest.MonkeyPatch, factor: float) -> None:
    """Multiply the model's field constant (coils mode and the forces-mode resistance), its gain scale, the eddy
    damping and the no-dynamics gain by ``factor``, where each is read."""
    from magman_env import actuation, config
    from magman_env.engines import rigid
    from magman_env.physics import coil_model

    for module, name in ((coil_model, "FIELD_A"), (actuation, "FIELD_A"), (coil_model, "F_GAIN_SCALE"),
                         (rigid, "C_EDDY"), (config, "KINEMATIC_GAIN")):
        monkeypatch.setattr(module, name, getattr(module, name) * factor)


def test_tolerance_absorbs_rounding(monkeypatch: pytest.MonkeyPatch) -> None:
    """Rounding-sized changes pass: every constant one ulp larger (each multiply rounds differently from then
    on), and the rollout run with two BLAS/OpenMP threads in place of one."""
    _scale_constants(monkeypatch, 1.0 + 2.0**-52)
    for name in PERTURBED_CASES:
        problems = mismatches(name, rollout(cases()[name]), recorded(name))
        assert not problems, "\n".join(problems)


def test_tolerance_absorbs_threads() -> None:
    """The same rollouts in a process with 2 BLAS/OpenMP threads (the default here is whatever the machine
    gives) match the recording."""
    env = {**os.environ, "OMP_NUM_THREADS": "2", "OPENBLAS_NUM_THREADS": "2", "MKL_NUM_THREADS": "2"}
    code = ("import sys; sys.path.insert(0, 'tests'); import test_regression as t; "
            f"bad = [p for n in {PERTURBED_CASES!r} for p in t.mismatches(n, t.rollout(t.cases()[n]), t.recorded(n))];"
            " print('\\n'.join(bad)); sys.exit(1 if bad else 0)")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.mark.parametrize("name", PERTURBED_CASES)
def test_tolerance_catches_a_real_change(monkeypatch: pytest.MonkeyPatch, name: str) -> None:
    """A 1e-6 relative change of the model's constants is a behaviour change, and the comparison says so."""
    _scale_constants(monkeypatch, 1.0 + 1e-6)
    assert mismatches(name, rollout(cases()[name]), recorded(name)), f"{name}: a 1e-6 change went unnoticed"


if __name__ == "__main__":
    if "--record" in sys.argv:
        record(sys.argv[sys.argv.index("--record") + 1:])
    else:
        print(__doc__)
