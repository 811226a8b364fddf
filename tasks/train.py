"""Train an SB3 agent on a catalogue task, in a run folder laid out like the RL Baselines3 Zoo's
(:mod:`tasks.run_folder`), with periodic atomic checkpoints, a save on SIGTERM and Ctrl-C, and resume.

``steps`` is the run's TOTAL number of env steps: a new run trains ``steps`` (default the zoo's
``n_timesteps``); a resumed run continues from its newest complete checkpoint until it has ``steps`` in all
(default: the total it was started with).
"""

from __future__ import annotations

import contextlib
import pickle
import signal
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from tasks.catalogue import get_task
from tasks.configs import (
    ZOO_KEYS,
    algo_class,
    parse_python_literal,
    resolve_policy_kwargs,
    task_hyperparams,
    validate_hyperparams,
)
from tasks.demonstrations import has_state as has_dagger_state
from tasks.envs import EnvFactory, normalize_kwargs, zoo_wrappers
from tasks.errors import Parser, Terminated, UsageError, positive_int
from tasks.run_folder import LOG_DIR, Checkpoint, RunFolder, env_folder_name
from tasks.threads import DEFAULT_THREADS, set_threads

__all__ = ["DEFAULT_CHECKPOINT", "LOG_DIR", "RunFolder", "build_model", "env_folder_name", "main",
           "normalize_kwargs", "train", "zoo_wrappers"]

#: env steps between checkpoints (``CHECKPOINT=`` / ``--checkpoint``; 0: only at the end and on a signal)
DEFAULT_CHECKPOINT = 10_000
UNSUPPORTED = ("callback", "vec_env_wrapper", "replay_buffer_class", "replay_buffer_kwargs")
#: the zoo's keys that are not the algorithm's arguments (``policy_kwargs`` is; the unsupported ones are refused)
ZOO_ONLY = ZOO_KEYS - {"policy_kwargs", *UNSUPPORTED}
NOISE_TYPES = ("normal", "ornstein-uhlenbeck")
MAX_SEED = 2**31 - 1
#: Env seeds kept for scoring final models (``benchmarks/learning.py`` and ``make evaluate`` use 1000-1019):
#: no training env, periodic evaluation or recorder is ever reset with one of them (see :func:`env_seed`).
HELD_OUT_SEEDS = range(1000, 2000)
#: offsets of the env seed streams from the run's seed: training env, periodic evaluation (EvalCallback),
#: the Rerun recorder's episodes, the expert's demonstrations (zoo key ``demonstrations``)
SEED_OFFSETS = {"train": 0, "eval": 10_000, "recorder": 20_000, "demo": 30_000}


def env_seed(seed: int, stream: str, done: int = 0) -> int:
    """The env seed of a run's ``stream`` (``SEED_OFFSETS``) after ``done`` env steps: ``seed + offset +
    done`` (a resume reseeds with the steps already trained), moved up by 10**6 when it would fall among
    :data:`HELD_OUT_SEEDS`. The training env is reset with it once (the Monitor's later resets continue its
    generator); the evaluation env likewise, so its episodes are the continuation of one generator too."""
    value = seed + SEED_OFFSETS[stream] + done
    return value + 1_000_000 if value in HELD_OUT_SEEDS else value


def model_params(algo: str, hyper: dict[str, Any], env) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    """The SB3 constructor arguments of zoo hyperparameters ``hyper`` on ``env`` (``policy`` and the zoo's own
    keys left out; ``policy_kwargs`` parsed, the set policy's layout added; DDPG's action noise built from
    ``noise_type`` / ``noise_std``)."""
    params = {k: v for k, v in hyper.items() if k not in ZOO_ONLY}
    unsupported = [k for k in UNSUPPORTED if k in params]
    if unsupported:
        raise ValueError(f"{unsupported}: not supported by make train; run rl_zoo3.train for these")
    if "policy_kwargs" in params:
        params["policy_kwargs"] = resolve_policy_kwargs(params["policy_kwargs"])
    from tasks.set_policy import is_set_policy, layout_kwargs

    if is_set_policy(hyper["policy"]):  # the object-set policy reads the env's layout (tasks/set_policy.py)
        if normalize_kwargs(hyper.get("normalize")) is not None or int(hyper.get("frame_stack") or 0) > 1:
            raise ValueError("policy SetPolicy reads the raw observation through its layout: normalize and "
                             "frame_stack are not supported with it (HistoryStack is)")
        params["policy_kwargs"] = {**layout_kwargs(env), **params.get("policy_kwargs", {})}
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
    """The SB3 model from zoo hyperparameters (see :func:`model_params`)."""
    return algo_class(algo)(hyper["policy"], env, seed=seed, verbose=0,
                            tensorboard_log=str(tb_dir) if tb_dir is not None else None,
                            **model_params(algo, hyper, env))


