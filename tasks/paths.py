"""The repository's folders that the experiment layer reads and writes, named once (the package lives at
``<root>/tasks``; a run's own folders are :mod:`tasks.training.run_folder`'s)."""

from __future__ import annotations

from pathlib import Path

#: the repository root (where ``Makefile``, ``zoo_configs/`` and ``benchmarks/`` are)
ROOT = Path(__file__).resolve().parent.parent
#: shipped agents, ``<task>/<recipe>/<algo>/`` (:func:`tasks.training.agent.agent_dir`)
AGENTS_DIR = ROOT / "benchmarks" / "agents"
#: committed benchmark tables, figures and records
RESULTS_DIR = ROOT / "benchmarks" / "results"
#: the RL Zoo hyperparameter files (``zoo_configs/<algo>.yml``, ``zoo_configs/recipes/<recipe>/<algo>.yml``)
CONFIG_DIR = ROOT / "zoo_configs"
