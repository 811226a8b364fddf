"""Training speed of SAC and DDPG on each task: env steps per second and the share of wall time spent inside
the environment (target: at most 10 %, i.e. the simulator is not what training waits for).

Run: ``.venv/bin/python benchmarks/train_speed.py [--steps N]`` (zoo hyperparameters, [256, 256] SAC and
[400, 300] DDPG networks, learning from step 200). Prints a Markdown table, saved to
``benchmarks/results/train_speed.md``; then the concurrency table (``--concurrency-only`` for that alone),
saved to ``benchmarks/results/train_speed_concurrency.md``: SAC on ``position`` in separate processes, one
alone with the project's default (one torch thread) and with torch's default threads, and two at once with
each; the ratio is the two runs' combined steps/s over one run alone (target: at least 1.7x).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import gymnasium as gym

from benchmarks.table import save_table
from tasks.catalogue.configs import load_hyperparams
from tasks.catalogue.tasks import get_task
from tasks.training.threads import DEFAULT_THREADS, ENV_VARS, thread_env
from tasks.training.train import build_model

TASKS = ["position", "coil", "shaping", "shaping-nodyn", "mixing", "mixing-nodyn", "brownian"]


class Stopwatch(gym.Wrapper):
    """Accumulates the wall time spent in the wrapped env's step and reset."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        self.inside = 0.0

    def step(self, action):  # type: ignore[no-untyped-def]
        t = time.perf_counter()
        out = self.env.step(action)
        self.inside += time.perf_counter() - t
        return out

    def reset(self, **kwargs):  # type: ignore[no-untyped-def]
        t = time.perf_counter()
        out = self.env.reset(**kwargs)
        self.inside += time.perf_counter() - t
        return out


def measure(task: str, algo: str, steps: int) -> tuple[float, float]:
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    spec = get_task(task)
    watch = Stopwatch(spec.make())
    venv = DummyVecEnv([lambda: Monitor(watch)])
    hyper = {**load_hyperparams(algo, spec.env_id), "learning_starts": 200}
    model = build_model(algo, hyper, venv, seed=0, tb_dir=None)
    start = time.perf_counter()
    model.learn(total_timesteps=steps)
    wall = time.perf_counter() - start
    return steps / wall, watch.inside / wall


def worker(threads: int, steps: int, max_s: float) -> None:
    """One measured process: SAC on ``position`` through the training factory, ``threads`` torch threads
    (0: torch's default), until ``steps`` env steps or ``max_s`` seconds; prints JSON."""
    import torch
    from stable_baselines3.common.callbacks import BaseCallback

    from tasks.catalogue.configs import task_hyperparams
    from tasks.training.envs import EnvFactory
    from tasks.training.threads import set_threads

    set_threads(threads)
    hyper = {**task_hyperparams("sac", "position"), "learning_starts": 100}
    venv = EnvFactory("position", hyper).make_vec(seed=0)
    model = build_model("sac", hyper, venv, seed=0, tb_dir=None)

    class Deadline(BaseCallback):
        def _on_step(self) -> bool:
            return time.perf_counter() - start < max_s

    start = time.perf_counter()
    model.learn(total_timesteps=steps, callback=Deadline())
    wall = time.perf_counter() - start
    print(json.dumps({"steps": int(model.num_timesteps), "wall_s": wall, "threads": torch.get_num_threads()}))


def run_processes(n: int, threads: int, steps: int, max_s: float) -> list[dict[str, float]]:
    """``n`` worker processes at once; torch's default threads (``threads`` 0) with no OpenMP variables set."""
    env = {k: v for k, v in os.environ.items() if k not in ENV_VARS}
    env.update(thread_env(threads))
    cmd = [sys.executable, __file__, "--worker", "--threads", str(threads), "--steps", str(steps),
           "--max-seconds", str(max_s)]
    procs = [subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, text=True, cwd=Path(__file__).parent.parent)
             for _ in range(n)]
    return [json.loads(p.communicate()[0].strip().splitlines()[-1]) for p in procs]


def concurrency(steps: int, max_s: float) -> list[str]:
    """The concurrency table (one measurement run)."""
    cpus = os.cpu_count() or 1
    rows = [f"SAC on position, {steps} env steps per run (at most {max_s:.0f} s), learning from step 100; "
            f"{cpus} CPU cores.", "",
            "| setting | torch threads per process | processes | env steps/s per process | combined env steps/s "
            "| combined / one run alone |", "|---|---:|---:|---:|---:|---:|"]
    alone: dict[int, float] = {}
    for label, threads in ((f"project default (THREADS={DEFAULT_THREADS})", DEFAULT_THREADS),
                           ("torch's default", 0)):
        for n in (1, 2):
            results = run_processes(n, threads, steps, max_s)
            rates = [r["steps"] / r["wall_s"] for r in results]
            combined = sum(rates)
            if n == 1:
                alone[threads] = combined
            ratio = combined / alone[threads]
            rows.append(f"| {label} | {int(results[0]['threads'])} | {n} | "
                        f"{' / '.join(f'{r:,.0f}' for r in rates)} | {combined:,.0f} | {ratio:.2f}x |")
            print(rows[-1], flush=True)
    rows.append("")
    rows.append(f"One process, project default over torch's default: {alone[DEFAULT_THREADS] / alone[0]:.2f}x.")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=1200)
    parser.add_argument("--concurrency-steps", type=int, default=2500)
    parser.add_argument("--max-seconds", type=float, default=60.0)
    parser.add_argument("--concurrency-only", action="store_true")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--threads", type=int, default=DEFAULT_THREADS, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker(args.threads, args.steps, args.max_seconds)
        return
    if args.concurrency_only:
        save_table(concurrency(args.concurrency_steps, args.max_seconds), "train_speed_concurrency")
        return
    rows = ["| task | algo | env steps/s (training) | time inside env |", "|---|---|---:|---:|"]
    for task in TASKS:
        for algo in ("sac", "ddpg"):
            rate, share = measure(task, algo, args.steps)
            rows.append(f"| {task} | {algo.upper()} | {rate:,.0f} | {share:.1%} |")
            print(rows[-1], flush=True)
    save_table(rows, "train_speed")
    save_table(concurrency(args.concurrency_steps, args.max_seconds), "train_speed_concurrency")


if __name__ == "__main__":
    main()
