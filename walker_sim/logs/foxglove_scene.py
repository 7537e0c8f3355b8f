"""The robot and the walking quantities as Foxglove 3D data, logged next to the JSON channels.

Three typed (protobuf) channels on the run's :class:`~walker_sim.logs.recorder.Recorder`:

``/scene`` (``foxglove.SceneUpdate``)
    Logged once by :meth:`SceneLogger.log_static`: one entity per MuJoCo body, ``frame_id`` = the
    body's name, ``frame_locked``, built from the body's visible geoms (group < 3, alpha > 0).
``/tf`` (``foxglove.FrameTransforms``)
    Each :meth:`SceneLogger.log_tick`: the pose of every body but the world in ``world``.
``/markers`` (``foxglove.SceneUpdate``, frame ``world``)
    Each :meth:`SceneLogger.log_tick`: CoM, planned and measured capture point, desired, applied
    and measured ZMP, support polygon, footprints and one arrow per active push (:class:`Markers`).

Quaternions: MuJoCo stores (w, x, y, z); Foxglove's ``Quaternion`` is (x, y, z, w). The SDK's
message objects are immutable, so only the constant parts (colours, sizes, identity orientation,
entity metadata) are built once and shared between ticks.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import foxglove
import mujoco
import numpy as np
from foxglove import messages as fm

from walker_sim.errors import SimulationDiverged
from walker_sim.logs.recorder import NS_PER_S
from walker_sim.plots import palette

if TYPE_CHECKING:
    from walker_sim.logs.recorder import Recorder
    from walker_sim.sim.pushes import ScheduledPush

SCENE_TOPIC = "/scene"
TF_TOPIC = "/tf"
MARKERS_TOPIC = "/markers"
WORLD_FRAME = "world"

#: Length of a push arrow per newton of force [m/N] (a 100 N push draws 0.5 m).
PUSH_ARROW_M_PER_N = 0.005
#: Side of the square drawn for an infinite MuJoCo plane [m].
INFINITE_PLANE_SIDE_M = 20.0
#: Thickness of the slab drawn for a plane [m]; its top face is the plane.
PLANE_THICKNESS_M = 0.01
#: Most heightfield samples drawn along a side (the field is subsampled beyond).
HFIELD_MAX_SAMPLES = 96
#: MuJoCo geom groups 0-2 are visible by default; higher groups usually hold collision geoms.
VISIBLE_GEOM_GROUPS = 3
#: Ground-level markers float this far above ``Markers.ground_z_m`` [m]: just over the Walker's
#: 3 cm sole plates, which would hide them otherwise.
MARKER_LIFT_M = 0.035

FloatArray = np.ndarray
VecLike = Sequence[float] | np.ndarray


class BodyPoses(Protocol):
    """What :meth:`SceneLogger.log_tick` reads of the simulator: an ``MjData``, or a copy of its
    body poses taken at the logged tick."""

    @property
    def xpos(self) -> FloatArray:
        """Body positions in the world (nbody, 3) [m]."""
        ...

    @property
    def xquat(self) -> FloatArray:
        """Body orientations in the world (nbody, 4), (w, x, y, z)."""
        ...


@dataclass
class Markers:
    """What :meth:`SceneLogger.log_tick` draws in the world frame (all positions [m], world).

    Attributes:
        com_m: CoM position (3,).
        cp_ref_xy_m: planned (reference) capture point (2,), drawn translucent.
        cp_est_xy_m: measured (estimated) capture point (2,), drawn solid.
        zmp_desired_xy_m: ZMP the CP control law asks for, eq. (9), before projection (2,).
        zmp_applied_xy_m: ZMP after projection onto the support polygon, the one commanded (2,).
        zmp_measured_xy_m: ZMP measured from the foot force/torque sensors (2,).
        support_polygon_xy_m: support polygon vertices in order (n, 2); (0, 2) when there is none.
        footprints: sole rectangles, each (4, 2) corners in order (e.g. both feet, from
            :func:`walker_sim.robot.walker.sole_footprint_xy_m`).
        pushes: active pushes, each (application point (3,), force [N] (3,)), both in the world.
        ground_z_m: height at which ground-level markers (CP, ZMP, polygon, footprints) are drawn.
    """

    com_m: VecLike
    cp_ref_xy_m: VecLike
    cp_est_xy_m: VecLike
    zmp_desired_xy_m: VecLike
    zmp_applied_xy_m: VecLike
    zmp_measured_xy_m: VecLike
    support_polygon_xy_m: FloatArray
    footprints: Sequence[FloatArray] = field(default_factory=list)
    pushes: Sequence[tuple[FloatArray, FloatArray]] = field(default_factory=list)
    ground_z_m: float = 0.0


_MARKER_ARRAYS = (
    "com_m",
    "cp_ref_xy_m",
    "cp_est_xy_m",
    "zmp_desired_xy_m",
    "zmp_applied_xy_m",
    "zmp_measured_xy_m",
    "support_polygon_xy_m",
)


def push_arrows(
    data: mujoco.MjData, pushes: Sequence[ScheduledPush]
) -> list[tuple[FloatArray, FloatArray]]:
    """(application point in the world [m], force in the world [N]) of each push in `pushes`
    (e.g. ``PushApplier.active_forces()``), for :attr:`Markers.pushes`."""
    arrows = []
    for push in pushes:
        rotation = data.xmat[push.body_id].reshape(3, 3)
        point_world_m = data.xpos[push.body_id] + rotation @ push.point_in_body_m
        arrows.append((point_world_m, np.asarray(push.force_world_n, dtype=float)))
    return arrows


def _color(rgb: VecLike, alpha: float = 1.0) -> fm.Color:
    return fm.Color(r=float(rgb[0]), g=float(rgb[1]), b=float(rgb[2]), a=float(alpha))


def _quat_xyzw(quat_wxyz: VecLike) -> fm.Quaternion:
    """MuJoCo (w, x, y, z) to a Foxglove quaternion (x, y, z, w)."""
    w, x, y, z = (float(v) for v in quat_wxyz)
    return fm.Quaternion(x=x, y=y, z=z, w=w)


def _pose(pos_m: VecLike, quat_wxyz: VecLike) -> fm.Pose:
    return fm.Pose(
        position=fm.Vector3(x=float(pos_m[0]), y=float(pos_m[1]), z=float(pos_m[2])),
        orientation=_quat_xyzw(quat_wxyz),
    )


def _rotate_wxyz(q: VecLike, v: VecLike) -> FloatArray:
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(q, dtype=float))
    return mat.reshape(3, 3) @ np.asarray(v, dtype=float)


def arrow_quat_xyzw(direction: VecLike) -> tuple[float, float, float, float]:
    """Rotation (x, y, z, w) taking +x (a Foxglove arrow's axis) onto the unit `direction`."""
    dx, dy, dz = (float(v) for v in direction)
    w = 1.0 + dx
    if w < 1e-9:  # opposite to +x: half a turn about z
        return (0.0, 0.0, 1.0, 0.0)
    # half-way quaternion: (1 + x.d, x cross d), normalised
    qy, qz = -dz, dy
    norm = math.sqrt(w * w + qy * qy + qz * qz)
    return (0.0, qy / norm, qz / norm, w / norm)


def _binary_stl(vertices_m: FloatArray, faces: np.ndarray) -> bytes:
    """A binary STL of a triangle mesh (normals left zero: viewers recompute them)."""
    tri = vertices_m[faces].astype("<f4")  # (n, 3, 3)
    record = np.zeros(len(faces), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    record["v"] = tri
    return b"walker_sim mesh".ljust(80, b"\0") + struct.pack("<I", len(faces)) + record.tobytes()


class SceneLogger:
    """Logs the robot (``/scene``), its body poses (``/tf``) and the markers (``/markers``).

    ``mj_model`` None (a LIPM run) logs only ``/markers``. Call :meth:`log_static` once, then
    :meth:`log_tick` at the log rate.
    """

    def __init__(self, recorder: Recorder, mj_model: mujoco.MjModel | None) -> None:
        self._recorder = recorder
        self._model = mj_model
        context = recorder.context
        self._markers_channel = foxglove.channels.SceneUpdateChannel(MARKERS_TOPIC, context=context)
        self._scene_channel: foxglove.channels.SceneUpdateChannel | None = None
        self._tf_channel: foxglove.channels.FrameTransformsChannel | None = None
        self.body_frames: tuple[str, ...] = ()
        if mj_model is not None:
            self._scene_channel = foxglove.channels.SceneUpdateChannel(SCENE_TOPIC, context=context)
            self._tf_channel = foxglove.channels.FrameTransformsChannel(TF_TOPIC, context=context)
            self.body_frames = tuple(_body_frame(mj_model, b) for b in range(mj_model.nbody))
        # Constant message parts, shared by every tick.
        self._identity = fm.Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)
        self._com_color = _color(palette.COM_RGB)
        self._cp_ref_color = _color(palette.CP_RGB, 0.45)
        self._cp_est_color = _color(palette.CP_RGB)
        self._zmp_colors = (
            _color(palette.ZMP_DESIRED_RGB),
            _color(palette.ZMP_APPLIED_RGB),
            _color(palette.ZMP_MEASURED_RGB),
        )
        self._support_color = _color(palette.SUPPORT_EDGE_RGB)
        self._footprint_color = _color(palette.FOOTPRINT_RGB)
        self._push_color = _color(palette.PUSH_RGB)
        self._com_size = fm.Vector3(x=0.06, y=0.06, z=0.06)
        self._cp_ref_size = fm.Vector3(x=0.045, y=0.045, z=0.045)
        self._cp_est_size = fm.Vector3(x=0.03, y=0.03, z=0.03)
        # ZMP discs, the widest lowest, so all three stay visible when they coincide.
        self._zmp_sizes = tuple(fm.Vector3(x=d, y=d, z=0.002) for d in (0.05, 0.036, 0.022))
        self._meta = {
            "com": [fm.KeyValuePair(key="what", value="CoM (sphere) and its ground projection")],
            "capture_point": [
                fm.KeyValuePair(
                    key="what", value="capture point: planned (large, translucent), measured"
                )
            ],
            "zmp": [
                fm.KeyValuePair(
                    key="what",
                    value="ZMP discs: desired (orange, widest), applied (vermillion), "
                    "measured (purple, smallest)",
                )
            ],
            "support_polygon": [
                fm.KeyValuePair(
                    key="what",
                    value="support polygon of the controller (on the Walker the soles less its "
                    "ZMP margin: where the desired ZMP may go)",
                )
            ],
            "footprints": [fm.KeyValuePair(key="what", value="foot soles")],
            "pushes": [
                fm.KeyValuePair(
                    key="what",
                    value=f"push forces, from the application point, {PUSH_ARROW_M_PER_N} m/N",
                )
            ],
        }

    # -- once -----------------------------------------------------------------------------------

    def log_static(self, t_ns: int) -> None:
        """The robot's and the ground's geometry: one entity per body, locked to its frame."""
        if self._scene_channel is None or self._model is None:
            return
        model = self._model
        timestamp = _timestamp(t_ns)
        by_body: list[list[int]] = [[] for _ in range(model.nbody)]
        for geom in range(model.ngeom):
            if model.geom_group[geom] < VISIBLE_GEOM_GROUPS and _geom_rgba(model, geom)[3] > 0:
                by_body[int(model.geom_bodyid[geom])].append(geom)
        entities = []
        for body, geoms in enumerate(by_body):
            prims = _Primitives()
            for geom in geoms:
                prims.add_geom(model, geom)
            entities.append(
                fm.SceneEntity(
                    timestamp=timestamp,
                    frame_id=self.body_frames[body],
                    id=f"body/{self.body_frames[body]}",
                    frame_locked=True,
                    metadata=[fm.KeyValuePair(key="geoms", value=str(len(geoms)))],
                    cubes=prims.cubes,
                    spheres=prims.spheres,
                    cylinders=prims.cylinders,
                    triangles=prims.triangles,
                    models=prims.models,
                )
            )
        self._scene_channel.log(fm.SceneUpdate(entities=entities), log_time=t_ns)
        self._recorder.flush(t_ns)

    # -- every logged tick ----------------------------------------------------------------------

    def log_tick(self, t_ns: int, data: BodyPoses | None, markers: Markers) -> None:
        """Body transforms (when a model was given) and the markers, at simulation time `t_ns`.

        Raises SimulationDiverged naming the field when a value is NaN or infinite; nothing of
        the tick is logged then.
        """
        timestamp = _timestamp(t_ns)
        transforms = None
        if self._tf_channel is not None and data is not None:
            transforms = self._transforms(timestamp, data)
        update = self._marker_update(timestamp, markers)
        if transforms is not None and self._tf_channel is not None:
            self._tf_channel.log(transforms, log_time=t_ns)
        self._markers_channel.log(update, log_time=t_ns)
        self._recorder.maybe_flush(t_ns)

    def _transforms(self, timestamp: fm.Timestamp, data: BodyPoses) -> fm.FrameTransforms:
        xpos, xquat = data.xpos, data.xquat
        if not (np.isfinite(xpos).all() and np.isfinite(xquat).all()):
            for body in range(1, xpos.shape[0]):
                for what, value in (("position", xpos[body]), ("quaternion", xquat[body])):
                    if not np.isfinite(value).all():
                        bad = value[~np.isfinite(value)][0]
                        raise SimulationDiverged(
                            f"non-finite value {bad} for {TF_TOPIC} {self.body_frames[body]} {what}"
                        )
        positions = xpos.tolist()
        quats = xquat.tolist()
        frame_transform, vector3, quaternion = fm.FrameTransform, fm.Vector3, fm.Quaternion
        return fm.FrameTransforms(
            transforms=[
                frame_transform(
                    timestamp=timestamp,
                    parent_frame_id=WORLD_FRAME,
                    child_frame_id=name,
                    translation=vector3(x=p[0], y=p[1], z=p[2]),
                    rotation=quaternion(x=q[1], y=q[2], z=q[3], w=q[0]),
                )
                for name, p, q in zip(self.body_frames[1:], positions[1:], quats[1:], strict=True)
            ]
        )

    def _marker_update(self, timestamp: fm.Timestamp, m: Markers) -> fm.SceneUpdate:
        com = _floats(m.com_m)
        cp_ref, cp_est = _floats(m.cp_ref_xy_m), _floats(m.cp_est_xy_m)
        zmps = (
            _floats(m.zmp_desired_xy_m),
            _floats(m.zmp_applied_xy_m),
            _floats(m.zmp_measured_xy_m),
        )
        polygon = np.asarray(m.support_polygon_xy_m, dtype=float).reshape(-1, 2).tolist()
        footprints = [np.asarray(f, dtype=float).tolist() for f in m.footprints]
        pushes = [(_floats(p), _floats(f)) for p, f in m.pushes]
        # One sum is finite iff every term is (short of overflow): the per-field search that
        # names the culprit only runs when it is not.
        total = sum(com) + sum(cp_ref) + sum(cp_est) + sum(map(sum, zmps)) + m.ground_z_m
        total += sum(map(sum, polygon)) + sum(sum(map(sum, f)) for f in footprints)
        total += sum(sum(p) + sum(f) for p, f in pushes)
        if not math.isfinite(total):
            _check_markers(m)
        z = float(m.ground_z_m) + MARKER_LIFT_M
        point, vector3, identity = fm.Point3, fm.Vector3, self._identity

        def pose_at(x: float, y: float, zz: float) -> fm.Pose:
            return fm.Pose(position=vector3(x=x, y=y, z=zz), orientation=identity)

        cx, cy, cz = com
        com_entity = self._entity(
            timestamp,
            "com",
            spheres=[
                fm.SpherePrimitive(
                    pose=pose_at(cx, cy, cz), size=self._com_size, color=self._com_color
                )
            ],
            lines=[
                fm.LinePrimitive(
                    type=fm.LinePrimitiveLineType.LineStrip,
                    thickness=0.004,
                    points=[point(x=cx, y=cy, z=cz), point(x=cx, y=cy, z=z)],
                    color=self._com_color,
                )
            ],
        )
        cp_entity = self._entity(
            timestamp,
            "capture_point",
            spheres=[
                fm.SpherePrimitive(
                    pose=pose_at(cp_ref[0], cp_ref[1], z),
                    size=self._cp_ref_size,
                    color=self._cp_ref_color,
                ),
                fm.SpherePrimitive(
                    pose=pose_at(cp_est[0], cp_est[1], z),
                    size=self._cp_est_size,
                    color=self._cp_est_color,
                ),
            ],
        )
        zmp_entity = self._entity(
            timestamp,
            "zmp",
            cylinders=[
                fm.CylinderPrimitive(
                    pose=pose_at(p[0], p[1], z + 0.001 * i),
                    size=size,
                    bottom_scale=1.0,
                    top_scale=1.0,
                    color=color,
                )
                for i, (p, size, color) in enumerate(
                    zip(zmps, self._zmp_sizes, self._zmp_colors, strict=True)
                )
            ],
        )
        support_entity = self._entity(
            timestamp,
            "support_polygon",
            lines=[self._loop(polygon, z, 0.006, self._support_color)] if polygon else [],
        )
        feet_entity = self._entity(
            timestamp,
            "footprints",
            lines=[self._loop(f, z, 0.003, self._footprint_color) for f in footprints],
        )
        push_entity = self._entity(
            timestamp, "pushes", arrows=[self._arrow(p, f) for p, f in pushes]
        )
        return fm.SceneUpdate(
            entities=[com_entity, cp_entity, zmp_entity, support_entity, feet_entity, push_entity]
        )

    def _entity(self, timestamp: fm.Timestamp, name: str, **primitives: object) -> fm.SceneEntity:
        return fm.SceneEntity(
            timestamp=timestamp,
            frame_id=WORLD_FRAME,
            id=name,
            metadata=self._meta[name],
            **primitives,  # type: ignore[arg-type]
        )

    @staticmethod
    def _loop(
        xy: list[list[float]], z: float, thickness_m: float, color: fm.Color
    ) -> fm.LinePrimitive:
        return fm.LinePrimitive(
            type=fm.LinePrimitiveLineType.LineLoop,
            thickness=thickness_m,
            points=[fm.Point3(x=x, y=y, z=z) for x, y in xy],
            color=color,
        )

    def _arrow(self, point_m: list[float], force_n: list[float]) -> fm.ArrowPrimitive:
        magnitude_n = math.sqrt(force_n[0] ** 2 + force_n[1] ** 2 + force_n[2] ** 2)
        direction = [f / magnitude_n for f in force_n] if magnitude_n > 0 else [1.0, 0.0, 0.0]
        head_m = 0.06
        qx, qy, qz, qw = arrow_quat_xyzw(direction)
        return fm.ArrowPrimitive(
            pose=fm.Pose(
                position=fm.Vector3(x=point_m[0], y=point_m[1], z=point_m[2]),
                orientation=fm.Quaternion(x=qx, y=qy, z=qz, w=qw),
            ),
            shaft_length=max(magnitude_n * PUSH_ARROW_M_PER_N - head_m, 0.0),
            shaft_diameter=0.02,
            head_length=head_m,
            head_diameter=0.05,
            color=self._push_color,
        )


def _check_markers(m: Markers) -> None:
    for name in _MARKER_ARRAYS:
        value = np.asarray(getattr(m, name), dtype=float)
        if not np.isfinite(value).all():
            bad = value[~np.isfinite(value)][0]
            raise SimulationDiverged(f"non-finite value {bad} for {MARKERS_TOPIC}.{name}")
    if not math.isfinite(m.ground_z_m):
        raise SimulationDiverged(f"non-finite value {m.ground_z_m} for {MARKERS_TOPIC}.ground_z_m")
    for i, footprint in enumerate(m.footprints):
        if not np.isfinite(footprint).all():
            bad = footprint[~np.isfinite(footprint)][0]
            raise SimulationDiverged(f"non-finite value {bad} for {MARKERS_TOPIC}.footprints[{i}]")
    for i, (point_m, force_n) in enumerate(m.pushes):
        for what, value in (("point_world_m", point_m), ("force_world_n", force_n)):
            if not np.isfinite(value).all():
                bad = value[~np.isfinite(value)][0]
                raise SimulationDiverged(
                    f"non-finite value {bad} for {MARKERS_TOPIC}.pushes[{i}].{what}"
                )


def _floats(values: VecLike) -> list[float]:
    if isinstance(values, np.ndarray):
        return [float(v) for v in values.tolist()]
    return [float(v) for v in values]


def _timestamp(t_ns: int) -> fm.Timestamp:
    sec, nsec = divmod(int(t_ns), NS_PER_S)
    return fm.Timestamp(sec=sec, nsec=nsec)


def _body_frame(model: mujoco.MjModel, body: int) -> str:
    name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body)
    if body == 0:
        return WORLD_FRAME
    return name if name else f"body_{body}"


