"""Trained agents as folders, the RL Zoo's way: score one with the evaluation harness (``make evaluate``), record
one of its episodes in Rerun (``make view AGENT=...``), and ship a run's final model as one.

An agent folder (``benchmarks/agents/<task>/<recipe>/<algo>/``, :func:`agent_dir`) holds

    model.zip           the SB3 model (the run's final model, not its best one), its optimizers' moments
                        dropped to halve the size: for evaluation (continue training from the run folder)
    vecnormalize.pkl    its VecNormalize statistics, when it trained with them
    config.yml          the hyperparameters (``{<TaskId>: {...}}``, as in the run folder)
    args.yml            task, algo, seed, steps, env overrides (as in the run folder)
    score.yml           what the learning benchmark measured (optional)

A run folder (``logs/<algo>/<TaskId>_<n>``) is accepted wherever an agent folder is.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from tasks.catalogue.legacy import split_legacy
from tasks.errors import Parser, UsageError
from tasks.paths import AGENTS_DIR
from tasks.training.envs import EnvFactory, ModelPolicy, load_normalizer
from tasks.yaml_io import safe_load

AGENT_FILES = ("model.zip", "config.yml", "args.yml")
#: SB3 ``custom_objects`` for loading a model only to act: the replay buffer's class and arguments dropped (SB3
#: cannot build a ``HerReplayBuffer`` without the env; acting does not need a buffer)
FOR_PREDICTION = {"replay_buffer_class": None, "replay_buffer_kwargs": {}}
#: where the shipped agents live: ``<task>/<recipe>/<algo>/`` (:func:`agent_dir`)


def agent_dir(task: str, recipe: str, algo: str, root: Path = AGENTS_DIR) -> Path:
    """The folder of the shipped agent of ``task`` learned with ``recipe`` and ``algo`` (seed 0)."""
    return Path(root) / task / recipe / algo
DEFAULT_FIRST_SEED = 1000  # the held-out seeds (tasks.training.train.HELD_OUT_SEEDS): no training env saw them
DEFAULT_EPISODES = 20


@dataclass
class Agent:
    """A trained agent: where its model and statistics are, and how its env was built."""

    path: Path
    task: str
    algo: str
    model_path: Path
    vecnormalize: Path | None
    hyper: dict[str, Any] = field(default_factory=dict)
    env_overrides: dict[str, Any] = field(default_factory=dict)
    args: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        # a folder of an old method-task (tasks.catalogue.legacy) is its task of today, with its recipe
        self.task, recipe = split_legacy(self.task, self.args.get("recipe"))
        self.args = {**self.args, "task": self.task, "recipe": recipe or self.args.get("recipe") or "scratch"}

    @property
    def recipe(self) -> str:
        """The recipe the agent was trained with (``scratch`` for runs older than recipes)."""
        return str(self.args["recipe"])

    @classmethod
    def open(cls, path: str | Path) -> Agent:
        """An agent folder or a run folder; a :class:`UsageError` naming what is missing."""
        path = Path(path)
        if not path.is_dir():
            raise UsageError(f"no agent folder {str(path)!r} (an agent folder such as "
                             "benchmarks/agents/position/scratch/sac, or a run folder under logs/)")
        if (path / "model.zip").exists() or (path / "args.yml").exists():
            missing = [name for name in AGENT_FILES if not (path / name).exists()]
            if missing:
                raise UsageError(f"{path} is not a complete agent folder: {', '.join(missing)} missing")
            args = _read_yaml(path / "args.yml")
            config = _read_yaml(path / "config.yml")
            if not isinstance(args, dict) or not {"task", "algo"} <= set(args):
                raise UsageError(f"{path / 'args.yml'} is corrupt (no task and algo in it)")
            if not isinstance(config, dict) or len(config) != 1:
                raise UsageError(f"{path / 'config.yml'} is corrupt (one env id with its hyperparameters expected)")
            stats = path / "vecnormalize.pkl"
            return cls(path, args["task"], args["algo"], path / "model.zip", stats if stats.exists() else None,
                       dict(next(iter(config.values()))), dict(args.get("env_overrides") or {}), args)
        from tasks.training.run_folder import RunFolder

        try:
            run = RunFolder.open(path)
        except UsageError:
            raise UsageError(f"{path} is neither an agent folder (model.zip, config.yml, args.yml) nor a run "
                             "folder") from None
        args = run.read_args()
        if not run.model.exists():
            raise UsageError(f"{path} has no final model yet ({run.model.name} missing)")
        return cls(run.path, args["task"], args["algo"], run.model,
                   run.vecnormalize if run.vecnormalize.exists() else None, run.read_hyper(),
                   dict(args.get("env_overrides") or {}), args)

    def factory(self, task: str | None = None, params: dict[str, Any] | None = None) -> EnvFactory:
        """The env factory the agent trained with (``task`` another catalogue task, ``params`` env
        parameters on top); a :class:`UsageError` for an unknown task or parameter or a bad value."""
        from tasks.catalogue.tasks import get_task

        task = task or self.task
        try:
            get_task(task)
        except ValueError as exc:
            raise UsageError(str(exc)) from None
        factory = EnvFactory(task, self.hyper, {**self.env_overrides, **(params or {})})
        try:
            factory.make().close()
        except (ValueError, TypeError) as exc:
            raise UsageError(f"PARAMS: {' '.join(str(exc).split())}") from None
        return factory

    def load_model(self) -> Any:
        from tasks.catalogue.configs import algo_class, algo_name

        try:  # a HER model (recipe her) loads without its env only with its replay buffer class left out
            return algo_class(self.algo).load(self.model_path, device="cpu", custom_objects=FOR_PREDICTION)
        except Exception as exc:
            raise UsageError(f"{self.model_path} does not load as a {algo_name(self.algo)} model "
                             f"({' '.join(str(exc).split())})") from None

    def policy(self, model: Any = None) -> ModelPolicy:
        """The deterministic policy on raw observations (normalised with the agent's statistics)."""
        model = model if model is not None else self.load_model()
        return ModelPolicy(model, load_normalizer(self.vecnormalize) if self.vecnormalize else None)


def _read_yaml(path: Path) -> Any:
    try:
        return safe_load(path.read_text())
    except yaml.YAMLError:
        raise UsageError(f"{path} is corrupt (not YAML)") from None


def parse_params(items: list[str] | None) -> dict[str, Any]:
    """``key=value`` env parameters (``PARAMS=`` / ``--param``), each value read as YAML with YAML 1.2's numbers
    (:func:`tasks.yaml_io.safe_load`: ``7e-4`` is the float 0.0007, not the string "7e-4")."""
    out: dict[str, Any] = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise UsageError(f"PARAMS takes key=value pairs, e.g. position_error_std=0.0007 delay=2 (got {item!r})")
        try:
            out[key.strip()] = safe_load(value)
        except yaml.YAMLError:
            raise UsageError(f"PARAMS {key}: cannot read {value!r} (YAML)") from None
    return out


def evaluate_agent(agent: Agent | str | Path, task: str | None = None, episodes: int = DEFAULT_EPISODES,
                   first_seed: int = DEFAULT_FIRST_SEED, params: dict[str, Any] | None = None,
                   n_objects: int | None = None) -> dict[str, Any]:
    """The harness's summary (success rate, final loss, normalised score, ...) of ``agent`` on ``task``
    (default its own) over the seeds ``first_seed ..``, with env ``params`` on top of the agent's.

    ``n_objects``: every episode with exactly that many objects present, on the env's full observation
    (:class:`~magman_env.wrappers.VariableObjects` with ``min_objects = max_objects = n_objects``); shaping's
    normalised score is then against the optimum of ``n_objects`` balls. An object-set policy
    (:mod:`tasks.policies.set_policy`) also runs on an env of another size (``PARAMS="n_objects=20"``): its weights do
    not depend on the count."""
    from magman_env.layout import observation_layout
    from magman_env.wrappers import VariableObjects
    from tasks.evaluation.evaluate import evaluate

    if isinstance(episodes, bool) or not isinstance(episodes, int) or episodes < 1:
        raise UsageError(f"EPISODES must be an integer >= 1 (got {episodes!r})")
    if isinstance(first_seed, bool) or not isinstance(first_seed, int) or first_seed < 0:
        raise UsageError(f"FIRST_SEED must be an integer >= 0 (got {first_seed!r})")
    agent = agent if isinstance(agent, Agent) else Agent.open(agent)
    factory = agent.factory(task, params)
    model = agent.load_model()
    probe = factory.make()
    space = probe.observation_space
    total = int(probe.unwrapped.n_total)
    if getattr(model.observation_space, "shape", None) != getattr(space, "shape", None):
        from tasks.policies.set_policy import adapt_model, is_set_policy

        if not is_set_policy(model.policy):
            probe.close()
            raise UsageError(f"{agent.path} was trained on {agent.task} with observations of shape "
                             f"{model.observation_space.shape}; {factory.task} with these PARAMS gives "
                             f"{space.shape}")
        adapt_model(model, space, probe.action_space, observation_layout(probe))
    probe.close()
    make_env = factory.make
    if n_objects is not None:
        if isinstance(n_objects, bool) or not isinstance(n_objects, int) or not 1 <= n_objects <= total:
            raise UsageError(f"N_OBJECTS {n_objects!r}: this env has {total} objects; give counts from 1 to {total}")

        def make_env() -> Any:
            return VariableObjects(factory.make(), n_objects, n_objects)

    summary = evaluate(factory.task, model=model, seeds=range(first_seed, first_seed + episodes),
                       policy=agent.policy(model), make_env=make_env)
    if n_objects is not None:
        summary = {"n_objects": n_objects, **summary}
        if n_objects != total and "normalised_score" in summary:
            _rescore(summary, factory, n_objects)
    return summary


def evaluate_run(run: str | Path, seeds: range = range(5), params: dict[str, Any] | None = None) -> dict[str, Any]:
    """The harness's figures for a training run's (or agent folder's) final model, on the env it trained on
    (the same factory: wrappers, frame stacking) with its VecNormalize statistics; ``params``: env parameters
    on top (e.g. ``{"position_error_std": 0.0007}``)."""
    from tasks.evaluation.evaluate import evaluate

    agent = Agent.open(run.path if hasattr(run, "path") else run)
    factory = agent.factory(None, params)
    model = agent.load_model()
    return evaluate(agent.task, model=model, seeds=seeds, policy=agent.policy(model), make_env=factory.make)


def _rescore(summary: dict[str, Any], factory: EnvFactory, n: int) -> None:
    """The normalised score of ``summary`` (episodes of ``n`` present objects) against the optimum of ``n``
    balls (mixing: of the env's :meth:`~magman_env.envs.mixing.MixingEnv.subset_counts` red and blue)."""
    import json

    import numpy as np

    from tasks.evaluation.evaluate import episode_scores, optimal_loss

    probe = factory.make()
    base = probe.unwrapped
    probe.close()
    from tasks.catalogue.tasks import get_task

    n_red, n_blue = base.subset_counts(n) if hasattr(base, "subset_counts") else (n, 0)
    l_opt = optimal_loss(get_task(factory.task).env_id, n_red, n_blue,
                         json.dumps(base.config.get("target", "uniform")), base.width, base.height,
                         float(base.world.radius.max()))
    summary["l_opt"] = l_opt
    summary["normalised_score"] = float(np.mean(episode_scores(summary)))


def parse_counts(text: str | None) -> list[int] | None:
    """``--n-objects 5,10,15`` (or ``N_OBJECTS=``) as a list of counts; a :class:`UsageError` otherwise."""
    if text is None or not str(text).strip():
        return None
    try:
        counts = [int(v) for v in str(text).replace(" ", ",").split(",") if v]
    except ValueError:
        raise UsageError(f"--n-objects takes counts such as 5,10,15 (got {text!r})") from None
    if not counts or min(counts) < 1:
        raise UsageError(f"--n-objects takes counts >= 1 such as 5,10,15 (got {text!r})")
    return counts


def count_line(summary: dict[str, Any]) -> str:
    """One line of a per-count evaluation: ``n_objects=5  success_rate=0.95  normalised_score=0.83  ...``."""
    keys = ("success_rate", "normalised_score", "final_loss", "final_loss_median", "time_to_success_s")
    parts = [f"n_objects={summary['n_objects']:<3d}", f"episodes={summary['episodes']}"]
    for key in keys:
        value = summary.get(key, "-")
        parts.append(f"{key}={value:.4g}" if isinstance(value, float) else f"{key}={'-' if value is None else value}")
    return "  ".join(parts)


def print_summary(summary: dict[str, Any]) -> None:
    """The summary as ``make baseline`` prints it (``success_rate:``, ``final_loss:``, ``normalised_score:``,
    ...; ``-`` where a task has no normalised score)."""
    summary = {k: v for k, v in summary.items() if k != "episodes_detail"}
    summary.setdefault("normalised_score", "-")
    for key, value in summary.items():
        print(f"{key:>20}: {value}")


def ship(run: Any, dest: str | Path, score: dict[str, Any] | None = None) -> Path:
    """Copy a run folder's final model, VecNormalize statistics and config into agent folder ``dest``
    (replacing what was there, through a temporary folder renamed when complete)."""
    from tasks.training.run_folder import RunFolder

    run = run if isinstance(run, RunFolder) else RunFolder.open(run)
    dest = Path(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    tmp = dest.with_name(f".{dest.name}.tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    _save_small(run.read_args()["algo"], run.model, tmp / "model.zip")
    if run.vecnormalize.exists():
        shutil.copyfile(run.vecnormalize, tmp / "vecnormalize.pkl")
    shutil.copyfile(run.config_file, tmp / "config.yml")
    shutil.copyfile(run.args_file, tmp / "args.yml")
    if score is not None:
        (tmp / "score.yml").write_text(yaml.safe_dump(score, sort_keys=False))
    old = dest.with_name(f".{dest.name}.old")
    shutil.rmtree(old, ignore_errors=True)
    if dest.exists():
        dest.rename(old)
    tmp.rename(dest)
    shutil.rmtree(old, ignore_errors=True)
    return dest


def _save_small(algo: str, src: Path, dst: Path) -> None:
    """``src``'s model saved to ``dst`` without its optimizers' state (Adam's moments: half the file) and (as
    :data:`FOR_PREDICTION` loads it) without its replay buffer's class (SB3 builds a ``HerReplayBuffer`` only with
    the env); it still loads with ``<Algo>.load`` and predicts exactly as before."""
    import functools

    from tasks.catalogue.configs import algo_class

    model = algo_class(algo).load(src, device="cpu", custom_objects=FOR_PREDICTION)
    names, _ = model._get_torch_save_params()
    for name in names:
        if name != "policy":
            optimizer = functools.reduce(getattr, name.split("."), model)
            if hasattr(optimizer, "state"):
                optimizer.state.clear()
    model.save(dst)


def main(argv: list[str] | None = None) -> None:
    """``python -m tasks.cli evaluate --agent FOLDER [--task T] [--episodes 20] [--first-seed 1000]
    [--param key=value ...] [--n-objects 5,10,15]``."""
    parser = Parser(prog="evaluate", description="Score a trained agent (agent or run folder) with the harness.")
    parser.add_argument("--agent", required=True,
                        help="an agent folder (benchmarks/agents/<task>/<recipe>/<algo>) or run")
    parser.add_argument("--task", default=None, help="the task to score on (default the agent's own)")
    parser.add_argument("--episodes", type=int, default=DEFAULT_EPISODES)
    parser.add_argument("--first-seed", type=int, default=DEFAULT_FIRST_SEED,
                        help="episode seeds first_seed .. first_seed + episodes - 1 (default the held-out 1000..)")
    parser.add_argument("--param", nargs="*", action="extend", default=[], metavar="KEY=VALUE",
                        help="env parameters, e.g. position_error_std=0.0007 delay=2 objects=[ball20]")
    parser.add_argument("--n-objects", default=None, metavar="N,N,...",
                        help="evaluate at each of these object counts (episodes with exactly N present objects on "
                             "the env's full observation); one line per count")
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error(f"--episodes (EPISODES=) must be an integer >= 1 (got {args.episodes})")
    if args.first_seed < 0:
        parser.error(f"--first-seed (FIRST_SEED=) must be an integer >= 0 (got {args.first_seed})")
    counts = parse_counts(args.n_objects)
    params = parse_params(args.param)
    if counts is None:
        print_summary(evaluate_agent(args.agent, args.task, args.episodes, args.first_seed, params))
        return
    agent = Agent.open(args.agent)
    for n in counts:
        print(count_line(evaluate_agent(agent, args.task, args.episodes, args.first_seed, params, n)), flush=True)
