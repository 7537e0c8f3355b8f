"""Limits: inequality constraints on the IK velocity v, enforced inside the QP (never by clipping).

Two shapes, so the solver can hand each backend its natural form:

- BoxLimit: lower <= v[dofs] <= upper on some tangent indices (joint position and velocity limits).
  The solver intersects every box limit into one bound per tangent index.
- LinearLimit: lower <= G v <= upper with G of a fixed sparsity (e.g. a CoM or contact constraint).

Units: v is the Pinocchio tangent velocity, [rad/s] for revolute joints, [m/s] for prismatic ones.
"""

from __future__ import annotations

import abc
from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from walker_sim.ik.configuration import Configuration
from walker_sim.ik.exceptions import IKInputError

# Pinocchio marks "no limit" with the largest double; anything this large is unbounded.
_UNBOUNDED = 1e300


def _one_dof_joints(model: pin.Model) -> list[tuple[str, int, int]]:
    """(name, idx_q, idx_v) of every one-dof joint, in tangent order."""
    return [
        (model.names[j], model.joints[j].idx_q, model.joints[j].idx_v)
        for j in range(1, model.njoints)
        if model.joints[j].nv == 1 and model.joints[j].nq == 1
    ]


class BoxLimit(abc.ABC):
    """lower <= v[dofs] <= upper, with `dofs` fixed at construction."""

    name: str
    dofs: np.ndarray

    @abc.abstractmethod
    def compute_bounds(
        self, configuration: Configuration, dt: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) on v[dofs] at this configuration, for a tick of dt [s]."""


class LinearLimit(abc.ABC):
    """lower <= G v <= upper, G of shape (dim, nv) whose nonzeros stay inside `sparsity`."""

    name: str
    dim: int
    sparsity: np.ndarray  # bool (dim, nv): structural nonzeros of G, fixed for the limit's life

    @abc.abstractmethod
    def compute_qp_inequalities(
        self, configuration: Configuration, dt: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(G, lower, upper) at this configuration, for a tick of dt [s]."""


class ConfigurationLimit(BoxLimit):
    """Joint position limits, so that q + v dt stays within [q_min + margin, q_max - margin].

    For each one-dof joint with finite model limits:
        gain (q_min + margin - q) / dt <= v <= gain (q_max - margin - q) / dt.
    With 0 < gain <= 1 a configuration inside the shrunk range stays inside it after the step, and
    approaches a limit geometrically instead of hitting it. A configuration already outside (a
    measured one) is pushed back. Limits come from `model.lowerPositionLimit` and
    `model.upperPositionLimit` (the MJCF joint ranges).
    """

    def __init__(
        self,
        model: pin.Model,
        gain: float = 0.95,
        margin: float = 0.01,
        name: str = "configuration_limit",
    ) -> None:
        if not 0.0 < gain <= 1.0:
            raise IKInputError(f"ConfigurationLimit: gain must be in (0, 1], got {gain}")
        if margin < 0.0:
            raise IKInputError(f"ConfigurationLimit: margin must be >= 0 [rad or m], got {margin}")
        rows = []
        for joint_name, idx_q, idx_v in _one_dof_joints(model):
            lo = float(model.lowerPositionLimit[idx_q])
            hi = float(model.upperPositionLimit[idx_q])
            if abs(lo) >= _UNBOUNDED or abs(hi) >= _UNBOUNDED:
                continue
            if lo + margin > hi - margin:
                raise IKInputError(
                    f"ConfigurationLimit: joint {joint_name!r} range [{lo}, {hi}] is narrower "
                    f"than twice the margin {margin}"
                )
            rows.append((idx_q, idx_v, lo + margin, hi - margin))
        self.name = name
        self.gain = gain
        self.margin = margin
        self.idx_q = np.array([r[0] for r in rows], dtype=np.int64)
        self.dofs = np.array([r[1] for r in rows], dtype=np.int64)
        self.q_min = np.array([r[2] for r in rows])
        self.q_max = np.array([r[3] for r in rows])
        self._q = np.zeros(len(rows))
        contiguous = self.idx_q.size > 0 and np.array_equal(
            self.idx_q, np.arange(self.idx_q[0], self.idx_q[0] + self.idx_q.size)
        )
        self._q_slice = (
            slice(int(self.idx_q[0]), int(self.idx_q[0]) + self.idx_q.size) if contiguous else None
        )
        self._lower = np.zeros(len(rows))
        self._upper = np.zeros(len(rows))

    def compute_bounds(
        self, configuration: Configuration, dt: float
    ) -> tuple[np.ndarray, np.ndarray]:
        if self._q_slice is not None:
            q = configuration.q[self._q_slice]
        else:
            q = self._q
            np.take(configuration.q, self.idx_q, out=q, mode="clip")
        scale = self.gain / dt
        np.subtract(self.q_min, q, out=self._lower)
        self._lower *= scale
        np.subtract(self.q_max, q, out=self._upper)
        self._upper *= scale
        return self._lower, self._upper


class VelocityLimit(BoxLimit):
    """Joint velocity limits |v_i| <= v_max_i [rad/s] on one-dof joints.

    `max_velocity` overrides the model's `velocityLimit`: a scalar for every one-dof joint, or a
    sequence in tangent order of the one-dof joints. Joints without a finite positive limit are
    left unbounded.
    """

    def __init__(
        self,
        model: pin.Model,
        max_velocity: float | Sequence[float] | np.ndarray | None = None,
        name: str = "velocity_limit",
    ) -> None:
        joints = _one_dof_joints(model)
        self.name = name
        self._joints = joints
        if max_velocity is None:
            limits = np.array([model.velocityLimit[idx_v] for _, _, idx_v in joints])
        else:
            limits = self._checked(max_velocity)
        keep = np.isfinite(limits) & (limits > 0.0) & (limits < _UNBOUNDED)
        self.dofs = np.array([j[2] for j, k in zip(joints, keep, strict=True) if k], dtype=np.int64)
        self.max_velocity = limits[keep]
        self._lower = -self.max_velocity
        self._upper = self.max_velocity.copy()

    def _checked(self, max_velocity: float | Sequence[float] | np.ndarray) -> np.ndarray:
        n = len(self._joints)
        arr = np.asarray(max_velocity, dtype=float)
        limits = np.full(n, float(arr)) if arr.ndim == 0 else arr.copy()
        if limits.shape != (n,):
            raise IKInputError(
                f"VelocityLimit: max_velocity must be a scalar or {n} values "
                f"(one per one-dof joint), got shape {limits.shape}"
            )
        if not np.all(limits > 0.0):
            raise IKInputError(
                f"VelocityLimit: max_velocity must be > 0 [rad/s], got {limits.tolist()}"
            )
        return limits

    def set_max_velocity(self, max_velocity: float | Sequence[float] | np.ndarray) -> None:
        """New limits on the same joints (a scalar, or one value per bounded joint) [rad/s]."""
        arr = np.asarray(max_velocity, dtype=float)
        limits = np.full(self.dofs.size, float(arr)) if arr.ndim == 0 else arr
        if limits.shape != self.dofs.shape or not np.all(limits > 0.0):
            raise IKInputError(
                f"VelocityLimit.set_max_velocity: need {self.dofs.size} values > 0 [rad/s], "
                f"got {np.asarray(max_velocity).tolist()}"
            )
        self.max_velocity[:] = limits
        np.negative(limits, out=self._lower)
        self._upper[:] = limits

    def compute_bounds(
        self, configuration: Configuration, dt: float
    ) -> tuple[np.ndarray, np.ndarray]:
        return self._lower, self._upper
