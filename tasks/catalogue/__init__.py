"""Catalogue and recipes: what is solved and how it is learned.

- :mod:`~tasks.catalogue.tasks`: the task catalogue (env id, env parameters, wrappers, metric), registered as
  ``MagManTask/<task>-v0`` on import (``--gym-packages tasks.catalogue.tasks`` for rl_zoo3);
- :mod:`~tasks.catalogue.recipes`: the recipes (scratch, residual, dagger, ...) and each task's default one;
- :mod:`~tasks.catalogue.configs`: the RL Zoo hyperparameter files (``zoo_configs/``), read and validated;
- :mod:`~tasks.catalogue.demo_spec`: the zoo key ``demonstrations`` as data;
- :mod:`~tasks.catalogue.legacy`: the names of the catalogue before tasks and recipes were split;
- :mod:`~tasks.catalogue.tables`: the tables generated from the catalogues (``make tasks``, ``make recipes``,
  the README's).

The package itself imports nothing, so reading a zoo file does not load torch or SB3.
"""
