"""``python -m tasks.cli train --task position [--algo sac] [--seed 0] [--steps N] [--resume RUN]`` and
``python -m tasks.cli baseline --task position [--controller pid] [--episodes 20] [--coils]``."""

from __future__ import annotations

import sys

from tasks import evaluate, report, sweep, train


def main(argv: list[str] | None = None) -> None:
    argv = list(sys.argv[1:] if argv is None else argv)
    commands = {"train": train.main, "baseline": evaluate.main, "sweep": sweep.main,
                "sweep-worker": sweep.worker_main, "report": report.main}
    if not argv or argv[0] not in commands:
        raise SystemExit(f"usage: python -m tasks.cli {{{','.join(commands)}}} ...")
    commands[argv[0]](argv[1:])


if __name__ == "__main__":
    main()
