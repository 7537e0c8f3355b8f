"""Servos holding a keyframe (ctrl = keyframe joints) keep the Walker standing, and its foot sensors
read the ground's load."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from walker_sim.robot import names
from walker_sim.robot.walker import WalkerModel, load_walker
from walker_sim.sim.ground import ground_preset
from walker_sim.sim.scene import build_scene, simulate_standing

GRAVITY = 9.81


@pytest.fixture(scope="module")
def walker() -> WalkerModel:
    return load_walker()


@pytest.mark.parametrize("key", names.KEYFRAMES)
@pytest.mark.parametrize(
    ("kind", "roughness_m"), [("rigid", 0.0), ("lawn", 0.0), ("lawn", 0.004)], ids=str
)
def test_stands_ten_seconds(key: str, kind: str, roughness_m: float) -> None:
    scene = build_scene(ground_preset(kind, roughness_m, seed=7))
    result = simulate_standing(scene, key, duration_s=10.0, settle_s=1.0)
    initial_height = scene.mj_model.key_qpos[scene.mj_model.key(key).id][2]
    assert result.pelvis_drift_m < 0.01, result
    assert result.min_pelvis_height_m > initial_height - 0.02, result
    assert result.max_tilt_rad < 0.05, result


def _settled_walk_ready(walker: WalkerModel):
    scene = build_scene("rigid")
    model = scene.mj_model
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(names.KEYFRAME_WALK_READY).id)
    for _ in range(1500):
        mujoco.mj_step(model, data)
    return scene, data


def _contact_load(scene, data, foot: int) -> tuple[float, np.ndarray]:
    """Normal contact force [N] on the foot and its centre of pressure in the world."""
    geom = scene.foot_geom_ids[foot]
    total, moment = 0.0, np.zeros(3)
    force = np.zeros(6)
    for i in range(data.ncon):
        contact = data.contact[i]
        if geom not in (contact.geom[0], contact.geom[1]):
            continue
        mujoco.mj_contactForce(scene.mj_model, data, i, force)
        total += force[0]
        moment += force[0] * contact.pos
    return total, moment / total


def test_foot_sensor_sign_and_ground_wrench(walker: WalkerModel) -> None:
    scene, data = _settled_walk_ready(walker)
    wrench = np.empty(6)
    total_fz = 0.0
    for i, foot in enumerate(walker.feet):
        raw_force = data.sensordata[foot.force_adr]
        # the ankle link pushes the foot down onto the ground
        assert raw_force[2] < -150.0
        walker.foot_wrench_in_sole(data, i, wrench)
        assert wrench[2] == pytest.approx(-raw_force[2])
        contact_fz, cop_world = _contact_load(scene, data, i)
        # the sensor sits above the foot: the ground also carries the foot's weight
        assert wrench[2] + foot.mass_kg * GRAVITY == pytest.approx(contact_fz, abs=0.5)
        sole_rot = data.site_xmat[foot.sole_site_id].reshape(3, 3)
        cop_in_sole = sole_rot.T @ (cop_world - data.site_xpos[foot.sole_site_id])
        cop_from_sensor = np.array([-wrench[4] / wrench[2], wrench[3] / wrench[2]])
        np.testing.assert_allclose(cop_from_sensor, cop_in_sole[:2], atol=1e-3)
        total_fz += contact_fz
    assert total_fz == pytest.approx(walker.total_mass_kg * GRAVITY, rel=1e-3)


def test_imu_reads_gravity_standing(walker: WalkerModel) -> None:
    _, data = _settled_walk_ready(walker)
    np.testing.assert_allclose(walker.imu_acc(data), [0.0, 0.0, GRAVITY], atol=0.05)
    np.testing.assert_allclose(walker.imu_gyro(data), 0.0, atol=1e-3)
    np.testing.assert_allclose(walker.imu_quat_wxyz(data), [1.0, 0.0, 0.0, 0.0], atol=1e-2)
