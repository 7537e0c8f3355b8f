"""SIGTERM handled like Ctrl-C in the CLI process, so a run closes its log with a verdict.

Python turns Ctrl-C (SIGINT) into KeyboardInterrupt, which the recorder catches to finish its
file with the verdict ``interrupted (Ctrl-C)``; SIGTERM's default action kills the process
before that. :func:`sigterm_as_interrupt` raises :class:`Terminated`, a KeyboardInterrupt, on
SIGTERM instead, so every path that handles Ctrl-C handles SIGTERM too (the verdict then says
``interrupted (SIGTERM)``). The exit codes follow the shell's 128 + signal number: 130 for
Ctrl-C, 143 for SIGTERM.

Worker processes are not affected: the sweep's workers start from a fork server (a fresh
interpreter, default handlers) or on Dask; a process forked from the CLI (push-table's pool)
inherits the handler, which there restores the default action and kills the process as before.
"""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType

EXIT_SIGINT = 128 + signal.SIGINT
EXIT_SIGTERM = 128 + signal.SIGTERM


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where Ctrl-C raises KeyboardInterrupt; its text names the signal."""

    def __init__(self) -> None:
        super().__init__("SIGTERM")


def interrupt_exit_code(exc: KeyboardInterrupt) -> int:
    """143 for SIGTERM, 130 for Ctrl-C."""
    return EXIT_SIGTERM if isinstance(exc, Terminated) else EXIT_SIGINT


@contextmanager
def sigterm_as_interrupt() -> Iterator[None]:
    """Within the block, the first SIGTERM to this process raises :class:`Terminated`.

    A second SIGTERM kills the process (the default action) even if cleanup hangs.
    """
    owner = os.getpid()

    def on_sigterm(signum: int, frame: FrameType | None) -> None:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        if os.getpid() != owner:  # a forked child: die of the signal, as without the handler
            os.kill(os.getpid(), signal.SIGTERM)
            return
        raise Terminated()

    previous = signal.signal(signal.SIGTERM, on_sigterm)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)
