"""Tables generated from the catalogues: ``python -m tasks.cli {tasks,recipes,readme}``.

``tasks``: every task of :data:`tasks.catalogue.tasks.TASKS` with a one-line description, its default recipe
(:mod:`tasks.catalogue.recipes`), the budget (the recipe's zoo ``n_timesteps``, env steps; plus DAgger where the entry
has ``demonstrations``), the wall time per run measured here (the learning benchmark's records,
``benchmarks/results/learning_runs/<task>/<recipe>/<algo>/seed_<k>.yml`` and the residual records) and the shipped
agents' scores (``benchmarks/agents/<task>/<recipe>/<algo>/score.yml``, seed 0, held-out episodes).
``recipes``: every recipe with its description and the tasks it has an entry for, per algorithm.
``readme [--write]``: the README's generated blocks, each between ``<!-- tables:<name> -->`` and
``<!-- /tables:<name> -->``; without ``--write`` it names the stale ones (exit status 1), with it rewrites them.

Everything here reads files (no torch, no env is built), so the tables print in about a second.
"""

from __future__ import annotations

import re
import statistics
import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from tasks.catalogue.configs import ALGOS, algo_name, parse_python_literal, read_zoo_file
from tasks.catalogue.legacy import LEGACY_TASKS, split_legacy
from tasks.catalogue.recipes import RECIPES, SCRATCH, Recipe, default_recipe, recipe_conf_file
from tasks.catalogue.tasks import TASKS, TaskSpec
from tasks.errors import Parser, UsageError
from tasks.paths import AGENTS_DIR, RESULTS_DIR, ROOT
from tasks.training.run_folder import atomic_write_text
from tasks.yaml_io import load_file

RUNS_DIR = RESULTS_DIR / "learning_runs"
REFERENCES = RESULTS_DIR / "learning_references.yml"
README = ROOT / "README.md"
MAKEFILE = ROOT / "Makefile"
#: the longest description the tables print unless asked for the whole one (characters)
SHORT_DESCRIPTION = 110


# --- plain tables ---------------------------------------------------------------------------------------
def markdown_table(headers: Sequence[str], rows: Iterable[Sequence[str]]) -> str:
    """A GitHub markdown table (``|`` inside a cell escaped); also readable as plain text."""
    def line(cells: Sequence[str]) -> str:
        return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"

    return "\n".join([line(headers), line(["---"] * len(headers)), *(line(r) for r in rows)])


def markdown_safe(text: str) -> str:
    """``text`` with ``<`` and ``>`` outside code spans written as entities, so that ``zoo_configs/<algo>.yml``
    is not read as an HTML tag by a markdown renderer."""
    parts = text.split("`")
    return "`".join(part if k % 2 else part.replace("<", "&lt;").replace(">", "&gt;")
                    for k, part in enumerate(parts))


def short_description(text: str, limit: int = SHORT_DESCRIPTION) -> str:
    """``text`` cut at a word to at most ``limit`` characters, ending ``...`` when cut."""
    text = " ".join(text.split())
    if len(text) <= limit:
        return text
    return text[:limit - 3].rsplit(" ", 1)[0].rstrip(",;:( ") + "..."


def fmt_steps(steps: float) -> str:
    """Env steps with thousands separators (``100,000``)."""
    return f"{int(steps):,}"


def fmt_wall(seconds: float | None) -> str:
    """A wall time (s) as minutes below 1.5 h, else hours; ``-`` when unknown."""
    if seconds is None:
        return "-"
    return f"{seconds / 60:.0f} min" if seconds < 5400 else f"{seconds / 3600:.1f} h"


# --- the data: zoo entries, records, shipped agents ----------------------------------------------------------
@cache
def _zoo_file(path: Path) -> dict[str, Any]:
    return read_zoo_file(path)


@cache
def _yaml_at(path: Path, mtime_ns: int, size: int) -> Any:
    return load_file(path)


def read_record(path: Path) -> Any:
    """The YAML file ``path`` (:func:`tasks.yaml_io.load_file`), parsed once per process while its size and
    modification time are unchanged (the records and references are read for many rows; the caller does not
    modify what it gets)."""
    st = path.stat()
    return _yaml_at(path, st.st_mtime_ns, st.st_size)


