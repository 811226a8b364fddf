"""make train's fused Adam against SB3's default Adam on the main job (issue 31): the same learning, less wall time?

``make train TASK=shaping`` (its default recipe, ``residual-arrangement``: 30,000 env steps) is trained twice per
algorithm and seed, at the same time, one run per core: arm ``fused`` as ``make train`` runs it now (torch's fused
Adam, :mod:`tasks.policies.optimizers`) and arm ``sb3-adam`` with the entry's ``optimizer_kwargs=dict(fused=False)``
(SB3's default Adam, what every earlier record trained with). The two runs of a pair share the machine's load, so
their wall times compare; each final model is scored on the held-out episodes (seeds 1000-1019, deterministic) beside
its teacher, as ``make train`` prints at its end. Seeds 0-2 are the declared ones; nothing here is tuned.

Run: ``.venv/bin/python benchmarks/optimizer_check.py pair --algo sac --seed 0`` (both arms at once; the same
command resumes a stopped pair), ``... run --arm fused --algo sac --seed 0`` (one arm), ``... report`` (the table,
``benchmarks/results/optimizer_check.md``). Runs under ``logs/optimizer_check/``; records
``benchmarks/results/optimizer_check_runs/<arm>-<algo>-<seed>.yml``.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parent.parent
TASK = "shaping"
STEPS = 30_000
EPISODES, FIRST_SEED = 20, 1000
LOGS = ROOT / "logs" / "optimizer_check"
RECORDS = ROOT / "benchmarks" / "results" / "optimizer_check_runs"
TABLE = "optimizer_check"
#: the same runs' records in the residual benchmark (benchmarks/residual.py, trained with SB3's Adam)
RESIDUAL_RECORDS = ROOT / "benchmarks" / "results" / "residual_runs" / "residual-arrangement"
ARMS = ("fused", "sb3-adam")


def overrides(arm: str, algo: str) -> dict[str, Any]:
    """The hyperparameters over the task's default entry: none for ``fused`` (make train's default); for
    ``sb3-adam`` the entry's ``policy_kwargs`` with ``optimizer_kwargs=dict(fused=False)``."""
    if arm == "fused":
        return {}
    from tasks.catalogue.configs import load_hyperparams, parse_python_literal
    from tasks.catalogue.recipes import recipe_conf_file
    from tasks.catalogue.tasks import get_task

    _, conf = recipe_conf_file(TASK, algo)
    kwargs = load_hyperparams(algo, get_task(TASK).gym_id, conf).get("policy_kwargs", {})
    kwargs = parse_python_literal(kwargs) if isinstance(kwargs, str) else dict(kwargs)
    return {"policy_kwargs": {**kwargs, "optimizer_kwargs": {"fused": False}}}


def record_path(arm: str, algo: str, seed: int) -> Path:
    return RECORDS / f"{arm}-{algo}-{seed}.yml"


def run(arm: str, algo: str, seed: int) -> dict[str, Any]:
    """Train (or resume) one arm's run and write its record; returns it (an existing record as it is). The
    record's ``policy_kwargs`` are the entry's with the arm's overrides (make train's fused default is added when
    the model is built, so the ``fused`` arm's show none)."""
    path = record_path(arm, algo, seed)
    if path.exists():
        return yaml.safe_load(path.read_text())
    from tasks.catalogue.recipes import default_recipe, entry_teacher
    from tasks.evaluation.evaluate import evaluate
    from tasks.training.agent import evaluate_agent
    from tasks.training.run_folder import RunFolder, atomic_write_text
    from tasks.training.train import train_to

    folder = train_to(LOGS / arm / algo / f"seed_{seed}", TASK, algo, seed, STEPS, hyper_overrides=overrides(arm, algo),
                      progress_bar=False, rerun=False)
    rf = RunFolder.open(folder)
    seeds = range(FIRST_SEED, FIRST_SEED + EPISODES)
    agent = evaluate_agent(folder, episodes=EPISODES, first_seed=FIRST_SEED)
    teacher = entry_teacher(rf.read_hyper())
    timing = rf.read_timing()
    record = {"arm": arm, "task": TASK, "recipe": default_recipe(TASK, algo), "algo": algo, "seed": seed,
              "steps": int(timing["num_timesteps"]), "wall_s": round(float(timing["wall_s"]), 1),
              "sessions": len(timing.get("segments", [])),
              "policy_kwargs": str(rf.read_hyper().get("policy_kwargs", {})),
              "episodes": f"{EPISODES} (seeds {seeds.start}-{seeds.stop - 1})",
              "score": round(float(agent["normalised_score"]), 4), "teacher": teacher,
              "teacher_score": round(float(evaluate(TASK, controller=teacher, seeds=seeds)["normalised_score"]), 4),
              "load_1min_at_end": round(os.getloadavg()[0], 2), "run": str(folder.relative_to(ROOT))}
    RECORDS.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, yaml.safe_dump(record, sort_keys=False))
    print(yaml.safe_dump(record, sort_keys=False), flush=True)
    return record


