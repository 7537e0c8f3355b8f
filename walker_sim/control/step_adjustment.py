"""Online step adjustment: move the next footstep where the measured capture point needs it.

Not in the paper (its future work; PAPER_NOTES "Beyond the paper"), off by default. The method is
the capture point's own: a robot whose CP ξ runs away from its planned path must step onto (or
towards) the CP to stop (Pratt et al. 2006, "Capture Point: a step toward humanoid push
recovery"); Englsberger et al. 2011 ("Bipedal walking control based on Capture Point dynamics",
Sec. VI) discuss moving the next footstep with the CP instead of the ZMP when the ZMP alone cannot
keep the CP on its plan. With a constant ZMP p the CP diverges as eq. (7),

    ξ(t + t_left) = p + e^{ω t_left} (ξ − p),

so the end-of-step CP can be predicted from the measured ξ in single support, t_left before the
planned touchdown. Which p: the ZMP that would bring ξ exactly to the planned end-of-step CP
ξ_end,ref by touchdown is p* = p_ref + E/(E − 1) (ξ − ξ_ref), E = e^{ω t_left} (the CPS law); the
support can only offer its closest point p_s = proj(p*) (the controller's polygon, with its ZMP
margin). With p_s in the prediction,

    Δ = p_s + E (ξ − p_s) − ξ_end,ref = (1 − E)(p_s − p_ref) + E (ξ − ξ_ref),

is exactly zero while the current support can absorb the CP error within this step, and is the part
it cannot absorb otherwise. (With the reference ZMP itself, p_s = p_ref, Δ = E (ξ − ξ_ref): on the
Walker that prediction reaches 0.9 m in nominal walking on the lawn, because E ≈ 25 at the start of
a 0.84 s swing; it cannot be told apart from a push by a dead band.)

Δ moves the landing foothold of the current step and translates every later foothold by the same
amount, so the walk still ends at rest (beside the last foot, now moved). Translating the plan moves
the planned CP of the current step by Δ / E: the re-planned reference passes through the CP that the
support can reach, and the CP law keeps working on it. The landing point is clamped to the reach of
the stance leg (``max_step_length_m`` ahead of the stance foot and ``max_step_backward_m`` behind
it, between ``min_step_width_m`` and ``max_step_width_m`` to the swing foot's own side: the legs
never cross) and to the reach of the swing leg: at most ``max_reach_from_com_m`` ahead of or
behind the CoM that the LIPM predicts at touchdown with the ZMP held at p_s,
c(T) = p_s + (c − p_s) cosh ωT + (ξ − c) sinh ωT. (Nominal
steps touch down 0.125 m ahead of the CoM with the knee near straight, the hip being 0.67 m above
the ankle on 0.70 m of leg; without this limit a foot sent 0.24 m ahead of a CoM that a push had
not yet carried forward hung 1-2 cm above the ground and landed 0.26 s late, and CPT's forward
threshold with stepping fell from 135 N to 85 N.) The limit shortens a move but never reverses it.
The target is frozen when less than ``min_swing_time_left_s`` of swing is left or while the swing
foot is loaded (lift-off, or an early touchdown). A ``dead_band_m`` on the landing offset keeps
nominal walking unchanged; once a step is being adjusted, its target follows Δ whenever it moves
by more than ``min_target_change_m``, at most every ``min_replan_interval_s``.

When the reach limits leave more than ``retime_residual_m`` of Δ unabsorbed, the step also lands
earlier (step timing adaptation, ``adapt_timing``; Khadiv et al. 2016, "Step timing adjustment: a
step toward generating robust gaits"; Griffin et al. 2017, "Walking stabilization using step
timing and location adjustment on the humanoid robot, Atlas"). The end-of-step CP ξ_end does not
depend on the step's own duration, so with touchdown T from now the planned CP is
ξ_ref(T) = p_ref + e^{−ωT}(ξ_end − p_ref) and Δ(T) follows as above; T is searched backwards on a
``retime_resolution_s`` grid for the latest touchdown whose reachable landing leaves at most
``retime_residual_m`` (else the one that leaves least), no sooner than
``min_retimed_time_left_s`` and no faster than ``max_swing_speed_m_s`` on average for the foot.
The plan's step shrinks by the time gained; later steps keep their durations. With
``max_later_touchdown_s`` (an option since stop 35, off by default) a step whose landing the
width limit holds in, the CP asking for one across it toward the stance foot, may also land up to
that much later than planned, on the same grid, when that leaves less unreached: with the ZMP on
the stance sole's outer edge and the CP inside it, eq. (7) carries the CP toward the held-in foot
for as long as the single support lasts (Khadiv et al. 2016 bound the step time on both sides).

A move is also cut short where the swing re-planned to it would move the foot faster than
``max_replanned_swing_speed_m_s`` (2 m/s; a nominal swing peaks at 1.1 m/s): the quintic from
the swing's current state is affine in its end point, so the largest fraction of the move that
keeps the sampled speed profile under the limit has a closed form (:func:`speed_limited_target`).
Late in a swing the CP's answer can be decimetres: a foot sent 0.4 m back in the last 0.2 s
struck the ground 0.23 m short of its target, and the robot fell, where the foot left nearer its
plan keeps the walk up (docs/step_adjustment.md, "A speed limit on re-planned swings").

The swing foot is re-planned from the state of its current reference trajectory (position,
velocity and acceleration, horizontally and in height: no jump in the foot task) to the new
foothold, reaching it at rest ``swing_settle_s`` before the planned touchdown with the sole held at
least at 60 % of the swing height until then; then it comes straight down and lands at the planned
time. (Keeping the nominal height profile, whose last fifth of the swing is within a centimetre of
the ground, made forward-adjusted feet strike the ground short of their target, 0.1 to 0.2 m
before it, and 0.1 to 0.17 s early: a foot moving fast near the ground catches it. Settling
0.1 s before touchdown instead of 0.05 s let a pushed robot wait longer for its foot: CPT's
forward threshold with stepping was 85 N instead of 125 N with the stance-foot reach alone.)
With ``tilt_clearance`` (an option since stop 28, off by default) it is the lowest corner of the
sole, not its centre, that is held at the clearance: the height grows by how far the measured tilt
of the swing sole (IMU and encoders) drops that corner, hx |R_zx| + hy |R_zy|. The IK places the
feet on its own upright model, so a body that a backward push pitches back 0.1 rad tilts the swing
foot with it and lowers its heel by about 1.5 cm: in a traced walk the heel struck the lawn while
the foot still moved back at 1.5 m/s, and the robot fell.

In the double support after a landing that a prediction moved, the desired ZMP is kept where
each foot carries at least ``min_double_support_load`` of the weight (a foot's share being the
ZMP's place on the line between the two foot centres, as in the gravity feedforward); minimum
normal forces per contact are what force-controlled walkers put in their QP for the same
reason. Without it a wide adjusted step went wrong under CPT (gain E/(E − 1) ≈ 5 on the CP
error): touching down with the CP a few centimetres behind its re-planned reference, CPT put the
ZMP on the trailing foot's outer edge; the new foot, 0.40 m away on a leg near full stretch,
carried nothing and lifted 1-2 cm; the CP overshot past it while the ZMP could not yet be put
there, and 6 of 12 lateral 0.35 BW pushes that the ankle alone survives fell. Bounding only the
landed foot's share lost the traced CPT walk again; bounding both costs some forward thresholds
(CPS with stepping on rigid ground: 140 to 115 N). So it is in the final stand after a moved last
landing (``final_stand_load_share``), but only while the measured CP lies between the shares: a
CP beyond them is taken back only by a ZMP beyond it. Without it CPT rocked from foot to foot for
the whole stand after a pushed last step. With ``step_load_share_gives_way`` the bound gives way
in the same way in a step's double support: a CP that ran past the new foot after it landed was
held there by a ZMP kept short of it. docs/step_adjustment.md has the figures.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from walker_sim.control.extra_steps import capture_prediction_xy_m, recovery_plan
from walker_sim.control.late_foot_reach import LateFootReachParams
from walker_sim.control.swing import SwingTrajectory, quintic_coefficients
from walker_sim.control.swing_lift import SwingLiftParams
from walker_sim.core.footsteps import Foothold, FootstepPlan, replanned
from walker_sim.core.zmp import SupportPolygon, foot_rectangle_xy_m
from walker_sim.errors import InputError

XY = tuple[float, float]


@dataclass(frozen=True)
class StepAdjustmentParams:
    """Limits of the step adjustment (lengths in metres, times in seconds).

    Reach is measured from the planned stance foothold in its own frame (x along the foot):
    −``max_step_backward_m`` <= x <= ``max_step_length_m``; the lateral distance to the swing
    foot's side lies in [``min_step_width_m``, ``max_step_width_m``].
    """

    max_step_length_m: float = 0.35
    max_step_backward_m: float | None = 0.15  # None: max_step_length_m, both ways
    max_reach_from_com_m: float | None = 0.15  # None: no limit relative to the CoM
    max_step_width_m: float = 0.40  # the trailing leg's reach in the next double support
    min_step_width_m: float = 0.18
    min_swing_time_left_s: float = 0.10
    max_swing_time_left_s: float = 0.45
    dead_band_m: float = 0.04
    landing_dead_band_m: float | None = (
        None  # re-anchor a landed foot beyond this (None: dead_band_m)
    )
    predict: bool = True  # False: only follow where feet land (touchdown re-anchoring)
    min_target_change_m: float = 0.005
    min_replan_interval_s: float = 0.01
    contact_force_n: float = 30.0  # a swing foot carrying more is on the ground: hold its target
    # ... and only if the estimated lowest corner of its sole is within this of the other sole's
    # lowest corner [m] (None: the force alone). The ankle F/T sensor reads the foot's own
    # inertia too: a foot brought down hard read 30-60 N in the air, 3.5 cm up.
    contact_height_m: float | None = None
    swing_settle_s: float = 0.05  # a re-planned swing reaches its landing point this long early
    # A re-planned swing holds the lowest corner of its sole, not its centre, at the clearance:
    # the clearance grows by how far the measured tilt of the swing sole drops that corner.
    tilt_clearance: bool = False
    # The swing foot's target lifted by its measured shortfall below the reference (swing_lift;
    # None: off).
    swing_lift: SwingLiftParams | None = None
    landed_swing_settle_s: float = 0.10  # the same, for a swing re-planned to where a foot landed
    # A foot down early (loaded in the second half of its swing) is held where it stands, on the
    # ground, for the rest of its swing; False: that rest is re-planned to its landing point like
    # a swing in the air (up to the clearance and down again).
    hold_landed_foot: bool = False
    adapt_timing: bool = True  # also land earlier when the reach limits leave the CP unabsorbed
    min_retimed_time_left_s: float = 0.20  # an earlier touchdown leaves at least this much swing
    max_swing_speed_m_s: float = 1.0  # ... and at most this mean speed to the landing point
    retime_resolution_s: float = 0.01  # touchdown moves earlier in steps of this
    retime_residual_m: float = 0.02  # landing error left by the reach limits that retimes a step
    # A retimed step whose landing the width limit holds in (the CP asks for one across it,
    # toward the stance foot) may also land up to this much later than planned, when that leaves
    # less of the landing point unreached (0: earlier only): the ZMP on the stance sole's outer
    # edge carries a CP inside that edge toward the held-in foot for as long as it stands.
    max_later_touchdown_s: float = 0.0
    # A predicted move is cut short where the re-planned swing would move the foot faster than
    # this (peak horizontal speed of the swing reference from its current state; None: no limit).
    max_replanned_swing_speed_m_s: float | None = 2.0
    max_extra_steps: int = 0  # end-of-walk steps that may be added (even: two at a time; 0: none)
    extra_step_trigger_m: float = 0.02  # CP this far outside the final support asks for them
    extra_step_confirm_s: float = 0.02  # ... for this long without a break
    extra_step_growth_m: float = 0.01  # ... and has gone this much farther out since it left
    extra_step_transfer_s: float = 0.15  # double support before the capture step lifts its foot
    extra_step_swing_s: float = 0.5  # and its swing
    # In the double support after a landing that a prediction moved, each foot carries at least
    # this share of the weight: the desired ZMP is kept between the feet (0: not at all).
    min_double_support_load: float = 0.15
    # ... and in the final stand after a moved last landing, while the measured CP is itself
    # between those shares (a CP beyond them needs the ZMP beyond it).
    final_stand_load_share: bool = True
    # ... and in a step's double support too, the bound giving way in the same way to a CP
    # beyond the shares (False: the bound holds there whatever the CP).
    step_load_share_gives_way: bool = False
    # A predicted re-plan brings the sole down over at least this long, starting while the foot
    # still moves, instead of in the last `swing_settle_s` (None: that abrupt settle).
    swing_descent_s: float | None = None
    # A foot not yet down when its swing ends keeps reaching down below the ground in the IK
    # (late_foot_reach module; None: it stays at the ground).
    late_foot_reach: LateFootReachParams | None = None

    def __post_init__(self) -> None:
        if self.max_step_backward_m is not None and not (
            math.isfinite(self.max_step_backward_m) and self.max_step_backward_m >= 0.0
        ):
            raise InputError(
                f"StepAdjustmentParams.max_step_backward_m = {self.max_step_backward_m!r} is "
                "invalid: expected a finite number >= 0 or None"
            )
        if self.max_reach_from_com_m is not None and not (
            math.isfinite(self.max_reach_from_com_m) and self.max_reach_from_com_m > 0.0
        ):
            raise InputError(
                f"StepAdjustmentParams.max_reach_from_com_m = {self.max_reach_from_com_m!r} is "
                "invalid: expected a finite number > 0 or None"
            )
        height = self.contact_height_m
        if height is not None and not (math.isfinite(height) and height > 0.0):
            raise InputError(
                f"StepAdjustmentParams.contact_height_m = {height!r} is invalid: expected a "
                "finite number > 0 or None"
            )
        descent = self.swing_descent_s
        if descent is not None and not (math.isfinite(descent) and descent > 0.0):
            raise InputError(
                f"StepAdjustmentParams.swing_descent_s = {descent!r} is invalid: expected a "
                "finite number > 0 or None"
            )
        speed = self.max_replanned_swing_speed_m_s
        if speed is not None and not (math.isfinite(speed) and speed > 0.0):
            raise InputError(
                f"StepAdjustmentParams.max_replanned_swing_speed_m_s = {speed!r} is invalid: "
                "expected a finite number > 0 or None"
            )
        if self.landing_dead_band_m is not None and not (
            math.isfinite(self.landing_dead_band_m) and self.landing_dead_band_m >= 0.0
        ):
            raise InputError(
                f"StepAdjustmentParams.landing_dead_band_m = {self.landing_dead_band_m!r} is "
                "invalid: expected a finite number >= 0"
            )
        for name in (
            "max_step_length_m",
            "max_step_width_m",
            "min_step_width_m",
            "min_swing_time_left_s",
            "max_swing_time_left_s",
            "dead_band_m",
            "min_target_change_m",
            "min_replan_interval_s",
            "contact_force_n",
            "swing_settle_s",
            "landed_swing_settle_s",
            "min_retimed_time_left_s",
            "retime_residual_m",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise InputError(
                    f"StepAdjustmentParams.{name} = {value!r} is invalid: expected a finite "
                    "number >= 0"
                )
        if (
            not isinstance(self.max_extra_steps, int)
            or isinstance(self.max_extra_steps, bool)
            or self.max_extra_steps < 0
            or self.max_extra_steps % 2
        ):
            raise InputError(
                f"StepAdjustmentParams.max_extra_steps = {self.max_extra_steps!r} is invalid: "
                "expected an even integer >= 0 (each recovery adds a capture step and a closing "
                "step)"
            )
        for name in ("extra_step_trigger_m", "extra_step_confirm_s", "extra_step_growth_m"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise InputError(
                    f"StepAdjustmentParams.{name} = {value!r} is invalid: expected a finite "
                    "number >= 0"
                )
        for name in (
            "max_swing_speed_m_s",
            "retime_resolution_s",
            "extra_step_transfer_s",
            "extra_step_swing_s",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise InputError(
                    f"StepAdjustmentParams.{name} = {value!r} is invalid: expected a finite "
                    "number > 0"
                )
        value = self.min_double_support_load
        if not (math.isfinite(value) and 0.0 <= value < 0.5):
            raise InputError(
                f"StepAdjustmentParams.min_double_support_load = {value!r} is invalid: expected "
                "a finite number in [0, 0.5)"
            )
        if self.min_step_width_m > self.max_step_width_m:
            raise InputError(
                f"StepAdjustmentParams: min_step_width_m ({self.min_step_width_m}) must not exceed "
                f"max_step_width_m ({self.max_step_width_m})"
            )


def support_zmp_and_offset_xy_m(
    cp_xy_m: NDArray[np.float64],
    cp_ref_xy_m: NDArray[np.float64],
    zmp_ref_xy_m: NDArray[np.float64],
    support: SupportPolygon,
    omega_per_s: float,
    time_left_s: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(p_s, Δ) of the module docstring [m]: the support's closest point to the CPS law's ZMP p*,
    and the predicted minus the planned CP at the end of the step with the ZMP held there.

    ``cp_ref_xy_m`` and ``zmp_ref_xy_m`` are the planned CP and the (constant, single-support)
    reference ZMP now; ``support`` is where the ZMP can be.
    """
    growth = math.exp(omega_per_s * time_left_s)
    error = np.asarray(cp_xy_m, dtype=float) - np.asarray(cp_ref_xy_m, dtype=float)
    p_ref = np.asarray(zmp_ref_xy_m, dtype=float)
    if growth - 1.0 <= 1e-12:  # at touchdown: nothing left to absorb with the ZMP
        return np.array(support.project_point(float(p_ref[0]), float(p_ref[1]))), error
    capture = p_ref + growth / (growth - 1.0) * error
    p_support = np.array(support.project_point(float(capture[0]), float(capture[1])))
    return p_support, (1.0 - growth) * (p_support - p_ref) + growth * error


