"""`walker-sim bench`: a short run gives every figure, positive and finite (no time limits)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.control.scenario_run import STAGES

ROOT = Path(__file__).resolve().parents[1]
RIGID = ROOT / "scenarios" / "walker" / "nominal_ecps_rigid.yaml"
LIPM = ROOT / "scenarios" / "lipm" / "nominal_ecps.yaml"


def _positive_finite(value: object) -> bool:
    return isinstance(value, int | float) and math.isfinite(value) and value > 0


def test_short_bench_writes_every_figure(tmp_path: Path) -> None:
    out = tmp_path / "bench.json"
    args = ["bench", str(RIGID), "--duration", "0.3", "--repeats", "1", "--json", str(out)]
    if LIPM.exists():
        args += ["--lipm", str(LIPM), "--lipm-cases", "50"]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    payload = json.loads(out.read_text())
    for key in (
        "bare_ticks_per_s",
        "full_ticks_per_s",
        "logged_ticks_per_s",
        "ratio_full_vs_bare",
        "ratio_logged_vs_bare",
        "in_loop_step_median_us",
        "in_loop_step_mean_us",
        "replayed_step_median_us",
        "replayed_step_mean_us",
    ):
        assert _positive_finite(payload[key]), (key, payload[key])
    assert payload["ticks"] == 300
    assert payload["ik_every_ticks"] == 1  # the benchmark's default: the IK every tick
    # b/a and c/a are tick rates over bare MuJoCo's (the definition), not time ratios.
    bare = payload["bare_ticks_per_s"]
    assert payload["ratio_full_vs_bare"] == pytest.approx(payload["full_ticks_per_s"] / bare)
    assert payload["ratio_logged_vs_bare"] == pytest.approx(payload["logged_ticks_per_s"] / bare)
    assert payload["ratio_full_vs_bare"] < 1.0  # the stack cannot beat physics alone
    assert set(payload["stages_us"]) == set(STAGES)
    # Every stage runs on every tick except logging (every 10th at 100 Hz): its median may be ~0.
    for stage, value in payload["stages_us"].items():
        if stage != "logging":
            assert _positive_finite(value), (stage, value)
    assert _positive_finite(payload["stages_mean_us"]["logging"])
    if LIPM.exists():
        lipm = payload["lipm"]
        assert lipm["batch_cases"] == 50
        assert _positive_finite(lipm["single_run_s"]) and _positive_finite(lipm["batch_s"])


def test_bench_rejects_a_lipm_scenario_as_the_walker_scenario() -> None:
    if not LIPM.exists():
        pytest.skip("no LIPM scenario shipped yet")
    result = CliRunner().invoke(app, ["bench", str(LIPM), "--duration", "0.1", "--repeats", "1"])
    assert result.exit_code == 2
    assert (
        "error: nominal_ecps: the full-stack benchmark needs a model: walker scenario, "
        "got model: lipm" in result.output
    )


def test_a_wrapped_physics_step_is_called_for_every_step_and_changes_nothing() -> None:
    """The benchmark times and records the walk's mj_step calls through WalkerRun.physics_step;
    a wrapped step is called once per physics step and leaves the run bit for bit the same."""
    import mujoco
    import numpy as np

    from walker_sim.control.scenario_run import prepare_walker_run
    from walker_sim.scenario import load_scenario

    plain = prepare_walker_run(load_scenario(RIGID))
    plain.n_ticks = 200
    plain.run(None)
    wrapped = prepare_walker_run(load_scenario(RIGID))
    wrapped.n_ticks = 200
    calls = []

    def step(model: mujoco.MjModel, data: mujoco.MjData) -> None:
        calls.append(data.time)
        mujoco.mj_step(model, data)

    wrapped.physics_step = step
    wrapped.run(None)
    assert len(calls) == 200 * wrapped.substeps
    assert np.array_equal(plain.data.qpos, wrapped.data.qpos)
    assert np.array_equal(plain.data.qvel, wrapped.data.qvel)
