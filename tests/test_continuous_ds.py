"""Continuous double-support reference: LIPM dynamics hold piece by piece, ends at rest."""

from __future__ import annotations

import numpy as np
import pytest

from walker_sim.control.continuous_ds import ContinuousDsReference
from walker_sim.core.footsteps import GaitParams, plan_footsteps
from walker_sim.core.lipm import lipm_omega_per_s

GAIT = GaitParams(
    steps=6,
    step_length_m=0.25,
    step_width_m=0.205,
    step_period_s=1.2,
    double_support_s=0.36,
    initial_double_support_s=1.2,
    final_stand_s=3.0,
    foot_length_m=0.2275,
    foot_width_m=0.17,
)


@pytest.fixture(scope="module")
def reference() -> ContinuousDsReference:
    return ContinuousDsReference(plan_footsteps(GAIT, lipm_omega_per_s(0.668)), ramp_s=0.36)


def _sample(ref: ContinuousDsReference, t: float) -> tuple[np.ndarray, ...]:
    out = [np.zeros(2) for _ in range(4)]
    ref.sample(t, *out)
    return tuple(out)


def test_starts_and_ends_at_rest_on_the_mid_feet(reference: ContinuousDsReference) -> None:
    plan = reference.plan
    zmp, cp, com, vel = _sample(reference, 0.0)
    np.testing.assert_allclose(cp, plan.segments[0].cp_start_xy_m, atol=1e-12)
    np.testing.assert_allclose(com, plan.segments[0].cp_start_xy_m, atol=1e-12)
    np.testing.assert_allclose(vel, 0.0, atol=1e-12)
    zmp, cp, com, vel = _sample(reference, plan.duration_s)
    np.testing.assert_allclose(cp, plan.final_rest_xy_m, atol=1e-9)
    np.testing.assert_allclose(zmp, plan.final_rest_xy_m, atol=1e-12)


def test_lipm_dynamics_hold_everywhere(reference: ContinuousDsReference) -> None:
    w = reference.omega
    h = 1e-6
    for t in np.linspace(0.01, reference.plan.duration_s - 0.01, 400):
        zmp, cp, com, vel = _sample(reference, t)
        _, cp_plus, com_plus, _ = _sample(reference, t + h)
        _, cp_minus, com_minus, _ = _sample(reference, t - h)
        cp_rate = (cp_plus - cp_minus) / (2 * h)
        com_rate = (com_plus - com_minus) / (2 * h)
        if any(abs(t - p.start_time_s) < 2 * h for p in reference.pieces):
            continue
        np.testing.assert_allclose(cp_rate, w * (cp - zmp), atol=1e-5)  # eq. (6)
        np.testing.assert_allclose(com_rate, -w * (com - cp), atol=1e-5)  # eq. (5)
        np.testing.assert_allclose(vel, com_rate, atol=1e-5)


def test_reference_is_continuous_across_pieces(reference: ContinuousDsReference) -> None:
    for piece in reference.pieces[1:]:
        before = _sample(reference, piece.start_time_s - 1e-9)
        after = _sample(reference, piece.start_time_s + 1e-9)
        for a, b in zip(before, after, strict=True):
            np.testing.assert_allclose(a, b, atol=1e-6)


def test_zmp_moves_linearly_from_foot_to_foot_in_double_support(
    reference: ContinuousDsReference,
) -> None:
    plan = reference.plan
    step2 = plan.step_segment(2)
    start = _sample(reference, step2.start_time_s)[0]
    mid = _sample(reference, step2.start_time_s + 0.18)[0]
    end = _sample(reference, step2.start_time_s + 0.36)[0]
    np.testing.assert_allclose(start, plan.step_segment(1).zmp_ref_xy_m, atol=1e-12)
    np.testing.assert_allclose(end, step2.zmp_ref_xy_m, atol=1e-12)
    np.testing.assert_allclose(mid, 0.5 * (start + end), atol=1e-12)
