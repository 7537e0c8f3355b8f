"""An MP4 of a logged full-body run, rendered headless from the log's ``/tf`` body poses.

The scene (robot file and ground) is rebuilt from the scenario the log's ``walker_sim.run``
metadata carries; each video frame puts every body at its logged pose (no physics), places the
geoms from the bodies, and draws the markers of the JSON topics over it: CoM (blue sphere), planned
and measured capture point (green), desired / applied / measured ZMP (orange / vermillion /
purple discs), the support polygon (yellow) and each push (red arrow, 0.005 m/N). Shadows and
reflections are off, which keeps software (EGL on the CPU) rendering fast.

Needs ``MUJOCO_GL=egl`` before MuJoCo is imported (the CLI sets it) and the ``video`` extra.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from walker_sim.errors import InputError, WalkerSimError
from walker_sim.logs.foxglove_scene import MARKER_LIFT_M, PUSH_ARROW_M_PER_N
from walker_sim.logs.reader import BodyPoses, LogSummary, Series, read_body_poses, read_log
from walker_sim.logs.reader import read_series as read_json_columns
from walker_sim.plots import palette
from walker_sim.robot import names
from walker_sim.scenario import parse_scenario
from walker_sim.sim.ground import ground_preset
from walker_sim.sim.scene import build_scene

MARKER_TOPICS = {"/com", "/cp", "/zmp", "/support"}


class RenderError(WalkerSimError):
    """No video could be rendered (no OpenGL context, no encoder)."""


@dataclass(frozen=True)
class VideoSettings:
    """Frame size [px] (multiples of 16, for H.264), frame rate [1/s] and a camera that follows
    the pelvis at `distance_m`, `azimuth_deg` (MuJoCo's: 150 looks at the robot's front from its
    right) and `elevation_deg` (negative looks down)."""

    width: int = 640
    height: int = 480
    fps: float = 30.0
    distance_m: float = 2.6
    azimuth_deg: float = 125.0
    elevation_deg: float = -18.0


@dataclass(frozen=True)
class VideoReport:
    path: Path
    frames: int
    duration_s: float


def render_log(
    log_path: Path, out_path: Path, settings: VideoSettings | None = None
) -> VideoReport:
    """Render the full-body run logged at `log_path` to the MP4 `out_path`."""
    s = settings if settings is not None else VideoSettings()
    frames = iter_frames(log_path, s)
    first = next(frames)  # checks the log and the GL context before a file is created
    writer_module = _imageio()  # after the log: a wrong input is named before a missing extra
    out_path.parent.mkdir(parents=True, exist_ok=True)
    try:
        writer = writer_module.get_writer(
            str(out_path), fps=s.fps, codec="libx264", quality=7, macro_block_size=16
        )
    except Exception as exc:
        raise RenderError(f"cannot open {out_path} for H.264 video: {exc}") from exc
    count, end_s = 0, 0.0
    try:
        for t_s, image in itertools.chain([first], frames):
            writer.append_data(image)
            count += 1
            end_s = t_s
    finally:
        writer.close()
    return VideoReport(path=out_path, frames=count, duration_s=end_s)


def iter_frames(
    log_path: Path, settings: VideoSettings | None = None, times_s: Sequence[float] | None = None
) -> Iterator[tuple[float, np.ndarray]]:
    """(time [s], RGB image (height, width, 3)) at `times_s` (default: the log's span at the
    settings' frame rate)."""
    s = settings if settings is not None else VideoSettings()
    if s.width % 16 or s.height % 16 or s.width <= 0 or s.height <= 0:
        raise InputError(
            f"video size must be positive multiples of 16 px, got {s.width} x {s.height}"
        )
    if not s.fps > 0:
        raise InputError(f"fps must be positive, got {s.fps}")
    summary = read_log(log_path)
    model = _scene_model(summary)
    poses = read_body_poses(log_path)
    body_ids = _body_ids(model, poses, log_path)
    markers = read_json_columns(log_path, MARKER_TOPICS)
    pushes = _pushes(summary)
    if s.width > model.vis.global_.offwidth or s.height > model.vis.global_.offheight:
        raise InputError(
            f"video size {s.width} x {s.height} exceeds the scene's offscreen buffer "
            f"{model.vis.global_.offwidth} x {model.vis.global_.offheight}"
        )
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)  # lights and anything not posed below
    geom_pos, geom_mat, geom_body = _geom_locals(model)
    try:
        renderer = mujoco.Renderer(model, height=s.height, width=s.width)
    except Exception as exc:  # the GL backends raise assorted types
        backend = os.environ.get("MUJOCO_GL", "<unset>")
        raise RenderError(
            f"cannot create an OpenGL context for rendering (MUJOCO_GL={backend}); headless "
            f"rendering needs MUJOCO_GL=egl set before mujoco is imported: {exc}"
        ) from exc
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.distance, camera.azimuth, camera.elevation = s.distance_m, s.azimuth_deg, s.elevation_deg
    pelvis = poses.frames.index(names.PELVIS_BODY) if names.PELVIS_BODY in poses.frames else 0
    if times_s is None:
        times_s = np.arange(0.0, float(poses.t_s[-1]) + 1e-9, 1.0 / s.fps).tolist()
    xmat = np.zeros((model.nbody, 9))
    try:
        for t_s in times_s:
            k = max(int(np.searchsorted(poses.t_s, t_s, side="right")) - 1, 0)
            _pose_bodies(data, poses, k, body_ids, xmat)
            body_mats = data.xmat[geom_body].reshape(-1, 3, 3)
            data.geom_xpos[:] = data.xpos[geom_body] + np.einsum("gij,gj->gi", body_mats, geom_pos)
            data.geom_xmat[:] = np.einsum("gij,gjk->gik", body_mats, geom_mat).reshape(-1, 9)
            lookat = poses.positions_m[k, pelvis].copy()
            lookat[2] = 0.55
            camera.lookat[:] = lookat
            renderer.update_scene(data, camera=camera)
            scene = renderer.scene
            scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
            scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
            _draw_markers(scene, markers, float(t_s), float(poses.positions_m[k, pelvis, 2]))
            _draw_pushes(scene, pushes, poses, float(t_s), k)
            yield float(t_s), renderer.render().copy()
    finally:
        renderer.close()


