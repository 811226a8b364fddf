"""Episodes where the teacher jams (issue 29): the arrangement planner on mixing-hier, scored on training seeds.

On mixing-hier at 16 sub-steps the arrangement planner leaves a ball stuck 50-80 mm from its place in 3 of the 20
held-out episodes (``benchmarks/results/headroom.md``): a red and a blue ball sent along the same line in
opposite directions meet head on, and each pushes against the other for the rest of the episode. This script
plays the teacher on ``--episodes`` seeds from ``--first-seed`` (default 200,000: far from the held-out seeds
1000-1019, the periodic checks' 3000-3019 and the pilot episodes 2000-2019) and lists the episodes that end with
a ball more than ``JAM_DISTANCE`` from its planned place, so that a training run can start from them more often
(:class:`magman_env.wrappers.ReplayStarts`, the ``residual-jam`` ablation's ``mined`` variants).

Run: ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/jam_seeds.py [--episodes 200]``. Writes
``benchmarks/results/jam_seeds.yml`` (the seeds, each episode's score and worst distance) and prints a summary.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from magman_env.control.registry import make_controller
from tasks.catalogue.tasks import get_task
from tasks.evaluation.evaluate import evaluate, normalised_score, run_episode
from tasks.paths import RESULTS_DIR
from tasks.training.run_folder import atomic_write_text

TASK, TEACHER = "mixing-hier", "arrangement-planner"
JAM_DISTANCE = 0.02  # m: a ball further than this from its place at the episode's end is stuck (4 reaches)
FIRST_SEED = 200_000
OUT = RESULTS_DIR / "jam_seeds.yml"


def screen(first_seed: int, episodes: int) -> dict[str, Any]:
    """The teacher on ``episodes`` seeds from ``first_seed``: per episode its normalised score and the largest
    distance (m) of a ball from its planned place at the end; the jam seeds are those beyond ``JAM_DISTANCE``."""
    spec = get_task(TASK)
    env = spec.make()
    teacher = make_controller(TEACHER)
    l_opt = float(evaluate(TASK, controller=TEACHER, seeds=range(first_seed, first_seed + 1))["l_opt"])
    rows: list[dict[str, Any]] = []
    start = time.perf_counter()
    for seed in range(first_seed, first_seed + episodes):
        result = run_episode(env, teacher, seed, spec.metric)
        base = env.unwrapped
        places = np.asarray(teacher.places)
        worst = float(np.max(np.hypot(*(base.engine.positions - places).T)))
        rows.append({"seed": seed, "score": round(normalised_score(result.initial_loss, result.final_loss, l_opt), 4),
                     "worst_mm": round(1000 * worst, 1)})
    env.close()
    jams = [r["seed"] for r in rows if r["worst_mm"] > 1000 * JAM_DISTANCE]
    scores = np.array([r["score"] for r in rows])
    jammed = np.isin([r["seed"] for r in rows], jams)
    return {"task": TASK, "teacher": TEACHER, "first_seed": first_seed, "episodes": episodes,
            "jam_distance_mm": 1000 * JAM_DISTANCE, "wall_s": round(time.perf_counter() - start, 1),
            "mean_score": round(float(scores.mean()), 4),
            "mean_score_jammed": round(float(scores[jammed].mean()), 4) if jammed.any() else None,
            "mean_score_free": round(float(scores[~jammed].mean()), 4) if (~jammed).any() else None,
            "seeds": jams, "episodes_detail": rows}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--first-seed", type=int, default=FIRST_SEED)
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args(argv)
    if args.first_seed < 5000 or args.episodes < 1:
        parser.error("--first-seed must be >= 5000 (away from the held-out, check and pilot seeds), --episodes >= 1")
    found = screen(args.first_seed, args.episodes)
    atomic_write_text(args.out, yaml.safe_dump(found, sort_keys=False))
    print(f"{TASK}, {TEACHER}: {len(found['seeds'])} of {args.episodes} episodes jammed (a ball > "
          f"{found['jam_distance_mm']:.0f} mm from its place at the end); mean score {found['mean_score']} "
          f"(jammed {found['mean_score_jammed']}, others {found['mean_score_free']}); {found['wall_s']} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
