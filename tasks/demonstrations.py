"""Learning from a classical controller: the actor of a SAC / DDPG model trained by DAgger on an expert.

Zoo key ``demonstrations`` (a dict, e.g. ``"dict(expert='planner', iterations=12, episodes=20)"``): before
the run's RL steps, :func:`pretrain_actor` trains the model's actor by DAgger (Ross, Gordon and Bagnell 2011)
on the expert named by ``expert`` (any :data:`tasks.evaluate.CONTROLLERS` name that acts on the task's
action space: ``planner`` on the no-dynamics and hierarchical tasks, ``pid`` on position, ...):

1. iteration 0 rolls out the expert; every later iteration rolls out the current actor (deterministic) while
   the expert, reset on the same episode, labels every state the actor visits with the action it would take;
2. after each iteration the actor is regressed on every (observation, expert action) pair so far: mean squared
   error between its deterministic action and the expert's, both in SB3's [-1, 1] action scale (expert actions
   clipped to +-``LABEL_CLIP`` so a tanh-squashed actor can reach them), ``grad_steps`` Adam steps on batches
   of ``batch_size`` at ``learning_rate``.

With ``trained_agent`` DAgger continues from that agent's actor on the new env (e.g. a planner taught
without dynamics, taught again through the hierarchy). The RL run then starts from that actor
(``actor_warmup`` holds it while the critics learn its value, as for fine-tuning). With ``n_timesteps <=
learning_starts`` no RL update happens and the model saved is the imitation policy itself, in the algorithm's
format (``make evaluate``, ``trained_agent``, ``SAC.load``).

Decisions: the expert and the actor see the same observation (no privileged state); DAgger's mixing
coefficient is 1 in iteration 0 and 0 afterwards (the common choice); the demonstration episodes are reset
from the run's ``demo`` seed stream (:func:`tasks.train.env_seed`, disjoint from the held-out seeds); their
env steps are counted and written to the run folder (``demonstrations.yml``), since they are env steps the
agent learned from. ``normalize`` (VecNormalize) is refused: the expert reads raw observations, and
statistics gathered on the expert's states would not be the RL run's.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from tasks.errors import UsageError

#: largest |expert action| in SB3's [-1, 1] scale a label takes (tanh reaches 0.999 at atanh = 3.8)
LABEL_CLIP = 0.999


@dataclass(frozen=True)
class Demonstrations:
    """The zoo key ``demonstrations``: expert (controller name), DAgger iterations, episodes per iteration,
    Adam steps per iteration, batch size, learning rate."""

    expert: str
    iterations: int = 10
    episodes: int = 20
    grad_steps: int = 3000
    batch_size: int = 256
    learning_rate: float = 1e-3

    @classmethod
    def parse(cls, value: Any) -> Demonstrations:
        """From the zoo value (a dict); a :class:`UsageError` naming the bad field otherwise."""
        from tasks.evaluate import CONTROLLERS

        if not isinstance(value, dict) or "expert" not in value:
            raise UsageError(f"demonstrations takes dict(expert=..., iterations=..., ...), got {value!r}")
        fields = set(cls.__dataclass_fields__)
        unknown = sorted(set(value) - fields)
        if unknown:
            raise UsageError(f"demonstrations: unknown field(s) {', '.join(unknown)}; "
                             f"valid: {', '.join(sorted(fields))}")
        if value["expert"] not in CONTROLLERS:
            raise UsageError(f"demonstrations expert {value['expert']!r}: valid: {', '.join(CONTROLLERS)}")
        for key in ("iterations", "episodes", "grad_steps", "batch_size"):
            v = value.get(key, 1)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise UsageError(f"demonstrations {key} must be an integer >= 1, got {v!r}")
        lr = value.get("learning_rate", 1e-3)
        if isinstance(lr, bool) or not isinstance(lr, int | float) or not lr > 0:
            raise UsageError(f"demonstrations learning_rate must be a number > 0, got {lr!r}")
        return cls(**value)


def _deterministic_action(model: Any, obs: Any) -> Any:
    """The actor's deterministic action (torch, [-1, 1] scale) on a batch of (normalised) observations."""
    actor = model.policy.actor
    return actor(obs, deterministic=True) if hasattr(actor, "action_dist") else actor(obs)


