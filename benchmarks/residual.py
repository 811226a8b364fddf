"""Residual RL against its teacher (issue 29): train the ``residual`` recipe on each task, algorithm and seed,
score each final model on the held-out episodes (seeds 1000-1019, deterministic policy) beside its teacher and
the task's default classical controller on the same episodes, and write the table.

    .venv/bin/python benchmarks/residual.py --run shaping sac 0       # one run (resumes an unfinished one)
    .venv/bin/python benchmarks/residual.py --queue shaping:sac:0 mixing:sac:0 ...   # several, one after another
    .venv/bin/python benchmarks/residual.py --report                 # the table from the records
    .venv/bin/python benchmarks/residual.py --recipe residual-mined --run mixing-hier ddpg 0   # the variant recipe
    .venv/bin/python benchmarks/residual.py --recipe residual-mined --callback-episodes 20 --run mixing-hier ddpg 0
        # the same training again, its periodic evaluations on 20 scored episodes (the no-collapse rule's resolution)

A finished run leaves a record ``benchmarks/results/residual_runs/<task>-<algo>-<seed>.yml`` (committed; the
``residual-mined`` recipe's in ``residual_runs/residual-mined/``, its runs in ``logs/residual/residual-mined/``), so a
fresh clone keeps every row and ``--run`` skips recorded seeds. Runs live under ``logs/residual/``. The shipped
agent of each row is seed 0, declared here in advance; seeds 1000-1019 are never used for training, periodic
evaluation (the run's own callback seeds) or any choice of the recipe (piloted on seeds 2000+).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from magman_env.physics.constants import DEFAULT_COILS_SUBSTEPS
from tasks.catalogue.configs import load_hyperparams
from tasks.catalogue.recipes import RECIPES, entry_teacher
from tasks.catalogue.tasks import get_task
from tasks.errors import UsageError
from tasks.evaluation.evaluate import default_controller, episode_scores, evaluate
from tasks.training.agent import evaluate_agent
from tasks.training.run_folder import RunFolder, atomic_write_text
from tasks.training.seeds import is_pilot
from tasks.yaml_io import load_file

ROOT = Path(__file__).resolve().parent.parent
RECIPE = "residual"
#: what each recipe beside the main one changes (the paragraph above its rows) and the task of its figure
OTHER_RECIPES = {
    "residual-mined": ("The residual recipe trained on a set rich in its teacher's failures: half the unseeded "
                       "resets (training and the callback's returns) start one of the 28 training episodes where "
                       "the arrangement planner jams (benchmarks/jam_seeds.py), a residual of the whole reach, "
                       "Ornstein-Uhlenbeck exploration and a pull of 1 toward the teacher (the decisions and their "
                       "pilots: the zoo file and the residual-mined study of ablation.md). Scored as above, on the "
                       "same held-out episodes; the callback's scored episodes are the task's own.", "mixing-hier"),
    "residual-arrangement": ("The residual recipe's shaping entries with shaping's strongest classical controller "
                             "as the teacher, the planned arrangement (ArrangementController), in place of the "
                             "gradient flow: everything else as the main table's shaping rows, so the two differ "
                             "in the teacher only. No pilot (nothing was chosen: the entries are the residual "
                             "recipe's); scored as above, on the same held-out episodes.", "shaping"),
    "residual-gated": ("The residual recipe's shaping-hier-real entries with the deterministic action Q-filtered "
                       "(`q_gate=True`): the residual is played only where the critics (their minimum) rate it "
                       "above the teacher's own action, else the teacher plays. Only the deterministic action is "
                       "filtered, so each run trains the same floats as the residual recipe's run of its seed "
                       "(checked on the runs' monitor files); the periodic evaluations, the held-out score and "
                       "the shipped agent are the filtered controller's.", "shaping-hier-real"),
}
#: the recipes this benchmark trains and reports: the residual one (the table's main rows) and the others above
#: (each with its records, runs and agents under its own name)
RESIDUAL_RECIPES = (RECIPE, *OTHER_RECIPES)
LOG_DIR = ROOT / "logs" / "residual"
RECORDS = ROOT / "benchmarks" / "results" / "residual_runs"
TABLE = ROOT / "benchmarks" / "results" / "residual.md"
EPISODES, FIRST_SEED = 20, 1000
#: decision (issue 29): each run's budget, in env steps: 30k here (the issue allows 100k and 60 min); the actor
#: is held at the teacher for its first 10k (the recipe's ActorWarmup)
STEPS = 30_000
#: issue 29's 20-ball row asks for the teacher "now" + 0.03: the gradient-flow planner through the hierarchy scored
#: PLANNER_20 on seeds 2000-2002 (the pilot seeds; the arrangement planner, the recipe's teacher, 0.993)
PLANNER_20 = 0.929
SHAPING_20_TARGET = round(PLANNER_20 + 0.03, 3)
#: not one of issue 29's rows (its list has shaping without dynamics among the imitations below their teachers: the
#: DAgger student 0.933 against the gradient flow's 0.980); declared before its runs as shaping's own target
SHAPING_NODYN_TARGET = 0.97
#: the issue's targets (normalised score, every seed) for the tasks the recipe has
TARGETS = {"shaping": 0.97, "mixing": 0.85, "mixing-nodyn": 0.88, "shaping-hier": 0.95, "shaping-hier-real": 0.93,
           "mixing-hier": 0.80, "shaping-20-hier": SHAPING_20_TARGET, "shaping-nodyn": SHAPING_NODYN_TARGET}
SEEDS = (0, 1, 2)
#: env steps the recipe holds the actor at the teacher (its ActorWarmup callback)
WARMUP = 10_000


def teacher_of(task: str, algo: str, recipe: str = RECIPE) -> str:
    """The controller the recipe's ResidualAction runs for ``task``."""
    teacher = entry_teacher(load_hyperparams(algo, get_task(task).gym_id, RECIPES[recipe].conf_file(algo)))
    if teacher is None:
        raise ValueError(f"{task}: the {recipe} recipe's {algo} entry has no ResidualAction")
    return teacher


