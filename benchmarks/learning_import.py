"""Rebuild the learning benchmark's records (:mod:`tasks.learning.records`) from a committed ``learning.md``, for runs
whose folders are gone.

Until the record existed, the table was the only trace of a run once ``logs/`` went (a fresh clone). This script
turns each finished seed of each row of that table back into a record, and each row's classical reference into
``learning_references.yml``:

- a seed's value (success rate, force error or normalised score) is the table's, at its printed precision;
- seed 0's scores are the shipped agent's ``score.yml`` (full precision) where it is the same setting and steps;
- a seed's median final error is kept only where it is known: seed 0's from its agent, and the ones given in
  ``KNOWN_ERRORS`` (printed in an earlier closing note); elsewhere it is left out, and the table says so;
- a seed's wall time and wall time to the target are the row's means (the table printed no per-seed ones);
- a record has no reward curve, so a figure with such a seed is left as it was committed.

Run: ``.venv/bin/python benchmarks/learning_import.py [--rev 3b09794]``. It refuses to overwrite a record that
exists (a record from a run folder is better than one from a table), a corrupt one included (one line naming it:
restore it with git, or delete it to import it again).
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import yaml

from tasks.catalogue.legacy import split_legacy
from tasks.learning.matrix import Row as Setting
from tasks.learning.matrix import load_matrix
from tasks.learning.records import (
    RecordError,
    read_record,
    read_references,
    write_record,
    write_references,
)
from tasks.learning.runner import AGENTS, EPISODES, FIRST_SEED, RESULTS, ROOT
from tasks.training.agent import agent_dir
from tasks.yaml_io import safe_load

SETTINGS = load_matrix()

#: (setting, algo, seed) -> median final error (m) of seeds whose per-seed error the table did not print:
#: position SAC seeds 1, 2 (session 21's closing note: "median final error 1.62, 2.49, 2.36 mm").
KNOWN_ERRORS = {("position", "sac", 1): 2.49e-3, ("position", "sac", 2): 2.36e-3}


def parse_value(text: str) -> float:
    text = text.strip()
    return float(text[:-1]) / 100.0 if text.endswith("%") else float(text)


def parse_wall(text: str) -> float | None:
    match = re.match(r"([\d.]+) (min|h)", text.strip())
    if not match:
        return None
    return float(match.group(1)) * (60.0 if match.group(2) == "min" else 3600.0)


def setting_of(label: str, task: str) -> Setting:
    """The row of ``label`` whose task (an old table's second column, maybe an old method-task name) or recipe (a
    task page's second column) is ``task``."""
    for setting in SETTINGS.values():
        if setting.label == label and (setting.task in (task, split_legacy(task)[0]) or setting.recipe == task):
            return setting
    raise SystemExit(f"no setting with label {label!r} and task or recipe {task!r}")


def rows_of(table: str) -> list[list[str]]:
    """The body rows of a table: the learning table before issue 28 (``| setting | ...``) or a task page
    (``| row | recipe | ...``, the same 13 columns with the recipe for the task)."""
    lines = [line for line in table.splitlines() if line.startswith("| ")
             and not line.startswith(("| setting |", "| row |"))]
    return [line.strip().strip("|").split(" | ") for line in lines]


def import_table(table: str, rev: str, results: Path, agents: Path,
                 known_errors: dict[tuple[str, str, int], float] | None = None) -> tuple[int, int]:
    """Write the records and references of ``table`` (``known_errors``: :data:`KNOWN_ERRORS` by default);
    returns (records written, references added)."""
    known_errors = KNOWN_ERRORS if known_errors is None else known_errors
    header = re.search(r"on (\d+) (?:held-out )?episodes,? \(?seeds (\d+)-", table)
    episodes, first_seed = (int(header.group(1)), int(header.group(2))) if header else (EPISODES, FIRST_SEED)
    records: dict[tuple[str, str, int], dict[str, Any]] = {}
    references = read_references(results)
    added = 0
    for cells in rows_of(table):
        label, task, algo, policy, steps, to_target, wall, result, ref, _, _, _, runs = (c.strip() for c in cells)
        setting, algo = setting_of(label, task), algo.lower()
        task, recipe = setting.task, setting.recipe
        ref_task, params = setting.reference or (setting.task, setting.eval_params)
        key = f"{setting.name}|{ref_task}|{json.dumps(params, sort_keys=True)}|{episodes}|{first_seed}"
        if key not in references:
            references[key] = reference_of(setting, ref, rev)
            added += 1
        n_seeds = int(runs.split("/")[1].split()[0])
        not_done = {int(s) for s in re.findall(r"seed (\d+) (?!recorded)", runs)}
        done = [seed for seed in range(n_seeds) if seed not in not_done]
        if not done:
            continue
        per_seed = [parse_value(v) for v in re.search(r"\(([^;]+); ([^)]+)\)", result).group(2).split(", ")]
        if len(per_seed) != len(done):
            raise SystemExit(f"{setting.name} {algo}: {len(per_seed)} values for seeds {done}")
        labelled = re.match(r"([\d,]+) labelled \+ ", steps)
        totals = [int(n.replace(",", "")) for n in re.sub(r".* \+ |RL", "", steps).split(" / ")]
        reached = re.match(r"(.+) \((\d+)/(\d+)\)", to_target)
        target_s = parse_wall(reached.group(1)) if reached and reached.group(2) == reached.group(3) else None
        for seed, value in zip(done, per_seed, strict=True):
            agent = agent_score(agents, task, recipe, algo, setting.name) if seed == 0 else None
            total = agent["steps"] if agent else max(totals)
            score = agent or {"setting": setting.name, "steps": total, "episodes": episodes,
                              "first_seed": first_seed, "params": dict(setting.eval_params),
                              "n_objects": setting.n_objects,
                              **{k: None for k in ("success_rate", "final_loss", "final_loss_median",
                                                   "normalised_score")},
                              {"success": "success_rate", "force": "final_loss_median",
                               "score": "normalised_score"}[setting.kind]: value}
            if (setting.name, algo, seed) in known_errors:
                score["final_loss_median"] = known_errors[(setting.name, algo, seed)]
            score = {k: v for k, v in score.items() if k != "final_losses"} | {
                "to_target_s": None if setting.kind == "score" else target_s}
            entry = records.setdefault((task, recipe, algo, seed), {
                "fields": {"steps": total, "total": total, "budget": total,
                           "demo_steps": int(labelled.group(1).replace(",", "")) if labelled else 0,
                           "policy": policy, "wall_s": parse_wall(wall),
                           "source": f"benchmarks/results/learning.md at {rev} (run folder not kept: values at "
                                     "the table's precision, seed 0's from its shipped agent's score.yml where "
                                     "that is the same setting, wall times the row's mean)",
                           "curve": None},
                "scores": {}})
            entry["scores"][setting.name] = score
    written = 0
    for (task, recipe, algo, seed), entry in records.items():
        try:
            exists = read_record(results, task, recipe, algo, seed) is not None
        except RecordError as exc:
            print(f"{task} {algo} seed {seed}: left as it is: {exc}", file=sys.stderr)
            continue
        if exists:
            print(f"{task} {algo} seed {seed}: recorded already, left as it is")
            continue
        write_record(results, task, recipe, algo, seed, entry["fields"], entry["scores"])
        written += 1
    write_references(results, references)
    return written, added


def agent_score(agents: Path, task: str, recipe: str, algo: str, setting: str) -> dict[str, Any] | None:
    """The shipped agent's score when it is of ``setting`` (None when there is none or it does not read)."""
    path = agent_dir(task, recipe, algo, agents) / "score.yml"
    try:
        score = safe_load(path.read_text()) if path.exists() else None
    except yaml.YAMLError:
        return None
    return dict(score) if isinstance(score, dict) and score.get("setting") == setting else None


def reference_of(setting: Setting, cell: str, rev: str) -> dict[str, Any]:
    policy, _, rest = cell.partition(": ")
    value_text, _, error_text = rest.partition(", median error ")
    field = {"success": "success_rate", "force": "final_loss_median", "score": "normalised_score"}[setting.kind]
    ref = {"policy": policy, "success_rate": None, "final_loss_median": None, "normalised_score": None,
           field: parse_value(value_text)}
    if error_text:
        ref["final_loss_median"] = float(error_text.split()[0]) * 1e-3
    return ref | {"source": f"benchmarks/results/learning.md at {rev} (the table's precision)"}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rev", default="3b09794", help="the commit whose learning.md is imported")
    parser.add_argument("--results", type=Path, default=RESULTS)
    parser.add_argument("--agents", type=Path, default=AGENTS)
    args = parser.parse_args()
    table = subprocess.run(["git", "show", f"{args.rev}:benchmarks/results/learning.md"], cwd=ROOT, check=True,
                           capture_output=True, text=True).stdout
    try:
        written, added = import_table(table, args.rev, args.results, args.agents)
    except RecordError as exc:  # the references file
        print(f"learning_import.py: error: {exc}", file=sys.stderr)
        return 2
    print(f"{written} records and {added} references written from learning.md at {args.rev}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
