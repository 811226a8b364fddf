"""The learning benchmark, by concern: :mod:`~tasks.learning.matrix` (the rows of ``benchmarks/learning_matrix.yml``
and their cells), :mod:`~tasks.learning.records` (the committed per-run records, and residual RL's read as they
are), :mod:`~tasks.learning.runner` (one cell: train, resume or skip, score, record, ship),
:mod:`~tasks.learning.references` (the classical controllers' scores), :mod:`~tasks.learning.report` (the summary
and the task pages), :mod:`~tasks.learning.figures` and :mod:`~tasks.learning.cli` (the scheduler's command line;
the scheduling itself is :mod:`tasks.sweeps.scheduler`, shared with the sweeps). ``benchmarks/learning.py`` is the
script that runs it."""
