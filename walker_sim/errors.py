"""One exception hierarchy for walker_sim.

Every error says what was wrong, where (file:line, key path, frame name) and what would have been
valid. The CLI maps the families onto exit codes: bad input 2, internal error or divergence 3.
"""

from __future__ import annotations


class WalkerSimError(Exception):
    """Base of every error raised by walker_sim."""


class InputError(WalkerSimError):
    """Bad user input (scenario file, model file, CLI argument): exit code 2."""


class ScenarioError(InputError):
    """A scenario document that does not validate."""


class ModelError(InputError):
    """A robot model that cannot be loaded or does not pass the model checks."""


class LogFileError(InputError):
    """An MCAP log that cannot be read."""


class SimulationError(WalkerSimError):
    """A failure during a run: exit code 3."""


class SimulationDiverged(SimulationError):
    """The simulated state became non-finite (NaN or inf)."""


class IKError(SimulationError):
    """The whole-body IK could not produce joint targets."""
