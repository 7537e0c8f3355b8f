"""Online step adjustment: the CP prediction against eq. (7), reach limits, re-planned swings,
seeded push directions, and stepping off (or never triggered) leaving the walk bit for bit."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from walker_sim.control.step_adjustment import (
    AdjustedSwing,
    Adjustment,
    StepAdjuster,
    StepAdjustmentParams,
    clamp_to_com_reach,
    clamp_to_reach,
    predicted_com_xy_m,
    replanned_swing,
    sole_corner_drop_m,
    speed_limited_target,
    support_zmp_and_offset_xy_m,
)
from walker_sim.control.swing import SwingTrajectory
from walker_sim.core.footsteps import Foothold, FootstepPlan
from walker_sim.core.zmp import SupportPolygon, foot_rectangle_xy_m
from walker_sim.errors import InputError, ScenarioError
from walker_sim.logs.reader import iter_messages
from walker_sim.runner import run_scenario
from walker_sim.scenario import LoadedScenario, parse_scenario
from walker_sim.scenario_convert import push_force_world_n

OMEGA = math.sqrt(9.81 / 0.668)


def _offset_xy_m(*args: Any) -> np.ndarray:
    """Δ of support_zmp_and_offset_xy_m (the predicted minus the planned end-of-step CP)."""
    return support_zmp_and_offset_xy_m(*args)[1]


FOOT = SupportPolygon.from_vertices(foot_rectangle_xy_m((0.5, -0.1), 0.1675, 0.11))


def _cp_at_touchdown(xi: np.ndarray, p: np.ndarray, t_s: float) -> np.ndarray:
    """Eq. (7) with a constant ZMP, integrated in small explicit steps (not the closed form)."""
    xi = xi.copy()
    dt = 1e-5
    for _ in range(round(t_s / dt)):
        xi += dt * OMEGA * (xi - p)
    return xi


def test_no_offset_while_the_foot_can_absorb_the_error() -> None:
    p_ref = np.array([0.5, -0.1])
    cp_ref = np.array([0.52, -0.08])
    cp = cp_ref + np.array([0.005, 0.003])  # small: p* = p_ref + E/(E-1) err stays in the foot
    delta = _offset_xy_m(cp, cp_ref, p_ref, FOOT, OMEGA, 0.3)
    assert np.allclose(delta, 0.0, atol=1e-12)


@pytest.mark.parametrize("time_left_s", [0.1, 0.3, 0.45])
def test_offset_is_the_cp_error_left_at_touchdown_with_the_zmp_on_the_foot_edge(
    time_left_s: float,
) -> None:
    p_ref = np.array([0.5, -0.1])
    cp_ref = np.array([0.52, -0.08])
    cp = cp_ref + np.array([0.02, 0.12])  # a lateral push: p* lies far outside the foot
    delta = _offset_xy_m(cp, cp_ref, p_ref, FOOT, OMEGA, time_left_s)
    growth = math.exp(OMEGA * time_left_s)
    p_star = p_ref + growth / (growth - 1.0) * (cp - cp_ref)
    p_edge = np.array(FOOT.project_point(float(p_star[0]), float(p_star[1])))
    assert not np.allclose(p_edge, p_star)
    # The planned end-of-step CP: the reference CP run on with the reference ZMP.
    planned_end = _cp_at_touchdown(cp_ref, p_ref, time_left_s)
    predicted_end = _cp_at_touchdown(cp, p_edge, time_left_s)
    assert np.allclose(delta, predicted_end - planned_end, atol=2e-4)
    assert delta[1] > 0.1  # it must step out toward the push


def test_predicted_com_is_the_lipm_with_the_zmp_held() -> None:
    com = np.array([0.45, -0.02])
    cp = np.array([0.62, 0.05])  # xi - c = cdot / omega
    p = np.array([0.57, -0.1])
    t_s = 0.3
    c, v = com.copy(), OMEGA * (cp - com)
    dt = 1e-5
    for _ in range(round(t_s / dt)):  # semi-implicit Euler of cddot = omega^2 (c - p)
        v += dt * OMEGA**2 * (c - p)
        c += dt * v
    assert np.allclose(predicted_com_xy_m(com, cp, p, OMEGA, t_s), c, atol=2e-5)
    assert np.allclose(predicted_com_xy_m(com, cp, p, OMEGA, 0.0), com)


def test_com_reach_shortens_a_move_but_never_turns_it_round() -> None:
    stance = Foothold("right", (0.5, -0.1), 0.0)
    com_td = np.array([0.6, 0.0])
    current = np.array([0.75, 0.1])
    # 0.25 m ahead of the CoM: pulled back to 0.15 m ahead, sideways untouched.
    far = clamp_to_com_reach(np.array([0.85, 0.14]), current, com_td, stance, 0.15)
    assert far == pytest.approx([0.75, 0.14])
    # Within reach: unchanged.
    near = clamp_to_com_reach(np.array([0.72, 0.12]), current, com_td, stance, 0.15)
    assert near == pytest.approx([0.72, 0.12])
    # The CoM lags so far that the planned landing itself is out of reach: the move forward is
    # cancelled, not reversed (the foot keeps its planned landing, it is not pulled back).
    lagging = clamp_to_com_reach(np.array([0.85, 0.1]), current, np.array([0.5, 0.0]), stance, 0.15)
    assert lagging == pytest.approx([0.75, 0.1])
    # Along the stance foot's own x: a stance foot turned by 90 degrees limits y instead.
    turned = Foothold("right", (0.5, -0.1), math.pi / 2)
    out = clamp_to_com_reach(np.array([0.3, 0.4]), np.array([0.3, 0.1]), com_td, turned, 0.15)
    assert out == pytest.approx([0.3, 0.15])


def _step_2_swing() -> tuple[FootstepPlan, SupportPolygon, SwingTrajectory]:
    """A 4-step plan of 0.25 m steps, the stance sole of step 2 and its swing (3.0 s, 0.84 s)."""
    from walker_sim.core.footsteps import GaitParams, plan_footsteps

    plan = plan_footsteps(GaitParams(steps=4, step_length_m=0.25), OMEGA)
    stance, start, landing = plan.footholds[2], plan.footholds[1], plan.footholds[3]
    support = SupportPolygon.from_vertices(
        foot_rectangle_xy_m(stance.position_xy_m, 0.1675, 0.11, stance.yaw_rad)
    )
    swing = SwingTrajectory.plan(
        3.0,
        0.84,
        np.array([*start.position_xy_m, 0.0]),
        np.array([*landing.position_xy_m, 0.0]),
        0.05,
    )
    return plan, support, swing


def test_a_forward_push_steps_no_further_than_the_com_reaches() -> None:
    plan, support, swing = _step_2_swing()
    p_ref = np.array(plan.footholds[2].position_xy_m)
    cp_ref = p_ref + np.array([0.05, 0.0])
    cp = cp_ref + np.array([0.15, 0.0])  # a hard forward push
    args = (3.6, plan, 2, cp, cp_ref, p_ref, support, swing, np.array([0.3, 0.1]), 0.0, 400.0)
    fixed_timing = StepAdjustmentParams(adapt_timing=False)
    free = StepAdjuster(replace(fixed_timing, max_reach_from_com_m=None), OMEGA).update(*args)
    com = p_ref + np.array([-0.1, 0.0])  # the CoM still well behind the stance foot
    limited = StepAdjuster(fixed_timing, OMEGA).update(*args, com_m=com)
    assert free is not None and limited is not None
    time_left = swing.end_time_s - 3.6
    p_edge = np.array(support.project_point(float(p_ref[0]) + 1.0, float(p_ref[1])))
    com_td = predicted_com_xy_m(com, cp, p_edge, OMEGA, time_left)
    assert limited.landing_xy_m[0] == pytest.approx(com_td[0] + 0.15)
    assert plan.footholds[3].position_xy_m[0] < limited.landing_xy_m[0] < free.landing_xy_m[0]


def _retiming_case() -> tuple[dict[str, Any], SupportPolygon, SwingTrajectory, Foothold, Foothold]:
    from walker_sim.core.footsteps import GaitParams, plan_footsteps

    gait = GaitParams(
        steps=4,
        step_length_m=0.25,
        step_period_s=1.2,
        double_support_s=0.36,
        initial_double_support_s=1.2,
    )
    plan = plan_footsteps(gait, OMEGA)
    segment = plan.step_segment(2)
    stance, landing, previous = plan.footholds[2], plan.footholds[3], plan.footholds[1]
    support = SupportPolygon.from_vertices(
        foot_rectangle_xy_m(stance.position_xy_m, 0.1675, 0.11, stance.yaw_rad)
    )
    swing = SwingTrajectory.plan(
        segment.start_time_s + 0.36,
        0.84,
        np.array([*previous.position_xy_m, 0.0]),
        np.array([*landing.position_xy_m, 0.0]),
        0.05,
    )
    t = 3.25  # 0.35 s before the planned touchdown
    p_ref = np.array(stance.position_xy_m)
    cp_ref = np.array(segment.cp_ref_xy_m(t - segment.start_time_s, OMEGA))
    cp = cp_ref + np.array([0.12, 0.0])  # a hard forward push
    foot = np.array(swing.horizontal(t)[0][0:2])
    kwargs = {
        "time_s": t,
        "plan": plan,
        "step_index": 2,
        "cp_xy_m": cp,
        "cp_ref_xy_m": cp_ref,
        "zmp_ref_xy_m": p_ref,
        "support": support,
        "swing": swing,
        "swing_foot_xy_m": foot,
        "swing_foot_force_z_n": 0.0,
        "stance_foot_force_z_n": 400.0,
    }
    return kwargs, support, swing, landing, stance


def _left_for_next_step(
    adjustment: Adjustment, kwargs: dict[str, Any], support: SupportPolygon
) -> float:
    """|Δ| on the re-planned walk: the CP error the support cannot absorb by its touchdown."""
    t, cp, p_ref = kwargs["time_s"], kwargs["cp_xy_m"], kwargs["zmp_ref_xy_m"]
    step = adjustment.plan.step_segment(2)
    left = _offset_xy_m(
        cp,
        np.array(step.cp_ref_xy_m(t - step.start_time_s, OMEGA)),
        p_ref,
        support,
        OMEGA,
        step.end_time_s - t,
    )
    return float(np.hypot(*left))


@pytest.mark.parametrize("speed_m_s", [1.0, 3.0])
def test_a_push_beyond_reach_lands_earlier_and_leaves_less_to_the_next_step(
    speed_m_s: float,
) -> None:
    kwargs, support, swing, landing, stance = _retiming_case()
    com = np.array(stance.position_xy_m) + np.array([0.05, 0.0])
    fixed = StepAdjuster(StepAdjustmentParams(adapt_timing=False), OMEGA).update(
        **kwargs, com_m=com
    )
    params = StepAdjustmentParams(max_swing_speed_m_s=speed_m_s)
    retimed = StepAdjuster(params, OMEGA).update(**kwargs, com_m=com)
    assert fixed is not None and retimed is not None
    assert fixed.earlier_s == 0.0 and fixed.plan.step_durations_s == (1.2,) * 4
    t = kwargs["time_s"]
    # Fixed timing: the reach limits leave part of the CP error for the next step.
    assert _left_for_next_step(fixed, kwargs, support) > params.retime_residual_m
    # Retimed: earlier on the 10 ms grid, within the time and swing-speed limits.
    earlier = retimed.earlier_s
    assert earlier > 0.0 and round(earlier / 0.01) == pytest.approx(earlier / 0.01, abs=1e-9)
    time_left = swing.end_time_s - earlier - t
    assert time_left >= params.min_retimed_time_left_s - 1e-9
    assert retimed.time_left_s == pytest.approx(time_left)
    target = np.array(retimed.landing_xy_m)
    assert np.hypot(*(target - kwargs["swing_foot_xy_m"])) <= speed_m_s * time_left + 1e-9
    assert np.allclose(clamp_to_reach(target, stance, landing.side, params), target)
    new_step = retimed.plan.step_segment(2)
    assert new_step.end_time_s == pytest.approx(swing.end_time_s - earlier, abs=1e-12)
    assert retimed.plan.step_segment(3).start_time_s == pytest.approx(new_step.end_time_s)
    assert retimed.swing is not None
    assert retimed.swing.end_time_s == pytest.approx(new_step.end_time_s, abs=1e-12)
    position, _ = retimed.swing.horizontal(t)  # no jump in the foot reference
    assert np.allclose(position[0:2], kwargs["swing_foot_xy_m"], atol=1e-12)
    assert np.allclose(retimed.swing.horizontal(retimed.swing.end_time_s)[0][0:2], target)
    left = _left_for_next_step(retimed, kwargs, support)
    assert left < _left_for_next_step(fixed, kwargs, support) - 0.05
    if speed_m_s > 2.0:  # a fast enough foot: the support absorbs all but the tolerance
        assert left <= params.retime_residual_m + 1e-9
    else:  # the swing speed binds before that
        assert left > params.retime_residual_m


def _landed_after_a_prediction(
    params: StepAdjustmentParams,
) -> tuple[StepAdjuster, dict[str, Any], Adjustment, Adjustment, np.ndarray, float]:
    """A step moved by a prediction 0.35 s before its touchdown (of a 0.84 s swing) whose foot is
    down 0.15 s later, 6 cm short of the re-planned swing's reference: (the adjuster, the
    prediction's arguments, the prediction, the landing, the foot, its time)."""
    kwargs, _, _, _, _ = _retiming_case()
    adjuster = StepAdjuster(params, OMEGA)
    predicted = adjuster.update(**kwargs)
    assert predicted is not None and predicted.kind == "predicted"
    assert predicted.swing is not None
    t = kwargs["time_s"] + 0.15
    foot = np.array(predicted.swing.horizontal(t)[0][0:2]) - np.array([0.06, 0.0])
    landed = adjuster.update(
        **{
            **kwargs,
            "time_s": t,
            "plan": predicted.plan,
            "swing": predicted.swing,
            "swing_foot_xy_m": foot,
            "swing_foot_force_z_n": 200.0,
        }
    )
    assert landed is not None and landed.kind == "landed" and landed.swing is not None
    return adjuster, kwargs, predicted, landed, foot, t


