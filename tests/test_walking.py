"""Full-body walking pieces: estimator vs truth, gravity feedforward, eq. (9), determinism."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from walker_sim.control.estimator import GroundTruth, KinematicEstimator, StateEstimate
from walker_sim.control.gravity_feedforward import GravityFeedforward
from walker_sim.control.zmp_control import ZmpController, saturation_target_xy_m
from walker_sim.core.lipm import lipm_omega_per_s
from walker_sim.errors import SimulationDiverged
from walker_sim.robot import names
from walker_sim.robot.walker import load_walker, q_pin_from_mj
from walker_sim.runner import run_scenario
from walker_sim.scenario import LoadedScenario, parse_scenario
from walker_sim.sim.scene import build_scene


@pytest.fixture(scope="module")
def standing():
    robot = load_walker()
    scene = build_scene("rigid")
    data = mujoco.MjData(scene.mj_model)
    key = mujoco.mj_name2id(scene.mj_model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    mujoco.mj_resetDataKeyframe(scene.mj_model, data, key)
    mujoco.mj_forward(scene.mj_model, data)
    return robot, scene, data


def test_estimator_matches_ground_truth_standing_and_pushed(standing) -> None:
    robot, scene, data = standing
    data = mujoco.MjData(scene.mj_model)
    key = mujoco.mj_name2id(scene.mj_model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    mujoco.mj_resetDataKeyframe(scene.mj_model, data, key)
    mujoco.mj_forward(scene.mj_model, data)
    omega = lipm_omega_per_s(0.668)
    estimator = KinematicEstimator(robot, omega)
    estimator.reset(1, data.site_xpos[robot.right_foot.sole_site_id].copy())
    truth = GroundTruth(robot, omega, scene.floor_geom_id, scene.foot_geom_ids)
    for _ in range(500):
        mujoco.mj_step(scene.mj_model, data)
    est, gt = estimator.update(data), truth.update(scene.mj_model, data)
    np.testing.assert_allclose(est.com_m, gt.com_m, atol=2e-3)
    np.testing.assert_allclose(est.zmp_xy_m, gt.zmp_xy_m, atol=3e-3)
    # Sole orientations from the IMU and the encoders match the sole sites' (they set the
    # step adjustment's tilt clearance).
    np.testing.assert_allclose(est.sole_rotation, gt.sole_rotation, atol=2e-3)
    assert abs(est.total_force_z_n - 46.0 * 9.81) < 40.0  # the feet's own weight is not seen
    data.xfrc_applied[robot.pelvis_body_id, 0] = 60.0
    worst = np.zeros(3)
    for _ in range(200):
        mujoco.mj_step(scene.mj_model, data)
        est, gt = estimator.update(data), truth.update(scene.mj_model, data)
        worst = np.maximum(
            worst,
            [
                np.abs(est.com_m - gt.com_m).max(),
                np.abs(est.cp_xy_m - gt.cp_xy_m).max(),
                np.abs(est.zmp_xy_m - gt.zmp_xy_m).max(),
            ],
        )
    assert gt.com_vel_m_s[0] > 0.05  # the push moved the robot
    assert worst[0] < 3e-3 and worst[1] < 1e-2 and worst[2] < 1.5e-2, worst


def test_foot_floor_force_is_the_ground_truth_per_foot_and_zero_in_the_air(standing) -> None:
    """What the landed_in_the_air warning reads: the floor's force on one foot in MuJoCo."""
    robot, scene, _ = standing
    model = scene.mj_model
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    mujoco.mj_resetDataKeyframe(model, data, key)
    for _ in range(300):
        mujoco.mj_step(model, data)
    truth = GroundTruth(robot, lipm_omega_per_s(0.668), scene.floor_geom_id, scene.foot_geom_ids)
    gt = truth.update(model, data)
    per_foot = [truth.foot_floor_force_z_n(model, data, foot) for foot in range(2)]
    np.testing.assert_allclose(per_foot, gt.foot_force_z_n, rtol=0, atol=1e-9)
    assert min(per_foot) > 100.0  # both feet carry the robot
    # Raised 5 cm (the whole robot, so neither foot touches): nothing on either foot.
    data.qpos[2] += 0.05
    mujoco.mj_forward(model, data)
    assert [truth.foot_floor_force_z_n(model, data, foot) for foot in range(2)] == [0, 0]


