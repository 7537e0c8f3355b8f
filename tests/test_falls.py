"""Fall detection: a non-foot body on the floor, the pelvis too low, the torso too tilted."""

from __future__ import annotations

import math

import mujoco
import pytest

from walker_sim.robot import names
from walker_sim.robot.walker import WalkerModel, load_walker
from walker_sim.sim.falls import FallCriteria, FallDetector
from walker_sim.sim.scene import Scene, build_scene

CRITERIA = FallCriteria(pelvis_min_height_m=0.45, torso_tilt_max_rad=0.6)


@pytest.fixture(scope="module")
def setup() -> tuple[WalkerModel, Scene, FallDetector]:
    robot = load_walker()
    scene = build_scene("rigid")
    return robot, scene, FallDetector(robot, scene.mj_model, scene.floor_geom_id, CRITERIA)


def _standing(scene: Scene) -> mujoco.MjData:
    model = scene.mj_model
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    mujoco.mj_resetDataKeyframe(model, data, key)
    data.ctrl[:] = model.key_ctrl[key]
    for _ in range(200):
        mujoco.mj_step(model, data)
    return data


def test_standing_on_the_feet_is_no_fall(setup: tuple[WalkerModel, Scene, FallDetector]) -> None:
    _, scene, detector = setup
    data = _standing(scene)
    assert data.ncon > 0  # the soles touch the floor
    assert detector.check(data, 0.2) is None


def test_a_body_other_than_a_foot_on_the_floor_is_named(
    setup: tuple[WalkerModel, Scene, FallDetector],
) -> None:
    _, scene, detector = setup
    model = scene.mj_model
    data = _standing(scene)
    # Lay the robot on its back at floor level: the pelvis and torso touch the floor.
    data.qpos[2] = 0.05
    half = 0.5 * (math.pi / 2)
    data.qpos[3:7] = [math.cos(half), 0.0, math.sin(half), 0.0]
    mujoco.mj_forward(model, data)
    fall = detector.check(data, 1.5)
    assert fall is not None
    assert fall.time_s == 1.5
    assert fall.reason.endswith("touched the ground")
    body = fall.reason.removesuffix(" touched the ground")
    foot_bodies = {
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b)
        for b in (int(model.geom_bodyid[g]) for g in scene.foot_geom_ids)
    }
    assert body not in foot_bodies
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body) >= 0


def test_low_pelvis_and_tilted_torso(setup: tuple[WalkerModel, Scene, FallDetector]) -> None:
    robot, scene, _ = setup
    model = scene.mj_model
    data = _standing(scene)
    # No floor geom (-1): only the height and tilt checks can fire.
    assert FallDetector(robot, model, -1, FallCriteria(0.45, 0.6)).check(data, 0.0) is None
    too_low = FallDetector(robot, model, -1, FallCriteria(2.0, 0.6)).check(data, 0.0)
    assert too_low is not None and "pelvis at" in too_low.reason
    # The whole robot rolled 0.3 rad about x: a 0.2 rad limit is a fall, 0.4 rad is not.
    half = 0.5 * 0.3
    data.qpos[3:7] = [math.cos(half), math.sin(half), 0.0, 0.0]
    mujoco.mj_forward(model, data)
    tilted = FallDetector(robot, model, -1, FallCriteria(0.0, 0.2)).check(data, 0.0)
    assert tilted is not None and "torso tilted 0.30" in tilted.reason
    assert FallDetector(robot, model, -1, FallCriteria(0.0, 0.4)).check(data, 0.0) is None
