"""Full 6D pose task of one frame (a foot's sole site, a hand), world-aligned error."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from walker_sim.ik.configuration import Configuration, frame_id
from walker_sim.ik.exceptions import TargetNotSetError
from walker_sim.ik.task import Task

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


class FrameTask(Task):
    """Regulate the pose of a frame in the world; error coordinates are LOCAL_WORLD_ALIGNED.

    e = [p - p*, log3(R R*^T)]: the frame origin's position error in world axes [m], then the
    rotation vector, in world axes, that takes the target orientation onto the frame's [rad].
    J = [J_lin; Jlog3(R R*^T) (R R*^T)^T J_ang], with (J_lin, J_ang) Pinocchio's
    LOCAL_WORLD_ALIGNED frame Jacobian: world-axes velocity of the frame origin, world angular
    velocity. World axes make per-axis costs meaningful (e.g. a stiffer vertical swing-foot cost).

    Use it for a stance foot (target = where it stands; the task pins the floating base) and for a
    swing foot (target moved every tick, with its velocity as feed-forward).
    """

    def __init__(
        self,
        model: pin.Model,
        frame: str | int,
        position_cost: float | Sequence[float] = 1.0,
        orientation_cost: float | Sequence[float] = 1.0,
        gain: float = 1.0,
        name: str | None = None,
    ) -> None:
        self.frame = frame_id(model, frame)
        cost = np.concatenate(
            [
                np.broadcast_to(np.asarray(position_cost, dtype=float), (3,)),
                np.broadcast_to(np.asarray(orientation_cost, dtype=float), (3,)),
            ]
        )
        super().__init__(name or model.frames[self.frame].name, 6, cost, gain)
        self.target_position_in_world = np.zeros(3)
        self.target_rotation_in_world = np.eye(3)
        self._target_rotation_t = np.eye(3)  # R*^T, kept contiguous for the per-tick product
        self._has_target = False
        self._error = np.zeros(6)
        self._error_lin = self._error[:3]
        self._error_rot = self._error[3:]
        self._x = np.eye(3)
        self._m = np.eye(3)
        self._jac_rot = np.zeros((3, model.nv))

    def set_target(
        self, world_T_target: pin.SE3, velocity_in_world: np.ndarray | None = None
    ) -> None:
        """Set the target pose (copied) and optionally its (linear, angular) world velocity."""
        self.set_target_pose(world_T_target.translation, world_T_target.rotation, velocity_in_world)

    def set_target_pose(
        self,
        position_in_world: np.ndarray,
        rotation_in_world: np.ndarray,
        velocity_in_world: np.ndarray | None = None,
    ) -> None:
        """Set the target position [m], rotation matrix and optional 6D velocity [m/s, rad/s]."""
        self.target_position_in_world[:] = position_in_world
        self.target_rotation_in_world[:] = rotation_in_world
        self._target_rotation_t[:] = self.target_rotation_in_world.T
        self._set_target_velocity(velocity_in_world)
        self._has_target = True

    def set_target_position(
        self, position_in_world: np.ndarray, linear_velocity_in_world: np.ndarray | None = None
    ) -> None:
        """Move only the target position [m] (and its velocity [m/s]); orientation kept."""
        self.target_position_in_world[:] = position_in_world
        if linear_velocity_in_world is None:
            self._set_target_velocity(None)
        else:
            self._set_target_velocity(np.concatenate([linear_velocity_in_world, np.zeros(3)]))

    def set_target_from_configuration(self, configuration: Configuration) -> None:
        """Target the frame's current pose, at rest."""
        placement = configuration.frame_placement(self.frame)
        self.set_target_pose(placement.translation, placement.rotation)

    def _check_target(self) -> None:
        if not self._has_target:
            raise TargetNotSetError(f"FrameTask {self.name!r}: set_target() was never called")

    def compute_error(self, configuration: Configuration) -> np.ndarray:
        return self.compute_error_and_jacobian(configuration)[0]

    def compute_jacobian(self, configuration: Configuration) -> np.ndarray:
        return self.compute_error_and_jacobian(configuration)[1]

    def compute_error_and_jacobian(
        self, configuration: Configuration
    ) -> tuple[np.ndarray, np.ndarray]:
        self._check_target()
        position, rotation = configuration.frame_pose_in_world(self.frame)
        x = self._x
        np.dot(rotation, self._target_rotation_t, out=x)
        np.subtract(position, self.target_position_in_world, out=self._error_lin)
        self._error_rot[:] = pin.log3(x)
        jac = configuration.frame_jacobian(self.frame, _LWA)
        np.dot(pin.Jlog3(x), x.T, out=self._m)
        np.dot(self._m, jac[3:], out=self._jac_rot)
        jac[3:] = self._jac_rot
        return self._error, jac
