"""The learning benchmark's report: one screen of summary, ``<results>/learning.md`` (rows tasks, columns recipes;
each cell the interquartile mean over seeds of each algorithm with its 95 % stratified bootstrap interval,
:func:`tasks.evaluation.aggregate.iqm_interval`, and whether the target is met), then one page per task,
``<results>/learning/<task>.md``: every row of that task per algorithm (each seed's value, wall times, the classical
reference, the verdict) and its curves, ``learning/<task>.png``.

Each seed comes from its run folder where there is one (recorded on the way) or from its record. Only runs trained
to the budget count; others are listed as not counted, a corrupt record as such (one line on stderr naming it).
"""

from __future__ import annotations

import sys
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tasks.learning.matrix import Cell, Row
from tasks.learning.records import (
    RecordError,
    budget_of,
    curve_of,
    read_record,
    record_path,
    residual_path,
    score_time_to_target,
)
from tasks.learning.references import reference
from tasks.learning.runner import (
    EPISODES,
    ERROR_TIMED,
    FIRST_SEED,
    budget_of_cell,
    cell_record,
    checkpoint_steps,
    demonstration_steps,
    policy_label,
    read_cache,
    record_run,
    run_budget,
    score_run,
    status_of,
)

PAGES = "learning"  # <results>/learning/<task>.md and .png


def fmt_value(row: Row, value: float) -> str:
    if row.kind == "success":
        return f"{value:.0%}"
    if row.kind == "force":
        return f"{value:.2%}"
    return f"{value:.3f}"


def fmt_wall(seconds: float | None) -> str:
    if seconds is None:
        return "-"
    return f"{seconds / 60:.1f} min" if seconds < 3600 else f"{seconds / 3600:.2f} h"


def value_of(row: Row, score: dict[str, Any]) -> float:
    """The figure the target is about: success rate, median relative force error or normalised score."""
    if row.kind == "force":
        return float(score["final_loss_median"])
    if row.kind == "score":
        return float(score["normalised_score"])
    return float(score["success_rate"])


def meets(row: Row, value: float, median_error: float) -> bool:
    """Whether a result (one seed's, or the mean over seeds) meets the row's target: a force error at most the
    threshold, a success rate or score at least it, and the median final error (m) at most its bound."""
    met = value <= row.threshold if row.kind == "force" else value >= row.threshold - 1e-9
    return met and (row.max_median_error is None or np.isnan(median_error) or median_error <= row.max_median_error)


def verdict(row: Row, seeds: list[int], values: list[float], errors: list[float], n_seeds: int) -> str:
    """The "met" cell for the seeds done (``values`` and median final ``errors`` in m, in seed order): met or
    missed on the mean (on the worst seed where the row asks every seed), "so far" while seeds are missing, and
    the seeds that miss when the others meet (a mean that hides a seed's miss says so)."""
    known = [e for e in errors if not np.isnan(e)]
    worst = (max(values) if row.kind == "force" else min(values)) if row.every_seed else float(np.mean(values))
    met = meets(row, worst, float(np.mean(known)) if known else float("nan"))
    text = "met" if met else "missed"
    if len(seeds) < n_seeds:
        text += f" so far ({len(seeds)} of {n_seeds} seeds)"
    missed = [s for s, v, e in zip(seeds, values, errors, strict=True) if not meets(row, v, e)]
    if missed and len(missed) < len(seeds):
        text += f"; seed{'s' if len(missed) > 1 else ''} {', '.join(map(str, missed))} missed"
    return text


def mean_error_text(seeds: list[int], errors: list[float]) -> str:
    """The mean median final error (mm) of the seeds that have one (a record imported from a table may not),
    naming those seeds when some lack it."""
    known = [s for s, e in zip(seeds, errors, strict=True) if not np.isnan(e)]
    if not known:
        return "not kept"
    text = f"{np.nanmean(errors) * 1e3:.2f} mm"
    if len(known) < len(seeds):
        text += f" (seed{'s' if len(known) > 1 else ''} {', '.join(map(str, known))}; the others' not kept)"
    return text