def test_a_foot_loaded_late_in_a_replanned_swing_has_landed_early() -> None:
    """The second half of the swing is the whole swing's, from its lift-off: a re-planned swing
    starts at its re-plan, and a foot on the ground after a late re-plan was read as not landed,
    so the next predictions dragged it along the ground (held-out push 12 of seed 2054: CPS on
    the lawn bounced on the foot and fell in the final stand)."""
    kwargs, _, swing, landing, _ = _retiming_case()
    # Loaded at lift-off (first half of the swing): not a landing, and no prediction either.
    lift_off = {**kwargs, "time_s": swing.start_time_s + 0.05, "swing_foot_force_z_n": 200.0}
    assert StepAdjuster(StepAdjustmentParams(adapt_timing=False), OMEGA).update(**lift_off) is None
    # The landing 0.2 s before touchdown is in the last quarter of the swing, though in the first
    # half of the re-planned one.
    adjuster, kwargs, predicted, landed, foot, t = _landed_after_a_prediction(
        StepAdjustmentParams(adapt_timing=False)
    )
    assert predicted.swing is not None and predicted.swing.duration_s == pytest.approx(0.35)
    assert np.allclose(landed.plan.footholds[3].position_xy_m, foot)
    assert landed.swing is not None
    assert np.allclose(landed.swing.horizontal(landed.swing.end_time_s)[0][0:2], foot)
    assert landing.position_xy_m != landed.plan.footholds[3].position_xy_m
    # Once landed, the step is no longer adjusted, even if the foot bounces off the ground.
    bounced = {**kwargs, "time_s": t + 0.02, "plan": landed.plan, "swing": landed.swing}
    assert adjuster.update(**{**bounced, "swing_foot_xy_m": foot}) is None


