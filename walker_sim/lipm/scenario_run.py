"""Running a `model: lipm` scenario: the paper's point-mass experiment (Sec. IV.A), logged."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from walker_sim.core.capture_point import LawSpec
from walker_sim.core.footsteps import FootstepPlan, GaitParams, plan_footsteps
from walker_sim.core.zmp import foot_rectangle_xy_m
from walker_sim.lipm.simulator import LipmParams, LipmPush, LipmResult, LipmSeries, simulate
from walker_sim.logs.foxglove_scene import Markers, SceneLogger
from walker_sim.logs.recorder import CP_FIELDS, CP_TOPIC, Recorder, object_schema, seconds_to_ns
from walker_sim.runner import RunOutcome
from walker_sim.scenario import LoadedScenario, Scenario
from walker_sim.scenario_convert import (
    gait_params,
    law_spec,
    push_force_world_n,
    push_start_time_s,
)


def lipm_params(scenario: Scenario) -> LipmParams:
    cfg = scenario.lipm
    return LipmParams(
        mass_kg=cfg.mass_kg,
        com_height_m=cfg.com_height_m,
        gravity_m_s2=cfg.gravity_m_s2,
        control_period_s=cfg.control_period_s,
        zmp_lag_s=cfg.zmp_lag_s,
        fall_cp_error_m=scenario.fall.cp_error_m,
    )


def lipm_pushes(scenario: Scenario, plan: FootstepPlan) -> list[LipmPush]:
    return [
        LipmPush(
            force_xy_n=push_force_world_n(push, scenario.seed, i)[0:2],
            duration_s=push.duration_s,
            start_time_s=push_start_time_s(push.start, plan),
        )
        for i, push in enumerate(scenario.pushes)
    ]


def _polygon_margins_m(
    points_xy_m: NDArray[np.float64],
    polygon_index: NDArray[np.intp],
    polygons: tuple[NDArray[np.float64], ...],
) -> NDArray[np.float64]:
    """Signed distance of each point to its (counter-clockwise) polygon's boundary, + inside."""
    margins = np.full(points_xy_m.shape[0], np.inf)
    for index, vertices in enumerate(polygons):
        mask = polygon_index == index
        if not np.any(mask):
            continue
        p = points_xy_m[mask]
        start = vertices
        edge = np.roll(vertices, -1, axis=0) - vertices
        length = np.hypot(edge[:, 0], edge[:, 1])
        rel = p[:, None, :] - start[None, :, :]
        signed = (edge[None, :, 0] * rel[..., 1] - edge[None, :, 1] * rel[..., 0]) / length
        margins[mask] = signed.min(axis=1)
    return margins


def _metrics(result: LipmResult, series: LipmSeries, plan: FootstepPlan) -> dict[str, float]:
    n = series.t_s.shape[0]
    if result.fell[0]:
        n = int(np.searchsorted(series.t_s, result.fall_time_s[0], side="right"))
    n = max(n, 1)
    cp_err = np.hypot(*(series.cp_xy_m[0, :n] - series.cp_ref_xy_m[:n]).T)
    adj = np.hypot(*(series.zmp_applied_xy_m[0, :n] - series.zmp_ref_xy_m[:n]).T)
    margins = _polygon_margins_m(
        series.zmp_desired_xy_m[0, :n],
        series.support_polygon_index[:n],
        series.support_polygons_xy_m,
    )
    final = result.final_com_xy_m[0]
    rest = plan.final_rest_xy_m
    metrics = {
        "max_cp_error_m": float(cp_err.max()),
        "rms_cp_error_m": float(np.sqrt(np.mean(cp_err**2))),
        "peak_zmp_adjustment_m": float(adj.max()),
        "rms_zmp_adjustment_m": float(np.sqrt(np.mean(adj**2))),
        "zmp_saturated_time_s": float(result.saturated_time_s[0]),
        "min_zmp_margin_m": float(margins.min()),
    }
    if not result.fell[0]:
        metrics["final_position_error_m"] = math.hypot(final[0] - rest[0], final[1] - rest[1])
    return metrics


@dataclass(frozen=True)
class LipmRun:
    """A LIPM scenario checked and planned, ready to simulate."""

    scenario: Scenario
    params: LipmParams
    gait: GaitParams
    plan: FootstepPlan
    law_x: LawSpec
    law_y: LawSpec
    pushes: tuple[LipmPush, ...]

    def run(self, recorder: Recorder | None = None) -> RunOutcome:
        return _run(self, recorder)


