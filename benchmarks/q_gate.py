"""The Q-filter against the dip below the teacher (issue 29's no-collapse rule): each seed trained twice, with the
residual recipe and with ``residual-gated`` (the same entry plus ``q_gate=True``), at the same time, both with 20
scored episodes per periodic evaluation. The gate filters only the deterministic action, so the two runs of a seed
are one training (checked here on their monitor files: every training episode's return and length equal) whose
periodic evaluations and held-out score are read with the filter off and on.

    B=".venv/bin/python benchmarks/residual.py --callback-episodes 20"
    $B --recipe residual --run shaping-hier-real ddpg 2018 &
    $B --recipe residual-gated --run shaping-hier-real ddpg 2018      # both at once, one per core
    .venv/bin/python benchmarks/q_gate.py        # the table, from the two records of each seed

Writes ``benchmarks/results/q_gate.md`` and its figure ``q_gate.png``; the monitor check of each pair is kept in
``q_gate.yml`` beside it (the run folders are not committed), so a fresh clone writes the same table.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmarks import residual as rb  # noqa: E402
from tasks.training.seeds import is_pilot  # noqa: E402
from tasks.yaml_io import load_file  # noqa: E402

GATED = "residual-gated"
EPISODES = rb.REMEASURED_EPISODES
TABLE = rb.TABLE.parent / "q_gate.md"
CHECKS = rb.TABLE.parent / "q_gate.yml"
FIGURE = rb.TABLE.parent / "q_gate.png"


def _monitor(run: Path) -> np.ndarray | None:
    """Every training episode's (return, length) of the run folder under ``run``, or None where it is not here."""
    files = sorted(run.glob("**/*.monitor.csv"))
    if not files:
        return None
    rows = [np.loadtxt(f, delimiter=",", skiprows=2, usecols=(0, 1), ndmin=2) for f in files]
    return np.concatenate(rows)


def same_training(task: str, algo: str, seed: int) -> bool | None:
    """Whether the two runs of a seed trained the same episodes (returns and lengths equal), from their run folders
    where they are here, else from :data:`CHECKS`; None where neither knows."""
    key = f"{task}-{algo}-{seed}"
    checks: dict[str, Any] = load_file(CHECKS) if CHECKS.exists() else {}
    plain = _monitor(rb.run_dir(task, algo, seed, rb.RECIPE, EPISODES))
    gated = _monitor(rb.run_dir(task, algo, seed, GATED, EPISODES))
    if plain is not None and gated is not None:
        same = bool(plain.shape == gated.shape and np.array_equal(plain, gated))
        if checks.get(key, {}).get("same") != same or checks[key].get("episodes") != len(plain):
            checks[key] = {"same": same, "episodes": int(len(plain))}
            CHECKS.write_text(yaml.safe_dump(checks, sort_keys=True))
        return same
    return checks.get(key, {}).get("same")


#: callback episodes the final filtered agent is played on to count how often its filter passes the residual
RATE_EPISODES = 5


def play_rate(task: str, algo: str, seed: int) -> dict[str, float] | None:
    """How often the final filtered agent of a seed plays its residual (the filter passes it) over the first
    :data:`RATE_EPISODES` of its callback episodes, the median Q gap min Q(s, r) - min Q(s, 0) (normalised reward
    units) and the mean |r| (of the residual's range); from the run folder where it is here (then kept in
    :data:`CHECKS`), else from :data:`CHECKS`; None where neither has it."""
    from tasks.evaluation.evaluate import evaluate
    from tasks.policies import residual_policy
    from tasks.training.agent import Agent
    from tasks.training.train import env_seed

    key = f"{task}-{algo}-{seed}"
    checks: dict[str, Any] = load_file(CHECKS) if CHECKS.exists() else {}
    if "play_rate" in checks.get(key, {}):
        return checks[key]["play_rate"]
    runs = sorted(rb.run_dir(task, algo, seed, GATED, EPISODES).glob(f"{algo}/*_*/timing.yml"))
    if not runs:
        return None
    agent = Agent.open(runs[-1].parent)
    gaps: list[float] = []
    sizes: list[float] = []
    gap = residual_policy.q_gap

    def counted(critic: Any, obs: Any, action: Any) -> Any:  # the filter's own gap, recorded as it is used
        out = gap(critic, obs, action)
        gaps.extend(out[:, 0].tolist())
        sizes.extend(action.abs().mean(dim=1).tolist())
        return out

    first = env_seed(seed, "score")
    residual_policy.q_gap = counted
    try:
        evaluate(task, model=agent.load_model(), seeds=range(first, first + RATE_EPISODES),
                 make_env=agent.factory(None, None).make)
    finally:
        residual_policy.q_gap = gap
    g = np.asarray(gaps)
    rate = {"decisions": int(len(g)), "passed": round(float((g > 0).mean()), 4),
            "median_gap": round(float(np.median(g)), 6), "mean_abs_residual": round(float(np.mean(sizes)), 5)}
    checks.setdefault(key, {})["play_rate"] = rate
    CHECKS.write_text(yaml.safe_dump(checks, sort_keys=True))
    return rate


def _after_warmup(record: dict[str, Any]) -> list[tuple[int, float]]:
    """:func:`_curve` after the warm-up, rounded as the table prints it."""
    return [(t, round(v, 4)) for t, v in _curve(record) if t > rb.WARMUP]