def test_a_foot_down_early_is_held_where_it_stands() -> None:
    """What is left of the swing of a foot that is down holds it there, on the ground and at rest.
    Re-planned to the landing like a swing in the air, its reference rose back to the clearance
    and came down again in what was left (held-out push 34 of seed 2057, CPT on rigid ground: up
    to 3 cm and down at 2.7 m/s in the last 37 ms, and the walk fell 5 s later;
    ``push_recovery/mild_backward_toward_stance_cpt_rigid_stepping``)."""
    _, _, _, landed, foot, t = _landed_after_a_prediction(
        StepAdjustmentParams(adapt_timing=False, hold_landed_foot=True)
    )
    swing = landed.swing
    assert swing is not None and swing.end_time_s > t + 0.1
    yaw = landed.plan.footholds[3].yaw_rad
    for tau in np.linspace(t, swing.end_time_s, 9):
        position, velocity = swing.horizontal(float(tau))
        assert np.allclose(position, [*foot, yaw])
        assert np.allclose(velocity, 0.0)
        assert swing.height(float(tau)) == (swing.ground_z_m, 0.0)
        assert swing.height_acceleration(float(tau)) == 0.0
    # Without the option (the default): re-planned up to 60 % of the swing height.
    *_, old, _, _ = _landed_after_a_prediction(StepAdjustmentParams(adapt_timing=False))
    assert old.swing is not None
    peak = max(old.swing.height(float(tau))[0] for tau in np.linspace(t, old.swing.end_time_s, 41))
    assert peak - old.swing.ground_z_m >= 0.6 * old.swing.height_m - 1e-9


def test_reach_clamp_never_crosses_the_legs_and_limits_the_step() -> None:
    params = StepAdjustmentParams()
    stance = Foothold("right", (0.5, -0.1), 0.0)
    inward = clamp_to_reach(np.array([0.6, -0.3]), stance, "left", params)
    assert inward[1] == pytest.approx(-0.1 + params.min_step_width_m)
    far = clamp_to_reach(np.array([1.5, 1.5]), stance, "left", params)
    assert far[0] == pytest.approx(0.5 + params.max_step_length_m)
    assert far[1] == pytest.approx(-0.1 + params.max_step_width_m)
    # In the stance foot's frame when it is turned.
    turned = Foothold("left", (0.0, 0.0), math.pi / 2)
    point = clamp_to_reach(np.array([0.0, 0.0]), turned, "right", params)
    # the right foot's side of a foot facing +y is +x
    assert point == pytest.approx([params.min_step_width_m, 0.0])