#: the callback's scored episodes per periodic evaluation (training's default). A run given more is the same
#: training measured more finely (the callback's policy is deterministic and its env its own, so the training
#: draws the same numbers): its record and run folder sit in ``callback-<n>/`` of its recipe's, and it is not
#: shipped
CALLBACK_EPISODES = 5


def _sub(recipe: str, callback: int = CALLBACK_EPISODES) -> str:
    """The folder of ``recipe``'s records and runs inside the residual recipe's ('' for that recipe itself), with
    ``callback`` episodes per periodic evaluation."""
    if recipe not in RESIDUAL_RECIPES:
        raise UsageError(f"recipe {recipe!r}: this benchmark runs {', '.join(RESIDUAL_RECIPES)}")
    base = "" if recipe == RECIPE else recipe
    return base if callback == CALLBACK_EPISODES else str(Path(base) / f"callback-{callback}")


def record_path(task: str, algo: str, seed: int, recipe: str = RECIPE, callback: int = CALLBACK_EPISODES) -> Path:
    return RECORDS / _sub(recipe, callback) / f"{task}-{algo}-{seed}.yml"


def run_dir(task: str, algo: str, seed: int, recipe: str = RECIPE, callback: int = CALLBACK_EPISODES) -> Path:
    """Where the run of ``task``, ``algo``, ``seed`` with ``recipe`` trains (its run folder is inside)."""
    return LOG_DIR / _sub(recipe, callback) / f"{task}-{algo}-{seed}"


def _score(summary: dict[str, Any]) -> float:
    return round(float(summary["normalised_score"]), 4)


def budget(task: str, algo: str, recipe: str = RECIPE) -> int:
    """The recipe's ``n_timesteps`` for ``task`` and ``algo`` (env steps; decisions on the hierarchy)."""
    return int(load_hyperparams(algo, get_task(task).gym_id, RECIPES[recipe].conf_file(algo))["n_timesteps"])


def run_one(task: str, algo: str, seed: int, steps: int | None = None, recipe: str = RECIPE,
            callback: int = CALLBACK_EPISODES) -> dict[str, Any]:
    """Train (or resume) one run of ``recipe`` to ``steps`` (default: the recipe's budget), with ``callback``
    episodes per periodic evaluation, score it and its teachers, write and return its record."""
    from tasks.training.train import train_to

    steps = budget(task, algo, recipe) if steps is None else steps
    out = record_path(task, algo, seed, recipe, callback)
    if out.exists():
        print(f"{task} {algo} seed {seed} ({recipe}): recorded, skipped", flush=True)
        return load_file(out)
    start = time.perf_counter()
    path = train_to(run_dir(task, algo, seed, recipe, callback), task, algo, seed, steps, recipe=recipe,
                    progress_bar=False, rerun=False, eval_episodes=callback)
    run = RunFolder.open(path)
    timing = run.read_timing()
    if int(timing.get("num_timesteps", 0)) < steps:
        raise SystemExit(f"{task} {algo} seed {seed}: stopped at {timing.get('num_timesteps')} of {steps} steps")
    seeds = range(FIRST_SEED, FIRST_SEED + EPISODES)
    agent = evaluate_agent(run.path, episodes=EPISODES, first_seed=FIRST_SEED)
    teacher = teacher_of(task, algo, recipe)
    classical = default_controller(get_task(task))
    with np.load(run.evaluations) as ev:
        curve = {"timesteps": [int(t) for t in ev["timesteps"]],
                 "mean_return": [round(float(r), 2) for r in ev["results"].mean(axis=1)]}
        if "scores" in ev.files:  # the normalised score of each periodic evaluation (callback seeds)
            curve.update(score_curve(task, teacher, seed, ev["scores"]))
    record = {"task": task, "algo": algo, "seed": seed, "recipe": recipe, "steps": steps,
              "wall_s": round(float(timing.get("wall_s", time.perf_counter() - start)), 1),
              "episodes": f"{EPISODES} (seeds {FIRST_SEED}-{FIRST_SEED + EPISODES - 1})",
              "score": _score(agent), "teacher": teacher,
              "teacher_score": _score(evaluate(task, controller=teacher, seeds=seeds)),
              "classical": classical,
              "classical_score": _score(evaluate(task, controller=classical, seeds=seeds)),
              "episode_scores": [round(float(x), 4) for x in episode_scores(agent)],
              "curve": curve, "callback_episodes": callback, "coils_substeps": COILS_DEFAULT}
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out, yaml.safe_dump(record, sort_keys=False, width=120))
    if callback == CALLBACK_EPISODES:
        ship_agent(record)
    print(f"{task} {algo} seed {seed}: {record['score']} (teacher {teacher} {record['teacher_score']}, "
          f"{classical} {record['classical_score']}) in {record['wall_s'] / 60:.1f} min", flush=True)
    return record