def zoo_entry(spec: TaskSpec, conf_file: Path) -> dict[str, Any]:
    """The task's entry in the zoo file ``conf_file``: its own id's, else its base env's (``{}`` if neither)."""
    data = _zoo_file(conf_file)
    return dict(data.get(spec.gym_id) or data.get(spec.env_id) or {})


@dataclass(frozen=True)
class Budget:
    """A run's budget: ``steps`` (the zoo's ``n_timesteps``, env steps) and, for DAgger entries, its
    ``iterations`` x ``episodes`` (expert-labelled episodes before the RL steps)."""

    steps: int
    iterations: int | None = None
    episodes: int | None = None
    #: the entry stops at its target (a StopAtTarget callback): ``steps`` is a cap
    stops: bool = False

    def text(self) -> str:
        """``100,000``, ``at most 30,000`` or ``1,000 + DAgger 12 x 20 episodes``."""
        if self.iterations is None:
            return f"at most {fmt_steps(self.steps)}" if self.stops else fmt_steps(self.steps)
        return f"{fmt_steps(self.steps)} + DAgger {self.iterations} x {self.episodes} episodes"


def budget(task: str, algo: str, recipe: str | None = None) -> tuple[Recipe, Budget | None]:
    """The recipe ``make train TASK=task ALGO=algo [RECIPE=recipe]`` trains and its budget (None when the
    entry has no ``n_timesteps``)."""
    from tasks.catalogue.demo_spec import Demonstrations

    chosen, conf_file = recipe_conf_file(task, algo, recipe)
    entry = zoo_entry(TASKS[task], conf_file)
    if "n_timesteps" not in entry:
        return chosen, None
    demos = entry.get("demonstrations")
    if demos is None:
        stops = any("tasks.training.callbacks.StopAtTarget" in c for c in (entry.get("callback") or [])
                    if isinstance(c, dict))
        return chosen, Budget(int(entry["n_timesteps"]), stops=stops)
    d = Demonstrations.parse(parse_python_literal(demos) if isinstance(demos, str) else demos)
    return chosen, Budget(int(entry["n_timesteps"]), d.iterations, d.episodes)


@dataclass(frozen=True)
class Wall:
    """The mean wall time per run (s) over the learning benchmark's recorded seeds, at ``steps`` env steps."""

    seconds: float
    steps: int
    seeds: int

    def text(self, budget_steps: int | None = None) -> str:
        """``48 min``; ``67 min at 100,000 steps`` when the record's steps are not ``budget_steps``."""
        at = "" if budget_steps in (None, self.steps) else f" at {fmt_steps(self.steps)} steps"
        return fmt_wall(self.seconds) + at


def run_records(task: str, recipe: str, algo: str, runs_dir: Path = RUNS_DIR,
                residual_dir: Path | None = None) -> list[dict[str, Any]]:
    """The recorded runs of ``task`` learned with ``recipe`` and ``algo``: the learning benchmark's
    (``<runs_dir>/<task>/<recipe>/<algo>/seed_<k>.yml``, or the layout before recipes,
    ``<runs_dir>/<task or old method-task>/<algo>/``, read through :mod:`tasks.catalogue.legacy`) and, for the residual
    recipe, ``benchmarks/results/residual_runs/<task>-<algo>-<seed>.yml``."""
    paths = sorted((runs_dir / task / recipe / algo).glob("seed_*.yml"))
    names = [task] + [old for old, new in LEGACY_TASKS.items() if new == (task, recipe)]
    paths += [p for name in names for p in sorted((runs_dir / name / algo).glob("seed_*.yml"))]
    if recipe == "residual":
        residual_dir = RESULTS_DIR / "residual_runs" if residual_dir is None else residual_dir
        paths += sorted(residual_dir.glob(f"{task}-{algo}-*.yml"))
    out = []
    for path in paths:
        record = read_record(path)
        if not isinstance(record, dict):
            continue
        name, own = split_legacy(str(record.get("task", task)), record.get("recipe"))
        if name == task and (own or SCRATCH) == recipe:
            out.append(record)
    return out