def _imageio() -> Any:
    try:
        import imageio.v2 as imageio
        import imageio_ffmpeg  # noqa: F401  (the encoder imageio calls)
    except ModuleNotFoundError as exc:
        raise InputError(
            f"rendering a video needs the optional 'video' extra ({exc.name} is missing): "
            "pip install 'walker-sim[video]'"
        ) from exc
    return imageio


def _scene_model(summary: LogSummary) -> mujoco.MjModel:
    run = summary.run
    if run.get("model") != "walker":
        raise InputError(
            f"{summary.path}: a {run.get('model', 'unknown')!r} run has no robot to render "
            "(only full-body 'walker' runs do)"
        )
    text = run.get("scenario_yaml")
    if not text:
        raise InputError(f"{summary.path}: the log's walker_sim.run metadata has no scenario_yaml")
    scenario = parse_scenario(
        text, f"{summary.path} (walker_sim.run scenario_yaml)", run.get("scenario_name", "run")
    )
    cfg = scenario.walker
    mjcf = Path(cfg.mjcf) if cfg.mjcf else None
    if mjcf is not None and not mjcf.is_absolute() and run.get("scenario_path"):
        mjcf = Path(run["scenario_path"]).parent / mjcf
    ground = ground_preset(cfg.ground.kind, cfg.ground.roughness_m, scenario.seed)
    return build_scene(ground, mjcf).mj_model


def _body_ids(model: mujoco.MjModel, poses: BodyPoses, log_path: Path) -> np.ndarray:
    ids = []
    for frame in poses.frames:
        body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, frame)
        if body < 0:
            raise InputError(
                f"{log_path}: /tf frame {frame!r} is no body of the scenario's robot model"
            )
        ids.append(body)
    return np.asarray(ids, dtype=int)


def _geom_locals(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each geom's position (g, 3) and rotation (g, 3, 3) in its body, and its body id (g,)."""
    mats = np.zeros((model.ngeom, 9))
    for g in range(model.ngeom):
        mujoco.mju_quat2Mat(mats[g], model.geom_quat[g])
    return model.geom_pos.copy(), mats.reshape(-1, 3, 3), model.geom_bodyid.copy()


def _pose_bodies(
    data: mujoco.MjData, poses: BodyPoses, k: int, body_ids: np.ndarray, xmat: np.ndarray
) -> None:
    positions, quats = poses.positions_m[k], poses.quats_wxyz[k]
    for j, body in enumerate(body_ids):
        if np.isfinite(positions[j]).all() and np.isfinite(quats[j]).all():
            data.xpos[body] = positions[j]
            data.xquat[body] = quats[j]
            mujoco.mju_quat2Mat(xmat[body], quats[j])
            data.xmat[body] = xmat[body]


@dataclass(frozen=True)
class _Push:
    start_s: float
    end_s: float
    body: str
    force_n: np.ndarray


def _pushes(summary: LogSummary) -> list[_Push]:
    pushes: list[_Push] = []
    start: dict[str, Any] | None = None
    for event in summary.events:
        if event.get("kind") == "push_start":
            start = event
        elif event.get("kind") == "push_end" and start is not None:
            pushes.append(_push(start, float(event.get("t_s", 0.0))))
            start = None
    if start is not None:
        pushes.append(_push(start, float("inf")))
    return pushes


def _push(start: dict[str, Any], end_s: float) -> _Push:
    return _Push(
        start_s=float(start.get("t_s", 0.0)),
        end_s=end_s,
        body=str(start.get("body", names.PELVIS_BODY)),
        force_n=np.asarray(start.get("force_n", [0.0, 0.0, 0.0]), dtype=float),
    )


def _add(
    scene: mujoco.MjvScene, kind: int, size: list[float], pos: list[float], rgba: list[float]
) -> mujoco.MjvGeom | None:
    if scene.ngeom >= scene.maxgeom:
        return None
    geom = scene.geoms[scene.ngeom]
    mujoco.mjv_initGeom(
        geom,
        kind,
        np.asarray(size, dtype=float),
        np.asarray(pos, dtype=float),
        np.eye(3).ravel(),
        np.asarray(rgba, dtype=np.float32),
    )
    scene.ngeom += 1
    return geom


def _connector(
    scene: mujoco.MjvScene,
    kind: int,
    width: float,
    a: list[float],
    b: list[float],
    rgba: list[float],
) -> None:
    geom = _add(scene, kind, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], rgba)
    if geom is not None:
        mujoco.mjv_connector(geom, kind, width, np.asarray(a, float), np.asarray(b, float))


