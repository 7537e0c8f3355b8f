"""The log of a walker run: its JSON channels, and samples written in batches.

A logged tick copies what its messages need out of the live state (the estimator, the
controller and MuJoCo update their arrays in place) into a :class:`LogSample`, and queues it;
:class:`BatchedLog` builds and writes the messages of the queued samples together.

Why batches: written one logged tick at a time, the messages of a tick (five JSON channels, 21
body transforms, the markers) took about 285 µs between control ticks against 135 µs in a warm
loop: the logging code and the control code kept pushing each other out of the CPU caches. In
batches the writes take about 190 µs per sample. On the nominal eCPT lawn walk at 100 Hz, in
one process, 8 interleaved pairs of runs each (2-core machine, 2026-12-17), logging added a
median 16.1 % to the wall time of a run one tick at a time (``BATCH_SPAN_S = 0``) and 9.6 % in
batches of 0.5 s (11.6 % in batches of 1 s).

What the file holds does not change: the run's events are queued with the samples, and the
queue is written in order, so the recorder sees the same messages in the same order and flushes
at the same ones; the log is the same bytes as one written tick by tick
(``tests/test_run_log.py``). Only when the file reaches the disk moves: a process killed with
SIGKILL loses up to :data:`BATCH_SPAN_S` more simulated time than the recorder's flush period.
When the run raises, the queue is written before the error leaves :meth:`WalkerRun.run`. A NaN
in a logged field raises when its sample is written, up to one batch after its tick.
"""

from __future__ import annotations

import contextlib
import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import mujoco
import numpy as np

from walker_sim.control.estimator import StateEstimate
from walker_sim.control.walking import WalkingController
from walker_sim.errors import SimulationDiverged
from walker_sim.logs.foxglove_scene import Markers, SceneLogger, push_arrows
from walker_sim.logs.recorder import CP_FIELDS, CP_TOPIC, NS_PER_S, Recorder, object_schema
from walker_sim.robot.walker import WalkerModel, footprint_xy_m
from walker_sim.sim.pushes import ScheduledPush

#: Simulated time [s] after which the queued samples and events are written.
BATCH_SPAN_S = 0.5

_SWING_FOOT = {-1: "none", 0: "left", 1: "right"}

_SUPPORT_POLYGON = (
    "the controller's support polygon: the soles of the supporting feet less the ZMP margin "
    "(controller.zmp_margin_m), where the desired ZMP is kept; not the soles themselves"
)


def register_channels(rec: Recorder) -> None:
    """The JSON channels of a walker run, with their JSON Schemas."""
    rec.add_channel(
        "/com",
        object_schema(
            [
                "ref_x_m",
                "ref_y_m",
                "command_x_m",
                "command_y_m",
                "command_z_m",
                "est_x_m",
                "est_y_m",
                "est_z_m",
                "true_x_m",
                "true_y_m",
                "true_z_m",
                "est_vx_m_s",
                "est_vy_m_s",
                "true_vx_m_s",
                "true_vy_m_s",
            ]
        ),
    )
    rec.add_channel(CP_TOPIC, object_schema(CP_FIELDS))
    zmp_fields = dict.fromkeys(
        [
            "ref_x_m",
            "ref_y_m",
            "desired_x_m",
            "desired_y_m",
            "applied_x_m",
            "applied_y_m",
            "measured_x_m",
            "measured_y_m",
            "true_x_m",
            "true_y_m",
            "shift_x_m",
            "shift_y_m",
        ],
        "number",
    )
    rec.add_channel("/zmp", object_schema({**zmp_fields, "saturated": "boolean"}))
    rec.add_channel(
        "/support",
        {
            "type": "object",
            "properties": {
                "segment": {"type": "integer"},
                "double_support": {"type": "boolean"},
                "swing_foot": {"type": "string"},
                "polygon_x_m": {
                    "type": "array",
                    "items": {"type": "number"},
                    "description": _SUPPORT_POLYGON,
                },
                "polygon_y_m": {
                    "type": "array",
                    "items": {"type": "number"},
                    "description": _SUPPORT_POLYGON,
                },
                "left_force_z_n": {"type": "number"},
                "right_force_z_n": {"type": "number"},
            },
        },
    )
    rec.add_channel("/pelvis", object_schema(["x_m", "y_m", "z_m", "tilt_rad"]))


@dataclass(frozen=True, slots=True)
class BodyPoseCopy:
    """Body poses copied out of ``MjData`` at a logged tick (a :class:`BodyPoses`)."""

    xpos: np.ndarray
    xquat: np.ndarray


