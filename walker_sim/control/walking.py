"""The walking controller of the full-body robot, one call per control tick (Fig. 8 of the paper).

state estimate → gait reference → CP law (outer loop) → projection onto the support polygon →
position-based ZMP control, eq. (9) (inner loop) → whole-body IK → joint position targets.

The IK runs in reference-integration mode: it integrates from its own previous output, so it is a
smooth kinematic reference generator that position servos can track; the balance feedback enters
upstream, as the CoM target shift of eq. (9) driven by the CP law's desired ZMP.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from walker_sim.control.continuous_ds import ContinuousDsReference
from walker_sim.control.estimator import StateEstimate
from walker_sim.control.gait_reference import GaitReference, GaitSample
from walker_sim.control.gravity_feedforward import GravityFeedforward
from walker_sim.control.late_foot_reach import LateFootReach
from walker_sim.control.step_adjustment import (
    REPLAN_CLEARANCE_FRACTION,
    Adjustment,
    StepAdjuster,
    StepAdjustmentParams,
    sole_corner_drop_m,
)
from walker_sim.control.swing_lift import SwingLiftParams, swing_lift_m
from walker_sim.control.zmp_control import ZmpController, saturation_target_xy_m
from walker_sim.core.capture_point import (
    LawSpec,
    desired_zmp,
    law_affine_gains,
    law_horizon_s,
    law_step_time_s,
)
from walker_sim.core.footsteps import FootstepPlan, Segment
from walker_sim.core.zmp import (
    SupportPolygon,
    clamp_load_share_xy_m,
    foot_rectangle_xy_m,
    load_share_bound_for_cp,
    share_along_xy,
)
from walker_sim.errors import InputError
from walker_sim.ik.walker_ik import WalkerIKParams, make_walker_ik
from walker_sim.ik.wbik import IntegrationMode
from walker_sim.robot.walker import FREE_NQ, WalkerModel


@dataclass(frozen=True)
class WalkingParams:
    """Settings of the walking controller (units in the names)."""

    com_height_m: float
    control_period_s: float
    swing_height_m: float
    zmp_gain: float
    law_x: LawSpec
    law_y: LawSpec
    ik_solver: str = "osqp"
    gravity_feedforward: bool = True
    double_support_zmp: str = "linear"  # "linear" (continuous DS) or "step" (the paper's jump)
    zmp_margin_m: float = 0.0  # the desired ZMP is projected this far inside each sole's edges
    zmp_damping_per_s: float = 8.0
    zmp_stiffness_per_s2: float = 0.0  # K of eq. (9)'s shift (0: a pure integral, the default)
    # Per axis (x, y): while the measured CP is outside the controller's polygon, eq. (9) takes a
    # measured ZMP between the applied (projected) ZMP and the law's own as on target, instead of
    # driving it back to the projection (False: the paper's point target, always).
    zmp_saturation_anti_windup: tuple[bool, bool] = (False, False)
    com_cost: float = 100.0
    foot_cost: float = 1000.0
    pelvis_cost: float = 10.0
    posture_cost: float = 1e-2
    step_adjustment: StepAdjustmentParams | None = None  # None: the paper's fixed footsteps
    # The IK (and the gravity feedforward) every this many control periods, the joint targets
    # interpolated linearly in between; 1, the default, is every tick.
    ik_every_ticks: int = 1


def _yaw_rotation(yaw_rad: float) -> NDArray[np.float64]:
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass
class ControlOutput:
    """What the controller decided this tick (for logs and metrics); updated in place."""

    zmp_desired_xy_m: NDArray[np.float64]
    zmp_applied_xy_m: NDArray[np.float64]
    cp_target_xy_m: NDArray[np.float64]
    com_command_m: NDArray[np.float64]
    saturated: bool = False
    zmp_margin_m: float = 0.0
    load_share_held: bool = False  # the ZMP was kept between the feet (min_double_support_load)


class WalkingController:
    """Per-tick walking control for the Walker."""

    def __init__(
        self,
        robot: WalkerModel,
        plan: FootstepPlan,
        params: WalkingParams,
        q_initial_pin: NDArray[np.float64],
    ) -> None:
        self.robot = robot
        self.plan = plan
        self.params = params
        self.omega = plan.omega_per_s
        self.reference = GaitReference(plan, params.swing_height_m)
        self.continuous_ds: ContinuousDsReference | None = None
        if params.double_support_zmp == "linear":
            for law in (params.law_x, params.law_y):
                if law.kind != "open_loop" and (law.xi0 != "planned" or law.form != "exact"):
                    raise InputError(
                        f"{law.label}: xi0='measured' and form='paper_approx' need "
                        "walker.double_support_zmp: step (the paper's piecewise-constant ZMP)"
                    )
            self.continuous_ds = ContinuousDsReference(plan, plan.gait.double_support_s)
        self.zmp_control = ZmpController(
            params.zmp_gain,
            robot.total_mass_kg,
            params.com_height_m,
            params.control_period_s,
            damping_per_s=params.zmp_damping_per_s,
            stiffness_per_s2=params.zmp_stiffness_per_s2,
            # An open-loop axis is pure playback of the plan: no CP law and no eq. (9) either.
            active_axes=(params.law_x.kind != "open_loop", params.law_y.kind != "open_loop"),
        )
        self.ik, tasks = make_walker_ik(
            robot,
            q_initial_pin,
            WalkerIKParams(dt_s=params.control_period_s * params.ik_every_ticks),
            IntegrationMode.REFERENCE,
            solver=params.ik_solver,
        )
        self.com_task = tasks.com
        self.pelvis_task = tasks.pelvis
        self.foot_tasks = list(tasks.feet)
        self.posture_task = tasks.posture
        self.pelvis_task.set_target(np.eye(3))
        self._step_period_s = plan.gait.step_period_s
        self._foot_size = [2.0 * foot.sole_half_size_m for foot in robot.feet]
        self._polygon_key: tuple[int, int] = (-1, -1)
        self.polygon: SupportPolygon | None = None
        self._law_step_key: tuple[int, int] = (-1, -1)
        self._cp_step_start = (0.0, 0.0)
        self.output = ControlOutput(np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(3))
        self._com_target = np.zeros(3)
        self._com_velocity = np.zeros(3)
        self._eq9_target = np.zeros(2)
        self._eq9_wanted = np.zeros(2)
        self._foot_position = np.zeros(3)
        self._lifted_swing_m = np.zeros(3)  # the swing foot's target with swing_lift
        self._foot_velocity = np.zeros(6)
        self._foot_rotation = [np.eye(3), np.eye(3)]
        self._zero6 = np.zeros(6)
        self.q_joints_target = np.zeros(robot.n_joints)
        if params.ik_every_ticks < 1:
            raise InputError(f"ik_every_ticks must be >= 1, got {params.ik_every_ticks}")
        # With ik_every_ticks > 1: the last two IK targets and the ticks left until the next IK.
        self._q_from = np.zeros(robot.n_joints)
        self._q_to = np.zeros(robot.n_joints)
        self._ik_ticks_left = 0
        self.ik_solves = 0
        self.gravity = GravityFeedforward(robot) if params.gravity_feedforward else None
        self._anti_windup = params.zmp_saturation_anti_windup  # per axis; off after extra steps
        # Seconds spent this tick in: gait reference, CP law + projection + eq. (9), IK
        # kinematics, IK QP assembly + solve (filled only when `timed` is set).
        self.timed = False
        self.stage_s = np.zeros(4)
        length, width = self._foot_size[0] - 2.0 * params.zmp_margin_m  # the ZMP's area per sole
        self.step_adjuster = (
            StepAdjuster(params.step_adjustment, self.omega, (float(length), float(width)))
            if params.step_adjustment is not None
            else None
        )
        reach = params.step_adjustment.late_foot_reach if params.step_adjustment else None
        self.late_reach = (
            LateFootReach(reach, params.control_period_s) if reach is not None else None
        )

    @property
    def sample(self) -> GaitSample:
        return self.reference.sample

    def anchor_foot_at(self, sample: GaitSample) -> int:
        """The foot the estimator should stand on: the stance foot, or the first support."""
        segment = self.plan.segments[sample.segment_index]
        footholds = self.plan.footholds
        if segment.kind == "initial_stand":
            return 0 if footholds[1].side == "left" else 1
        if segment.kind == "final_stand":
            return 0 if footholds[-2].side == "left" else 1
        return 0 if footholds[segment.index].side == "left" else 1

    def _support_polygon(self, sample: GaitSample, est: StateEstimate) -> SupportPolygon:
        """Polygon of the feet in contact, from their measured poses when the phase began."""
        key = (sample.segment_index, sample.support_phase_index)
        if key != self._polygon_key or self.polygon is None:
            rectangles = []
            for foot in range(2):
                if foot == sample.swing_foot:
                    continue
                hold = self.plan.footholds[sample.foot_foothold[foot]]
                length, width = self._foot_size[foot] - 2.0 * self.params.zmp_margin_m
                rectangles.append(
                    foot_rectangle_xy_m(est.sole_position_m[foot, 0:2], length, width, hold.yaw_rad)
                )
            self.polygon = SupportPolygon.from_vertices(np.vstack(rectangles))
            self._polygon_key = key
        return self.polygon

    def tick(self, time_s: float, est: StateEstimate) -> NDArray[np.float64]:
        """Joint position targets [rad] (q_joints order) for this tick; a live buffer."""
        params, out = self.params, self.output
        t0 = time.perf_counter() if self.timed else 0.0
        sample = self._sample_reference(time_s)
        adjuster = self.step_adjuster
        if adjuster is not None and self._adjust_step(adjuster, time_s, sample, est):
            sample = self._sample_reference(time_s)
        t1 = time.perf_counter() if self.timed else 0.0
        segment = self.plan.segments[sample.segment_index]
        tau = sample.time_in_segment_s

        # Outer loop: the CP law's desired ZMP, then the projection onto the support polygon.
        if self.continuous_ds is not None:
            px, py = self._feedback_law(segment, tau, sample, est)
        else:
            t_law, _ = law_step_time_s(segment, tau)
            law_key = (sample.segment_index, int(round((tau - t_law) / params.control_period_s)))
            if law_key != self._law_step_key:
                self._cp_step_start = (float(est.cp_xy_m[0]), float(est.cp_xy_m[1]))
                self._law_step_key = law_key
            law = desired_zmp(
                segment,
                tau,
                (float(est.cp_xy_m[0]), float(est.cp_xy_m[1])),
                params.law_x,
                params.law_y,
                self.omega,
                self.plan.gait.step_period_s,
                self._cp_step_start,
            )
            px, py = law.zmp_desired_xy_m
            out.cp_target_xy_m[0], out.cp_target_xy_m[1] = law.cp_target_xy_m
        polygon = self._support_polygon(sample, est)
        qx, qy = px, py
        if (
            adjuster is not None
            and sample.swing_foot < 0
            and adjuster.params.min_double_support_load > 0.0
            and (
                segment.kind == "step"
                or (segment.kind == "final_stand" and adjuster.params.final_stand_load_share)
            )
            and adjuster.landing_was_moved(segment.index)
        ):
            # After a moved (often wide) landing, a ZMP on the trailing foot leaves the new foot
            # unloaded and lifting; the ZMP could then not be put on it (step_adjustment docs).
            trailing = self.plan.footholds[segment.index - 1].position_xy_m
            leading = self.plan.footholds[segment.index].position_xy_m
            share_min = adjuster.params.min_double_support_load
            if segment.kind == "final_stand" or adjuster.params.step_load_share_gives_way:
                # CPT rocked from foot to foot there without the bound; it gives way to a CP
                # beyond the shares, which only a ZMP beyond it takes back (in a step's double
                # support too with the option: a CP past the new foot ran on there).
                share_min = load_share_bound_for_cp(
                    (float(est.cp_xy_m[0]), float(est.cp_xy_m[1])), trailing, leading, share_min
                )
            if share_min > 0.0:
                qx, qy = clamp_load_share_xy_m(px, py, trailing, leading, share_min)
        out.load_share_held = qx != px or qy != py
        ax, ay = polygon.project_point(qx, qy)
        out.zmp_desired_xy_m[0], out.zmp_desired_xy_m[1] = px, py
        out.zmp_applied_xy_m[0], out.zmp_applied_xy_m[1] = ax, ay
        out.saturated = (ax - px) ** 2 + (ay - py) ** 2 > 1e-18

        # Inner loop, eq. (9): the measured-to-desired ZMP error shifts the CoM reference.
        if est.zmp_valid:
            target = out.zmp_applied_xy_m
            anti_windup = self._anti_windup
            if (
                (anti_windup[0] or anti_windup[1])
                and out.saturated
                and not bool(polygon.contains(est.cp_xy_m))
            ):
                # The CP is beyond the support: only a ZMP at its edge slows the fall.
                wanted = self._eq9_wanted
                wanted[0], wanted[1] = qx, qy  # the law's ZMP, after the load-share bound
                target = saturation_target_xy_m(
                    est.zmp_xy_m, target, wanted, self._eq9_target, anti_windup
                )
            shift = self.zmp_control.update(est.zmp_xy_m, target, est.total_force_z_n)
        else:
            shift = self.zmp_control.shift_xy_m
        com, vel = self._com_target, self._com_velocity
        com[0:2] = sample.com_ref_xy_m + shift
        com[2] = params.com_height_m
        vel[0:2] = sample.com_vel_ref_xy_m_s + self.zmp_control.shift_vel_xy_m_s
        vel[2] = 0.0
        out.com_command_m[:] = com
        self.com_task.set_target(com, vel)

        reach = self.late_reach
        if reach is not None and adjuster is not None:
            self._update_late_reach(reach, adjuster, sample, segment, est)
        # Feet: the stance foot (or both) held on its foothold, the swing foot on its trajectory.
        for foot in range(2):
            task = self.foot_tasks[foot]
            if foot == sample.swing_foot:
                rotation = self._foot_rotation[foot]
                rotation[:] = _yaw_rotation(sample.swing_yaw_rad)
                self._foot_velocity[0:3] = sample.swing_velocity_m_s
                self._foot_velocity[3:5] = 0.0
                self._foot_velocity[5] = sample.swing_yaw_rate_rad_s
                position = sample.swing_position_m
                lift = None if adjuster is None else adjuster.params.swing_lift
                if lift is not None:
                    position = self._lifted_swing_m
                    position[:] = sample.swing_position_m
                    position[2] += self._swing_lift_m(lift, segment.index, sample, est)
                task.set_target_pose(position, rotation, self._foot_velocity)
            else:
                hold = self.plan.footholds[sample.foot_foothold[foot]]
                self._foot_position[0:2] = hold.position_xy_m
                self._foot_position[2] = self.reference.ground_z_m
                if reach is not None:
                    self._foot_position[2] -= reach.depth_m[foot]
                rotation = self._foot_rotation[foot]
                rotation[:] = _yaw_rotation(hold.yaw_rad)
                task.set_target_pose(self._foot_position, rotation, self._zero6)

        t2 = time.perf_counter() if self.timed else 0.0
        every = params.ik_every_ticks
        solved = self._ik_ticks_left == 0
        if solved:
            self._solve_ik(time_s, sample)
        self._ik_ticks_left -= 1
        if every > 1:
            # First-order hold between IK solves: the IK's answer is the pose one IK period on,
            # as at every tick it is the pose one tick on.
            fraction = (every - self._ik_ticks_left) / every
            target = self.q_joints_target
            np.subtract(self._q_to, self._q_from, out=target)
            target *= fraction
            target += self._q_from
        if self.timed:
            t3 = time.perf_counter()
            timing = self.ik.timing
            solve = timing.assembly_s + timing.solve_s if solved else 0.0
            self.stage_s[0] = t1 - t0
            self.stage_s[1] = t2 - t1
            self.stage_s[3] = solve
            self.stage_s[2] = (t3 - t2) - solve  # kinematics, integration, gravity feedforward
        return self.q_joints_target

    def _solve_ik(self, time_s: float, sample: GaitSample) -> None:
        """One IK step plus the gravity feedforward, into the joint targets; with
        ``ik_every_ticks`` > 1 into the end of the next hold, which starts at the last answer."""
        every = self.params.ik_every_ticks
        q = self.ik.step(time_s=time_s)
        if every == 1:
            target = self.q_joints_target
        else:
            self._q_from[:] = self._q_to
            target = self._q_to
        target[:] = q[FREE_NQ:]
        if self.gravity is not None:
            if sample.swing_foot >= 0:
                share = (0.0, 1.0) if sample.swing_foot == 0 else (1.0, 0.0)
            else:
                share = self._load_share(sample, self.output.zmp_applied_xy_m)
            tau_g = self.gravity.torques(q, share)
            target += tau_g / self.gravity.stiffness_nm_per_rad
        if every > 1 and self.ik_solves == 0:
            self._q_from[:] = target  # nothing to hold from before the first solve
        self.ik_solves += 1
        self._ik_ticks_left = every

    def _sample_reference(self, time_s: float) -> GaitSample:
        """The gait reference at `time_s`, with the continuous-DS CP, ZMP and CoM when used."""
        sample = self.reference.update(time_s)
        if self.continuous_ds is not None:
            self.continuous_ds.sample(
                time_s,
                sample.zmp_ref_xy_m,
                sample.cp_ref_xy_m,
                sample.com_ref_xy_m,
                sample.com_vel_ref_xy_m_s,
            )
        return sample

    def _adjust_step(
        self, adjuster: StepAdjuster, time_s: float, sample: GaitSample, est: StateEstimate
    ) -> bool:
        """Online step adjustment (step_adjustment module); True if the walk was re-planned."""
        segment = self.plan.segments[sample.segment_index]
        if segment.kind == "final_stand":
            if not adjuster.wants_extra_steps:
                return False
            adjustment = adjuster.final_stand(
                time_s,
                self.plan,
                est.cp_xy_m,
                self._support_polygon(sample, est),
                sample.com_ref_xy_m,
                est.com_m,
                (float(est.foot_force_z_n[0]), float(est.foot_force_z_n[1])),
            )
        elif segment.kind != "step":
            return False
        elif sample.swing_foot < 0:  # double support: the foot that just landed is the stance foot
            stance = 0 if sample.foot_foothold[0] == segment.index else 1
            adjustment = adjuster.touchdown(
                time_s,
                self.plan,
                segment.index,
                est.sole_position_m[stance],
                foot_force_z_n=float(est.foot_force_z_n[stance]),
                sole_height_m=self._sole_height_m(adjuster, est, stance),
            )
        else:
            adjustment = adjuster.update(
                time_s,
                self.plan,
                segment.index,
                est.cp_xy_m,
                sample.cp_ref_xy_m,
                sample.zmp_ref_xy_m,
                self._support_polygon(sample, est),
                self.reference.swing_of(segment.index),
                est.sole_position_m[sample.swing_foot],
                float(est.foot_force_z_n[sample.swing_foot]),
                float(est.foot_force_z_n[1 - sample.swing_foot]),
                com_m=est.com_m,
                swing_sole_drop_m=(
                    sole_corner_drop_m(
                        est.sole_rotation[sample.swing_foot],
                        self.robot.feet[sample.swing_foot].sole_half_size_m,
                    )
                    if adjuster.params.tilt_clearance
                    else 0.0
                ),
                swing_sole_height_m=self._sole_height_m(adjuster, est, sample.swing_foot),
            )
        if adjustment is None:
            return False
        # The CoM reference jumps with the re-planned CP (a CoM reference kept continuous and
        # decaying onto the new plan was tried: the 0.35 BW lateral push then felled eCPT).
        self.apply_plan(adjustment)
        return True

    def _update_late_reach(
        self,
        reach: LateFootReach,
        adjuster: StepAdjuster,
        sample: GaitSample,
        segment: Segment,
        est: StateEstimate,
    ) -> None:
        """The late-foot reach (late_foot_reach module) for this tick: the foot that has just
        landed on the segment's new foothold, and whether each foot is down."""
        landing = -1
        if sample.swing_foot < 0 and segment.kind in ("step", "final_stand"):
            for foot in range(2):
                if sample.foot_foothold[foot] == segment.index:
                    landing = foot
        corner_z = self._sole_corners_z_m(est)
        left_above_right = corner_z[0] - corner_z[1]
        forces = est.foot_force_z_n
        down = (
            adjuster.is_down(float(forces[0]), left_above_right),
            adjuster.is_down(float(forces[1]), -left_above_right),
        )
        falling_away = True
        if landing >= 0 and reach.params.only_falling_away:
            other = 1 - landing
            lateral_axis = est.sole_rotation[other][0:2, 1]  # the other sole's y axis, in xy
            offset_m = float(lateral_axis @ (est.cp_xy_m - est.sole_position_m[other][0:2]))
            # Beyond the other sole's centre, away from the landing foot: the left foot (0) lies
            # on the +y side of the right sole, the right foot on the -y side of the left sole.
            falling_away = offset_m < 0.0 if landing == 0 else offset_m > 0.0
        reach.update(sample.segment_index, landing, sample.swing_foot, down, falling_away)

    def _sole_height_m(self, adjuster: StepAdjuster, est: StateEstimate, foot: int) -> float:
        """Estimated height [m] of the lowest corner of `foot`'s sole above the lowest corner of
        the other sole, for the adjuster's contact test (0 when ``contact_height_m`` is off).
        Relative to the other foot, which carries the robot: the kinematic chain's height drift
        (up to 3 cm on the lawn, where the loaded sole sinks) is common to both."""
        if adjuster.params.contact_height_m is None:
            return 0.0
        return self._sole_above_other_m(est, foot)

    def _sole_above_other_m(self, est: StateEstimate, foot: int) -> float:
        """Estimated height [m] of the lowest corner of `foot`'s sole above the other sole's."""
        corner_z = self._sole_corners_z_m(est)
        return corner_z[foot] - corner_z[1 - foot]

    def _swing_lift_m(
        self, params: SwingLiftParams, step_index: int, sample: GaitSample, est: StateEstimate
    ) -> float:
        """How far to raise the swing foot's target above its reference [m] (swing_lift)."""
        return swing_lift_m(
            params,
            float(sample.swing_position_m[2]) - self.reference.ground_z_m,
            self._sole_above_other_m(est, sample.swing_foot),
            REPLAN_CLEARANCE_FRACTION * self.reference.swing_of(step_index).height_m,
        )

    def _sole_corners_z_m(self, est: StateEstimate) -> tuple[float, float]:
        """Estimated height [m] of the lowest corner of each sole (left, right)."""
        feet = self.robot.feet
        left, right = (
            float(est.sole_position_m[i][2])
            - sole_corner_drop_m(est.sole_rotation[i], feet[i].sole_half_size_m)
            for i in (0, 1)
        )
        return left, right

    def apply_plan(self, adjustment: Adjustment) -> None:
        """Walk on a re-planned footstep plan from now on (moved footholds; with step timing
        adaptation, the current step shortened and the later ones earlier)."""
        plan = adjustment.plan
        if adjustment.kind == "extra":  # a new walk: its segments are numbered afresh
            self._polygon_key = (-1, -1)
            self._law_step_key = (-1, -1)
            # Not in end-of-walk capture steps: there it turned 2 of the 10 shipped extra-steps
            # walks into falls (docs/step_adjustment.md, "A speed limit on re-planned swings").
            self._anti_windup = (False, False)
        self.plan = plan
        swings = {} if adjustment.swing is None else {adjustment.step_index: adjustment.swing}
        self.reference.replan(plan, swings)
        if self.continuous_ds is not None:
            self.continuous_ds = ContinuousDsReference(plan, plan.gait.double_support_s)

    def _feedback_law(
        self, segment: Segment, tau: float, sample: GaitSample, est: StateEstimate
    ) -> tuple[float, float]:
        """The exact laws in feedback form on the continuous-DS reference:
        p = p_ref + E/(E − 1) (ξ − ξ_ref), E = e^{ω dT} with each law's dT (module docstring of
        continuous_ds); the CP target logged is p_ref + E (ξ_ref − p_ref)."""
        _, t_left = law_step_time_s(segment, tau)
        out = self.output
        result = [0.0, 0.0]
        for axis, law in enumerate((self.params.law_x, self.params.law_y)):
            p_ref = float(sample.zmp_ref_xy_m[axis])
            xi_ref = float(sample.cp_ref_xy_m[axis])
            growth = math.exp(self.omega * law_horizon_s(law, t_left, self._step_period_s))
            gain_xi, _ = law_affine_gains(law, growth)
            result[axis] = p_ref + float(gain_xi) * (float(est.cp_xy_m[axis]) - xi_ref)
            out.cp_target_xy_m[axis] = p_ref + growth * (xi_ref - p_ref)
        return result[0], result[1]

    def _load_share(self, sample: GaitSample, zmp_xy_m: NDArray[np.float64]) -> tuple[float, float]:
        """Planned (left, right) share of the weight in double support: where the commanded ZMP
        lies between the feet. Not the measured forces, which would feed back positively."""
        left = self.plan.footholds[sample.foot_foothold[0]].position_xy_m
        right = self.plan.footholds[sample.foot_foothold[1]].position_xy_m
        share = share_along_xy(float(zmp_xy_m[0]), float(zmp_xy_m[1]), right, left)
        if share is None:
            return 0.5, 0.5
        alpha = min(max(share, 0.0), 1.0)
        return alpha, 1.0 - alpha

    def ik_com_position_m(self) -> NDArray[np.float64]:
        return self.ik.configuration.com_position_in_world


def initial_q_pin(robot: WalkerModel, qpos_mj: NDArray[np.float64]) -> NDArray[np.float64]:
    from walker_sim.robot.walker import q_pin_from_mj

    q = q_pin_from_mj(qpos_mj)
    pin.normalize(robot.pin_model, q)
    return q
