"""Orientation-only task of one frame (pelvis, torso), world-aligned error."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from walker_sim.ik.configuration import Configuration, frame_id
from walker_sim.ik.exceptions import TargetNotSetError
from walker_sim.ik.task import Task

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


class OrientationTask(Task):
    """Regulate the orientation of a frame in the world.

    e = log3(R R*^T), the rotation vector in world axes taking the target orientation onto the
    frame's [rad]; J = Jlog3(R R*^T) (R R*^T)^T J_ang, J_ang the world angular Jacobian (rows 3:6
    of Pinocchio's LOCAL_WORLD_ALIGNED frame Jacobian). Costs are per world axis (roll about x,
    pitch about y, yaw about z near the upright pose).
    """

    def __init__(
        self,
        model: pin.Model,
        frame: str | int,
        cost: float | Sequence[float] = 1.0,
        gain: float = 1.0,
        name: str | None = None,
    ) -> None:
        self.frame = frame_id(model, frame)
        super().__init__(
            name or f"{model.frames[self.frame].name}_orientation",
            3,
            np.asarray(cost, dtype=float),
            gain,
        )
        self.target_rotation_in_world = np.eye(3)
        self._target_rotation_t = np.eye(3)
        self._has_target = False
        self._error = np.zeros(3)
        self._x = np.eye(3)
        self._m = np.eye(3)
        self._jacobian = np.zeros((3, model.nv))

    def set_target(
        self, rotation_in_world: np.ndarray, angular_velocity_in_world: np.ndarray | None = None
    ) -> None:
        """Set the target rotation matrix (copied) and optionally its world angular velocity."""
        self.target_rotation_in_world[:] = rotation_in_world
        self._target_rotation_t[:] = self.target_rotation_in_world.T
        self._set_target_velocity(angular_velocity_in_world)
        self._has_target = True

    def set_target_from_configuration(self, configuration: Configuration) -> None:
        """Target the frame's current orientation, at rest."""
        self.set_target(configuration.frame_pose_in_world(self.frame)[1])

    def _check_target(self) -> None:
        if not self._has_target:
            raise TargetNotSetError(f"OrientationTask {self.name!r}: set_target() was never called")

    def compute_error(self, configuration: Configuration) -> np.ndarray:
        return self.compute_error_and_jacobian(configuration)[0]

    def compute_jacobian(self, configuration: Configuration) -> np.ndarray:
        return self.compute_error_and_jacobian(configuration)[1]

    def compute_error_and_jacobian(
        self, configuration: Configuration
    ) -> tuple[np.ndarray, np.ndarray]:
        self._check_target()
        x = self._x
        np.dot(configuration.frame_pose_in_world(self.frame)[1], self._target_rotation_t, out=x)
        self._error[:] = pin.log3(x)
        jac = configuration.frame_jacobian(self.frame, _LWA)
        np.dot(pin.Jlog3(x), x.T, out=self._m)
        np.dot(self._m, jac[3:], out=self._jacobian)
        return self._error, self._jacobian
