"""Random Walker scenarios through the CLI: any push, law, ground and step-adjustment option mix
runs to its end (walking or fallen) and leaves a readable log, never a traceback.

The held-out push sets draw pushes inside their ranges (30-160 N, steps 2-5); this draws beyond
them (up to 1000 N, on any body, from the first tick to the last, and the off-by-default options
in any combination), for crashes only: whether the robot falls is not asserted.
"""

from __future__ import annotations

import io
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ruamel.yaml import YAML
from typer.testing import CliRunner

from walker_sim.cli import app

RUNNER = CliRunner()
LAWS = ("cps", "cpt", "ecps", "ecpt")
BODIES = ("pelvis", "torso", "head", "left_foot", "right_forearm")
# Off-by-default step adjustment options, each with a value that switches it on.
OPTIONS: dict[str, object] = {
    "adapt_timing": False,
    "tilt_clearance": True,
    "hold_landed_foot": True,
    "max_later_touchdown_s": 0.2,
    "min_double_support_load": 0.0,
    "final_stand_load_share": False,
    "step_load_share_gives_way": True,
    "swing_descent_s": 0.15,
    "contact_height_m": 0.02,
    "late_foot_reach_m_s": 0.2,
    "swing_lift_gain": 2.0,
    "max_reach_from_com_m": None,
    "max_replanned_swing_speed_m_s": None,
    "max_extra_steps": 4,
}


@st.composite
def _walker_docs(draw: st.DrawFn) -> str:
    steps = draw(st.integers(1, 3))
    period_s = draw(st.sampled_from([0.8, 1.2]))
    gait = {
        "steps": steps,
        "step_length_m": draw(st.sampled_from([-0.15, 0.0, 0.25])),
        "step_period_s": period_s,
        "double_support_s": draw(st.sampled_from([0.0, 0.2])),
        "initial_double_support_s": 0.8,
        "final_stand_s": 1.5,
        "first_support": draw(st.sampled_from(["left", "right"])),
    }
    end_s = 0.8 + steps * period_s + 1.5
    adjustment: dict[str, object] = {"enabled": draw(st.booleans())}
    if adjustment["enabled"]:
        for key in draw(st.lists(st.sampled_from(sorted(OPTIONS)), max_size=4, unique=True)):
            adjustment[key] = OPTIONS[key]
    pushes = []
    for _ in range(draw(st.integers(1, 2))):
        force_n = draw(st.sampled_from([0.0, 40.0, 80.0, 150.0, 400.0, 1000.0]))
        angle_rad = draw(st.floats(-math.pi, math.pi))
        if draw(st.booleans()):
            start: dict[str, object] = {"time_s": round(draw(st.floats(0.0, end_s - 0.01)), 3)}
        else:
            start = {
                "step": draw(st.integers(1, steps)),
                "phase": draw(st.sampled_from([0.0, 0.5, 0.95])),
            }
        pushes.append(
            {
                "force_n": [
                    round(force_n * math.cos(angle_rad), 1),
                    round(force_n * math.sin(angle_rad), 1),
                    draw(st.sampled_from([0.0, -200.0, 100.0])),
                ],
                "duration_s": draw(st.sampled_from([0.01, 0.1, 0.5, 2.0])),
                "start": start,
                "body": draw(st.sampled_from(BODIES)),
            }
        )
    walker: dict[str, object] = {"ground": {"kind": draw(st.sampled_from(["rigid", "lawn"]))}}
    if draw(st.booleans()):
        walker["ik_period_s"] = 0.005
    doc = {
        "model": "walker",
        "seed": draw(st.integers(0, 1000)),
        "gait": gait,
        "controller": {
            "sagittal": {"law": draw(st.sampled_from(LAWS))},
            "lateral": {"law": draw(st.sampled_from(LAWS))},
            "step_adjustment": adjustment,
        },
        "walker": walker,
        "pushes": pushes,
        "expect": {"fall": False},
    }
    stream = io.StringIO()
    YAML(typ="safe").dump(doc, stream)
    return stream.getvalue()


@pytest.mark.slow
@settings(
    max_examples=10,
    deadline=None,
    derandomize=True,  # the same ten walks in every run of the suite
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(text=_walker_docs())
def test_random_walker_scenarios_run_to_their_end(
    tmp_path_factory: pytest.TempPathFactory, text: str
) -> None:
    tmp = tmp_path_factory.mktemp("walker_fuzz")
    path = tmp / "fuzz.yaml"
    path.write_text(text)
    out = tmp / "logs"
    result = RUNNER.invoke(app, ["run", str(path), "--out", str(out)])
    assert result.exception is None or isinstance(result.exception, SystemExit), text
    # 0: walked as expected, 1: fell (the expectation says walk); never 2 (these are valid).
    assert result.exit_code in (0, 1), result.output + text
    last = result.output.strip().splitlines()[-1]
    assert last in ("1 passed, 0 failed", "0 passed, 1 failed"), result.output
    log = out / "fuzz.mcap"
    inspected = RUNNER.invoke(app, ["inspect", str(log)])
    assert inspected.exit_code == 0, inspected.output
    verdict = "verdict: passed" if result.exit_code == 0 else "verdict: failed"
    assert verdict in inspected.output, inspected.output
