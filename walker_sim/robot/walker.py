"""The Walker in MuJoCo and in Pinocchio, read from the same MJCF file, and the maps between them.

Conventions at this boundary (the only place they are converted):

* Configuration. MuJoCo ``qpos`` = [pelvis position in world (3), pelvis quaternion (w, x, y, z),
  joint angles]; Pinocchio ``q`` = [pelvis position in world (3), quaternion (x, y, z, w), joint
  angles]. The joint angles are in the same order in both (checked at load).
* Velocity. MuJoCo's free-joint ``qvel`` = [linear velocity of the pelvis origin in the *world*
  frame, angular velocity in the *pelvis* frame]; Pinocchio's free-flyer ``v`` = [linear velocity of
  the pelvis origin in the *pelvis* frame, angular velocity in the *pelvis* frame]. So
  ``v[0:3] = R^T qvel[0:3]`` with ``R`` the pelvis orientation; the rest is equal.
* Actuators are not necessarily in qpos order: ``ctrl = q_joints[ctrl_from_qpos_index]``, built from
  ``actuator_trnid`` and ``jnt_qposadr``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from walker_sim.errors import ModelError
from walker_sim.robot import names
from walker_sim.shipped import CHECKOUT_ROOT

FREE_NQ = 7  # free-joint coordinates: position (3) + quaternion (4)
FREE_NV = 6  # free-joint velocities: linear (3) + angular (3)


def default_mjcf_path() -> Path:
    """The shipped model, ``<repo>/assets/walker/walker.xml`` (works from an editable checkout)."""
    return CHECKOUT_ROOT / "assets" / "walker" / "walker.xml"


@dataclass(frozen=True, eq=False)
class FootModel:
    """Ids and sensor addresses of one foot in both libraries."""

    names: names.FootNames
    body_id: int  # MuJoCo body
    geom_id: int  # MuJoCo geom (the sole box) in the robot-only model; scenes: Scene.foot_geom_ids
    sole_site_id: int  # MuJoCo site
    ft_site_id: int  # MuJoCo site of the force/torque sensor
    sole_frame_id: int  # Pinocchio frame of the sole site
    ft_frame_id: int  # Pinocchio frame of the force/torque site
    force_adr: slice  # into MjData.sensordata
    torque_adr: slice  # into MjData.sensordata
    ft_offset_in_sole_m: np.ndarray  # position of the F/T site in the sole frame [m], shape (3,)
    sole_half_size_m: np.ndarray  # half length (x) and half width (y) of the sole rectangle [m]
    mass_kg: float  # mass of the foot body, below the F/T sensor [kg]
    com_in_sole_m: np.ndarray  # foot CoM in the sole frame [m], shape (3,)


def sole_footprint_xy_m(data: mujoco.MjData, foot: FootModel) -> np.ndarray:
    """The sole rectangle of `foot` where MuJoCo has it, projected on the world ground plane
    (4, 2) [m], corners counter-clockwise."""
    return footprint_xy_m(
        data.site_xpos[foot.sole_site_id], data.site_xmat[foot.sole_site_id], foot
    )


def footprint_xy_m(sole_pos_m: np.ndarray, sole_xmat: np.ndarray, foot: FootModel) -> np.ndarray:
    """:func:`sole_footprint_xy_m` from the sole site's world position (3,) [m] and its rotation
    matrix (9,) row-major, as MuJoCo's ``site_xpos`` and ``site_xmat`` rows (or copies of them)."""
    centre = sole_pos_m
    rot = sole_xmat.reshape(3, 3)
    hx, hy = float(foot.sole_half_size_m[0]), float(foot.sole_half_size_m[1])
    local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
    return centre[:2] + local @ rot[:2, :2].T


