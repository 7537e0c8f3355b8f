"""Footstep plan and CP reference."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from walker_sim.core.footsteps import (
    GaitParams,
    default_footholds,
    plan_footsteps,
    plan_from_footholds,
)
from walker_sim.core.lipm import cp_after
from walker_sim.errors import InputError

OMEGA = math.sqrt(9.81 / 0.8)


def test_default_walk_layout() -> None:
    plan = plan_footsteps(GaitParams())
    f = plan.footholds
    assert [h.side for h in f] == [
        "left",
        "right",
        "left",
        "right",
        "left",
        "right",
        "left",
        "right",
    ]
    assert f[1].position_xy_m == pytest.approx((0.0, -0.1))  # step 1 stands on the right foot
    assert f[2].position_xy_m == pytest.approx((0.3, 0.1))  # the left foot swings to x = 0.3
    step3 = plan.step_segment(3)
    assert step3.zmp_ref_xy_m == pytest.approx((0.6, -0.1))
    assert f[-1].position_xy_m == pytest.approx((1.5, -0.1))  # the last step lands beside
    assert plan.final_rest_xy_m == pytest.approx((1.5, 0.0))
    assert plan.duration_s == pytest.approx(0.8 + 6 * 0.8 + 4.0)
    assert plan.last_touchdown_time_s == pytest.approx(5.6)
    assert [s.kind for s in plan.segments] == ["initial_stand"] + ["step"] * 6 + ["final_stand"]


def test_cp_reference_is_continuous_and_ends_at_rest() -> None:
    plan = plan_footsteps(GaitParams())
    segs = plan.segments
    assert segs[0].cp_start_xy_m == pytest.approx((0.0, 0.0))
    for a, b in zip(segs[:-1], segs[1:], strict=True):
        end = [cp_after(a.cp_start_xy_m[i], a.zmp_ref_xy_m[i], OMEGA, a.duration_s) for i in (0, 1)]
        assert end == pytest.approx(list(a.cp_end_xy_m), abs=1e-12)
        assert a.cp_end_xy_m == pytest.approx(b.cp_start_xy_m, abs=1e-12)
    assert segs[-2].cp_end_xy_m == pytest.approx((1.5, 0.0))
    # The initial ZMP lies inside the double-support hull.
    hull = segs[0].support_phases[0].polygon
    assert hull.contains(np.array(segs[0].zmp_ref_xy_m))


def test_reference_sampling_matches_segments() -> None:
    plan = plan_footsteps(GaitParams())
    t = np.array([0.0, 0.5, 2.4, 2.9, 9.0])
    cp, zmp = plan.reference_at(t)
    for i, ti in enumerate(t):
        seg = plan.segments[plan.segment_index_at(float(ti))]
        assert tuple(cp[i]) == pytest.approx(seg.cp_ref_xy_m(ti - seg.start_time_s, OMEGA))
        assert tuple(zmp[i]) == pytest.approx(seg.zmp_ref_xy_m)


def test_double_support_phases() -> None:
    gait = GaitParams(step_period_s=1.2, double_support_s=0.36)
    plan = plan_footsteps(gait, omega_per_s=math.sqrt(9.81 / 0.6))
    step2 = plan.step_segment(2)
    ds, ss = step2.support_phases
    assert ds.double_support and not ss.double_support
    assert ss.start_offset_s == pytest.approx(0.36)
    assert step2.support_at(0.1) is ds and step2.support_at(0.5) is ss
    # DS hull of the previous stance foot (right, x=0) and the new one (left, x=0.3)
    assert ds.polygon.contains(np.array([0.15, 0.0]))
    assert not ss.polygon.contains(np.array([0.15, 0.0]))


def test_replanning_from_modified_footholds_is_pure() -> None:
    gait = GaitParams()
    footholds = list(default_footholds(gait))
    base = plan_from_footholds(gait, footholds, OMEGA)
    moved = footholds.copy()
    moved[4] = replace(moved[4], position_xy_m=(0.95, 0.12))  # step 3 lands farther
    plan = plan_from_footholds(gait, moved, OMEGA)
    again = plan_from_footholds(gait, footholds, OMEGA)
    assert plan.step_segment(4).zmp_ref_xy_m == pytest.approx((0.95, 0.12))
    assert plan.step_segment(3).cp_end_xy_m != pytest.approx(base.step_segment(3).cp_end_xy_m)
    assert again.step_segment(3).cp_end_xy_m == base.step_segment(3).cp_end_xy_m


def test_uniform_step_periods_give_the_uniform_plan_to_the_bit() -> None:
    gait = GaitParams(step_period_s=1.2, double_support_s=0.36, steps=6)
    footholds = default_footholds(gait)
    base = plan_from_footholds(gait, footholds, OMEGA)
    same = plan_from_footholds(gait, footholds, OMEGA, [1.2] * 6)
    for a, b in zip(base.segments, same.segments, strict=True):
        assert (a.start_time_s, a.duration_s, a.cp_start_xy_m, a.cp_end_xy_m, a.law_period_s) == (
            b.start_time_s,
            b.duration_s,
            b.cp_start_xy_m,
            b.cp_end_xy_m,
            b.law_period_s,
        )


def test_a_shortened_step_moves_the_rest_of_the_walk_earlier() -> None:
    gait = GaitParams(step_period_s=1.2, double_support_s=0.36, steps=6)
    footholds = default_footholds(gait)
    base = plan_from_footholds(gait, footholds, OMEGA)
    periods = [1.2, 1.2, 0.95, 1.2, 1.2, 1.2]  # step 3 lands 0.25 s early
    plan = plan_from_footholds(gait, footholds, OMEGA, periods)
    assert plan.step_durations_s == tuple(periods)
    for i in (1, 2, 3):  # steps up to the shortened one start when they did
        assert plan.step_segment(i).start_time_s == base.step_segment(i).start_time_s
    assert plan.step_segment(3).duration_s == 0.95
    assert plan.step_segment(3).law_period_s == 0.95  # CPS's time left runs to the new touchdown
    for i in (4, 5, 6):
        assert plan.step_segment(i).start_time_s == pytest.approx(
            base.step_segment(i).start_time_s - 0.25, abs=1e-12
        )
    assert plan.segments[-1].start_time_s == pytest.approx(base.segments[-1].start_time_s - 0.25)
    # The end-of-step CP of a step depends on the later steps only, not on its own duration.
    assert plan.step_segment(3).cp_end_xy_m == pytest.approx(base.step_segment(3).cp_end_xy_m)
    assert plan.step_segment(3).cp_start_xy_m != pytest.approx(base.step_segment(3).cp_start_xy_m)
    segs = plan.segments
    for a, b in zip(segs[:-1], segs[1:], strict=True):
        assert a.end_time_s == pytest.approx(b.start_time_s, abs=1e-12)
        end = [cp_after(a.cp_start_xy_m[i], a.zmp_ref_xy_m[i], OMEGA, a.duration_s) for i in (0, 1)]
        assert end == pytest.approx(list(b.cp_start_xy_m), abs=1e-12)


@pytest.mark.parametrize("periods", [[1.2] * 5, [1.2, 1.2, 0.3, 1.2, 1.2, 1.2], [math.nan] * 6])
def test_step_periods_are_checked(periods: list[float]) -> None:
    gait = GaitParams(step_period_s=1.2, double_support_s=0.36, steps=6)
    with pytest.raises(InputError, match="step_periods_s"):
        plan_from_footholds(gait, default_footholds(gait), OMEGA, periods)


def test_yaw_and_origin_move_the_walk() -> None:
    plan = plan_footsteps(GaitParams(origin_xy_m=(1.0, 2.0), yaw_rad=math.pi / 2))
    assert plan.final_rest_xy_m == pytest.approx((1.0, 3.5))
    foot = plan.segments[3].support_phases[0].polygon
    assert foot.bounds_xy_m is not None  # turned by 90°: still axis aligned, 0.14 along x
    (x0, _), (x1, _) = foot.bounds_xy_m
    assert x1 - x0 == pytest.approx(0.14)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"steps": 0}, "GaitParams.steps = 0 is invalid: expected an integer >= 1"),
        ({"step_period_s": -0.8}, "GaitParams.step_period_s = -0.8 is invalid"),
        ({"double_support_s": 0.8}, "expected 0 <= value < step_period_s = 0.8"),
        ({"first_support": "middle"}, "expected 'right' or 'left'"),
    ],
)
def test_gait_validation(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(InputError) as err:
        GaitParams(**kwargs)  # type: ignore[arg-type]
    assert message in str(err.value)
