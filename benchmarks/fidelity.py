"""Trajectory error against the model, and its price in speed, for each step scheme (physics-accuracy issue).

Run: ``.venv/bin/python benchmarks/fidelity.py``. For each scenario of ``tests/reference_model.py`` (1 s in
coils mode, one ball starting at rest) and each ball size, the maximum distance over the second between the
engine's ball and an independent RK4 integration of model.md 2-3 (25 x finer step); for each scheme, control
steps/s of the speed benchmark's hardest case (64 coils, 20 balls, random currents). The last column of the
first table is the scenario's conditioning: how far the reference itself moves when the start moves by 1 um.
Prints the tables and saves them to ``benchmarks/results/fidelity.md``.
"""

from __future__ import annotations

import argparse

import numpy as np

from benchmarks import reference_model as ref
from benchmarks.sim_speed import CASES, measure
from benchmarks.table import save_table

SCHEMES: list[tuple[str, dict[str, object]]] = [
    ("4 sub-steps (default, model.md 6's 1/200 s)", {}),
    ("8 sub-steps", {"physics_substeps": 8}),
    ("16 sub-steps", {"physics_substeps": 16}),
    ("adaptive, 1 um per sub-step", {"substep_tolerance": 1e-6}),
    ("adaptive, 0.2 um per sub-step", {"substep_tolerance": 2e-7}),
]
SIZES = (10, 15)


def max_error(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.hypot(*(a - b).T).max())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--speed-steps", type=int, default=2000)
    args = parser.parse_args()
    names = [name for name, _ in SCHEMES]
    rows = ["| scenario | ball | " + " | ".join(names) + " | reference moved by a 1 um start shift |",
            "|---|---|" + "---:|" * (len(names) + 1)]
    for scenario in ref.SCENARIOS:
        for d in SIZES:
            start = np.array(scenario.start)
            truth = ref.rk4_trajectory(start, scenario.schedule, ref.Ball(d), scenario.steps, substeps=50)
            shifted = ref.rk4_trajectory(start + [1e-6, 0.0], scenario.schedule, ref.Ball(d), scenario.steps,
                                         substeps=50)
            errors = [max_error(ref.engine_trajectory(scenario, d, **p), truth) for _, p in SCHEMES]
            cells = " | ".join(f"{e * 1e3:.3f} mm" + (" **> 1 mm**" if e > 1e-3 else "") for e in errors)
            rows.append(f"| {scenario.name} | {d} mm | {cells} | {max_error(shifted, truth) * 1e6:.0f} um |")
            print(rows[-1], flush=True)
    speed_case = CASES[0]
    rows += ["", f"| scheme | control steps/s, {speed_case[0]} |", "|---|---:|"]
    for name, params in SCHEMES:
        rate = measure({**speed_case[1], **params}, args.speed_steps)
        rows.append(f"| {name} | {rate:,.0f} |")
        print(rows[-1], flush=True)
    save_table(rows, "fidelity")


if __name__ == "__main__":
    main()
