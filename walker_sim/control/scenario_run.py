"""Running a `model: walker` scenario: MuJoCo physics, walking control, pushes, falls, logs."""

from __future__ import annotations

import math
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

import mujoco
import numpy as np

from walker_sim.control.estimator import GroundTruth, KinematicEstimator, StateEstimate
from walker_sim.control.late_foot_reach import LateFootReachParams
from walker_sim.control.run_log import BatchedLog, take_sample
from walker_sim.control.step_adjustment import StepAdjuster, StepAdjustmentParams
from walker_sim.control.swing_lift import SwingLiftParams
from walker_sim.control.touchdown_delay import TouchdownDelays
from walker_sim.control.walking import WalkingController, WalkingParams, initial_q_pin
from walker_sim.core.footsteps import Foothold, FootstepPlan, default_footholds, plan_from_footholds
from walker_sim.core.lipm import lipm_omega_per_s
from walker_sim.errors import IKError, SimulationDiverged
from walker_sim.logs.recorder import Recorder, seconds_to_ns
from walker_sim.robot import names
from walker_sim.robot.walker import WalkerModel, load_walker
from walker_sim.runner import RunOutcome
from walker_sim.scenario import (
    ControllerConfig,
    LoadedScenario,
    Scenario,
    StepAdjustmentConfig,
)
from walker_sim.scenario_convert import (
    gait_params,
    law_spec,
    push_force_world_n,
    push_start_time_s,
)
from walker_sim.sim.falls import Fall, FallCriteria, FallDetector, cp_outside_feet_m
from walker_sim.sim.ground import ground_preset
from walker_sim.sim.pushes import PushApplier, ScheduledPush, resolve_body
from walker_sim.sim.scene import Scene, build_scene

GRAVITY_M_S2 = 9.81
STAGES = (
    "estimator",
    "gait_reference",
    "cp_zmp_control",
    "ik_kinematics",
    "ik_solve",
    "physics",
    "logging",
)
MONITOR_PERIOD_S = 0.01  # metrics are sampled at 100 Hz, whatever the log rate
#: The end of a walk over which ``final_com_speed_m_s`` takes the true CoM's largest speed [s].
REST_WINDOW_S = 0.5
# A stance sole that turns on the ground by more than this in one single support is reported (an
# event). Nominal steps turn it by less than 0.01 rad; a capture step taken with the CP beyond the
# stance sole's corner turned it by up to 0.65 rad (docs/step_adjustment.md).
STANCE_TURN_REPORT_RAD = 0.05
# A loaded foot is lifted off once its ankle force has stayed below 15 N this long [s].
LIFTOFF_CONFIRM_S = 0.01


_UNSTABLE_WARNINGS = (
    (mujoco.mjtWarning.mjWARN_BADQPOS, "qpos"),
    (mujoco.mjtWarning.mjWARN_BADQVEL, "qvel"),
    (mujoco.mjtWarning.mjWARN_BADQACC, "qacc"),
)


def unstable_state_warning(data: mujoco.MjData) -> str:
    """Which of MuJoCo's instability warnings (NaN, Inf or huge value) `data` has raised."""
    found = [
        f"bad {what} at DOF {data.warning[kind].lastinfo}"
        for kind, what in _UNSTABLE_WARNINGS
        if data.warning[kind].number > 0
    ]
    return ", ".join(found) if found else "no instability warning recorded"


@dataclass
class _Monitor:
    """Metrics accumulated at 100 Hz."""

    samples: int = 0
    cp_error_sq_sum: float = 0.0
    cp_error_max: float = 0.0
    zmp_adj_sq_sum: float = 0.0
    zmp_adj_max: float = 0.0
    saturated_ticks: int = 0
    ticks: int = 0
    min_margin: float = math.inf
    events: list[str] = field(default_factory=list)
    # Horizontal speed of the true CoM [m/s], the samples of the last REST_WINDOW_S.
    recent_com_speed_m_s: deque[float] = field(default_factory=deque)