def pair(algo: str, seed: int) -> None:
    """Both arms of ``algo`` and ``seed`` at once, one process each (one torch thread each)."""
    env = {**os.environ, "OMP_NUM_THREADS": "1"}
    procs = [subprocess.Popen([sys.executable, __file__, "run", "--arm", arm, "--algo", algo, "--seed", str(seed)],
                              env=env, cwd=ROOT) for arm in ARMS]
    codes = [p.wait() for p in procs]
    if any(codes):
        raise SystemExit(f"pair {algo} seed {seed}: exit codes {codes}")


def report() -> list[str]:
    from benchmarks.table import save_table

    rows = ["`make train TASK=shaping` (recipe residual-arrangement, 30,000 env steps) with make train's fused Adam "
            "and with SB3's default Adam (`optimizer_kwargs=dict(fused=False)`), the two runs of a seed at the same "
            "time, one per core, one torch thread each (`benchmarks/optimizer_check.py`); held-out score on seeds "
            "1000-1019 beside the teacher's on the same episodes. Wall time: training only (the run folder's "
            "timing.yml). The committed records were trained at commit 1db578b, before make train's critics "
            "skipped the actor loss's weight gradients (tasks/policies/constant_critic.py: the same updates, so "
            "the same scores; both arms have them in a run made since).", "",
            "| algorithm | seed | fused Adam: wall | SB3's Adam: wall | fused / SB3 wall | fused: score | SB3's Adam: "
            "score | the residual benchmark's record (SB3's Adam) | teacher |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    ratios: dict[str, list[float]] = {}
    for algo in ("sac", "ddpg"):
        for seed in (0, 1, 2):
            recs = {arm: (yaml.safe_load(record_path(arm, algo, seed).read_text())
                          if record_path(arm, algo, seed).exists() else None) for arm in ARMS}
            if not all(recs.values()):
                continue
            f, s = recs["fused"], recs["sb3-adam"]
            ratio = f["wall_s"] / s["wall_s"]
            ratios.setdefault(algo, []).append(ratio)
            old = RESIDUAL_RECORDS / f"{TASK}-{algo}-{seed}.yml"
            recorded = f"{yaml.safe_load(old.read_text())['score']:.4f}" if old.exists() else "-"
            rows.append(f"| {algo.upper()} | {seed} | {f['wall_s'] / 60:.1f} min | {s['wall_s'] / 60:.1f} min | "
                        f"{ratio:.2f}x | {f['score']:.4f} | {s['score']:.4f} | {recorded} | {f['teacher_score']:.4f} |")
    for algo, values in ratios.items():
        rows.append(f"| {algo.upper()} | mean of {len(values)} | | | {np.mean(values):.2f}x "
                    f"({min(values):.2f} - {max(values):.2f}) | | | | |")
    save_table(rows, TABLE)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    one = sub.add_parser("run")
    one.add_argument("--arm", choices=ARMS, required=True)
    for p in (one, sub.add_parser("pair")):
        p.add_argument("--algo", choices=("sac", "ddpg"), required=True)
        p.add_argument("--seed", type=int, required=True)
    sub.add_parser("report")
    args = parser.parse_args()
    if args.command == "run":
        from tasks.training.threads import set_threads

        set_threads(1)
        run(args.arm, args.algo, args.seed)
    elif args.command == "pair":
        pair(args.algo, args.seed)
    else:
        report()


if __name__ == "__main__":
    main()