@dataclass
class Result:
    """What the seeds of one (row, algorithm) gave."""

    row: Row
    algo: str
    n_seeds: int
    budget: int
    values: list[float] = field(default_factory=list)
    errors: list[float] = field(default_factory=list)
    seeds: list[int] = field(default_factory=list)
    walls: list[float | None] = field(default_factory=list)
    to_target: list[float | None] = field(default_factory=list)
    #: median-error targets, records from before the final errors were kept: their time to the success rate alone
    to_success: list[float] = field(default_factory=list)
    states: list[str] = field(default_factory=list)
    curves: list[Any] = field(default_factory=list)
    policy: str = ""
    demo_steps: int = 0

    def verdict(self) -> str:
        return verdict(self.row, self.seeds, self.values, self.errors, self.n_seeds) if self.values else "-"

    def met(self) -> bool:
        return self.verdict().startswith("met") and "so far" not in self.verdict()


def collect(row: Row, algo: str, n_seeds: int, budget: int | None, log_dir: Path, results: Path, episodes: int,
            first_seed: int, score_missing: bool, running: set[str] | None = None) -> Result:
    """Every seed of (row, algo): from its run folder (scored and recorded when that is missing) or its record."""
    from tasks.evaluation.report import monitor_curve
    from tasks.policies.demonstrations import iterations_done

    cell0 = Cell(row.task, row.recipe, algo, 0)
    total = int(budget) if budget is not None else (0 if row.records == "residual" else budget_of_cell(cell0))
    out = Result(row, algo, n_seeds, total)
    label_run, label_record = None, None
    for seed in range(n_seeds):
        cell = Cell(row.task, row.recipe, algo, seed)
        where = record_path(results, row.task, row.recipe, algo, seed) if row.records == "learning" \
            else residual_path(results, row.task, algo, seed, row.recipe)
        try:
            state, run = status_of(log_dir, cell, total, results, running, row)
        except RecordError as exc:
            print(f"warning: {exc}", file=sys.stderr, flush=True)
            out.states.append(f"seed {seed} corrupt record ({where})")
            continue
        if state == "off budget":
            out.states.append(f"seed {seed} trained to {run_budget(run, total):,} steps, not the budget of "
                              f"{total:,}: not counted")
            continue
        if state == "recorded off budget":
            other = budget_of(read_record(results, row.task, row.recipe, algo, seed) or {"total": 0})
            out.states.append(f"seed {seed} recorded at {other:,} steps, not the budget of {total:,}: not counted")
            continue
        label_run = label_run or run
        record = cell_record(results, cell, row) if state == "recorded" else None
        curve = None
        if run is not None and run.monitor.exists():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # a monitor file without a finished episode yet
                curve = monitor_curve(run.path)
        elif record is not None:
            curve = curve_of(record)
        if curve is not None:
            out.curves.append(curve)
        if state == "complete":
            score = read_cache(run.score_file).get(row.name)
            if score is None or score.get("steps") != checkpoint_steps(run) or score.get("episodes") != episodes:
                if not score_missing:
                    out.states.append(f"seed {seed} not scored")
                    continue
                score = score_run(run, row, episodes, first_seed)
            try:
                record = read_record(results, row.task, row.recipe, algo, seed)  # rewritten only when it lacks it
            except RecordError:  # the complete run folder writes it again
                record = None
            kept = (record or {}).get("scores", {}).get(row.name) or {}
            if any(kept.get(k) != score[k] for k in ("steps", "episodes", "first_seed")):
                record = record_run(run, cell, {row.name: score}, [row], results)
        elif state == "recorded":
            kept = record.get("scores", {}).get(row.name)
            if kept is None or (kept.get("episodes"), kept.get("first_seed")) != (episodes, first_seed):
                out.states.append(f"seed {seed} recorded without this row's scores on these episodes "
                                  "(its run folder is gone)")
                continue
        else:
            done = checkpoint_steps(run)
            dagger = iterations_done(run.path) if run is not None and not done else 0
            out.states.append(f"seed {seed} {state}" + (f" ({done:,} steps)" if done else "")
                              + (f" (DAgger iteration {dagger} done)" if dagger else ""))
            continue
        label_record = label_record or record
        score = record["scores"][row.name]
        out.values.append(value_of(row, score))
        error = score.get("final_loss_median")
        out.errors.append(float("nan") if error is None else float(error))
        out.seeds.append(seed)
        out.walls.append(record.get("wall_s"))
        to_target = score.get("to_target_s")
        if row.max_median_error is not None and not score.get(ERROR_TIMED):  # timed by the success rate alone
            if to_target is not None:
                out.to_success.append(to_target)
            to_target = None
        if to_target is None and row.kind == "score":  # a residual record: timed from its score curve
            to_target = score_time_to_target(record, row.threshold)
        out.to_target.append(to_target)
        if not total:
            out.budget = int(record["budget"])
    out.demo_steps = int(label_record.get("demo_steps", 0)) if label_record else demonstration_steps(label_run)
    if label_record:
        out.policy = str(label_record["policy"])
    elif row.records == "residual":
        out.policy = "residual"
    else:
        out.policy = policy_label(cell0, label_run)
    return out


