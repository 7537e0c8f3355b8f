"""Support polygons and the ZMP projection criterion (Sec. II.C.3 of Tian & Zhao).

A support polygon is a convex polygon in the ground plane (world frame, metres), vertices in
counter-clockwise order, shape (m, 2). In single support it is the stance foot's rectangle (which
may be yawed); in double support it is the convex hull of both feet. The projection criterion
replaces a desired ZMP outside the polygon by the closest point of the polygon (Euclidean
distance); a point inside is returned unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from walker_sim.errors import InputError

FloatArray = NDArray[np.float64]

#: Relative tolerance below which a polygon counts as an axis-aligned rectangle.
_AXIS_ALIGNED_TOL_M = 1e-12


def foot_rectangle_xy_m(
    center_xy_m: ArrayLike, length_m: float, width_m: float, yaw_rad: float = 0.0
) -> FloatArray:
    """Vertices (4, 2), counter-clockwise, of a foot of ``length_m`` (along the foot's x axis) by
    ``width_m`` centred on ``center_xy_m`` and turned by ``yaw_rad`` about the vertical."""
    if not (length_m > 0.0 and width_m > 0.0):
        raise InputError(
            f"foot size must be positive, got length_m={length_m!r}, width_m={width_m!r}"
        )
    c = np.asarray(center_xy_m, dtype=float).reshape(2)
    hl, hw = 0.5 * length_m, 0.5 * width_m
    local = np.array([[-hl, -hw], [hl, -hw], [hl, hw], [-hl, hw]])
    cy, sy = math.cos(yaw_rad), math.sin(yaw_rad)
    rot = np.array([[cy, -sy], [sy, cy]])
    return c + local @ rot.T


def convex_hull_xy_m(points_xy_m: ArrayLike) -> FloatArray:
    """Convex hull, counter-clockwise without repeated or collinear vertices (monotone chain)."""
    pts = np.asarray(points_xy_m, dtype=float).reshape(-1, 2)
    if pts.shape[0] < 3:
        raise InputError(f"a support polygon needs at least 3 points, got {pts.shape[0]}")
    uniq = sorted({(float(x), float(y)) for x, y in pts})

    def cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list[tuple[float, float]] = []
    for p in uniq:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0.0:
            lower.pop()
        lower.append(p)
    upper: list[tuple[float, float]] = []
    for p in reversed(uniq):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0.0:
            upper.pop()
        upper.append(p)
    hull = lower[:-1] + upper[:-1]
    if len(hull) < 3:
        raise InputError("support polygon is degenerate (all points collinear)")
    return np.array(hull, dtype=float)


@dataclass(frozen=True, eq=False)
class SupportPolygon:
    """A convex support polygon with what the projection needs precomputed.

    ``vertices_xy_m``: (m, 2) counter-clockwise. ``bounds_xy_m`` is ((x_min, y_min), (x_max, y_max))
    when the polygon is an axis-aligned rectangle (projection is then a per-axis clip), else None.
    """

    vertices_xy_m: FloatArray
    _edge_start: FloatArray = field(repr=False)
    _edge_vec: FloatArray = field(repr=False)
    _edge_len2: FloatArray = field(repr=False)
    bounds_xy_m: tuple[tuple[float, float], tuple[float, float]] | None

    @classmethod
    def from_vertices(cls, vertices_xy_m: ArrayLike) -> SupportPolygon:
        """Polygon from any point set (the convex hull is taken, so order does not matter)."""
        v = convex_hull_xy_m(vertices_xy_m)
        start = v
        vec = np.roll(v, -1, axis=0) - v
        len2 = np.einsum("ij,ij->i", vec, vec)
        bounds: tuple[tuple[float, float], tuple[float, float]] | None = None
        if v.shape[0] == 4 and bool(np.all(np.abs(vec).min(axis=1) <= _AXIS_ALIGNED_TOL_M)):
            lo, hi = v.min(axis=0), v.max(axis=0)
            bounds = ((float(lo[0]), float(lo[1])), (float(hi[0]), float(hi[1])))
        return cls(v, start, vec, len2, bounds)

    @classmethod
    def union_hull(cls, polygons: Sequence[SupportPolygon]) -> SupportPolygon:
        """Convex hull of several polygons (double support: both feet)."""
        return cls.from_vertices(np.vstack([p.vertices_xy_m for p in polygons]))

    @property
    def area_m2(self) -> float:
        """Area by the shoelace formula [m²]."""
        x, y = self.vertices_xy_m[:, 0], self.vertices_xy_m[:, 1]
        return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))

    @property
    def centroid_xy_m(self) -> FloatArray:
        """Vertex mean (the centre for rectangles and symmetric hulls) [m]."""
        return np.asarray(self.vertices_xy_m.mean(axis=0), dtype=float)

    def contains(self, points_xy_m: ArrayLike, tol_m: float = 1e-12) -> NDArray[np.bool_]:
        """Whether each point (…, 2) lies inside or on the polygon (within ``tol_m``)."""
        p = np.asarray(points_xy_m, dtype=float)
        rel = p[..., None, :] - self._edge_start
        cross = self._edge_vec[:, 0] * rel[..., 1] - self._edge_vec[:, 1] * rel[..., 0]
        return np.all(cross >= -tol_m * np.sqrt(self._edge_len2), axis=-1)

    def project(self, points_xy_m: ArrayLike) -> FloatArray:
        """Closest point of the polygon to each point (…, 2); points inside are unchanged."""
        p = np.asarray(points_xy_m, dtype=float)
        if self.bounds_xy_m is not None:
            lo, hi = self.bounds_xy_m
            return np.minimum(np.maximum(p, lo), hi)
        rel = p[..., None, :] - self._edge_start
        t = np.clip(np.einsum("...ij,ij->...i", rel, self._edge_vec) / self._edge_len2, 0.0, 1.0)
        closest = self._edge_start + t[..., None] * self._edge_vec
        d2 = np.sum((p[..., None, :] - closest) ** 2, axis=-1)
        best = np.take_along_axis(closest, np.argmin(d2, axis=-1)[..., None, None], axis=-2)[
            ..., 0, :
        ]
        inside = self.contains(p)
        return np.where(inside[..., None], p, best)

    def project_point(self, x_m: float, y_m: float) -> tuple[float, float]:
        """Scalar projection in pure floats (fast for one call per control tick)."""
        if self.bounds_xy_m is not None:
            (x0, y0), (x1, y1) = self.bounds_xy_m
            return min(max(x_m, x0), x1), min(max(y_m, y0), y1)
        inside = True
        best_d2 = math.inf
        best = (x_m, y_m)
        for (ax, ay), (dx, dy), l2 in zip(
            self._edge_start.tolist(),
            self._edge_vec.tolist(),
            self._edge_len2.tolist(),
            strict=True,
        ):
            rx, ry = x_m - ax, y_m - ay
            if dx * ry - dy * rx < 0.0:
                inside = False
            t = min(max((rx * dx + ry * dy) / l2, 0.0), 1.0)
            cx, cy = ax + t * dx, ay + t * dy
            d2 = (x_m - cx) ** 2 + (y_m - cy) ** 2
            if d2 < best_d2:
                best_d2, best = d2, (cx, cy)
        return (x_m, y_m) if inside else best


def share_along_xy(
    x_m: float, y_m: float, from_xy_m: tuple[float, float], to_xy_m: tuple[float, float]
) -> float | None:
    """Where (x, y) lies along the line from ``from_xy_m`` to ``to_xy_m``: 0 at the first point,
    1 at the second, unbounded beyond them (None when the two points coincide). With the two
    foot centres of a double support, the share of the weight on the second foot that a ZMP
    there implies."""
    ux, uy = to_xy_m[0] - from_xy_m[0], to_xy_m[1] - from_xy_m[1]
    length2 = ux * ux + uy * uy
    if length2 <= 0.0:
        return None
    return ((x_m - from_xy_m[0]) * ux + (y_m - from_xy_m[1]) * uy) / length2


def clamp_load_share_xy_m(
    x_m: float,
    y_m: float,
    trailing_xy_m: tuple[float, float],
    leading_xy_m: tuple[float, float],
    min_share: float,
) -> tuple[float, float]:
    """The ZMP (x, y) moved along the line between two foot centres until each foot carries at
    least ``min_share`` of the weight.

    The share is the ZMP's position along that line, 0 at the trailing foot's centre and 1 at
    the leading one's (the planned load split of a double support, as in the gravity
    feedforward): the result has share in [min_share, 1 − min_share]; its offset across the
    line is kept. Feet at the same point leave the ZMP where it is.
    """
    share = share_along_xy(x_m, y_m, trailing_xy_m, leading_xy_m)
    if share is None:
        return x_m, y_m
    clamped = min(max(share, min_share), 1.0 - min_share)
    ux, uy = leading_xy_m[0] - trailing_xy_m[0], leading_xy_m[1] - trailing_xy_m[1]
    return x_m + (clamped - share) * ux, y_m + (clamped - share) * uy


def load_share_bound_for_cp(
    cp_xy_m: tuple[float, float],
    trailing_xy_m: tuple[float, float],
    leading_xy_m: tuple[float, float],
    min_share: float,
) -> float:
    """The share bound of :func:`clamp_load_share_xy_m` for a stand whose CP is planned between
    the feet: ``min_share`` while the measured CP's own share lies in [min_share, 1 − min_share],
    else 0. A CP beyond those shares is taken back only by a ZMP beyond it, so the bound gives
    way there (a ZMP held short of the CP lets it run on)."""
    share = share_along_xy(cp_xy_m[0], cp_xy_m[1], trailing_xy_m, leading_xy_m)
    if share is None or not min_share <= share <= 1.0 - min_share:
        return 0.0
    return min_share


def project_onto_polygon(point_xy_m: ArrayLike, vertices_xy_m: ArrayLike) -> FloatArray:
    """Closest point of the convex polygon ``vertices_xy_m`` to ``point_xy_m`` (2,)."""
    return SupportPolygon.from_vertices(vertices_xy_m).project(np.asarray(point_xy_m, dtype=float))


def project_points_onto_polygon(points_xy_m: ArrayLike, vertices_xy_m: ArrayLike) -> FloatArray:
    """Batched :func:`project_onto_polygon` for points of shape (n, 2)."""
    return SupportPolygon.from_vertices(vertices_xy_m).project(points_xy_m)
