"""Posture task: every actuated joint towards a reference posture, usually with a small cost."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from walker_sim.ik.configuration import Configuration, actuated_dofs
from walker_sim.ik.exceptions import IKInputError, TargetNotSetError
from walker_sim.ik.task import Task


class PostureTask(Task):
    """Regulate every one-dof joint (legs, torso, arms) towards q*; the free flyer is left free.

    e = (q (-) q*) restricted to the actuated tangent indices [rad]; J is the matching selection of
    the identity (nv columns), exact for revolute, prismatic and continuous joints. With a small
    cost it resolves the redundancy the other tasks leave (arms, torso, knee bend).
    """

    jacobian_is_constant = True

    def __init__(
        self,
        model: pin.Model,
        cost: float | Sequence[float] = 1e-2,
        gain: float = 1.0,
        name: str = "posture",
    ) -> None:
        self.model = model
        self.dofs = actuated_dofs(model)
        if self.dofs.size == 0:
            raise IKInputError("PostureTask: the model has no one-dof joint to regulate")
        super().__init__(name, int(self.dofs.size), np.asarray(cost, dtype=float), gain)
        self.target_q = pin.neutral(model)
        self._has_target = False
        self._jacobian = np.zeros((self.dim, model.nv))
        self._jacobian[np.arange(self.dim), self.dofs] = 1.0
        self._error = np.zeros(self.dim)
        # When every regulated joint is a plain one-dof joint stored contiguously (one free flyer
        # then revolute joints), q (-) q* on them is a slice subtraction.
        idx_q = np.array(
            [model.joints[j].idx_q for j in range(1, model.njoints) if model.joints[j].nv == 1]
        )
        one_dof = all(
            model.joints[j].nq == 1 for j in range(1, model.njoints) if model.joints[j].nv == 1
        )
        contiguous = one_dof and np.array_equal(idx_q, np.arange(idx_q[0], idx_q[0] + idx_q.size))
        self._q_slice = slice(int(idx_q[0]), int(idx_q[0]) + idx_q.size) if contiguous else None

    def set_target(self, q_target: np.ndarray) -> None:
        """Set the reference configuration (full nq vector, Pinocchio order; copied)."""
        if q_target.shape != (self.model.nq,):
            raise IKInputError(
                f"PostureTask {self.name!r}: q_target must have shape ({self.model.nq},), "
                f"got {q_target.shape}"
            )
        self.target_q[:] = q_target
        self._has_target = True

    def set_target_from_configuration(self, configuration: Configuration) -> None:
        """Target the current posture."""
        self.set_target(configuration.q)

    def compute_error(self, configuration: Configuration) -> np.ndarray:
        if not self._has_target:
            raise TargetNotSetError(f"PostureTask {self.name!r}: set_target() was never called")
        if self._q_slice is not None:
            sl = self._q_slice
            np.subtract(configuration.q[sl], self.target_q[sl], out=self._error)
        else:
            self._error[:] = pin.difference(self.model, self.target_q, configuration.q)[self.dofs]
        return self._error

    def compute_jacobian(self, configuration: Configuration) -> np.ndarray:
        return self._jacobian
