"""Evaluation and reports.

- :mod:`~tasks.evaluation.evaluate`: the one evaluation harness (RL models and classical controllers scored
  the same way; the normalised score);
- :mod:`~tasks.evaluation.aggregate`: rliable's aggregates over seeds (IQM, intervals, probability of
  improvement);
- :mod:`~tasks.evaluation.report`: learning curves and sweep reports (``make report``);
- :mod:`~tasks.evaluation.compare`: one task's algorithms, recipes or runs on one figure (``make compare``);
- :mod:`~tasks.evaluation.view`: a run's Rerun recordings in the viewer (``make view``).

The learning benchmark (``make learn``) is its own package, :mod:`tasks.learning`.
"""
