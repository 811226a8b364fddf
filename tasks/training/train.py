"""Train an SB3 agent on a catalogue task, in a run folder laid out like the RL Baselines3 Zoo's
(:mod:`tasks.training.run_folder`), with periodic atomic checkpoints, a save on SIGTERM and Ctrl-C, and resume.

``steps`` is the run's TOTAL number of env steps: a new run trains ``steps`` (default the zoo's
``n_timesteps``); a resumed run continues from its newest complete checkpoint until it has ``steps`` in all
(default: the total it was started with). One process at a time trains in a run folder (it holds the folder's
lock); a session stopped by SIGTERM or Ctrl-C saves its checkpoint and ``main`` exits 143 or 130.
"""

from __future__ import annotations

import contextlib
import functools
import os
import pickle
import signal
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tasks.catalogue.configs import (
    ZOO_KEYS,
    algo_class,
    algo_name,
    parse_python_literal,
    resolve_policy_kwargs,
    task_hyperparams,
    validate_hyperparams,
)
from tasks.catalogue.legacy import LEGACY_TASKS
from tasks.catalogue.recipes import RECIPES, recipe_conf_file
from tasks.catalogue.tasks import get_task
from tasks.errors import Parser, Terminated, UsageError, positive_int
from tasks.paths import ROOT
from tasks.policies.demonstrations import has_state as has_dagger_state
from tasks.training.envs import EnvFactory, normalize_kwargs, zoo_wrappers
from tasks.training.run_folder import LOG_DIR, Checkpoint, RunFolder, atomic_path, env_folder_name
from tasks.training.seeds import HELD_OUT_SEEDS
from tasks.training.threads import DEFAULT_THREADS, set_threads

__all__ = ["DEFAULT_CHECKPOINT", "LOG_DIR", "RunFolder", "build_model", "env_folder_name", "main",
           "normalize_kwargs", "train", "zoo_wrappers"]

#: env steps between checkpoints (``CHECKPOINT=`` / ``--checkpoint``; 0: only at the end and on a signal)
DEFAULT_CHECKPOINT = 10_000
UNSUPPORTED = ("vec_env_wrapper",)
#: the zoo's keys that are not the algorithm's arguments (``policy_kwargs`` and the replay buffer's are; the
#: unsupported ones are refused)
ZOO_ONLY = ZOO_KEYS - {"policy_kwargs", "replay_buffer_class", "replay_buffer_kwargs", *UNSUPPORTED}
#: the zoo's ``replay_buffer_class`` names make train takes (SB3's, as rl_zoo3 evaluates them)
REPLAY_BUFFERS = ("ReplayBuffer", "DictReplayBuffer", "HerReplayBuffer",
                  "tasks.policies.teacher_buffer.TeacherMixReplayBuffer",
                  "tasks.policies.her_buffer.SlimHerReplayBuffer")
#: the names of :data:`REPLAY_BUFFERS` that are hindsight buffers (SB3 builds them only with the env)
HER_BUFFERS = ("HerReplayBuffer", "tasks.policies.her_buffer.SlimHerReplayBuffer")
NOISE_TYPES = ("normal", "ornstein-uhlenbeck")
MAX_SEED = 2**31 - 1
#: offsets of the env seed streams from the run's seed: training env, periodic evaluation (EvalCallback),
#: the Rerun recorder's episodes, the expert's demonstrations (zoo key ``demonstrations``)
SEED_OFFSETS = {"train": 0, "eval": 10_000, "recorder": 20_000, "demo": 30_000, "score": 40_000}
#: the envs whose periodic evaluations also record the normalised score (:func:`score_episodes`)
SCORED_ENVS = ("MagMan/Shaping-v0", "MagMan/Mixing-v0")


def score_episodes(task: str, seeds: range, make_env: Callable[[], Any], model: Any) -> list[float]:
    """The normalised score of each episode of ``model`` (deterministic, the live VecNormalize statistics) on
    ``make_env`` envs of ``task`` reset with ``seeds``: the harness's (:func:`tasks.evaluation.evaluate.evaluate`) per
    episode, (L0 - L_final) / (L0 - L_opt)."""
    from tasks.evaluation.evaluate import episode_scores, evaluate

    return episode_scores(evaluate(task, model=model, seeds=seeds, make_env=make_env))


def env_seed(seed: int, stream: str, done: int = 0) -> int:
    """The env seed of a run's ``stream`` (``SEED_OFFSETS``) after ``done`` env steps: ``seed + offset +
    done`` (a resume reseeds with the steps already trained), moved up by 10**6 when it would fall among
    :data:`HELD_OUT_SEEDS`. The training env is reset with it once (the Monitor's later resets continue its
    generator); the evaluation env likewise, so its episodes are the continuation of one generator too."""
    value = seed + SEED_OFFSETS[stream] + done
    return value + 1_000_000 if value in HELD_OUT_SEEDS else value


