"""The swing lift: a swing foot short of its reference height has its IK target raised."""

from __future__ import annotations

import math

import numpy as np
import pytest

from walker_sim.control.step_adjustment import sole_corner_drop_m
from walker_sim.control.swing_lift import SwingLiftParams, swing_lift_m
from walker_sim.errors import InputError
from walker_sim.scenario import LoadedScenario, StepAdjustmentConfig, parse_scenario

CLEAR = 0.03  # 60 % of the 5 cm swing height


def test_the_lift_is_the_gain_times_the_shortfall_capped_and_never_down() -> None:
    params = SwingLiftParams(gain=2.0, max_m=0.05)
    assert swing_lift_m(params, 0.04, 0.03, CLEAR) == pytest.approx(0.02)
    assert swing_lift_m(params, 0.04, 0.0, CLEAR) == pytest.approx(0.05)  # capped
    assert swing_lift_m(params, 0.04, 0.05, CLEAR) == 0.0  # above its reference: not lowered
    assert swing_lift_m(params, 0.04, 0.04, CLEAR) == 0.0


def test_the_lift_fades_out_as_the_reference_comes_down() -> None:
    params = SwingLiftParams(gain=1.0, max_m=0.05)
    # Below the clearance the lift scales with the reference height, and is 0 on the ground.
    assert swing_lift_m(params, 0.015, 0.005, CLEAR) == pytest.approx(0.010 * 0.5)
    assert swing_lift_m(params, 0.0, -0.01, CLEAR) == 0.0
    assert swing_lift_m(params, -0.002, -0.01, CLEAR) == 0.0


def test_a_steady_shortfall_is_left_one_over_one_plus_the_gain() -> None:
    """A foot that follows its target with a first-order lag, less a steady drop d (the lean),
    settles d / (1 + k) short."""
    params = SwingLiftParams(gain=2.0, max_m=0.05)
    z_ref, drop, rate = 0.04, 0.015, 0.05  # rate: the fraction of its error the foot takes back
    sole = z_ref - drop
    for _ in range(2000):
        target = z_ref + swing_lift_m(params, z_ref, sole, CLEAR)
        sole += rate * (target - drop - sole)
    assert z_ref - sole == pytest.approx(drop / 3.0, abs=1e-9)


@pytest.mark.parametrize("name", ["gain", "max_m"])
@pytest.mark.parametrize("bad", [0.0, -1.0, math.inf, math.nan])
def test_bad_lift_parameters_are_refused(name: str, bad: float) -> None:
    with pytest.raises(InputError, match=name):
        SwingLiftParams(**{name: bad})  # type: ignore[arg-type]


def test_the_lift_setting_reaches_the_adjuster_only_with_stepping() -> None:
    from walker_sim.control.scenario_run import step_adjustment_params

    assert StepAdjustmentConfig().swing_lift_gain is None
    on = step_adjustment_params(
        StepAdjustmentConfig(enabled=True, swing_lift_gain=3.0, swing_lift_max_m=0.02)
    )
    assert on is not None and on.swing_lift == SwingLiftParams(gain=3.0, max_m=0.02)
    off = step_adjustment_params(StepAdjustmentConfig(swing_lift_gain=3.0), 0.03)
    assert off is not None and off.swing_lift is None  # fixed footholds: the paper's targets
    with pytest.raises(ValueError, match="swing_lift_max_m"):
        StepAdjustmentConfig(enabled=True, swing_lift_max_m=0.02)


_PUSHED_STEP = """\
model: walker
gait: {steps: 2, step_period_s: 0.8, double_support_s: 0.2, final_stand_s: 0.3}
controller:
  sagittal: {law: cpt}
  lateral: {law: cpt}
  step_adjustment: {enabled: true%s}
pushes:
  - {force_n: [90, 0, 0], duration_s: 0.2, start: {step: 1, phase: 0.3}, body: pelvis}
expect: {fall: false}
"""


def _swing_targets(text: str) -> np.ndarray:
    """Per tick of single support: (reference z, IK target z, lift from the estimate), the
    lift's sole heights taken here from the estimated sole poses and the sole sizes."""
    from walker_sim.control.scenario_run import prepare_walker_run

    run = prepare_walker_run(LoadedScenario(parse_scenario(text, "s.yaml", "s"), None, text))
    controller = run.controller
    tick = controller.tick
    rows: list[tuple[float, float, float]] = []

    def recording_tick(time_s, est):
        q = tick(time_s, est)
        sample = controller.sample
        foot = sample.swing_foot
        if foot >= 0:
            params = controller.step_adjuster.params.swing_lift  # type: ignore[union-attr]
            z_ref = float(sample.swing_position_m[2])
            target = float(controller.foot_tasks[foot].target_position_in_world[2])
            corners = [
                float(est.sole_position_m[i][2])
                - sole_corner_drop_m(est.sole_rotation[i], run.robot.feet[i].sole_half_size_m)
                for i in (0, 1)
            ]
            lift = (
                0.0
                if params is None
                else swing_lift_m(
                    params,
                    z_ref - controller.reference.ground_z_m,
                    corners[foot] - corners[1 - foot],
                    CLEAR,
                )
            )
            rows.append((z_ref, target, lift))
        return q

    controller.tick = recording_tick  # type: ignore[method-assign]
    run.run(None)
    return np.array(rows)


@pytest.mark.slow
def test_the_swing_target_is_the_reference_plus_the_lift_of_the_estimated_shortfall() -> None:
    rows = _swing_targets(_PUSHED_STEP % ", swing_lift_gain: 2")
    assert len(rows) > 500
    z_ref, target, lift = rows.T
    np.testing.assert_allclose(target - z_ref, lift, atol=1e-12)
    assert lift.max() > 0.005  # the pushed swing falls short of its reference and is lifted
    assert lift.max() <= 0.05 + 1e-12
    rows_off = _swing_targets(_PUSHED_STEP % "")
    np.testing.assert_array_equal(rows_off[:, 1], rows_off[:, 0])  # off: the reference itself
