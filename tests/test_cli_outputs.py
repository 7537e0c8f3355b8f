"""Every command that writes checks its output path first: exit 2, one line naming the path."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from walker_sim.cli.app import app

REPO = Path(__file__).resolve().parents[1]
LIPM = REPO / "scenarios" / "lipm" / "nominal_ecps.yaml"
SWEEP = REPO / "sweeps" / "lipm_push_map.yaml"

#: What each command would run once its output path is accepted; the tests make it fail loudly.
WORK = (
    "walker_sim.cli.run_cmd.run_scenario",
    "walker_sim.sweep.execute.run_sweep",
    "walker_sim.sweep.execute.run_cases",
    "walker_sim.analysis.push_recovery.write_table",
    "walker_sim.analysis.robot_experiment.run_robot_experiment",
    "walker_sim.paper.experiment.run_paper_experiment",
    "walker_sim.ik.demo.run_ik_demo",
    "walker_sim.ik.bench.run_bench",
    "walker_sim.robot.render.render_keyframe",
    "walker_sim.render.video.render_log",
)


@pytest.fixture(autouse=True)
def nothing_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    def ran(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError("the command ran before checking its output path")

    for target in WORK:
        monkeypatch.setattr(target, ran)


FOLDER_COMMANDS = [
    ["run", str(LIPM)],
    ["check", str(LIPM)],
    ["sweep", str(SWEEP), "--workers", "1"],
    ["held-out", "--seed", "1", "--count", "1", "--workers", "1"],
    ["paper"],
    ["robot-experiment"],
]
FILE_COMMANDS = [
    ["push-table", "--out"],
    ["paper", "--out", "{tmp}/report", "--json"],
    ["ik", "demo", "--out"],
    ["ik", "bench", "--json"],
    ["model", "render", "--out"],
    ["render", str(LIPM), "--mp4"],
]


def _invoke(args: list[str]) -> tuple[int, str]:
    result = CliRunner().invoke(app, args)
    assert not isinstance(result.exception, AssertionError), result.exception
    return result.exit_code, result.stderr


@pytest.mark.parametrize("args", FOLDER_COMMANDS, ids=lambda a: a[0])
def test_a_file_where_the_output_folder_goes(args: list[str], tmp_path: Path) -> None:
    blocker = tmp_path / "afile"
    blocker.touch()
    code, err = _invoke([*args, "--out", str(blocker)])
    assert code == 2
    assert (
        err
        == f"error: {blocker}: cannot create the output folder: a file of that name is in the way\n"
    )


@pytest.mark.parametrize("args", FOLDER_COMMANDS[:2], ids=lambda a: a[0])
def test_an_output_folder_under_a_file(args: list[str], tmp_path: Path) -> None:
    (tmp_path / "afile").touch()
    code, err = _invoke([*args, "--out", str(tmp_path / "afile" / "logs")])
    assert code == 2
    assert "afile/logs: cannot create the output folder: a part of the path is a file" in err


@pytest.mark.parametrize("args", FILE_COMMANDS, ids=lambda a: "-".join(a[:2]))
def test_a_folder_where_the_output_file_goes(args: list[str], tmp_path: Path) -> None:
    code, err = _invoke([a.format(tmp=tmp_path) for a in args] + [str(tmp_path)])
    assert code == 2
    assert err == f"error: {tmp_path}: is a folder; give the name of the file to write\n"
    assert not (tmp_path / "report").exists()


@pytest.mark.parametrize("args", FILE_COMMANDS, ids=lambda a: "-".join(a[:2]))
def test_an_output_file_under_a_file(args: list[str], tmp_path: Path) -> None:
    blocker = tmp_path / "afile"
    blocker.touch()
    code, err = _invoke([a.format(tmp=tmp_path) for a in args] + [str(blocker / "x.out")])
    assert code == 2
    assert f"error: {blocker}: cannot create the output folder" in err


def test_model_render_refuses_a_file_that_is_not_png(tmp_path: Path) -> None:
    """It writes PNG data whatever the name says; x.jpg held a PNG."""
    code, text = _invoke(["model", "render", "--out", str(tmp_path / "x.jpg")])
    assert code == 2
    assert "x.jpg: the picture is written as PNG; give a .png file" in text
    assert not (tmp_path / "x.jpg").exists()