def recorded_wall(task: str, algo: str, recipe: str = SCRATCH, runs_dir: Path = RUNS_DIR) -> Wall | None:
    """The mean wall time per run of ``task`` with ``algo`` and ``recipe`` over its records
    (:func:`run_records`; records without a ``recipe`` key predate recipes: ``scratch``); None without one."""
    records = [r for r in run_records(task, recipe, algo, runs_dir) if isinstance(r.get("wall_s"), int | float)]
    if not records:
        return None
    steps = int(records[0].get("budget") or records[0].get("total") or records[0].get("steps") or 0)
    return Wall(statistics.fmean(float(r["wall_s"]) for r in records), steps, len(records))


def shipped_score(task: str, algo: str, recipe: str = SCRATCH, agents_dir: Path = AGENTS_DIR
                  ) -> dict[str, Any] | None:
    """The shipped agent's ``score.yml`` (``<agents_dir>/<task>/<recipe>/<algo>/``: seed 0, held-out
    episodes), or None when none is shipped."""
    path = agents_dir / task / recipe / algo / "score.yml"
    if not path.is_file():
        return None
    score = read_record(path)
    return score if isinstance(score, dict) else None


def teacher_score(score: dict[str, Any], references: Path = REFERENCES) -> dict[str, Any] | None:
    """The classical controller's score on the same setting and episodes as ``score``: its own ``teacher``
    entry where it has one (the residual recipe's agents), else the learning benchmark's
    ``learning_references.yml`` (keyed ``setting|task|params|episodes|first_seed``); None without either."""
    if isinstance(score.get("teacher"), dict):
        return score["teacher"]
    if not references.is_file():
        return None
    cache = read_record(references) or {}
    for key, value in cache.items():
        setting, *_, episodes, first_seed = str(key).split("|")
        if (setting == score.get("setting") and episodes == str(score.get("episodes"))
                and first_seed == str(score.get("first_seed"))):
            return value
    return None


def score_text(metric: str, score: dict[str, Any], short: bool = False) -> str:
    """A score (``score.yml`` or a reference) in the metric's terms: success and median final error (mm) for
    the position tasks, the median relative force error for the coil tasks, the normalised score for shaping
    and mixing, success and the median final ergodic metric for Brownian coverage. ``short``: numbers only."""
    success, median, normalised = (score.get(k) for k in ("success_rate", "final_loss_median", "normalised_score"))
    parts: list[str] = []
    if metric in ("density", "mixing") and normalised is not None:
        parts.append(f"{normalised:.3f}" if short else f"normalised {normalised:.3f}")
    elif metric in ("median_relative_force_error", "force_error") and median is not None:
        parts.append(f"{median:.2%}" if short else f"median relative force error {median:.2%}")
    else:
        if success is not None:
            parts.append(f"{success:.0%}" if short else f"{success:.0%} success")
        if median is not None and metric == "distance":
            parts.append(f"{median * 1e3:.2f} mm" if short else f"median error {median * 1e3:.2f} mm")
        elif median is not None and metric == "ergodic":
            parts.append(f"{median:.3f}" if short else f"median ergodic metric {median:.3f}")
    return ", ".join(parts) or "-"


# --- the tables ---------------------------------------------------------------------------------------------
def shipped_text(task: str, recipe: str, agents_dir: Path = AGENTS_DIR, defaults: bool = False) -> str:
    """``SAC 0.976; DDPG 0.977``: the shipped agents of ``task`` learned with ``recipe``, ``-`` without one;
    ``defaults``: each algorithm's with its own default recipe (``recipe`` the task's), named where it is another
    (``DDPG 100%, 2.67 mm (scratch)``)."""
    metric = TASKS[task].metric
    shipped = []
    for algo in ALGOS:
        own = default_recipe(task, algo) if defaults else recipe
        if (s := shipped_score(task, algo, own, agents_dir)) is not None:
            shipped.append(f"{algo_name(algo)} {score_text(metric, s, short=True)}"
                           + (f" ({own})" if own != recipe else ""))
    return "; ".join(shipped) or "-"


