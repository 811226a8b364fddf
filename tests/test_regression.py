"""Behaviour pinned bit for bit: every registered id and a few parameter variants roll out a fixed, seeded
action sequence, and the observations, rewards, end flags and ``info`` entries must equal the recorded ones
in ``tests/data/trajectories.npz`` exactly (no tolerance: a refactor that changes a single bit of a float is
a behaviour change, and the trajectory is deterministic on one machine and numpy version).

Re-record (only when a change of behaviour is intended, and say so in the commit)::

    .venv/bin/python tests/test_regression.py --record
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import magman_env
from magman_env.control import BrownianController, ForceToCurrent, GradientFlowController, PIDController
from magman_env.control.allocation import CoilForceAllocator
from magman_env.wrappers import HistoryStack, MeasurementNoise, StartCurriculum, VariableObjects

DATA = Path(__file__).resolve().parent / "data" / "trajectories.npz"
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
    out["position-polygons"] = Case(position, {"simulation_mode": "coils", "objects": ["ball10", "ball20", "triangle"]})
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
    """The recorded quantities of one case: reset (row 0) and ``STEPS`` steps (an episode that ends is followed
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
    for _ in range(STEPS):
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


def record() -> None:
    DATA.parent.mkdir(exist_ok=True)
    arrays = {f"{name}|{k}": v for name, case in cases().items() for k, v in rollout(case).items()}
    np.savez_compressed(DATA, **arrays)
    print(f"wrote {DATA} ({DATA.stat().st_size} bytes, {len(cases())} cases)")


def recorded(name: str) -> dict[str, np.ndarray]:
    with np.load(DATA) as data:
        return {k.split("|", 1)[1]: data[k] for k in data.files if k.split("|", 1)[0] == name}


@pytest.mark.parametrize("name", sorted(cases()))
def test_trajectory_is_unchanged(name: str) -> None:
    want = recorded(name)
    assert want, f"no recording for {name}: run python tests/test_regression.py --record"
    got = rollout(cases()[name])
    for key, value in want.items():
        if key.startswith("terms/") and key not in got:
            raise AssertionError(f"{name}: reward term {key[6:]} is gone")
        if key.startswith("terms/"):  # a term may now also be given at reset (row 0): compare the steps
            np.testing.assert_array_equal(got[key][~np.isnan(value)], value[~np.isnan(value)], err_msg=key)
            continue
        np.testing.assert_array_equal(got[key], value, err_msg=f"{name}: {key}")
    new = {k for k in got if not k.startswith("terms/")} - set(want)
    assert not new, f"{name}: unrecorded entries {new}"


if __name__ == "__main__":
    if "--record" in sys.argv:
        record()
    else:
        print(__doc__)
