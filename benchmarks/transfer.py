"""Transfer (issue 13): planners trained without dynamics, scored unchanged on the full dynamics.

Run: ``.venv/bin/python benchmarks/transfer.py [--episodes 20] [--first-seed 1000] [--algos sac ddpg]``. Every
shipped no-dynamics agent (``benchmarks/agents/<task>/<recipe>/<algo>``, the learning benchmark's seed-0 model) is
scored by the harness on its own task and, unchanged, on the hierarchical tasks built on it (coils mode with
dynamics: planner -> PID -> allocator, ``tasks.catalogue.tasks.HIER_WRAPPERS``), next to the gradient-flow planner
through the same hierarchy. A missing agent is listed as not shipped. Prints a Markdown table, saved to
``benchmarks/results/transfer.md``.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

from benchmarks.table import save_table  # noqa: E402
from tasks.catalogue.tasks import get_task  # noqa: E402
from tasks.evaluation.evaluate import default_controller, evaluate  # noqa: E402
from tasks.training.agent import agent_dir, evaluate_agent  # noqa: E402
from tasks.training.threads import set_threads  # noqa: E402

#: (the no-dynamics task the planner is trained on / its recipe, the hierarchical task, issue 13's target
#: normalised score)
TRANSFERS: tuple[tuple[str, str, float], ...] = (
    ("shaping-nodyn/scratch", "shaping-hier", 0.85),
    ("shaping-nodyn/scratch", "shaping-hier-real", 0.75),
    ("mixing-nodyn/scratch", "mixing-hier", 0.65),
    # the relation set policy taught by DAgger on the gradient planner (tasks/policies/demonstrations.py)
    ("shaping-nodyn/dagger", "shaping-hier", 0.85),
    ("shaping-nodyn/dagger", "shaping-hier-real", 0.75),
    ("mixing-nodyn/dagger", "mixing-hier", 0.65),
    ("mixing-nodyn/dagger-pairs", "mixing-hier", 0.65),
    # one policy taught over a range of counts (VariableObjects), here at the hierarchical task's count
    ("shaping-5to20-nodyn/dagger", "shaping-hier", 0.85),
    ("shaping-5to20-nodyn/dagger", "shaping-hier-real", 0.75),
    ("mixing-4to20-nodyn/dagger-pairs", "mixing-hier", 0.65),
)


def own_score(folder: Path, episodes: int, first_seed: int, n_objects: int | None = None) -> float:
    """The agent's normalised score on its own task (with ``n_objects`` present: a policy taught over a range of
    counts, at the hierarchical task's count): the learning benchmark's ``score.yml`` when it was scored on these
    episodes at that count, else scored now."""
    import yaml

    shipped = yaml.safe_load((folder / "score.yml").read_text()) if (folder / "score.yml").is_file() else {}
    if (shipped.get("episodes"), shipped.get("first_seed"), shipped.get("params"),
            shipped.get("n_objects")) == (episodes, first_seed, {}, n_objects):
        return float(shipped["normalised_score"])
    return float(evaluate_agent(folder, None, episodes, first_seed, n_objects=n_objects)["normalised_score"])


def variable_count(source: str, task: str) -> int | None:
    """The count ``source``'s agent is scored at on its own task: ``task``'s object count when ``source`` draws
    its count per episode (a :class:`~magman_env.wrappers.VariableObjects` task), else None (its own)."""
    if not any(name == "VariableObjects" for name, _ in get_task(source.split("/")[0]).wrappers):
        return None
    env = get_task(task).make()
    try:
        return int(env.unwrapped.n_total)
    finally:
        env.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--first-seed", type=int, default=1000)
    parser.add_argument("--algos", nargs="*", default=["sac", "ddpg"])
    args = parser.parse_args()
    set_threads(1)
    seeds = range(args.first_seed, args.first_seed + args.episodes)
    rows = [f"Shipped seed-0 agents, deterministic, {args.episodes} episodes (seeds {seeds[0]}-{seeds[-1]}); "
            "normalised score (L0 - L_final) / (L0 - L_opt). An agent taught over a range of counts is scored on its "
            "own task at the hierarchical task's count.", "",
            "| trained on | agent | its own task | hierarchical task (unchanged) | target | met | planner "
            "through the hierarchy |", "|---|---|---:|---|---:|---|---:|"]
    references: dict[str, float] = {}
    for source, task, target in TRANSFERS:
        if task not in references:
            ref = evaluate(task, default_controller(get_task(task)), seeds=seeds)
            references[task] = float(ref["normalised_score"])
        count = variable_count(source, task)
        for algo in args.algos:
            folder = agent_dir(*source.split("/"), algo)
            if not folder.is_dir():
                rows.append(f"| {source} | {algo.upper()} | not shipped | {task}: - | {target:g} | - | "
                            f"{references[task]:.3f} |")
                continue
            own = own_score(folder, args.episodes, args.first_seed, count)
            there = evaluate_agent(folder, task, args.episodes, args.first_seed)["normalised_score"]
            met = "met" if there >= target else "missed"
            rows.append(f"| {source} | {algo.upper()} | {own:.3f} | {task}: {there:.3f} | {target:g} | {met} | "
                        f"{references[task]:.3f} |")
            print(rows[-1], flush=True)
    save_table(rows, "transfer")


if __name__ == "__main__":
    main()
