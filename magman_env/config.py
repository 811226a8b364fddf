"""Configuration of a MagMan env: defaults merged with the user's parameters and validated, so a typo or an
out-of-range value fails loudly (the HighwayEnv pattern). Parameter names are the source's (seed 3.2.7)."""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from magman_env.engines.kinematic import KINEMATIC_LAWS  # the engine names its laws
from magman_env.physics.constants import (
    ARENA_HEIGHT,
    ARENA_WIDTH,
    DEFAULT_COILS_SUBSTEPS,
    FORCE_ACTION_LIMIT,
    KINEMATIC_GAIN,
    MAX_SUBSTEPS,
)

SIMULATION_MODES = ("coils", "forces")


def platform_defaults() -> dict[str, Any]:
    """The real platform: 8 x 8 coils, 0.2 m x 0.2 m arena, one 15 mm ball, no noise and no delay.

    width, height: arena in m. simulation_mode: "coils" (action = currents, A) or "forces" (action =
    planar force per object, N). simulate_dynamics: False for the kinematic engine. actuators: None (MagMan
    grid), ActuatorArray(s) or (M, 2) coil positions. objects: list of bodies or names ("ball15",
    "triangle", ...); None means ``n_objects`` 15 mm balls. More bodies than the arena
    holds (by their footprints, :func:`magman_env.bodies.check_room`: 205 balls of 15 mm in 0.2 m x 0.2 m)
    raise ``ValueError`` before anything is built. position_error_mean / _std: camera error, m.
    delay: frames of loop delay (the real loop has 2). share_velocity: velocities in the observation.
    force_limit: N per axis of the forces-mode action. kinematic_gain: m/N per step without dynamics.
    kinematic_law: the displacement rule without dynamics, "model" (default: ``kinematic_gain`` x the force
    of model.md 2 in coils mode, of the action in forces mode) or "seed" (coils mode: the source's eq. 3.28,
    Delta x = -K sum_m i_m (x - x_m) / |x - x_m|^3; see :data:`KINEMATIC_LAWS`).
    substep_tolerance: None (default): the fixed scheme of ``physics_substeps``; else coils mode's error
    control, the estimated position error in m each physics sub-step may make: sub-steps shrink where the force
    changes fast and grow where it does not, between 20 ms / 64 and the whole control step (model.md 10,
    :mod:`magman_env.engines.rigid`). ``SUBSTEP_TOLERANCE`` (1e-8 m) also keeps every fidelity scenario within
    1 mm (benchmarks/results/fidelity.md), at about a sixth of the default's speed with 20 balls.
    physics_substeps: with ``substep_tolerance=None``, the fixed number of sub-steps per 20 ms control step in
    coils mode. Default 16 (1.25 ms; ``DEFAULT_COILS_SUBSTEPS``): every 1 s fidelity scenario within 1 mm of
    the converged model (RK4; the engine 100x finer where bodies touch; worst 0.96 mm). 4 is model.md 6's (the
    source's) 1/200 s, up to 6 mm off where a ball sits near a resonance or hits another, at about 1.8x the
    speed with 20 balls. With error control, the
    length of an episode's first sub-step (20 ms / n).
    start_std / start_centre: the start distribution: None (default) for the task's placement, else balls
    start normal about ``start_centre`` ((x, y) m, None: the arena's centre) with ``start_std`` m per axis
    (the source's coil-control curriculum; ``MagManEnv.set_start_distribution`` changes it between episodes,
    as :class:`~magman_env.wrappers.StartCurriculum` does).
    eddy_damping: apply eddy-current damping. reward / reward_weights: the reward object or dotted path and
    per-term weights (None: the task's). render_size: pixels of the rgb_array frame. rerun_url / rerun_save:
    with ``render_mode="rerun"``, the viewer to stream to (default the local viewer) or an .rrd file to write.
    """
    return {
        "width": ARENA_WIDTH,
        "height": ARENA_HEIGHT,
        "simulation_mode": "forces",
        "simulate_dynamics": True,
        "actuators": None,
        "objects": None,
        "n_objects": 1,
        "position_error_mean": 0.0,
        "position_error_std": 0.0,
        "delay": 0,
        "share_velocity": True,
        "force_limit": FORCE_ACTION_LIMIT,
        "kinematic_gain": KINEMATIC_GAIN,
        "kinematic_law": "model",
        "physics_substeps": DEFAULT_COILS_SUBSTEPS,
        "substep_tolerance": None,
        "eddy_damping": True,
        "start_std": None,
        "start_centre": None,
        "reward": None,
        "reward_weights": None,
        "render_size": 400,
        "rerun_url": None,
        "rerun_save": None,
    }


