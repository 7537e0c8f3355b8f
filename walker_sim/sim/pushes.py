"""Scripted pushes on bodies of the full-body model, through ``data.xfrc_applied``.

``xfrc_applied`` acts at the body's centre of mass; a force applied at another point needs the
matching torque (r x F with r from the CoM to the point), which is added here.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from walker_sim.errors import InputError


@dataclass(frozen=True)
class ScheduledPush:
    """A constant world-frame force on a body, at a point given in the body frame."""

    index: int
    body_name: str
    body_id: int
    start_time_s: float
    duration_s: float
    force_world_n: NDArray[np.float64]
    point_in_body_m: NDArray[np.float64]

    @property
    def end_time_s(self) -> float:
        return self.start_time_s + self.duration_s

    @property
    def impulse_n_s(self) -> NDArray[np.float64]:
        return self.force_world_n * self.duration_s


def resolve_body(model: mujoco.MjModel, body_name: str, where: str) -> int:
    body_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body_name)
    if body_id < 0:
        valid = [
            mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, i) for i in range(1, model.nbody)
        ]
        raise InputError(
            f"{where}: no body {body_name!r} in the model (bodies: {', '.join(valid)})"
        )
    return body_id


class PushApplier:
    """Writes the active pushes into ``data.xfrc_applied`` each physics step."""

    def __init__(self, pushes: tuple[ScheduledPush, ...]) -> None:
        self.pushes = pushes
        self._active = [False] * len(pushes)

    def apply(self, data: mujoco.MjData, time_s: float) -> list[tuple[str, ScheduledPush]]:
        """Set forces for `time_s`; returns the ("start" | "end", push) transitions of this step."""
        transitions: list[tuple[str, ScheduledPush]] = []
        for i, push in enumerate(self.pushes):
            active = push.start_time_s <= time_s + 1e-12 < push.end_time_s
            if active != self._active[i]:
                transitions.append(("start" if active else "end", push))
                self._active[i] = active
                if not active:
                    data.xfrc_applied[push.body_id] = 0.0
            if active:
                rotation = data.xmat[push.body_id].reshape(3, 3)
                point_world = data.xpos[push.body_id] + rotation @ push.point_in_body_m
                lever = point_world - data.xipos[push.body_id]
                data.xfrc_applied[push.body_id, :3] = push.force_world_n
                data.xfrc_applied[push.body_id, 3:] = np.cross(lever, push.force_world_n)
        return transitions

    def active_forces(self) -> list[ScheduledPush]:
        return [p for p, on in zip(self.pushes, self._active, strict=True) if on]
