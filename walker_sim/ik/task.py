"""The task contract: a task gives an error e(q) and its Jacobian J = de/dv; the solver the rest.

Sign and units, common to every task:

- e(q) is "current minus target", in the task's stated frame and units (m, rad).
- J(q) = de/dv with v the Pinocchio tangent velocity (free flyer in the base frame), so that
  e(q (+) v dt) = e(q) + J v dt + O(dt^2).
- The solver asks each task for the task-space velocity J v = e_ff - gain * sat(e) / dt, where
  e_ff is the target's own rate (feed-forward, zero unless set), gain in (0, 1] is the fraction of
  the error removed in one tick and sat clamps each coordinate to +-max_feedback_error (infinite
  unless set). It does so in the least-squares sense, weighted by `cost`:
  1/2 || diag(cost) (J v - e_ff + gain sat(e) / dt) ||^2.
"""

from __future__ import annotations

import abc
from collections.abc import Sequence

import numpy as np

from walker_sim.ik.configuration import Configuration
from walker_sim.ik.exceptions import IKInputError


def _as_cost(cost: float | Sequence[float] | np.ndarray, dim: int, what: str) -> np.ndarray:
    arr = np.asarray(cost, dtype=float)
    arr = np.full(dim, float(arr)) if arr.ndim == 0 else arr.copy()
    if arr.shape != (dim,):
        raise IKInputError(f"{what}: expected a scalar or {dim} values, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)) or np.any(arr < 0.0):
        raise IKInputError(f"{what}: costs must be finite and >= 0, got {arr.tolist()}")
    return arr


class Task(abc.ABC):
    """A weighted least-squares objective on the IK velocity (see the module docstring).

    Attributes:
        name: Label used in logs and in IKSolveError.task_errors.
        dim: Number of error coordinates.
        cost: Per-coordinate weight, [cost] per [error unit]; a 1 mm error with cost 10 costs as
            much as a 1 cm error with cost 1.
        gain: Fraction of the error removed per tick, in (0, 1].
        target_velocity: Feed-forward rate of the target in error coordinates (e.g. m/s, rad/s).
        jacobian_is_constant: The Jacobian never changes (a selection, as in PostureTask): the
            solver weights it again only when the cost changes.
    """

    jacobian_is_constant = False

    def __init__(self, name: str, dim: int, cost: np.ndarray, gain: float) -> None:
        self.name = name
        self.dim = dim
        self.revision = 0  # bumped whenever cost, gain or clamp change: the solver re-reads them
        self._cost = np.zeros(dim)
        self._gain = 1.0
        self.set_cost(cost)
        self.gain = gain
        self.target_velocity = np.zeros(dim)
        self.has_target_velocity = False  # set by the set_target methods that take a velocity
        self._max_feedback_error = np.full(dim, np.inf)

    @property
    def max_feedback_error(self) -> np.ndarray:
        """Per-coordinate clamp on the error fed back, |e_i| <= max [error units] (read-only)."""
        return self._max_feedback_error

    def set_max_feedback_error(self, max_error: float | Sequence[float] | np.ndarray) -> None:
        """Clamp the fed-back error (Buss and Kim's clamped IK): a target far out of reach then
        asks for at most gain * max / dt per coordinate instead of an unbounded velocity, which
        keeps the QP well scaled. Errors below the clamp are unaffected."""
        arr = np.asarray(max_error, dtype=float)
        arr = np.full(self.dim, float(arr)) if arr.ndim == 0 else arr.copy()
        if arr.shape != (self.dim,) or not np.all(arr > 0.0):
            raise IKInputError(
                f"task {self.name!r}: max feedback error must be a scalar or {self.dim} values "
                f"> 0, got {np.asarray(max_error).tolist()}"
            )
        arr.flags.writeable = False
        self._max_feedback_error = arr
        self.revision += 1

    @property
    def cost(self) -> np.ndarray:
        """Per-coordinate cost (read-only view; change it with set_cost)."""
        return self._cost

    def set_cost(self, cost: float | Sequence[float] | np.ndarray) -> None:
        """Replace the per-coordinate cost (takes effect on the next solve)."""
        self._cost = _as_cost(cost, self.dim, f"task {self.name!r}")
        self._cost.flags.writeable = False
        self.revision += 1

    @property
    def gain(self) -> float:
        return self._gain

    @gain.setter
    def gain(self, gain: float) -> None:
        if not 0.0 < gain <= 1.0:
            raise IKInputError(f"task {self.name!r}: gain must be in (0, 1], got {gain}")
        self._gain = float(gain)
        self.revision += 1

    def _set_target_velocity(self, velocity: np.ndarray | None) -> None:
        if velocity is None:
            self.target_velocity.fill(0.0)
            self.has_target_velocity = False
        else:
            self.target_velocity[:] = velocity
            self.has_target_velocity = True

    @abc.abstractmethod
    def compute_error(self, configuration: Configuration) -> np.ndarray:
        """Task error e(q), shape (dim,)."""

    @abc.abstractmethod
    def compute_jacobian(self, configuration: Configuration) -> np.ndarray:
        """Task Jacobian de/dv, shape (dim, nv)."""

    def compute_error_and_jacobian(
        self, configuration: Configuration
    ) -> tuple[np.ndarray, np.ndarray]:
        """(e, J) together; tasks override it when both share work (the solver calls this one)."""
        return self.compute_error(configuration), self.compute_jacobian(configuration)
