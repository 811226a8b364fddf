"""Control steps per second through ``gym.make``: compiled kernels against the pure-numpy path (issue 30), and
optionally against an earlier version of the engine.

Run: ``.venv/bin/python benchmarks/sim_speed.py [--steps N] [--rounds R] [--note TEXT] [--before DIR]``. For each
case one env is built on each path (``magman_env.physics.kernels``) and the two are timed alternately, ``R``
rounds of ``N`` steps each, so that a machine whose load changes during the run slows both alike; the table
gives each path's median rate and the median of the per-round ratios. With ``--before DIR`` (a copy of the
project at an earlier commit, e.g. ``git archive <commit> | tar -x -C DIR``, whose ``benchmarks/sim_speed.py``
has this file's ``Runner``) a third env runs in a worker process on DIR's code (compiled path), timed in
turn with the other two (one of the three runs at a time), and the table adds its rate and the ratio of
the compiled path to it. A second table times many worlds in one call (:class:`magman_env.vector.MagManVectorEnv`,
``BATCHED``): per-world steps/s of B worlds stepped together against one env alone (compiled path), the two timed
in alternating rounds (a batched chunk is ``N // B`` steps of all B worlds, about as long as one env's ``N``), each
rate the steps over the total time of its chunks (episode resets included), and their ratio. Prints the
Markdown tables and saves them to ``benchmarks/results/sim_speed.md``. One core; actions are drawn once per 50
steps so the figure is the simulator's, not the sampler's. ``--only batched`` (or ``single``) times one table and
keeps the other's rows from the saved file.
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
import numpy as np

import magman_env  # noqa: F401  (registers the ids)
from benchmarks.table import save_table
from magman_env.physics import kernels
from magman_env.vector import MagManVectorEnv

# (case, env kwargs, target in steps/s on one unloaded core at the default accuracy, issue 30)
CASES: list[tuple[str, dict[str, object], float]] = [
    ("coils, dynamics, 64 coils, 20 balls", {"simulation_mode": "coils", "n_objects": 20}, 5000.0),
    ("coils, dynamics, 64 coils, 20 balls + 5 triangles",
     {"simulation_mode": "coils", "objects": ["ball15"] * 20 + ["triangle"] * 5}, 2500.0),
    ("forces, dynamics, 20 balls", {"simulation_mode": "forces", "n_objects": 20}, 10000.0),
    ("no dynamics (forces), 20 balls", {"simulate_dynamics": False, "n_objects": 20}, 40000.0),
    ("no dynamics (coils), 20 balls", {"simulate_dynamics": False, "simulation_mode": "coils", "n_objects": 20},
     0.0),
]


# (case, env kwargs, worlds in one call, target ratio per world against one env alone, issue 30)
BATCHED: list[tuple[str, dict[str, object], int, float]] = [
    ("16 worlds of the first case in one call (per world)", CASES[0][1], 16, 3.0),
    ("16 worlds of the first case at 4 sub-steps (per world)", {**CASES[0][1], "physics_substeps": 4}, 16, 0.0),
    ("16 worlds of the position task's env, forces, 1 ball (per world)", {"reward_weights": {"distance": -10.0}},
     16, 0.0),
]
BATCHED_HEADER = "Many worlds in one call"  # the line above the second table (where --only finds it)


class Runner:
    """One ``MagMan/Position-v0`` env on one kernel path, stepped in timed chunks; episodes reset as they end."""

    def __init__(self, kwargs: dict[str, object], path: str, steps: int, seed: int = 0) -> None:
        with kernels.backend(path):
            self.env = gym.make("MagMan/Position-v0", **kwargs)
            self.env.reset(seed=seed)
        self.env.action_space.seed(seed)
        self.actions = np.stack([self.env.action_space.sample() for _ in range(max(1, steps // 50))])
        self.steps = steps
        self.path = path
        self.k = 0
        self.rate(20)  # warm-up: compiles or loads the kernels, fills caches

    def rate(self, steps: int | None = None) -> float:
        """Steps per second over the next ``steps`` (default: the chunk size) control steps."""
        steps = steps or self.steps
        env, actions = self.env, self.actions
        with kernels.backend(self.path):  # a reset builds a new engine, on the path selected then
            start = time.perf_counter()
            for _ in range(steps):
                _, _, terminated, truncated, _ = env.step(actions[(self.k // 50) % len(actions)])
                self.k += 1
                if terminated or truncated:
                    env.reset()
            return steps / (time.perf_counter() - start)


class BatchedRunner:
    """``count`` worlds of ``MagMan/Position-v0`` in one :class:`MagManVectorEnv` (NEXT_STEP autoreset), stepped in
    timed chunks of ``steps // count`` steps; actions drawn per world once per 50 steps."""

    def __init__(self, kwargs: dict[str, object], count: int, steps: int, seed: int = 0) -> None:
        self.env = MagManVectorEnv("MagMan/Position-v0", count, **kwargs)
        self.env.reset(seed=seed)
        self.env.action_space.seed(seed)
        self.actions = np.stack([self.env.action_space.sample() for _ in range(max(1, steps // 50))])
        self.count, self.steps, self.k = count, max(1, steps // count), 0
        self.rate(2)  # warm-up: loads the kernels

    def rate(self, steps: int | None = None) -> float:
        """Per-world steps per second over the next ``steps`` (default: the chunk size) steps of all worlds."""
        steps = steps or self.steps
        env, actions = self.env, self.actions
        start = time.perf_counter()
        for _ in range(steps):
            env.step(actions[(self.k // 50) % len(actions)])
            self.k += 1
        return self.count * steps / (time.perf_counter() - start)


def compare_batched(kwargs: dict[str, object], count: int, steps: int, rounds: int) -> tuple[float, float, float]:
    """Per-world steps/s of ``count`` worlds in one call and of one env alone (compiled path), timed in turn over
    ``rounds`` rounds, each the steps of all its chunks over their total time (so both pay their episode resets,
    every 500 steps, at their own rate: the worlds reset together, in one round of several), and their ratio."""
    runners: list[Runner | BatchedRunner] = [BatchedRunner(kwargs, count, steps), Runner(kwargs, "numba", steps)]
    chunk = np.array([count * runners[0].steps, steps], dtype=np.float64)
    rates = np.array([[r.rate() for r in runners] for _ in range(rounds)])
    for r in runners:
        r.env.close()
    total = chunk * rounds / (chunk / rates).sum(axis=0)
    return float(total[0]), float(total[1]), float(total[0] / total[1])


def measure(kwargs: dict[str, object], steps: int, seed: int = 0, path: str | None = None) -> float:
    """Steps per second of ``MagMan/Position-v0`` with ``kwargs`` on ``path`` (default: the selected one)."""
    runner = Runner(kwargs, path or kernels.BACKEND, steps, seed)
    rate = runner.rate()
    runner.env.close()
    return rate


# The worker of ``--before``: DIR's Runner on DIR's code, one rate per line asked for.
WORKER = """
import json, sys
import magman_env
from benchmarks.sim_speed import Runner
kwargs, steps = json.loads(sys.stdin.readline())
runner = Runner(kwargs, "numba", steps)
print("ready", magman_env.__file__, flush=True)
for line in sys.stdin:
    print(runner.rate(), flush=True)
"""


class BeforeRunner:
    """:class:`Runner` of an earlier version of the project (directory ``root``) in a worker process."""

    def __init__(self, root: Path, kwargs: dict[str, object], steps: int) -> None:
        env = {**os.environ, "PYTHONPATH": str(root), "MAGMAN_KERNELS": "numba"}
        self.proc = subprocess.Popen([sys.executable, "-c", WORKER], cwd=root, env=env, text=True,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        self._send(json.dumps([kwargs, steps]))
        ready = self.proc.stdout.readline().split()  # type: ignore[union-attr]
        if ready[:1] != ["ready"] or not Path(ready[1]).resolve().is_relative_to(root.resolve()):
            raise RuntimeError(f"the worker on {root} did not start on its code: {ready}")

    def _send(self, line: str) -> None:
        self.proc.stdin.write(line + "\n")  # type: ignore[union-attr]
        self.proc.stdin.flush()  # type: ignore[union-attr]

    def rate(self) -> float:
        """Steps per second of the worker's next chunk (it runs while this process waits)."""
        self._send("rate")
        return float(self.proc.stdout.readline())  # type: ignore[union-attr]

    def close(self) -> None:
        self.proc.stdin.close()  # type: ignore[union-attr]
        self.proc.wait(timeout=60)


def compare(kwargs: dict[str, object], steps: int, rounds: int, before: Path | None = None
            ) -> tuple[float, float, float, float | None, float | None]:
    """Median steps/s of the compiled and the numpy path (and of ``before``'s compiled path), timed in turn,
    and the median per-round ratios compiled / numpy (and compiled / before)."""
    runners: list[Runner | BeforeRunner] = [Runner(kwargs, "numba", steps), Runner(kwargs, "numpy", steps)]
    if before is not None:
        runners.append(BeforeRunner(before, kwargs, steps))
    rates = np.array([[r.rate() for r in runners] for _ in range(rounds)])
    for r in runners:
        r.env.close() if isinstance(r, Runner) else r.close()
    med = np.median(rates, axis=0)
    ratio = float(np.median(rates[:, 0] / rates[:, 1]))
    if before is None:
        return float(med[0]), float(med[1]), ratio, None, None
    return float(med[0]), float(med[1]), ratio, float(med[2]), float(np.median(rates[:, 0] / rates[:, 2]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=500, help="control steps per timed chunk")
    parser.add_argument("--rounds", type=int, default=5, help="alternating chunks per path")
    parser.add_argument("--note", default="", help="a line above the table (e.g. the machine's load)")
    parser.add_argument("--before", type=Path, default=None,
                        help="a copy of the project at an earlier commit to time against (see the module doc)")
    parser.add_argument("--before-name", default="before", help="what to call it in the table's header")
    parser.add_argument("--only", choices=("single", "batched"), default=None,
                        help="time one table only and keep the other's rows from the saved file")
    args = parser.parse_args()
    saved = _saved_tables()
    if args.only == "batched":
        rows = saved[0]
    else:
        rows = _single_table(args)
    if args.only == "single":
        rows += saved[1]
    else:
        rows += _batched_table(args)
    save_table(rows, "sim_speed")


def _single_table(args: argparse.Namespace) -> list[str]:
    """The first table: each case on the compiled and the numpy path (and ``--before``)."""
    rows = [args.note, ""] if args.note else []
    b = args.before_name
    extra = (f" {b}, steps/s | compiled / {b} |", "---:|---:|") if args.before is not None else ("", "")
    rows += [f"| case | compiled, steps/s | numpy, steps/s | compiled / numpy |{extra[0]} x real time (compiled) "
             "| target |",
             f"|---|---:|---:|---:|{extra[1]}---:|---:|"]
    for name, kwargs, target in CASES:
        fast, slow, ratio, old, gain = compare(kwargs, args.steps, args.rounds, args.before)
        verdict = "" if not target else (f">= {target:,.0f} " + ("ok" if fast >= target else "MISSED"))
        then = f" {old:,.0f} | {gain:.2f}x |" if old is not None else ""
        rows.append(f"| {name} | {fast:,.0f} | {slow:,.0f} | {ratio:.2f}x |{then} {fast * 0.02:,.1f} | {verdict} |")
        print(rows[-1], flush=True)
    return rows


def _batched_table(args: argparse.Namespace) -> list[str]:
    """The second table: B worlds in one call against one env alone, per world."""
    rows = ["", f"{BATCHED_HEADER}: `MagManVectorEnv`, per-world steps/s of B worlds stepped together against one "
            f"env alone (compiled path), {args.rounds} alternating rounds of {args.steps} single-env steps "
            f"(B worlds: {args.steps} // B steps each); rates = steps / total time, ratio = their ratio; episode "
            "resets (every 500 steps) included, so rounds x steps // B should pass 500. " + (args.note or ""),
            "", "| case | batched, steps/s per world | one env, steps/s | batched / one env | target |",
            "|---|---:|---:|---:|---:|"]
    for name, kwargs, count, target in BATCHED:
        batched, single, ratio = compare_batched(kwargs, count, args.steps, args.rounds)
        verdict = "" if not target else (f">= {target:.0f}x " + ("ok" if ratio >= target else "MISSED"))
        rows.append(f"| {name} | {batched:,.0f} | {single:,.0f} | {ratio:.2f}x | {verdict} |")
        print(rows[-1], flush=True)
    return rows


def _saved_tables() -> tuple[list[str], list[str]]:
    """The saved file's first table (with its note) and its batched table, as lines ([] where missing)."""
    path = Path(__file__).parent / "results" / "sim_speed.md"
    lines = path.read_text().splitlines() if path.exists() else []
    cut = next((i for i, line in enumerate(lines) if line.startswith(BATCHED_HEADER)), len(lines))
    first = lines[:cut]
    while first and not first[-1].strip():
        first.pop()
    return first, ([""] + lines[cut:] if cut < len(lines) else [])


if __name__ == "__main__":
    main()