def test_a_later_touchdown_lets_a_cp_inside_the_stance_sole_come_to_the_held_in_foot() -> None:
    """Toward the stance foot the width limit holds the landing 2 cm inward (the legs never
    cross). With the CP inside the stance sole's outer edge, where the ZMP is, the CP moves
    toward the swinging foot for as long as the single support lasts: with
    max_later_touchdown_s the step lands later (never more than that), by default it does not.
    A CP beyond the edge runs outward, and no later touchdown is taken."""
    plan, support, swing = _step_2_swing()
    p_ref = np.array(plan.footholds[2].position_xy_m)  # the left stance foot, y = 0.1
    cp_ref = p_ref + np.array([0.05, -0.03])
    t = 3.5
    foot = np.array(swing.horizontal(t)[0][0:2])
    planned_s = plan.segments[2].duration_s
    edge_y = max(y for _, y in support.vertices_xy_m)

    def adjust(later_s: float, cp_error_y: float, cp_error_x: float = 0.0) -> Adjustment:
        cp = cp_ref + np.array([cp_error_x, cp_error_y])
        args = (t, plan, 2, cp, cp_ref, p_ref, support, swing, foot, 0.0, 400.0)
        adjustment = StepAdjuster(
            StepAdjustmentParams(max_later_touchdown_s=later_s), OMEGA
        ).update(*args)
        assert adjustment is not None
        return adjustment

    assert cp_ref[1] + 0.06 < edge_y < cp_ref[1] + 0.09
    default, later = adjust(0.0, 0.06), adjust(0.2, 0.06)
    assert default.earlier_s == 0.0
    assert -0.2 - 1e-9 <= later.earlier_s < 0.0
    assert later.plan.segments[2].duration_s == pytest.approx(planned_s - later.earlier_s)
    assert later.time_left_s == pytest.approx(default.time_left_s - later.earlier_s)
    assert later.swing is not None and later.swing.end_time_s == pytest.approx(
        swing.end_time_s - later.earlier_s
    )
    assert later.landing_xy_m == pytest.approx(default.landing_xy_m)  # still held in
    beyond = adjust(0.2, 0.09)
    assert beyond.earlier_s >= 0.0
    # A forward CP error that the step length already cuts: waiting would leave more out of reach
    # along the foot, so the touchdown stays.
    forward = adjust(0.2, 0.06, cp_error_x=0.1)
    assert forward.landing_xy_m[0] == pytest.approx(
        plan.footholds[2].position_xy_m[0] + StepAdjustmentParams().max_step_length_m
    )
    assert forward.earlier_s == 0.0
    # Toward the swinging foot, beyond the 0.40 m width: earlier, as without the option (a later
    # touchdown is only for a landing held in).
    outward = adjust(0.2, -0.15)
    assert outward.earlier_s == adjust(0.0, -0.15).earlier_s > 0.0


def test_backward_reach_has_its_own_limit() -> None:
    stance = Foothold("right", (0.5, -0.1), 0.0)
    both_ways = StepAdjustmentParams(max_step_backward_m=None)
    behind = clamp_to_reach(np.array([-0.5, 0.1]), stance, "left", both_ways)
    assert behind[0] == pytest.approx(0.5 - both_ways.max_step_length_m)
    short_back = StepAdjustmentParams()
    assert short_back.max_step_backward_m == pytest.approx(0.15)
    behind = clamp_to_reach(np.array([-0.5, 0.1]), stance, "left", short_back)
    assert behind[0] == pytest.approx(0.5 - 0.15)
    ahead = clamp_to_reach(np.array([1.5, 0.1]), stance, "left", short_back)
    assert ahead[0] == pytest.approx(0.5 + short_back.max_step_length_m)
    # In the stance foot's frame: a foot facing +y steps back toward -y.
    turned = Foothold("left", (0.0, 0.0), math.pi / 2)
    point = clamp_to_reach(np.array([0.2, -0.6]), turned, "right", short_back)
    assert point == pytest.approx([0.2, -0.15])
    with pytest.raises(InputError, match="max_step_backward_m"):
        StepAdjustmentParams(max_step_backward_m=-0.1)


def test_reach_limits_are_checked() -> None:
    with pytest.raises(InputError, match="min_step_width_m"):
        StepAdjustmentParams(min_step_width_m=0.5, max_step_width_m=0.4)
    with pytest.raises(InputError, match="dead_band_m"):
        StepAdjustmentParams(dead_band_m=-1.0)
    with pytest.raises(InputError, match="max_reach_from_com_m"):
        StepAdjustmentParams(max_reach_from_com_m=0.0)
    with pytest.raises(InputError, match="min_double_support_load"):
        StepAdjustmentParams(min_double_support_load=0.5)


def _forward_swing() -> SwingTrajectory:
    """A 0.84 s swing 0.5 m forward, 5 cm high, from t = 1 s."""
    return SwingTrajectory.plan(
        start_time_s=1.0,
        duration_s=0.84,
        start_xy_yaw=np.array([0.0, 0.1, 0.0]),
        end_xy_yaw=np.array([0.5, 0.1, 0.0]),
        height_m=0.05,
    )


def test_replanned_swing_is_continuous_holds_clearance_and_lands_at_rest() -> None:
    swing = _forward_swing()
    t0 = 1.5
    new = replanned_swing(swing, t0, np.array([0.7, 0.35, 0.0]), settle_s=0.1)
    for t in (t0, t0 + 1e-9):
        (p_old, v_old), (p_new, v_new) = swing.horizontal(t), new.horizontal(t)
        assert np.allclose(p_old, p_new, atol=1e-9) and np.allclose(v_old, v_new, atol=1e-6)
        assert new.height(t) == pytest.approx(swing.height(t), abs=1e-6)
    end = swing.end_time_s
    arrival = t0 + new.arrival_s
    position, velocity = new.horizontal(arrival)
    assert np.allclose(position, [0.7, 0.35, 0.0]) and np.allclose(velocity, 0.0, atol=1e-9)
    # Over its new foothold before it comes down, then down at rest at the planned time.
    heights = [new.height(t)[0] for t in np.linspace(t0, arrival, 50)]
    assert min(heights) >= min(swing.height(t0)[0], 0.6 * 0.05) - 1e-9
    z_end, dz_end = new.height(end)
    assert z_end == pytest.approx(0.0, abs=1e-9) and dz_end == pytest.approx(0.0, abs=1e-9)
    # Finite-difference rate of the height matches the analytic one.
    for t in (t0 + 0.05, arrival + 0.03):
        h = 1e-6
        fd = (new.height(t + h)[0] - new.height(t - h)[0]) / (2 * h)
        assert fd == pytest.approx(new.height(t)[1], abs=1e-5)


