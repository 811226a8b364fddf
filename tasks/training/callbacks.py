"""SB3 callbacks of the experiment suite."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, EvalCallback

from tasks.training.run_folder import RECORDING_NAME, atomic_path, temporary_for

__all__ = ["RECORDING_NAME", "RunEvalCallback", "RerunCallback", "ActorWarmup", "StopAtTarget", "read_evaluations",
           "zoo_callbacks"]


def read_evaluations(path: Path) -> dict[str, np.ndarray]:
    """The arrays of an ``evaluations.npz`` (``timesteps``, ``results``, ``ep_lengths``, maybe ``successes``);
    a ``ValueError`` naming the file when it does not load (a truncated zip, say)."""
    try:
        with np.load(path) as data:
            return {key: np.array(data[key]) for key in data.files}
    except Exception as exc:
        raise ValueError(f"{path} is truncated or corrupt ({type(exc).__name__}: {' '.join(str(exc).split())})"
                         ) from None


class RunEvalCallback(EvalCallback):
    """SB3's ``EvalCallback`` (deterministic, silent) for a run folder that survives kills and resumes:

    - the schedule is on the run's env steps, not the session's: evaluations fall at multiples of ``eval_freq``
      steps (per env) of the whole run, so a run resumed in short sessions is still evaluated;
    - ``evaluations`` and ``best_model`` are written atomically (a temporary file renamed over them), never in
      place, so a kill cannot truncate them;
    - :meth:`restore` continues the record (and best score) of earlier sessions;
    - ``scorer`` (optional): a function of the model giving one normalised score per episode (shaping and
      mixing: :func:`tasks.training.train.score_episodes`), run after each evaluation and kept as ``scores`` (one row
      per evaluation) in ``evaluations.npz``: the curve the no-collapse criterion reads, on the task's own scale;
    - ``metric`` (optional): a reward term's name (the task's metric, e.g. the position tasks' ``distance``, m)
      whose value at each evaluation episode's last step is kept as ``final_losses`` (one row per evaluation):
      what a target on the median final error reads;
    - ``gate`` (optional): called with the model when an evaluation is due; False skips it (StopAtTarget's
      :meth:`StopAtTarget.worth_evaluating`)."""

    def __init__(self, eval_env: Any, evaluations: Path, best_model: Path, eval_freq: int,
                 n_eval_episodes: int, scorer: Callable[[Any], list[float]] | None = None,
                 metric: str | None = None, gate: Callable[[Any], bool] | None = None) -> None:
        super().__init__(eval_env, n_eval_episodes=n_eval_episodes, eval_freq=eval_freq, log_path=None,
                         best_model_save_path=None, deterministic=True, verbose=0)
        self.evaluations_file = Path(evaluations)
        self.best_model_file = Path(best_model)
        self.scorer = scorer
        self.metric = metric
        self.gate = gate
        self.evaluations_scores: list[list[float]] = []
        self.evaluations_final_losses: list[list[float]] = []
        self._final_losses: list[float] = []
        # SB3 writes its record here after each evaluation; it is renamed over ``evaluations`` at once
        self.log_path = str(temporary_for(self.evaluations_file, ".npz"))

    def restore(self, history: dict[str, np.ndarray]) -> None:
        """Continue the record ``history`` (:func:`read_evaluations`, cut to the resumed checkpoint)."""
        self.evaluations_timesteps = [int(t) for t in history["timesteps"]]
        self.evaluations_results = [list(r) for r in history["results"]]
        self.evaluations_length = [list(r) for r in history["ep_lengths"]]
        if "successes" in history and len(history["successes"]):
            self.evaluations_successes = [list(r) for r in history["successes"]]
        if "scores" in history and len(history["scores"]) == len(self.evaluations_timesteps):
            self.evaluations_scores = [list(r) for r in history["scores"]]
        if "final_losses" in history and len(history["final_losses"]) == len(self.evaluations_timesteps):
            self.evaluations_final_losses = [list(r) for r in history["final_losses"]]
        if self.evaluations_results:
            self.best_mean_reward = float(max(np.mean(r) for r in self.evaluations_results))

    def _on_training_start(self) -> None:
        super()._on_training_start()
        self.n_calls = int(self.model.num_timesteps) // int(self.model.n_envs)  # the run's steps so far

    @property
    def last_final_losses(self) -> list[float]:
        """The final metric of each episode of the latest evaluation (inside ``callback_after_eval`` too)."""
        return self._final_losses[-self.n_eval_episodes:]

    def _log_success_callback(self, locals_: dict[str, Any], globals_: dict[str, Any]) -> None:
        super()._log_success_callback(locals_, globals_)
        if self.metric is not None and locals_["done"]:
            terms = locals_["info"].get("reward_terms") or {}
            self._final_losses.append(float(terms.get(self.metric, float("nan"))))

    def _on_step(self) -> bool:
        evaluated, best = len(self.evaluations_timesteps), self.best_mean_reward
        if self.eval_freq > 0 and self.n_calls % self.eval_freq == 0:  # an evaluation is due
            if self.gate is not None and not self.gate(self.model):
                return True  # an evaluation the gate expects to fail: skipped
            self._final_losses = []
        go_on = super()._on_step()
        if len(self.evaluations_timesteps) > evaluated:
            extra: dict[str, np.ndarray] = {}
            if self.scorer is not None:
                self.evaluations_scores.append([float(x) for x in self.scorer(self.model)])
                if len(self.evaluations_scores) == len(self.evaluations_timesteps):  # a record that has them all
                    extra["scores"] = np.array(self.evaluations_scores)
            if self.metric is not None:
                self.evaluations_final_losses.append(self.last_final_losses)
                if len(self.evaluations_final_losses) == len(self.evaluations_timesteps):
                    extra["final_losses"] = np.array(self.evaluations_final_losses)
            if extra:
                with np.load(self.log_path) as data:
                    arrays = {key: np.array(data[key]) for key in data.files}
                np.savez(self.log_path, **arrays, **extra)
            os.replace(self.log_path, self.evaluations_file)
        if self.best_mean_reward > best:
            with atomic_path(self.best_model_file, ".zip") as tmp:
                self.model.save(tmp)
        return go_on


class RerunCallback(BaseCallback):
    """One Rerun recording per run (``<run>/recording.rrd``): every ``eval_freq`` steps, ``n_episodes``
    deterministic evaluation episodes logged under ``eval/`` (timeline ``eval_step``, and ``train_step``),
    and the training scalars under ``train/`` on ``train_step``: episode reward and success of each finished
    training episode, and SB3's losses at each rollout end. Nothing is logged per training step.

    ``make_env`` builds the env the policy trained on (:meth:`tasks.training.envs.EnvFactory.make`: same wrappers and
    frame stacking); observations are normalised with the training env's live VecNormalize statistics before
    they reach the policy. ``path``: the recording (default ``<run_dir>/recording.rrd``)."""

    def __init__(self, run_dir: Path, make_env: Any, eval_freq: int, n_episodes: int = 1, seed: int = 0,
                 path: Path | None = None) -> None:
        super().__init__()
        self.run_dir = Path(run_dir)
        self.make_env = make_env
        self.eval_freq = max(1, eval_freq)
        self.n_episodes = n_episodes
        self.seed = seed
        self.path = Path(path) if path is not None else self.run_dir / RECORDING_NAME

    def _on_training_start(self) -> None:
        from magman_env.rerun_view import EpisodeRecorder, new_stream

        self._last_eval = self.num_timesteps
        self.env = self.make_env()
        self.stream = new_stream(self.path, application_id="magman-training", root="eval", env=self.env,
                                 training=True)
        self.recorder = EpisodeRecorder(self.env, self.stream, root="eval", timeline="eval_step")
        self._successes: list[float] = []

    def _scalar(self, name: str, value: float) -> None:
        import rerun as rr

        self.stream.reset_time()  # drop the evaluation timelines the recorder set
        self.stream.set_time("train_step", sequence=int(self.num_timesteps))
        self.stream.log(f"train/{name}", rr.Scalars(float(value)))

    def _on_step(self) -> bool:
        for info in self.locals.get("infos", []):
            if "episode" in info:
                self._scalar("episode_reward", info["episode"]["r"])
                self._successes.append(float(info.get("is_success", False)))
                self._scalar("success_rate_last_10", float(np.mean(self._successes[-10:])))
        if self.num_timesteps - self._last_eval >= self.eval_freq:
            self._last_eval = self.num_timesteps
            self.record_evaluation()
        return True

    def _on_rollout_end(self) -> None:
        for key, value in self.model.logger.name_to_value.items():
            if key.startswith("train/") and np.isscalar(value):
                self._scalar(key.split("/", 1)[1], float(value))

    def record_evaluation(self) -> None:
        """Run and log the evaluation episodes now."""
        from tasks.training.envs import ModelPolicy

        policy = ModelPolicy(self.model)
        for k in range(self.n_episodes):
            obs, _ = self.env.reset(seed=self.seed + k)
            self.recorder.begin()
            while True:
                action = policy(obs)
                obs, reward, terminated, truncated, info = self.env.step(action)
                self.recorder.record(info, reward, {"train_step": self.num_timesteps})
                if terminated or truncated:
                    break
            self.recorder.flush()

    def close(self) -> None:
        """Flush and close the recording without a last evaluation (training stopped by a signal)."""
        if getattr(self, "stream", None) is not None:
            self.stream.flush()
            self.stream.disconnect()
            self.env.close()
            self.stream = None

    def _on_training_end(self) -> None:
        self.record_evaluation()
        self.stream.flush()
        self.stream.disconnect()
        self.env.close()


class ActorWarmup(BaseCallback):
    """Critic warm-up for fine-tuning (zoo key ``actor_warmup``): for the first ``steps`` env steps of the run
    the actor (and DDPG's target actor) is put back to its weights at the start of training before every
    rollout, so the data are collected and the critics learn the value of the trained policy, on the new env,
    before the actor follows them. After it the actor's optimiser starts afresh (its moments were taken on
    gradients that were thrown away). SAC's entropy coefficient trains throughout.

    ``ramp`` (env steps, default 0: released at once): a slow release. After the warm-up the actor's learning
    rate rises linearly from 0 to its schedule's value over ``ramp`` env steps (:meth:`lr_factor`; the factor
    is applied around each step of the actor's optimiser, after SB3 has set the schedule's rate, and taken off
    after it). It follows the run's step count, so a resumed run continues it."""

    def __init__(self, steps: int, ramp: int = 0) -> None:
        super().__init__()
        for name, value in (("steps", steps), ("ramp", ramp)):
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ValueError(f"ActorWarmup {name} must be an integer >= 0, got {value!r}")
        self.steps, self.ramp = steps, ramp
        self.frozen = True
        self._hooks: list[Any] = []

    def lr_factor(self, num_timesteps: int) -> float:
        """The share of the actor's learning rate after ``num_timesteps`` env steps: 0 inside the warm-up (whose
        actor updates are thrown away), then rising linearly to 1 over ``ramp`` steps (1 at once without)."""
        if num_timesteps < self.steps:
            return 0.0
        return 1.0 if self.ramp == 0 else min(1.0, (num_timesteps - self.steps) / self.ramp)

    def _on_training_start(self) -> None:
        import copy

        policy = self.model.policy
        self._nets = [net for net in (policy.actor, getattr(policy, "actor_target", None)) if net is not None]
        self._saved = [copy.deepcopy(net.state_dict()) for net in self._nets]
        self.frozen = self.num_timesteps < self.steps
        if self.ramp:
            self._ramp_optimizer(policy.actor.optimizer)

    def _ramp_optimizer(self, optimizer: Any) -> None:
        rates: list[float] = []

        def scale(opt: Any, args: Any, kwargs: Any) -> None:
            rates[:] = [group["lr"] for group in opt.param_groups]
            factor = self.lr_factor(self.model.num_timesteps)
            for group in opt.param_groups:
                group["lr"] = group["lr"] * factor

        def restore(opt: Any, args: Any, kwargs: Any) -> None:
            for group, rate in zip(opt.param_groups, rates, strict=True):
                group["lr"] = rate

        self._hooks = [optimizer.register_step_pre_hook(scale), optimizer.register_step_post_hook(restore)]

    def _on_rollout_start(self) -> None:
        if not self.frozen:
            return
        for net, state in zip(self._nets, self._saved, strict=True):
            net.load_state_dict(state)
        if self.num_timesteps >= self.steps:
            self.frozen = False
            self.model.policy.actor.optimizer.state.clear()

    def _on_training_end(self) -> None:
        """A run that ends inside the warm-up saves the actor it started from."""
        if self.frozen:
            for net, state in zip(self._nets, self._saved, strict=True):
                net.load_state_dict(state)
        for hook in self._hooks:
            hook.remove()
        self._hooks = []

    def _on_step(self) -> bool:
        return True


