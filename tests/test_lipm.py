"""LIPM closed forms and the batched simulator against numerical integration and the plan."""

from __future__ import annotations

import math

import numpy as np
import pytest

from walker_sim.core.capture_point import LawSpec
from walker_sim.core.footsteps import GaitParams, plan_footsteps
from walker_sim.core.lipm import (
    LipmTick,
    capture_point_m,
    com_state_after,
    cp_after,
    effective_zmp_m,
    lipm_omega_per_s,
)
from walker_sim.errors import InputError
from walker_sim.lipm.simulator import LipmParams, LipmPush, push_start_time_s, simulate

OMEGA = math.sqrt(9.81 / 0.8)
EXACT_LAWS = ("cps", "cpt", "ecps", "ecpt")


def rk4_lipm(x: float, v: float, zmp: float, force_n: float, mass: float, t: float, n: int):
    """Fine RK4 of ẍ = ω² (x − p) + F/m (independent of the closed forms)."""
    h = t / n

    def f(state: np.ndarray) -> np.ndarray:
        return np.array([state[1], OMEGA**2 * (state[0] - zmp) + force_n / mass])

    s = np.array([x, v])
    for _ in range(n):
        k1 = f(s)
        k2 = f(s + 0.5 * h * k1)
        k3 = f(s + 0.5 * h * k2)
        k4 = f(s + h * k3)
        s = s + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return s


def test_closed_form_matches_rk4() -> None:
    x, v = rk4_lipm(0.1, -0.3, 0.05, 0.0, 40.0, 0.7, 4000)
    xc, vc = com_state_after(0.1, -0.3, 0.05, OMEGA, 0.7)
    assert xc == pytest.approx(x, abs=1e-10)
    assert vc == pytest.approx(v, abs=1e-10)


def test_force_is_an_effective_zmp_shift() -> None:
    x, v = rk4_lipm(0.1, 0.2, 0.02, 150.0, 40.0, 0.2, 4000)
    p_eff = effective_zmp_m(0.02, 150.0, 40.0, OMEGA)
    xc, vc = com_state_after(0.1, 0.2, p_eff, OMEGA, 0.2)
    assert (xc, vc) == pytest.approx((x, v), abs=1e-10)


def test_one_tick_map_matches_closed_form_and_cp_dynamics() -> None:
    tick = LipmTick.build(OMEGA, 0.001)
    x, v, p = 0.3, 0.4, 0.25
    xi = capture_point_m(x, v, OMEGA)
    x1, xi1 = tick.step(x, xi, p)
    xc, vc = com_state_after(x, v, p, OMEGA, 0.001)
    assert x1 == pytest.approx(xc, abs=1e-14)
    assert xi1 == pytest.approx(capture_point_m(xc, vc, OMEGA), abs=1e-14)
    assert xi1 == pytest.approx(cp_after(xi, p, OMEGA, 0.001), abs=1e-14)


def test_omega_rejects_bad_height() -> None:
    with pytest.raises(
        InputError, match=r"com_height_m must be a positive finite number, got -1\.0"
    ):
        lipm_omega_per_s(-1.0)


@pytest.mark.parametrize("kind", EXACT_LAWS)
def test_nominal_walk_follows_plan_and_stops(kind: str) -> None:
    law = LawSpec(kind)  # type: ignore[arg-type]
    r = simulate(GaitParams(), LipmParams(), law, law, record=True)
    assert r.series is not None
    err = np.abs(r.series.cp_xy_m[0] - r.series.cp_ref_xy_m).max()
    assert err < 1e-9
    assert np.abs(r.series.zmp_applied_xy_m[0] - r.series.zmp_ref_xy_m).max() < 1e-9
    assert not r.fell[0] and r.captured[0]
    assert r.final_cp_xy_m[0] == pytest.approx([1.5, 0.0], abs=1e-9)
    assert np.hypot(*r.final_com_vel_xy_m_s[0]) < 1e-6
    assert r.saturated_time_s[0] == 0.0


def test_pushed_run_matches_fine_integration() -> None:
    """The recorded CoM/CP equal an RK4 integration driven by the recorded ZMP and force."""
    gait, params = GaitParams(), LipmParams()
    plan = plan_footsteps(gait)
    t0 = float(push_start_time_s(plan, 3, 0.2))
    law = LawSpec("cps")
    r = simulate(gait, params, law, law, [LipmPush((60.0, 20.0), 0.2, t0)], record=True)
    s = r.series
    assert s is not None
    k_end = 3400  # through the push and into step 4
    for axis in range(2):
        x = s.com_xy_m[0, 0, axis]
        v = s.com_vel_xy_m_s[0, 0, axis]
        for k in range(k_end):
            x, v = rk4_lipm(
                x, v, s.zmp_applied_xy_m[0, k, axis], s.push_force_xy_n[0, k, axis], 40.0, 0.001, 2
            )
        assert x == pytest.approx(s.com_xy_m[0, k_end, axis], abs=1e-9)
        assert x + v / OMEGA == pytest.approx(s.cp_xy_m[0, k_end, axis], abs=1e-9)
    assert s.push_force_xy_n[0, :, 0].sum() * 0.001 == pytest.approx(60.0 * 0.2)