def model_params(algo: str, hyper: dict[str, Any], env) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """The SB3 constructor arguments of zoo hyperparameters ``hyper`` on ``env`` (``policy`` and the zoo's own
    keys left out; ``policy_kwargs`` parsed, the set policy's layout added, torch's fused Adam unless the entry
    chooses ``optimizer_kwargs`` (:mod:`tasks.policies.optimizers`); DDPG's action noise built from
    ``noise_type`` / ``noise_std``; ``replay_buffer_class`` by name, one of :data:`REPLAY_BUFFERS`, e.g.
    ``HerReplayBuffer`` on a goal env, with ``replay_buffer_kwargs`` a dict or its zoo string)."""
    params = {k: v for k, v in hyper.items() if k not in ZOO_ONLY}
    unsupported = [k for k in UNSUPPORTED if k in params]
    if unsupported:
        raise ValueError(f"{unsupported}: not supported by make train; run rl_zoo3.train for these")
    if "policy_kwargs" in params:
        params["policy_kwargs"] = resolve_policy_kwargs(params["policy_kwargs"])
    if isinstance(params.get("replay_buffer_class"), str):
        import stable_baselines3
        from stable_baselines3.common import buffers

        name = params["replay_buffer_class"]
        if name not in REPLAY_BUFFERS:
            raise ValueError(f"replay_buffer_class {name!r}; valid: {', '.join(REPLAY_BUFFERS)}")
        if "." in name:  # the project's (the dotted name rl_zoo3 takes too)
            import importlib

            module, _, cls = name.rpartition(".")
            params["replay_buffer_class"] = getattr(importlib.import_module(module), cls)
        else:
            params["replay_buffer_class"] = getattr(stable_baselines3, name, None) or getattr(buffers, name)
    if isinstance(params.get("replay_buffer_kwargs"), str):
        params["replay_buffer_kwargs"] = parse_python_literal(params["replay_buffer_kwargs"])
    if not isinstance(params.get("replay_buffer_kwargs", {}), dict):
        raise ValueError(f"replay_buffer_kwargs must be a dict, got {params['replay_buffer_kwargs']!r}")
    from tasks.policies.optimizers import with_fast_optimizer
    from tasks.policies.set_policy import is_set_policy, layout_kwargs

    if is_set_policy(hyper["policy"]):  # the object-set policy reads the env's layout (tasks/policies/set_policy.py)
        if normalize_kwargs(hyper.get("normalize")) is not None or int(hyper.get("frame_stack") or 0) > 1:
            raise ValueError("policy SetPolicy reads the raw observation through its layout: normalize and "
                             "frame_stack are not supported with it (HistoryStack is)")
        params["policy_kwargs"] = {**layout_kwargs(env), **params.get("policy_kwargs", {})}
    # torch's fused Adam unless the entry chooses (tasks/policies/optimizers.py: the same update, faster)
    params["policy_kwargs"] = with_fast_optimizer(params.get("policy_kwargs"))
    if hyper.get("noise_type"):
        from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise

        if hyper["noise_type"] not in NOISE_TYPES:
            raise ValueError(f"noise_type {hyper['noise_type']!r}; valid: {', '.join(NOISE_TYPES)}")
        n = env.action_space.shape[0]
        span = (env.action_space.high - env.action_space.low) / 2.0
        sigma = float(hyper.get("noise_std", 0.1)) * span
        noise_cls = {"normal": NormalActionNoise, "ornstein-uhlenbeck": OrnsteinUhlenbeckActionNoise}[
            hyper["noise_type"]]
        params["action_noise"] = noise_cls(mean=np.zeros(n), sigma=sigma)
    return params


def build_model(algo: str, hyper: dict[str, Any], env, seed: int, tb_dir: Path | None):  # type: ignore[no-untyped-def]
    """The SB3 model from zoo hyperparameters (see :func:`model_params`); SAC's and DDPG's ``MlpPolicy`` and
    ``MultiInputPolicy`` as :mod:`tasks.policies.constant_critic`'s classes (the same updates, less work)."""
    from tasks.policies.constant_critic import policy_class

    return algo_class(algo)(policy_class(algo, hyper["policy"]), env, seed=seed, verbose=0,
                            tensorboard_log=str(tb_dir) if tb_dir is not None else None,
                            **model_params(algo, hyper, env))


def open_trained_agent(path: str | Path, algo: str) -> Any:
    """The agent (:class:`tasks.training.agent.Agent`) a fine-tuning run starts from; a :class:`UsageError` when it is
    missing or of another algorithm."""
    from tasks.training.agent import Agent

    path = Path(path)
    if not path.is_absolute() and not path.exists():  # zoo entries name agents from the repository root
        path = ROOT / path
    agent = Agent.open(path)
    if agent.algo != algo:
        raise UsageError(f"trained_agent {str(path)!r} is a {algo_name(agent.algo)} agent; this run is "
                         f"{algo_name(algo)}")
    return agent


def fine_tune_model(agent: Any, algo: str, hyper: dict[str, Any], env, seed: int,  # type: ignore[no-untyped-def]
                    tb_dir: Path | None):
    """The agent's networks (actor, critics, their targets, SAC's entropy coefficient) on ``env`` with the
    run's hyperparameters (learning rate, buffer, ``learning_starts``, ...) and a fresh replay buffer: the
    zoo's ``--trained-agent``. The policy's architecture is the agent's (``policy_kwargs`` of ``hyper`` are
    not applied); observation and action spaces must match, else a :class:`UsageError`.

    SB3's ``load`` keeps the agent's learned entropy weight whatever ``ent_coef`` says (measured: the shipped
    shaping-nodyn SAC's 0.0506 under ``auto_0.01``), so an entry's ``ent_coef: "auto_<x>"`` sets the weight the
    run starts from to ``x`` here (tuned on from there); plain ``"auto"`` keeps the agent's."""
    params = {k: v for k, v in model_params(algo, hyper, env).items() if k != "policy_kwargs"}
    try:
        model = algo_class(algo).load(agent.model_path, env=env, device="auto",
                                      tensorboard_log=str(tb_dir) if tb_dir is not None else None, **params)
    except ValueError as exc:  # SB3: the spaces do not match
        raise UsageError(f"trained_agent {str(agent.path)!r} does not fit this task: "
                         f"{' '.join(str(exc).split())}") from None
    start = hyper.get("ent_coef")
    if isinstance(start, str) and start.startswith("auto_") and getattr(model, "log_ent_coef", None) is not None:
        import torch as th

        with th.no_grad():
            model.log_ent_coef.fill_(float(np.log(float(start.split("_", 1)[1]))))
    model.set_random_seed(seed)
    return model


