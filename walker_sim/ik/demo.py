"""IK demo: the Walker in MuJoCo squats, shifts onto its left foot, lifts the right foot and back.

Every 1 ms tick the IK (reference integration) turns the scripted CoM and swing-foot targets into
joint targets for the position servos; the stance foot and the pelvis orientation are held. The
kinematic tracking error is the IK's own forward kinematics at its output q against the targets
of that tick: what the servos are asked to realise, independent of how well they do it.
"""

from __future__ import annotations

import contextlib
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from walker_sim.errors import ModelError
from walker_sim.ik.configuration import Configuration
from walker_sim.ik.walker_ik import WalkerIKParams, make_walker_ik
from walker_sim.logs.recorder import Recorder, object_schema, seconds_to_ns
from walker_sim.robot import names
from walker_sim.robot.walker import load_walker, q_pin_from_mj
from walker_sim.sim.falls import FallCriteria, FallDetector
from walker_sim.sim.scene import build_scene

TRACKING_TOPIC = "/ik/tracking"
TIMING_TOPIC = "/ik/timing"


class DemoParams(BaseModel):
    """The scripted motion (defaults in one place; unknown keys rejected)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    squat_m: float = Field(default=0.04, ge=0.0, description="CoM lowering [m]")
    lift_m: float = Field(default=0.05, ge=0.0, description="swing (right) foot lift [m]")
    hold_s: float = Field(default=0.5, gt=0.0, description="pause between phases [s]")
    squat_s: float = Field(default=1.0, gt=0.0, description="squat and rise duration [s]")
    shift_s: float = Field(default=1.5, gt=0.0, description="CoM shift duration [s]")
    lift_s: float = Field(default=1.0, gt=0.0, description="foot lift and lowering duration [s]")
    pelvis_min_height_m: float = Field(default=0.6, gt=0.0, description="fall: pelvis below [m]")
    torso_tilt_max_rad: float = Field(default=0.5, gt=0.0, description="fall: tilt beyond [rad]")


@dataclass(frozen=True)
class DemoResult:
    """Outcome of run_ik_demo; errors are maxima over every tick."""

    ticks: int
    duration_s: float
    max_com_error_m: float
    max_foot_position_error_m: float
    max_foot_orientation_error_rad: float
    max_pelvis_orientation_error_rad: float
    max_sim_com_deviation_m: float  # simulated CoM vs its target, horizontal [m] (servo tracking)
    max_sim_swing_sole_height_m: float  # highest simulated right sole centre [m] (lift realised)
    fell: bool
    fall_reason: str
    fallback_ticks: int
    ik_median_us: float
    ik_p95_us: float
    wall_s: float


def _blend(t: float, t0: float, duration: float) -> tuple[float, float]:
    """Quintic 0 -> 1 between t0 and t0 + duration, and its time derivative [1/s]."""
    tau = min(max((t - t0) / duration, 0.0), 1.0)
    s = tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)
    ds = 30.0 * tau**2 * (1.0 - tau) ** 2 / duration if 0.0 < tau < 1.0 else 0.0
    return s, ds


@dataclass(frozen=True)
class _Script:
    """Piecewise-smooth CoM and right-foot offsets from their start poses (world frame)."""

    p: DemoParams
    shift_m: np.ndarray  # CoM offset that puts it over the left sole centre, horizontal

    @property
    def phases(self) -> list[tuple[str, float]]:
        p = self.p
        return [
            ("hold", p.hold_s),
            ("squat", p.squat_s),
            ("hold", p.hold_s),
            ("shift", p.shift_s),
            ("hold", p.hold_s),
            ("lift", p.lift_s),
            ("hold", p.hold_s),
            ("lower", p.lift_s),
            ("hold", p.hold_s),
            ("shift_back", p.shift_s),
            ("hold", p.hold_s),
            ("rise", p.squat_s),
            ("hold", p.hold_s),
        ]

    @property
    def duration_s(self) -> float:
        return sum(d for _, d in self.phases)

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, str]:
        """(CoM offset, CoM velocity, foot offset, foot velocity, phase) at time t."""
        com = np.zeros(3)
        com_v = np.zeros(3)
        foot = np.zeros(3)
        foot_v = np.zeros(3)
        down = np.array([0.0, 0.0, -self.p.squat_m])
        up = np.array([0.0, 0.0, self.p.lift_m])
        signs = {"squat": (down, 1.0), "rise": (down, -1.0)}
        start, current = 0.0, "hold"
        for phase, duration in self.phases:
            s, ds = _blend(t, start, duration)
            if phase in signs:
                vec, sign = signs[phase]
                com += vec * (s if sign > 0 else -s)
                com_v += vec * sign * ds
            elif phase in ("shift", "shift_back"):
                sign = 1.0 if phase == "shift" else -1.0
                com += self.shift_m * sign * s
                com_v += self.shift_m * sign * ds
            elif phase in ("lift", "lower"):
                sign = 1.0 if phase == "lift" else -1.0
                foot += up * sign * s
                foot_v += up * sign * ds
            if start <= t < start + duration:
                current = phase
            start += duration
        return com, com_v, foot, foot_v, current


def run_ik_demo(
    out: Path | None = None,
    params: DemoParams | None = None,
    ik_params: WalkerIKParams | None = None,
    on_tick: Callable[[float, str], None] | None = None,
) -> DemoResult:
    """Run the demo; write an MCAP log to `out` if given. `on_tick(t_s, phase)` once a second."""
    p = params if params is not None else DemoParams()
    walker = load_walker()
    scene = build_scene("rigid")
    model = scene.mj_model
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)

    q0 = q_pin_from_mj(data.qpos.copy())
    ik, tasks = make_walker_ik(walker, q0, ik_params)
    dt = ik.dt
    substeps = round(dt / model.opt.timestep)
    if substeps < 1 or abs(substeps * model.opt.timestep - dt) > 1e-12:
        raise ModelError(
            f"IK period {dt} s is not a multiple of the physics timestep {model.opt.timestep} s"
        )
    detector = FallDetector(
        walker,
        model,
        scene.floor_geom_id,
        FallCriteria(p.pelvis_min_height_m, p.torso_tilt_max_rad),
    )

    com0 = ik.configuration.com_position_in_world.copy()
    left = ik.configuration.frame_placement(tasks.left_foot.frame)
    right = ik.configuration.frame_placement(tasks.right_foot.frame)
    right_p0, right_r0 = right.translation.copy(), right.rotation.copy()
    shift = np.array([left.translation[0] - com0[0], left.translation[1] - com0[1], 0.0])
    script = _Script(p, shift)
    ticks = int(round(script.duration_s / dt))

    evaluation = Configuration(walker.pin_model, q0)
    ctrl = np.zeros(model.nu)
    foot_velocity = np.zeros(6)
    worst = np.zeros(5)
    tick_times = np.zeros(ticks)
    fall_reason = ""
    max_sole_z = -math.inf
    with contextlib.ExitStack() as stack:
        recorder = (
            stack.enter_context(Recorder(out, {"command": "ik demo"})) if out is not None else None
        )
        if recorder is not None:
            recorder.add_channel(
                TRACKING_TOPIC,
                object_schema(
                    {
                        "phase": "string",
                        "com_error_m": "number",
                        "left_foot_position_error_m": "number",
                        "right_foot_position_error_m": "number",
                        "foot_orientation_error_rad": "number",
                        "pelvis_orientation_error_rad": "number",
                        "com_target_x_m": "number",
                        "com_target_y_m": "number",
                        "com_target_z_m": "number",
                        "sim_com_x_m": "number",
                        "sim_com_y_m": "number",
                        "sim_com_z_m": "number",
                        "right_foot_target_z_m": "number",
                        "sim_right_sole_z_m": "number",
                    }
                ),
            )
            recorder.add_channel(
                TIMING_TOPIC,
                object_schema(["kinematics_us", "assembly_us", "solve_us", "total_us"]),
            )
        wall0 = time.perf_counter()
        for k in range(ticks):
            t = k * dt
            com_off, com_vel, foot_off, foot_vel, phase = script.at(t)
            com_target = com0 + com_off
            tasks.com.set_target(com_target, com_vel)
            foot_velocity[:3] = foot_vel
            tasks.right_foot.set_target_pose(right_p0 + foot_off, right_r0, foot_velocity)

            t_ik = time.perf_counter()
            q_ref = ik.step(time_s=t)
            tick_times[k] = time.perf_counter() - t_ik
            walker.ctrl_from_q_joints(q_ref[7:], out=ctrl)
            data.ctrl[:] = ctrl
            for _ in range(substeps):
                mujoco.mj_step(model, data)

            evaluation.update(q_ref)
            e_com = float(np.linalg.norm(tasks.com.compute_error(evaluation)))
            e_left = tasks.left_foot.compute_error(evaluation)
            e_left_p, e_left_r = (
                float(np.linalg.norm(e_left[:3])),
                float(np.linalg.norm(e_left[3:])),
            )
            e_right = tasks.right_foot.compute_error(evaluation)
            e_right_p = float(np.linalg.norm(e_right[:3]))
            e_right_r = float(np.linalg.norm(e_right[3:]))
            e_pelvis = float(np.linalg.norm(tasks.pelvis.compute_error(evaluation)))
            errors = (e_com, max(e_left_p, e_right_p), max(e_left_r, e_right_r), e_pelvis, 0.0)
            np.maximum(worst, errors, out=worst)
            sim_com = data.subtree_com[walker.pelvis_body_id]
            worst[4] = max(worst[4], float(np.linalg.norm(sim_com[:2] - com_target[:2])))
            sim_sole = data.site_xpos[walker.right_foot.sole_site_id]
            max_sole_z = max(max_sole_z, float(sim_sole[2]))

            if recorder is not None:
                t_ns = seconds_to_ns(t)
                recorder.log(
                    TRACKING_TOPIC,
                    t_ns,
                    {
                        "phase": phase,
                        "com_error_m": e_com,
                        "left_foot_position_error_m": e_left_p,
                        "right_foot_position_error_m": e_right_p,
                        "foot_orientation_error_rad": max(e_left_r, e_right_r),
                        "pelvis_orientation_error_rad": e_pelvis,
                        "com_target_x_m": float(com_target[0]),
                        "com_target_y_m": float(com_target[1]),
                        "com_target_z_m": float(com_target[2]),
                        "sim_com_x_m": float(sim_com[0]),
                        "sim_com_y_m": float(sim_com[1]),
                        "sim_com_z_m": float(sim_com[2]),
                        "right_foot_target_z_m": float(right_p0[2] + foot_off[2]),
                        "sim_right_sole_z_m": float(sim_sole[2]),
                    },
                )
                timing = ik.timing
                recorder.log(
                    TIMING_TOPIC,
                    t_ns,
                    {
                        "kinematics_us": timing.kinematics_s * 1e6,
                        "assembly_us": timing.assembly_s * 1e6,
                        "solve_us": timing.solve_s * 1e6,
                        "total_us": tick_times[k] * 1e6,
                    },
                )
            fall = detector.check(data, t + dt)
            if fall is not None:
                fall_reason = f"t={fall.time_s:.3f} s: {fall.reason}"
                if recorder is not None:
                    recorder.event(seconds_to_ns(fall.time_s), "fall", fall.reason, "error")
                ticks = k + 1
                break
            if on_tick is not None and k % 1000 == 0:
                on_tick(t, phase)
        result = DemoResult(
            ticks=ticks,
            duration_s=ticks * dt,
            max_com_error_m=float(worst[0]),
            max_foot_position_error_m=float(worst[1]),
            max_foot_orientation_error_rad=float(worst[2]),
            max_pelvis_orientation_error_rad=float(worst[3]),
            max_sim_com_deviation_m=float(worst[4]),
            max_sim_swing_sole_height_m=max_sole_z,
            fell=bool(fall_reason),
            fall_reason=fall_reason,
            fallback_ticks=ik.solver.fallback_count,
            ik_median_us=float(np.median(tick_times[:ticks]) * 1e6),
            ik_p95_us=float(np.percentile(tick_times[:ticks], 95) * 1e6),
            wall_s=time.perf_counter() - wall0,
        )
        if recorder is not None:
            recorder.finish(
                {
                    "status": "fell" if result.fell else "ok",
                    "reason": fall_reason,
                    "max_com_error_m": f"{result.max_com_error_m:.3e}",
                    "max_foot_position_error_m": f"{result.max_foot_position_error_m:.3e}",
                    "max_foot_orientation_error_rad": (
                        f"{result.max_foot_orientation_error_rad:.3e}"
                    ),
                }
            )
        return result


def tracking_ok(result: DemoResult, position_m: float = 1e-3, angle_rad: float = 0.01) -> bool:
    """The demo's acceptance: every tick within 1 mm and 0.01 rad, and the robot standing."""
    return (
        not result.fell
        and result.max_com_error_m <= position_m
        and result.max_foot_position_error_m <= position_m
        and result.max_foot_orientation_error_rad <= angle_rad
        and result.max_pelvis_orientation_error_rad <= angle_rad
        and math.isfinite(result.max_com_error_m)
    )
