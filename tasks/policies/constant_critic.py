"""SB3's SAC and TD3 / DDPG policies whose critics read their weights as constants in the actor's loss (issue 31).

The actor's loss backpropagates through the critics, Q(s, pi(s)); SB3's critics then also compute the gradients
of their own weights for that loss, which SB3 zeroes before the critics' next update and never uses: a sixth of
a SAC update's matrix products. Here the critics' Q networks are read as constants while such a graph is recorded
(``requires_grad`` off; :func:`weights_as_constants`): the gradient reaching the actions, and so every update, is
the same floats (the weights after 20 SAC or DDPG updates from the same seed are SB3's; tested to 1e-7),
minus that work. The set critics (:class:`tasks.policies.set_policy.SetCritic`) do the same.

``make train`` (:func:`tasks.training.train.build_model`) builds ``policy: "MlpPolicy"`` and ``"MultiInputPolicy"``
of SAC and DDPG with these classes (:func:`policy_class`), and the residual recipe's SAC and DDPG policies
(:mod:`tasks.policies.residual_policy`) build their critics so too; the zoo names and ``python -m rl_zoo3.train``
are unchanged. A model saved with one names its class, so ``SAC.load`` imports this module (installed with the
project). Measured: ``benchmarks/results/update_levers.md`` (with fused Adam, a SAC update of the [256, 256] MLP
on shaping-nodyn 0.85-0.87x SB3's time; the residual recipe's [64, 64] networks 0.97-0.99x).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from typing import Any

import torch as th
from stable_baselines3.common.policies import ContinuousCritic
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.sac import policies as sac_policies
from stable_baselines3.td3 import policies as td3_policies
from torch import nn

__all__ = ["ConstantCriticMixin", "ConstantWeightsCritic", "policy_class", "weights_as_constants"]


@contextmanager
def weights_as_constants(modules: Iterable[nn.Module], actions: th.Tensor) -> Iterator[None]:
    """While the block runs, ``modules``' parameters do not require a gradient, when ``actions`` carries one and
    gradients are recorded (the actor's loss); otherwise nothing changes. Restored after."""
    frozen: list[nn.Parameter] = []
    if th.is_grad_enabled() and actions.requires_grad:
        frozen = [p for m in modules for p in m.parameters() if p.requires_grad]
    for p in frozen:
        p.requires_grad_(False)
    try:
        yield
    finally:
        for p in frozen:
            p.requires_grad_(True)


class ConstantWeightsCritic(ContinuousCritic):
    """SB3's ``ContinuousCritic`` whose Q networks are constants for a loss that differentiates the actions
    (``detach_weights_for_action_gradients = False``: SB3's behaviour, for comparisons)."""

    #: read the Q networks' weights as constants when the actions carry a gradient
    detach_weights_for_action_gradients = True

    def forward(self, obs: th.Tensor, actions: th.Tensor) -> tuple[th.Tensor, ...]:
        with weights_as_constants(self.q_networks if self.detach_weights_for_action_gradients else (), actions):
            return super().forward(obs, actions)

    def q1_forward(self, obs: th.Tensor, actions: th.Tensor) -> th.Tensor:
        with weights_as_constants(self.q_networks[:1] if self.detach_weights_for_action_gradients else (), actions):
            return super().q1_forward(obs, actions)


class ConstantCriticMixin:
    """Builds :class:`ConstantWeightsCritic` where SB3's policy builds ``ContinuousCritic`` (same arguments)."""

    def make_critic(self, features_extractor: BaseFeaturesExtractor | None = None) -> ConstantWeightsCritic:
        kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)  # type: ignore[attr-defined]
        return ConstantWeightsCritic(**kwargs).to(self.device)  # type: ignore[attr-defined]


class SACMlpPolicy(ConstantCriticMixin, sac_policies.SACPolicy):
    """SAC's ``MlpPolicy`` with :class:`ConstantWeightsCritic` critics."""


class SACMultiInputPolicy(ConstantCriticMixin, sac_policies.MultiInputPolicy):
    """SAC's ``MultiInputPolicy`` (dict observations, HER) with :class:`ConstantWeightsCritic` critics."""


class TD3MlpPolicy(ConstantCriticMixin, td3_policies.TD3Policy):
    """TD3's (and DDPG's) ``MlpPolicy`` with :class:`ConstantWeightsCritic` critics."""


class TD3MultiInputPolicy(ConstantCriticMixin, td3_policies.MultiInputPolicy):
    """TD3's (and DDPG's) ``MultiInputPolicy`` with :class:`ConstantWeightsCritic` critics."""


#: (algorithm, zoo policy name) -> the class make train builds
POLICIES: dict[tuple[str, str], type] = {
    ("sac", "MlpPolicy"): SACMlpPolicy, ("sac", "MultiInputPolicy"): SACMultiInputPolicy,
    ("ddpg", "MlpPolicy"): TD3MlpPolicy, ("ddpg", "MultiInputPolicy"): TD3MultiInputPolicy,
}


def policy_class(algo: str, policy: Any) -> Any:
    """The class ``make train`` builds for ``policy`` (a zoo name) of ``algo``: this module's where it has one,
    else ``policy`` as it is (other names, sb3-contrib's algorithms, a class)."""
    return POLICIES.get((algo, policy), policy) if isinstance(policy, str) else policy
