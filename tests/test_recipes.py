"""Recipes (how a task is learned) beside the tasks (what is solved): every recipe entry is a valid zoo entry
for a catalogue task, builds an env that passes Gymnasium's checker, trains through ``make train``'s code and
through ``rl_zoo3.train`` with the recipe's file, and a bad recipe name is one line."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from gymnasium.utils.env_checker import check_env

from tasks.catalogue.configs import ALGOS, load_hyperparams, read_zoo_file
from tasks.catalogue.recipes import DEFAULT_RECIPES, RECIPES, SCRATCH, get_recipe, recipe_conf_file
from tasks.catalogue.tasks import TASKS, task_of_gym_id
from tasks.errors import UsageError
from tasks.training.envs import EnvFactory

ROOT = Path(__file__).resolve().parent.parent
ENTRIES = [(recipe.name, algo, gym_id) for recipe in RECIPES.values() if recipe.name != SCRATCH
           for algo in ALGOS if recipe.conf_file(algo).is_file() for gym_id in read_zoo_file(recipe.conf_file(algo))]
#: tiny budgets: a smoke run, not a result
# buffer_size: SB3 allocates the whole buffer and pickles it at every checkpoint (the zoo's 300,000 transitions wrote
# 9 GB into the test run's temporary folders)
SMOKE = {"n_timesteps": 60, "learning_starts": 20, "batch_size": 16, "buffer_size": 1000,
         "callback": [{"tasks.training.callbacks.ActorWarmup": {"steps": 30}}],
         "policy_kwargs": "dict(net_arch=[16, 16])"}


def test_every_recipe_has_entries() -> None:
    named = {name for name, _, _ in ENTRIES}
    assert named == set(RECIPES) - {SCRATCH}


@pytest.mark.parametrize(("recipe", "algo", "gym_id"), ENTRIES)
def test_entry_is_a_valid_task_entry(recipe: str, algo: str, gym_id: str) -> None:
    spec = task_of_gym_id(gym_id)
    assert spec is not None, f"{recipe}/{algo}.yml: {gym_id} is not a catalogue task"
    hyper = load_hyperparams(algo, gym_id, get_recipe(recipe).conf_file(algo))
    env = EnvFactory(spec.name, hyper).make(**({} if "hier" in spec.name else {"max_episode_steps": 8}))
    check_env(env, skip_render_check=True)


def test_default_recipes_exist_and_have_the_task() -> None:
    for task, recipe in DEFAULT_RECIPES.items():
        assert task in TASKS and get_recipe(recipe).has(task, "sac")


def test_bad_recipes_are_one_line() -> None:
    with pytest.raises(UsageError, match="unknown recipe 'nosuch'; valid recipes: scratch"):
        recipe_conf_file("shaping", "sac", "nosuch")
    with pytest.raises(UsageError, match="recipe 'residual' has no sac entry for task 'position'"):
        recipe_conf_file("position", "sac", "residual")
    assert recipe_conf_file("position-delay", "sac")[0].name == SCRATCH  # no default recipe: the plain zoo entry
    # a default recipe without the algorithm's entry (her-fast has no CrossQ): the plain zoo entry
    assert recipe_conf_file("position", "sac")[0].name == "her-fast"
    assert recipe_conf_file("position", "tqc")[0].name == "her-fast"
    assert recipe_conf_file("position", "crossq")[0].name == SCRATCH
    # an algorithm whose own best is another recipe (DEFAULT_RECIPE_EXCEPTIONS), though the default has its entry
    assert RECIPES["her-fast"].has("position", "ddpg")
    assert recipe_conf_file("position", "ddpg")[0].name == SCRATCH
    assert recipe_conf_file("position", "ddpg", "her-fast")[0].name == "her-fast"  # still there when asked for


def smoke_overrides(hyper: dict) -> dict:
    """:data:`SMOKE` for an entry: DAgger cut to one iteration of one episode, and the networks left as they
    are where the entry starts from a shipped agent (its weights fix them)."""
    out = dict(SMOKE)
    if "demonstrations" in hyper:
        from tasks.catalogue.demo_spec import Demonstrations

        demos = Demonstrations.parse(hyper["demonstrations"])
        out["demonstrations"] = {"expert": demos.expert, "iterations": 1, "episodes": 1, "grad_steps": 5}
        out["n_timesteps"] = out["learning_starts"] = 5
    if "trained_agent" in hyper:
        del out["policy_kwargs"]
    return out


@pytest.mark.parametrize(("recipe", "algo", "gym_id"), ENTRIES)
def test_smoke_training_and_evaluation(recipe: str, algo: str, gym_id: str, tmp_path: Path) -> None:
    from tasks.training.agent import evaluate_agent
    from tasks.training.train import train

    spec = task_of_gym_id(gym_id)
    hyper = load_hyperparams(algo, gym_id, get_recipe(recipe).conf_file(algo))
    run = train(spec.name, algo, seed=0, log_dir=tmp_path, eval_freq=60, eval_episodes=1, progress_bar=False,
                rerun=False, checkpoint_freq=0, threads=1, hyper_overrides=smoke_overrides(hyper), recipe=recipe,
                env_overrides={"max_episode_steps": 20} if "hier" not in spec.name else None)
    args = (run / spec.gym_id.replace("/", "-") / "args.yml").read_text()
    assert f"recipe: {recipe}" in args
    summary = evaluate_agent(run, episodes=1, first_seed=2000)
    assert summary["episodes"] == 1


def test_rl_zoo_trains_a_task_with_a_recipe_file(tmp_path: Path) -> None:
    """``python -m rl_zoo3.train --env MagManTask/shaping-v0 --conf-file zoo_configs/recipes/residual/sac.yml``
    (the budget cut through the zoo's own --hyperparams / -n)."""
    pytest.importorskip("rl_zoo3")
    conf = RECIPES["residual"].conf_file("sac")
    cmd = [sys.executable, "-m", "rl_zoo3.train", "--algo", "sac", "--env", "MagManTask/shaping-v0",
           "--gym-packages", "tasks.catalogue.tasks", "tasks.policies.residual_policy", "--conf-file", str(conf),
           "-f", str(tmp_path), "--eval-freq", "-1", "-n", "40", "--hyperparams", "learning_starts:20",
           "batch_size:16", "policy_kwargs:dict(net_arch=[16, 16])"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"})
    assert done.returncode == 0, done.stderr[-2000:]
    assert next(tmp_path.glob("sac/MagManTask-shaping-v0_1/*.zip"))


#: old method-tasks whose DDPG entry started from a DDPG agent that was never shipped (the entries could not run;
#: they were dropped with the split)
NO_DDPG_AGENT = {"shaping-hier-ft", "mixing-hier-dagger-pairs"}


def test_old_method_tasks_are_their_tasks_with_a_recipe() -> None:
    """Each old method-task (tasks/catalogue/legacy.py) built exactly its task's env (the old catalogue's specs, kept in
    tests/data), and its recipe has the entry it had, for every algorithm it had one for."""
    import json

    from tasks.catalogue.legacy import LEGACY_TASKS
    from tasks.catalogue.tasks import get_task

    old = json.loads((ROOT / "tests" / "data" / "legacy_task_specs.json").read_text())
    assert set(old) == set(LEGACY_TASKS)
    for name, (task, recipe) in LEGACY_TASKS.items():
        spec = TASKS[task]
        assert get_task(name) is spec
        assert (old[name]["env_id"], old[name]["env_kwargs"], [list(w) for w in spec.wrappers], spec.metric) == (
            spec.env_id, spec.env_kwargs, old[name]["wrappers"], old[name]["metric"]), name
        algos = ("sac",) if name in NO_DDPG_AGENT else ("sac", "ddpg")
        assert all(get_recipe(recipe).has(task, algo) for algo in algos), name
        assert name not in TASKS and f"MagManTask/{name}-v0" not in read_zoo_file(ROOT / "zoo_configs" / "sac.yml")


def test_an_old_method_task_name_trains_its_task_with_its_recipe(tmp_path: Path,
                                                                capsys: pytest.CaptureFixture[str]) -> None:
    from tasks.training.train import train

    run = train("shaping-nodyn-set", "sac", seed=0, log_dir=tmp_path, steps=30, eval_freq=30, eval_episodes=1,
                progress_bar=False, rerun=False, checkpoint_freq=0, threads=1,
                hyper_overrides={**SMOKE, "n_timesteps": 30}, env_overrides={"max_episode_steps": 10})
    assert "shaping-nodyn-set is now TASK=shaping-nodyn RECIPE=set" in capsys.readouterr().out
    args = (run / "MagManTask-shaping-nodyn-v0" / "args.yml").read_text()
    assert "task: shaping-nodyn" in args and "recipe: set" in args
    with pytest.raises(UsageError, match="is task 'shaping-nodyn' with recipe 'set' now"):
        train("shaping-nodyn-set", "sac", log_dir=tmp_path, recipe="dagger")


def shipped_agents() -> list[Path]:
    return sorted(p.parent for p in (ROOT / "benchmarks" / "agents").glob("*/*/*/args.yml"))


@pytest.mark.parametrize("folder", shipped_agents(), ids=lambda p: "/".join(p.parts[-3:]))
def test_every_shipped_agent_loads_where_its_folder_says(folder: Path) -> None:
    """benchmarks/agents/<task>/<recipe>/<algo>/: the agent is that task, recipe and algorithm, and its model
    acts on its task's env (one step; the held-out scores are the benchmarks')."""
    from tasks.training.agent import Agent

    agent = Agent.open(folder)
    task, recipe, algo = folder.parts[-3:]
    assert (agent.task, agent.recipe, agent.algo) == (task, recipe, algo)
    assert recipe in RECIPES and task in TASKS
    env = agent.factory().make()
    obs, _ = env.reset(seed=2000)
    model = agent.load_model()
    action = model.predict(obs if agent.vecnormalize is None else obs, deterministic=True)[0]
    env.step(action)
    env.close()


@pytest.mark.parametrize("task", sorted(TASKS))
def test_every_task_trains_with_the_scratch_recipe(task: str, tmp_path: Path) -> None:
    """A smoke run of every task's scratch entry (the recipes' entries have theirs above): it trains, saves and
    its final model acts on the task's env."""
    from tasks.training.agent import evaluate_agent
    from tasks.training.train import train

    hier = "hier" in task
    run = train(task, "sac", seed=0, steps=12 if hier else 30, log_dir=tmp_path, eval_freq=1000, eval_episodes=1,
                progress_bar=False, rerun=False, checkpoint_freq=0, threads=1, recipe=SCRATCH,
                hyper_overrides={"learning_starts": 8, "batch_size": 8, "buffer_size": 200,
                                 "policy_kwargs": "dict(net_arch=[16, 16])"},
                env_overrides={"max_episode_steps": 100 if hier else 10})  # hierarchy: 10 decisions of 10 steps
    assert evaluate_agent(run, episodes=1, first_seed=2000)["episodes"] == 1


@pytest.mark.parametrize(("task", "recipe", "teacher"), [
    ("mixing-nodyn", "residual", "teacher arrangement "),  # the residual's teacher, then the classical
    ("shaping-nodyn", "dagger", "teacher planner "),  # DAgger's expert
    ("shaping", "residual", "teacher and classical gradient "),  # the teacher is the classical controller
    ("position", "scratch", "agent"),  # no teacher: the classical controller only
])
def test_the_final_line_names_the_teacher_beside_the_classical(task: str, recipe: str, teacher: str,
                                                               tmp_path: Path) -> None:
    from tasks.catalogue.recipes import entry_teacher
    from tasks.training.run_folder import RunFolder
    from tasks.training.train import final_scores, train

    hyper = load_hyperparams("sac", f"MagManTask/{task}-v0", get_recipe(recipe).conf_file("sac"))
    run = train(task, "sac", seed=0, log_dir=tmp_path, eval_freq=60, eval_episodes=1, progress_bar=False,
                rerun=False, checkpoint_freq=0, threads=1, hyper_overrides=smoke_overrides(hyper), recipe=recipe,
                env_overrides={"max_episode_steps": 20})
    line = final_scores(run, episodes=1, first_seed=2000)
    assert line.startswith("held-out score (1 episodes, seeds 2000-2000): agent ") and teacher in line
    assert "classical " in line and (entry_teacher(RunFolder.open(run).read_hyper()) is None) == (recipe == "scratch")
    assert line.count("teacher") == (0 if recipe == "scratch" else 1)
    # the position tasks' targets read the final distance too: the agent's and the classical controller's
    assert line.count("median final error ") == (2 if task == "position" else 0)
