"""Recipes: how a task is learned, beside the catalogue's tasks (what is solved).

A recipe is a set of zoo files, one per algorithm, in the RL Baselines3 Zoo's format and keyed by the task's
registered id (``MagManTask/<task>-v0``), so ``python -m rl_zoo3.train --env MagManTask/shaping-v0 --conf-file
zoo_configs/recipes/residual/sac.yml --gym-packages tasks.catalogue.tasks tasks.policies.residual_policy`` trains the
same thing as ``make train TASK=shaping RECIPE=residual`` (the zoo cannot train entries with the project's own keys,
``demonstrations``, ``actor_warmup`` and ``trained_agent``: the dagger and finetune recipes). A recipe holds every
key of the entries it has (algorithm, policy, the zoo's ``env_wrapper`` for a teacher, ``actor_warmup``, budget);
the ``scratch`` recipe is the plain ``zoo_configs/<algo>.yml`` every task has.

Each task has a default recipe (:data:`DEFAULT_RECIPES`, else ``scratch``): the best one measured for it, what
``make train TASK=<task>`` trains.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tasks.catalogue.configs import CONFIG_DIR
from tasks.errors import UsageError

RECIPE_DIR = CONFIG_DIR / "recipes"
SCRATCH = "scratch"


@dataclass(frozen=True)
class Recipe:
    """One way of learning: ``name``, a one-line ``description``, and its zoo files."""

    name: str
    description: str

    def conf_file(self, algo: str) -> Path:
        """The zoo file of this recipe for ``algo`` (may not exist: the recipe has no entry for it)."""
        return CONFIG_DIR / f"{algo}.yml" if self.name == SCRATCH else RECIPE_DIR / self.name / f"{algo}.yml"

    def has(self, task: str, algo: str) -> bool:
        """Whether this recipe has an entry for ``task`` under ``algo``."""
        from tasks.catalogue.configs import read_zoo_file
        from tasks.catalogue.tasks import get_task

        if self.name == SCRATCH:
            from tasks.catalogue.configs import has_task_entry

            return has_task_entry(algo, task)
        path = self.conf_file(algo)
        return path.is_file() and get_task(task).gym_id in read_zoo_file(path)


RECIPES: dict[str, Recipe] = {r.name: r for r in [
    Recipe(SCRATCH, "SB3 from scratch: the task's entry in zoo_configs/<algo>.yml"),
    Recipe("residual", "residual RL: the task's classical teacher plus a learned residual that starts at zero "
                       "(ResidualAction, ResidualPolicy), critics warmed up on the teacher first"),
    Recipe("residual-mined", "residual on a training set rich in the teacher's failures: half the episodes "
                             "start where it jams (ReplayStarts), a residual of the whole reach, OU exploration, "
                             "a light pull toward the teacher"),
    Recipe("residual-arrangement", "residual on the planned arrangement (ArrangementController), shaping's best "
                                   "classical controller, where the residual recipe keeps the gradient flow"),
    Recipe("residual-gated", "residual with the deterministic action Q-filtered (q_gate): the residual played "
                             "only where the critics rate it above the teacher's own action"),
    Recipe("dagger", "imitation: the relation set policy's actor taught by DAgger on the task's classical "
                     "planner, no RL update (zoo key demonstrations); on the hierarchy, the shipped no-dynamics "
                     "dagger agent taught again through it (trained_agent)"),
    Recipe("dagger-mlp", "dagger with the flat MLP actor"),
    Recipe("dagger-meanmax", "dagger with the mean/max-pooling set policy"),
    Recipe("dagger-pairs", "dagger with two-layer pair messages (pooling='pairs': a message can tell whether two "
                           "balls' groups match)"),
    Recipe("dagger-half", "dagger with half its budget (6 iterations, 24,000 labelled steps)"),
    Recipe("set", "SB3 from scratch with the object-set policy (mean/max pooling, any number of objects; "
                  "tasks/policies/set_policy.py)"),
    Recipe("set-relation", "set with the relation pool (each object also pools its neighbours' relative "
                           "positions)"),
    Recipe("finetune", "RL from a shipped agent (zoo key trained_agent), its actor held while the critics learn "
                       "its value first (actor_warmup)"),
    Recipe("her", "goal-conditioned: the position task as a goal env (magman_env.goal.GoalPosition) with SB3's "
                  "HerReplayBuffer"),
    Recipe("her-fast", "her with 2x64 networks, the slim HER buffer and fused Adam, stopped at the first periodic "
                       "evaluation that meets the target (StopAtTarget: 100 % success, median error <= 1.5 mm)"),
]}

#: The recipe ``make train TASK=<task>`` trains when none is given: the best measured for the task (the learning
#: table and benchmarks/results/residual.md, held-out seeds 1000-1019), scratch where nothing beat it.
DEFAULT_RECIPES: dict[str, str] = {
    "shaping": "residual-arrangement", "mixing": "residual", "mixing-nodyn": "residual", "shaping-hier": "residual",
    "shaping-hier-real": "residual", "mixing-hier": "residual-mined", "shaping-20-hier": "residual",
    "shaping-nodyn": "residual", "position": "her-fast",
    "position-1to5": "dagger-meanmax", "shaping-5to20-nodyn": "dagger", "shaping-5to15-nodyn": "dagger",
    "mixing-4to20-nodyn": "dagger-pairs",
}
#: Where an algorithm's own best differs from its task's default (learning table, held-out seeds 1000-1019): her-fast
#: DDPG (its 2x64 networks) ended at 0 % success on position, where scratch DDPG reached 97 %.
DEFAULT_RECIPE_EXCEPTIONS: dict[tuple[str, str], str] = {("position", "ddpg"): SCRATCH}


def get_recipe(name: str) -> Recipe:
    """The recipe called ``name``; :class:`UsageError` listing the valid ones otherwise."""
    if name not in RECIPES:
        raise UsageError(f"unknown recipe {name!r}; valid recipes: {', '.join(RECIPES)}")
    return RECIPES[name]


def default_recipe(task: str, algo: str | None = None) -> str:
    """The name of ``task``'s default recipe (for ``algo``, where :data:`DEFAULT_RECIPE_EXCEPTIONS` names
    another)."""
    if algo is not None and (task, algo) in DEFAULT_RECIPE_EXCEPTIONS:
        return DEFAULT_RECIPE_EXCEPTIONS[task, algo]
    return DEFAULT_RECIPES.get(task, SCRATCH)


def recipe_conf_file(task: str, algo: str, recipe: str | None = None) -> tuple[Recipe, Path]:
    """The recipe (``recipe`` or the task's default) and its zoo file for ``algo``; a :class:`UsageError`
    naming the recipes that have ``task`` when the chosen one has no entry for it."""
    chosen = get_recipe(recipe if recipe is not None else default_recipe(task, algo))
    if not chosen.has(task, algo):
        if recipe is None and RECIPES[SCRATCH].has(task, algo):  # the default lacks this algorithm: the zoo's
            chosen = RECIPES[SCRATCH]
        elif recipe is None or recipe == SCRATCH:
            from tasks.catalogue.configs import no_entry_text

            raise UsageError(no_entry_text(algo, task))
        else:
            valid = [r.name for r in RECIPES.values() if r.has(task, algo)]
            raise UsageError(f"recipe {recipe!r} has no {algo} entry for task {task!r}; recipes for it: "
                             f"{', '.join(valid)}")
    return chosen, chosen.conf_file(algo)


def entry_teacher(hyper: Mapping[str, Any]) -> str | None:
    """The classical controller a zoo entry learns from (a :mod:`magman_env.control.registry` name): the teacher
    its ``magman_env.residual.ResidualAction`` runs (the residual recipe), else the ``expert`` of its
    ``demonstrations`` (DAgger); None for RL alone."""
    from tasks.catalogue.configs import parse_python_literal

    for item in hyper.get("env_wrapper") or []:
        path, kwargs = next(iter(item.items())) if isinstance(item, dict) else (item, {})
        if str(path).endswith("ResidualAction"):
            return str((kwargs or {}).get("teacher", "gradient"))
    demos = hyper.get("demonstrations")
    if isinstance(demos, str):
        demos = parse_python_literal(demos)
    return str(demos["expert"]) if isinstance(demos, dict) and "expert" in demos else None
