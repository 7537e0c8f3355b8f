"""Foxglove scene logging: read back independently (mcap + a schema-driven protobuf decoder).

No protobuf package is installed, so the messages are decoded here from the wire format, driven by
the FileDescriptorSet each MCAP schema record carries: field numbers come from the file, not from
this test.
"""

from __future__ import annotations

import math
import struct
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import pytest
from mcap.reader import make_reader

from walker_sim.errors import SimulationDiverged
from walker_sim.logs.foxglove_scene import (
    MARKER_LIFT_M,
    Markers,
    SceneLogger,
    arrow_quat_xyzw,
    push_arrows,
)
from walker_sim.logs.recorder import Recorder
from walker_sim.robot import names
from walker_sim.robot.walker import load_walker, sole_footprint_xy_m
from walker_sim.sim.scene import build_scene

# -- a minimal protobuf decoder ------------------------------------------------------------------

_VARINT_TYPES = {3, 4, 5, 8, 13, 14, 17, 18}  # int64 uint64 int32 bool uint32 enum sint32 sint64
_FIXED64 = {1: "<d", 6: "<Q", 16: "<q"}  # double fixed64 sfixed64
_FIXED32 = {2: "<f", 7: "<I", 15: "<i"}  # float fixed32 sfixed32


def _varint(buf: bytes, i: int) -> tuple[int, int]:
    shift = value = 0
    while True:
        byte = buf[i]
        i += 1
        value |= (byte & 0x7F) << shift
        shift += 7
        if not byte & 0x80:
            return value, i


def _fields(buf: bytes) -> list[tuple[int, int, Any]]:
    """(field number, wire type, raw value) of every field in `buf`."""
    out: list[tuple[int, int, Any]] = []
    i = 0
    while i < len(buf):
        key, i = _varint(buf, i)
        number, wire = key >> 3, key & 7
        value: int | bytes
        if wire == 0:
            value, i = _varint(buf, i)
        elif wire == 1:
            value, i = buf[i : i + 8], i + 8
        elif wire == 2:
            n, i = _varint(buf, i)
            value, i = buf[i : i + n], i + n
        elif wire == 5:
            value, i = buf[i : i + 4], i + 4
        else:
            raise ValueError(f"wire type {wire}")
        out.append((number, wire, value))
    return out


class Protobuf:
    """Decodes messages of the schemas in a FileDescriptorSet into dicts (repeated -> lists)."""

    def __init__(self, descriptor_set: bytes) -> None:
        # name -> {number: (field name, type, type_name, repeated)}
        self.messages: dict[str, dict[int, tuple[str, int, str, bool]]] = {}
        for number, _, file_bytes in _fields(descriptor_set):
            if number != 1:
                continue
            package = ""
            file_fields = _fields(file_bytes)
            for n, _, v in file_fields:
                if n == 2:
                    package = v.decode()
            for n, _, v in file_fields:
                if n == 4:
                    self._message(v, package)

    def _message(self, buf: bytes, scope: str) -> None:
        name, fields, nested = "", {}, []
        for n, _, v in _fields(buf):
            if n == 1:
                name = v.decode()
            elif n == 2:
                f = {k: val for k, _, val in _fields(v)}
                fields[f[3]] = (f[1].decode(), f.get(5, 0), f.get(6, b"").decode(), f.get(4) == 3)
            elif n == 3:
                nested.append(v)
        full = f"{scope}.{name}" if scope else name
        self.messages[full] = fields
        for v in nested:
            self._message(v, full)

    def decode(self, buf: bytes, message: str) -> dict[str, Any]:
        spec = self.messages[message]
        out: dict[str, Any] = {}
        for number, wire, raw in _fields(buf):
            name, kind, type_name, repeated = spec[number]
            values: list[Any]
            if kind in (11,):
                values = [self.decode(raw, type_name.lstrip("."))]
            elif kind == 9:
                values = [raw.decode()]
            elif kind == 12:
                values = [raw]
            elif wire == 2:  # packed scalars
                values = self._packed(raw, kind)
            elif kind in _FIXED64:
                values = [struct.unpack(_FIXED64[kind], raw)[0]]
            elif kind in _FIXED32:
                values = [struct.unpack(_FIXED32[kind], raw)[0]]
            else:
                values = [bool(raw) if kind == 8 else raw]
            if repeated:
                out.setdefault(name, []).extend(values)
            else:
                out[name] = values[0]
        return out

    @staticmethod
    def _packed(raw: bytes, kind: int) -> list[Any]:
        if kind in _FIXED64:
            return list(struct.unpack(f"<{len(raw) // 8}{_FIXED64[kind][1]}", raw))
        if kind in _FIXED32:
            return list(struct.unpack(f"<{len(raw) // 4}{_FIXED32[kind][1]}", raw))
        values, i = [], 0
        while i < len(raw):
            v, i = _varint(raw, i)
            values.append(v)
        return values


