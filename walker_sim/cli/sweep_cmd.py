"""`walker-sim sweep`: push-recovery maps over a grid of pushes (walker_sim.sweep).

Exit codes: 0 every case has a row, 2 bad input, 3 some cases failed with an internal error
(rerun to retry them), 130 interrupted by Ctrl-C, 143 by SIGTERM (rerun to resume).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from walker_sim.cli.case_runs import (
    EXIT_INPUT,
    DaskOption,
    WorkersOption,
    exit_on_failures,
    make_executor,
    resolve_workers,
    run_with_progress,
)
from walker_sim.cli.paths import out_folder
from walker_sim.errors import InputError

#: The command's help: typer keeps a docstring's line breaks, so the long paragraph is built here.
SWEEP_HELP = (
    "Run every case of a push grid (resumable), write results.csv and heat maps.\n\n"
    "A rerun reuses a case's row if its scenario is unchanged; the check does not cover "
    "walker_sim's code or the robot model file's content: after changing either, use a new "
    "--out folder or delete its results.csv and cached_rows.csv."
)


def register(app: typer.Typer) -> None:
    @app.command(help=SWEEP_HELP)
    def sweep(
        spec: Annotated[Path, typer.Argument(help="Sweep spec (YAML), e.g. sweeps/*.yaml.")],
        out: Annotated[Path, typer.Option(help="Output folder (results.csv, cases/, PNGs).")],
        workers: WorkersOption = None,
        dask: DaskOption = None,
        logs: Annotated[bool, typer.Option(help="Write an MCAP log per case to OUT/logs.")] = False,
    ) -> None:
        """Run every case of a push grid (resumable), write results.csv and heat maps."""
        from walker_sim.sweep.execute import run_sweep
        from walker_sim.sweep.spec import load_sweep_spec

        asked_for_workers = workers is not None or dask is not None
        workers = resolve_workers(workers, dask)
        try:
            loaded = load_sweep_spec(spec)
        except InputError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(EXIT_INPUT) from None
        out_folder(out)
        if loaded.base.scenario.model == "lipm" and not logs and asked_for_workers:
            typer.echo(
                "note: LIPM cases run vectorised in this process; --workers/--dask are not used",
                err=True,
            )
        executor = make_executor(workers, dask)
        summary = run_with_progress(
            spec.stem,
            out,
            lambda progress: run_sweep(loaded, out, executor, logs=logs, progress=progress),
        )
        typer.echo(
            f"{summary.total} cases: {summary.ran} run, {summary.reused} reused from "
            f"{summary.results_path}"
            + (
                f", {summary.set_aside} rows outside this grid kept in {summary.cache_path}"
                if summary.set_aside
                else ""
            )
        )
        for path in summary.heatmaps:
            typer.echo(f"heat map: {path}")
        exit_on_failures(summary)