@pytest.mark.parametrize("t0", [1.50, 1.70])  # 0.34 s and 0.14 s before touchdown
def test_a_replanned_swing_with_a_descent_time_comes_down_slowly_and_lands_at_rest(
    t0: float,
) -> None:
    swing = _forward_swing()
    descent, end = 0.15, swing.end_time_s
    target = np.array([0.6, 0.2, 0.0])
    abrupt = replanned_swing(swing, t0, target, settle_s=0.05)
    new = replanned_swing(swing, t0, target, settle_s=0.05, descent_s=descent)
    times = np.linspace(t0, end, 4001)
    # The horizontal motion is the abrupt settle's; only the height differs.
    for t in times[::200]:
        assert np.allclose(new.horizontal(t)[0], abrupt.horizontal(t)[0], atol=1e-12)
    # Continuous with the old swing, and in height and rate throughout (finite differences).
    assert new.height(t0) == pytest.approx(swing.height(t0), abs=1e-9)
    z = np.array([new.height(t)[0] for t in times])
    dz = np.array([new.height(t)[1] for t in times])
    assert np.max(np.abs(np.diff(z))) < 1e-4 and np.max(np.abs(np.diff(dz))) < 5e-3
    assert np.allclose(np.gradient(z, times)[1:-1], dz[1:-1], atol=2e-3)
    # At rest on the ground at touchdown, in the air until then.
    z_end, dz_end = new.height(end)
    assert z_end == pytest.approx(0.0, abs=1e-9) and dz_end == pytest.approx(0.0, abs=1e-9)
    assert float(np.min(z[:-1])) > 0.0
    # The descent starts at least `descent` before touchdown and is at most half as fast.
    assert abrupt.descent_start_s == abrupt.arrival_s
    assert new.descent_start_s <= max(end - t0 - descent, 0.0) + 1e-12
    abrupt_peak = -min(abrupt.height(t)[1] for t in times)
    assert -float(np.min(dz)) < 0.5 * abrupt_peak
    if new.descent_start_s > 0.0:  # from rest at the clearance: a quintic peaks at 1.875 h / T
        top = new.height(t0 + new.descent_start_s)[0]
        assert -float(np.min(dz)) == pytest.approx(1.875 * top / (end - t0 - new.descent_start_s))
    with pytest.raises(InputError, match="swing_descent_s"):
        StepAdjustmentParams(swing_descent_s=0.0)


def test_a_foot_read_loaded_high_above_the_stance_sole_has_not_landed() -> None:
    """The ankle F/T sensor reads the foot's own inertia too: a foot brought down hard by a
    re-planned swing read 30-60 N with no contact, 3.5 cm up, and was taken for landed there
    (``push_recovery/random_cpt_rigid_stepping``, 4.765 s). With ``contact_height_m`` such a foot
    is not down, in the swing (``update``) nor in the double support after it (``touchdown``);
    one as loaded within that height of the stance sole is."""
    params = StepAdjustmentParams(adapt_timing=False, contact_height_m=0.02)
    kwargs, _, _, _, _ = _retiming_case()
    adjuster = StepAdjuster(params, OMEGA)
    predicted = adjuster.update(**kwargs)
    assert predicted is not None and predicted.kind == "predicted" and predicted.swing is not None
    t = kwargs["time_s"] + 0.15  # the last quarter of the swing
    foot = np.array(predicted.swing.horizontal(t)[0][0:2])
    later = {
        **kwargs,
        "time_s": t,
        "plan": predicted.plan,
        "swing": predicted.swing,
        "swing_foot_xy_m": foot,
        "swing_foot_force_z_n": 60.0,
    }
    in_air = adjuster.update(**later, swing_sole_height_m=0.035)
    assert in_air is None or in_air.kind == "predicted"
    landed = adjuster.update(**later, swing_sole_height_m=0.015)
    assert landed is not None and landed.kind == "landed"
    # Without the setting the force alone decides, as before; with it, both must hold.
    assert StepAdjuster(replace(params, contact_height_m=None), OMEGA).is_down(31.0, 0.035)
    assert not adjuster.is_down(31.0, 0.035)
    assert not adjuster.is_down(30.0, 0.0)
    # In the double support: a late foot read loaded high up is not re-anchored yet.
    hold = predicted.plan.footholds[3]
    away = np.array(hold.position_xy_m) + np.array([0.1, 0.0])
    fresh = StepAdjuster(params, OMEGA)
    assert fresh.touchdown(3.7, kwargs["plan"], 3, away, None, 60.0, sole_height_m=0.03) is None
    down = fresh.touchdown(3.7, kwargs["plan"], 3, away, None, 60.0, sole_height_m=0.01)
    assert down is not None and down.kind == "landed"


def test_the_contact_height_setting_is_checked_and_reaches_the_adjuster() -> None:
    from walker_sim.control.scenario_run import step_adjustment_params
    from walker_sim.scenario import StepAdjustmentConfig

    for bad in (0.0, -0.01, math.inf, math.nan):
        with pytest.raises(InputError, match="contact_height_m"):
            StepAdjustmentParams(contact_height_m=bad)
    for bad in (0.0, 0.5):
        with pytest.raises(ValueError, match="contact_height_m"):
            StepAdjustmentConfig(enabled=True, contact_height_m=bad)
    assert StepAdjustmentConfig().contact_height_m is None
    assert StepAdjustmentParams().contact_height_m is None
    config = StepAdjustmentConfig(enabled=True, contact_height_m=0.02)
    assert step_adjustment_params(config) == StepAdjustmentParams(contact_height_m=0.02)


def test_the_swing_descent_setting_reaches_the_adjuster() -> None:
    """Off by default; the scenario key sets the adjuster's parameter, and nothing else."""
    from walker_sim.control.scenario_run import step_adjustment_params
    from walker_sim.scenario import StepAdjustmentConfig

    assert StepAdjustmentConfig().swing_descent_s is None
    assert StepAdjustmentParams().swing_descent_s is None
    config = StepAdjustmentConfig(enabled=True, swing_descent_s=0.15)
    assert step_adjustment_params(config) == StepAdjustmentParams(swing_descent_s=0.15)


def _peak_speed_m_s(swing: AdjustedSwing) -> float:
    times = np.linspace(swing.start_time_s, swing.start_time_s + swing.arrival_s, 2001)
    return max(float(np.hypot(*swing.horizontal(t)[1][0:2])) for t in times)


