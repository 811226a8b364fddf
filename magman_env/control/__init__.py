"""Classical references usable without RL: PID position control, force-to-current allocation, and the
shaping, mixing and Brownian-motion controllers built on them."""

from magman_env.control.allocation import CurrentAllocator, ForceToCurrent
from magman_env.control.pid import PIDController
from magman_env.control.planners import BrownianController, GradientFlowController

__all__ = ["BrownianController", "CurrentAllocator", "ForceToCurrent", "GradientFlowController", "PIDController"]
