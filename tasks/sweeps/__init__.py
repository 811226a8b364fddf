"""Sweeps and scheduling.

- :mod:`~tasks.sweeps.sweep`: Optuna grids and searches, trials scored over seeds (``make sweep``);
- :mod:`~tasks.sweeps.scheduler`: the job queue in a shared database (SQLite or PostgreSQL) with claims and
  heartbeats, shared by the sweeps and the learning benchmark.
"""
