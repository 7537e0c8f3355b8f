"""Push-recovery sweeps: spec errors, cases, resume, executors agree, LIPM batch = single runs."""

from __future__ import annotations

import csv
import os
import re
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import TypeVar

import pytest
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.errors import InputError
from walker_sim.runner import run_scenario
from walker_sim.scenario import GaitConfig, load_scenario
from walker_sim.sweep.cases import expand_cases
from walker_sim.sweep.execute import (
    DaskExecutor,
    ProcessExecutor,
    SerialExecutor,
    SweepSummary,
    run_sweep,
)
from walker_sim.sweep.lipm_batch import BATCH_METRICS
from walker_sim.sweep.results import RESULTS_FILE, case_row, read_rows
from walker_sim.sweep.spec import GaitChoice, SweepSpecError, load_sweep_spec

ROOT = Path(__file__).resolve().parents[1]
LIPM_BASE = ROOT / "scenarios" / "lipm" / "nominal_ecps.yaml"

J = TypeVar("J")
R = TypeVar("R")

# A short full-body walk: two steps and a 1 s stand (4.6 s simulated).
SHORT_WALK = """\
name: short_walk
model: walker
gait:
  steps: 2
  step_length_m: 0.25
  step_width_m: 0.205
  step_period_s: 1.2
  double_support_s: 0.36
  initial_double_support_s: 1.2
  final_stand_s: 1.0
controller:
  sagittal: {law: ecps}
  lateral: {law: ecpt}
walker:
  ik_solver: daqp
  ground: {kind: rigid}
expect:
  fall: false
"""

# A gentle and a hard forward push in step 1's single support.
WALKER_SPEC = """\
base: base.yaml
grid:
  force_n: [20, 400]
  direction_deg: [0]
  phase: [0.5]
  duration_s: [0.1]
  step: [1]
"""

LIPM_SPEC = f"""\
base: {LIPM_BASE}
grid:
  force_n: [0, 60, 120, 180, 240, 300, 360, 420]
  direction_deg: [0, 90, 180, 270]
  phase: [0.1, 0.5, 0.9]
  duration_s: [0.2]
  step: [3]
  controller:
    - {{name: ecps, sagittal: {{law: ecps}}, lateral: {{law: ecps}}}}
    - {{name: cps, sagittal: {{law: cps}}, lateral: {{law: cps}}}}
    - {{name: ecpt, sagittal: {{law: ecpt}}, lateral: {{law: ecpt}}}}
"""


class CountingExecutor:
    """Serial, counting the cases it was given."""

    def __init__(self) -> None:
        self.jobs = 0

    def map_unordered(self, fn: Callable[[J], R], jobs: Sequence[J]) -> Iterator[R]:
        self.jobs += len(jobs)
        return SerialExecutor().map_unordered(fn, jobs)


def _spec(folder: Path, text: str, name: str = "spec.yaml") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(text)
    return path


def _error(tmp_path: Path, text: str) -> str:
    (tmp_path / "base.yaml").write_text(SHORT_WALK)
    path = _spec(tmp_path, text)
    with pytest.raises(SweepSpecError) as info:
        load_sweep_spec(path)
    return str(info.value).replace(str(tmp_path), "<tmp>")


# -- spec validation ------------------------------------------------------------------------------


def test_unknown_grid_key_names_line_column_and_nearest_key(tmp_path: Path) -> None:
    assert _error(tmp_path, "base: base.yaml\ngrid:\n  forces_n: [10]\n") == (
        "<tmp>/spec.yaml:2:1: grid.force_n: required key is missing\n"
        "<tmp>/spec.yaml:3:3: grid.forces_n: unknown key 'forces_n'; did you mean 'force_n'? "
        "(valid keys: controller, direction_deg, duration_s, force_n, gait, ground, phase, step)"
    )


def test_phase_out_of_range_points_at_the_value(tmp_path: Path) -> None:
    text = "base: base.yaml\ngrid:\n  force_n: [10]\n  phase: [0.5, 1.0]\n"
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:4:16: grid.phase[1]: Input should be less than 1 (got 1.0)"
    )


@pytest.mark.parametrize(
    ("axis", "message"),
    [
        ("phase: [1.5]", "4:11: grid.phase[0]: Input should be less than 1 (got 1.5)"),
        ("duration_s: [0]", "4:16: grid.duration_s[0]: Input should be greater than 0 (got 0)"),
        ("force_n: ['60']", "3:13: grid.force_n[0]: Input should be a valid number (got '60')"),
    ],
)
def test_one_bad_item_of_an_axis_is_its_only_error(tmp_path: Path, axis: str, message: str) -> None:
    text = "base: base.yaml\ngrid:\n  force_n: [10]\n  " + axis + "\n"
    if axis.startswith("force_n"):
        text = "base: base.yaml\ngrid:\n  " + axis + "\n"
    assert _error(tmp_path, text) == "<tmp>/spec.yaml:" + message


def test_an_empty_axis_is_still_an_error(tmp_path: Path) -> None:
    assert _error(tmp_path, "base: base.yaml\ngrid:\n  force_n: []\n") == (
        "<tmp>/spec.yaml:3:3: grid.force_n: Tuple should have at least 1 item after validation, "
        "not 0"
    )


