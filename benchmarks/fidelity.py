"""Trajectory error against the model integrated far finer, and its price in speed, per step scheme (issue 30).

Run: ``.venv/bin/python benchmarks/fidelity.py [--rk4-substeps N] [--speed-steps N]``. For each scenario of
``benchmarks/reference_model.py`` (1 s in coils mode; 10, 15, 20 and 30 mm balls, where the start fits the
arena) and each scheme, the largest distance over the second between the engine's balls and the reference:
an independent RK4 integration of model.md 2-3 (0.2 ms by default; converged to ~1 um) for a free ball, the
engine's own model at 1,600 fixed sub-steps of 12.5 us (100 x finer than the default 16) where balls touch each
other or a wall (marked "engine x100"). The last column is the scenario's conditioning: how far the reference
itself moves when the start moves by 1 um along x. Then control steps/s of the speed benchmark's hardest case (64 coils,
20 balls, random currents) per scheme. Prints the tables and saves them to ``benchmarks/results/fidelity.md``.
"""

from __future__ import annotations

import argparse

from benchmarks import reference_model as ref
from benchmarks.sim_speed import CASES, measure
from benchmarks.table import save_table
from magman_env.physics.constants import DEFAULT_COILS_SUBSTEPS, SUBSTEP_TOLERANCE

FIXED = {"substep_tolerance": None}
SCHEMES: list[tuple[str, dict[str, object]]] = [
    ("fixed 4 sub-steps (the source's 1/200 s)", {**FIXED, "physics_substeps": 4}),
    ("fixed 8 sub-steps", {**FIXED, "physics_substeps": 8}),
    ("fixed 12 sub-steps", {**FIXED, "physics_substeps": 12}),
    (f"fixed {DEFAULT_COILS_SUBSTEPS} sub-steps (default)", {**FIXED, "physics_substeps": DEFAULT_COILS_SUBSTEPS}),
    ("error control, 1e-6 m", {"substep_tolerance": 1e-6}),
    (f"error control, {SUBSTEP_TOLERANCE:g} m", {"substep_tolerance": SUBSTEP_TOLERANCE}),
]
SIZES = (10, 15, 20, 30)
LIMIT_M = 1e-3  # the bound on the 1 s position error


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--speed-steps", type=int, default=1000)
    parser.add_argument("--rk4-substeps", type=int, default=100, help="RK4 steps per 20 ms control step")
    args = parser.parse_args()
    names = [name for name, _ in SCHEMES]
    rows = ["| scenario | ball | reference | " + " | ".join(names) + " | reference moved by a 1 um start shift |",
            "|---|---|---|" + "---:|" * (len(names) + 1)]
    worst = {name: 0.0 for name in names}
    for scenario in ref.SCENARIOS:
        for d in SIZES:
            try:
                runs = [ref.engine_trajectory(scenario, d, **p) for _, p in SCHEMES]
            except ValueError as exc:  # a start closer to a wall than the ball's radius
                rows.append(f"| {scenario.name} | {d} mm | - | " + " | ".join("-" for _ in SCHEMES)
                            + f" | n/a: {str(exc).split(';')[0]} |")
                print(rows[-1], flush=True)
                continue
            truth = ref.reference(scenario, d, args.rk4_substeps)
            shifted = ref.reference(scenario, d, args.rk4_substeps, shift=1e-6)
            errors = [ref.max_error(run, truth) for run in runs]
            for name, e in zip(names, errors, strict=True):
                worst[name] = max(worst[name], e)
            cells = " | ".join(f"{e * 1e3:.3f} mm" + (" **> 1 mm**" if e > LIMIT_M else "") for e in errors)
            engine_ref = scenario.contact or ref.touches_a_wall(truth, d)
            kind = "engine x100" if engine_ref else f"RK4 {20 / args.rk4_substeps:g} ms"
            rows.append(f"| {scenario.name} | {d} mm | {kind} | {cells} | "
                        f"{ref.max_error(shifted, truth) * 1e6:.0f} um |")
            print(rows[-1], flush=True)
    rows.append("| **worst** | | | " + " | ".join(f"**{worst[n] * 1e3:.3f} mm**" for n in names) + " | |")
    speed_case = CASES[0]
    rows += ["", f"| scheme | control steps/s, {speed_case[0]} |", "|---|---:|"]
    for name, params in SCHEMES:
        rate = measure({**speed_case[1], **params}, args.speed_steps)
        rows.append(f"| {name} | {rate:,.0f} |")
        print(rows[-1], flush=True)
    save_table(rows, "fidelity")


if __name__ == "__main__":
    main()