def _learn_from_demonstrations(model: Any, factory: EnvFactory, hyper: dict[str, Any], seed: int,
                               run: RunFolder, stop: _Stop) -> float:
    """The zoo key ``demonstrations`` on a new run, or one stopped during DAgger: the actor trained by DAgger on
    the expert (:mod:`tasks.policies.demonstrations`; its state in the run folder after every iteration, a SIGTERM
    raising :class:`Terminated` at an episode's end), the record in ``demonstrations.yml``; returns its wall
    time (s)."""

    from tasks.policies.demonstrations import Demonstrations, pretrain_actor

    with stop:
        record = pretrain_actor(model, factory.make, Demonstrations.parse(hyper["demonstrations"]),
                                env_seed(seed, "demo"), state_dir=run.dagger_dir,
                                stop=lambda: stop.requested)
    run.write_demonstrations(record)
    return float(record["wall_s"])


class _Stop:
    """SIGTERM asks training to stop at the next step (then it saves); restored on exit."""

    def __init__(self) -> None:
        self.requested = False
        self._previous: Any = None

    def __enter__(self) -> _Stop:
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGTERM, self._handle)
        return self

    def _handle(self, signum: int, frame: Any) -> None:
        self.requested = True

    def __exit__(self, *exc: object) -> None:
        if self._previous is not None:
            signal.signal(signal.SIGTERM, self._previous)


