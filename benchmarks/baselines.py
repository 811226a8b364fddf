"""Classical baselines on every task through the evaluation harness, and the allocator's accuracy and speed.

Run: ``.venv/bin/python benchmarks/baselines.py [--episodes N] [--first-seed S] [--only TEXT ...]``. Prints
Markdown tables and saves them to ``benchmarks/results/baselines.md`` (``--only``: just the rows whose task,
setting or controller contains one of the TEXTs, printed and not saved).
"""

from __future__ import annotations

import timeit
from typing import Any

import numpy as np

from benchmarks.table import save_table
from magman_env.actuators import magman_grid
from magman_env.control import CurrentAllocator
from magman_env.control.coverage import path_correlation
from magman_env.physics.constants import BALL_15MM, CURRENT_MAX
from rewards.coverage import proximity
from tasks.catalogue.tasks import get_task
from tasks.errors import Parser
from tasks.evaluation.evaluate import build_env, evaluate, make_controller

# (task, env overrides, coils mode through the allocator, setting, controller (None: the task's default))
SETTINGS: list[tuple[str, dict[str, Any], bool, str, str | None]] = [
    ("position", {"delay": 2, "position_error_std": 0.0007}, False, "1 ball, 40 ms delay, 0.7 mm noise", None),
    ("position", {"delay": 2, "position_error_std": 0.0007}, True, "the same, coils mode", None),
    ("position-2", {}, False, "2 balls", None),
    ("position-5", {}, False, "5 balls", None),
    ("coil", {}, False, "4 x 4 coils, curriculum start", None),
    ("shaping-nodyn", {}, False, "10 balls, uniform, no dynamics", None),
    ("shaping", {}, True, "10 balls, uniform, dynamics, coils mode", None),
    ("shaping-20-nodyn", {}, False, "20 balls, no dynamics", None),
    ("mixing-nodyn", {}, False, "5 + 5, no dynamics", None),
    ("mixing", {}, False, "5 + 5, dynamics", None),
    ("mixing", {}, False, "5 + 5, dynamics, planned arrangement", "arrangement"),
    ("brownian", {}, False, "5 balls, 20 s", None),
    ("shaping-hier", {}, False, "10 balls, dynamics, coils mode, planner -> PID -> allocator (hold 10)", None),
    ("brownian", {}, False, "5 balls, 20 s, spectral multiscale coverage", "smc"),
    ("brownian", {}, False, "5 balls, 20 s, SMC with a random heading perturbation", "smc-wander"),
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


def path_independence(controller: str, seeds: range) -> tuple[float, float, float, float]:
    """Brownian motion: mean pairwise correlation of the balls' true paths (signed, absolute), the task's
    proximity term averaged over the episode (mean over pairs of exp(-d^2 / (20 mm)^2); about 0.03 for
    independent uniform positions) and the mean ergodic metric at the end, over ``seeds``."""
    env = build_env(get_task("brownian"))
    signed, absolute, near, metric = [], [], [], []
    policy = make_controller(controller)  # one instance over the seeds, as the harness runs it
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        policy.reset(env)
        paths, done = [], False
        while not done:
            obs, _, terminated, truncated, info = env.step(policy(obs))
            paths.append(info["true_positions"][env.unwrapped.active_idx])
            done = terminated or truncated
        m, a = path_correlation(np.array(paths))
        signed.append(m)
        absolute.append(a)
        near.append(np.mean([proximity(p) for p in paths]))
        metric.append(info["reward_terms"]["ergodic"])
    env.close()
    return float(np.mean(signed)), float(np.mean(absolute)), float(np.mean(near)), float(np.mean(metric))


def independence_rows(seeds: range) -> list[str]:
    rows = ["| Brownian motion, 5 balls, 20 s | mean pairwise path correlation | mean abs. correlation | "
            "mean proximity | final ergodic metric |", "|---|---:|---:|---:|---:|"]
    for controller in ("waypoints", "smc", "smc-wander"):
        m, a, p, e = path_independence(controller, seeds)
        rows.append(f"| {controller} | {m:+.3f} | {a:.3f} | {p:.3f} | {e:.4f} |")
        print(rows[-1], flush=True)
    return rows


INDEPENDENCE = "independence"  # the --only TEXT that selects the Brownian path-independence table


def row_text(task: str, label: str, controller: str | None) -> str:
    """What ``--only`` TEXTs are matched against: the row's task, setting and controller."""
    return f"{task} {label} {controller or ''}"


def check_only(parser: Parser, only: list[str]) -> None:
    """A one-line error (exit status 2) for an ``--only`` TEXT that selects nothing, listing the valid names."""
    for text in only:
        if INDEPENDENCE in text or any(text in row_text(t, lab, c) for t, _, _, lab, c in SETTINGS):
            continue
        names = sorted({t for t, *_ in SETTINGS} | {c for *_, c in SETTINGS if c} | {INDEPENDENCE})
        parser.error(f"--only {text!r} matches no row (any part of a task, setting or controller); valid "
                     f"names: {', '.join(names)}")


def main(argv: list[str] | None = None) -> None:
    parser = Parser(prog="baselines.py", description=__doc__)
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--only", nargs="+", default=None, metavar="TEXT")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error(f"--episodes must be an integer >= 1 (got {args.episodes})")
    if args.only is not None:
        check_only(parser, args.only)
    seeds = range(args.first_seed, args.first_seed + args.episodes)
    rows = ["| task | setting | controller | success | final loss (mean +- std) | time to success [s] | "
            "normalised score | steps/s |", "|---|---|---|---:|---:|---:|---:|---:|"]
    for task, overrides, coils, label, controller in SETTINGS:
        if args.only is not None and not any(t in row_text(task, label, controller) for t in args.only):
            continue
        s = evaluate(task, controller, seeds=seeds, via_allocator=coils, **overrides)
        tts = f"{s['time_to_success_s']:.2f}" if s["time_to_success_s"] is not None else "-"
        score = f"{s['normalised_score']:.3f}" if "normalised_score" in s else "-"
        rows.append(f"| {task} | {label} | {s['policy']} | {s['success_rate']:.0%} | {s['final_loss']:.4g} +- "
                    f"{s['final_loss_std']:.2g} | {tts} | {score} | {s['steps_per_s']:,.0f} |")
        print(rows[-1], flush=True)
    if args.only is not None:
        if any(INDEPENDENCE in t for t in args.only):
            independence_rows(seeds)
        return
    rows += [""] + independence_rows(seeds)
    rows += [""] + allocator_figures()
    save_table(rows, "baselines")


if __name__ == "__main__":
    main()
