"""Centre-of-mass position task."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from walker_sim.ik.configuration import Configuration
from walker_sim.ik.exceptions import TargetNotSetError
from walker_sim.ik.task import Task


class ComTask(Task):
    """Regulate the whole-robot centre of mass, world frame.

    e = com_position_in_world - target_com_in_world [m], J = jacobianCenterOfMass (3, nv).
    """

    def __init__(
        self,
        cost: float | Sequence[float] = 1.0,
        gain: float = 1.0,
        name: str = "com",
    ) -> None:
        super().__init__(name, 3, np.asarray(cost, dtype=float), gain)
        self.target_com_in_world = np.zeros(3)
        self._has_target = False
        self._error = np.zeros(3)

    def set_target(
        self, com_in_world: np.ndarray, velocity_in_world: np.ndarray | None = None
    ) -> None:
        """Set the CoM target [m, world] and optionally its velocity [m/s, world] (copied)."""
        self.target_com_in_world[:] = com_in_world
        self._set_target_velocity(velocity_in_world)
        self._has_target = True

    def set_target_from_configuration(self, configuration: Configuration) -> None:
        """Target the current CoM, at rest."""
        self.set_target(configuration.com_position_in_world)

    def compute_error(self, configuration: Configuration) -> np.ndarray:
        if not self._has_target:
            raise TargetNotSetError(f"ComTask {self.name!r}: set_target() was never called")
        np.subtract(configuration.com_position_in_world, self.target_com_in_world, out=self._error)
        return self._error

    def compute_jacobian(self, configuration: Configuration) -> np.ndarray:
        return configuration.com_jacobian