def _hold_error(robot, scene, with_feedforward: bool) -> float:
    model = scene.mj_model
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    mujoco.mj_resetDataKeyframe(model, data, key)
    q_key = data.qpos[robot.joint_qpos_adr].copy()
    target = q_key.copy()
    if with_feedforward:
        ff = GravityFeedforward(robot)
        tau = ff.torques(q_pin_from_mj(data.qpos.copy()), (0.5, 0.5))
        target = q_key + tau / ff.stiffness_nm_per_rad
    robot.ctrl_from_q_joints(target, out=data.ctrl)
    for _ in range(1000):
        mujoco.mj_step(model, data)
    leg = robot.leg_joint_index
    return float(np.abs(data.qpos[robot.joint_qpos_adr] - q_key)[leg].max())


def test_gravity_feedforward_removes_the_servo_sag(standing) -> None:
    robot, scene, _ = standing
    without = _hold_error(robot, scene, with_feedforward=False)
    with_ff = _hold_error(robot, scene, with_feedforward=True)
    assert without > 3e-3  # the sag is real: a few milliradians at the knees
    assert with_ff < 0.2 * without, (with_ff, without)


def test_eq9_moves_the_com_shift_towards_the_measured_zmp() -> None:
    control = ZmpController(gain=1.0, mass_kg=46.0, com_height_m=0.668, period_s=1e-3)
    for _ in range(50):
        control.update(np.array([0.02, -0.01]), np.zeros(2), 46.0 * 9.81)
    # Measured ZMP ahead (x) and right (y) of the desired one: the CoM reference accelerates
    # the same way, which a position-controlled robot answers with a ZMP back towards p_d.
    assert control.shift_vel_xy_m_s[0] > 0.0 and control.shift_vel_xy_m_s[1] < 0.0
    expected_acc = 1.0 * 9.81 / 0.668 * 0.02
    assert abs(control.shift_vel_xy_m_s[0] - expected_acc * 0.05) < 0.1 * expected_acc * 0.05


def test_eq9_shift_stiffness_holds_a_steady_error_at_k_e_over_k() -> None:
    # ẍ_d = k (p − p_d) − D ẋ_d − K x_d: a constant ZMP error e holds the shift at k e / K
    # instead of integrating it without end (K = 0).
    weight_n, stiffness = 46.0 * 9.81, 8.0
    control = ZmpController(
        gain=1.0,
        mass_kg=46.0,
        com_height_m=0.668,
        period_s=1e-3,
        damping_per_s=8.0,
        stiffness_per_s2=stiffness,
    )
    error_xy_m = np.array([0.02, -0.01])
    for _ in range(30_000):
        control.update(error_xy_m, np.zeros(2), weight_n)
    k = 1.0 * weight_n / (46.0 * 0.668)
    np.testing.assert_allclose(control.shift_xy_m, k * error_xy_m / stiffness, rtol=1e-6)


def test_eq9_shift_stiffness_lets_a_held_shift_decay_as_the_closed_form() -> None:
    # No ZMP error, shift x0 at rest: x(t) = x0 (r2 e^{r1 t} − r1 e^{r2 t}) / (r2 − r1), with
    # r1,2 the roots of r² + D r + K = 0 (overdamped for D = 8 /s, K = 8 /s²).
    damping, stiffness, dt = 8.0, 8.0, 1e-3
    control = ZmpController(
        gain=1.0,
        mass_kg=46.0,
        com_height_m=0.668,
        period_s=dt,
        damping_per_s=damping,
        stiffness_per_s2=stiffness,
    )
    control.shift_xy_m[:] = [0.08, -0.05]
    root = math.sqrt(damping**2 / 4.0 - stiffness)
    r1, r2 = -damping / 2.0 + root, -damping / 2.0 - root
    for tick in range(1, 3001):
        control.update(np.zeros(2), np.zeros(2), 46.0 * 9.81)
        if tick % 500 == 0:
            t = tick * dt
            ratio = (r2 * math.exp(r1 * t) - r1 * math.exp(r2 * t)) / (r2 - r1)
            np.testing.assert_allclose(
                control.shift_xy_m, ratio * np.array([0.08, -0.05]), atol=1e-3 * 0.08
            )
    assert abs(control.shift_xy_m[0]) < 0.04 * 0.08  # forgotten within 3 s (slow pole 1.17 /s)