def reference_text(row: Row, ref: dict[str, Any] | None) -> str:
    if ref is None:
        return "-"
    value = ref["final_loss_median"] if row.kind == "force" else (
        ref["normalised_score"] if row.kind == "score" else ref["success_rate"])
    if value is None:
        return f"{ref['policy']}: -"
    return f"{ref['policy']}: {fmt_value(row, value)}" + (
        f", median error {ref['final_loss_median'] * 1e3:.1f} mm" if row.max_median_error else "")


PAGE_HEADER = ("| row | recipe | algorithm | policy | env steps | wall to target | wall total | result | "
               "classical reference | seed (thesis) | target | met | runs |")


def page_line(res: Result, ref_text: str) -> str:
    """One (row, algorithm) line of a task's page (the columns of the learning table before issue 28, with the
    recipe for the task)."""
    from tasks.catalogue.configs import algo_name

    row = res.row
    done_n = len(res.values)
    if res.values:
        per_seed = ", ".join(fmt_value(row, v) for v in res.values)
        result = (f"{fmt_value(row, float(np.mean(res.values)))} ({fmt_value(row, min(res.values))} - "
                  f"{fmt_value(row, max(res.values))}; {per_seed})")
        if row.max_median_error is not None:
            result += f"; median error {mean_error_text(res.seeds, res.errors)}"
        reached = [t for t in res.to_target if t is not None]
        target_wall = (f"{fmt_wall(float(np.mean(reached)))} ({len(reached)}/{done_n})" if reached else
                       f"{fmt_wall(float(np.mean(res.to_success)))} ({len(res.to_success)}/{done_n}) to the "
                       "success rate; the final error not timed" if res.to_success else
                       "-" if row.kind == "score" else "not reached")  # score: no curve, or never reached
        timed = [w for w in res.walls if w is not None]
        wall = f"{fmt_wall(float(np.mean(timed)))} per run" if timed else "-"
    else:
        result, target_wall, wall = "-", "-", "-"
    runs_text = f"{done_n}/{res.n_seeds} done" + (f"; {'; '.join(res.states)}" if res.states else "")
    steps_text = f"{res.budget:,}"
    if res.demo_steps:
        steps_text = f"{res.demo_steps:,} labelled + {steps_text} RL"
    return (f"| {row.label} | {row.recipe} | {algo_name(res.algo)} | {res.policy} | {steps_text} | {target_wall} | "
            f"{wall} | {result} | {ref_text} | {row.thesis} | {row.target_text()} | {res.verdict()} | {runs_text} |")


