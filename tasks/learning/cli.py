"""The learning benchmark's command line: ``benchmarks/learning.py`` (``make learn``) calls :func:`main`.

- ``learning.py [--settings ROW|TASK ...] [--recipes ...] [--algos ...] [--seeds N] [--workers N]``: put the
  matrix's cells in the job queue (:mod:`tasks.sweeps.scheduler`) and run ``--workers`` worker processes here until no
  cell is left, then write the report. ``--storage URL`` (or ``MAGMAN_STORAGE``) shares the queue with workers on
  other machines (PostgreSQL); the default is a SQLite file, ``<log-dir>/queue.db``.
- ``learning.py --worker [...]``: one worker (what ``--workers`` starts; start it by hand on another machine with
  the same ``--storage``): claim a cell, train / resume / skip it (:func:`tasks.learning.runner.run_job`), store
  its record's YAML in the queue too, until none is left.
- ``learning.py --report-only``: write the report from the runs and records there are, after writing every record
  that a remote worker stored in the queue and is missing here.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

from tasks.learning.matrix import MATRIX_FILE, Cell, Row, cells_of, load_matrix
from tasks.learning.records import RecordError, read_record, record_path, record_text, write_record_text
from tasks.learning.runner import (
    AGENTS,
    EPISODES,
    EVAL_EPISODES,
    EVAL_FREQ,
    FIRST_SEED,
    LOG_DIR,
    RESULTS,
    budget_of_cell,
    checkpoint_steps,
    find_run,
    job_log,
    run_job,
    skip_message,
    status_of,
    target_steps,
)
from tasks.sweeps.scheduler import PARENT_ENV, JobQueue, die_with_parent, run_workers, sqlite_url, worker_id

QUEUE = os.environ.get("MAGMAN_LEARN_QUEUE", "learning")  # the job queue's name (tests use their own)
STORAGE_ENV = "MAGMAN_STORAGE"
HEARTBEAT_S = float(os.environ.get("MAGMAN_LEARN_HEARTBEAT", "10"))  # s between a worker's heartbeats
STALE_S = float(os.environ.get("MAGMAN_LEARN_STALE", "60"))  # s without a heartbeat before a cell is taken over


def queue_url(args: argparse.Namespace) -> str:
    return args.storage or os.environ.get(STORAGE_ENV) or sqlite_url(args.log_dir / "queue.db")


def selected_rows(args: argparse.Namespace, rows: dict[str, Row]) -> list[Row]:
    names = args.settings or list(rows)
    return [r for r in rows.values() if (r.name in names or r.task in names)
            and (not args.recipes or r.recipe in args.recipes)]


def work(args: argparse.Namespace, rows: list[Row]) -> int:
    """One worker: claim a cell, run it, until none is left; 0, 1 when a cell failed (or has a corrupt record,
    left alone), 143 when stopped by SIGTERM (its cell given back, resumed by whoever claims it next)."""
    import signal

    from tasks.sweeps.scheduler import Heartbeat

    queue = JobQueue(queue_url(args), QUEUE)
    cells = cells_of(rows, args.algos, args.seeds)
    keys = [c.key for c in cells]
    queue.add(keys)
    me = worker_id()
    stopped: list[int] = []
    def _on_term(signum: int, frame: Any) -> None:  # outside a training session (train saves on its own)
        stopped.append(signum)
        raise _Stop

    previous = signal.signal(signal.SIGTERM, _on_term)
    failed = 0
    try:
        while not stopped:
            key = queue.claim(me, STALE_S, keys)
            if key is None:
                jobs = queue.jobs()
                if any(jobs[k].state == "running" for k in keys if k in jobs):
                    time.sleep(args.poll)  # others' cells may yet go stale and come back
                    continue
                break
            cell = Cell.from_key(key)
            mine = [r for r in rows if (r.task, r.recipe) == (cell.task, cell.recipe)]
            try:
                record = read_record(args.results, cell.task, cell.recipe, cell.algo, cell.seed)
            except RecordError as exc:
                print(f"{cell}: left alone: {exc}", file=sys.stderr, flush=True)
                queue.fail(key, me, str(exc), max_attempts=1)
                failed += 1
                continue
            log = job_log(args.log_dir, cell)
            log.parent.mkdir(parents=True, exist_ok=True)
            print(f"{me} started {cell} (log {log})", flush=True)
            try:
                with Heartbeat(queue, key, me, HEARTBEAT_S), _output_to(log, cell):
                    run_job(cell, args.steps, args.log_dir, mine, args.episodes, args.first_seed, args.agents,
                            args.hyper, args.eval_freq, args.eval_episodes, args.rerun, args.results)
            except _Stop:
                queue.release(key, me)
                break
            except Exception as exc:  # a failed run: one line, the cell back in the queue (3 tries)
                from tasks.errors import one_line

                state = queue.fail(key, me, one_line(exc))
                print(f"{cell} failed ({state}): {one_line(exc)} (see {log})", file=sys.stderr, flush=True)
                failed += 1
                continue
            if stopped or checkpoint_steps(find_run(args.log_dir, cell)) < target_steps(cell, args.steps,
                                                                                         args.hyper):
                if read_record(args.results, cell.task, cell.recipe, cell.algo, cell.seed) is None:
                    queue.release(key, me)  # stopped by a signal: resumed next time
                    stopped.append(signal.SIGTERM)
                    break
            record = read_record(args.results, cell.task, cell.recipe, cell.algo, cell.seed)
            queue.finish(key, me, record_text(record) if record else None)
            print(f"{me} finished {cell}", flush=True)
    except _Stop:
        pass
    finally:
        signal.signal(signal.SIGTERM, previous)
    if stopped:
        print(f"{me} stopped by SIGTERM; its cell is given back", flush=True)
        return 143
    return 1 if failed else 0


class _Stop(BaseException):
    """SIGTERM outside a training session (inside one, training saves and returns). A ``BaseException``, as
    ``KeyboardInterrupt`` is: it can land anywhere, and code that catches ``Exception`` (the rigid engine's
    capability probe, say) must not swallow it and let the worker train on with its cell unreleased."""


class _output_to:  # noqa: N801  (a context manager used like a function)
    """stdout and stderr appended to the cell's log for the length of the block."""

    def __init__(self, log: Path, cell: Cell) -> None:
        self.log, self.cell = log, cell

    def __enter__(self) -> None:
        sys.stdout.flush()
        sys.stderr.flush()
        self.fh = open(self.log, "a")  # noqa: SIM115  (closed in __exit__)
        self.fh.write(f"\n--- {time.strftime('%Y-%m-%d %H:%M:%S')} {self.cell} ({worker_id()}) ---\n")
        self.fh.flush()
        self.saved = os.dup(1), os.dup(2)
        os.dup2(self.fh.fileno(), 1)
        os.dup2(self.fh.fileno(), 2)

    def __exit__(self, *exc: object) -> None:
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(self.saved[0], 1)
        os.dup2(self.saved[1], 2)
        os.close(self.saved[0])
        os.close(self.saved[1])
        self.fh.close()


