"""The residual policies' Q-filter (``q_gate``, tasks/policies/residual_policy.py): the deterministic residual is
played only where the critics rate it above the teacher's own action (a zero residual), and the training is the
same with the filter on or off."""

from __future__ import annotations

import numpy as np
import pytest
import torch as th

from tasks.catalogue.configs import algo_class, load_hyperparams
from tasks.catalogue.recipes import RECIPES
from tasks.catalogue.tasks import TASKS
from tasks.training.envs import EnvFactory


def _env():  # noqa: ANN202
    hyper = load_hyperparams("sac", (TASKS["shaping"].gym_id,), RECIPES["residual"].conf_file("sac"))
    return EnvFactory("shaping", hyper).make(max_episode_steps=12)


def _moved_model(algo: str, q_gate: bool = True):  # noqa: ANN202
    """A residual model whose actor is moved off the zero residual (a fresh one plays exactly 0)."""
    model = algo_class(algo)("ResidualPolicy", _env(), buffer_size=100, seed=0,
                             policy_kwargs={"net_arch": [16, 16], "q_gate": q_gate})
    gen = th.Generator().manual_seed(1)
    with th.no_grad():
        for p in model.policy.actor.parameters():
            p.add_(0.3 * th.randn(p.shape, generator=gen))
    return model


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_the_gate_plays_the_residual_only_where_the_critics_rate_it_higher(algo: str) -> None:
    model = _moved_model(algo)
    env = model.get_env()
    obs = np.stack([env.observation_space.sample() for _ in range(64)])
    gated, _ = model.predict(obs, deterministic=True)
    model.policy.q_gate = False
    residual, _ = model.predict(obs, deterministic=True)
    model.policy.set_training_mode(False)
    with th.no_grad():
        o, r = th.as_tensor(obs), th.as_tensor(residual)
        rated = th.cat(model.policy.critic(o, r), dim=1).min(dim=1).values.numpy()
        teacher = th.cat(model.policy.critic(o, th.zeros_like(r)), dim=1).min(dim=1).values.numpy()
    played = rated > teacher
    assert 0 < played.sum() < len(obs)  # both outcomes occur, so the rule is exercised
    expected = np.where(played[:, None], residual, 0.0)
    np.testing.assert_allclose(gated, expected, rtol=0, atol=1e-6)
    assert np.all(np.any(residual[played] != 0, axis=1))


def test_the_gate_leaves_ddpg_exploration_unfiltered() -> None:
    """SB3 collects with ``predict(deterministic=False)`` (before its noise): not filtered."""
    model = _moved_model("ddpg")
    obs = np.stack([model.get_env().observation_space.sample() for _ in range(32)])
    explored, _ = model.predict(obs, deterministic=False)
    model.policy.q_gate = False
    np.testing.assert_array_equal(explored, model.predict(obs, deterministic=True)[0])


@pytest.mark.parametrize("algo", ["sac", "ddpg"])
def test_the_gate_leaves_the_training_as_it_is(algo: str, tmp_path) -> None:  # noqa: ANN001
    """The same run with the gate on and off (periodic evaluations filtered in the first) ends at the same
    weights; its evaluations differ only where the filter changed an action."""
    from tasks.training.run_folder import RunFolder
    from tasks.training.train import train

    weights = []
    for gate in (True, False):
        hyper = {"n_timesteps": 80, "learning_starts": 20, "batch_size": 16, "buffer_size": 1000,
                 "policy_kwargs": f"dict(net_arch=[16, 16], q_gate={gate})"}
        path = train("mixing-nodyn", algo, seed=3, log_dir=tmp_path / str(gate), eval_freq=20, eval_episodes=1,
                     progress_bar=False, rerun=False, checkpoint_freq=0, threads=1, hyper_overrides=hyper,
                     recipe="residual", env_overrides={"max_episode_steps": 10})
        model = algo_class(algo).load(RunFolder.open(path).model, device="cpu")
        assert model.policy.q_gate is gate  # saved with the model
        weights.append(th.cat([p.detach().reshape(-1) for p in model.policy.parameters()]))
    assert weights[0].abs().sum() > 0
    assert th.equal(weights[0], weights[1])


def test_bad_gate_settings_are_one_line() -> None:
    env = _env()
    with pytest.raises(ValueError, match="q_gate must be True or False"):
        algo_class("ddpg")("ResidualPolicy", env, buffer_size=100, policy_kwargs={"q_gate": 1})
    with pytest.raises(ValueError, match="q_gate is for SAC's and DDPG's / TD3's residual policies, not "
                                         "ResidualTQCPolicy"):
        algo_class("tqc")("ResidualPolicy", env, buffer_size=100, policy_kwargs={"q_gate": True})