def _sample(series: Series | None, t_s: float) -> int | None:
    if series is None or not len(series):
        return None
    return max(int(np.searchsorted(series.t_s, t_s, side="right")) - 1, 0)


def _value(series: Series, name: str, k: int) -> float | None:
    if name not in series.fields:
        return None
    v = float(series.fields[name][k])
    return v if np.isfinite(v) else None


def _draw_markers(
    scene: mujoco.MjvScene, markers: dict[str, Series], t_s: float, pelvis_z_m: float
) -> None:
    g = mujoco.mjtGeom
    z = MARKER_LIFT_M
    com = markers.get("/com")
    k = _sample(com, t_s)
    if com is not None and k is not None:
        x, y = _value(com, "est_x_m", k), _value(com, "est_y_m", k)
        cz = _value(com, "est_z_m", k)
        if x is not None and y is not None:
            top = cz if cz is not None else pelvis_z_m
            _add(scene, g.mjGEOM_SPHERE, [0.035, 0, 0], [x, y, top], [*palette.COM_RGB, 1.0])
            _connector(scene, g.mjGEOM_LINE, 2.0, [x, y, top], [x, y, z], [*palette.COM_RGB, 1.0])
    cp = markers.get("/cp")
    k = _sample(cp, t_s)
    if cp is not None and k is not None:
        for prefix, radius, alpha in (("ref", 0.024, 0.45), ("est", 0.016, 1.0)):
            x, y = _value(cp, f"{prefix}_x_m", k), _value(cp, f"{prefix}_y_m", k)
            if x is not None and y is not None:
                _add(scene, g.mjGEOM_SPHERE, [radius, 0, 0], [x, y, z], [*palette.CP_RGB, alpha])
    zmp = markers.get("/zmp")
    k = _sample(zmp, t_s)
    if zmp is not None and k is not None:
        for i, (prefix, radius, rgb) in enumerate(
            (
                ("desired", 0.026, palette.ZMP_DESIRED_RGB),
                ("applied", 0.019, palette.ZMP_APPLIED_RGB),
                ("measured", 0.012, palette.ZMP_MEASURED_RGB),
            )
        ):
            x, y = _value(zmp, f"{prefix}_x_m", k), _value(zmp, f"{prefix}_y_m", k)
            if x is not None and y is not None:
                pos = [x, y, z + 0.001 * i]
                _add(scene, g.mjGEOM_CYLINDER, [radius, 0.001, 0], pos, [*rgb, 1.0])
    support = markers.get("/support")
    k = _sample(support, t_s)
    if support is not None and k is not None:
        xs = support.lists.get("polygon_x_m", [[]])[k]
        ys = support.lists.get("polygon_y_m", [[]])[k]
        rgba = [*palette.SUPPORT_EDGE_RGB, 1.0]
        for i in range(len(xs)):
            j = (i + 1) % len(xs)
            _connector(scene, g.mjGEOM_LINE, 3.0, [xs[i], ys[i], z], [xs[j], ys[j], z], rgba)


def _draw_pushes(
    scene: mujoco.MjvScene, pushes: list[_Push], poses: BodyPoses, t_s: float, k: int
) -> None:
    for push in pushes:
        if not push.start_s <= t_s < push.end_s or push.body not in poses.frames:
            continue
        point = poses.positions_m[k, poses.frames.index(push.body)]
        if not np.isfinite(point).all():
            continue
        tip = point + push.force_n * PUSH_ARROW_M_PER_N
        _connector(
            scene,
            mujoco.mjtGeom.mjGEOM_ARROW,
            0.012,
            point.tolist(),
            tip.tolist(),
            [*palette.PUSH_RGB, 1.0],
        )