def prepare_lipm_run(loaded: LoadedScenario) -> LipmRun:
    scenario = loaded.scenario
    params = lipm_params(scenario)
    gait = gait_params(scenario.gait, scenario.lipm.foot_length_m, scenario.lipm.foot_width_m)
    plan = plan_footsteps(gait, params.omega_per_s)
    return LipmRun(
        scenario=scenario,
        params=params,
        gait=gait,
        plan=plan,
        law_x=law_spec(scenario.controller.sagittal),
        law_y=law_spec(scenario.controller.lateral),
        pushes=tuple(lipm_pushes(scenario, plan)),
    )


def run_lipm_scenario(loaded: LoadedScenario, recorder: Recorder | None) -> RunOutcome:
    return prepare_lipm_run(loaded).run(recorder)


def _run(prepared: LipmRun, recorder: Recorder | None) -> RunOutcome:
    scenario, params, plan = prepared.scenario, prepared.params, prepared.plan
    result = simulate(
        prepared.gait,
        params,
        prepared.law_x,
        prepared.law_y,
        prepared.pushes,
        n_runs=1,
        record=True,
        plan=plan,
    )
    series = result.series
    if series is None:  # record=True always returns the series
        raise RuntimeError("the LIPM simulator returned no series")
    if recorder is not None:
        _log(recorder, scenario, result, series, plan)
    fell = bool(result.fell[0])
    fall_time = float(result.fall_time_s[0]) if fell else None
    reason = f"|xi - xi_ref| exceeded {params.fall_cp_error_m} m" if fell else ""
    return RunOutcome(
        name=scenario.name,
        model="lipm",
        fell=fell,
        fall_time_s=fall_time,
        fall_reason=reason,
        captured=bool(result.captured[0]),
        metrics=_metrics(result, series, plan),
    )


def _log(
    rec: Recorder, scenario: Scenario, result: LipmResult, series: LipmSeries, plan: FootstepPlan
) -> None:
    period = scenario.lipm.control_period_s
    every = max(1, round(1.0 / (scenario.log.rate_hz * period)))
    rec.add_channel(
        "/com",
        object_schema(
            [
                "ref_x_m",
                "ref_y_m",
                "est_x_m",
                "est_y_m",
                "true_x_m",
                "true_y_m",
                "est_vx_m_s",
                "est_vy_m_s",
                "true_vx_m_s",
                "true_vy_m_s",
            ]
        ),
    )
    rec.add_channel(CP_TOPIC, object_schema(CP_FIELDS))
    rec.add_channel(
        "/zmp",
        object_schema(
            {
                **dict.fromkeys(
                    [
                        "ref_x_m",
                        "ref_y_m",
                        "desired_x_m",
                        "desired_y_m",
                        "applied_x_m",
                        "applied_y_m",
                    ],
                    "number",
                ),
                "saturated": "boolean",
            }
        ),
    )
    rec.add_channel(
        "/support",
        {
            "type": "object",
            "properties": {
                "segment": {"type": "integer"},
                "double_support": {"type": "boolean"},
                "polygon_x_m": {"type": "array", "items": {"type": "number"}},
                "polygon_y_m": {"type": "array", "items": {"type": "number"}},
            },
        },
    )
    rec.add_channel("/push", object_schema(["force_x_n", "force_y_n"]))
    scene = SceneLogger(rec, None)
    z_com = scenario.lipm.com_height_m
    foot = (scenario.lipm.foot_length_m, scenario.lipm.foot_width_m)
    # Reference CoM of the plan: the LIPM walked without disturbance is exactly it.
    t = series.t_s
    n = t.shape[0]
    if result.fell[0]:
        n = int(np.searchsorted(t, result.fall_time_s[0], side="right"))
    com, vel, cp = series.com_xy_m[0], series.com_vel_xy_m_s[0], series.cp_xy_m[0]
    cp_ref, target = series.cp_ref_xy_m, series.cp_target_xy_m[0]
    zref, zdes, zapp = (
        series.zmp_ref_xy_m,
        series.zmp_desired_xy_m[0],
        series.zmp_applied_xy_m[0],
    )
    push = series.push_force_xy_n[0]
    com_ref = _reference_com(series, plan)
    last_segment = -1
    pushing = False
    for k in range(0, n):
        t_ns = seconds_to_ns(float(t[k]))
        segment = int(series.segment_index[k])
        if segment != last_segment:
            s = plan.segments[segment]
            rec.event(t_ns, "segment", f"{s.kind} {s.index} begins", segment=int(s.index))
            last_segment = segment
        active = bool(np.any(push[k] != 0.0))
        if active != pushing:
            if active:
                impulse = [float(v) for v in push[k] * scenario.pushes[0].duration_s]
                dv = [v / scenario.lipm.mass_kg for v in impulse]
                rec.event(
                    t_ns,
                    "push_start",
                    f"push of {push[k].tolist()} N",
                    force_n=[float(push[k][0]), float(push[k][1]), 0.0],
                    impulse_n_s=impulse,
                    com_velocity_change_m_s=dv,
                )
            else:
                rec.event(t_ns, "push_end", "push ends")
            pushing = active
        if k % every:
            continue
        rec.log(
            "/com",
            t_ns,
            {
                "ref_x_m": float(com_ref[k, 0]),
                "ref_y_m": float(com_ref[k, 1]),
                "est_x_m": float(com[k, 0]),
                "est_y_m": float(com[k, 1]),
                "true_x_m": float(com[k, 0]),
                "true_y_m": float(com[k, 1]),
                "est_vx_m_s": float(vel[k, 0]),
                "est_vy_m_s": float(vel[k, 1]),
                "true_vx_m_s": float(vel[k, 0]),
                "true_vy_m_s": float(vel[k, 1]),
            },
        )
        rec.log(
            CP_TOPIC,
            t_ns,
            {
                "ref_x_m": float(cp_ref[k, 0]),
                "ref_y_m": float(cp_ref[k, 1]),
                "target_x_m": float(target[k, 0]),
                "target_y_m": float(target[k, 1]),
                "est_x_m": float(cp[k, 0]),
                "est_y_m": float(cp[k, 1]),
                "true_x_m": float(cp[k, 0]),
                "true_y_m": float(cp[k, 1]),
            },
        )
        rec.log(
            "/zmp",
            t_ns,
            {
                "ref_x_m": float(zref[k, 0]),
                "ref_y_m": float(zref[k, 1]),
                "desired_x_m": float(zdes[k, 0]),
                "desired_y_m": float(zdes[k, 1]),
                "applied_x_m": float(zapp[k, 0]),
                "applied_y_m": float(zapp[k, 1]),
                "saturated": bool(np.any(np.abs(zdes[k] - zapp[k]) > 1e-12)),
            },
        )
        polygon = series.support_polygons_xy_m[int(series.support_polygon_index[k])]
        rec.log(
            "/support",
            t_ns,
            {
                "segment": segment,
                "double_support": plan.segments[segment].kind != "step",
                "polygon_x_m": [float(v) for v in polygon[:, 0]],
                "polygon_y_m": [float(v) for v in polygon[:, 1]],
            },
        )
        rec.log("/push", t_ns, {"force_x_n": float(push[k, 0]), "force_y_n": float(push[k, 1])})
        com3 = np.array([com[k, 0], com[k, 1], z_com])
        force3 = np.array([push[k, 0], push[k, 1], 0.0])
        scene.log_tick(
            t_ns,
            None,
            Markers(
                com_m=com3,
                cp_ref_xy_m=cp_ref[k],
                cp_est_xy_m=cp[k],
                zmp_desired_xy_m=zdes[k],
                zmp_applied_xy_m=zapp[k],
                zmp_measured_xy_m=zapp[k],
                support_polygon_xy_m=polygon,
                footprints=_footprints(plan, segment, foot),
                pushes=[(com3, force3)] if active else [],
            ),
        )
    if result.fell[0]:
        rec.event(
            seconds_to_ns(float(result.fall_time_s[0])),
            "fall",
            "CP error beyond the fall threshold",
            "error",
        )


