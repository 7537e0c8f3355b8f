"""State estimate of the full-body robot from what a real Walker measures.

Inputs: the pelvis IMU orientation and gyro, the joint encoders (position and velocity) and the
ankle force/torque sensors. Outputs: CoM position and velocity, capture point, measured ZMP, all
in the world frame.

Kinematics are anchored on the foot that carries the load: its world position is latched when it
becomes the anchor (from the chain through the previous anchor) and the pelvis position follows
from the leg's forward kinematics with the IMU orientation. The pelvis linear velocity comes from
the anchor foot not moving: J_foot v = 0 solved for the free-flyer linear velocity. The anchor is
chosen from the measured foot forces, not from the plan: at an early touchdown the planned stance
foot can be lifted off the ground, and a velocity estimate tied to it then jumps by decimetres per
second. It changes only when the other foot carries `anchor_switch_ratio` times more. The ZMP is the
force-weighted centre of pressure of the loaded feet: p = (-tau_y, tau_x) / f_z about each sole
centre, in the sole frame, moved into the world with the estimated sole pose.

Quaternions: MuJoCo's IMU gives (w, x, y, z); Pinocchio's configuration holds (x, y, z, w).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from walker_sim.core import small_linalg
from walker_sim.robot.walker import FREE_NQ, WalkerModel

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


@dataclass
class StateEstimate:
    """One tick's state; arrays are updated in place by the estimator."""

    com_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    com_vel_m_s: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    cp_xy_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    zmp_xy_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    zmp_valid: bool = False
    foot_force_z_n: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    total_force_z_n: float = 0.0
    pelvis_position_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    sole_position_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros((2, 3)))
    sole_rotation: NDArray[np.float64] = field(
        default_factory=lambda: np.tile(np.eye(3), (2, 1, 1))
    )
    """(2, 3, 3): each sole's orientation in the world (columns: its x, y, z axes)."""

    def copy_from(self, other: StateEstimate) -> None:
        self.com_m[:] = other.com_m
        self.com_vel_m_s[:] = other.com_vel_m_s
        self.cp_xy_m[:] = other.cp_xy_m
        self.zmp_xy_m[:] = other.zmp_xy_m
        self.zmp_valid = other.zmp_valid
        self.foot_force_z_n[:] = other.foot_force_z_n
        self.total_force_z_n = other.total_force_z_n
        self.pelvis_position_m[:] = other.pelvis_position_m
        self.sole_position_m[:] = other.sole_position_m
        self.sole_rotation[:] = other.sole_rotation


def zmp_from_wrenches(
    wrenches_in_sole: NDArray[np.float64],
    sole_positions_m: NDArray[np.float64],
    sole_rotations: NDArray[np.float64],
    min_force_n: float,
    out_xy_m: NDArray[np.float64],
) -> tuple[bool, float]:
    """Force-weighted CoP of the feet in the world (x, y); returns (valid, total f_z [N]).

    `wrenches_in_sole` (2, 6): ground wrench on each foot about its sole centre, sole frame.
    A foot carrying less than `min_force_n` is skipped.
    """
    total = 0.0
    px = py = 0.0
    for i in range(2):
        fz = float(wrenches_in_sole[i, 2])
        if fz < min_force_n:
            continue
        local_x = -float(wrenches_in_sole[i, 4]) / fz
        local_y = float(wrenches_in_sole[i, 3]) / fz
        rot = sole_rotations[i]
        wx = sole_positions_m[i, 0] + rot[0, 0] * local_x + rot[0, 1] * local_y
        wy = sole_positions_m[i, 1] + rot[1, 0] * local_x + rot[1, 1] * local_y
        px += fz * wx
        py += fz * wy
        total += fz
    if total <= 0.0:
        return False, 0.0
    out_xy_m[0] = px / total
    out_xy_m[1] = py / total
    return True, total