def test_eq9_without_stiffness_keeps_a_shift_where_the_error_left_it() -> None:
    control = ZmpController(
        gain=1.0, mass_kg=46.0, com_height_m=0.668, period_s=1e-3, damping_per_s=8.0
    )
    control.shift_xy_m[:] = [0.08, -0.05]
    for _ in range(3000):
        control.update(np.zeros(2), np.zeros(2), 46.0 * 9.81)
    np.testing.assert_array_equal(control.shift_xy_m, [0.08, -0.05])


@pytest.mark.parametrize(
    ("measured", "target"),
    [
        ((0.60, -0.09), (0.60, -0.09)),  # between the projection and the law's ZMP
        ((0.75, -0.09), (0.70, -0.09)),  # beyond the law's ZMP: back to it
        ((0.50, -0.09), (0.57, -0.09)),  # inside the projection: back to it, as without it
        ((0.60, -0.12), (0.60, -0.10)),  # per axis (y projected from -0.08 to -0.10)
        ((0.60, 0.0), (0.60, -0.08)),
    ],
)
def test_saturation_target_takes_a_measured_zmp_between_projection_and_law_as_on_target(
    measured: tuple[float, float], target: tuple[float, float]
) -> None:
    applied, wanted = np.array([0.57, -0.10]), np.array([0.70, -0.08])
    out = np.zeros(2)
    got = saturation_target_xy_m(np.array(measured), applied, wanted, out)
    assert got is out
    np.testing.assert_allclose(got, target, atol=1e-15)


def test_saturation_target_leaves_an_axis_without_the_anti_windup_at_the_applied_zmp() -> None:
    applied, wanted, measured = (
        np.array([0.57, -0.10]),
        np.array([0.70, -0.08]),
        np.array([0.60, -0.09]),
    )
    both = saturation_target_xy_m(measured, applied, wanted, np.zeros(2))
    np.testing.assert_array_equal(both, [0.60, -0.09])
    x_only = saturation_target_xy_m(measured, applied, wanted, np.zeros(2), (True, False))
    np.testing.assert_array_equal(x_only, [0.60, -0.10])
    y_only = saturation_target_xy_m(measured, applied, wanted, np.zeros(2), (False, True))
    np.testing.assert_array_equal(y_only, [0.57, -0.09])


@pytest.mark.parametrize(
    ("controller", "axes"),
    [
        ({}, (False, False)),  # fixed footholds: the paper's eq. (9)
        ({"step_adjustment": {"enabled": True}}, (True, True)),
        ({"sagittal": {"law": "cpt"}, "step_adjustment": {"enabled": True}}, (False, True)),
        (
            {
                "sagittal": {"law": "cpt"},
                "lateral": {"law": "cpt"},
                "step_adjustment": {"enabled": True},
            },
            (False, False),
        ),
        ({"zmp_saturation_anti_windup": True}, (True, True)),
        ({"lateral": {"law": "cpt"}, "zmp_saturation_anti_windup": True}, (True, True)),
        (
            {"zmp_saturation_anti_windup": False, "step_adjustment": {"enabled": True}},
            (False, False),
        ),
    ],
)
def test_the_anti_windup_is_on_by_default_with_stepping_for_every_law_but_cpt(
    controller: dict[str, object], axes: tuple[bool, bool]
) -> None:
    from walker_sim.control.scenario_run import anti_windup_axes
    from walker_sim.scenario import ControllerConfig

    assert anti_windup_axes(ControllerConfig.model_validate(controller)) == axes


