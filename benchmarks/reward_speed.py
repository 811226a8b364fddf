"""Time and error of the closed-form density loss against grid quadrature (issue: task environments).

Run: ``.venv/bin/python benchmarks/reward_speed.py``. Prints a Markdown table and saves it to
``benchmarks/results/reward_speed.md``. The reference is the midpoint rule on 2048 x 2048 points,
Richardson-extrapolated with 1024 x 1024 (its own error is O(h^4), below 1e-9 here); the plain 2048 midpoint
rule's error is shown too, since at 100 balls it is itself above 1e-6.
"""

from __future__ import annotations

import timeit

import numpy as np

from benchmarks.table import save_table
from rewards.density import density_loss, density_loss_quadrature

W = H = 0.2


def best_us(fn, number: int) -> float:  # type: ignore[no-untyped-def]
    return min(timeit.repeat(fn, number=number, repeat=5)) / number * 1e6


def main() -> None:
    rng = np.random.default_rng(0)
    rows = ["| balls | method | time [us] | rel. error vs reference |", "|---:|---|---:|---:|"]
    for n in (10, 20, 100):
        pos = rng.uniform(0.0, W, (n, 2))
        fine = density_loss_quadrature(pos, W, H, n=2048)
        reference = (4 * fine - density_loss_quadrature(pos, W, H, n=1024)) / 3
        cases = [
            ("closed form (erf)", lambda p=pos: density_loss(p, W, H), 2000),
            ("point by point, 64 x 64", lambda p=pos: density_loss_quadrature(p, W, H, n=64, pointwise=True), 20),
            ("point by point, 256 x 256", lambda p=pos: density_loss_quadrature(p, W, H, n=256, pointwise=True), 2),
            ("separable, 64 x 64", lambda p=pos: density_loss_quadrature(p, W, H, n=64), 500),
            ("separable, 256 x 256", lambda p=pos: density_loss_quadrature(p, W, H, n=256), 50),
            ("midpoint 2048 x 2048 (separable)", lambda p=pos: density_loss_quadrature(p, W, H, n=2048), 1),
        ]
        for name, fn, number in cases:
            t = best_us(fn, number)
            err = abs(fn() - reference) / abs(reference)
            rows.append(f"| {n} | {name} | {t:,.1f} | {err:.1e} |")
            print(rows[-1], flush=True)
    save_table(rows, "reward_speed")


if __name__ == "__main__":
    main()
