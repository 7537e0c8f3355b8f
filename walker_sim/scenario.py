"""Scenario files: strict, typed, frozen configuration read from YAML.

A scenario names the model (`lipm` or `walker`), the gait, the capture-point law per axis, the
pushes, the fall criteria and the expected outcome. Unknown keys are errors; every error names
``file:line:column``, the key path and what was expected, and suggests the nearest valid key.

Defaults live here, once. The gait and law defaults are those of the paper's LIPM experiment
(Tian & Zhao, Sec. IV.A); the full-body scenarios set the robot experiment's values (Sec. IV.B).
"""

from __future__ import annotations

import difflib
import functools
import math
import types
import typing
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal, NoReturn, Union

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    model_validator,
)
from ruamel.yaml import YAML
from ruamel.yaml.comments import CommentedMap, CommentedSeq
from ruamel.yaml.error import MarkedYAMLError, YAMLError

from walker_sim.errors import ScenarioError

PositiveFloat = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]
NonNegativeFloat = Annotated[float, Field(ge=0.0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
#: ``controller.zmp_stiffness_per_s2`` [1/s^2] (a sweep's controller choice takes the same).
ShiftStiffness = Annotated[float, Field(ge=0.0, le=1000.0, allow_inf_nan=False)]
Vector3 = tuple[FiniteFloat, FiniteFloat, FiniteFloat]
Vector2 = tuple[FiniteFloat, FiniteFloat]


class StrictModel(BaseModel):
    """Frozen, unknown keys forbidden, strict types (no bool as a number, no "0.2" as a float,
    no "yes" as true); sequences come as tuples (`_to_plain`, `validation_input`)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True, validate_default=True)


class GaitConfig(StrictModel):
    """Footstep plan: N steps forward and a stop (defaults: the paper's LIPM experiment)."""

    steps: Annotated[int, Field(ge=1, le=200)] = 6
    step_length_m: Annotated[float, Field(ge=-0.6, le=0.6, allow_inf_nan=False)] = 0.3
    step_width_m: Annotated[float, Field(gt=0.0, le=0.6, allow_inf_nan=False)] = 0.2
    step_period_s: Annotated[float, Field(gt=0.05, le=10.0, allow_inf_nan=False)] = 0.8
    double_support_s: Annotated[float, Field(ge=0.0, le=5.0, allow_inf_nan=False)] = 0.0
    initial_double_support_s: Annotated[float, Field(gt=0.0, le=20.0, allow_inf_nan=False)] = 0.8
    final_stand_s: Annotated[float, Field(gt=0.0, le=60.0, allow_inf_nan=False)] = 4.0
    first_support: Literal["right", "left"] = "right"
    origin_xy_m: Vector2 = (0.0, 0.0)
    swing_height_m: Annotated[float, Field(gt=0.0, le=0.3, allow_inf_nan=False)] = 0.05

    @model_validator(mode="after")
    def _double_support_fits(self) -> GaitConfig:
        if self.double_support_s >= self.step_period_s:
            raise ValueError(
                f"double_support_s ({self.double_support_s}) must be shorter than "
                f"step_period_s ({self.step_period_s})"
            )
        return self


LawName = Literal["cps", "cpt", "ecps", "ecpt", "open_loop"]


class LawConfig(StrictModel):
    """One axis's capture-point law (eqs. 8, 14, 17 of Tian & Zhao; open loop: p = p_ref)."""

    law: LawName
    k: Annotated[float, Field(gt=1.0, le=20.0, allow_inf_nan=False)] = 3.0
    dt_step_fraction: Annotated[float, Field(gt=0.0, le=20.0, allow_inf_nan=False)] | None = None
    form: Literal["exact", "paper_approx"] = "exact"
    xi0: Literal["planned", "measured"] = "planned"

    @model_validator(mode="after")
    def _form_only_for_ecp(self) -> LawConfig:
        if self.form == "paper_approx" and self.law not in ("ecps", "ecpt"):
            raise ValueError(
                f"form 'paper_approx' (eqs. 15/19) exists only for ecps and ecpt, not {self.law!r}"
            )
        if self.dt_step_fraction is not None and self.law not in ("cpt", "ecpt"):
            raise ValueError(
                f"dt_step_fraction sets the constant dT of cpt/ecpt; {self.law!r} takes its dT "
                "from the step timing"
            )
        return self


class StepAdjustmentConfig(StrictModel):
    """Online step adjustment (full-body model; not in the paper, off by default): when the CP
    error cannot be absorbed within the current support, the next footstep (and every later one)
    moves by the predicted end-of-step CP error (walker_sim.control.step_adjustment)."""

    enabled: bool = False
    max_step_length_m: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] = 0.35
    """Largest distance of the landing foot ahead of the stance foot (its frame; behind it too
    when max_step_backward_m is null). With the hip 0.77 m high on 0.70 m legs a foot reaches
    about 0.2 m from under its hip: 0.45 m steps landed up to 0.3 s late; 0.35 m lost none of the
    push_recovery walks that 0.45 m kept."""
    max_step_backward_m: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] | None = 0.15
    """Largest distance of the landing foot behind the stance foot (null: max_step_length_m, as
    before stop 25). In two traced held-out walks, a foot sent 0.22 m back struck the ground
    0.25 m short of its target and one sent 0.35 m back touched down 0.37 s early; with 0.15 m
    the held-out sets lost none and kept 3 more of 240 (docs/step_adjustment.md, "A shorter
    backward step")."""
    max_reach_from_com_m: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] | None = 0.15
    """Largest distance of the landing foot ahead of or behind the CoM that the LIPM predicts at
    touchdown (along the stance foot; null: no such limit). Nominal steps land 0.125 m ahead of
    the CoM with the knee near straight; a forward-adjusted foot sent 0.24 m ahead could not reach
    the ground and landed 0.26 s late."""
    max_step_width_m: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] = 0.40
    """Largest lateral distance between the stance foot and the landing foot. After a 0.45 m step
    the trailing leg ran out of reach in the next double support (knee straight, ankle roll at
    its 0.4 rad limit) with the CoM still 0.09 m inside the new stance foot, where single support
    wants it about 0.06 m inside: 0.40 m leaves it room (docs/step_adjustment.md)."""
    min_step_width_m: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] = 0.18
    """Smallest lateral distance, to the swing foot's own side (the legs never cross)."""
    min_swing_time_left_s: Annotated[float, Field(ge=0.0, le=5.0, allow_inf_nan=False)] = 0.10
    """The landing point is frozen when less swing time than this is left."""
    max_swing_time_left_s: Annotated[float, Field(gt=0.0, le=5.0, allow_inf_nan=False)] = 0.45
    """No adjustment earlier in the swing than this before touchdown: the prediction multiplies
    the CP error by e^(omega t_left), which turns estimator noise into decimetres early on."""
    dead_band_m: Annotated[float, Field(ge=0.0, le=0.5, allow_inf_nan=False)] = 0.04
    """A predicted landing offset up to this size leaves the step where it was planned."""
    tilt_clearance: bool = False
    """A re-planned swing holds the lowest corner of its sole at the clearance (60 % of the swing
    height), from the swing sole's measured tilt, instead of its centre. Under a backward push
    the body and the swing foot pitch back together, and a heel held at the centre's clearance
    struck the lawn while the foot still moved back (docs/step_adjustment.md, "A tilted swing
    foot"). Off by default: on the held-out pushes it keeps 2 walks that stepping lost and loses
    1 other, and it moves results of the push-recovery scenarios both ways."""
    hold_landed_foot: bool = False
    """A foot that is down early (it carries 30 N in the second half of its swing) is held where
    it stands, on the ground and at rest, for the rest of its swing, instead of that rest being
    re-planned to its landing point like a swing in the air (up to 60 % of the swing height and
    down again in what is left). Only with `enabled` (fixed footholds, whose landings
    touchdown_replan_m re-anchors, keep that re-plan). Off by default: on the held-out pushes it
    moves about as many walks up as down (docs/step_adjustment.md, "A foot held where it lands
    early")."""
    adapt_timing: bool = True
    """Also land earlier than planned when the reach limits leave the landing point more than
    2 cm short of where the CP asks for it (step timing adaptation; false: the plan's timing)."""
    max_later_touchdown_s: Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)] = 0.0
    """With `adapt_timing`, a step whose landing the width limit holds in (the CP asks for one
    across it, toward the stance foot; the legs never cross) may also land up to this much later
    than planned, when that leaves less of the landing point out of reach (0: earlier only): the
    ZMP on the stance sole's outer edge carries a CP inside that edge toward the held-in foot for
    as long as it stands. Off by default (docs/step_adjustment.md, "A later touchdown")."""
    min_retimed_time_left_s: Annotated[float, Field(ge=0.0, le=5.0, allow_inf_nan=False)] = 0.20
    """An earlier touchdown is never less than this far ahead."""
    max_swing_speed_m_s: Annotated[float, Field(gt=0.0, le=10.0, allow_inf_nan=False)] = 1.0
    """Nor so early that the swing foot must average more than this to its landing point."""
    max_replanned_swing_speed_m_s: (
        Annotated[float, Field(gt=0.0, le=20.0, allow_inf_nan=False)] | None
    ) = 2.0
    """A predicted move is cut short where the re-planned swing would move the foot faster than
    this (the peak horizontal speed of the swing reference, from its current position, velocity
    and acceleration; null: no limit). A nominal swing peaks at 1.1 m/s. Without the limit a
    foot sent 0.4 m back in the last 0.2 s of its swing struck the ground 0.23 m short of its
    target and the robot fell (docs/step_adjustment.md, "A speed limit on re-planned swings")."""
    min_double_support_load: Annotated[float, Field(ge=0.0, lt=0.5, allow_inf_nan=False)] = 0.15
    """In the double support after a landing that a prediction moved, each foot carries at least
    this share of the weight (the desired ZMP is kept between the feet; 0: not at all). Without
    it CPT, whose gain is about 5, put the ZMP on the trailing foot after a wide landing, the new
    foot lifted, and 6 of 12 lateral pushes that the ankle alone survives fell; with it forward
    thresholds with stepping drop in some cells (docs/step_adjustment.md)."""
    final_stand_load_share: bool = True
    """The same share in the final stand after a moved last landing, while the measured CP lies
    between the shares (a CP beyond them needs the ZMP beyond it, and the bound gives way).
    Without it CPT rocked from foot to foot for the whole final stand after a pushed last step."""
    step_load_share_gives_way: bool = False
    """In a step's double support after a moved landing, the share gives way as in the final
    stand to a measured CP beyond the shares. Pushed toward the swinging foot, a landed step's
    CP ran on past the new foot's outer edge while the share held the ZMP short of it, and the
    walk fell where fixed footholds stay up (docs/step_adjustment.md, "The load share in a
    step's double support"). Off by default: on the held-out pushes stepping loses 5 walks that
    fixed footholds keep instead of 8, but 2 of the 48 IHMC-style lateral pushes toward the
    stance foot and 3 shipped stepping walks that stay up fall with it."""
    swing_descent_s: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] | None = None
    """A swing re-planned by a prediction comes down over at least this long, starting while the
    foot still moves to its new landing point (e.g. 0.15: a peak of 0.38 m/s from the 3 cm
    clearance), instead of straight down in its last 0.05 s (1.1 m/s; null, the default).
    In traced walks the abrupt descent made the foot's ankle sensor read 30-60 N in the air, and
    the foot was taken for landed there (corrected at stop 38: it had not touched; see
    `contact_height_m`); with 0.15 it lands once, but a robot leaning onto the lower foot strikes
    early, and on the held-out pushes it keeps as many walks up as the default
    (docs/step_adjustment.md, "A slower descent of re-planned swings"). Off by default."""
    contact_height_m: Annotated[float, Field(gt=0.0, le=0.1, allow_inf_nan=False)] | None = None
    """A foot counts as down for step adjustment only if its ankle force is over 30 N and the
    estimated lowest corner of its sole is within this height of the other sole's lowest corner
    [m] (null: the force alone; e.g. 0.02). The ankle F/T sensor also reads the foot's own
    inertia: a foot brought down hard by a re-planned swing read 30-60 N while 3.5 cm up, and
    was taken for landed there (docs/step_adjustment.md, "Landing read from the force
    alone")."""
    late_foot_reach_m_s: Annotated[float, Field(gt=0.0, le=2.0, allow_inf_nan=False)] | None = None
    """A foot that is not down when its swing ends keeps reaching down at this speed [m/s]
    (e.g. 0.2): its IK target goes below the ground, up to `late_foot_reach_max_m`, until the
    foot is down, and comes back to the ground over 0.2 s. The IK runs upright, and a leaning
    robot's swing foot hung 1-3 cm above the ground for up to 0.27 s after its swing ended
    (docs/step_adjustment.md, "A late foot reaches down"). Null (the default): it stays at the
    ground."""
    late_foot_reach_max_m: Annotated[float, Field(gt=0.0, le=0.1, allow_inf_nan=False)] = 0.04
    """How far below the ground a late foot's target may go [m] (with `late_foot_reach_m_s`)."""
    late_foot_reach_only_falling_away: bool = False
    """With `late_foot_reach_m_s`: reach only for a late foot whose measured CP, when its swing
    ends, lies beyond the other sole's centre on the side away from it (the robot falls over its
    stance foot; false: every late foot reaches)."""
    swing_lift_gain: Annotated[float, Field(gt=0.0, le=20.0, allow_inf_nan=False)] | None = None
    """A swing foot whose estimated lowest sole corner is below its reference height (above the
    stance sole's lowest corner) has its IK target raised by this gain times the shortfall, at
    most `swing_lift_max_m`, never lowered, fading out as the reference comes down (e.g. 2).
    The IK runs upright, and a leaning robot's swing leg carries the foot down: in held-out
    walks that stepping lost, the swing foot struck the ground in mid swing 2-5 cm before its
    re-planned reference came down (docs/step_adjustment.md, "A swing foot lifted by its
    shortfall"). Only with `enabled`. Null (the default): the target is the reference. Off by
    default: on the held-out pushes it keeps 4 of the 9 walks that stepping loses against
    fixed footholds and loses 4 others, and one IHMC-style lateral CPT push toward the swinging
    foot and one shipped stepping walk that stay up fall with it."""
    swing_lift_max_m: Annotated[float, Field(gt=0.0, le=0.1, allow_inf_nan=False)] = 0.05
    """The largest lift of a swing foot's target [m] (with `swing_lift_gain`)."""
    max_extra_steps: Annotated[int, Field(ge=0, le=20, multiple_of=2)] = 0
    """End of the walk (needs `enabled`): when the CP runs away outside the final support, add a
    capture step towards it and a step that brings the other foot beside (two steps each time),
    at most this many steps in all (an even number; 0: the walk ends with its planned steps)."""

    @model_validator(mode="after")
    def _widths_ordered(self) -> StepAdjustmentConfig:
        if self.min_step_width_m > self.max_step_width_m:
            raise ValueError(
                f"min_step_width_m ({self.min_step_width_m}) must not exceed "
                f"max_step_width_m ({self.max_step_width_m})"
            )
        fields = type(self).model_fields
        for limit, switch, what in (
            ("late_foot_reach_max_m", "late_foot_reach_m_s", "the reach is off without its speed"),
            ("swing_lift_max_m", "swing_lift_gain", "the lift is off without its gain"),
            (
                "late_foot_reach_only_falling_away",
                "late_foot_reach_m_s",
                "the reach is off without its speed",
            ),
        ):
            # A limit at its default is no error: sweep cases write out their whole block.
            value = getattr(self, limit)
            if getattr(self, switch) is None and value != fields[limit].default:
                raise ValueError(f"{limit} ({value}) needs {switch} ({what})")
        if self.max_extra_steps and not self.enabled:
            raise ValueError(
                f"max_extra_steps ({self.max_extra_steps}) needs enabled: true (the extra steps "
                "are part of the online step adjustment)"
            )
        return self


