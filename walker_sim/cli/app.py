"""Root typer application; each concept's commands live in their own module and register here."""

from __future__ import annotations

import importlib
import os

# Headless rendering: set before anything imports MuJoCo's GL bindings.
os.environ.setdefault("MUJOCO_GL", "egl")

import typer  # noqa: E402

app = typer.Typer(
    name="walker-sim",
    help="Humanoid walking simulation with (enhanced) capture-point control.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

# Each module below defines `register(app: typer.Typer) -> None`.
_COMMAND_MODULES = (
    "walker_sim.cli.run_cmd",
    "walker_sim.cli.paper_cmd",
    "walker_sim.cli.model_cmd",
    "walker_sim.cli.ik_cmd",
    "walker_sim.cli.log_cmd",
    "walker_sim.cli.plot_cmd",
    "walker_sim.cli.bench_cmd",
    "walker_sim.cli.sweep_cmd",
    "walker_sim.cli.robot_cmd",
    "walker_sim.cli.push_table_cmd",
    "walker_sim.cli.held_out_cmd",
)


def _register_all() -> None:
    for name in _COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:  # command module not written yet
                continue
            raise
        module.register(app)


@app.command()
def version() -> None:
    """Print the walker_sim version."""
    from walker_sim import __version__

    typer.echo(__version__)


_register_all()


def main() -> None:
    from walker_sim.cli.interrupts import sigterm_as_interrupt

    with sigterm_as_interrupt():
        app()
