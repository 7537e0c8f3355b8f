"""Support polygons and the closest-point ZMP projection."""

from __future__ import annotations

import math

import numpy as np
import pytest

from walker_sim.core.zmp import (
    SupportPolygon,
    clamp_load_share_xy_m,
    convex_hull_xy_m,
    foot_rectangle_xy_m,
    load_share_bound_for_cp,
    project_onto_polygon,
    project_points_onto_polygon,
)
from walker_sim.errors import InputError

FOOT = foot_rectangle_xy_m((0.6, -0.1), 0.19, 0.14)


def test_foot_rectangle_corners_and_area() -> None:
    poly = SupportPolygon.from_vertices(FOOT)
    assert poly.bounds_xy_m is not None
    (x0, y0), (x1, y1) = poly.bounds_xy_m
    assert (x0, y0, x1, y1) == pytest.approx((0.505, -0.17, 0.695, -0.03))
    assert poly.area_m2 == pytest.approx(0.19 * 0.14)


@pytest.mark.parametrize(
    ("point", "expected"),
    [
        ((0.6, -0.1), (0.6, -0.1)),  # inside: unchanged
        ((0.69, -0.04), (0.69, -0.04)),
        ((0.9, -0.1), (0.695, -0.1)),  # beyond the front edge
        ((0.6, 0.2), (0.6, -0.03)),  # beyond the inner edge
        ((1.0, 1.0), (0.695, -0.03)),  # beyond a corner: the vertex
        ((0.0, -0.5), (0.505, -0.17)),
    ],
)
def test_projection_of_a_rectangle(
    point: tuple[float, float], expected: tuple[float, float]
) -> None:
    assert project_onto_polygon(point, FOOT) == pytest.approx(expected, abs=1e-12)
    poly = SupportPolygon.from_vertices(FOOT)
    assert poly.project_point(*point) == pytest.approx(expected, abs=1e-12)


def test_double_support_hull_of_offset_feet() -> None:
    right = foot_rectangle_xy_m((0.0, -0.1), 0.2, 0.1)
    left = foot_rectangle_xy_m((0.4, 0.1), 0.2, 0.1)
    hull = SupportPolygon.union_hull(
        [SupportPolygon.from_vertices(right), SupportPolygon.from_vertices(left)]
    )
    assert hull.vertices_xy_m.shape == (6, 2)
    assert hull.bounds_xy_m is None
    # Between the feet: inside the hull though on neither foot.
    assert hull.project_point(0.2, 0.0) == pytest.approx((0.2, 0.0))
    # The slanted edge from (0.1, -0.15) to (0.5, 0.05) has normal (1, -2)/sqrt(5): a point
    # 0.1 m out along the normal from its midpoint (0.3, -0.05) projects back onto the midpoint.
    n = np.array([1.0, -2.0]) / math.sqrt(5.0)
    out = np.array([0.3, -0.05]) + 0.1 * n
    assert tuple(hull.project(out)) == pytest.approx((0.3, -0.05), abs=1e-12)
    assert hull.project_point(*out) == pytest.approx((0.3, -0.05), abs=1e-12)


def test_hull_area_by_inclusion() -> None:
    right = foot_rectangle_xy_m((0.0, -0.1), 0.2, 0.1)
    left = foot_rectangle_xy_m((0.4, 0.1), 0.2, 0.1)
    hull = SupportPolygon.from_vertices(np.vstack([right, left]))
    # Bounding box 0.6 x 0.3 minus the two empty corner triangles (legs 0.4 and 0.2).
    assert hull.area_m2 == pytest.approx(0.6 * 0.3 - 2 * 0.5 * 0.4 * 0.2, abs=1e-12)


def test_yawed_foot_projection() -> None:
    poly = SupportPolygon.from_vertices(foot_rectangle_xy_m((1.0, 2.0), 0.2, 0.1, math.pi / 2))
    # Turned by 90°: the foot's front is +y.
    assert poly.project_point(1.0, 3.0) == pytest.approx((1.0, 2.1), abs=1e-12)
    assert poly.project_point(1.2, 2.0) == pytest.approx((1.05, 2.0), abs=1e-12)