def _geom_rgba(model: mujoco.MjModel, geom: int) -> FloatArray:
    """The colour MuJoCo draws: the material's, times its texture's mean when textured."""
    mat = int(model.geom_matid[geom])
    if mat < 0:
        return np.asarray(model.geom_rgba[geom], dtype=float)
    rgba = np.asarray(model.mat_rgba[mat], dtype=float).copy()
    tex = int(model.mat_texid[mat][mujoco.mjtTextureRole.mjTEXROLE_RGB])
    if tex >= 0:
        adr = int(model.tex_adr[tex])
        n = int(model.tex_width[tex] * model.tex_height[tex] * model.tex_nchannel[tex])
        pixels = model.tex_data[adr : adr + n].reshape(-1, int(model.tex_nchannel[tex]))
        rgba[:3] *= pixels[:, :3].mean(axis=0) / 255.0
    return rgba


class _Primitives:
    """Foxglove primitives of one body's geoms, in the body frame."""

    def __init__(self) -> None:
        self.cubes: list[fm.CubePrimitive] = []
        self.spheres: list[fm.SpherePrimitive] = []
        self.cylinders: list[fm.CylinderPrimitive] = []
        self.triangles: list[fm.TriangleListPrimitive] = []
        self.models: list[fm.ModelPrimitive] = []

    def add_geom(self, model: mujoco.MjModel, geom: int) -> None:
        kind = int(model.geom_type[geom])
        size = np.asarray(model.geom_size[geom], dtype=float)
        pos = np.asarray(model.geom_pos[geom], dtype=float)
        quat = np.asarray(model.geom_quat[geom], dtype=float)
        color = _color(_geom_rgba(model, geom)[:3], float(_geom_rgba(model, geom)[3]))
        t = mujoco.mjtGeom
        if kind == t.mjGEOM_BOX:
            self.cubes.append(
                fm.CubePrimitive(pose=_pose(pos, quat), size=_vec(2 * size), color=color)
            )
        elif kind == t.mjGEOM_SPHERE:
            self.spheres.append(
                fm.SpherePrimitive(pose=_pose(pos, quat), size=_vec([2 * size[0]] * 3), color=color)
            )
        elif kind == t.mjGEOM_ELLIPSOID:
            self.spheres.append(
                fm.SpherePrimitive(pose=_pose(pos, quat), size=_vec(2 * size), color=color)
            )
        elif kind == t.mjGEOM_CYLINDER:
            self.cylinders.append(self._cylinder(pos, quat, size[0], 2 * size[1], color))
        elif kind == t.mjGEOM_CAPSULE:
            radius, half = size[0], size[1]
            self.cylinders.append(self._cylinder(pos, quat, radius, 2 * half, color))
            axis = _rotate_wxyz(quat, [0.0, 0.0, half])
            for end in (pos + axis, pos - axis):
                self.spheres.append(
                    fm.SpherePrimitive(
                        pose=_pose(end, quat), size=_vec([2 * radius] * 3), color=color
                    )
                )
        elif kind == t.mjGEOM_PLANE:
            half_x = size[0] if size[0] > 0 else INFINITE_PLANE_SIDE_M / 2
            half_y = size[1] if size[1] > 0 else INFINITE_PLANE_SIDE_M / 2
            centre = pos + _rotate_wxyz(quat, [0.0, 0.0, -PLANE_THICKNESS_M / 2])
            self.cubes.append(
                fm.CubePrimitive(
                    pose=_pose(centre, quat),
                    size=_vec([2 * half_x, 2 * half_y, PLANE_THICKNESS_M]),
                    color=color,
                )
            )
        elif kind == t.mjGEOM_MESH:
            mesh = int(model.geom_dataid[geom])
            v0, nv = int(model.mesh_vertadr[mesh]), int(model.mesh_vertnum[mesh])
            f0, nf = int(model.mesh_faceadr[mesh]), int(model.mesh_facenum[mesh])
            vertices = np.asarray(model.mesh_vert[v0 : v0 + nv], dtype=float)
            faces = np.asarray(model.mesh_face[f0 : f0 + nf], dtype=np.int64)
            self.models.append(
                fm.ModelPrimitive(
                    pose=_pose(pos, quat),
                    scale=_vec([1.0, 1.0, 1.0]),
                    color=color,
                    override_color=True,
                    media_type="model/stl",
                    data=_binary_stl(vertices, faces),
                )
            )
        elif kind == t.mjGEOM_HFIELD:
            self.triangles.append(_heightfield(model, geom, pos, quat, color))

    @staticmethod
    def _cylinder(
        pos: FloatArray, quat: FloatArray, radius_m: float, length_m: float, color: fm.Color
    ) -> fm.CylinderPrimitive:
        return fm.CylinderPrimitive(
            pose=_pose(pos, quat),
            size=_vec([2 * radius_m, 2 * radius_m, length_m]),
            bottom_scale=1.0,
            top_scale=1.0,
            color=color,
        )


