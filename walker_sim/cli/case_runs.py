"""What the commands that run many cases share: the executor choice and the progress bar.

Used by `walker-sim sweep` and `walker-sim held-out` (both run through
:func:`walker_sim.sweep.execute.run_cases`).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Annotated

import typer

from walker_sim.cli.interrupts import interrupt_exit_code
from walker_sim.errors import InputError
from walker_sim.logs.recorder import interruption_reason

if TYPE_CHECKING:  # the run machinery is imported when a command runs, not at CLI start
    from pathlib import Path

    from walker_sim.sweep.execute import Executor, ProgressCallback, SweepSummary

EXIT_INPUT, EXIT_INTERNAL = 2, 3

WorkersOption = Annotated[
    int | None,
    typer.Option(help="Local worker processes (default: one per CPU core; 1: in this process)."),
]
DaskOption = Annotated[
    str | None,
    typer.Option(help="Run the cases on the Dask scheduler at this address instead."),
]


def resolve_workers(workers: int | None, dask: str | None) -> int:
    """The local worker count (default: one per CPU core); exits 2 on a bad combination."""
    if dask is not None and workers is not None:
        typer.echo("error: give either --workers or --dask, not both", err=True)
        raise typer.Exit(EXIT_INPUT)
    if workers is None:
        workers = 1 if dask is not None else max(1, os.cpu_count() or 1)
    if workers < 1:
        typer.echo(f"error: --workers must be >= 1, got {workers}", err=True)
        raise typer.Exit(EXIT_INPUT)
    return workers


def make_executor(workers: int, dask: str | None) -> Executor:
    from walker_sim.sweep.execute import DaskExecutor, ProcessExecutor, SerialExecutor

    if dask is not None:
        return DaskExecutor(dask)
    if workers > 1:
        return ProcessExecutor(workers)
    return SerialExecutor()


@contextmanager
def progress_bar(label: str) -> Iterator[ProgressCallback]:
    """A rich progress bar on stderr (cases done of total, falls so far); yields its callback."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[fell]} fell"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        console=Console(stderr=True),
    ) as bar:
        task = bar.add_task(label, total=None, fell=0)

        def progress(done: int, fell: int, total: int) -> None:
            bar.update(task, completed=done, total=total, fell=fell)

        yield progress


def run_with_progress(
    label: str, out: Path, run: Callable[[ProgressCallback], SweepSummary]
) -> SweepSummary:
    """`run` under a progress bar; bad input exits 2, Ctrl-C 130, SIGTERM 143 (rerun to resume)."""
    try:
        with progress_bar(label) as progress:  # closed before a message, which then comes last
            return run(progress)
    except InputError as exc:
        typer.echo(f"error: {exc}", err=True)
        raise typer.Exit(EXIT_INPUT) from None
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM (walker_sim.cli.interrupts)
        typer.echo(
            f"interrupted ({interruption_reason(exc)}): finished cases are in "
            f"{out / 'results.csv'}; rerun to resume",
            err=True,
        )
        raise typer.Exit(interrupt_exit_code(exc)) from None


def exit_on_failures(summary: SweepSummary) -> None:
    """List the cases that failed with an internal error, and exit 3 if there are any."""
    for case_id, error in summary.failures:
        typer.echo(f"ERROR {case_id}: {error}", err=True)
    if summary.failures:
        typer.echo(f"{len(summary.failures)} cases failed; rerun to retry them", err=True)
        raise typer.Exit(EXIT_INTERNAL)
