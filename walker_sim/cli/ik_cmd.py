"""`walker-sim ik demo` and `walker-sim ik bench`: the whole-body IK on the Walker.

Exit codes: 0 success, 2 bad input, 3 an IK failure, a fall or tracking outside its bounds.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from walker_sim.cli.paths import out_file
from walker_sim.errors import InputError, WalkerSimError

EXIT_INPUT, EXIT_INTERNAL = 2, 3


def _fail(code: int, message: str) -> typer.Exit:
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code)


def register(app: typer.Typer) -> None:
    ik_app = typer.Typer(
        name="ik", help="Whole-body differential IK on the Walker.", no_args_is_help=True
    )

    @ik_app.command("demo")
    def demo(
        out: Annotated[
            Path | None, typer.Option("--out", help="MCAP log to write (tracking and timing).")
        ] = None,
    ) -> None:
        """Squat, shift onto the left foot, lift the right foot 5 cm and back, in MuJoCo."""
        from walker_sim.ik.demo import run_ik_demo, tracking_ok

        if out is not None:
            out_file(out)
        try:
            result = run_ik_demo(out, on_tick=lambda t, phase: typer.echo(f"t={t:5.1f} s {phase}"))
        except InputError as exc:
            raise _fail(EXIT_INPUT, str(exc)) from exc
        except WalkerSimError as exc:
            raise _fail(EXIT_INTERNAL, str(exc)) from exc
        typer.echo(
            f"{result.ticks} ticks ({result.duration_s:.1f} s simulated, "
            f"{result.wall_s:.1f} s wall)"
        )
        typer.echo(
            "max kinematic tracking error over every tick (IK forward kinematics vs target):"
        )
        typer.echo(f"  CoM position       {result.max_com_error_m * 1e3:.4f} mm")
        typer.echo(f"  foot position      {result.max_foot_position_error_m * 1e3:.4f} mm")
        typer.echo(f"  foot orientation   {result.max_foot_orientation_error_rad:.2e} rad")
        typer.echo(f"  pelvis orientation {result.max_pelvis_orientation_error_rad:.2e} rad")
        typer.echo(
            "simulated CoM vs target, horizontal: max "
            f"{result.max_sim_com_deviation_m * 1e3:.1f} mm; simulated swing sole up to "
            f"{result.max_sim_swing_sole_height_m * 1e3:.1f} mm"
        )
        typer.echo(
            f"IK tick: median {result.ik_median_us:.0f} us, p95 {result.ik_p95_us:.0f} us; "
            f"fallback solves: {result.fallback_ticks}"
        )
        if out is not None:
            typer.echo(f"log: {out}")
        if result.fell:
            raise _fail(EXIT_INTERNAL, f"the robot fell ({result.fall_reason})")
        if not tracking_ok(result):
            raise _fail(EXIT_INTERNAL, "kinematic tracking outside 1 mm / 0.01 rad")
        typer.echo("ok: within 1 mm and 0.01 rad at every tick, robot standing")

    @ik_app.command("bench")
    def bench(
        ticks: Annotated[int, typer.Option(min=10, help="IK ticks per backend.")] = 2000,
        solver: Annotated[
            list[str] | None,
            typer.Option("--solver", help="Backend to run (repeatable); default: all installed."),
        ] = None,
        json_out: Annotated[
            Path | None, typer.Option("--json", help="Write the results as JSON here.")
        ] = None,
    ) -> None:
        """Time one IK tick (kinematics, QP assembly, solve) per backend on the Walker."""
        from walker_sim.ik.bench import bench_as_dict, run_bench

        if json_out is not None:
            out_file(json_out)
        try:
            results = run_bench(solver or None, ticks)
        except InputError as exc:
            raise _fail(EXIT_INPUT, str(exc)) from exc
        except WalkerSimError as exc:
            raise _fail(EXIT_INTERNAL, str(exc)) from exc
        typer.echo(f"us per IK tick over {ticks} ticks, median / p95; deviation vs daqp [rad/s]")
        typer.echo(
            f"{'backend':<16} {'kinematics':>13} {'assembly':>13} {'solve':>13} {'total':>13}"
            f" {'deviation':>10}"
        )
        fastest = min(r.total.median_us for r in results)
        for r in results:
            cells = [
                f"{s.median_us:6.1f}/{s.p95_us:6.1f}"
                for s in (r.kinematics, r.assembly, r.solve, r.total)
            ]
            deviation = f"{r.max_velocity_deviation_rad_s:.1e}" if r.reference else "ref"
            typer.echo(
                f"{r.solver:<16} {' '.join(cells)} {deviation:>10}  "
                f"x{r.total.median_us / fastest:.2f}"
                + (f"  ({r.fallback_ticks} fallback solves)" if r.fallback_ticks else "")
            )
        if json_out is not None:
            json_out.write_text(json.dumps(bench_as_dict(results), indent=2) + "\n")
            typer.echo(f"json: {json_out}")

    app.add_typer(ik_app)