@pytest.mark.parametrize(
    ("t0", "target"),
    [
        (1.64, (0.10, 0.10)),  # 0.2 s before touchdown, sent back 0.4 m against a forward swing
        (1.50, (0.50, 0.45)),  # mid swing, 0.35 m sideways
        (1.70, (0.75, 0.10)),  # late, 0.25 m further ahead
    ],
)
def test_a_move_is_cut_where_the_replanned_swing_reaches_the_speed_limit(
    t0: float, target: tuple[float, float]
) -> None:
    swing = SwingTrajectory.plan(
        1.0, 0.84, np.array([0.0, 0.1, 0.0]), np.array([0.5, 0.1, 0.0]), 0.05
    )
    current, wanted = np.array([0.5, 0.1]), np.array(target)
    end, settle, limit = swing.end_time_s, 0.05, 1.5
    unlimited = replanned_swing(swing, t0, np.array([*wanted, 0.0]), settle)
    assert _peak_speed_m_s(unlimited) > limit  # the case needs the limit
    cut = speed_limited_target(swing, t0, current, wanted, settle, end, limit)
    # On the way from the current landing point to the wanted one, not past it ...
    s = float((cut - current) @ (wanted - current) / ((wanted - current) @ (wanted - current)))
    assert 0.0 < s < 1.0
    assert np.allclose(cut, current + s * (wanted - current), atol=1e-12)
    # ... and exactly where the swing re-planned to it peaks at the limit (to the sampling).
    limited = replanned_swing(swing, t0, np.array([*cut, 0.0]), settle)
    assert _peak_speed_m_s(limited) == pytest.approx(limit, rel=0.01)
    # A move the limit allows is kept whole.
    small = current + 0.02 * (wanted - current) / np.linalg.norm(wanted - current)
    assert np.array_equal(
        speed_limited_target(swing, t0, current, small, settle, end, limit), small
    )


def test_no_move_when_the_swing_is_already_faster_than_the_limit() -> None:
    swing = SwingTrajectory.plan(
        1.0, 0.84, np.array([0.0, 0.1, 0.0]), np.array([0.5, 0.1, 0.0]), 0.05
    )
    current = np.array([0.5, 0.1])
    # Mid swing the nominal swing moves at 1.875 x 0.5 m / 0.84 s = 1.12 m/s.
    cut = speed_limited_target(swing, 1.42, current, np.array([0.2, 0.1]), 0.05, 1.84, 0.8)
    assert np.array_equal(cut, current)


def test_the_speed_limit_is_checked() -> None:
    assert (
        StepAdjustmentParams(max_replanned_swing_speed_m_s=None).max_replanned_swing_speed_m_s
        is None
    )
    for bad in (0.0, -1.0, math.inf, math.nan):
        with pytest.raises(InputError, match="max_replanned_swing_speed_m_s"):
            StepAdjustmentParams(max_replanned_swing_speed_m_s=bad)


def _rotation_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (math.cos, math.sin))
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    return rz @ ry @ rx


@pytest.mark.parametrize(
    "roll, pitch, yaw", [(0.0, 0.0, 0.3), (0.0, -0.12, 0.0), (-0.05, -0.12, 0.4), (0.2, 0.1, -1.0)]
)
def test_sole_corner_drop_is_how_far_the_lowest_corner_is_below_the_centre(
    roll: float, pitch: float, yaw: float
) -> None:
    half = np.array([0.11, 0.055])
    rotation = _rotation_rpy(roll, pitch, yaw)
    corners = [
        rotation @ np.array([sx * half[0], sy * half[1], 0.0]) for sx in (-1, 1) for sy in (-1, 1)
    ]
    lowest = min(float(c[2]) for c in corners)
    assert sole_corner_drop_m(rotation, half) == pytest.approx(-lowest, abs=1e-12)
    if roll == pitch == 0.0:
        assert sole_corner_drop_m(rotation, half) == pytest.approx(0.0, abs=1e-12)


def test_a_tilted_swing_sole_is_held_higher_by_its_corner_drop() -> None:
    plan, support, swing = _step_2_swing()
    p_ref = np.array(plan.footholds[2].position_xy_m)
    cp_ref = p_ref + np.array([0.05, 0.0])
    cp = cp_ref + np.array([0.0, 0.12])  # a lateral push toward the swinging foot
    t_s = 3.7  # late in the swing: the reference sole is below the 60 % clearance
    z_now = swing.height(t_s)[0] - swing.ground_z_m
    assert z_now < 0.6 * 0.05
    args = (t_s, plan, 2, cp, cp_ref, p_ref, support, swing, np.array([0.3, 0.1]), 0.0, 400.0)

    def hold_height_m(params: StepAdjustmentParams, drop_m: float) -> float:
        adjustment = StepAdjuster(params, OMEGA).update(*args, swing_sole_drop_m=drop_m)
        assert adjustment is not None and isinstance(adjustment.swing, AdjustedSwing)
        new = adjustment.swing
        return new.height(new.start_time_s + new.arrival_s)[0] - new.ground_z_m

    off = StepAdjustmentParams()
    assert not off.tilt_clearance  # an option: the default swing holds the sole's centre
    assert hold_height_m(off, 0.014) == pytest.approx(0.6 * 0.05, abs=1e-12)
    on = replace(off, tilt_clearance=True)
    assert hold_height_m(on, 0.0) == pytest.approx(0.6 * 0.05, abs=1e-12)
    assert hold_height_m(on, 0.014) == pytest.approx(0.6 * 0.05 + 0.014, abs=1e-12)


def test_random_push_direction_is_seeded_and_keeps_the_magnitude() -> None:
    text = (
        "model: walker\ngait: {steps: 6}\nexpect: {fall: false}\npushes:\n"
        "  - {force_n: [158, 0, 5], duration_s: 0.1, start: {step: 3, phase: 0.5}, "
        "random_direction: true}\n"
    )
    push = parse_scenario(text, "t", "t").pushes[0]
    a = push_force_world_n(push, seed=7, index=0)
    assert np.array_equal(a, push_force_world_n(push, seed=7, index=0))
    assert math.hypot(a[0], a[1]) == pytest.approx(158.0) and a[2] == 5.0
    b = push_force_world_n(push, seed=8, index=0)
    assert not np.allclose(a, b)


def test_step_adjustment_is_refused_on_the_lipm() -> None:
    text = "model: lipm\ncontroller: {step_adjustment: {enabled: true}}\nexpect: {fall: false}\n"
    with pytest.raises(ScenarioError, match="step_adjustment"):
        parse_scenario(text, "t.yaml", "t")


def _log_messages(text: str, path: Path) -> list[tuple[str, int, bytes]]:
    """Every message of the run's log (the metadata, which holds the scenario text, aside)."""
    scenario = parse_scenario(text, "<test>", "nominal")
    run_scenario(LoadedScenario(scenario, None, text), path)
    return list(iter_messages(path))


