"""The classical controllers by name: what ``make baseline CONTROLLER=...``, DAgger's ``expert`` and the residual
recipes' ``teacher`` name. Each value builds a fresh controller with the protocol ``reset(env)`` then
``action = controller(obs)`` on the env it was reset on."""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

from magman_env.control.allocation import CoilForceAllocator
from magman_env.control.coverage import SpectralCoverageController
from magman_env.control.hierarchy import ArrangementPlanner, GradientFlowPlanner
from magman_env.control.pid import PIDController
from magman_env.control.planners import ArrangementController, BrownianController, GradientFlowController

CONTROLLERS: dict[str, Callable[[], Any]] = {
    "pid": PIDController,
    "gradient": GradientFlowController,
    # mixing: a planned arrangement of both colours, each ball sent to a place of its own (issue 27)
    "arrangement": ArrangementController,
    "waypoints": BrownianController,
    "allocator": CoilForceAllocator,
    # a planner: its action is a displacement (0.025 m/N x a), for the no-dynamics and the hierarchical tasks
    "planner": GradientFlowPlanner,
    # the planned arrangement as a planner (a displacement toward each ball's place): mixing-hier, mixing-nodyn
    "arrangement-planner": ArrangementPlanner,
    "smc": SpectralCoverageController,
    # SMC with an Ornstein-Uhlenbeck heading perturbation per ball (less alike paths, a little less coverage)
    "smc-wander": functools.partial(SpectralCoverageController, wander=1.0, wander_time=0.5),
}


def make_controller(name: str) -> Any:
    """A fresh controller called ``name``; ``ValueError`` listing the valid names otherwise."""
    if name not in CONTROLLERS:
        raise ValueError(f"unknown controller {name!r}; valid: {', '.join(CONTROLLERS)}")
    return CONTROLLERS[name]()