def test_missing_base_scenario(tmp_path: Path) -> None:
    assert _error(tmp_path, "base: missing.yaml\ngrid:\n  force_n: [10]\n") == (
        "<tmp>/spec.yaml:1:1: base: no such scenario file '<tmp>/missing.yaml'"
    )


def test_push_step_beyond_the_base_gait(tmp_path: Path) -> None:
    text = "base: base.yaml\ngrid:\n  force_n: [10]\n  step: [1, 3]\n"
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:4:13: grid.step[1]: step 3 does not exist; the base gait has 2 steps"
    )


def test_repeated_axis_value(tmp_path: Path) -> None:
    assert _error(tmp_path, "base: base.yaml\ngrid:\n  force_n: [10, 20, 10]\n") == (
        "<tmp>/spec.yaml:3:3: grid.force_n: lists a value more than once: [10.0]"
    )


def test_bad_law_in_a_controller_pair(tmp_path: Path) -> None:
    text = (
        "base: base.yaml\ngrid:\n  force_n: [10]\n  controller:\n"
        "    - {name: a, sagittal: {law: ecps}, lateral: {law: cpx}}\n"
    )
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:5:50: grid.controller[0].lateral.law: Input should be 'cps', 'cpt', "
        "'ecps', 'ecpt' or 'open_loop' (got 'cpx')"
    )


def test_ground_axis_needs_a_walker_base(tmp_path: Path) -> None:
    text = f"base: {LIPM_BASE}\ngrid:\n  force_n: [10]\n  ground: [lawn]\n"
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:4:3: grid.ground: ground applies to model: walker only, "
        "the base is model: lipm"
    )


def test_stepping_controller_needs_a_walker_base(tmp_path: Path) -> None:
    text = (
        f"base: {LIPM_BASE}\ngrid:\n  force_n: [10]\n  controller:\n"
        "    - {name: a, sagittal: {law: ecps}, lateral: {law: ecpt}, "
        "step_adjustment: {enabled: true}}\n"
    )
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:5:80: grid.controller[0].step_adjustment.enabled: step adjustment "
        "applies to model: walker only, the base is model: lipm"
    )


def test_controller_choices_set_stepping_and_the_shift_stiffness(tmp_path: Path) -> None:
    (tmp_path / "base.yaml").write_text(SHORT_WALK)
    text = WALKER_SPEC + (
        "  controller:\n"
        "    - {name: ankle, sagittal: {law: ecpt}, lateral: {law: ecpt}}\n"
        "    - {name: stepping, sagittal: {law: ecpt}, lateral: {law: ecpt}, "
        "step_adjustment: {enabled: true, max_step_width_m: 0.4}}\n"
        "    - {name: k8, sagittal: {law: ecpt}, lateral: {law: ecpt}, "
        "zmp_stiffness_per_s2: 8}\n"
        "    - {name: aw, sagittal: {law: ecpt}, lateral: {law: ecpt}, "
        "zmp_saturation_anti_windup: true}\n"
    )
    cases = expand_cases(load_sweep_spec(_spec(tmp_path, text)))
    by_name = {c.controller: c.scenario().controller for c in cases}
    assert by_name["ankle"].step_adjustment.enabled is False
    assert by_name["stepping"].step_adjustment.enabled is True
    assert by_name["stepping"].step_adjustment.max_step_width_m == 0.4
    stiffness = {name: controller.zmp_stiffness_per_s2 for name, controller in by_name.items()}
    assert stiffness == {"ankle": 0.0, "stepping": 0.0, "k8": 8.0, "aw": 0.0}
    from walker_sim.control.scenario_run import anti_windup_axes

    windup = {name: anti_windup_axes(c) for name, c in by_name.items()}
    on, off = (True, True), (False, False)  # by default on with stepping for laws but CPT
    assert windup == {"ankle": off, "stepping": on, "k8": off, "aw": on}


def test_shift_stiffness_choice_needs_a_walker_base(tmp_path: Path) -> None:
    text = (
        f"base: {LIPM_BASE}\ngrid:\n  force_n: [10]\n  controller:\n"
        "    - {name: a, sagittal: {law: ecps}, lateral: {law: ecpt}, zmp_stiffness_per_s2: 8}\n"
    )
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:5:62: grid.controller[0].zmp_stiffness_per_s2: the eq. (9) shift "
        "stiffness applies to model: walker only, the base is model: lipm"
    )


def test_anti_windup_choice_needs_a_walker_base(tmp_path: Path) -> None:
    text = (
        f"base: {LIPM_BASE}\ngrid:\n  force_n: [10]\n  controller:\n"
        "    - {name: a, sagittal: {law: ecps}, lateral: {law: ecpt}, "
        "zmp_saturation_anti_windup: true}\n"
    )
    assert _error(tmp_path, text).endswith(
        "grid.controller[0].zmp_saturation_anti_windup: the eq. (9) saturation anti-windup "
        "applies to model: walker only, the base is model: lipm"
    )


def test_invalid_base_scenario_chains_its_own_errors(tmp_path: Path) -> None:
    (tmp_path / "bad.yaml").write_text("model: walker\nexpect: {fall: false}\ngait: {stepz: 3}\n")
    message = _error(tmp_path, "base: bad.yaml\ngrid:\n  force_n: [10]\n")
    assert message.startswith(
        "<tmp>/spec.yaml:1:1: base: the base scenario does not validate:\n"
        "<tmp>/bad.yaml:3:8: gait.stepz: unknown key 'stepz'; did you mean 'steps'?"
    )


