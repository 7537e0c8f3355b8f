"""End-of-walk extra steps: the plan that starts from a moving state, the capture prediction and the
trigger (walker_sim.control.extra_steps, StepAdjuster.final_stand)."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from walker_sim.control.continuous_ds import ContinuousDsReference
from walker_sim.control.extra_steps import beside_xy_m, capture_prediction_xy_m
from walker_sim.control.gait_reference import GaitReference
from walker_sim.control.step_adjustment import Adjustment, StepAdjuster, StepAdjustmentParams
from walker_sim.core.footsteps import (
    Foothold,
    FootstepPlan,
    GaitParams,
    plan_footsteps,
    plan_from_footholds,
    replanned,
)
from walker_sim.core.zmp import SupportPolygon, foot_rectangle_xy_m
from walker_sim.errors import InputError, ScenarioError
from walker_sim.runner import run_scenario
from walker_sim.scenario import load_scenario, parse_scenario

OMEGA = math.sqrt(9.81 / 0.668)
GAIT = GaitParams(
    steps=4, step_length_m=0.25, step_width_m=0.2, step_period_s=1.2, double_support_s=0.36
)
SOLE = (0.1675, 0.11)  # the Walker's sole, its 3 cm ZMP margin taken off
PARAMS = StepAdjustmentParams(max_extra_steps=2)
BOTH_LOADED = (200.0, 200.0)


def _final_stand(plan_steps: int = 4) -> tuple:
    """A plan, the controller's polygon of both feet in the final stand, and when it begins."""
    plan = plan_footsteps(replace(GAIT, steps=plan_steps), OMEGA)
    feet = [plan.footholds[-2], plan.footholds[-1]]
    polygon = SupportPolygon.from_vertices(
        np.vstack([foot_rectangle_xy_m(f.position_xy_m, *SOLE, f.yaw_rad) for f in feet])
    )
    return plan, polygon, plan.segments[-1].start_time_s


def _integrate_cp(cp: np.ndarray, zmp: np.ndarray, duration_s: float) -> np.ndarray:
    """ξ̇ = ω(ξ − p) with p held, by small explicit steps (independent of the closed form)."""
    n = 20000
    dt = duration_s / n
    xi = np.array(cp, dtype=float)
    for _ in range(n):
        xi = xi + dt * OMEGA * (xi - zmp)
    return xi


def test_capture_prediction_moves_the_cp_onto_the_stance_sole_then_lets_it_run() -> None:
    plan, both, _ = _final_stand()
    stance = plan.footholds[-1]  # the right foot
    sole = SupportPolygon.from_vertices(foot_rectangle_xy_m(stance.position_xy_m, *SOLE))
    cp = np.array([stance.position_xy_m[0] + 0.11, 0.0])  # 2.6 cm ahead of the toes, mid-feet
    lift_off, touchdown = capture_prediction_xy_m(cp, both, sole, OMEGA, 0.15, 0.5)
    # Transfer: the ZMP on the other foot's side brings the CP over the stance sole sideways
    # (from mid-feet, 4.5 cm from its inner edge) while the forward error keeps growing.
    assert abs(lift_off[1] - sole.project_point(float(lift_off[0]), float(lift_off[1]))[1]) < 0.01
    assert lift_off[0] > cp[0]
    # Both pieces are eq. (7) integrated with the ZMP held: the transfer's ZMP lies in both feet.
    p_transfer = (lift_off - math.exp(OMEGA * 0.15) * cp) / (1.0 - math.exp(OMEGA * 0.15))
    assert both.contains(p_transfer[None, :], tol_m=1e-9)[0]
    assert np.allclose(_integrate_cp(cp, p_transfer, 0.15), lift_off, atol=1e-4)
    # Swing: eq. (7) from the lift-off CP with the ZMP at the sole's closest point.
    p_swing = np.array(sole.project_point(float(lift_off[0]), float(lift_off[1])))
    assert np.allclose(touchdown, _integrate_cp(lift_off, p_swing, 0.5), atol=1e-4)
    assert touchdown[0] > lift_off[0] + 0.1