def _checkpoint_callback(run: RunFolder, freq: int, stop: _Stop, state: Any):  # type: ignore[no-untyped-def]
    from stable_baselines3.common.callbacks import BaseCallback

    class CheckpointCallback(BaseCallback):
        """A checkpoint every ``freq`` env steps (at multiples of ``freq`` with ``train_freq: 1``), written at
        the end of a rollout, when the step's transition is in the replay buffer; a SIGTERM ends training at
        the next rollout end."""

        def _on_training_start(self) -> None:
            self._next = (self.num_timesteps // freq + 1) * freq if freq else None

        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:
            if self._next is not None and self.num_timesteps >= self._next:
                state()
                self._next = (self.num_timesteps // freq + 1) * freq
            if stop.requested:
                raise Terminated

    return CheckpointCallback()


def _open_agent_and_stats(hyper: dict[str, Any], algo: str) -> tuple[Any, Any]:
    """The zoo key ``trained_agent``'s agent and its VecNormalize statistics (None when it does not
    normalise); a :class:`UsageError` when its normalisation is not the run's."""
    agent = open_trained_agent(hyper["trained_agent"], algo)
    if (agent.vecnormalize is not None) != (normalize_kwargs(hyper.get("normalize")) is not None):
        raise UsageError(f"trained_agent {hyper['trained_agent']!r} "
                         f"{'normalises' if agent.vecnormalize else 'does not normalise'} its "
                         "observations; the run's normalize must match")
    return agent, (_read_stats(agent.vecnormalize) if agent.vecnormalize is not None else None)


def _check_inputs(seed: int | None, steps: int | None, eval_freq: int, eval_episodes: int,
                  checkpoint_freq: int) -> None:
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= MAX_SEED):
        raise UsageError(f"seed must be an integer from 0 to {MAX_SEED} (got {seed!r})")
    if steps is not None:
        positive_int("steps (the run's total env steps)", steps)
    positive_int("eval_freq", eval_freq)
    positive_int("eval_episodes", eval_episodes)
    positive_int("checkpoint (env steps between checkpoints; 0: only at the end)", checkpoint_freq, minimum=0)


def _load_checkpoint(run: RunFolder, algo: str, ckpt: Checkpoint) -> tuple[Any, Any]:
    """The model with its replay buffer, and the VecNormalize statistics, of ``ckpt``, all in memory; a
    :class:`UsageError` naming the file that does not load. Nothing in the folder is touched."""
    cls = algo_class(algo)
    # SB3 builds a HerReplayBuffer (recipe her) only with the env, which computes its relabelled rewards
    her = run.read_hyper().get("replay_buffer_class") in HER_BUFFERS
    env = EnvFactory.from_run(run).make_vec(0) if her else None
    try:
        model = cls.load(ckpt.model, env=env, device="auto")
    except Exception as exc:  # a zip that is not a model of this algorithm, or truncated
        raise UsageError(f"{ckpt.model} does not load as a {algo_name(algo)} model ({' '.join(str(exc).split())})"
                         ) from None
    if ckpt.replay_buffer.exists():
        try:
            model.load_replay_buffer(ckpt.replay_buffer)
        except Exception as exc:
            raise UsageError(f"{ckpt.replay_buffer} is truncated or corrupt ({type(exc).__name__}: "
                             f"{' '.join(str(exc).split())})") from None
    elif not ckpt.state.get("legacy"):
        raise UsageError(f"{ckpt.replay_buffer} is missing")
    return model, (_read_stats(ckpt.vecnormalize) if ckpt.vecnormalize is not None else None)


def _read_stats(path: Path) -> Any:
    """Pickled VecNormalize statistics; a :class:`UsageError` naming the file when it does not load."""
    try:
        with open(path, "rb") as fh:
            return pickle.load(fh)
    except Exception as exc:
        raise UsageError(f"{path} is truncated or corrupt ({type(exc).__name__})") from None


def _warn(message: str) -> None:
    """A one-line warning on stderr."""
    print(f"warning: {' '.join(message.split())}", file=sys.stderr, flush=True)


def _resume_checkpoint(run: RunFolder, algo: str) -> tuple[Checkpoint, Any, Any]:
    """The newest checkpoint of ``run`` that is intact (every checksum recomputed) and loads, with its model
    and VecNormalize statistics. Each newer one passed over (corrupt, or not loading) is named in a one-line
    warning; a :class:`UsageError` naming the newest one's problem when none loads."""
    intact, broken = run.scan_checkpoints(fresh=True)
    if not intact:  # a run folder from before checkpoints, or the error naming the newest one's problem
        ckpt = run.latest_checkpoint(fresh=True)
        return (ckpt, *_load_checkpoint(run, algo, ckpt))
    failed: list[tuple[int, str]] = []
    first_error: UsageError | None = None
    for ckpt in reversed(intact):
        try:
            model, stats = _load_checkpoint(run, algo, ckpt)
        except UsageError as exc:
            failed.append((ckpt.steps, str(exc)))
            first_error = first_error or exc
            continue
        passed = sorted([(c.steps, problem) for c, problem in broken if c.steps > ckpt.steps] + failed,
                        reverse=True)
        for _, problem in passed:
            _warn(f"{problem}; resuming from the previous intact checkpoint {ckpt.path}")
        return ckpt, model, stats
    assert first_error is not None
    raise first_error


def _evaluations_at(run: RunFolder, ckpt: Checkpoint | None, done: int) -> dict[str, np.ndarray] | None:
    """The evaluation record as of the resumed checkpoint (reads only): the checkpoint's own copy, else the
    run's ``evaluations.npz`` cut to its first ``done`` env steps; None without one. A file that does not load
    is named in a one-line warning and passed over."""
    from tasks.training.callbacks import read_evaluations

    for path in (ckpt.evaluations if ckpt is not None else None, run.evaluations):
        if path is None or not path.exists():
            continue
        try:
            data = read_evaluations(path)
        except ValueError as exc:
            _warn(f"{exc}; " + ("its evaluations are dropped (moved to evaluations.npz.corrupt)"
                                if path == run.evaluations else "using the run's evaluations.npz"))
            continue
        keep = data["timesteps"] <= done
        return {k: v[keep] for k, v in data.items() if len(v) == len(keep)}
    return None


def _write_evaluations(run: RunFolder, history: dict[str, np.ndarray] | None) -> None:
    """Make the run's ``evaluations.npz`` the record ``history`` (atomically); with no record, a corrupt file
    is moved to ``evaluations.npz.corrupt`` and one with only evaluations after the checkpoint removed."""
    from tasks.training.callbacks import read_evaluations

    if history is not None and len(history["timesteps"]):
        with atomic_path(run.evaluations, ".npz") as tmp:
            np.savez(tmp, **history)
    elif run.evaluations.exists():
        try:
            read_evaluations(run.evaluations)
        except ValueError:
            os.replace(run.evaluations, run.evaluations.with_name("evaluations.npz.corrupt"))
        else:
            run.evaluations.unlink()


def _continue_monitor_clock(env: Any, run: RunFolder) -> None:
    """Count each resumed Monitor's ``t`` column from its file's ``t_start``, so ``t`` keeps growing across
    sessions (wall time since the run started, s) instead of restarting at each resume."""
    for rank in range(env.num_envs):
        start = run.monitor_start(rank)
        if start is not None:
            env.set_attr("t_start", start, indices=[rank])


@dataclass
class _Session:
    """What one training session of a run starts from: a new run, or a resume at ``done`` env steps."""

    run: RunFolder
    task: str
    algo: str
    seed: int
    hyper: dict[str, Any]
    env_overrides: dict[str, Any]
    eval_episodes: int
    total: int
    args: dict[str, Any]
    resume: bool = False
    done: int = 0
    model: Any = None
    stats: Any = None
    agent: Any = None  # the trained agent a fine-tuning run starts from
    in_dagger: bool = False  # a resumed run that was stopped during its demonstrations
    ckpt: Checkpoint | None = None
    history: dict[str, np.ndarray] | None = None  # the evaluations to continue
    segments: list[dict[str, Any]] = field(default_factory=list)
    wall_before: float = 0.0


def _open_resume(run: RunFolder, task: str | None, algo: str | None, seed: int | None, steps: int | None,
                 overrides: bool) -> _Session:
    """A resume of ``run`` (held locked) from its newest checkpoint that loads, or from its last DAgger
    iteration; a :class:`UsageError` for a task, algorithm or seed other than the run's, any override, or
    nothing to train. Reads only."""
    args = run.read_args()
    if args.get("task") in LEGACY_TASKS:  # a run of an old method-task: its task and recipe of today
        args["task"], args["recipe"] = LEGACY_TASKS[args["task"]]
    for key, given in (("task", task), ("algo", algo), ("seed", seed)):
        if given is not None and given != args.get(key, 0):
            raise UsageError(f"{run.path} was trained with {key} {args.get(key, 0)!r}, not {given!r} "
                             f"(leave {key.upper()} out to resume it)")
    if overrides:
        raise UsageError("a resumed run keeps its hyperparameters and env parameters; give none")
    hyper = run.read_hyper()
    s = _Session(run, args["task"], args["algo"], int(args.get("seed", 0)), hyper,
                 dict(args.get("env_overrides") or {}), int(args.get("eval_episodes", 5)),
                 int(steps if steps is not None else args.get("steps", 0)), args, resume=True)
    s.in_dagger = not run.checkpoints() and has_dagger_state(run.path)
    if s.in_dagger:  # stopped during DAgger: the model is built as the new run built it, DAgger continues
        from tasks.policies.demonstrations import Demonstrations, load_state

        # a state that does not load fails here, before the folder is written to
        load_state(run.dagger_dir, Demonstrations.parse(hyper["demonstrations"]), env_seed(s.seed, "demo"))
        if hyper.get("trained_agent"):
            s.agent, s.stats = _open_agent_and_stats(hyper, s.algo)
    else:
        s.ckpt, s.model, s.stats = _resume_checkpoint(run, s.algo)
        s.done = int(s.model.num_timesteps)
        timing = s.ckpt.state if "segments" in s.ckpt.state else run.read_timing()
        s.segments = [seg for seg in timing.get("segments", []) if seg.get("end_step", 0) <= s.done]
        s.wall_before = float(timing.get("wall_s", sum(seg["wall_s"] for seg in s.segments)))
        s.history = _evaluations_at(run, s.ckpt, s.done)
    if s.total <= s.done:
        raise UsageError(f"{run.path} already has {s.done} env steps and STEPS is the run's total: give "
                         f"STEPS above {s.done} to train on")
    return s


def _new_run(task: str | None, algo: str | None, seed: int | None, steps: int | None, eval_episodes: int,
             hyper_overrides: dict[str, Any] | None, env_overrides: dict[str, Any] | None,
             conf_file: Path | None, log_dir: Path, recipe: str | None = None) -> _Session:
    """A new run: inputs validated (a bad env parameter or wrapper fails here, before any folder exists),
    then its folder created. ``recipe`` (default: the task's, :mod:`tasks.catalogue.recipes`) picks the zoo file unless
    ``conf_file`` is given."""
    if task is None:
        raise UsageError("give a task (or a run to resume)")
    algo = algo or "sac"
    seed = 0 if seed is None else seed
    if task in LEGACY_TASKS:  # an old method-task name: the task with its recipe
        new_task, new_recipe = LEGACY_TASKS[task]
        if recipe not in (None, new_recipe) or conf_file is not None:
            raise UsageError(f"{task!r} is task {new_task!r} with recipe {new_recipe!r} now: give TASK={new_task} "
                             f"and the recipe you want")
        print(f"{task} is now TASK={new_task} RECIPE={new_recipe}", flush=True)
        task, recipe = new_task, new_recipe
    spec = get_task(task)
    algo_class(algo)
    if conf_file is None:
        chosen, conf_file = recipe_conf_file(task, algo, recipe)
        recipe = chosen.name
        print(f"training {task} with recipe {recipe!r} ({chosen.description}); {algo}, seed {seed}; "
              f"hyperparameters from {_shown(conf_file)}", flush=True)
    elif recipe is not None:
        raise UsageError("give a recipe or a conf file, not both")
    hyper = {**task_hyperparams(algo, task, conf_file), **(hyper_overrides or {})}
    hyper = validate_hyperparams(algo, hyper, f"the hyperparameters of {task}")
    if hyper.get("demonstrations") and normalize_kwargs(hyper.get("normalize")) is not None:
        raise UsageError("demonstrations train the actor on raw observations: give no normalize with them")
    agent, stats = _open_agent_and_stats(hyper, algo) if hyper.get("trained_agent") else (None, None)
    env_overrides = dict(env_overrides or {})
    EnvFactory(task, hyper, env_overrides).make().close()
    total = positive_int("n_timesteps", int(steps if steps is not None else hyper["n_timesteps"]))
    args = {"task": task, "algo": algo, "recipe": recipe, "seed": seed, "steps": total, "eval_episodes": eval_episodes,
            "env_overrides": env_overrides, "env_kwargs": {**spec.env_kwargs, **env_overrides}, "resumes": []}
    s = _Session(RunFolder.create(log_dir, algo, task), task, algo, seed, hyper, env_overrides, eval_episodes,
                 total, args)
    s.agent, s.stats = agent, stats
    return s


def train(task: str | None, algo: str | None = None, seed: int | None = None, steps: int | None = None,
          resume: str | Path | None = None, log_dir: Path = LOG_DIR, eval_freq: int = 5000, eval_episodes: int = 5,
          progress_bar: bool = True, hyper_overrides: dict[str, Any] | None = None,
          env_overrides: dict[str, Any] | None = None, rerun: bool = True,
          checkpoint_freq: int = DEFAULT_CHECKPOINT, threads: int | None = DEFAULT_THREADS,
          conf_file: Path | None = None, on_stop: Callable[[str], None] | None = None,
          recipe: str | None = None) -> Path:
    """Train and return the run folder's path.

    ``steps`` is the run's total of env steps (see the module docstring). A checkpoint (model, replay buffer,
    VecNormalize statistics, a copy of the evaluations) is written atomically every ``checkpoint_freq`` env
    steps, at the end, on Ctrl-C and on SIGTERM. ``resume`` (a run folder) continues from its newest intact
    checkpoint (a corrupt one is passed over with a warning; a run stopped during its demonstrations, from its
    last finished DAgger iteration): task, algorithm and seed come from the run (giving others is an error);
    the monitor file and the evaluations are cut back to the checkpoint and continued (the evaluation schedule
    is on the run's steps), and nothing in the folder changes before the checkpoint has loaded. One process
    at a time trains in a run folder (a second gets a :class:`UsageError` naming the first's pid). With
    ``rerun``, evaluation episodes and training scalars go into the run's recording. ``threads``: torch
    threads (0 or None: torch's default). ``seed``: default 0 on a new run, the run's on a resume.
    ``on_stop`` is called with ``"SIGTERM"`` or ``"SIGINT"`` when a signal stopped the session (after its
    checkpoint is saved). Bad inputs raise :class:`UsageError` / ``ValueError`` and leave no run folder behind.
    """
    _check_inputs(seed, steps, eval_freq, eval_episodes, checkpoint_freq)
    set_threads(threads)
    options = {"eval_freq": eval_freq, "progress_bar": progress_bar, "rerun": rerun,
               "checkpoint_freq": checkpoint_freq, "on_stop": on_stop}
    if resume and recipe is not None:
        raise UsageError("a resume continues the run's own recipe: give no recipe with it")
    if resume:
        run = RunFolder.open(resume)
        with run.lock():
            session = _open_resume(run, task, algo, seed, steps, bool(hyper_overrides or env_overrides))
            return _train_session(session, **options)
    session = _new_run(task, algo, seed, steps, eval_episodes, hyper_overrides, env_overrides, conf_file, log_dir,
                       recipe)
    try:
        lock = session.run.lock()
    except BaseException:
        session.run.remove()
        raise
    with lock:
        return _train_session(session, **options)


def _train_session(s: _Session, eval_freq: int, progress_bar: bool, rerun: bool, checkpoint_freq: int,
                   on_stop: Callable[[str], None] | None) -> Path:
    """Build the envs and the model of session ``s``, write the run's metadata, then train (DAgger first where
    the run has ``demonstrations``) and save; the run folder is locked by the caller."""
    from tasks.training.callbacks import RunEvalCallback, StopAtTarget, zoo_callbacks

    run, seed, done = s.run, s.seed, s.done
    spec = get_task(s.task)
    factory = EnvFactory(s.task, s.hyper, s.env_overrides)
    env: Any = None
    eval_env: Any = None

    def discard() -> None:
        """A session failed before training: close its envs and (not on a resume) remove its folder."""
        for e in (env, eval_env):
            if e is not None:
                with contextlib.suppress(Exception):
                    e.close()
        if not s.resume:
            run.remove()

    try:
        if s.resume and not s.in_dagger:  # the episodes logged after the checkpoint go (the model has loaded)
            run.trim_monitors(s.ckpt.monitor_rows if s.ckpt else None, done // factory.n_envs)
        env = factory.normalized(factory.make_vec(env_seed(seed, "train", done), run.path, append=s.resume),
                                 stats=s.stats)
        if s.resume:
            _continue_monitor_clock(env, run)
        eval_env = factory.normalized(factory.make_vec(env_seed(seed, "eval", done), None, n_envs=1),
                                      training=False)
        if s.model is not None:
            model = s.model
            model.set_env(env)
            model.tensorboard_log = str(run.tb)
        elif s.agent is not None:
            model = fine_tune_model(s.agent, s.algo, s.hyper, env, seed, run.tb)
        else:
            model = build_model(s.algo, s.hyper, env, seed, run.tb)
        zoo_cbs = zoo_callbacks(s.hyper.get("callback"))
        stop_cb = next((c for c in zoo_cbs if isinstance(c, StopAtTarget)), None)
        eval_episodes = s.eval_episodes if stop_cb is None else stop_cb.eval_episodes  # the recipe's checks
        s.args["eval_episodes"] = eval_episodes
        freq = max(1, min(eval_freq if stop_cb is None else stop_cb.eval_freq, s.total))
        scorer = None
        if spec.env_id in SCORED_ENVS:
            score_seeds = range(env_seed(seed, "score"), env_seed(seed, "score") + eval_episodes)
            scorer = functools.partial(score_episodes, s.task, score_seeds, factory.make)
        eval_cb = RunEvalCallback(eval_env, run.evaluations, run.best_model, freq, eval_episodes, scorer,
                                  metric=None if spec.metric == "is_success" else spec.metric,
                                  gate=None if stop_cb is None else stop_cb.worth_evaluating)
        if stop_cb is not None:  # SB3's callback_after_eval: it reads each evaluation as it ends
            eval_cb.callback, stop_cb.parent = stop_cb, eval_cb
        if s.history is not None:
            eval_cb.restore(s.history)
    except BaseException:
        discard()
        raise
    # the session is ready: only now is the rest of the folder written to (and a resume recorded)
    if s.resume:
        run.remove_temporaries()
        if not s.in_dagger:
            _write_evaluations(run, s.history)
        s.args["resumes"] = [*s.args.get("resumes", []), {"from_step": done, "steps": s.total, "at": time.time()}]
        s.args["steps"] = s.total
    run.write_meta(spec.gym_id, s.hyper, s.args)
    stop = _Stop()
    wall_before = s.wall_before
    try:
        if s.hyper.get("demonstrations") and (s.in_dagger or not s.resume):
            try:
                wall_before += _learn_from_demonstrations(model, factory, s.hyper, seed, run, stop)
            except (Terminated, KeyboardInterrupt) as exc:  # the finished iterations are kept in the run folder
                for e in (env, eval_env):
                    e.close()
                signame = "SIGTERM" if isinstance(exc, Terminated) else "SIGINT"
                print(f"\n{_STOPPED[signame]} during the demonstrations; their finished iterations are saved in "
                      f"{run.path} (RESUME={run.path} continues them)")
                if on_stop is not None:
                    on_stop(signame)
                return run.path
            except BaseException:
                discard()
                raise
        stopped = _learn(s, model, env, eval_env, eval_cb, factory, freq, wall_before, stop, progress_bar, rerun,
                         checkpoint_freq, [c for c in zoo_cbs if c is not stop_cb])
    finally:
        if run.path.exists():
            run.remove_temporaries()
    if stopped is not None:
        print(f"\n{_STOPPED[stopped]} after {model.num_timesteps} steps; checkpoint saved in {run.path} "
              f"(RESUME={run.path} continues it)")
        if on_stop is not None:
            on_stop(stopped)
    elif stop_cb is not None and stop_cb.met_at is not None:  # the run is complete at the stop
        s.args["stopped_at_target"] = {"steps": stop_cb.met_at, "budget": s.total}
        s.args["steps"] = int(model.num_timesteps)
        run.write_meta(spec.gym_id, s.hyper, s.args)
        print(f"\nthe target was met at the evaluation after {stop_cb.met_at:,} env steps (of {s.total:,}): "
              "training stopped there (StopAtTarget)")
    return run.path


#: how a session stopped by each signal is reported
_STOPPED = {"SIGTERM": "terminated (SIGTERM)", "SIGINT": "interrupted"}


def _learn(s: _Session, model: Any, env: Any, eval_env: Any, eval_cb: Any, factory: EnvFactory, freq: int,
           wall_before: float, stop: _Stop, progress_bar: bool, rerun: bool, checkpoint_freq: int,
           zoo_cbs: list[Any]) -> str | None:
    """The RL steps of session ``s`` up to the run's total (or a :class:`StopAtTarget`), with the zoo's callbacks
    ``zoo_cbs``, the periodic evaluations, checkpoints and recording, and the final save; returns the signal that
    stopped it (``"SIGTERM"``, ``"SIGINT"``) or None."""
    from stable_baselines3.common.callbacks import CallbackList

    run, done = s.run, s.done
    start = time.perf_counter()

    def save() -> None:
        wall = round(wall_before + time.perf_counter() - start, 3)
        segment = {"start_step": done, "end_step": int(model.num_timesteps),
                   "wall_s": round(time.perf_counter() - start, 3)}
        timing = {"num_timesteps": int(model.num_timesteps), "wall_s": wall, "segments": [*s.segments, segment]}
        run.save_checkpoint(model, model.get_vec_normalize_env(), {**timing, "task": s.task, "algo": s.algo})
        run.write_timing(timing)

    from tasks.training.callbacks import ActorWarmup

    callbacks: list[Any] = [*zoo_cbs, eval_cb,
                            _checkpoint_callback(run, checkpoint_freq, stop, save)]
    if s.hyper.get("actor_warmup"):
        callbacks.insert(0, ActorWarmup(int(s.hyper["actor_warmup"])))
    recorder = None
    if rerun:
        from tasks.training.callbacks import RerunCallback

        recorder = RerunCallback(run.path, factory.make, freq, n_episodes=1, seed=env_seed(s.seed, "recorder"),
                                 path=run.next_recording())
        callbacks.append(recorder)
    stopped = None
    try:
        with stop:
            model.learn(total_timesteps=s.total - done, callback=CallbackList(callbacks),
                        progress_bar=progress_bar, reset_num_timesteps=not s.resume, tb_log_name="run")
    except Terminated:
        stopped = "SIGTERM"
    except KeyboardInterrupt:
        stopped = "SIGINT"
    finally:
        save()
        if recorder is not None and stopped:
            recorder.close()
        env.close()
        eval_env.close()
    return stopped


def _shown(path: Path) -> str:
    """``path`` relative to the working directory where it is inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def train_to(folder: Path, task: str, algo: str, seed: int, steps: int, recipe: str | None = None,
             hyper_overrides: dict[str, Any] | None = None, **options: Any) -> Path:
    """The run under ``folder`` trained to ``steps`` env steps, for a benchmark's cell: a new run when there is
    none, or when the last one stopped before its first checkpoint (removed, started again); the last run
    itself when it has trained to ``steps`` (stopped before it was scored); else that run resumed. ``options``
    go to :func:`train` (``progress_bar``, ``rerun``, ``eval_freq``, ...). Returns the run folder's path."""
    runs = RunFolder.find(folder, algo, task)
    run = runs[-1] if runs else None
    if run is not None and not run.has_model_or_checkpoint():
        print(f"{task} {algo} seed {seed}: {run.path} was stopped before its first checkpoint; started again",
              flush=True)
        run.remove()
        run = None
    if run is None:
        return train(task, algo, seed, steps=steps, log_dir=folder, recipe=recipe, hyper_overrides=hyper_overrides,
                     **options)
    if int(run.read_timing().get("num_timesteps", 0)) >= steps and run.model.exists():
        return run.path
    return train(None, resume=run.path, steps=steps, **options)


def final_scores(run: Path, episodes: int = 20, first_seed: int = 1000) -> str:
    """One line: the final model's score on the held-out episodes ``first_seed`` ... (the learning table's), the
    teacher's (the controller its recipe learns from: :func:`tasks.catalogue.recipes.entry_teacher`) and the
    task's classical controller's on the same episodes (the teacher once when they are the same)."""
    from tasks.catalogue.recipes import entry_teacher
    from tasks.evaluation.evaluate import default_controller, evaluate
    from tasks.training.agent import evaluate_agent

    seeds = range(first_seed, first_seed + episodes)
    agent = evaluate_agent(run, episodes=episodes, first_seed=first_seed)
    task = agent["task"]
    key = "normalised_score" if "normalised_score" in agent else "success_rate"

    distance = get_task(task).metric == "distance"  # the position tasks: their targets read the final error too

    def show(summary: dict[str, Any]) -> str:
        if key == "normalised_score":
            return f"{summary[key]:.3f}"
        error = (f", median final error {np.median([e['final_loss'] for e in summary['episodes_detail']]) * 1e3:.2f} "
                 "mm" if distance else "")
        return f"{summary[key]:.0%} success{error}"

    classical = default_controller(get_task(task))
    teacher = entry_teacher(RunFolder.open(run).read_hyper())
    others = [] if teacher is None or teacher == classical else [
        f"teacher {teacher} {show(evaluate(task, controller=teacher, seeds=seeds))}"]
    others.append(f"{'teacher and ' if teacher == classical else ''}classical {classical} "
                  f"{show(evaluate(task, controller=classical, seeds=seeds))}")
    return (f"held-out score ({episodes} episodes, seeds {first_seed}-{first_seed + episodes - 1}): agent "
            f"{show(agent)}, {', '.join(others)} ({key})")


def parse_hyperparams(items: list[str] | None) -> dict[str, Any]:
    """``KEY=VALUE`` pairs (values as YAML 1.2 / zoo literals: ``1e-3`` is a number), like rl_zoo3's
    ``--hyperparams``."""
    import yaml

    from tasks.yaml_io import safe_load

    out: dict[str, Any] = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise UsageError(f"--hyperparams takes KEY=VALUE pairs (got {item!r})")
        try:
            out[key] = parse_python_literal(value) if "(" in value else safe_load(value)
        except (ValueError, SyntaxError, yaml.YAMLError):
            raise UsageError(f"--hyperparams {key}: cannot read {value!r}") from None
    return out


#: exit statuses of a session stopped by a signal (128 + the signal's number, as a shell reports it)
EXIT_STATUS = {"SIGTERM": 128 + signal.SIGTERM, "SIGINT": 128 + signal.SIGINT}


def main(argv: list[str] | None = None) -> None:
    """``python -m tasks.cli train --task position [--algo sac] [--seed 0] [--steps N] [--resume RUN] ...``.

    Exit status 0 when the run reached its total; a run stopped by SIGTERM exits 143 and one stopped by Ctrl-C
    130 (128 + the signal), each after saving its checkpoint, so a script never takes a stopped run for a
    finished one; 2 for a bad input."""
    from tasks.catalogue.configs import ALGOS
    from tasks.catalogue.tasks import TASKS

    parser = Parser(prog="train", description="Train an SB3 agent on a MagMan task.")
    parser.add_argument("--task", default=None, help=f"one of {', '.join(TASKS)}")
    parser.add_argument("--algo", default=None, help=f"one of {', '.join(ALGOS)} (default sac)")
    parser.add_argument("--seed", type=int, default=None,
                        help="default 0; a resume takes the run's (another is an error)")
    parser.add_argument("--steps", type=int, default=None, help="the run's total env steps (also on a resume)")
    parser.add_argument("--resume", default=None, help="a run folder to continue from its newest checkpoint")
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    parser.add_argument("--eval-freq", type=int, default=5000)
    parser.add_argument("--checkpoint", type=int, default=DEFAULT_CHECKPOINT,
                        help="env steps between checkpoints (0: only at the end)")
    parser.add_argument("--threads", type=int, default=DEFAULT_THREADS, help="torch threads (0: torch's default)")
    parser.add_argument("--recipe", default=None,
                        help=f"how to learn the task: one of {', '.join(RECIPES)} (default: the task's own)")
    parser.add_argument("--conf-file", type=Path, default=None, help="a zoo YAML file instead of the recipe's")
    parser.add_argument("--no-final-eval", action="store_true",
                        help="skip the held-out score of the final model (and the teacher's) at the end")
    parser.add_argument("--hyperparams", nargs="*", default=None, metavar="KEY=VALUE")
    parser.add_argument("--trained-agent", "-i", default=None,
                        help="fine-tune this agent (agent or run folder) instead of a fresh model")
    parser.add_argument("--no-rerun", action="store_true", help="no Rerun recording of the evaluations")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    if args.resume is None and args.task is None:
        parser.error(f"give --task (one of {', '.join(TASKS)}) or --resume RUN")
    if args.task is not None:
        get_task(args.task)
    if args.algo is not None:
        algo_class(args.algo)
    overrides = parse_hyperparams(args.hyperparams)
    if args.trained_agent is not None:
        overrides["trained_agent"] = args.trained_agent
    stops: list[str] = []
    run = train(args.task, args.algo, args.seed, args.steps, args.resume, args.log_dir, args.eval_freq,
                rerun=not args.no_rerun, checkpoint_freq=args.checkpoint, threads=args.threads,
                conf_file=args.conf_file, hyper_overrides=overrides or None,
                progress_bar=not args.no_progress, on_stop=stops.append, recipe=args.recipe)
    print(f"run folder: {run}")
    if not stops and not args.no_final_eval:
        print(final_scores(run), flush=True)
    if stops:
        print(f"stopped by {stops[-1]} before the run's total: exit status {EXIT_STATUS[stops[-1]]}", flush=True)
        raise SystemExit(EXIT_STATUS[stops[-1]])
