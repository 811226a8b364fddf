"""HER-SAC against plain SAC on ``position`` (issue 28 section 7): wall time to the learning table's target.

Each arm trains SAC on the ``position`` task with its zoo entry: ``her`` the recipe
``zoo_configs/recipes/her/sac.yml`` (:class:`magman_env.goal.GoalPosition`, ``HerReplayBuffer``), ``scratch`` the
plain ``zoo_configs/sac.yml`` entry; both normalise observations and share every other hyperparameter. Every
``--eval-every`` env steps (default 5000) training pauses and the live model is scored by the harness
(:func:`tasks.evaluation.evaluate.evaluate`, deterministic, the run's live VecNormalize statistics) on 20 check episodes
(seeds 3000-3019: never training, callback or held-out seeds); when it meets the target there, the model is
scored on the held-out episodes (seeds 1000-1019) and that score is the result, so the stopping point is never
chosen on the held-out seeds. (Records of protocol 1, the first runs, checked the target on the held-out seeds
themselves; the report marks them.) The target is the learning table's for ``position``: success >= 95 % and
median final distance <= 2 mm. Wall time counts the training only (``model.learn``), not the evaluations; the
steps to the target are reported beside it, since wall time depends on what else the machine runs (each
evaluation records the load average).

Run: ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/her.py run --arm her --seed 0`` (``--steps`` at most
50,000, default 50,000; ``--full`` trains on after the target). A run's record,
``benchmarks/results/her_runs/<arm>/seed_<k>.yml``, is rewritten after every evaluation; its state (model,
replay buffer, VecNormalize statistics, monitor) in ``logs/her/<arm>/seed_<k>/``, so running the same command
again continues it from its last evaluation. ``benchmarks/her.py report`` writes ``benchmarks/results/her.md``.
Seeds: 0, 1 and 2 are the declared ones (0 the shipped); pilots use 2000 and up. Env seeds as make train's
(:func:`tasks.training.train.env_seed`).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tasks.errors import UsageError
from tasks.training.run_folder import atomic_write_text
from tasks.training.seeds import DECLARED_SEEDS, PILOT_SEEDS_FROM, is_pilot

ROOT = Path(__file__).resolve().parent.parent

TASK = "position"


@dataclass(frozen=True)
class Arm:
    """What one arm trains: ``algo`` with ``task``'s entry of the zoo file ``conf_file``, with ``overrides`` on
    its hyperparameters (validated as a zoo entry's)."""

    conf_file: Path
    algo: str = "sac"
    overrides: Mapping[str, Any] = field(default_factory=dict)
    label: str = ""
    #: (env steps, learning rate): from that step on, the learning rate is this one (a step drop, fixed in
    #: advance; the run's chunks restart SB3's schedule progress at every check, so a zoo schedule cannot do it)
    lr_after: tuple[int, float] | None = None
    #: the target counts as met at the ``confirm``-th check in a row that meets it (1: the first that does); a
    #: stricter stopping rule on the same check episodes, for arms whose first pass was a lucky 19 of 20
    confirm: int = 1
    #: (success rate, median final distance in m) a check must reach to count: the target itself by default; a
    #: stricter one leaves a margin for the check episodes' luck (the held-out episodes are judged on the target)
    check_target: tuple[float, float] | None = None


# SB3's HerReplayBuffer (the recipe's) named explicitly: the arm's records were measured with it
ARMS = {"her": Arm(ROOT / "zoo_configs" / "recipes" / "her" / "sac.yml",
                   overrides={"replay_buffer_class": "HerReplayBuffer"}, label="HER-SAC"),
        "scratch": Arm(ROOT / "zoo_configs" / "sac.yml", label="SAC")}
RESULTS = ROOT / "benchmarks" / "results"
RECORDS = RESULTS / "her_runs"
TABLE = RESULTS / "her.md"
STATE = ROOT / "logs" / "her"
HELD_OUT = range(1000, 1020)
#: the episodes the target is checked on during a run (disjoint from training, callback and held-out seeds)
CHECK = range(3000, 3020)
#: pilots only (``validate=True``): a second set of episodes scored at every check, standing in for the held-out
#: ones when a stopping rule is chosen on pilot runs (so the held-out episodes never choose it)
VALIDATION = range(4000, 4020)
#: 1: the target checked on the held-out seeds (the first records); 2: on CHECK, confirmed on the held-out seeds
PROTOCOL = 2
TARGET_SUCCESS = 0.95
TARGET_MEDIAN_ERROR = 0.002  # m
MAX_STEPS = 50_000


def check_seed(seed: int) -> int:
    if seed not in DECLARED_SEEDS and not is_pilot(seed):
        raise UsageError(f"seed {seed}: the declared seeds are {', '.join(map(str, DECLARED_SEEDS))} and pilot "
                         f"seeds are {PILOT_SEEDS_FROM} and up")
    return seed


def record_path(arm: str, seed: int, records: Path = RECORDS) -> Path:
    return Path(records) / arm / f"seed_{seed}.yml"


def meets(success_rate: float, median_error: float) -> bool:
    """The learning table's ``position`` target: success >= 95 % and median final distance <= 2 mm."""
    return success_rate >= TARGET_SUCCESS - 1e-9 and median_error <= TARGET_MEDIAN_ERROR


def held_out(model: Any, make_env: Any, seeds: range = HELD_OUT) -> dict[str, Any]:
    """The live model's success rate and median final distance (m) on ``seeds`` (deterministic actions)."""
    from tasks.evaluation.evaluate import evaluate

    summary = evaluate(TASK, model=model, seeds=seeds, make_env=make_env)
    finals = [float(e["final_loss"]) for e in summary["episodes_detail"]]
    return {"success_rate": float(summary["success_rate"]), "median_error_m": float(np.median(finals))}


def run(arm: str, seed: int, steps: int = MAX_STEPS, eval_every: int = 5000, full: bool = False,
        state_root: Path = STATE, records: Path = RECORDS, hyper_overrides: dict[str, Any] | None = None,
        env_overrides: dict[str, Any] | None = None, seeds: range = CHECK,
        arms: Mapping[str, Arm] = ARMS, validate: bool = False) -> dict[str, Any]:
    """Train arm ``arm`` (of ``arms``) with ``seed`` to ``steps`` env steps (or to the target, unless ``full``),
    scoring it every ``eval_every`` steps; continues a run whose state exists. Returns the record. ``validate``
    (pilot seeds only): every check also scores the ``VALIDATION`` episodes, kept as the entry's ``validation``."""
    from tasks.catalogue.configs import algo_class, task_hyperparams, validate_hyperparams
    from tasks.training.envs import EnvFactory
    from tasks.training.threads import set_threads
    from tasks.training.train import build_model, env_seed

    if arm not in arms:
        raise UsageError(f"unknown arm {arm!r}; valid: {', '.join(arms)}")
    check_seed(seed)
    if validate and not is_pilot(seed):
        raise UsageError(f"seed {seed}: validation scores are for pilot runs (seeds {PILOT_SEEDS_FROM} and up)")
    if not 1 <= steps <= MAX_STEPS or eval_every < 1:
        raise UsageError(f"steps must be 1..{MAX_STEPS} and eval_every >= 1 (got {steps}, {eval_every})")
    set_threads(1)
    spec = arms[arm]
    algo = spec.algo
    hyper = {**task_hyperparams(algo, TASK, spec.conf_file), **spec.overrides, **(hyper_overrides or {})}
    hyper = validate_hyperparams(algo, hyper, f"arm {arm}")
    factory = EnvFactory(TASK, hyper, dict(env_overrides or {}))
    state = Path(state_root) / arm / f"seed_{seed}"
    path = record_path(arm, seed, records)
    record: dict[str, Any] = yaml.safe_load(path.read_text()) if path.exists() and (state / "model.zip").exists() \
        else {}
    done = int(record.get("steps", 0))
    if record and int(record.get("eval_every", eval_every)) != eval_every:
        raise UsageError(f"{arm} seed {seed} was checked every {record['eval_every']} steps; continue it with "
                         f"--eval-every {record['eval_every']} (got {eval_every})")
    if record and done >= steps and (record.get("to_target") or not full):
        return record
    state.mkdir(parents=True, exist_ok=True)
    stats = None
    if done:
        from tasks.training.envs import load_normalizer

        stats = load_normalizer(state / "vecnormalize.pkl") if (state / "vecnormalize.pkl").exists() else None
        if stats is not None:
            stats.training = True
    venv = factory.normalized(factory.make_vec(env_seed(seed, "train", done), state, append=bool(done)), stats=stats)
    if done:
        model = algo_class(algo).load(state / "model.zip", env=venv, device="cpu")  # HER: the buffer's env
        model.load_replay_buffer(state / "replay_buffer.pkl")
    else:
        model = build_model(algo, hyper, venv, seed, None)
        record = {"task": TASK, "algo": algo, "arm": arm, "seed": seed,
                  "conf_file": str(Path(spec.conf_file).relative_to(ROOT)),
                  "hyper_overrides": {**spec.overrides, **(hyper_overrides or {})},
                  "env_overrides": dict(env_overrides or {}),
                  "protocol": PROTOCOL, "eval_every": eval_every,
                  "target": f"success >= {TARGET_SUCCESS:.0%} and median final distance <= "
                            f"{TARGET_MEDIAN_ERROR * 1e3:g} mm on check seeds {seeds.start}-{seeds.stop - 1}, "
                            f"then scored on held-out seeds {HELD_OUT.start}-{HELD_OUT.stop - 1}",
                  "steps": 0, "wall_s": 0.0, "to_target": None, "evaluations": []}
    wall = float(record["wall_s"])
    if spec.lr_after is not None:
        record["lr_after"] = list(spec.lr_after)
    if spec.confirm > 1:
        record["confirm"] = spec.confirm
    if spec.check_target is not None:
        record["check_target"] = list(spec.check_target)

    def counts(entry: Mapping[str, Any]) -> bool:
        if spec.check_target is None:
            return meets(entry["success_rate"], entry["median_error_m"])
        rate, error = spec.check_target
        return entry["success_rate"] >= rate - 1e-9 and entry["median_error_m"] <= error

    passes = 0  # checks in a row, up to the last one recorded, that met the target
    for entry in record["evaluations"]:
        passes = passes + 1 if counts(entry) else 0
    while done < steps:
        chunk = min(eval_every - done % eval_every, steps - done)
        if spec.lr_after is not None:
            drop_at, late_rate = spec.lr_after
            if done >= drop_at:
                _set_learning_rate(model, late_rate)
            else:
                chunk = min(chunk, drop_at - done)
        start = time.perf_counter()
        model.learn(chunk, reset_num_timesteps=False, progress_bar=False)
        wall += time.perf_counter() - start
        done = int(model.num_timesteps)
        start = time.perf_counter()
        score = held_out(model, factory.make, seeds)
        entry = {"steps": done, "wall_s": round(wall, 1), **score, "eval_wall_s": round(time.perf_counter() - start, 1),
                 "load_avg_1min": round(os.getloadavg()[0], 2)}
        if validate:
            entry["validation"] = held_out(model, factory.make, VALIDATION)
        record["evaluations"].append(entry)
        record["steps"], record["wall_s"] = done, round(wall, 1)
        record["steps_per_s"] = round(done / wall, 1) if wall else None
        passes = passes + 1 if counts(score) else 0
        if record["to_target"] is None and passes >= spec.confirm:
            record["to_target"] = {"steps": done, "wall_s": round(wall, 1)}
            record["held_out"] = held_out(model, factory.make, HELD_OUT)  # the result, never a stopping rule
        model.save(state / "model.zip")
        model.save_replay_buffer(state / "replay_buffer.pkl")
        if model.get_vec_normalize_env() is not None:
            model.get_vec_normalize_env().save(str(state / "vecnormalize.pkl"))
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(path, yaml.safe_dump(record, sort_keys=False))
        print(f"{arm} seed {seed}: {done} steps, {wall:.0f} s: success {score['success_rate']:.0%}, median "
              f"{score['median_error_m'] * 1e3:.2f} mm", flush=True)
        if record["to_target"] is not None and not full:
            break
    venv.close()
    return record


def _set_learning_rate(model: Any, rate: float) -> None:
    """Every later update of ``model`` (an SB3 off-policy algorithm) at learning rate ``rate``."""
    from stable_baselines3.common.utils import get_schedule_fn

    model.learning_rate = rate
    model.lr_schedule = get_schedule_fn(rate)


def score_text(score: dict[str, Any]) -> str:
    """``success, median error`` of a check or held-out score, as the tables print it."""
    return f"{score['success_rate']:.0%}, {score['median_error_m'] * 1e3:.2f} mm"


def fmt_minutes(seconds: float | None) -> str:
    return "-" if seconds is None else f"{seconds / 60:.1f} min"


def report(records: Path = RECORDS, table: Path = TABLE) -> str:
    """The table of every record under ``records``, written to ``table``; returns its text."""
    lines = ["# HER-SAC against plain SAC on position (issue 28 section 7)", "",
             "Generated by `benchmarks/her.py report` from `benchmarks/results/her_runs/`. Target: the learning "
             f"table's, success >= {TARGET_SUCCESS:.0%} and median final distance <= {TARGET_MEDIAN_ERROR * 1e3:g} "
             f"mm, checked every 5,000 env steps on check episodes (seeds {CHECK.start}-{CHECK.stop - 1}) and then "
             f"scored on the held-out episodes (seeds {HELD_OUT.start}-{HELD_OUT.stop - 1}). Protocol 1 records (the "
             "first runs) checked the target on the held-out seeds themselves, so their stopping point was chosen "
             "on them: read them as pilots. Wall time is training only (evaluations excluded), on a shared 2-core "
             "machine: compare it only between runs of similar load (the load average column); the steps are "
             "load-free.", "",
             "| arm | seed | protocol | steps to target | wall time to target | held-out score at the target | "
             "last check (steps: success, median error) | training steps/s | mean load |",
             "|---|---|---|---|---|---|---|---|---|"]
    for path in sorted(Path(records).glob("*/seed_*.yml")):
        r = yaml.safe_load(path.read_text())
        evals = r.get("evaluations") or []
        last = evals[-1] if evals else None
        hit = r.get("to_target")
        protocol = int(r.get("protocol", 1))
        held = r.get("held_out")
        held_text = (score_text(held) if held else
                     ("as checked (protocol 1)" if hit and protocol == 1 else "-"))
        lines.append(
            f"| {r['arm']} | {r['seed']} | {protocol} | {hit['steps']:,} | {fmt_minutes(hit['wall_s'])} | "
            f"{held_text} |" if hit else
            f"| {r['arm']} | {r['seed']} | {protocol} | not reached in {r['steps']:,} | - | - |")
        lines[-1] += (f" {last['steps']:,}: {score_text(last)} |"
                      if last else " - |")
        load = np.mean([e["load_avg_1min"] for e in evals]) if evals else float("nan")
        lines[-1] += f" {r.get('steps_per_s') or '-'} | {load:.1f} |"
    lines += ["", "Over the declared seeds (protocol 2 records only: their stopping point was not chosen on the "
              "held-out episodes):", "", "| arm | seeds | reached the target | steps to target, mean (min - max) | "
              "held-out success, mean | held-out median error, mean |", "|---|---|---|---|---|---|"]
    for arm in sorted(ARMS):
        rs = [yaml.safe_load(p.read_text()) for p in sorted((Path(records) / arm).glob("seed_*.yml"))]
        rs = [r for r in rs if int(r.get("protocol", 1)) == PROTOCOL and r["seed"] in DECLARED_SEEDS]
        hits = [r for r in rs if r.get("to_target")]
        steps = [r["to_target"]["steps"] for r in hits]
        held = [r["held_out"] for r in hits if r.get("held_out")]
        lines.append(f"| {arm} | {', '.join(str(r['seed']) for r in rs) or '-'} | {len(hits)} of {len(rs)} | " + (
            f"{np.mean(steps):,.0f} ({min(steps):,} - {max(steps):,})" if steps else "-") + " | " + (
            f"{np.mean([h['success_rate'] for h in held]):.0%} | "
            f"{np.mean([h['median_error_m'] for h in held]) * 1e3:.2f} mm |" if held else "- | - |"))
    text = "\n".join(lines) + "\n"
    table.write_text(text)
    return text


def command_line(argv: list[str] | None, description: str, arms: Mapping[str, Arm], train: Any, write: Any,
                 table: Path, steps: int, eval_every: int, full: bool = False) -> int:
    """``run --arm A --seed K [--steps N] [--eval-every N] [--full]`` (``train(arm, seed, steps, eval_every[,
    full])``, then the table) or ``report`` (``write()``, printed); a :class:`UsageError` is one line, exit 2."""
    parser = argparse.ArgumentParser(description=description)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("run", help="train one arm and seed to the target (continues its state)")
    p.add_argument("--arm", required=True, choices=list(arms))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--steps", type=int, default=steps)
    p.add_argument("--eval-every", type=int, default=eval_every)
    if full:
        p.add_argument("--full", action="store_true", help="train on after the target is met")
    p.add_argument("--validate", action="store_true",
                   help=f"pilots: score episodes {VALIDATION.start}-{VALIDATION.stop - 1} at every check too")
    sub.add_parser("report", help=f"write {table.relative_to(ROOT)}")
    args = parser.parse_args(argv)
    try:
        if args.command == "run":
            train(args.arm, args.seed, args.steps, args.eval_every, *([args.full] if full else []),
                  validate=args.validate)
        print(write())
    except UsageError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


def main(argv: list[str] | None = None) -> int:
    return command_line(argv, __doc__.split("\n\n")[0], ARMS, run, report, TABLE, MAX_STEPS, 5000, full=True)


if __name__ == "__main__":
    raise SystemExit(main())
