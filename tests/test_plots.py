"""Figures from real LIPM logs and a synthetic full-body one: files written, lines drawn."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.logs.recorder import Recorder, object_schema
from walker_sim.plots import palette
from walker_sim.plots.figures import footsteps, load_run, support_extent, write_figures
from walker_sim.runner import run_scenario
from walker_sim.scenario import load_scenario

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def push_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("lipm") / "push.mcap"
    run_scenario(load_scenario(REPO / "scenarios" / "lipm" / "push_180n_ecps.yaml"), path)
    return path


def _pixels_near(png: Path, rgb: tuple[float, float, float], tol: float = 0.06) -> int:
    image = imread(png)[..., :3]
    return int((np.abs(image - np.asarray(rgb)).max(axis=-1) < tol).sum())


def test_push_run_gives_four_figures_with_their_lines(push_log: Path, tmp_path: Path) -> None:
    written = write_figures(push_log, tmp_path)
    assert [p.name for p in written] == [
        "push_x.png",
        "push_y.png",
        "push_top.png",
        "push_push_zmp.png",
    ]
    for png in written:
        assert png.stat().st_size > 30_000
        image = imread(png)
        assert image.shape[0] >= 500 and image.shape[1] >= 1200
        # each figure draws CoM/CP or ZMP in their palette colours
        drawn = sum(
            _pixels_near(png, rgb)
            for rgb in (palette.COM_RGB, palette.CP_RGB, palette.ZMP_APPLIED_RGB)
        )
        assert drawn > 1_000, png.name
    # the push interval is shaded on the time series (span colour at 60 % over white)
    shade = tuple(0.6 * c + 0.4 for c in palette.PUSH_SPAN_RGB)
    assert _pixels_near(written[0], shade, tol=0.02) > 5_000  # type: ignore[arg-type]


def test_pushes_and_steps_are_read_from_the_events(push_log: Path) -> None:
    run = load_run(push_log)
    assert run.model == "lipm" and run.name == "push_180n_ecps"
    (push,) = run.pushes
    assert (push.start_s, push.end_s) == pytest.approx((2.56, 2.76))
    assert push.force_n == (180.0, 0.0, 0.0)
    assert run.fall_s == pytest.approx(2.956)
    assert [t for t, _ in run.segments] == pytest.approx([0.0, 0.8, 1.6, 2.4])
    # Single support in steps 1-3: three stance feet, 0.19 m x 0.14 m each.
    feet = footsteps(run.series["/support"])
    assert len(feet) == 3
    for foot in feet:
        assert np.ptp(foot, axis=0) == pytest.approx([0.19, 0.14])


def test_support_extent_is_the_polygon_span_per_sample() -> None:
    from walker_sim.logs.reader import Series

    support = Series(
        topic="/support",
        t_s=np.array([0.0, 0.01, 0.02]),
        lists={
            "polygon_x_m": [[0.0, 0.2, 0.2, 0.0], [], [0.1, 0.3, 0.3]],
            "polygon_y_m": [[-0.1, -0.1, 0.1, 0.1], [], [0.0, 0.0, 0.2]],
        },
    )
    low, high = support_extent(support, "x")
    np.testing.assert_array_equal(low, [0.0, np.nan, 0.1])
    np.testing.assert_array_equal(high, [0.2, np.nan, 0.3])


def _walker_like(path: Path) -> None:
    """Two seconds of a full-body-like log: the /zmp topic also has measured_* fields."""
    with Recorder(path, {"scenario_name": "synthetic", "model": "walker"}) as rec:
        rec.add_channel("/com", object_schema(["ref_x_m", "ref_y_m", "est_x_m", "est_y_m"]))
        rec.add_channel("/cp", object_schema(["ref_x_m", "ref_y_m", "est_x_m", "est_y_m"]))
        zmp = [f"{w}_{a}_m" for w in ("ref", "desired", "applied", "measured") for a in "xy"]
        rec.add_channel("/zmp", object_schema(zmp))
        rec.add_channel("/support", {"type": "object"})
        for i in range(200):
            t = i * 0.01
            y = 0.08 * math.sin(math.pi * t)
            rec.log(
                "/com", i * 10**7, {"ref_x_m": t / 4, "ref_y_m": y, "est_x_m": t / 4, "est_y_m": y}
            )
            rec.log(
                "/cp", i * 10**7, {"ref_x_m": t / 3, "ref_y_m": y, "est_x_m": t / 3, "est_y_m": y}
            )
            z = {name: (t / 3 if name.endswith("x_m") else 1.2 * y) for name in zmp}
            z["measured_y_m"] = 1.5 * y
            rec.log("/zmp", i * 10**7, z)
            rec.log(
                "/support",
                i * 10**7,
                {
                    "segment": i // 100,
                    "double_support": False,
                    "polygon_x_m": [t / 3 - 0.1, t / 3 + 0.1, t / 3 + 0.1, t / 3 - 0.1],
                    "polygon_y_m": [-0.15, -0.15, 0.15, 0.15],
                },
            )
        rec.finish({"status": "passed"})


def test_full_body_logs_also_show_the_measured_zmp(tmp_path: Path) -> None:
    _walker_like(tmp_path / "walker.mcap")
    written = write_figures(tmp_path / "walker.mcap", tmp_path / "figs")
    assert [p.name for p in written] == ["walker_x.png", "walker_y.png", "walker_top.png"]
    # measured ZMP is drawn at 75 % opacity over white
    measured = tuple(0.75 * c + 0.25 for c in palette.ZMP_MEASURED_RGB)
    assert _pixels_near(written[1], measured, tol=0.08) > 300  # type: ignore[arg-type]


def test_plot_command(push_log: Path, tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["plot", str(push_log), "--out", str(tmp_path)])
    assert result.exit_code == 0
    assert result.stdout.splitlines() == [
        f"wrote {tmp_path / name}"
        for name in ("push_x.png", "push_y.png", "push_top.png", "push_push_zmp.png")
    ]


def test_plot_command_on_logs_it_cannot_draw(tmp_path: Path) -> None:
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not a log")
    result = CliRunner().invoke(app, ["plot", str(junk)])
    assert (result.exit_code, result.stderr) == (
        2,
        f"error: {junk}: not an MCAP file (bad magic b'not a lo')\n",
    )
    empty = tmp_path / "empty.mcap"
    with Recorder(empty, {}) as rec:
        rec.finish({"status": "passed"})
    result = CliRunner().invoke(app, ["plot", str(empty)])
    assert (result.exit_code, result.stderr) == (
        2,
        f"error: {empty}: nothing to plot (no /com, /cp or /zmp messages)\n",
    )


# -- video ---------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def walker_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """0.3 s of the real Walker standing in the scene, logged as a full-body run would."""
    import mujoco

    from walker_sim.logs.foxglove_scene import Markers, SceneLogger
    from walker_sim.robot import names
    from walker_sim.robot.walker import load_walker, sole_footprint_xy_m
    from walker_sim.sim.scene import build_scene

    robot = load_walker()
    model = build_scene("rigid").mj_model
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(
        model, data, mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    )
    mujoco.mj_forward(model, data)
    yaml = (REPO / "scenarios" / "walker" / "nominal_ecps_rigid.yaml").read_text()
    path = tmp_path_factory.mktemp("walker") / "stand.mcap"
    meta = {"scenario_name": "stand", "model": "walker", "scenario_yaml": yaml, "seed": "0"}
    with Recorder(path, meta) as rec:
        rec.add_channel("/com", object_schema(["est_x_m", "est_y_m", "est_z_m"]))
        rec.add_channel("/support", {"type": "object"})
        scene = SceneLogger(rec, model)
        scene.log_static(0)
        for tick in range(31):
            com = data.subtree_com[robot.pelvis_body_id].copy()
            feet = [sole_footprint_xy_m(data, f) for f in robot.feet]
            t_ns = tick * 10_000_000
            rec.log("/com", t_ns, {"est_x_m": com[0], "est_y_m": com[1], "est_z_m": com[2]})
            hull = np.array([feet[0][0], feet[0][1], feet[1][2], feet[1][3]])
            rec.log(
                "/support",
                t_ns,
                {"polygon_x_m": hull[:, 0].tolist(), "polygon_y_m": hull[:, 1].tolist()},
            )
            scene.log_tick(
                t_ns,
                data,
                Markers(
                    com_m=com,
                    cp_ref_xy_m=com[:2],
                    cp_est_xy_m=com[:2],
                    zmp_desired_xy_m=com[:2],
                    zmp_applied_xy_m=com[:2],
                    zmp_measured_xy_m=com[:2],
                    support_polygon_xy_m=hull,
                    footprints=feet,
                ),
            )
            for _ in range(10):
                mujoco.mj_step(model, data)
        rec.finish({"status": "passed"})
    return path


def test_video_frames_show_the_robot_and_its_com(walker_log: Path) -> None:
    from walker_sim.render.video import RenderError, VideoSettings, iter_frames

    settings = VideoSettings(width=320, height=240)
    try:
        ((t_s, image),) = list(iter_frames(walker_log, settings, times_s=[0.15]))
    except RenderError as exc:  # no OpenGL on this machine
        pytest.skip(str(exc))
    assert t_s == 0.15 and image.shape == (240, 320, 3)
    rgb = image / 255.0
    robot = (np.abs(rgb - 0.75).max(axis=-1) < 0.12).sum()  # the light grey robot
    com = (np.abs(rgb - np.asarray(palette.COM_RGB)).max(axis=-1) < 0.15).sum()
    support = (np.abs(rgb - np.asarray(palette.SUPPORT_EDGE_RGB)).max(axis=-1) < 0.15).sum()
    assert robot > 2_000 and com > 10 and support > 50


def test_render_command_writes_an_mp4(walker_log: Path, tmp_path: Path) -> None:
    imageio = pytest.importorskip("imageio.v2")
    out = tmp_path / "stand.mp4"
    result = CliRunner().invoke(
        app,
        ["render", str(walker_log), "--mp4", str(out), "--width", "160", "--height", "128"]
        + ["--fps", "10"],
    )
    if result.exit_code == 3:
        pytest.skip(result.stderr)
    assert (result.exit_code, result.stdout) == (0, f"wrote {out} (4 frames, 0.30 s)\n")
    frames = [frame for frame in imageio.get_reader(out)]  # list() would ask for an endless len
    assert len(frames) == 4 and frames[0].shape == (128, 160, 3)


def test_render_refuses_logs_without_a_robot(push_log: Path) -> None:
    result = CliRunner().invoke(app, ["render", str(push_log), "--mp4", "x.mp4"])
    assert (result.exit_code, result.stderr) == (
        2,
        f"error: {push_log}: a 'lipm' run has no robot to render (only full-body 'walker' "
        "runs do)\n",
    )