def _get(message: dict[str, Any], keys: str) -> list[float]:
    """Fields of a decoded message; proto3 leaves zero values out."""
    return [message.get(k, 0.0) for k in keys]


# -- fixtures ------------------------------------------------------------------------------------


def _read(path: Path) -> tuple[dict[str, tuple[str, str, bytes]], list[tuple[str, int, bytes]]]:
    """{topic: (schema name, encoding, schema data)} and (topic, log_time, data) in file order."""
    with path.open("rb") as stream:
        reader = make_reader(stream)
        summary = reader.get_summary()
        assert summary is not None
        channels = {
            c.topic: (
                summary.schemas[c.schema_id].name,
                c.message_encoding,
                summary.schemas[c.schema_id].data,
            )
            for c in summary.channels.values()
        }
        messages = [(c.topic, m.log_time, m.data) for _, c, m in reader.iter_messages()]
    return channels, messages


def _markers(data: mujoco.MjData, pushes: bool = False) -> Markers:
    robot = load_walker()
    feet = [sole_footprint_xy_m(data, f) for f in robot.feet]
    com = data.subtree_com[robot.pelvis_body_id].copy()
    hull = np.array([feet[0][0], feet[0][1], feet[1][2], feet[1][3]])
    return Markers(
        com_m=com,
        cp_ref_xy_m=com[:2] + 0.01,
        cp_est_xy_m=com[:2] + 0.02,
        zmp_desired_xy_m=com[:2],
        zmp_applied_xy_m=com[:2] - 0.01,
        zmp_measured_xy_m=com[:2] + 0.005,
        support_polygon_xy_m=hull,
        footprints=feet,
        pushes=[(data.xpos[robot.pelvis_body_id].copy(), np.array([0.0, 80.0, 0.0]))]
        if pushes
        else [],
    )


@pytest.fixture(scope="module")
def logged(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """Five ticks of a real model stepping from the walk-ready keyframe, logged at 100 Hz."""
    scene = build_scene("rigid")
    model = scene.mj_model
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)
    path = tmp_path_factory.mktemp("scene") / "scene.mcap"
    poses, drawn = [], []
    with Recorder(path, {"scenario_name": "scene"}) as rec:
        logger = SceneLogger(rec, model)
        logger.log_static(0)
        rec.event(0, "segment", "start")
        for tick in range(5):
            t_ns = tick * 10_000_000
            markers = _markers(data, pushes=tick >= 3)
            logger.log_tick(t_ns, data, markers)
            poses.append((t_ns, data.xpos.copy(), data.xquat.copy()))
            drawn.append(markers)
            for _ in range(10):
                mujoco.mj_step(model, data)
        rec.finish({"status": "passed"})
    channels, messages = _read(path)
    return {
        "model": model,
        "frames": logger.body_frames,
        "poses": poses,
        "markers": drawn,
        "channels": channels,
        "messages": messages,
    }


# -- tests ---------------------------------------------------------------------------------------


def test_typed_topics_carry_foxglove_schemas(logged: dict[str, Any]) -> None:
    kinds = {topic: (name, enc) for topic, (name, enc, _) in logged["channels"].items()}
    assert kinds["/scene"] == ("foxglove.SceneUpdate", "protobuf")
    assert kinds["/tf"] == ("foxglove.FrameTransforms", "protobuf")
    assert kinds["/markers"] == ("foxglove.SceneUpdate", "protobuf")
    assert kinds["/log"] == ("foxglove.Log", "protobuf")