def test_cli_reports_spec_errors_with_exit_code_2(tmp_path: Path) -> None:
    path = _spec(tmp_path, "base: missing.yaml\ngrid:\n  force_n: [10]\n")
    result = CliRunner().invoke(app, ["sweep", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert "base: no such scenario file" in result.output


def test_cli_takes_workers_or_dask_not_both(tmp_path: Path) -> None:
    path = _spec(tmp_path, f"base: {LIPM_BASE}\ngrid:\n  force_n: [10]\n")
    args = ["sweep", str(path), "--out", str(tmp_path / "out"), "--workers", "2"]
    result = CliRunner().invoke(app, [*args, "--dask", "tcp://127.0.0.1:1"])
    assert result.exit_code == 2
    assert "error: give either --workers or --dask, not both" in result.output


def test_cli_lipm_sweep(tmp_path: Path) -> None:
    path = _spec(tmp_path, f"base: {LIPM_BASE}\ngrid:\n  force_n: [100, 400]\n  step: [3]\n")
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["sweep", str(path), "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert f"2 cases: 2 run, 0 reused from {out / RESULTS_FILE}" in result.output
    assert "note:" not in result.output  # no --workers/--dask given: nothing to say about them
    assert f"heat map: {out / 'heatmap_base.png'}" in result.output
    result = CliRunner().invoke(app, ["sweep", str(path), "--out", str(out), "--workers", "2"])
    assert f"2 cases: 0 run, 2 reused from {out / RESULTS_FILE}" in result.output
    assert "note: LIPM cases run vectorised in this process; --workers/--dask" in result.output


def test_cli_help_says_the_resume_ignores_code_and_model_changes() -> None:
    result = CliRunner().invoke(app, ["sweep", "--help"], env={"COLUMNS": "200"})
    text = " ".join(result.stdout.split())
    assert "does not cover walker_sim's code or the robot model file's content" in text
    assert "use a new --out folder or delete its results.csv and cached_rows.csv" in text


# -- cases ----------------------------------------------------------------------------------------


def test_case_ids_and_documents(tmp_path: Path) -> None:
    (tmp_path / "base.yaml").write_text(SHORT_WALK)
    text = WALKER_SPEC.replace("direction_deg: [0]", "direction_deg: [0, 90]")
    cases = expand_cases(load_sweep_spec(_spec(tmp_path, text)))
    assert [c.case_id for c in cases] == [
        "base_rigid_s1_f20_d0_p0.5_t0.1",
        "base_rigid_s1_f20_d90_p0.5_t0.1",
        "base_rigid_s1_f400_d0_p0.5_t0.1",
        "base_rigid_s1_f400_d90_p0.5_t0.1",
    ]
    scenario = cases[3].scenario()
    assert scenario.name == cases[3].case_id
    (push,) = scenario.pushes
    assert push.force_n == (0.0, 400.0, 0.0)  # 90 deg is +y, exactly
    assert push.duration_s == 0.1
    assert (push.start.step, push.start.phase) == (1, 0.5)
    assert cases[3].impulse_n_s == pytest.approx(40.0)
    assert scenario.controller.lateral.law == "ecpt"
    assert scenario.gait.steps == 2


def test_gait_axis_changes_only_the_keys_it_gives(tmp_path: Path) -> None:
    (tmp_path / "base.yaml").write_text(SHORT_WALK)
    text = WALKER_SPEC + (
        "  gait:\n"
        "    - {name: paper}\n"
        "    - {name: fast, step_period_s: 0.8, double_support_s: 0.24}\n"
    )
    cases = expand_cases(load_sweep_spec(_spec(tmp_path, text)))
    assert [c.case_id for c in cases] == [
        "base_fast_rigid_s1_f20_d0_p0.5_t0.1",
        "base_fast_rigid_s1_f400_d0_p0.5_t0.1",
        "base_paper_rigid_s1_f20_d0_p0.5_t0.1",
        "base_paper_rigid_s1_f400_d0_p0.5_t0.1",
    ]
    fast, paper = cases[0].scenario().gait, cases[2].scenario().gait
    assert (fast.step_period_s, fast.double_support_s) == (0.8, 0.24)
    assert (paper.step_period_s, paper.double_support_s) == (1.2, 0.36)
    # Every other key is the base's.
    assert fast.model_dump(exclude={"step_period_s", "double_support_s"}) == paper.model_dump(
        exclude={"step_period_s", "double_support_s"}
    )
    assert [c.gait for c in cases] == ["fast", "fast", "paper", "paper"]
    assert "gait fast" in cases[0].document["description"]


def test_gait_choice_offers_every_key_of_a_scenario_gait(tmp_path: Path) -> None:
    assert set(GaitChoice.model_fields) - {"name"} == set(GaitConfig.model_fields)
    (tmp_path / "base.yaml").write_text(SHORT_WALK)
    text = WALKER_SPEC + "  gait:\n    - {name: left, first_support: left, origin_xy_m: [1, 2]}\n"
    (case,) = [
        c for c in expand_cases(load_sweep_spec(_spec(tmp_path, text))) if "f20" in c.case_id
    ]
    gait = case.scenario().gait
    assert (gait.first_support, gait.origin_xy_m) == ("left", (1.0, 2.0))


def test_gait_choice_that_does_not_validate_points_at_it(tmp_path: Path) -> None:
    text = (
        "base: base.yaml\ngrid:\n  force_n: [10]\n  gait:\n"
        "    - {name: ok}\n"
        "    - {name: bad, double_support_s: 2.0}\n"
        "    - {name: far, step_length_m: 0.9}\n"
    )
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:6:19: grid.gait[1].double_support_s: the gait with this change: "
        "double_support_s (2.0) must be shorter than step_period_s (1.2)\n"
        "<tmp>/spec.yaml:7:19: grid.gait[2].step_length_m: the gait with this change: Input "
        "should be less than or equal to 0.6 (got 0.9)"
    )


def test_gait_axis_keys_are_checked(tmp_path: Path) -> None:
    text = "base: base.yaml\ngrid:\n  force_n: [10]\n  gait:\n    - {name: x, period_s: 1.0}\n"
    message = _error(tmp_path, text)
    assert message.startswith("<tmp>/spec.yaml:5:17: grid.gait[0].period_s: unknown key 'period_s'")
    text = "base: base.yaml\ngrid:\n  force_n: [10]\n  gait: [{name: a}, {name: a}]\n"
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:4:3: grid.gait: names must be unique, repeated: ['a']"
    )


def test_push_step_beyond_a_gait_of_the_axis(tmp_path: Path) -> None:
    text = (
        "base: base.yaml\ngrid:\n  force_n: [10]\n  step: [2]\n"
        "  gait: [{name: long}, {name: short, steps: 1}]\n"
    )
    assert _error(tmp_path, text) == (
        "<tmp>/spec.yaml:4:10: grid.step[0]: step 2 does not exist; gait 'short' has 1 steps"
    )


def test_lipm_gait_axis_batches_each_gait_and_matches_single_runs(tmp_path: Path) -> None:
    """Each gait's cases are batched with their own plan: every row is its case file's run."""
    text = (
        f"base: {LIPM_BASE}\ngrid:\n  force_n: [0, 40, 80, 120]\n  direction_deg: [0, 90]\n"
        "  step: [3]\n  duration_s: [0.2]\n"
        "  gait:\n    - {name: paper}\n    - {name: slow, step_period_s: 1.2}\n"
    )
    sweep = load_sweep_spec(_spec(tmp_path, text))
    summary = run_sweep(sweep, tmp_path / "out", heatmaps=True)
    assert summary.total == summary.ran == 16
    rows = read_rows(tmp_path / "out" / RESULTS_FILE)
    by_gait = {g: [r for r in rows if r["gait"] == g] for g in ("paper", "slow")}
    assert [len(v) for v in by_gait.values()] == [8, 8]
    for row in rows:
        loaded = load_scenario(tmp_path / "out" / "cases" / f"{row['case_id']}.yaml")
        outcome, _ = run_scenario(loaded, None)
        assert row["fell"] == str(outcome.fell).lower(), row["case_id"]
        if outcome.fell:
            assert float(row["fall_time_s"]) == pytest.approx(outcome.fall_time_s, abs=1e-9)
    # The gait changes the walk: the same pushes give other CP errors under the two gaits.
    errors = {
        g: [r["max_cp_error_m"] for r in v if r["force_n"] != "0.0"] for g, v in by_gait.items()
    }
    assert all(a != b for a, b in zip(errors["paper"], errors["slow"], strict=True))
    # One heat-map panel per gait.
    from walker_sim.sweep.heatmap import survived_impulse_map

    panels = survived_impulse_map(rows)["base"]
    assert sorted(k[0] for k in panels) == ["paper", "slow"]


def test_push_body_typo_is_caught_at_load_with_its_position(tmp_path: Path) -> None:
    text = "base: base.yaml\ngrid:\n  force_n: [20]\n  step: [1]\npush: {body: pelvsi}\n"
    message = _error(tmp_path, text)
    assert message.startswith(
        "<tmp>/spec.yaml:5:8: push.body: no body 'pelvsi' in the model; did you mean 'pelvis'? "
        "(bodies: pelvis, "
    )
    assert "\n" not in message


def _row(force: float, direction: float, fell: bool) -> dict[str, str]:
    return {
        "controller": "c", "gait": "base", "ground": "", "step": "3", "duration_s": "0.1",
        "phase": "0.5", "direction_deg": str(direction), "impulse_n_s": str(force / 10),
        "fell": "true" if fell else "false",
    }  # fmt: skip


def test_heat_map_marks_cells_where_a_weaker_push_fell(tmp_path: Path) -> None:
    from walker_sim.sweep.heatmap import (
        COLORBAR_LABEL,
        WEAKER_FELL_MARK,
        heatmap_figure,
        survived_impulse_map,
        write_heatmaps,
    )

    # Forward: 100 N fell but 200 N stood (not monotone); left: 100 N stood, 200 N fell.
    rows = [_row(100, 0, True), _row(200, 0, False), _row(100, 90, False), _row(200, 90, True)]
    panel = survived_impulse_map(rows)["c"][("base", "", 3, 0.1)]
    assert panel.impulse.tolist() == [[20.0, 10.0]]
    assert panel.weaker_fell.tolist() == [[True, False]]
    fig = heatmap_figure("c", survived_impulse_map(rows)["c"], vmax=20.0)
    texts = [(t.get_text(), t.get_position()) for t in fig.axes[0].texts]
    assert [pos for text, pos in texts if text == WEAKER_FELL_MARK] == [(0.45, 0.45)]
    assert fig.axes[-1].get_ylabel() == COLORBAR_LABEL  # the colour bar
    assert "a weaker push" in COLORBAR_LABEL
    assert "a weaker push of that cell fell" in fig.get_suptitle()
    assert write_heatmaps(rows, tmp_path) == [tmp_path / "heatmap_c.png"]


def test_heat_map_with_many_directions_keeps_its_labels_apart() -> None:
    from walker_sim.sweep.heatmap import heatmap_figure, survived_impulse_map

    few = [_row(100, d, False) for d in (0, 90, 180)]
    many = [_row(100, d, False) for d in range(-180, 180, 18)]  # 20 directions
    small = heatmap_figure("c", survived_impulse_map(few)["c"], vmax=20.0)
    wide = heatmap_figure("c", survived_impulse_map(many)["c"], vmax=20.0)
    assert small.get_figwidth() == 4.8
    assert wide.get_figwidth() > 20 * 0.4  # about 0.4 in per column
    labels = wide.axes[0].get_xticklabels()
    assert len(labels) == 20 and all(label.get_rotation() == 90 for label in labels)
    assert all(label.get_rotation() == 0 for label in small.axes[0].get_xticklabels())


def test_bad_push_body_stops_the_sweep_naming_the_case(tmp_path: Path) -> None:
    """A case that fails as bad input at run time (here a body past the load check) stops the
    sweep, naming its case file."""
    import dataclasses

    from walker_sim.sweep.spec import SweepPush

    (tmp_path / "base.yaml").write_text(SHORT_WALK)
    spec = "base: base.yaml\ngrid:\n  force_n: [20]\n  step: [1]\n"
    sweep = load_sweep_spec(_spec(tmp_path, spec))
    push = SweepPush(body="no_such_body")
    sweep = dataclasses.replace(sweep, spec=sweep.spec.model_copy(update={"push": push}))
    with pytest.raises(InputError) as info:
        run_sweep(sweep, tmp_path / "out")
    case_file = tmp_path / "out" / "cases" / "base_rigid_s1_f20_d0_p0.5_t0.1.yaml"
    assert str(info.value).startswith(
        f"case base_rigid_s1_f20_d0_p0.5_t0.1 ({case_file}): InputError: pushes[0].body: "
        "no body 'no_such_body' in the model (bodies: pelvis, "
    )


# -- a tiny full-body sweep -----------------------------------------------------------------------


@pytest.fixture(scope="module")
def walker_sweep(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, SweepSummary, str]:
    folder = tmp_path_factory.mktemp("walker_sweep")
    (folder / "base.yaml").write_text(SHORT_WALK)
    sweep = load_sweep_spec(_spec(folder, WALKER_SPEC))
    summary = run_sweep(sweep, folder / "serial", SerialExecutor())
    return folder, summary, (folder / "serial" / RESULTS_FILE).read_text()


def test_full_body_sweep_table(walker_sweep: tuple[Path, SweepSummary, str]) -> None:
    folder, summary, table = walker_sweep
    assert (summary.total, summary.ran, summary.reused, summary.failures) == (2, 2, 0, [])
    rows = list(csv.DictReader(table.splitlines()))
    assert [r["case_id"] for r in rows] == [
        "base_rigid_s1_f20_d0_p0.5_t0.1",
        "base_rigid_s1_f400_d0_p0.5_t0.1",
    ]
    gentle, hard = rows
    # 2 N s is a nudge for a 46 kg robot; 40 N s (0.87 m/s of CoM velocity) knocks it over.
    assert gentle["fell"] == "false" and gentle["fall_reason"] == ""
    assert hard["fell"] == "true" and float(hard["fall_time_s"]) > 1.2 + 0.36
    # A walk that stays up says whether it ended at its planned stop; a fall leaves it open.
    assert (gentle["arrived"], hard["arrived"]) == ("true", "")
    assert (gentle["impulse_n_s"], hard["impulse_n_s"]) == ("2.0", "40.0")
    assert summary.heatmaps == [folder / "serial" / "heatmap_base.png"]
    assert summary.heatmaps[0].stat().st_size > 0


def test_case_file_reproduces_its_row(walker_sweep: tuple[Path, SweepSummary, str]) -> None:
    folder, _, table = walker_sweep
    row = next(r for r in csv.DictReader(table.splitlines()) if r["fell"] == "true")
    case_file = folder / "serial" / "cases" / f"{row['case_id']}.yaml"
    result = CliRunner().invoke(app, ["run", str(case_file), "--out", str(folder / "rerun")])
    assert result.exit_code == 1, result.output  # the case expects no fall; it falls
    match = re.search(r"fell at ([0-9.]+) s \((.*?)\) \|", result.output)
    assert match is not None, result.output
    assert float(match.group(1)) == pytest.approx(float(row["fall_time_s"]), abs=5e-4)
    assert match.group(2) == row["fall_reason"]


def test_resume_runs_only_the_missing_case(walker_sweep: tuple[Path, SweepSummary, str]) -> None:
    folder, _, table = walker_sweep
    out = folder / "resume"
    out.mkdir()
    lines = table.splitlines(keepends=True)
    # The header, the first row, and half of the second: as if killed while writing it.
    (out / RESULTS_FILE).write_text(lines[0] + lines[2] + lines[1][:40])
    executor = CountingExecutor()
    sweep = load_sweep_spec(folder / "spec.yaml")
    summary = run_sweep(sweep, out, executor, heatmaps=False)
    assert (executor.jobs, summary.ran, summary.reused) == (1, 1, 1)
    assert (out / RESULTS_FILE).read_text() == table
    again = CountingExecutor()
    summary = run_sweep(sweep, out, again, heatmaps=False)
    assert (again.jobs, summary.ran, summary.reused) == (0, 0, 2)


def test_two_workers_give_the_same_table(walker_sweep: tuple[Path, SweepSummary, str]) -> None:
    folder, _, table = walker_sweep
    sweep = load_sweep_spec(folder / "spec.yaml")
    run_sweep(sweep, folder / "pool", ProcessExecutor(2), heatmaps=False)
    assert (folder / "pool" / RESULTS_FILE).read_text() == table


def test_dask_cluster_gives_the_same_table(walker_sweep: tuple[Path, SweepSummary, str]) -> None:
    distributed = pytest.importorskip("dask.distributed")
    folder, _, table = walker_sweep
    sweep = load_sweep_spec(folder / "spec.yaml")
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=False, dashboard_address=":0"
    ) as cluster:
        run_sweep(sweep, folder / "dask", DaskExecutor(cluster.scheduler_address), heatmaps=False)
    assert (folder / "dask" / RESULTS_FILE).read_text() == table


