"""`walker-sim push-table`: the largest push each law survives, with and without stepping."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from walker_sim.cli.paths import out_file

DEFAULT_BASE = Path("scenarios/walker/nominal_ecpt_rigid.yaml")


def register(app: typer.Typer) -> None:
    @app.command("push-table")
    def push_table(
        base: Annotated[
            Path, typer.Argument(help="Base walker scenario (gait, ground and laws are varied).")
        ] = DEFAULT_BASE,
        out: Annotated[Path, typer.Option(help="Markdown table to write.")] = Path(
            "push_recovery_table.md"
        ),
        workers: Annotated[int, typer.Option(min=1, help="Parallel processes.")] = 2,
    ) -> None:
        """The largest forward and lateral 0.2 s push per law and ground, ankle only and stepping.

        The largest: every push on a 5 N grid below it (scanned up from 40 N) is survived.

        Beside the LIPM's figures for the same cases; about 17 minutes on 2 cores.
        """
        from walker_sim.analysis.push_recovery import write_table
        from walker_sim.shipped import shipped_file

        out_file(out)
        base = shipped_file(base) if base == DEFAULT_BASE else base
        typer.echo(write_table(base, out, workers=workers))