def pull_records(args: argparse.Namespace) -> int:
    """Write every record a worker stored in the queue that is missing here (a remote machine's result); returns
    how many."""
    url = queue_url(args)
    if url.startswith("sqlite") and not Path(url.removeprefix("sqlite:///")).exists():
        return 0
    pulled = 0
    for key, job in JobQueue(url, QUEUE).jobs().items():
        if job.state != "done" or not job.result:
            continue
        cell = Cell.from_key(key)
        if not record_path(args.results, cell.task, cell.recipe, cell.algo, cell.seed).exists():
            write_record_text(args.results, cell.task, cell.recipe, cell.algo, cell.seed, job.result)
            pulled += 1
    return pulled


def running_cells(args: argparse.Namespace) -> set[str]:
    url = queue_url(args)
    if url.startswith("sqlite") and not Path(url.removeprefix("sqlite:///")).exists():
        return set()
    return JobQueue(url, QUEUE).running(STALE_S)


def schedule(args: argparse.Namespace, rows: list[Row]) -> int:
    """Queue the cells and run ``--workers`` workers here; their worst exit status (143 / 130 after a signal)."""
    queue = JobQueue(queue_url(args), QUEUE)
    cells = cells_of(rows, args.algos, args.seeds)
    queue.add(c.key for c in cells)
    jobs = queue.jobs()
    for cell in cells:  # a cell done in the queue whose record is gone here (deleted to train it again)
        job = jobs.get(cell.key)
        if job and job.state in ("done", "failed") and not job.result:
            queue.reset(cell.key)
        elif job and job.state == "done":
            try:
                budget = budget_of_cell(cell, args.hyper)
                state, _ = status_of(args.log_dir, cell, budget, args.results)
            except RecordError:
                continue
            if state not in ("recorded", "complete"):
                queue.reset(cell.key)
            else:
                print(skip_message(args.results, cell), flush=True)
    cmd = [sys.executable, "-m", "tasks.learning.cli", "--worker", *args.argv]
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
           STORAGE_ENV: queue_url(args)}
    codes, signum = run_workers(cmd, args.workers, env)
    if signum:
        import signal

        print(f"stopped by {signal.Signals(signum).name}; run the same command again to resume", flush=True)
        return 128 + int(signum)
    return 1 if any(codes) else 0


def report(args: argparse.Namespace, rows: list[Row], all_rows: dict[str, Row]) -> Path:
    """The summary and the task pages of every task the selected rows touch, with every row of those tasks, and
    of every other task with records (two schedulers on different rows never drop each other's)."""
    from tasks.learning.report import write_report

    pulled = pull_records(args)
    if pulled:
        print(f"{pulled} record(s) from other machines' workers written", flush=True)
    tasks = {r.task for r in rows}
    recorded = {p.parts[-4] for p in (args.results / "learning_runs").glob("*/*/*/seed_*.yml")}
    chosen = [r for r in all_rows.values() if r.task in tasks | recorded or r.records == "residual"]
    out = write_report(chosen, None, args.seeds, args.budget, args.log_dir, args.results, args.episodes,
                       args.first_seed, figures=not args.no_figures, score_missing=not args.no_score, name=args.name,
                       running=running_cells(args))
    print(f"table: {out}", flush=True)
    return out


