"""Checks of a Walker MJCF: its figures, its keyframes, and MuJoCo and Pinocchio agreeing on it.

:func:`inspect_model` measures everything and lists the problems it found; :func:`check_model`
raises ModelError naming every problem. A model that cannot be loaded at all (a missing sole site,
a joint without limits, ...) raises ModelError from :func:`walker_sim.robot.walker.load_walker`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from walker_sim.errors import ModelError
from walker_sim.robot import names
from walker_sim.robot.walker import (
    FREE_NQ,
    WalkerModel,
    keyframe_qpos,
    load_walker,
    q_pin_from_mj,
)

# A keyframe foot must rest on z = 0 and be flat to within this [m].
FOOT_PLACEMENT_TOLERANCE_M = 0.0005
# MuJoCo and Pinocchio must agree to within these.
MASS_TOLERANCE_KG = 1e-9
POSITION_TOLERANCE_M = 1e-9
ROTATION_TOLERANCE = 1e-9
JACOBIAN_TOLERANCE = 1e-8


@dataclass(frozen=True)
class JointRow:
    """One actuated joint and its position actuator."""

    name: str
    axis: tuple[float, float, float]  # in the parent body frame
    lower_rad: float
    upper_rad: float
    armature_kg_m2: float
    damping_n_m_s: float
    actuator: str
    kp_n_m_per_rad: float
    kv_n_m_s_per_rad: float
    torque_limit_n_m: float


@dataclass(frozen=True)
class SensorRow:
    name: str
    kind: str  # MuJoCo sensor type, e.g. "force"
    attached_to: str  # site or joint name
    dim: int


@dataclass(frozen=True)
class FootPlacement:
    """A foot in a keyframe. Heights are of the four sole corners above z = 0 [m]."""

    foot: str
    sole_position_m: tuple[float, float, float]
    lowest_corner_m: float
    highest_corner_m: float


@dataclass(frozen=True)
class KeyframeFigures:
    name: str
    com_m: tuple[float, float, float]
    hip_height_m: float  # mean height of the two hip centres
    pelvis_height_m: float
    feet: tuple[FootPlacement, FootPlacement]


@dataclass(frozen=True)
class Agreement:
    """Largest MuJoCo-vs-Pinocchio differences over ``n_configurations`` random configurations."""

    n_configurations: int
    mass_kg: float
    com_m: float
    sole_position_m: float
    sole_rotation: float  # max abs difference of rotation matrix entries
    sole_jacobian: float  # max abs difference of the sole Jacobians, MuJoCo's qvel convention


@dataclass(frozen=True)
class ModelReport:
    mjcf_path: Path
    total_mass_kg: float
    height_m: float  # top of the highest geom above the soles, all joints at zero
    leg_length_m: float  # hip centre to ankle centre, all joints at zero
    hip_to_sole_m: float  # hip centre to the sole, all joints at zero
    foot_length_m: float
    foot_width_m: float
    keyframes: tuple[KeyframeFigures, ...]
    joints: tuple[JointRow, ...]
    sensors: tuple[SensorRow, ...]
    agreement: Agreement
    problems: tuple[str, ...]

    @property
    def ok(self) -> bool:
        return not self.problems


def _geom_top_z(model: mujoco.MjModel, data: mujoco.MjData) -> float:
    top = -np.inf
    for g in range(model.ngeom):
        rot_z = data.geom_xmat[g].reshape(3, 3)[2]  # world z of each geom axis
        center, half = model.geom_aabb[g][:3], model.geom_aabb[g][3:]
        top = max(top, data.geom_xpos[g][2] + rot_z @ center + np.abs(rot_z) @ half)
    return float(top)


def _sole_corners_z(walker: WalkerModel, data: mujoco.MjData, foot: int) -> np.ndarray:
    """World heights of the four bottom corners of the foot box."""
    box = walker.feet[foot].geom_id
    hx, hy, hz = walker.mj_model.geom_size[box]
    rot = data.geom_xmat[box].reshape(3, 3)
    corners = np.array([[sx * hx, sy * hy, -hz] for sx in (-1, 1) for sy in (-1, 1)])
    return data.geom_xpos[box][2] + corners @ rot[2]


def _joint_table(walker: WalkerModel) -> tuple[JointRow, ...]:
    m = walker.mj_model
    rows = []
    actuator_of = {int(i): a for a, i in enumerate(walker.ctrl_from_qpos_index)}
    for i, name in enumerate(walker.actuated_joint_names):
        j = m.joint(name)
        a = actuator_of[i]
        rows.append(
            JointRow(
                name=name,
                axis=tuple(float(x) for x in m.jnt_axis[j.id]),  # type: ignore[arg-type]
                lower_rad=float(m.jnt_range[j.id][0]),
                upper_rad=float(m.jnt_range[j.id][1]),
                armature_kg_m2=float(m.dof_armature[m.jnt_dofadr[j.id]]),
                damping_n_m_s=float(m.dof_damping[m.jnt_dofadr[j.id]]),
                actuator=m.actuator(a).name,
                kp_n_m_per_rad=float(m.actuator_gainprm[a][0]),
                kv_n_m_s_per_rad=float(-m.actuator_biasprm[a][2]),
                torque_limit_n_m=float(
                    max(abs(m.actuator_forcerange[a][0]), abs(m.actuator_forcerange[a][1]))
                    if m.actuator_forcelimited[a]
                    else np.inf
                ),
            )
        )
    return tuple(rows)


def _sensor_table(model: mujoco.MjModel) -> tuple[SensorRow, ...]:
    rows = []
    for s in range(model.nsensor):
        obj_type = mujoco.mjtObj(int(model.sensor_objtype[s]))
        obj_name = mujoco.mj_id2name(model, obj_type, int(model.sensor_objid[s])) or ""
        kind = mujoco.mjtSensor(int(model.sensor_type[s])).name.removeprefix("mjSENS_").lower()
        rows.append(SensorRow(model.sensor(s).name, kind, obj_name, int(model.sensor_dim[s])))
    return tuple(rows)


def _keyframe_figures(
    walker: WalkerModel, data: mujoco.MjData, key: str, problems: list[str]
) -> KeyframeFigures:
    m = walker.mj_model
    data.qpos[:] = keyframe_qpos(walker, key)
    mujoco.mj_forward(m, data)
    hips = [m.body(b).id for b in names.HIP_BODIES]
    feet = []
    for i, ft in enumerate(walker.feet):
        corners = _sole_corners_z(walker, data, i)
        low, high = float(corners.min()), float(corners.max())
        feet.append(
            FootPlacement(
                foot=ft.names.body,
                sole_position_m=tuple(float(x) for x in data.site_xpos[ft.sole_site_id]),  # type: ignore[arg-type]
                lowest_corner_m=low,
                highest_corner_m=high,
            )
        )
        tol_mm = FOOT_PLACEMENT_TOLERANCE_M * 1e3
        if low < -FOOT_PLACEMENT_TOLERANCE_M:
            problems.append(
                f"keyframe {key!r}: {ft.names.body} sinks {-low * 1e3:.2f} mm into the ground "
                f"(lowest sole corner at z = {low * 1e3:.2f} mm; allowed +-{tol_mm:g} mm)"
            )
        elif low > FOOT_PLACEMENT_TOLERANCE_M:
            problems.append(
                f"keyframe {key!r}: {ft.names.body} floats {low * 1e3:.2f} mm above the ground "
                f"(allowed +-{tol_mm:g} mm)"
            )
        if high - low > FOOT_PLACEMENT_TOLERANCE_M:
            problems.append(
                f"keyframe {key!r}: {ft.names.body} is not flat: its sole corners span "
                f"{(high - low) * 1e3:.2f} mm in height (allowed {tol_mm:g} mm)"
            )
    return KeyframeFigures(
        name=key,
        com_m=tuple(float(x) for x in data.subtree_com[0]),  # type: ignore[arg-type]
        hip_height_m=float(np.mean([data.xpos[h][2] for h in hips])),
        pelvis_height_m=float(data.xpos[walker.pelvis_body_id][2]),
        feet=(feet[0], feet[1]),
    )


def random_configuration(walker: WalkerModel, rng: np.random.Generator) -> np.ndarray:
    """A MuJoCo qpos with a random pelvis pose and joints uniform within their limits."""
    qpos = np.empty(walker.mj_model.nq)
    qpos[0:3] = rng.uniform(-1.0, 1.0, 3) + np.array([0.0, 0.0, 1.0])
    quat = rng.standard_normal(4)
    qpos[3:7] = quat / np.linalg.norm(quat)
    qpos[FREE_NQ:] = rng.uniform(walker.joint_lower_rad, walker.joint_upper_rad)
    return qpos


def compare_libraries(walker: WalkerModel, n_configurations: int = 20, seed: int = 0) -> Agreement:
    """Largest differences between MuJoCo and Pinocchio in mass, CoM, sole poses and Jacobians.

    Pinocchio's Jacobian maps its v (free-flyer linear velocity in the pelvis frame) and MuJoCo's
    maps qvel (linear velocity in the world): J_mj = J_pin T with T = dv/dqvel = diag(R^T, I).
    """
    m, pm = walker.mj_model, walker.pin_model
    data, pdata = mujoco.MjData(m), pm.createData()
    rng = np.random.default_rng(seed)
    mass_err = abs(float(np.sum(m.body_mass)) - pin.computeTotalMass(pm))
    com_err = pos_err = rot_err = jac_err = 0.0
    jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    for _ in range(n_configurations):
        qpos = random_configuration(walker, rng)
        data.qpos[:] = qpos
        mujoco.mj_kinematics(m, data)
        mujoco.mj_comPos(m, data)
        q = q_pin_from_mj(qpos)
        com = pin.centerOfMass(pm, pdata, q)
        pin.computeJointJacobians(pm, pdata, q)
        pin.updateFramePlacements(pm, pdata)
        dv_dqvel = np.eye(m.nv)
        dv_dqvel[0:3, 0:3] = data.xmat[walker.pelvis_body_id].reshape(3, 3).T
        com_err = max(com_err, float(np.abs(com - data.subtree_com[0]).max()))
        for ft in walker.feet:
            placement = pdata.oMf[ft.sole_frame_id]
            pos_err = max(
                pos_err,
                float(np.abs(placement.translation - data.site_xpos[ft.sole_site_id]).max()),
            )
            rot_mj = data.site_xmat[ft.sole_site_id].reshape(3, 3)
            rot_err = max(rot_err, float(np.abs(placement.rotation - rot_mj).max()))
            mujoco.mj_jacSite(m, data, jacp, jacr, ft.sole_site_id)
            jac_pin = pin.getFrameJacobian(pm, pdata, ft.sole_frame_id, pin.LOCAL_WORLD_ALIGNED)
            jac_mj = np.vstack([jacp, jacr])
            jac_err = max(jac_err, float(np.abs(jac_mj - jac_pin @ dv_dqvel).max()))
    return Agreement(n_configurations, mass_err, com_err, pos_err, rot_err, jac_err)


def agreement_problems(agreement: Agreement) -> list[str]:
    checks = (
        ("total mass", agreement.mass_kg, MASS_TOLERANCE_KG, " kg"),
        ("CoM position", agreement.com_m, POSITION_TOLERANCE_M, " m"),
        ("sole-site position", agreement.sole_position_m, POSITION_TOLERANCE_M, " m"),
        ("sole-site rotation", agreement.sole_rotation, ROTATION_TOLERANCE, ""),
        ("sole-site Jacobian", agreement.sole_jacobian, JACOBIAN_TOLERANCE, ""),
    )
    return [
        f"MuJoCo and Pinocchio disagree on the {what}: {err:.3g}{unit} (allowed {tol:g})"
        for what, err, tol, unit in checks
        if not err <= tol
    ]


def _sole_site_problems(walker: WalkerModel) -> list[str]:
    """Each sole site must be at the centre of its foot box's bottom face."""
    m = walker.mj_model
    problems = []
    for ft in walker.feet:
        box = m.geom(ft.names.geom)
        if not np.allclose(m.geom_quat[box.id], [1, 0, 0, 0]) or not np.allclose(
            m.site_quat[ft.sole_site_id], [1, 0, 0, 0]
        ):
            problems.append(f"{ft.names.geom}: the foot box and sole site must be axis-aligned")
            continue
        bottom = m.geom_pos[box.id] - np.array([0.0, 0.0, m.geom_size[box.id][2]])
        offset = m.site_pos[ft.sole_site_id] - bottom
        if np.abs(offset).max() > 1e-9:
            problems.append(
                f"site {ft.names.sole_site!r} is {np.round(offset * 1e3, 3).tolist()} mm from the "
                f"centre of the bottom face of {ft.names.geom!r}; it must be at that centre"
            )
    return problems


