"""Where one compiled control step of the coils case goes, and the floor of its largest part (issue 30).

Run: ``.venv/bin/python benchmarks/engine_cost.py [--calls 300] [--rounds 7]``. Builds ``benchmarks/sim_speed.py``'s
first case (``MagMan/Position-v0``, coils mode, 64 coils, 20 balls, the default accuracy), steps it 30 control
steps with one random action, and captures the arguments of the next step's one compiled call
(:func:`magman_env.physics.compiled.engine_step`). That call is then timed repeated (``--calls`` a round), pymunk's
bodies put back at the captured pose and velocity before each, outside the timing; and beside it, in the same
rounds:

- the same call with no coil powered (``m_active`` 0; the sub-step count is checked to stay the same): everything
  but the coils' sums, i.e. pymunk's step, the exchange with it, the integrator and the per-ball arithmetic;
- the coils' sums alone: :func:`~magman_env.physics.compiled.coil_bodies` with the field (what each sub-step calls
  at its midpoint) on the captured balls and coils, in a compiled loop, times the sub-steps;
- their floor: a (ball, coil) pair needs a division (1/s) and a square root (of 1/s), and AVX2 CPUs run both on
  one divider unit; a compiled loop of only those two over the same number of pairs, vectorised as the sums are,
  times the sub-steps.

Each figure is the median over ``--rounds`` rounds of the mean time of a call (us per control step). Prints the
Markdown table and saves it to ``benchmarks/results/engine_cost.md``. One core; run it on a quiet machine.
"""

from __future__ import annotations

import argparse
import inspect
import math
import os
import time
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np
from numba import njit

import magman_env  # noqa: F401  (registers the ids)
from benchmarks.sim_speed import CASES
from benchmarks.table import save_table
from magman_env.engines.rigid import RigidEngine
from magman_env.physics import compiled
from magman_env.physics.compiled import SUM_FASTMATH

WARM_STEPS = 30
_PARAMS = list(inspect.signature(compiled.engine_step.py_func).parameters)


def _arg(args: list[Any], name: str) -> Any:
    return args[_PARAMS.index(name)]


@njit(cache=False)
def _repeat_coil_bodies(calls: int, pos: np.ndarray, ang: np.ndarray, all_balls: bool, coils_t: np.ndarray,
                        gain: np.ndarray, m_active: int, balls: np.ndarray, owner: np.ndarray, bodies: np.ndarray,
                        mvec: np.ndarray, msca: np.ndarray, force: np.ndarray, torque: np.ndarray,
                        normal: np.ndarray, grad: np.ndarray) -> None:
    for _ in range(calls):
        compiled.coil_bodies(pos, ang, all_balls, True, coils_t, gain, m_active, balls, owner, bodies, mvec, msca,
                             force, torque, normal, grad)


@njit(cache=False, fastmath=SUM_FASTMATH, error_model="numpy")
def _repeat_divider(calls: int, s: np.ndarray) -> float:
    """``calls`` passes of 1/s and sqrt(1/s) over ``s``, summed (so nothing is left out); the pass index shifts
    s by a negligible amount so no pass can be hoisted."""
    acc = 0.0
    for k in range(calls):
        shift = k * 1e-300
        for i in range(s.shape[0]):
            inv = 1.0 / (s[i] + shift)
            acc += inv * math.sqrt(inv)
    return acc


def capture(kwargs: dict[str, object], seed: int = 0) -> tuple[gym.Env, RigidEngine, list[Any]]:
    """The env, its engine and the arguments of one ``engine_step`` call after :data:`WARM_STEPS` steps."""
    env = gym.make("MagMan/Position-v0", **kwargs)
    env.reset(seed=seed)
    env.action_space.seed(seed)
    action = env.action_space.sample()
    for _ in range(WARM_STEPS):
        env.step(action)
    engine = env.unwrapped.engine
    if not isinstance(engine, RigidEngine):
        raise RuntimeError(f"{kwargs} has no rigid engine (simulate_dynamics off?)")
    kernels, captured = engine._kernels, []

    class Recorder:
        def __getattr__(self, name: str) -> Any:
            fn = getattr(kernels, name)
            if name != "engine_step":
                return fn

            def record(*args: Any) -> Any:
                captured.append(list(args))
                return fn(*args)
            return record

    engine._kernels = Recorder()
    try:
        env.step(action)
    finally:
        engine._kernels = kernels
    if len(captured) != 1:
        raise RuntimeError(f"expected one engine_step call in a control step, got {len(captured)}")
    return env, engine, captured[0]


