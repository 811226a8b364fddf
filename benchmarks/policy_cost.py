"""What a set policy costs against the flat MLP (issue 12): parameters and the time of one gradient update.

Run: ``.venv/bin/python benchmarks/policy_cost.py [--updates 200] [--tasks shaping-nodyn position-5]``. For each
task and algorithm, the zoo's flat MLP and ``policy: "SetPolicy"`` (the zoo's set widths, [64, 64]; pooling
"meanmax" and "relation") are built
on the task's env, their buffers filled with 600 env steps, and ``model.train`` timed over ``--updates``
gradient steps (batch 256, one torch thread). Prints a Markdown table, saved to
``benchmarks/results/policy_cost.md``. Run it on a quiet machine: a training run on the other core slows every
row alike.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from table import save_table  # noqa: E402

from tasks.catalogue import get_task  # noqa: E402
from tasks.configs import task_hyperparams, validate_hyperparams  # noqa: E402
from tasks.threads import set_threads  # noqa: E402
from tasks.train import build_model  # noqa: E402

FILL_STEPS = 600
SET_ARCH = [64, 64]


def parameters(module) -> int:  # type: ignore[no-untyped-def]
    return sum(p.numel() for p in module.parameters())


def measure(task: str, algo: str, policy: str, updates: int, pooling: str = "meanmax") -> dict[str, float]:
    from stable_baselines3.common.vec_env import DummyVecEnv

    env = DummyVecEnv([lambda: get_task(task).make()])
    hyper = {**task_hyperparams(algo, task, None), "learning_starts": 100, "normalize": False}
    if policy == "SetPolicy":
        hyper.update(policy="SetPolicy", policy_kwargs={"net_arch": SET_ARCH, "pooling": pooling})
    model = build_model(algo, validate_hyperparams(algo, hyper), env, seed=0, tb_dir=None)
    model.learn(FILL_STEPS)
    start = time.perf_counter()
    model.train(gradient_steps=updates, batch_size=int(hyper["batch_size"]))
    ms = (time.perf_counter() - start) / updates * 1e3
    critic = model.critic if hasattr(model, "critic") else model.policy.critic
    return {"actor": parameters(model.actor), "critic": parameters(critic), "ms": ms}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--updates", type=int, default=200)
    parser.add_argument("--tasks", nargs="*", default=["shaping-nodyn"])
    parser.add_argument("--algos", nargs="*", default=["sac", "ddpg"])
    args = parser.parse_args()
    set_threads(1)
    rows = ["| task | algorithm | policy | actor parameters | critic parameters (all Q nets) | ms per update "
            "(batch 256) | updates/s |", "|---|---|---|---:|---:|---:|---:|"]
    for task in args.tasks:
        for algo in args.algos:
            for policy, pooling in (("MlpPolicy", ""), ("SetPolicy", "meanmax"), ("SetPolicy", "relation")):
                r = measure(task, algo, policy, args.updates, pooling or "meanmax")
                mlp = task_hyperparams(algo, task, None)["policy_kwargs"]["net_arch"]
                arch = SET_ARCH if policy == "SetPolicy" else mlp
                name = f"{policy} {arch}" + (f", {pooling}" if pooling else "")
                rows.append(f"| {task} | {algo.upper()} | {name} | {r['actor']:,} | {r['critic']:,} | "
                            f"{r['ms']:.1f} | {1e3 / r['ms']:.0f} |")
                print(rows[-1], flush=True)
    save_table(rows, "policy_cost")


if __name__ == "__main__":
    main()