def _slow_identity(x: int) -> int:
    time.sleep(1.5)
    return x


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["sigint", "sigterm"])
def test_an_interrupt_keeps_the_results_of_the_running_jobs(signum: int) -> None:
    """A signal to this process alone: the running jobs finish and are yielded, the rest are
    not started, then the interrupt goes on (Terminated for SIGTERM, as the CLI sets it up)."""
    from walker_sim.cli.interrupts import Terminated, sigterm_as_interrupt

    got: list[int] = []
    signal_at = 0.0

    def send() -> None:
        nonlocal signal_at
        signal_at = time.monotonic()
        os.kill(os.getpid(), signum)

    # Python leaves SIGINT ignored when it starts with it ignored (a job put in the background
    # by a non-interactive shell): the test needs Python's own Ctrl-C handler either way.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with sigterm_as_interrupt(), pytest.raises(KeyboardInterrupt) as info:
            for x in ProcessExecutor(2).map_unordered(_slow_identity, [1, 2, 3, 4, 5, 6]):
                got.append(x)
                if len(got) == 1:  # jobs 1 and 2 done, 3 and 4 about to run
                    threading.Timer(0.5, send).start()
    finally:
        signal.signal(signal.SIGINT, previous)
    assert isinstance(info.value, Terminated) == (signum == signal.SIGTERM)
    # Jobs 1 (and maybe 2) came before the signal, the two running at it after it.
    assert sorted(got) in ([1, 2, 3], [1, 2, 3, 4])
    assert time.monotonic() - signal_at < 1.5  # no later job was started