class KinematicEstimator:
    """IMU + encoders + foot F/T, anchored on the stance foot."""

    def __init__(
        self,
        robot: WalkerModel,
        omega_per_s: float,
        min_foot_force_n: float = 20.0,
        anchor_switch_ratio: float = 1.5,
    ):
        self._robot = robot
        self._model = robot.pin_model
        self._data = self._model.createData()
        self._omega = omega_per_s
        self._min_force = min_foot_force_n
        self._switch_ratio = anchor_switch_ratio
        self._q = pin.neutral(self._model)
        self._v = np.zeros(self._model.nv)
        self._sole_frames = [foot.sole_frame_id for foot in robot.feet]
        imu_in_pelvis = self._model.frames[robot.imu_frame_id].placement
        self._imu_rot_in_pelvis = imu_in_pelvis.rotation.copy()
        self._anchor_foot = 1
        self._anchor_world_m = np.zeros(3)
        self._has_estimate = False
        self._wrenches = np.zeros((2, 6))
        self._rot = np.zeros(9)
        self.estimate = StateEstimate()

    @property
    def anchor_foot(self) -> int:
        return self._anchor_foot

    def reset(self, anchor_foot: int, anchor_sole_world_m: NDArray[np.float64]) -> None:
        """Anchor on `anchor_foot` (0 left, 1 right) with its sole centre at the given position."""
        self._anchor_foot = anchor_foot
        self._anchor_world_m[:] = anchor_sole_world_m
        self._has_estimate = False  # no sole positions to re-anchor from before the first update

    def switch_anchor(self, new_anchor_foot: int) -> None:
        """Re-anchor on another foot at the position the current estimate gives it."""
        if new_anchor_foot == self._anchor_foot:
            return
        self._anchor_world_m[:] = self.estimate.sole_position_m[new_anchor_foot]
        self._anchor_foot = new_anchor_foot

    def update(self, data: mujoco.MjData) -> StateEstimate:
        robot, model, pdata, q, v = self._robot, self._model, self._data, self._q, self._v
        est = self.estimate
        # Pelvis orientation from the IMU: R_pelvis = R_imu R_imu_in_pelvis^T.
        quat = robot.imu_quat_wxyz(data)
        mujoco.mju_quat2Mat(self._rot, quat)
        rot_pelvis = self._rot.reshape(3, 3) @ self._imu_rot_in_pelvis.T
        quat_xyzw = pin.Quaternion(rot_pelvis).coeffs()
        q[0:3] = 0.0
        q[3:7] = quat_xyzw
        q[FREE_NQ:] = robot.joint_positions(data)
        v[3:6] = self._imu_rot_in_pelvis @ robot.imu_gyro(data)
        v[6:] = robot.joint_velocities(data)
        v[0:3] = 0.0
        for i in range(2):
            robot.foot_wrench_in_sole(data, i, self._wrenches[i])
        other = 1 - self._anchor_foot
        f_anchor, f_other = self._wrenches[self._anchor_foot, 2], self._wrenches[other, 2]
        if (
            self._has_estimate
            and f_other > self._min_force
            and f_other > self._switch_ratio * f_anchor
        ):
            self.switch_anchor(other)

        pin.forwardKinematics(model, pdata, q)
        anchor_frame = self._sole_frames[self._anchor_foot]
        anchor_at_origin = pin.updateFramePlacement(model, pdata, anchor_frame).translation
        q[0:3] = self._anchor_world_m - anchor_at_origin
        # Stance foot at rest: J_lin(base) v_base = -J_lin(rest) v_rest, LOCAL_WORLD_ALIGNED.
        jac = pin.computeFrameJacobian(model, pdata, q, anchor_frame, _LWA)
        rhs = -(jac[0:3, 3:] @ v[3:])
        v[0:3] = small_linalg.solve(jac[0:3, 0:3], rhs)
        pin.centerOfMass(model, pdata, q, v)
        est.com_m[:] = pdata.com[0]
        est.com_vel_m_s[:] = pdata.vcom[0]
        est.cp_xy_m[:] = est.com_m[0:2] + est.com_vel_m_s[0:2] / self._omega
        est.pelvis_position_m[:] = q[0:3]
        for i, frame in enumerate(self._sole_frames):
            placement = pin.updateFramePlacement(model, pdata, frame)
            est.sole_position_m[i] = placement.translation
            est.sole_rotation[i] = placement.rotation
        est.foot_force_z_n[:] = self._wrenches[:, 2]
        self._has_estimate = True
        est.zmp_valid, est.total_force_z_n = zmp_from_wrenches(
            self._wrenches, est.sole_position_m, est.sole_rotation, self._min_force, est.zmp_xy_m
        )
        return est