#: the training episodes StopAtTarget's gate reads
GATE_EPISODES = 20


def _real(value: Any) -> bool:
    """A real number that is not a bool."""
    return isinstance(value, int | float) and not isinstance(value, bool)


class StopAtTarget(BaseCallback):
    """Training stops at the first periodic evaluation that meets the task's target (zoo ``callback:
    [tasks.training.callbacks.StopAtTarget: {success: 1.0, median_error: 0.0015, eval_freq: 1250,
    eval_episodes: 20}]``): mean success at least ``success`` and, where ``median_error`` (m) is given, the median
    of the episodes' final metric (the position tasks' goal distance) at most it. ``eval_freq`` (env steps) and
    ``eval_episodes`` set the run's periodic evaluations (the callback's own seeds, disjoint from the held-out
    ones); with ``gate``, an evaluation falls only where the training episodes succeed that often
    (:meth:`worth_evaluating`). This callback reads them as SB3's ``callback_after_eval`` of :class:`RunEvalCallback`
    (``tasks.training.train`` attaches it; elsewhere, as under ``rl_zoo3.train``, it has no evaluations to read
    and never stops a run). The model at the stop is the run's final model; the run counts as complete
    (``tasks.training.train`` records the stop in the run's args)."""

    def __init__(self, success: float, median_error: float | None = None, eval_freq: int = 5000,
                 eval_episodes: int = 5, gate: float | None = None) -> None:
        super().__init__()
        for name, value in (("success", success), ("gate", gate)):
            if value is not None and not (_real(value) and 0.0 <= value <= 1.0):
                raise ValueError(f"StopAtTarget {name} must be a number in [0, 1], got {value!r}")
        if median_error is not None and not (_real(median_error) and median_error > 0.0):
            raise ValueError(f"StopAtTarget median_error must be a positive number of metres, got {median_error!r}")
        for name, value in (("eval_freq", eval_freq), ("eval_episodes", eval_episodes)):
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"StopAtTarget {name} must be an integer >= 1, got {value!r}")
        self.gate = gate
        self.success, self.median_error = float(success), median_error
        self.eval_freq, self.eval_episodes = eval_freq, eval_episodes
        #: env steps of the evaluation that met the target (None until one does)
        self.met_at: int | None = None

    def worth_evaluating(self, model: Any) -> bool:
        """The gate: whether the last :data:`GATE_EPISODES` training episodes (SB3's ``ep_success_buffer``, the
        exploring policy's) succeeded at least ``gate`` of the time (always, without a gate). The evaluation of a
        policy whose training episodes mostly fail plays long failing episodes and is unlikely to meet the target;
        skipping it saves their time."""
        if self.gate is None:
            return True
        recent = list(getattr(model, "ep_success_buffer", []))[-GATE_EPISODES:]
        return len(recent) == GATE_EPISODES and float(np.mean(recent)) >= self.gate - 1e-9

    def met(self, successes: list[float], final_losses: list[float]) -> bool:
        """Whether one evaluation's episodes (successes 0/1, final metric values) meet the target."""
        if not successes or float(np.mean(successes)) < self.success - 1e-9:
            return False
        return self.median_error is None or (bool(final_losses) and
                                             float(np.median(final_losses)) <= self.median_error)

    def _on_step(self) -> bool:
        parent = self.parent
        if not isinstance(parent, RunEvalCallback) or not parent.evaluations_successes:
            return True
        if self.met(parent.evaluations_successes[-1], parent.last_final_losses):
            self.met_at = int(self.model.num_timesteps)
            return False
        return True