def test_a_transform_for_every_body_on_every_tick(logged: dict[str, Any]) -> None:
    proto = Protobuf(logged["channels"]["/tf"][2])
    tf = [(t, d) for topic, t, d in logged["messages"] if topic == "/tf"]
    assert [t for t, _ in tf] == [t for t, _, _ in logged["poses"]]
    model = logged["model"]
    bodies = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) for b in range(1, model.nbody)]
    for (t_ns, data), (_, xpos, xquat) in zip(tf, logged["poses"], strict=True):
        transforms = proto.decode(data, "foxglove.FrameTransforms")["transforms"]
        assert [tr["child_frame_id"] for tr in transforms] == bodies
        for body, tr in enumerate(transforms, start=1):
            assert tr["parent_frame_id"] == "world"
            stamp = tr["timestamp"]
            assert stamp.get("seconds", 0) * 1_000_000_000 + stamp.get("nanos", 0) == t_ns
            p, q = tr["translation"], tr["rotation"]
            position = [p.get(k, 0.0) for k in "xyz"]
            # MuJoCo (w, x, y, z) -> Foxglove (x, y, z, w)
            rotation = [q.get(k, 0.0) for k in "xyzw"]
            np.testing.assert_array_equal(position, xpos[body])
            np.testing.assert_array_equal(rotation, xquat[body][[1, 2, 3, 0]])


def test_timestamps_are_integer_ns_and_monotonic_per_channel(logged: dict[str, Any]) -> None:
    last: dict[str, int] = {}
    for topic, t_ns, _ in logged["messages"]:
        assert isinstance(t_ns, int)
        assert t_ns >= last.get(topic, 0)
        last[topic] = t_ns
    counts = {t: sum(1 for m in logged["messages"] if m[0] == t) for t in ("/scene", "/markers")}
    assert counts == {"/scene": 1, "/markers": 5}


def test_static_scene_has_an_entity_per_body_built_from_its_geoms(logged: dict[str, Any]) -> None:
    proto = Protobuf(logged["channels"]["/scene"][2])
    (data,) = [d for topic, _, d in logged["messages"] if topic == "/scene"]
    entities = proto.decode(data, "foxglove.SceneUpdate")["entities"]
    model = logged["model"]
    assert [e["frame_id"] for e in entities] == list(logged["frames"])
    assert len(entities) == model.nbody
    assert all(e["frame_locked"] for e in entities)
    by_frame = {e["frame_id"]: e for e in entities}
    # The floor plane is a 20 m slab whose top face is z = 0.
    (floor,) = by_frame["world"]["cubes"]
    assert floor["size"] == pytest.approx({"x": 20.0, "y": 20.0, "z": 0.01})
    assert floor["pose"]["position"]["z"] == pytest.approx(-0.005)
    # The foot sole box: full extents are twice MuJoCo's half sizes.
    foot = load_walker().left_foot
    geom = int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, names.LEFT_FOOT.geom))
    (cube,) = by_frame[names.LEFT_FOOT.body]["cubes"]
    size = [cube["size"][k] for k in "xyz"]
    np.testing.assert_allclose(size, 2 * model.geom_size[geom])
    assert size[:2] == pytest.approx(list(2 * foot.sole_half_size_m))
    colour = cube["color"]
    np.testing.assert_allclose([colour.get(k, 0.0) for k in "rgba"], model.geom_rgba[geom])
    # Capsule thighs: a cylinder and two end spheres.
    thigh = by_frame["left_thigh"]
    assert len(thigh["cylinders"]) == 1 and len(thigh["spheres"]) == 2


def test_markers_in_the_world_frame(logged: dict[str, Any]) -> None:
    proto = Protobuf(logged["channels"]["/markers"][2])
    updates = [
        proto.decode(d, "foxglove.SceneUpdate") for t, _, d in logged["messages"] if t == "/markers"
    ]
    ids = [e["id"] for e in updates[0]["entities"]]
    assert ids == ["com", "capture_point", "zmp", "support_polygon", "footprints", "pushes"]
    for update in updates:
        assert {e["frame_id"] for e in update["entities"]} == {"world"}
    first = {e["id"]: e for e in updates[0]["entities"]}
    drawn = logged["markers"][0]
    (com,) = first["com"]["spheres"]
    assert _get(com["pose"]["position"], "xyz") == list(drawn.com_m)
    ref, est = first["capture_point"]["spheres"]
    assert _get(ref["pose"]["position"], "xy") == list(drawn.cp_ref_xy_m)
    assert _get(est["pose"]["position"], "xy") == list(drawn.cp_est_xy_m)
    assert ref["pose"]["position"]["z"] == pytest.approx(MARKER_LIFT_M)  # over the soles
    zmp_colours = {tuple(sorted(c["color"].items())) for c in first["zmp"]["cylinders"]}
    assert len(zmp_colours) == 3  # desired, applied, measured are told apart
    (polygon,) = first["support_polygon"]["lines"]
    assert len(polygon["points"]) == 4 and polygon.get("type") == 1  # LINE_LOOP
    assert len(first["footprints"]["lines"]) == 2
    assert "arrows" not in first["pushes"]
    last = {e["id"]: e for e in updates[-1]["entities"]}
    (arrow,) = last["pushes"]["arrows"]
    # 80 N along +y: the arrow (its +x axis) turns a quarter turn about z; 0.4 m in all.
    q = arrow["pose"]["orientation"]
    assert [q.get(k, 0.0) for k in "xyzw"] == pytest.approx([0, 0, math.sqrt(0.5), math.sqrt(0.5)])
    assert arrow["shaft_length"] + arrow["head_length"] == pytest.approx(0.4)