def test_batch_equals_single_runs() -> None:
    gait, params = GaitParams(), LipmParams()
    plan = plan_footsteps(gait)
    laws = [LawSpec("cps"), LawSpec("ecpt"), LawSpec("ecps", xi0="measured"), LawSpec("cpt")]
    forces = np.array([[60.0, 0.0], [40.0, 30.0], [20.0, 0.0], [90.0, 0.0]])
    t0 = push_start_time_s(plan, 3, np.array([0.2, 0.3, 0.5, 0.1]))
    batch = simulate(gait, params, laws, laws, [LipmPush(forces, 0.2, t0)])
    for i, law in enumerate(laws):
        one = simulate(gait, params, law, law, [LipmPush(forces[i], 0.2, float(t0[i]))])
        assert one.fell[0] == batch.fell[i]
        assert one.captured[0] == batch.captured[i]
        np.testing.assert_allclose(one.final_cp_xy_m[0], batch.final_cp_xy_m[i], atol=1e-12)
        np.testing.assert_allclose(one.final_com_xy_m[0], batch.final_com_xy_m[i], atol=1e-12)
        np.testing.assert_allclose(
            one.zmp_offset_integral_xy_m_s[0], batch.zmp_offset_integral_xy_m_s[i], atol=1e-12
        )
        assert one.max_cp_error_m[0] == pytest.approx(batch.max_cp_error_m[i], abs=1e-12)
    assert batch.fell[3] and not batch.captured[3]  # 90 N is beyond CPT at 10 % of step 3


def test_unrecorded_com_matches_recorded() -> None:
    gait, params = GaitParams(), LipmParams()
    law = LawSpec("ecps")
    push = [LipmPush((50.0, -20.0), 0.2, 2.56)]
    a = simulate(gait, params, law, law, push, record=True)
    b = simulate(gait, params, law, law, push, record=False)
    np.testing.assert_allclose(a.final_com_xy_m, b.final_com_xy_m, atol=1e-12)
    np.testing.assert_allclose(a.capture_com_speed_m_s, b.capture_com_speed_m_s, atol=1e-12)


@pytest.mark.parametrize("kind", EXACT_LAWS)
def test_exact_laws_are_translation_invariant(kind: str) -> None:
    law = LawSpec(kind)  # type: ignore[arg-type]
    here = GaitParams()
    there = GaitParams(origin_xy_m=(10.0, 0.0))
    push = [LipmPush((55.0, 25.0), 0.2, 2.56)]
    a = simulate(here, LipmParams(), law, law, push, record=True)
    b = simulate(there, LipmParams(), law, law, push, record=True)
    assert a.series is not None and b.series is not None
    shift = np.array([10.0, 0.0])
    np.testing.assert_allclose(b.series.cp_xy_m - shift, a.series.cp_xy_m, atol=1e-9)
    np.testing.assert_allclose(
        b.zmp_offset_integral_xy_m_s, a.zmp_offset_integral_xy_m_s, atol=1e-9
    )
    assert (a.captured[0], a.fell[0]) == (b.captured[0], b.fell[0])


@pytest.mark.parametrize("kind", ["ecps", "ecpt"])
def test_paper_approx_depends_on_the_origin(kind: str) -> None:
    law = LawSpec(kind, form="paper_approx")  # type: ignore[arg-type]
    a = simulate(GaitParams(), LipmParams(), law, law, record=True)
    b = simulate(GaitParams(origin_xy_m=(10.0, 0.0)), LipmParams(), law, law, record=True)
    assert a.series is not None and b.series is not None
    diff = np.abs((b.series.zmp_desired_xy_m - [10.0, 0.0]) - a.series.zmp_desired_xy_m).max()
    assert diff > 1e-4


def test_zmp_lag_is_first_order_inside_the_polygon() -> None:
    law = LawSpec("cps")
    params = LipmParams(zmp_lag_s=0.01)
    r = simulate(GaitParams(), params, law, law, record=True)
    s = r.series
    assert s is not None
    keep = math.exp(-0.001 / 0.01)
    k = 810  # step 1, the applied ZMP still catching up with the jump of the reference
    pd, pa = s.zmp_desired_xy_m[0], s.zmp_applied_xy_m[0]
    assert abs(pa[k, 1] - pd[k, 1]) > 0.01
    assert pa[k + 1, 1] == pytest.approx(pd[k + 1, 1] + keep * (pa[k, 1] - pd[k + 1, 1]), abs=1e-12)
    assert r.captured[0]


def test_push_start_time_and_bad_inputs() -> None:
    plan = plan_footsteps(GaitParams())
    assert float(push_start_time_s(plan, 3, 0.2)) == pytest.approx(2.56)
    with pytest.raises(InputError, match=r"push phase must lie in \[0, 1\], got 1.5"):
        push_start_time_s(plan, 3, 1.5)
    with pytest.raises(InputError, match=r"LipmParams.mass_kg = -1.0 is invalid"):
        LipmParams(mass_kg=-1.0)
    with pytest.raises(InputError, match=r"inconsistent batch sizes"):
        simulate(
            GaitParams(),
            LipmParams(),
            [LawSpec("cps")] * 3,
            LawSpec("cps"),
            [LipmPush(np.zeros((2, 2)), 0.2, 2.56)],
        )


def test_double_support_walk_of_the_robot_follows_the_plan() -> None:
    """The robot's gait (1.2 s steps with 0.36 s on both feet, hull polygons) on the LIPM."""
    gait = GaitParams(
        step_period_s=1.2,
        double_support_s=0.36,
        step_length_m=0.25,
        step_width_m=0.205,
        foot_length_m=0.2275,
        foot_width_m=0.17,
        initial_double_support_s=1.2,
    )
    params = LipmParams(com_height_m=0.6)
    law = LawSpec("ecpt")
    r = simulate(gait, params, law, law, record=True)
    assert r.series is not None
    assert np.abs(r.series.cp_xy_m[0] - r.series.cp_ref_xy_m).max() < 1e-9
    assert r.captured[0]
    # A sideways push in the double-support part of step 3 is absorbed on the hull.
    seg = r.plan.step_segment(3)
    pushed = simulate(gait, params, law, law, [LipmPush((0.0, 30.0), 0.2, seg.start_time_s)])
    assert pushed.captured[0] and pushed.max_cp_error_m[0] > 0.01