#: the run of each task and algorithm that is shipped (declared before any was run)
SHIPPED_SEED = 0


def ship_agent(record: dict[str, Any], log_dirs: tuple[Path, ...] = ()) -> Path | None:
    """Copy the seed-0 run of ``record`` to ``benchmarks/agents/<task>/<recipe>/<algo>/`` with its held-out
    score and its teacher's on the same episodes (``score.yml``); None when the record is not seed 0 or its run
    folder is not here (searched in :func:`run_dir`, then ``log_dirs``)."""
    from tasks.training.agent import agent_dir, ship

    task, algo, seed = record["task"], record["algo"], int(record["seed"])
    recipe = record.get("recipe", RECIPE)
    if seed != SHIPPED_SEED:
        return None
    for folder in (run_dir(task, algo, seed, recipe), *(Path(d) / f"{task}-{algo}-{seed}" for d in log_dirs)):
        runs = RunFolder.find(folder, algo, task)
        if runs:
            break
    else:
        return None
    first, count = FIRST_SEED, EPISODES
    score = {"task": task, "recipe": recipe, "algo": algo, "seed": seed, "steps": int(record["steps"]),
             "episodes": count, "first_seed": first, "normalised_score": record["score"],
             "teacher": {"policy": record["teacher"], "normalised_score": record["teacher_score"]},
             "classical": {"policy": record["classical"], "normalised_score": record["classical_score"]}}
    dest = agent_dir(task, recipe, algo)
    if (dest / "score.yml").is_file() and load_file(dest / "score.yml") == score:
        return None  # shipped already (a model saved again would change only the zip's bytes)
    return ship(runs[-1].path, dest, score)


def score_curve(task: str, teacher: str, seed: int, scores: np.ndarray) -> dict[str, Any]:
    """The record's normalised-score curve from a run's periodic evaluations ``scores`` (evaluations, episodes):
    each evaluation's mean and its episodes' scores, the callback seeds, and the teacher on those episodes (mean
    and per episode), so a fall below the teacher can be read as one jam or several."""
    from tasks.training.train import env_seed

    n = int(scores.shape[1])
    seeds = range(env_seed(seed, "score"), env_seed(seed, "score") + n)
    teacher_summary = evaluate(task, controller=teacher, seeds=seeds)
    return {"mean_score": [round(float(x), 4) for x in scores.mean(axis=1)],
            "episode_scores": [[round(float(x), 4) for x in row] for row in scores],
            "score_seeds": f"{seeds.start}-{seeds.stop - 1}", "teacher_score": _score(teacher_summary),
            "teacher_episode_scores": [round(float(x), 4) for x in episode_scores(teacher_summary)]}


def backfill_episode_scores(recipe: str = RECIPE, callback: int = CALLBACK_EPISODES) -> int:
    """Add the per-episode periodic scores (:func:`score_curve`) to the records of ``recipe`` written before
    they were kept, where the run folder is still here and its periodic evaluations are the record's; the
    rest of each record is left as it is. Returns how many records it wrote."""
    written = 0
    for path in sorted((RECORDS / _sub(recipe, callback)).glob("*.yml")):
        record = load_file(path)
        curve = record.get("curve") or {}
        if "mean_score" not in curve or "episode_scores" in curve:
            continue
        runs = RunFolder.find(run_dir(record["task"], record["algo"], int(record["seed"]), recipe, callback),
                              record["algo"], record["task"])
        if not runs:
            continue
        with np.load(runs[-1].evaluations) as ev:
            scores, steps = ev["scores"], [int(t) for t in ev["timesteps"]]
        if steps != curve["timesteps"] or [round(float(x), 4) for x in scores.mean(axis=1)] != curve["mean_score"]:
            print(f"{path.name}: its run folder's evaluations are not the record's, left as it is", flush=True)
            continue
        update = score_curve(record["task"], record["teacher"], int(record["seed"]), scores)
        if update["teacher_score"] != curve["teacher_score"]:
            # the teacher plays these episodes otherwise now (a chaotic task moved by last-bit changes of the
            # engine since the run): its episodes as the run saw them are those of an evaluation during the
            # actor's warm-up (the actor held at a zero residual plays the teacher), where their mean is its score
            held = next((i for i, row in enumerate(update["mean_score"]) if row == curve["teacher_score"]), None)
            if held is None:
                print(f"{path.name}: the teacher scores {update['teacher_score']} on the callback episodes now, "
                      f"{curve['teacher_score']} when recorded, and no evaluation matches it; left as it is",
                      flush=True)
                continue
            update.update(teacher_score=curve["teacher_score"], teacher_episode_scores=update["episode_scores"][held],
                          teacher_episodes_from=f"the periodic evaluation at {steps[held]:,} env steps (actor held at "
                                                f"the teacher; the harness's teacher scores {update['teacher_score']} "
                                                "on these episodes with today's engine)")
        record["curve"] = {**curve, **update}
        atomic_write_text(path, yaml.safe_dump(record, sort_keys=False, width=120))
        written += 1
        print(f"{path.name}: per-episode periodic scores added", flush=True)
    return written


def _records(recipe: str = RECIPE, callback: int = CALLBACK_EPISODES) -> list[dict[str, Any]]:
    folder = RECORDS / _sub(recipe, callback)
    return [load_file(p) for p in sorted(folder.glob("*.yml"))] if folder.is_dir() else []