def parse(argv: list[str] | None) -> tuple[argparse.Namespace, list[Row], dict[str, Row]]:
    """The command line (errors: one line, exit status 2); ``args.hyper`` is ``--hyperparams`` parsed and
    ``args.budget`` its ``n_timesteps`` (None: each cell's recipe budget)."""
    from tasks.catalogue.configs import ALGOS
    from tasks.errors import Parser

    parser = Parser(prog="learning.py", description=(__doc__ or "").split("\n\n")[0],
                    formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--settings", nargs="*", default=None, help="rows or tasks of the matrix (default all)")
    parser.add_argument("--recipes", nargs="*", default=None, help="only these recipes")
    parser.add_argument("--matrix", type=Path, default=MATRIX_FILE)
    parser.add_argument("--algos", nargs="*", default=None, help="default each row's; any of " + ", ".join(ALGOS))
    parser.add_argument("--seeds", type=int, default=None, help="seeds 0 .. N-1 (default each row's)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--storage", default=None, help=f"the job queue's SQLAlchemy URL (or ${STORAGE_ENV}); "
                        "default SQLite <log-dir>/queue.db")
    parser.add_argument("--steps", type=int, default=None, help="every run's total env steps (default: the recipe's)")
    parser.add_argument("--episodes", type=int, default=EPISODES, help="held-out scoring episodes")
    parser.add_argument("--first-seed", type=int, default=FIRST_SEED)
    parser.add_argument("--eval-freq", type=int, default=EVAL_FREQ)
    parser.add_argument("--eval-episodes", type=int, default=EVAL_EPISODES)
    parser.add_argument("--log-dir", type=Path, default=LOG_DIR)
    parser.add_argument("--results", type=Path, default=RESULTS)
    parser.add_argument("--agents", type=Path, default=AGENTS)
    parser.add_argument("--name", default="learning", help="summary file stem (and the pages' folder)")
    parser.add_argument("--hyperparams", default=None, help="JSON dict over the zoo's (new runs only; tests)")
    parser.add_argument("--rerun", action="store_true", help="write Rerun recordings of the evaluations")
    parser.add_argument("--report-only", action="store_true", help="write the report from the runs there are")
    parser.add_argument("--no-score", action="store_true", help="with --report-only: do not score, list as such")
    parser.add_argument("--no-figures", action="store_true")
    parser.add_argument("--poll", type=float, default=5.0, help=argparse.SUPPRESS)
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    args.argv = [a for a in (argv if argv is not None else sys.argv[1:]) if a != "--worker"]
    all_rows = load_matrix(args.matrix)
    names = set(all_rows) | {r.task for r in all_rows.values()}
    unknown = [s for s in (args.settings or []) if s not in names]
    if unknown:
        parser.error(f"unknown row(s) or task(s) {unknown}; valid rows: {', '.join(all_rows)}")
    if args.episodes < 1 or (args.seeds is not None and args.seeds < 1) or args.workers < 1:
        parser.error("--episodes, --seeds and --workers must be >= 1")
    if args.steps is not None and args.steps < 1:
        parser.error(f"--steps (STEPS) is every run's total of env steps, an integer >= 1 (got {args.steps})")
    args.hyper = _hyper_arg(parser, args.hyperparams)
    args.budget = args.hyper.get("n_timesteps") if args.hyper else None
    bad = [a for a in (args.algos or []) if a not in ALGOS]
    if bad:
        parser.error(f"unknown algorithm(s) {bad}; valid: {', '.join(ALGOS)}")
    args.log_dir, args.results, args.agents = args.log_dir.resolve(), args.results.resolve(), args.agents.resolve()
    return args, selected_rows(args, all_rows), all_rows


def _hyper_arg(parser: argparse.ArgumentParser, text: str | None) -> dict[str, Any] | None:
    """``--hyperparams``: a JSON mapping whose ``n_timesteps``, when given, is an integer >= 1."""
    if text is None:
        return None
    try:
        hyper = json.loads(text)
    except json.JSONDecodeError as exc:
        parser.error(f"--hyperparams is not JSON: {exc}")
    if not isinstance(hyper, dict):
        parser.error(f"--hyperparams must be a JSON mapping (got {text!r})")
    steps = hyper.get("n_timesteps", 1)
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 1:
        parser.error(f"--hyperparams n_timesteps must be an integer >= 1 (got {steps!r})")
    return hyper


def main(argv: list[str] | None = None) -> int:
    """The scheduler, ``--report-only`` or one worker (``--worker``); a corrupt references file is one line and
    exit status 2."""
    args, rows, all_rows = parse(argv)
    try:
        if args.worker:
            parent = os.environ.get(PARENT_ENV)
            if parent:
                die_with_parent(int(parent))
            return work(args, rows)
        code = schedule(args, rows) if not args.report_only else 0
        if code < 128:  # not after a signal: the report (it may score) waits for the next run
            report(args, rows, all_rows)
        return code
    except RecordError as exc:
        print(f"learning.py: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