class ControllerConfig(StrictModel):
    """The law per axis, as in the paper's robot experiment (open loop in x, CPT/eCPT in y)."""

    sagittal: LawConfig = LawConfig(law="ecps")
    lateral: LawConfig = LawConfig(law="ecps")
    zmp_gain: Annotated[float, Field(ge=0.0, le=1000.0, allow_inf_nan=False)] = 1.0
    """k_f m of the position-based ZMP control, eq. (9) (full-body model only)."""
    zmp_damping_per_s: Annotated[float, Field(ge=0.0, le=1000.0, allow_inf_nan=False)] = 8.0
    """Damping D of the eq. (9) CoM shift, ẍ_d gets −D ẋ_d (our addition; see zmp_control)."""
    zmp_stiffness_per_s2: ShiftStiffness = 0.0
    """Stiffness K of the eq. (9) CoM shift, ẍ_d gets −K x_d: the shift forgets at about K/D
    per second what a push wound into it (full-body model only; our addition, off by default;
    see zmp_control and README "eq. (9) with damping")."""
    zmp_saturation_anti_windup: bool | None = None
    """While the measured CP is outside the controller's support polygon, eq. (9) counts a
    measured ZMP between the applied (projected) ZMP and the law's own as on target, instead of
    driving it back inside the ZMP margin (full-body model only; our addition; see
    zmp_control). null, the default: on with step adjustment, on each axis whose law is not
    CPT, and off with fixed footholds (the paper's experiments); true / false: on / off on both
    axes whatever the laws (docs/step_adjustment.md, "An anti-windup for eq. (9)")."""
    zmp_margin_m: Annotated[float, Field(ge=0.0, le=0.05, allow_inf_nan=False)] = 0.03
    """Project the desired ZMP this far inside each sole's edges (full-body model; 0: the edge)."""
    step_adjustment: StepAdjustmentConfig = StepAdjustmentConfig()
    touchdown_replan_m: Annotated[float, Field(gt=0.0, le=0.5, allow_inf_nan=False)] | None = 0.03
    """Full body: a foot that lands farther than this from its planned foothold moves the rest of
    the plan with it (the plan follows the feet; without it foot placement errors add up, and a
    10-step CPT walk ended 7 cm behind its plan and fell; 1 cm made eCPT on the lawn fall, 3 cm
    kept all eight 10-step walks up). null: the paper's fixed plan."""