def short_target(row: Row) -> str:
    """The target in few words: ``>= 0.97 every seed``, ``>= 95%, <= 2 mm``, ``force error <= 10%``."""
    return (row.target_text().replace("normalised score ", "").replace("success ", "")
            .replace("median relative force error", "force error").replace(" over every seed", " every seed")
            .replace("median final error ", ""))


def summary_cell(res: Result, task_target: str) -> str:
    """``SAC 0.912 [0.904, 0.925] met``: the IQM over the seeds done and its 95 % bootstrap interval (rliable),
    whether the target is met (``k/n seeds`` while seeds are missing), the row's target where it is not the
    task's."""
    from tasks.catalogue.configs import algo_name
    from tasks.evaluation.aggregate import iqm_interval

    point, low, high = iqm_interval(res.values)
    fmt = lambda v: fmt_value(res.row, v)  # noqa: E731
    text = f"{algo_name(res.algo)} {fmt(point)} [{fmt(low)}, {fmt(high)}] {res.verdict().split()[0].rstrip(';')}"
    if len(res.values) < res.n_seeds:
        text += f" ({len(res.values)}/{res.n_seeds} seeds)"
    return text + (f" (target {short_target(res.row)})" if res.row.target_text() != task_target else "")


def summary_cells(results: list[Result], task_target: str) -> str:
    """The algorithms of one (task, recipe) that have a seed done, one a line; ``not run`` when none has."""
    done = [r for r in results if r.values]
    return "<br>".join(summary_cell(r, task_target) for r in done) if done else "not run"


def stricter_target(row: Row, task_row: Row) -> bool:
    """Whether ``row``'s target is of ``task_row``'s kind (success rate or score, where higher is stricter) with a
    higher threshold and no other condition, so a result meeting it meets the task's too."""
    return (row.kind == task_row.kind and row.kind in ("success", "score") and row.threshold > task_row.threshold
            and row.max_median_error is None and task_row.max_median_error is None)


def fastest_cell(results: list[Result], stricter: list[Result]) -> str:
    """:func:`fastest_text` of the results with the task's own target; where none of them is timed, that of the
    first target (in row order) among the stricter ones of the same kind whose results are timed, said as timed to
    it (an upper bound on the time to the task's): ``CrossQ residual 1.8 min, 3/3 seeds (to normalised score >=
    0.97 over every seed, stricter than the task's)``."""
    own = fastest_text(results)
    if own not in ("not timed (no score curve)", "none"):
        return own
    by_target: dict[str, list[Result]] = {}
    for r in stricter:
        by_target.setdefault(r.row.target_text(), []).append(r)
    for target, group in by_target.items():
        other = fastest_text(group)
        if other not in ("not run", "none") and not other.startswith("not timed"):
            return f"{other} (to {target}, stricter than the task's)"
    return own