@dataclass(frozen=True, slots=True)
class LogSample:
    """What one logged tick's messages need, copied out of the live state.

    Lists hold Python floats with the bits of the arrays they come from; names follow the
    message fields (world frame, SI units).
    """

    t_ns: int
    com_ref_xy_m: list[float]
    com_command_m: list[float]
    com_est_m: list[float]
    com_true_m: list[float]
    com_vel_est_m_s: list[float]
    com_vel_true_m_s: list[float]
    cp_ref_xy_m: list[float]
    cp_target_xy_m: list[float]
    cp_est_xy_m: list[float]
    cp_true_xy_m: list[float]
    zmp_ref_xy_m: list[float]
    zmp_desired_xy_m: list[float]
    zmp_applied_xy_m: list[float]
    zmp_measured_xy_m: list[float]
    zmp_true_xy_m: list[float]
    zmp_saturated: bool
    zmp_shift_xy_m: list[float]
    segment_index: int
    double_support: bool
    swing_foot: int
    polygon_xy_m: np.ndarray
    foot_force_z_n: list[float]
    bodies: BodyPoseCopy
    sole_pos_m: tuple[np.ndarray, ...]
    sole_xmat: tuple[np.ndarray, ...]
    pushes: list[tuple[np.ndarray, np.ndarray]]
    pelvis_m: list[float]
    pelvis_xmat_zz: float


def take_sample(
    t_ns: int,
    controller: WalkingController,
    est: StateEstimate,
    truth: StateEstimate,
    data: mujoco.MjData,
    robot: WalkerModel,
    active_pushes: Sequence[ScheduledPush],
) -> LogSample:
    """Copy what the messages of the tick at `t_ns` need (cheap: a few small copies)."""
    s, out = controller.sample, controller.output
    polygon = controller.polygon
    soles = [foot.sole_site_id for foot in robot.feet]
    pelvis = robot.pelvis_body_id
    return LogSample(
        t_ns=t_ns,
        com_ref_xy_m=s.com_ref_xy_m.tolist(),
        com_command_m=out.com_command_m.tolist(),
        com_est_m=est.com_m.tolist(),
        com_true_m=truth.com_m.tolist(),
        com_vel_est_m_s=est.com_vel_m_s.tolist(),
        com_vel_true_m_s=truth.com_vel_m_s.tolist(),
        cp_ref_xy_m=s.cp_ref_xy_m.tolist(),
        cp_target_xy_m=out.cp_target_xy_m.tolist(),
        cp_est_xy_m=est.cp_xy_m.tolist(),
        cp_true_xy_m=truth.cp_xy_m.tolist(),
        zmp_ref_xy_m=s.zmp_ref_xy_m.tolist(),
        zmp_desired_xy_m=out.zmp_desired_xy_m.tolist(),
        zmp_applied_xy_m=out.zmp_applied_xy_m.tolist(),
        zmp_measured_xy_m=est.zmp_xy_m.tolist(),
        zmp_true_xy_m=truth.zmp_xy_m.tolist(),
        zmp_saturated=bool(out.saturated),
        zmp_shift_xy_m=controller.zmp_control.shift_xy_m.tolist(),
        segment_index=int(s.segment_index),
        double_support=bool(s.double_support),
        swing_foot=int(s.swing_foot),
        polygon_xy_m=(polygon.vertices_xy_m.copy() if polygon is not None else np.zeros((0, 2))),
        foot_force_z_n=est.foot_force_z_n.tolist(),
        bodies=BodyPoseCopy(data.xpos.copy(), data.xquat.copy()),
        sole_pos_m=tuple(data.site_xpos[i].copy() for i in soles),
        sole_xmat=tuple(data.site_xmat[i].copy() for i in soles),
        pushes=push_arrows(data, active_pushes),
        pelvis_m=data.xpos[pelvis].tolist(),
        pelvis_xmat_zz=float(data.xmat[pelvis, 8]),
    )


@dataclass(frozen=True, slots=True)
class _Event:
    t_ns: int
    kind: str
    message: str
    level: str
    fields: dict[str, Any]