class TeacherPullDecay(BaseCallback):
    """The residual policy's ``teacher_pull`` (:mod:`tasks.policies.residual_policy`) decayed linearly to 0
    between env steps ``start`` and ``start + steps`` (zoo ``callback: [tasks.training.callbacks.TeacherPullDecay:
    {start: 10000, steps: 10000}]``): TD3+BC's pull toward the teacher while the critic is young, let go once it
    has learned the residual's value. The weight follows the run's step count, so a resumed run continues it."""

    def __init__(self, start: int, steps: int) -> None:
        super().__init__()
        if isinstance(start, bool) or not isinstance(start, int) or start < 0:
            raise ValueError(f"TeacherPullDecay start must be an integer >= 0, got {start!r}")
        if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
            raise ValueError(f"TeacherPullDecay steps must be an integer >= 1, got {steps!r}")
        self.start, self.steps = start, steps
        self.initial: float | None = None

    def weight(self, num_timesteps: int) -> float:
        """The pull's weight after ``num_timesteps`` env steps."""
        assert self.initial is not None
        return self.initial * min(1.0, max(0.0, 1.0 - (num_timesteps - self.start) / self.steps))

    def _on_training_start(self) -> None:
        actor = self.model.policy.actor
        if not hasattr(actor, "teacher_pull"):
            raise ValueError("TeacherPullDecay needs policy ResidualPolicy (its actor's teacher_pull)")
        self.initial = float(self.model.policy.teacher_pull)
        self._on_rollout_start()

    def _on_rollout_start(self) -> None:
        self.model.policy.actor.teacher_pull = self.weight(self.num_timesteps)

    def _on_step(self) -> bool:
        return True


#: the packages a zoo ``callback`` entry may name (as the zoo's own ``rl_zoo3.utils.get_callback_list`` reads it)
CALLBACK_PACKAGES = ("tasks.training.callbacks.", "stable_baselines3.common.callbacks.")


def zoo_callbacks(spec: Any) -> list[Any]:
    """The zoo's ``callback`` key, built as rl_zoo3 builds it; classes from :data:`CALLBACK_PACKAGES` only.
    ``ValueError`` (one line) for anything else."""
    from tasks.training.envs import zoo_classes

    out = []
    for cls, kwargs in zoo_classes(spec, "callback", CALLBACK_PACKAGES):
        try:
            out.append(cls(**kwargs))
        except TypeError as exc:
            raise ValueError(f"callback {cls.__name__}: {exc}") from None
    return out