#: issue 29's no-collapse rule: after the first 10 % of the budget, no periodic evaluation more than 0.02 below
#: the teacher (normalised score, the run's callback episodes)
COLLAPSE_AFTER, COLLAPSE_MARGIN = 0.1, 0.02


def _worst(record: dict[str, Any]) -> int | None:
    """The index of the run's worst periodic evaluation (normalised score) after the first 10 % of its budget;
    None for runs recorded before the periodic evaluations kept the normalised score, or with none after it."""
    curve = record.get("curve") or {}
    if "mean_score" not in curve or "teacher_score" not in curve:
        return None
    t, score = np.asarray(curve["timesteps"]), np.asarray(curve["mean_score"])
    after = np.flatnonzero(t > COLLAPSE_AFTER * int(record["steps"]))
    return int(after[np.argmin(score[after])]) if len(after) else None


def worst_drop(record: dict[str, Any]) -> float | None:
    """How far the run's worst periodic evaluation after the first 10 % of its budget fell below its teacher
    on the same callback episodes (normalised score; negative: above it); None where :func:`_worst` is."""
    if (i := _worst(record)) is None:
        return None
    return round(float(record["curve"]["teacher_score"] - record["curve"]["mean_score"][i]), 4)


#: an episode is lost (won) where the agent's score is this far below (above) the teacher's (a jam: a ball left
#: away from its place; benchmarks/residual_wide.py's rule)
JAM_GAP = 0.01


def worst_churn(record: dict[str, Any]) -> tuple[int, int] | None:
    """At the periodic evaluation :func:`worst_drop` reads (the worst after the first 10 % of the budget): how
    many callback episodes the agent lost and won against its teacher by more than :data:`JAM_GAP`; None for
    records that kept the evaluations' means only."""
    curve = record.get("curve") or {}
    if "episode_scores" not in curve or "teacher_episode_scores" not in curve or (i := _worst(record)) is None:
        return None
    agent, teacher = np.asarray(curve["episode_scores"][i]), np.asarray(curve["teacher_episode_scores"])
    return int((agent < teacher - JAM_GAP).sum()), int((agent > teacher + JAM_GAP).sum())


def collapse_text(rs: list[dict[str, Any]]) -> str:
    """The no-collapse column of a row: held (every run with a score curve within the margin) or fell."""
    drops = [d for r in rs if (d := worst_drop(r)) is not None]
    if not drops:
        return "- (no score curve)"
    verdict = "held" if max(drops) <= COLLAPSE_MARGIN else "**fell**"
    return f"{verdict}: worst {max(drops):+.3f} below the teacher ({len(drops)} of {len(rs)} runs with curves)"


def _rows(records: list[dict[str, Any]]) -> list[str]:
    """The table of ``records``: one row per task and algorithm, every recorded seed; pilot seeds
    (:func:`tasks.training.seeds.is_pilot`) in a row of their own below, not judged against the target."""
    rows = ["| task | algorithm | seeds | env steps | score, mean (min - max; per seed) | teacher (same episodes) | "
            "task's classical | target | met | no collapse | wall per run |",
            "|---|---|---|---:|---|---|---|---|---|---|---|"]
    by: dict[tuple[str, str, bool], list[dict[str, Any]]] = {}
    for r in records:
        by.setdefault((r["task"], r["algo"], is_pilot(r["seed"])), []).append(r)
    for (task, algo, pilot), rs in sorted(by.items()):
        rs.sort(key=lambda r: r["seed"])
        s = [r["score"] for r in rs]
        target = TARGETS.get(task)
        met = "-" if target is None else ("met, every seed" if min(s) >= target else
                                          ("met on the mean" if np.mean(s) >= target else "**missed**"))
        if pilot:
            met = "- (pilot seeds: not judged)"
        beat = sum(r["score"] > r["teacher_score"] for r in rs)
        rows.append(f"| {task} | {algo}{' (pilot)' if pilot else ''} | {', '.join(str(r['seed']) for r in rs)} | "
                    f"{', '.join(sorted({format(int(r['steps']), ',') for r in rs}))} | **{np.mean(s):.3f}** "
                    f"({min(s):.3f} - {max(s):.3f}; {', '.join(f'{x:.3f}' for x in s)}) | "
                    f"{rs[0]['teacher']} {rs[0]['teacher_score']:.3f} (above it: {beat} of {len(rs)}) | "
                    f"{rs[0]['classical']} {rs[0]['classical_score']:.3f} | "
                    f"{'-' if target is None else f'>= {target}'} | {met} | {collapse_text(rs)} | "
                    f"{np.mean([r['wall_s'] for r in rs]) / 60:.1f} min |")
    return rows


def recipe_section(recipe: str) -> str:
    """The rows of ``recipe`` (one of :data:`OTHER_RECIPES`; its own records) below the main table."""
    rs = _records(recipe)
    if not rs:
        return ""
    text, task = OTHER_RECIPES[recipe]
    return (f"\n## Recipe `{recipe}` (zoo_configs/recipes/{recipe}/)\n\n{text} Figure: "
            f"[{recipe}_{task}.png]({recipe}_{task}.png).\n\n" + "\n".join(_rows(rs)) + "\n"
            + remeasured_section(recipe))


#: the finer periodic evaluation the declared runs were trained again with (issue 29's no-collapse rule)
REMEASURED_EPISODES = 20