def test_saturation_target_is_the_applied_zmp_without_a_projection() -> None:
    applied = np.array([0.31, -0.02])
    for measured in ([0.5, 0.5], [0.0, -0.3], [0.31, -0.02]):
        got = saturation_target_xy_m(np.array(measured), applied, applied.copy(), np.zeros(2))
        np.testing.assert_array_equal(got, applied)


def test_eq9_with_the_anti_windup_target_does_not_wind_up_on_a_toe() -> None:
    """A foot rolling on its toe (measured ZMP at the edge, beyond the projected one): the point
    target winds the shift up towards the fall, the interval target leaves it at zero."""
    applied, wanted, measured = np.array([0.57, 0.0]), np.array([0.70, 0.0]), np.array([0.60, 0.0])
    point, interval = (ZmpController(1.0, 46.0, 0.668, 1e-3, damping_per_s=8.0) for _ in range(2))
    target = np.zeros(2)
    for _ in range(3000):
        point.update(measured, applied, 46.0 * 9.81)
        interval.update(
            measured, saturation_target_xy_m(measured, applied, wanted, target), 46.0 * 9.81
        )
    assert point.shift_xy_m[0] == pytest.approx(0.1)  # at its clamp, CoM reference forward
    np.testing.assert_array_equal(interval.shift_xy_m, [0.0, 0.0])


SHORT_WALK = """\
model: walker
gait: {steps: 2, step_length_m: 0.2, step_width_m: 0.205, step_period_s: 1.2,
       double_support_s: 0.36, initial_double_support_s: 1.2, final_stand_s: 1.0}
controller: {sagittal: {law: ecps}, lateral: {law: ecpt}}
walker: {ground: {kind: lawn}}
pushes:
  - {force_n: [20, 10, 0], duration_s: 0.1, start: {step: 2, phase: 0.5}}
log: {rate_hz: 100}
expect: {fall: false}
"""


@pytest.mark.slow
def test_same_scenario_gives_the_same_log_bit_for_bit(tmp_path: Path) -> None:
    loaded = LoadedScenario(parse_scenario(SHORT_WALK, "short.yaml", "short"), None, SHORT_WALK)
    outcome_a, verdict = run_scenario(loaded, tmp_path / "a.mcap")
    outcome_b, _ = run_scenario(loaded, tmp_path / "b.mcap")
    assert verdict.passed, verdict.mismatches
    assert outcome_a == outcome_b
    assert (tmp_path / "a.mcap").read_bytes() == (tmp_path / "b.mcap").read_bytes()
    pushes = [e for e in outcome_a.events if "push_start" in e]
    assert len(pushes) == 1 and "impulse 2.24 N s" in pushes[0]


def test_saturated_time_is_counted_in_metric_samples_of_the_control_period() -> None:
    """Above 10 ms the metrics are sampled every tick: a saturated sample counts one period.
    (A push makes the desired ZMP leave the feet; the verdict does not matter here.)"""
    from walker_sim.control.scenario_run import prepare_walker_run

    text = """\
model: walker
gait: {steps: 1, step_period_s: 1.2, double_support_s: 0.36, initial_double_support_s: 0.6,
       final_stand_s: 0.4}
walker: {control_period_s: 0.02}
pushes: [{force_n: [120, 0, 0], duration_s: 0.2, start: {step: 1, phase: 0.3}}]
expect: {fall: true}
"""
    scenario = parse_scenario(text, "slow_control.yaml", "slow_control")
    run = prepare_walker_run(LoadedScenario(scenario, None, text))
    outcome = run.run(None)
    assert run.monitor_every == 1 and run.monitor.saturated_ticks > 0
    saturated_s = outcome.metrics["zmp_saturated_time_s"]
    assert saturated_s == pytest.approx(run.monitor.saturated_ticks * 0.02)
    assert outcome.fell and "final_com_speed_m_s" not in outcome.metrics


_ONE_STEP = """\
model: walker
gait: {steps: 1, step_period_s: 1.2, double_support_s: 0.36, initial_double_support_s: 0.6,
       final_stand_s: 0.4}
expect: {fall: false}
"""