def test_a_plan_can_start_from_a_moving_state() -> None:
    feet = (
        Foothold("left", (1.0, 0.1)),
        Foothold("right", (1.0, -0.1)),
        Foothold("left", (1.3, 0.1)),
        Foothold("right", (1.3, -0.1)),
    )
    gait = replace(GAIT, steps=2, initial_double_support_s=0.15, first_support="right")
    plan = plan_from_footholds(
        gait,
        feet,
        OMEGA,
        (0.5, 1.2),
        (0.0, 0.36),
        start_time_s=9.0,
        start_cp_xy_m=(1.12, 0.0),
        start_com_xy_m=(1.05, 0.01),
    )
    assert not plan.starts_at_rest
    assert plan.segments[0].start_time_s == 9.0
    assert plan.segments[1].start_time_s == pytest.approx(9.15)
    assert plan.duration_s == pytest.approx(9.0 + 0.15 + 0.5 + 1.2 + gait.final_stand_s)
    # The CP reference starts at the measured CP and is continuous to the rest point.
    assert plan.segments[0].cp_start_xy_m == (1.12, 0.0)
    for a, b in zip(plan.segments[:-1], plan.segments[1:], strict=True):
        end = a.cp_ref_xy_m(a.duration_s, OMEGA)
        assert end == pytest.approx(b.cp_start_xy_m, abs=1e-9)
    assert plan.segments[-2].cp_end_xy_m == pytest.approx(plan.final_rest_xy_m)
    # Step 1 swings at once (no double support), step 2 has the gait's.
    assert plan.step_double_supports_s == (0.0, 0.36)
    assert [p.double_support for p in plan.segments[1].support_phases] == [False]
    # The CoM reference starts at the given CoM (no jump in the CoM task), on both references.
    reference = GaitReference(plan, 0.05)
    assert reference.update(9.0).com_ref_xy_m == pytest.approx([1.05, 0.01])
    assert reference.update(9.0).cp_ref_xy_m == pytest.approx([1.12, 0.0])
    ds = ContinuousDsReference(plan, gait.double_support_s)
    zmp, cp, com, vel = (np.zeros(2) for _ in range(4))
    ds.sample(9.0, zmp, cp, com, vel)
    assert com == pytest.approx([1.05, 0.01]) and cp == pytest.approx([1.12, 0.0], abs=1e-9)
    # Re-planning (step adjustment) keeps the start, the timing and the double supports.
    moved = list(feet)
    moved[2] = Foothold("left", (1.35, 0.12))
    again = replanned(plan, moved)
    assert again.segments[0].start_time_s == 9.0
    assert again.segments[0].cp_start_xy_m == (1.12, 0.0)
    assert again.start_com_xy_m == (1.05, 0.01)
    assert again.step_durations_s == plan.step_durations_s
    assert again.step_double_supports_s == plan.step_double_supports_s


def test_bad_double_supports_are_refused() -> None:
    feet = plan_footsteps(GAIT, OMEGA).footholds
    with pytest.raises(InputError, match="step_double_supports_s"):
        plan_from_footholds(GAIT, feet, OMEGA, None, (0.36, -0.1, 0.36, 0.36))
    with pytest.raises(InputError, match="step_double_supports_s"):
        plan_from_footholds(GAIT, feet, OMEGA, None, (0.36, 0.36))
    with pytest.raises(InputError, match="step_periods_s"):
        plan_from_footholds(GAIT, feet, OMEGA, (1.2, 0.3, 1.2, 1.2), (0.36, 0.3, 0.36, 0.36))
    with pytest.raises(InputError, match="step_double_supports_s"):
        plan_from_footholds(GAIT, feet, OMEGA, None, (0.36, 1.2, 0.36, 0.36))
    with pytest.raises(InputError, match="max_extra_steps"):
        StepAdjustmentParams(max_extra_steps=3)


def _trigger(
    adjuster: StepAdjuster,
    plan: FootstepPlan,
    polygon: SupportPolygon,
    cps: list[tuple[float, np.ndarray]],
    forces: tuple[float, float] = BOTH_LOADED,
) -> Adjustment | None:
    result = None
    for t, cp in cps:
        result = adjuster.final_stand(
            t, plan, cp, polygon, np.array([cp[0] - 0.05, cp[1]]), None, forces
        )
        if result is not None:
            return result
    return result


def _runaway(start_s: float, x0: float, rate_m_s: float, y: float = 0.0) -> list:
    """A CP moving forward from x0 at rate_m_s, sampled every ms for 50 ms."""
    return [(start_s + 0.001 * k, np.array([x0 + rate_m_s * 0.001 * k, y])) for k in range(51)]


def test_a_cp_inside_the_final_support_adds_no_step() -> None:
    plan, polygon, t0 = _final_stand()
    adjuster = StepAdjuster(PARAMS, OMEGA, SOLE)
    rest = np.array(plan.final_rest_xy_m)
    assert (
        _trigger(adjuster, plan, polygon, [(t0 + 1.0 + 0.001 * k, rest) for k in range(100)])
        is None
    )


def test_a_runaway_cp_adds_a_capture_step_and_a_closing_step() -> None:
    plan, polygon, t0 = _final_stand()
    adjuster = StepAdjuster(PARAMS, OMEGA, SOLE)
    front = max(polygon.vertices_xy_m[:, 0])
    cps = _runaway(t0 + 0.6, front + 0.025, 0.5, y=-0.03)  # nearer the right foot
    extra = _trigger(adjuster, plan, polygon, cps)
    assert extra is not None and extra.kind == "extra"
    new = extra.plan
    t = extra.time_s
    # Once outside for the confirmation time and 1 cm farther out than when it left.
    growth_s = PARAMS.extra_step_growth_m / 0.5
    assert t == pytest.approx(t0 + 0.6 + max(PARAMS.extra_step_confirm_s, growth_s), abs=2e-3)
    assert new.gait.steps == 2 and new.segments[0].start_time_s == t
    # It starts from the measured CP; the stance foot is the one nearer the CP (the right foot).
    cp_now = dict(cps)[min(dict(cps), key=lambda s: abs(s - t))]
    assert new.segments[0].cp_start_xy_m == pytest.approx(tuple(cp_now))
    stance, landing, closing = new.footholds[1], new.footholds[2], new.footholds[3]
    assert stance == plan.footholds[-1] and stance.side == "right"
    assert new.footholds[0] == plan.footholds[-2]
    # Forward, within the stance leg's reach, never crossing; the other foot closes beside it.
    dx = landing.position_xy_m[0] - stance.position_xy_m[0]
    dy = landing.position_xy_m[1] - stance.position_xy_m[1]
    assert 0.05 < dx <= PARAMS.max_step_length_m + 1e-9
    assert PARAMS.min_step_width_m - 1e-9 <= dy <= PARAMS.max_step_width_m + 1e-9
    assert closing.position_xy_m == pytest.approx(beside_xy_m(landing, "right", GAIT.step_width_m))
    assert new.duration_s > plan.duration_s  # the run goes on until the new final stand ends
    # Two steps allowed: no more after this one.
    assert not adjuster.wants_extra_steps
    assert _trigger(adjuster, new, polygon, _runaway(t + 3.0, front + 0.1, 0.2)) is None


