"""make train's optimiser default (tasks/policies/optimizers.py, issue 31): torch's fused Adam, the same update as
SB3's default Adam up to rounding, unless a zoo entry chooses."""

from __future__ import annotations

import pytest
import torch as th
from stable_baselines3.common.vec_env import DummyVecEnv

from tasks.catalogue.configs import ALGOS, task_hyperparams, validate_hyperparams
from tasks.catalogue.tasks import get_task
from tasks.policies.optimizers import fast_optimizer_kwargs, with_fast_optimizer
from tasks.training.train import build_model

SMALL = {"learning_starts": 20, "batch_size": 16, "buffer_size": 500, "normalize": False}
#: networks each algorithm's policy takes (CrossQ's net_arch is per network)
NETS = {"crossq": "dict(net_arch=dict(pi=[16], qf=[32]), renorm_warmup_steps=10)",
        "tqc": "dict(net_arch=[16, 16], n_quantiles=5)"}


def _model(algo: str, **hyper: object):  # type: ignore[no-untyped-def]
    params = {**task_hyperparams(algo, "position"), **SMALL,
              "policy_kwargs": NETS.get(algo, "dict(net_arch=[16, 16])"), **hyper}
    if algo == "tqc":
        params["top_quantiles_to_drop_per_net"] = 1
    env = DummyVecEnv([lambda: get_task("position").make()])
    return build_model(algo, validate_hyperparams(algo, params), env, seed=0, tb_dir=None)


def _optimizers(model) -> list[th.optim.Optimizer]:  # type: ignore[no-untyped-def]
    return [model.actor.optimizer, model.critic.optimizer]


@pytest.mark.parametrize("algo", ALGOS)
def test_make_train_models_step_with_fused_adam(algo: str) -> None:
    model = _model(algo)
    for opt in _optimizers(model):
        assert isinstance(opt, th.optim.Adam)
        assert all(g["fused"] is True for g in opt.param_groups)


def test_an_entry_that_chooses_keeps_its_choice() -> None:
    model = _model("sac", policy_kwargs="dict(net_arch=[16, 16], optimizer_kwargs=dict(foreach=True, eps=1e-5))")
    group = model.critic.optimizer.param_groups[0]
    assert group["foreach"] is True and not group["fused"] and group["eps"] == 1e-5
    model = _model("sac", policy_kwargs="dict(net_arch=[16, 16], optimizer_kwargs=dict(fused=False))")
    assert not model.critic.optimizer.param_groups[0]["fused"]


def test_other_optimisers_get_foreach_and_the_rest_is_kept() -> None:
    assert fast_optimizer_kwargs(th.optim.SGD, {"momentum": 0.9}) == {"momentum": 0.9, "foreach": True}
    assert fast_optimizer_kwargs(th.optim.AdamW, None) == {"fused": True}
    kwargs = {"net_arch": [8], "optimizer_class": th.optim.RMSprop, "optimizer_kwargs": {"alpha": 0.9}}
    out = with_fast_optimizer(kwargs)
    assert out["optimizer_kwargs"] == {"alpha": 0.9, "foreach": True} and kwargs["optimizer_kwargs"] == {"alpha": 0.9}


def test_fused_adam_is_sb3s_adam_up_to_rounding() -> None:
    """Two SAC models from the same seed, one with SB3's default Adam (``fused=False``), one with make train's:
    the same env steps and batches, and after 40 steps and 20 updates the same weights within 1e-5 (the floats
    differ: the fused kernel rounds in its own order)."""
    states, initial = [], None
    for fused in (False, True):
        model = _model("sac", policy_kwargs=f"dict(net_arch=[16, 16], optimizer_kwargs=dict(fused={fused}))")
        initial = {k: v.clone() for k, v in model.policy.state_dict().items()}
        model.learn(40)
        model.train(gradient_steps=20, batch_size=16)
        states.append({k: v.clone() for k, v in model.policy.state_dict().items()})
    assert states[0].keys() == states[1].keys()
    for key, value in states[0].items():
        assert th.allclose(value, states[1][key], atol=1e-5, rtol=0), key
    # and the updates moved the weights well beyond that tolerance
    assert max(float((states[1][k] - initial[k]).abs().max()) for k in initial) > 1e-3


def test_the_optimizer_checks_control_arm_is_sb3s_adam() -> None:
    """benchmarks/optimizer_check.py: arm ``sb3-adam`` is the task's default entry with ``fused=False`` added to its
    own policy_kwargs (nothing else changed), arm ``fused`` the entry as make train runs it."""
    from benchmarks.optimizer_check import TASK, overrides
    from tasks.catalogue.configs import load_hyperparams, parse_python_literal
    from tasks.catalogue.recipes import recipe_conf_file

    for algo in ("sac", "ddpg"):
        assert overrides("fused", algo) == {}
        _, conf = recipe_conf_file(TASK, algo)
        entry = load_hyperparams(algo, get_task(TASK).gym_id, conf)["policy_kwargs"]
        entry = parse_python_literal(entry) if isinstance(entry, str) else entry
        control = overrides("sb3-adam", algo)["policy_kwargs"]
        assert control == {**entry, "optimizer_kwargs": {"fused": False}}
        assert fast_optimizer_kwargs(th.optim.Adam, control["optimizer_kwargs"]) == {"fused": False}