@pytest.mark.slow
def test_stepping_that_never_triggers_leaves_the_walk_bit_for_bit(tmp_path: Path) -> None:
    base = (Path(__file__).parents[1] / "scenarios/walker/nominal_ecpt_rigid.yaml").read_text()
    armed = base.replace(
        "controller:\n", "controller:\n  step_adjustment: {enabled: true, dead_band_m: 0.5}\n", 1
    )
    assert armed != base
    off = _log_messages(base, tmp_path / "off.mcap")
    on = _log_messages(armed, tmp_path / "armed.mcap")
    assert len(off) > 1000
    assert on == off  # every topic, timestamp and payload byte
    assert not any(b"step_adjusted" in data for topic, _, data in on if topic == "/events")


def test_scenario_defaults_are_the_adjusters_defaults() -> None:
    from walker_sim.control.scenario_run import step_adjustment_params
    from walker_sim.scenario import StepAdjustmentConfig

    from_config = step_adjustment_params(StepAdjustmentConfig(enabled=True))
    assert from_config == StepAdjustmentParams()


def test_hold_landed_foot_acts_only_with_step_adjustment() -> None:
    """A step adjustment setting: fixed footholds (touchdown re-anchoring alone) keep the
    re-planned rest of the swing, so that a base scenario with the option set compares like with
    like (push-table, sweeps)."""
    from walker_sim.control.scenario_run import step_adjustment_params
    from walker_sim.scenario import StepAdjustmentConfig

    assert not StepAdjustmentConfig().hold_landed_foot
    for enabled in (True, False):
        config = StepAdjustmentConfig(enabled=enabled, hold_landed_foot=True)
        params = step_adjustment_params(config, touchdown_replan_m=0.03)
        assert params is not None and params.predict == enabled
        assert params.hold_landed_foot == enabled
    config = StepAdjustmentConfig(enabled=True, max_later_touchdown_s=0.2)
    assert step_adjustment_params(config) == StepAdjustmentParams(max_later_touchdown_s=0.2)


def test_the_step_load_share_setting_reaches_the_adjuster() -> None:
    """Off by default; the scenario key sets the adjuster's parameter, and nothing else."""
    from walker_sim.control.scenario_run import step_adjustment_params
    from walker_sim.scenario import StepAdjustmentConfig

    assert not StepAdjustmentConfig().step_load_share_gives_way
    assert not StepAdjustmentParams().step_load_share_gives_way
    config = StepAdjustmentConfig(enabled=True, step_load_share_gives_way=True)
    assert step_adjustment_params(config) == StepAdjustmentParams(step_load_share_gives_way=True)


def test_swing_accelerations_match_finite_differences() -> None:
    swing = SwingTrajectory.plan(
        1.0, 0.84, np.array([0.0, 0.1, 0.0]), np.array([0.5, 0.1, 0.1]), 0.05
    )
    adjusted = replanned_swing(swing, 1.5, np.array([0.7, 0.35, 0.0]), settle_s=0.1)
    h = 1e-6
    for trajectory, times in ((swing, (1.2, 1.6)), (adjusted, (1.55, 1.8))):
        for t in times:
            fd_z = (trajectory.height(t + h)[1] - trajectory.height(t - h)[1]) / (2 * h)
            assert fd_z == pytest.approx(trajectory.height_acceleration(t), abs=1e-4)
            fd_xy = (trajectory.horizontal(t + h)[1] - trajectory.horizontal(t - h)[1]) / (2 * h)
            assert np.allclose(fd_xy, trajectory.horizontal_acceleration(t), atol=1e-4)


def test_touchdown_reanchoring_alone_never_predicts_and_follows_the_feet() -> None:
    from walker_sim.control.step_adjustment import StepAdjuster
    from walker_sim.core.footsteps import GaitParams, plan_footsteps

    plan = plan_footsteps(GaitParams(steps=4, step_length_m=0.25), OMEGA)
    params = StepAdjustmentParams(predict=False, landing_dead_band_m=0.03)
    adjuster = StepAdjuster(params, OMEGA)
    foothold = plan.footholds[2]
    x, y = foothold.position_xy_m
    # A foot still in the air (no load) is not down: nothing moves, and it is checked again later.
    x0, y0 = plan.footholds[3].position_xy_m
    late = adjuster.touchdown(1.5, plan, 3, np.array([x0 - 0.05, y0, 0.0]), foot_force_z_n=5.0)
    assert late is None
    # 2 cm off: within the band, the plan stays.
    assert adjuster.touchdown(1.0, plan, 2, np.array([x - 0.02, y, 0.0])) is None
    # 5 cm off on the next foothold: that one and every later one move by the landing error.
    hold = plan.footholds[3]
    moved = adjuster.touchdown(2.0, plan, 3, np.array([hold.position_xy_m[0] - 0.05, 0.1, 0.0]))
    assert moved is not None and moved.kind == "landed"
    assert moved.moved_xy_m[0] == pytest.approx(-0.05)
    for before, after in zip(plan.footholds[3:], moved.plan.footholds[3:], strict=True):
        assert after.position_xy_m[0] == pytest.approx(before.position_xy_m[0] - 0.05)
    assert moved.plan.footholds[2] == plan.footholds[2]
    # A push-sized CP error mid swing: no prediction without `predict`.
    swing = SwingTrajectory.plan(
        3.0, 0.8, np.array([0.0, 0.1, 0.0]), np.array([0.5, 0.1, 0.0]), 0.05
    )
    no_move = adjuster.update(
        3.5,
        moved.plan,
        1,
        np.array([0.6, 0.5]),
        np.array([0.5, 0.0]),
        np.array([0.5, -0.1]),
        FOOT,
        swing,
        np.array([0.3, 0.1]),
        0.0,
        400.0,
    )
    assert no_move is None


@pytest.mark.slow
def test_a_ten_step_cpt_walk_stays_up() -> None:
    # Regression: with a fixed plan, foot placement errors added up over ten steps and the CPT walk
    # on rigid ground stood 7 cm behind its plan at the end and fell in the final stand.
    path = Path(__file__).parents[1] / "scenarios/walker/nominal_cpt_rigid.yaml"
    text = path.read_text().replace("steps: 6", "steps: 10")
    assert "steps: 10" in text
    scenario = parse_scenario(text, str(path), "ten_steps")
    outcome, _ = run_scenario(LoadedScenario(scenario, None, text), None)
    assert not outcome.fell, outcome.fall_reason
    assert outcome.metrics["final_position_error_m"] < 0.05


