"""Scenario loading: defaults, exact error messages, and fuzzed documents."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ruamel.yaml import YAML

from walker_sim.errors import ScenarioError
from walker_sim.scenario import Scenario, json_schema, load_scenario, parse_scenario

MINIMAL = """\
name: minimal
model: lipm
expect:
  fall: false
"""


def _error(text: str) -> str:
    with pytest.raises(ScenarioError) as info:
        parse_scenario(text, "s.yaml")
    return str(info.value)


def test_minimal_document_takes_the_paper_defaults() -> None:
    scenario = parse_scenario(MINIMAL, "s.yaml")
    assert scenario.gait.steps == 6
    assert scenario.gait.step_length_m == 0.3
    assert scenario.gait.step_period_s == 0.8
    assert scenario.lipm.mass_kg == 40.0
    assert scenario.lipm.com_height_m == 0.8
    assert scenario.controller.sagittal.law == "ecps"
    assert scenario.pushes == ()


def test_unknown_key_names_line_column_path_and_nearest_key() -> None:
    text = MINIMAL + "controller:\n  sagittal:\n    law: cps\n    kk: 3\n"
    assert _error(text) == (
        "s.yaml:8:5: controller.sagittal.kk: unknown key 'kk'; did you mean 'k'? "
        "(valid keys: dt_step_fraction, form, k, law, xi0)"
    )


def test_missing_required_key() -> None:
    assert _error("name: a\nmodel: lipm\n") == "s.yaml:1:1: expect: required key is missing"


def test_wrong_literal_says_what_is_valid() -> None:
    text = MINIMAL + "controller:\n  lateral: {law: zmp}\n"
    assert _error(text) == (
        "s.yaml:6:13: controller.lateral.law: Input should be 'cps', 'cpt', 'ecps', 'ecpt' or "
        "'open_loop' (got 'zmp')"
    )


def test_out_of_range_value() -> None:
    text = MINIMAL + "gait:\n  step_period_s: -1\n"
    assert _error(text) == (
        "s.yaml:6:3: gait.step_period_s: Input should be greater than 0.05 (got -1)"
    )


def test_yaml_syntax_error_has_position() -> None:
    assert _error("name: a\nmodel: [lipm\n").startswith("s.yaml:3:1: YAML syntax error:")


def test_duplicate_key_is_an_error() -> None:
    assert "YAML syntax error" in _error(MINIMAL + "model: walker\n")


def test_document_must_be_a_mapping() -> None:
    assert _error("- 1\n- 2\n").startswith(
        "s.yaml:1:1: (document): expected a mapping of scenario keys"
    )


def test_push_start_needs_one_form() -> None:
    text = MINIMAL + (
        "pushes:\n  - force_n: [1, 0, 0]\n    duration_s: 0.2\n"
        "    start: {time_s: 1.0, step: 3, phase: 0.2}\n"
    )
    assert _error(text) == "s.yaml:8:5: pushes[0].start: give either time_s, or step and phase"


def test_push_step_must_exist_in_the_gait() -> None:
    text = MINIMAL + (
        "pushes:\n  - force_n: [1, 0, 0]\n    duration_s: 0.2\n    start: {step: 9, phase: 0.2}\n"
    )
    assert _error(text) == (
        "s.yaml:8:13: pushes[0].start.step: step 9 does not exist; the gait has 6 steps"
    )


def test_control_period_must_be_a_multiple_of_the_physics_timestep() -> None:
    text = MINIMAL + "walker:\n  physics_timestep_s: 0.0003\n  control_period_s: 0.001\n"
    assert _error(text) == (
        "s.yaml:5:1: walker: control_period_s (0.001) must be a whole multiple of "
        "physics_timestep_s (0.0003); the ratio is 3.33333"
    )


def test_ik_period_must_be_a_multiple_of_the_control_period() -> None:
    text = MINIMAL + "walker:\n  control_period_s: 0.002\n  ik_period_s: 0.005\n"
    assert _error(text) == (
        "s.yaml:5:1: walker: ik_period_s (0.005) must be a whole multiple of "
        "control_period_s (0.002); the ratio is 2.5"
    )


def test_unknown_metric_suggests_the_nearest() -> None:
    text = MINIMAL + "  metrics:\n    max_cp_eror_m: {max: 0.1}\n"
    assert _error(text).startswith(
        "s.yaml:6:5: expect.metrics.max_cp_eror_m: unknown metric 'max_cp_eror_m'; "
        "did you mean 'max_cp_error_m'?"
    )


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="no such scenario file"):
        load_scenario(tmp_path / "nope.yaml")


def test_name_defaults_to_the_file_stem(tmp_path: Path) -> None:
    path = tmp_path / "my_walk.yaml"
    path.write_text("model: lipm\nexpect: {fall: false}\n")
    assert load_scenario(path).scenario.name == "my_walk"


def test_json_schema_lists_the_top_level_keys() -> None:
    schema = json_schema()
    assert {"model", "gait", "controller", "pushes", "expect"} <= set(schema["properties"])


def test_every_shipped_scenario_loads() -> None:
    root = Path(__file__).resolve().parents[1] / "scenarios"
    files = sorted(root.rglob("*.yaml"))
    assert files, "no shipped scenarios"
    for path in files:
        assert isinstance(load_scenario(path).scenario, Scenario)


# --- fuzzing: every document is accepted or rejected with a ScenarioError, never a traceback.

_scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12),
)
_values = st.recursive(
    _scalars,
    lambda children: st.one_of(
        st.lists(children, max_size=4),
        st.dictionaries(st.text(max_size=10), children, max_size=4),
    ),
    max_leaves=12,
)
_KEYS = [
    "name",
    "model",
    "gait",
    "controller",
    "lipm",
    "walker",
    "pushes",
    "fall",
    "expect",
    "log",
    "seed",
    "steps",
    "law",
    "sagittal",
    "force_n",
    "start",
    "step",
    "phase",
]


def _base() -> dict:
    return {
        "name": "fuzz",
        "model": "lipm",
        "gait": {"steps": 3},
        "controller": {
            "sagittal": {"law": "cps"},
            "lateral": {"law": "ecpt", "dt_step_fraction": 3},
        },
        "pushes": [{"force_n": [50, 0, 0], "duration_s": 0.2, "start": {"step": 2, "phase": 0.2}}],
        "expect": {"fall": False},
    }


def _dump(doc: object) -> str:
    import io

    stream = io.StringIO()
    YAML(typ="safe").dump(doc, stream)
    return stream.getvalue()


@st.composite
def _mutated(draw: st.DrawFn) -> str:
    doc = _base()
    for _ in range(draw(st.integers(1, 3))):
        target: dict = doc
        path = draw(st.lists(st.sampled_from(_KEYS), min_size=1, max_size=3))
        for key in path[:-1]:
            child = target.get(key)
            if not isinstance(child, dict):
                child = {}
                target[key] = child
            target = child
        if draw(st.booleans()):
            target[path[-1]] = draw(_values)
        else:
            target.pop(path[-1], None)
    return _dump(doc)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(_mutated(), _values.map(_dump), st.text(max_size=80)))
def test_fuzzed_documents_are_accepted_or_rejected_cleanly(text: str) -> None:
    try:
        parse_scenario(text, "fuzz.yaml")
    except ScenarioError as exc:
        assert str(exc).startswith("fuzz.yaml")


def test_a_push_that_starts_after_the_run_ends_is_refused() -> None:
    text = MINIMAL + "pushes:\n  - {force_n: [1, 0, 0], duration_s: 0.2, start: {time_s: 999}}\n"
    assert _error(text) == (
        "s.yaml:6:51: pushes[0].start.time_s: the push starts at 999.0 s, when the run is over: "
        "it ends at 9.6 s (the last touchdown, initial_double_support_s + steps x step_period_s, "
        "plus the longer of final_stand_s and the capture check's capture_time_s)"
    )
    walker = "name: w\nmodel: walker\ngait: {steps: 2, step_period_s: 1.0, final_stand_s: 1.0}\n"
    walker += "expect: {fall: false}\n"
    late = walker + "pushes:\n  - {force_n: [1, 0, 0], duration_s: 0.2, start: {time_s: 3.8}}\n"
    rule = "(initial_double_support_s + steps x step_period_s + final_stand_s)"
    assert f"it ends at 3.8 s {rule}" in _error(late)
    parse_scenario(late.replace("3.8}", "3.79}"), "s.yaml")  # the last tick still pushes


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("gait: {steps: true}", "gait.steps: Input should be a valid integer (got True)"),
        ("gait: {step_period_s: '0.9'}", "gait.step_period_s: Input should be a valid number"),
        ("seed: 1.5", "seed: Input should be a valid integer (got 1.5)"),
        (
            "controller: {step_adjustment: {adapt_timing: 1}}",
            "controller.step_adjustment.adapt_timing: Input should be a valid boolean (got 1)",
        ),
    ],
)
def test_values_of_the_wrong_type_are_not_coerced(value: str, message: str) -> None:
    """Strict YAML: a bool is not a step count, a quoted number is not a number."""
    assert message in _error(MINIMAL + value + "\n")


def test_expect_yes_is_not_true() -> None:
    text = MINIMAL.replace("  fall: false\n", "  fall: false\n  captured: yes\n")
    assert "expect.captured: Input should be a valid boolean (got 'yes')" in _error(text)


@pytest.mark.parametrize(
    ("force", "message"),
    [("[10, 0]", "expected 3 items, got 2: [10, 0]"), ("[10, 0, 0, 5]", "expected 3 items, got 4")],
)
def test_a_vector_of_the_wrong_length_says_how_many_items(force: str, message: str) -> None:
    text = MINIMAL + f"pushes:\n  - {{force_n: {force}, duration_s: 0.2, start: {{time_s: 1}}}}\n"
    assert _error(text) == f"s.yaml:6:6: pushes[0].force_n: {message}"


def test_sections_and_push_keys_of_the_other_model_are_refused() -> None:
    assert _error(MINIMAL + "walker: {ground: {kind: lawn}}\n") == (
        "s.yaml:5:1: walker: the walker section applies to model: walker; this is model: lipm"
    )
    walker = MINIMAL.replace("model: lipm", "model: walker")
    assert _error(walker + "lipm: {mass_kg: 3}\n") == (
        "s.yaml:5:1: lipm: the lipm section applies to model: lipm; this is model: walker"
    )
    push = "pushes:\n  - {force_n: [1, 0, 0], duration_s: 0.2, start: {time_s: 1}, body: torso}\n"
    assert _error(MINIMAL + push) == (
        "s.yaml:6:63: pushes[0].body: a LIPM push acts on the point mass; body is for model: walker"
    )


def test_a_push_on_a_body_the_model_lacks_is_refused_at_load(tmp_path: Path) -> None:
    """Checked against the robot file when the scenario is loaded, so a batch stops before its
    first run (it used to be found only when that scenario's run began)."""
    path = tmp_path / "typo.yaml"
    path.write_text(
        "model: walker\nexpect: {fall: false}\npushes:\n"
        "  - {force_n: [1, 0, 0], duration_s: 0.2, start: {time_s: 1}, body: pelvsi}\n"
    )
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert str(info.value).startswith(
        f"{path}:4:63: pushes[0].body: no body 'pelvsi' in the model; did you mean 'pelvis'? "
        "(bodies: pelvis, "
    )


def test_a_missing_or_broken_robot_file_is_refused_at_load(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_text("model: walker\nwalker: {mjcf: robot.xml}\nexpect: {fall: false}\n")
    with pytest.raises(ScenarioError, match=r"s\.yaml:2:10: walker\.mjcf: no such robot model"):
        load_scenario(path)
    (tmp_path / "robot.xml").write_text("<mujoco><nonsense/></mujoco>")
    with pytest.raises(ScenarioError, match=r"walker\.mjcf: cannot load the robot model .*XML"):
        load_scenario(path)


def test_a_reach_depth_without_its_speed_is_refused_not_ignored() -> None:
    text = MINIMAL.replace("model: lipm", "model: walker") + (
        "controller:\n  step_adjustment:\n    enabled: true\n    late_foot_reach_max_m: 0.02\n"
    )
    assert _error(text) == (
        "s.yaml:6:3: controller.step_adjustment: late_foot_reach_max_m (0.02) needs "
        "late_foot_reach_m_s (the reach is off without its speed)"
    )
    # The default depth, written out as a sweep case writes its whole block, is no error.
    fine = text.replace("0.02", "0.04")
    assert parse_scenario(fine, "s.yaml").controller.step_adjustment.late_foot_reach_max_m == 0.04
