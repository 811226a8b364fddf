"""The object-set policies (tasks/policies/set_policy.py): equivariance of the actors and invariance of the critics to
float tolerance (SAC and DDPG; plain, delay line, HistoryStack; absent objects whatever their padding), the
layout inferred from the spaces, training through ``tasks.training.train``, a reload in a fresh process, one policy at
several object counts, and ``evaluate --n-objects``."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

pytest.importorskip("stable_baselines3")
import torch as th  # noqa: E402
from stable_baselines3 import DDPG, SAC  # noqa: E402

from magman_env.layout import ObservationLayout, observation_layout  # noqa: E402
from magman_env.wrappers import HistoryStack, VariableObjects  # noqa: E402
from tasks.catalogue.tasks import get_task  # noqa: E402
from tasks.policies.set_policy import (  # noqa: E402
    POLICY_NAME,
    POOLINGS,
    SetSACPolicy,
    SetTD3Policy,
    adapt_model,
    infer_layout,
    layout_kwargs,
)

ROOT = Path(__file__).resolve().parent.parent
TOL = 1e-5
SMALL = {"net_arch": [32, 32]}
SMOKE = {"policy": POLICY_NAME, "learning_starts": 50, "batch_size": 32, "buffer_size": 2000,
         "policy_kwargs": SMALL, "normalize": False}  # the position tasks normalise; the set policy may not


def build(kind: str, min_objects: int | None = None) -> gym.Env:
    """5 balls in position control: plain, with a 2-frame delay line, or HistoryStack over an env without
    velocities; ``min_objects``: VariableObjects from ``min_objects`` to 4 balls (one absent at least)."""
    spec = get_task("position-5")
    if kind == "plain":
        env = spec.make()
    elif kind == "delay":
        env = spec.make(delay=2)
    else:
        env = HistoryStack(spec.make(share_velocity=False), k=2)
    return VariableObjects(env, min_objects, 4) if min_objects else env


def observations(env: gym.Env, n: int = 6, seed: int = 0) -> np.ndarray:
    """A batch of observations along random rollouts, a new episode every 3 steps."""
    out = []
    env.action_space.seed(seed)
    for k in range(n):
        if k % 3 == 0:
            obs, _ = env.reset(seed=seed + k)
        out.append(obs)
        obs, _, term, trunc, _ = env.step(env.action_space.sample())
        if term or trunc:
            obs, _ = env.reset()
    return np.array(out, dtype=np.float32)


def permutation_index(layout: ObservationLayout, perm: np.ndarray) -> np.ndarray:
    """Indices that reorder a flat observation's objects by ``perm`` (new object i = old ``perm[i]``): the rows
    of every frame and the (Fx, Fy) pairs of every stacked action."""
    idx = np.arange(layout.size)
    per = layout.per_object
    for s in layout.frame_offsets:
        idx[s:s + layout.frame_size] = (s + perm[:, None] * per + np.arange(per)).reshape(-1)
    for s, _ in layout.action_blocks:
        idx[s:s + 2 * layout.n_objects] = (s + perm[:, None] * 2 + np.arange(2)).reshape(-1)
    return idx


def act_perm(perm: np.ndarray) -> np.ndarray:
    return (perm[:, None] * 2 + np.arange(2)).reshape(-1)


def model(algo: str, env: gym.Env, pooling: str = "meanmax") -> SAC | DDPG:
    cls = SAC if algo == "sac" else DDPG
    return cls(POLICY_NAME, env, policy_kwargs={**SMALL, **layout_kwargs(env), "pooling": pooling}, seed=0,
               device="cpu")


def actor_outputs(m: SAC | DDPG, obs: th.Tensor) -> list[th.Tensor]:
    """Every per-dimension output of the actor: SAC's mean, log std and deterministic action; DDPG's action."""
    with th.no_grad():
        if isinstance(m, SAC):
            mean, log_std, _ = m.policy.actor.get_action_dist_params(obs)
            return [mean, log_std, m.policy.actor(obs, deterministic=True)]
        return [m.policy.actor(obs)]


def q_values(m: SAC | DDPG, obs: th.Tensor, act: th.Tensor) -> th.Tensor:
    with th.no_grad():
        return th.cat(m.policy.critic(obs, act), dim=1)


@pytest.mark.parametrize("pooling", POOLINGS)
@pytest.mark.parametrize("algo", ["sac", "ddpg"])
@pytest.mark.parametrize("kind", ["plain", "delay", "history"])
def test_permuting_objects_permutes_actions_and_keeps_q(algo: str, kind: str, pooling: str) -> None:
    env = build(kind)
    layout = observation_layout(env)
    m = model(algo, env, pooling)
    obs = th.as_tensor(observations(env))
    act = th.rand(obs.shape[0], 10) * 2 - 1
    rng = np.random.default_rng(1)
    for _ in range(3):
        perm = rng.permutation(5)
        pobs = obs[:, permutation_index(layout, perm)]
        for out, pout in zip(actor_outputs(m, obs), actor_outputs(m, pobs), strict=True):
            assert th.allclose(out[:, act_perm(perm)], pout, atol=TOL)
        assert th.allclose(q_values(m, obs, act), q_values(m, pobs, act[:, act_perm(perm)]), atol=TOL)
    # a real policy: the permutation matters at all (outputs are not constant across objects)
    out = actor_outputs(m, obs)[-1]
    assert float(out.std()) > 0


@pytest.mark.parametrize("pooling", POOLINGS)
@pytest.mark.parametrize("algo", ["sac", "ddpg"])
@pytest.mark.parametrize("kind", ["plain", "history"])
def test_absent_objects_change_nothing_whatever_their_padding(algo: str, kind: str, pooling: str) -> None:
    env = build(kind, min_objects=2)
    layout = observation_layout(env)
    m = model(algo, env, pooling)
    batch = observations(env, 30, seed=3)
    absent = np.array([~layout.present(o) for o in batch])
    assert absent.any() and (~absent).any(axis=1).all()
    # every entry of an absent object except its newest x (the marker) gets garbage, and its actions too
    garbage = batch.copy()
    rng = np.random.default_rng(0)
    x_newest = layout.frame_offsets[-1] + layout.per_object * np.arange(5)
    for b in range(len(batch)):
        for i in np.flatnonzero(absent[b]):
            mask = np.zeros(layout.size, dtype=bool)
            for s in layout.frame_offsets:
                mask[s + i * layout.per_object:s + (i + 1) * layout.per_object] = True
            for s, _ in layout.action_blocks:
                mask[s + 2 * i:s + 2 * i + 2] = True
            mask[x_newest[i]] = False
            garbage[b, mask] = rng.uniform(-50, 50, int(mask.sum()))
    obs, gobs = th.as_tensor(batch), th.as_tensor(garbage)
    act = th.rand(len(batch), 10) * 2 - 1
    gact = act.clone()
    amask = th.as_tensor(np.repeat(absent, 2, axis=1))
    gact[amask] = th.rand(int(amask.sum())) * 2 - 1
    for out, gout in zip(actor_outputs(m, obs), actor_outputs(m, gobs), strict=True):
        assert th.allclose(out, gout, atol=TOL)
    action = actor_outputs(m, obs)[-1]
    assert th.all(action[amask] == 0)  # absent objects get no force
    assert th.allclose(q_values(m, obs, act), q_values(m, gobs, gact), atol=TOL)
    if algo == "sac":  # sampled actions too, and the log-probability sees only present objects
        th.manual_seed(0)
        a1, lp1 = m.policy.actor.action_log_prob(obs)
        th.manual_seed(0)
        a2, lp2 = m.policy.actor.action_log_prob(gobs)
        assert th.all(a1[amask] == 0) and th.allclose(a1, a2, atol=TOL) and th.allclose(lp1, lp2, atol=1e-4)


@pytest.mark.parametrize("pair_mlp", [False, True])
def test_relation_pool_is_the_pairwise_formula(pair_mlp: bool) -> None:
    """r_i = [mean, max] over present j of relu(W_e e_j + b + W_p (p_j - p_i)) (``relation``), or of
    relu(W_2 relu(W_e e_j + b + W_s e_i + W_p (p_j - p_i)) + b_2) (``pairs``), by explicit loops."""
    from tasks.policies.set_policy import SetEncoder

    th.manual_seed(0)
    enc = SetEncoder(5, [8, 8], 3, th.nn.ReLU, relation=(0, 1), pair_mlp=pair_mlp)
    x = th.randn(2, 4, 5)
    mask = th.tensor([[True, True, False, True], [True, False, False, False]])
    e = enc.phi(x)
    expected = th.zeros(2, 4, 2 * enc.pair_object.out_features)

    def message(b: int, i: int, j: int) -> th.Tensor:
        pre = enc.pair_object(e[b, j]) + enc.pair_position(x[b, j, :2] - x[b, i, :2])
        return th.relu(enc.pair_hidden(th.relu(pre + enc.pair_self(e[b, i])))) if pair_mlp else th.relu(pre)

    for b in range(2):
        for i in range(4):
            msgs = [message(b, i, j) for j in range(4) if mask[b, j]]
            stack = th.stack(msgs)
            expected[b, i] = th.cat([stack.mean(0), stack.amax(0)])
    base = enc.psi_object(e) + enc.psi_context(
        th.stack([th.cat([e[b][mask[b]].mean(0), e[b][mask[b]].amax(0)]) for b in range(2)])).unsqueeze(1)
    want = enc.psi(base + enc.psi_relation(expected))
    with th.no_grad():
        got = enc(x, mask)
    assert th.allclose(got[mask], want[mask].detach(), atol=1e-5)


def _random_set(b: int, n: int, d: int, seed: int) -> tuple[th.Tensor, th.Tensor]:
    """Float64 inputs (B, N, D) with absent rows zeroed and a mask with every count from none to all present."""
    gen = th.Generator().manual_seed(seed)
    x = th.randn(b, n, d, generator=gen, dtype=th.float64)
    mask = th.rand(b, n, generator=gen) < th.linspace(0, 1, b).unsqueeze(1)
    mask[0], mask[-1], mask[1, 1:] = False, True, False  # none, all, exactly one present
    return x * mask.unsqueeze(-1), mask


@pytest.mark.parametrize("pooling", POOLINGS)
@pytest.mark.parametrize(("last_activation", "full"), [(False, False), (True, False), (True, True)])
def test_fast_encoder_equals_the_reference_computation(pooling: str, last_activation: bool, full: bool) -> None:
    """The batched pools (masks applied once, the relation's max without a pair tensor, the float-only max
    backward, no mask multiply when every object is present) give the reference's values and parameter
    gradients on random inputs, within 1e-6."""
    from tasks.policies.set_policy import SetEncoder

    th.manual_seed(0)
    enc = SetEncoder(6, [16, 16], 4, th.nn.ReLU, last_activation, relation=None if pooling == "meanmax" else (0, 1),
                     pair_mlp=pooling == "pairs").double()
    assert enc.fast
    x, mask = _random_set(64, 7, 6, seed=1)
    if full:
        x, mask = th.randn_like(x), th.ones_like(mask)
    weights = th.randn(64, 7, 4, dtype=th.float64)
    results = []
    for fast in (True, False):
        enc.fast = fast
        enc.zero_grad()
        out = enc(x, mask)
        (out * weights).sum().backward()
        results.append((out.detach(), [p.grad.clone() for p in enc.parameters()]))
    (fast_out, fast_grads), (ref_out, ref_grads) = results
    assert th.allclose(fast_out, ref_out, atol=1e-6, rtol=0)
    assert float(ref_out[mask].std()) > 0
    for g_fast, g_ref in zip(fast_grads, ref_grads, strict=True):
        assert th.allclose(g_fast, g_ref, atol=1e-6, rtol=0)


def test_max_pool_backward_is_amaxs_with_ties() -> None:
    """The float-only backward of the max over objects splits the gradient over tied maxima as amax does."""
    from tasks.policies.set_policy import _max_over_objects

    h = th.tensor([[[1.0, 0.0], [3.0, 0.0], [3.0, -1.0]], [[2.0, 5.0], [-4.0, 5.0], [0.5, 5.0]]],
                  dtype=th.float64)
    grad = th.tensor([[1.0, 2.0], [3.0, -6.0]], dtype=th.float64)
    mine, ref = h.clone().requires_grad_(), h.clone().requires_grad_()
    _max_over_objects(mine).backward(grad)
    ref.amax(dim=1).backward(grad)
    assert th.equal(mine.grad, ref.grad)
    assert mine.grad[0, 1, 0] == 0.5 and mine.grad[1, 0, 1] == -2.0  # ties share the gradient


@pytest.mark.parametrize("pooling", POOLINGS)
@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_fast_critic_and_actor_equal_the_reference(algo: str, pooling: str) -> None:
    """The whole set actor and critics (the mask's float forms shared by both critics, their final pool) give
    the reference computation's outputs on observations with absent objects."""
    from tasks.policies.set_policy import SetEncoder

    env = build("plain", min_objects=2)
    m = model(algo, env, pooling)
    obs = th.as_tensor(observations(env, 12, seed=5))
    act = th.rand(obs.shape[0], 10) * 2 - 1
    encoders = [e for e in m.policy.modules() if isinstance(e, SetEncoder)]
    assert len(encoders) == (5 if algo == "sac" else 4)  # actor(s), critics and their targets
    outputs = []
    for fast in (True, False):
        for e in encoders:
            e.fast = fast
        outputs.append([*actor_outputs(m, obs), q_values(m, obs, act)])
    for fast_out, ref_out in zip(*outputs, strict=True):
        assert th.allclose(fast_out, ref_out, atol=1e-6, rtol=0)


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_updates_are_the_same_with_the_critics_weights_read_as_constants_in_the_actor_loss(algo: str) -> None:
    """SetCritic reads its weights as constants when the actions carry a gradient (the actor loss): a few SAC
    or DDPG updates from the same state and the same batches give the same actor, critics and targets."""
    from tasks.policies.set_policy import SetCritic

    env = build("plain", min_objects=2)
    states = []
    for detach in (True, False):
        SetCritic.detach_weights_for_action_gradients = detach
        try:
            m = model(algo, env)
            m.learning_starts = 0
            m.learn(40)  # fills the buffer and trains (seeded, so both runs draw the same batches)
            m.train(gradient_steps=3, batch_size=16)
        finally:
            SetCritic.detach_weights_for_action_gradients = True
        states.append({k: v.clone() for k, v in m.policy.state_dict().items()})
    assert states[0].keys() == states[1].keys()
    for key in states[0]:
        assert th.allclose(states[0][key], states[1][key], atol=1e-6, rtol=0), key
    # and the flag does something: with it on, the actor loss leaves the critics' weights without a gradient
    m = model(algo, env)
    obs = th.as_tensor(observations(env, 4))
    q = m.policy.critic(obs, m.policy.actor(obs))[0].sum()
    q.backward()
    assert all(p.grad is None for p in m.policy.critic.parameters())
    assert any(p.grad is not None and float(p.grad.abs().sum()) > 0 for p in m.policy.actor.parameters())
    assert all(p.requires_grad for p in m.policy.critic.parameters())


def test_set_policies_use_fused_adam_unless_told() -> None:
    env = build("plain")
    for algo in ("sac", "ddpg"):
        m = model(algo, env)
        assert all(g["fused"] is True for g in m.policy.critic.optimizer.param_groups)
        assert all(g["fused"] is True for g in m.policy.actor.optimizer.param_groups)
    told = SAC(POLICY_NAME, env, policy_kwargs={**SMALL, **layout_kwargs(env), "optimizer_kwargs": {"foreach": False}},
               device="cpu")
    assert told.policy.critic.optimizer.param_groups[0]["foreach"] is False
    assert not told.policy.critic.optimizer.param_groups[0]["fused"]


def test_log_prob_is_sb3s_with_every_object_present() -> None:
    env = build("plain")
    m = model("sac", env)
    obs = th.as_tensor(observations(env))
    th.manual_seed(0)
    actions, log_prob = m.policy.actor.action_log_prob(obs)
    mean, log_std, _ = m.policy.actor.get_action_dist_params(obs)
    dist = m.policy.actor.action_dist.proba_distribution(mean, log_std)
    assert th.allclose(dist.log_prob(actions), log_prob, atol=1e-3)


@pytest.mark.parametrize("task", ["position", "position-5", "position-delay", "position-novel", "position-real",
                                  "shaping-nodyn", "shaping-variable", "mixing-nodyn", "brownian"])
def test_layout_inferred_from_the_spaces_is_the_envs(task: str) -> None:
    env = get_task(task).make()
    assert infer_layout(env.observation_space, env.action_space).frame_offsets == observation_layout(env).frame_offsets
    inferred = infer_layout(env.observation_space, env.action_space)
    actual = observation_layout(env)
    assert (inferred.n_objects, inferred.per_object, inferred.action_blocks, inferred.size) == (
        actual.n_objects, actual.per_object, actual.action_blocks, actual.size)


def test_unsupported_settings_are_clear_errors() -> None:
    coils = gym.make("MagMan/Position-v0", simulation_mode="coils")
    with pytest.raises(ValueError, match="forces-mode|coils"):
        SAC(POLICY_NAME, coils, policy_kwargs=layout_kwargs(coils))
    from tasks.training.train import train

    with pytest.raises(ValueError, match="normalize"):
        train("position-5", "sac", steps=10, progress_bar=False, rerun=False,
              hyper_overrides={**SMOKE, "normalize": True}, log_dir=Path("/tmp/unused-set-policy-runs"))


def test_one_policy_for_any_count() -> None:
    """The same weights on a 5-slot env with 2 balls present and on a 2-ball env give the 2 balls the same
    forces (adapt_model); a model trained on 5 runs at 2."""
    full = VariableObjects(get_task("position-5").make(), 2, 2)
    obs5, _ = full.reset(seed=4)
    present = observation_layout(full).present(obs5)
    m = model("sac", full)
    a5 = m.predict(obs5, deterministic=True)[0]
    per = observation_layout(full).per_object
    obs2 = obs5.reshape(5, per)[present].reshape(-1)
    small = get_task("position-5").make(n_objects=2)
    adapt_model(m, small.observation_space, small.action_space, observation_layout(small))
    a2 = m.predict(obs2, deterministic=True)[0]
    assert np.allclose(a5.reshape(5, 2)[present].reshape(-1), a2, atol=1e-6)
    assert np.all(a5.reshape(5, 2)[~present] == 0)


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_smoke_train_reload_and_evaluate_per_count(algo: str, tmp_path: Path) -> None:
    from tasks.training.agent import evaluate_agent
    from tasks.training.run_folder import RunFolder
    from tasks.training.train import train

    run = train("position-5", algo, seed=0, steps=200, log_dir=tmp_path, eval_freq=200, eval_episodes=1,
                progress_bar=False, rerun=False, checkpoint_freq=0, threads=1, hyper_overrides=SMOKE)
    folder = RunFolder.open(run)
    assert folder.model.exists()
    code = (f"from stable_baselines3 import {algo.upper()} as A; import numpy as np; "
            f"m = A.load({str(folder.model)!r}, device='cpu'); "
            "print(type(m.policy).__name__, m.predict(np.zeros(m.observation_space.shape, 'float32'))[0].shape)")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120,
                          env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"})
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() == [("SetSACPolicy" if algo == "sac" else "SetTD3Policy"), "(10,)"]
    for n in (2, 5):
        summary = evaluate_agent(run, episodes=1, n_objects=n)
        assert summary["n_objects"] == n and summary["episodes"] == 1
    bigger = evaluate_agent(run, episodes=1, params={"n_objects": 7})  # more balls than it trained with
    assert bigger["episodes"] == 1


def test_cli_evaluate_n_objects_prints_one_line_per_count(tmp_path: Path) -> None:
    from tasks.training.train import train

    run = train("shaping-nodyn", "sac", seed=0, steps=60, log_dir=tmp_path, eval_freq=60, eval_episodes=1,
                progress_bar=False, rerun=False, checkpoint_freq=0, threads=1,
                hyper_overrides={**SMOKE, "learning_starts": 30}, recipe="scratch")
    cmd = [sys.executable, "-m", "tasks.cli", "evaluate", "--agent", str(run), "--episodes", "1",
           "--n-objects", "3,10"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = done.stdout.strip().splitlines()
    assert [ln.split()[0] for ln in lines] == ["n_objects=3", "n_objects=10"]
    assert all("normalised_score=" in ln and "success_rate=" in ln for ln in lines)
    bad = subprocess.run([*cmd[:-1], "11"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2 and "10 objects" in bad.stderr


def test_zoo_files_name_the_set_policy_and_validate() -> None:
    from tasks.catalogue.configs import read_zoo_file, validate_hyperparams

    for algo, cls in (("sac", SetSACPolicy), ("ddpg", SetTD3Policy)):
        entries = {f"{path} [{k}]": v for path in sorted((ROOT / "zoo_configs").rglob(f"{algo}.yml"))
                   for k, v in read_zoo_file(path).items() if v.get("policy") == POLICY_NAME}
        assert entries, f"no {algo}.yml has a SetPolicy entry"
        for key, entry in entries.items():
            validate_hyperparams(algo, dict(entry), key)
        assert (SAC if algo == "sac" else DDPG).policy_aliases[POLICY_NAME] is cls


def test_rl_zoo_trains_the_set_policy(tmp_path: Path) -> None:
    pytest.importorskip("rl_zoo3")
    conf = tmp_path / "sac.yml"
    conf.write_text("MagManTask/position-5-v0:\n  policy: SetPolicy\n  n_timesteps: 120\n  learning_starts: 60\n"
                    "  batch_size: 32\n  policy_kwargs: \"dict(net_arch=[32, 32])\"\n")
    cmd = [sys.executable, "-m", "rl_zoo3.train", "--algo", "sac", "--env", "MagManTask/position-5-v0",
           "--gym-packages", "tasks.catalogue.tasks", "tasks.policies.set_policy", "--conf-file", str(conf), "-f",
           str(tmp_path), "--eval-freq", "-1"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"})
    assert done.returncode == 0, done.stderr[-2000:]
    saved = next(tmp_path.glob("sac/MagManTask-position-5-v0_1/*.zip"))
    loaded = SAC.load(saved, device="cpu")
    assert isinstance(loaded.policy, SetSACPolicy)


def test_mixing_per_count_score_is_against_the_optimum_of_half_red_half_blue(tmp_path: Path) -> None:
    from tasks.evaluation.evaluate import optimal_loss
    from tasks.training.agent import evaluate_agent
    from tasks.training.train import train

    run = train("mixing-4to20-nodyn", "sac", seed=0, steps=60, log_dir=tmp_path, eval_freq=60,
                eval_episodes=1, progress_bar=False, rerun=False, checkpoint_freq=0, threads=1,
                hyper_overrides={**SMOKE, "learning_starts": 30}, recipe="set")
    summary = evaluate_agent(run, episodes=1, n_objects=5)
    env = get_task("mixing-4to20-nodyn").make().unwrapped
    want = optimal_loss("MagMan/Mixing-v0", 2, 3, json.dumps("uniform"), env.width, env.height,
                        float(env.world.radius.max()))
    assert summary["l_opt"] == pytest.approx(want) and isinstance(summary["normalised_score"], float)
    assert env.subset_counts(5) == (2, 3)
