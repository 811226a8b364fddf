"""Demonstrations in every batch (issue 29): a replay buffer that draws a fixed share of each batch from the
teacher's own transitions.

On the residual recipe the teacher's transitions are the run's first ones: while
:class:`tasks.training.callbacks.ActorWarmup` holds the actor at a zero residual, the agent *is* the teacher
(SAC's exploration around it aside). :class:`TeacherMixReplayBuffer` keeps drawing ``demo_fraction`` of every
batch from those first ``demo_transitions`` transitions after the actor is released, so the critic keeps
seeing what the teacher does (DDPGfD's and RLPD's demonstration share, Vecerik et al. 2017, Ball et al. 2023)
while the rest of the batch is uniform over the whole buffer, as SB3's.

Zoo keys: ``replay_buffer_class: tasks.policies.teacher_buffer.TeacherMixReplayBuffer`` and
``replay_buffer_kwargs: "dict(demo_transitions=10000, demo_fraction=0.25)"`` (make train takes the dotted name;
rl_zoo3 evaluates the key as a Python expression in its own module, where only SB3's buffers are names, so an
entry with it trains through make train only). Once the buffer wraps, the first slots hold newer transitions,
so the share stops (with a warning): give ``buffer_size`` above the run's steps.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.type_aliases import ReplayBufferSamples
from stable_baselines3.common.vec_env import VecNormalize

#: Decision: the share of each batch drawn from the teacher's transitions (RLPD draws half from its offline
#: data; a quarter keeps most of the batch on the agent's own, newer transitions).
DEMO_FRACTION = 0.25


class TeacherMixReplayBuffer(ReplayBuffer):
    """SB3's :class:`ReplayBuffer` whose batches hold ``round(demo_fraction x batch_size)`` transitions drawn
    uniformly from the first ``demo_transitions`` stored ones (steps x envs slots), the rest uniformly from all."""

    def __init__(self, *args: Any, demo_transitions: int = 10_000, demo_fraction: float = DEMO_FRACTION,
                 **kwargs: Any) -> None:
        if isinstance(demo_transitions, bool) or not isinstance(demo_transitions, int) or demo_transitions < 1:
            raise ValueError(f"demo_transitions must be an integer >= 1, got {demo_transitions!r}")
        if isinstance(demo_fraction, bool) or not isinstance(demo_fraction, int | float) \
                or not 0.0 <= demo_fraction <= 1.0:
            raise ValueError(f"demo_fraction must be a number in [0, 1], got {demo_fraction!r}")
        super().__init__(*args, **kwargs)
        if kwargs.get("optimize_memory_usage"):
            raise ValueError("TeacherMixReplayBuffer does not support optimize_memory_usage")
        #: the teacher's slots, in steps (each step holds one transition per env)
        self.demo_steps = max(1, demo_transitions // self.n_envs)
        self.demo_fraction = float(demo_fraction)
        self._warned = False

    def demo_count(self, batch_size: int) -> int:
        """How many of a batch of ``batch_size`` come from the teacher's slots now (0 once the buffer wrapped,
        and 0 while fewer than ``demo_steps`` steps are stored: the share starts when the warm-up is over)."""
        if self.full:
            if not self._warned:
                warnings.warn("TeacherMixReplayBuffer wrapped: the teacher's slots hold newer transitions, so "
                              "batches are uniform from here (give buffer_size above the run's steps)", stacklevel=2)
                self._warned = True
            return 0
        return int(round(self.demo_fraction * batch_size)) if self.pos >= self.demo_steps else 0

    def sample(self, batch_size: int, env: VecNormalize | None = None) -> ReplayBufferSamples:
        upper = self.buffer_size if self.full else self.pos
        k = self.demo_count(batch_size)
        # numpy's global generator, as SB3's own buffers (the model's set_random_seed seeds it)
        inds = np.concatenate([np.random.randint(0, self.demo_steps, size=k),  # noqa: NPY002
                               np.random.randint(0, upper, size=batch_size - k)])  # noqa: NPY002
        return self._get_samples(inds, env=env)