class LipmConfig(StrictModel):
    """The point-mass model of the paper's Sec. IV.A."""

    mass_kg: Annotated[float, Field(gt=0.0, le=1000.0, allow_inf_nan=False)] = 40.0
    com_height_m: Annotated[float, Field(gt=0.05, le=5.0, allow_inf_nan=False)] = 0.8
    gravity_m_s2: Annotated[float, Field(gt=0.0, le=100.0, allow_inf_nan=False)] = 9.81
    foot_length_m: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] = 0.19
    foot_width_m: Annotated[float, Field(gt=0.0, le=1.0, allow_inf_nan=False)] = 0.14
    control_period_s: Annotated[float, Field(gt=1e-5, le=0.1, allow_inf_nan=False)] = 0.001
    zmp_lag_s: NonNegativeFloat = 0.0
    """First-order lag of the applied ZMP behind the commanded one (0: none)."""


class GroundConfig(StrictModel):
    """Ground contact preset: `rigid`, or `lawn` (soft, damped, higher friction)."""

    kind: Literal["rigid", "lawn"] = "rigid"
    roughness_m: Annotated[float, Field(ge=0.0, le=0.03, allow_inf_nan=False)] = 0.0
    """Peak-to-peak height of a seeded uneven height field (0: flat)."""


class WalkerConfig(StrictModel):
    """The full-body Walker in MuJoCo."""

    mjcf: str | None = None
    """Robot MJCF; relative paths are taken from the scenario file's folder. None: shipped model."""
    physics_timestep_s: Annotated[float, Field(gt=1e-5, le=0.001, allow_inf_nan=False)] = 0.001
    control_period_s: Annotated[float, Field(gt=1e-5, le=0.02, allow_inf_nan=False)] = 0.001
    """Control period: estimator, CP law, eq. (9) and the IK all run once per period, with the
    physics stepped in between and the servo targets moving linearly from the last command to
    the new one. Every shipped result is at 1 ms; longer periods run faster and change outcomes
    (README, Speed)."""
    ik_period_s: Annotated[float, Field(gt=1e-5, le=0.02, allow_inf_nan=False)] | None = None
    """Whole-body IK (and gravity feedforward) period, a whole multiple of control_period_s;
    the joint targets move linearly between solves. None: every control period, which is what
    every shipped result uses; longer periods run faster and change outcomes (README, Speed)."""
    state_source: Literal["estimate", "ground_truth"] = "estimate"
    ik_solver: str = "osqp"
    gravity_feedforward: bool = True
    """Add the static gravity torques / servo stiffness to the joint targets (removes the sag)."""
    double_support_zmp: Literal["linear", "step"] = "linear"
    """Reference ZMP in double support: moving linearly to the new foot (continuous double
    support), or jumping there at touchdown as in the paper's plan (`step`)."""
    ground: GroundConfig = GroundConfig()

    @model_validator(mode="after")
    def _period_ratio(self) -> WalkerConfig:
        _whole_multiple(
            "control_period_s", self.control_period_s, "physics_timestep_s", self.physics_timestep_s
        )
        if self.ik_period_s is not None:
            _whole_multiple(
                "ik_period_s", self.ik_period_s, "control_period_s", self.control_period_s
            )
        return self

    @property
    def ik_every_ticks(self) -> int:
        """Control periods per IK solve."""
        if self.ik_period_s is None:
            return 1
        return round(self.ik_period_s / self.control_period_s)