def predicted_com_xy_m(
    com_xy_m: NDArray[np.float64],
    cp_xy_m: NDArray[np.float64],
    zmp_xy_m: NDArray[np.float64],
    omega_per_s: float,
    time_left_s: float,
) -> NDArray[np.float64]:
    """The LIPM's CoM ``time_left_s`` from now with the ZMP held at ``zmp_xy_m`` [m]:
    c(T) = p + (c − p) cosh ωT + (ξ − c) sinh ωT (ξ − c = ċ/ω)."""
    c = np.asarray(com_xy_m, dtype=float)
    p = np.asarray(zmp_xy_m, dtype=float)
    wt = omega_per_s * time_left_s
    return p + (c - p) * math.cosh(wt) + (np.asarray(cp_xy_m, dtype=float) - c) * math.sinh(wt)


def clamp_to_com_reach(
    target_xy_m: NDArray[np.float64],
    current_xy_m: NDArray[np.float64],
    com_at_touchdown_xy_m: NDArray[np.float64],
    stance: Foothold,
    reach_m: float,
) -> NDArray[np.float64]:
    """``target_xy_m`` moved along the stance foot (its x) to within ``reach_m`` ahead of or
    behind the CoM predicted at touchdown (a leg reaches only so far from under its hip), but
    never past the current landing point ``current_xy_m``: the limit shortens a move, it does not
    turn it round."""
    c, s = math.cos(stance.yaw_rad), math.sin(stance.yaw_rad)
    cx, cy = float(com_at_touchdown_xy_m[0]), float(com_at_touchdown_xy_m[1])
    along = c * (float(target_xy_m[0]) - cx) + s * (float(target_xy_m[1]) - cy)
    now = c * (float(current_xy_m[0]) - cx) + s * (float(current_xy_m[1]) - cy)
    clamped = min(max(along, min(-reach_m, now)), max(reach_m, now))
    if clamped == along:
        return np.asarray(target_xy_m, dtype=float)
    shift = clamped - along
    return np.array([float(target_xy_m[0]) + c * shift, float(target_xy_m[1]) + s * shift])


