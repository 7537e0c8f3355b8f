"""Errors raised by the whole-body IK, all inside the walker_sim hierarchy."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from walker_sim.errors import IKError, InputError, ModelError

if TYPE_CHECKING:
    from walker_sim.ik.solver import IKProblem


class FrameNotFoundError(ModelError):
    """A task names a frame that the Pinocchio model does not have."""

    def __init__(self, frame: str, available: list[str]) -> None:
        self.frame = frame
        self.available = available
        shown = ", ".join(available[:40]) + (", ..." if len(available) > 40 else "")
        super().__init__(f"IK task frame {frame!r} is not in the Pinocchio model; frames: {shown}")


class TargetNotSetError(IKError):
    """A task was evaluated before its target was set."""


class IKSolveError(IKError):
    """The IK quadratic program has no solution, or the backend failed to find it.

    Attributes:
        problem: The QP as it was handed to the backend (dense copies).
        solver: Backend name ("osqp" for the persistent OSQP, else the qpsolvers name).
        status: Backend status, e.g. "primal_infeasible", "max_iter_reached",
            "bounds_contradict" (a lower bound above an upper bound, found before solving).
        result: The backend's own result object (osqp info namespace, qpsolvers Solution), or None.
        time_s: Controller time of the failed tick [s], if the caller gave one, else None.
        solve_time_s: Wall-clock time spent in the backend [s].
        task_errors: Task name -> task error e(q) at the linearisation point (task units).
    """

    def __init__(
        self,
        *,
        problem: IKProblem,
        solver: str,
        status: str,
        result: Any,
        time_s: float | None,
        solve_time_s: float,
        task_errors: dict[str, np.ndarray],
        detail: str = "",
    ) -> None:
        self.problem = problem
        self.solver = solver
        self.status = status
        self.result = result
        self.time_s = time_s
        self.solve_time_s = solve_time_s
        self.task_errors = task_errors
        when = f" at t={time_s:.4f} s" if time_s is not None else ""
        errors = ", ".join(
            f"{name} |e|={float(np.linalg.norm(err)):.3g}" for name, err in task_errors.items()
        )
        extra = f" ({detail})" if detail else ""
        super().__init__(
            f"IK QP{when}: backend {solver!r} returned status {status!r}{extra}; "
            f"nv={problem.P.shape[0]}, constraints={problem.A.shape[0]}; task errors: {errors}"
        )


class IKInputError(InputError):
    """An IK task, limit or solver was set up with invalid parameters."""