def _polygon_margin_m(polygon: object, x: float, y: float) -> float:
    """Signed distance from (x, y) to the polygon boundary, positive inside."""
    vertices = polygon.vertices_xy_m  # type: ignore[attr-defined]
    best = math.inf
    n = len(vertices)
    for i in range(n):
        ax, ay = vertices[i]
        bx, by = vertices[(i + 1) % n]
        ex, ey = bx - ax, by - ay
        length = math.hypot(ex, ey)
        # Counter-clockwise vertices: inside is to the left of each edge.
        d = (ex * (y - ay) - ey * (x - ax)) / length
        best = min(best, d)
    return best


def build_plan(
    scenario: Scenario, robot: WalkerModel, qpos0: np.ndarray, omega: float
) -> FootstepPlan:
    foot_length, foot_width = (2.0 * robot.left_foot.sole_half_size_m).tolist()
    gait = gait_params(scenario.gait, foot_length, foot_width)
    footholds = list(default_footholds(gait))
    # The walk starts from where the keyframe puts the feet.
    data = mujoco.MjData(robot.mj_model)
    data.qpos[:] = qpos0
    mujoco.mj_kinematics(robot.mj_model, data)
    for i in (0, 1):
        side = footholds[i].side
        foot = robot.left_foot if side == "left" else robot.right_foot
        x, y = data.site_xpos[foot.sole_site_id][0:2]
        footholds[i] = Foothold(side, (float(x), float(y)), footholds[i].yaw_rad)
    return plan_from_footholds(gait, footholds, omega)


def step_adjustment_params(
    config: StepAdjustmentConfig, touchdown_replan_m: float | None = None
) -> StepAdjustmentParams | None:
    """The adjuster's limits: predictions when step adjustment is on; touchdown re-anchoring
    alone (no predictions) when only `touchdown_replan_m` is set; None when neither."""
    if not config.enabled and touchdown_replan_m is None:
        return None
    return StepAdjustmentParams(
        max_step_length_m=config.max_step_length_m,
        max_step_backward_m=config.max_step_backward_m,
        max_reach_from_com_m=config.max_reach_from_com_m,
        max_step_width_m=config.max_step_width_m,
        min_step_width_m=config.min_step_width_m,
        min_swing_time_left_s=config.min_swing_time_left_s,
        max_swing_time_left_s=config.max_swing_time_left_s,
        dead_band_m=config.dead_band_m,
        landing_dead_band_m=touchdown_replan_m,
        predict=config.enabled,
        adapt_timing=config.adapt_timing,
        tilt_clearance=config.tilt_clearance,
        swing_lift=(
            SwingLiftParams(config.swing_lift_gain, config.swing_lift_max_m)
            if config.enabled and config.swing_lift_gain is not None
            else None
        ),
        min_retimed_time_left_s=config.min_retimed_time_left_s,
        max_swing_speed_m_s=config.max_swing_speed_m_s,
        max_replanned_swing_speed_m_s=config.max_replanned_swing_speed_m_s,
        max_extra_steps=config.max_extra_steps,
        min_double_support_load=config.min_double_support_load,
        final_stand_load_share=config.final_stand_load_share,
        step_load_share_gives_way=config.step_load_share_gives_way,
        swing_descent_s=config.swing_descent_s,
        contact_height_m=config.contact_height_m,
        late_foot_reach=(
            LateFootReachParams(
                config.late_foot_reach_m_s,
                config.late_foot_reach_max_m,
                only_falling_away=config.late_foot_reach_only_falling_away,
            )
            if config.late_foot_reach_m_s is not None
            else None
        ),
        hold_landed_foot=config.enabled and config.hold_landed_foot,
        max_later_touchdown_s=config.max_later_touchdown_s,
    )


def anti_windup_axes(controller: ControllerConfig) -> tuple[bool, bool]:
    """Per axis (x, y), whether eq. (9) runs with the saturation anti-windup: the setting when
    given, else on with step adjustment for each axis whose law is not CPT (whose gain of about
    5 on the CP error lost walks with it: docs/step_adjustment.md) and off with fixed footholds."""
    setting = controller.zmp_saturation_anti_windup
    if setting is not None:
        return (setting, setting)
    stepping = controller.step_adjustment.enabled
    return (
        stepping and controller.sagittal.law != "cpt",
        stepping and controller.lateral.law != "cpt",
    )


