"""`walker-sim plot LOG`: the paper's figures of a run as PNG files.

Exit codes: 0 written, 2 a file that is not a log, holds nothing to plot, or an unwritable folder.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from walker_sim.errors import InputError

EXIT_INPUT = 2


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
