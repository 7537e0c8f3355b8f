"""Output paths checked at the start of a command: a path that cannot be written exits 2."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import typer

from walker_sim.errors import InputError
from walker_sim.outputs import output_file, output_folder

EXIT_INPUT = 2


def out_folder(path: Path) -> Path:
    """Create the output folder `path`, or end the command with its error, exit 2."""
    return _or_exit(output_folder, path)


def out_file(path: Path) -> Path:
    """Check that the output file `path` can be written, or end the command, exit 2."""
    return _or_exit(output_file, path)


def _or_exit(check: Callable[[Path], Path], path: Path) -> Path:
    try:
        return check(path)
    except InputError as exc:
        typer.echo(f"error: {exc}", err=True)
        raise typer.Exit(EXIT_INPUT) from None
