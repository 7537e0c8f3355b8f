"""Robot configuration q and its forward-kinematics cache, computed once per IK tick."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from walker_sim.ik.exceptions import FrameNotFoundError


def frame_id(model: pin.Model, frame: str | int) -> int:
    """Pinocchio frame index of `frame` (a name, or an index that is checked)."""
    if isinstance(frame, str):
        if not model.existFrame(frame):
            raise FrameNotFoundError(frame, [f.name for f in model.frames])
        return int(model.getFrameId(frame))
    if not 0 <= frame < model.nframes:
        raise FrameNotFoundError(str(frame), [f.name for f in model.frames])
    return int(frame)


def actuated_dofs(model: pin.Model) -> np.ndarray:
    """Tangent indices of every one-dof joint (all but the free flyer and multi-dof joints)."""
    dofs: list[int] = []
    for joint in model.joints[1:]:
        if joint.nv == 1:
            dofs.append(joint.idx_v)
    return np.asarray(dofs, dtype=np.int64)


class Configuration:
    """A configuration q of a Pinocchio model and the kinematics the IK tasks read at it.

    `update(q)` runs, once: joint placements and joint Jacobians (`computeJointJacobians`), frame
    placements, and the centre of mass with its Jacobian (`jacobianCenterOfMass`). Tasks then read
    the cache; nothing here recomputes kinematics. Tangent velocities v follow Pinocchio: the free
    flyer's linear and angular velocity are expressed in the base (local) frame.

    Quaternions in q are Pinocchio's (x, y, z, w) order.
    """

    def __init__(self, model: pin.Model, q: np.ndarray | None = None) -> None:
        self.model = model
        self.data = model.createData()
        self.q = pin.neutral(model) if q is None else np.array(q, dtype=float)
        self.tick = 0
        # Views into `data`: Pinocchio exposes its Eigen members as live numpy views, so these
        # follow every update without a lookup per tick.
        self._com = self.data.com[0]
        self._jcom = self.data.Jcom
        self._pose_views: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self.update(self.q)

    def update(self, q: np.ndarray) -> None:
        """Set q [Pinocchio order, quaternion (x, y, z, w)] and recompute the kinematics cache."""
        if q is not self.q:
            self.q[:] = q
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, self.q)
        pin.updateFramePlacements(model, data)
        pin.jacobianCenterOfMass(model, data, True)
        self.tick += 1

    @property
    def com_position_in_world(self) -> np.ndarray:
        """Centre of mass of the whole robot, world frame [m] (view into the cache)."""
        return self._com

    @property
    def com_jacobian(self) -> np.ndarray:
        """d com_position_in_world / d v, shape (3, nv) (view into the cache)."""
        return self._jcom

    def frame_placement(self, frame: int) -> pin.SE3:
        """Placement of frame `frame` in the world (world_T_frame)."""
        return self.data.oMf[frame]

    def frame_pose_in_world(self, frame: int) -> tuple[np.ndarray, np.ndarray]:
        """(position [m], rotation matrix) of `frame` in the world: live views, do not write."""
        views = self._pose_views.get(frame)
        if views is None:
            placement = self.data.oMf[frame]
            views = (placement.translation, placement.rotation)
            self._pose_views[frame] = views
        return views

    def frame_jacobian(self, frame: int, reference: pin.ReferenceFrame) -> np.ndarray:
        """Frame Jacobian (6, nv), rows (linear, angular), expressed in `reference`."""
        return pin.getFrameJacobian(self.model, self.data, frame, reference)

    def integrate(self, v: np.ndarray, dt: float) -> np.ndarray:
        """q (+) v dt on the configuration manifold: a new array, the cache is not changed."""
        return pin.integrate(self.model, self.q, v * dt)
