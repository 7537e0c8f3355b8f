"""`model check`: passes on the shipped model, fails with a precise message on broken copies."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib import image as mpimg
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.errors import ModelError
from walker_sim.robot.model_check import Agreement, agreement_problems, check_model
from walker_sim.robot.walker import default_mjcf_path

runner = CliRunner()


def _copy_with(tmp_path: Path, old: str, new: str) -> Path:
    text = default_mjcf_path().read_text()
    assert text.count(old) == 1, old
    path = tmp_path / "walker_broken.xml"
    path.write_text(text.replace(old, new))
    return path


def _sunk_stand_copy(tmp_path: Path, depth_m: float) -> Path:
    """The shipped model with the `stand` keyframe's pelvis lowered by depth_m."""
    text = default_mjcf_path().read_text()
    match = re.search(r'<key name="stand"\s+qpos="(\S+) (\S+) (\S+) ', text)
    assert match is not None
    z = float(match.group(3))
    start, end = match.span(3)
    path = tmp_path / "walker_sunk.xml"
    path.write_text(text[:start] + f"{z - depth_m:.7f}" + text[end:])
    return path


def test_shipped_model_passes() -> None:
    report = check_model(n_configurations=5)
    assert report.ok and report.problems == ()


def test_cli_check_passes_on_shipped_model() -> None:
    result = runner.invoke(app, ["model", "check", "--configurations", "3"])
    assert result.exit_code == 0, result.output
    assert "mass: 46.000 kg" in result.output
    assert "model check passed" in result.output
    assert "left_foot_force" in result.output  # the sensor table


def test_missing_sole_site_fails(tmp_path: Path) -> None:
    path = _copy_with(tmp_path, '<site name="left_sole" pos="0 0 -0.1"/>', "")
    with pytest.raises(ModelError) as info:
        check_model(path)
    assert str(info.value) == f"{path}: the model has no site named 'left_sole'"


def test_cli_missing_sole_site_exits_2_with_message(tmp_path: Path) -> None:
    path = _copy_with(tmp_path, '<site name="right_sole" pos="0 0 -0.1"/>', "")
    result = runner.invoke(app, ["model", "check", str(path)])
    assert result.exit_code == 2
    assert f"error: {path}: the model has no site named 'right_sole'" in result.output


def test_foot_sunk_5mm_fails(tmp_path: Path) -> None:
    path = _sunk_stand_copy(tmp_path, 0.005)
    with pytest.raises(ModelError) as info:
        check_model(path, n_configurations=2)
    message = str(info.value)
    assert message.startswith(f"{path}: the model check failed:\n")
    for foot in ("left_foot", "right_foot"):
        assert (
            f"keyframe 'stand': {foot} sinks 5.00 mm into the ground "
            "(lowest sole corner at z = -5.00 mm; allowed +-0.5 mm)"
        ) in message
    assert "walk_ready" not in message


def test_cli_sunk_foot_exits_2(tmp_path: Path) -> None:
    path = _sunk_stand_copy(tmp_path, 0.005)
    result = runner.invoke(app, ["model", "check", str(path), "--configurations", "2"])
    assert result.exit_code == 2
    assert "keyframe 'stand': left_foot sinks 5.00 mm into the ground" in result.output


def test_sinking_within_tolerance_passes(tmp_path: Path) -> None:
    check_model(_sunk_stand_copy(tmp_path, 0.0004), n_configurations=2)


def test_tilted_foot_fails(tmp_path: Path) -> None:
    # ankle roll of the left foot in the walk_ready keyframe: 0 -> 0.01 rad
    text = default_mjcf_path().read_text()
    old = "-0.3294466 0.5828524 -0.2534059 0 0 0 -0.3294466"
    assert text.count(old) == 2  # qpos and ctrl of walk_ready
    path = tmp_path / "walker_tilted.xml"
    path.write_text(text.replace(old, "-0.3294466 0.5828524 -0.2534059 0.01 0 0 -0.3294466", 1))
    with pytest.raises(
        ModelError, match=r"keyframe 'walk_ready': left_foot is not flat: its sole "
    ):
        check_model(path, n_configurations=2)


def test_sole_site_off_the_sole_fails(tmp_path: Path) -> None:
    path = _copy_with(
        tmp_path,
        '<site name="left_sole" pos="0 0 -0.1"/>',
        '<site name="left_sole" pos="0 0 -0.09"/>',
    )
    with pytest.raises(ModelError) as info:
        check_model(path, n_configurations=2)
    assert (
        "site 'left_sole' is [0.0, 0.0, 10.0] mm from the centre of the bottom face of "
        "'left_foot'; it must be at that centre"
    ) in str(info.value)


def test_joint_without_limits_fails(tmp_path: Path) -> None:
    path = _copy_with(
        tmp_path,
        '<joint name="left_elbow" class="elbow" range="-2.3 0"/>',
        '<joint name="left_elbow" class="elbow" limited="false"/>',
    )
    text = path.read_text().replace(
        '<position name="left_elbow" joint="left_elbow" class="elbow"/>',
        '<position name="left_elbow" joint="left_elbow" class="elbow" inheritrange="0"/>',
    )
    path.write_text(text)
    with pytest.raises(ModelError, match=r"actuated joint 'left_elbow' has no range \(limits\)$"):
        check_model(path)


def test_missing_file() -> None:
    result = runner.invoke(app, ["model", "check", "/nonexistent/walker.xml"])
    assert result.exit_code == 2
    assert "error: model file not found: /nonexistent/walker.xml" in result.output


def test_cli_render_writes_a_png_headless(tmp_path: Path) -> None:
    """Run in a fresh process without MUJOCO_GL: the command must choose EGL itself."""
    out = tmp_path / "walk_ready.png"
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "DISPLAY")}
    cmd = [sys.executable, "-c", "from walker_sim.cli import main; main()"]
    args = ["model", "render", "--keyframe", "walk_ready", "--out", str(out)]
    args += ["--width", "320", "--height", "240"]
    result = subprocess.run(cmd + args, env=env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert f"wrote {out} (320x240, keyframe 'walk_ready')" in result.stdout
    image = mpimg.imread(out)
    assert image.shape[:2] == (240, 320)
    assert np.ptp(image[..., :3]) > 0.3  # a picture, not a blank frame


def test_cli_render_unknown_keyframe(tmp_path: Path) -> None:
    result = runner.invoke(app, ["model", "render", "--keyframe", "crouch", "--out", "x.png"])
    assert result.exit_code == 2
    assert (
        "error: no keyframe 'crouch' in the model (keyframes: stand, walk_ready)" in result.output
    )


def test_library_disagreement_is_reported() -> None:
    agreement = Agreement(
        n_configurations=20,
        mass_kg=0.0,
        com_m=2e-6,
        sole_position_m=0.0,
        sole_rotation=0.0,
        sole_jacobian=3e-7,
    )
    assert agreement_problems(agreement) == [
        "MuJoCo and Pinocchio disagree on the CoM position: 2e-06 m (allowed 1e-09)",
        "MuJoCo and Pinocchio disagree on the sole-site Jacobian: 3e-07 (allowed 1e-08)",
    ]