#: first runs resumed from a checkpoint part-way (commit 5bd8730: the disk filled): a resumed run draws other
#: numbers after the resume (SB3's checkpoints keep no random-number state: replay sampling, exploration noise and
#: the envs' resets start new streams), so its rerun with more
#: callback episodes is another training of the same seed, not the same one measured again
RESUMED_FIRST_RUNS = {("residual-mined", "mixing-hier", "sac", 0), ("residual-mined", "mixing-hier", "sac", 1)}


def reproduced(recipe: str, rerun: dict[str, Any], first: dict[str, Any] | None) -> str:
    """Whether ``rerun`` (more callback episodes) reproduced ``first``'s training: its held-out score equal, to the
    decimals ``first`` was recorded with (older records kept 3); not asked where the two ran coils mode at other
    sub-steps per control step."""
    if first is None:
        return "-"
    if _coils_dynamics(first["task"]):
        then, now = (int(r.get("coils_substeps", OLD_COILS_SUBSTEPS)) for r in (first, rerun))
        if then != now:  # other physics: a new training, not the first one measured again
            return f"no (first run at {then} sub-steps, this one at {now})"
    decimals = len(repr(float(first["score"])).partition(".")[2])
    if round(float(rerun["score"]), decimals) == first["score"]:
        return "yes"
    resumed = (recipe, first["task"], first["algo"], first["seed"]) in RESUMED_FIRST_RUNS
    return "no (the first run was resumed)" if resumed else "**no**"


def remeasured_section(recipe: str, callback: int = REMEASURED_EPISODES) -> str:
    """The runs of ``recipe`` trained again with ``callback`` episodes per periodic evaluation: each one's
    held-out score beside the first run's (equal where the training reproduced) and its worst periodic
    evaluation below the teacher at both resolutions."""
    again = [r for r in _records(recipe, callback) if not is_pilot(r["seed"])]  # pilots: benchmarks/q_gate.py
    if not again:
        return ""
    first = {(r["task"], r["algo"], r["seed"]): r for r in _records(recipe)}
    figures = ", ".join(f"[{name}]({name})" for name in
                        (f"{recipe}_{task}_callback-{callback}.png" for task in sorted({r["task"] for r in again})))
    rows = [f"\n### No collapse on {callback} callback episodes (each declared run trained again)\n",
            f"With {CALLBACK_EPISODES} scored episodes a periodic evaluation moves by about 0.05 when one episode "
            f"jams, more than the rule's {COLLAPSE_MARGIN} band, so the rule cannot be read at that resolution. "
            f"Each declared run was trained again with {callback} scored episodes per evaluation (the callback "
            f"seeds' first {CALLBACK_EPISODES} are the first run's), `benchmarks/residual.py --recipe {recipe} "
            f"--callback-episodes {callback} --run <task> <algo> <seed>`. The callback's policy is deterministic "
            "and its env its own, so the training draws the same numbers: the rerun's held-out score equals the "
            "first run's where it reproduced. A first run resumed from a checkpoint part-way draws other numbers "
            "after the resume, so its rerun is another training of the same seed, checked by the same rule. That "
            "the callback's episode count leaves the training as it is, bit for bit, is tested (tests/"
            "test_residual.py::test_periodic_evaluations_leave_the_training_as_it_is, SAC and DDPG); so a rerun "
            "marked **no** whose first run was not resumed differs because its first run was trained on older "
            "code, and what in between moved its numbers is not known. Not "
            "shipped (the shipped agents are the first runs). "
            f"Figure: {figures}.\n",
            f"Lost / won at the worst: at that evaluation, the callback episodes where the agent is more than "
            f"{JAM_GAP} below / above the teacher on the same episode (one jam, or several; `-` for records that "
            "kept each evaluation's mean only).\n",
            f"| task | algorithm | seed | held out (this run) | held out (first run) | worst periodic below the "
            f"teacher, {callback} episodes | lost / won at the worst | the same, {CALLBACK_EPISODES} episodes "
            "(first run) | no collapse | wall | reproduced |", "|---|---|---:|---:|---:|---:|---:|---:|---|---:|---|"]
    for r in sorted(again, key=lambda r: (r["task"], r["algo"], r["seed"])):
        f = first.get((r["task"], r["algo"], r["seed"]))
        drop, old = worst_drop(r), worst_drop(f) if f else None
        verdict = "-" if drop is None else ("held" if drop <= COLLAPSE_MARGIN else "**fell**")
        churn = worst_churn(r)
        rows.append(f"| {r['task']} | {r['algo']} | {r['seed']} | {r['score']:.4f} | "
                    f"{f['score'] if f else float('nan'):.4f} | {'-' if drop is None else f'{drop:+.3f}'} | "
                    f"{'-' if churn is None else f'{churn[0]} / {churn[1]}'} | "
                    f"{'-' if old is None else f'{old:+.3f}'} | {verdict} | {r['wall_s'] / 60:.1f} min | "
                    f"{reproduced(recipe, r, f)} |")
    drops = [d for d in map(worst_drop, again) if d is not None]
    held = sum(d <= COLLAPSE_MARGIN for d in drops)
    rows.append(f"\nOn {callback} episodes per evaluation {held} of {len(drops)} reruns hold the no-collapse rule "
                f"(worst {max(drops):+.3f} below the teacher).\n" if drops else "")
    return "\n".join(rows) + "\n"


