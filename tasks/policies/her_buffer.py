"""Hindsight replay that keeps only the info its rewards read (issue 31: wall time to a solved position).

SB3's :class:`~stable_baselines3.her.HerReplayBuffer` with ``copy_info_dict=True`` stores each transition's whole
``info`` and deep-copies the sampled ones at every batch, so that ``compute_reward`` can read them for the
relabelled goals. A MagMan step's info holds the true state, coil forces, the reward terms and more: profiled on
``position`` (HER-SAC, 2x64 networks, batch 256), those copies took about half of a training step's time.
:class:`SlimHerReplayBuffer` stores, of each info, only ``info_keys`` (default
:data:`magman_env.goal.INFO_KEYS`, what :meth:`magman_env.goal.GoalPosition.compute_reward` reads: the true
velocities and the reward terms), so the relabelled rewards are the same numbers, and stores them read-only
(:class:`FrozenInfo`, arrays not writeable), so SB3's deep copy at every batch returns each stored info itself
instead of copying it: profiled again with the kept keys (HER-SAC, 2x64, batch 256), the copies of the 205
relabelled infos of a batch, about 3,000 Python calls, were still a third of a profiled training step (timed
without the profiler: about 7 % more steps/s without them, with two trainings beside). Everything else
is SB3's: the episode bookkeeping, the goal selection, the timeouts (read from the full info when the
transition is added).

Zoo keys: ``replay_buffer_class: tasks.policies.her_buffer.SlimHerReplayBuffer`` with the HER keys of
``replay_buffer_kwargs`` (``n_sampled_goal``, ``goal_selection_strategy``, ``copy_info_dict=True``) and, if the
reward reads others, ``info_keys=(...)``; make train takes it (``make train TASK=position RECIPE=her`` with the
key as an override, or a zoo file of one's own). Not rl_zoo3, which evaluates ``replay_buffer_class`` in its own
module where only SB3's buffers are names: the ``her`` recipe's files keep SB3's ``HerReplayBuffer`` so that
rl_zoo3 trains them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from stable_baselines3 import HerReplayBuffer

from magman_env.goal import INFO_KEYS


def _frozen(value: Any) -> Any:
    """``value`` as read-only: a dict as :class:`FrozenInfo`, an array as a non-writeable copy."""
    if isinstance(value, dict):
        return FrozenInfo({k: _frozen(v) for k, v in value.items()})
    if isinstance(value, np.ndarray):
        out = value.copy()
        out.setflags(write=False)
        return out
    return value


class FrozenInfo(dict):  # type: ignore[type-arg]
    """A stored transition's info that cannot change: assignment and deletion raise, and ``copy.deepcopy``
    returns it as it is (its arrays are read-only, so nothing a copy would protect can happen to it)."""

    def _refuse(self, *args: Any, **kwargs: Any) -> None:
        raise TypeError("a replay buffer's stored info is read-only")

    __setitem__ = __delitem__ = update = pop = popitem = clear = setdefault = _refuse  # type: ignore[assignment]

    def __deepcopy__(self, memo: dict[int, Any]) -> FrozenInfo:
        return self

    def __reduce__(self) -> tuple[type, tuple[dict[str, Any]]]:  # pickled by value, rebuilt by the constructor
        return FrozenInfo, (dict(self),)


class SlimHerReplayBuffer(HerReplayBuffer):
    """:class:`~stable_baselines3.her.HerReplayBuffer` storing only ``info_keys`` of each transition's info."""

    def __init__(self, *args: Any, info_keys: Sequence[str] = INFO_KEYS, **kwargs: Any) -> None:
        if isinstance(info_keys, str) or not all(isinstance(k, str) for k in info_keys):
            raise ValueError(f"info_keys must be a sequence of info key names, got {info_keys!r}")
        super().__init__(*args, **kwargs)
        self.info_keys = tuple(info_keys)

    def add(self, obs: dict[str, np.ndarray], next_obs: dict[str, np.ndarray], action: np.ndarray,  # type: ignore[override]
            reward: np.ndarray, done: np.ndarray, infos: list[dict[str, Any]]) -> None:
        at = self.pos
        super().add(obs, next_obs, action, reward, done, infos)
        if self.copy_info_dict:
            keys = self.info_keys
            self.infos[at] = [_frozen({k: info[k] for k in keys if k in info}) for info in infos]  # type: ignore[assignment]