def pose_keeper(engine: RigidEngine) -> Callable[[], None]:
    """A function that puts the engine's pymunk bodies back at their pose and velocities of now (before each
    replayed call, so every call does the same work)."""
    kept = [(b, tuple(b.position), b.angle, tuple(b.velocity), b.angular_velocity) for b in engine._bodies]

    def put_back() -> None:
        for b, p, a, v, w in kept:
            b.position, b.angle, b.velocity, b.angular_velocity = p, a, v, w
    return put_back


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--calls", type=int, default=300)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--no-save", action="store_true", help="print the table, do not write it")
    args = parser.parse_args()
    case, kwargs, _ = CASES[0]
    env, engine, call = capture(kwargs)
    put_back = pose_keeper(engine)

    def engine_call(call_args: list[Any]) -> Callable[[], float]:
        def run() -> float:
            total, counts = 0.0, set()
            for _ in range(args.calls):
                put_back()
                start = time.perf_counter()
                counts.add(compiled.engine_step(*call_args))
                total += time.perf_counter() - start
            if counts != {substeps}:
                raise RuntimeError(f"sub-step counts {sorted(counts)}, expected {substeps}")
            return total / args.calls
        return run

    put_back()
    substeps = compiled.engine_step(*call)
    idle = list(call)
    idle[_PARAMS.index("m_active")] = 0
    n_balls = _arg(call, "balls").shape[0]
    m_active = int(_arg(call, "m_active"))
    sums_args = (_arg(call, "positions"), _arg(call, "angles"), _arg(call, "all_balls"), _arg(call, "coils_t"),
                 _arg(call, "active_gain"), m_active, _arg(call, "balls"), _arg(call, "owner"), _arg(call, "bodies"),
                 _arg(call, "mvec"), _arg(call, "msca"), _arg(call, "force"), _arg(call, "torque"),
                 _arg(call, "normal"), _arg(call, "grad"))
    pairs = np.random.default_rng(0).uniform(1e-4, 1e-2, n_balls * m_active)

    def sums() -> float:
        start = time.perf_counter()
        _repeat_coil_bodies(args.calls, *sums_args)
        return (time.perf_counter() - start) / args.calls * substeps

    def floor() -> float:
        start = time.perf_counter()
        _repeat_divider(args.calls, pairs)
        return (time.perf_counter() - start) / args.calls * substeps

    timers = {"call": engine_call(call), "idle": engine_call(idle), "sums": sums, "floor": floor}
    for fn in timers.values():  # warm-up (compiles the loops)
        fn()
    samples: dict[str, list[float]] = {name: [] for name in timers}
    for _ in range(args.rounds):  # the parts in turn, so a change in the machine's load slows them alike
        for name, fn in timers.items():
            samples[name].append(fn())
    times = {name: float(np.median(v)) * 1e6 for name, v in samples.items()}
    env.close()
    whole = times["call"]
    load = os.getloadavg()[0] / (os.cpu_count() or 1)
    rows = [f"One compiled control step of sim_speed's first case ({case}; {substeps} sub-steps, {m_active} powered "
            f"coils, {n_balls} balls: {n_balls * m_active:,} (ball, coil) pairs a sub-step), "
            f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, 1-minute load {load:.1f} per core; medians "
            f"of {args.rounds} rounds of {args.calls} calls. Shares are of the whole call.", "",
            "| part | us per control step | share |", "|---|---:|---:|",
            f"| the whole call (`engine_step`) | {whole:.1f} | 100% |",
            f"| all but the coils' sums (no coil powered) | {times['idle']:.1f} | {times['idle'] / whole:.0%} |",
            f"| the coils' sums with the field (`coil_bodies`, x {substeps} sub-steps) | {times['sums']:.1f} | "
            f"{times['sums'] / whole:.0%} |",
            f"| their floor: 1/s and sqrt(1/s) per pair only (x {substeps} sub-steps) | {times['floor']:.1f} | "
            f"{times['floor'] / whole:.0%} |"]
    save_table(rows, "engine_cost", save=not args.no_save)


if __name__ == "__main__":
    main()