def task_row(name: str, full: bool = False, agents_dir: Path = AGENTS_DIR, runs_dir: Path = RUNS_DIR) -> list[str]:
    """One row of the tasks table: name, description, default recipe, its SAC budget, wall per run and shipped
    agents."""
    spec = TASKS[name]
    recipe, sac = budget(name, "sac")
    steps = sac.text() if sac is not None else "-"
    _, ddpg = budget(name, "ddpg")
    if ddpg is not None and ddpg != sac:
        steps += f" (DDPG {ddpg.text()})"
    wall = recorded_wall(name, "sac", recipe.name, runs_dir)
    return [f"`{name}`", spec.description if full else short_description(spec.description), recipe.name, steps,
            wall.text(sac.steps if sac else None) if wall else "-",
            shipped_text(name, recipe.name, agents_dir, defaults=True)]


TASK_HEADERS = ("task", "description", "default recipe", "budget (SAC env steps)", "wall per run here (SAC)",
                "shipped agent of the default recipe (seed 0; another recipe named where it is an algorithm's default)")


def tasks_table(full: bool = False) -> str:
    """Every catalogue task (see :func:`task_row`)."""
    return markdown_table(TASK_HEADERS, (task_row(name, full) for name in TASKS))


def tasks_brief() -> str:
    """The README's tasks table: name, default recipe and its shipped agents' scores (``make tasks`` prints
    descriptions, budgets and wall times)."""
    return markdown_table(("task", "default recipe", "shipped (seed 0, held out)"),
                          ([f"`{name}`", default_recipe(name), shipped_text(name, default_recipe(name), defaults=True)]
                           for name in TASKS))


def recipe_row(recipe: Recipe, agents_dir: Path = AGENTS_DIR, runs_dir: Path = RUNS_DIR) -> list[str]:
    """One row of the recipes table: name, description, the tasks it is the default of, the tasks it has (SAC /
    DDPG entries), its shipped agents and its recorded wall time per SAC run (range over tasks)."""
    defaults = [t for t in TASKS if default_recipe(t) == recipe.name]
    default_text = (f"{len(defaults)} tasks (every other)" if recipe.name == SCRATCH
                    else ", ".join(f"`{t}`" for t in defaults) or "-")
    has = {algo: [t for t in TASKS if recipe.has(t, algo)] for algo in ALGOS}
    if recipe.name == SCRATCH:
        tasks_text = f"every task ({len(has['sac'])} SAC, {len(has['ddpg'])} DDPG, {len(has['tqc'])} TQC, " \
                     f"{len(has['crossq'])} CrossQ)"
        shipped = sum(shipped_score(t, a, recipe.name, agents_dir) is not None for t in TASKS for a in ALGOS)
        shipped_cell = f"{shipped} agents (`make tasks`)"
    else:
        names = [t for t in TASKS if any(t in has[a] for a in ALGOS)]
        tasks_text = ", ".join(f"`{t}`" for t in names) or "-"
        shipped_cell = "; ".join(f"`{t}` {text}" for t in names if (text := shipped_text(t, recipe.name,
                                                                                          agents_dir)) != "-") or "-"
    walls = [w.seconds for t in has["sac"] if (w := recorded_wall(t, "sac", recipe.name, runs_dir)) is not None]
    wall_text = "-" if not walls else (fmt_wall(walls[0]) if len(walls) == 1 else
                                       f"{fmt_wall(min(walls))} - {fmt_wall(max(walls))}")
    return [f"`{recipe.name}`", recipe.description, default_text, tasks_text, shipped_cell, wall_text]


def recipes_table() -> str:
    """Every recipe of :data:`tasks.catalogue.recipes.RECIPES` (see :func:`recipe_row`)."""
    headers = ("recipe", "description", "default of", "tasks", "shipped agents (seed 0, held out)",
               "wall per SAC run here")
    return markdown_table(headers, (recipe_row(r) for r in RECIPES.values()))


def labelled_steps(task: str, recipe: str, algo: str, runs_dir: Path = RUNS_DIR) -> int:
    """The expert-labelled env steps (DAgger) of the shipped seed-0 run, from its learning record (0 without)."""
    seed0 = [r for r in run_records(task, recipe, algo, runs_dir) if r.get("seed") in (0, None)]
    return int(seed0[0].get("demo_steps") or 0) if seed0 else 0