def test_no_extra_step_for_a_cp_that_is_not_running_away() -> None:
    plan, polygon, t0 = _final_stand()
    front = max(polygon.vertices_xy_m[:, 0])
    # Outside, but coming back (the part of the sole beyond the ZMP margin holds it).
    coming_back = _runaway(t0 + 0.6, front + 0.045, -0.2)
    assert _trigger(StepAdjuster(PARAMS, OMEGA, SOLE), plan, polygon, coming_back) is None
    # Running away, but while the weight still moves onto both feet after the last touchdown.
    early = _runaway(t0 + 0.05, front + 0.025, 0.5)
    early = [(t, cp) for t, cp in early if t < t0 + GAIT.double_support_s]
    assert _trigger(StepAdjuster(PARAMS, OMEGA, SOLE), plan, polygon, early) is None
    # Running away with a foot off the ground (rocking: the estimate is not to be trusted).
    later = _runaway(t0 + 0.6, front + 0.025, 0.5)
    assert _trigger(StepAdjuster(PARAMS, OMEGA, SOLE), plan, polygon, later, (5.0, 400.0)) is None
    # Just outside for less than the confirmation time.
    brief = later[: int(PARAMS.extra_step_confirm_s * 1000) - 2]
    assert _trigger(StepAdjuster(PARAMS, OMEGA, SOLE), plan, polygon, brief) is None
    # Outside and drifting slowly (a heel holding it): less than 1 cm in the 50 ms.
    drifting = _runaway(t0 + 0.6, front + 0.025, 0.15)
    assert _trigger(StepAdjuster(PARAMS, OMEGA, SOLE), plan, polygon, drifting) is None
    # And with extra steps off, never.
    off = StepAdjuster(StepAdjustmentParams(), OMEGA, SOLE)
    assert not off.wants_extra_steps and _trigger(off, plan, polygon, later) is None


def test_extra_steps_need_step_adjustment() -> None:
    text = (
        "model: walker\ncontroller:\n  step_adjustment: {max_extra_steps: 2}\n"
        "expect: {fall: false}\n"
    )
    with pytest.raises(ScenarioError, match="max_extra_steps"):
        parse_scenario(text, "t.yaml", "t")
    odd = text.replace("{max_extra_steps: 2}", "{enabled: true, max_extra_steps: 3}")
    with pytest.raises(ScenarioError, match="multiple of 2"):
        parse_scenario(odd, "t.yaml", "t")


SCENARIOS = Path(__file__).parents[1] / "scenarios/push_recovery"


@pytest.mark.slow
def test_a_push_in_the_final_stand_is_caught_by_an_extra_step() -> None:
    """The shipped pair: a 100 N forward push 0.6 s into the final stand under eCPT on rigid
    ground falls when the walk may only end with its planned steps, and is survived with extra
    steps (a capture step and a closing step, then rest)."""
    with_steps = load_scenario(SCENARIOS / "end_of_walk_forward_ecpt_rigid_extra_steps.yaml")
    outcome, verdict = run_scenario(with_steps, None)
    assert not outcome.fell, outcome.fall_reason
    assert any("extra_steps" in event for event in outcome.events)
    assert verdict.passed
    without = load_scenario(SCENARIOS / "end_of_walk_forward_ecpt_rigid_stepping.yaml")
    outcome, verdict = run_scenario(without, None)
    assert outcome.fell and verdict.passed
    assert not any("extra_steps" in event for event in outcome.events)


def test_shipped_extra_step_scenarios_run_with_extra_steps() -> None:
    for path in sorted(SCENARIOS.glob("end_of_walk_*_extra_steps.yaml")):
        scenario = load_scenario(path).scenario
        assert scenario.controller.step_adjustment.max_extra_steps > 0, path.name
        twin = path.with_name(path.name.replace("_extra_steps", "_stepping"))
        assert load_scenario(twin).scenario.controller.step_adjustment.max_extra_steps == 0
    assert any(SCENARIOS.glob("end_of_walk_*_extra_steps.yaml"))