def _check(expert: Any, name: str, env: gym.Env, obs: Any, first: bool) -> None:
    """Reset ``expert`` on ``env``; on the first episode, a :class:`UsageError` when it cannot act on it or
    its action is not of the env's action shape."""
    if not first:
        expert.reset(env)
        return
    try:
        expert.reset(env)
        shape = np.shape(expert(obs))
        expert.reset(env)
    except (AttributeError, KeyError, TypeError, ValueError, IndexError) as exc:
        raise UsageError(f"demonstrations expert {name!r} cannot act on this task "
                         f"({type(exc).__name__}: {' '.join(str(exc).split())})") from None
    if shape != env.action_space.shape:
        raise UsageError(f"demonstrations expert {name!r} gives actions of shape {shape}; the task's action "
                         f"space is {env.action_space}")


def pretrain_actor(model: Any, make_env: Callable[[], gym.Env], demo: Demonstrations, env_seed: int,
                   log: Callable[[str], None] | None = print) -> dict[str, Any]:
    """Train ``model``'s actor (SB3 SAC or DDPG) by DAgger on ``demo.expert`` in envs from ``make_env``; the
    first episode is reset with ``env_seed``, the rest continue its generator. DDPG's target actor is set to
    the result. Returns the record written to ``demonstrations.yml``: the settings, env steps, wall time
    (s) and each iteration's env steps, regression loss and mean return."""
    import torch as th

    from tasks.evaluate import make_controller

    expert = make_controller(demo.expert)
    policy = model.policy
    env = make_env()
    opt = th.optim.Adam(policy.actor.parameters(), lr=demo.learning_rate)
    rng = np.random.default_rng(env_seed)
    observations: list[np.ndarray] = []
    labels: list[np.ndarray] = []
    history: list[dict[str, float]] = []
    start = time.perf_counter()
    try:
        for it in range(demo.iterations):
            returns = []
            for _ in range(demo.episodes):
                first = not observations  # the run's first episode: seeded, and the expert checked
                obs, _ = env.reset(seed=env_seed if first else None)
                _check(expert, demo.expert, env, obs, first)
                total, done = 0.0, False
                while not done:
                    label = np.asarray(expert(obs), dtype=np.float32)
                    observations.append(np.array(obs, dtype=np.float32))
                    labels.append(np.clip(policy.scale_action(label), -LABEL_CLIP, LABEL_CLIP))
                    action = label if it == 0 else model.predict(obs, deterministic=True)[0]
                    obs, reward, terminated, truncated, _ = env.step(action)
                    total += float(reward)
                    done = terminated or truncated
                returns.append(total)
            x = th.as_tensor(np.stack(observations), device=policy.device)
            y = th.as_tensor(np.stack(labels), device=policy.device)
            policy.set_training_mode(True)
            loss = th.zeros(())
            for _ in range(demo.grad_steps):
                batch = th.as_tensor(rng.integers(0, len(x), demo.batch_size), device=policy.device)
                loss = ((_deterministic_action(model, x[batch]) - y[batch]) ** 2).mean()
                opt.zero_grad()
                loss.backward()
                opt.step()
            policy.set_training_mode(False)
            history.append({"iteration": it, "env_steps": len(observations), "loss": float(loss.detach()),
                            "mean_return": float(np.mean(returns))})
            if log is not None:
                log(f"DAgger iteration {it + 1}/{demo.iterations}: {len(observations)} labelled steps, "
                    f"loss {float(loss.detach()):.5f}, mean return of its episodes {np.mean(returns):.2f}")
    finally:
        env.close()
    if getattr(policy, "actor_target", None) is not None:
        policy.actor_target.load_state_dict(policy.actor.state_dict())
    return {**asdict(demo), "env_steps": len(observations), "wall_s": round(time.perf_counter() - start, 3),
            "first_env_seed": env_seed, "history": history}
