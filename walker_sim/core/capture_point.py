"""Capture-point control laws of Tian & Zhao: CPS, CPT (Sec. II.C), eCPS, eCPT (Sec. III).

Every law picks a horizon dT and a CP target ξ_des and commands the ZMP that brings the CP from its
measured value ξ to ξ_des in dT under eq. (7):

    p = (ξ_des − e^{ω dT} ξ) / (1 − e^{ω dT})               eqs. (8), (11)/(14), (17) corrected
      = ξ + (ξ − ξ_des) / (e^{ω dT} − 1),

a feedback on the CP whose gain 1/(e^{ω dT} − 1) falls as dT grows. With E = e^{ω dT}:

* CPS: dT = time left in the step; ξ_des = planned CP at the end of the step.
* CPT: dT = f T_step (f = 0.05); ξ_des = planned CP dT ahead, eq. (7) with this step's ZMP.
* eCPS: dT = time left + (k − 1) T_step; ξ_des = eq. (12)/(16), p + e^{ω k T_step} (ξ_0 − p).
* eCPT: dT = k T_step (k = 3); ξ_des = eq. (18)/(20), p + e^{ω (k T_step + t)} (ξ_0 − p).

where p is the current step's reference ZMP, t the time since the step started and ξ_0 the CP at
the step start, taken from the plan (``xi0="planned"``, the default) or latched from the measurement
(``xi0="measured"``). All four targets are one expression, ξ_des = p + e^{ω τ} (ξ_0 − p) with
τ = t + dT, so with the planned ξ_0 and no disturbance every law commands exactly the reference ZMP.

``form="paper_approx"`` uses the paper's final laws (15) and (19), p = ξ − ξ_e / e^{ω dT}, which
drop the term (ξ_e − ξ)/(E (E − 1)) − ξ/E. They are *not* translation invariant: the dropped term
depends on where the world origin is (PAPER_NOTES). ``open_loop`` commands the reference ZMP.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, TypeVar

import numpy as np
from numpy.typing import NDArray

from walker_sim.core.footsteps import Segment
from walker_sim.errors import InputError

LawKind = Literal["cps", "cpt", "ecps", "ecpt", "open_loop"]
LawForm = Literal["exact", "paper_approx"]
Xi0Source = Literal["planned", "measured"]
ArrayOrFloat = TypeVar("ArrayOrFloat", float, NDArray[np.float64])
XY = tuple[float, float]

LAW_KINDS: tuple[LawKind, ...] = ("cps", "cpt", "ecps", "ecpt", "open_loop")
#: How the paper writes each law (tables, reports, summaries).
LAW_NAMES: dict[str, str] = {"cps": "CPS", "cpt": "CPT", "ecps": "eCPS", "ecpt": "eCPT"}
#: CPT horizon as a fraction of T_step (Sec. IV.B: dT = 0.05 T_step).
CPT_DEFAULT_STEP_FRACTION = 0.05
#: Times this close to a virtual step boundary count as its start [s].
_BOUNDARY_TOL_S = 1e-9
#: Shortest horizon used when a step's time left reaches zero [s] (keeps the gain finite).
MIN_HORIZON_S = 1e-9


@dataclass(frozen=True)
class LawSpec:
    """One axis' CP law.

    ``k``: eCPS/eCPT horizon multiple (eqs. 12, 18; the paper uses 3). ``dt_step_fraction``: dT as a
    fraction of T_step for CPT (default 0.05) and eCPT (default k, which eq. 18 needs for the target
    to lie on the plan). ``form`` and ``xi0``: see the module docstring.
    """

    kind: LawKind
    k: float = 3.0
    dt_step_fraction: float | None = None
    form: LawForm = "exact"
    xi0: Xi0Source = "planned"

    def __post_init__(self) -> None:
        where = f"LawSpec(kind={self.kind!r})"
        if self.kind not in LAW_KINDS:
            raise InputError(f"{where}: unknown law kind, expected one of {', '.join(LAW_KINDS)}")
        if self.form not in ("exact", "paper_approx"):
            raise InputError(f"{where}: form={self.form!r}, expected 'exact' or 'paper_approx'")
        if self.xi0 not in ("planned", "measured"):
            raise InputError(f"{where}: xi0={self.xi0!r}, expected 'planned' or 'measured'")
        if self.kind in ("ecps", "ecpt") and not (math.isfinite(self.k) and self.k > 1.0):
            raise InputError(f"{where}: k={self.k!r}, expected a finite number > 1 (eq. 12)")
        if self.form == "paper_approx" and self.kind not in ("ecps", "ecpt"):
            raise InputError(
                f"{where}: form='paper_approx' exists only for ecps (eq. 15) and ecpt (eq. 19)"
            )
        f = self.dt_step_fraction
        if f is not None:
            if self.kind not in ("cpt", "ecpt"):
                raise InputError(
                    f"{where}: dt_step_fraction applies to cpt and ecpt only (cps and ecps take "
                    "dT from the time left in the step)"
                )
            if not (math.isfinite(f) and f > 0.0):
                raise InputError(f"{where}: dt_step_fraction={f!r}, expected a finite number > 0")
            if self.kind == "ecpt" and abs(f - self.k) > 1e-12:
                raise InputError(
                    f"{where}: dt_step_fraction={f!r} must equal k={self.k!r}: the eq. (18) target "
                    "k T_step ahead is only on the plan when dT_t = k T_step"
                )

    @property
    def label(self) -> str:
        """Short human-readable name, e.g. ``ecps(k=3)``."""
        extra = []
        if self.kind in ("ecps", "ecpt"):
            extra.append(f"k={self.k:g}")
        if self.kind == "cpt":
            extra.append(f"dT={self.step_fraction:g}T")
        if self.form != "exact":
            extra.append(self.form)
        if self.xi0 != "planned":
            extra.append(f"xi0={self.xi0}")
        return self.kind + (f"({', '.join(extra)})" if extra else "")

    @property
    def step_fraction(self) -> float:
        """Constant part of dT in units of T_step (b in dT = a · time_left + b · T_step)."""
        if self.kind == "cpt":
            return (
                CPT_DEFAULT_STEP_FRACTION
                if self.dt_step_fraction is None
                else self.dt_step_fraction
            )
        if self.kind == "ecpt":
            return self.k
        if self.kind == "ecps":
            return self.k - 1.0
        return 0.0

    @property
    def follows_step_end(self) -> bool:
        """Whether dT contains the time left in the step (CPS, eCPS)."""
        return self.kind in ("cps", "ecps")


def law_horizon_s(law: LawSpec, time_left_s: ArrayOrFloat, step_period_s: float) -> ArrayOrFloat:
    """dT of the law (table in the module docstring), at least ``MIN_HORIZON_S``."""
    dt = law.step_fraction * step_period_s + (
        time_left_s if law.follows_step_end else 0.0 * time_left_s
    )
    return np.maximum(dt, MIN_HORIZON_S) if isinstance(dt, np.ndarray) else max(dt, MIN_HORIZON_S)


def law_affine_gains(law: LawSpec, exp_omega_dt: ArrayOrFloat) -> tuple[ArrayOrFloat, ArrayOrFloat]:
    """(a_ξ, a_target) with p = a_ξ ξ + a_target ξ_des (+ p_ref for open loop).

    Exact, eqs. (8), (14), (17): a_ξ = E/(E − 1), a_target = −1/(E − 1),
    i.e. p = ξ + (ξ − ξ_des)/(E − 1).
    Paper approximation, eqs. (15), (19): a_ξ = 1, a_target = −1/E. Open loop: both zero.
    """
    e = exp_omega_dt
    if law.kind == "open_loop":
        return 0.0 * e, 0.0 * e
    if law.form == "paper_approx":
        return 1.0 + 0.0 * e, -1.0 / e
    return e / (e - 1.0), -1.0 / (e - 1.0)


def law_step_time_s(segment: Segment, time_in_segment_s: float) -> tuple[float, float]:
    """(time since the law's step started, time left in it) [s].

    Equal to (t, duration − t) except in the final stand, cut into virtual steps of T_step.
    """
    if segment.virtual_steps:
        t = math.fmod(time_in_segment_s, segment.law_period_s)
        if segment.law_period_s - t < _BOUNDARY_TOL_S:  # float time just before a virtual step
            t = 0.0
        return t, segment.law_period_s - t
    return time_in_segment_s, segment.law_period_s - time_in_segment_s


@dataclass(frozen=True)
class LawOutput:
    """Result of :func:`desired_zmp`: desired ZMP before projection, CP target, horizons."""

    zmp_desired_xy_m: XY
    cp_target_xy_m: XY
    horizon_xy_s: XY


def desired_zmp(
    segment: Segment,
    time_in_segment_s: float,
    cp_measured_xy_m: XY,
    law_x: LawSpec,
    law_y: LawSpec,
    omega_per_s: float,
    step_period_s: float,
    cp_step_start_measured_xy_m: XY | None = None,
) -> LawOutput:
    """Desired ZMP of the laws at one instant, pure floats (one call per control tick).

    ``cp_step_start_measured_xy_m`` is the measured CP latched when the law's current step began
    (when ``law_step_time_s(...)[0]`` returned to zero); only laws with ``xi0="measured"`` use it.
    Project the result onto ``segment.support_at(time_in_segment_s).polygon``.
    """
    t_in, t_left = law_step_time_s(segment, time_in_segment_s)
    out_p: list[float] = []
    out_t: list[float] = []
    out_h: list[float] = []
    for axis, law in enumerate((law_x, law_y)):
        p_ref = segment.zmp_ref_xy_m[axis]
        if law.xi0 == "measured":
            if cp_step_start_measured_xy_m is None:
                raise InputError(f"{law.label} needs cp_step_start_measured_xy_m (xi0='measured')")
            xi0 = cp_step_start_measured_xy_m[axis]
        else:
            xi0 = segment.cp_start_xy_m[axis]
        dt = law_horizon_s(law, t_left, step_period_s)
        target = p_ref + math.exp(omega_per_s * (t_in + dt)) * (xi0 - p_ref)
        a_xi, a_t = law_affine_gains(law, math.exp(omega_per_s * dt))
        p = p_ref if law.kind == "open_loop" else a_xi * cp_measured_xy_m[axis] + a_t * target
        out_p.append(p)
        out_t.append(target)
        out_h.append(dt)
    return LawOutput((out_p[0], out_p[1]), (out_t[0], out_t[1]), (out_h[0], out_h[1]))
