"""Held-out push sets: the documented draws, their scenarios, the tally, and a documented loss."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from walker_sim.analysis.held_out import (
    GAIT,
    GAIT_PARAMS,
    HeldOutPush,
    compare_scales,
    draw_pushes,
    held_out_cases,
    parse_controller_options,
    parse_stepping_options,
    select_pushes,
    summary_markdown,
    tally,
)
from walker_sim.cli.app import app
from walker_sim.errors import InputError
from walker_sim.scenario import parse_scenario
from walker_sim.sweep.execute import SerialExecutor, run_cases
from walker_sim.sweep.results import RESULTS_FILE, read_rows


def test_seed_2037_push_21_is_the_documented_one() -> None:
    # docs/step_adjustment.md: "2037 h21 (CPS, lawn, -131.4/89.9 N for 0.143 s from 41 % of
    # step 3)", the loss of seeds 2037-2038.
    push = draw_pushes(2037)[21]
    assert (push.law, push.ground, push.force_xy_n) == ("cps", "lawn", (-131.4, 89.9))
    assert (push.duration_s, push.step, push.phase) == (0.143, 3, 0.413)
    assert push.name == "2037_h21_cps_lawn"


def test_a_shorter_set_starts_the_longer_one() -> None:
    assert draw_pushes(2031, 5) == draw_pushes(2031)[:5]
    assert draw_pushes(2031, 5) != draw_pushes(2032, 5)


def test_draws_stay_in_their_ranges() -> None:
    pushes = draw_pushes(2026)
    assert len(pushes) == 40
    for p in pushes:
        assert 30.0 - 0.1 <= p.force_n <= 160.0 + 0.1
        assert 0.1 <= p.duration_s <= 0.5 and 2 <= p.step <= 5 and 0.05 <= p.phase <= 0.95
    assert {p.law for p in pushes} == {"cps", "cpt", "ecps", "ecpt"}
    assert {p.ground for p in pushes} == {"rigid", "lawn"}


def test_an_empty_set_and_a_negative_seed_are_refused() -> None:
    with pytest.raises(InputError, match="at least 1 push"):
        draw_pushes(2026, 0)
    with pytest.raises(InputError, match="integer >= 0, got -1"):
        draw_pushes(-1)


def test_each_push_gives_an_ankle_and_a_stepping_walk() -> None:
    push = draw_pushes(2037)[21]
    ankle, stepping = held_out_cases([push])
    assert (ankle.case_id, stepping.case_id) == (
        "2037_h21_cps_lawn_ankle",
        "2037_h21_cps_lawn_stepping",
    )
    for case, enabled in ((ankle, False), (stepping, True)):
        scenario = parse_scenario(case.text, f"{case.case_id}.yaml")
        assert scenario.name == case.case_id and scenario.model == "walker"
        assert scenario.controller.step_adjustment.enabled is enabled
        assert scenario.controller.sagittal.law == scenario.controller.lateral.law == "cps"
        assert scenario.walker.ground.kind == "lawn"
        assert scenario.gait.model_dump(include=set(GAIT)) == dict(GAIT)
        (p,) = scenario.pushes
        assert p.force_n == (-131.4, 89.9, 0.0) and p.duration_s == 0.143
        assert (p.start.step, p.start.phase, p.body) == (3, 0.413, "pelvis")
        assert scenario.expect.fall is False


def test_stepping_options_go_into_the_stepping_walks_only() -> None:
    push = draw_pushes(2037)[21]
    options = parse_stepping_options(["tilt_clearance=true", "max_step_backward_m=0.2"])
    assert options == {"tilt_clearance": True, "max_step_backward_m": 0.2}
    ankle, stepping = held_out_cases([push], options)
    plain_ankle, plain_stepping = held_out_cases([push])
    assert ankle.text == plain_ankle.text  # a rerun with an option reuses the ankle walks
    assert stepping.text != plain_stepping.text
    config = parse_scenario(stepping.text, "s.yaml").controller.step_adjustment
    assert config.enabled and config.tilt_clearance and config.max_step_backward_m == 0.2
    plain = parse_scenario(plain_stepping.text, "p.yaml").controller.step_adjustment
    assert not plain.tilt_clearance and plain.max_step_backward_m == 0.15
    assert "(tilt_clearance: true, max_step_backward_m: 0.2)" in stepping.text


@pytest.mark.parametrize(
    ("items", "message"),
    [
        (["tilt"], "expected KEY=VALUE"),
        (["enabled=false"], "'enabled' is not a setting of controller.step_adjustment"),
        (
            ["tilt_clearnce=true"],
            "; did you mean 'tilt_clearance'? (expected one of: adapt_timing, ",
        ),
        (["tilt_clearance=maybe"], "tilt_clearance: Input should be a valid boolean"),
        (["max_step_backward_m=-1"], "max_step_backward_m: Input should be greater than 0"),
        (["adapt_timing=true", "adapt_timing=false"], "'adapt_timing' is given twice"),
    ],
)
def test_bad_stepping_options_are_refused(items: list[str], message: str) -> None:
    with pytest.raises(InputError, match=re.escape(message)):
        parse_stepping_options(items)


def test_controller_options_go_into_both_walks() -> None:
    push = draw_pushes(2037)[21]
    options = parse_controller_options(
        ["zmp_saturation_anti_windup=true", "zmp_stiffness_per_s2=8"]
    )
    assert options == {"zmp_saturation_anti_windup": True, "zmp_stiffness_per_s2": 8}
    cases = held_out_cases([push], controller_options=options)
    for case, plain in zip(cases, held_out_cases([push]), strict=True):
        assert case.case_id == plain.case_id and case.text != plain.text
        controller = parse_scenario(case.text, "c.yaml").controller
        assert controller.zmp_saturation_anti_windup and controller.zmp_stiffness_per_s2 == 8
        assert controller.sagittal.law == controller.lateral.law == push.law
        assert "; controller zmp_saturation_anti_windup: true, zmp_stiffness_per_s2: 8." in (
            case.text
        )
    assert not parse_scenario(cases[0].text, "a.yaml").controller.step_adjustment.enabled
    assert parse_scenario(cases[1].text, "s.yaml").controller.step_adjustment.enabled


@pytest.mark.parametrize(
    ("items", "message"),
    [
        (["sagittal=cps"], "'sagittal' is not a setting of controller"),
        (["step_adjustment=1"], "'step_adjustment' is not a setting of controller"),
        (["zmp_stifness_per_s2=8"], "did you mean 'zmp_stiffness_per_s2'?"),
        (["zmp_stiffness_per_s2=-1"], "zmp_stiffness_per_s2: Input should be greater than"),
        (["zmp_saturation_anti_windup=yes"], "Input should be a valid boolean"),
    ],
)
def test_bad_controller_options_are_refused(items: list[str], message: str) -> None:
    with pytest.raises(InputError, match=re.escape(message)):
        parse_controller_options(items)


def _row(case_id: str, fell: bool, arrived: bool = False) -> dict[str, str]:
    return {
        "case_id": case_id,
        "fell": "true" if fell else "false",
        "arrived": "" if fell else ("true" if arrived else "false"),
    }


def test_tally_counts_saves_losses_and_missing_rows() -> None:
    pushes = [HeldOutPush(1, i, "cps", "rigid", (50.0, 0.0), 0.2, 3, 0.5) for i in range(4)] + [
        HeldOutPush(2, 0, "ecpt", "lawn", (0.0, 60.0), 0.2, 3, 0.5)
    ]
    rows = [
        _row("1_h00_cps_rigid_ankle", fell=True),
        _row("1_h00_cps_rigid_stepping", fell=False, arrived=True),  # saved
        _row("1_h01_cps_rigid_ankle", fell=False, arrived=True),
        _row("1_h01_cps_rigid_stepping", fell=True),  # lost
        _row("1_h02_cps_rigid_ankle", fell=False),
        _row("1_h02_cps_rigid_stepping", fell=False),  # up both, neither arrives
        _row("1_h03_cps_rigid_ankle", fell=False),  # its stepping row is missing
        _row("2_h00_ecpt_lawn_ankle", fell=True),
        _row("2_h00_ecpt_lawn_stepping", fell=True),
    ]
    one = tally(pushes, rows, seed=1)
    assert (one.pushes, one.ankle_up, one.ankle_arrived) == (4, 2, 1)
    assert (one.stepping_up, one.stepping_arrived) == (2, 1)
    assert (one.saved, one.lost, one.incomplete) == (
        ("1_h00_cps_rigid",),
        ("1_h01_cps_rigid",),
        ("1_h03_cps_rigid",),
    )
    both = tally(pushes, rows)
    assert (both.pushes, both.ankle_up, both.stepping_up) == (5, 2, 2)
    text = summary_markdown(pushes, rows)
    assert "| 1 | 3 | 2 (1) | 2 (1) | 1 | 1 |" in text
    assert "| 2 | 1 | 0 (0) | 0 (0) | 0 | 0 |" in text
    assert "| all | 4 | 2 (1) | 2 (1) | 1 | 1 |" in text
    assert "| CPS | 3 | 2 (1) | 2 (1) | 1 | 1 |" in text  # by law and by ground, all seeds
    assert "| eCPT | 1 | 0 (0) | 0 (0) | 0 | 0 |" in text
    assert "| rigid | 3 | 2 (1) | 2 (1) | 1 | 1 |" in text
    assert "| lawn | 1 | 0 (0) | 0 (0) | 0 | 0 |" in text
    assert "| CPT |" not in text  # a law that was not drawn
    assert "| forward | 3 | 2 (1) | 2 (1) | 1 | 1 |" in text  # and by direction
    assert "| toward the swinging foot | 1 | 0 (0) | 0 (0) | 0 | 0 |" in text  # step 3, +y
    assert "| backward |" not in text
    saved, lost = text.index("kept with stepping:"), text.index("lost with stepping:")
    assert text.index("- 1_h00_cps_rigid: CPS, rigid") > saved  # the saves are listed too
    assert text.index("- 1_h00_cps_rigid: CPS, rigid") < lost
    assert "- 1_h01_cps_rigid: CPS, rigid, (50, 0) N for 0.2 s from phase 0.5 of step 3" in text
    assert text.index("- 1_h01_cps_rigid") > lost
    assert "- 1_h03_cps_rigid" in text


def test_a_push_is_classed_by_its_direction_relative_to_the_swinging_foot() -> None:
    from walker_sim.core.footsteps import plan_footsteps

    assert {key: getattr(GAIT_PARAMS, key) for key in GAIT} == dict(GAIT)
    plan = plan_footsteps(GAIT_PARAMS)
    for step in range(2, 6):
        segment = plan.step_segment(step)
        assert segment.swing_from_foothold is not None
        left_swings = plan.footholds[segment.swing_from_foothold].side == "left"

        def direction(fx: float, fy: float, step: int = step) -> str:
            return HeldOutPush(1, 0, "cps", "rigid", (fx, fy), 0.2, step, 0.5).direction_class

        swing_y = 60.0 if left_swings else -60.0
        assert direction(0.0, swing_y) == "toward the swinging foot"
        assert direction(0.0, -swing_y) == "toward the stance foot"
        assert direction(60.0, 0.5 * swing_y) == "forward"
        assert direction(60.0, 60.0) == direction(60.0, -60.0) == "forward"  # 45° is forward
        assert direction(-60.0, 59.0) == direction(-60.0, -59.0) == "backward"
    # Traced in its log: the left foot swings in step 5, and the push points to the right.
    h24 = draw_pushes(2062)[24]
    assert (h24.step, h24.force_xy_n) == (5, (-99.4, -105.5))
    assert h24.direction_class == "toward the stance foot"


@pytest.mark.slow
def test_the_documented_loss_of_seed_2037_is_kept(tmp_path: Path) -> None:
    # Until stop 32 the one walk of seeds 2037-2038 that fixed footholds kept and stepping lost
    # (a late move of step 3 strikes the lawn with its heel, early; docs/step_adjustment.md).
    # The stop-32 defaults keep it. Since stop 33, when a foot that lands early after a re-plan
    # is taken as landed, the stepping of before stop 32 (no swing speed limit, no anti-windup)
    # keeps it too: the bug was what lost it.
    push = draw_pushes(2037)[21]
    summary = run_cases(held_out_cases([push]), tmp_path / "now", SerialExecutor(), heatmaps=False)
    assert (summary.ran, summary.failures) == (2, [])
    result = tally([push], read_rows(summary.results_path))
    assert (result.ankle_up, result.stepping_up, result.lost) == (1, 1, ())
    before = held_out_cases(
        [push], {"max_replanned_swing_speed_m_s": None}, {"zmp_saturation_anti_windup": False}
    )
    summary = run_cases(before, tmp_path / "before", SerialExecutor(), heatmaps=False)
    result = tally([push], read_rows(summary.results_path))
    assert (result.ankle_up, result.stepping_up, result.lost) == (1, 1, ())


@pytest.mark.slow
def test_cli_runs_a_set_and_resumes(tmp_path: Path) -> None:
    out = tmp_path / "held_out"
    args = ["held-out", "--seed", "2037", "--count", "1", "--workers", "1", "--out", str(out)]
    first = CliRunner().invoke(app, args)
    assert first.exit_code == 0, first.output
    assert "| 2037 | 1 | 1 (1) | 1 (1) | 0 | 0 |" in first.output
    assert (out / "summary.md").read_text() in first.output
    with (out / RESULTS_FILE).open() as f:
        ids = [row["case_id"] for row in csv.DictReader(f)]
    assert ids == ["2037_h00_ecpt_lawn_ankle", "2037_h00_ecpt_lawn_stepping"]
    assert sorted(p.name for p in (out / "cases").iterdir()) == [f"{i}.yaml" for i in ids]
    again = CliRunner().invoke(app, args)
    assert again.exit_code == 0 and "2 cases: 0 run, 2 reused" in again.output
    # An option for the stepping walks reruns them alone, into the same folder.
    tilted = CliRunner().invoke(app, [*args, "--stepping", "tilt_clearance=true"])
    assert tilted.exit_code == 0 and "2 cases: 1 run, 1 reused" in tilted.output
    assert "tilt_clearance: true" in (out / "cases" / f"{ids[1]}.yaml").read_text()
    assert "tilt_clearance" not in (out / "cases" / f"{ids[0]}.yaml").read_text()
    # A second force scale runs its two walks and reuses the drawn push's (the same case ids).
    scaled = CliRunner().invoke(app, [*args, "--force-scale", "1", "--force-scale", "0.9"])
    assert scaled.exit_code == 0 and "4 cases: 2 run, 2 reused" in scaled.output
    assert "| 0.9 | 1 |" in scaled.output and "| 1 | 1 |" in scaled.output
    assert (out / "cases" / "2037_h00_ecpt_lawn_x0.9_stepping.yaml").exists()
    # A chosen push of a longer set is the same walk: reused, and the summary covers it alone.
    chosen = CliRunner().invoke(app, [*args[:3], "--count", "5", "--push", "2037_h00", *args[5:]])
    assert chosen.exit_code == 0 and "2 cases: 0 run, 2 reused" in chosen.output
    assert "| 2037 | 1 | 1 (1) | 1 (1) | 0 | 0 |" in chosen.output


@pytest.mark.parametrize(
    ("seeds", "message"), [(["5", "5"], "repeats"), (["-1"], "integer >= 0, got -1")]
)
def test_cli_refuses_bad_seeds(tmp_path: Path, seeds: list[str], message: str) -> None:
    args = ["held-out", *(a for s in seeds for a in ("--seed", s)), "--out", str(tmp_path)]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2 and message in result.output
    assert not (tmp_path / "results.csv").exists()


def test_cli_refuses_a_bad_stepping_option_before_running(tmp_path: Path) -> None:
    args = ["held-out", "--seed", "5", "--stepping", "tilt_clearance=maybe", "--out", str(tmp_path)]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    assert "--stepping tilt_clearance=maybe" in result.output
    assert "Input should be a valid boolean" in result.output
    assert not (tmp_path / "results.csv").exists() and not (tmp_path / "cases").exists()


def test_cli_refuses_a_bad_controller_option_before_running(tmp_path: Path) -> None:
    args = ["held-out", "--seed", "5", "--controller", "lateral=cpt", "--out", str(tmp_path)]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    assert "--controller 'lateral=cpt': 'lateral' is not a setting of controller" in result.output
    assert not (tmp_path / "results.csv").exists() and not (tmp_path / "cases").exists()


def test_a_scaled_push_scales_its_drawn_force_and_keeps_the_rest() -> None:
    push = draw_pushes(2037)[21]  # (-131.4, 89.9) N
    scaled = push.scaled(0.95)
    assert scaled.force_xy_n == (-124.8, 85.4)  # rounded to 0.1 N as drawn
    assert scaled.force_scale == 0.95 and scaled.drawn_name == push.name == "2037_h21_cps_lawn"
    assert scaled.name == "2037_h21_cps_lawn_x0.95"
    assert (scaled.law, scaled.ground, scaled.duration_s, scaled.step, scaled.phase) == (
        push.law,
        push.ground,
        push.duration_s,
        push.step,
        push.phase,
    )
    assert "(-124.8, 85.4) N (0.95 x the drawn force)" in scaled.describe()
    ankle, stepping = held_out_cases([scaled])
    assert ankle.case_id == "2037_h21_cps_lawn_x0.95_ankle"
    (p,) = parse_scenario(stepping.text, "scaled.yaml").pushes
    assert p.force_n == (-124.8, 85.4, 0.0)
    assert stepping.force_n == pytest.approx(scaled.force_n)
    # A push at 1 x is the drawn one, so a set at the drawn forces keeps its case ids.
    assert push.scaled(1.0) == push


@pytest.mark.parametrize("factor", [0.0, -1.0, float("nan"), float("inf")])
def test_a_bad_force_scale_is_refused(factor: float) -> None:
    with pytest.raises(InputError, match="a force scale is a number > 0"):
        draw_pushes(2037)[21].scaled(factor)


def test_a_scaled_push_is_not_scaled_again() -> None:
    with pytest.raises(InputError, match="scaled already"):
        draw_pushes(2037)[21].scaled(0.9).scaled(0.9)


def test_saves_and_losses_are_compared_over_force_scales() -> None:
    drawn = [HeldOutPush(1, i, "cps", "rigid", (50.0, 0.0), 0.2, 3, 0.5) for i in range(5)]
    scales = (0.9, 1.0, 1.1)
    pushes = [p.scaled(s) for s in scales for p in drawn]
    # (ankle falls, stepping falls) per push and scale.
    outcomes = {
        0: [(True, False), (True, False), (True, False)],  # saved at every scale
        1: [(False, True), (False, True), (False, True)],  # lost at every scale
        2: [(False, False), (False, True), (True, False)],  # lost at 1 only: an accident
        3: [(False, True), (False, True), (False, False)],  # lost at two of three
        4: [(True, True), (True, False), (True, False)],  # saved at two of three
    }
    rows = []
    for p in pushes:
        ankle_fell, stepping_fell = outcomes[p.index][scales.index(p.force_scale)]
        rows.append(_row(f"{p.name}_ankle", fell=ankle_fell, arrived=True))
        rows.append(_row(f"{p.name}_stepping", fell=stepping_fell, arrived=True))
    c = compare_scales(pushes, rows)
    assert c.scales == scales and c.pushes == 5
    assert c.saved_at_every_scale == ("1_h00_cps_rigid",)
    assert c.lost_at_every_scale == ("1_h01_cps_rigid",)
    assert c.stepping_up_at_more_scales == ("1_h00_cps_rigid", "1_h04_cps_rigid")
    assert c.stepping_up_at_fewer_scales == ("1_h01_cps_rigid", "1_h03_cps_rigid")
    text = summary_markdown(pushes, rows)
    assert text.startswith("At the drawn forces:\n")
    assert "| all |" not in text  # one seed
    assert "| 1 | 5 | 3 (3) | 2 (2) | 2 | 3 |" in text  # at 1 x: push 2 counts as lost
    assert "| 0.9 | 5 | 3 (3) | 2 (2) | 1 | 2 |" in text
    assert "| 1.1 | 5 | 2 (2) | 4 (4) | 3 | 1 |" in text
    assert "saved at every scale 1, lost at every scale 1" in text
    assert "at more scales than fixed footholds in 2, at fewer in 2" in text
    assert c.outcomes["1_h02_cps_rigid"] == ("AAF", "AFA")  # fixed footholds, stepping
    assert c.outcomes["1_h00_cps_rigid"] == ("FFF", "AAA")
    fewer = text.split("Stepping up at fewer scales")[1]
    assert "- 1_h03_cps_rigid: fixed footholds AAA, stepping FFA" in fewer
    # A missing row leaves its push out of the comparison, not counted as a fall.
    c = compare_scales(pushes, [r for r in rows if r["case_id"] != "1_h01_cps_rigid_x1.1_ankle"])
    assert c.pushes == 4 and c.lost_at_every_scale == () and "1_h01_cps_rigid" not in c.outcomes
    assert summary_markdown(drawn, rows).startswith("| seed |")  # one scale: as before


def test_cli_refuses_a_repeated_force_scale_before_running(tmp_path: Path) -> None:
    args = ["held-out", "--seed", "5", "--force-scale", "1", "--force-scale", "1.0"]
    result = CliRunner().invoke(app, [*args, "--out", str(tmp_path)])
    assert result.exit_code == 2 and "--force-scale repeats a value: [1.0, 1.0]" in result.output
    args = ["held-out", "--seed", "5", "--force-scale", "0", "--out", str(tmp_path)]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2 and "a force scale is a number > 0, got 0.0" in result.output
    assert not (tmp_path / "results.csv").exists()


def test_chosen_pushes_are_picked_by_seed_and_index_in_the_sets_order() -> None:
    drawn = draw_pushes(2037, 3) + draw_pushes(2038, 3)
    picked = select_pushes(drawn, ["2038_h01", "2037_h2"])
    assert [(p.seed, p.index) for p in picked] == [(2037, 2), (2038, 1)]
    assert select_pushes(drawn, [drawn[1].drawn_name]) == [drawn[1]]


def test_bad_push_ids_are_refused() -> None:
    drawn = draw_pushes(2037, 3) + draw_pushes(2038, 3)
    right = drawn[0].drawn_name
    wrong = right.replace("rigid", "LAWN").replace("lawn", "rigid").replace("LAWN", "lawn")
    for ids, message in (
        (["2037-h01"], "--push '2037-h01': expected SEED_hNN, e.g. 2080_h13"),
        (["2037_h01", "2037_h1"], "--push '2037_h1' names push 1 of seed 2037 again"),
        (["2039_h00"], "seed 2039 is not among --seed [2037, 2038]"),
        (["2037_h03"], "the set of seed 2037 has pushes h00-h02 (--count 3)"),
        ([wrong], f"push 0 of seed 2037 is {right}"),
    ):
        with pytest.raises(InputError, match=re.escape(message)):
            select_pushes(drawn, ids)


def test_cli_refuses_a_push_beyond_its_set_before_running(tmp_path: Path) -> None:
    args = ["held-out", "--seed", "5", "--count", "3", "--push", "5_h03", "--out", str(tmp_path)]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    assert "the set of seed 5 has pushes h00-h02 (--count 3)" in result.output
    assert not (tmp_path / "results.csv").exists() and not (tmp_path / "cases").exists()