def test_final_com_speed_is_the_largest_true_com_speed_of_the_last_half_second() -> None:
    """The rest metric: the true CoM's horizontal speed sampled at 100 Hz, the largest of the
    last 0.5 s (50 samples) of a walk that ran to its end; a fall has none."""
    from walker_sim.control.scenario_run import prepare_walker_run

    text = _ONE_STEP.replace("final_stand_s: 0.4", "final_stand_s: 1.5")
    assert text != _ONE_STEP
    scenario = parse_scenario(text, "one_step.yaml", "one_step")
    run = prepare_walker_run(LoadedScenario(scenario, None, text))
    speeds: list[float] = []
    monitor = run._monitor

    def watched(truth: StateEstimate) -> None:
        speeds.append(math.hypot(truth.com_vel_m_s[0], truth.com_vel_m_s[1]))
        monitor(truth)

    run._monitor = watched  # type: ignore[method-assign]
    outcome = run.run(None)
    assert not outcome.fell
    assert len(speeds) == run.monitor.samples > 50
    assert outcome.metrics["final_com_speed_m_s"] == max(speeds[-50:])
    # The window is the end of the walk, where the robot stands, not its fastest moment.
    assert outcome.metrics["final_com_speed_m_s"] < 0.02 < max(speeds)


def test_servo_targets_move_linearly_over_a_long_control_period() -> None:
    """With 5 physics steps per control period, each step's servo targets lie on the line from
    the last period's command to the new one, and reach the new one on the period's last step."""
    from walker_sim.control.scenario_run import prepare_walker_run

    text = _ONE_STEP + "walker: {control_period_s: 0.005}\n"
    run = prepare_walker_run(LoadedScenario(parse_scenario(text, "s.yaml", "s"), None, text))
    run.n_ticks = 200
    commands = [run.data.ctrl.copy()]
    step = mujoco.mj_step

    def recording_step(model: mujoco.MjModel, data: mujoco.MjData) -> None:
        commands.append(data.ctrl.copy())
        step(model, data)

    run.physics_step = recording_step
    run.run(None)
    ctrl = np.array(commands)
    assert ctrl.shape[0] == 1 + 200 * 5
    moved = 0.0
    for tick in range(200):
        start, period = ctrl[5 * tick], ctrl[5 * tick + 1 : 5 * tick + 6]
        for j in range(5):
            expected = start + (j + 1) / 5 * (period[-1] - start)
            np.testing.assert_allclose(period[j], expected, rtol=0, atol=1e-12)
        moved = max(moved, float(np.abs(period[-1] - start).max()))
    assert moved > 1e-4  # the targets do move: the test is not of a robot standing still


@pytest.mark.slow
def test_a_nominal_walk_arrives_with_a_20_ms_controller() -> None:
    """Held still over each period, the servo targets made this walk fall at 4 ms and longer."""
    text = (Path(__file__).parents[1] / "scenarios/walker/nominal_ecpt_rigid.yaml").read_text()
    text = text.replace("walker:\n", "walker:\n  control_period_s: 0.02\n", 1)
    outcome, verdict = run_scenario(
        LoadedScenario(parse_scenario(text, "p20.yaml", "p20"), None, text), None
    )
    assert not outcome.fell and verdict.passed, verdict.mismatches


