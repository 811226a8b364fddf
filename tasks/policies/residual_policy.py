"""``policy: "ResidualPolicy"``: SB3's MLP policies whose actor starts at a zero residual (issue 29).

On a :class:`magman_env.residual.ResidualAction` env the agent's action is a residual on the teacher's; with SB3's
default initialisation the first actor's mean is a random small vector and SAC's first standard deviation is
1 (the whole residual range), so the first evaluations are the teacher plus noise. This policy zeroes the
actor's last layer, so its deterministic action is exactly 0 (the teacher) until the critic says otherwise, and
starts SAC's standard deviation at ``residual_std`` (default 0.3 of the residual's range) in place of 1.

``teacher_pull`` lambda >= 0 adds lambda x mean(r^2) to the actor's loss, r the actor's deterministic residual
(SAC: tanh of its mean; DDPG: its output): the TD3+BC pull toward the teacher, since a zero residual *is* the
teacher. It is added as a gradient on the actor's output during the actor's update (a tensor hook; the actor
is called with gradients only there), so SB3's ``train`` runs unchanged. Decision (issue 29): without it the
SAC pilots (seed 2000, shaping and mixing) fell 30 % in return within 5,000 steps of the actor's release.

``critic_layer_norm`` (default False) puts a LayerNorm after each hidden layer of every critic and its target
(before the activation), the critics of RLPD (Ball et al. 2023) that keep Q from extrapolating far off the data.

``q_gate`` (default False; SAC and DDPG / TD3) filters the deterministic action through the critics (a Q-filter, as
Nair et al. 2018 filter their demonstration loss): per observation the residual r is played only where the critics
(their minimum, the value the actor is trained on) rate it above the teacher's own action, min_i Q_i(s, r) >
min_i Q_i(s, 0); elsewhere the residual is 0 and the teacher plays. Only ``predict(deterministic=True)`` is filtered
(evaluations, ``make evaluate``, the shipped agent): SB3 collects with ``deterministic=False``, so the training is
the same floats with the gate on or off. Decision (issue 29): a guard against the residual playing worse than the
teacher where the teacher is already near its optimum, where no evaluation should fall below it.

sb3-contrib's TQC and CrossQ (issue 31) take the rest too: their actors are SAC's squashed Gaussian (the same zeroed
mean, first std and pull); ``critic_layer_norm`` works on TQC's quantile critics and is refused for CrossQ, whose
critics normalise with batch renormalisation already. The SAC and DDPG policies' critics read their weights as
constants in the actor's loss (:class:`~tasks.policies.constant_critic.ConstantCriticMixin`: the same updates as
SB3's critics, less work).

Importing the module adds the name to ``SAC.policy_aliases``, ``TD3.policy_aliases`` (which DDPG shares),
``TQC.policy_aliases`` and ``CrossQ.policy_aliases``;
:mod:`tasks.catalogue.configs` imports it with the algorithms, so ``make train`` and sweeps know it, and ``python -m
rl_zoo3.train --gym-packages tasks.catalogue.tasks tasks.policies.residual_policy`` does. Its models save and load as
SB3's own (``SAC.load`` in a fresh process needs the import only for training on, not for ``predict``).
"""

from __future__ import annotations

import inspect
import math
from typing import Any

import torch as th
from sb3_contrib import TQC, CrossQ
from sb3_contrib.crossq.policies import Actor as CrossQActor
from sb3_contrib.crossq.policies import CrossQPolicy
from sb3_contrib.tqc.policies import Actor as TQCActor
from sb3_contrib.tqc.policies import TQCPolicy
from stable_baselines3 import DDPG, SAC, TD3
from stable_baselines3.sac.policies import Actor as SACActor
from stable_baselines3.sac.policies import SACPolicy
from stable_baselines3.td3.policies import Actor as TD3Actor
from stable_baselines3.td3.policies import TD3Policy