def prepare_walker_run(loaded: LoadedScenario, profile: bool = False) -> WalkerRun:
    """Model, scene, plan and controller for a scenario; raises InputError on bad names."""
    scenario = loaded.scenario
    cfg = scenario.walker
    mjcf = loaded.mjcf_path()
    robot = load_walker(mjcf)
    ground = ground_preset(cfg.ground.kind, cfg.ground.roughness_m, scenario.seed)
    scene = build_scene(ground, mjcf, cfg.physics_timestep_s)
    return WalkerRun(scenario, robot, scene, profile=profile)


def run_walker_scenario(loaded: LoadedScenario, recorder: Recorder | None) -> RunOutcome:
    return prepare_walker_run(loaded).run(recorder)


class WalkerRun:
    """One full-body run; `run()` returns the outcome."""

    def __init__(
        self,
        scenario: Scenario,
        robot: WalkerModel,
        scene: Scene,
        profile: bool = False,
    ) -> None:
        self.scenario = scenario
        self.robot = robot
        self.scene = scene
        self.log: BatchedLog | None = None
        cfg = scenario.walker
        self.model = scene.mj_model
        self.data = mujoco.MjData(self.model)
        key = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
        mujoco.mj_resetDataKeyframe(self.model, self.data, key)
        mujoco.mj_forward(self.model, self.data)
        qpos0 = self.data.qpos.copy()
        self.com_height_m = float(self.data.subtree_com[robot.pelvis_body_id][2])
        soles = [self.data.site_xpos[foot.sole_site_id][0:2] for foot in robot.feet]
        # Where the pelvis sits relative to the mid-feet in the keyframe (it is not over them).
        self.pelvis_offset_xy_m = self.data.xpos[robot.pelvis_body_id][0:2] - 0.5 * (
            soles[0] + soles[1]
        )
        self.omega = lipm_omega_per_s(self.com_height_m, GRAVITY_M_S2)
        self.plan = build_plan(scenario, robot, qpos0, self.omega)
        self.params = WalkingParams(
            com_height_m=self.com_height_m,
            control_period_s=cfg.control_period_s,
            swing_height_m=scenario.gait.swing_height_m,
            zmp_gain=scenario.controller.zmp_gain,
            law_x=law_spec(scenario.controller.sagittal),
            law_y=law_spec(scenario.controller.lateral),
            ik_solver=cfg.ik_solver,
            gravity_feedforward=cfg.gravity_feedforward,
            double_support_zmp=cfg.double_support_zmp,
            zmp_margin_m=scenario.controller.zmp_margin_m,
            zmp_damping_per_s=scenario.controller.zmp_damping_per_s,
            zmp_stiffness_per_s2=scenario.controller.zmp_stiffness_per_s2,
            zmp_saturation_anti_windup=anti_windup_axes(scenario.controller),
            step_adjustment=step_adjustment_params(
                scenario.controller.step_adjustment, scenario.controller.touchdown_replan_m
            ),
            ik_every_ticks=cfg.ik_every_ticks,
        )
        self.controller = WalkingController(
            robot, self.plan, self.params, initial_q_pin(robot, qpos0)
        )
        self.estimator = KinematicEstimator(robot, self.omega)
        anchor = self.controller.anchor_foot_at(self.controller.reference.update(0.0))
        self.estimator.reset(anchor, self.data.site_xpos[robot.feet[anchor].sole_site_id].copy())
        self.truth = GroundTruth(robot, self.omega, scene.floor_geom_id, scene.foot_geom_ids)
        self.falls = FallDetector(
            robot,
            self.model,
            scene.floor_geom_id,
            FallCriteria(scenario.fall.pelvis_min_height_m, scenario.fall.torso_tilt_max_rad),
        )
        pushes = []
        for i, push in enumerate(scenario.pushes):
            body_id = resolve_body(self.model, push.body, f"pushes[{i}].body")
            pushes.append(
                ScheduledPush(
                    index=i,
                    body_name=push.body,
                    body_id=body_id,
                    start_time_s=push_start_time_s(push.start, self.plan),
                    duration_s=push.duration_s,
                    force_world_n=push_force_world_n(push, scenario.seed, i),
                    point_in_body_m=np.array(push.point_in_body_m, dtype=float),
                )
            )
        self.pushes = PushApplier(tuple(pushes))
        self.substeps = round(cfg.control_period_s / cfg.physics_timestep_s)
        self.control_period_s = cfg.control_period_s
        self.n_ticks = round(self.plan.duration_s / cfg.control_period_s)
        self.log_every = max(1, round(1.0 / (scenario.log.rate_hz * cfg.control_period_s)))
        self.monitor_every = max(1, round(MONITOR_PERIOD_S / cfg.control_period_s))
        # The metrics' sample period: 10 ms, or the control period when that is longer.
        self.monitor_period_s = self.monitor_every * cfg.control_period_s
        self.use_truth = cfg.state_source == "ground_truth"
        self._last_contact = [True, True]
        self._contact_logged = [True, True]  # the contact that the events last reported
        self._below_since_s = [math.nan, math.nan]  # when each foot last fell below 15 N
        self.landings = TouchdownDelays()
        # The single support being watched for a turning stance sole: (segment, swing foot, extra
        # steps added), the stance sole's yaw when it began, and whether it was reported.
        self._stance_key: tuple[int, int, int] = (-1, -1, -1)
        self._stance_yaw0_rad = 0.0
        self._stance_turn_reported = False
        self._adjustments_reported = 0
        self._load_held_segment = -1  # the segment of the last double_support_load_held event
        self.monitor = _Monitor(
            recent_com_speed_m_s=deque(maxlen=max(1, round(REST_WINDOW_S / self.monitor_period_s)))
        )
        self.profile = profile
        self.controller.timed = profile
        # Per-tick seconds in each of STAGES (profile runs only).
        self.stage_s = np.zeros((self.n_ticks, len(STAGES)) if profile else (0, len(STAGES)))
        self.ticks_run = 0
        # What advances the simulator one physics step: mujoco.mj_step, or a wrapper of it that
        # times it or records the states it is given (walker_sim.bench).
        self.physics_step: Callable[[mujoco.MjModel, mujoco.MjData], None] = mujoco.mj_step

    def _event(
        self, t_s: float, kind: str, message: str, level: str = "info", **fields: object
    ) -> None:
        self.monitor.events.append(f"{t_s:.3f} s {kind}: {message}")
        if self.log is not None:
            self.log.event(seconds_to_ns(t_s), kind, message, level, **fields)

    # -- the loop -------------------------------------------------------------------------------

    def run(self, recorder: Recorder | None = None) -> RunOutcome:
        """Walk the scenario once (a WalkerRun is used for one run only).

        With a recorder, the samples and events are written in batches
        (:mod:`walker_sim.control.run_log`), all of them before this returns or raises.
        """
        self.log = BatchedLog(recorder, self.model, self.robot) if recorder is not None else None
        try:
            outcome = self._walk()
        except BaseException:
            if self.log is not None:
                self.log.drain_after_error()
            raise
        if self.log is not None:
            self.log.drain()
        return outcome

    def _walk(self) -> RunOutcome:
        model, data, robot = self.model, self.data, self.robot
        controller, estimator = self.controller, self.estimator
        fall: Fall | None = None
        ik_error: IKError | None = None
        truth = self.truth.estimate
        last_segment = -1
        last_kind = ""
        t_s = 0.0
        profile = self.profile
        clock = time.perf_counter
        log = self.log
        substeps = self.substeps
        # With a control period of several physics steps the servo targets move linearly from
        # the last command to the new one (the IK's pose for the end of the period) over the
        # period; held still instead, they made the nominal walks fall at 4-5 ms (README, Speed).
        hold = substeps > 1
        ctrl_from, ctrl_to, ctrl_step = data.ctrl.copy(), data.ctrl.copy(), np.zeros_like(data.ctrl)
        physics_step = self.physics_step
        time_origin_s = data.time
        half_step_s = 0.5 * model.opt.timestep
        tick = 0
        while tick < self.n_ticks:
            t_s = tick * self.control_period_s
            c0 = clock() if profile else 0.0
            est = estimator.update(data)
            if (
                self.use_truth
                or tick % self.monitor_every == 0
                or (log is not None and tick % self.log_every == 0)
            ):
                self.truth.update(model, data)
            state = truth if self.use_truth else est
            c1 = clock() if profile else 0.0
            try:
                q_target = controller.tick(t_s, state)
            except IKError as exc:
                ik_error = exc
                self._event(t_s, "ik_failure", str(exc), "error")
                break
            sample = controller.sample
            if sample.segment_index != last_segment:
                self.landings.segment_began(t_s, last_kind == "step")
                segment = controller.plan.segments[sample.segment_index]
                last_kind = segment.kind
                self._event(
                    t_s,
                    "segment",
                    f"{segment.kind} {segment.index} begins",
                    segment=int(segment.index),
                )
                last_segment = sample.segment_index
            self._touchdowns(t_s, est)
            self.landings.tick(t_s, sample.swing_foot, self._last_contact)
            adjuster = controller.step_adjuster
            if (
                adjuster is not None
                and controller.output.load_share_held
                and self._load_held_segment != last_segment
            ):
                self._load_held_segment = last_segment
                held_in = controller.plan.segments[sample.segment_index]
                where = " in the final stand" if held_in.kind == "final_stand" else ""
                self._event(
                    t_s,
                    "double_support_load_held",
                    "after a moved landing the desired ZMP is kept where each foot carries at "
                    f"least {adjuster.params.min_double_support_load:.0%} of the weight{where}",
                    segment=int(held_in.index),
                )
            if adjuster is not None and len(adjuster.adjustments) > self._adjustments_reported:
                self._adjustment_events(adjuster, est)
                self._extend_run(controller.plan.duration_s)
            robot.ctrl_from_q_joints(q_target, out=ctrl_to if hold else data.ctrl)
            if tick % self.monitor_every == 0:
                self._monitor(truth)
                self._stance_turn(t_s)
            c2 = clock() if profile else 0.0
            if log is not None and tick % self.log_every == 0:
                if not (np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(est.com_m))):
                    break
                log.add(
                    take_sample(
                        seconds_to_ns(t_s),
                        controller,
                        est,
                        truth,
                        data,
                        robot,
                        self.pushes.active_forces(),
                    )
                )
            c3 = clock() if profile else 0.0
            if hold:
                np.subtract(ctrl_to, ctrl_from, out=ctrl_step)
            for sub in range(substeps):
                t_phys = t_s + sub * self.model.opt.timestep
                for what, push in self.pushes.apply(data, t_phys):
                    self._push_event(t_phys, what, push)
                if hold:
                    if sub + 1 < substeps:
                        np.add(ctrl_from, ((sub + 1) / substeps) * ctrl_step, out=data.ctrl)
                    else:
                        data.ctrl[:] = ctrl_to
                physics_step(model, data)
            if hold:
                ctrl_from[:] = ctrl_to
            if profile:
                row = self.stage_s[tick]
                row[0] = c1 - c0
                row[1:5] = controller.stage_s
                row[5] = clock() - c3
                row[6] = c3 - c2
            self.ticks_run = tick + 1
            tick += 1
            if not math.isfinite(float(data.qpos.sum())):  # a sum is finite iff every term is
                self._event(t_s, "diverged", "non-finite simulator state", "error")
                raise SimulationDiverged(
                    f"{self.scenario.name}: non-finite state at t = {t_s:.3f} s"
                )
            # MuJoCo answers a bad qpos, qvel or qacc by resetting the state (time too) with a
            # warning and stepping on: a clock behind this tick's start is that reset.
            if data.time < time_origin_s + t_s + half_step_s:
                reason = f"MuJoCo reset the simulation ({unstable_state_warning(data)})"
                self._event(t_s, "diverged", reason, "error")
                raise SimulationDiverged(f"{self.scenario.name}: {reason} at t = {t_s:.3f} s")
            fall = self.falls.check(data, t_s + self.control_period_s)
            if fall is not None:
                self._event(fall.time_s, "fall", fall.reason, "error")
                break
        return self._outcome(fall, ik_error, t_s)

    def _extend_run(self, plan_duration_s: float) -> None:
        """Run until the end of the plan's final stand when extra steps made the walk longer."""
        n_ticks = round(plan_duration_s / self.control_period_s)
        if n_ticks <= self.n_ticks:
            return
        if self.profile:
            grown = np.zeros((n_ticks, self.stage_s.shape[1]))
            grown[: self.stage_s.shape[0]] = self.stage_s
            self.stage_s = grown
        self.n_ticks = n_ticks

    def _touchdowns(self, t_s: float, est: StateEstimate) -> None:
        """Contact per foot from the ankle force, with hysteresis: touchdown above 50 N, lift-off
        below 15 N (``_last_contact``, what the touchdown delays use). The events also wait
        LIFTOFF_CONFIRM_S before a lift-off: a lifting sole's force crosses 15 N several times
        within a few ms, which logged up to four lift-offs per step. Events flush the log."""
        for foot in range(2):
            force = float(est.foot_force_z_n[foot])
            threshold = 15.0 if self._last_contact[foot] else 50.0
            contact = force > threshold
            if contact != self._last_contact[foot]:
                self._last_contact[foot] = contact
                self._below_since_s[foot] = math.nan if contact else t_s
                if contact and not self._contact_logged[foot]:
                    self._contact_event(t_s, foot, "touchdown", force)
            elif (
                not contact
                and self._contact_logged[foot]
                and t_s - self._below_since_s[foot] >= LIFTOFF_CONFIRM_S - 1e-9
            ):
                self._contact_event(
                    t_s, foot, "liftoff", force, below_15_n_since_s=self._below_since_s[foot]
                )

    def _contact_event(
        self, t_s: float, foot: int, kind: str, force: float, **extra: float
    ) -> None:
        side = "left" if foot == 0 else "right"
        self._event(t_s, kind, f"{side} foot", "info", foot=side, force_z_n=force, **extra)
        self._contact_logged[foot] = kind == "touchdown"

    def _stance_turn(self, t_s: float) -> None:
        """Report (once per single support) a stance sole that turns about the vertical on the
        ground by more than STANCE_TURN_REPORT_RAD: the simulator's pose, not the estimate. The
        whole robot turns with it, and the swing foot lands off its target by the lever."""
        sample = self.controller.sample
        swing = sample.swing_foot
        if swing < 0:
            return
        adjuster = self.controller.step_adjuster
        key = (
            sample.segment_index,
            swing,
            0 if adjuster is None else adjuster.extra_steps_added,
        )
        stance = 1 - swing
        xmat = self.data.site_xmat[self.robot.feet[stance].sole_site_id]
        yaw_rad = math.atan2(xmat[3], xmat[0])
        if key != self._stance_key:
            self._stance_key = key
            self._stance_yaw0_rad = yaw_rad
            self._stance_turn_reported = False
            return
        if self._stance_turn_reported:
            return
        turn_rad = math.remainder(yaw_rad - self._stance_yaw0_rad, math.tau)
        if abs(turn_rad) <= STANCE_TURN_REPORT_RAD:
            return
        self._stance_turn_reported = True
        segment = self.controller.plan.segments[sample.segment_index]
        side = "left" if stance == 0 else "right"
        self._event(
            t_s,
            "stance_foot_turned",
            f"the {side} stance foot turned {turn_rad:+.3f} rad on the ground in {segment.kind} "
            f"{segment.index} (more than {STANCE_TURN_REPORT_RAD} rad); the whole robot, swing "
            "foot included, turns with it",
            "warning",
            foot=side,
            turn_rad=turn_rad,
            segment=int(segment.index),
        )

    def _adjustment_events(self, adjuster: StepAdjuster, est: StateEstimate) -> None:
        for adjustment in adjuster.adjustments[self._adjustments_reported :]:
            x, y = adjustment.landing_xy_m
            dx, dy = adjustment.offset_from_original_xy_m
            mx, my = adjustment.moved_xy_m
            if adjustment.kind == "extra":
                self._event(
                    adjustment.time_s,
                    "extra_steps",
                    f"the CP left the final support: step {adjustment.step_index} lands at "
                    f"({x:.3f}, {y:.3f}) m in {adjustment.time_left_s:.2f} s, then the other foot "
                    f"beside it (the plan now has {adjustment.plan.gait.steps} steps)",
                    step=adjustment.step_index,
                    landing_xy_m=[x, y],
                    plan_steps=adjustment.plan.gait.steps,
                )
                continue
            if adjustment.kind == "landed":
                self._event(
                    adjustment.time_s,
                    "foothold_moved",
                    f"foot of step {adjustment.step_index} is down at ({x:.3f}, {y:.3f}) m, "
                    f"{mx:+.3f}, {my:+.3f} m from its foothold: the rest of the plan follows",
                    step=adjustment.step_index,
                    landing_xy_m=[x, y],
                    moved_xy_m=[mx, my],
                )
                self._landed_in_the_air(adjustment.time_s, adjustment.step_index, est)
                continue
            self._event(
                adjustment.time_s,
                "step_adjusted",
                f"step {adjustment.step_index} lands at ({x:.3f}, {y:.3f}) m (the predicted CP), "
                f"{dx:+.3f}, {dy:+.3f} m from its plan, "
                f"{adjustment.time_left_s:.3f} s before touchdown"
                + (
                    f", {adjustment.earlier_s:.2f} s earlier than planned"
                    if adjustment.earlier_s > 0.0
                    else f", {-adjustment.earlier_s:.2f} s later than planned"
                    if adjustment.earlier_s < -1e-9
                    else ""
                ),
                step=adjustment.step_index,
                landing_xy_m=[x, y],
                offset_xy_m=[dx, dy],
                earlier_s=adjustment.earlier_s,
            )
        self._adjustments_reported = len(adjuster.adjustments)

    def _landed_in_the_air(self, t_s: float, step_index: int, est: StateEstimate) -> None:
        """Warn when the step adjuster took a foot for landed while, in the simulator, it
        touches nothing: its ankle sensor read the foot's own weight and inertia (a foot brought
        down hard reads 30-60 N in the air). A check against the simulator, like the fall
        monitor; the controller does not see it."""
        foot = 0 if self.controller.plan.footholds[step_index + 1].side == "left" else 1
        if self.truth.foot_floor_force_z_n(self.model, self.data, foot) > 0.0:
            return
        side = "left" if foot == 0 else "right"
        ankle_n = float(est.foot_force_z_n[foot])
        self._event(
            t_s,
            "landed_in_the_air",
            f"the {side} foot of step {step_index} was taken for landed with {ankle_n:.0f} N at "
            "its ankle, but it touches nothing in the simulator (the sensor reads the foot's own "
            "weight and inertia; docs/step_adjustment.md, 'Landing read from the force alone')",
            "warning",
            step=step_index,
            foot=side,
            ankle_force_z_n=ankle_n,
        )

    def _push_event(self, t_s: float, what: str, push: ScheduledPush) -> None:
        impulse = push.impulse_n_s
        dv = impulse / self.robot.total_mass_kg
        self._event(
            t_s,
            f"push_{what}",
            f"push {push.index} on {push.body_name}: {push.force_world_n.tolist()} N for "
            f"{push.duration_s} s, impulse {np.linalg.norm(impulse):.2f} N s, "
            f"CoM velocity change {np.linalg.norm(dv):.3f} m/s",
            force_n=push.force_world_n.tolist(),
            impulse_n_s=impulse.tolist(),
            com_velocity_change_m_s=dv.tolist(),
            body=push.body_name,
        )

    def _monitor(self, truth: StateEstimate) -> None:
        mon, c = self.monitor, self.controller
        s, out = c.sample, c.output
        cp_err = math.hypot(
            truth.cp_xy_m[0] - s.cp_ref_xy_m[0], truth.cp_xy_m[1] - s.cp_ref_xy_m[1]
        )
        adj = math.hypot(
            out.zmp_applied_xy_m[0] - s.zmp_ref_xy_m[0], out.zmp_applied_xy_m[1] - s.zmp_ref_xy_m[1]
        )
        mon.samples += 1
        mon.recent_com_speed_m_s.append(math.hypot(truth.com_vel_m_s[0], truth.com_vel_m_s[1]))
        mon.cp_error_sq_sum += cp_err * cp_err
        mon.cp_error_max = max(mon.cp_error_max, cp_err)
        mon.zmp_adj_sq_sum += adj * adj
        mon.zmp_adj_max = max(mon.zmp_adj_max, adj)
        mon.ticks += 1
        if out.saturated:
            mon.saturated_ticks += 1
        if c.polygon is not None:
            mon.min_margin = min(
                mon.min_margin,
                _polygon_margin_m(c.polygon, out.zmp_desired_xy_m[0], out.zmp_desired_xy_m[1]),
            )

    def _still_falling(self, max_outside_m: float) -> Fall | None:
        """A fall at the end of the run if the walk ended with the true CP more than
        ``max_outside_m`` outside both soles (the LIPM cannot stop it there: the run only ended
        before the fall did)."""
        truth = self.truth.update(self.model, self.data)
        outside = cp_outside_feet_m(self.robot, self.data, truth.cp_xy_m)
        if outside <= max_outside_m:
            return None
        end_s = self.ticks_run * self.control_period_s
        fall = Fall(
            end_s,
            f"still falling when the run ended: the CP is {outside:.3f} m outside the feet, "
            f"beyond {max_outside_m:.3f} m",
        )
        self._event(end_s, "fall", fall.reason, "error")
        return fall

    def _outcome(self, fall: Fall | None, ik_error: IKError | None, t_s: float) -> RunOutcome:
        mon = self.monitor
        n = max(mon.samples, 1)
        pelvis = self.data.xpos[self.robot.pelvis_body_id]
        # The controller's plan: with step adjustment the stop point moves with the footsteps.
        final_rest = self.controller.plan.final_rest_xy_m
        stop_x = final_rest[0] + float(self.pelvis_offset_xy_m[0])
        stop_y = final_rest[1] + float(self.pelvis_offset_xy_m[1])
        final_error = math.hypot(float(pelvis[0]) - stop_x, float(pelvis[1]) - stop_y)
        metrics = {
            "max_cp_error_m": mon.cp_error_max,
            "rms_cp_error_m": math.sqrt(mon.cp_error_sq_sum / n),
            "peak_zmp_adjustment_m": mon.zmp_adj_max,
            "rms_zmp_adjustment_m": math.sqrt(mon.zmp_adj_sq_sum / n),
            "zmp_saturated_time_s": mon.saturated_ticks * self.monitor_period_s,
            "min_zmp_margin_m": mon.min_margin if math.isfinite(mon.min_margin) else 0.0,
        }
        landings = self.landings
        if landings.delays_s:
            # Falls too: a late foot is often why.
            metrics["max_touchdown_delay_s"] = max(landings.delays_s)
            metrics["mean_touchdown_delay_s"] = sum(landings.delays_s) / len(landings.delays_s)
        end_check = self.scenario.fall.end_cp_outside_max_m
        finished = self.ticks_run >= self.n_ticks
        if fall is None and ik_error is None and end_check is not None and finished:
            fall = self._still_falling(end_check)
        fell = fall is not None or ik_error is not None
        reason = (
            fall.reason if fall is not None else (f"IK failure: {ik_error}" if ik_error else "")
        )
        arrived: bool | None = None
        if not fell:
            # Not a fall: a finished walk that stops off its plan is reported as not arrived and
            # judged against the scenario's arrival expectation.
            metrics["final_position_error_m"] = final_error
            if finished and mon.recent_com_speed_m_s:
                metrics["final_com_speed_m_s"] = max(mon.recent_com_speed_m_s)
            arrived = final_error <= self.scenario.fall.final_position_tolerance_m
        return RunOutcome(
            name=self.scenario.name,
            model="walker",
            fell=fell,
            fall_time_s=(fall.time_s if fall is not None else (t_s if fell else None)),
            fall_reason=reason,
            captured=None,
            arrived=arrived,
            metrics=metrics,
            events=tuple(mon.events),
        )
