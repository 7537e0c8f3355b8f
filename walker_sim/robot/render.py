"""Headless still images of the Walker in a keyframe.

MuJoCo picks its OpenGL backend from ``MUJOCO_GL`` when ``mujoco`` is first imported; headless
rendering needs ``MUJOCO_GL=egl`` set before that (the CLI sets it when unset).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from walker_sim.errors import ModelError, WalkerSimError
from walker_sim.robot import names
from walker_sim.sim.ground import GroundParams, ground_preset
from walker_sim.sim.scene import build_scene


class RenderError(WalkerSimError):
    """No image could be rendered (no OpenGL context, bad output path)."""


@dataclass(frozen=True)
class CameraView:
    """A free camera looking at the robot's centre of mass.

    Attributes:
        distance_m: camera distance from the CoM [m].
        azimuth_deg: MuJoCo's camera azimuth [deg], the heading of the line of sight: 180 looks
            along -x, i.e. at the robot's front; 150 at its front, from its right.
        elevation_deg: angle of the line of sight above the horizontal [deg]; negative looks down.
    """

    distance_m: float = 2.6
    azimuth_deg: float = 150.0
    elevation_deg: float = -12.0


def render_keyframe(
    keyframe: str = names.KEYFRAME_WALK_READY,
    mjcf_path: Path | None = None,
    ground: GroundParams | None = None,
    width: int = 960,
    height: int = 720,
    view: CameraView | None = None,
) -> np.ndarray:
    """RGB image (height, width, 3) of the robot in ``keyframe`` standing on ``ground``."""
    scene = build_scene(ground if ground is not None else ground_preset("rigid"), mjcf_path)
    model = scene.mj_model
    key_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, keyframe)
    if key_id < 0:
        valid = ", ".join(model.key(i).name for i in range(model.nkey))
        raise ModelError(f"no keyframe {keyframe!r} in the model (keyframes: {valid})")
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, key_id)
    mujoco.mj_forward(model, data)

    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    v = view if view is not None else CameraView()
    cam.lookat[:] = data.subtree_com[0]
    cam.distance = v.distance_m
    cam.azimuth = v.azimuth_deg
    cam.elevation = v.elevation_deg
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except Exception as exc:  # the GL backends raise assorted types
        backend = os.environ.get("MUJOCO_GL", "<unset>")
        raise RenderError(
            f"cannot create an OpenGL context for rendering (MUJOCO_GL={backend}); headless "
            f"rendering needs MUJOCO_GL=egl set before mujoco is imported: {exc}"
        ) from exc
    try:
        renderer.update_scene(data, camera=cam)
        return renderer.render().copy()
    finally:
        renderer.close()


def save_png(image: np.ndarray, out: Path) -> Path:
    """Write an RGB image to ``out`` as PNG (creating its folder); returns the path."""
    from matplotlib import image as mpimg  # matplotlib is a dependency; its import is slow

    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        mpimg.imsave(out, image, format="png")
    except OSError as exc:
        raise RenderError(f"cannot write {out}: {exc}") from exc
    return out