def inspect_model(mjcf_path: Path | None = None, n_configurations: int = 20) -> ModelReport:
    """Measure the model and list its problems (raises ModelError only if it cannot be loaded)."""
    walker = load_walker(mjcf_path)
    m = walker.mj_model
    data = mujoco.MjData(m)
    problems: list[str] = []

    data.qpos[:] = m.qpos0
    mujoco.mj_forward(m, data)
    sole_z = min(float(data.site_xpos[ft.sole_site_id][2]) for ft in walker.feet)
    height = _geom_top_z(m, data) - sole_z
    hip = m.body(names.LEFT_HIP_BODY).id
    ankle_body = m.body_parentid[walker.left_foot.body_id]
    leg_length = float(np.linalg.norm(data.xpos[hip] - data.xpos[ankle_body]))
    hip_to_sole = float(data.xpos[hip][2]) - sole_z

    keyframes = tuple(_keyframe_figures(walker, data, k, problems) for k in names.KEYFRAMES)
    problems += _sole_site_problems(walker)
    agreement = compare_libraries(walker, n_configurations)
    problems += agreement_problems(agreement)
    half = walker.left_foot.sole_half_size_m
    return ModelReport(
        mjcf_path=walker.mjcf_path,
        total_mass_kg=walker.total_mass_kg,
        height_m=height,
        leg_length_m=leg_length,
        hip_to_sole_m=hip_to_sole,
        foot_length_m=float(2 * half[0]),
        foot_width_m=float(2 * half[1]),
        keyframes=keyframes,
        joints=_joint_table(walker),
        sensors=_sensor_table(m),
        agreement=agreement,
        problems=tuple(problems),
    )


def check_model(mjcf_path: Path | None = None, n_configurations: int = 20) -> ModelReport:
    """Like :func:`inspect_model`, but raise ModelError listing every problem found."""
    report = inspect_model(mjcf_path, n_configurations)
    if report.problems:
        raise ModelError(
            f"{report.mjcf_path}: the model check failed:\n  - " + "\n  - ".join(report.problems)
        )
    return report