def report() -> str:
    """The main table (recipe residual), the notes and the other recipe's rows."""
    records = _records()
    rows = _rows(records)
    head = (f"# Residual RL against its teacher (issue 29)\n\nRecipe `{RECIPE}` (zoo_configs/recipes/{RECIPE}/), "
            f"{STEPS:,} env steps per run (decisions on the hierarchy; 20,000 on shaping-hier and "
            "shaping-hier-real, for time), the actor held at the teacher for the first 10,000. Each final model "
            f"scored on {EPISODES} held-out episodes (seeds {FIRST_SEED}-{FIRST_SEED + EPISODES - 1}, "
            "deterministic) beside its teacher and the task's default classical controller on the same "
            "episodes. Normalised score (1 = the optimum). Wall time on this 2-core machine, one thread, "
            "another run (and other work) on the other core. No collapse (issue 29): after the first 10 % of "
            "the budget, no periodic evaluation (5 callback episodes, seeds 40000 + seed, never held out) more "
            "than 0.02 below the teacher on the same episodes; runs recorded before the periodic evaluations "
            "kept the normalised score have no curve for it. Pilot seeds (2000 and up) are in rows of their "
            "own, out of the declared seeds' means and verdicts. Written by `benchmarks/residual.py --report`.\n\n")
    return (head + "\n".join(rows) + "\n" + figure_links(records) + wide_note() + remeasured_section(RECIPE)
            + physics_note()
            + "".join(recipe_section(r) for r in OTHER_RECIPES)
            + best_section() + ablation() + release_pilots())


def wide_note() -> str:
    """A pointer to the check on 100 more episodes (``benchmarks/residual_wide.py``), where it was run."""
    if not (TABLE.parent / "residual_wide.md").exists():
        return ""
    return ("\nTwenty held-out episodes are few where one jam moves a mean by 0.005-0.01: the runs measured again on "
            "100 more episodes (seeds 5000-5099), each paired per episode with its teacher, are in "
            "[residual_wide.md](residual_wide.md) (`benchmarks/residual_wide.py`).\n")


def _has_score_curve(record: dict[str, Any]) -> bool:
    return "mean_score" in (record.get("curve") or {})


def figure_links(records: list[dict[str, Any]]) -> str:
    """The line naming each task's figures (:func:`figure`): the normalised score against the teacher where every
    run kept it; else the mean return of every run, and the score of the runs that kept it (``_score``)."""
    names = []
    for task in sorted({r["task"] for r in records}):
        rs = [r for r in records if r["task"] == task]
        names.append(f"{RECIPE}_{task}.png")
        if any(map(_has_score_curve, rs)) and not all(map(_has_score_curve, rs)):
            names.append(f"{RECIPE}_{task}_score.png")
    return ("\nFigures (periodic evaluations against the teacher's line; `_score`: the normalised score of the runs "
            "that kept it, with the no-collapse band): " + ", ".join(f"[{n}]({n})" for n in names) + ".\n")


#: coils mode's default sub-steps per control step when a record was written (records without the key: 4)
COILS_DEFAULT = DEFAULT_COILS_SUBSTEPS
OLD_COILS_SUBSTEPS = 4


def _coils_dynamics(task: str) -> bool:
    """Whether ``task`` runs coils mode with dynamics (the mode whose default sub-steps changed)."""
    kwargs = get_task(task).env_kwargs
    return kwargs.get("simulation_mode") == "coils" and kwargs.get("simulate_dynamics", True)


def physics_note() -> str:
    """Which coils-mode records were trained and scored at the old default of 4 sub-steps per control step."""
    old = sorted({r["task"] for r in _records() if _coils_dynamics(r["task"])
                  and int(r.get("coils_substeps", OLD_COILS_SUBSTEPS)) != COILS_DEFAULT})
    if not old:
        return ""
    return (f"\nPhysics: coils mode now takes {COILS_DEFAULT} sub-steps per control step by default (issue 30, "
            f"accurate by default); the records of {', '.join(old)} (coils-mode dynamics through the hierarchy) "
            f"were trained and scored, agent and teacher alike, at the old default of {OLD_COILS_SUBSTEPS}, the "
            "source's 1/200 s. Their shipped seed-0 agents are scored again at the new default, without "
            "retraining, beside their teachers in [residual_rescored.md](residual_rescored.md) "
            "(`benchmarks/residual_rescore.py`). The other tasks run forces mode or no dynamics, which the change "
            "does not touch.\n")


#: the strongest classical controller known per task (issue 29's comparison), scored by ``--best-classical``
BEST_CLASSICAL = {"shaping": "arrangement", "shaping-nodyn": "arrangement", "mixing": "arrangement",
                  "mixing-nodyn": "arrangement",
                  "shaping-hier": "arrangement-planner", "shaping-hier-real": "arrangement-planner",
                  "mixing-hier": "arrangement-planner", "shaping-20-hier": "arrangement-planner"}
BEST_FILE = TABLE.parent / "residual_best_classical.yml"


def best_classical(tasks: list[str]) -> None:
    """Score :data:`BEST_CLASSICAL` on the table's held-out episodes and keep them in ``BEST_FILE``."""
    data = load_file(BEST_FILE) if BEST_FILE.exists() else {}
    seeds = range(FIRST_SEED, FIRST_SEED + EPISODES)
    for task in tasks:
        name = BEST_CLASSICAL[task]
        data[task] = {"controller": name, "score": _score(evaluate(task, controller=name, seeds=seeds))}
        print(f"{task}: {name} {data[task]['score']}", flush=True)
    atomic_write_text(BEST_FILE, yaml.safe_dump(data, sort_keys=True))


