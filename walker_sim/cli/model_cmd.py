"""`walker-sim model check` and `walker-sim model render`.

Exit codes: 0 success, 2 a model that cannot be loaded or fails its checks (or bad input), 3 a
rendering or internal failure.
"""

from __future__ import annotations

import os

# MuJoCo reads MUJOCO_GL once, when first imported: choose headless EGL unless told otherwise.
# The mujoco-using modules below are imported inside the commands, after this line.
os.environ.setdefault("MUJOCO_GL", "egl")

from pathlib import Path  # noqa: E402
from typing import TYPE_CHECKING, Annotated  # noqa: E402

import typer  # noqa: E402

from walker_sim.cli.paths import out_file  # noqa: E402
from walker_sim.errors import InputError, WalkerSimError  # noqa: E402
from walker_sim.robot import names  # noqa: E402

if TYPE_CHECKING:
    from walker_sim.robot.model_check import ModelReport

EXIT_INPUT, EXIT_INTERNAL = 2, 3


def _format_report(report: ModelReport) -> list[str]:
    lines = [
        f"model: {report.mjcf_path}",
        f"mass: {report.total_mass_kg:.3f} kg",
        f"height: {report.height_m:.4f} m (all joints at zero)",
        f"leg length: {report.leg_length_m:.4f} m hip to ankle, {report.hip_to_sole_m:.4f} m "
        "hip to sole",
        f"foot: {report.foot_length_m:.4f} m x {report.foot_width_m:.4f} m",
        "keyframes:",
    ]
    for key in report.keyframes:
        cx, cy, cz = key.com_m
        lines.append(
            f"  {key.name:<11} CoM ({cx:+.4f}, {cy:+.4f}, {cz:.4f}) m, "
            f"hip {key.hip_height_m:.4f} m, pelvis {key.pelvis_height_m:.4f} m"
        )
        for foot in key.feet:
            x, y, z = foot.sole_position_m
            lines.append(
                f"    {foot.foot:<11} sole ({x:+.4f}, {y:+.4f}, {z * 1e3:+.3f} mm), corners "
                f"{foot.lowest_corner_m * 1e3:+.3f}..{foot.highest_corner_m * 1e3:+.3f} mm"
            )
    lines.append("joints (range [rad], kp [N m/rad], kv [N m s/rad], torque limit [N m]):")
    lines.append(
        f"  {'joint':<21} {'lower':>7} {'upper':>7} {'kp':>7} {'kv':>6} {'tau':>6} "
        f"{'armature':>8} {'damping':>7}"
    )
    for j in report.joints:
        lines.append(
            f"  {j.name:<21} {j.lower_rad:>7.3f} {j.upper_rad:>7.3f} {j.kp_n_m_per_rad:>7.0f} "
            f"{j.kv_n_m_s_per_rad:>6.0f} {j.torque_limit_n_m:>6.0f} {j.armature_kg_m2:>8.3f} "
            f"{j.damping_n_m_s:>7.2f}"
        )
    lines.append(f"sensors ({len(report.sensors)}):")
    for s in report.sensors:
        lines.append(f"  {s.name:<26} {s.kind:<14} on {s.attached_to} ({s.dim})")
    a = report.agreement
    lines.append(
        f"MuJoCo vs Pinocchio over {a.n_configurations} random configurations: mass "
        f"{a.mass_kg:.1e} kg, CoM {a.com_m:.1e} m, sole position {a.sole_position_m:.1e} m, "
        f"sole rotation {a.sole_rotation:.1e}, sole Jacobian {a.sole_jacobian:.1e}"
    )
    return lines


def _fail(code: int, message: str) -> typer.Exit:
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code)


def register(app: typer.Typer) -> None:
    model_app = typer.Typer(
        name="model", help="Inspect, check and render the robot model.", no_args_is_help=True
    )

    @model_app.command("check")
    def check(
        mjcf: Annotated[
            Path | None, typer.Argument(help="Robot MJCF (default: the shipped Walker).")
        ] = None,
        configurations: Annotated[
            int, typer.Option(min=1, help="Random configurations for MuJoCo vs Pinocchio.")
        ] = 20,
    ) -> None:
        """Report the model's figures, joints and sensors and check it (exit 2 on failure)."""
        from walker_sim.robot.model_check import inspect_model

        try:
            report = inspect_model(mjcf, configurations)
        except InputError as exc:
            raise _fail(EXIT_INPUT, str(exc)) from None
        for line in _format_report(report):
            typer.echo(line)
        if report.problems:
            message = "the model check failed:\n  - " + "\n  - ".join(report.problems)
            raise _fail(EXIT_INPUT, message)
        typer.echo("model check passed")

    @model_app.command("render")
    def render(
        keyframe: Annotated[
            str, typer.Option(help="Keyframe to show.")
        ] = names.KEYFRAME_WALK_READY,
        out: Annotated[Path, typer.Option(help="PNG file to write.")] = Path("walker.png"),
        mjcf: Annotated[
            Path | None, typer.Option(help="Robot MJCF (default: the shipped Walker).")
        ] = None,
        ground: Annotated[str, typer.Option(help="Ground preset: rigid or lawn.")] = "rigid",
        width: Annotated[int, typer.Option(min=16, max=1280)] = 960,
        height: Annotated[int, typer.Option(min=16, max=960)] = 720,
    ) -> None:
        """Render the robot in a keyframe to a PNG, headless (MUJOCO_GL=egl unless set)."""
        from walker_sim.robot.render import render_keyframe, save_png
        from walker_sim.sim.ground import ground_preset

        out_file(out)
        if out.suffix.lower() != ".png":
            raise _fail(EXIT_INPUT, f"{out}: the picture is written as PNG; give a .png file")
        try:
            image = render_keyframe(keyframe, mjcf, ground_preset(ground), width, height)
            save_png(image, out)
        except InputError as exc:
            raise _fail(EXIT_INPUT, str(exc)) from None
        except WalkerSimError as exc:
            raise _fail(EXIT_INTERNAL, str(exc)) from None
        typer.echo(f"wrote {out} ({width}x{height}, keyframe {keyframe!r})")

    app.add_typer(model_app)