@pytest.mark.parametrize("ik_period_s", [None, 0.004])
def test_the_ik_runs_every_tick_unless_given_a_period(ik_period_s: float | None) -> None:
    """By default one IK solve per tick; with ik_period_s one per period, and the joint targets
    on a straight line from one solve's answer to the next in between."""
    from walker_sim.control.scenario_run import prepare_walker_run

    text = _ONE_STEP
    if ik_period_s is not None:
        text += f"walker: {{ik_period_s: {ik_period_s}}}\n"
    scenario = parse_scenario(text, "one_step.yaml", "one_step")
    run = prepare_walker_run(LoadedScenario(scenario, None, text))
    controller = run.controller
    targets = []
    tick = controller.tick

    def recording_tick(time_s, est):
        q = tick(time_s, est)
        targets.append(q.copy())
        return q

    controller.tick = recording_tick  # type: ignore[method-assign]
    outcome = run.run(None)
    assert not outcome.fell
    every = 1 if ik_period_s is None else 4
    assert controller.ik_solves == -(-run.ticks_run // every)
    if every > 1:
        q = np.array(targets)
        # Within each hold the targets step by the same amount each tick.
        steps = np.diff(q, axis=0)
        for start in range(every, len(q) - every, every):  # the solves are at 0, 4, 8, ...
            hold = steps[start : start + every - 1]
            assert np.allclose(hold, hold[0], atol=1e-12)
            # ... and those steps add up to the move from the last answer to this one (a hold
            # that kept the targets still and then jumped would not).
            moved = q[start + every - 1] - q[start - 1]
            assert np.allclose(moved, every * hold[0], atol=1e-9)
        assert np.abs(steps).max() > 1e-4


@pytest.mark.parametrize("field", ["qvel", "qacc"])
def test_a_state_that_mujoco_resets_is_a_divergence_not_a_fall(
    field: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """MuJoCo answers a NaN in qvel (or in qacc) by resetting the state and stepping on; the run
    must stop there as diverged (exit 3), not walk on from the keyframe pose or later report a
    fall. Before the check the NaN run went on and ended as a fall."""
    from walker_sim.control.scenario_run import prepare_walker_run

    monkeypatch.chdir(tmp_path)  # MuJoCo writes its warning to MUJOCO_LOG.TXT here

    run = prepare_walker_run(
        LoadedScenario(parse_scenario(_ONE_STEP, "s.yaml", "s"), None, _ONE_STEP)
    )
    step = mujoco.mj_step
    calls = 0

    def poisoning_step(model: mujoco.MjModel, data: mujoco.MjData) -> None:
        nonlocal calls
        calls += 1
        if calls == 300:
            if field == "qvel":
                data.qvel[3] = np.nan
            else:
                data.qfrc_applied[7] = 1e12  # a huge force: a qacc over MuJoCo's 1e10 bound
        step(model, data)

    run.physics_step = poisoning_step
    with pytest.raises(SimulationDiverged, match="MuJoCo reset the simulation"):
        run.run(None)
    assert run.ticks_run == 300


def test_a_lift_off_that_chatters_is_one_event_and_the_delays_see_the_raw_contact() -> None:
    """A lifting sole's force crossed 15 N several times within a few ms, which logged up to four
    lift-offs per step. The events wait 10 ms below 15 N; the contact the touchdown delays use
    (and the old events followed) changes at once."""
    from walker_sim.control.scenario_run import LIFTOFF_CONFIRM_S, prepare_walker_run

    run = prepare_walker_run(
        LoadedScenario(parse_scenario(_ONE_STEP, "s.yaml", "s"), None, _ONE_STEP)
    )
    est = StateEstimate()
    left = [200.0, 10.0, 20.0, 10.0, 30.0, 10.0] + [5.0] * 12 + [60.0, 10.0, 100.0]
    raw_contact = []
    for tick, force in enumerate(left):
        est.foot_force_z_n[:] = (force, 300.0)
        run._touchdowns(tick * 0.001, est)
        raw_contact.append(run._last_contact[0])
    events = [e.split(": ")[0].split(" s ")[1] for e in run.monitor.events if "left foot" in e]
    # Raw: off at 10 N, on only above 50 N again (hysteresis), so the 20 and 30 N ticks are off.
    assert raw_contact[:6] == [True, False, False, False, False, False]
    assert raw_contact[18:] == [True, False, True]
    # Events: one lift-off, confirmed 10 ms after the force first fell below 15 N (tick 1), then
    # one touchdown at 60 N; the 10 N dip after it lasts one tick and is no event.
    assert events == ["liftoff", "touchdown"]
    liftoff_s = float(next(e for e in run.monitor.events if "liftoff" in e).split()[0])
    assert liftoff_s == pytest.approx(0.001 + LIFTOFF_CONFIRM_S)