def best_section() -> str:
    if not BEST_FILE.exists():
        return ""
    rows = ["", "## The strongest classical controller on the same episodes", "",
            "| task | controller | normalised score |", "|---|---|---:|"]
    rows += [f"| {task} | {v['controller']} | {v['score']:.3f} |" for task, v in sorted(load_file(BEST_FILE).items())]
    return "\n".join(rows) + "\n"


def ablation() -> str:
    """The pilots and first attempts (``residual_ablation.yml``): what each part of the recipe did."""
    path = TABLE.parent / "residual_ablation.yml"
    if not path.exists():
        return ""
    rows = ["", "## What each part did (pilots on seed 2000, and DDPG's first seed 0; callback episodes)", "",
            "| run | task | algorithm | variant | teacher (held actor) | worst after the warm-up | verdict |",
            "|---|---|---|---|---:|---:|---|"]
    for r in load_file(path):
        t, ret = np.asarray(r["timesteps"]), np.asarray(r["mean_return"])
        warm = WARMUP if r["run"] != "first" else 5_000
        before, after = ret[t <= warm], ret[t > warm]
        if not len(after):
            continue
        drop = (after.min() - before.mean()) / abs(before.mean())
        rows.append(f"| {r['run']} | {r['task']} | {r['algo']} | {r['variant']} | {before.mean():,.0f} | "
                    f"{after.min():,.0f} | {'fell ' + format(-drop, '.0%') if drop < -0.05 else 'held'} |")
    return "\n".join(rows) + "\n"


#: pilots against the dip after the actor's release (normalised score of each periodic evaluation minus the
#: teacher's on the same 20 callback episodes)
RELEASE_PILOTS = TABLE.parent / "residual_release_pilots.yml"


def release_pilots() -> str:
    """The pilots of ``residual_release_pilots.yml`` (seeds 2000+): each variant's periodic score minus its
    teacher's on the run's 20 callback episodes, after the warm-up."""
    if not RELEASE_PILOTS.exists():
        return ""
    runs = load_file(RELEASE_PILOTS)
    rows = ["", "## Pilots against the dip after the actor's release (seeds 2000+, 20 callback episodes)", "",
            "Each run's periodic normalised score minus its teacher's on the same 20 callback episodes (seeds 40000 + "
            "seed ...), after the warm-up's end (before it the agent is the teacher: 0.000). The dip: where the "
            "teacher plays its callback episodes near perfectly (as on the declared seeds, 0.995), every declared "
            "shaping-hier-real run ends below it. Pilot seeds 2018 and 2042 were chosen for callback episodes the "
            "teacher plays as well (0.994: one mildly bad episode in 20, as the declared seeds'); 2000 and 2001 "
            "hold two episodes it jams (0.962).", "",
            "| task | algorithm | seed | teacher, callback episodes | variant | minus the teacher after the warm-up "
            "(env steps: value) | worst | wall |", "|---|---|---:|---:|---|---|---:|---:|"]
    for r in sorted(runs, key=lambda r: (r["task"], r["algo"], r["seed"], r["run"] != f"base{r['seed']}",
                                         r["variant"])):
        t, d = np.asarray(r["timesteps"]), np.asarray(r["minus_teacher"])
        after = [(int(x), float(v)) for x, v in zip(t, d, strict=True) if x > WARMUP]
        curve = ", ".join(f"{x // 1000}k: {v:+.3f}" for x, v in after)
        rows.append(f"| {r['task']} | {r['algo']} | {r['seed']} | {r['teacher']:.3f} | {r['variant']} | {curve} | "
                    f"{min(v for _, v in after):+.3f} | {r['wall_s'] / 60:.1f} min |")
    rows += ["", "Neither lever removes the dip where the teacher plays near perfectly: a pull of 30 ends where the "
             "recipe's 10 ends, and the slow release (`ActorWarmup: {steps: 10000, ramp: 10000}`) no higher. Both "
             "stay out of the recipe. Where the teacher jams (2000, 2001) every variant climbs above it."]
    return "\n".join(rows) + "\n"