# -- LIPM sweeps ----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def lipm_sweep(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, SweepSummary]:
    folder = tmp_path_factory.mktemp("lipm_sweep")
    sweep = load_sweep_spec(_spec(folder, LIPM_SPEC))
    return folder, run_sweep(sweep, folder / "out", heatmaps=False)


def test_lipm_batch_matches_single_runs(lipm_sweep: tuple[Path, SweepSummary]) -> None:
    folder, summary = lipm_sweep
    assert summary.total == summary.ran == 8 * 4 * 3 * 3
    rows = read_rows(folder / "out" / RESULTS_FILE)
    assert len(rows) == summary.total
    fell = [r["fell"] == "true" for r in rows]
    assert any(fell) and not all(fell)  # the grid spans the recovery limit
    for row in rows[::9]:  # every 9th case through the scenario runner (32 single runs)
        loaded = load_scenario(folder / "out" / "cases" / f"{row['case_id']}.yaml")
        outcome, _ = run_scenario(loaded, None)
        assert row["fell"] == str(outcome.fell).lower(), row["case_id"]
        assert row["captured"] == str(outcome.captured).lower(), row["case_id"]
        if outcome.fell:
            assert float(row["fall_time_s"]) == pytest.approx(outcome.fall_time_s, abs=1e-9)
        for name in BATCH_METRICS:
            if name not in outcome.metrics:
                assert row[name] == "", (row["case_id"], name)
                continue
            value = outcome.metrics[name]
            assert float(row[name]) == pytest.approx(value, rel=1e-9, abs=1e-9), name