def _in_stance_frame(offset_xy_m: NDArray[np.float64], stance: Foothold) -> tuple[float, float]:
    """``offset_xy_m`` (world) in the stance foot's frame: (along the foot, to its left) [m]."""
    c, s = math.cos(stance.yaw_rad), math.sin(stance.yaw_rad)
    dx, dy = float(offset_xy_m[0]), float(offset_xy_m[1])
    return c * dx + s * dy, -s * dx + c * dy


def width_toward_swing_side_m(
    target_xy_m: NDArray[np.float64], stance: Foothold, swing_side: str
) -> float:
    """How far ``target_xy_m`` lies to the swinging foot's side of the stance foot, in the stance
    foot's frame [m] (below ``min_step_width_m``: a landing the width limit holds in)."""
    _, local_y = _in_stance_frame(target_xy_m - np.asarray(stance.position_xy_m), stance)
    return local_y if swing_side == "left" else -local_y


def clamp_to_reach(
    target_xy_m: NDArray[np.float64],
    stance: Foothold,
    swing_side: str,
    params: StepAdjustmentParams,
) -> NDArray[np.float64]:
    """The closest landing point to ``target_xy_m`` within the stance leg's reach, no crossing."""
    c, s = math.cos(stance.yaw_rad), math.sin(stance.yaw_rad)
    local_x, local_y = _in_stance_frame(target_xy_m - np.asarray(stance.position_xy_m), stance)
    backward_m = (
        params.max_step_length_m
        if params.max_step_backward_m is None
        else params.max_step_backward_m
    )
    local_x = min(max(local_x, -backward_m), params.max_step_length_m)
    sign = 1.0 if swing_side == "left" else -1.0
    width = min(max(sign * local_y, params.min_step_width_m), params.max_step_width_m)
    local_y = sign * width
    return np.array(
        [
            stance.position_xy_m[0] + c * local_x - s * local_y,
            stance.position_xy_m[1] + s * local_x + c * local_y,
        ]
    )