from tasks.policies.constant_critic import ConstantCriticMixin

POLICY_NAME = "ResidualPolicy"
#: Decision: SAC's first exploration, as a fraction of the residual range (SB3's default is e^0 = 1).
RESIDUAL_STD = 0.3


#: Decision: the pull's default weight, in (normalised) reward units per unit of mean(r^2).
TEACHER_PULL = 1.0


def _pull(residual: th.Tensor, weight: float) -> None:
    """Add the gradient of ``weight`` x mean(residual^2) to ``residual``'s backward pass (no-op without grad)."""
    if weight > 0.0 and residual.requires_grad:
        scale, value = 2.0 * weight / residual.numel(), residual.detach()

        def add_pull(grad: th.Tensor) -> th.Tensor:
            return grad + scale * value

        residual.register_hook(add_pull)


class _PulledSquashedGaussian:
    """A squashed-Gaussian actor (SAC's, TQC's, CrossQ's) whose mean residual tanh(mu) is pulled toward 0 in its
    update (see the module)."""

    teacher_pull: float = TEACHER_PULL
    get_action_dist_params: Any
    action_dist: Any

    def action_log_prob(self, obs: Any) -> tuple[th.Tensor, th.Tensor]:
        mean_actions, log_std, kwargs = self.get_action_dist_params(obs)
        if mean_actions.requires_grad and self.teacher_pull > 0.0:
            squashed = th.tanh(mean_actions)
            _pull(squashed, self.teacher_pull)
            # route the hook's gradient into mean_actions: squashed feeds nothing else, so add it as a zero term
            mean_actions = mean_actions + 0.0 * squashed
        return self.action_dist.log_prob_from_params(mean_actions, log_std, **kwargs)


class PulledSACActor(_PulledSquashedGaussian, SACActor):
    """SAC's actor, pulled toward a zero residual."""


class PulledTQCActor(_PulledSquashedGaussian, TQCActor):
    """TQC's actor (sb3-contrib; SAC's), pulled toward a zero residual."""


class PulledCrossQActor(_PulledSquashedGaussian, CrossQActor):
    """CrossQ's actor (sb3-contrib; SAC's with batch renormalisation), pulled toward a zero residual."""


class PulledTD3Actor(TD3Actor):
    """TD3's / DDPG's actor whose output residual is pulled toward 0 in its update (see the module)."""

    teacher_pull: float = TEACHER_PULL

    def forward(self, obs: th.Tensor) -> th.Tensor:
        out = super().forward(obs)
        _pull(out, self.teacher_pull)
        return out


def q_gap(critic: th.nn.Module, obs: Any, action: th.Tensor) -> th.Tensor:
    """min_i Q_i(s, r) - min_i Q_i(s, 0) of ``critic``'s Q networks at ``obs`` (B, 1): how far they rate the batch
    of residuals ``action`` above the zero residual (the teacher's action)."""
    rated = th.cat(critic(obs, action), dim=1).min(dim=1, keepdim=True).values
    teacher = th.cat(critic(obs, th.zeros_like(action)), dim=1).min(dim=1, keepdim=True).values
    return rated - teacher


def q_filtered(critic: th.nn.Module, obs: Any, action: th.Tensor) -> th.Tensor:
    """``action`` (a batch of residuals) where ``critic``'s Q networks (their minimum) rate it above the zero
    residual (the teacher's action) at ``obs`` (:func:`q_gap` > 0), else 0."""
    return th.where(q_gap(critic, obs, action) > 0, action, th.zeros_like(action))


class _QGate:
    """``_predict`` of a SAC or TD3 policy with ``q_gate``: the deterministic action Q-filtered (see the module)."""

    q_gate: bool = False
    critic: Any

    def _predict(self, observation: Any, deterministic: bool = False) -> th.Tensor:
        action = super()._predict(observation, deterministic=deterministic)  # type: ignore[misc]
        return q_filtered(self.critic, observation, action) if self.q_gate and deterministic else action


