"""The late-foot reach: a foot not down when its swing ends keeps reaching below the ground."""

from __future__ import annotations

import math

import pytest

from walker_sim.control.late_foot_reach import LateFootReach, LateFootReachParams
from walker_sim.errors import InputError

DT = 0.001
UP, DOWN = (False, True), (True, True)  # left foot not down / down; the right foot down


def test_a_foot_down_when_its_swing_ends_does_not_reach() -> None:
    reach = LateFootReach(LateFootReachParams(), DT)
    reach.update(1, -1, 0, (False, True))  # single support, left foot swinging
    reach.update(2, 0, -1, DOWN)  # its swing ends with it down
    for _ in range(100):
        reach.update(2, 0, -1, DOWN)
    assert reach.depth_m == [0.0, 0.0]


def test_a_late_foot_reaches_down_at_its_speed_up_to_its_depth_then_comes_back() -> None:
    params = LateFootReachParams(speed_m_s=0.2, max_depth_m=0.04, release_s=0.2)
    reach = LateFootReach(params, DT)
    reach.update(1, -1, 0, (False, True))
    ticks = 0
    for _ in range(50):  # 50 ms late: 1 cm below the ground
        reach.update(2, 0, -1, UP)
        ticks += 1
    assert reach.depth_m[0] == pytest.approx(0.2 * ticks * DT)
    assert reach.depth_m[1] == 0.0
    for _ in range(1000):  # never down: held at the deepest
        reach.update(2, 0, -1, UP)
    assert reach.depth_m[0] == pytest.approx(0.04)
    reach.update(2, 0, -1, DOWN)  # down: back to the ground over release_s
    release_ticks = 1
    while reach.depth_m[0] > 0.0:
        reach.update(2, 0, -1, DOWN)
        release_ticks += 1
        assert release_ticks < 10_000
    assert release_ticks * DT == pytest.approx(0.2, abs=2 * DT)
    # Down again later in the same support: nothing more.
    for _ in range(10):
        reach.update(2, 0, -1, UP)
    assert reach.depth_m == [0.0, 0.0]


def test_a_late_foot_still_reaches_as_the_stance_foot_and_resets_when_it_swings() -> None:
    reach = LateFootReach(LateFootReachParams(speed_m_s=0.2), DT)
    reach.update(2, 0, -1, UP)
    reach.update(2, 0, -1, UP)
    for _ in range(10):  # the double support is over; the right foot swings
        reach.update(2, -1, 1, (False, False))
    assert reach.depth_m[0] == pytest.approx(0.2 * 12 * DT)
    reach.update(3, -1, 0, (False, True))  # the left foot lifts for its next swing
    assert reach.depth_m[0] == 0.0


@pytest.mark.parametrize("name", ["speed_m_s", "max_depth_m", "release_s"])
@pytest.mark.parametrize("bad", [0.0, -1.0, math.inf, math.nan])
def test_bad_reach_parameters_are_refused(name: str, bad: float) -> None:
    with pytest.raises(InputError, match=name):
        LateFootReachParams(**{name: bad})  # type: ignore[arg-type]


def test_the_reach_setting_reaches_the_adjuster_and_is_off_by_default() -> None:
    from walker_sim.control.scenario_run import step_adjustment_params
    from walker_sim.control.step_adjustment import StepAdjustmentParams
    from walker_sim.scenario import StepAdjustmentConfig

    assert StepAdjustmentConfig().late_foot_reach_m_s is None
    assert StepAdjustmentParams().late_foot_reach is None
    config = StepAdjustmentConfig(enabled=True, late_foot_reach_m_s=0.3, late_foot_reach_max_m=0.02)
    assert step_adjustment_params(config) == StepAdjustmentParams(
        late_foot_reach=LateFootReachParams(speed_m_s=0.3, max_depth_m=0.02)
    )
    with pytest.raises(ValueError, match="late_foot_reach_m_s"):
        StepAdjustmentConfig(enabled=True, late_foot_reach_m_s=0.0)


def test_a_late_foot_reaches_only_while_the_robot_falls_away_from_it_when_so_set() -> None:
    params = LateFootReachParams(speed_m_s=0.2, only_falling_away=True)
    away, toward = LateFootReach(params, DT), LateFootReach(params, DT)
    for reach, falling_away in ((away, True), (toward, False)):
        reach.update(1, -1, 0, (False, True))
        for _ in range(20):  # late by 20 ms; the test is made when its swing ends
            reach.update(2, 0, -1, UP, falling_away)
    assert away.depth_m[0] == pytest.approx(0.2 * 20 * DT)
    assert toward.depth_m == [0.0, 0.0]
    # Without the setting the side plays no part.
    plain = LateFootReach(LateFootReachParams(speed_m_s=0.2), DT)
    plain.update(1, -1, 0, (False, True))
    for _ in range(20):
        plain.update(2, 0, -1, UP, False)
    assert plain.depth_m[0] == pytest.approx(0.2 * 20 * DT)


def test_the_falling_away_setting_reaches_the_reach_and_needs_its_speed() -> None:
    from walker_sim.control.scenario_run import step_adjustment_params
    from walker_sim.scenario import StepAdjustmentConfig

    assert StepAdjustmentConfig().late_foot_reach_only_falling_away is False
    config = StepAdjustmentConfig(
        enabled=True, late_foot_reach_m_s=0.2, late_foot_reach_only_falling_away=True
    )
    params = step_adjustment_params(config)
    assert params is not None
    assert params.late_foot_reach == LateFootReachParams(speed_m_s=0.2, only_falling_away=True)
    with pytest.raises(ValueError, match="late_foot_reach_only_falling_away"):
        StepAdjustmentConfig(enabled=True, late_foot_reach_only_falling_away=True)
