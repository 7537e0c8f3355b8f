"""CP dynamics and the four laws of Tian & Zhao."""

from __future__ import annotations

import math

import numpy as np
import pytest

from walker_sim.core.capture_point import (
    LawSpec,
    desired_zmp,
    law_affine_gains,
    law_horizon_s,
    law_step_time_s,
)
from walker_sim.core.footsteps import GaitParams, plan_footsteps
from walker_sim.core.lipm import capture_point_m, com_state_after, cp_after, cp_velocity_m_s
from walker_sim.errors import InputError
from walker_sim.lipm.simulator import LipmParams, LipmPush, simulate

OMEGA = math.sqrt(9.81 / 0.8)


def test_cp_dynamics_eq6() -> None:
    """dξ/dt from the CoM closed form equals ω (ξ − p)."""
    x, v, p, dt = 0.1, 0.5, 0.2, 1e-6
    xi = capture_point_m(x, v, OMEGA)
    x1, v1 = com_state_after(x, v, p, OMEGA, dt)
    rate = (capture_point_m(x1, v1, OMEGA) - xi) / dt
    assert rate == pytest.approx(cp_velocity_m_s(xi, p, OMEGA), rel=1e-5)
    # eq. (5): the CoM moves toward the CP
    assert (x1 - x) / dt == pytest.approx(-OMEGA * (x - xi), rel=1e-5)


@pytest.mark.parametrize("dt_s", [0.01, 0.3, 2.4])
def test_exact_law_reaches_its_target(dt_s: float) -> None:
    """Holding the eq. (8) ZMP for dT brings any CP to ξ_des, and the shared form agrees."""
    law = LawSpec("cps")
    e = math.exp(OMEGA * dt_s)
    a_xi, a_t = law_affine_gains(law, e)
    for xi, target in [(0.3, 0.35), (-1.0, 2.0), (10.2, 10.25)]:
        p = a_xi * xi + a_t * target
        assert p == pytest.approx((target - e * xi) / (1.0 - e), abs=1e-9)
        assert p == pytest.approx(xi + (xi - target) / (e - 1.0), abs=1e-9)
        assert cp_after(xi, p, OMEGA, dt_s) == pytest.approx(target, abs=1e-9)


def test_horizons() -> None:
    t = 0.8
    assert law_horizon_s(LawSpec("cps"), 0.3, t) == pytest.approx(0.3)
    assert law_horizon_s(LawSpec("cpt"), 0.3, t) == pytest.approx(0.04)
    assert law_horizon_s(LawSpec("ecps"), 0.3, t) == pytest.approx(0.3 + 1.6)
    assert law_horizon_s(LawSpec("ecpt"), 0.3, t) == pytest.approx(2.4)


@pytest.mark.parametrize("kind", ["cps", "cpt", "ecps", "ecpt"])
def test_on_the_plan_every_law_commands_the_reference_zmp(kind: str) -> None:
    plan = plan_footsteps(GaitParams())
    law = LawSpec(kind)  # type: ignore[arg-type]
    for seg in plan.segments:
        for t in np.linspace(0.0, seg.duration_s * 0.999, 7):
            t_law, _ = law_step_time_s(seg, float(t))
            xi = seg.cp_ref_xy_m(t_law, plan.omega_per_s)
            out = desired_zmp(seg, float(t), xi, law, law, plan.omega_per_s, 0.8)
            assert out.zmp_desired_xy_m == pytest.approx(seg.zmp_ref_xy_m, abs=1e-9)


def test_paper_approx_is_not_translation_invariant_but_exact_is() -> None:
    e = math.exp(OMEGA * 2.0)
    xi, target, shift = 0.62, 0.62 + (e - 1.0) * 0.02, 10.0
    for form, invariant in (("exact", True), ("paper_approx", False)):
        law = LawSpec("ecps", form=form)  # type: ignore[arg-type]
        a_xi, a_t = law_affine_gains(law, e)
        p0 = a_xi * xi + a_t * target
        p1 = a_xi * (xi + shift) + a_t * (target + shift)
        assert (abs(p1 - p0 - shift) < 1e-12) is invariant


def test_desired_zmp_matches_the_simulator() -> None:
    """The per-tick function of the full-body controller and the LIPM's precomputed tables agree."""
    gait = GaitParams()
    plan = plan_footsteps(gait)
    lx, ly = LawSpec("ecps", xi0="measured"), LawSpec("cpt")
    r = simulate(gait, LipmParams(), lx, ly, [LipmPush((40.0, 15.0), 0.2, 2.56)], record=True)
    s = r.series
    assert s is not None
    assert r.fell[0]  # measured ξ0 lets the error through (see the next test); compare before it
    k_fall = round(float(r.fall_time_s[0]) / 0.001)
    assert k_fall > 3200  # after step 3, where the push was
    for k in range(0, k_fall, 7):
        seg_i = int(s.segment_index[k])
        seg = plan.segments[seg_i]
        t_in = k * 0.001 - seg.start_time_s
        t_law, _ = law_step_time_s(seg, t_in)
        k_start = k - round(t_law / 0.001)
        latched = (float(s.cp_xy_m[0, k_start, 0]), float(s.cp_xy_m[0, k_start, 1]))
        xi = (float(s.cp_xy_m[0, k, 0]), float(s.cp_xy_m[0, k, 1]))
        out = desired_zmp(seg, t_in, xi, lx, ly, plan.omega_per_s, 0.8, latched)
        assert out.zmp_desired_xy_m == pytest.approx(tuple(s.zmp_desired_xy_m[0, k]), abs=1e-9)
        assert out.cp_target_xy_m == pytest.approx(tuple(s.cp_target_xy_m[0, k]), abs=1e-6)


def test_measured_xi0_accepts_the_error_at_step_start() -> None:
    """With ξ0 measured, eq. (12) targets the open-loop continuation: p = p_ref at step start."""
    plan = plan_footsteps(GaitParams())
    seg = plan.segments[3]
    xi = (seg.cp_start_xy_m[0] + 0.05, seg.cp_start_xy_m[1])
    law = LawSpec("ecps", xi0="measured")
    out = desired_zmp(seg, 0.0, xi, law, law, plan.omega_per_s, 0.8, xi)
    assert out.zmp_desired_xy_m == pytest.approx(seg.zmp_ref_xy_m, abs=1e-12)
    planned = desired_zmp(seg, 0.0, xi, LawSpec("ecps"), LawSpec("ecps"), plan.omega_per_s, 0.8)
    assert planned.zmp_desired_xy_m[0] > seg.zmp_ref_xy_m[0] + 0.05


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"kind": "foo"}, "LawSpec(kind='foo'): unknown law kind"),
        ({"kind": "cps", "form": "paper_approx"}, "form='paper_approx' exists only for ecps"),
        ({"kind": "ecps", "k": 1.0}, "k=1.0, expected a finite number > 1"),
        ({"kind": "cps", "dt_step_fraction": 0.1}, "dt_step_fraction applies to cpt and ecpt only"),
        ({"kind": "ecpt", "dt_step_fraction": 2.0}, "dt_step_fraction=2.0 must equal k=3.0"),
    ],
)
def test_lawspec_rejects_bad_input(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(InputError) as err:
        LawSpec(**kwargs)  # type: ignore[arg-type]
    assert message in str(err.value)
