"""The LIPM experiment of Sec. IV.A of Tian & Zhao, rerun and extended (issue 2).

Parts: (a) the largest +x / +y push each controller survives, by a vectorised multi-section search;
(b) the paper's 180 N and 200 N +x cases for CPS and eCPS; (c) the controllable region over step 3;
(d) Table I from eq. (12); (e) the ZMP effort for a push every controller survives; plus the
ξ_0 = planned vs measured study and the translation check of the exact and approximate laws.
Nothing here is tuned to agree with the paper: every number comes from the simulator.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from walker_sim.core.capture_point import LawSpec, law_affine_gains
from walker_sim.core.controllable_region import (
    controllable_area_ratio,
    controllable_area_ratio_numeric,
    law_horizon_at_phase_s,
)
from walker_sim.core.footsteps import FootstepPlan, GaitParams, plan_footsteps
from walker_sim.core.table1 import LIPM_TABLE1, ROBOT_TABLE1, table1
from walker_sim.lipm.simulator import LipmParams, LipmPush, LipmResult, push_start_time_s, simulate

Axis = Literal["x", "y"]
CONTROLLERS: tuple[str, ...] = ("cps", "cpt", "ecps", "ecpt")
_AXIS_VECTOR: dict[str, tuple[float, float]] = {"x": (1.0, 0.0), "y": (0.0, 1.0)}


@dataclass(frozen=True)
class PaperConfig:
    """Experiment settings; defaults are the issue's (the paper's Sec. IV.A where it says)."""

    gait: GaitParams = field(default_factory=GaitParams)
    lipm: LipmParams = field(default_factory=LipmParams)
    controllers: tuple[str, ...] = CONTROLLERS
    #: Push: constant force on the CoM for this long, in single support of this step [s], [-].
    push_duration_s: float = 0.2
    push_step: int = 3
    onset_phases: tuple[float, ...] = (0.1, 0.2, 0.3, 0.5, 0.7)
    axes: tuple[Axis, ...] = ("x", "y")
    #: Threshold search: bracket [0, search_max_n], resolved to resolution_n with grids of
    #: search_points forces per case and round.
    search_max_n: float = 512.0
    resolution_n: float = 0.25
    search_points: int = 65
    #: The paper's cases (Sec. IV.A): +x pushes at this onset phase.
    paper_forces_n: tuple[float, ...] = (180.0, 200.0)
    #: The paper's "small disturbance" (Fig. 10) has no number; this one is below every threshold.
    small_force_n: float = 30.0
    paper_controllers: tuple[str, ...] = ("cps", "ecps")
    paper_onset_phase: float = 0.2
    #: CP error below which a run counts as back on the plan at a step end [m].
    recovered_cp_error_m: float = 0.01
    #: Controllable region sampled at these phases of a step.
    region_phases: tuple[float, ...] = tuple(round(0.05 * i, 2) for i in range(21))
    #: ZMP effort push: this fraction of the smallest threshold over the controllers.
    effort_force_fraction: float = 0.8
    #: Translation check: the whole walk moved by this much [m].
    translation_m: tuple[float, float] = (10.0, 0.0)


@dataclass(frozen=True)
class _Case:
    law: LawSpec
    axis: Axis
    onset_phase: float


def _law(kind: str, **kw: Any) -> LawSpec:
    return LawSpec(kind, **kw)  # type: ignore[arg-type]


def _run_cases(
    cfg: PaperConfig,
    plan: FootstepPlan,
    cases: Sequence[_Case],
    forces_n: NDArray[np.float64],
    record: bool = False,
) -> LipmResult:
    """One batch: case i with force forces_n[i] (magnitudes along the case's axis)."""
    laws = [c.law for c in cases]
    direction = np.array([_AXIS_VECTOR[c.axis] for c in cases])
    starts = push_start_time_s(plan, cfg.push_step, np.array([c.onset_phase for c in cases]))
    push = LipmPush(direction * forces_n[:, None], cfg.push_duration_s, starts)
    return simulate(cfg.gait, cfg.lipm, laws, laws, [push], record=record)


def max_survivable_force(
    cfg: PaperConfig, plan: FootstepPlan, cases: Sequence[_Case]
) -> list[dict[str, Any]]:
    """Largest force each case survives (captured), by multi-section over all cases at once.

    Each round runs ``search_points`` forces per case spanning the current bracket [lo, hi] (lo
    survived, hi did not) in one batch and keeps the first failure; rounds repeat until the bracket
    is at most ``resolution_n`` wide. ``monotone`` is False if a larger grid force survived after a
    smaller one failed (the answer is then the first failure's lower neighbour).
    """
    nc = len(cases)
    lo = np.zeros(nc)
    hi = np.full(nc, cfg.search_max_n)
    monotone = np.ones(nc, dtype=bool)
    unbounded = np.zeros(nc, dtype=bool)
    zero_fails = np.zeros(nc, dtype=bool)
    first_round = True
    while first_round or np.any(hi - lo > cfg.resolution_n + 1e-9):
        open_ = (hi - lo > cfg.resolution_n + 1e-9) | first_round
        idx = np.nonzero(open_)[0]
        span = hi[idx] - lo[idx]
        if first_round:
            points = cfg.search_points
        else:
            points = int(min(cfg.search_points, math.ceil(span.max() / cfg.resolution_n) + 1))
        grid = lo[idx, None] + span[:, None] * np.linspace(0.0, 1.0, points)[None, :]
        flat_cases = [cases[i] for i in idx.tolist() for _ in range(points)]
        res = _run_cases(cfg, plan, flat_cases, grid.ravel())
        ok = res.captured.reshape(len(idx), points)
        for row, i in enumerate(idx.tolist()):
            fails = np.nonzero(~ok[row])[0]
            if fails.size == 0:
                lo[i] = hi[i] = grid[row, -1]
                unbounded[i] = True
                continue
            f = int(fails[0])
            if f == 0:
                zero_fails[i] = first_round
                lo[i] = hi[i] = grid[row, 0]
                continue
            if ok[row, f:].any():
                monotone[i] = False
            lo[i], hi[i] = grid[row, f - 1], grid[row, f]
        first_round = False
    out = []
    for i, c in enumerate(cases):
        out.append(
            {
                "controller": c.law.kind,
                "law": c.law.label,
                "xi0": c.law.xi0,
                "form": c.law.form,
                "axis": c.axis,
                "onset_phase": c.onset_phase,
                "max_force_n": None if zero_fails[i] else float(lo[i]),
                "first_failing_force_n": None if unbounded[i] or zero_fails[i] else float(hi[i]),
                "at_search_limit": bool(unbounded[i]),
                "resolution_n": cfg.resolution_n,
                "monotone": bool(monotone[i]),
            }
        )
    return out


def _cp_error_at(res: LipmResult, run: int, t_s: float) -> float:
    s = res.series
    assert s is not None  # recorded by the caller
    k = int(round(t_s / res.params.control_period_s))
    return float(np.hypot(*(s.cp_xy_m[run, k] - s.cp_ref_xy_m[k])))


def paper_cases(cfg: PaperConfig, plan: FootstepPlan) -> tuple[list[dict[str, Any]], LipmResult]:
    """The paper's +x pushes (180 N, 200 N) on CPS and eCPS, with the series for the plots."""
    forces_n = (cfg.small_force_n, *cfg.paper_forces_n)
    runs = [(c, f) for f in forces_n for c in cfg.paper_controllers]
    laws = [_law(c) for c, _ in runs]
    forces = np.array([[f, 0.0] for _, f in runs])
    t0 = float(push_start_time_s(plan, cfg.push_step, cfg.paper_onset_phase))
    res = simulate(
        cfg.gait, cfg.lipm, laws, laws, [LipmPush(forces, cfg.push_duration_s, t0)], record=True
    )
    return [_case_summary(cfg, plan, res, i, c, f) for i, (c, f) in enumerate(runs)], res


def _case_summary(
    cfg: PaperConfig, plan: FootstepPlan, res: LipmResult, i: int, controller: str, force: float
) -> dict[str, Any]:
    segs = plan.segments
    seg_of_fall = None
    if res.fell[i]:
        seg_of_fall = plan.segment_index_at(float(res.fall_time_s[i]))
    onset_seg = int(res.saturation_onset_segment[i])
    onset_t = float(res.saturation_onset_time_s[i])
    step_ends = {}
    recovered = None
    for step in range(cfg.push_step, cfg.gait.steps + 1):
        t_end = segs[step].end_time_s
        fall_t = float(res.fall_time_s[i]) if res.fell[i] else math.inf
        err = _cp_error_at(res, i, t_end) if t_end <= fall_t else None
        step_ends[f"cp_error_end_step{step}_m"] = err
        if recovered is None and err is not None and err < cfg.recovered_cp_error_m:
            recovered = step
    return {
        "controller": controller,
        "force_n": force,
        "axis": "x",
        "onset_phase": cfg.paper_onset_phase,
        "captured": bool(res.captured[i]),
        "fell": bool(res.fell[i]),
        "fall_time_s": None if not res.fell[i] else float(res.fall_time_s[i]),
        "fall_step": None if seg_of_fall is None else _segment_name(plan, seg_of_fall),
        "saturated": bool(res.saturated_time_s[i] > 0.0),
        "saturated_time_s": float(res.saturated_time_s[i]),
        "saturation_onset_time_s": None if math.isnan(onset_t) else onset_t,
        "saturation_onset_step": None if onset_seg < 0 else _segment_name(plan, onset_seg),
        "saturation_onset_phase": None
        if onset_seg < 0
        else (onset_t - segs[onset_seg].start_time_s) / segs[onset_seg].duration_s,
        "saturation_onset_edge": str(res.saturation_onset_edge[i]) or None,
        "saturation_onset_zmp_desired_xy_m": None
        if onset_seg < 0
        else [float(v) for v in res.saturation_onset_zmp_desired_xy_m[i]],
        "peak_desired_zmp_offset_x_m": float(res.zmp_desired_offset_peak_xy_m[i, 0]),
        "peak_applied_zmp_offset_x_m": float(res.zmp_offset_peak_xy_m[i, 0]),
        "max_cp_error_m": float(res.max_cp_error_m[i]),
        **step_ends,
        "recovered_at_end_of_step": recovered,
    }


def _segment_name(plan: FootstepPlan, seg_index: int) -> str:
    seg = plan.segments[seg_index]
    return f"step {seg.index}" if seg.kind == "step" else seg.kind.replace("_", " ")


def controllable_region_rows(cfg: PaperConfig, plan: FootstepPlan) -> list[dict[str, Any]]:
    """Area ratio of the controllable region over the phase of the push step, closed form and "
    "grid."""
    seg = plan.step_segment(cfg.push_step)
    foot = seg.support_phases[-1].polygon
    omega, t_step = plan.omega_per_s, cfg.gait.step_period_s
    laws = [_law(c) for c in cfg.controllers] + [_law("ecps", form="paper_approx")]
    rows = []
    for law in laws:
        for ph in cfg.region_phases:
            dt = law_horizon_at_phase_s(law, ph, t_step)
            e = math.exp(omega * dt)
            tau = ph * t_step + dt
            target = tuple(
                p + math.exp(omega * tau) * (x0 - p)
                for p, x0 in zip(seg.zmp_ref_xy_m, seg.cp_start_xy_m, strict=True)
            )
            numeric = (
                0.0
                if e == 1.0
                else controllable_area_ratio_numeric(law, foot, (target[0], target[1]), e, 300)
            )
            rows.append(
                {
                    "controller": law.kind,
                    "law": law.label,
                    "form": law.form,
                    "phase": ph,
                    "dt_s": dt,
                    "feedback_gain": float(law_affine_gains(law, e)[0]) if e > 1.0 else math.inf,
                    "area_ratio": controllable_area_ratio(law, ph, t_step, omega),
                    "area_ratio_numeric": numeric,
                }
            )
    return rows


def zmp_effort(
    cfg: PaperConfig, plan: FootstepPlan, thresholds: list[dict[str, Any]]
) -> tuple[list[dict[str, Any]], dict[str, LipmResult]]:
    """Peak and integral of |p − p_ref| for a push every controller survives, per axis."""
    rows = []
    recorded: dict[str, LipmResult] = {}
    for axis in cfg.axes:
        limits = [
            t["max_force_n"]
            for t in thresholds
            if t["axis"] == axis
            and t["onset_phase"] == cfg.paper_onset_phase
            and t["max_force_n"] is not None
        ]
        if not limits:
            continue
        force = math.floor(cfg.effort_force_fraction * min(limits))
        cases = [_Case(_law(c), axis, cfg.paper_onset_phase) for c in cfg.controllers]
        res = _run_cases(cfg, plan, cases, np.full(len(cases), float(force)), record=True)
        recorded[axis] = res
        for i, c in enumerate(cfg.controllers):
            rows.append(
                {
                    "controller": c,
                    "axis": axis,
                    "force_n": float(force),
                    "onset_phase": cfg.paper_onset_phase,
                    "captured": bool(res.captured[i]),
                    "peak_zmp_offset_x_m": float(res.zmp_offset_peak_xy_m[i, 0]),
                    "peak_zmp_offset_y_m": float(res.zmp_offset_peak_xy_m[i, 1]),
                    "zmp_offset_integral_x_m_s": float(res.zmp_offset_integral_xy_m_s[i, 0]),
                    "zmp_offset_integral_y_m_s": float(res.zmp_offset_integral_xy_m_s[i, 1]),
                    "peak_desired_zmp_offset_x_m": float(res.zmp_desired_offset_peak_xy_m[i, 0]),
                    "peak_desired_zmp_offset_y_m": float(res.zmp_desired_offset_peak_xy_m[i, 1]),
                    "saturated_time_s": float(res.saturated_time_s[i]),
                    "max_cp_error_m": float(res.max_cp_error_m[i]),
                    "final_cp_offset_from_rest_m": float(
                        np.hypot(*(res.final_cp_xy_m[i] - np.array(plan.final_rest_xy_m)))
                    ),
                }
            )
    return rows, recorded


def zmp_only_force_bound_n(
    mass_kg: float, omega_per_s: float, zmp_margin_m: float, duration_s: float
) -> float:
    """Largest constant push of ``duration_s`` any ZMP-only controller can reject (fixed footholds).

    The CP error e obeys ė = ω (e − Δp) + F/(m ω) with the ZMP offset Δp ≤ d (the foot's margin
    ahead of the reference ZMP). After the push the error can only shrink if e < d, and the
    smallest e at the end of the push comes from Δp = d from the first instant:
    e(Δ) = (F/(m ω²) − d)(e^{ωΔ} − 1). Requiring e(Δ) ≤ d gives
    F ≤ m ω² d e^{ωΔ} / (e^{ωΔ} − 1).
    """
    g = math.exp(omega_per_s * duration_s)
    return mass_kg * omega_per_s**2 * zmp_margin_m * g / (g - 1.0)


def translation_check(cfg: PaperConfig, force_n: float) -> list[dict[str, Any]]:
    """Exact vs paper_approx eCPS/eCPT with the walk moved by ``translation_m``."""
    moved = GaitParams(**{**asdict(cfg.gait), "origin_xy_m": cfg.translation_m})
    shift = np.array(cfg.translation_m)
    rows = []
    for kind in ("ecps", "ecpt"):
        for form in ("exact", "paper_approx"):
            law = _law(kind, form=form)
            out = []
            for gait in (cfg.gait, moved):
                plan = plan_footsteps(gait, cfg.lipm.omega_per_s)
                t0 = float(push_start_time_s(plan, cfg.push_step, cfg.paper_onset_phase))
                push = LipmPush((force_n, 0.0), cfg.push_duration_s, t0)
                out.append(simulate(gait, cfg.lipm, law, law, [push], record=True))
            a, b = out
            assert a.series is not None and b.series is not None
            # Compare up to the first fall: after it both runs diverge exponentially.
            falls = [r.fall_time_s[0] for r in (a, b) if r.fell[0]]
            k_end = (
                len(a.series.t_s)
                if not falls
                else int(round(min(falls) / cfg.lipm.control_period_s))
            )
            win = slice(0, k_end)
            diff_zmp = np.abs(
                b.series.zmp_desired_xy_m[0, win] - shift - a.series.zmp_desired_xy_m[0, win]
            )
            diff_cp = np.abs(b.series.cp_xy_m[0, win] - shift - a.series.cp_xy_m[0, win])
            rows.append(
                {
                    "law": law.label,
                    "form": form,
                    "force_n": force_n,
                    "translation_m": list(cfg.translation_m),
                    "compared_until_s": k_end * cfg.lipm.control_period_s,
                    "max_desired_zmp_difference_m": float(diff_zmp.max()),
                    "max_cp_difference_m": float(diff_cp.max()),
                    "captured_at_origin": bool(a.captured[0]),
                    "captured_moved": bool(b.captured[0]),
                }
            )
    return rows


def xi0_study(cfg: PaperConfig, plan: FootstepPlan) -> list[dict[str, Any]]:
    """Nominal tracking with ξ_0 measured (no push): the plan is still followed exactly."""
    rows = []
    for kind in ("ecps", "ecpt"):
        for xi0 in ("planned", "measured"):
            law = _law(kind, xi0=xi0)
            res = simulate(cfg.gait, cfg.lipm, law, law)
            rows.append(
                {
                    "law": law.label,
                    "xi0": xi0,
                    "nominal_max_cp_error_m": float(res.max_cp_error_m[0]),
                    "nominal_captured": bool(res.captured[0]),
                }
            )
    return rows


def run_paper_experiment(cfg: PaperConfig | None = None) -> tuple[dict[str, Any], dict[str, Any]]:
    """Everything the report needs: (JSON-ready results, series for the plots)."""
    cfg = PaperConfig() if cfg is None else cfg
    timing: dict[str, float] = {}
    t_all = time.perf_counter()
    plan = plan_footsteps(cfg.gait, cfg.lipm.omega_per_s)

    t = time.perf_counter()
    main_cases = [
        _Case(_law(c), axis, ph)
        for c in cfg.controllers
        for axis in cfg.axes
        for ph in cfg.onset_phases
    ]
    variant_cases = [
        _Case(_law(c, **kw), axis, cfg.paper_onset_phase)
        for c in ("ecps", "ecpt")
        for kw in ({"xi0": "measured"}, {"form": "paper_approx"})
        for axis in cfg.axes
    ]
    found = max_survivable_force(cfg, plan, main_cases + variant_cases)
    thresholds = found[: len(main_cases)]
    variants = found[len(main_cases) :]
    timing["thresholds_s"] = time.perf_counter() - t

    t = time.perf_counter()
    cases, case_res = paper_cases(cfg, plan)
    timing["paper_cases_s"] = time.perf_counter() - t

    t = time.perf_counter()
    region = controllable_region_rows(cfg, plan)
    timing["controllable_region_s"] = time.perf_counter() - t

    rows1 = [asdict(r) for p in (ROBOT_TABLE1, LIPM_TABLE1) for r in table1(p)]

    t = time.perf_counter()
    effort, effort_res = zmp_effort(cfg, plan, thresholds)
    effort_force = min((r["force_n"] for r in effort if r["axis"] == "x"), default=50.0)
    translation = translation_check(cfg, effort_force)
    xi0 = xi0_study(cfg, plan)
    timing["effort_translation_xi0_s"] = time.perf_counter() - t
    timing["total_s"] = time.perf_counter() - t_all

    bounds = [
        {
            "axis": axis,
            "zmp_margin_m": margin,
            "push_duration_s": cfg.push_duration_s,
            "bound_n": zmp_only_force_bound_n(
                cfg.lipm.mass_kg, plan.omega_per_s, margin, cfg.push_duration_s
            ),
        }
        for axis, margin in (
            ("x", 0.5 * cfg.gait.foot_length_m),
            ("y", 0.5 * cfg.gait.foot_width_m),
        )
    ]
    results: dict[str, Any] = {
        "config": _config_json(cfg, plan),
        "force_bound": bounds,
        "thresholds": thresholds,
        "threshold_variants": variants,
        "paper_cases": cases,
        "controllable_region": region,
        "table1": rows1,
        "zmp_effort": effort,
        "translation": translation,
        "xi0_nominal": xi0,
        "timing_s": timing,
    }
    results["claims"] = evaluate_claims(results)
    series = {"plan": plan, "paper_cases": case_res, "case_list": cases, "effort": effort_res}
    return results, series


def _config_json(cfg: PaperConfig, plan: FootstepPlan) -> dict[str, Any]:
    return {
        "gait": asdict(cfg.gait),
        "lipm": asdict(cfg.lipm),
        "omega_per_s": plan.omega_per_s,
        "controllers": list(cfg.controllers),
        "push_step": cfg.push_step,
        "push_duration_s": cfg.push_duration_s,
        "push_step_start_s": plan.step_segment(cfg.push_step).start_time_s,
        "onset_phases": list(cfg.onset_phases),
        "search_max_n": cfg.search_max_n,
        "small_force_n": cfg.small_force_n,
        "paper_forces_n": list(cfg.paper_forces_n),
        "resolution_n": cfg.resolution_n,
        "laws": {
            "cps": "dT = time left in the step; target = planned end-of-step CP",
            "cpt": "dT = 0.05 T_step; target = planned CP dT ahead",
            "ecps": "k = 3; dT = time left + 2 T_step; target eq. (12), xi0 planned",
            "ecpt": "dT = 3 T_step; target eq. (18), xi0 planned",
            "form": "exact laws (8), (14), (17) (eq. 17 corrected)",
        },
        "fall": f"|xi - xi_ref| > {cfg.lipm.fall_cp_error_m} m at any sample",
        "captured": (
            f"no fall, and {cfg.lipm.capture_time_s} s after the last touchdown the CP is inside "
            f"the final support polygon and the CoM speed < {cfg.lipm.capture_speed_m_s} m/s"
        ),
    }


def _find(rows: list[dict[str, Any]], **match: Any) -> dict[str, Any]:
    for r in rows:
        if all(r.get(k) == v for k, v in match.items()):
            return r
    raise KeyError(match)


def evaluate_claims(results: dict[str, Any]) -> list[dict[str, Any]]:
    """The paper's claims against the numbers, each with a verdict and its evidence."""
    claims: list[dict[str, Any]] = []
    cases = results["paper_cases"]
    thr = results["thresholds"]
    half_foot = 0.5 * results["config"]["gait"]["foot_length_m"]

    def case(c: str, f: float) -> dict[str, Any] | None:
        try:
            return _find(cases, controller=c, force_n=f)
        except KeyError:
            return None

    small = results["config"]["small_force_n"]
    cps_s, ecps_s = case("cps", small), case("ecps", small)
    if cps_s is not None and ecps_s is not None:
        both = all(
            c["captured"] and c["recovered_at_end_of_step"] == results["config"]["push_step"]
            for c in (cps_s, ecps_s)
        )
        claims.append(
            {
                "claim": f"Small push ({small:g} N here): CPS and eCPS both recover, the CP "
                "reaching its target at the end of step 3",
                "reproduced": bool(both),
                "evidence": f"CPS: {_outcome(cps_s)}; eCPS: {_outcome(ecps_s)} (CP error at the "
                f"end of step 3: CPS {_f3(cps_s['cp_error_end_step3_m'])} m, eCPS "
                f"{_f3(ecps_s['cp_error_end_step3_m'])} m)",
            }
        )
    cps180, ecps180, cps200, ecps200 = (
        case("cps", 180.0),
        case("ecps", 180.0),
        case("cps", 200.0),
        case("ecps", 200.0),
    )
    if cps180 is not None:
        front = cps180["saturated"] and cps180["saturation_onset_edge"] == "front"
        claims.append(
            {
                "claim": "At 180 N, CPS saturates the ZMP on the front edge of the foot",
                "reproduced": bool(front),
                "evidence": f"saturated {cps180['saturated_time_s']:.3f} s, first on the "
                f"{cps180['saturation_onset_edge']} edge in {cps180['saturation_onset_step']}",
            }
        )
        late = cps180["captured"] and cps180["recovered_at_end_of_step"] == 4
        claims.append(
            {
                "claim": "At 180 N, CPS misses the end-of-step-3 target and recovers at step 4",
                "reproduced": bool(late),
                "evidence": _outcome(cps180),
            }
        )
    if ecps180 is not None:
        claims.append(
            {
                "claim": "At 180 N, eCPS keeps the desired ZMP inside the foot",
                "reproduced": not ecps180["saturated"],
                "evidence": (
                    f"peak desired ZMP offset {ecps180['peak_desired_zmp_offset_x_m']:.3f} m "
                    f"(foot half-length {half_foot:.3f} m), saturated "
                    f"{ecps180['saturated_time_s']:.3f} s; " + _outcome(ecps180)
                ),
            }
        )
    if cps200 is not None:
        claims.append(
            {
                "claim": "At 200 N, CPS diverges in step 4",
                "reproduced": bool(cps200["fell"] and cps200["fall_step"] == "step 4"),
                "evidence": _outcome(cps200),
            }
        )
    if ecps200 is not None:
        claims.append(
            {
                "claim": "At 200 N, eCPS recovers (CP on target at the end of step 4)",
                "reproduced": bool(ecps200["captured"]),
                "evidence": _outcome(ecps200),
            }
        )
    better = []
    for axis in ("x", "y"):
        for row in thr:
            if row["controller"] != "ecps" or row["axis"] != axis:
                continue
            cps = _find(thr, controller="cps", axis=axis, onset_phase=row["onset_phase"])
            better.append((axis, row["onset_phase"], cps["max_force_n"], row["max_force_n"]))
    wins = sum(1 for *_, a, b in better if a is not None and b is not None and b > a)
    claims.append(
        {
            "claim": "eCPS rejects larger pushes than CPS",
            "reproduced": wins == len(better) and bool(better),
            "evidence": f"eCPS survives more than CPS in {wins} of {len(better)} (axis, phase) "
            "cases: " + ", ".join(f"{a}@{p:g}: CPS {c} N vs eCPS {e} N" for a, p, c, e in better),
        }
    )
    effort = results["zmp_effort"]
    pairs = []
    for axis in ("x", "y"):
        try:
            a = _find(effort, controller="cps", axis=axis)
            b = _find(effort, controller="ecps", axis=axis)
        except KeyError:
            continue
        pairs.append((axis, a, b))
    if pairs:
        smaller_peak = all(
            b[f"peak_zmp_offset_{ax}_m"] < a[f"peak_zmp_offset_{ax}_m"] for ax, a, b in pairs
        )
        claims.append(
            {
                "claim": "For the same push eCP control adjusts the ZMP less than CP control "
                "(peak offset)",
                "reproduced": bool(smaller_peak),
                "evidence": "; ".join(
                    f"+{ax} {a['force_n']:g} N: peak {b[f'peak_zmp_offset_{ax}_m']:.4f} m (eCPS) "
                    f"vs {a[f'peak_zmp_offset_{ax}_m']:.4f} m (CPS), integral "
                    f"{b[f'zmp_offset_integral_{ax}_m_s']:.3f} vs "
                    f"{a[f'zmp_offset_integral_{ax}_m_s']:.3f} m s"
                    for ax, a, b in pairs
                )
                + ". The time integral is larger for eCPS: its offset is held for the rest of "
                "the walk",
            }
        )
    region = results["controllable_region"]
    cps_end = _find(region, law="cps", phase=1.0)["area_ratio"]
    cps_start = _find(region, law="cps", phase=0.0)["area_ratio"]
    ecps_min = min(r["area_ratio"] for r in region if r["law"] == "ecps(k=3)")
    ecpt_min = min(r["area_ratio"] for r in region if r["law"] == "ecpt(k=3)")
    cpt_val = _find(region, law="cpt(dT=0.05T)", phase=0.5)["area_ratio"]
    claims.append(
        {
            "claim": "The controllable region of CP control shrinks to zero over a step",
            "reproduced": cps_end == 0.0,
            "evidence": f"CPS: {cps_start:.3f} of the footprint at the step start, {cps_end:.3f} "
            f"at its end; CPT: constant {cpt_val:.4f} (it does not shrink, it is small all along)",
        }
    )
    claims.append(
        {
            "claim": "The controllable region of eCP control stays at the footprint",
            "reproduced": min(ecps_min, ecpt_min) > 0.99,
            "evidence": f"exact laws: eCPS >= {ecps_min:.4f}, eCPT >= {ecpt_min:.4f} of the "
            "footprint (exactly 1 only for the approximate eq. 15/19). A large region does not "
            "mean a large push is survivable: the ZMP offset needed is ~E/(E-1) times the CP "
            "error, at least the CP error itself, and the foot reaches only half its length "
            "ahead of the reference ZMP",
        }
    )
    t1 = [r for r in results["table1"]]
    claims.append(
        {
            "claim": "Table I (xi_es = 9.8 / 353.8 / 1313.4 m for k = 2, 3, 4)",
            "reproduced": False,
            "evidence": "; ".join(
                f"{r['params']} k={r['k']}: {r['xi_es_m']:.4g} m (ratio {r['ratio']:.4g})"
                for r in t1
            ),
        }
    )
    return claims


def _f3(v: float | None) -> str:
    return "—" if v is None else f"{v:.3f}"


def _outcome(c: dict[str, Any]) -> str:
    if c["captured"]:
        rec = c["recovered_at_end_of_step"]
        if rec is None:
            return "captured, but the CP never came back within 1 cm of the plan at a step end"
        return f"captured; CP back within 1 cm of the plan at the end of step {rec}"
    if c["fell"]:
        return f"fell at {c['fall_time_s']:.3f} s ({c['fall_step']})"
    return "not captured (no fall)"
