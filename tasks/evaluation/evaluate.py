"""One evaluation harness for every policy: RL models and classical controllers, scored the same way.

Per task, over fixed seeds: success rate, final loss (the task's metric term at the last step), time to
success (first step with ``is_success``, s), and for shaping and mixing the normalised score
(L0 - L_final) / (L0 - L_opt), L_opt found by multi-start minimisation of the loss over ball positions.
"""

from __future__ import annotations

import functools
import json
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import gymnasium as gym
import numpy as np
from scipy.optimize import minimize

from magman_env.control import ForceToCurrent
from magman_env.control.registry import CONTROLLERS, make_controller
from rewards.density import density_loss_and_grad
from rewards.mixing import mixing_loss_and_grad
from tasks.catalogue.tasks import TaskSpec, get_task
from tasks.training.envs import ModelPolicy

DEFAULT_CONTROLLER = {"MagMan/Position-v0": "pid", "MagMan/Shaping-v0": "gradient", "MagMan/Mixing-v0": "gradient",
                      "MagMan/Brownian-v0": "smc", "MagMan/CoilForce-v0": "allocator"}


def default_controller(spec: TaskSpec) -> str:
    """The classical controller a task is scored with by default: the gradient-flow planner on the
    hierarchical tasks (whose action is a displacement), else by env id (:data:`DEFAULT_CONTROLLER`)."""
    if any(name == "HierarchicalAction" for name, _ in spec.wrappers):
        return "planner"
    return DEFAULT_CONTROLLER[spec.env_id]


@dataclass
class EpisodeResult:
    seed: int
    success: bool
    final_loss: float
    initial_loss: float
    time_to_success: float | None
    steps: int
    wall_s: float


def build_env(spec: TaskSpec, via_allocator: bool = False, **overrides: Any) -> gym.Env:
    """The task's env; ``via_allocator`` runs it in coils mode behind :class:`ForceToCurrent`."""
    if via_allocator:
        return ForceToCurrent(spec.make(simulation_mode="coils", **overrides))
    return spec.make(**overrides)


def run_episode(env: gym.Env, policy: Any, seed: int, metric: str) -> EpisodeResult:
    obs, reset_info = env.reset(seed=seed)
    policy.reset(env)
    initial = reset_info["reward_terms"].get(metric, float("nan"))  # the terms at reset
    hint = env if isinstance(env, ForceToCurrent) else None
    first_success: int | None = None  # control steps (a hierarchical env's decision holds several)
    control_steps = 0
    terms: dict[str, float] = {}
    start = time.perf_counter()
    steps = 0
    success = False
    while True:
        action = policy(obs)
        if hint is not None:
            pid = getattr(policy, "pid", policy)
            hint.positions_hint = pid.predicted_active() if hasattr(pid, "predicted_active") else None
        obs, _, terminated, truncated, info = env.step(action)
        steps += 1
        control_steps += int(info.get("hold_steps", 1))
        terms = info["reward_terms"]
        success = info["is_success"]
        if success and first_success is None:
            first_success = control_steps
        if terminated or truncated:
            break
    return EpisodeResult(seed, bool(success), float(terms.get(metric, float("nan"))), float(initial),
                         None if first_success is None else first_success * 0.02, steps,
                         time.perf_counter() - start)


def grid_start(n_red: int, n_blue: int, width: float, height: float) -> np.ndarray:
    """A regular arrangement of n = n_red + n_blue balls, colours alternating like a checkerboard."""
    n = n_red + n_blue
    rows = max(1, int(np.floor(np.sqrt(n * height / width))))
    cols = int(np.ceil(n / rows))
    cells = [((c + 0.5) * width / cols, (r + 0.5) * height / rows, (r + c) % 2) for r in range(rows)
             for c in range(cols)]
    cells.sort(key=lambda t: t[2])  # one colour first: red takes the first n_red cells
    if n_blue:
        red = [c for c in cells if c[2] == 0][:n_red]
        blue = [c for c in cells if c not in red][:n_blue]
        cells = red + blue
    return np.array([[x, y] for x, y, _ in cells[:n]])


@functools.lru_cache(maxsize=32)
def optimal_loss(env_id: str, n_red: int, n_blue: int, target_key: str, width: float, height: float,
                 radius: float, starts: int = 24) -> float:
    """L_opt: the best L-BFGS-B minimisation of the loss over ball positions (inside the walls), started from a
    regular (checkerboard) arrangement and ``starts`` uniform random ones. Variables are scaled to the arena."""
    rng = np.random.default_rng(0)
    n = n_red + n_blue
    scale = max(width, height)
    lo, hi = radius, np.array([width, height]) - radius
    bounds = [(radius / scale, (width - radius) / scale), (radius / scale, (height - radius) / scale)] * n

    if env_id == "MagMan/Mixing-v0":
        def loss(p: np.ndarray) -> tuple[float, np.ndarray]:
            value, gr, gb = mixing_loss_and_grad(p[:n_red], p[n_red:], width, height)
            return value, np.concatenate([gr, gb])
    else:
        target = json.loads(target_key)

        def loss(p: np.ndarray) -> tuple[float, np.ndarray]:
            return density_loss_and_grad(p, width, height, target)

    def fun(z: np.ndarray) -> tuple[float, np.ndarray]:
        value, grad = loss(z.reshape(n, 2) * scale)
        return value, grad.ravel() * scale

    candidates = [np.clip(grid_start(n_red, n_blue, width, height), lo, hi)]
    candidates += [rng.uniform(lo, hi, (n, 2)) for _ in range(starts)]
    best = np.inf
    for p0 in candidates:
        res = minimize(fun, p0.ravel() / scale, jac=True, method="L-BFGS-B", bounds=bounds,
                       options={"ftol": 1e-12, "gtol": 1e-10, "maxiter": 2000})
        best = min(best, float(res.fun))
    return best


