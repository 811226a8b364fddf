"""Control steps per second through ``gym.make`` (issue: the simulator).

Run: ``.venv/bin/python benchmarks/sim_speed.py [--steps N]``. Prints a Markdown table and saves it to
``benchmarks/results/sim_speed.md``. One process, one core; actions are drawn once per 50 steps so the
figure is the simulator's, not the sampler's.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np
from table import save_table

import magman_env  # noqa: F401  (registers the ids)

CASES: list[tuple[str, dict[str, object], float]] = [
    ("coils, dynamics, 64 coils, 20 balls", {"simulation_mode": "coils", "n_objects": 20}, 1000.0),
    ("coils, dynamics, 64 coils, 20 balls + 5 triangles",
     {"simulation_mode": "coils", "objects": ["ball15"] * 20 + ["triangle"] * 5}, 0.0),
    ("forces, dynamics, 20 balls", {"simulation_mode": "forces", "n_objects": 20}, 4000.0),
    ("no dynamics (forces), 20 balls", {"simulate_dynamics": False, "n_objects": 20}, 15000.0),
    ("no dynamics (coils), 20 balls", {"simulate_dynamics": False, "simulation_mode": "coils", "n_objects": 20},
     0.0),
]


def measure(kwargs: dict[str, object], steps: int, seed: int = 0) -> float:
    """Steps per second of ``MagMan/Position-v0`` with ``kwargs``; episodes reset as they end."""
    env = gym.make("MagMan/Position-v0", **kwargs)
    env.reset(seed=seed)
    env.action_space.seed(seed)
    actions = np.stack([env.action_space.sample() for _ in range(max(1, steps // 50))])
    for k in range(20):  # warm-up
        env.step(actions[k % len(actions)])
    env.reset(seed=seed)
    start = time.perf_counter()
    for k in range(steps):
        _, _, terminated, truncated, _ = env.step(actions[k // 50])
        if terminated or truncated:
            env.reset()
    elapsed = time.perf_counter() - start
    env.close()
    return steps / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=5000)
    args = parser.parse_args()
    rows = ["| case | steps/s | x real time | target |", "|---|---:|---:|---:|"]
    for name, kwargs, target in CASES:
        rate = measure(kwargs, args.steps)
        verdict = "" if not target else (f">= {target:.0f} " + ("ok" if rate >= target else "MISSED"))
        rows.append(f"| {name} | {rate:,.0f} | {rate * 0.02:,.1f} | {verdict} |")
        print(rows[-1], flush=True)
    save_table(rows, "sim_speed")


if __name__ == "__main__":
    main()
