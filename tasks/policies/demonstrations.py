"""Learning from a classical controller: the actor of a SAC / DDPG model trained by DAgger on an expert.

Zoo key ``demonstrations`` (a dict, e.g. ``"dict(expert='planner', iterations=12, episodes=20)"``): before
the run's RL steps, :func:`pretrain_actor` trains the model's actor by DAgger (Ross, Gordon and Bagnell 2011)
on the expert named by ``expert`` (any :data:`tasks.evaluation.evaluate.CONTROLLERS` name that acts on the task's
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
from the run's ``demo`` seed stream (:func:`tasks.training.train.env_seed`, disjoint from the held-out seeds); their
env steps are counted and written to the run folder (``demonstrations.yml``), since they are env steps the
agent learned from. ``normalize`` (VecNormalize) is refused: the expert reads raw observations, and
statistics gathered on the expert's states would not be the RL run's.

A run folder keeps the DAgger state after every iteration (``dagger/``: that iteration's labelled pairs, then
``state.pt`` with the actor, its optimiser, the batch and env generators and the history, written last and
atomically). A SIGTERM stops DAgger at the next env step or regression minibatch (within a fraction of a
second, not at the end of the iteration's ``grad_steps``); a resumed run continues from the last finished
iteration and ends with the actor an uninterrupted run would have (the iteration in progress is redone from
the same generator states).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from tasks.catalogue.demo_spec import Demonstrations
from tasks.errors import Terminated, UsageError
from tasks.training.run_folder import DAGGER_DIR, atomic_path

#: largest |expert action| in SB3's [-1, 1] scale a label takes (tanh reaches 0.999 at atanh = 3.8)
LABEL_CLIP = 0.999
#: the run folder's DAgger state: ``iteration_<k>.npz`` per finished iteration, ``state.pt`` written last
STATE_DIR = DAGGER_DIR  # the run folder's (tasks.training.run_folder.DAGGER_DIR)
STATE_FILE = "state.pt"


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


def has_state(run_path: str | Path) -> bool:
    """Whether the run folder holds a DAgger state to continue from (a run stopped during DAgger)."""
    return (Path(run_path) / STATE_DIR / STATE_FILE).exists()


def iterations_done(run_path: str | Path) -> int:
    """The DAgger iterations a run stopped during its demonstrations has finished (0 when it has no state)."""
    import torch as th

    if not has_state(run_path):
        return 0
    return int(th.load(Path(run_path) / STATE_DIR / STATE_FILE, weights_only=False)["iterations_done"])


def _save_state(state_dir: Path, it: int, chunk: tuple[np.ndarray, np.ndarray], state: dict[str, Any]) -> None:
    """Iteration ``it``'s labelled pairs, then the state that names it (atomic: a kill leaves the last one)."""
    import torch as th

    state_dir.mkdir(parents=True, exist_ok=True)
    with atomic_path(state_dir / f"iteration_{it}.npz") as tmp, open(tmp, "wb") as fh:
        np.savez(fh, observations=chunk[0], labels=chunk[1])
    with atomic_path(state_dir / STATE_FILE) as tmp:
        th.save(state, tmp)


def load_state(state_dir: Path, demo: Demonstrations, env_seed: int) -> tuple[dict[str, Any], np.ndarray, np.ndarray]:
    """The saved state and every finished iteration's pairs; a :class:`UsageError` when it is another
    DAgger's (other settings or seed) or a file is unreadable."""
    import torch as th

    try:
        state = th.load(state_dir / STATE_FILE, weights_only=False)
        chunks = [np.load(state_dir / f"iteration_{k}.npz") for k in range(state["iterations_done"])]
        observations = np.concatenate([c["observations"] for c in chunks])
        labels = np.concatenate([c["labels"] for c in chunks])
    except Exception as exc:
        raise UsageError(f"{state_dir} does not load as a DAgger state ({type(exc).__name__}: "
                         f"{' '.join(str(exc).split())})") from None
    if state["demo"] != asdict(demo) or state["env_seed"] != env_seed:
        raise UsageError(f"{state_dir} is the state of another DAgger ({state['demo']}, env seed "
                         f"{state['env_seed']}), not of {asdict(demo)} with env seed {env_seed}")
    return state, observations, labels


def _regress(model: Any, opt: Any, x: Any, y: Any, rng: np.random.Generator, demo: Demonstrations,
             check_stop: Callable[[], None]) -> Any:
    """``demo.grad_steps`` Adam steps of the actor's mean squared error to the labels ``y`` on the observations
    ``x`` (minibatches of ``demo.batch_size`` drawn with ``rng``); returns the last minibatch's loss.
    ``check_stop`` runs before every minibatch (a regression takes up to minutes: a SIGTERM acts at once)."""
    import torch as th

    policy = model.policy
    policy.set_training_mode(True)
    loss = th.zeros(())
    try:
        for _ in range(demo.grad_steps):
            check_stop()
            batch = th.as_tensor(rng.integers(0, len(x), demo.batch_size), device=policy.device)
            loss = ((_deterministic_action(model, x[batch]) - y[batch]) ** 2).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
    finally:
        policy.set_training_mode(False)
    return loss


