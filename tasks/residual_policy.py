"""The import path of :mod:`tasks.policies.residual_policy` before ``tasks/`` was grouped into subpackages (issue 28).

SB3 saves a model's policy class by its import path, so the agents and run folders saved before the move name
``tasks.residual_policy``; this module keeps them loading. New code imports :mod:`tasks.policies.residual_policy`.
"""

from tasks.policies.residual_policy import ResidualSACPolicy, ResidualTD3Policy  # noqa: F401
