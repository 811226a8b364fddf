"""Residual agents against their teacher on a wider set of episodes (issue 29): is an agent's gain over its
teacher on the 20 held-out episodes (seeds 1000-1019) still there on 100 others, and where does it lose?

    .venv/bin/python benchmarks/residual_wide.py --runs shaping-hier-real:ddpg:0 shaping-hier-real:sac:0 ...
    .venv/bin/python benchmarks/residual_wide.py --report

Each run (a finished run folder of ``benchmarks/residual.py``; ``--callback-episodes`` picks which set of them) and
its teacher play the same ``--episodes`` episodes (default seeds 5000-5099: used for no training, periodic
evaluation, pilot or choice of any recipe; the issue's author checked the learning table on 5000-5019; refused
where they overlap the held-out range 1000-1999). Per run: both means, the paired difference agent - teacher with
its 95 % interval (1.96 standard errors of the per-episode differences), and the episodes where one is more
than 0.01 below the other (a jam: a ball left away from its place). Records go to
``benchmarks/results/residual_wide.yml`` (one entry per run, kept across calls), the table to
``benchmarks/results/residual_wide.md``. Nothing here feeds back into a recipe.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from benchmarks.residual import JAM_GAP, RECIPE, RESIDUAL_RECIPES, run_dir, teacher_of  # noqa: E402
from benchmarks.table import save_table  # noqa: E402
from tasks.evaluation.evaluate import episode_scores, evaluate  # noqa: E402
from tasks.training.agent import evaluate_agent  # noqa: E402
from tasks.training.run_folder import RunFolder, atomic_write_text  # noqa: E402
from tasks.training.seeds import HELD_OUT_SEEDS  # noqa: E402
from tasks.yaml_io import load_file  # noqa: E402

RECORDS = Path(__file__).resolve().parent / "results" / "residual_wide.yml"
FIRST_SEED, EPISODES = 5000, 100


def paired(agent: list[float], teacher: list[float]) -> dict[str, float]:
    """Mean of the per-episode differences agent - teacher and half the width of its 95 % interval (1.96
    standard errors; 0 for one episode)."""
    d = np.asarray(agent, dtype=float) - np.asarray(teacher, dtype=float)
    half = 1.96 * float(d.std(ddof=1)) / np.sqrt(len(d)) if len(d) > 1 else 0.0
    return {"mean": float(d.mean()), "half_width": half}


def losses(agent: list[float], teacher: list[float], first_seed: int) -> tuple[list[int], list[int]]:
    """The episode seeds where the agent is more than :data:`JAM_GAP` below the teacher, and those where it is
    that much above."""
    worse = [first_seed + i for i, (a, t) in enumerate(zip(agent, teacher, strict=True)) if a < t - JAM_GAP]
    better = [first_seed + i for i, (a, t) in enumerate(zip(agent, teacher, strict=True)) if a > t + JAM_GAP]
    return worse, better


def _load() -> list[dict[str, Any]]:
    return list(load_file(RECORDS)) if RECORDS.exists() else []


def _teacher_scores(task: str, teacher: str, seeds: range, cache: dict[tuple[str, str, int, int], list[float]]
                    ) -> list[float]:
    key = (task, teacher, seeds.start, seeds.stop)
    if key not in cache:
        cache[key] = [round(float(x), 4) for x in episode_scores(evaluate(task, controller=teacher, seeds=seeds))]
    return cache[key]


def score_run(task: str, algo: str, seed: int, callback: int, recipe: str, first_seed: int, episodes: int,
              cache: dict[tuple[str, str, int, int], list[float]]) -> dict[str, Any]:
    """One run's record: its and its teacher's per-episode scores on ``first_seed ..``."""
    folder = run_dir(task, algo, seed, recipe, callback)
    runs = RunFolder.find(folder, algo, task) if folder.exists() else []
    if not runs:
        raise SystemExit(f"{task} {algo} seed {seed}: no run in {folder} (train it with benchmarks/residual.py)")
    run = runs[-1]
    seeds = range(first_seed, first_seed + episodes)
    start = time.perf_counter()
    agent = [round(float(x), 4) for x in episode_scores(evaluate_agent(run.path, task, episodes, first_seed))]
    teacher = teacher_of(task, algo, recipe)
    t = _teacher_scores(task, teacher, seeds, cache)
    return {"task": task, "algo": algo, "seed": seed, "recipe": recipe, "callback_episodes": callback,
            "run": str(run.path),
            "seeds": f"{seeds.start}-{seeds.stop - 1}", "teacher": teacher, "agent_scores": agent,
            "teacher_scores": t, "wall_s": round(time.perf_counter() - start, 1)}


def _recipe(record: dict[str, Any]) -> str:
    return str(record.get("recipe", RECIPE))


def report(records: list[dict[str, Any]]) -> list[str]:
    rows = ["# Residual agents against their teacher on 100 more episodes (issue 29)", "",
            "Written by `benchmarks/residual_wide.py`. Each run and its teacher on the same episodes (seeds in the "
            "table; never used for training, periodic evaluation, a pilot or a choice). Difference: the mean of "
            "the per-episode differences agent - teacher, with its 95 % interval (1.96 standard errors). Lost / "
            f"won: episodes where the agent is more than {JAM_GAP} below / above the teacher (a jam: a ball left "
            "away from its place).", "",
            "| task | recipe | algorithm | seed | run (callback episodes) | episodes | agent | teacher | "
            "agent - teacher (95 % interval) | lost | won | agent's worst episode |",
            "|---|---|---|---:|---|---|---:|---:|---|---:|---:|---:|"]
    for r in sorted(records, key=lambda r: (r["task"], _recipe(r), r["algo"], r["seed"], r["callback_episodes"])):
        a, t = r["agent_scores"], r["teacher_scores"]
        p = paired(a, t)
        first = int(r["seeds"].split("-")[0])
        worse, better = losses(a, t, first)
        rows.append(f"| {r['task']} | {_recipe(r)} | {r['algo']} | {r['seed']} | {r['callback_episodes']} | "
                    f"{r['seeds']} | "
                    f"{np.mean(a):.4f} | {r['teacher']} {np.mean(t):.4f} | {p['mean']:+.4f} "
                    f"({p['mean'] - p['half_width']:+.4f} to {p['mean'] + p['half_width']:+.4f}) | {len(worse)} | "
                    f"{len(better)} | {min(a):.3f} |")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", nargs="*", default=[], metavar="TASK:ALGO:SEED")
    parser.add_argument("--callback-episodes", type=int, default=20,
                        help="which runs of benchmarks/residual.py (their callback episodes; default 20)")
    parser.add_argument("--recipe", default=RECIPE, choices=RESIDUAL_RECIPES)
    parser.add_argument("--first-seed", type=int, default=FIRST_SEED)
    parser.add_argument("--episodes", type=int, default=EPISODES)
    parser.add_argument("--report", action="store_true", help="the table from the records only")
    args = parser.parse_args()
    if args.callback_episodes < 1 or args.episodes < 2 or args.first_seed < 0:
        parser.error("--callback-episodes >= 1, --episodes >= 2 and --first-seed >= 0")
    if args.first_seed < HELD_OUT_SEEDS.stop and args.first_seed + args.episodes > HELD_OUT_SEEDS.start:
        held = f"{HELD_OUT_SEEDS.start}-{HELD_OUT_SEEDS.stop - 1}"
        parser.error(f"the episodes must not overlap the held-out seeds {held}")
    records = _load()
    cache: dict[tuple[str, str, int, int], list[float]] = {}
    for r in records:
        start, stop = (int(x) for x in r["seeds"].split("-"))
        cache[(r["task"], r["teacher"], start, stop + 1)] = r["teacher_scores"]
    for spec in args.runs if not args.report else []:
        try:
            task, algo, seed = spec.split(":")
            key = (task, algo, int(seed), args.callback_episodes, args.recipe)
        except ValueError:
            parser.error(f"--runs takes TASK:ALGO:SEED, got {spec!r}")
        rec = score_run(*key, args.first_seed, args.episodes, cache)
        records = [r for r in records
                   if (r["task"], r["algo"], r["seed"], r["callback_episodes"], _recipe(r)) != key] + [rec]
        atomic_write_text(RECORDS, yaml.safe_dump(records, sort_keys=False, width=120))
        print(f"{spec}: agent {np.mean(rec['agent_scores']):.4f}, teacher {np.mean(rec['teacher_scores']):.4f} "
              f"in {rec['wall_s'] / 60:.1f} min", flush=True)
    save_table(report(records), "residual_wide")


if __name__ == "__main__":
    main()
