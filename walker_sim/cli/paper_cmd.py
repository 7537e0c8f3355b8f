"""`walker-sim paper`: rerun the paper's LIPM experiment and write the report."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from walker_sim.cli.paths import out_file, out_folder
from walker_sim.errors import InputError, SimulationError


def register(app: typer.Typer) -> None:
    """Add the ``paper`` command to the root app."""

    @app.command("paper")
    def paper(
        json_path: Annotated[
            Path | None, typer.Option("--json", help="Write the results as JSON to this file.")
        ] = None,
        out: Annotated[
            Path, typer.Option("--out", help="Directory for report.md and the PNG plots.")
        ] = Path("paper-report"),
    ) -> None:
        """Rerun the LIPM experiment of Tian & Zhao (Sec. IV.A) and write a Markdown report."""
        from walker_sim.paper.experiment import run_paper_experiment
        from walker_sim.paper.plots import write_plots
        from walker_sim.paper.report import build_report

        # The JSON file first: a bad --json must not leave an empty --out folder behind.
        target = out_file(json_path) if json_path is not None else out / "results.json"
        out_folder(out)
        try:
            results, series = run_paper_experiment()
        except InputError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(2) from exc
        except SimulationError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(3) from exc
        plots = write_plots(results, series, out)
        (out / "report.md").write_text(build_report(results, plots), encoding="utf-8")
        target.write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
        for c in results["claims"]:
            typer.echo(f"[{'reproduced' if c['reproduced'] else 'NOT reproduced'}] {c['claim']}")
        typer.echo(f"report: {out / 'report.md'}  json: {target}")
