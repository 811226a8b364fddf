"""Ablations of issue 29's recipes: one suspect or one part changed per variant, on pilot seeds.

Each study trains one (task, recipe, algorithm) with the recipe's hyperparameters plus each variant's, on pilot
seeds (2000 and up: never the declared 0-2 and never the held-out episodes 1000-1019), evaluates every
``eval_freq`` steps on the run's own callback episodes (normalised score kept in ``evaluations.npz``), and scores
the final model on the pilot episodes 2000-2019 beside the study's reference on the same episodes:

- ``finetune-collapse``: why fine-tuning collapsed (the issue's "find and fix; measure each suspect"). The
  ``finetune`` recipe on ``shaping-hier-mean`` starts SAC from the shipped no-dynamics agent
  (``benchmarks/agents/shaping-nodyn/scratch/sac``) for 10,000 decisions; its seed 0 fell from the unchanged
  transfer to 0.695 held out. Reference: the unchanged transfer (the same actor before any RL step).
  ``recipe``: as it is; ``ent_coef="auto"`` there keeps the agent's learned entropy weight (0.0506: SB3's
  ``load`` keeps it, so the issue's first suspect, a weight starting at SB3's 1.0, is not what the recipe did),
  the actor held 2,000 decisions while the agent's critics (learned without dynamics) relearn its value;
  ``ent-0.001``: the weight started at 0.001 (:func:`tasks.training.train.fine_tune_model` sets it);
  ``warm5k``: the actor held 5,000 decisions (the critics' suspect); ``lr1e-4``: a third of the learning rate.
- ``residual-parts``: what the demonstration share, LayerNorm critics and a decaying pull do on top of the
  ``residual`` recipe (DDPG on ``mixing-nodyn``, 30,000 steps, where the teacher is not the optimum: 0.880).
  Reference: the teacher (the arrangement controller) on the same episodes.
- ``residual-jam``: mixing-hier at 16 sub-steps, where the teacher (the arrangement planner) leaves a ball stuck
  60-80 mm from its place in 3 of the 20 held-out episodes (benchmarks/results/headroom.md: 0.840 played
  against 0.880 at its destination); the recipe's residual, 0.1 of a decision's 5 mm reach, cannot push a
  stuck ball aside. ``scale-1``: the residual bounded by the whole reach; ``scale-1-cost-0-pull-decay``: that,
  no residual cost, and the pull toward the teacher decayed to 0 over the 10k steps after the warm-up.
- ``residual-mined``: the same task, 60,000 decisions, with half of the training and check episodes replaying one
  where the teacher jams (``benchmarks/jam_seeds.py``, training seeds from 200,000; the pilot episodes stay the
  task's own). The scale-1 residual of ``residual-jam`` (the residual cost 2, the pull 10) plus: ``mined``: that
  only; ``mined-ou``: Ornstein-Uhlenbeck exploration (std 0.3 of the residual's range), a push held over many
  decisions as a stuck ball needs; ``mined-ou-pull-decay``: that, and the pull decayed to 0 after the warm-up;
  ``mined-ou-pull-1``: OU exploration and a pull of 1 throughout (between the pull that holds the agent at its
  teacher and none, which collapsed).
- ``residual-reach``: whether the residual's parameterisation holds the agent at its teacher (every part of
  ``residual-parts`` ended at the teacher's score, the residual near zero). Same task and recipe;
  ``cost-0``: no residual cost in the reward (the recipe subtracts 2.0 x mean(r^2) per step);
  ``scale-0.3``: the residual bounded by 0.3 of the half-range in place of 0.1; ``cost-0-scale-0.3``: both;
  ``free``: both and no pull of the actor toward the teacher (``teacher_pull`` 0 in place of 10).

Run: ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/ablation.py --study finetune-collapse --variants recipe
ent-0.001 --seed 2000`` (a recorded variant is skipped; an unfinished run resumes from its checkpoint);
``--report`` writes ``benchmarks/results/ablation.md`` from the records in ``benchmarks/results/ablation/``.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tasks.errors import UsageError
from tasks.paths import RESULTS_DIR, ROOT
from tasks.training.run_folder import RunFolder, atomic_write_text
from tasks.training.seeds import PILOT_SEEDS_FROM, is_pilot
from tasks.yaml_io import load_file

PILOT_EPISODES, PILOT_FIRST_SEED = 20, 2000
LOG_DIR = ROOT / "logs" / "ablation"
RECORDS = RESULTS_DIR / "ablation"
TABLE = RESULTS_DIR / "ablation.md"
TRANSFERRED = ROOT / "benchmarks" / "agents" / "shaping-nodyn" / "scratch" / "sac"


def _transfer_reference(study: Study) -> tuple[str, float]:
    """The shipped no-dynamics agent on the study's task, unchanged (the fine-tuning run's start)."""
    from tasks.training.agent import evaluate_agent

    summary = evaluate_agent(TRANSFERRED, task=study.task, episodes=PILOT_EPISODES, first_seed=PILOT_FIRST_SEED)
    return "unchanged transfer", round(float(summary["normalised_score"]), 4)


def _teacher_reference(study: Study) -> tuple[str, float]:
    """The controller the recipe's entry learns from, on the pilot episodes."""
    from tasks.catalogue.configs import load_hyperparams
    from tasks.catalogue.recipes import RECIPES, entry_teacher
    from tasks.catalogue.tasks import get_task
    from tasks.evaluation.evaluate import evaluate

    hyper = load_hyperparams(study.algo, get_task(study.task).gym_id, RECIPES[study.recipe].conf_file(study.algo))
    teacher = entry_teacher(hyper)
    if teacher is None:
        raise UsageError(f"study {study.name}: recipe {study.recipe} has no teacher")
    seeds = range(PILOT_FIRST_SEED, PILOT_FIRST_SEED + PILOT_EPISODES)
    return f"teacher {teacher}", round(float(evaluate(study.task, controller=teacher, seeds=seeds)
                                             ["normalised_score"]), 4)


