"""Footstep plan: footholds, segment timing, reference ZMP, planned CP and support polygons.

Step model (issue 2; the paper leaves the start and stop open, PAPER_NOTES):

* The feet start side by side at the walk origin (the right foot at y = −w/2 in the walk frame); the
  CoM is at rest at the mid-feet. The *initial stand* (``initial_double_support_s``, both feet) uses
  the constant ZMP that carries the CP onto the walking reference (see ``cp_reference``).
* Then ``steps`` steps of ``step_period_s``. Step 1 stands on ``first_support``; in step i the other
  foot swings forward by ``step_length_m`` past the stance foot; the last step lands beside the
  previous one (so N steps give (N − 1) step lengths of progress).
* Each step starts at touchdown; with ``double_support_s`` > 0 its first part is on both feet (the
  support polygon is their convex hull) while the reference ZMP already sits at the new stance foot,
  so the CP reference keeps the same closed form.
* The *final stand* (``final_stand_s``) on both feet, with the CP and ZMP reference at the mid-feet.
  Laws whose dT follows the step timing treat it as virtual steps of ``step_period_s``.

Footholds are indexed so that the plan reads simply: ``footholds[0]`` is the foot that swings in
step 1, ``footholds[1]`` the first support, and ``footholds[i + 1]`` is where step i lands. Step i
stands on ``footholds[i]`` and swings the foot from ``footholds[i − 1]`` to ``footholds[i + 1]``.
:func:`plan_from_footholds` is a pure function of the footholds and the timing, so a modified
list of footholds is replanned with one call.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from walker_sim.core.cp_reference import backward_cp_recursion
from walker_sim.core.lipm import lipm_omega_per_s
from walker_sim.core.zmp import SupportPolygon, foot_rectangle_xy_m
from walker_sim.errors import InputError

XY = tuple[float, float]
Side = Literal["right", "left"]
SegmentKind = Literal["initial_stand", "step", "final_stand"]


@dataclass(frozen=True)
class GaitParams:
    """Gait parameters; defaults are the paper's LIPM simulation (Sec. IV.A) and issue 2.

    Lengths in metres in the walk frame (x forward), times in seconds, angles in radians.
    """

    steps: int = 6
    step_length_m: float = 0.3
    step_width_m: float = 0.2
    step_period_s: float = 0.8
    double_support_s: float = 0.0
    initial_double_support_s: float = 0.8
    final_stand_s: float = 4.0
    first_support: Side = "right"
    foot_length_m: float = 0.19
    foot_width_m: float = 0.14
    origin_xy_m: XY = (0.0, 0.0)
    yaw_rad: float = 0.0

    def __post_init__(self) -> None:
        def bad(name: str, valid: str) -> InputError:
            return InputError(f"GaitParams.{name} = {getattr(self, name)!r} is invalid: {valid}")

        if not isinstance(self.steps, int) or isinstance(self.steps, bool) or self.steps < 1:
            raise bad("steps", "expected an integer >= 1")
        for name in ("step_period_s", "initial_double_support_s", "foot_length_m", "foot_width_m"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0.0):
                raise bad(name, "expected a finite number > 0")
        for name in ("step_length_m", "step_width_m", "yaw_rad"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value)):
                raise bad(name, "expected a finite number")
        if not (0.0 <= self.final_stand_s and math.isfinite(self.final_stand_s)):
            raise bad("final_stand_s", "expected a finite number >= 0")
        if not (0.0 <= self.double_support_s < self.step_period_s):
            raise bad(
                "double_support_s", f"expected 0 <= value < step_period_s = {self.step_period_s}"
            )
        if self.first_support not in ("right", "left"):
            raise bad("first_support", "expected 'right' or 'left'")
        if len(self.origin_xy_m) != 2 or not all(math.isfinite(v) for v in self.origin_xy_m):
            raise bad("origin_xy_m", "expected two finite numbers (x, y)")


@dataclass(frozen=True)
class Foothold:
    """Where a foot stands: centre of the sole in the world frame [m] and its yaw [rad]."""

    side: Side
    position_xy_m: XY
    yaw_rad: float = 0.0


@dataclass(frozen=True, eq=False)
class SupportPhase:
    """Support polygon held from ``start_offset_s`` (relative to the segment start) to the next."""

    start_offset_s: float
    polygon: SupportPolygon
    double_support: bool


@dataclass(frozen=True, eq=False)
class Segment:
    """One piece of the plan with a constant reference ZMP.

    ``index``: 0 for the initial stand, i for step i, N + 1 for the final stand.
    ``law_period_s``: the "step" whose time left CPS/eCPS use (the stand duration, T_step, or the
    virtual steps of the final stand, see ``virtual_steps``).
    """

    kind: SegmentKind
    index: int
    start_time_s: float
    duration_s: float
    zmp_ref_xy_m: XY
    cp_start_xy_m: XY
    cp_end_xy_m: XY
    stance_foothold: int | None
    swing_from_foothold: int | None
    swing_to_foothold: int | None
    double_support_s: float
    support_phases: tuple[SupportPhase, ...]
    law_period_s: float
    virtual_steps: bool = False

    @property
    def end_time_s(self) -> float:
        return self.start_time_s + self.duration_s

    def support_at(self, time_in_segment_s: float) -> SupportPhase:
        """Support phase active ``time_in_segment_s`` after the segment start."""
        starts = [ph.start_offset_s for ph in self.support_phases]
        return self.support_phases[max(0, bisect.bisect_right(starts, time_in_segment_s) - 1)]

    def cp_ref_xy_m(self, time_in_segment_s: float, omega_per_s: float) -> XY:
        """Planned CP, eq. (7) from the segment's start CP with its reference ZMP."""
        g = math.exp(omega_per_s * time_in_segment_s)
        (px, py), (sx, sy) = self.zmp_ref_xy_m, self.cp_start_xy_m
        return px + g * (sx - px), py + g * (sy - py)