@dataclass(frozen=True, eq=False)
class WalkerModel:
    """The Walker loaded into MuJoCo and Pinocchio from ``mjcf_path``.

    Joint vectors (``q_joints``) are always in :attr:`actuated_joint_names` order, which is both the
    MuJoCo qpos order and the Pinocchio configuration order.
    """

    mjcf_path: Path
    mj_model: mujoco.MjModel
    pin_model: pin.Model
    actuated_joint_names: tuple[str, ...]
    leg_joint_names: tuple[str, ...]
    arm_joint_names: tuple[str, ...]
    joint_qpos_adr: np.ndarray  # MuJoCo qpos address of each actuated joint
    joint_dof_adr: np.ndarray  # MuJoCo qvel address of each actuated joint
    leg_joint_index: np.ndarray  # positions of the leg joints in q_joints
    arm_joint_index: np.ndarray  # positions of the arm joints in q_joints
    ctrl_from_qpos_index: np.ndarray  # ctrl = q_joints[ctrl_from_qpos_index]
    qpos_from_ctrl_index: np.ndarray  # q_joints = ctrl[qpos_from_ctrl_index]
    joint_lower_rad: np.ndarray  # joint range lower bounds, q_joints order
    joint_upper_rad: np.ndarray  # joint range upper bounds, q_joints order
    pelvis_body_id: int
    pelvis_frame_id: int
    imu_site_id: int
    imu_frame_id: int
    feet: tuple[FootModel, FootModel]  # (left, right)
    imu_quat_adr: slice
    imu_gyro_adr: slice
    imu_acc_adr: slice
    joint_pos_adr: slice  # jointpos sensors, q_joints order
    joint_vel_adr: slice  # jointvel sensors, q_joints order
    total_mass_kg: float

    @property
    def left_foot(self) -> FootModel:
        return self.feet[0]

    @property
    def right_foot(self) -> FootModel:
        return self.feet[1]

    @property
    def n_joints(self) -> int:
        return len(self.actuated_joint_names)

    def ctrl_from_q_joints(self, q_joints: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """Actuator targets (MuJoCo ctrl order) for joint angles in q_joints order [rad]."""
        if out is None:
            return np.asarray(q_joints)[self.ctrl_from_qpos_index]
        np.take(q_joints, self.ctrl_from_qpos_index, out=out)
        return out

    def keyframe_qpos(self, name: str) -> np.ndarray:
        """MuJoCo qpos of keyframe ``name`` (a copy)."""
        return keyframe_qpos(self, name)

    def keyframe_ctrl(self, name: str) -> np.ndarray:
        """MuJoCo ctrl of keyframe ``name`` (a copy)."""
        return self.mj_model.key_ctrl[_keyframe_id(self.mj_model, name)].copy()

    # Sensors. Each returns a view into ``data.sensordata`` (no copy) unless stated.

    def imu_quat_wxyz(self, data: mujoco.MjData) -> np.ndarray:
        """IMU orientation in the world, quaternion (w, x, y, z)."""
        return data.sensordata[self.imu_quat_adr]

    def imu_gyro(self, data: mujoco.MjData) -> np.ndarray:
        """IMU angular velocity [rad/s] in the IMU frame."""
        return data.sensordata[self.imu_gyro_adr]

    def imu_acc(self, data: mujoco.MjData) -> np.ndarray:
        """IMU specific force [m/s^2] in the IMU frame (about +9.81 along world up at rest)."""
        return data.sensordata[self.imu_acc_adr]

    def joint_positions(self, data: mujoco.MjData) -> np.ndarray:
        """Measured joint angles [rad], q_joints (Pinocchio) order."""
        return data.sensordata[self.joint_pos_adr]

    def joint_velocities(self, data: mujoco.MjData) -> np.ndarray:
        """Measured joint velocities [rad/s], q_joints (Pinocchio) order."""
        return data.sensordata[self.joint_vel_adr]

    def foot_wrench_in_sole(
        self, data: mujoco.MjData, foot: int, out: np.ndarray | None = None
    ) -> np.ndarray:
        """Ground wrench on ``foot`` (0 left, 1 right) about the sole centre, in the sole frame.

        Returns (f_x, f_y, f_z, tau_x, tau_y, tau_z) [N, N m] in ``out`` (shape (6,)). The F/T
        sensor measures the wrench of the ankle link on the foot about the F/T site; the ground's
        wrench is its negative (up to the foot's own weight and inertia: ``FootModel.mass_kg`` and
        ``com_in_sole_m``), moved from the F/T site to the sole centre: tau_sole = tau_ft + r x f,
        r = F/T site in the sole frame.
        """
        ft = self.feet[foot]
        if out is None:
            out = np.empty(6)
        s = data.sensordata
        fa = ft.force_adr.start
        ta = ft.torque_adr.start
        fx, fy, fz = -s[fa], -s[fa + 1], -s[fa + 2]
        tx, ty, tz = -s[ta], -s[ta + 1], -s[ta + 2]
        rx, ry, rz = ft.ft_offset_in_sole_m
        out[0] = fx
        out[1] = fy
        out[2] = fz
        out[3] = tx + ry * fz - rz * fy
        out[4] = ty + rz * fx - rx * fz
        out[5] = tz + rx * fy - ry * fx
        return out


def _keyframe_id(model: mujoco.MjModel, name: str) -> int:
    key_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, name)
    if key_id < 0:
        valid = [model.key(i).name for i in range(model.nkey)]
        raise ModelError(f"no keyframe {name!r} in the model (keyframes: {', '.join(valid)})")
    return key_id