class BatchedLog:
    """Queues the samples and events of a walker run and writes them in batches, in order (see
    the module docstring). Call :meth:`drain` at the end of the run, before the verdict."""

    def __init__(self, recorder: Recorder, model: mujoco.MjModel, robot: WalkerModel) -> None:
        self.recorder = recorder
        self.robot = robot
        register_channels(recorder)
        self.scene = SceneLogger(recorder, model)
        self.scene.log_static(0)
        self._batch_span_ns = round(BATCH_SPAN_S * NS_PER_S)
        self._queue: deque[LogSample | _Event] = deque()

    def add(self, sample: LogSample) -> None:
        """Queue `sample`; write the queue once it spans a batch."""
        queue = self._queue
        queue.append(sample)
        if sample.t_ns - queue[0].t_ns >= self._batch_span_ns:
            self.drain()

    def event(self, t_ns: int, kind: str, message: str, level: str, **fields: Any) -> None:
        """Queue an event for :meth:`Recorder.event`, after the samples before it."""
        self._queue.append(_Event(t_ns, kind, message, level, fields))

    def drain(self) -> None:
        """Write everything queued, oldest first. A sample that raises (a NaN) is dropped; what
        came after it stays queued."""
        queue = self._queue
        while queue:
            item = queue.popleft()
            if isinstance(item, _Event):
                self.recorder.event(item.t_ns, item.kind, item.message, item.level, **item.fields)
            else:
                self._write(item)

    def drain_after_error(self) -> None:
        """:meth:`drain` while another exception is on its way out: samples that raise are
        skipped, so that the log keeps everything else up to the error."""
        while self._queue:
            with contextlib.suppress(SimulationDiverged):
                self.drain()

    def _write(self, x: LogSample) -> None:
        rec, t_ns = self.recorder, x.t_ns
        com_ref, com_cmd, est, true = x.com_ref_xy_m, x.com_command_m, x.com_est_m, x.com_true_m
        rec.log(
            "/com",
            t_ns,
            {
                "ref_x_m": com_ref[0],
                "ref_y_m": com_ref[1],
                "command_x_m": com_cmd[0],
                "command_y_m": com_cmd[1],
                "command_z_m": com_cmd[2],
                "est_x_m": est[0],
                "est_y_m": est[1],
                "est_z_m": est[2],
                "true_x_m": true[0],
                "true_y_m": true[1],
                "true_z_m": true[2],
                "est_vx_m_s": x.com_vel_est_m_s[0],
                "est_vy_m_s": x.com_vel_est_m_s[1],
                "true_vx_m_s": x.com_vel_true_m_s[0],
                "true_vy_m_s": x.com_vel_true_m_s[1],
            },
        )
        rec.log(
            CP_TOPIC,
            t_ns,
            {
                "ref_x_m": x.cp_ref_xy_m[0],
                "ref_y_m": x.cp_ref_xy_m[1],
                "target_x_m": x.cp_target_xy_m[0],
                "target_y_m": x.cp_target_xy_m[1],
                "est_x_m": x.cp_est_xy_m[0],
                "est_y_m": x.cp_est_xy_m[1],
                "true_x_m": x.cp_true_xy_m[0],
                "true_y_m": x.cp_true_xy_m[1],
            },
        )
        rec.log(
            "/zmp",
            t_ns,
            {
                "ref_x_m": x.zmp_ref_xy_m[0],
                "ref_y_m": x.zmp_ref_xy_m[1],
                "desired_x_m": x.zmp_desired_xy_m[0],
                "desired_y_m": x.zmp_desired_xy_m[1],
                "applied_x_m": x.zmp_applied_xy_m[0],
                "applied_y_m": x.zmp_applied_xy_m[1],
                "measured_x_m": x.zmp_measured_xy_m[0],
                "measured_y_m": x.zmp_measured_xy_m[1],
                "true_x_m": x.zmp_true_xy_m[0],
                "true_y_m": x.zmp_true_xy_m[1],
                "saturated": x.zmp_saturated,
                "shift_x_m": x.zmp_shift_xy_m[0],
                "shift_y_m": x.zmp_shift_xy_m[1],
            },
        )
        vertices = x.polygon_xy_m
        rec.log(
            "/support",
            t_ns,
            {
                "segment": x.segment_index,
                "double_support": x.double_support,
                "swing_foot": _SWING_FOOT[x.swing_foot],
                "polygon_x_m": vertices[:, 0].tolist(),
                "polygon_y_m": vertices[:, 1].tolist(),
                "left_force_z_n": x.foot_force_z_n[0],
                "right_force_z_n": x.foot_force_z_n[1],
            },
        )
        feet = self.robot.feet
        self.scene.log_tick(
            t_ns,
            x.bodies,
            Markers(
                com_m=est,
                cp_ref_xy_m=x.cp_ref_xy_m,
                cp_est_xy_m=x.cp_est_xy_m,
                zmp_desired_xy_m=x.zmp_desired_xy_m,
                zmp_applied_xy_m=x.zmp_applied_xy_m,
                zmp_measured_xy_m=x.zmp_measured_xy_m,
                support_polygon_xy_m=vertices,
                footprints=[
                    footprint_xy_m(p, r, foot)
                    for p, r, foot in zip(x.sole_pos_m, x.sole_xmat, feet, strict=True)
                ],
                pushes=x.pushes,
            ),
        )
        pelvis = x.pelvis_m
        rec.log(
            "/pelvis",
            t_ns,
            {
                "x_m": pelvis[0],
                "y_m": pelvis[1],
                "z_m": pelvis[2],
                "tilt_rad": math.acos(min(1.0, max(-1.0, x.pelvis_xmat_zz))),
            },
        )
