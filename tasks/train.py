"""Train an SB3 agent on a catalogue task, in a run folder laid out like the RL Baselines3 Zoo's.

logs/<algo>/<EnvId>_<n>/
    <EnvId>.zip                     final (or interrupted) model
    replay_buffer.pkl               so a resumed run loses nothing
    best_model.zip                  best evaluation so far
    evaluations.npz                 SB3's EvalCallback record (timesteps, results, successes)
    0.monitor.csv                   episode rewards and lengths (SB3 Monitor)
    recording.rrd                   Rerun: evaluation episodes and training scalars (``make view RUN=...``)
    tb/                             TensorBoard
    <EnvId>/config.yml, args.yml    the hyperparameters and the command's arguments
"""

from __future__ import annotations

import argparse
import re
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tasks.catalogue import get_task
from tasks.configs import algo_class, load_hyperparams, resolve_policy_kwargs

LOG_DIR = Path("logs")


def env_folder_name(env_id: str) -> str:
    """``MagMan/Position-v0`` -> ``MagMan-Position-v0`` (a path-safe id)."""
    return re.sub(r"[^A-Za-z0-9_.-]", "-", env_id)


def new_run_dir(log_dir: Path, algo: str, env_id: str) -> Path:
    base = log_dir / algo
    base.mkdir(parents=True, exist_ok=True)
    name = env_folder_name(env_id)
    ids = [int(m.group(1)) for p in base.iterdir() if (m := re.fullmatch(re.escape(name) + r"_(\d+)", p.name))]
    run = base / f"{name}_{max(ids, default=0) + 1}"
    run.mkdir()
    return run


WRAPPER_PACKAGES = ("magman_env.", "gymnasium.", "stable_baselines3.", "sb3_contrib.")
UNSUPPORTED = ("callback", "vec_env_wrapper", "replay_buffer_class", "replay_buffer_kwargs")


def zoo_wrappers(spec: Any) -> list[tuple[type, dict[str, Any]]]:
    """The zoo's ``env_wrapper``: a dotted path, or a list of paths / {path: kwargs}; classes from
    magman_env, gymnasium, stable_baselines3 or sb3_contrib only."""
    import importlib

    if not spec:
        return []
    items = spec if isinstance(spec, list) else [spec]
    out = []
    for item in items:
        path, kwargs = (next(iter(item.items())) if isinstance(item, dict) else (item, {}))
        if not str(path).startswith(WRAPPER_PACKAGES):
            raise ValueError(f"env_wrapper {path!r}: only classes from {', '.join(WRAPPER_PACKAGES)} are allowed")
        module, _, name = str(path).rpartition(".")
        out.append((getattr(importlib.import_module(module), name), dict(kwargs or {})))
    return out


def make_vec_env(task: str, seed: int, monitor_dir: Path | None, env_overrides: dict[str, Any],
                 hyper: dict[str, Any] | None = None, n_envs: int = 1):  # type: ignore[no-untyped-def]
    """A DummyVecEnv of the task with the zoo's ``env_wrapper`` and ``frame_stack``, each env in a Monitor."""
    import gymnasium as gym
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    spec = get_task(task)
    hyper = hyper or {}
    wrappers = zoo_wrappers(hyper.get("env_wrapper"))
    stack = int(hyper.get("frame_stack") or 0)

    def build(rank: int):  # type: ignore[no-untyped-def]
        def thunk():  # type: ignore[no-untyped-def]
            env = spec.make(**env_overrides)
            for cls, kwargs in wrappers:
                env = cls(env, **kwargs)
            if stack > 1:
                env = gym.wrappers.FrameStackObservation(env, stack)
            filename = str(monitor_dir / str(rank)) if monitor_dir is not None else None
            return Monitor(env, filename, info_keywords=("is_success",))

        return thunk

    venv = DummyVecEnv([build(k) for k in range(n_envs)])
    venv.seed(seed)
    return venv


def normalize_kwargs(value: Any) -> dict[str, Any] | None:
    """The zoo's ``normalize``: false, true, or a dict of VecNormalize arguments (strings parsed safely)."""
    from tasks.configs import parse_python_literal

    if isinstance(value, str):
        value = parse_python_literal(value)
    if not value:
        return None
    return {} if value is True else dict(value)


def build_model(algo: str, hyper: dict[str, Any], env, seed: int, tb_dir: Path | None):  # type: ignore[no-untyped-def]
    """The SB3 model from zoo hyperparameters (action noise for DDPG from ``noise_type`` / ``noise_std``)."""
    cls = algo_class(algo)
    params = {k: v for k, v in hyper.items() if k not in {"n_timesteps", "policy", "noise_type", "noise_std",
                                                           "normalize", "env_wrapper", "n_envs", "frame_stack"}}
    unsupported = [k for k in UNSUPPORTED if k in params]
    if unsupported:
        raise ValueError(f"{unsupported}: not supported by make train; run rl_zoo3.train for these")
    if "policy_kwargs" in params:
        params["policy_kwargs"] = resolve_policy_kwargs(params["policy_kwargs"])
    if hyper.get("noise_type"):
        from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise

        n = env.action_space.shape[0]
        span = (env.action_space.high - env.action_space.low) / 2.0
        sigma = float(hyper.get("noise_std", 0.1)) * span
        noise_cls = {"normal": NormalActionNoise, "ornstein-uhlenbeck": OrnsteinUhlenbeckActionNoise}[
            hyper["noise_type"]]
        params["action_noise"] = noise_cls(mean=np.zeros(n), sigma=sigma)
    return cls(hyper["policy"], env, seed=seed, verbose=0,
               tensorboard_log=str(tb_dir) if tb_dir is not None else None, **params)


