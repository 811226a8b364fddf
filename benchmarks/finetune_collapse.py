"""Why did fine-tuning collapse? (issue 29, "find and fix why fine-tuning collapsed; measure each suspect")

The ``finetune`` recipe (``zoo_configs/recipes/finetune/sac.yml``, task ``shaping-hier-mean``) starts SAC from the
shipped no-dynamics agent (``benchmarks/agents/shaping-nodyn/scratch/sac``) and trains it through the hierarchy
for 10,000 decisions; its seed 0 fell from the unchanged transfer's score to 0.695 on the held-out episodes. Each
variant below changes one suspect and is trained on a pilot seed (2000 and up, never the held-out 1000-1019),
evaluated every 1,000 decisions on the run's own callback episodes (normalised score kept in
``evaluations.npz``), and its final model scored on the pilot episodes 2000-2019 beside the unchanged transfer
(the same actor before any RL step) on the same episodes:

- ``recipe``: the recipe as it is: ``ent_coef="auto"``, which on a fine-tuning run keeps the agent's learned
  entropy weight (0.0506 for the shipped agent; SB3's ``load`` keeps it, so the issue's first suspect, a weight
  starting at SB3's 1.0, is not what this recipe did), the actor held for the first 2,000 decisions while the
  agent's critics (learned without dynamics) relearn its value (``actor_warmup``);
- ``ent-0.001``: the entropy weight starts at 0.001 (``auto_0.001``, :func:`tasks.training.train.fine_tune_model`
  sets it), a near-deterministic start;
- ``warm5k``: the actor held for 5,000 decisions (the critics' suspect: more time to relearn the value);
- ``lr1e-4``: the learning rate a third of the recipe's (smaller actor and critic steps).

Run: ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/finetune_collapse.py --variants recipe ent-0.001 --seed 2000``
(a variant already recorded is skipped; an unfinished run resumes from its checkpoint); ``--report`` writes
``benchmarks/results/finetune_collapse.md`` from the records in ``benchmarks/results/finetune_collapse/``.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tasks.errors import UsageError
from tasks.paths import RESULTS_DIR, ROOT
from tasks.training.run_folder import RunFolder, atomic_write_text
from tasks.yaml_io import load_file

TASK, RECIPE, ALGO = "shaping-hier-mean", "finetune", "sac"
TRANSFERRED = ROOT / "benchmarks" / "agents" / "shaping-nodyn" / "scratch" / "sac"
STEPS = 10_000  # decisions: the recipe's budget
EVAL_FREQ, EVAL_EPISODES = 1_000, 5
PILOT_EPISODES, PILOT_FIRST_SEED = 20, 2000
PILOT_SEEDS = 2000  # pilots use seeds from here (0 is the declared seed, 1000-1019 the held-out episodes)
#: each variant's hyperparameters over the recipe's (one suspect changed at a time)
VARIANTS: dict[str, dict[str, Any]] = {
    "recipe": {},
    "ent-0.001": {"ent_coef": "auto_0.001"},
    "warm5k": {"actor_warmup": 5000},
    "lr1e-4": {"learning_rate": 1e-4},
}
LOG_DIR = ROOT / "logs" / "finetune_collapse"
RECORDS = RESULTS_DIR / "finetune_collapse"
TABLE = RESULTS_DIR / "finetune_collapse.md"


def record_path(variant: str, seed: int) -> Path:
    return RECORDS / f"{variant}-{seed}.yml"


def _score(summary: dict[str, Any]) -> float:
    return round(float(summary["normalised_score"]), 4)


def run_variant(variant: str, seed: int) -> dict[str, Any]:
    """Train (or resume) one variant on one pilot seed, score it and the unchanged transfer, write its record."""
    from tasks.training.agent import evaluate_agent
    from tasks.training.train import train

    if seed < PILOT_SEEDS:
        raise UsageError(f"seed {seed}: the ablation runs on pilot seeds (>= {PILOT_SEEDS})")
    if record_path(variant, seed).exists():
        print(f"{variant} seed {seed}: recorded, skipped", flush=True)
        return load_file(record_path(variant, seed))
    folder = LOG_DIR / f"{variant}-{seed}"
    runs = RunFolder.find(folder, ALGO, TASK)
    common = {"steps": STEPS, "progress_bar": False, "rerun": False, "eval_freq": EVAL_FREQ,
              "eval_episodes": EVAL_EPISODES}
    if runs and int(runs[-1].read_timing().get("num_timesteps", 0)) >= STEPS and runs[-1].model.exists():
        path = runs[-1].path
    elif runs:
        path = train(None, resume=runs[-1].path, **common)
    else:
        path = train(TASK, ALGO, seed, log_dir=folder, recipe=RECIPE, hyper_overrides=VARIANTS[variant] or None,
                     **common)
    run = RunFolder.open(path)
    timing = run.read_timing()
    if int(timing.get("num_timesteps", 0)) < STEPS:
        raise UsageError(f"{variant} seed {seed}: stopped at {timing.get('num_timesteps')} of {STEPS} decisions")
    score = evaluate_agent(run.path, episodes=PILOT_EPISODES, first_seed=PILOT_FIRST_SEED)
    transfer = evaluate_agent(TRANSFERRED, task=TASK, episodes=PILOT_EPISODES, first_seed=PILOT_FIRST_SEED)
    with np.load(run.evaluations) as ev:
        curve = {"timesteps": [int(t) for t in ev["timesteps"]],
                 "mean_score": [round(float(x), 4) for x in ev["scores"].mean(axis=1)] if "scores" in ev.files
                 else []}
    record = {"variant": variant, "seed": seed, "hyperparameters": VARIANTS[variant], "decisions": STEPS,
              "wall_s": round(float(timing.get("wall_s", 0.0)), 1),
              "episodes": f"{PILOT_EPISODES} (pilot seeds {PILOT_FIRST_SEED}-{PILOT_FIRST_SEED + PILOT_EPISODES - 1})",
              "score": _score(score), "transfer_score": _score(transfer),
              "final_ent_coef": _final_ent_coef(run), "curve": curve}
    RECORDS.mkdir(parents=True, exist_ok=True)
    atomic_write_text(record_path(variant, seed), yaml.safe_dump(record, sort_keys=False, width=120))
    print(f"{variant} seed {seed}: {record['score']} (unchanged transfer {record['transfer_score']})", flush=True)
    return record


def _final_ent_coef(run: RunFolder) -> float | None:
    """The entropy weight the run ended with (SAC's ``exp(log_ent_coef)``), or None for a fixed one."""
    from stable_baselines3 import SAC

    model = SAC.load(run.model, device="cpu")
    log = getattr(model, "log_ent_coef", None)
    return None if log is None else round(float(log.detach().exp().item()), 5)


def report() -> str:
    records = [load_file(p) for p in sorted(RECORDS.glob("*.yml"))]
    lines = ["# Why fine-tuning collapsed (issue 29)", "",
             f"Task `{TASK}`, recipe `{RECIPE}` (SAC from the shipped no-dynamics agent, {STEPS:,} decisions through "
             "the hierarchy), one suspect changed per variant. Final model scored on the pilot episodes "
             f"{PILOT_FIRST_SEED}-{PILOT_FIRST_SEED + PILOT_EPISODES - 1} (never the held-out 1000-1019) beside "
             "the unchanged transfer (the same actor before any RL step) on the same episodes; periodic "
             f"evaluations every {EVAL_FREQ:,} decisions on the run's own {EVAL_EPISODES} callback episodes. "
             "Written by `benchmarks/finetune_collapse.py --report`.", "",
             "| variant | changed | seed | unchanged transfer | final score | change | worst periodic score | "
             "final entropy weight | wall |", "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in records:
        changed = ", ".join(f"{k}={v}" for k, v in r["hyperparameters"].items()) or "nothing (the recipe)"
        worst = min(r["curve"]["mean_score"]) if r["curve"]["mean_score"] else None
        ent = "-" if r["final_ent_coef"] is None else f"{r['final_ent_coef']:.4g}"
        lines.append(f"| {r['variant']} | {changed} | {r['seed']} | {r['transfer_score']:.3f} | {r['score']:.3f} | "
                     f"{r['score'] - r['transfer_score']:+.3f} | {'-' if worst is None else f'{worst:.3f}'} | "
                     f"{ent} | {r['wall_s'] / 60:.1f} min |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--variants", nargs="+", choices=sorted(VARIANTS), default=[])
    parser.add_argument("--seed", type=int, default=PILOT_SEEDS)
    parser.add_argument("--report", action="store_true")
    args = parser.parse_args(argv)
    for variant in args.variants:
        run_variant(variant, args.seed)
        TABLE.write_text(report())
    if args.report or args.variants:
        TABLE.write_text(report())
        print(TABLE.read_text())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