def translated_footholds(
    footholds: Sequence[Foothold], first_index: int, offset_xy_m: NDArray[np.float64]
) -> tuple[Foothold, ...]:
    """``footholds`` with those from ``first_index`` on moved by ``offset_xy_m``."""
    dx, dy = float(offset_xy_m[0]), float(offset_xy_m[1])
    return tuple(
        f
        if i < first_index
        else Foothold(f.side, (f.position_xy_m[0] + dx, f.position_xy_m[1] + dy), f.yaw_rad)
        for i, f in enumerate(footholds)
    )


@dataclass(frozen=True)
class AdjustedSwing(SwingTrajectory):
    """A re-planned swing whose horizontal motion (x, y, yaw) ends ``arrival_s`` after its start,
    before touchdown; the sole stays at least at the clearance height until then and comes
    straight down in the time left (a foot still moving sideways or forward near the ground
    catches it, the more so as the pushed robot leans).

    ``vertical_coefficients`` (6, 2): quintics of the height above ground in the time since
    ``start_time_s`` before ``descent_start_s`` (column 0) and in the time since
    ``descent_start_s`` after it (column 1). The descent starts at the arrival, or earlier
    while the foot still moves (``swing_descent_s``).
    """

    arrival_s: float
    vertical_coefficients: NDArray[np.float64]
    descent_start_s: float

    @property
    def horizontal_duration_s(self) -> float:
        return self.arrival_s

    def _vertical_piece(self, t_s: float) -> tuple[float, int]:
        """(time into the piece, column of `vertical_coefficients`) at ``t_s``."""
        tau = min(max(t_s - self.start_time_s, 0.0), self.duration_s)
        split = self.descent_start_s
        if tau > split:
            return min(tau - split, self.duration_s - split), 1
        return tau, 0

    def height(self, t_s: float) -> tuple[float, float]:
        tau, column = self._vertical_piece(t_s)
        c = self.vertical_coefficients[:, column]
        powers = np.array([1.0, tau, tau**2, tau**3, tau**4, tau**5])
        dpowers = np.array([0.0, 1.0, 2 * tau, 3 * tau**2, 4 * tau**3, 5 * tau**4])
        return self.ground_z_m + float(powers @ c), float(dpowers @ c)

    def height_acceleration(self, t_s: float) -> float:
        tau, column = self._vertical_piece(t_s)
        ddpowers = np.array([0.0, 0.0, 2.0, 6.0 * tau, 12.0 * tau**2, 20.0 * tau**3])
        return float(ddpowers @ self.vertical_coefficients[:, column])


def sole_corner_drop_m(rotation: NDArray[np.float64], half_size_m: NDArray[np.float64]) -> float:
    """How far the lowest corner of a rectangular sole lies below its centre [m]: with the
    sole's x and y axes (columns of ``rotation``, world frame) tilted, the corner at
    (±hx, ±hy) drops by hx |R_zx| + hy |R_zy|."""
    return float(half_size_m[0]) * abs(float(rotation[2, 0])) + float(half_size_m[1]) * abs(
        float(rotation[2, 1])
    )


#: A re-planned swing holds its sole at least this fraction of the swing height up until it
#: comes down (:func:`replanned_swing`).
REPLAN_CLEARANCE_FRACTION = 0.6

#: Samples of the re-planned swing's speed profile in :func:`speed_limited_target`.
SPEED_SAMPLES = 41


def replan_arrival_s(time_left_s: float, settle_s: float) -> float:
    """When a swing re-planned ``time_left_s`` before touchdown reaches its landing point."""
    return max(time_left_s - settle_s, 0.5 * time_left_s)


def speed_limited_target(
    swing: SwingTrajectory,
    time_s: float,
    current_xy_m: NDArray[np.float64],
    target_xy_m: NDArray[np.float64],
    settle_s: float,
    end_time_s: float,
    max_speed_m_s: float,
) -> NDArray[np.float64]:
    """The point current + s (target − current), s in [0, 1] largest, to which the swing
    re-planned at ``time_s`` (:func:`replanned_swing`) keeps its horizontal speed at most
    ``max_speed_m_s``; ``current_xy_m`` itself when even the swing to it is faster.

    The quintic from the swing's state is affine in its end point: its velocity at τ is that of
    the swing to the current landing point plus (target − current) k(τ), with
    k(τ) = 30 τ² (T − τ)² / T⁵ the velocity of a rest-to-rest quintic of unit length over the
    arrival time T. At each sample τ_i the bound |u_i + s k_i w|² <= v² is a quadratic in s."""
    position, velocity = swing.horizontal(time_s)
    acceleration = swing.horizontal_acceleration(time_s)
    arrival = replan_arrival_s(end_time_s - time_s, settle_s)
    current = np.asarray(current_xy_m, dtype=float)
    move = np.asarray(target_xy_m, dtype=float) - current
    coefficients = quintic_coefficients(
        position[0:2], velocity[0:2], acceleration[0:2], current, arrival
    )
    tau = np.linspace(0.0, arrival, SPEED_SAMPLES)
    dpowers = np.stack(
        [np.zeros_like(tau), np.ones_like(tau), 2 * tau, 3 * tau**2, 4 * tau**3, 5 * tau**4], axis=1
    )
    u = dpowers @ coefficients  # (samples, 2): the swing to the current landing point
    k = 30.0 * tau**2 * (arrival - tau) ** 2 / arrival**5
    c = np.einsum("ij,ij->i", u, u) - max_speed_m_s**2
    if np.any(c > 0.0):
        return current
    a = k**2 * float(move @ move)
    b = 2.0 * k * (u @ move)
    bounded = a > 0.0
    if not np.any(bounded):
        return current + move
    aa, bb, cc = a[bounded], b[bounded], c[bounded]
    roots = (-bb + np.sqrt(bb**2 - 4.0 * aa * cc)) / (2.0 * aa)
    return current + min(1.0, float(roots.min())) * move