@dataclass(frozen=True)
class Study:
    """One (task, recipe, algorithm) and its variants: hyperparameters over the recipe's entry."""

    name: str
    task: str
    recipe: str
    algo: str
    steps: int
    variants: dict[str, dict[str, Any]]
    reference: Callable[[Study], tuple[str, float]] = field(compare=False)
    eval_freq: int = 1_000
    eval_episodes: int = 5


_PARTS = {"replay_buffer_class": "tasks.policies.teacher_buffer.TeacherMixReplayBuffer",
          "replay_buffer_kwargs": "dict(demo_transitions=10000, demo_fraction=0.25)"}
_WARMUP = {"tasks.training.callbacks.ActorWarmup": {"steps": 10000}}
_DECAY = {"callback": [_WARMUP, {"tasks.training.callbacks.TeacherPullDecay": {"start": 10000, "steps": 10000}}]}
_NORM = {"policy_kwargs": "dict(net_arch=[64, 64], teacher_pull=10.0, critic_layer_norm=True)"}  # DDPG's entry + LN


def _residual(scale: float, cost: float) -> dict[str, Any]:
    """The residual recipe's wrapper on mixing-nodyn (the arrangement teacher) with ``scale`` and ``cost``."""
    return {"env_wrapper": [{"magman_env.residual.ResidualAction": {"teacher": "arrangement", "scale": scale,
                                                                    "residual_cost": cost}}]}

def _hier_residual(scale: float, cost: float) -> dict[str, Any]:
    """The residual recipe's wrapper on mixing-hier (the arrangement planner) with ``scale`` and ``cost``."""
    return {"env_wrapper": [{"magman_env.residual.ResidualAction": {"teacher": "arrangement-planner",
                                                                    "scale": scale, "residual_cost": cost}}]}


JAM_SEEDS = RESULTS_DIR / "jam_seeds.yml"  # benchmarks/jam_seeds.py: training seeds where the teacher jams


def _mined(share: float, scale: float, cost: float) -> dict[str, Any]:
    """:func:`_hier_residual` with a ``share`` of the unseeded resets (training and periodic checks) replaying an
    episode where the teacher jams (:class:`magman_env.wrappers.ReplayStarts` on the seeds of ``JAM_SEEDS``)."""
    seeds = load_file(JAM_SEEDS)["seeds"] if JAM_SEEDS.exists() else []
    inner = _hier_residual(scale, cost)["env_wrapper"]
    return {"env_wrapper": [{"magman_env.wrappers.ReplayStarts": {"seeds": seeds, "share": share}}, *inner]}


