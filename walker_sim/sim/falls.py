"""Fall detection for the full-body robot: what touched the ground, how low, how tilted."""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from walker_sim.core.zmp import SupportPolygon
from walker_sim.robot import names
from walker_sim.robot.walker import WalkerModel, sole_footprint_xy_m


@dataclass(frozen=True)
class FallCriteria:
    """A fall: a non-foot body on the ground, the pelvis too low, or the torso too tilted."""

    pelvis_min_height_m: float
    torso_tilt_max_rad: float


@dataclass(frozen=True)
class Fall:
    time_s: float
    reason: str


class FallDetector:
    """Checks the ground-truth MuJoCo state after each physics step."""

    def __init__(
        self,
        robot: WalkerModel,
        scene_model: mujoco.MjModel,
        floor_geom_id: int,
        criteria: FallCriteria,
    ) -> None:
        model = scene_model
        self._criteria = criteria
        self._floor_geom = floor_geom_id
        self._foot_bodies = {foot.body_id for foot in robot.feet}
        self._pelvis = robot.pelvis_body_id
        self._torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, names.TORSO_BODY)
        self._geom_body = model.geom_bodyid.copy()
        # Per geom: does it belong to a foot (a plain list: indexed per contact, every tick).
        self._geom_on_foot = [int(b) in self._foot_bodies for b in model.geom_bodyid]
        self._model = model
        self._cos_max_tilt = math.cos(criteria.torso_tilt_max_rad)

    def check(self, data: mujoco.MjData, time_s: float) -> Fall | None:
        floor, on_foot = self._floor_geom, self._geom_on_foot
        # One array of (geom1, geom2) pairs: indexing data.contact[i] builds an object per contact.
        for g1, g2 in data.contact.geom.tolist():
            if g1 == floor:
                other = g2
            elif g2 == floor:
                other = g1
            else:
                continue
            if not on_foot[other]:
                body = int(self._geom_body[other])
                body_name = mujoco.mj_id2name(self._model, mujoco.mjtObj.mjOBJ_BODY, body)
                return Fall(time_s, f"{body_name} touched the ground")
        pelvis_z = float(data.xpos[self._pelvis, 2])
        if pelvis_z < self._criteria.pelvis_min_height_m:
            return Fall(
                time_s,
                f"pelvis at {pelvis_z:.3f} m, below {self._criteria.pelvis_min_height_m:.3f} m",
            )
        up_z = float(data.xmat[self._torso, 8])  # world z of the torso's z axis
        if up_z < self._cos_max_tilt:
            tilt = math.acos(float(np.clip(up_z, -1.0, 1.0)))
            return Fall(
                time_s,
                # 4 decimals: the first tick over the limit is often within 1e-3 rad of it
                f"torso tilted {tilt:.4f} rad, over the "
                f"{self._criteria.torso_tilt_max_rad:.3f} rad limit",
            )
        return None


def cp_outside_feet_m(robot: WalkerModel, data: mujoco.MjData, cp_xy_m: np.ndarray) -> float:
    """How far [m] the capture point ``cp_xy_m`` lies outside both feet (0 inside).

    The support is the convex hull of the two whole sole rectangles (no margin), placed where
    MuJoCo has them. A CP outside it runs away as e^{wt} whatever the ankles do (the LIPM): the
    robot is falling, even if it has not fallen yet. Both feet count whether or not they carry
    weight: a robot rocking from foot to foot with its CP between them (seen after a wide last
    step) unloads one foot at a time, and is not falling."""
    soles = [sole_footprint_xy_m(data, foot) for foot in robot.feet]
    polygon = SupportPolygon.from_vertices(np.vstack(soles))
    x, y = float(cp_xy_m[0]), float(cp_xy_m[1])
    px, py = polygon.project_point(x, y)
    return math.hypot(x - px, y - py)