def test_batched_equals_scalar() -> None:
    rng = np.random.default_rng(1)
    verts = np.vstack(
        [
            foot_rectangle_xy_m((0.0, -0.1), 0.19, 0.14, 0.2),
            foot_rectangle_xy_m((0.3, 0.1), 0.19, 0.14, -0.1),
        ]
    )
    poly = SupportPolygon.from_vertices(verts)
    pts = rng.uniform(-0.5, 0.8, (500, 2))
    batch = project_points_onto_polygon(pts, verts)
    for p, q in zip(pts, batch, strict=True):
        assert poly.project_point(*p) == pytest.approx(tuple(q), abs=1e-12)
        # closest point: no polygon vertex or edge sample is closer
        assert np.linalg.norm(p - q) <= np.min(np.linalg.norm(verts - p, axis=1)) + 1e-12
    inside = poly.contains(pts)
    np.testing.assert_array_equal(np.all(batch == pts, axis=1), inside)
    assert poly.contains(batch).all()


def test_hull_drops_interior_points_and_rejects_degenerate() -> None:
    hull = convex_hull_xy_m([(0, 0), (1, 0), (1, 1), (0, 1), (0.5, 0.5), (0.5, 0.0)])
    assert hull.shape == (4, 2)
    with pytest.raises(InputError, match="degenerate"):
        convex_hull_xy_m([(0, 0), (1, 1), (2, 2)])
    with pytest.raises(InputError, match="foot size must be positive"):
        foot_rectangle_xy_m((0, 0), 0.0, 0.1)


@pytest.mark.parametrize(
    ("point", "expected"),
    [
        # On the trailing foot (share 0) and beyond it: moved to share 0.15 along the line.
        ((0.0, -0.1), (0.0, -0.1 + 0.15 * 0.4)),
        ((0.0, -0.3), (0.0, -0.1 + 0.15 * 0.4)),
        # Beyond the leading foot: share 0.85.
        ((0.0, 0.5), (0.0, -0.1 + 0.85 * 0.4)),
        # Inside the allowed band: untouched; the offset across the line is kept.
        ((0.02, 0.1), (0.02, 0.1)),
        ((0.05, -0.2), (0.05, -0.1 + 0.15 * 0.4)),
    ],
)
def test_load_share_clamp_keeps_each_foot_loaded(
    point: tuple[float, float], expected: tuple[float, float]
) -> None:
    trailing, leading = (0.0, -0.1), (0.0, 0.3)
    assert clamp_load_share_xy_m(*point, trailing, leading, 0.15) == pytest.approx(expected)


@pytest.mark.parametrize(
    ("cp", "bound"),
    [
        ((0.0, 0.1), 0.15),  # the middle of the stand
        ((0.03, -0.04), 0.15),  # share 0.15: the band's edge, still held
        ((0.0, 0.24), 0.15),  # share 0.85
        ((0.0, 0.26), 0.0),  # share 0.9: only a ZMP beyond the CP takes it back
        ((0.0, -0.1), 0.0),  # on the trailing foot's centre
        ((0.0, 0.5), 0.0),  # beyond the leading foot
    ],
)
def test_final_stand_bound_gives_way_to_a_cp_beyond_the_shares(
    cp: tuple[float, float], bound: float
) -> None:
    trailing, leading = (0.0, -0.1), (0.0, 0.3)
    assert load_share_bound_for_cp(cp, trailing, leading, 0.15) == bound
    assert load_share_bound_for_cp(cp, (0.2, 0.2), (0.2, 0.2), 0.15) == 0.0  # feet together


def test_load_share_clamp_on_a_diagonal_line_and_degenerate_feet() -> None:
    trailing, leading = (0.0, 0.0), (0.3, 0.4)  # 0.5 m apart
    x, y = clamp_load_share_xy_m(-0.1, 0.0, trailing, leading, 0.2)  # share -0.12
    share = (x * 0.3 + y * 0.4) / 0.25
    assert share == pytest.approx(0.2)
    # the move is along the line: the cross-line offset of the input is kept
    assert (x * 0.4 - y * 0.3) == pytest.approx(-0.1 * 0.4)
    assert clamp_load_share_xy_m(0.1, 0.2, (0.5, 0.5), (0.5, 0.5), 0.2) == (0.1, 0.2)
    assert clamp_load_share_xy_m(0.1, 0.2, trailing, leading, 0.0) == pytest.approx((0.1, 0.2))