_OU = {"noise_type": "ornstein-uhlenbeck", "noise_std": 0.3}  # exploration that holds a push over many decisions


STUDIES = {s.name: s for s in (
    Study("finetune-collapse", "shaping-hier-mean", "finetune", "sac", 10_000, {
        "recipe": {},
        "ent-0.001": {"ent_coef": "auto_0.001"},
        "warm5k": {"actor_warmup": 5000},
        "lr1e-4": {"learning_rate": 1e-4},
    }, _transfer_reference),
    Study("residual-parts", "mixing-nodyn", "residual", "ddpg", 30_000, {
        "recipe": {},
        "demo-share": dict(_PARTS),
        "layer-norm": dict(_NORM),
        "pull-decay": dict(_DECAY),
        "all-three": {**_PARTS, **_NORM, **_DECAY},
    }, _teacher_reference, eval_freq=5_000),
    Study("residual-reach", "mixing-nodyn", "residual", "ddpg", 30_000, {
        "recipe": {},
        "cost-0": _residual(0.1, 0.0),
        "scale-0.3": _residual(0.3, 2.0),
        "cost-0-scale-0.3": _residual(0.3, 0.0),
        "free": {**_residual(0.3, 0.0), "policy_kwargs": "dict(net_arch=[64, 64], teacher_pull=0.0)"},
    }, _teacher_reference, eval_freq=5_000),
    Study("residual-jam", "mixing-hier", "residual", "ddpg", 30_000, {
        "scale-1": _hier_residual(1.0, 2.0),
        "scale-1-cost-0-pull-decay": {**_hier_residual(1.0, 0.0), **_DECAY},
    }, _teacher_reference, eval_freq=5_000),
    Study("residual-mined", "mixing-hier", "residual", "ddpg", 60_000, {
        "mined-ou": {**_mined(0.5, 1.0, 2.0), **_OU},
        "mined": _mined(0.5, 1.0, 2.0),
        "mined-ou-pull-decay": {**_mined(0.5, 1.0, 2.0), **_OU, **_DECAY},
        "mined-ou-pull-1": {**_mined(0.5, 1.0, 2.0), **_OU,
                            "policy_kwargs": "dict(net_arch=[64, 64], teacher_pull=1.0)"},
    }, _teacher_reference, eval_freq=5_000),
)}


def record_path(study: str, variant: str, seed: int, records: Path = RECORDS) -> Path:
    return Path(records) / study / f"{variant}-{seed}.yml"


def _final_ent_coef(run: RunFolder, algo: str) -> float | None:
    """The entropy weight a SAC run ended with (``exp(log_ent_coef)``); None for other algorithms."""
    if algo != "sac":
        return None
    from stable_baselines3 import SAC

    log = getattr(SAC.load(run.model, device="cpu"), "log_ent_coef", None)
    return None if log is None else round(float(log.detach().exp().item()), 5)


def run_variant(study: Study, variant: str, seed: int, log_dir: Path = LOG_DIR,
                records: Path = RECORDS) -> dict[str, Any]:
    """Train (or resume) one variant on one pilot seed, score it and the study's reference, write its record."""
    from tasks.training.agent import evaluate_agent
    from tasks.training.train import train_to

    if not is_pilot(seed):
        raise UsageError(f"seed {seed}: ablations run on pilot seeds (>= {PILOT_SEEDS_FROM})")
    if variant not in study.variants:
        raise UsageError(f"study {study.name} has no variant {variant!r}; valid: {', '.join(study.variants)}")
    path = record_path(study.name, variant, seed, records)
    if path.exists():
        print(f"{study.name} {variant} seed {seed}: recorded, skipped", flush=True)
        return load_file(path)
    run_path = train_to(Path(log_dir) / study.name / f"{variant}-{seed}", study.task, study.algo, seed, study.steps,
                        recipe=study.recipe, hyper_overrides=study.variants[variant] or None, progress_bar=False,
                        rerun=False, eval_freq=study.eval_freq, eval_episodes=study.eval_episodes)
    run = RunFolder.open(run_path)
    timing = run.read_timing()
    if int(timing.get("num_timesteps", 0)) < study.steps:
        raise UsageError(f"{study.name} {variant} seed {seed}: stopped at {timing.get('num_timesteps')} of "
                         f"{study.steps} steps")
    score = evaluate_agent(run.path, episodes=PILOT_EPISODES, first_seed=PILOT_FIRST_SEED)
    label, reference = study.reference(study)
    with np.load(run.evaluations) as ev:
        scores = [round(float(x), 4) for x in ev["scores"].mean(axis=1)] if "scores" in ev.files else []
        curve = {"timesteps": [int(t) for t in ev["timesteps"]], "mean_score": scores}
    record = {"study": study.name, "variant": variant, "seed": seed, "task": study.task, "recipe": study.recipe,
              "algo": study.algo, "hyperparameters": study.variants[variant], "steps": study.steps,
              "wall_s": round(float(timing.get("wall_s", 0.0)), 1),
              "episodes": f"{PILOT_EPISODES} (pilot seeds {PILOT_FIRST_SEED}-{PILOT_FIRST_SEED + PILOT_EPISODES - 1})",
              "score": round(float(score["normalised_score"]), 4), "reference": label,
              "reference_score": reference, "final_ent_coef": _final_ent_coef(run, study.algo), "curve": curve}
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, yaml.safe_dump(record, sort_keys=False, width=120))
    print(f"{study.name} {variant} seed {seed}: {record['score']} ({label} {reference})", flush=True)
    return record