def keyframe_qpos(model: WalkerModel | mujoco.MjModel, name: str) -> np.ndarray:
    """MuJoCo qpos of keyframe ``name`` (a copy); raises ModelError naming the valid keyframes."""
    mj_model = model.mj_model if isinstance(model, WalkerModel) else model
    return mj_model.key_qpos[_keyframe_id(mj_model, name)].copy()


# Configuration and velocity maps. Both libraries have the free joint first and the actuated
# joints in the same order afterwards, so only the free-joint block differs.


def q_pin_from_mj(qpos_mj: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Pinocchio q from MuJoCo qpos: quaternion (w, x, y, z) -> (x, y, z, w)."""
    if out is None:
        out = np.empty_like(qpos_mj, dtype=float)
    out[0:3] = qpos_mj[0:3]
    out[3:6] = qpos_mj[4:7]
    out[6] = qpos_mj[3]
    out[FREE_NQ:] = qpos_mj[FREE_NQ:]
    return out


def qpos_mj_from_pin(q_pin: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """MuJoCo qpos from Pinocchio q: quaternion (x, y, z, w) -> (w, x, y, z)."""
    if out is None:
        out = np.empty_like(q_pin, dtype=float)
    out[0:3] = q_pin[0:3]
    out[3] = q_pin[6]
    out[4:7] = q_pin[3:6]
    out[FREE_NQ:] = q_pin[FREE_NQ:]
    return out


def _rotate(w: float, x: float, y: float, z: float, v: np.ndarray, out: np.ndarray) -> None:
    """out = R(q) v for a unit quaternion q = (w, x, y, z); out may not alias v."""
    # R v = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    cx = y * v[2] - z * v[1]
    cy = z * v[0] - x * v[2]
    cz = x * v[1] - y * v[0]
    out[0] = v[0] + 2.0 * (w * cx + y * cz - z * cy)
    out[1] = v[1] + 2.0 * (w * cy + z * cx - x * cz)
    out[2] = v[2] + 2.0 * (w * cz + x * cy - y * cx)


def v_pin_from_mj(
    qpos_mj: np.ndarray, qvel_mj: np.ndarray, out: np.ndarray | None = None
) -> np.ndarray:
    """Pinocchio v from MuJoCo qvel: the free-joint linear velocity world -> pelvis frame."""
    if out is None:
        out = np.empty_like(qvel_mj, dtype=float)
    w, x, y, z = qpos_mj[3:7]
    norm = np.sqrt(w * w + x * x + y * y + z * z)
    # R^T = R(conjugate quaternion)
    _rotate(w / norm, -x / norm, -y / norm, -z / norm, qvel_mj[0:3], out[0:3])
    out[3:] = qvel_mj[3:]
    return out


def qvel_mj_from_pin(
    q_pin: np.ndarray, v_pin: np.ndarray, out: np.ndarray | None = None
) -> np.ndarray:
    """MuJoCo qvel from Pinocchio v: the free-flyer linear velocity pelvis -> world frame."""
    if out is None:
        out = np.empty_like(v_pin, dtype=float)
    x, y, z, w = q_pin[3:7]
    norm = np.sqrt(w * w + x * x + y * y + z * z)
    _rotate(w / norm, x / norm, y / norm, z / norm, v_pin[0:3], out[0:3])
    out[3:] = v_pin[3:]
    return out


# Loading.


def _mj_id(model: mujoco.MjModel, obj: mujoco.mjtObj, name: str, path: Path) -> int:
    obj_id = mujoco.mj_name2id(model, obj, name)
    if obj_id < 0:
        kind = obj.name.removeprefix("mjOBJ_").lower()
        raise ModelError(f"{path}: the model has no {kind} named {name!r}")
    return int(obj_id)


def _pin_frame(model: pin.Model, name: str, path: Path) -> int:
    if not model.existFrame(name):
        raise ModelError(f"{path}: Pinocchio found no frame named {name!r}")
    return int(model.getFrameId(name))


def _sensor_slice(model: mujoco.MjModel, name: str, dim: int, path: Path) -> slice:
    sensor_id = _mj_id(model, mujoco.mjtObj.mjOBJ_SENSOR, name, path)
    if model.sensor_dim[sensor_id] != dim:
        raise ModelError(
            f"{path}: sensor {name!r} has dimension {model.sensor_dim[sensor_id]}, expected {dim}"
        )
    adr = int(model.sensor_adr[sensor_id])
    return slice(adr, adr + dim)


def _joint_sensor_slice(model: mujoco.MjModel, sensor_names: list[str], path: Path) -> slice:
    adrs = [_sensor_slice(model, n, 1, path).start for n in sensor_names]
    if adrs != list(range(adrs[0], adrs[0] + len(adrs))):
        raise ModelError(
            f"{path}: the sensors {sensor_names[0]!r}..{sensor_names[-1]!r} must be consecutive "
            "and in joint order"
        )
    return slice(adrs[0], adrs[0] + len(adrs))


def _load_mujoco(path: Path) -> mujoco.MjModel:
    if not path.is_file():
        raise ModelError(f"model file not found: {path}")
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except ValueError as exc:
        raise ModelError(f"{path}: MuJoCo cannot load the model: {exc}") from exc


def _load_pinocchio(path: Path) -> pin.Model:
    try:
        # The <freejoint> becomes Pinocchio's free flyer (named after it), first joint after the
        # universe; adding a root joint on top of it would double the floating base.
        model = pin.buildModelFromMJCF(str(path))
    except (RuntimeError, ValueError) as exc:
        raise ModelError(f"{path}: Pinocchio cannot load the model: {exc}") from exc
    if model.njoints < 2 or model.names[1] != names.ROOT_JOINT or model.joints[1].nq != FREE_NQ:
        raise ModelError(
            f"{path}: Pinocchio's first joint must be the free joint {names.ROOT_JOINT!r} "
            f"(found {list(model.names)[1:2]})"
        )
    return model


def _check_joint_order(mj_model: mujoco.MjModel, pin_model: pin.Model, path: Path) -> None:
    mj_joints = tuple(mj_model.joint(i).name for i in range(mj_model.njnt))
    expected = (names.ROOT_JOINT, *names.ACTUATED_JOINTS)
    if mj_joints != expected:
        raise ModelError(
            f"{path}: MuJoCo joints {mj_joints} differ from names.ACTUATED_JOINTS order {expected}"
        )
    if int(mj_model.jnt_type[0]) != int(mujoco.mjtJoint.mjJNT_FREE):
        raise ModelError(f"{path}: joint {names.ROOT_JOINT!r} must be a free joint")
    one_dof = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
    for j in range(1, mj_model.njnt):
        if int(mj_model.jnt_type[j]) not in one_dof:
            raise ModelError(f"{path}: joint {mj_joints[j]!r} must have one degree of freedom")
    pin_joints = tuple(pin_model.names)[1:]
    if pin_joints != expected:
        raise ModelError(f"{path}: Pinocchio joints {pin_joints} differ from MuJoCo's {expected}")
    if pin_model.nq != mj_model.nq or pin_model.nv != mj_model.nv:
        raise ModelError(
            f"{path}: nq/nv differ: Pinocchio {pin_model.nq}/{pin_model.nv}, "
            f"MuJoCo {mj_model.nq}/{mj_model.nv}"
        )


def _actuator_map(mj_model: mujoco.MjModel, joint_qpos_adr: np.ndarray, path: Path) -> np.ndarray:
    index_of_qpos_adr = {int(adr): i for i, adr in enumerate(joint_qpos_adr)}
    ctrl_from_qpos = np.empty(mj_model.nu, dtype=np.intp)
    for a in range(mj_model.nu):
        name = mj_model.actuator(a).name
        if int(mj_model.actuator_trntype[a]) != int(mujoco.mjtTrn.mjTRN_JOINT):
            raise ModelError(f"{path}: actuator {name!r} must drive a joint")
        qadr = int(mj_model.jnt_qposadr[mj_model.actuator_trnid[a, 0]])
        if qadr not in index_of_qpos_adr:
            raise ModelError(f"{path}: actuator {name!r} drives a joint that is not actuated")
        ctrl_from_qpos[a] = index_of_qpos_adr[qadr]
    if sorted(ctrl_from_qpos.tolist()) != list(range(len(joint_qpos_adr))):
        raise ModelError(f"{path}: every actuated joint needs exactly one actuator")
    return ctrl_from_qpos


def _load_foot(
    mj_model: mujoco.MjModel, pin_model: pin.Model, foot: names.FootNames, path: Path
) -> FootModel:
    mj = mujoco.mjtObj
    body_id = _mj_id(mj_model, mj.mjOBJ_BODY, foot.body, path)
    geom_id = _mj_id(mj_model, mj.mjOBJ_GEOM, foot.geom, path)
    sole_id = _mj_id(mj_model, mj.mjOBJ_SITE, foot.sole_site, path)
    ft_id = _mj_id(mj_model, mj.mjOBJ_SITE, foot.ft_site, path)
    for site_id, site in ((sole_id, foot.sole_site), (ft_id, foot.ft_site)):
        if mj_model.site_bodyid[site_id] != body_id:
            raise ModelError(f"{path}: site {site!r} must be on body {foot.body!r}")
    if not np.allclose(mj_model.site_quat[sole_id], mj_model.site_quat[ft_id], atol=1e-12):
        raise ModelError(f"{path}: sites {foot.sole_site!r} and {foot.ft_site!r} must be parallel")
    if int(mj_model.geom_type[geom_id]) != int(mujoco.mjtGeom.mjGEOM_BOX):
        raise ModelError(f"{path}: foot geom {foot.geom!r} must be a box")
    # Sole rotation in the foot body; the F/T offset is expressed in the sole frame.
    sole_rot = np.empty(9)
    mujoco.mju_quat2Mat(sole_rot, mj_model.site_quat[sole_id])
    offset = sole_rot.reshape(3, 3).T @ (mj_model.site_pos[ft_id] - mj_model.site_pos[sole_id])
    return FootModel(
        names=foot,
        body_id=body_id,
        geom_id=geom_id,
        sole_site_id=sole_id,
        ft_site_id=ft_id,
        sole_frame_id=_pin_frame(pin_model, foot.sole_site, path),
        ft_frame_id=_pin_frame(pin_model, foot.ft_site, path),
        force_adr=_sensor_slice(mj_model, foot.force_sensor, 3, path),
        torque_adr=_sensor_slice(mj_model, foot.torque_sensor, 3, path),
        ft_offset_in_sole_m=offset,
        sole_half_size_m=mj_model.geom_size[geom_id][0:2].copy(),
        mass_kg=float(mj_model.body_mass[body_id]),
        com_in_sole_m=sole_rot.reshape(3, 3).T
        @ (mj_model.body_ipos[body_id] - mj_model.site_pos[sole_id]),
    )


def load_walker(mjcf_path: Path | None = None) -> WalkerModel:
    """Load the Walker from ``mjcf_path`` (default: the shipped model) into MuJoCo and Pinocchio.

    Raises ModelError if either library cannot read the file, or a name from
    :mod:`walker_sim.robot.names` is missing, or the two disagree on the joint order.
    """
    path = (mjcf_path if mjcf_path is not None else default_mjcf_path()).resolve()
    mj_model = _load_mujoco(path)
    pin_model = _load_pinocchio(path)
    _check_joint_order(mj_model, pin_model, path)

    mj = mujoco.mjtObj
    joint_ids = [_mj_id(mj_model, mj.mjOBJ_JOINT, n, path) for n in names.ACTUATED_JOINTS]
    joint_qpos_adr = mj_model.jnt_qposadr[joint_ids].astype(np.intp)
    joint_dof_adr = mj_model.jnt_dofadr[joint_ids].astype(np.intp)
    for n, j in zip(names.ACTUATED_JOINTS, joint_ids, strict=True):
        if not mj_model.jnt_limited[j]:
            raise ModelError(f"{path}: actuated joint {n!r} has no range (limits)")
    ctrl_from_qpos = _actuator_map(mj_model, joint_qpos_adr, path)
    position = {n: i for i, n in enumerate(names.ACTUATED_JOINTS)}

    for key in names.KEYFRAMES:
        _keyframe_id(mj_model, key)

    return WalkerModel(
        mjcf_path=path,
        mj_model=mj_model,
        pin_model=pin_model,
        actuated_joint_names=names.ACTUATED_JOINTS,
        leg_joint_names=names.LEG_JOINTS,
        arm_joint_names=names.ARM_JOINTS,
        joint_qpos_adr=joint_qpos_adr,
        joint_dof_adr=joint_dof_adr,
        leg_joint_index=np.array([position[n] for n in names.LEG_JOINTS], dtype=np.intp),
        arm_joint_index=np.array([position[n] for n in names.ARM_JOINTS], dtype=np.intp),
        ctrl_from_qpos_index=ctrl_from_qpos,
        qpos_from_ctrl_index=np.argsort(ctrl_from_qpos).astype(np.intp),
        joint_lower_rad=mj_model.jnt_range[joint_ids, 0].copy(),
        joint_upper_rad=mj_model.jnt_range[joint_ids, 1].copy(),
        pelvis_body_id=_mj_id(mj_model, mj.mjOBJ_BODY, names.PELVIS_BODY, path),
        pelvis_frame_id=_pin_frame(pin_model, names.PELVIS_BODY, path),
        imu_site_id=_mj_id(mj_model, mj.mjOBJ_SITE, names.IMU_SITE, path),
        imu_frame_id=_pin_frame(pin_model, names.IMU_SITE, path),
        feet=(
            _load_foot(mj_model, pin_model, names.LEFT_FOOT, path),
            _load_foot(mj_model, pin_model, names.RIGHT_FOOT, path),
        ),
        imu_quat_adr=_sensor_slice(mj_model, names.IMU_QUAT_SENSOR, 4, path),
        imu_gyro_adr=_sensor_slice(mj_model, names.IMU_GYRO_SENSOR, 3, path),
        imu_acc_adr=_sensor_slice(mj_model, names.IMU_ACC_SENSOR, 3, path),
        joint_pos_adr=_joint_sensor_slice(
            mj_model, [names.joint_pos_sensor(n) for n in names.ACTUATED_JOINTS], path
        ),
        joint_vel_adr=_joint_sensor_slice(
            mj_model, [names.joint_vel_sensor(n) for n in names.ACTUATED_JOINTS], path
        ),
        total_mass_kg=float(np.sum(mj_model.body_mass)),
    )