def _whole_multiple(name: str, value_s: float, unit_name: str, unit_s: float) -> None:
    """Raise ValueError unless ``value_s`` is a whole multiple (>= 1) of ``unit_s``."""
    ratio = value_s / unit_s
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise ValueError(
            f"{name} ({value_s}) must be a whole multiple of {unit_name} ({unit_s}); "
            f"the ratio is {ratio:.6g}"
        )


class PushStart(StrictModel):
    """When a push starts: at a time, or at a step (1-based) and a phase of its single support."""

    time_s: NonNegativeFloat | None = None
    step: Annotated[int, Field(ge=1, le=200)] | None = None
    phase: Annotated[float, Field(ge=0.0, lt=1.0, allow_inf_nan=False)] | None = None

    @model_validator(mode="after")
    def _one_way(self) -> PushStart:
        by_time = self.time_s is not None
        by_step = self.step is not None or self.phase is not None
        if by_time == by_step:
            raise ValueError("give either time_s, or step and phase")
        if by_step and (self.step is None or self.phase is None):
            raise ValueError("a push started by step needs both step and phase")
        return self


class PushConfig(StrictModel):
    """A constant force in the world frame on a body, at a point given in that body's frame."""

    force_n: Vector3
    duration_s: Annotated[float, Field(gt=0.0, le=60.0, allow_inf_nan=False)]
    start: PushStart
    body: str = "pelvis"
    point_in_body_m: Vector3 = (0.0, 0.0, 0.0)
    random_direction: bool = False
    """Turn force_n's horizontal part to a direction drawn uniformly from the scenario's seed (and
    the push's index); its magnitude and the vertical part are kept. The push event logs the force
    actually applied."""


