"""3D LIPM walking simulator of Sec. IV.A of Tian & Zhao, batched over runs.

A point mass at constant height walks the footstep plan of ``walker_sim.core.footsteps``. Every
control period (1 ms) the CP laws of ``walker_sim.core.capture_point`` give a desired ZMP per axis,
which is projected onto the support polygon (closest point), optionally passed through a first-order
lag, and held constant over the tick. External pushes are constant forces on the CoM; the pendulum
is advanced by the exact one-tick map of eqs. (5)-(7) with the effective ZMP p − F/(m ω²), so the
simulation is exact at the control period (no integration error).

Runs are batched: every per-run quantity has shape (n_runs, ...), laws and pushes may differ per
run, and one tick loop of numpy operations advances all runs. Everything that depends only on time
(reference CP and ZMP, law horizons and gains e^{ω dT}, support polygon per tick) is precomputed
vectorised over the ticks and cached per (gait, params, laws). The tick loop updates only the CP,
which is all the control needs; the CoM, whose recursion x' = e^{−ωh} x + u is linear and does not
feed back, is computed afterwards for a block of ticks at once by a parallel prefix scan.

Timing conventions: tick k covers [k h, (k + 1) h); the series sample the state at the start of
each tick and the ZMP held over it. Push start and end times are rounded to whole ticks.

Fall: |ξ − ξ_ref| > ``fall_cp_error_m`` at any sample. Captured: no fall, and
``capture_time_s`` after the last touchdown the CP lies inside the final support polygon and the CoM
speed is below ``capture_speed_m_s``. Metrics of a run that falls stop at the fall sample.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from walker_sim.core.capture_point import LawSpec, law_affine_gains, law_horizon_s
from walker_sim.core.footsteps import FootstepPlan, GaitParams, plan_footsteps
from walker_sim.core.lipm import LipmTick, lipm_omega_per_s
from walker_sim.core.zmp import SupportPolygon
from walker_sim.errors import InputError, SimulationDiverged

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]
BoolArray = NDArray[np.bool_]

#: Float elements per chunk buffer: bounds memory for large batches (see ``_chunk_ticks``).
_CHUNK_ELEMENTS = 1 << 16


@dataclass(frozen=True)
class LipmParams:
    """Physical and simulation parameters; defaults are the paper's Sec. IV.A and issue 2."""

    mass_kg: float = 40.0
    com_height_m: float = 0.8
    gravity_m_s2: float = 9.81
    control_period_s: float = 0.001
    zmp_lag_s: float = 0.0
    fall_cp_error_m: float = 0.5
    capture_speed_m_s: float = 0.01
    capture_time_s: float = 4.0

    def __post_init__(self) -> None:
        for name in (
            "mass_kg",
            "com_height_m",
            "gravity_m_s2",
            "control_period_s",
            "fall_cp_error_m",
            "capture_speed_m_s",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise InputError(
                    f"LipmParams.{name} = {value!r} is invalid: expected a finite number > 0"
                )
        for name in ("zmp_lag_s", "capture_time_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise InputError(
                    f"LipmParams.{name} = {value!r} is invalid: expected a finite number >= 0"
                )

    @property
    def omega_per_s(self) -> float:
        """ω = sqrt(g / z0) [1/s]."""
        return lipm_omega_per_s(self.com_height_m, self.gravity_m_s2)


@dataclass(frozen=True, eq=False)
class LipmPush:
    """Constant horizontal force on the CoM from ``start_time_s`` for ``duration_s``.

    Batched: ``force_xy_n`` may be (n_runs, 2) and the times (n_runs,); scalars apply to all runs.
    """

    force_xy_n: ArrayLike
    duration_s: ArrayLike
    start_time_s: ArrayLike


def push_start_time_s(plan: FootstepPlan, step_index: int, phase: ArrayLike) -> FloatArray:
    """Time [s] at ``phase`` (0..1) of step ``step_index`` (1-based) of ``plan``."""
    ph = np.asarray(phase, dtype=float)
    if np.any((ph < 0.0) | (ph > 1.0)):
        raise InputError(f"push phase must lie in [0, 1], got {phase!r}")
    seg = plan.step_segment(step_index)
    return np.asarray(seg.start_time_s + ph * seg.duration_s, dtype=float)


@dataclass(frozen=True, eq=False)
class LipmSeries:
    """Time series of a batch (recorded when ``record=True``); per-run arrays are (n_runs, n, 2)."""

    t_s: FloatArray
    com_xy_m: FloatArray
    com_vel_xy_m_s: FloatArray
    cp_xy_m: FloatArray
    cp_ref_xy_m: FloatArray
    cp_target_xy_m: FloatArray
    zmp_ref_xy_m: FloatArray
    zmp_desired_xy_m: FloatArray
    zmp_applied_xy_m: FloatArray
    push_force_xy_n: FloatArray
    segment_index: IntArray
    support_polygon_index: IntArray
    support_polygons_xy_m: tuple[FloatArray, ...]
    step_event_time_s: FloatArray
    step_event_segment: IntArray


@dataclass(frozen=True, eq=False)
class LipmResult:
    """Per-run metrics (arrays over runs) and optional series.

    Saturation onset is where and when the desired ZMP first left the support polygon, i.e. when the
    CP error first left the controllable region of Sec. III.C; ``saturation_onset_edge`` names the
    side of the polygon (front/back/left/right in the walk frame), ``""`` if it never saturated.
    """

    plan: FootstepPlan
    params: LipmParams
    n_runs: int
    fell: BoolArray
    fall_time_s: FloatArray
    captured: BoolArray
    capture_check_time_s: float
    capture_cp_xy_m: FloatArray
    capture_com_speed_m_s: FloatArray
    final_cp_xy_m: FloatArray
    final_com_xy_m: FloatArray
    final_com_vel_xy_m_s: FloatArray
    max_cp_error_m: FloatArray
    zmp_offset_peak_xy_m: FloatArray
    zmp_offset_integral_xy_m_s: FloatArray
    zmp_desired_offset_peak_xy_m: FloatArray
    saturated_time_s: FloatArray
    saturation_onset_time_s: FloatArray
    saturation_onset_segment: IntArray
    saturation_onset_zmp_desired_xy_m: FloatArray
    saturation_onset_edge: NDArray[np.str_]
    series: LipmSeries | None


@dataclass(frozen=True, eq=False)
class _TimeTables:
    """Everything that depends only on the tick index (K ticks, K + 1 samples)."""

    plan: FootstepPlan
    tick: LipmTick
    n_ticks: int
    capture_tick: int
    t_s: FloatArray  # (K + 1,)
    segment_index: IntArray  # (K + 1,)
    law_step_time_s: FloatArray  # (K + 1,) time since the law's (virtual) step began
    law_time_left_s: FloatArray  # (K + 1,)
    latch: BoolArray  # (K + 1,) a law step starts at this tick
    zmp_ref_xy_m: FloatArray  # (K + 1, 2)
    cp_start_planned_xy_m: FloatArray  # (K + 1, 2)
    cp_ref_xy_m: FloatArray  # (K + 1, 2)
    polygons: tuple[SupportPolygon, ...]
    polygon_index: IntArray  # (K + 1,)
    is_rect: BoolArray  # (K + 1,)
    rect_lo_xy_m: FloatArray  # (K + 1, 2)
    rect_hi_xy_m: FloatArray  # (K + 1, 2)
    final_polygon: SupportPolygon


@dataclass(frozen=True, eq=False)
class _LawTables:
    """Per tick and law pair: p_des = p_nom + alpha (ξ − ξ_ref) + gamma (ξ0_meas − ξ0_plan).

    Axis-major layout (K, 2, n_pairs), like the tick loop's (2, n_runs) state: numpy's inner loops
    then run along the runs instead of along the two axes.
    """

    alpha: FloatArray  # (K, 2, n_pairs)
    zmp_nominal_xy_m: FloatArray  # (K, 2, n_pairs)
    gamma: FloatArray  # (K, 2, n_pairs)
    target_growth: FloatArray  # (K, 2, n_pairs): e^{ω τ}, target = p_ref + growth (ξ0 − p_ref)
    measured_axes: BoolArray  # (n_pairs, 2): the law extrapolates from the measured ξ0
    measured: bool


def _ticks(duration_s: float, period_s: float, what: str) -> int:
    n = duration_s / period_s
    k = round(n)
    if abs(n - k) > 1e-6:
        raise InputError(
            f"{what} = {duration_s!r} s is not a whole number of control periods ({period_s!r} s)"
        )
    return int(k)


def _build_time_tables(plan: FootstepPlan, params: LipmParams) -> _TimeTables:
    h = params.control_period_s
    omega = plan.omega_per_s
    seg_start = np.array(
        [_ticks(s.start_time_s, h, f"start of segment {s.index}") for s in plan.segments]
    )
    for s in plan.segments:
        _ticks(s.duration_s, h, f"duration of segment {s.index}")
    period_ticks = _ticks(plan.gait.step_period_s, h, "step_period_s")
    plan_end = _ticks(plan.duration_s, h, "plan duration")
    capture_tick = _ticks(plan.last_touchdown_time_s + params.capture_time_s, h, "capture time")
    n_ticks = max(plan_end, capture_tick)
    k = np.arange(n_ticks + 1)
    seg = np.clip(np.searchsorted(seg_start, k, side="right") - 1, 0, len(plan.segments) - 1)
    k_in = k - seg_start[seg]
    virtual = np.array([s.virtual_steps for s in plan.segments])[seg]
    law_period_ticks = np.array([_ticks(s.law_period_s, h, "law period") for s in plan.segments])[
        seg
    ]
    law_period_ticks = np.where(virtual, period_ticks, law_period_ticks)
    k_law = np.where(virtual, k_in % np.maximum(law_period_ticks, 1), k_in)
    t_law = k_law * h
    t_left = (law_period_ticks - k_law) * h
    zmp_ref = np.array([s.zmp_ref_xy_m for s in plan.segments])[seg]
    cp0 = np.array([s.cp_start_xy_m for s in plan.segments])[seg]
    # Virtual steps of the final stand restart at the planned rest CP (= ZMP), so t_law is exact.
    growth = np.exp(omega * np.where(virtual, t_law, k_in * h))[:, None]
    cp_ref = zmp_ref + growth * (cp0 - zmp_ref)

    polygons: list[SupportPolygon] = []
    polygon_index = np.zeros(n_ticks + 1, dtype=np.intp)
    for si, s in enumerate(plan.segments):
        base = len(polygons)
        offsets = np.array(
            [_ticks(ph.start_offset_s, h, "support phase start") for ph in s.support_phases]
        )
        polygons.extend(ph.polygon for ph in s.support_phases)
        mask = seg == si
        local = np.searchsorted(offsets, k_in[mask], side="right") - 1
        polygon_index[mask] = base + np.clip(local, 0, offsets.size - 1)
    is_rect_poly = np.array([p.bounds_xy_m is not None for p in polygons])
    lo_poly = np.array([p.bounds_xy_m[0] if p.bounds_xy_m else (np.nan, np.nan) for p in polygons])
    hi_poly = np.array([p.bounds_xy_m[1] if p.bounds_xy_m else (np.nan, np.nan) for p in polygons])
    return _TimeTables(
        plan=plan,
        tick=LipmTick.build(omega, h),
        n_ticks=n_ticks,
        capture_tick=capture_tick,
        t_s=np.asarray(k * h, dtype=np.float64),
        segment_index=seg,
        law_step_time_s=t_law,
        law_time_left_s=t_left,
        latch=k_law == 0,
        zmp_ref_xy_m=zmp_ref,
        cp_start_planned_xy_m=cp0,
        cp_ref_xy_m=cp_ref,
        polygons=tuple(polygons),
        polygon_index=polygon_index,
        is_rect=is_rect_poly[polygon_index],
        rect_lo_xy_m=lo_poly[polygon_index],
        rect_hi_xy_m=hi_poly[polygon_index],
        final_polygon=plan.segments[-1].support_phases[-1].polygon,
    )


def _build_law_tables(tt: _TimeTables, pairs: Sequence[tuple[LawSpec, LawSpec]]) -> _LawTables:
    K = tt.n_ticks
    omega = tt.plan.omega_per_s
    T = tt.plan.gait.step_period_s
    shape = (K, 2, len(pairs))
    alpha, p_nom, gamma, growth = (np.empty(shape) for _ in range(4))
    t_law, t_left = tt.law_step_time_s[:K], tt.law_time_left_s[:K]
    for j, pair in enumerate(pairs):
        for axis, law in enumerate(pair):
            p_ref = tt.zmp_ref_xy_m[:K, axis]
            dt = law_horizon_s(law, t_left, T)
            g = np.exp(omega * (t_law + dt))
            target = p_ref + g * (tt.cp_start_planned_xy_m[:K, axis] - p_ref)
            a_xi, a_t = law_affine_gains(law, np.exp(omega * dt))
            alpha[:, axis, j] = a_xi
            p_nom[:, axis, j] = (
                p_ref if law.kind == "open_loop" else a_xi * tt.cp_ref_xy_m[:K, axis] + a_t * target
            )
            gamma[:, axis, j] = a_t * g if law.xi0 == "measured" else 0.0
            growth[:, axis, j] = g
    measured_axes = np.array([[law.xi0 == "measured" for law in pair] for pair in pairs])
    return _LawTables(alpha, p_nom, gamma, growth, measured_axes, bool(measured_axes.any()))


@functools.lru_cache(maxsize=16)
def _cached_time_tables(gait: GaitParams, params: LipmParams) -> _TimeTables:
    return _build_time_tables(plan_footsteps(gait, params.omega_per_s), params)


@functools.lru_cache(maxsize=16)
def _cached_law_tables(
    gait: GaitParams, params: LipmParams, pairs: tuple[tuple[LawSpec, LawSpec], ...]
) -> _LawTables:
    return _build_law_tables(_cached_time_tables(gait, params), pairs)


def _prefix_scan(u: FloatArray, decay: float) -> FloatArray:
    """y_j = Σ_{i ≤ j} decay^{j − i} u_i along axis 0 (Hillis-Steele scan; stable, decay < 1)."""
    y = u.copy()
    d, factor = 1, decay
    while d < y.shape[0]:
        y[d:] = y[d:] + factor * y[:-d]
        d, factor = 2 * d, factor * factor
    return y


def _per_run_laws(law: LawSpec | Sequence[LawSpec], axis: str) -> list[LawSpec] | None:
    if isinstance(law, LawSpec):
        return None
    laws = list(law)
    if not laws or not all(isinstance(x, LawSpec) for x in laws):
        raise InputError(f"law_{axis} must be a LawSpec or a non-empty sequence of LawSpec")
    return laws


def _edge_names(delta_xy_m: FloatArray, yaw_rad: float) -> NDArray[np.str_]:
    """Polygon side (front/back/left/right, walk frame) of desired − projected ZMP, (k, 2)."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    fwd = c * delta_xy_m[..., 0] + s * delta_xy_m[..., 1]
    side = -s * delta_xy_m[..., 0] + c * delta_xy_m[..., 1]
    along = np.abs(fwd) >= np.abs(side)
    return np.where(along, np.where(fwd > 0, "front", "back"), np.where(side > 0, "left", "right"))


def simulate(
    gait: GaitParams,
    params: LipmParams,
    law_x: LawSpec | Sequence[LawSpec],
    law_y: LawSpec | Sequence[LawSpec],
    pushes: Sequence[LipmPush] = (),
    *,
    n_runs: int | None = None,
    record: bool = False,
    plan: FootstepPlan | None = None,
) -> LipmResult:
    """Simulate ``n_runs`` LIPM walks of ``gait`` (module docstring for the conventions).

    ``law_x`` / ``law_y``: one law for all runs or one per run. ``pushes``: forces on the CoM, each
    possibly batched. ``n_runs`` defaults to the batch size implied by laws and pushes (else 1).
    ``plan``: a plan to walk instead of ``plan_footsteps(gait)`` (e.g. modified footholds); its gait
    must be ``gait``. ``record``: also return the time series (memory grows with n_runs x ticks).
    """
    laws_x = _per_run_laws(law_x, "x")
    laws_y = _per_run_laws(law_y, "y")
    sizes = {len(v) for v in (laws_x, laws_y) if v is not None}
    push_arrays: list[tuple[FloatArray, FloatArray, FloatArray]] = []
    for i, push in enumerate(pushes):
        f = np.asarray(push.force_xy_n, dtype=float)
        d = np.asarray(push.duration_s, dtype=float)
        t0 = np.asarray(push.start_time_s, dtype=float)
        if f.shape[-1:] != (2,) or f.ndim > 2 or d.ndim > 1 or t0.ndim > 1:
            raise InputError(
                f"pushes[{i}]: force_xy_n must be (2,) or (n_runs, 2) and times scalars or "
                f"(n_runs,), got shapes {f.shape}, {d.shape}, {t0.shape}"
            )
        if not (np.all(np.isfinite(f)) and np.all(np.isfinite(t0)) and np.all(d >= 0.0)):
            raise InputError(
                f"pushes[{i}]: forces and start times must be finite and durations >= 0"
            )
        if f.ndim == 2:
            sizes.add(f.shape[0])
        for arr in (d, t0):
            if arr.ndim == 1:
                sizes.add(arr.shape[0])
        push_arrays.append((f, d, t0))
    if n_runs is not None:
        sizes.add(n_runs)
    if len(sizes) > 1:
        raise InputError(f"inconsistent batch sizes among laws, pushes and n_runs: {sorted(sizes)}")
    n = sizes.pop() if sizes else 1
    if n < 1:
        raise InputError(f"n_runs must be >= 1, got {n}")

    lx: list[LawSpec] = laws_x if laws_x is not None else [cast(LawSpec, law_x)] * n
    ly: list[LawSpec] = laws_y if laws_y is not None else [cast(LawSpec, law_y)] * n
    pair_list: list[tuple[LawSpec, LawSpec]] = list(zip(lx, ly, strict=True))
    pairs = tuple(dict.fromkeys(pair_list))
    pair_of = {p: i for i, p in enumerate(pairs)}
    law_idx = np.array([pair_of[p] for p in pair_list], dtype=np.intp)

    if plan is None:
        tt = _cached_time_tables(gait, params)
        lt = _cached_law_tables(gait, params, pairs)
    else:
        if plan.gait != gait or not math.isclose(
            plan.omega_per_s, params.omega_per_s, rel_tol=1e-12
        ):
            raise InputError("plan was made for another gait or another ω than (gait, params)")
        tt = _build_time_tables(plan, params)
        lt = _build_law_tables(tt, pairs)
    return _run(tt, lt, params, law_idx, len(pairs), push_arrays, n, record)


def _run(
    tt: _TimeTables,
    lt: _LawTables,
    params: LipmParams,
    law_idx: IntArray,
    n_pairs: int,
    push_arrays: list[tuple[FloatArray, FloatArray, FloatArray]],
    n: int,
    record: bool,
) -> LipmResult:
    """The batch: internal arrays are axis-major, (2, n) per tick and (m, 2, n) per chunk."""
    K, h, tick = tt.n_ticks, params.control_period_s, tt.tick
    omega = tt.plan.omega_per_s
    push_gain = 1.0 / (params.mass_kg * omega**2)
    pushes = []
    for f, d, t0 in push_arrays:
        k_start = np.broadcast_to(np.rint(t0 / h).astype(np.intp), (n,))
        k_end = np.broadcast_to(np.rint((t0 + d) / h).astype(np.intp), (n,))
        force = np.ascontiguousarray(np.broadcast_to(f, (n, 2)).T)
        pushes.append((k_start, k_end, force * push_gain, force))
    push_lo = min((int(p[0].min()) for p in pushes), default=K)
    push_hi = max((int(p[1].max()) for p in pushes), default=0)

    lag = params.zmp_lag_s > 0.0
    lag_keep = math.exp(-h / params.zmp_lag_s) if lag else 0.0
    p_lagged = np.repeat(tt.zmp_ref_xy_m[0][:, None], n, axis=1)
    cp_gain, cp_zmp_gain = tick.cp_gain, tick.cp_zmp_gain
    thr2 = params.fall_cp_error_m**2
    polygons, poly_idx, is_rect = tt.polygons, tt.polygon_index, tt.is_rect
    lo_tab, hi_tab, latch = tt.rect_lo_xy_m[:, :, None], tt.rect_hi_xy_m[:, :, None], tt.latch
    xiref_tab = tt.cp_ref_xy_m[:, :, None]
    xi0p_tab = tt.cp_start_planned_xy_m[:, :, None]
    pref_tab = tt.zmp_ref_xy_m[:, :, None]
    measured = lt.measured

    L = int(min(K, max(16, _CHUNK_ELEMENTS // (2 * n))))
    xi_buf = np.empty((L + 1, 2, n))  # CP at tick starts; slot m holds the state after the chunk
    pd_buf = np.empty((L, 2, n))  # desired ZMP
    pc_buf = np.empty((L, 2, n))  # desired ZMP projected onto the polygon (commanded)
    pa_buf = np.empty((L, 2, n)) if lag else pc_buf  # applied ZMP
    latch_buf = np.empty((L, 2, n)) if (measured and record) else None
    tmp = np.empty((2, n))
    tmp2 = np.empty((2, n))
    xi_buf[0] = xiref_tab[0]
    com = xi_buf[0].copy()
    xi0m = xi_buf[0].copy()

    # CoM weights of u_j: row 0 at the capture check, row 1 at the end (see the chunk loop).
    kc = min(tt.capture_tick, K)
    j_all = np.arange(K)
    com_weights = np.zeros((2, K))
    com_weights[0, :kc] = tick.com_gain ** (kc - 1 - j_all[:kc])
    com_weights[1] = tick.com_gain ** (K - 1 - j_all)
    com_acc = np.zeros((2, 2, n))
    cap_xi = np.empty((2, n))
    cap_com = np.empty((2, n))

    fall_tick = np.full(n, K + 1, dtype=np.intp)
    max_err2 = np.zeros(n)
    pa_peak = np.zeros((2, n))
    pd_peak = np.zeros((2, n))
    pa_int = np.zeros((2, n))
    sat_count = np.zeros(n, dtype=np.int64)
    sat_tick = np.full(n, -1, dtype=np.intp)
    sat_pd = np.full((2, n), np.nan)
    sat_edge = np.full(n, "", dtype="<U5")
    yaw = tt.plan.gait.yaw_rad

    series: dict[str, FloatArray] = {}
    if record:
        for name in ("com", "cp", "pd", "pa", "force", "target"):
            series[name] = np.zeros((n, K + 1, 2))

    def project(p: FloatArray, k: int) -> FloatArray:
        if is_rect[k]:
            return np.minimum(np.maximum(p, lo_tab[k]), hi_tab[k])
        return np.ascontiguousarray(polygons[poly_idx[k]].project(p.T).T)

    def push_offset(k: int) -> FloatArray:
        off = np.zeros((2, n))
        for k_start, k_end, offset, _ in pushes:
            off += offset * ((k >= k_start) & (k < k_end))
        return off

    for k0 in range(0, K, L):
        k1 = min(k0 + L, K)
        m = k1 - k0
        sl = slice(k0, k1)
        if n_pairs == 1:
            alpha_c, pnom_c, gamma_c = lt.alpha[sl], lt.zmp_nominal_xy_m[sl], lt.gamma[sl]
        else:
            alpha_c = lt.alpha[sl][:, :, law_idx]
            pnom_c = lt.zmp_nominal_xy_m[sl][:, :, law_idx]
            gamma_c = lt.gamma[sl][:, :, law_idx] if measured else lt.gamma[sl]
        xiref_c, xi0p_c = xiref_tab[sl], xi0p_tab[sl]
        # The tick loop: control law, projection, lag, push, exact CP update; nothing else.
        for k in range(k0, k1):
            j = k - k0
            xj, pdj, pcj = xi_buf[j], pd_buf[j], pc_buf[j]
            np.subtract(xj, xiref_c[j], out=pdj)
            pdj *= alpha_c[j]
            pdj += pnom_c[j]
            if measured:
                if latch[k]:
                    xi0m[...] = xj
                np.subtract(xi0m, xi0p_c[j], out=tmp)
                tmp *= gamma_c[j]
                pdj += tmp
                if latch_buf is not None:
                    latch_buf[j] = xi0m
            if is_rect[k]:
                np.maximum(pdj, lo_tab[k], out=pcj)
                np.minimum(pcj, hi_tab[k], out=pcj)
            else:
                pcj[...] = project(pdj, k)
            src = pcj
            if lag:
                p_lagged = project(pcj + lag_keep * (p_lagged - pcj), k)
                pa_buf[j] = p_lagged
                src = pa_buf[j]
            if push_lo <= k < push_hi:
                np.subtract(src, push_offset(k), out=tmp)
                src = tmp
            np.multiply(src, cp_zmp_gain, out=tmp2)
            np.multiply(xj, cp_gain, out=xi_buf[j + 1])
            xi_buf[j + 1] += tmp2

        xi_c, pd_c, pc_c, pa_c = xi_buf[:m], pd_buf[:m], pc_buf[:m], pa_buf[:m]
        ks = np.arange(k0, k1)
        in_push = k0 < push_hi and k1 > push_lo
        force_c = None
        peff_c = pa_c
        if in_push:
            peff_c = pa_c.copy()
            force_c = np.zeros((m, 2, n))
            for k_start, k_end, offset, force in pushes:
                on = ((ks[:, None] >= k_start) & (ks[:, None] < k_end))[:, None, :]
                peff_c -= offset * on
                force_c += force * on
        # CoM: x' = e^{-ωh} x + u with u = sinh(ωh) ξ + (1 − e^{-ωh} − sinh(ωh)) p_eff. Recorded
        # runs need it at every tick (prefix scan); otherwise it is needed only at the capture
        # check and at the end, as weighted sums over the chunk (one matrix product each).
        if record:
            u = tick.com_cp_gain * xi_c + tick.com_zmp_gain * peff_c
            u[0] += tick.com_gain * com
            y = _prefix_scan(u, tick.com_gain)
            com_c = np.concatenate([com[None], y[:-1]], axis=0)
            if k0 <= tt.capture_tick < k1:
                cap_com[:] = com_c[tt.capture_tick - k0]
            com = y[-1]
        else:
            w = com_weights[:, sl]
            com_acc += tick.com_cp_gain * (w @ xi_c.reshape(m, 2 * n)).reshape(2, 2, n)
            com_acc += tick.com_zmp_gain * (w @ peff_c.reshape(m, 2 * n)).reshape(2, 2, n)
        if k0 <= tt.capture_tick < k1:
            cap_xi[:] = xi_c[tt.capture_tick - k0]

        # Metrics over the chunk; a run's metrics stop at its fall sample.
        pref_c = pref_tab[sl]
        chunk = _chunk_metrics(xi_c, xiref_c, pd_c, pc_c, pa_c, pref_c, None, h)
        active = fall_tick >= k0
        new = (chunk.max_err2 > thr2) & (fall_tick > K)
        if new.any():
            cols = np.nonzero(new)[0]
            e_cols = xi_c[:, :, cols] - xiref_c
            over = e_cols[:, 0] ** 2 + e_cols[:, 1] ** 2 > thr2
            fall_tick[cols] = k0 + np.argmax(over, axis=0)
            alive = ks[:, None] <= fall_tick[None, cols]
            sub = _chunk_metrics(
                xi_c[:, :, cols],
                xiref_c,
                pd_c[:, :, cols],
                pc_c[:, :, cols],
                pa_c[:, :, cols],
                pref_c,
                alive,
                h,
            )
            chunk.replace_columns(cols, sub)
        max_err2 = np.where(active, np.maximum(max_err2, chunk.max_err2), max_err2)
        pa_peak = np.where(active, np.maximum(pa_peak, chunk.pa_peak), pa_peak)
        pa_int = np.where(active, pa_int + chunk.pa_int, pa_int)
        pd_peak = np.where(active, np.maximum(pd_peak, chunk.pd_peak), pd_peak)
        sat_count += np.where(active, chunk.sat_count, 0)
        first = (chunk.sat_count > 0) & (sat_tick < 0) & active
        if first.any():
            runs = np.nonzero(first)[0]
            j_first = chunk.sat_first[runs]
            sat_tick[runs] = k0 + j_first
            sat_pd[:, runs] = pd_c[j_first, :, runs].T
            sat_edge[runs] = _edge_names((pd_c[j_first, :, runs] - pc_c[j_first, :, runs]), yaw)
        if record:
            series["com"][:, sl] = com_c.transpose(2, 0, 1)
            series["cp"][:, sl] = xi_c.transpose(2, 0, 1)
            series["pd"][:, sl] = pd_c.transpose(2, 0, 1)
            series["pa"][:, sl] = pa_c.transpose(2, 0, 1)
            if force_c is not None:
                series["force"][:, sl] = force_c.transpose(2, 0, 1)
            growth = lt.target_growth[sl][:, :, law_idx]
            xi0: FloatArray = np.broadcast_to(xi0p_c, (m, 2, n))
            if latch_buf is not None:
                xi0 = np.where(lt.measured_axes[law_idx].T[None], latch_buf[:m], xi0)
            series["target"][:, sl] = (pref_c + growth * (xi0 - pref_c)).transpose(2, 0, 1)
        xi_buf[0] = xi_buf[m]

    xi = xi_buf[0].copy()
    if not record:
        cap_com[:] = tick.com_gain**kc * com + com_acc[0]
        com = tick.com_gain**K * com + com_acc[1]
    # Final sample (state after the last tick).
    err_end = xi - xiref_tab[K]
    err2_end = err_end[0] ** 2 + err_end[1] ** 2
    fall_tick[(err2_end > thr2) & (fall_tick > K)] = K
    max_err2 = np.where(fall_tick >= K, np.maximum(max_err2, err2_end), max_err2)
    if tt.capture_tick >= K:
        cap_xi[:] = xi
        cap_com[:] = com
    if not (np.all(np.isfinite(xi)) and np.all(np.isfinite(com))):
        bad = np.nonzero(~np.isfinite(xi).all(axis=0))[0][:10].tolist()
        raise SimulationDiverged(
            f"LIPM state became non-finite in runs {bad}; check the pushes and the law parameters"
        )
    fell = fall_tick <= K
    cap_speed = omega * np.hypot(cap_xi[0] - cap_com[0], cap_xi[1] - cap_com[1])
    captured = ~fell & tt.final_polygon.contains(cap_xi.T) & (cap_speed < params.capture_speed_m_s)

    lipm_series = None
    if record:
        series["cp"][:, K] = xi.T
        series["com"][:, K] = com.T
        for name in ("pd", "pa", "force", "target"):
            series[name][:, K] = series[name][:, K - 1]
        starts = np.array([s.start_time_s for s in tt.plan.segments])
        lipm_series = LipmSeries(
            t_s=tt.t_s,
            com_xy_m=series["com"],
            com_vel_xy_m_s=omega * (series["cp"] - series["com"]),
            cp_xy_m=series["cp"],
            cp_ref_xy_m=tt.cp_ref_xy_m,
            cp_target_xy_m=series["target"],
            zmp_ref_xy_m=tt.zmp_ref_xy_m,
            zmp_desired_xy_m=series["pd"],
            zmp_applied_xy_m=series["pa"],
            push_force_xy_n=series["force"],
            segment_index=tt.segment_index,
            support_polygon_index=tt.polygon_index,
            support_polygons_xy_m=tuple(p.vertices_xy_m for p in tt.polygons),
            step_event_time_s=starts,
            step_event_segment=np.arange(len(starts)),
        )
    return LipmResult(
        plan=tt.plan,
        params=params,
        n_runs=n,
        fell=fell,
        fall_time_s=np.where(fell, fall_tick * h, np.nan),
        captured=captured,
        capture_check_time_s=tt.capture_tick * h,
        capture_cp_xy_m=cap_xi.T.copy(),
        capture_com_speed_m_s=cap_speed,
        final_cp_xy_m=xi.T.copy(),
        final_com_xy_m=com.T.copy(),
        final_com_vel_xy_m_s=omega * (xi - com).T,
        max_cp_error_m=np.sqrt(max_err2),
        zmp_offset_peak_xy_m=pa_peak.T.copy(),
        zmp_offset_integral_xy_m_s=pa_int.T.copy(),
        zmp_desired_offset_peak_xy_m=pd_peak.T.copy(),
        saturated_time_s=(sat_count * h).astype(np.float64),
        saturation_onset_time_s=np.where(sat_tick >= 0, sat_tick * h, np.nan),
        saturation_onset_segment=np.where(
            sat_tick >= 0, tt.segment_index[np.maximum(sat_tick, 0)], -1
        ),
        saturation_onset_zmp_desired_xy_m=sat_pd.T.copy(),
        saturation_onset_edge=sat_edge,
        series=lipm_series,
    )


@dataclass
class _ChunkMetrics:
    """Reductions of one chunk over its ticks, per run (axis-major: (2, n) for per-axis values)."""

    max_err2: FloatArray  # (n,) max |ξ − ξ_ref|²
    pa_peak: FloatArray  # (2, n) max |p_applied − p_ref|
    pa_int: FloatArray  # (2, n) Σ |p_applied − p_ref| h
    pd_peak: FloatArray  # (2, n) max |p_desired − p_ref|
    sat_count: IntArray  # (n,) ticks with the desired ZMP outside the polygon
    sat_first: IntArray  # (n,) first such tick in the chunk (0 if none)

    def replace_columns(self, cols: IntArray, other: _ChunkMetrics) -> None:
        for name in ("max_err2", "pa_peak", "pa_int", "pd_peak", "sat_count", "sat_first"):
            getattr(self, name)[..., cols] = getattr(other, name)


def _chunk_metrics(
    xi_c: FloatArray,
    xiref_c: FloatArray,
    pd_c: FloatArray,
    pc_c: FloatArray,
    pa_c: FloatArray,
    pref_c: FloatArray,
    alive: BoolArray | None,
    h: float,
) -> _ChunkMetrics:
    """Chunk reductions over (m, 2, n) arrays; ``alive`` (m, n) masks samples after a fall."""
    err = xi_c - xiref_c
    err2 = err[:, 0] ** 2 + err[:, 1] ** 2
    dev_a = np.abs(pa_c - pref_c)
    dev_d = np.abs(pd_c - pref_c)
    # The projection returns the desired ZMP bit for bit when it lies inside the polygon.
    sat = (pd_c[:, 0] != pc_c[:, 0]) | (pd_c[:, 1] != pc_c[:, 1])
    if alive is not None:
        err2 *= alive
        dev_a *= alive[:, None, :]
        dev_d *= alive[:, None, :]
        sat &= alive
    return _ChunkMetrics(
        max_err2=err2.max(axis=0),
        pa_peak=dev_a.max(axis=0),
        pa_int=dev_a.sum(axis=0) * h,
        pd_peak=dev_d.max(axis=0),
        sat_count=sat.sum(axis=0),
        sat_first=np.argmax(sat, axis=0),
    )