def open_trained_agent(path: str | Path, algo: str) -> Any:
    """The agent (:class:`tasks.agent.Agent`) a fine-tuning run starts from; a :class:`UsageError` when it is
    missing or of another algorithm."""
    from tasks.agent import Agent

    path = Path(path)
    if not path.is_absolute() and not path.exists():  # zoo entries name agents from the repository root
        path = Path(__file__).resolve().parent.parent / path
    agent = Agent.open(path)
    if agent.algo != algo:
        raise UsageError(f"trained_agent {str(path)!r} is a {agent.algo.upper()} agent; this run is "
                         f"{algo.upper()}")
    return agent


def fine_tune_model(agent: Any, algo: str, hyper: dict[str, Any], env, seed: int,  # type: ignore[no-untyped-def]
                    tb_dir: Path | None):
    """The agent's networks (actor, critics, their targets, SAC's entropy coefficient) on ``env`` with the
    run's hyperparameters (learning rate, buffer, ``learning_starts``, ...) and a fresh replay buffer: the
    zoo's ``--trained-agent``. The policy's architecture is the agent's (``policy_kwargs`` of ``hyper`` are
    not applied); observation and action spaces must match, else a :class:`UsageError`."""
    params = {k: v for k, v in model_params(algo, hyper, env).items() if k != "policy_kwargs"}
    try:
        model = algo_class(algo).load(agent.model_path, env=env, device="auto",
                                      tensorboard_log=str(tb_dir) if tb_dir is not None else None, **params)
    except ValueError as exc:  # SB3: the spaces do not match
        raise UsageError(f"trained_agent {str(agent.path)!r} does not fit this task: "
                         f"{' '.join(str(exc).split())}") from None
    model.set_random_seed(seed)
    return model


def _learn_from_demonstrations(model: Any, factory: EnvFactory, hyper: dict[str, Any], seed: int,
                               run: RunFolder, stop: _Stop) -> float:
    """The zoo key ``demonstrations`` on a new run, or one stopped during DAgger: the actor trained by DAgger on
    the expert (:mod:`tasks.demonstrations`; its state in the run folder after every iteration, a SIGTERM
    raising :class:`Terminated` at an episode's end), the record in ``demonstrations.yml``; returns its wall
    time (s)."""
    import yaml

    from tasks.demonstrations import STATE_DIR, Demonstrations, pretrain_actor

    with stop:
        record = pretrain_actor(model, factory.make, Demonstrations.parse(hyper["demonstrations"]),
                                env_seed(seed, "demo"), state_dir=run.path / STATE_DIR,
                                stop=lambda: stop.requested)
    (run.path / "demonstrations.yml").write_text(yaml.safe_dump(record, sort_keys=False))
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


def _eval_history(run: RunFolder, callback: Any, upto: int) -> None:
    """Continue an EvalCallback's record (and best score) from the run's ``evaluations.npz``."""
    if not run.evaluations.exists():
        return
    data = np.load(run.evaluations)
    keep = data["timesteps"] <= upto
    callback.evaluations_timesteps = list(data["timesteps"][keep])
    callback.evaluations_results = [list(r) for r in data["results"][keep]]
    callback.evaluations_length = [list(r) for r in data["ep_lengths"][keep]]
    if "successes" in data and len(data["successes"]):
        callback.evaluations_successes = [list(r) for r in data["successes"][keep]]
    if callback.evaluations_results:
        callback.best_mean_reward = float(max(np.mean(r) for r in callback.evaluations_results))