def agent_rows(agents_dir: Path = AGENTS_DIR, references: Path = REFERENCES,
               runs_dir: Path = RUNS_DIR) -> list[list[str]]:
    """One row per shipped agent (catalogue order, then recipe and algorithm): folder, env steps (RL, and
    DAgger's labelled ones), its held-out score (with the env parameters or object count it was scored with
    when they are not the task's) and the classical teacher's on the same episodes."""
    rows = []
    for name, spec in TASKS.items():
        for recipe in RECIPES:
            for algo in ALGOS:
                score = shipped_score(name, algo, recipe, agents_dir)
                if score is None:
                    continue
                text = score_text(spec.metric, score)
                extra = [f"{k}={v}" for k, v in (score.get("params") or {}).items()]
                if score.get("n_objects"):
                    extra.append(f"{score['n_objects']} objects")
                if extra:
                    text += f" ({', '.join(extra)})"
                teacher = teacher_score(score, references)
                steps = fmt_steps(score.get("steps") or 0)
                labelled = labelled_steps(name, recipe, algo, runs_dir)
                if labelled:
                    steps += f" + {fmt_steps(labelled)} labelled (DAgger)"
                rows.append([f"`{name}/{recipe}/{algo}`", steps, text,
                             f"{teacher.get('policy', '?')}: {score_text(spec.metric, teacher)}" if teacher
                             else "-"])
    return rows


def agents_table() -> str:
    """The shipped agents (see :func:`agent_rows`; the env steps are in the learning table)."""
    return markdown_table(("agent (`benchmarks/agents/`)", "score (seed 0, seeds 1000-1019)",
                           "classical teacher (same episodes)"), ([r[0], r[2], r[3]] for r in agent_rows()))


def makefile_default(variable: str, fallback: str, makefile: Path = MAKEFILE) -> str:
    """The Makefile's default of ``variable`` (its ``VARIABLE ?= value`` line), else ``fallback``."""
    text = makefile.read_text() if makefile.is_file() else ""
    found = re.search(rf"^{re.escape(variable)}\s*\?=\s*(\S+)", text, re.M)
    return found.group(1) if found else fallback


def main_job_text() -> str:
    """One paragraph: what ``make train`` (the Makefile's default TASK and ALGO) trains and how long it takes
    here (the learning benchmark's recorded wall time per run, where it ran that budget)."""
    task = makefile_default("TASK", "position")
    algo = makefile_default("ALGO", "sac")
    recipe, steps = budget(task, algo)
    wall = recorded_wall(task, algo, recipe.name)
    if wall is not None and steps is not None and wall.steps == steps.steps:
        minutes = wall.seconds / 60
        took = (f"about {minutes:.0f} minutes" if minutes < 90 else f"about {minutes / 60:.1f} hours")
        took += (" on this 2-core machine (the learning benchmark's mean over "
                 f"{wall.seeds} seed{'s' * (wall.seeds > 1)}, one thread, a second run on the other core)")
    else:
        took = "not yet timed on this machine"
    budget_text = steps.text() if steps is not None else "the zoo's default number of"
    return (f"`make train` trains the default task, `{task}` ({short_description(TASKS[task].description)}), "
            f"with {algo_name(algo)} and the task's default recipe, `{recipe.name}` ({recipe.description}): "
            f"{budget_text} env steps, {took}.")


#: the README's generated blocks, by marker name
def recipes_brief() -> str:
    """The README's recipes table: name, its description cut to 70 characters, the tasks it is the default of
    (``make recipes`` prints the whole description, the tasks, shipped agents and wall times)."""
    rows = []
    for recipe in RECIPES.values():
        defaults = [t for t in TASKS if default_recipe(t) == recipe.name]
        default_text = ("every other task" if recipe.name == SCRATCH
                        else ", ".join(f"`{t}`" for t in defaults) or "-")
        rows.append([f"`{recipe.name}`", short_description(recipe.description, 70), default_text])
    return markdown_table(("recipe", "what", "default of"), rows)


