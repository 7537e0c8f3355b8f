"""Scenes and ground presets: ids, contact parameters, heightfields and the quoted sinkage."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from walker_sim.errors import InputError, ModelError
from walker_sim.robot import names
from walker_sim.robot.walker import load_walker
from walker_sim.sim.ground import LAWN, RIGID, ground_preset, heightfield_samples
from walker_sim.sim.scene import build_scene, simulate_standing


@pytest.mark.parametrize("params", [RIGID, LAWN], ids=lambda p: p.kind)
def test_standing_sinkage_is_the_quoted_one(params) -> None:
    result = simulate_standing(build_scene(params), names.KEYFRAME_WALK_READY, duration_s=2.0)
    assert result.sinkage_m == pytest.approx(params.standing_sinkage_m, rel=0.1)


def test_lawn_sinks_a_few_millimetres_and_rigid_well_under_one() -> None:
    assert 0.003 <= LAWN.standing_sinkage_m <= 0.006
    assert RIGID.standing_sinkage_m < 0.001
    assert LAWN.friction[0] > RIGID.friction[0]


def test_scene_keeps_the_robot_ids() -> None:
    walker = load_walker()
    scene = build_scene("lawn")
    robot, model = walker.mj_model, scene.mj_model
    for obj, count in (
        (mujoco.mjtObj.mjOBJ_BODY, robot.nbody),
        (mujoco.mjtObj.mjOBJ_SITE, robot.nsite),
    ):
        for i in range(count):
            assert mujoco.mj_id2name(model, obj, i) == mujoco.mj_id2name(robot, obj, i)
    np.testing.assert_array_equal(model.sensor_adr, robot.sensor_adr)
    assert model.opt.timestep == 0.001
    assert model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert model.geom(scene.floor_geom_id).name == names.FLOOR_GEOM
    assert [model.geom(g).name for g in scene.foot_geom_ids] == ["left_foot", "right_foot"]


@pytest.mark.parametrize("params", [RIGID, LAWN], ids=lambda p: p.kind)
def test_the_floor_decides_the_contact(params) -> None:
    scene = build_scene(params)
    model = scene.mj_model
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(names.KEYFRAME_STAND).id)
    for _ in range(200):
        mujoco.mj_step(model, data)
    assert data.ncon == 8
    for i in range(data.ncon):
        contact = data.contact[i]
        assert scene.floor_geom_id in (contact.geom[0], contact.geom[1])
        np.testing.assert_allclose(
            contact.solref, [params.solref_timeconst_s, params.solref_dampratio]
        )
        np.testing.assert_allclose(contact.solimp, params.solimp)
        assert contact.friction[0] == params.friction[0]


def test_box_feet_touch_at_their_four_sole_corners() -> None:
    scene = build_scene("rigid")
    model = scene.mj_model
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(names.KEYFRAME_WALK_READY).id)
    for _ in range(500):
        mujoco.mj_step(model, data)
    walker = load_walker()
    for foot, geom in zip(walker.feet, scene.foot_geom_ids, strict=True):
        points = [
            data.contact[i].pos for i in range(data.ncon) if geom in tuple(data.contact[i].geom)
        ]
        assert len(points) == 4
        rot = data.site_xmat[foot.sole_site_id].reshape(3, 3)
        local = np.array([rot.T @ (p - data.site_xpos[foot.sole_site_id]) for p in points])
        hx, hy = foot.sole_half_size_m
        np.testing.assert_allclose(np.sort(np.abs(local[:, 0])), [hx] * 4, atol=1e-3)
        np.testing.assert_allclose(np.sort(np.abs(local[:, 1])), [hy] * 4, atol=1e-3)


def test_heightfield_is_seeded_and_spans_the_roughness() -> None:
    a = heightfield_samples(ground_preset("lawn", 0.004, seed=3))
    b = heightfield_samples(ground_preset("lawn", 0.004, seed=3))
    c = heightfield_samples(ground_preset("lawn", 0.004, seed=4))
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    assert a.min() == 0.0 and a.max() == 1.0


def test_ground_height_matches_a_ray_cast() -> None:
    scene = build_scene(ground_preset("lawn", 0.004, seed=11))
    model = scene.mj_model
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rng = np.random.default_rng(0)
    heights = []
    geomid = np.zeros(1, dtype=np.int32)
    for x, y in rng.uniform(-1.0, 1.0, (20, 2)):
        start = np.array([x, y, 0.5])
        # group 0 only would also hit the robot: cast from far away from it
        start[0] += 3.0
        dist = mujoco.mj_ray(model, data, start, np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid)
        assert geomid[0] == scene.floor_geom_id
        ray_z = 0.5 - dist
        heights.append(ray_z)
        assert scene.ground_height_m(start[0], start[1]) == pytest.approx(ray_z, abs=2e-4)
    assert np.ptp(heights) < 0.004 + 1e-9
    assert abs(np.mean(heights)) < 0.002


def test_flat_ground_is_at_zero() -> None:
    assert build_scene("rigid").ground_height_m(0.3, -0.2) == 0.0


def test_unknown_ground_names_the_valid_ones() -> None:
    with pytest.raises(InputError, match=r"^unknown ground 'mud'; valid grounds: rigid, lawn$"):
        ground_preset("mud")


def test_roughness_out_of_range() -> None:
    with pytest.raises(InputError, match=r"^ground roughness_m must be in \[0, 0.03\] m, got 0.1$"):
        ground_preset("lawn", 0.1)


def test_timestep_override() -> None:
    assert build_scene("rigid", timestep_s=0.0005).mj_model.opt.timestep == 0.0005
    with pytest.raises(ModelError, match=r"^timestep_s must be in \(0, 0.01\] s, got 0.5$"):
        build_scene("rigid", timestep_s=0.5)
