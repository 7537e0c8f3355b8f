"""End-of-walk extra steps: come to rest when the CP leaves the final support.

Part of the online step adjustment (off unless ``max_extra_steps`` > 0). Once the last planned step
has landed, the ZMP can only be held inside the two feet; a CP outside them (a push in the final
stand, or a last step that the reach limits cut short) runs away as e^{ωt} whatever the law does.
The robot must step again: a capture step towards the CP, then a step that brings the other foot
beside it (Pratt et al. 2006, "Capture Point: a step toward humanoid push recovery").

* Trigger: the measured CP more than ``extra_step_trigger_m`` outside the controller's final
  support polygon (its ZMP margin included) for ``extra_step_confirm_s`` without a break, and
  ``extra_step_growth_m`` farther out than when it left (running away); not while the weight is
  still moving onto both feet (the first ``gait.double_support_s`` of the final stand), nor while
  a foot carries less than ``contact_force_n``. (Each condition removed false alarms measured on
  the Walker: a CP 2-5 cm outside the polygon right after the last touchdown, or rocking on a
  heel, is often held by the part of the sole beyond the ZMP margin, and a capture step taken
  then made such walks fall.)
* Which foot steps: the one farther from the CP; the nearer foot is the stance foot (only the foot
  on the far side of the fall can be unloaded; the legs never cross).
* Where: where the CP will be at touchdown. The weight first moves onto the stance foot for
  ``extra_step_transfer_s`` with the ZMP at the point of the two feet that best carries the CP
  onto the stance sole; then, for the ``extra_step_swing_s`` swing, the ZMP stays at the stance
  sole's closest point. With eq. (7) piece by piece, ξ(t + τ) = p + e^{ωτ}(ξ − p), that gives the
  landing point, clamped to the reach limits of any adjusted step.
* The plan: a new short walk that starts now from the measured CP and the current CoM reference
  (no jump in the CoM task): an initial stand of ``extra_step_transfer_s`` whose constant ZMP
  carries the CP onto the capture step, the capture step (single support only), the closing step
  (the gait's period and double support), and the gait's final stand. The laws and the step
  adjustment (landing and timing) work on it as on any walk.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from numpy.typing import NDArray

from walker_sim.core.footsteps import Foothold, FootstepPlan, plan_from_footholds
from walker_sim.core.lipm import cp_after
from walker_sim.core.zmp import SupportPolygon

XY = tuple[float, float]


def beside_xy_m(foothold: Foothold, side: str, width_m: float) -> XY:
    """Where a foot of ``side`` stands beside ``foothold`` at ``width_m`` (its own frame)."""
    sign = 1.0 if side == "left" else -1.0
    c, s = math.cos(foothold.yaw_rad), math.sin(foothold.yaw_rad)
    x, y = foothold.position_xy_m
    return x - s * sign * width_m, y + c * sign * width_m


def capture_prediction_xy_m(
    cp_xy_m: NDArray[np.float64],
    both_feet: SupportPolygon,
    stance_sole: SupportPolygon,
    omega_per_s: float,
    transfer_s: float,
    swing_s: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(CP at lift-off, CP at touchdown) [m] of a capture step (module docstring).

    Transfer: the ZMP that would bring the CP exactly onto the stance sole's closest point in
    ``transfer_s``, p* = (ξ_sole − g ξ)/(1 − g) with g = e^{ω transfer_s}, held at its closest point
    in ``both_feet``. Swing: the ZMP at the stance sole's point closest to the lift-off CP."""
    cp = np.asarray(cp_xy_m, dtype=float)
    target = np.array(stance_sole.project_point(float(cp[0]), float(cp[1])))
    growth = math.exp(omega_per_s * transfer_s)
    if growth - 1.0 > 1e-12:
        wanted = (target - growth * cp) / (1.0 - growth)
        p_transfer = np.array(both_feet.project_point(float(wanted[0]), float(wanted[1])))
        lift_off = cp_after(cp, p_transfer, omega_per_s, transfer_s)
    else:
        lift_off = cp
    p_swing = np.array(stance_sole.project_point(float(lift_off[0]), float(lift_off[1])))
    return lift_off, cp_after(lift_off, p_swing, omega_per_s, swing_s)


def recovery_plan(
    plan: FootstepPlan,
    time_s: float,
    stance: Foothold,
    swinging: Foothold,
    landing_xy_m: XY,
    cp_xy_m: XY,
    com_xy_m: XY,
    transfer_s: float,
    swing_s: float,
) -> FootstepPlan:
    """The short walk of the extra steps, from ``time_s`` (module docstring): initial stand of
    ``transfer_s`` on the feet where they stand, from the CP ``cp_xy_m`` and the CoM
    ``com_xy_m``; the capture step lifts ``swinging`` and lands it ``swing_s`` later on
    ``landing_xy_m``; the closing step brings the ``stance`` foot beside it at the gait's step
    width; then the gait's final stand. (Standing on the feet as the capture step leaves them
    instead survived no more, and less with quick swings: docs/step_adjustment.md.)"""
    landing = Foothold(swinging.side, landing_xy_m, stance.yaw_rad)
    beside = beside_xy_m(landing, stance.side, plan.gait.step_width_m)
    footholds = [swinging, stance, landing, Foothold(stance.side, beside, landing.yaw_rad)]
    periods = [swing_s, plan.gait.step_period_s]
    supports = [0.0, plan.gait.double_support_s]
    gait = dataclasses.replace(
        plan.gait,
        steps=len(periods),
        initial_double_support_s=transfer_s,
        first_support=stance.side,
    )
    return plan_from_footholds(
        gait,
        footholds,
        plan.omega_per_s,
        periods,
        supports,
        start_time_s=time_s,
        start_cp_xy_m=cp_xy_m,
        start_com_xy_m=com_xy_m,
    )