class FallConfig(StrictModel):
    """What counts as a fall (and, for a finished walk, as arriving)."""

    cp_error_m: PositiveFloat = 0.5
    """LIPM: |xi - xi_ref| beyond this at any time is a fall."""
    pelvis_min_height_m: PositiveFloat = 0.45
    torso_tilt_max_rad: Annotated[float, Field(gt=0.0, le=math.pi, allow_inf_nan=False)] = 0.6
    final_position_tolerance_m: PositiveFloat = 0.05
    end_cp_outside_max_m: NonNegativeFloat | None = 0.02
    """Walker: a walk that ends with the true CP farther than this outside both soles
    is still falling, and counts as a fall at the end of the run (null: not checked)."""


class MetricBound(StrictModel):
    min: FiniteFloat | None = None
    max: FiniteFloat | None = None


MetricName = Literal[
    "max_cp_error_m",
    "rms_cp_error_m",
    "final_position_error_m",
    "peak_zmp_adjustment_m",
    "rms_zmp_adjustment_m",
    "zmp_saturated_time_s",
    "min_zmp_margin_m",
    "final_com_speed_m_s",
    "max_touchdown_delay_s",
    "mean_touchdown_delay_s",
]
METRIC_NAMES: tuple[str, ...] = typing.get_args(MetricName)


class ExpectConfig(StrictModel):
    """The outcome the scenario expects; a run passes when its outcome matches."""

    fall: bool
    captured: bool | None = None
    """LIPM: CP inside the final support and the CoM at rest 4 s after the last touchdown."""
    arrived: bool | None = None
    """Full body: the pelvis ends within fall.final_position_tolerance_m of the planned stop."""
    metrics: dict[MetricName, MetricBound] = {}


LogContent = Literal["joints", "ik", "wrenches", "contacts", "estimator"]


class LogConfig(StrictModel):
    """What a run records to its MCAP log, and how often."""

    rate_hz: Annotated[float, Field(gt=0.0, le=1000.0, allow_inf_nan=False)] = 100.0
    content: tuple[LogContent, ...] = ()


