"""Whole-body differential IK: tasks give errors and Jacobians, limits give QP constraints, the
solver stacks them into one QP per tick (persistent OSQP by default) and WholeBodyIK integrates
the answer on the configuration manifold."""

from walker_sim.ik.com_task import ComTask
from walker_sim.ik.configuration import Configuration
from walker_sim.ik.exceptions import FrameNotFoundError, IKInputError, IKSolveError
from walker_sim.ik.frame_task import FrameTask
from walker_sim.ik.limits import BoxLimit, ConfigurationLimit, LinearLimit, VelocityLimit
from walker_sim.ik.orientation_task import OrientationTask
from walker_sim.ik.posture_task import PostureTask
from walker_sim.ik.solver import IKProblem, IKSolver, IKTiming
from walker_sim.ik.task import Task
from walker_sim.ik.wbik import IntegrationMode, WholeBodyIK

__all__ = [
    "BoxLimit",
    "ComTask",
    "Configuration",
    "ConfigurationLimit",
    "FrameNotFoundError",
    "FrameTask",
    "IKInputError",
    "IKProblem",
    "IKSolveError",
    "IKSolver",
    "IKTiming",
    "IntegrationMode",
    "LinearLimit",
    "OrientationTask",
    "PostureTask",
    "Task",
    "VelocityLimit",
    "WholeBodyIK",
]
