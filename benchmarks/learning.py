"""The learning benchmark (issues 14 and 28): the task x recipe x algorithm x seed matrix of
``benchmarks/learning_matrix.yml``, trained by workers sharing one job queue (:mod:`tasks.sweeps.scheduler`), scored by
the evaluation harness on held-out episodes, reported as ``benchmarks/results/learning.md`` (the summary) and one
page per task under ``benchmarks/results/learning/``. See ``docs/learning-benchmark.md``.

Run: ``make learn [TASKS="position shaping"] [RECIPES="scratch dagger"] [ALGOS="sac ddpg"] [SEEDS=3] [WORKERS=2]
[STEPS=N] [STORAGE=URL]``, or ``.venv/bin/python benchmarks/learning.py --settings ... --recipes ... --workers 2``;
``--report-only`` writes the report from whatever runs and records exist; ``--worker`` is one worker (another
machine's, with the same ``--storage`` / ``MAGMAN_STORAGE``). The code is the package :mod:`tasks.learning`.
"""

from __future__ import annotations

from tasks.learning.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