class Scenario(StrictModel):
    """One runnable scenario."""

    name: Annotated[str, Field(min_length=1, max_length=200, pattern=r"^[A-Za-z0-9_.\-]+$")]
    description: str = ""
    model: Literal["lipm", "walker"]
    seed: Annotated[int, Field(ge=0, le=2**32 - 1)] = 0
    gait: GaitConfig = GaitConfig()
    controller: ControllerConfig = ControllerConfig()
    lipm: LipmConfig = LipmConfig()
    walker: WalkerConfig = WalkerConfig()
    pushes: tuple[PushConfig, ...] = ()
    fall: FallConfig = FallConfig()
    expect: ExpectConfig
    log: LogConfig = LogConfig()


_RUN_END_RULE = {
    "walker": "initial_double_support_s + steps x step_period_s + final_stand_s",
    "lipm": "the last touchdown, initial_double_support_s + steps x step_period_s, plus the "
    "longer of final_stand_s and the capture check's capture_time_s",
}


def _run_end_s(scenario: Scenario) -> float:
    """When a run of the scenario ends, extra steps aside: the plan's end; the LIPM runs on to
    its capture check, ``capture_time_s`` after the last touchdown, when that comes later."""
    gait = scenario.gait
    last_touchdown_s = gait.initial_double_support_s + gait.steps * gait.step_period_s
    if scenario.model == "walker":
        return last_touchdown_s + gait.final_stand_s
    from walker_sim.lipm.simulator import LipmParams

    return last_touchdown_s + max(gait.final_stand_s, LipmParams().capture_time_s)


def _cross_field_errors(scenario: Scenario) -> list[tuple[tuple[str | int, ...], str]]:
    """Checks across sections, reported at the key that is wrong."""
    errors: list[tuple[tuple[str | int, ...], str]] = []
    if scenario.model != "walker" and scenario.controller.step_adjustment.enabled:
        errors.append(
            (
                ("controller", "step_adjustment", "enabled"),
                f"step adjustment needs model: walker, not {scenario.model!r}",
            )
        )
    other = "lipm" if scenario.model == "walker" else "walker"
    if other in scenario.model_fields_set:
        errors.append(
            (
                (other,),
                f"the {other} section applies to model: {other}; this is model: {scenario.model}",
            )
        )
    if scenario.model == "lipm":
        errors.extend(
            (("pushes", i, key), f"a LIPM push acts on the point mass; {key} is for model: walker")
            for i, push in enumerate(scenario.pushes)
            for key in ("body", "point_in_body_m")
            if key in push.model_fields_set
        )
    end_s = _run_end_s(scenario)
    for i, push in enumerate(scenario.pushes):
        if push.start.time_s is not None and push.start.time_s >= end_s:
            errors.append(
                (
                    ("pushes", i, "start", "time_s"),
                    f"the push starts at {push.start.time_s} s, when the run is over: it ends at "
                    f"{end_s:g} s ({_RUN_END_RULE[scenario.model]})",
                )
            )
        if push.start.step is not None and push.start.step > scenario.gait.steps:
            errors.append(
                (
                    ("pushes", i, "start", "step"),
                    f"step {push.start.step} does not exist; the gait has "
                    f"{scenario.gait.steps} steps",
                )
            )
    return errors


@dataclass(frozen=True)
class LoadedScenario:
    """A validated scenario and where it came from."""

    scenario: Scenario
    path: Path | None
    text: str

    def mjcf_path(self) -> Path | None:
        """The robot file of ``walker.mjcf``, relative to the scenario's folder; None: shipped."""
        mjcf = self.scenario.walker.mjcf
        if mjcf is None:
            return None
        path = Path(mjcf)
        if not path.is_absolute() and self.path is not None:
            path = self.path.parent / path
        return path


# ---------------------------------------------------------------------------------------------
# Loading with positions


def _yaml() -> YAML:
    yaml = YAML(typ="rt")
    yaml.allow_duplicate_keys = False
    return yaml


def _to_plain(node: Any, path: tuple[str | int, ...]) -> Any:
    """Round-trip YAML nodes to plain Python; anything exotic is an error at its key path."""
    if isinstance(node, Mapping):
        out: dict[str, Any] = {}
        for key, value in node.items():
            if not isinstance(key, str):
                raise _PlainError(path, f"keys must be strings, got {key!r}")
            out[key] = _to_plain(value, (*path, key))
        return out
    if isinstance(node, Sequence) and not isinstance(node, str):
        return tuple(_to_plain(item, (*path, i)) for i, item in enumerate(node))
    if node is None or isinstance(node, bool):
        return node
    if isinstance(node, int):
        return int(node)
    if isinstance(node, float):
        return float(node)
    if isinstance(node, str):
        return str(node)
    raise _PlainError(path, f"unsupported YAML value {node!r} of type {type(node).__name__}")


def validation_input(document: Any) -> Any:
    """A scenario built as Python data, as the strict models take it: lists as tuples, the
    form ``_to_plain`` gives a YAML file (a list is not a tuple in strict mode)."""
    if isinstance(document, Mapping):
        return {key: validation_input(value) for key, value in document.items()}
    if isinstance(document, list | tuple):
        return tuple(validation_input(item) for item in document)
    return document