@pytest.mark.parametrize(
    "direction", [(1, 0, 0), (-1, 0, 0), (0, 0, 1), (0.6, -0.8, 0), (0.36, 0.48, -0.8)]
)
def test_arrow_orientation_turns_x_onto_the_force(direction: tuple[float, ...]) -> None:
    x, y, z, w = arrow_quat_xyzw(direction)
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, np.array([w, x, y, z]))
    np.testing.assert_allclose(rot.reshape(3, 3) @ [1.0, 0.0, 0.0], direction, atol=1e-12)


def _stepped() -> tuple[mujoco.MjModel, mujoco.MjData]:
    model = build_scene("rigid").mj_model
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def test_nan_in_a_marker_is_refused_naming_the_field(tmp_path: Path) -> None:
    model, data = _stepped()
    markers = _markers(data)
    markers.cp_est_xy_m = np.array([0.1, float("nan")])
    with Recorder(tmp_path / "nan.mcap", {}) as rec:
        logger = SceneLogger(rec, model)
        with pytest.raises(SimulationDiverged) as err:
            logger.log_tick(0, data, markers)
    assert str(err.value) == "non-finite value nan for /markers.cp_est_xy_m"
    markers = _markers(data, pushes=True)
    markers.pushes = [(np.zeros(3), np.array([float("inf"), 0.0, 0.0]))]
    with Recorder(tmp_path / "inf.mcap", {}) as rec:
        with pytest.raises(SimulationDiverged) as err:
            SceneLogger(rec, model).log_tick(0, data, markers)
    assert str(err.value) == "non-finite value inf for /markers.pushes[0].force_world_n"


def test_nan_in_a_body_pose_is_refused_naming_the_body(tmp_path: Path) -> None:
    model, data = _stepped()
    data.xpos[1, 2] = float("nan")
    with Recorder(tmp_path / "nan.mcap", {}) as rec:
        with pytest.raises(SimulationDiverged) as err:
            SceneLogger(rec, model).log_tick(0, data, _markers(data))
        rec.finish({"status": "error"})
    assert str(err.value) == "non-finite value nan for /tf pelvis position"
    _, messages = _read(tmp_path / "nan.mcap")
    assert not [m for m in messages if m[0] in ("/tf", "/markers")]  # nothing of the tick


def test_lipm_runs_log_markers_only(tmp_path: Path) -> None:
    _, data = _stepped()
    with Recorder(tmp_path / "lipm.mcap", {}) as rec:
        logger = SceneLogger(rec, None)
        logger.log_static(0)
        logger.log_tick(0, None, _markers(data))
        rec.finish({"status": "passed"})
    channels, messages = _read(tmp_path / "lipm.mcap")
    assert "/tf" not in channels and "/scene" not in channels
    assert [m[0] for m in messages if m[0] != "/events"] == ["/markers"]