def _short(value: Any) -> Any:
    """``value`` with every list longer than six items written as its first three and a count (the seed lists)."""
    if isinstance(value, dict):
        return {k: _short(v) for k, v in value.items()}
    if isinstance(value, list):
        if len(value) > 6 and all(isinstance(v, int) for v in value):
            return f"[{', '.join(map(str, value[:3]))}, ... ({len(value)} seeds)]"
        return [_short(v) for v in value]
    return value


def _changed(hyper: dict[str, Any]) -> str:
    if not hyper:
        return "nothing (the recipe)"
    return "; ".join(f"{k}={_short(v)}" for k, v in hyper.items()).replace("|", "/")


def report(records: Path = RECORDS) -> str:
    lines = ["# Ablations (issue 29)", "",
             "Each study: one (task, recipe, algorithm), one suspect or part changed per variant, trained on pilot "
             "seeds (never the declared 0-2, never the held-out 1000-1019). Final model scored on the pilot "
             f"episodes {PILOT_FIRST_SEED}-{PILOT_FIRST_SEED + PILOT_EPISODES - 1} beside the study's reference on "
             "the same episodes; the worst periodic score is over the run's own callback episodes. Written by "
             "`benchmarks/ablation.py --report`; what each study asks is in its docstring."]
    for name, study in STUDIES.items():
        rs = [load_file(p) for p in sorted((Path(records) / name).glob("*.yml"))]
        lines += ["", f"## {name}: {study.task}, recipe {study.recipe}, {study.algo.upper()}, {study.steps:,} steps",
                  ""]
        if not rs:
            lines.append("No variant run yet.")
            continue
        lines += ["| variant | changed | seed | reference | final score | change | worst periodic score | "
                  "final entropy weight | wall |", "|---|---|---:|---|---:|---:|---:|---:|---:|"]
        order = list(study.variants)
        for r in sorted(rs, key=lambda r: (order.index(r["variant"]) if r["variant"] in order else 99, r["seed"])):
            worst = min(r["curve"]["mean_score"]) if r["curve"]["mean_score"] else None
            ent = "-" if r.get("final_ent_coef") is None else f"{r['final_ent_coef']:.4g}"
            lines.append(f"| {r['variant']} | {_changed(r['hyperparameters'])} | {r['seed']} | {r['reference']} "
                         f"{r['reference_score']:.3f} | {r['score']:.3f} | {r['score'] - r['reference_score']:+.3f} | "
                         f"{'-' if worst is None else f'{worst:.3f}'} | {ent} | {r['wall_s'] / 60:.1f} min |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--study", choices=sorted(STUDIES))
    parser.add_argument("--variants", nargs="+", default=[])
    parser.add_argument("--seed", type=int, default=PILOT_SEEDS_FROM)
    parser.add_argument("--report", action="store_true")
    args = parser.parse_args(argv)
    if args.variants and not args.study:
        parser.error("--variants needs --study")
    for variant in args.variants:
        run_variant(STUDIES[args.study], variant, args.seed)
        TABLE.write_text(report())
    if args.report or args.variants:
        TABLE.write_text(report())
        print(TABLE.read_text())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
