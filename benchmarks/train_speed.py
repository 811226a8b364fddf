"""Training speed of SAC and DDPG on each task: env steps per second and the share of wall time spent inside
the environment (target: at most 10 %, i.e. the simulator is not what training waits for).

Run: ``.venv/bin/python benchmarks/train_speed.py [--steps N]`` (zoo hyperparameters, [256, 256] SAC and
[400, 300] DDPG networks, learning from step 200). Prints a Markdown table, saved to
``benchmarks/results/train_speed.md``.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
from table import save_table

from tasks.catalogue import get_task
from tasks.configs import load_hyperparams
from tasks.train import build_model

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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=1200)
    args = parser.parse_args()
    rows = ["| task | algo | env steps/s (training) | time inside env |", "|---|---|---:|---:|"]
    for task in TASKS:
        for algo in ("sac", "ddpg"):
            rate, share = measure(task, algo, args.steps)
            rows.append(f"| {task} | {algo.upper()} | {rate:,.0f} | {share:.1%} |")
            print(rows[-1], flush=True)
    save_table(rows, "train_speed")


if __name__ == "__main__":
    main()
