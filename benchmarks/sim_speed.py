"""Control steps per second through ``gym.make``: compiled kernels against the pure-numpy path (issue 30).

Run: ``.venv/bin/python benchmarks/sim_speed.py [--steps N] [--rounds R] [--note TEXT]``. For each case one env
is built on each path (``magman_env.physics.kernels``) and the two are timed alternately, ``R`` rounds of
``N`` steps each, so that a machine whose load changes during the run slows both alike; the table gives each
path's median rate and the median of the per-round ratios. Prints a Markdown table and saves it to
``benchmarks/results/sim_speed.md``. One process, one core; actions are drawn once per 50 steps so the figure
is the simulator's, not the sampler's.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np

import magman_env  # noqa: F401  (registers the ids)
from benchmarks.table import save_table
from magman_env.physics import kernels

# (case, env kwargs, target in steps/s on one unloaded core at the default accuracy, issue 30)
CASES: list[tuple[str, dict[str, object], float]] = [
    ("coils, dynamics, 64 coils, 20 balls", {"simulation_mode": "coils", "n_objects": 20}, 5000.0),
    ("coils, dynamics, 64 coils, 20 balls + 5 triangles",
     {"simulation_mode": "coils", "objects": ["ball15"] * 20 + ["triangle"] * 5}, 2500.0),
    ("forces, dynamics, 20 balls", {"simulation_mode": "forces", "n_objects": 20}, 10000.0),
    ("no dynamics (forces), 20 balls", {"simulate_dynamics": False, "n_objects": 20}, 40000.0),
    ("no dynamics (coils), 20 balls", {"simulate_dynamics": False, "simulation_mode": "coils", "n_objects": 20},
     0.0),
]


class Runner:
    """One ``MagMan/Position-v0`` env on one kernel path, stepped in timed chunks; episodes reset as they end."""

    def __init__(self, kwargs: dict[str, object], path: str, steps: int, seed: int = 0) -> None:
        with kernels.backend(path):
            self.env = gym.make("MagMan/Position-v0", **kwargs)
            self.env.reset(seed=seed)
        self.env.action_space.seed(seed)
        self.actions = np.stack([self.env.action_space.sample() for _ in range(max(1, steps // 50))])
        self.steps = steps
        self.path = path
        self.k = 0
        self.rate(20)  # warm-up: compiles or loads the kernels, fills caches

    def rate(self, steps: int | None = None) -> float:
        """Steps per second over the next ``steps`` (default: the chunk size) control steps."""
        steps = steps or self.steps
        env, actions = self.env, self.actions
        with kernels.backend(self.path):  # a reset builds a new engine, on the path selected then
            start = time.perf_counter()
            for _ in range(steps):
                _, _, terminated, truncated, _ = env.step(actions[(self.k // 50) % len(actions)])
                self.k += 1
                if terminated or truncated:
                    env.reset()
            return steps / (time.perf_counter() - start)


def measure(kwargs: dict[str, object], steps: int, seed: int = 0, path: str | None = None) -> float:
    """Steps per second of ``MagMan/Position-v0`` with ``kwargs`` on ``path`` (default: the selected one)."""
    runner = Runner(kwargs, path or kernels.BACKEND, steps, seed)
    rate = runner.rate()
    runner.env.close()
    return rate


def compare(kwargs: dict[str, object], steps: int, rounds: int) -> tuple[float, float, float]:
    """Median steps/s of the compiled and the numpy path, timed alternately, and the median per-round ratio."""
    fast, slow = Runner(kwargs, "numba", steps), Runner(kwargs, "numpy", steps)
    rates = np.array([(fast.rate(), slow.rate()) for _ in range(rounds)])
    for r in (fast, slow):
        r.env.close()
    return float(np.median(rates[:, 0])), float(np.median(rates[:, 1])), float(np.median(rates[:, 0] / rates[:, 1]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=500, help="control steps per timed chunk")
    parser.add_argument("--rounds", type=int, default=5, help="alternating chunks per path")
    parser.add_argument("--note", default="", help="a line above the table (e.g. the machine's load)")
    args = parser.parse_args()
    rows = [args.note, ""] if args.note else []
    rows += ["| case | compiled, steps/s | numpy, steps/s | compiled / numpy | x real time (compiled) | target |",
             "|---|---:|---:|---:|---:|---:|"]
    for name, kwargs, target in CASES:
        fast, slow, ratio = compare(kwargs, args.steps, args.rounds)
        verdict = "" if not target else (f">= {target:,.0f} " + ("ok" if fast >= target else "MISSED"))
        rows.append(f"| {name} | {fast:,.0f} | {slow:,.0f} | {ratio:.2f}x | {fast * 0.02:,.1f} | {verdict} |")
        print(rows[-1], flush=True)
    save_table(rows, "sim_speed")


if __name__ == "__main__":
    main()
