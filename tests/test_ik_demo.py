"""The IK demo in MuJoCo: kinematic tracking within 1 mm / 0.01 rad at every tick, no fall."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.ik.demo import TRACKING_TOPIC, DemoParams, _Script, run_ik_demo, tracking_ok
from walker_sim.logs.reader import read_json_series


def test_script_returns_to_start_and_is_smooth() -> None:
    script = _Script(DemoParams(), np.array([0.0, 0.1, 0.0]))
    end = script.at(script.duration_s)
    for part in end[:4]:
        np.testing.assert_allclose(part, 0.0, atol=1e-12)
    t_lift = 0.5 + 1.0 + 0.5 + 1.5 + 0.5 + 1.0  # end of the lift phase
    com, _, foot, _, _ = script.at(t_lift)
    np.testing.assert_allclose(com, [0.0, 0.1, -0.04], atol=1e-12)
    np.testing.assert_allclose(foot, [0.0, 0.0, 0.05], atol=1e-12)
    # the velocities are the derivatives of the offsets
    t, h = 2.7, 1e-6
    com_plus, _, _, _, _ = script.at(t + h)
    com_minus, _, _, _, _ = script.at(t - h)
    np.testing.assert_allclose((com_plus - com_minus) / (2 * h), script.at(t)[1], atol=1e-6)


def test_demo_tracks_within_bounds_and_stands(tmp_path: Path) -> None:
    log = tmp_path / "ik_demo.mcap"
    result = run_ik_demo(log)
    assert not result.fell, result.fall_reason
    assert result.ticks == 10_500
    assert result.max_com_error_m <= 1e-3
    assert result.max_foot_position_error_m <= 1e-3
    assert result.max_foot_orientation_error_rad <= 0.01
    assert result.max_pelvis_orientation_error_rad <= 0.01
    assert result.fallback_ticks == 0
    assert result.max_sim_swing_sole_height_m > 0.03  # the servos lifted the foot clear
    assert tracking_ok(result)
    stamps, rows = read_json_series(log, TRACKING_TOPIC)
    assert len(stamps) == result.ticks
    assert max(row["com_error_m"] for row in rows) == pytest.approx(result.max_com_error_m)
    assert {row["phase"] for row in rows} >= {"squat", "shift", "lift", "lower", "rise"}


def test_cli_demo_help() -> None:
    out = CliRunner().invoke(app, ["ik", "demo", "--help"])
    assert out.exit_code == 0
    assert "--out" in out.output