@pytest.mark.slow
def test_landing_earlier_is_what_saves_cpt_from_a_140_n_forward_push() -> None:
    """The push table's headline: 140 N for 0.2 s at mid swing of step 3, CPT, rigid ground,
    falls with the ankle alone and with stepping at the plan's timing, and is survived when the
    step may land earlier."""
    from walker_sim.analysis.push_recovery import PushCase, walker_survives

    base = (Path(__file__).parents[1] / "scenarios/walker/nominal_ecpt_rigid.yaml").read_text()
    fixed_timing = base.replace(
        "controller:\n", "controller:\n  step_adjustment: {adapt_timing: false}\n", 1
    )
    assert fixed_timing != base
    case = PushCase("cpt", "rigid", "forward", stepping=True)
    assert walker_survives(base, case, 140.0)
    assert not walker_survives(fixed_timing, case, 140.0)
    assert not walker_survives(base, PushCase("cpt", "rigid", "forward"), 140.0)


@pytest.mark.slow
def test_a_step_the_trailing_leg_can_follow_keeps_an_85_n_lateral_push() -> None:
    """85 N toward the swinging foot for 0.2 s at mid swing of step 3, eCPS in x, rigid ground,
    with stepping: with steps up to 0.45 m wide the trailing leg runs out of reach in the next
    double support and the walk falls in the final stand; the 0.40 m default keeps it up. Both as
    measured when the width was chosen (stop 18), without the double support's load share of
    stop 20 and stop 32's swing speed limit and anti-windup; with the load share, the 0.45 m walk
    is kept too (docs/step_adjustment.md)."""
    from walker_sim.analysis.push_recovery import PushCase, walker_survives

    nominal = (Path(__file__).parents[1] / "scenarios/walker/nominal_ecpt_rigid.yaml").read_text()

    def with_settings(settings: str) -> str:
        text = nominal.replace(
            "controller:\n",
            "controller:\n  zmp_saturation_anti_windup: false\n"
            f"  step_adjustment: {{max_replanned_swing_speed_m_s: null, {settings}}}\n",
            1,
        )
        assert text != nominal
        return text

    base = with_settings("min_double_support_load: 0.0")
    wide = with_settings("max_step_width_m: 0.45, min_double_support_load: 0.0")
    case = PushCase("ecps", "rigid", "lateral", stepping=True)
    assert StepAdjustmentParams().max_step_width_m == pytest.approx(0.40)
    assert walker_survives(base, case, 85.0)
    assert not walker_survives(wide, case, 85.0)
    assert walker_survives(with_settings("max_step_width_m: 0.45"), case, 85.0)


@pytest.mark.slow
def test_keeping_both_feet_loaded_after_a_moved_landing_saves_the_lateral_cpt_push() -> None:
    """The IHMC-style lateral push (158 N, 0.1 s, mid swing of step 3, toward the swinging foot),
    CPT, rigid ground, with stepping: with the ZMP free to go onto the trailing foot in the
    double support after the wide landing, the new foot lifts and the walk falls; with each foot
    carrying at least 15 % it walks on to its stop."""
    path = Path(__file__).parents[1] / "scenarios/push_recovery/lateral_cpt_rigid_stepping.yaml"
    text = path.read_text()
    free = text.replace(
        "step_adjustment: {enabled: true}",
        "step_adjustment: {enabled: true, min_double_support_load: 0.0}",
    )
    assert free != text
    assert StepAdjustmentParams().min_double_support_load == pytest.approx(0.15)
    kept, _ = run_scenario(
        LoadedScenario(parse_scenario(text, str(path), "kept"), None, text), None
    )
    assert not kept.fell, kept.fall_reason
    assert kept.arrived
    lost, _ = run_scenario(
        LoadedScenario(parse_scenario(free, str(path), "free"), None, free), None
    )
    assert lost.fell


@pytest.mark.slow
def test_keeping_both_feet_loaded_in_the_final_stand_brings_the_pushed_cpt_walk_to_rest() -> None:
    """The IHMC-style lateral push moved to the last step (158 N, 0.1 s, mid swing of step 6),
    CPT, rigid ground, stepping: the last landing is moved, and with the load share held in the
    final stand the walk comes to rest; without it CPT rocks from foot to foot to the end."""
    path = (
        Path(__file__).parents[1]
        / "scenarios/push_recovery/last_step_lateral_cpt_rigid_extra_steps.yaml"
    )
    text = path.read_text()
    free = text.replace(
        "step_adjustment: {enabled: true, max_extra_steps: 2}",
        "step_adjustment: {enabled: true, max_extra_steps: 2, final_stand_load_share: false}",
    )
    assert free != text
    rest, verdict = run_scenario(
        LoadedScenario(parse_scenario(text, str(path), "kept"), None, text), None
    )
    assert verdict.passed, verdict.mismatches
    assert any("double_support_load_held" in e and "final stand" in e for e in rest.events)
    assert rest.metrics["final_com_speed_m_s"] < 0.02
    rocking, _ = run_scenario(
        LoadedScenario(parse_scenario(free, str(path), "free"), None, free), None
    )
    assert not rocking.fell
    assert rocking.metrics["final_com_speed_m_s"] > 0.1


@pytest.mark.slow
def test_the_swing_speed_limit_keeps_a_late_backward_push_up() -> None:
    """Held-out push 2047 h24 (153 N backward for 0.1 s from 69 % of step 2, eCPT, rigid), with
    stepping and without the eq. (9) anti-windup: the step pulled back 0.4 m in its last 0.2 s
    struck the ground 0.23 m short and the robot fell; with the re-planned swing held to 2 m/s
    the move is what the swing can make, and the walk stays up."""
    path = (
        Path(__file__).parents[1] / "scenarios/push_recovery/backward_late_ecpt_rigid_stepping.yaml"
    )
    text = path.read_text()
    limited = text.replace(
        "  step_adjustment: {enabled: true}",
        "  zmp_saturation_anti_windup: false\n  step_adjustment: {enabled: true}",
    )
    unlimited = limited.replace(
        "step_adjustment: {enabled: true}",
        "step_adjustment: {enabled: true, max_replanned_swing_speed_m_s: null}",
    )
    assert text != limited != unlimited
    assert StepAdjustmentParams().max_replanned_swing_speed_m_s == pytest.approx(2.0)
    kept, _ = run_scenario(
        LoadedScenario(parse_scenario(limited, str(path), "limited"), None, limited), None
    )
    assert not kept.fell, kept.fall_reason
    lost, _ = run_scenario(
        LoadedScenario(parse_scenario(unlimited, str(path), "unlimited"), None, unlimited), None
    )
    assert lost.fell