def _zero(layer: th.nn.Module) -> None:
    with th.no_grad():
        for p in layer.parameters():
            p.zero_()


def layer_normed(critic: th.nn.Module) -> th.nn.Module:
    """``critic`` (SB3's ``ContinuousCritic``) with a LayerNorm after each hidden Linear of each Q network."""
    for idx, q_net in enumerate(critic.q_networks):  # type: ignore[arg-type]
        linears = [m for m in q_net if isinstance(m, th.nn.Linear)]
        layers: list[th.nn.Module] = []
        for m in q_net:
            layers.append(m)
            if isinstance(m, th.nn.Linear) and m is not linears[-1]:
                layers.append(th.nn.LayerNorm(m.out_features))
        normed = th.nn.Sequential(*layers).to(linears[0].weight.device)
        critic.add_module(f"qf{idx}", normed)
        critic.q_networks[idx] = normed  # type: ignore[index]
    return critic


class _PulledActor:
    """``make_actor`` of a policy whose actor class (``actor_class``) carries the policy's ``teacher_pull``;
    ``make_critic`` with LayerNorm when ``critic_layer_norm``."""

    actor_class: type
    teacher_pull: float
    critic_layer_norm: bool = False

    def make_actor(self, features_extractor: Any = None) -> Any:
        actor_kwargs = self._update_features_extractor(self.actor_kwargs, features_extractor)  # type: ignore[attr-defined]
        actor = self.actor_class(**actor_kwargs).to(self.device)  # type: ignore[attr-defined]
        actor.teacher_pull = self.teacher_pull
        return actor

    def make_critic(self, features_extractor: Any = None) -> Any:
        critic = super().make_critic(features_extractor)  # type: ignore[misc]
        return layer_normed(critic) if self.critic_layer_norm else critic


def _with_keywords(cls: type, base: type, **defaults: Any) -> None:
    """Give ``cls.__init__`` the signature of ``base.__init__`` plus keyword-only ``defaults``, so the zoo
    validation (:mod:`tasks.catalogue.configs`) sees every valid policy key."""
    params = [*inspect.signature(base.__init__).parameters.values(),
              *(inspect.Parameter(k, inspect.Parameter.KEYWORD_ONLY, default=v) for k, v in defaults.items())]
    cls.__init__.__signature__ = inspect.signature(base.__init__).replace(parameters=params)  # type: ignore[attr-defined]


class _ResidualGaussian(_PulledActor):
    """What the squashed-Gaussian residual policies (SAC, TQC, CrossQ) share: the actor's mean layer zeroed and
    log-std started at log(``residual_std``), the pull, the critics' LayerNorm where ``layer_norm_ok``."""

    layer_norm_ok = True
    actor: Any

    def __init__(self, *args: Any, residual_std: float = RESIDUAL_STD, teacher_pull: float = TEACHER_PULL,
                 critic_layer_norm: bool = False, q_gate: bool = False, **kwargs: Any) -> None:
        self.q_gate = _check_flag(q_gate, "q_gate")
        if self.q_gate and not isinstance(self, _QGate):
            raise ValueError(f"q_gate is for SAC's and DDPG's / TD3's residual policies, not {type(self).__name__}")
        self.residual_std = float(residual_std)
        self.teacher_pull = _check_pull(teacher_pull)
        self.critic_layer_norm = _check_flag(critic_layer_norm, "critic_layer_norm")
        if self.critic_layer_norm and not self.layer_norm_ok:
            raise ValueError(f"critic_layer_norm is not for {type(self).__name__}: its critics normalise with "
                             "batch renormalisation already")
        super().__init__(*args, **kwargs)

    def _build(self, lr_schedule: Any) -> None:
        super()._build(lr_schedule)
        _zero(self.actor.mu)
        with th.no_grad():
            self.actor.log_std.weight.zero_()
            self.actor.log_std.bias.fill_(math.log(self.residual_std))

    def _get_constructor_parameters(self) -> dict[str, Any]:
        return {**super()._get_constructor_parameters(), "residual_std": self.residual_std,  # type: ignore[misc]
                "teacher_pull": self.teacher_pull, "critic_layer_norm": self.critic_layer_norm, "q_gate": self.q_gate}


