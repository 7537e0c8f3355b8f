"""Analyses: scan and bisection of the largest survived push, lateral ZMP variation measure."""

from __future__ import annotations

import numpy as np

from walker_sim.analysis.push_recovery import PushCase, _scenario_text, bisect_force, scan_force
from walker_sim.analysis.robot_experiment import lateral_variation
from walker_sim.logs.reader import Series
from walker_sim.scenario import parse_scenario


def test_bisection_finds_the_threshold_to_the_resolution() -> None:
    calls: list[float] = []

    def survives(force: float) -> bool:
        calls.append(force)
        return force <= 123.4

    found = bisect_force(survives, 320.0, 5.0)
    assert 123.4 - 5.0 < found <= 123.4
    assert len(calls) <= 8


def test_bisection_returns_the_bound_when_everything_survives() -> None:
    assert bisect_force(lambda f: True, 320.0, 5.0) == 320.0


def test_scan_stops_at_the_first_fall_even_when_a_larger_push_survives() -> None:
    # Not monotone, as on the full-body model: 115 N falls, 120 N survives, 125 N and up fall.
    def survives(force: float) -> bool:
        return force < 112.0 or 118.0 < force < 122.0

    assert scan_force(survives, 40.0, 5.0, 320.0) == 110.0
    assert bisect_force(survives, 320.0, 5.0) != 110.0  # what a bisection can report instead


def test_scan_falls_back_to_bisection_below_its_start_and_stops_at_the_bound() -> None:
    found = scan_force(lambda f: f <= 23.0, 40.0, 5.0, 320.0)
    assert 23.0 - 5.0 < found <= 23.0
    assert scan_force(lambda f: True, 40.0, 5.0, 100.0) == 100.0


def test_push_case_scenario_is_valid_and_pushes_as_asked() -> None:
    base = "model: walker\ngait: {steps: 6}\nexpect: {fall: false}\n"
    text = _scenario_text(base, PushCase(law="cpt", ground="lawn", direction="lateral"), 80.0)
    scenario = parse_scenario(text, "t", "t")
    push = scenario.pushes[0]
    assert push.force_n == (0.0, 80.0, 0.0)
    assert (push.start.step, push.start.phase, push.duration_s) == (3, 0.5, 0.2)
    assert scenario.controller.sagittal.law == "cpt"
    assert scenario.walker.ground.kind == "lawn"


def test_lateral_variation_of_a_known_signal() -> None:
    t = np.linspace(0.0, 1.0, 101)
    zmp = Series(topic="/zmp", t_s=t)
    zmp.fields["ref_y_m"] = np.zeros_like(t)
    zmp.fields["applied_y_m"] = 0.01 * np.sin(2 * np.pi * t)
    zmp.fields["measured_y_m"] = 0.02 * t
    cp = Series(topic="/cp", t_s=t)
    cp.fields["ref_y_m"] = np.zeros_like(t)
    cp.fields["true_y_m"] = np.full_like(t, 0.003)
    result = lateral_variation("x", zmp, cp, fell=False)
    assert abs(result.rms_adjustment_m - 0.01 / np.sqrt(2)) < 2e-4
    assert abs(result.peak_adjustment_m - 0.01) < 1e-4
    assert abs(result.measured_rate_m_s - 0.02) < 1e-9
    assert abs(result.adjusted_rate_m_s - 0.04) < 1e-3  # mean |d/dt| of a sine: 4 A f
    assert abs(result.rms_cp_error_m - 0.003) < 1e-12