def fastest_text(results: list[Result]) -> str:
    """The learning table's "fastest to target" cell (issue 31): of the (recipe, algorithm) results of one task
    that meet their target with every seed done reaching it in the periodic evaluations, the one with the least
    mean wall time to it, ``DDPG scratch 4.5 min (3/3 seeds)``. Score targets are timed where the periodic
    evaluations kept the normalised score (the callback's scored episodes); ``not timed (no score curve)`` when
    no result of the task has one for every seed. ``not timed`` too for targets on the median final error where no
    result's periodic evaluations kept the episodes' final errors (runs before they did), ``not run``
    when no result has a seed done, ``none`` when no result qualifies. A recipe that imitates
    first (DAgger) is timed by its whole run: its curve starts after the imitation phase."""
    from tasks.catalogue.configs import algo_name

    if not any(r.values for r in results):
        return "not run"
    if all(r.row.kind == "score" for r in results) and not any(
            r.to_target and all(t is not None for t in r.to_target) for r in results):
        return "not timed (no score curve)"
    if all(r.row.max_median_error is not None for r in results) and not any(
            r.to_target and any(t is not None for t in r.to_target) for r in results):  # no curve kept final errors
        return "not timed (median error target)"
    def wall(r: Result) -> float | None:
        if r.demo_steps:  # the curve starts after the imitation phase: the whole run's time is the honest figure
            return float(np.mean(r.walls)) if r.walls and all(w is not None for w in r.walls) else None
        return float(np.mean(r.to_target)) if r.to_target and all(t is not None for t in r.to_target) else None

    ranked = sorted(((w, r) for r in results if r.values and r.met() and (w := wall(r)) is not None),
                    key=lambda item: item[0])
    timed: list[tuple[float, Result]] = []  # rows of one target (1 to 5 balls): each pair once, at its fastest
    for w, r in ranked:
        if all((r.algo, r.row.recipe) != (o.algo, o.row.recipe) for _, o in timed):
            timed.append((w, r))
    if not timed:
        return "none"

    def label(w: float, r: Result) -> str:
        return f"{algo_name(r.algo)} {r.row.recipe} {fmt_wall(w)}" + (" (whole run)" if r.demo_steps else "")

    (w, best), others = timed[0], timed[1:3]
    text = f"{label(w, best)}, {len(best.values)}/{best.n_seeds} seeds"
    return text + ("; then " + ", ".join(label(w, r) for w, r in others) if others else "")


