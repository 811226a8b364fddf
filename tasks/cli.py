"""The command line: ``python -m tasks.cli {train,baseline,sweep,sweep-worker,report,compare,view} ... [--debug]``.

``train --task position [--algo sac] [--seed 0] [--steps N] [--resume RUN] [--checkpoint 10000] [--threads 1]``,
``baseline --task position [--controller pid] [--episodes 20] [--coils]``,
``evaluate --agent FOLDER [--task T] [--episodes 20] [--first-seed 1000] [--param key=value ...]
[--n-objects 5,10,15]``,
``sweep --spec SPEC``, ``report --study NAME | --runs RUN ...``, ``view --run RUN [--web]`` or
``view --agent FOLDER``; ``compare --task TASK [--runs RUN ...] [--by algo|recipe|run] [--metric score|return|success]
[--out DIR]`` or ``compare --across-tasks`` (:mod:`tasks.evaluation.compare`); ``tasks [--full]`` and ``recipes``
print the catalogues as tables, ``readme [--write]`` checks (exit status 1 when stale) or regenerates the README's
generated tables (:mod:`tasks.catalogue.tables`).

Every error is one line on stderr naming the problem (and the valid values) with exit status 2, and leaves no
run folder behind; ``--debug`` shows the traceback instead. Ctrl-C in any command is one line
(``<command>: interrupted``) with exit status 130; ``train`` stopped by SIGTERM saves its checkpoint and exits
143 (by Ctrl-C, 130).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable

COMMANDS = ("train", "baseline", "evaluate", "sweep", "sweep-worker", "report", "compare", "view", "tasks", "recipes",
            "readme")


#: exit status of a command stopped by Ctrl-C (128 + SIGINT, as a shell reports it)
INTERRUPTED = 130


def _early_threads(argv: list[str]) -> None:
    """Give OpenMP its thread count before anything imports torch (``--threads N``, default 1); a
    :class:`~tasks.errors.UsageError` for a negative count."""
    from tasks.training.threads import DEFAULT_THREADS, thread_env

    threads = DEFAULT_THREADS
    for k, arg in enumerate(argv):
        value = arg.split("=", 1)[1] if arg.startswith("--threads=") else (
            argv[k + 1] if arg == "--threads" and k + 1 < len(argv) else None)
        if value is not None:
            try:
                threads = int(value)
            except ValueError:
                return  # the command's parser reports it
    os.environ.update(thread_env(threads))


def _command(name: str) -> Callable[[list[str]], None]:
    if name == "train":
        from tasks.training.train import main
    elif name == "baseline":
        from tasks.evaluation.evaluate import main
    elif name == "evaluate":
        from tasks.training.agent import main
    elif name == "sweep":
        from tasks.sweeps.sweep import main
    elif name == "sweep-worker":
        from tasks.sweeps.sweep import worker_main as main
    elif name == "report":
        from tasks.evaluation.report import main
    elif name == "compare":
        from tasks.evaluation.compare import main
    elif name == "tasks":
        from tasks.catalogue.tables import tasks_main as main
    elif name == "recipes":
        from tasks.catalogue.tables import recipes_main as main
    elif name == "readme":
        from tasks.catalogue.tables import readme_main as main
    else:
        from tasks.evaluation.view import main
    return main


def main(argv: list[str] | None = None) -> None:
    argv = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in argv
    argv = [a for a in argv if a != "--debug"]
    if not argv or argv[0] not in COMMANDS:
        print(f"usage: python -m tasks.cli {{{','.join(COMMANDS)}}} ... [--debug]"
              + (f"; unknown command {argv[0]!r}" if argv else ""), file=sys.stderr)
        raise SystemExit(2)
    try:
        _early_threads(argv[1:])
        _command(argv[0])(argv[1:])
    except SystemExit:
        raise
    except KeyboardInterrupt:
        if debug:
            raise
        print(f"\n{argv[0]}: interrupted", file=sys.stderr)
        raise SystemExit(INTERRUPTED) from None
    except Exception as exc:
        if debug:
            raise
        from tasks.errors import one_line

        print(f"{argv[0]}: error: {one_line(exc)}", file=sys.stderr)
        raise SystemExit(2) from None


if __name__ == "__main__":
    main()