def _vec(v: VecLike) -> fm.Vector3:
    return fm.Vector3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def _heightfield(
    model: mujoco.MjModel, geom: int, pos: FloatArray, quat: FloatArray, color: fm.Color
) -> fm.TriangleListPrimitive:
    """The heightfield's surface as an indexed triangle list, subsampled to a coarse grid."""
    hfield = int(model.geom_dataid[geom])
    nrow, ncol = int(model.hfield_nrow[hfield]), int(model.hfield_ncol[hfield])
    size_x, size_y, top, _ = (float(v) for v in model.hfield_size[hfield])
    adr = int(model.hfield_adr[hfield])
    heights = np.asarray(model.hfield_data[adr : adr + nrow * ncol]).reshape(nrow, ncol)
    rows = np.unique(np.linspace(0, nrow - 1, min(nrow, HFIELD_MAX_SAMPLES)).round().astype(int))
    cols = np.unique(np.linspace(0, ncol - 1, min(ncol, HFIELD_MAX_SAMPLES)).round().astype(int))
    ys = -size_y + 2 * size_y * rows / (nrow - 1)  # rows run along y
    xs = -size_x + 2 * size_x * cols / (ncol - 1)
    zs = top * heights[np.ix_(rows, cols)]
    points = [
        fm.Point3(x=float(x), y=float(y), z=float(zs[i, j]))
        for i, y in enumerate(ys)
        for j, x in enumerate(xs)
    ]
    n_c = len(cols)
    grid = np.arange(len(rows) * n_c).reshape(len(rows), n_c)
    a, b = grid[:-1, :-1].ravel(), grid[:-1, 1:].ravel()
    c, d = grid[1:, :-1].ravel(), grid[1:, 1:].ravel()
    indices = np.stack([a, b, d, a, d, c], axis=1).ravel().tolist()
    return fm.TriangleListPrimitive(
        pose=_pose(pos, quat), points=points, color=color, indices=indices
    )
