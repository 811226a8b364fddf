"""The task catalogue: what ``make train TASK=<name>`` names (env id, env parameters, wrappers, metric).

Every task is also a registered Gymnasium id of its own, ``MagManTask/<name>-v0`` (the base env with the
task's parameters and wrappers), so that the zoo files can carry one hyperparameter entry per task and run
folders are named after the task (``logs/sac/MagManTask-position-delay-v0_1``);
``python -m rl_zoo3.train --env MagManTask/position-delay-v0 --gym-packages tasks.catalogue`` trains it.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field, replace
from typing import Any

import gymnasium as gym

import magman_env  # noqa: F401  (registers the ids)
from magman_env.wrappers import HistoryStack, StartCurriculum, VariableObjects

WRAPPERS = {"HistoryStack": HistoryStack, "StartCurriculum": StartCurriculum, "VariableObjects": VariableObjects}


@dataclass(frozen=True)
class TaskSpec:
    """One trainable setting of the source's experiments (seed chapter 4).

    Attributes:
        env_id: registered id. env_kwargs: parameters for ``gym.make``. wrappers: (name, kwargs) applied in
        order. metric: the ``info`` key or reward term the evaluation reports besides ``is_success``.
    """

    env_id: str
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    wrappers: tuple[tuple[str, dict[str, Any]], ...] = ()
    metric: str = "is_success"
    description: str = ""
    name: str = ""

    @property
    def gym_id(self) -> str:
        """The task's own registered id, ``MagManTask/<name>-v0`` (keys its zoo entries and run folders)."""
        return f"{TASK_NAMESPACE}/{self.name}-v0"

    def make(self, **overrides: Any) -> gym.Env:
        """The base env with the task's parameters (``overrides`` on top) and the task's wrappers."""
        env = gym.make(self.env_id, **{**self.env_kwargs, **overrides})
        for name, kwargs in self.wrappers:
            env = WRAPPERS[name](env, **kwargs)
        return env


TASK_NAMESPACE = "MagManTask"

TASKS: dict[str, TaskSpec] = {
    "position": TaskSpec("MagMan/Position-v0", {}, metric="distance", description="1 ball, velocities, no delay"),
    "position-delay": TaskSpec("MagMan/Position-v0", {"delay": 2}, metric="distance",
                               description="1 ball, 40 ms delay"),
    "position-novel": TaskSpec("MagMan/Position-v0", {"share_velocity": False}, (("HistoryStack", {"k": 2}),),
                               metric="distance", description="no velocities, past 3 observations and actions"),
    "position-2": TaskSpec("MagMan/Position-v0", {"n_objects": 2}, metric="distance", description="2 balls"),
    "position-5": TaskSpec("MagMan/Position-v0", {"n_objects": 5}, metric="distance", description="5 balls"),
    "coil": TaskSpec("MagMan/CoilForce-v0", {"actuators": [[0.05 + 0.025 * (k % 4), 0.05 + 0.025 * (k // 4)]
                                                           for k in range(16)]},
                     (("StartCurriculum", {"sigma": 0.005}),), metric="force_error",
                     description="4 x 4 coils, 1 ball, start curriculum"),
    "shaping": TaskSpec("MagMan/Shaping-v0", {}, metric="density", description="10 balls, dynamics"),
    "shaping-nodyn": TaskSpec("MagMan/Shaping-v0", {"simulate_dynamics": False}, metric="density",
                              description="10 balls, no dynamics"),
    "shaping-20-nodyn": TaskSpec("MagMan/Shaping-v0", {"simulate_dynamics": False, "n_objects": 20},
                                 metric="density", description="20 balls, no dynamics"),
    "shaping-variable": TaskSpec("MagMan/Shaping-v0", {"simulate_dynamics": False, "n_objects": 20},
                                 (("VariableObjects", {"min_objects": 10}),), metric="density",
                                 description="10-20 balls, no dynamics"),
    "mixing": TaskSpec("MagMan/Mixing-v0", {}, metric="mixing", description="5 + 5 balls, dynamics"),
    "mixing-nodyn": TaskSpec("MagMan/Mixing-v0", {"simulate_dynamics": False}, metric="mixing",
                             description="5 + 5 balls, no dynamics"),
    "mixing-20-nodyn": TaskSpec("MagMan/Mixing-v0", {"simulate_dynamics": False, "n_red": 10, "n_blue": 10},
                                metric="mixing", description="10 + 10 balls, no dynamics"),
    "brownian": TaskSpec("MagMan/Brownian-v0", {}, metric="ergodic", description="5 balls"),
}


TASKS = {name: replace(spec, name=name) for name, spec in TASKS.items()}


def _make_task_env(task: str, **overrides: Any) -> gym.Env:
    return TASKS[task].make(**overrides)


for _spec in TASKS.values():
    if _spec.gym_id not in gym.registry:
        gym.register(id=_spec.gym_id, entry_point=functools.partial(_make_task_env, _spec.name),
                     disable_env_checker=True, order_enforce=False)


def task_of_gym_id(gym_id: str) -> TaskSpec | None:
    """The task whose ``gym_id`` is ``gym_id`` (None for the base ids)."""
    return next((spec for spec in TASKS.values() if spec.gym_id == gym_id), None)


def get_task(name: str) -> TaskSpec:
    """The task called ``name``; ``ValueError`` listing the valid names otherwise."""
    if name not in TASKS:
        raise ValueError(f"unknown task {name!r}; valid tasks: {', '.join(sorted(TASKS))}")
    return TASKS[name]
