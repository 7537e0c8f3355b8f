"""The Walker model: figures, and MuJoCo and Pinocchio agreeing on it through the robot module."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from walker_sim.errors import ModelError
from walker_sim.robot import names
from walker_sim.robot.model_check import inspect_model, random_configuration
from walker_sim.robot.walker import (
    WalkerModel,
    default_mjcf_path,
    keyframe_qpos,
    load_walker,
    q_pin_from_mj,
    qpos_mj_from_pin,
    qvel_mj_from_pin,
    v_pin_from_mj,
)

N_CONFIGURATIONS = 100


@pytest.fixture(scope="module")
def walker() -> WalkerModel:
    return load_walker()


@pytest.fixture(scope="module")
def configurations(walker: WalkerModel) -> list[tuple[np.ndarray, np.ndarray]]:
    """(qpos, qvel) pairs: random pelvis poses and joints within their limits."""
    rng = np.random.default_rng(20260101)
    return [
        (random_configuration(walker, rng), rng.standard_normal(walker.mj_model.nv))
        for _ in range(N_CONFIGURATIONS)
    ]


def _forward(walker: WalkerModel, qpos: np.ndarray, qvel: np.ndarray):
    m, pm = walker.mj_model, walker.pin_model
    data, pdata = mujoco.MjData(m), pm.createData()
    data.qpos[:] = qpos
    data.qvel[:] = qvel
    mujoco.mj_forward(m, data)
    q, v = q_pin_from_mj(qpos), v_pin_from_mj(qpos, qvel)
    pin.forwardKinematics(pm, pdata, q, v)
    pin.computeJointJacobians(pm, pdata, q)
    pin.updateFramePlacements(pm, pdata)
    return data, pdata, q, v


def test_total_mass_agrees(walker: WalkerModel) -> None:
    assert abs(pin.computeTotalMass(walker.pin_model) - walker.total_mass_kg) < 1e-12


def test_com_agrees_at_random_configurations(walker, configurations) -> None:
    pm = walker.pin_model
    for i, (qpos, qvel) in enumerate(configurations):
        data, pdata, q, _ = _forward(walker, qpos, qvel)
        com = pin.centerOfMass(pm, pdata, q)
        np.testing.assert_allclose(com, data.subtree_com[0], rtol=0, atol=1e-9, err_msg=f"#{i}")


@pytest.mark.parametrize("site", [names.LEFT_FOOT.sole_site, names.RIGHT_FOOT.sole_site, "imu"])
def test_site_poses_and_jacobians_agree(walker, configurations, site: str) -> None:
    m, pm = walker.mj_model, walker.pin_model
    site_id = m.site(site).id
    frame_id = pm.getFrameId(site)
    for i, (qpos, qvel) in enumerate(configurations):
        data, pdata, _, v = _forward(walker, qpos, qvel)
        placement = pdata.oMf[frame_id]
        msg = f"{site} at configuration #{i}"
        np.testing.assert_allclose(
            placement.translation, data.site_xpos[site_id], rtol=0, atol=1e-9, err_msg=msg
        )
        rot_mj = data.site_xmat[site_id].reshape(3, 3)
        angle_rad = np.linalg.norm(pin.log3(placement.rotation.T @ rot_mj))
        assert angle_rad < 1e-9, msg

        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        mujoco.mj_jacSite(m, data, jacp, jacr, site_id)
        jac_pin = pin.getFrameJacobian(pm, pdata, frame_id, pin.LOCAL_WORLD_ALIGNED)
        # J_mj qvel = J_pin v with v = v_pin_from_mj(qvel): J_mj = J_pin dv/dqvel
        dv_dqvel = np.column_stack([v_pin_from_mj(qpos, e) for e in np.eye(m.nv)])
        np.testing.assert_allclose(
            np.vstack([jacp, jacr]), jac_pin @ dv_dqvel, rtol=0, atol=1e-8, err_msg=msg
        )
        # and the site velocity itself, from each library's own velocity
        vel = pin.getFrameVelocity(pm, pdata, frame_id, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(vel.linear, jacp @ qvel, rtol=0, atol=1e-8, err_msg=msg)
        np.testing.assert_allclose(vel.angular, jacr @ qvel, rtol=0, atol=1e-8, err_msg=msg)


def test_free_flyer_velocity_is_body_frame_in_pinocchio(walker, configurations) -> None:
    m = walker.mj_model
    pelvis = walker.pelvis_body_id
    for qpos, qvel in configurations[:10]:
        data, _, _, v = _forward(walker, qpos, qvel)
        local = np.zeros(6)  # (angular, linear) of the pelvis frame, in the pelvis frame
        mujoco.mj_objectVelocity(m, data, mujoco.mjtObj.mjOBJ_XBODY, pelvis, local, 1)
        np.testing.assert_allclose(v[0:3], local[3:6], atol=1e-12)
        np.testing.assert_allclose(v[3:6], local[0:3], atol=1e-12)
        # MuJoCo's own convention: linear velocity in the world frame
        world = np.zeros(6)
        mujoco.mj_objectVelocity(m, data, mujoco.mjtObj.mjOBJ_XBODY, pelvis, world, 0)
        np.testing.assert_allclose(qvel[0:3], world[3:6], atol=1e-12)


def test_configuration_maps_round_trip(configurations) -> None:
    for qpos, qvel in configurations:
        q = q_pin_from_mj(qpos)
        np.testing.assert_array_equal(q[3:7], [qpos[4], qpos[5], qpos[6], qpos[3]])
        np.testing.assert_array_equal(qpos_mj_from_pin(q), qpos)
        v = v_pin_from_mj(qpos, qvel)
        np.testing.assert_allclose(qvel_mj_from_pin(q, v), qvel, atol=1e-12)


def test_map_outputs_can_be_preallocated(configurations) -> None:
    qpos, qvel = configurations[0]
    out = np.empty_like(qpos)
    assert q_pin_from_mj(qpos, out) is out
    v_out = np.empty_like(qvel)
    assert v_pin_from_mj(qpos, qvel, v_out) is v_out


def test_joint_names_and_limits_agree(walker: WalkerModel) -> None:
    pm, m = walker.pin_model, walker.mj_model
    assert tuple(pm.names)[2:] == names.ACTUATED_JOINTS
    assert walker.actuated_joint_names == names.ACTUATED_JOINTS
    np.testing.assert_array_equal(pm.lowerPositionLimit[7:], walker.joint_lower_rad)
    np.testing.assert_array_equal(pm.upperPositionLimit[7:], walker.joint_upper_rad)
    for name in names.ACTUATED_JOINTS:
        joint = m.joint(name)
        assert m.jnt_limited[joint.id], name
        assert pm.idx_qs[pm.getJointId(name)] == m.jnt_qposadr[joint.id]


def test_drive_parameters_agree(walker: WalkerModel) -> None:
    pm, m = walker.pin_model, walker.mj_model
    dofs = walker.joint_dof_adr
    np.testing.assert_array_equal(pm.armature[6:], m.dof_armature[dofs])
    np.testing.assert_array_equal(pm.damping[6:], m.dof_damping[dofs])
    # Pinocchio's effort limit (from actuatorfrcrange) is the position actuator's force range
    joint_ids = [m.joint(n).id for n in walker.actuated_joint_names]
    np.testing.assert_array_equal(pm.effortLimit[6:], m.jnt_actfrcrange[joint_ids, 1])
    forcerange = m.actuator_forcerange[walker.qpos_from_ctrl_index]
    np.testing.assert_array_equal(forcerange, m.jnt_actfrcrange[joint_ids])


def test_ctrl_map_follows_actuator_order_not_joint_order(tmp_path: Path) -> None:
    text = default_mjcf_path().read_text()
    start, end = text.index("<actuator>") + len("<actuator>"), text.index("</actuator>")
    lines = [line for line in text[start:end].splitlines() if line.strip()]
    shuffled = text[:start] + "\n" + "\n".join(reversed(lines)) + "\n  " + text[end:]
    path = tmp_path / "walker_reversed_actuators.xml"
    path.write_text(shuffled)
    walker = load_walker(path)
    m = walker.mj_model
    n = walker.n_joints
    np.testing.assert_array_equal(walker.ctrl_from_qpos_index, np.arange(n)[::-1])
    q_joints = np.linspace(-0.1, 0.1, n)
    ctrl = walker.ctrl_from_q_joints(q_joints)
    for a in range(m.nu):
        qadr = m.jnt_qposadr[m.actuator_trnid[a, 0]]
        assert ctrl[a] == q_joints[qadr - 7], m.actuator(a).name
    np.testing.assert_array_equal(ctrl[walker.qpos_from_ctrl_index], q_joints)
    out = np.empty(n)
    assert walker.ctrl_from_q_joints(q_joints, out) is out
    np.testing.assert_array_equal(out, ctrl)


@pytest.mark.parametrize("key", names.KEYFRAMES)
def test_keyframe_ctrl_holds_the_keyframe_joints(walker: WalkerModel, key: str) -> None:
    qpos = keyframe_qpos(walker, key)
    np.testing.assert_array_equal(walker.keyframe_ctrl(key), walker.ctrl_from_q_joints(qpos[7:]))
    q_pin = next(c.data() for c in walker.pin_model.referenceConfigurations if c.key() == key)
    np.testing.assert_allclose(q_pin, q_pin_from_mj(qpos), atol=1e-12)


def test_unknown_keyframe_names_the_valid_ones(walker: WalkerModel) -> None:
    with pytest.raises(ModelError, match=r"^no keyframe 'crouch' in the model \(keyframes: "):
        keyframe_qpos(walker, "crouch")


def test_sensor_readers_match_the_state(walker: WalkerModel, configurations) -> None:
    qpos, qvel = configurations[3]
    data, _, _, v = _forward(walker, qpos, qvel)
    np.testing.assert_allclose(walker.joint_positions(data), qpos[7:], atol=1e-12)
    np.testing.assert_allclose(walker.joint_velocities(data), qvel[6:], atol=1e-12)
    # the IMU site sits at the pelvis origin with the pelvis axes
    np.testing.assert_allclose(walker.imu_quat_wxyz(data), qpos[3:7], atol=1e-12)
    np.testing.assert_allclose(walker.imu_gyro(data), v[3:6], atol=1e-12)
    assert np.shares_memory(walker.joint_positions(data), data.sensordata)


def test_every_name_resolves(walker: WalkerModel) -> None:
    m = walker.mj_model
    obj = mujoco.mjtObj
    lookups = [(obj.mjOBJ_BODY, b) for b in (names.PELVIS_BODY, names.TORSO_BODY, names.HEAD_BODY)]
    lookups += [(obj.mjOBJ_BODY, b) for b in names.HIP_BODIES]
    lookups += [(obj.mjOBJ_ACTUATOR, a) for a in names.ACTUATORS]
    lookups += [(obj.mjOBJ_SITE, names.IMU_SITE), (obj.mjOBJ_JOINT, names.ROOT_JOINT)]
    for foot in names.FEET:
        lookups += [(obj.mjOBJ_BODY, foot.body), (obj.mjOBJ_GEOM, foot.geom)]
        lookups += [(obj.mjOBJ_SITE, foot.sole_site), (obj.mjOBJ_SITE, foot.ft_site)]
        lookups += [(obj.mjOBJ_SENSOR, foot.force_sensor), (obj.mjOBJ_SENSOR, foot.torque_sensor)]
    for key in names.KEYFRAMES:
        lookups.append((obj.mjOBJ_KEY, key))
    missing = [name for kind, name in lookups if mujoco.mj_name2id(m, kind, name) < 0]
    assert missing == []


def test_every_body_has_explicit_inertia() -> None:
    text = default_mjcf_path().read_text()
    assert 'inertiafromgeom="false"' in text
    assert text.count("<body ") == text.count("<inertial ")


def test_one_joint_per_body_and_hip_axes_intersect(walker: WalkerModel) -> None:
    m = walker.mj_model
    assert max(np.bincount(m.jnt_bodyid)) == 1
    data = mujoco.MjData(m)
    mujoco.mj_forward(m, data)
    for side in names.SIDES:
        anchors = [data.xanchor[m.joint(f"{side}_hip_{a}").id] for a in ("yaw", "roll", "pitch")]
        np.testing.assert_allclose(anchors[0], anchors[1], atol=1e-12)
        np.testing.assert_allclose(anchors[0], anchors[2], atol=1e-12)


@pytest.fixture(scope="module")
def report():
    return inspect_model(n_configurations=2)


class TestFigures:
    """The paper's Walker (Sec. IV.B): 46 kg, 1.35 m, leg 0.7 m, foot 0.2275 x 0.17 m, hip 0.77."""

    def test_mass_height_leg_and_foot(self, report) -> None:
        assert report.total_mass_kg == pytest.approx(46.0, abs=0.5)
        assert report.height_m == pytest.approx(1.35, abs=0.01)
        assert report.leg_length_m == pytest.approx(0.70, abs=0.005)
        assert report.foot_length_m == pytest.approx(0.2275, abs=1e-9)
        assert report.foot_width_m == pytest.approx(0.17, abs=1e-9)

    def test_keyframes(self, report) -> None:
        figures = {k.name: k for k in report.keyframes}
        walk = figures[names.KEYFRAME_WALK_READY]
        assert walk.hip_height_m == pytest.approx(0.77, abs=0.005)
        for key in figures.values():
            assert 0.6 <= key.com_m[2] <= 0.7, key.name
            left, right = key.feet
            assert left.sole_position_m[1] == pytest.approx(0.1025, abs=1e-6)
            assert right.sole_position_m[1] == pytest.approx(-0.1025, abs=1e-6)
            for foot in key.feet:
                assert abs(foot.lowest_corner_m) < 1e-6 and abs(foot.highest_corner_m) < 1e-6
            mid_feet_x = (left.sole_position_m[0] + right.sole_position_m[0]) / 2
            assert key.com_m[0] == pytest.approx(mid_feet_x, abs=1e-3)
            assert key.com_m[1] == pytest.approx(0.0, abs=1e-6)
        assert figures[names.KEYFRAME_STAND].hip_height_m > walk.hip_height_m + 0.02

    def test_stiff_servos_and_humanoid_torque_limits(self, report) -> None:
        joints = {j.name: j for j in report.joints}
        for side in names.SIDES:
            assert joints[f"{side}_hip_roll"].kp_n_m_per_rad >= 3000
            assert joints[f"{side}_knee"].kp_n_m_per_rad >= 4000
            assert joints[f"{side}_ankle_roll"].kp_n_m_per_rad >= 2000
            assert 150 <= joints[f"{side}_hip_pitch"].torque_limit_n_m <= 300
            assert 150 <= joints[f"{side}_knee"].torque_limit_n_m <= 300
        assert all(
            np.isfinite(j.torque_limit_n_m) and j.kv_n_m_s_per_rad > 0 for j in report.joints
        )
