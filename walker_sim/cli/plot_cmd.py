"""`walker-sim plot LOG` (the paper's figures as PNG files) and `walker-sim render` (an MP4).

Exit codes: 0 written, 2 a file that is not a log, holds nothing to plot or render, an unwritable
folder or a missing optional extra, 3 no OpenGL context or video encoder.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from walker_sim.cli.paths import out_file
from walker_sim.errors import InputError, WalkerSimError

EXIT_INPUT, EXIT_INTERNAL = 2, 3


def register(app: typer.Typer) -> None:
    @app.command()
    def plot(
        log: Annotated[Path, typer.Argument(help="An MCAP log (LIPM or full body).")],
        out: Annotated[
            Path | None, typer.Option("--out", "-o", help="Folder for the PNGs (default: LOG's).")
        ] = None,
    ) -> None:
        """x and y of CoM, CP and ZMP over time, a top view, desired vs applied ZMP on pushes."""
        import matplotlib

        matplotlib.use("Agg")
        from walker_sim.plots.figures import write_figures

        try:
            written = write_figures(log, out if out is not None else log.parent)
        except InputError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(EXIT_INPUT) from None
        except Exception as exc:  # a log so damaged that the MCAP library itself gives up
            typer.echo(f"error: {log}: unreadable log ({type(exc).__name__}: {exc})", err=True)
            raise typer.Exit(EXIT_INPUT) from None
        for path in written:
            typer.echo(f"wrote {path}")

    @app.command()
    def render(
        source: Annotated[
            Path, typer.Argument(help="A full-body run's MCAP log, or a scenario file to run.")
        ],
        mp4: Annotated[Path, typer.Option("--mp4", help="The video file to write.")],
        width: Annotated[int, typer.Option(help="Frame width \\[px], a multiple of 16.")] = 640,
        height: Annotated[int, typer.Option(help="Frame height \\[px], a multiple of 16.")] = 480,
        fps: Annotated[float, typer.Option(help="Frames per second.")] = 30.0,
    ) -> None:
        """Render a run headless from its logged body poses (/tf), markers drawn, shadows off.

        Needs the 'video' extra (pip install 'walker-sim\\[video]').
        """
        import tempfile

        from walker_sim.render.video import VideoSettings, render_log

        settings = VideoSettings(width=width, height=height, fps=fps)
        out_file(mp4)
        try:
            with tempfile.TemporaryDirectory(prefix="walker_sim_render_") as tmp:
                log = source
                if source.suffix in (".yaml", ".yml"):
                    from walker_sim.runner import run_scenario
                    from walker_sim.scenario import load_scenario

                    loaded = load_scenario(source)
                    log = Path(tmp) / f"{loaded.scenario.name}.mcap"
                    outcome, _ = run_scenario(loaded, log)
                    typer.echo(f"ran {outcome.name}: {'fell' if outcome.fell else 'walked'}")
                report = render_log(log, mp4, settings)
        except InputError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(EXIT_INPUT) from None
        except WalkerSimError as exc:
            typer.echo(f"error: {type(exc).__name__}: {exc}", err=True)
            raise typer.Exit(EXIT_INTERNAL) from None
        typer.echo(f"wrote {report.path} ({report.frames} frames, {report.duration_s:.2f} s)")
