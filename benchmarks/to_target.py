"""Wall time to a solved ``position`` across algorithms and training settings (issue 31).

Each arm trains one algorithm on ``position`` (1 ball, forces mode) from a zoo entry with a few hyperparameter
overrides: the algorithm (SAC, DDPG, TQC, CrossQ), the replay (HER through :class:`magman_env.goal.GoalPosition`;
SB3's buffer or :class:`tasks.policies.her_buffer.SlimHerReplayBuffer`, the same learning with smaller copies),
the network width and the update-to-data ratio (``train_freq`` env steps per ``gradient_steps`` updates). The
protocol is ``benchmarks/her.py``'s (protocol 2): every ``--eval-every`` env steps (default 2,500) training
pauses and the live model is scored, deterministic, on 20 check episodes (seeds 3000-3019, never training,
callback or held-out seeds); the first time it meets the target there (success >= 95 % and median final
distance <= 2 mm, the learning table's) the model is scored on the held-out episodes (seeds 1000-1019), and
that is the result. Wall time counts training only (``model.learn``, one torch thread), not the checks; each
check records the load average, and the table prints it, since two runs at once on this 2-core machine each
train at about half the rate of one alone.

Run: ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/to_target.py run --arm her-sac-w64 --seed 0`` (``--steps``
at most 50,000, default 30,000); the same command continues a stopped run from its last check. Records:
``benchmarks/results/to_target_runs/<arm>/seed_<k>.yml``; state in ``logs/to_target/``.
``benchmarks/to_target.py report`` writes ``benchmarks/results/to_target.md``. Seeds 0, 1, 2 are the declared
ones; pilots use 2000 and up.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from benchmarks import her
from benchmarks.her import Arm

ROOT = her.ROOT
ZOO = ROOT / "zoo_configs"
HER_CONF = ZOO / "recipes" / "her" / "sac.yml"
RECORDS = ROOT / "benchmarks" / "results" / "to_target_runs"
TABLE = ROOT / "benchmarks" / "results" / "to_target.md"
STATE = ROOT / "logs" / "to_target"
#: issue 31's target: position solved within 3 minutes of training on one core
TARGET_WALL_S = 180.0
W64 = {"policy_kwargs": "dict(net_arch=[64, 64])"}
UTD_HALF = {"train_freq": 2, "gradient_steps": 1}
#: HER storing only the info its rewards read (tasks/policies/her_buffer.py): the same learning, cheaper batches;
#: SB3's own buffer (the her recipe's) named explicitly in the other HER arms
SLIM = {"replay_buffer_class": "tasks.policies.her_buffer.SlimHerReplayBuffer"}
SB3_HER = {"replay_buffer_class": "HerReplayBuffer"}
#: the 2x64 slim arm with torch's fused Adam (one kernel per optimiser step in place of one per tensor)
FUSED_W64_SLIM = {**SLIM, "policy_kwargs": "dict(net_arch=[64, 64], optimizer_kwargs=dict(fused=True))"}

ARMS: dict[str, Arm] = {
    "sac": Arm(ZOO / "sac.yml", "sac", label="SAC (2x256, 1 update per step)"),
    "ddpg": Arm(ZOO / "ddpg.yml", "ddpg", label="DDPG (400-300)"),
    "tqc": Arm(ZOO / "tqc.yml", "tqc", label="TQC (2x256)"),
    "crossq": Arm(ZOO / "crossq.yml", "crossq", label="CrossQ (pi 2x256, qf 2x1024, policy delay 3)"),
    # CrossQ at coil-arena's width (its 2x1024 critics cost 100-160 ms an update here: 30,000 steps would take
    # over an hour); no HER arm for CrossQ: sb3-contrib's CrossQ has no policy for dict observations
    "crossq-qf256": Arm(ZOO / "crossq.yml", "crossq", {"policy_kwargs": "dict(net_arch=dict(pi=[256, 256], "
                                                                        "qf=[256, 256]))"},
                        label="CrossQ (pi 2x256, qf 2x256, policy delay 3)"),
    "her-sac": Arm(HER_CONF, "sac", SB3_HER, label="HER-SAC (2x256, 1 update per step)"),
    "her-sac-w64": Arm(HER_CONF, "sac", {**W64, **SB3_HER}, label="HER-SAC, 2x64"),
    "her-sac-utd0.5": Arm(HER_CONF, "sac", {**UTD_HALF, **SB3_HER}, label="HER-SAC, 1 update per 2 steps"),
    "her-sac-w64-utd0.5": Arm(HER_CONF, "sac", {**W64, **UTD_HALF, **SB3_HER},
                              label="HER-SAC, 2x64, 1 update per 2 steps"),
    "her-sac-slim": Arm(HER_CONF, "sac", SLIM, label="HER-SAC, slim info (2x256)"),
    "her-sac-w64-slim": Arm(HER_CONF, "sac", {**W64, **SLIM}, label="HER-SAC, 2x64, slim info"),
    # pilots toward 3 min on every seed (issue 31): a larger step size on the 2x64 slim arm
    "her-sac-w64-slim-lr1e3": Arm(HER_CONF, "sac", {**W64, **SLIM, "learning_rate": 1e-3},
                                  label="HER-SAC, 2x64, slim info, learning rate 1e-3"),
    # ... and two steadier variants of it (declared seed 1 of lr 1e-3 oscillated between 2 and 5 mm): a batch of
    # 512 (less gradient noise), and gamma 0.95 (a shorter horizon, as goal-reaching HER setups use)
    "her-sac-w64-slim-lr1e3-b512": Arm(HER_CONF, "sac", {**W64, **SLIM, "learning_rate": 1e-3, "batch_size": 512},
                                       label="HER-SAC, 2x64, slim info, learning rate 1e-3, batch 512"),
    "her-sac-w64-slim-lr1e3-g95": Arm(HER_CONF, "sac", {**W64, **SLIM, "learning_rate": 1e-3, "gamma": 0.95},
                                      label="HER-SAC, 2x64, slim info, learning rate 1e-3, gamma 0.95"),
    # learning rate 1e-3 for the first 5,000 steps (where the lr-1e-3 pilots were at 50-100 % success), then
    # the recipe's 3e-4 (its steadier precision); fixed in advance, not triggered by a check
    "her-sac-w64-slim-lr1e3-drop": Arm(HER_CONF, "sac", {**W64, **SLIM, "learning_rate": 1e-3},
                                       label="HER-SAC, 2x64, slim info, learning rate 1e-3 then 3e-4 from 5,000 steps",
                                       lr_after=(5000, 3e-4)),
    # the steady 2x64 slim arm (held out 1.0-1.65 mm) with torch's fused Adam (the same update, one kernel per
    # optimiser step in place of one per tensor: about 7 % more steps/s here), checked every 1,250 steps
    "her-sac-w64-slim-fused": Arm(HER_CONF, "sac", FUSED_W64_SLIM,
                                  label="HER-SAC, 2x64, slim info, fused Adam"),
    # the same, the target counting only at the second check in a row that meets it (its seed 1 met the first
    # check at 19 of 20 episodes and scored 90 % held out; piloted on seeds 2000-2002 before the declared seeds)
    "her-sac-w64-slim-fused-2x": Arm(HER_CONF, "sac", FUSED_W64_SLIM,
                                     label="HER-SAC, 2x64, slim info, fused Adam, two checks in a row", confirm=2),
    # the same, a check counting only at 100 % success and a median of at most 1.5 mm (a margin under the target):
    # chosen on pilots 2003-2005, where every first check meeting it was also met on validation episodes
    # 4000-4019 (100 %, 1.26-1.34 mm), after declared seed 1 of her-sac-w64-slim-fused (first check 95 %, 1.95
    # mm) scored 90 % held out and pilot 2000 of the two-in-a-row arm 90 %, 2.04 mm
    "her-sac-w64-slim-fused-margin": Arm(HER_CONF, "sac", FUSED_W64_SLIM,
                                         label="HER-SAC, 2x64, slim info, fused Adam, check at 100 % and 1.5 mm",
                                         check_target=(1.0, 0.0015)),
    # what the width and the update-to-data ratio do to the margin arm (the her-fast recipe, make train's default
    # on position): its 2x256 networks (the her recipe's width), and one update per 2 env steps (UTD 0.5)
    "her-sac-slim-fused-margin": Arm(HER_CONF, "sac", {**SLIM, "policy_kwargs": "dict(net_arch=[256, 256], "
                                                                                "optimizer_kwargs=dict(fused=True))"},
                                     label="HER-SAC, 2x256, slim info, fused Adam, check at 100 % and 1.5 mm",
                                     check_target=(1.0, 0.0015)),
    "her-sac-w64-slim-fused-margin-utd0.5": Arm(HER_CONF, "sac", {**FUSED_W64_SLIM, **UTD_HALF},
                                                label="HER-SAC, 2x64, slim info, fused Adam, check at 100 % and 1.5 "
                                                      "mm, 1 update per 2 steps",
                                                check_target=(1.0, 0.0015)),
    # the HER recipe's SAC entry trained by TQC (SAC's keys, sb3-contrib's defaults for the quantile critics)
    "her-tqc-w64-slim": Arm(HER_CONF, "tqc", {**W64, **SLIM}, label="HER-TQC, 2x64, slim info"),
}


def run(arm: str, seed: int, steps: int = 30_000, eval_every: int = 2500, full: bool = False,
        **kwargs: Any) -> dict[str, Any]:
    """One arm and seed to the target (``benchmarks/her.py``'s :func:`~benchmarks.her.run` on these arms)."""
    kwargs.setdefault("state_root", STATE)
    kwargs.setdefault("records", RECORDS)
    return her.run(arm, seed, steps, eval_every, full, arms=ARMS, **kwargs)


def _minutes(values: list[float]) -> str:
    if not values:
        return "-"
    return f"{np.mean(values) / 60:.1f} min ({min(values) / 60:.1f} - {max(values) / 60:.1f})"


def report(records: Path = RECORDS, table: Path = TABLE) -> str:
    """One row per arm over its declared seeds (protocol 2), then every run; written to ``table``."""
    lines = ["# Wall time to a solved position (issue 31)", "",
             "Generated by `benchmarks/to_target.py report` from `benchmarks/results/to_target_runs/`. Target: "
             f"success >= {her.TARGET_SUCCESS:.0%} and median final distance <= {her.TARGET_MEDIAN_ERROR * 1e3:g} mm, "
             f"checked every 1,250 or 2,500 env steps (the check column) on check episodes (seeds {her.CHECK.start}-"
             f"{her.CHECK.stop - 1}), then scored on the held-out episodes (seeds {her.HELD_OUT.start}-"
             f"{her.HELD_OUT.stop - 1}); issue 31 asks for it on the held-out episodes within "
             f"{TARGET_WALL_S / 60:.0f} min of training on one core, every seed, so a seed counts as within it only "
             "when its held-out score meets the target too. Wall time is "
             "training only, one torch thread, on a 2-core machine that ran other work: the mean load column says "
             "how much (two training runs at once each run at about half speed), and the steps to the target do "
             "not depend on it.", "",
             "| arm | check every | seeds | reached | steps to target, mean (min - max) | wall to target, mean "
             f"(min - max) | every seed within {TARGET_WALL_S / 60:.0f} min | held-out success / median error at "
             "the target | training steps/s | mean load |",
             "|---|---:|---|---|---|---|---|---|---:|---:|"]
    runs: list[dict[str, Any]] = []
    for arm, spec in ARMS.items():
        rs = [yaml.safe_load(p.read_text()) for p in sorted((Path(records) / arm).glob("seed_*.yml"))]
        runs += rs
        rs = [r for r in rs if r["seed"] in her.DECLARED_SEEDS]
        if not rs:
            lines.append(f"| {spec.label} | - | - | not run | - | - | - | - | - | - |")
            continue
        every = sorted({int(r.get("eval_every", 2500)) for r in rs})
        hits = [r for r in rs if r.get("to_target")]
        steps = [r["to_target"]["steps"] for r in hits]
        walls = [r["to_target"]["wall_s"] for r in hits]
        held = [(r["seed"], r["held_out"]) for r in hits if r.get("held_out")]
        held_ok = len(held) == len(hits) and all(her.meets(h["success_rate"], h["median_error_m"]) for _, h in held)
        within = (len(hits) == len(rs) == len(her.DECLARED_SEEDS) and max(walls) <= TARGET_WALL_S and held_ok)
        loads = [e["load_avg_1min"] for r in rs for e in r.get("evaluations") or []]
        rates = [r["steps_per_s"] for r in rs if r.get("steps_per_s")]
        lines.append(
            f"| {spec.label} | {', '.join(f'{e:,}' for e in every)} | {', '.join(str(r['seed']) for r in rs)} | "
            f"{len(hits)} of {len(rs)} | "
            + (f"{np.mean(steps):,.0f} ({min(steps):,} - {max(steps):,})" if steps else "-")
            + f" | {_minutes(walls)} | "
            + ("yes" if within else "no" + ("" if len(rs) == len(her.DECLARED_SEEDS) else
                                             f" ({len(rs)} of {len(her.DECLARED_SEEDS)} seeds run)")
               + ("" if held_ok else " (held-out score missing)" if len(held) < len(hits)
                  else " (held out below the target)")) + " | "
            + ("; ".join(f"seed {k}: {h['success_rate']:.0%} / {h['median_error_m'] * 1e3:.2f} mm" for k, h in held)
               if held else "-")
            + (f" | {np.mean(rates):.0f} | {np.mean(loads):.1f} |" if rates else " | - | - |"))
    lines += ["", "Every run (pilots on seeds 2000 and up included):", "",
              "| arm | check every | seed | steps to target | wall to target | held out at the target | last check "
              "(steps: success, median error) | steps/s | mean load |", "|---|---:|---:|---|---|---|---|---:|---:|"]
    for r in runs:
        evals = r.get("evaluations") or []
        hit, held, last = r.get("to_target"), r.get("held_out"), evals[-1] if evals else None
        load = np.mean([e["load_avg_1min"] for e in evals]) if evals else float("nan")
        lines.append(
            f"| {ARMS[r['arm']].label} | {int(r.get('eval_every', 2500)):,} | {r['seed']} | "
            + (f"{hit['steps']:,} | {hit['wall_s'] / 60:.1f} min | " if hit else f"not in {r['steps']:,} | - | ")
            + (her.score_text(held) if held else "-") + " | "
            + (f"{last['steps']:,}: {her.score_text(last)}" if last else "-")
            + f" | {r.get('steps_per_s') or '-'} | {load:.1f} |")
    text = "\n".join(lines) + "\n"
    Path(table).write_text(text)
    return text


def main(argv: list[str] | None = None) -> int:
    return her.command_line(argv, __doc__.split("\n\n")[0], ARMS, run, report, TABLE, 30_000, 2500, full=True)


if __name__ == "__main__":
    raise SystemExit(main())
