"""The task catalogue: what ``make train TASK=<name>`` names (env id, env parameters, wrappers, metric).

Every task is also a registered Gymnasium id of its own, ``MagManTask/<name>-v0`` (the base env with the
task's parameters and wrappers), so that the zoo files can carry one hyperparameter entry per task and run
folders are named after the task (``logs/sac/MagManTask-position-delay-v0_1``);
``python -m rl_zoo3.train --env MagManTask/position-delay-v0 --gym-packages tasks.catalogue.tasks`` trains it.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field, replace
from typing import Any

import gymnasium as gym

import magman_env  # noqa: F401  (registers the ids)
from magman_env.control.hierarchy import HierarchicalAction
from magman_env.physics.constants import LOOP_DELAY_FRAMES_REAL, POSITION_NOISE_STD_REAL
from magman_env.wrappers import CoilPatch, HistoryStack, StartCurriculum, VariableObjects

WRAPPERS = {"HistoryStack": HistoryStack, "StartCurriculum": StartCurriculum, "VariableObjects": VariableObjects,
            "HierarchicalAction": HierarchicalAction, "CoilPatch": CoilPatch}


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

#: The allocator's question (issue 14): every step a fresh ball position and a reachable desired force; success
#: while the episode's median relative force error is at most 10 %. Decision: the reward is the relative force
#: error itself (weight -1), the metric the task is judged by, so small and large desired forces count alike.
_COIL_ARENA: dict[str, Any] = {"resample_every_step": True, "success_tolerance": 0.1,
                               "reward_weights": {"force_error": 0.0, "relative_error": -1.0}}
#: Decision: coil-arena's action is the 2 x 2 coils around the ball (``CoilPatch``), the smallest patch that
#: reaches its questions (allocator on the patch: median relative error 2e-4; on all 64 coils 1.4e-4). The
#: all-64 action (``coil-arena-full``) did not learn: SAC's evaluations stayed at 0 % over 57k steps.
COIL_ARENA_PATCH = 2

#: Decision: the position tasks weight the distance term by -10 (the env's default, the source's reward, is -1).
#: The distance is in metres: with weight -1 a ball 10 mm from its goal costs 0.01 per step against the +1 /
#: +10 of the done bonuses, too little for a critic to tell 6 mm from 4 mm, and trained agents stopped ~4.7 mm
#: from the goal, at the 5 mm tolerance (issue 14). With -10 the term is -1 per step at 10 cm and -0.05 at the
#: tolerance: still below the bonus, so finishing stays the best return. ``reward_weights=`` overrides it.
POSITION_REWARD_WEIGHTS = {"distance": -10.0}


#: Decision: the hierarchical tasks (planner -> PID -> allocator, :mod:`magman_env.control.hierarchy`) hold each
#: decision for HIER_HOLD = 10 control steps (200 ms: a 5 mm step settles to about a millimetre) and last
#: HIER_DECISIONS = 100 decisions (1000 control steps, 20 s), in coils mode with dynamics. Their observation is
#: the no-dynamics task's (newest frame, kinematic velocities, no target columns), so an agent trained on
#: shaping-nodyn / mixing-nodyn is scored (``make evaluate AGENT=... TASK=shaping-hier``) and fine-tuned on them
#: unchanged.
HIER_HOLD = 10
HIER_DECISIONS = 100


def _hier(**kwargs: Any) -> dict[str, Any]:
    return {"simulation_mode": "coils", "max_episode_steps": HIER_HOLD * HIER_DECISIONS, **kwargs}


HIER_WRAPPERS: tuple[tuple[str, dict[str, Any]], ...] = (("HierarchicalAction", {"hold": HIER_HOLD}),)


#: Decision: brownian-coverage rewards -coverage_growth (the growth this step of n^2 E, whose episode sum is the
#: final metric times T^2) in place of coverage_gain (the decrease of E, which shrinks as 1/n and sums to E(1) -
#: E(T), dominated by the start). With coverage_gain, SAC reached 15 % held out after 100k steps (issue 13).
#: Per step, for scale: SMC 0.015, random forces 0.37, balls at rest 1.1; proximity ~0.03-0.05.
BROWNIAN_COVERAGE_WEIGHTS = {"coverage_gain": 0.0, "coverage_growth": -1.0, "proximity": -1.0, "action": -1.0}


#: Decision: position-precise grades the finish: + 10 x finish_closeness (1 - d / 5 mm when the episode ends
#: done), on top of the source's + 10. With the flat + 10, finishing anywhere inside 5 mm pays the same, and
#: SAC's three seeds stopped at a median 2.15 mm (target 2 mm; the PID 2.3 mm); 1 mm closer is now worth + 2.
POSITION_PRECISE_FINISH = 10.0


def _pos(**weights: float) -> dict[str, Any]:
    return {"reward_weights": {**POSITION_REWARD_WEIGHTS, **weights}}


#: (env parameters, wrappers) of the variable-count tasks: no dynamics, each episode a random count of the slots
#: present (VariableObjects).
_SHAPING_5TO20 = ({"simulate_dynamics": False, "n_objects": 20}, (("VariableObjects", {"min_objects": 5}),))
_SHAPING_5TO15 = ({"simulate_dynamics": False, "n_objects": 15}, (("VariableObjects", {"min_objects": 5}),))
_MIXING_4TO20 = ({"simulate_dynamics": False, "n_red": 10, "n_blue": 10}, (("VariableObjects", {"min_objects": 4}),))


TASKS: dict[str, TaskSpec] = {
    "position": TaskSpec("MagMan/Position-v0", {**_pos()}, metric="distance",
                         description="1 ball, velocities, no delay; distance weight -10"),
    "position-precise": TaskSpec("MagMan/Position-v0", {**_pos(finish_closeness=POSITION_PRECISE_FINISH)},
                                 metric="distance",
                                 description="position with the finish bonus graded by closeness (+10 x (1 - d "
                                             "/ 5 mm) when done); distance weight -10"),
    "position-delay": TaskSpec("MagMan/Position-v0", {**_pos(), "delay": LOOP_DELAY_FRAMES_REAL}, metric="distance",
                               description="1 ball, 40 ms delay; distance weight -10"),
    "position-novel": TaskSpec("MagMan/Position-v0", {**_pos(), "share_velocity": False},
                               (("HistoryStack", {"k": 2}),), metric="distance",
                               description="no velocities, past 3 observations and actions; distance weight -10"),
    "position-real": TaskSpec("MagMan/Position-v0", {**_pos(), "share_velocity": False,
                                                     "delay": LOOP_DELAY_FRAMES_REAL,
                                                     "position_error_std": POSITION_NOISE_STD_REAL},
                              (("HistoryStack", {"k": 2}),), metric="distance",
                              description="as the real platform senses it: no velocities, 40 ms delay, 0.7 mm "
                                          "camera noise; past 3 observations and actions; distance weight -10"),
    "position-2": TaskSpec("MagMan/Position-v0", {**_pos(), "n_objects": 2}, metric="distance",
                           description="2 balls; distance weight -10"),
    "position-5": TaskSpec("MagMan/Position-v0", {**_pos(), "n_objects": 5}, metric="distance",
                           description="5 balls; distance weight -10"),
    "coil": TaskSpec("MagMan/CoilForce-v0", {"actuators": [[0.05 + 0.025 * (k % 4), 0.05 + 0.025 * (k // 4)]
                                                           for k in range(16)]},
                     (("StartCurriculum", {"sigma": 0.005}),), metric="force_error",
                     description="the seed's variant: 4 x 4 coils in the centre, 1 ball rolling under the force "
                                 "it asked for, start curriculum (unsolvable as posed: the allocator reaches 0 %)"),
    "coil-arena": TaskSpec("MagMan/CoilForce-v0", _COIL_ARENA, (("CoilPatch", {"size": COIL_ARENA_PATCH}),),
                           metric="median_relative_force_error",
                           description="the allocator's question over the whole 8 x 8 arena, answered with the "
                                       "2 x 2 coils around the ball (the patch follows it): every step a fresh "
                                       "ball position (uniform) and a reachable desired force; reward the "
                                       "relative force error; metric its median"),
    "coil-arena-full": TaskSpec("MagMan/CoilForce-v0", {**_COIL_ARENA, "reward_weights": {"force_error": -10.0}},
                                metric="median_relative_force_error",
                                description="coil-arena with all 64 currents as the action and the L1 force "
                                            "error (weight -10, per 0.1 N) as the reward (SAC did not learn it: "
                                            "0 % in its evaluations over 57k steps)"),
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
    "brownian-coverage": TaskSpec("MagMan/Brownian-v0", {"observe_coverage": True,
                                                         "reward_weights": dict(BROWNIAN_COVERAGE_WEIGHTS)},
                                  metric="ergodic",
                                  description="5 balls; the observation adds each ball's SMC descent direction "
                                              "and ergodic metric (the task is Markov with them); reward the "
                                              "growth of the unnormalised coverage error (its return is the "
                                              "final metric)"),
    "shaping-hier": TaskSpec("MagMan/Shaping-v0", _hier(), HIER_WRAPPERS, metric="density",
                             description="10 balls, dynamics, coils mode; the action a target displacement "
                                         "(0.025 m/N x a) held 10 steps, PID + allocator; 100 decisions"),
    "shaping-hier-mean": TaskSpec("MagMan/Shaping-v0", _hier(),
                                  (("HierarchicalAction", {"hold": HIER_HOLD, "reward": "mean"}),),
                                  metric="density",
                                  description="shaping-hier with the reward the mean over the held steps (the "
                                              "no-dynamics env's per-step scale, so an agent trained there keeps "
                                              "its critic's scale: the finetune recipe)"),
    "shaping-20-hier": TaskSpec("MagMan/Shaping-v0", _hier(n_objects=20), HIER_WRAPPERS, metric="density",
                                description="20 balls, dynamics, coils mode, through the hierarchy as "
                                            "shaping-hier"),
    "shaping-hier-real": TaskSpec("MagMan/Shaping-v0", _hier(delay=LOOP_DELAY_FRAMES_REAL,
                                                              position_error_std=POSITION_NOISE_STD_REAL),
                                  HIER_WRAPPERS, metric="density",
                                  description="shaping-hier with 40 ms delay and 0.7 mm camera noise"),
    "mixing-hier": TaskSpec("MagMan/Mixing-v0", _hier(), HIER_WRAPPERS, metric="mixing",
                            description="5 + 5 balls, dynamics, coils mode, through the hierarchy as shaping-hier"),
    # Variable counts (issue 12): each episode a random count of the slots present (VariableObjects); the set
    # policies (recipes set, dagger, dagger-meanmax, dagger-pairs) train one policy for all of them.
    "position-1to5": TaskSpec("MagMan/Position-v0", {**_pos(), "n_objects": 5},
                              (("VariableObjects", {"min_objects": 1}),), metric="distance",
                              description="1-5 balls present of 5 slots; distance weight -10"),
    "shaping-5to20-nodyn": TaskSpec("MagMan/Shaping-v0", *_SHAPING_5TO20, metric="density",
                                    description="5-20 balls present of 20, no dynamics"),
    "shaping-5to15-nodyn": TaskSpec("MagMan/Shaping-v0", *_SHAPING_5TO15, metric="density",
                                    description="5-15 balls present of 15, no dynamics (scored at 20, never seen, "
                                                "with PARAMS=\"n_objects=20\")"),
    "mixing-4to20-nodyn": TaskSpec("MagMan/Mixing-v0", *_MIXING_4TO20, metric="mixing",
                                   description="4-20 balls present of 20, half of them red, no dynamics"),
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
    """The task called ``name``; ``ValueError`` listing the valid names otherwise. An old method-task name
    (:data:`tasks.catalogue.legacy.LEGACY_TASKS`, read from old run folders and records) gives its task's spec."""
    from tasks.catalogue.legacy import LEGACY_TASKS

    if name in LEGACY_TASKS:
        return TASKS[LEGACY_TASKS[name][0]]
    if name not in TASKS:
        raise ValueError(f"unknown task {name!r}; valid tasks: {', '.join(sorted(TASKS))}")
    return TASKS[name]
