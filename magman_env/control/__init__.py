"""Classical references usable without RL: PID position control, force-to-current allocation, the shaping,
mixing and Brownian-motion controllers built on them (gradient flow, a planned arrangement, random waypoints,
spectral multiscale coverage), and the planner hierarchy (a displacement action held while the PID and the
allocator track it)."""

from magman_env.control.allocation import CurrentAllocator, ForceToCurrent
from magman_env.control.coverage import SpectralCoverageController
from magman_env.control.hierarchy import GradientFlowPlanner, HierarchicalAction
from magman_env.control.pid import PIDController
from magman_env.control.planners import ArrangementController, BrownianController, GradientFlowController

__all__ = ["ArrangementController", "BrownianController", "CurrentAllocator", "ForceToCurrent",
           "GradientFlowController", "GradientFlowPlanner", "HierarchicalAction", "PIDController",
           "SpectralCoverageController"]