def write_report(rows: list[Row], algos: list[str] | None, n_seeds: int | None, budget: int | None, log_dir: Path,
                 results: Path, episodes: int = EPISODES, first_seed: int = FIRST_SEED, figures: bool = True,
                 score_missing: bool = True, name: str = "learning", running: set[str] | None = None) -> Path:
    """``<results>/<name>.md`` (the summary) and ``<results>/<name>/<task>.md`` (+ ``.png``) for every task of
    ``rows``. ``algos`` / ``n_seeds``: each row's own when None. Returns the summary's path."""
    from tasks.evaluation.report import WINDOW

    by_task: dict[str, list[Row]] = {}
    for row in rows:
        by_task.setdefault(row.task, []).append(row)
    recipes = list(dict.fromkeys(r.recipe for r in sorted(rows, key=lambda r: _recipe_order(r.recipe))))
    pages = Path(results) / name
    summary_lines = []
    for task, task_rows in by_task.items():
        lines = [f"# {task}: the learning benchmark\n",
                 f"Each row: the task learned with a recipe, its final models scored by the evaluation harness on "
                 f"{episodes} held-out episodes (seeds {first_seed}-{first_seed + episodes - 1}), deterministic "
                 "policy. Result: mean over the seeds done (min - max; each seed's value in seed order). "
                 f"[The summary](../{name}.md).\n", PAGE_HEADER,
                 "|---|---|---|---|---:|---:|---:|---|---|---|---|---|---|"]
        curves: dict[tuple[str, str], list[Any]] = {}
        labels: dict[tuple[str, str], str] = {}
        main: dict[str, list[Result]] = {}
        main_ref: dict[str, str] = {}
        task_results: list[Result] = []
        stricter: list[Result] = []  # results of rows with a stricter target of the same kind (timed to theirs)
        first_row = next((r for r in task_rows if not r.variant), task_rows[0])
        first_target = first_row.target_text()
        for row in task_rows:
            ref = reference(row, results, episodes, first_seed)
            ref_text = reference_text(row, ref)
            row_results = []
            for algo in row.algos if algos is None else [a for a in algos if a in row.algos]:
                res = collect(row, algo, n_seeds or row.seeds, budget, log_dir, results, episodes, first_seed,
                              score_missing, running)
                lines.append(page_line(res, ref_text))
                row_results.append(res)
                if row.target_text() == first_target:
                    task_results.append(res)
                elif stricter_target(row, first_row):
                    stricter.append(res)
                if res.curves and (row.recipe, algo) not in curves:
                    curves[(row.recipe, algo)] = res.curves
                    labels[(row.recipe, algo)] = res.policy
            if not row.variant and row.recipe not in main:
                main[row.recipe], main_ref[row.recipe] = row_results, ref_text
        figure = pages / f"{task}.png"
        drawn = figures and task_figure_for(task, curves, labels, figure, WINDOW)
        if drawn or figure.exists():
            lines.append(f"\n![curves of {task}]({task}.png)\n")
        old = sorted({f"{name}_{r.name}.png" for r in task_rows if (Path(results) / f"{name}_{r.name}.png").exists()})
        if old:
            lines.append("Curves drawn when the run folders existed (records imported from a table keep no curve): "
                         + ", ".join(f"[{f}](../{f})" for f in old) + "\n")
        pages.mkdir(parents=True, exist_ok=True)
        from tasks.training.run_folder import atomic_write_text

        atomic_write_text(pages / f"{task}.md", "\n".join(lines) + "\n")
        teacher = next(iter(main_ref.values()), "-")
        cells = [summary_cells(main[r], first_target) if r in main else "" for r in recipes]
        summary_lines.append(f"| [{task}]({name}/{task}.md) | {first_target} | {teacher} | "
                             f"{fastest_cell(task_results, stricter)} | " + " | ".join(cells) + " |")
    head = ["# Learning benchmark\n",
            f"The matrix of `benchmarks/learning_matrix.yml`: each task (row) learned with each recipe (column), each "
            f"algorithm over its seeds, final models scored by the evaluation harness on {episodes} held-out episodes "
            f"(seeds {first_seed}-{first_seed + episodes - 1}). A cell: the interquartile mean over the seeds done "
            "with its 95 % stratified bootstrap interval (rliable, 2,000 resamples, seed 0) and whether the target "
            "is met (on the mean, or on every seed where the target says so). Teacher: the classical controller "
            "on the same episodes. Each task's page has every row (other object counts, noise), each seed's value, "
            "wall times and curves. Physics: coils mode's default became 16 sub-steps per control step in place "
            "of 4 (issue 30, accurate by default; commit 78e4ffb). The records with coils-mode dynamics written "
            "before it (the hierarchy tasks, the coil tasks) were trained and scored, teachers too, at 4; the "
            "shipped residual agents of the hierarchy tasks are scored again at 16 in "
            "[residual_rescored.md](residual_rescored.md); shaping-20-hier's residual runs are the first at 16. "
            "Fastest to target (issue 31): of the task's rows with its target, the recipe and algorithm whose "
            "seeds all met it with the least mean wall time to the first periodic evaluation (10 callback "
            "episodes; for a score target, the mean normalised score of the callback's scored episodes, where the "
            "run kept it: residual runs, their wall time taken as linear in steps) that met it, one thread "
            "(DAgger recipes: the whole run, imitation included); a residual run starts at its teacher, so where "
            "the teacher meets the target it is timed at its first evaluation; wall times "
            "were measured with other work on the second core, so close ones do not rank. Position across SAC, "
            "DDPG, TQC, CrossQ and HER, run to the target: [to_target.md](to_target.md).\n",
            "| task | target | teacher (classical) | fastest to target | " + " | ".join(recipes) + " |",
            "|---|---|---|---|" + "---|" * len(recipes)]
    out = Path(results) / f"{name}.md"
    from tasks.training.run_folder import atomic_write_text

    atomic_write_text(out, "\n".join(head + summary_lines) + "\n")
    return out


RECIPE_ORDER = ("scratch", "residual", "dagger", "dagger-mlp", "dagger-meanmax", "dagger-pairs", "dagger-half", "set",
                "set-relation", "finetune", "her")


def _recipe_order(recipe: str) -> int:
    return RECIPE_ORDER.index(recipe) if recipe in RECIPE_ORDER else len(RECIPE_ORDER)


def task_figure_for(task: str, curves: dict[tuple[str, str], list[Any]], labels: dict[tuple[str, str], str],
                    path: Path, window: int) -> bool:
    from tasks.learning.figures import task_figure

    return task_figure(task, curves, labels, path, window)