def train(task: str, algo: str = "sac", seed: int = 0, steps: int | None = None, resume: str | None = None,
          log_dir: Path = LOG_DIR, eval_freq: int = 5000, eval_episodes: int = 5, progress_bar: bool = True,
          hyper_overrides: dict[str, Any] | None = None, env_overrides: dict[str, Any] | None = None,
          rerun: bool = True) -> Path:
    """Train and return the run folder. Ctrl-C saves the model and replay buffer before leaving. With
    ``rerun``, evaluation episodes and training scalars go into ``recording.rrd`` in the run folder."""
    from stable_baselines3.common.callbacks import CallbackList, EvalCallback

    spec = get_task(task)
    env_overrides = env_overrides or {}
    hyper = {**load_hyperparams(algo, spec.env_id), **(hyper_overrides or {})}
    total = int(steps if steps is not None else hyper["n_timesteps"])
    name = env_folder_name(spec.env_id)
    if resume:
        run = Path(resume)
        if not (run / f"{name}.zip").exists():
            raise ValueError(f"nothing to resume in {run}: no {name}.zip")
    else:
        run = new_run_dir(log_dir, algo, spec.env_id)
    meta = run / name
    meta.mkdir(exist_ok=True)
    (meta / "config.yml").write_text(yaml.safe_dump({spec.env_id: {k: v for k, v in hyper.items()}}))
    (meta / "args.yml").write_text(yaml.safe_dump({"task": task, "algo": algo, "seed": seed, "steps": total,
                                                   "resume": resume, "env_kwargs": {**spec.env_kwargs,
                                                                                    **env_overrides}}))
    env = make_vec_env(task, seed, run, env_overrides, hyper, int(hyper.get("n_envs", 1)))
    eval_env = make_vec_env(task, seed + 10_000, None, env_overrides, hyper)
    norm = normalize_kwargs(hyper.get("normalize"))
    stats = meta / "vecnormalize.pkl"  # where the zoo keeps the normalisation statistics
    if norm is not None:
        from stable_baselines3.common.vec_env import VecNormalize

        if resume and stats.exists():
            env = VecNormalize.load(str(stats), env)
        else:
            env = VecNormalize(env, **norm)
        eval_env = VecNormalize(eval_env, training=False, norm_reward=False,
                                **{k: v for k, v in norm.items() if k != "norm_reward"})
    cls = algo_class(algo)
    if resume:
        model = cls.load(run / f"{name}.zip", env=env, tensorboard_log=str(run / "tb"))
        if (run / "replay_buffer.pkl").exists():
            model.load_replay_buffer(run / "replay_buffer.pkl")
    else:
        model = build_model(algo, hyper, env, seed, run / "tb")
    freq = max(1, min(eval_freq, total))
    callbacks: list[Any] = [EvalCallback(eval_env, n_eval_episodes=eval_episodes, eval_freq=freq, log_path=str(run),
                                         best_model_save_path=str(run), deterministic=True, verbose=0)]
    if rerun:
        from tasks.callbacks import RerunCallback

        recorder = RerunCallback(run, lambda: spec.make(**env_overrides), freq, n_episodes=1, seed=seed + 20_000)
        if recorder.path.exists():  # a resumed run keeps its first recording
            recorder.path = run / f"recording-{len(list(run.glob('recording*.rrd'))) + 1}.rrd"
        callbacks.append(recorder)
    callback = CallbackList(callbacks)
    start = time.perf_counter()
    try:
        model.learn(total_timesteps=total, callback=callback, progress_bar=progress_bar,
                    reset_num_timesteps=not resume, tb_log_name="run")
    except KeyboardInterrupt:
        print(f"\ninterrupted after {model.num_timesteps} steps; saving to {run}")
    finally:
        model.save(run / f"{name}.zip")
        model.save_replay_buffer(run / "replay_buffer.pkl")
        if norm is not None:
            env.save(str(stats))
        elapsed = time.perf_counter() - start
        (run / "timing.yml").write_text(yaml.safe_dump({"num_timesteps": int(model.num_timesteps),
                                                        "wall_s": round(elapsed, 3)}))
        env.close()
        eval_env.close()
    return run


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description="Train an SB3 agent on a MagMan task.")
    parser.add_argument("--task", required=True)
    parser.add_argument("--algo", default="sac")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--steps", type=int, default=None)
    parser.add_argument("--resume", default=None, help="a run folder to continue")
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    parser.add_argument("--eval-freq", type=int, default=5000)
    parser.add_argument("--no-rerun", action="store_true", help="no Rerun recording of the evaluations")
    args = parser.parse_args(argv)
    try:
        get_task(args.task)
        algo_class(args.algo)
    except ValueError as exc:
        parser.error(str(exc))
    run = train(args.task, args.algo, args.seed, args.steps, args.resume, args.log_dir, args.eval_freq,
                rerun=not args.no_rerun)
    print(f"run folder: {run}")