def _open_agent_and_stats(hyper: dict[str, Any], algo: str) -> tuple[Any, Any]:
    """The zoo key ``trained_agent``'s agent and its VecNormalize statistics (None when it does not
    normalise); a :class:`UsageError` when its normalisation is not the run's."""
    agent = open_trained_agent(hyper["trained_agent"], algo)
    if (agent.vecnormalize is not None) != (normalize_kwargs(hyper.get("normalize")) is not None):
        raise UsageError(f"trained_agent {hyper['trained_agent']!r} "
                         f"{'normalises' if agent.vecnormalize else 'does not normalise'} its "
                         "observations; the run's normalize must match")
    return agent, (_read_stats(agent.vecnormalize) if agent.vecnormalize is not None else None)


def _check_inputs(seed: int, steps: int | None, eval_freq: int, eval_episodes: int, checkpoint_freq: int) -> None:
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= MAX_SEED:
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
    try:
        model = cls.load(ckpt.model, device="auto")
    except Exception as exc:  # a zip that is not a model of this algorithm, or truncated
        raise UsageError(f"{ckpt.model} does not load as a {algo.upper()} model ({' '.join(str(exc).split())})"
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


def train(task: str | None, algo: str | None = None, seed: int = 0, steps: int | None = None,
          resume: str | Path | None = None, log_dir: Path = LOG_DIR, eval_freq: int = 5000, eval_episodes: int = 5,
          progress_bar: bool = True, hyper_overrides: dict[str, Any] | None = None,
          env_overrides: dict[str, Any] | None = None, rerun: bool = True,
          checkpoint_freq: int = DEFAULT_CHECKPOINT, threads: int | None = DEFAULT_THREADS,
          conf_file: Path | None = None) -> Path:
    """Train and return the run folder's path.

    ``steps`` is the run's total of env steps (see the module docstring). A checkpoint (model, replay buffer,
    VecNormalize statistics) is written atomically every ``checkpoint_freq`` env steps, at the end, on Ctrl-C
    and on SIGTERM. ``resume`` (a run folder) continues from its newest complete checkpoint (a run stopped
    during its demonstrations, from its last finished DAgger iteration): task and algorithm
    come from the run (giving others is an error), the monitor file, evaluations and timing are appended to,
    and nothing in the folder changes before the checkpoint has loaded. With ``rerun``, evaluation episodes
    and training scalars go into the run's recording. ``threads``: torch threads (0 or None: torch's
    default). Bad inputs raise :class:`UsageError` / ``ValueError`` and leave no run folder behind.
    """
    from stable_baselines3.common.callbacks import CallbackList, EvalCallback

    _check_inputs(seed, steps, eval_freq, eval_episodes, checkpoint_freq)
    set_threads(threads)
    model: Any = None
    stats: Any = None
    agent: Any = None  # the trained agent a fine-tuning run starts from
    done = 0
    in_dagger = False  # a resumed run that was stopped during its demonstrations
    if resume:
        run = RunFolder.open(resume)
        args = run.read_args()
        for key, given in (("task", task), ("algo", algo)):
            if given is not None and given != args[key]:
                raise UsageError(f"{run.path} was trained with {key} {args[key]!r}, not {given!r} "
                                 f"(leave {key.upper()} out to resume it)")
        if hyper_overrides or env_overrides:
            raise UsageError("a resumed run keeps its hyperparameters and env parameters; give none")
        task, algo, seed = args["task"], args["algo"], int(args.get("seed", seed))
        hyper = run.read_hyper()
        env_overrides = dict(args.get("env_overrides") or {})
        eval_episodes = int(args.get("eval_episodes", eval_episodes))
        total = int(steps if steps is not None else args.get("steps", 0))
        in_dagger = not run.checkpoints() and has_dagger_state(run.path)
        if in_dagger:  # stopped during DAgger: the model is built as the new run built it, DAgger continues
            from tasks.demonstrations import STATE_DIR, Demonstrations, load_state

            # a state that does not load fails here, before the folder is written to
            load_state(run.path / STATE_DIR, Demonstrations.parse(hyper["demonstrations"]), env_seed(seed, "demo"))
            if hyper.get("trained_agent"):
                agent, stats = _open_agent_and_stats(hyper, algo)
            segments, wall_before = [], 0.0
        else:
            ckpt = run.latest_checkpoint()
            model, stats = _load_checkpoint(run, algo, ckpt)
            done = int(model.num_timesteps)
            timing = ckpt.state if "segments" in ckpt.state else run.read_timing()
            segments = [s for s in timing.get("segments", []) if s.get("end_step", 0) <= done]
            wall_before = float(timing.get("wall_s", sum(s["wall_s"] for s in segments)))
        if total <= done:
            raise UsageError(f"{run.path} already has {done} env steps and STEPS is the run's total: give "
                             f"STEPS above {done} to train on")
    else:
        if task is None:
            raise UsageError("give a task (or a run to resume)")
        algo = algo or "sac"
        spec = get_task(task)
        algo_class(algo)
        hyper = {**task_hyperparams(algo, task, conf_file), **(hyper_overrides or {})}
        hyper = validate_hyperparams(algo, hyper, f"the hyperparameters of {task}")
        if hyper.get("demonstrations") and normalize_kwargs(hyper.get("normalize")) is not None:
            raise UsageError("demonstrations train the actor on raw observations: give no normalize with them")
        if hyper.get("trained_agent"):
            agent, stats = _open_agent_and_stats(hyper, algo)
        env_overrides = dict(env_overrides or {})
        factory = EnvFactory(task, hyper, env_overrides)
        factory.make().close()  # a bad env parameter or wrapper fails here, before any folder exists
        total = int(steps if steps is not None else hyper["n_timesteps"])
        positive_int("n_timesteps", total)
        run = RunFolder.create(log_dir, algo, task)
        segments, wall_before = [], 0.0
        args = {"task": task, "algo": algo, "seed": seed, "steps": total, "eval_episodes": eval_episodes,
                "env_overrides": env_overrides, "env_kwargs": {**spec.env_kwargs, **env_overrides},
                "resumes": []}
    spec = get_task(task)
    factory = EnvFactory(task, hyper, env_overrides)
    env: Any = None
    eval_env: Any = None

    def discard() -> None:
        """A new run failed before training: close its envs and (not on a resume) remove its folder."""
        for e in (env, eval_env):
            if e is not None:
                with contextlib.suppress(Exception):
                    e.close()
        if not resume:
            run.remove()

    try:
        env = factory.normalized(factory.make_vec(env_seed(seed, "train", done), run.path, append=bool(resume)),
                                 stats=stats)
        eval_env = factory.normalized(factory.make_vec(env_seed(seed, "eval", done), None, n_envs=1),
                                      training=False)
        if model is not None:
            model.set_env(env)
            model.tensorboard_log = str(run.tb)
        elif agent is not None:
            model = fine_tune_model(agent, algo, hyper, env, seed, run.tb)
        else:
            model = build_model(algo, hyper, env, seed, run.tb)
    except BaseException:
        discard()
        raise
    # the model is loaded: only now is the folder written to
    if resume:
        args["resumes"] = [*args.get("resumes", []), {"from_step": done, "steps": total, "at": time.time()}]
        args["steps"] = total
    run.write_meta(spec.gym_id, hyper, args)
    stop = _Stop()
    if hyper.get("demonstrations") and (in_dagger or not resume):
        try:
            wall_before += _learn_from_demonstrations(model, factory, hyper, seed, run, stop)
        except (Terminated, KeyboardInterrupt) as exc:  # the finished iterations are kept in the run folder
            for e in (env, eval_env):
                e.close()
            print(f"\n{'terminated (SIGTERM)' if isinstance(exc, Terminated) else 'interrupted'} during the "
                  f"demonstrations; their finished iterations are saved in {run.path} "
                  f"(RESUME={run.path} continues them)")
            return run.path
        except BaseException:
            discard()
            raise
    freq = max(1, min(eval_freq, total))
    eval_cb = EvalCallback(eval_env, n_eval_episodes=eval_episodes, eval_freq=freq, log_path=str(run.path),
                           best_model_save_path=str(run.path), deterministic=True, verbose=0)
    if resume:
        _eval_history(run, eval_cb, done)
    start = time.perf_counter()

    def save() -> None:
        wall = round(wall_before + time.perf_counter() - start, 3)
        segment = {"start_step": done, "end_step": int(model.num_timesteps),
                   "wall_s": round(time.perf_counter() - start, 3)}
        timing = {"num_timesteps": int(model.num_timesteps), "wall_s": wall, "segments": [*segments, segment]}
        run.save_checkpoint(model, model.get_vec_normalize_env(), {**timing, "task": task, "algo": algo})
        run.write_timing(timing)

    callbacks: list[Any] = [eval_cb, _checkpoint_callback(run, checkpoint_freq, stop, save)]
    if hyper.get("actor_warmup"):
        from tasks.callbacks import ActorWarmup

        callbacks.insert(0, ActorWarmup(int(hyper["actor_warmup"])))
    recorder = None
    if rerun:
        from tasks.callbacks import RerunCallback

        recorder = RerunCallback(run.path, factory.make, freq, n_episodes=1, seed=env_seed(seed, "recorder"),
                                 path=run.next_recording())
        callbacks.append(recorder)
    interrupted = None
    try:
        with stop:
            model.learn(total_timesteps=total - done, callback=CallbackList(callbacks), progress_bar=progress_bar,
                        reset_num_timesteps=not resume, tb_log_name="run")
    except Terminated:
        interrupted = "terminated (SIGTERM)"
    except KeyboardInterrupt:
        interrupted = "interrupted"
    finally:
        save()
        if recorder is not None and interrupted:
            recorder.close()
        env.close()
        eval_env.close()
    if interrupted:
        print(f"\n{interrupted} after {model.num_timesteps} steps; checkpoint saved in {run.path} "
              f"(RESUME={run.path} continues it)")
    return run.path


def parse_hyperparams(items: list[str] | None) -> dict[str, Any]:
    """``KEY=VALUE`` pairs (values as YAML / zoo literals), like rl_zoo3's ``--hyperparams``."""
    import yaml

    out: dict[str, Any] = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise UsageError(f"--hyperparams takes KEY=VALUE pairs (got {item!r})")
        try:
            out[key] = parse_python_literal(value) if "(" in value else yaml.safe_load(value)
        except (ValueError, SyntaxError, yaml.YAMLError):
            raise UsageError(f"--hyperparams {key}: cannot read {value!r}") from None
    return out


def main(argv: list[str] | None = None) -> None:
    """``python -m tasks.cli train --task position [--algo sac] [--seed 0] [--steps N] [--resume RUN] ...``."""
    from tasks.catalogue import TASKS
    from tasks.configs import ALGOS

    parser = Parser(prog="train", description="Train an SB3 agent on a MagMan task.")
    parser.add_argument("--task", default=None, help=f"one of {', '.join(TASKS)}")
    parser.add_argument("--algo", default=None, help=f"one of {', '.join(ALGOS)} (default sac)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--steps", type=int, default=None, help="the run's total env steps (also on a resume)")
    parser.add_argument("--resume", default=None, help="a run folder to continue from its newest checkpoint")
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    parser.add_argument("--eval-freq", type=int, default=5000)
    parser.add_argument("--checkpoint", type=int, default=DEFAULT_CHECKPOINT,
                        help="env steps between checkpoints (0: only at the end)")
    parser.add_argument("--threads", type=int, default=DEFAULT_THREADS, help="torch threads (0: torch's default)")
    parser.add_argument("--conf-file", type=Path, default=None, help="a zoo YAML file instead of zoo_configs/")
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
    run = train(args.task, args.algo, args.seed, args.steps, args.resume, args.log_dir, args.eval_freq,
                rerun=not args.no_rerun, checkpoint_freq=args.checkpoint, threads=args.threads,
                conf_file=args.conf_file, hyper_overrides=overrides or None,
                progress_bar=not args.no_progress)
    print(f"run folder: {run}")
