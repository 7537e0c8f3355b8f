"""Root typer application; each concept's commands live in their own module and register here."""

from __future__ import annotations

import functools
import importlib
import os
from collections.abc import Callable
from typing import Any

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


def _interruptible(command: str, callback: Callable[..., Any]) -> Callable[..., Any]:
    """`callback`, with a Ctrl-C or SIGTERM that it does not handle itself ending the command
    with one line and the shell's exit code (130 / 143), where click would say "Aborted!" and
    exit 1. Commands that write logs or tables handle it first, to say what they kept."""

    @functools.wraps(callback)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return callback(*args, **kwargs)
        except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM (walker_sim.cli.interrupts)
            from walker_sim.cli.interrupts import interrupt_exit_code
            from walker_sim.logs.recorder import interruption_reason

            typer.echo(
                f"interrupted ({interruption_reason(exc)}): walker-sim {command} did not finish",
                err=True,
            )
            raise typer.Exit(interrupt_exit_code(exc)) from None

    wrapper.interruptible = True  # type: ignore[attr-defined]
    return wrapper


def _wrap_commands(group: typer.Typer, prefix: str = "") -> None:
    """Every command of `group` and of its sub-groups through :func:`_interruptible`."""
    for info in group.registered_commands:
        if info.callback is None:
            continue
        name = info.name or info.callback.__name__.replace("_", "-")
        info.callback = _interruptible(f"{prefix}{name}", info.callback)
    for sub in group.registered_groups:
        if sub.typer_instance is None:
            continue
        sub_name = sub.name or sub.typer_instance.info.name
        _wrap_commands(sub.typer_instance, f"{prefix}{sub_name} ")


@app.command()
def version() -> None:
    """Print the walker_sim version."""
    from walker_sim import __version__

    typer.echo(__version__)


_register_all()
_wrap_commands(app)


def main() -> None:
    from walker_sim.cli.interrupts import sigterm_as_interrupt

    with sigterm_as_interrupt():
        app()
