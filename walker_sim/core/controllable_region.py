"""Controllable region of the CP (Sec. III.C of Tian & Zhao, after Kang, Tian & Zhao 2017).

The controllable region S is the set of measured CPs ξ for which the law's desired ZMP lies in the
footprint S_f, so that no projection is needed. For the exact laws (8), (14), (17) with
E = e^{ω dT}, p = (ξ_des − E ξ)/(1 − E) ∈ S_f is equivalent to

    ξ ∈ ξ_des / E + (E − 1)/E · S_f,

a copy of the footprint scaled by (E − 1)/E about ξ_des: its area ratio is ((E − 1)/E)²
= (1 − e^{−ω dT})². It falls to zero as dT → 0 (CPS at the end of the step) and tends to one as
dT grows (eCP). For the paper's approximate laws (15), (19), p = ξ − ξ_des/E, S is S_f translated
by ξ_des/E, so its area ratio is exactly one at any dT.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from walker_sim.core.capture_point import LawSpec, law_affine_gains, law_horizon_s
from walker_sim.core.zmp import SupportPolygon
from walker_sim.errors import InputError


def area_ratio_from_growth(exp_omega_dt: float) -> float:
    """((E − 1)/E)², the area of S over that of S_f for an exact law with E = e^{ω dT}."""
    if not exp_omega_dt >= 1.0:
        raise InputError(f"e^(omega dT) must be >= 1 (dT >= 0), got {exp_omega_dt!r}")
    return ((exp_omega_dt - 1.0) / exp_omega_dt) ** 2


def law_horizon_at_phase_s(law: LawSpec, phase: float, step_period_s: float) -> float:
    """dT of ``law`` at ``phase`` (0..1) of a step of ``step_period_s`` (0 at the end for CPS)."""
    if not 0.0 <= phase <= 1.0:
        raise InputError(f"phase must lie in [0, 1], got {phase!r}")
    time_left = (1.0 - phase) * step_period_s
    if law.kind == "cps" and time_left == 0.0:
        return 0.0
    return float(law_horizon_s(law, time_left, step_period_s))


def controllable_area_ratio(
    law: LawSpec, phase: float, step_period_s: float, omega_per_s: float
) -> float:
    """Area of S over area of S_f at ``phase`` of the step (closed form, module docstring)."""
    if law.kind == "open_loop":
        raise InputError("open_loop has no CP feedback, so no controllable region")
    if law.form == "paper_approx":
        return 1.0
    dt = law_horizon_at_phase_s(law, phase, step_period_s)
    return area_ratio_from_growth(math.exp(omega_per_s * dt))


def controllable_region(
    law: LawSpec,
    footprint: SupportPolygon,
    cp_target_xy_m: tuple[float, float],
    exp_omega_dt: float,
) -> SupportPolygon | None:
    """The region S as a polygon (None when it is empty, dT = 0)."""
    target = np.asarray(cp_target_xy_m, dtype=float)
    if law.form == "paper_approx":
        return SupportPolygon.from_vertices(footprint.vertices_xy_m + target / exp_omega_dt)
    scale = (exp_omega_dt - 1.0) / exp_omega_dt
    if scale <= 0.0:
        return None
    return SupportPolygon.from_vertices(target / exp_omega_dt + scale * footprint.vertices_xy_m)


def controllable_area_ratio_numeric(
    law: LawSpec,
    footprint: SupportPolygon,
    cp_target_xy_m: tuple[float, float],
    exp_omega_dt: float,
    samples_per_axis: int = 400,
) -> float:
    """Area ratio of S counted on a grid of measured CPs, by applying the law and testing the ZMP.

    Independent of the closed form: it uses only the law (``law_affine_gains``) and the polygon
    test.
    The grid covers the footprint's bounding box mapped back through the law, with a margin.
    """
    a_xi, a_t = law_affine_gains(law, exp_omega_dt)
    if a_xi == 0.0:
        raise InputError(f"{law.label}: the ZMP does not depend on the CP, no controllable region")
    target = np.asarray(cp_target_xy_m, dtype=float)
    corners = (footprint.vertices_xy_m - a_t * target) / a_xi  # ξ giving the footprint's corners
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    margin = 0.1 * (hi - lo) + 1e-9
    lo, hi = lo - margin, hi + margin
    step = (hi - lo) / samples_per_axis
    xs = lo[0] + step[0] * (np.arange(samples_per_axis) + 0.5)  # cell centres
    ys = lo[1] + step[1] * (np.arange(samples_per_axis) + 0.5)
    grid: NDArray[np.float64] = np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1)
    zmp = a_xi * grid + a_t * target
    inside = footprint.contains(zmp)
    cell = step[0] * step[1]
    return float(inside.sum() * cell / footprint.area_m2)
