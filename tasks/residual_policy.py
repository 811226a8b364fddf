"""``policy: "ResidualPolicy"``: SB3's MLP policies whose actor starts at a zero residual (issue 29).

On a :class:`magman_env.residual.ResidualAction` env the agent's action is a residual on the teacher's; with SB3's
default initialisation the first actor's mean is a random small vector and SAC's first standard deviation is
1 (the whole residual range), so the first evaluations are the teacher plus noise. This policy zeroes the
actor's last layer, so its deterministic action is exactly 0 (the teacher) until the critic says otherwise, and
starts SAC's standard deviation at ``residual_std`` (default 0.3 of the residual's range) in place of 1.

Importing the module adds the name to ``SAC.policy_aliases`` and ``TD3.policy_aliases`` (which DDPG shares);
:mod:`tasks.catalogue` imports it, so ``make train``, sweeps and ``python -m rl_zoo3.train --gym-packages
tasks.catalogue`` know it. Its models save and load as SB3's own (``SAC.load`` in a fresh process needs the
import only for training on, not for ``predict``).
"""

from __future__ import annotations

import inspect
import math
from typing import Any

import torch as th
from stable_baselines3 import DDPG, SAC, TD3
from stable_baselines3.sac.policies import SACPolicy
from stable_baselines3.td3.policies import TD3Policy

POLICY_NAME = "ResidualPolicy"
#: Decision: SAC's first exploration, as a fraction of the residual range (SB3's default is e^0 = 1).
RESIDUAL_STD = 0.3


def _zero(layer: th.nn.Module) -> None:
    with th.no_grad():
        for p in layer.parameters():
            p.zero_()


class ResidualSACPolicy(SACPolicy):
    """SAC's ``MlpPolicy`` with the actor's mean layer zeroed and log-std started at log(``residual_std``)."""

    def __init__(self, *args: Any, residual_std: float = RESIDUAL_STD, **kwargs: Any) -> None:
        self.residual_std = float(residual_std)
        super().__init__(*args, **kwargs)

    def _build(self, lr_schedule: Any) -> None:
        super()._build(lr_schedule)
        _zero(self.actor.mu)
        with th.no_grad():
            self.actor.log_std.weight.zero_()
            self.actor.log_std.bias.fill_(math.log(self.residual_std))

    def _get_constructor_parameters(self) -> dict[str, Any]:
        return {**super()._get_constructor_parameters(), "residual_std": self.residual_std}


# SACPolicy's own signature plus residual_std, so the zoo validation (tasks.configs) sees every valid key.
ResidualSACPolicy.__init__.__signature__ = inspect.signature(SACPolicy.__init__).replace(  # type: ignore[attr-defined]
    parameters=[*inspect.signature(SACPolicy.__init__).parameters.values(),
                inspect.Parameter("residual_std", inspect.Parameter.KEYWORD_ONLY, default=RESIDUAL_STD)])


class ResidualTD3Policy(TD3Policy):
    """TD3's / DDPG's ``MlpPolicy`` with the actor's last linear layer zeroed (and the target actor with it)."""

    def _build(self, lr_schedule: Any) -> None:
        super()._build(lr_schedule)
        last = [m for m in self.actor.mu.modules() if isinstance(m, th.nn.Linear)][-1]
        _zero(last)
        self.actor_target.load_state_dict(self.actor.state_dict())


def register() -> None:
    """Add ``ResidualPolicy`` to the algorithms' ``policy_aliases``."""
    SAC.policy_aliases[POLICY_NAME] = ResidualSACPolicy
    TD3.policy_aliases[POLICY_NAME] = ResidualTD3Policy
    if POLICY_NAME not in DDPG.policy_aliases:
        DDPG.policy_aliases = {**DDPG.policy_aliases, POLICY_NAME: ResidualTD3Policy}


register()