class _PlainError(Exception):
    def __init__(self, path: tuple[str | int, ...], message: str) -> None:
        super().__init__(message)
        self.path = path
        self.message = message


def _position(root: Any, path: Sequence[str | int]) -> tuple[int, int] | None:
    """1-based (line, column) of the deepest node on `path` that exists in the YAML tree."""
    node = root
    best: tuple[int, int] | None = None
    if hasattr(node, "lc"):
        best = (node.lc.line + 1, node.lc.col + 1)
    for part in path:
        try:
            if isinstance(node, CommentedMap) and isinstance(part, str) and part in node:
                line, col = node.lc.key(part)
                best = (line + 1, col + 1)
                node = node[part]
            elif isinstance(node, CommentedSeq) and isinstance(part, int) and part < len(node):
                line, col = node.lc.item(part)
                best = (line + 1, col + 1)
                node = node[part]
            else:
                break
        except (KeyError, IndexError, TypeError, AttributeError):
            break
    return best


def _model_at(
    path: Sequence[str | int], root_model: type[BaseModel] = Scenario
) -> type[BaseModel] | None:
    """The pydantic model class that the mapping at `path` of a `root_model` document is
    validated against."""
    model: type[BaseModel] | None = root_model
    annotation: Any = None
    for part in path:
        if isinstance(part, int):
            if annotation is None:
                return None
            annotation = _element_type(annotation)
            model = _as_model(annotation)
            continue
        if model is None or part not in model.model_fields:
            return None
        annotation = model.model_fields[part].annotation
        model = _as_model(annotation)
    return model


def _unwrap(annotation: Any) -> list[Any]:
    origin = typing.get_origin(annotation)
    if origin is Annotated:
        return _unwrap(typing.get_args(annotation)[0])
    if origin in (Union, types.UnionType):
        out: list[Any] = []
        for arg in typing.get_args(annotation):
            out.extend(_unwrap(arg))
        return out
    return [annotation]


def _as_model(annotation: Any) -> type[BaseModel] | None:
    for candidate in _unwrap(annotation):
        if isinstance(candidate, type) and issubclass(candidate, BaseModel):
            return candidate
    return None


def _element_type(annotation: Any) -> Any:
    for candidate in _unwrap(annotation):
        args = typing.get_args(candidate)
        if typing.get_origin(candidate) in (tuple, list) and args:
            return args[0]
    return None


def format_loc(loc: Sequence[str | int]) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "(document)"


def nearest_key_hint(key: str, valid: Sequence[str]) -> str:
    """``"; did you mean 'x'?"`` for the valid key nearest a mistyped one, else ``""``."""
    close = difflib.get_close_matches(key, valid, n=1, cutoff=0.5)
    return f"; did you mean {close[0]!r}?" if close else ""


def _fixed_tuple_length(loc: Sequence[str | int], root_model: type[BaseModel]) -> int | None:
    """How many items the fixed-length tuple field at `loc` takes (None: not one)."""
    parent = _model_at(loc[:-1], root_model)
    if parent is None or not isinstance(loc[-1], str) or loc[-1] not in parent.model_fields:
        return None
    for candidate in _unwrap(parent.model_fields[loc[-1]].annotation):
        args = typing.get_args(candidate)
        if typing.get_origin(candidate) is tuple and args and Ellipsis not in args:
            return len(args)
    return None


def describe_error(
    error: Mapping[str, Any], root_model: type[BaseModel] = Scenario
) -> tuple[tuple[str | int, ...], str]:
    """Key path and message for one pydantic error of a `root_model` document (a scenario or
    a sweep spec), with the nearest valid key for typos."""
    loc = tuple(p for p in error["loc"] if isinstance(p, str | int))
    kind = error["type"]
    if kind == "extra_forbidden":
        parent = _model_at(loc[:-1], root_model)
        valid = sorted(parent.model_fields) if parent is not None else []
        key = str(loc[-1])
        return (
            loc,
            f"unknown key {key!r}{nearest_key_hint(key, valid)} (valid keys: {', '.join(valid)})",
        )
    if loc and loc[-1] == "[key]" and loc[:-2] == ("expect", "metrics"):
        key = str(loc[-2])
        hint = nearest_key_hint(key, METRIC_NAMES)
        return loc[:-1], f"unknown metric {key!r}{hint} (valid: {', '.join(METRIC_NAMES)})"
    if kind == "missing" and loc and isinstance(loc[-1], int) and isinstance(error["input"], tuple):
        got = error["input"]
        wanted = _fixed_tuple_length(loc[:-1], root_model)
        count = f"{wanted} items" if wanted is not None else f"more than {len(got)} items"
        return loc[:-1], f"expected {count}, got {len(got)}: {list(got)!r}"
    if kind == "too_long" and error.get("ctx", {}).get("field_type") == "Tuple":
        ctx = error["ctx"]
        return loc, f"expected {ctx['max_length']} items, got {ctx['actual_length']}"
    if kind == "missing":
        return loc, "required key is missing"
    message = str(error["msg"])
    if message.startswith("Value error, "):
        message = message[len("Value error, ") :]
    if (
        "input" in error
        and kind not in ("model_type",)
        and not isinstance(error["input"], dict | list | tuple)
    ):
        message += f" (got {error['input']!r})"
    return loc, message


