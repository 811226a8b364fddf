"""make train's SAC and DDPG critics read their weights as constants in the actor's loss
(tasks/policies/constant_critic.py, issue 31): the same updates as SB3's critics, and a saved model loads back."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch as th
from stable_baselines3.common.policies import ContinuousCritic
from stable_baselines3.common.vec_env import DummyVecEnv

from tasks.catalogue.configs import algo_class, task_hyperparams, validate_hyperparams
from tasks.catalogue.tasks import get_task
from tasks.policies.constant_critic import ConstantWeightsCritic, policy_class
from tasks.training.train import build_model, model_params

SMALL = {"learning_starts": 20, "batch_size": 16, "buffer_size": 500, "normalize": False,
         "policy_kwargs": "dict(net_arch=[16, 16])"}


def _hyper(algo: str) -> dict:
    return validate_hyperparams(algo, {**task_hyperparams(algo, "position"), **SMALL})


def _env() -> DummyVecEnv:
    return DummyVecEnv([lambda: get_task("position").make()])


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_updates_are_sb3s_and_the_actor_loss_leaves_the_critics_alone(algo: str) -> None:
    """The same seed through make train's model and through SB3's own policy: after 40 env steps and 20 updates
    the same weights (the actor's gradient is computed by the same operations, only the critics' unused weight
    gradients are skipped), and Q(s, pi(s)) backpropagated gives the actor a gradient and the critics none."""
    hyper = _hyper(algo)
    states = []
    for ours in (True, False):
        if ours:
            model = build_model(algo, hyper, _env(), seed=0, tb_dir=None)
            assert isinstance(model.critic, ConstantWeightsCritic)
        else:
            model = algo_class(algo)(hyper["policy"], _env(), seed=0, verbose=0, **model_params(algo, hyper, _env()))
            assert type(model.critic) is ContinuousCritic
        model.learn(40)
        model.train(gradient_steps=20, batch_size=16)
        states.append({k: v.clone() for k, v in model.policy.state_dict().items()})
    assert states[0].keys() == states[1].keys()
    for key in states[0]:
        assert th.allclose(states[0][key], states[1][key], atol=1e-7, rtol=0), key
    model = build_model(algo, hyper, _env(), seed=0, tb_dir=None)
    obs = th.as_tensor(model.env.reset(), dtype=th.float32)
    q = model.critic.q1_forward(obs, model.actor(obs)).sum()
    q.backward()
    assert all(p.grad is None for p in model.critic.parameters())
    assert any(p.grad is not None and float(p.grad.abs().sum()) > 0 for p in model.actor.parameters())
    assert all(p.requires_grad for p in model.critic.parameters())


def test_a_saved_model_loads_with_its_class(tmp_path: Path) -> None:
    model = build_model("sac", _hyper("sac"), _env(), seed=0, tb_dir=None)
    model.save(tmp_path / "m.zip")
    loaded = algo_class("sac").load(tmp_path / "m.zip", device="cpu")
    assert type(loaded.policy) is type(model.policy) and isinstance(loaded.critic, ConstantWeightsCritic)


def test_other_policies_are_left_as_named() -> None:
    assert policy_class("sac", "SetPolicy") == "SetPolicy" and policy_class("tqc", "MlpPolicy") == "MlpPolicy"
    from stable_baselines3.td3.policies import TD3Policy

    assert issubclass(policy_class("ddpg", "MlpPolicy"), TD3Policy)  # DDPG is SB3's TD3 underneath
    assert policy_class("sac", dict) is dict


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_the_residual_policys_critics_are_constant_in_the_actor_loss_and_update_alike(algo: str) -> None:
    """ResidualPolicy (SAC, DDPG) builds ConstantWeightsCritic (LayerNorm critics too), and its updates with the
    weights read as constants are those with SB3's behaviour (the class flag off), to 1e-7."""
    from tests.test_residual import _short

    states = []
    for constant in (True, False):
        ConstantWeightsCritic.detach_weights_for_action_gradients = constant
        try:
            model = algo_class(algo)("ResidualPolicy", _short("shaping"), learning_starts=10, buffer_size=100, seed=0,
                                     batch_size=16, policy_kwargs={"net_arch": [16, 16], "critic_layer_norm": True})
            assert isinstance(model.critic, ConstantWeightsCritic)
            model.learn(30)
            model.train(gradient_steps=10, batch_size=16)
        finally:
            ConstantWeightsCritic.detach_weights_for_action_gradients = True
        states.append({k: v.clone() for k, v in model.policy.state_dict().items()})
    for key in states[0]:
        assert th.allclose(states[0][key], states[1][key], atol=1e-7, rtol=0), key