def test_lipm_zero_push_is_the_nominal_walk(lipm_sweep: tuple[Path, SweepSummary]) -> None:
    folder, _ = lipm_sweep
    for row in read_rows(folder / "out" / RESULTS_FILE):
        if row["force_n"] == "0.0":
            assert row["fell"] == "false" and row["captured"] == "true", row["case_id"]
            assert float(row["max_cp_error_m"]) < 1e-9


def test_lipm_same_spec_same_table(lipm_sweep: tuple[Path, SweepSummary]) -> None:
    folder, _ = lipm_sweep
    again = run_sweep(load_sweep_spec(folder / "spec.yaml"), folder / "again", heatmaps=False)
    assert again.ran == again.total
    first = (folder / "out" / RESULTS_FILE).read_text()
    assert (folder / "again" / RESULTS_FILE).read_text() == first


def test_lipm_resume_after_a_torn_row(lipm_sweep: tuple[Path, SweepSummary]) -> None:
    folder, summary = lipm_sweep
    out = folder / "torn"
    out.mkdir()
    table = (folder / "out" / RESULTS_FILE).read_text()
    lines = table.splitlines(keepends=True)
    (out / RESULTS_FILE).write_text("".join(lines[:101]) + lines[101][:25])
    resumed = run_sweep(load_sweep_spec(folder / "spec.yaml"), out, heatmaps=False)
    assert (resumed.reused, resumed.ran) == (100, summary.total - 100)
    assert (out / RESULTS_FILE).read_text() == table


