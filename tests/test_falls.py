"""Fall detection: a non-foot body on the floor, the pelvis too low, the torso too tilted, and a
walk that ends while the robot is still falling."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from walker_sim.robot import names
from walker_sim.robot.walker import WalkerModel, load_walker
from walker_sim.runner import run_scenario
from walker_sim.scenario import LoadedScenario, parse_scenario
from walker_sim.sim.falls import FallCriteria, FallDetector, cp_outside_feet_m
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


def test_the_cp_outside_both_soles(
    setup: tuple[WalkerModel, Scene, FallDetector],
) -> None:
    robot, scene, _ = setup
    data = _standing(scene)
    soles = [data.site_xpos[foot.sole_site_id][0:2].copy() for foot in robot.feet]
    half_length, half_width = (float(v) for v in robot.feet[0].sole_half_size_m)
    mid = 0.5 * (soles[0] + soles[1])
    assert cp_outside_feet_m(robot, data, mid) == 0.0
    # 5 cm ahead of the front edge of both soles (they stand side by side, straight ahead).
    front = max(soles[0][0], soles[1][0]) + half_length
    ahead = np.array([front + 0.05, mid[1]])
    assert cp_outside_feet_m(robot, data, ahead) == pytest.approx(0.05, abs=2e-3)
    # 3 cm beyond the left sole's outer edge.
    outer_left = np.array([soles[0][0], soles[0][1] + half_width + 0.03])
    assert cp_outside_feet_m(robot, data, outer_left) == pytest.approx(0.03, abs=2e-3)


def _last_step_push(law: str, push: str, fall: bool) -> str:
    """The 6-step rigid walk with stepping on, under ``law`` on both axes, pushed by ``push``
    (``fall``: its expectation)."""
    return f"""\
model: walker
seed: 7
gait: {{steps: 6, step_length_m: 0.25, step_width_m: 0.205, step_period_s: 1.2,
       double_support_s: 0.36, initial_double_support_s: 1.2, final_stand_s: 3.0}}
controller:
  sagittal: {{law: {law}}}
  lateral: {{law: {law}}}
  step_adjustment: {{enabled: true}}
walker:
  ground: {{kind: rigid}}
pushes:
  - {push}
expect: {{fall: {str(fall).lower()}}}
"""


# A forward push through the last step that the adjusted step does not absorb: the robot tips
# forward so slowly that it is still on its feet when the 3 s final stand ends (it falls 6 ms
# after the end when the stand is longer). The run must not call that a walk. That is without
# the load share in the final stand (stop 20's behaviour, pinned here); with it the torso passes
# its tilt limit 1 ms before the end. Also pinned: the stepping of before stop 32, without the
# eq. (9) anti-windup and the swing speed limit (with them this walk does not fall).
_SLOW_FALL = _last_step_push(
    "ecps",
    "{force_n: [50, 0, 0], duration_s: 0.59, start: {step: 6, phase: 0.15}, body: pelvis}",
    fall=True,
).replace(
    "  step_adjustment: {enabled: true}",
    "  zmp_saturation_anti_windup: false\n"
    "  step_adjustment: {enabled: true, max_replanned_swing_speed_m_s: null, "
    "final_stand_load_share: false}",
)


@pytest.mark.slow
@pytest.mark.parametrize("check", [True, False])
def test_a_walk_that_ends_while_falling_is_a_fall(check: bool) -> None:
    assert "final_stand_load_share: false" in _SLOW_FALL
    text = _SLOW_FALL if check else _SLOW_FALL + "fall: {end_cp_outside_max_m: null}\n"
    scenario = parse_scenario(text, "slow_fall.yaml", "slow_fall")
    outcome, _ = run_scenario(LoadedScenario(scenario, None, text), None)
    if check:
        assert outcome.fell and outcome.fall_time_s == pytest.approx(11.4, abs=1e-6)
        assert outcome.fall_reason.startswith("still falling when the run ended: the CP is")
    else:
        assert not outcome.fell  # what the run said before the check: "walked"


@pytest.mark.slow
def test_the_slow_fall_with_the_final_stand_load_share_falls_by_its_tilt() -> None:
    text = _SLOW_FALL.replace(", final_stand_load_share: false", "")
    assert text != _SLOW_FALL
    outcome, _ = run_scenario(
        LoadedScenario(parse_scenario(text, "slow_fall.yaml", "slow_fall"), None, text), None
    )
    assert outcome.fell and outcome.fall_time_s == pytest.approx(11.399, abs=1e-6)
    assert outcome.fall_reason.startswith("torso tilted")


# A seeded random push (158 N, 0.1 s) at mid swing of the last step, CPT, stepping on: the last
# step lands wide and the robot rocks from foot to foot in the final stand (from 8.36 s), its CP
# between them. Rocking is not falling. (Until stop 33 it rocked until about 10.3 s; since a foot
# that lands early after a re-plan is taken as landed, it comes to rest by 8.9 s, after three
# lift-offs, right, left, right.)
_ROCKING = _last_step_push(
    "cpt",
    "{force_n: [158, 0, 0], duration_s: 0.1, start: {step: 6, phase: 0.5}, body: pelvis,\n"
    "     random_direction: true}",
    fall=False,
)


@pytest.mark.slow
def test_a_walk_that_rocks_on_its_feet_is_not_a_fall() -> None:
    scenario = parse_scenario(_ROCKING, "rocking.yaml", "rocking")
    outcome, _ = run_scenario(LoadedScenario(scenario, None, _ROCKING), None)
    liftoffs = [e for e in outcome.events if "liftoff" in e and float(e.split()[0]) > 8.36]
    assert len(liftoffs) >= 3  # rocking in the final stand (from 8.36 s)
    assert {"left foot" in e for e in liftoffs} == {True, False}  # from foot to foot
    assert not outcome.fell, outcome.fall_reason
