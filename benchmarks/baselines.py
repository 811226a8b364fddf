"""Classical baselines on every task through the evaluation harness, and the allocator's accuracy and speed.

Run: ``.venv/bin/python benchmarks/baselines.py [--episodes N]``. Prints Markdown tables and saves them to
``benchmarks/results/baselines.md``.
"""

from __future__ import annotations

import argparse
import timeit

import numpy as np
from table import save_table

from magman_env.actuators import magman_grid
from magman_env.control import CurrentAllocator
from magman_env.physics.constants import BALL_15MM, CURRENT_MAX
from tasks.evaluate import evaluate

SETTINGS = [
    ("position", {"delay": 2, "position_error_std": 0.0007}, False, "1 ball, 40 ms delay, 0.7 mm noise"),
    ("position", {"delay": 2, "position_error_std": 0.0007}, True, "the same, coils mode"),
    ("position-2", {}, False, "2 balls"),
    ("position-5", {}, False, "5 balls"),
    ("coil", {}, False, "4 x 4 coils, curriculum start"),
    ("shaping-nodyn", {}, False, "10 balls, uniform, no dynamics"),
    ("shaping", {}, True, "10 balls, uniform, dynamics, coils mode"),
    ("shaping-20-nodyn", {}, False, "20 balls, no dynamics"),
    ("mixing-nodyn", {}, False, "5 + 5, no dynamics"),
    ("mixing", {}, False, "5 + 5, dynamics"),
    ("brownian", {}, False, "5 balls, 20 s"),
]


def allocator_figures(trials: int = 200) -> list[str]:
    """Median relative force error for reachable desired forces at random positions, and solve time."""
    rng = np.random.default_rng(0)
    alloc = CurrentAllocator([magman_grid()])
    c, d = np.full(10, BALL_15MM.c), np.full(10, BALL_15MM.d)
    errors, times = [], []
    for _ in range(trials):
        pos = rng.uniform(0.02, 0.18, (10, 2))
        a = alloc.force_matrix(pos, c, d)
        u_true = rng.uniform(0, 1, 64) * (rng.random(64) < 0.3) * alloc.u_max
        wanted = (a @ u_true).reshape(10, 2)
        currents = alloc.currents(pos, wanted, c, d)
        assert np.all(currents >= 0) and np.all(currents <= CURRENT_MAX + 1e-12)
        got = (a @ (np.arctan(2.51 * currents + 5.38 * currents**2) * 0.889) ** 2).reshape(10, 2)
        errors.append(np.median(np.linalg.norm(got - wanted, axis=1) / np.linalg.norm(wanted, axis=1)))
        times.append(min(timeit.repeat(lambda p=pos, w=wanted: alloc.currents(p, w, c, d), number=1, repeat=3)))
    return ["| allocator, 10 balls, 64 coils | value | target |", "|---|---:|---:|",
            f"| median relative force error (reachable forces) | {np.median(errors):.2%} | <= 5 % |",
            f"| solve time, median | {np.median(times) * 1e3:.3f} ms | < 1 ms |"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--episodes", type=int, default=20)
    args = parser.parse_args()
    rows = ["| task | setting | controller | success | final loss (mean +- std) | time to success [s] | "
            "normalised score | steps/s |", "|---|---|---|---:|---:|---:|---:|---:|"]
    for task, overrides, coils, label in SETTINGS:
        s = evaluate(task, seeds=range(args.episodes), via_allocator=coils, **overrides)
        tts = f"{s['time_to_success_s']:.2f}" if s["time_to_success_s"] is not None else "-"
        score = f"{s['normalised_score']:.3f}" if "normalised_score" in s else "-"
        rows.append(f"| {task} | {label} | {s['policy']} | {s['success_rate']:.0%} | {s['final_loss']:.4g} +- "
                    f"{s['final_loss_std']:.2g} | {tts} | {score} | {s['steps_per_s']:,.0f} |")
        print(rows[-1], flush=True)
    rows += [""] + allocator_figures()
    save_table(rows, "baselines")


if __name__ == "__main__":
    main()