def agents_brief(agents_dir: Path = AGENTS_DIR, references: Path = REFERENCES) -> str:
    """The README's shipped agents: one row per task and recipe, each algorithm's held-out score (numbers only)
    beside the classical teacher's on the same episodes (``make tasks`` and the docs have the rest)."""
    rows = []
    for name, spec in TASKS.items():
        for recipe in RECIPES:
            scores = {algo: s for algo in ALGOS if (s := shipped_score(name, algo, recipe, agents_dir)) is not None}
            if not scores:
                continue
            teacher = teacher_score(next(iter(scores.values())), references)
            shipped = [f"{algo_name(a)} {score_text(spec.metric, s, short=True)}" for a, s in scores.items()]
            rows.append([f"`{name}/{recipe}`", "; ".join(shipped),
                         f"{teacher.get('policy', '?')} {score_text(spec.metric, teacher, short=True)}" if teacher
                         else "-"])
    return markdown_table(("agent (`benchmarks/agents/<task>/<recipe>/<algo>`)", "seed 0, seeds 1000-1019",
                           "teacher, same episodes"), rows)


BLOCKS: dict[str, Callable[[], str]] = {"main": main_job_text, "tasks": tasks_brief, "recipes": recipes_brief,
                                        "agents": agents_brief}


# --- the README's blocks --------------------------------------------------------------------------------------
def _block(name: str) -> re.Pattern[str]:
    return re.compile(rf"(<!-- tables:{name} -->\n)(.*?)(<!-- /tables:{name} -->)", re.S)


def render_readme(text: str, blocks: dict[str, Callable[[], str]] | None = None) -> str:
    """``text`` with every generated block regenerated (:func:`markdown_safe`); a :class:`UsageError` naming a
    block whose markers are missing."""
    for name, make in (BLOCKS if blocks is None else blocks).items():
        pattern = _block(name)
        if not pattern.search(text):
            raise UsageError(f"README has no block <!-- tables:{name} --> ... <!-- /tables:{name} -->")
        body = markdown_safe(make().rstrip("\n")) + "\n"
        text = pattern.sub(lambda m, body=body: m.group(1) + body + m.group(3), text, count=1)
    return text


def stale_blocks(text: str, blocks: dict[str, Callable[[], str]] | None = None) -> list[str]:
    """The names of the generated blocks of ``text`` that are not what the catalogues give now."""
    blocks = BLOCKS if blocks is None else blocks
    fresh = render_readme(text, blocks)
    return [name for name in blocks if _block(name).search(text).group(2) != _block(name).search(fresh).group(2)]


def prose_words(text: str) -> int:
    """Words of prose in a markdown text: outside fenced code blocks, table rows and HTML comments."""
    text = re.sub(r"<!--.*?-->", "", re.sub(r"^```.*?^```[^\n]*$", "", text, flags=re.S | re.M), flags=re.S)
    return sum(len(line.split()) for line in text.splitlines() if not line.lstrip().startswith("|"))


# --- the commands ---------------------------------------------------------------------------------------------
def tasks_main(argv: list[str] | None = None) -> None:
    """``python -m tasks.cli tasks [--full]``: the tasks table (``--full``: whole descriptions)."""
    parser = Parser(prog="tasks", description="The task catalogue as a table.")
    parser.add_argument("--full", action="store_true", help="whole descriptions, not their first clause")
    args = parser.parse_args(argv)
    print(tasks_table(full=args.full))


def recipes_main(argv: list[str] | None = None) -> None:
    """``python -m tasks.cli recipes``: the recipes table."""
    Parser(prog="recipes", description="The recipes as a table.").parse_args(argv)
    print(recipes_table())


def readme_main(argv: list[str] | None = None) -> None:
    """``python -m tasks.cli readme [--write] [--path README.md]``: name the stale generated blocks (exit
    status 1 when there are any), or regenerate them with ``--write``."""
    parser = Parser(prog="readme", description="Check or regenerate the README's generated tables.")
    parser.add_argument("--write", action="store_true", help="rewrite the generated blocks in place")
    parser.add_argument("--path", type=Path, default=README)
    args = parser.parse_args(argv)
    if not args.path.is_file():
        raise UsageError(f"no README at {args.path}")
    text = args.path.read_text()
    stale = stale_blocks(text)
    if args.write:
        if stale:
            atomic_write_text(args.path, render_readme(text))
        print(f"{args.path}: regenerated {', '.join(stale)}" if stale else f"{args.path}: up to date")
        return
    if stale:
        print(f"{args.path}: stale generated block(s): {', '.join(stale)}; run python -m tasks.cli readme --write",
              file=sys.stderr)
        raise SystemExit(1)
    print(f"{args.path}: up to date ({prose_words(text)} words of prose)")