@dataclass(frozen=True, eq=False)
class FootstepPlan:
    """Footholds and the segment list (initial stand, steps 1..N, final stand)."""

    gait: GaitParams
    omega_per_s: float
    footholds: tuple[Foothold, ...]
    segments: tuple[Segment, ...]
    final_rest_xy_m: XY
    _starts: tuple[float, ...] = field(repr=False)
    start_com_xy_m: XY = (0.0, 0.0)  # the planned CoM when the initial stand begins
    starts_at_rest: bool = True  # False: from a moving state (start_cp_xy_m / start_com_xy_m)

    @property
    def duration_s(self) -> float:
        return self.segments[-1].end_time_s

    @property
    def step_durations_s(self) -> tuple[float, ...]:
        """How long each step lasts [s] (``gait.step_period_s`` unless timing adaptation shortened
        it); passed back to :func:`plan_from_footholds`, it gives the same segment times."""
        return tuple(segment.duration_s for segment in self.segments[1:-1])

    @property
    def step_double_supports_s(self) -> tuple[float, ...]:
        """Each step's double support [s] (``gait.double_support_s`` unless extra steps were added
        at the end of the walk); passed back to :func:`plan_from_footholds` with
        :attr:`step_durations_s`, it gives the same plan."""
        return tuple(segment.double_support_s for segment in self.segments[1:-1])

    @property
    def last_touchdown_time_s(self) -> float:
        """End of the last step: the swing foot lands beside the stance foot."""
        return self.segments[-2].end_time_s

    def step_segment(self, step_index: int) -> Segment:
        """Segment of step ``step_index`` (1-based)."""
        if not 1 <= step_index <= self.gait.steps:
            raise InputError(f"step index {step_index} out of range 1..{self.gait.steps}")
        return self.segments[step_index]

    def segment_index_at(self, time_s: float) -> int:
        """Index of the segment containing ``time_s`` (the last one beyond the end)."""
        return min(max(bisect.bisect_right(self._starts, time_s) - 1, 0), len(self.segments) - 1)

    def segment_indices_at(self, time_s: NDArray[np.float64]) -> NDArray[np.intp]:
        """Vectorised :meth:`segment_index_at`."""
        idx = np.searchsorted(np.asarray(self._starts), time_s, side="right") - 1
        return np.clip(idx, 0, len(self.segments) - 1)

    def reference_at(
        self, time_s: NDArray[np.float64]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Planned CP and reference ZMP at times ``time_s`` (n,), each (n, 2) [m]."""
        t = np.asarray(time_s, dtype=float)
        idx = self.segment_indices_at(t)
        start = np.array([s.start_time_s for s in self.segments])[idx]
        zmp = np.array([s.zmp_ref_xy_m for s in self.segments])[idx]
        cp0 = np.array([s.cp_start_xy_m for s in self.segments])[idx]
        growth = np.exp(self.omega_per_s * (t - start))[:, None]
        return zmp + growth * (cp0 - zmp), zmp


def default_footholds(gait: GaitParams) -> tuple[Foothold, ...]:
    """The straight walk of the step model (module docstring), in the world frame."""
    other: Side = "left" if gait.first_support == "right" else "right"
    half_w = 0.5 * gait.step_width_m

    def y_of(side: Side) -> float:
        return -half_w if side == "right" else half_w

    local: list[tuple[Side, float, float]] = [
        (other, 0.0, y_of(other)),
        (gait.first_support, 0.0, y_of(gait.first_support)),
    ]
    for i in range(1, gait.steps + 1):
        side = local[i - 1][0]
        x = gait.step_length_m * (i if i < gait.steps else i - 1)
        local.append((side, x, y_of(side)))
    c, s = math.cos(gait.yaw_rad), math.sin(gait.yaw_rad)
    ox, oy = gait.origin_xy_m
    return tuple(
        Foothold(side, (ox + c * x - s * y, oy + s * x + c * y), gait.yaw_rad)
        for side, x, y in local
    )


def _mid(a: XY, b: XY) -> XY:
    return 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])


def plan_from_footholds(
    gait: GaitParams,
    footholds: Sequence[Foothold],
    omega_per_s: float,
    step_periods_s: Sequence[float] | None = None,
    step_double_supports_s: Sequence[float] | None = None,
    start_time_s: float = 0.0,
    start_cp_xy_m: XY | None = None,
    start_com_xy_m: XY | None = None,
) -> FootstepPlan:
    """Segment timing, reference ZMP, CP reference and support polygons for ``footholds``.

    ``footholds`` follows the indexing of the module docstring and must hold ``gait.steps + 2``
    entries. ``step_periods_s``: the duration of each step (``gait.steps`` entries, each longer
    than its double support; online step timing adaptation shortens some); None: every step
    lasts ``gait.step_period_s``, with the segment times of the uniform plan to the last bit.
    ``step_double_supports_s``: each step's double support (None: ``gait.double_support_s``; the
    capture step of the end-of-walk extra steps has none).
    ``start_time_s``, ``start_cp_xy_m``, ``start_com_xy_m``: when the initial stand begins and the
    CP and CoM then (default: at time 0, at rest at the mid-feet); a plan that starts from a moving
    state carries the CP from there onto the first step within the initial stand (the end-of-walk
    extra steps).
    Pure: no state, cheap enough to call at every replanning.
    """
    n = gait.steps
    if len(footholds) != n + 2:
        raise InputError(f"expected {n + 2} footholds for {n} steps, got {len(footholds)}")
    supports = [gait.double_support_s] * n
    if step_double_supports_s is not None:
        supports = [float(v) for v in step_double_supports_s]
        if len(supports) != n or not all(math.isfinite(v) and v >= 0.0 for v in supports):
            raise InputError(
                f"step_double_supports_s = {step_double_supports_s!r} is invalid: expected {n} "
                "finite durations >= 0"
            )
    durations = [gait.step_period_s] * n
    if step_periods_s is not None:
        durations = [float(v) for v in step_periods_s]
        if len(durations) != n or not all(math.isfinite(v) for v in durations):
            raise InputError(
                f"step_periods_s = {step_periods_s!r} is invalid: expected {n} finite durations"
            )
    if not all(v > ds for v, ds in zip(durations, supports, strict=True)):
        name = "step_periods_s" if step_periods_s is not None else "step_double_supports_s"
        raise InputError(
            f"{name} is invalid: each step must last longer than its double support "
            f"(durations {durations!r}, double supports {supports!r})"
        )
    t0 = start_time_s + gait.initial_double_support_s
    # Steps before the first changed one keep the uniform plan's start times exactly.
    starts = [t0]
    uniform = True
    for i, v in enumerate(durations):
        uniform = uniform and v == gait.step_period_s
        starts.append(t0 + (i + 1) * gait.step_period_s if uniform else starts[-1] + v)
    feet = [
        SupportPolygon.from_vertices(
            foot_rectangle_xy_m(f.position_xy_m, gait.foot_length_m, gait.foot_width_m, f.yaw_rad)
        )
        for f in footholds
    ]
    step_zmp = [footholds[i].position_xy_m for i in range(1, n + 1)]
    start_rest = (
        _mid(footholds[0].position_xy_m, footholds[1].position_xy_m)
        if start_cp_xy_m is None
        else (float(start_cp_xy_m[0]), float(start_cp_xy_m[1]))
    )
    final_rest = _mid(footholds[n].position_xy_m, footholds[n + 1].position_xy_m)
    ref = backward_cp_recursion(
        step_zmp,
        durations,
        final_rest,
        start_rest,
        gait.initial_double_support_s,
        omega_per_s,
    )
    segments: list[Segment] = [
        Segment(
            kind="initial_stand",
            index=0,
            start_time_s=start_time_s,
            duration_s=gait.initial_double_support_s,
            zmp_ref_xy_m=ref.initial_zmp_xy_m,
            cp_start_xy_m=start_rest,
            cp_end_xy_m=ref.step_cp_start_xy_m[0],
            stance_foothold=None,
            swing_from_foothold=None,
            swing_to_foothold=None,
            double_support_s=gait.initial_double_support_s,
            support_phases=(SupportPhase(0.0, SupportPolygon.union_hull(feet[0:2]), True),),
            law_period_s=gait.initial_double_support_s,
        )
    ]
    for i in range(1, n + 1):
        phases: list[SupportPhase] = []
        ds = supports[i - 1]
        if ds > 0.0:
            phases.append(
                SupportPhase(0.0, SupportPolygon.union_hull([feet[i - 1], feet[i]]), True)
            )
        phases.append(SupportPhase(ds, feet[i], False))
        segments.append(
            Segment(
                kind="step",
                index=i,
                start_time_s=starts[i - 1],
                duration_s=durations[i - 1],
                zmp_ref_xy_m=footholds[i].position_xy_m,
                cp_start_xy_m=ref.step_cp_start_xy_m[i - 1],
                cp_end_xy_m=ref.step_cp_end_xy_m[i - 1],
                stance_foothold=i,
                swing_from_foothold=i - 1,
                swing_to_foothold=i + 1,
                double_support_s=ds,
                support_phases=tuple(phases),
                law_period_s=durations[i - 1],
            )
        )
    segments.append(
        Segment(
            kind="final_stand",
            index=n + 1,
            start_time_s=starts[n],
            duration_s=gait.final_stand_s,
            zmp_ref_xy_m=final_rest,
            cp_start_xy_m=final_rest,
            cp_end_xy_m=final_rest,
            stance_foothold=None,
            swing_from_foothold=None,
            swing_to_foothold=None,
            double_support_s=gait.final_stand_s,
            support_phases=(SupportPhase(0.0, SupportPolygon.union_hull(feet[n : n + 2]), True),),
            law_period_s=gait.step_period_s,
            virtual_steps=True,
        )
    )
    return FootstepPlan(
        gait=gait,
        omega_per_s=omega_per_s,
        footholds=tuple(footholds),
        segments=tuple(segments),
        final_rest_xy_m=final_rest,
        _starts=tuple(s.start_time_s for s in segments),
        start_com_xy_m=start_rest if start_com_xy_m is None else start_com_xy_m,
        starts_at_rest=start_cp_xy_m is None and start_com_xy_m is None,
    )


def plan_footsteps(gait: GaitParams, omega_per_s: float | None = None) -> FootstepPlan:
    """Plan of the default straight walk.

    ``omega_per_s`` (ω of eq. 1) defaults to the paper's LIPM, sqrt(9.81 / 0.8); pass the robot's
    ω for the full-body robot.
    """
    omega = lipm_omega_per_s() if omega_per_s is None else omega_per_s
    if not (omega > 0.0 and math.isfinite(omega)):
        raise InputError(f"omega_per_s must be a positive finite number, got {omega_per_s!r}")
    return plan_from_footholds(gait, default_footholds(gait), omega)


def replanned(
    plan: FootstepPlan,
    footholds: Sequence[Foothold],
    step_periods_s: Sequence[float] | None = None,
) -> FootstepPlan:
    """``plan`` on new ``footholds`` (same number), keeping its step timing and double supports
    (or with the durations ``step_periods_s``)."""
    periods = plan.step_durations_s if step_periods_s is None else step_periods_s
    supports = plan.step_double_supports_s
    uniform_ds = all(v == plan.gait.double_support_s for v in supports)
    first = plan.segments[0]
    return plan_from_footholds(
        plan.gait,
        footholds,
        plan.omega_per_s,
        periods,
        None if uniform_ds else supports,
        start_time_s=first.start_time_s,
        start_cp_xy_m=None if plan.starts_at_rest else first.cp_start_xy_m,
        start_com_xy_m=None if plan.starts_at_rest else plan.start_com_xy_m,
    )
