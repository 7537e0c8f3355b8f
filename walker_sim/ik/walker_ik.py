"""The Walker's whole-body IK: its task set, limits and weights, wired to the robot module's ids."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from walker_sim.ik.com_task import ComTask
from walker_sim.ik.frame_task import FrameTask
from walker_sim.ik.limits import ConfigurationLimit, VelocityLimit
from walker_sim.ik.orientation_task import OrientationTask
from walker_sim.ik.posture_task import PostureTask
from walker_sim.ik.solver import PERSISTENT_OSQP
from walker_sim.ik.wbik import IntegrationMode, WholeBodyIK
from walker_sim.robot.walker import WalkerModel


class WalkerIKParams(BaseModel):
    """Weights, gains and limits of the Walker IK (defaults in one place; unknown keys rejected).

    Costs are per error unit ([cost]/m, [cost]/rad): a stance foot at 100 makes a 0.1 mm slip
    cost as much as a 1 cm posture deviation at 1.
    """

    model_config = ConfigDict(frozen=True, extra="forbid")

    dt_s: float = Field(default=1e-3, gt=0.0, description="IK period [s]")
    com_cost: float = Field(default=100.0, ge=0.0, description="CoM position [cost/m]")
    foot_position_cost: float = Field(default=100.0, ge=0.0, description="sole position [cost/m]")
    foot_orientation_cost: float = Field(
        default=30.0, ge=0.0, description="sole orientation [cost/rad]"
    )
    pelvis_orientation_cost: float = Field(default=10.0, ge=0.0, description="pelvis [cost/rad]")
    posture_cost: float = Field(default=0.1, ge=0.0, description="every joint [cost/rad]")
    task_gain: float = Field(
        default=1.0, gt=0.0, le=1.0, description="error fraction removed per tick"
    )
    posture_gain: float = Field(
        default=0.05, gt=0.0, le=1.0, description="posture fraction per tick"
    )
    damping: float = Field(default=1e-6, ge=0.0, description="Tikhonov weight on |v|^2")
    max_joint_velocity_rad_s: float = Field(default=10.0, gt=0.0, description="every joint [rad/s]")
    limit_gain: float = Field(
        default=0.5, gt=0.0, le=1.0, description="position-limit approach gain"
    )
    max_position_error_m: float = Field(
        default=2e-3, gt=0.0, description="CoM/foot error fed back per tick, clamped [m]"
    )
    max_orientation_error_rad: float = Field(
        default=2e-2, gt=0.0, description="orientation error fed back per tick, clamped [rad]"
    )
    max_posture_error_rad: float = Field(
        default=0.2, gt=0.0, description="posture error fed back per tick, clamped [rad]"
    )
    limit_margin_rad: float = Field(
        default=0.01, ge=0.0, description="kept from each joint limit [rad]"
    )


@dataclass(frozen=True, eq=False)
class WalkerTasks:
    """The Walker's IK tasks; set their targets each tick, then call WholeBodyIK.step()."""

    com: ComTask
    left_foot: FrameTask
    right_foot: FrameTask
    pelvis: OrientationTask
    posture: PostureTask

    @property
    def feet(self) -> tuple[FrameTask, FrameTask]:
        return (self.left_foot, self.right_foot)

    def all(self) -> list[Any]:
        return [self.com, self.left_foot, self.right_foot, self.pelvis, self.posture]


def make_walker_ik(
    walker: WalkerModel,
    q0_pin: np.ndarray,
    params: WalkerIKParams | None = None,
    mode: IntegrationMode | str = IntegrationMode.REFERENCE,
    solver: str = PERSISTENT_OSQP,
    fallback_solver: str | None = "daqp",
) -> tuple[WholeBodyIK, WalkerTasks]:
    """The Walker IK started at q0_pin (Pinocchio order), every target set to hold that pose.

    Tasks: CoM (world), both soles (6D, world-aligned), pelvis orientation (world), posture (every
    joint, towards q0). Limits: joint ranges with a margin, and |v| <= max_joint_velocity_rad_s.
    A tick the primary backend cannot solve is re-solved by `fallback_solver` (counted in
    ik.solver.fallback_count); None makes it raise IKSolveError instead.
    """
    p = params if params is not None else WalkerIKParams()
    model = walker.pin_model
    tasks = WalkerTasks(
        com=ComTask(cost=p.com_cost, gain=p.task_gain),
        left_foot=FrameTask(
            model,
            walker.left_foot.sole_frame_id,
            p.foot_position_cost,
            p.foot_orientation_cost,
            p.task_gain,
            name="left_foot",
        ),
        right_foot=FrameTask(
            model,
            walker.right_foot.sole_frame_id,
            p.foot_position_cost,
            p.foot_orientation_cost,
            p.task_gain,
            name="right_foot",
        ),
        pelvis=OrientationTask(
            model, walker.pelvis_frame_id, p.pelvis_orientation_cost, p.task_gain, name="pelvis"
        ),
        posture=PostureTask(model, p.posture_cost, p.posture_gain),
    )
    limits = [
        ConfigurationLimit(model, gain=p.limit_gain, margin=p.limit_margin_rad),
        VelocityLimit(model, max_velocity=p.max_joint_velocity_rad_s),
    ]
    ik = WholeBodyIK(
        model,
        tasks.all(),
        limits,
        dt=p.dt_s,
        mode=mode,
        damping=p.damping,
        solver=solver,
        q0=q0_pin,
        fallback_solver=fallback_solver if fallback_solver != solver else None,
    )
    tasks.com.set_max_feedback_error(p.max_position_error_m)
    for foot in tasks.feet:
        foot.set_max_feedback_error(
            [p.max_position_error_m] * 3 + [p.max_orientation_error_rad] * 3
        )
    tasks.pelvis.set_max_feedback_error(p.max_orientation_error_rad)
    tasks.posture.set_max_feedback_error(p.max_posture_error_rad)
    for task in tasks.all():
        task.set_target_from_configuration(ik.configuration)
    return ik, tasks
