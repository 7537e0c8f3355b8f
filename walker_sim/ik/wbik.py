"""Whole-body differential IK stage: tasks + limits -> QP -> v -> q_next = q (+) v dt, every tick.

The IK state is the full Pinocchio configuration, free flyer included (floating-base IK): the base
is unactuated, but it moves with the solution, and a stance-foot FrameTask is what pins it to the
ground. The joint targets sent to the servos are the one-dof joints of q_next.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from enum import StrEnum
from typing import Any

import numpy as np
import pinocchio as pin

from walker_sim.ik.configuration import Configuration
from walker_sim.ik.exceptions import IKInputError
from walker_sim.ik.limits import BoxLimit, LinearLimit
from walker_sim.ik.solver import PERSISTENT_OSQP, IKSolver, IKTiming
from walker_sim.ik.task import Task


class IntegrationMode(StrEnum):
    """Where each tick linearises and integrates from.

    REFERENCE: linearise at, and integrate from, the previous IK output q_ref. The IK then runs as
        an open-loop kinematic reference generator: its output is smooth and consistent with its
        own forward kinematics, so task errors converge to the commanded ones, and position servos
        track q_ref without the IK fighting their tracking error. This is the usual choice for
        position-controlled robots and the one the walking controller uses; balance feedback
        belongs upstream (CP/ZMP control moving the CoM target), not in the IK's state.
    MEASURED: linearise at, and integrate from, the measured configuration (joint encoders plus an
        estimated base pose). Closes the loop through the IK; with stiff position servos it feeds
        the servo tracking error back and tends to fight them.
    """

    REFERENCE = "reference"
    MEASURED = "measured"


class WholeBodyIK:
    """One differential-IK step per control tick.

    Usage, each tick:
        com_task.set_target(com_in_world, velocity)        # cheap: copies into preallocated arrays
        swing_foot.set_target_pose(position, rotation, velocity)
        q_ref = ik.step()                     # REFERENCE mode
        q_ref = ik.step(q_measured)           # MEASURED mode

    Args:
        model: Pinocchio model with a free-flyer root.
        tasks, limits, dt, damping, solver, osqp_settings, solver_options, fallback_solver: see
            IKSolver.
        mode: IntegrationMode (or its value, "reference" / "measured").
        q0: Initial configuration (Pinocchio order, quaternion x, y, z, w); default neutral.
    """

    def __init__(
        self,
        model: pin.Model,
        tasks: Sequence[Task],
        limits: Sequence[BoxLimit | LinearLimit] = (),
        dt: float = 1e-3,
        mode: IntegrationMode | str = IntegrationMode.REFERENCE,
        damping: float = 1e-8,
        solver: str = PERSISTENT_OSQP,
        osqp_settings: Mapping[str, Any] | None = None,
        solver_options: Mapping[str, Any] | None = None,
        q0: np.ndarray | None = None,
        fallback_solver: str | None = None,
    ) -> None:
        try:
            self.mode = IntegrationMode(mode)
        except ValueError as exc:
            raise IKInputError(
                f"WholeBodyIK: mode must be one of {[m.value for m in IntegrationMode]}, "
                f"got {mode!r}"
            ) from exc
        self.model = model
        self.dt = float(dt)
        self.solver = IKSolver(
            model,
            tasks,
            limits,
            dt,
            damping,
            solver,
            osqp_settings,
            solver_options,
            fallback_solver,
        )
        self.configuration = Configuration(model, q0)
        self.velocity = np.zeros(model.nv)
        self._dq = np.zeros(model.nv)

    @property
    def tasks(self) -> list[Task]:
        return self.solver.tasks

    @property
    def timing(self) -> IKTiming:
        """Split of the last step [s]: kinematics, QP assembly, solve."""
        return self.solver.timing

    @property
    def q(self) -> np.ndarray:
        """Current IK output (the reference configuration); a live buffer, copy to keep it."""
        return self.configuration.q

    def reset(self, q: np.ndarray) -> None:
        """Restart from configuration q (e.g. the measured one at start-up)."""
        if q.shape != (self.model.nq,):
            raise IKInputError(
                f"WholeBodyIK.reset: q must have shape ({self.model.nq},), got {q.shape}"
            )
        self.configuration.update(q)
        self.velocity.fill(0.0)

    def step(self, q_measured: np.ndarray | None = None, time_s: float | None = None) -> np.ndarray:
        """Solve one tick and return q_next (the live `q` buffer; copy it to keep it).

        In REFERENCE mode `q_measured` must be None; in MEASURED mode it is required.
        `time_s` only labels an IKSolveError.
        """
        config = self.configuration
        t0 = time.perf_counter()
        if self.mode is IntegrationMode.REFERENCE:
            if q_measured is not None:
                raise IKInputError("WholeBodyIK.step: REFERENCE mode takes no measured q")
            config.update(config.q)
        else:
            if q_measured is None:
                raise IKInputError("WholeBodyIK.step: MEASURED mode needs the measured q")
            config.update(q_measured)
        t1 = time.perf_counter()
        v = self.solver.solve(config, time_s)
        self.velocity[:] = v
        np.multiply(v, self.dt, out=self._dq)
        t2 = time.perf_counter()
        config.q[:] = pin.integrate(self.model, config.q, self._dq)
        # Integration is kinematics too; the kinematics cache stays at the linearisation point.
        self.solver.timing.kinematics_s = (t1 - t0) + (time.perf_counter() - t2)
        return config.q
