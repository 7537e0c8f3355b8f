"""The simulation scene: the Walker robot file plus a ground, a light and a camera, in memory.

The robot MJCF stays free of the floor (Pinocchio reads it as is); the scene is an ``MjSpec`` built
from that file, so nothing is written to disk. The world body's new geoms come first in the geom
list, so geom ids differ from the robot-only model; bodies, joints, sites, sensors, actuators and
keyframes keep their ids (``build_scene`` checks it), so the ids in
:class:`walker_sim.robot.walker.WalkerModel` are valid in the scene model too.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from walker_sim.errors import ModelError
from walker_sim.robot import names
from walker_sim.robot.walker import default_mjcf_path, keyframe_qpos
from walker_sim.sim.ground import GroundParams, ground_preset, heightfield_samples

_HFIELD_BASE_M = 0.05  # thickness of the heightfield's solid base below its lowest point [m]
_OFFSCREEN_SIZE = (1280, 960)  # offscreen framebuffer (width, height) [px] for rendering


@dataclass(frozen=True, eq=False)
class Scene:
    """A compiled scene and the ids that only exist in it."""

    mj_model: mujoco.MjModel
    ground: GroundParams
    floor_geom_id: int
    foot_geom_ids: tuple[int, int]  # (left, right), ids in this scene model

    def ground_height_m(self, x_m: float, y_m: float) -> float:
        """Height of the ground surface at (x, y) in the world [m] (bilinear on a heightfield)."""
        if self.ground.is_flat:
            return 0.0
        model = self.mj_model
        hfield_id = int(model.geom_dataid[self.floor_geom_id])
        nrow = int(model.hfield_nrow[hfield_id])
        ncol = int(model.hfield_ncol[hfield_id])
        size_x, size_y, top, _ = model.hfield_size[hfield_id]
        adr = int(model.hfield_adr[hfield_id])
        data = model.hfield_data[adr : adr + nrow * ncol].reshape(nrow, ncol)
        base_z = float(model.geom_pos[self.floor_geom_id][2])
        # rows run along y, columns along x, both from -size to +size
        u = np.clip((x_m + size_x) / (2 * size_x) * (ncol - 1), 0, ncol - 1)
        v = np.clip((y_m + size_y) / (2 * size_y) * (nrow - 1), 0, nrow - 1)
        c0, r0 = min(int(u), ncol - 2), min(int(v), nrow - 2)
        fu, fv = u - c0, v - r0
        h = (
            data[r0, c0] * (1 - fu) * (1 - fv)
            + data[r0, c0 + 1] * fu * (1 - fv)
            + data[r0 + 1, c0] * (1 - fu) * fv
            + data[r0 + 1, c0 + 1] * fu * fv
        )
        return base_z + float(top) * float(h)


def scene_spec(ground: GroundParams, mjcf_path: Path | None = None) -> mujoco.MjSpec:
    """MjSpec of the robot at ``mjcf_path`` (default: the shipped Walker) standing on ``ground``."""
    path = mjcf_path if mjcf_path is not None else default_mjcf_path()
    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except ValueError as exc:
        raise ModelError(f"{path}: MuJoCo cannot load the model: {exc}") from exc

    spec.visual.global_.offwidth = _OFFSCREEN_SIZE[0]
    spec.visual.global_.offheight = _OFFSCREEN_SIZE[1]
    spec.visual.headlight.ambient = [0.3, 0.3, 0.3]
    spec.visual.headlight.diffuse = [0.5, 0.5, 0.5]
    spec.add_texture(
        name=names.SKY_TEXTURE,
        type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
        rgb1=[0.55, 0.7, 0.85],
        rgb2=[0.1, 0.15, 0.2],
        width=256,
        height=256,
    )
    spec.add_texture(
        name=names.FLOOR_TEXTURE,
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.25, 0.42, 0.22] if ground.kind == "lawn" else [0.55, 0.55, 0.55],
        rgb2=[0.20, 0.36, 0.18] if ground.kind == "lawn" else [0.45, 0.45, 0.45],
        width=512,
        height=512,
    )
    material = spec.add_material(name=names.FLOOR_MATERIAL, texrepeat=[20, 20], reflectance=0.05)
    material.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = names.FLOOR_TEXTURE

    light = spec.worldbody.add_light(name=names.SCENE_LIGHT)
    light.pos = [0.0, -1.0, 3.5]
    light.dir = [0.0, 0.3, -1.0]
    light.castshadow = True

    floor = spec.worldbody.add_geom(name=names.FLOOR_GEOM)
    if ground.is_flat:
        floor.type = mujoco.mjtGeom.mjGEOM_PLANE
        floor.size = [0.0, 0.0, 0.05]  # infinite plane; 0.05 m grid spacing for rendering
    else:
        samples = heightfield_samples(ground)
        n = samples.shape[0]
        spec.add_hfield(
            name=names.FLOOR_HFIELD,
            size=[ground.extent_m, ground.extent_m, ground.roughness_m, _HFIELD_BASE_M],
            nrow=n,
            ncol=n,
            userdata=samples.ravel().tolist(),
        )
        floor.type = mujoco.mjtGeom.mjGEOM_HFIELD
        floor.hfieldname = names.FLOOR_HFIELD
        # the mean surface height is z = 0, like the flat ground's
        floor.pos = [0.0, 0.0, -ground.roughness_m * float(samples.mean())]
    floor.material = names.FLOOR_MATERIAL
    floor.contype = 1
    floor.conaffinity = 1
    floor.condim = 3
    floor.priority = 1  # the floor's solref/solimp/friction decide its contacts
    floor.solref = [ground.solref_timeconst_s, ground.solref_dampratio]
    floor.solimp = list(ground.solimp)
    floor.friction = list(ground.friction)
    return spec


def build_scene(
    ground: GroundParams | str = "rigid",
    mjcf_path: Path | None = None,
    timestep_s: float | None = None,
) -> Scene:
    """Compile the scene: the robot on ``ground`` (a GroundParams or a preset name).

    ``timestep_s`` overrides the robot file's physics timestep (1 ms) when given.
    """
    params = ground_preset(ground) if isinstance(ground, str) else ground
    spec = scene_spec(params, mjcf_path)
    if timestep_s is not None:
        if not (np.isfinite(timestep_s) and 0.0 < timestep_s <= 0.01):
            raise ModelError(f"timestep_s must be in (0, 0.01] s, got {timestep_s!r}")
        spec.option.timestep = timestep_s
    try:
        model = spec.compile()
    except ValueError as exc:
        raise ModelError(f"the scene on {params.kind!r} ground does not compile: {exc}") from exc
    path = mjcf_path if mjcf_path is not None else default_mjcf_path()
    robot = mujoco.MjModel.from_xml_path(str(path))
    same_ids = (
        model.nbody == robot.nbody
        and model.njnt == robot.njnt
        and model.nsite == robot.nsite
        and model.nu == robot.nu
        and np.array_equal(model.sensor_adr, robot.sensor_adr)
    )
    if not same_ids:
        raise ModelError(f"{path}: the scene changed the robot's body, joint, site or sensor ids")

    def geom(name: str) -> int:
        return int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name))

    return Scene(
        mj_model=model,
        ground=params,
        floor_geom_id=geom(names.FLOOR_GEOM),
        foot_geom_ids=(geom(names.LEFT_FOOT.geom), geom(names.RIGHT_FOOT.geom)),
    )


@dataclass(frozen=True)
class StandingResult:
    """Outcome of :func:`simulate_standing`.

    Attributes:
        sinkage_m: mean depth of the two sole centres below the local ground surface at the end.
        pelvis_drift_m: pelvis displacement between ``settle_s`` and the end [m].
        pelvis_height_m: pelvis height at the end [m].
        min_pelvis_height_m: lowest pelvis height over the run [m].
        max_tilt_rad: largest pelvis tilt from upright over the run [rad].
    """

    sinkage_m: float
    pelvis_drift_m: float
    pelvis_height_m: float
    min_pelvis_height_m: float
    max_tilt_rad: float


def simulate_standing(
    scene: Scene,
    keyframe: str = names.KEYFRAME_WALK_READY,
    duration_s: float = 2.0,
    settle_s: float = 0.5,
) -> StandingResult:
    """Hold ``keyframe`` with the servos (ctrl = keyframe) on the scene's ground and measure it."""
    model = scene.mj_model
    data = mujoco.MjData(model)
    key_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, keyframe)
    if key_id < 0:
        keyframe_qpos(model, keyframe)  # raises ModelError naming the valid keyframes
    mujoco.mj_resetDataKeyframe(model, data, key_id)
    mujoco.mj_forward(model, data)
    pelvis = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, names.PELVIS_BODY)
    soles = [
        mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, foot.sole_site) for foot in names.FEET
    ]
    n_steps = int(round(duration_s / model.opt.timestep))
    n_settle = int(round(settle_s / model.opt.timestep))
    settled = data.xpos[pelvis].copy()
    min_height = float(data.xpos[pelvis][2])
    max_tilt = 0.0
    for step in range(n_steps):
        mujoco.mj_step(model, data)
        if step + 1 == n_settle:
            settled = data.xpos[pelvis].copy()
        min_height = min(min_height, float(data.xpos[pelvis][2]))
        # pelvis z axis in the world is the last column of xmat; tilt = angle from vertical
        max_tilt = max(max_tilt, float(np.arccos(np.clip(data.xmat[pelvis][8], -1.0, 1.0))))
    depth = [
        scene.ground_height_m(float(data.site_xpos[s][0]), float(data.site_xpos[s][1]))
        - float(data.site_xpos[s][2])
        for s in soles
    ]
    return StandingResult(
        sinkage_m=float(np.mean(depth)),
        pelvis_drift_m=float(np.linalg.norm(data.xpos[pelvis] - settled)),
        pelvis_height_m=float(data.xpos[pelvis][2]),
        min_pelvis_height_m=min_height,
        max_tilt_rad=max_tilt,
    )