def _footprints(
    plan: FootstepPlan, segment_index: int, foot_size_m: tuple[float, float]
) -> list[NDArray[np.float64]]:
    """Sole rectangles of the feet on the ground during a segment."""
    segment = plan.segments[segment_index]
    if segment.kind == "step" and segment.stance_foothold is not None:
        holds = [segment.stance_foothold]
    elif segment.kind == "initial_stand":
        holds = [0, 1]
    else:
        holds = [len(plan.footholds) - 2, len(plan.footholds) - 1]
    return [
        foot_rectangle_xy_m(
            plan.footholds[i].position_xy_m,
            foot_size_m[0],
            foot_size_m[1],
            plan.footholds[i].yaw_rad,
        )
        for i in holds
    ]


def _reference_com(series: LipmSeries, plan: FootstepPlan) -> NDArray[np.float64]:
    """Planned CoM: x' = −ω (x − ξ_ref), from rest at the start, integrated exactly per segment."""
    w = plan.omega_per_s
    out = np.empty_like(series.cp_ref_xy_m)
    x = np.asarray(plan.segments[0].cp_start_xy_m, dtype=float)
    for segment in plan.segments:
        p = np.asarray(segment.zmp_ref_xy_m)
        xi0 = np.asarray(segment.cp_start_xy_m)
        mask = series.segment_index == segment.index
        tau = series.t_s[mask] - segment.start_time_s
        out[mask] = p + np.exp(-w * tau)[:, None] * (x - p) + np.sinh(w * tau)[:, None] * (xi0 - p)
        x = (
            p
            + math.exp(-w * segment.duration_s) * (x - p)
            + math.sinh(w * segment.duration_s) * (xi0 - p)
        )
    return out
