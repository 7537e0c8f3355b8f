"""The run/check CLI: exit codes, no log for bad input, fuzzed documents never crash it."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ruamel.yaml import YAML
from typer.testing import CliRunner

from walker_sim.cli import app

RUNNER = CliRunner()

LIPM = """\
model: lipm
gait: {steps: 2, final_stand_s: 1.0}
controller: {sagittal: {law: ecps}, lateral: {law: ecpt}}
expect: {fall: false}
"""


def _write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_passing_scenario_exits_zero_and_writes_its_log(tmp_path: Path) -> None:
    path = _write(tmp_path, "ok.yaml", LIPM)
    result = RUNNER.invoke(app, ["run", str(path), "--out", str(tmp_path / "logs")])
    assert result.exit_code == 0, result.output
    assert result.output.strip().splitlines()[-1] == "1 passed, 0 failed"
    assert (tmp_path / "logs" / "ok.mcap").is_file()


def test_unmet_expectation_exits_one(tmp_path: Path) -> None:
    path = _write(tmp_path, "wrong.yaml", LIPM.replace("fall: false", "fall: true"))
    result = RUNNER.invoke(app, ["check", str(path)])
    assert result.exit_code == 1
    assert "expected fall=True, got fall=False" in result.output
    assert result.output.strip().splitlines()[-1] == "0 passed, 1 failed"


def test_bad_file_exits_two_and_writes_no_log(tmp_path: Path) -> None:
    good = _write(tmp_path, "a.yaml", LIPM)
    bad = _write(tmp_path, "b.yaml", LIPM + "controler: {}\n")
    out = tmp_path / "logs"
    result = RUNNER.invoke(app, ["run", str(good), str(bad), "--out", str(out)])
    assert result.exit_code == 2
    assert "b.yaml:5:1: controler: unknown key 'controler'; did you mean 'controller'?" in (
        result.output
    )
    assert not out.exists() or not any(out.iterdir())


def test_unknown_push_body_exits_two_before_any_log(tmp_path: Path) -> None:
    text = (
        "model: walker\ngait: {steps: 2}\nexpect: {fall: false}\n"
        "pushes:\n  - {force_n: [10, 0, 0], duration_s: 0.1, start: {time_s: 0.5}, body: tail}\n"
    )
    path = _write(tmp_path, "tail.yaml", text)
    out = tmp_path / "logs"
    result = RUNNER.invoke(app, ["run", str(path), "--out", str(out)])
    assert result.exit_code == 2
    assert "pushes[0].body: no body 'tail' in the model (bodies: pelvis," in result.output
    assert not (out / "tail.mcap").exists()


def _dump(doc: object) -> str:
    stream = io.StringIO()
    YAML(typ="safe").dump(doc, stream)
    return stream.getvalue()


_leaf = st.one_of(
    st.none(), st.booleans(), st.integers(-5, 500), st.floats(-1e3, 1e3), st.text(max_size=6)
)
_PATHS = [
    ("gait", "steps"),
    ("gait", "step_period_s"),
    ("gait", "stepz"),
    ("controller", "sagittal", "law"),
    ("controller", "lateral", "k"),
    ("controller", "lateral", "dt_step_fraction"),
    ("pushes",),
    ("expect", "fall"),
    ("expect", "metrics"),
    ("lipm", "mass_kg"),
    ("seed",),
]


@st.composite
def _lipm_docs(draw: st.DrawFn) -> str:
    doc: dict = {
        "model": "lipm",
        "gait": {"steps": 2, "final_stand_s": 1.0},
        "controller": {"sagittal": {"law": "ecps"}, "lateral": {"law": "ecpt"}},
        "expect": {"fall": False},
    }
    for path in draw(st.lists(st.sampled_from(_PATHS), max_size=3)):
        target = doc
        for key in path[:-1]:
            target = target.setdefault(key, {})
            if not isinstance(target, dict):
                break
        else:
            target[path[-1]] = draw(_leaf)
    return _dump(doc)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(text=_lipm_docs())
def test_fuzzed_scenarios_through_the_cli(
    tmp_path_factory: pytest.TempPathFactory, text: str
) -> None:
    tmp = tmp_path_factory.mktemp("fuzz")
    path = _write(tmp, "fuzz.yaml", text)
    out = tmp / "logs"
    result = RUNNER.invoke(app, ["run", str(path), "--out", str(out)])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.output
    assert result.exit_code in (0, 1, 2), result.output
    if result.exit_code == 2:
        assert result.output.startswith("error: ")
        assert not out.exists() or not any(out.iterdir())
    else:
        assert (out / "fuzz.mcap").is_file()


def test_clashing_scenario_names_name_their_files(tmp_path: Path) -> None:
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    first = _write(tmp_path / "a", "x.yaml", LIPM)
    second = _write(tmp_path / "b", "x.yaml", LIPM)
    named = _write(tmp_path, "y.yaml", "name: x\n" + LIPM)
    other = _write(tmp_path, "z.yaml", LIPM)
    out = tmp_path / "logs"
    args = ["run", str(first), str(other), str(second), str(named), "--out", str(out)]
    result = RUNNER.invoke(app, args)
    assert result.exit_code == 2
    assert result.stderr == (
        "error: scenario names must be unique (their logs share a folder; the name is the file's "
        f"unless it sets name:): 'x' in {first}, {second}, {named}\n"
    )
    assert not out.exists()
