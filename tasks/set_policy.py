"""The import path of :mod:`tasks.policies.set_policy` before ``tasks/`` was grouped into subpackages (issue 28).

SB3 saves a model's policy class by its import path, so the agents and run folders saved before the move name
``tasks.set_policy``; this module keeps them loading. New code imports :mod:`tasks.policies.set_policy`.
"""

from tasks.policies.set_policy import SetSACPolicy, SetTD3Policy  # noqa: F401