def replanned_swing(
    swing: SwingTrajectory,
    time_s: float,
    end_xy_yaw: NDArray[np.float64],
    settle_s: float,
    clearance_m: float | None = None,
    end_time_s: float | None = None,
    descent_s: float | None = None,
) -> AdjustedSwing:
    """The swing from the state of ``swing`` at ``time_s`` (position, velocity, acceleration) to
    ``end_xy_yaw``, at rest there ``settle_s`` before the touchdown time (at most half the
    time left); the sole rises to (or keeps) ``clearance_m`` (default: 60 % of the swing
    height) until then, and comes down to land at rest at touchdown. Touchdown: ``end_time_s``
    (an earlier one, step timing adaptation), by default the planned one of ``swing``.

    ``descent_s`` (None: from the arrival, ``settle_s``): the sole comes down over at least this
    long, starting while the foot still moves; with less than 1.25 ``descent_s`` left it comes
    down at once from its current height, rate and acceleration."""
    position, velocity = swing.horizontal(time_s)
    time_left = (swing.end_time_s if end_time_s is None else end_time_s) - time_s
    arrival = replan_arrival_s(time_left, settle_s)
    coefficients = quintic_coefficients(
        position,
        velocity,
        swing.horizontal_acceleration(time_s),
        np.asarray(end_xy_yaw, dtype=float),
        arrival,
    )
    clearance = REPLAN_CLEARANCE_FRACTION * swing.height_m if clearance_m is None else clearance_m
    z_abs, dz0 = swing.height(time_s)
    z0, ddz0 = z_abs - swing.ground_z_m, swing.height_acceleration(time_s)
    z_hold = max(z0, clearance)
    split = arrival if descent_s is None else min(arrival, time_left - descent_s)
    if descent_s is not None and split < 0.25 * descent_s:
        # Too little time to rise to the clearance first: straight down from here (column 0
        # is then read only at its start).
        split, top = 0.0, (z0, dz0, ddz0)
        up = np.array([[z0], [dz0], [0.5 * ddz0], [0.0], [0.0], [0.0]])
    else:
        top = (z_hold, 0.0, 0.0)
        up = quintic_coefficients(
            np.array([z0]), np.array([dz0]), np.array([ddz0]), np.array([z_hold]), split
        )
    down = quintic_coefficients(
        np.array([top[0]]),
        np.array([top[1]]),
        np.array([top[2]]),
        np.zeros(1),
        max(time_left - split, 1e-6),
    )
    return AdjustedSwing(
        start_time_s=time_s,
        duration_s=time_left,
        coefficients=coefficients,
        height_m=swing.height_m,
        ground_z_m=swing.ground_z_m,
        bump_start_s=swing.bump_start_s,
        arrival_s=arrival,
        vertical_coefficients=np.hstack([up, down]),
        descent_start_s=split,
    )


def held_swing(swing: SwingTrajectory, time_s: float, xy_yaw: NDArray[np.float64]) -> AdjustedSwing:
    """What is left of ``swing`` from ``time_s`` for a foot already down: at rest at
    ``xy_yaw`` on the ground until the planned touchdown."""
    coefficients = np.zeros((6, 3))
    coefficients[0] = np.asarray(xy_yaw, dtype=float)
    return AdjustedSwing(
        start_time_s=time_s,
        duration_s=swing.end_time_s - time_s,
        coefficients=coefficients,
        height_m=swing.height_m,
        ground_z_m=swing.ground_z_m,
        bump_start_s=swing.bump_start_s,
        arrival_s=0.0,
        vertical_coefficients=np.zeros((6, 2)),
        descent_start_s=0.0,
    )


@dataclass(frozen=True)
class Adjustment:
    """A re-planned walk: the new plan, the current step's new swing and what moved.

    ``kind``: "predicted" (the landing moved with the predicted CP), "landed" (the plan moved to
    where the foot actually landed) or "extra" (end-of-walk steps added, ``step_index`` being the
    capture step). ``swing`` is None when the current step's swing has not started (it is then
    planned from the new plan).
    """

    kind: Literal["predicted", "landed", "extra"]
    time_s: float
    step_index: int
    plan: FootstepPlan
    swing: SwingTrajectory | None
    landing_xy_m: XY
    offset_from_original_xy_m: XY  # landing point minus where it was planned before this step
    time_left_s: float
    moved_xy_m: XY = (0.0, 0.0)  # how far this re-plan moved the footholds
    earlier_s: float = 0.0  # how much earlier the step now lands than when it began (< 0: later)


