"""The project's seed conventions, in one place (the brief's protocol for honest learning results).

* Declared runs: training seeds :data:`DECLARED_SEEDS` (seed 0 shipped, chosen before the run).
* Held-out episodes: env seeds :data:`HELD_OUT_SEEDS` (the harness scores final models on 1000-1019); no training
  env, periodic evaluation or recorder is ever reset with one (:func:`tasks.training.train.env_seed`).
* Pilots: training seeds from :data:`PILOT_SEEDS_FROM` up, for choosing a recipe's settings; reports list them apart
  from the declared seeds and leave them out of the declared seeds' aggregates.
"""

from __future__ import annotations

#: the training seeds of a declared run (seed 0's model is the one shipped)
DECLARED_SEEDS = (0, 1, 2)
#: env seeds kept for scoring final models (``benchmarks/learning.py`` and ``make evaluate`` use 1000-1019)
HELD_OUT_SEEDS = range(1000, 2000)
#: training seeds from here are pilots
PILOT_SEEDS_FROM = 2000


def is_pilot(seed: int) -> bool:
    """Whether training seed ``seed`` is a pilot's (:data:`PILOT_SEEDS_FROM` and up)."""
    return int(seed) >= PILOT_SEEDS_FROM
