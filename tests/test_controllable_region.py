"""Controllable region (Sec. III.C) and Table I (eq. 12)."""

from __future__ import annotations

import math

import pytest

from walker_sim.core.capture_point import LawSpec
from walker_sim.core.controllable_region import (
    area_ratio_from_growth,
    controllable_area_ratio,
    controllable_area_ratio_numeric,
    controllable_region,
)
from walker_sim.core.table1 import LIPM_TABLE1, PAPER_TABLE1, ROBOT_TABLE1, table1
from walker_sim.core.zmp import SupportPolygon, foot_rectangle_xy_m

OMEGA = math.sqrt(9.81 / 0.8)
FOOT = SupportPolygon.from_vertices(foot_rectangle_xy_m((0.0, 0.0), 0.2, 0.1))


def test_e_equals_two_halves_the_footprint() -> None:
    """E = 2: S = ξ_des/2 + S_f/2, a quarter of the area, centred on ξ_des/2 for a centred foot."""
    law = LawSpec("cps")
    region = controllable_region(law, FOOT, (0.4, 0.2), 2.0)
    assert region is not None
    assert region.area_m2 / FOOT.area_m2 == pytest.approx(0.25)
    assert region.bounds_xy_m is not None
    (x0, y0), (x1, y1) = region.bounds_xy_m
    assert (x0, y0, x1, y1) == pytest.approx((0.15, 0.075, 0.25, 0.125))
    assert area_ratio_from_growth(2.0) == pytest.approx(0.25)
    assert controllable_area_ratio_numeric(law, FOOT, (0.4, 0.2), 2.0) == pytest.approx(
        0.25, abs=0.01
    )
    # A CP on the region's corner puts the ZMP on the footprint's corner: p = 2 ξ − ξ_des.
    assert (2 * 0.25 - 0.4, 2 * 0.125 - 0.2) == pytest.approx((0.1, 0.05))


def test_cps_region_shrinks_to_zero_and_ecp_stays_near_the_footprint() -> None:
    t = 0.8
    cps = [controllable_area_ratio(LawSpec("cps"), ph, t, OMEGA) for ph in (0.0, 0.5, 1.0)]
    assert cps[0] == pytest.approx((1 - math.exp(-OMEGA * t)) ** 2)
    assert cps[1] == pytest.approx((1 - math.exp(-OMEGA * t / 2)) ** 2)
    assert cps[2] == 0.0
    cpt = controllable_area_ratio(LawSpec("cpt"), 0.3, t, OMEGA)
    assert cpt == pytest.approx((1 - math.exp(-OMEGA * 0.04)) ** 2)
    ecps_end = controllable_area_ratio(LawSpec("ecps"), 1.0, t, OMEGA)
    assert ecps_end == pytest.approx((1 - math.exp(-OMEGA * 2 * t)) ** 2)
    assert controllable_area_ratio(LawSpec("ecpt"), 0.9, t, OMEGA) == pytest.approx(
        (1 - math.exp(-3 * OMEGA * t)) ** 2
    )
    assert controllable_area_ratio(LawSpec("ecps", form="paper_approx"), 1.0, t, OMEGA) == 1.0


@pytest.mark.parametrize("e", [1.2, 3.0, 50.0])
def test_numeric_region_matches_closed_form(e: float) -> None:
    law = LawSpec("ecps")
    numeric = controllable_area_ratio_numeric(law, FOOT, (0.3, -0.1), e, samples_per_axis=600)
    assert numeric == pytest.approx(area_ratio_from_growth(e), abs=0.01)
    approx = LawSpec("ecps", form="paper_approx")
    assert controllable_area_ratio_numeric(approx, FOOT, (0.3, -0.1), e) == pytest.approx(
        1.0, abs=0.01
    )


def test_table1_from_eq12() -> None:
    lipm = {r.k: r for r in table1(LIPM_TABLE1)}
    w = math.sqrt(9.81 / 0.8)
    assert lipm[2].xi_es_m == pytest.approx(0.25 + math.exp(w * 1.6) * 0.0069, rel=1e-12)
    robot = {r.k: r for r in table1(ROBOT_TABLE1)}
    wr = math.sqrt(9.81 / 0.6)
    assert robot[3].xi_es_m == pytest.approx(0.25 + math.exp(wr * 3.6) * 0.0069, rel=1e-12)
    for rows in (lipm, robot):
        # Each increase of k multiplies (ξ_es − p) by the same factor.
        f23 = (rows[3].xi_es_m - 0.25) / (rows[2].xi_es_m - 0.25)
        f34 = (rows[4].xi_es_m - 0.25) / (rows[3].xi_es_m - 0.25)
        assert f23 == pytest.approx(f34) == pytest.approx(rows[2].growth_per_k)
        assert rows[2].ratio == pytest.approx(rows[2].xi_es_m / 0.2569)
    paper_f23 = (PAPER_TABLE1[3][0] - 0.25) / (PAPER_TABLE1[2][0] - 0.25)
    paper_f34 = (PAPER_TABLE1[4][0] - 0.25) / (PAPER_TABLE1[3][0] - 0.25)
    assert abs(paper_f23 - paper_f34) > 10  # the printed table is not eq. (12)