def normalised_score(initial_loss: float, final_loss: float, l_opt: float) -> float:
    """Shaping's and mixing's score of one episode: (L0 - L_final) / (L0 - L_opt); 1 at the optimum, 0 where it
    started. The one definition: the harness, the periodic evaluations and the benchmarks call it."""
    return (initial_loss - final_loss) / (initial_loss - l_opt)


def episode_scores(summary: dict[str, Any]) -> list[float]:
    """The normalised score of each episode of a harness summary (:func:`evaluate`; shaping and mixing)."""
    return [normalised_score(e["initial_loss"], e["final_loss"], summary["l_opt"]) for e in summary["episodes_detail"]]


def evaluate(task: str, controller: str | None = None, model: Any = None, seeds: range = range(20),
             via_allocator: bool = False, policy: Any = None, make_env: Callable[[], gym.Env] | None = None,
             **overrides: Any) -> dict[str, Any]:
    """Score a controller (by name) or an SB3 model on ``task`` over ``seeds``; returns the summary.
    ``make_env``: the env to score on (a run's :meth:`tasks.training.envs.EnvFactory.make`); default the task's."""
    spec = get_task(task)
    if not len(seeds):
        raise ValueError("episodes must be at least 1")
    overrides = {k: v for k, v in overrides.items() if spec.env_kwargs.get(k, object()) != v}
    env = make_env() if make_env is not None else build_env(spec, via_allocator, **overrides)
    if model is not None:
        policy = policy or ModelPolicy(model)
        name = type(model).__name__
    else:
        name = controller or default_controller(spec)
        policy = make_controller(name)
    results = [run_episode(env, policy, s, spec.metric) for s in seeds]
    summary: dict[str, Any] = {
        "task": task, "policy": name + (" + allocator" if via_allocator else ""), "episodes": len(results),
        "success_rate": float(np.mean([r.success for r in results])),
        "final_loss": float(np.mean([r.final_loss for r in results])),
        "final_loss_std": float(np.std([r.final_loss for r in results])),
        "final_loss_median": float(np.median([r.final_loss for r in results])),
    }
    times = [r.time_to_success for r in results if r.time_to_success is not None]
    summary["time_to_success_s"] = float(np.mean(times)) if times else None
    base = env.unwrapped
    if spec.env_id in ("MagMan/Shaping-v0", "MagMan/Mixing-v0"):
        groups = getattr(base, "all_groups", np.zeros(base.n_total, dtype=int))  # shaping: all "red"
        target = base.config.get("target", "uniform")
        l_opt = optimal_loss(spec.env_id, int((groups == 0).sum()), int((groups == 1).sum()), json.dumps(target),
                             base.width, base.height, float(base.world.radius.max()))
        scores = [normalised_score(r.initial_loss, r.final_loss, l_opt) for r in results]
        summary["l_opt"] = l_opt
        summary["normalised_score"] = float(np.mean(scores))
    summary["steps_per_s"] = float(sum(r.steps for r in results) / sum(r.wall_s for r in results))
    summary["episodes_detail"] = [asdict(r) for r in results]
    env.close()
    return summary


def main(argv: list[str] | None = None) -> None:
    """``python -m tasks.cli baseline --task shaping-nodyn [--controller gradient] [--episodes 20]
    [--first-seed 0]``."""
    from tasks.catalogue.tasks import TASKS
    from tasks.errors import Parser

    parser = Parser(prog="baseline", description="Score a classical controller on a MagMan task.")
    parser.add_argument("--task", required=True)
    parser.add_argument("--controller", default=None, help=f"one of {', '.join(CONTROLLERS)}")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--coils", action="store_true", help="coils mode through the force-to-current allocator")
    parser.add_argument("--first-seed", type=int, default=0,
                        help="episode seeds first_seed .. (default 0; 1000.. are the held-out seeds)")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error(f"--episodes (EPISODES=) must be an integer >= 1 (got {args.episodes})")
    if args.task not in TASKS:
        parser.error(f"unknown task {args.task!r}; valid tasks: {', '.join(sorted(TASKS))}")
    if args.controller is not None and args.controller not in CONTROLLERS:
        parser.error(f"unknown controller {args.controller!r}; valid: {', '.join(CONTROLLERS)}")
    if args.first_seed < 0:
        parser.error(f"--first-seed must be an integer >= 0 (got {args.first_seed})")
    seeds = range(args.first_seed, args.first_seed + args.episodes)
    summary = evaluate(args.task, args.controller, seeds=seeds, via_allocator=args.coils)
    summary.pop("episodes_detail")
    for key, value in summary.items():
        print(f"{key:>20}: {value}")
