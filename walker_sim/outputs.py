"""Where commands write: output folders and files checked up front, with one clear error each.

Every command that writes checks its output path before it runs anything, so a path that cannot
be written is bad input (an :class:`~walker_sim.errors.InputError` naming the path and what is
wrong), not a traceback after minutes of simulation.
"""

from __future__ import annotations

import os
from pathlib import Path

from walker_sim.errors import InputError


def output_folder(path: Path) -> Path:
    """Create the folder `path` (and its parents) to write into; returns it.

    Raises InputError when it cannot be created (a file of that name is in the way, a parent is a
    file or missing on a read-only file system) or cannot be written to.
    """
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{path}: cannot create the output folder: {_why(path, exc)}") from exc
    if not os.access(path, os.W_OK | os.X_OK):
        raise InputError(f"{path}: cannot write into the output folder: permission denied")
    return path


def output_file(path: Path) -> Path:
    """Check that the file `path` can be written (creating its folder); returns it.

    Raises InputError when `path` is a folder or its folder cannot be created or written to.
    """
    if path.is_dir():
        raise InputError(f"{path}: is a folder; give the name of the file to write")
    output_folder(path.parent)
    return path


def _why(path: Path, exc: OSError) -> str:
    if isinstance(exc, FileExistsError) or (path.exists() and not path.is_dir()):
        return "a file of that name is in the way"
    if isinstance(exc, NotADirectoryError):
        return "a part of the path is a file, not a folder"
    return exc.strerror or str(exc)