def parse_scenario(text: str, source: str, default_name: str | None = None) -> Scenario:
    """Validate a scenario document; `source` names it in errors (a path or '<string>')."""
    try:
        root = _yaml().load(text)
    except MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark is not None else source
        problem = exc.problem or exc.context or "invalid YAML"
        raise ScenarioError(f"{where}: YAML syntax error: {problem}") from exc
    except YAMLError as exc:
        raise ScenarioError(f"{source}: YAML error: {exc}") from exc
    except RecursionError as exc:
        raise ScenarioError(f"{source}: YAML document nested too deeply") from exc
    if not isinstance(root, CommentedMap):
        raise ScenarioError(
            f"{source}:1:1: (document): expected a mapping of scenario keys "
            f"(name, model, gait, controller, pushes, expect, ...), got "
            f"{type(root).__name__ if root is not None else 'an empty document'}"
        )
    try:
        plain = _to_plain(root, ())
    except _PlainError as exc:
        pos = _position(root, exc.path)
        where = f"{source}:{pos[0]}:{pos[1]}" if pos else source
        raise ScenarioError(f"{where}: {format_loc(exc.path)}: {exc.message}") from None
    except RecursionError as exc:
        raise ScenarioError(f"{source}: YAML document nested too deeply") from exc
    if "name" not in plain and default_name is not None:
        plain["name"] = default_name
    try:
        scenario = Scenario.model_validate(plain)
    except ValidationError as exc:
        problems = [describe_error(error) for error in exc.errors()]
    else:
        problems = _cross_field_errors(scenario)
        if not problems:
            return scenario
    _raise_at(source, root, problems)


def located_problems(
    source: str, root: Any, problems: Sequence[tuple[tuple[str | int, ...], str]]
) -> str:
    """One ``file:line:col: key.path: message`` line per problem (positions from `root`, the
    round-trip YAML tree)."""
    lines = []
    for loc, message in problems:
        pos = _position(root, loc)
        where = f"{source}:{pos[0]}:{pos[1]}" if pos else source
        lines.append(f"{where}: {format_loc(loc)}: {message}")
    return "\n".join(lines)


def _raise_at(
    source: str, root: Any, problems: list[tuple[tuple[str | int, ...], str]]
) -> NoReturn:
    raise ScenarioError(located_problems(source, root, problems))


def load_scenario(path: Path) -> LoadedScenario:
    """Read and validate one scenario file, its robot model's body names included; the default
    name is the file's stem."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError as exc:
        raise ScenarioError(f"{path}: no such scenario file") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{path}: cannot read scenario file: {exc}") from exc
    scenario = parse_scenario(text, str(path), default_name=_safe_stem(path))
    loaded = LoadedScenario(scenario=scenario, path=path, text=text)
    problems = _model_errors(loaded)
    if problems:
        _raise_at(str(path), _yaml().load(text), problems)
    return loaded


@functools.cache
def model_body_names(mjcf_path: Path | None) -> tuple[str, ...]:
    """The bodies of a robot model (the shipped one for None), world body excepted."""
    import mujoco

    from walker_sim.robot.walker import default_mjcf_path

    model = mujoco.MjModel.from_xml_path(str(mjcf_path or default_mjcf_path()))
    return tuple(
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, i) for i in range(1, model.nbody)
    )


def _model_errors(loaded: LoadedScenario) -> list[tuple[tuple[str | int, ...], str]]:
    """A walker scenario's robot file, and the bodies its pushes name, checked before any run."""
    scenario = loaded.scenario
    if scenario.model != "walker":
        return []
    mjcf = loaded.mjcf_path()
    if mjcf is not None and not mjcf.is_file():
        return [(("walker", "mjcf"), f"no such robot model file: {mjcf}")]
    try:
        bodies = model_body_names(mjcf)
    except ValueError as exc:  # MuJoCo's compile errors
        return [(("walker", "mjcf"), f"cannot load the robot model {mjcf}: {exc}")]
    return [
        (("pushes", i, "body"), unknown_body_message(push.body, bodies))
        for i, push in enumerate(scenario.pushes)
        if push.body not in bodies
    ]


def unknown_body_message(body: str, bodies: Sequence[str]) -> str:
    """The error for a push on `body`, which the model (of `bodies`) does not have."""
    hint = nearest_key_hint(body, bodies)
    return f"no body {body!r} in the model{hint} (bodies: {', '.join(bodies)})"


def _safe_stem(path: Path) -> str:
    return "".join(c if c.isalnum() or c in "_.-" else "_" for c in path.stem) or "scenario"


def iter_scenario_files(paths: Sequence[Path]) -> Iterator[Path]:
    """Expand folders into their `*.yaml`/`*.yml` files (sorted); files pass through."""
    for path in paths:
        if path.is_dir():
            yield from sorted(p for p in path.rglob("*") if p.suffix in (".yaml", ".yml"))
        else:
            yield path


def json_schema() -> dict[str, Any]:
    """The JSON Schema of scenario files, for editors."""
    schema = Scenario.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "walker_sim scenario"
    return schema
