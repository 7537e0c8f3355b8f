"""The `walker-sim` command line. Only the CLI prints and configures logging."""

from __future__ import annotations

from walker_sim.cli.app import app, main

__all__ = ["app", "main"]
