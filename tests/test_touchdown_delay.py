"""Touchdown delay: how late a swing foot carries weight after its planned touchdown."""

from __future__ import annotations

import re

import pytest

from walker_sim.control.touchdown_delay import TouchdownDelays
from walker_sim.runner import run_scenario
from walker_sim.scenario import LoadedScenario, parse_scenario

LEFT, RIGHT = 0, 1


def _swing_left_then_land(delays: TouchdownDelays, planned_s: float, down_s: float) -> None:
    """Segment 'step' with the left foot swinging until planned_s, the left foot down at down_s."""
    delays.segment_began(planned_s - 0.8, previous_was_step=False)
    delays.tick(planned_s - 0.5, LEFT, [False, True])
    delays.tick(planned_s - 0.001, LEFT, [down_s < planned_s, True])
    delays.segment_began(planned_s, previous_was_step=True)
    t = planned_s
    while t < planned_s + 0.5:
        delays.tick(t, -1, [t >= down_s, True])
        t = round(t + 0.001, 6)


def test_a_late_foot_counts_from_its_planned_touchdown() -> None:
    delays = TouchdownDelays()
    _swing_left_then_land(delays, planned_s=2.4, down_s=2.523)
    assert delays.delays_s == [pytest.approx(0.123)]


def test_an_early_foot_counts_zero_and_each_landing_once() -> None:
    delays = TouchdownDelays()
    _swing_left_then_land(delays, planned_s=2.4, down_s=2.35)
    assert delays.delays_s == [0.0]
    delays.tick(3.0, -1, [True, True])  # later ticks in contact add nothing
    assert delays.delays_s == [0.0]


def test_no_landing_is_timed_after_a_stand_or_a_double_support() -> None:
    delays = TouchdownDelays()
    delays.segment_began(0.0, previous_was_step=False)
    delays.tick(0.5, -1, [True, True])
    delays.segment_began(1.2, previous_was_step=False)  # the initial stand ends: no swing
    delays.tick(1.2, -1, [True, True])
    assert delays.delays_s == []


def test_a_foot_still_up_when_the_next_segment_begins_counts_until_then() -> None:
    delays = TouchdownDelays()
    delays.tick(1.5, RIGHT, [True, False])
    delays.segment_began(2.0, previous_was_step=True)
    delays.tick(2.0, -1, [True, False])
    delays.tick(2.5, LEFT, [False, False])
    delays.segment_began(2.8, previous_was_step=True)
    assert delays.delays_s == [pytest.approx(0.8)]


def test_a_foot_that_swings_again_before_landing_is_not_timed() -> None:
    delays = TouchdownDelays()
    delays.tick(1.5, LEFT, [False, True])
    delays.segment_began(2.0, previous_was_step=True)
    delays.tick(2.1, LEFT, [False, True])  # a re-planned walk swings it again
    delays.tick(2.2, -1, [True, True])
    assert delays.delays_s == []


_TWO_STEPS = """\
model: walker
gait: {steps: 2, step_period_s: 1.2, double_support_s: 0.36, initial_double_support_s: 0.6,
       final_stand_s: 0.6}
walker: {ground: {kind: rigid}}
expect: {fall: false}
"""


def test_walker_metrics_match_the_touchdown_events_of_the_run() -> None:
    """The metric against the run's own events: for each step, the first touchdown of the foot
    that lifted in it, from its planned touchdown (the next segment's start) on."""
    scenario = parse_scenario(_TWO_STEPS, "two_steps.yaml", "two_steps")
    outcome, verdict = run_scenario(LoadedScenario(scenario, None, _TWO_STEPS), None)
    assert verdict.passed, verdict.mismatches
    events = []
    for line in outcome.events:
        match = re.match(r"([\d.]+) s (\w+): (.*)", line)
        assert match is not None, line
        events.append((float(match[1]), match[2], match[3]))
    starts = [t for t, kind, _ in events if kind == "segment"]
    assert len(starts) == 4  # initial stand, 2 steps, final stand
    expected = []
    for begin, end in zip(starts[1:3], starts[2:4], strict=True):
        foot = next(m for t, k, m in events if k == "liftoff" and begin <= t < end)
        state = "down"
        for t, kind, message in events:
            if message == foot and kind in ("touchdown", "liftoff") and t <= end:
                state = "down" if kind == "touchdown" else "up"
        landed = 0.0 if state == "down" else None
        if landed is None:
            t_down = next(t for t, k, m in events if k == "touchdown" and m == foot and t > end)
            landed = t_down - end
        expected.append(landed)
    assert outcome.metrics["max_touchdown_delay_s"] == pytest.approx(max(expected), abs=1e-9)
    assert outcome.metrics["mean_touchdown_delay_s"] == pytest.approx(sum(expected) / 2, abs=1e-9)
    # The Walker's feet land late (docs/gait_envelope.md): this walk's do too.
    assert max(expected) > 0.05