class StepAdjuster:
    """Decides, each control tick of a step, whether to move where the walk goes next."""

    def __init__(
        self,
        params: StepAdjustmentParams,
        omega_per_s: float,
        sole_size_m: tuple[float, float] | None = None,
    ) -> None:
        """``sole_size_m``: (length, width) of the area a stance foot offers the ZMP, its margin
        taken off (None: the plan's foot size), for the end-of-walk extra steps."""
        self.params = params
        self.omega = omega_per_s
        self.sole_size_m = sole_size_m
        self._outside_since: float | None = None  # the CP left the final support then
        self._outside_first_m = 0.0  # ... by this much
        self.extra_steps_added = 0
        self._step = -1
        self._active = False
        self._original_landing = np.zeros(2)
        self._planned_duration_s = 0.0  # the current step's duration before any retiming
        self._last_replan_s = -math.inf
        self._moved: set[int] = set()  # footholds moved by a prediction
        self._landed: set[int] = set()  # footholds whose touchdown has been checked
        self.adjustments: list[Adjustment] = []  # every re-plan, in order (for logs and tests)

    def update(
        self,
        time_s: float,
        plan: FootstepPlan,
        step_index: int,
        cp_xy_m: NDArray[np.float64],
        cp_ref_xy_m: NDArray[np.float64],
        zmp_ref_xy_m: NDArray[np.float64],
        support: SupportPolygon,
        swing: SwingTrajectory,
        swing_foot_xy_m: NDArray[np.float64],
        swing_foot_force_z_n: float,
        stance_foot_force_z_n: float = math.inf,
        com_m: NDArray[np.float64] | None = None,
        swing_sole_drop_m: float = 0.0,
        swing_sole_height_m: float = 0.0,
    ) -> Adjustment | None:
        """The re-planned walk if step ``step_index`` (in single support at ``time_s``) must land
        elsewhere, else None. ``com_m``: the measured CoM (x, y used), for the reach limit
        relative to the CoM at touchdown (None: that limit is not applied).
        ``swing_sole_drop_m``: how far the lowest corner of the swing sole is below its centre,
        measured (:func:`sole_corner_drop_m`); with ``tilt_clearance`` a re-planned swing holds
        its sole that much higher. ``swing_sole_height_m``: the estimated height of that corner
        above the stance sole's lowest corner, for ``contact_height_m``.

        A swing foot loaded by the ground in the second half of its swing has landed early: the
        plan then moves to where it is (:meth:`touchdown`) and the step is no longer adjusted.
        """
        params = self.params
        landing_index = step_index + 1
        current = np.asarray(plan.footholds[landing_index].position_xy_m, dtype=float)
        if step_index != self._step:
            self._step = step_index
            self._active = False
            self._original_landing = current.copy()
            self._planned_duration_s = plan.segments[step_index].duration_s
        time_left = swing.end_time_s - time_s
        loaded = self.is_down(swing_foot_force_z_n, swing_sole_height_m)
        # The half of the whole swing, from its lift-off (`bump_start_s`, which re-planned swings
        # keep): a re-planned swing starts at its re-plan, and half of what is left of it is not
        # the second half of the swing.
        if loaded and time_left < 0.5 * (swing.end_time_s - swing.bump_start_s):
            return self.touchdown(time_s, plan, landing_index, swing_foot_xy_m, swing)
        if not params.predict:
            return None
        if loaded or landing_index in self._landed or time_left < params.min_swing_time_left_s:
            return None
        if time_left > params.max_swing_time_left_s:
            # Early in the swing E = e^{ω t_left} (about 20 for a 0.84 s swing) turns estimator
            # noise into decimetres of predicted offset: wait until the prediction is usable.
            return None
        if stance_foot_force_z_n < params.contact_force_n:
            # The stance foot is tipping or bouncing: the CP estimate anchored on it is not to be
            # trusted, and E (ξ − ξ_ref) amplifies its error up to e^{ω T_swing} times.
            return None
        if time_s - self._last_replan_s < params.min_replan_interval_s - 1e-12:
            return None
        p_support, delta = support_zmp_and_offset_xy_m(
            cp_xy_m, cp_ref_xy_m, zmp_ref_xy_m, support, self.omega, time_left
        )
        desired = current + delta
        if not self._active:
            offset = desired - self._original_landing
            if math.hypot(float(offset[0]), float(offset[1])) <= params.dead_band_m:
                return None
            self._active = True
        stance = plan.footholds[step_index]
        landing_side = plan.footholds[landing_index].side
        target = self._reachable(
            desired, current, com_m, cp_xy_m, p_support, stance, landing_side, time_left
        )
        earlier = 0.0
        if params.adapt_timing:
            left_over = float(np.hypot(*(desired - target)))
            if left_over > params.retime_residual_m:
                earlier, target = self._earlier_touchdown(
                    plan,
                    step_index,
                    current,
                    cp_xy_m,
                    zmp_ref_xy_m,
                    support,
                    swing,
                    time_s,
                    com_m,
                    target,
                    left_over,
                    held_in=params.max_later_touchdown_s > 0.0
                    and width_toward_swing_side_m(desired, stance, landing_side)
                    < params.min_step_width_m,
                )
        if params.max_replanned_swing_speed_m_s is not None:
            target = speed_limited_target(
                swing,
                time_s,
                current,
                target,
                params.swing_settle_s,
                swing.end_time_s - earlier,
                params.max_replanned_swing_speed_m_s,
            )
        move = target - current
        if earlier == 0.0 and math.hypot(float(move[0]), float(move[1])) <= (
            params.min_target_change_m
        ):
            return None
        footholds = translated_footholds(plan.footholds, landing_index, move)
        landing = footholds[landing_index]
        periods = list(plan.step_durations_s)
        periods[step_index - 1] -= earlier
        self._last_replan_s = time_s
        self._moved.add(landing_index)
        return self._record(
            "predicted",
            time_s,
            step_index,
            replanned(plan, footholds, periods),
            replanned_swing(
                swing,
                time_s,
                np.array([*landing.position_xy_m, landing.yaw_rad]),
                self.params.swing_settle_s,
                clearance_m=(
                    REPLAN_CLEARANCE_FRACTION * swing.height_m + max(swing_sole_drop_m, 0.0)
                    if params.tilt_clearance
                    else None
                ),
                end_time_s=swing.end_time_s - earlier if earlier != 0.0 else None,
                descent_s=params.swing_descent_s,
            ),
            target,
            time_left - earlier,
            move,
        )

    def _reachable(
        self,
        desired: NDArray[np.float64],
        current: NDArray[np.float64],
        com_m: NDArray[np.float64] | None,
        cp_xy_m: NDArray[np.float64],
        p_support: NDArray[np.float64],
        stance: Foothold,
        landing_side: str,
        time_left_s: float,
    ) -> NDArray[np.float64]:
        """``desired`` clamped to the swing leg's reach from the CoM at touchdown (when ``com_m``
        is given and the limit set) and to the stance leg's reach."""
        params = self.params
        if com_m is not None and params.max_reach_from_com_m is not None:
            com_td = predicted_com_xy_m(com_m[0:2], cp_xy_m, p_support, self.omega, time_left_s)
            desired = clamp_to_com_reach(
                desired, current, com_td, stance, params.max_reach_from_com_m
            )
        return clamp_to_reach(desired, stance, landing_side, params)

    def _earlier_touchdown(
        self,
        plan: FootstepPlan,
        step_index: int,
        current: NDArray[np.float64],
        cp_xy_m: NDArray[np.float64],
        zmp_ref_xy_m: NDArray[np.float64],
        support: SupportPolygon,
        swing: SwingTrajectory,
        time_s: float,
        com_m: NDArray[np.float64] | None,
        target: NDArray[np.float64],
        left_over_m: float,
        held_in: bool = False,
    ) -> tuple[float, NDArray[np.float64]]:
        """(how much earlier to land [s], where): the latest touchdown, on a grid of
        ``retime_resolution_s`` back from the planned one, at which the reach limits leave at most
        ``retime_residual_m`` of the landing point the CP asks for; if none does, the one that
        leaves the least. No earlier than ``min_retimed_time_left_s`` from now, nor so early that
        the foot would have to move faster than ``max_swing_speed_m_s`` on average.

        The step's planned end-of-step CP ξ_end does not depend on its own duration (the backward
        recursion runs from the later steps), so with touchdown T from now the planned CP now is
        ξ_ref = p_ref + e^{−ωT}(ξ_end − p_ref), and Δ, p_s and the limits follow as for the
        planned touchdown (:func:`support_zmp_and_offset_xy_m`). ``held_in``: the CP asks for a
        landing across the width limit toward the stance foot; only then may the step land later
        (``max_later_touchdown_s``, :meth:`_later_touchdown`)."""
        params = self.params
        time_left = swing.end_time_s - time_s
        xi_end = np.asarray(plan.segments[step_index].cp_end_xy_m, dtype=float)
        p_ref = np.asarray(zmp_ref_xy_m, dtype=float)
        stance = plan.footholds[step_index]
        side = plan.footholds[step_index + 1].side
        foot_now = swing.horizontal(time_s)[0][0:2]
        best = (left_over_m, 0.0, target)
        k = 1
        while True:
            earlier = k * params.retime_resolution_s
            t_new = time_left - earlier
            if t_new < params.min_retimed_time_left_s - 1e-9:
                break
            p_s, delta = self._retimed_offset(cp_xy_m, p_ref, xi_end, support, t_new)
            desired = current + delta
            reach = self._reachable(desired, current, com_m, cp_xy_m, p_s, stance, side, t_new)
            travel = reach - foot_now
            if math.hypot(float(travel[0]), float(travel[1])) > params.max_swing_speed_m_s * t_new:
                break
            left_over = float(np.hypot(*(desired - reach)))
            if left_over < best[0] - 1e-9:
                best = (left_over, earlier, reach)
            if left_over <= params.retime_residual_m:
                break
            k += 1
        if params.max_later_touchdown_s > 0.0 and held_in:
            best = self._later_touchdown(
                plan, step_index, current, cp_xy_m, p_ref, support, time_left, com_m, best
            )
        return best[1], best[2]

    def _retimed_offset(
        self,
        cp_xy_m: NDArray[np.float64],
        p_ref: NDArray[np.float64],
        xi_end: NDArray[np.float64],
        support: SupportPolygon,
        time_left_s: float,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(p_s, Δ) with touchdown ``time_left_s`` from now: the planned CP now is then
        ξ_ref = p_ref + e^{−ωT}(ξ_end − p_ref) (:meth:`_earlier_touchdown`)."""
        xi_ref = p_ref + math.exp(-self.omega * time_left_s) * (xi_end - p_ref)
        return support_zmp_and_offset_xy_m(cp_xy_m, xi_ref, p_ref, support, self.omega, time_left_s)

    def _later_touchdown(
        self,
        plan: FootstepPlan,
        step_index: int,
        current: NDArray[np.float64],
        cp_xy_m: NDArray[np.float64],
        p_ref: NDArray[np.float64],
        support: SupportPolygon,
        time_left_s: float,
        com_m: NDArray[np.float64] | None,
        earlier_best: tuple[float, float, NDArray[np.float64]],
    ) -> tuple[float, float, NDArray[np.float64]]:
        """(left over [m], how much earlier [s] (negative: later), where): ``earlier_best``, or a
        later touchdown on the same grid, up to ``max_later_touchdown_s`` after the step's
        planned one, if it leaves less unreached (the first later one within
        ``retime_residual_m``, else the one that leaves least); when both leave at most
        ``retime_residual_m``, the smaller change of time."""
        params = self.params
        xi_end = np.asarray(plan.segments[step_index].cp_end_xy_m, dtype=float)
        stance = plan.footholds[step_index]
        side = plan.footholds[step_index + 1].side
        room_s = (
            self._planned_duration_s
            + params.max_later_touchdown_s
            - plan.segments[step_index].duration_s
        )
        # The swing leg's reach from the CoM stays that of the current touchdown: waiting moves
        # the CoM under a landing far ahead or behind, and a limit that followed it would make a
        # later touchdown look better for a forward push, whose CP runs away meanwhile.
        p_s_now, delta_now = self._retimed_offset(cp_xy_m, p_ref, xi_end, support, time_left_s)
        desired_now = current + delta_now
        reach_now = self._reachable(
            desired_now, current, com_m, cp_xy_m, p_s_now, stance, side, time_left_s
        )
        # Along the stance foot a later touchdown may not leave more out of reach than now: the
        # width limit is what waiting is for, and a forward or backward CP only runs farther.
        along_now = abs(_in_stance_frame(desired_now - reach_now, stance)[0])
        later_best: tuple[float, float, NDArray[np.float64]] | None = None
        k = 1
        while k * params.retime_resolution_s <= room_s + 1e-9:
            later = k * params.retime_resolution_s
            t_new = time_left_s + later
            _, delta = self._retimed_offset(cp_xy_m, p_ref, xi_end, support, t_new)
            desired = current + delta
            reach = self._reachable(
                desired, current, com_m, cp_xy_m, p_s_now, stance, side, time_left_s
            )
            if abs(_in_stance_frame(desired - reach, stance)[0]) > along_now + 1e-9:
                break
            left_over = float(np.hypot(*(desired - reach)))
            if later_best is None or left_over < later_best[0] - 1e-9:
                later_best = (left_over, -later, reach)
            if left_over <= params.retime_residual_m:
                break
            k += 1
        if later_best is None:
            return earlier_best
        residual = params.retime_residual_m
        if later_best[0] <= residual and earlier_best[0] <= residual:
            return later_best if -later_best[1] < earlier_best[1] else earlier_best
        return later_best if later_best[0] < earlier_best[0] - 1e-9 else earlier_best

    def touchdown(
        self,
        time_s: float,
        plan: FootstepPlan,
        foothold_index: int,
        sole_xy_m: NDArray[np.float64],
        swing: SwingTrajectory | None = None,
        foot_force_z_n: float = math.inf,
        sole_height_m: float = 0.0,
    ) -> Adjustment | None:
        """Once per foothold, when its foot is down (early in the swing, or at the start of the
        next step): if the foot was sent elsewhere by a prediction, or it stands more than the
        dead band from its foothold, that foothold and all later ones move to where it is, so that
        the stance foot is held where it stands. ``swing``: the swing still under way, re-planned to
        end at the foot (with ``hold_landed_foot``, held at it). A foot carrying no more than
        ``contact_force_n`` is not down yet (a late foot, read mid-air): nothing happens until
        it is; nor, with ``contact_height_m``, is a foot whose lowest sole corner
        (``sole_height_m`` above the other sole's) is higher than that."""
        if foothold_index in self._landed or foothold_index >= len(plan.footholds):
            return None
        if not self.is_down(foot_force_z_n, sole_height_m):
            return None
        self._landed.add(foothold_index)
        hold = plan.footholds[foothold_index]
        error = np.asarray(sole_xy_m, dtype=float)[0:2] - np.asarray(hold.position_xy_m)
        size = math.hypot(float(error[0]), float(error[1]))
        band = self.params.dead_band_m
        if self.params.landing_dead_band_m is not None:
            band = self.params.landing_dead_band_m
        if size <= 1e-9 or (foothold_index not in self._moved and size <= band):
            return None
        footholds = translated_footholds(plan.footholds, foothold_index, error)
        landing = footholds[foothold_index]
        new_swing = None
        time_left = 0.0
        if swing is not None and swing.end_time_s > time_s:
            time_left = swing.end_time_s - time_s
            end = np.array([*landing.position_xy_m, landing.yaw_rad])
            if self.params.hold_landed_foot:
                new_swing = held_swing(swing, time_s, end)
            else:
                new_swing = replanned_swing(swing, time_s, end, self.params.landed_swing_settle_s)
        return self._record(
            "landed",
            time_s,
            foothold_index - 1,
            replanned(plan, footholds),
            new_swing,
            np.asarray(landing.position_xy_m),
            time_left,
            error,
        )

    def is_down(self, foot_force_z_n: float, sole_height_m: float) -> bool:
        """Whether a foot is on the ground: its ankle force is over ``contact_force_n`` and, with
        ``contact_height_m``, the lowest corner of its sole is no higher than that above the
        other sole's (``sole_height_m``, estimated). The force alone also reads a foot's inertia."""
        params = self.params
        if foot_force_z_n <= params.contact_force_n:
            return False
        return params.contact_height_m is None or sole_height_m <= params.contact_height_m

    def landing_was_moved(self, foothold_index: int) -> bool:
        """Whether a prediction moved the foothold ``foothold_index`` (the double support after
        it, and the final stand after a moved last landing, then keep both feet loaded,
        ``min_double_support_load``)."""
        return foothold_index in self._moved

    @property
    def wants_extra_steps(self) -> bool:
        """Whether end-of-walk extra steps may still be added."""
        params = self.params
        return params.predict and self.extra_steps_added + 2 <= params.max_extra_steps

    def final_stand(
        self,
        time_s: float,
        plan: FootstepPlan,
        cp_xy_m: NDArray[np.float64],
        support: SupportPolygon,
        com_ref_xy_m: NDArray[np.float64],
        com_m: NDArray[np.float64] | None = None,
        foot_force_z_n: tuple[float, float] = (math.inf, math.inf),
    ) -> Adjustment | None:
        """In the final stand: a new short walk (a capture step and a closing step) once the CP
        has stayed more than ``extra_step_trigger_m`` outside ``support`` (the controller's
        polygon of both feet) for ``extra_step_confirm_s`` and runs away, else None (the trigger's
        conditions are in :mod:`walker_sim.control.extra_steps`). ``com_ref_xy_m``: the CoM
        reference now, where the new walk's CoM reference starts; ``com_m``: the measured CoM,
        for the reach limit; ``foot_force_z_n``: (left, right) normal forces."""
        params = self.params
        if not self.wants_extra_steps:
            return None
        if time_s - plan.segments[-1].start_time_s < plan.gait.double_support_s:
            # The weight is still moving onto both feet (the reference ZMP ramps over the
            # gait's double support): the law and the ankles may still bring the CP back.
            return None
        cx, cy = float(cp_xy_m[0]), float(cp_xy_m[1])
        px, py = support.project_point(cx, cy)
        outside = math.hypot(cx - px, cy - py)
        if outside <= params.extra_step_trigger_m:
            self._outside_since = None
            return None
        if self._outside_since is None:
            self._outside_since = time_s
            self._outside_first_m = outside
        if time_s - self._outside_since < params.extra_step_confirm_s - 1e-9:
            return None
        if min(foot_force_z_n) < params.contact_force_n:
            # A foot is tipping or bouncing: the CP estimate anchored on the feet is not to be
            # trusted (as in :meth:`update`); wait until both carry weight.
            return None
        if outside <= self._outside_first_m + params.extra_step_growth_m:
            # Not running away (yet): a CP that left the polygon at touchdown and is coming back,
            # held by the part of the sole beyond the controller's ZMP margin.
            return None
        self._outside_since = None
        n = plan.gait.steps
        feet = (plan.footholds[n], plan.footholds[n + 1])
        near = min(range(2), key=lambda i: math.dist(feet[i].position_xy_m, (cx, cy)))
        stance, swinging = feet[near], feet[1 - near]
        length, width = (
            (plan.gait.foot_length_m, plan.gait.foot_width_m)
            if self.sole_size_m is None
            else self.sole_size_m
        )
        sole = SupportPolygon.from_vertices(
            foot_rectangle_xy_m(stance.position_xy_m, length, width, stance.yaw_rad)
        )
        cp = np.array([cx, cy])
        lift_off, desired = capture_prediction_xy_m(
            cp,
            support,
            sole,
            self.omega,
            params.extra_step_transfer_s,
            params.extra_step_swing_s,
        )
        p_swing = np.array(sole.project_point(float(lift_off[0]), float(lift_off[1])))
        current = np.asarray(swinging.position_xy_m, dtype=float)
        time_left = params.extra_step_transfer_s + params.extra_step_swing_s
        landing = self._reachable(
            desired, current, com_m, cp, p_swing, stance, swinging.side, time_left
        )
        recovery = recovery_plan(
            plan,
            time_s,
            stance,
            swinging,
            (float(landing[0]), float(landing[1])),
            (cx, cy),
            (float(com_ref_xy_m[0]), float(com_ref_xy_m[1])),
            params.extra_step_transfer_s,
            params.extra_step_swing_s,
        )
        self.extra_steps_added += 2
        # The new walk numbers its steps and footholds afresh.
        self._step = -1
        self._active = False
        self._moved.clear()
        self._landed.clear()
        return self._record(
            "extra", time_s, 1, recovery, None, landing, time_left, landing - current
        )

    def _record(
        self,
        kind: Literal["predicted", "landed", "extra"],
        time_s: float,
        step_index: int,
        plan: FootstepPlan,
        swing: SwingTrajectory | None,
        landing_xy_m: NDArray[np.float64],
        time_left_s: float,
        moved_xy_m: NDArray[np.float64],
    ) -> Adjustment:
        moved = (
            landing_xy_m - self._original_landing
            if step_index == self._step
            else 0.0 * landing_xy_m
        )
        adjustment = Adjustment(
            kind=kind,
            time_s=time_s,
            step_index=step_index,
            plan=plan,
            swing=swing,
            landing_xy_m=(float(landing_xy_m[0]), float(landing_xy_m[1])),
            offset_from_original_xy_m=(float(moved[0]), float(moved[1])),
            time_left_s=time_left_s,
            moved_xy_m=(float(moved_xy_m[0]), float(moved_xy_m[1])),
            earlier_s=(
                self._planned_duration_s - plan.segments[step_index].duration_s
                if step_index == self._step
                else 0.0
            ),
        )
        self.adjustments.append(adjustment)
        return adjustment