def pretrain_actor(model: Any, make_env: Callable[[], gym.Env], demo: Demonstrations, env_seed: int,
                   log: Callable[[str], None] | None = print, state_dir: Path | None = None,
                   stop: Callable[[], bool] | None = None) -> dict[str, Any]:
    """Train ``model``'s actor (SB3 SAC or DDPG) by DAgger on ``demo.expert`` in envs from ``make_env``; the
    first episode is reset with ``env_seed``, the rest continue its generator. DDPG's target actor is set to
    the result. Returns the record written to ``demonstrations.yml``: the settings, env steps, wall time
    (s, all sessions together) and each iteration's env steps, regression loss and mean return.

    With ``state_dir`` the state is saved there after every iteration, and continued from when it exists
    (``model`` must then be the run's model as built, before any iteration). ``stop`` is asked before every
    episode, env step and regression minibatch; when it answers True, :class:`tasks.errors.Terminated` is
    raised (the iteration in progress is dropped: the state saved is the last finished iteration's)."""
    import torch as th

    from magman_env.control.registry import make_controller

    saved = None  # a stopped run's state, checked before anything is built
    if state_dir is not None and (state_dir / STATE_FILE).exists():
        saved = load_state(state_dir, demo, env_seed)
    expert = make_controller(demo.expert)
    policy = model.policy
    env = make_env()
    opt = th.optim.Adam(policy.actor.parameters(), lr=demo.learning_rate)
    rng = np.random.default_rng(env_seed)
    observations: list[np.ndarray] = []
    labels: list[np.ndarray] = []
    history: list[dict[str, float]] = []
    first_it, wall_before = 0, 0.0
    if saved is not None:
        state, obs_done, labels_done = saved
        policy.actor.load_state_dict(state["actor"])
        opt.load_state_dict(state["optimizer"])
        rng.bit_generator.state = state["rng"]
        env_rng = np.random.Generator(np.random.PCG64())
        env_rng.bit_generator.state = state["env_rng"]
        env.unwrapped.np_random = env_rng
        if state["expert_seed"] is not None:
            expert.seed = state["expert_seed"]
        observations, labels = list(obs_done), list(labels_done)
        history, first_it, wall_before = state["history"], state["iterations_done"], state["wall_s"]
        if log is not None:
            log(f"DAgger: continuing after iteration {first_it}/{demo.iterations} "
                f"({len(observations)} labelled steps)")
    start = time.perf_counter()

    def check_stop() -> None:
        if stop is not None and stop():
            raise Terminated

    try:
        for it in range(first_it, demo.iterations):
            returns = []
            n_before = len(observations)
            for _ in range(demo.episodes):
                check_stop()
                first = not observations  # the run's first episode: seeded, and the expert checked
                obs, _ = env.reset(seed=env_seed if first else None)
                _check(expert, demo.expert, env, obs, first)
                total, done = 0.0, False
                while not done:
                    check_stop()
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
            loss = _regress(model, opt, x, y, rng, demo, check_stop)
            history.append({"iteration": it, "env_steps": len(observations), "loss": float(loss.detach()),
                            "mean_return": float(np.mean(returns))})
            if state_dir is not None:
                # the expert's own episode counter (the Brownian and coverage controllers reseed from it)
                expert_seed = getattr(expert, "seed", None)
                _save_state(state_dir, it, (np.stack(observations[n_before:]), np.stack(labels[n_before:])),
                            {"iterations_done": it + 1, "demo": asdict(demo), "env_seed": env_seed,
                             "actor": policy.actor.state_dict(), "optimizer": opt.state_dict(),
                             "rng": rng.bit_generator.state, "env_rng": env.unwrapped.np_random.bit_generator.state,
                             "expert_seed": expert_seed if isinstance(expert_seed, int) else None,
                             "history": history, "wall_s": wall_before + time.perf_counter() - start})
            if log is not None:
                log(f"DAgger iteration {it + 1}/{demo.iterations}: {len(observations)} labelled steps, "
                    f"loss {float(loss.detach()):.5f}, mean return of its episodes {np.mean(returns):.2f}")
    finally:
        env.close()
    if getattr(policy, "actor_target", None) is not None:
        policy.actor_target.load_state_dict(policy.actor.state_dict())
    return {**asdict(demo), "env_steps": len(observations),
            "wall_s": round(wall_before + time.perf_counter() - start, 3), "first_env_seed": env_seed,
            "history": history}