class ResidualSACPolicy(_QGate, _ResidualGaussian, ConstantCriticMixin, SACPolicy):
    """SAC's ``MlpPolicy`` with the actor's mean layer zeroed and log-std started at log(``residual_std``)."""

    actor_class = PulledSACActor


class ResidualTQCPolicy(_ResidualGaussian, TQCPolicy):
    """TQC's ``MlpPolicy`` (sb3-contrib), started and pulled as :class:`ResidualSACPolicy`."""

    actor_class = PulledTQCActor


class ResidualCrossQPolicy(_ResidualGaussian, CrossQPolicy):
    """CrossQ's ``MlpPolicy`` (sb3-contrib), started and pulled as :class:`ResidualSACPolicy`; no critic LayerNorm."""

    actor_class = PulledCrossQActor
    layer_norm_ok = False


for _cls, _base in ((ResidualSACPolicy, SACPolicy), (ResidualTQCPolicy, TQCPolicy),
                    (ResidualCrossQPolicy, CrossQPolicy)):
    _with_keywords(_cls, _base, residual_std=RESIDUAL_STD, teacher_pull=TEACHER_PULL, critic_layer_norm=False,
                   q_gate=False)


class ResidualTD3Policy(_QGate, _PulledActor, ConstantCriticMixin, TD3Policy):
    """TD3's / DDPG's ``MlpPolicy`` with the actor's last linear layer zeroed (and the target actor with it) and
    the actor pulled toward a zero residual by ``teacher_pull``."""

    actor_class = PulledTD3Actor

    def __init__(self, *args: Any, teacher_pull: float = TEACHER_PULL, critic_layer_norm: bool = False,
                 q_gate: bool = False, **kwargs: Any) -> None:
        self.teacher_pull = _check_pull(teacher_pull)
        self.critic_layer_norm = _check_flag(critic_layer_norm, "critic_layer_norm")
        self.q_gate = _check_flag(q_gate, "q_gate")
        super().__init__(*args, **kwargs)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        return {**super()._get_constructor_parameters(), "teacher_pull": self.teacher_pull,
                "critic_layer_norm": self.critic_layer_norm, "q_gate": self.q_gate}

    def _build(self, lr_schedule: Any) -> None:
        super()._build(lr_schedule)
        last = [m for m in self.actor.mu.modules() if isinstance(m, th.nn.Linear)][-1]
        _zero(last)
        self.actor_target.load_state_dict(self.actor.state_dict())


_with_keywords(ResidualTD3Policy, TD3Policy, teacher_pull=TEACHER_PULL, critic_layer_norm=False, q_gate=False)


def _check_pull(value: float) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value) or value < 0:
        raise ValueError(f"teacher_pull must be a finite number >= 0, got {value!r}")
    return float(value)


def _check_flag(value: bool, name: str) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"{name} must be True or False, got {value!r}")
    return value


def register() -> None:
    """Add ``ResidualPolicy`` to the algorithms' ``policy_aliases``."""
    SAC.policy_aliases[POLICY_NAME] = ResidualSACPolicy
    TD3.policy_aliases[POLICY_NAME] = ResidualTD3Policy
    TQC.policy_aliases[POLICY_NAME] = ResidualTQCPolicy
    CrossQ.policy_aliases[POLICY_NAME] = ResidualCrossQPolicy
    if POLICY_NAME not in DDPG.policy_aliases:
        DDPG.policy_aliases = {**DDPG.policy_aliases, POLICY_NAME: ResidualTD3Policy}


register()