def pairs() -> list[tuple[dict[str, Any], dict[str, Any]]]:
    """(filter off, filter on) records of every seed that has both, pilots after the declared seeds."""
    gated = {(r["task"], r["algo"], r["seed"]): r for r in rb._records(GATED, EPISODES)}
    plain = {(r["task"], r["algo"], r["seed"]): r for r in rb._records(rb.RECIPE, EPISODES)}
    keys = sorted(set(gated) & set(plain), key=lambda k: (k[0], k[1], is_pilot(k[2]), k[2]))
    return [(plain[k], gated[k]) for k in keys]


def figure() -> Path | None:
    """Each seed's periodic score minus its teacher's, filter off (solid) and on (dashed), with the rule's band."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not (both := pairs()):
        return None
    fig, ax = plt.subplots(figsize=(7, 4))
    for p, g in both:
        label = f"{p['task']} {p['algo']} seed {p['seed']}"
        line, = ax.plot(*zip(*_curve(p), strict=True), marker="o", ms=3, label=f"{label}, filter off")
        ax.plot(*zip(*_curve(g), strict=True), marker="s", ms=3, ls="--", color=line.get_color(),
                label=f"{label}, filter on")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.axhline(-rb.COLLAPSE_MARGIN, color="k", ls="--", lw=0.6)
    ax.axvline(rb.WARMUP, color="grey", lw=0.8, ls=":")
    ax.set_xlabel("env steps (decisions)")
    ax.set_ylabel(f"periodic score minus the teacher's ({EPISODES} callback episodes)", fontsize=8)
    ax.set_title("Q-filter off and on, one training each (dashed line: the no-collapse band)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(FIGURE, dpi=110)
    plt.close(fig)
    return FIGURE


def _curve(record: dict[str, Any]) -> list[tuple[int, float]]:
    """Every periodic evaluation's score minus the teacher's on the same episodes."""
    curve = record["curve"]
    return [(int(t), float(s) - float(curve["teacher_score"]))
            for t, s in zip(curve["timesteps"], curve["mean_score"], strict=True)]


def rows() -> list[str]:
    out = ["| task | algorithm | seed | one training | teacher, callback episodes | minus the teacher after the "
           "warm-up, filter off (env steps: value) | the same, filter on | worst, off / on | no collapse, off / on | "
           "held out: off / on / teacher | final agent: residual passed (median Q gap; mean abs residual) |",
           "|---|---|---:|---|---:|---|---|---|---|---|---|"]
    for p, g in pairs():
        key = (p["task"], p["algo"], p["seed"])
        same = same_training(*key)
        curves = [_after_warmup(r) for r in (p, g)]
        worst = [min(v for _, v in c) for c in curves]
        verdict = ["held" if -w <= rb.COLLAPSE_MARGIN else "**fell**" for w in worst]
        text = [", ".join(f"{t // 1000}k: {v:+.3f}" for t, v in c) for c in curves]
        label = {True: "yes", False: "**no**", None: "-"}[same]
        out.append(f"| {key[0]} | {key[1]}{' (pilot)' if is_pilot(key[2]) else ''} | {key[2]} | {label} | "
                   f"{p['curve']['teacher_score']:.3f} | {text[0]} | {text[1]} | {worst[0]:+.3f} / {worst[1]:+.3f} | "
                   f"{verdict[0]} / {verdict[1]} | {p['score']:.4f} / {g['score']:.4f} / {p['teacher_score']:.4f} | "
                   f"{_rate_text(key)} |")
    return out


def _rate_text(key: tuple[str, str, int]) -> str:
    rate = play_rate(*key)
    if rate is None:
        return "-"
    return (f"{rate['passed']:.0%} of {rate['decisions']} decisions ({rate['median_gap']:+.4f}; "
            f"{rate['mean_abs_residual']:.4f})")


def summary() -> str:
    """The filter's effect over the seeds: the mean worst dip and the mean held-out score, off and on."""
    if not (both := pairs()):
        return ""
    worst = np.array([[min(v for _, v in _after_warmup(r)) for r in pair] for pair in both])
    held = np.array([[r["score"] for r in pair] for pair in both])
    better = int((worst[:, 1] > worst[:, 0]).sum())
    return (f"\nOver {len(both)} seeds the worst periodic evaluation after the warm-up is, on the mean, "
            f"{-worst[:, 0].mean():.4f} below the teacher with the filter off and {-worst[:, 1].mean():.4f} with it on "
            "(higher with it on in "
            f"{better} of {len(both)}); the held-out score {held[:, 0].mean():.4f} off, {held[:, 1].mean():.4f} on.\n")


def report() -> str:
    return ("# The Q-filter against the dip below the teacher (issue 29)\n\n"
            "Each seed trained once with recipe `residual` and once with `residual-gated` (its entry plus "
            "`q_gate=True`: the deterministic residual played only where the critics, their minimum, rate it above "
            "the teacher's own action), at the same time, one per core; 20 scored callback episodes per periodic "
            "evaluation (seeds 40000 + seed ...); held out: 20 episodes, seeds 1000-1019, deterministic. One "
            "training: the two runs' training episodes (return and length, every one) are equal, so the columns are "
            "one trained agent read with the filter off and on. No collapse: no periodic evaluation after the first "
            f"10 % of the budget more than {rb.COLLAPSE_MARGIN} below the teacher on the same episodes. Pilot seeds "
            "(2000+) are marked. The last column: the final filtered agent played on the first "
            f"{RATE_EPISODES} of its callback episodes, how often the filter passed its residual, the median of "
            "min Q(s, r) - min Q(s, 0) (normalised reward units) and the mean |r| (of the residual's range). Written "
            "by `benchmarks/q_gate.py`; figure: [q_gate.png](q_gate.png).\n\n"
            + "\n".join(rows()) + "\n" + summary())


def main() -> int:
    TABLE.write_text(report())
    figure()
    print(TABLE.read_text())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
