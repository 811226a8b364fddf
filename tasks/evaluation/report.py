"""Reports in the source's style (seed appendix B), only better: learning curves as the running mean of the
last 10 episode rewards with the band between the lowest and highest seed, labelled like "SAC (3x256)",
success-rate curves from the periodic evaluations, and a Markdown table of final score, spread, speed and
wall time. ``make report STUDY=<name>`` (an Optuna study) or ``--runs`` over run folders.
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np
import yaml

from tasks.errors import Parser, UsageError
from tasks.training.run_folder import LOG_DIR, RunFolder

WINDOW = 10  # episodes in the running mean (seed chapter 4)


def monitor_curve(run: Path) -> tuple[np.ndarray, np.ndarray]:
    """(cumulative env steps at each episode end, running mean of the last 10 episode rewards)."""
    rows = np.genfromtxt(run / "0.monitor.csv", delimiter=",", skip_header=2, usecols=(0, 1), ndmin=2)
    if rows.size == 0:
        return np.zeros(0), np.zeros(0)
    rewards, lengths = rows[:, 0], rows[:, 1]
    steps = np.cumsum(lengths)
    kernel = np.ones(WINDOW)
    sums = np.convolve(rewards, kernel)[: len(rewards)]
    counts = np.minimum(np.arange(1, len(rewards) + 1), WINDOW)
    return steps, sums / counts


def success_curve(run: Path) -> tuple[np.ndarray, np.ndarray]:
    data = np.load(run / "evaluations.npz")
    if "successes" in data and len(data["successes"]):
        succ = data["successes"]
    else:
        succ = np.zeros((len(data["timesteps"]), 1))
    return data["timesteps"], succ.mean(axis=1)


def band(curves: list[tuple[np.ndarray, np.ndarray]], points: int = 100) -> tuple[np.ndarray, ...]:
    """Curves of several seeds on a common step grid: (steps, mean, low, high)."""
    curves = [c for c in curves if len(c[0])]
    if not curves:
        return (np.zeros(0),) * 4
    end = min(c[0][-1] for c in curves)
    start = max(c[0][0] for c in curves)
    grid = np.linspace(start, end, points) if end > start else np.array([end])
    ys = np.array([np.interp(grid, x, y) for x, y in curves])
    return grid, ys.mean(axis=0), ys.min(axis=0), ys.max(axis=0)


def runs_from_study(study_name: str, storage: str | None, log_dir: Path) -> dict[str, list[Path]]:
    """The run folders of a study's complete trials, grouped by label; :class:`UsageError` naming the
    studies there are when ``study_name`` is not one of them."""
    from optuna.trial import TrialState

    from tasks.sweeps.sweep import load_study_checked

    study = load_study_checked(study_name, storage, log_dir)
    groups: dict[str, list[Path]] = defaultdict(list)
    for t in study.get_trials(states=(TrialState.COMPLETE,)):
        label = t.user_attrs.get("label", f"trial {t.number}")
        extra = {k: v for k, v in t.params.items() if k not in ("algo", "net_arch")}
        if extra:
            label += " " + ", ".join(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}" for k, v in extra.items())
        groups[label] += [Path(r) for r in t.user_attrs.get("runs", [])]
    return dict(groups)


def runs_from_folders(folders: list[str]) -> dict[str, list[Path]]:
    """Run folders grouped by algorithm and architecture (and by task when they are of several tasks, so
    runs of different tasks never share a curve)."""
    from tasks.sweeps.sweep import arch_label

    runs = [RunFolder.open(f) for f in folders]
    tasks = {run.read_args()["task"] for run in runs}
    groups: dict[str, list[Path]] = defaultdict(list)
    for run in runs:
        args = run.read_args()
        net = (run.read_hyper().get("policy_kwargs") or {}).get("net_arch")
        label = arch_label(args["algo"], net)
        groups[f"{args['task']}: {label}" if len(tasks) > 1 else label].append(run.path)
    return dict(groups)


def harness_columns(runs: list[Path], episodes: int) -> str:
    """Success rate, final loss and normalised score of the final models by the evaluation harness."""
    if episodes <= 0:
        return "| - | - | - |"
    from tasks.training.agent import evaluate_run

    results = [r for r in (evaluate_run(run, range(episodes)) for run in runs) if r is not None]
    if not results:
        return "| - | - | - |"
    success = np.mean([r["success_rate"] for r in results])
    loss = np.mean([r["final_loss"] for r in results])
    scores = [r["normalised_score"] for r in results if "normalised_score" in r]
    score = f"{np.mean(scores):.3f}" if scores else "-"
    return f"| {success:.0%} | {loss:.4g} | {score} |"


def render(groups: dict[str, list[Path]], out: Path, title: str, harness_episodes: int = 5) -> Path:
    """Write ``rewards.png``, ``success.png`` and ``table.md`` into ``out``; returns the table path. The table
    also scores each final model with the evaluation harness over ``harness_episodes`` fixed seeds."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    rows = ["| run | seeds | final score (mean) | spread (min - max) | success | steps/s (with evaluations) | "
            "wall time [s] | harness: success | harness: final loss | normalised score |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    fig_r, ax_r = plt.subplots(figsize=(7, 4.2))
    fig_s, ax_s = plt.subplots(figsize=(7, 4.2))
    for label, runs in sorted(groups.items()):
        x, mean, low, high = band([monitor_curve(r) for r in runs])
        if len(x):
            (line,) = ax_r.plot(x, mean, label=label)
            ax_r.fill_between(x, low, high, color=line.get_color(), alpha=0.25, linewidth=0)
        xs, ms, ls, hs = band([success_curve(r) for r in runs], points=50)
        if len(xs):
            (line,) = ax_s.plot(xs, ms, label=label)
            ax_s.fill_between(xs, ls, hs, color=line.get_color(), alpha=0.25, linewidth=0)
        finals = [float(np.mean(np.load(r / "evaluations.npz")["results"][-1])) for r in runs]
        successes = [success_curve(r)[1][-1] for r in runs]
        timing = [yaml.safe_load((r / "timing.yml").read_text()) for r in runs]
        wall = sum(t["wall_s"] for t in timing)
        sps = sum(t["num_timesteps"] for t in timing) / wall if wall else float("nan")
        rows.append(f"| {label} | {len(runs)} | {np.mean(finals):.3f} | {min(finals):.3f} - {max(finals):.3f} | "
                    f"{np.mean(successes):.0%} | {sps:,.0f} | {wall:,.1f} " + harness_columns(runs, harness_episodes))
    for ax, ylabel, fig, name in ((ax_r, f"episode reward (running mean of {WINDOW})", fig_r, "rewards.png"),
                                  (ax_s, "evaluation success rate", fig_s, "success.png")):
        ax.set_xlabel("environment steps")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
    table = out / "table.md"
    table.write_text(f"# {title}\n\n" + "\n".join(rows) + "\n")
    return table


def main(argv: list[str] | None = None) -> None:
    parser = Parser(prog="report", description="Render learning curves and a table for a study or runs.")
    parser.add_argument("--study", default=None)
    parser.add_argument("--storage", default=None)
    parser.add_argument("--runs", nargs="*", default=None)
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument("--episodes", type=int, default=5, help="harness episodes per final model (0: none)")
    args = parser.parse_args(argv)
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    if bool(args.study) == bool(args.runs):
        parser.error("give --study NAME (STUDY=) or --runs FOLDER [FOLDER ...] (RUNS=), not both")
    if args.episodes < 0:
        parser.error(f"--episodes must be >= 0 (got {args.episodes})")
    groups = runs_from_study(args.study, args.storage, args.log_dir) if args.study else runs_from_folders(args.runs)
    if not groups or not any(groups.values()):
        raise UsageError(f"nothing to report: {'study ' + args.study if args.study else 'the runs'} has no "
                         "complete trials")
    out = args.out or args.log_dir / "reports" / (args.study or "runs")
    table = render(groups, out, args.study or "runs", args.episodes)
    print(table.read_text())
    print(f"figures: {out / 'rewards.png'}, {out / 'success.png'}")