def test_a_case_that_hits_a_bug_is_reported_and_retried(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import walker_sim.runner

    real = walker_sim.runner.run_scenario

    def flaky(loaded, log_path):  # type: ignore[no-untyped-def]
        if loaded.scenario.name.startswith("base_s3_f100_"):
            raise RuntimeError("boom")
        return real(loaded, log_path)

    spec = _spec(tmp_path, f"base: {LIPM_BASE}\ngrid:\n  force_n: [0, 100]\n  step: [3]\n")
    sweep = load_sweep_spec(spec)
    # With logs, LIPM cases run one by one through the executor, as full-body cases do.
    monkeypatch.setattr(walker_sim.runner, "run_scenario", flaky)
    first = run_sweep(sweep, tmp_path / "out", logs=True, heatmaps=False)
    assert first.ran == 1
    assert [case_id for case_id, _ in first.failures] == ["base_s3_f100_d0_p0.5_t0.1"]
    assert first.failures[0][1].startswith("internal error: RuntimeError('boom')")
    monkeypatch.setattr(walker_sim.runner, "run_scenario", real)
    second = run_sweep(sweep, tmp_path / "out", logs=True, heatmaps=False)
    assert (second.ran, second.reused, second.failures) == (1, 1, [])
    assert sorted(p.name for p in (tmp_path / "out" / "logs").iterdir()) == [
        "base_s3_f0_d0_p0.5_t0.1.mcap",
        "base_s3_f100_d0_p0.5_t0.1.mcap",
    ]


def test_changed_base_reruns_its_cases(tmp_path: Path) -> None:
    base = tmp_path / "base.yaml"
    base.write_text(LIPM_BASE.read_text())
    spec = _spec(tmp_path, "base: base.yaml\ngrid:\n  force_n: [0, 100]\n  step: [3]\n")
    first = run_sweep(load_sweep_spec(spec), tmp_path / "out", heatmaps=False)
    assert first.ran == 2
    base.write_text(LIPM_BASE.read_text().replace("law: ecps}", "law: cps}", 1))
    second = run_sweep(load_sweep_spec(spec), tmp_path / "out", heatmaps=False)
    assert (second.ran, second.reused, second.set_aside) == (2, 0, 2)


def test_copied_or_renamed_spec_reuses_the_rows(tmp_path: Path) -> None:
    """The spec's file name is in each case's description, not in the resume key."""
    text = f"base: {LIPM_BASE}\ngrid:\n  force_n: [0, 100, 400]\n  step: [3]\n"
    first = run_sweep(load_sweep_spec(_spec(tmp_path, text, "a.yaml")), tmp_path / "out")
    assert first.ran == 3
    renamed = load_sweep_spec(_spec(tmp_path, text, "my_copy.yaml"))
    again = run_sweep(renamed, tmp_path / "out", heatmaps=False)
    assert (again.ran, again.reused, again.set_aside) == (0, 3, 0)
    case = expand_cases(renamed)[0]
    written = (tmp_path / "out" / "cases" / f"{case.case_id}.yaml").read_text()
    assert "of my_copy.yaml" in written  # the case files are the current spec's
    assert load_scenario(tmp_path / "out" / "cases" / f"{case.case_id}.yaml").scenario.pushes


def test_narrowed_grid_keeps_its_other_rows_for_a_wider_one(tmp_path: Path) -> None:
    wide = f"base: {LIPM_BASE}\ngrid:\n  force_n: [0, 100, 400]\n  step: [3]\n"
    narrow = wide.replace("[0, 100, 400]", "[100]")
    out = tmp_path / "out"
    run_sweep(load_sweep_spec(_spec(tmp_path, wide)), out, heatmaps=False)
    table = (out / RESULTS_FILE).read_text()
    first = run_sweep(load_sweep_spec(_spec(tmp_path, narrow)), out, heatmaps=False)
    assert (first.ran, first.reused, first.set_aside) == (0, 1, 2)
    assert [r["force_n"] for r in read_rows(out / RESULTS_FILE)] == ["100.0"]
    assert [r["force_n"] for r in read_rows(first.cache_path)] == ["0.0", "400.0"]
    second = run_sweep(load_sweep_spec(_spec(tmp_path, wide)), out, heatmaps=False)
    assert (second.ran, second.reused, second.set_aside) == (0, 3, 0)
    assert (out / RESULTS_FILE).read_text() == table
    assert read_rows(second.cache_path) == []


def test_cli_says_where_the_rows_of_other_cases_are(tmp_path: Path) -> None:
    out = tmp_path / "out"
    for forces in ("[0, 100]", "[100]"):
        path = _spec(tmp_path, f"base: {LIPM_BASE}\ngrid:\n  force_n: {forces}\n  step: [3]\n")
        result = CliRunner().invoke(app, ["sweep", str(path), "--out", str(out)])
        assert result.exit_code == 0, result.output
    assert (
        f"1 cases: 0 run, 1 reused from {out / RESULTS_FILE}, 1 rows outside this grid kept in "
        f"{out / 'cached_rows.csv'}"
    ) in result.output


def test_progress_counts_the_falls_of_reused_rows(tmp_path: Path) -> None:
    spec = _spec(tmp_path, f"base: {LIPM_BASE}\ngrid:\n  force_n: [0, 100, 400]\n  step: [3]\n")
    calls: list[tuple[int, int, int]] = []
    run_sweep(
        load_sweep_spec(spec), tmp_path / "out", heatmaps=False, progress=lambda *a: calls.append(a)
    )
    fell = sum(r["fell"] == "true" for r in read_rows(tmp_path / "out" / RESULTS_FILE))
    assert 0 < fell < 3
    assert calls[0] == (0, 0, 3) and calls[-1] == (3, fell, 3)
    calls.clear()
    run_sweep(
        load_sweep_spec(spec), tmp_path / "out", heatmaps=False, progress=lambda *a: calls.append(a)
    )
    assert calls == [(3, fell, 3)]


def test_case_row_columns_follow_the_outcome(lipm_sweep: tuple[Path, SweepSummary]) -> None:
    folder, _ = lipm_sweep
    sweep = load_sweep_spec(folder / "spec.yaml")
    case = expand_cases(sweep)[0]
    outcome, _ = run_scenario(
        load_scenario(folder / "out" / "cases" / f"{case.case_id}.yaml"), None
    )
    row = case_row(case, outcome)
    assert row["case_id"] == case.case_id == outcome.name
    assert row["scenario_sha256"] == case.resume_sha256


def test_times_are_written_without_float_noise(lipm_sweep: tuple[Path, SweepSummary]) -> None:
    from walker_sim.runner import RunOutcome

    folder, _ = lipm_sweep
    case = expand_cases(load_sweep_spec(folder / "spec.yaml"))[0]
    metrics = {"zmp_saturated_time_s": 0.30000000000000004, "max_cp_error_m": 0.1 + 0.2}
    outcome = RunOutcome(
        name=case.case_id, model="lipm", fell=True, fall_time_s=5.9590000000000005, metrics=metrics
    )
    row = case_row(case, outcome)
    assert (row["fall_time_s"], row["zmp_saturated_time_s"]) == ("5.959", "0.3")
    assert row["max_cp_error_m"] == "0.30000000000000004"  # not a time: every digit kept
    assert case_row(case, RunOutcome(name="x", model="lipm", fell=False))["fall_time_s"] == ""


@pytest.mark.parametrize("path", sorted((ROOT / "sweeps").glob("*.yaml")), ids=lambda p: p.name)
def test_shipped_sweep_specs_load_and_expand(path: Path) -> None:
    cases = expand_cases(load_sweep_spec(path))
    assert cases, f"{path.name} expands to no case"
    for case in cases[:3]:
        case.scenario()  # each case document is a valid scenario


@pytest.mark.parametrize(
    ("name", "count"), [("walker_lateral_sides.yaml", 192), ("walker_lateral_phases.yaml", 512)]
)
def test_lateral_sides_spec_pushes_each_step_toward_both_feet(name: str, count: int) -> None:
    """sweeps/walker_lateral_sides.yaml (and _phases) says +y is toward the stance foot in steps 2
    and 4 and toward the swinging foot in steps 3 and 5: check it against the base walk's plan."""
    from walker_sim.core.footsteps import default_footholds
    from walker_sim.scenario_convert import gait_params

    cases = expand_cases(load_sweep_spec(ROOT / "sweeps" / name))
    assert len(cases) == count
    gait = gait_params(cases[0].scenario().gait, 0.2, 0.1)  # the sole size plays no part here
    footholds = default_footholds(gait)
    sides: dict[tuple[str, str, int, float], set[str]] = {}
    for case in cases:
        (push,) = case.scenario().pushes
        assert push.force_n[0] == pytest.approx(0.0, abs=1e-9)
        assert abs(push.force_n[1]) == pytest.approx(158.0)
        step, phase = push.start.step, push.start.phase
        assert step is not None and phase is not None  # the grid starts its pushes by step
        swing_side = footholds[step - 1].side  # step i swings the foot from footholds[i - 1]
        toward_left = push.force_n[1] > 0.0
        toward = "swing" if toward_left == (swing_side == "left") else "stance"
        sides.setdefault((case.controller, case.ground, step, phase), set()).add(toward)
        expected_swing_side = "right" if step % 2 == 0 else "left"
        assert swing_side == expected_swing_side, (step, swing_side)
    assert all(found == {"swing", "stance"} for found in sides.values())