_ALL_GEOMS = """
<mujoco>
  <asset>
    <mesh name="tet" vertex="0 0 0  0.1 0 0  0 0.1 0  0 0 0.1"/>
    <hfield name="bumps" nrow="3" ncol="4" size="1 0.5 0.2 0.1"
            elevation="0 0.5 1 0.5  0 0 0 0  1 1 1 1"/>
  </asset>
  <worldbody>
    <geom name="plane" type="plane" size="2 3 0.1"/>
    <geom name="hf" type="hfield" hfield="bumps" pos="5 0 0"/>
    <body name="b" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.1 0.2 0.3" rgba="1 0 0 1"/>
      <geom type="sphere" size="0.05"/>
      <geom type="ellipsoid" size="0.05 0.06 0.07"/>
      <geom type="cylinder" size="0.05 0.2"/>
      <geom type="capsule" size="0.05 0.2" pos="0.3 0 0"/>
      <geom type="mesh" mesh="tet"/>
      <geom type="box" size="0.1 0.1 0.1" group="3"/>
      <geom type="box" size="0.1 0.1 0.1" rgba="1 1 1 0"/>
    </body>
  </worldbody>
</mujoco>
"""


def test_every_geom_type_becomes_a_primitive(tmp_path: Path) -> None:
    model = mujoco.MjModel.from_xml_string(_ALL_GEOMS)
    with Recorder(tmp_path / "geoms.mcap", {}) as rec:
        SceneLogger(rec, model).log_static(0)
        rec.finish({"status": "passed"})
    channels, messages = _read(tmp_path / "geoms.mcap")
    proto = Protobuf(channels["/scene"][2])
    (data,) = [d for t, _, d in messages if t == "/scene"]
    world, body = proto.decode(data, "foxglove.SceneUpdate")["entities"]
    (plane,) = world["cubes"]
    assert plane["size"] == pytest.approx({"x": 4.0, "y": 6.0, "z": 0.01})
    (hfield,) = world["triangles"]
    assert len(hfield["points"]) == 12 and len(hfield["indices"]) == 2 * 3 * 6
    assert max(p.get("z", 0.0) for p in hfield["points"]) == pytest.approx(0.2)
    # box, sphere, ellipsoid, cylinder, capsule (cylinder + 2 spheres), mesh; the group-3 and
    # invisible boxes are left out.
    assert len(body["cubes"]) == 1
    assert body["cubes"][0]["size"] == pytest.approx({"x": 0.2, "y": 0.4, "z": 0.6})
    assert len(body["spheres"]) == 4 and len(body["cylinders"]) == 2
    (mesh,) = body["models"]
    assert mesh["media_type"] == "model/stl"
    assert len(mesh["data"]) == 84 + 50 * 4  # header, count, four 50-byte triangles
    (capsule_cylinder,) = [c for c in body["cylinders"] if c["pose"]["position"].get("x")]
    assert capsule_cylinder["size"] == pytest.approx({"x": 0.1, "y": 0.1, "z": 0.4})


def test_read_body_poses_round_trip(tmp_path: Path) -> None:
    from walker_sim.logs.reader import read_body_poses

    model, data = _stepped()
    path = tmp_path / "poses.mcap"
    expected = []
    with Recorder(path, {}) as rec:
        logger = SceneLogger(rec, model)
        for tick in range(3):
            logger.log_tick(tick * 10_000_000, data, _markers(data))
            expected.append((data.xpos[1:].copy(), data.xquat[1:].copy()))
            for _ in range(20):
                mujoco.mj_step(model, data)
        rec.finish({"status": "passed"})
    poses = read_body_poses(path)
    assert poses.frames == logger.body_frames[1:]
    np.testing.assert_array_equal(poses.t_s, [0.0, 0.01, 0.02])
    for k, (xpos, xquat) in enumerate(expected):
        np.testing.assert_array_equal(poses.positions_m[k], xpos)
        np.testing.assert_array_equal(poses.quats_wxyz[k], xquat)


def test_push_arrows_start_at_the_application_point() -> None:
    from walker_sim.sim.pushes import ScheduledPush

    model, data = _stepped()
    pelvis = int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, names.PELVIS_BODY))
    push = ScheduledPush(
        index=0,
        body_name=names.PELVIS_BODY,
        body_id=pelvis,
        start_time_s=0.0,
        duration_s=0.1,
        force_world_n=np.array([0.0, 50.0, 0.0]),
        point_in_body_m=np.array([0.0, 0.0, 0.1]),
    )
    ((point, force),) = push_arrows(data, [push])
    np.testing.assert_allclose(
        point, data.xpos[pelvis] + data.xmat[pelvis].reshape(3, 3) @ [0.0, 0.0, 0.1]
    )
    np.testing.assert_array_equal(force, [0.0, 50.0, 0.0])
