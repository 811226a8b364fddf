"""How much any controller could score above the residual recipe's teachers (issue 29, beat-the-teacher).

Shaping's and mixing's normalised score of an episode is (L0 - L_final) / (L0 - L_opt)
(:func:`tasks.evaluation.evaluate.normalised_score`), where L_opt is the loss minimised over ball positions
*with overlapping balls allowed* (:func:`~tasks.evaluation.evaluate.optimal_loss`): for mixing no arrangement of
balls apart reaches 1 (red on blue is its optimum); for uniform shaping one does. The arrangement teachers
(:class:`magman_env.control.planners.ArrangementController`) send the balls to a planned arrangement, the
loss minimised with every pair at least their radii plus a clearance apart, from a checkerboard start. This
script measures, for each task of ``benchmarks/residual.py``, on the held-out episodes (seeds 1000-1019):

- the teacher's score through the harness (the episodes as played, the current physics);
- the score of the planned arrangement reached exactly (its loss as L_final): the arrangement teachers'
  destination; for a teacher that plans none (shaping's gradient flow), the arrangement controller's;
- the score of the best non-overlapping arrangement found: the same constrained minimisation from the
  checkerboard and ``--starts`` uniform random starts, at the teacher's clearance and at 0.1 mm
  (``NEAR_TOUCHING``: balls all but touching, the physical limit; at zero clearance the penalty method leaves
  overlaps).

The losses of these tasks (uniform density, mixing of two groups) are unchanged by the arena's mirror images
and by swapping two balls of a group, so an arrangement's loss is the same for every episode; only L0 changes.
"Best found (0.1 mm) - teacher" is what a controller that ends with the balls apart could add by the
arrangements found; the search is local (more starts can only find lower losses; the table says how many
were tried), so it is a lower bound on the true headroom, not a proof that none is left.

Run: ``.venv/bin/python benchmarks/headroom.py [--tasks ...] [--starts 30]``; prints the table and writes
``benchmarks/results/headroom.md``. One core, minutes per task (the teachers' episodes dominate).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from benchmarks.residual import EPISODES, FIRST_SEED, teacher_of
from magman_env.control.planners import (
    ARRANGEMENT_CLEARANCE,
    ArrangementController,
    checkerboard,
    loss_and_gradient,
    overlap_penalty,
    plan_arrangement,
)
from tasks.catalogue.tasks import get_task
from tasks.evaluation.evaluate import build_env, evaluate, normalised_score

ROOT = Path(__file__).resolve().parent.parent

TASKS = ("mixing-nodyn", "mixing", "mixing-hier", "shaping", "shaping-hier", "shaping-hier-real", "shaping-20-hier")
HELD_OUT = range(FIRST_SEED, FIRST_SEED + EPISODES)  # the residual benchmark's held-out episodes
TABLE = ROOT / "benchmarks" / "results" / "headroom.md"
OVERLAP_TOLERANCE = 1e-6  # m: a pair closer than r_i + r_j by more than this counts as overlapping
NEAR_TOUCHING = 1e-4  # m: the clearance of the "balls touching" search


def _overlaps(p: np.ndarray, radius: np.ndarray) -> bool:
    """Whether two of the balls at ``p`` (n, 2) m overlap by more than OVERLAP_TOLERANCE (the planner's penalty)."""
    return overlap_penalty(p, radius[:, None] + radius[None, :] - OVERLAP_TOLERANCE)[0] > 0.0


def best_arrangement(task: str, starts: int, clearance: float, seed: int = 0) -> tuple[float, float, int]:
    """(the teacher's planned arrangement's loss, the least loss of a non-overlapping arrangement found with
    ``clearance`` m from the checkerboard and ``starts`` random starts, how many starts gave a valid one)."""
    env = build_env(get_task(task))
    env.reset(seed=HELD_OUT.start)
    base = env.unwrapped
    teacher = ArrangementController()
    teacher.reset(env)
    loss = loss_and_gradient(base)
    planned, groups, _ = teacher._places()
    radius = base.world.radius
    rng = np.random.default_rng(seed)
    lo, hi = radius[:, None], np.array([base.width, base.height]) - radius[:, None]
    candidates = [checkerboard(groups, base.width, base.height)] + [rng.uniform(lo, hi) for _ in range(starts)]
    best, valid = np.inf, 0
    for start in candidates:
        p = plan_arrangement(loss, start, radius, base.width, base.height, clearance)
        if not _overlaps(p, radius):
            valid += 1
            best = min(best, loss(p)[0])
    env.close()
    return float(loss(planned)[0]), float(best), valid


def measure(task: str, starts: int) -> dict[str, object]:
    controller = teacher_of(task, "sac")
    summary = evaluate(task, controller=controller, seeds=HELD_OUT)
    l0 = np.array([e["initial_loss"] for e in summary["episodes_detail"]], dtype=float)
    l_opt = float(summary["l_opt"])
    teacher = float(summary["normalised_score"])  # the mean of the episodes' scores
    planned, best, valid = best_arrangement(task, starts, ARRANGEMENT_CLEARANCE)
    _, touching, valid0 = best_arrangement(task, starts, NEAR_TOUCHING)
    score = lambda loss: float(np.mean([normalised_score(a, loss, l_opt) for a in l0]))  # noqa: E731
    return {"task": task, "teacher": controller, "teacher_score": teacher, "planned": score(planned),
            "best": score(best), "touching": score(min(best, touching)), "starts": starts + 1,
            "valid": (valid, valid0)}


def table(rows: list[dict[str, object]], starts: int) -> str:
    lines = ["# Headroom above the teachers (issue 29)", "",
             f"Generated by `benchmarks/headroom.py --starts {starts}` (module docstring: what each column is). "
             f"Held-out episodes (seeds {HELD_OUT.start}-{HELD_OUT.stop - 1}), mean normalised score. The teacher "
             "is the residual recipe's (the task's `residual` entry), played through the harness at the current "
             f"physics; the arrangements are minimised from the checkerboard and {starts} random starts.", "",
             "| task | teacher | teacher's score (played) | planned arrangement reached exactly | best arrangement "
             f"found ({ARRANGEMENT_CLEARANCE * 1e3:g} mm clearance) | best, {NEAR_TOUCHING * 1e3:g} mm clearance | "
             "headroom above the teacher (best at 0.1 mm - played) | starts without overlap (of each search's) |",
             "|---|---|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        lines.append(f"| {r['task']} | {r['teacher']} | {r['teacher_score']:.4f} | {r['planned']:.4f} | "
                     f"{r['best']:.4f} | {r['touching']:.4f} | {r['touching'] - r['teacher_score']:+.4f} | "
                     f"{r['valid'][0]}, {r['valid'][1]} (of {r['starts']}) |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tasks", nargs="*", default=list(TASKS), choices=TASKS)
    parser.add_argument("--starts", type=int, default=30, help="random starts of the arrangement search")
    parser.add_argument("--out", type=Path, default=TABLE)
    args = parser.parse_args(argv)
    rows = []
    for task in args.tasks:
        start = time.perf_counter()
        rows.append(measure(task, args.starts))
        print(f"{task}: {rows[-1]} ({time.perf_counter() - start:.0f} s)", flush=True)
        args.out.write_text(table(rows, args.starts))
    print(table(rows, args.starts))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
