"""Names of the catalogue before tasks and recipes were split (issue 28): each old "task" that was a method of
learning a task is now that task with a recipe. Old run folders, learning records and shipped agents that name
one keep loading: :func:`split_legacy` gives the task and recipe they mean.

The map is data, not code that guesses: every entry's env (parameters, wrappers) is its task's exactly
(``tests/test_recipes.py`` checks it against the old catalogue's specs, kept in
``tests/data/legacy_task_specs.json``).
"""

from __future__ import annotations

#: old name -> (task, recipe)
LEGACY_TASKS: dict[str, tuple[str, str]] = {
    "shaping-hier-ft": ("shaping-hier-mean", "finetune"),
    "shaping-nodyn-dagger": ("shaping-nodyn", "dagger"),
    "shaping-nodyn-dagger-mlp": ("shaping-nodyn", "dagger-mlp"),
    "shaping-nodyn-dagger-meanmax": ("shaping-nodyn", "dagger-meanmax"),
    "shaping-nodyn-dagger-half": ("shaping-nodyn", "dagger-half"),
    "position-1to5-dagger": ("position-1to5", "dagger-meanmax"),
    "mixing-nodyn-dagger": ("mixing-nodyn", "dagger"),
    "mixing-nodyn-dagger-pairs": ("mixing-nodyn", "dagger-pairs"),
    "shaping-hier-dagger": ("shaping-hier", "dagger"),
    "mixing-hier-dagger": ("mixing-hier", "dagger"),
    "mixing-hier-dagger-pairs": ("mixing-hier", "dagger-pairs"),
    "shaping-5to20-nodyn-dagger": ("shaping-5to20-nodyn", "dagger"),
    "shaping-5to15-nodyn-dagger": ("shaping-5to15-nodyn", "dagger"),
    "mixing-4to20-nodyn-dagger": ("mixing-4to20-nodyn", "dagger-pairs"),
    "position-1to5-set": ("position-1to5", "set"),
    "shaping-nodyn-set": ("shaping-nodyn", "set"),
    "shaping-nodyn-set-relation": ("shaping-nodyn", "set-relation"),
    "shaping-5to20-nodyn-set": ("shaping-5to20-nodyn", "set"),
    "shaping-5to15-nodyn-set": ("shaping-5to15-nodyn", "set"),
    "mixing-4to20-nodyn-set": ("mixing-4to20-nodyn", "set"),
}


def split_legacy(name: str, recipe: str | None = None) -> tuple[str, str | None]:
    """``(task, recipe)`` of a name that may be an old method-task (``recipe`` is kept when the name is a task
    of today's catalogue)."""
    if name in LEGACY_TASKS:
        return LEGACY_TASKS[name]
    return name, recipe

#: module paths of ``tasks/`` before it was grouped into subpackages (issue 28), as old run folders'
#: ``config.yml`` name them in zoo keys that take dotted paths (``callback``); read as the new ones
LEGACY_MODULES: dict[str, str] = {"tasks.callbacks.": "tasks.training.callbacks."}


def current_path(path: str) -> str:
    """``path`` (a dotted class path) with a module path of before the grouping replaced by today's."""
    for old, new in LEGACY_MODULES.items():
        if path.startswith(old):
            return new + path[len(old):]
    return path