class GroundTruth:
    """The same quantities read off the simulator (for comparison, or as the controller's input)."""

    def __init__(
        self,
        robot: WalkerModel,
        omega_per_s: float,
        floor_geom_id: int,
        foot_geom_ids: tuple[int, int],
    ) -> None:
        self._robot = robot
        self._omega = omega_per_s
        self._floor = floor_geom_id
        self._foot_geoms = foot_geom_ids
        self._root_body = robot.pelvis_body_id
        self._force = np.zeros(6)
        self._frame = np.zeros(9)
        self.estimate = StateEstimate()

    def update(self, model: mujoco.MjModel, data: mujoco.MjData) -> StateEstimate:
        est = self.estimate
        mujoco.mj_subtreeVel(model, data)  # subtree_linvel is stale after mj_step otherwise
        est.com_m[:] = data.subtree_com[self._root_body]
        est.com_vel_m_s[:] = data.subtree_linvel[self._root_body]
        est.cp_xy_m[:] = est.com_m[0:2] + est.com_vel_m_s[0:2] / self._omega
        est.pelvis_position_m[:] = data.xpos[self._root_body]
        for i, foot in enumerate(self._robot.feet):
            est.sole_position_m[i] = data.site_xpos[foot.sole_site_id]
            est.sole_rotation[i] = data.site_xmat[foot.sole_site_id].reshape(3, 3)
        est.foot_force_z_n[:] = 0.0
        total = px = py = 0.0
        for i in range(data.ncon):
            contact = data.contact[i]
            fz = _floor_force_z_n(model, data, i, self._floor, self._force)
            if fz <= 0.0:
                continue
            total += fz
            px += fz * float(contact.pos[0])
            py += fz * float(contact.pos[1])
            other = contact.geom2 if contact.geom1 == self._floor else contact.geom1
            for j, geom in enumerate(self._foot_geoms):
                if other == geom:
                    est.foot_force_z_n[j] += fz
        est.total_force_z_n = total
        est.zmp_valid = total > 0.0
        if est.zmp_valid:
            est.zmp_xy_m[0] = px / total
            est.zmp_xy_m[1] = py / total
        return est

    def foot_floor_force_z_n(self, model: mujoco.MjModel, data: mujoco.MjData, foot: int) -> float:
        """World-z force [N] that the floor puts on foot ``foot`` (0 left, 1 right) now: the
        per-foot sum of :meth:`update`, without the rest of it (0: the foot touches nothing)."""
        geom = self._foot_geoms[foot]
        total = 0.0
        for i in range(data.ncon):
            contact = data.contact[i]
            if geom not in (contact.geom1, contact.geom2):
                continue
            fz = _floor_force_z_n(model, data, i, self._floor, self._force)
            if fz > 0.0:
                total += fz
        return total


def _floor_force_z_n(
    model: mujoco.MjModel, data: mujoco.MjData, i: int, floor_geom_id: int, buf: NDArray[np.float64]
) -> float:
    """World-z force [N] of contact `i` on the body touching the floor (0 if the contact is not
    with the floor); `buf` is a 6-vector scratch for mj_contactForce."""
    contact = data.contact[i]
    if floor_geom_id not in (contact.geom1, contact.geom2):
        return 0.0
    mujoco.mj_contactForce(model, data, i, buf)
    # Normal force on the robot, world z component (frame rows: normal, tangents).
    f_world = contact.frame.reshape(3, 3).T @ buf[0:3]
    sign = 1.0 if contact.geom1 == floor_geom_id else -1.0
    return sign * float(f_world[2])