def _positive(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) and v > 0


def _non_negative(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) and v >= 0


def _finite(v: Any) -> bool:
    return isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)


def _pair(v: Any) -> bool:
    """Two finite real numbers."""
    try:
        a = np.asarray(v, dtype=np.float64)
    except (TypeError, ValueError):
        return False
    return a.shape == (2,) and bool(np.isfinite(a).all())


def _count(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool) and v >= 0


def _weights(v: Any) -> bool:
    """None, or a mapping of term names to finite real weights (NaN or inf would poison every reward)."""
    return v is None or (isinstance(v, Mapping) and all(_finite(w) or _finite_numpy(w) for w in v.values()))


def _finite_numpy(v: Any) -> bool:
    """A finite real numpy scalar (np.float32(0.5) from a sweep)."""
    return isinstance(v, np.integer | np.floating) and bool(np.isfinite(v))


CHECKS: dict[str, tuple[Callable[[Any], bool], str]] = {
    "width": (_positive, "a positive number of metres"),
    "height": (_positive, "a positive number of metres"),
    "simulation_mode": (lambda v: v in SIMULATION_MODES, f"one of {SIMULATION_MODES}"),
    "simulate_dynamics": (lambda v: isinstance(v, bool), "True or False"),
    "n_objects": (lambda v: _count(v) and v >= 1, "an integer >= 1"),
    "position_error_mean": (_finite, "a finite number of metres"),
    "position_error_std": (_non_negative, "a non-negative number of metres"),
    "delay": (_count, "a non-negative integer number of frames"),
    "share_velocity": (lambda v: isinstance(v, bool), "True or False"),
    "force_limit": (_positive, "a positive number of newtons"),
    "kinematic_gain": (_positive, "a positive number of metres per newton"),
    "kinematic_law": (lambda v: v in KINEMATIC_LAWS, f"one of {KINEMATIC_LAWS}"),
    "physics_substeps": (lambda v: _count(v) and 1 <= v <= MAX_SUBSTEPS, f"an integer 1 .. {MAX_SUBSTEPS}"),
    "substep_tolerance": (lambda v: v is None or _positive(v), "None or a positive number of metres"),
    "eddy_damping": (lambda v: isinstance(v, bool), "True or False"),
    "render_size": (lambda v: _count(v) and v >= 32, "an integer >= 32"),
    "reward_weights": (_weights, "None or a mapping term -> finite number (no NaN or inf)"),
    # task parameters (checked where a task declares them)
    "n_red": (lambda v: _count(v) and v >= 1, "an integer >= 1 (Mixing needs both groups)"),
    "n_blue": (lambda v: _count(v) and v >= 1, "an integer >= 1 (Mixing needs both groups)"),
    "goal_margin": (_non_negative, "a non-negative number of metres"),
    "desired_force_max": (_positive, "a positive number of newtons"),
    "start_std": (lambda v: v is None or _positive(v), "None or a positive number of metres"),
    "start_centre": (lambda v: v is None or _pair(v), "None or a pair (x, y) of finite metres"),
    "start_region": (lambda v: _positive(v) and v <= 1.0, "a fraction in (0, 1]"),
    "success_fraction": (_positive, "a positive fraction"),
    "success_tolerance": (_positive, "a positive fraction"),
    "success_metric": (_positive, "a positive number"),
    "coverage_modes": (lambda v: _count(v) and v >= 1, "an integer >= 1"),
    "observe_coverage": (lambda v: isinstance(v, bool), "True or False"),
    "resample_every_step": (lambda v: isinstance(v, bool), "True or False"),
}


def merge_config(defaults: Mapping[str, Any], user: Mapping[str, Any], owner: str) -> dict[str, Any]:
    """``defaults`` updated with ``user``; an unknown key or a bad value raises ``ValueError`` naming it."""
    unknown = [k for k in user if k not in defaults]
    if unknown:
        hints = []
        for k in unknown:
            close = difflib.get_close_matches(k, list(defaults), n=1)
            hints.append(f"{k!r}" + (f" (did you mean {close[0]!r}?)" if close else ""))
        raise ValueError(f"unknown parameter(s) for {owner}: {', '.join(hints)}; valid: {sorted(defaults)}")
    config = dict(defaults)
    config.update(user)
    for key, value in config.items():
        check = CHECKS.get(key)
        if check is not None and not check[0](value):
            raise ValueError(f"{owner}: parameter {key!r} must be {check[1]}, got {value!r}")
    return config
