"""A stance sole that turns on the ground is reported once per single support, with its turn."""

from __future__ import annotations

import math

import mujoco
import pytest

from walker_sim.control.scenario_run import STANCE_TURN_REPORT_RAD, WalkerRun, prepare_walker_run
from walker_sim.scenario import LoadedScenario, parse_scenario

ONE_STEP = """\
model: walker
gait: {steps: 1, step_period_s: 1.2, double_support_s: 0.36, initial_double_support_s: 0.6,
       final_stand_s: 0.5}
walker: {ground: {kind: rigid}}
expect: {fall: false}
"""


@pytest.fixture
def run() -> WalkerRun:
    text = ONE_STEP
    return prepare_walker_run(LoadedScenario(parse_scenario(text, "s.yaml", "s"), None, text))


def _turn_robot(run: WalkerRun, yaw_rad: float) -> None:
    """Turn the whole robot about the vertical by yaw_rad (the free joint's quaternion)."""
    w, z = math.cos(0.5 * yaw_rad), math.sin(0.5 * yaw_rad)
    run.data.qpos[3:7] = [w, 0.0, 0.0, z]
    mujoco.mj_kinematics(run.model, run.data)


def _in_single_support(run: WalkerRun, segment: int, swing_foot: int) -> None:
    sample = run.controller.sample
    sample.segment_index = segment
    sample.swing_foot = swing_foot


def _turn_events(run: WalkerRun) -> list[str]:
    return [e for e in run.monitor.events if "stance_foot_turned" in e]


def test_a_turn_beyond_the_threshold_is_reported_once_with_its_foot_and_angle(
    run: WalkerRun,
) -> None:
    _turn_robot(run, 0.0)
    _in_single_support(run, 1, swing_foot=0)  # the right foot stands
    run._stance_turn(1.0)  # the single support begins: its yaw is the reference
    _turn_robot(run, 0.5 * STANCE_TURN_REPORT_RAD)
    run._stance_turn(1.01)
    assert _turn_events(run) == []
    _turn_robot(run, 0.12)
    run._stance_turn(1.02)
    _turn_robot(run, 0.3)
    run._stance_turn(1.03)
    events = _turn_events(run)
    assert len(events) == 1
    assert events[0].startswith("1.020 s stance_foot_turned: the right stance foot turned +0.120")


def test_each_single_support_is_measured_from_its_own_start(run: WalkerRun) -> None:
    _turn_robot(run, 0.3)  # turned already when the step begins: no turn in this step
    _in_single_support(run, 1, swing_foot=1)
    run._stance_turn(1.0)
    run._stance_turn(1.01)
    assert _turn_events(run) == []
    _turn_robot(run, 0.3 - 0.08)
    run._stance_turn(1.02)
    assert len(_turn_events(run)) == 1
    assert "the left stance foot turned -0.080" in _turn_events(run)[0]
    # The next single support starts afresh from where the foot now is.
    _in_single_support(run, 2, swing_foot=0)
    run._stance_turn(2.0)
    run._stance_turn(2.01)
    assert len(_turn_events(run)) == 1
    _turn_robot(run, 0.3 - 0.08 + 0.06)
    run._stance_turn(2.02)
    assert len(_turn_events(run)) == 2


def test_double_support_is_not_watched(run: WalkerRun) -> None:
    _in_single_support(run, 0, swing_foot=-1)
    run._stance_turn(0.5)
    _turn_robot(run, 0.4)
    run._stance_turn(0.51)
    assert _turn_events(run) == []


def test_the_turn_wraps_around_pi(run: WalkerRun) -> None:
    _turn_robot(run, math.pi - 0.01)
    _in_single_support(run, 1, swing_foot=0)
    run._stance_turn(1.0)
    _turn_robot(run, -math.pi + 0.01)  # 0.02 rad on, across the branch cut
    run._stance_turn(1.01)
    assert _turn_events(run) == []