def figure(task: str, recipe: str = RECIPE, callback: int = CALLBACK_EPISODES) -> Path | None:
    """``benchmarks/results/<recipe>_<task>.png``: where every recorded run kept the normalised score of its
    periodic evaluations, that score against the teacher's (:func:`_score_figure`); else each run's periodic
    evaluation (mean return of its callback episodes) against the teacher's line, the mean of the evaluations
    while the actor was held at a zero residual (the teacher exactly, the recipe's warm-up), and the runs that
    kept the score drawn again in ``<recipe>_<task>_score.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rs = [r for r in _records(recipe, callback) if r["task"] == task
          and (callback == CALLBACK_EPISODES or not is_pilot(r["seed"]))]  # the reruns' figures: declared seeds
    if not rs:
        return None
    scored = [r for r in rs if _has_score_curve(r)]
    if len(scored) == len(rs):
        return _score_figure(task, scored, plt, recipe, callback)
    if scored:  # runs recorded before the score curves stay in the return figure; the others get both
        _score_figure(task, scored, plt, recipe, callback, "_score")
    fig, ax = plt.subplots(figsize=(7, 4))
    held = []
    for r in sorted(rs, key=lambda r: (r["algo"], r["seed"])):
        t, ret = np.asarray(r["curve"]["timesteps"]), np.asarray(r["curve"]["mean_return"])
        ax.plot(t, ret, marker="o", ms=3, label=f"{r['algo']} seed {r['seed']}: {r['score']:.3f} held out")
        held += list(ret[t <= WARMUP])
    if held:
        ax.axhline(float(np.mean(held)), color="k", ls="--",
                   label=f"teacher ({rs[0]['teacher']}; {rs[0]['teacher_score']:.3f} held out)")
    ax.axvline(WARMUP, color="grey", lw=0.8)
    return _save(fig, ax, task, "mean return, periodic evaluation", "residual recipe against its teacher", plt)


def _score_figure(task: str, rs: list[dict[str, Any]], plt: Any, recipe: str = RECIPE,
                  callback: int = CALLBACK_EPISODES, suffix: str = "") -> Path:
    """The normalised score of each run's periodic evaluations against its teacher's on the same callback
    episodes, with the no-collapse band (teacher - 0.02) after the first 10 % of the budget; saved with
    ``suffix`` (and ``_callback-<n>`` for another count than the default) after the task's name."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for r in sorted(rs, key=lambda r: (r["algo"], r["seed"])):
        curve = r["curve"]
        line, = ax.plot(curve["timesteps"], curve["mean_score"], marker="o", ms=3,
                        label=f"{r['algo']} seed {r['seed']}: {r['score']:.3f} held out")
        ax.axhline(curve["teacher_score"], color=line.get_color(), ls=":", lw=0.8)
        ax.axhline(curve["teacher_score"] - COLLAPSE_MARGIN, color=line.get_color(), ls="--", lw=0.6)
    ax.axvline(COLLAPSE_AFTER * int(rs[0]["steps"]), color="grey", lw=0.8)
    ax.axvline(WARMUP, color="grey", lw=0.8, ls=":")
    return _save(fig, ax, task, f"normalised score, periodic evaluation ({callback} callback episodes)",
                 f"{recipe} recipe against its teacher (dotted; dashed: -0.02)", plt, recipe,
                 suffix + ("" if callback == CALLBACK_EPISODES else f"_callback-{callback}"))


def _save(fig: Any, ax: Any, task: str, ylabel: str, title: str, plt: Any, recipe: str = RECIPE,
          suffix: str = "") -> Path:
    """Label, save as ``<recipe>_<task><suffix>.png`` beside the table and close one figure."""
    ax.set_xlabel("env steps")
    ax.set_ylabel(ylabel, fontsize=8)
    ax.set_title(f"{task}: {title}", fontsize=9)  # the whole title inside a 7-inch figure
    ax.legend(fontsize=7)
    out = TABLE.parent / f"{recipe}_{task}{suffix}.png"
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--run", nargs=3, metavar=("TASK", "ALGO", "SEED"))
    parser.add_argument("--queue", nargs="+", metavar="TASK:ALGO:SEED")
    parser.add_argument("--steps", type=int, default=None, help="default: the recipe's n_timesteps per task")
    parser.add_argument("--recipe", choices=RESIDUAL_RECIPES, default=RECIPE, help="the recipe --run and --queue train")
    parser.add_argument("--callback-episodes", type=int, default=CALLBACK_EPISODES, metavar="N",
                        help="episodes per periodic evaluation of --run and --queue (a run given another count than "
                             f"{CALLBACK_EPISODES} is recorded in callback-N/ and not shipped)")
    parser.add_argument("--report", action="store_true")
    parser.add_argument("--backfill-episodes", action="store_true",
                        help="add the per-episode periodic scores to the records of --recipe and --callback-episodes "
                             "whose run folders are here (then --report)")
    parser.add_argument("--ship", nargs="*", type=Path, metavar="LOG_DIR",
                        help="ship every recorded seed-0 run found under logs/residual (and these folders)")
    parser.add_argument("--best-classical", nargs="+", metavar="TASK", choices=sorted(BEST_CLASSICAL))
    args = parser.parse_args(argv)
    if args.steps is not None and args.steps < 1:
        parser.error("--steps must be >= 1")
    if args.callback_episodes < 1:
        parser.error("--callback-episodes must be >= 1")
    if args.best_classical:
        best_classical(args.best_classical)
    if args.backfill_episodes:
        print(f"{backfill_episode_scores(args.recipe, args.callback_episodes)} records written", flush=True)
    if args.ship is not None:
        for record in [r for recipe in RESIDUAL_RECIPES for r in _records(recipe)]:
            if (dest := ship_agent(record, tuple(args.ship))) is not None:
                print(f"shipped {dest}")
    jobs = [tuple(args.run)] if args.run else [tuple(j.split(":")) for j in args.queue or []]
    failed = []
    for task, algo, seed in jobs:
        try:
            run_one(task, algo, int(seed), args.steps, args.recipe, args.callback_episodes)
        except UsageError as err:  # one run's failure does not stop the queue (a signal's stop does: SystemExit)
            if not args.queue:
                raise
            print(f"{task} {algo} seed {seed}: failed: {err}", flush=True)
            failed.append(f"{task}:{algo}:{seed}")
        TABLE.write_text(report())
    if args.report or jobs or args.best_classical or args.backfill_episodes:
        TABLE.write_text(report())
        for recipe in RESIDUAL_RECIPES:
            for task in sorted({r["task"] for r in _records(recipe)}):
                figure(task, recipe)
            for task in sorted({r["task"] for r in _records(recipe, REMEASURED_EPISODES)}):
                figure(task, recipe, REMEASURED_EPISODES)
        print(TABLE.read_text())
    if failed:
        print(f"not finished: {' '.join(failed)}", flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
