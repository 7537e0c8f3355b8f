"""`walker-sim sweep`: push-recovery maps over a grid of pushes (walker_sim.sweep).

Exit codes: 0 every case has a row, 2 bad input, 3 some cases failed with an internal error
(rerun to retry them), 130 interrupted (rerun to resume).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from walker_sim.errors import InputError

EXIT_OK, EXIT_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED = 0, 2, 3, 130


def register(app: typer.Typer) -> None:
    @app.command()
    def sweep(
        spec: Annotated[Path, typer.Argument(help="Sweep spec (YAML), e.g. sweeps/*.yaml.")],
        out: Annotated[Path, typer.Option(help="Output folder (results.csv, cases/, PNGs).")],
        workers: Annotated[
            int | None,
            typer.Option(
                help="Local worker processes (default: one per CPU core; 1: in this process)."
            ),
        ] = None,
        dask: Annotated[
            str | None,
            typer.Option(help="Run the cases on the Dask scheduler at this address instead."),
        ] = None,
        logs: Annotated[bool, typer.Option(help="Write an MCAP log per case to OUT/logs.")] = False,
    ) -> None:
        """Run every case of a push grid (resumable), write results.csv and heat maps."""
        import os

        from rich.console import Console
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        from walker_sim.sweep.execute import (
            DaskExecutor,
            Executor,
            ProcessExecutor,
            SerialExecutor,
            run_sweep,
        )
        from walker_sim.sweep.results import Row
        from walker_sim.sweep.spec import load_sweep_spec

        console = Console(stderr=True)
        if dask is not None and workers is not None:
            typer.echo("error: give either --workers or --dask, not both", err=True)
            raise typer.Exit(EXIT_INPUT)
        if workers is None:
            workers = 1 if dask is not None else max(1, os.cpu_count() or 1)
        if workers < 1:
            typer.echo(f"error: --workers must be >= 1, got {workers}", err=True)
            raise typer.Exit(EXIT_INPUT)
        try:
            loaded = load_sweep_spec(spec)
        except InputError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(EXIT_INPUT) from None
        if loaded.base.scenario.model == "lipm" and not logs and (dask is not None or workers > 1):
            typer.echo(
                "note: LIPM cases run vectorised in this process; --workers/--dask are not used",
                err=True,
            )
        executor: Executor
        if dask is not None:
            executor = DaskExecutor(dask)
        elif workers > 1:
            executor = ProcessExecutor(workers)
        else:
            executor = SerialExecutor()
        fell = 0
        with Progress(
            TextColumn("[bold]{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[fell]} fell"),
            TimeElapsedColumn(),
            TimeRemainingColumn(),
            console=console,
        ) as bar:
            task = bar.add_task(spec.stem, total=None, fell=0)

            def progress(row: Row | None, done: int, total: int) -> None:
                nonlocal fell
                if row is not None and row["fell"] == "true":
                    fell += 1
                bar.update(task, completed=done, total=total, fell=fell)

            try:
                summary = run_sweep(loaded, out, executor, logs=logs, progress=progress)
            except InputError as exc:
                typer.echo(f"error: {exc}", err=True)
                raise typer.Exit(EXIT_INPUT) from None
            except KeyboardInterrupt:
                typer.echo(
                    f"interrupted: finished cases are in {out / 'results.csv'}; rerun to resume",
                    err=True,
                )
                raise typer.Exit(EXIT_INTERRUPTED) from None
        typer.echo(
            f"{summary.total} cases: {summary.ran} run, {summary.reused} reused from "
            f"{summary.results_path}"
            + (f", {summary.stale_rows} stale rows dropped" if summary.stale_rows else "")
        )
        for path in summary.heatmaps:
            typer.echo(f"heat map: {path}")
        for case_id, error in summary.failures:
            typer.echo(f"ERROR {case_id}: {error}", err=True)
        if summary.failures:
            typer.echo(f"{len(summary.failures)} cases failed; rerun to retry them", err=True)
            raise typer.Exit(EXIT_INTERNAL)
