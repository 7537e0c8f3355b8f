"""Swing-foot trajectories: quintic in the horizontal plane and yaw, a smooth bump in height.

Both start and end at rest (zero velocity and acceleration at lift-off and touchdown). The
horizontal part can start from any position, velocity and acceleration, so that a swing can be
re-planned from where the foot is (online step adjustment) without a jump in the reference.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray


def quintic_coefficients(
    p0: NDArray[np.float64],
    v0: NDArray[np.float64],
    a0: NDArray[np.float64],
    p1: NDArray[np.float64],
    duration_s: float,
) -> NDArray[np.float64]:
    """Coefficients c[0..5] (rows) of p(t) = sum c_i t^i reaching p1 at rest after duration_s."""
    T = duration_s
    c0, c1, c2 = p0, v0, 0.5 * a0
    d = p1 - (c0 + c1 * T + c2 * T**2)
    # Solve for c3, c4, c5 with p(T) = p1, p'(T) = 0, p''(T) = 0.
    e1 = -(c1 + 2 * c2 * T)
    e2 = -(2 * c2)
    m = np.array(
        [[T**3, T**4, T**5], [3 * T**2, 4 * T**3, 5 * T**4], [6 * T, 12 * T**2, 20 * T**3]]
    )
    rhs = np.vstack([d, e1, e2])
    c345 = np.linalg.solve(m, rhs)
    return np.vstack([c0, c1, c2, c345])


@dataclass(frozen=True)
class SwingTrajectory:
    """One swing: horizontal (x, y, yaw) quintic from `start_time_s`, vertical bump of `height_m`.

    Positions are in the world frame [m, rad]; the sole height is relative to `ground_z_m`.
    """

    start_time_s: float
    duration_s: float
    coefficients: NDArray[np.float64]  # (6, 3): rows are t^0..t^5, columns x, y, yaw
    height_m: float
    ground_z_m: float
    bump_start_s: float  # lift-off: the vertical bump runs from here (re-plans keep it)

    @staticmethod
    def plan(
        start_time_s: float,
        duration_s: float,
        start_xy_yaw: NDArray[np.float64],
        end_xy_yaw: NDArray[np.float64],
        height_m: float,
        ground_z_m: float = 0.0,
        start_velocity: NDArray[np.float64] | None = None,
        start_acceleration: NDArray[np.float64] | None = None,
        bump_start_s: float | None = None,
    ) -> SwingTrajectory:
        zero = np.zeros(3)
        coefficients = quintic_coefficients(
            np.asarray(start_xy_yaw, dtype=float),
            zero if start_velocity is None else np.asarray(start_velocity, dtype=float),
            zero if start_acceleration is None else np.asarray(start_acceleration, dtype=float),
            np.asarray(end_xy_yaw, dtype=float),
            duration_s,
        )
        return SwingTrajectory(
            start_time_s=start_time_s,
            duration_s=duration_s,
            coefficients=coefficients,
            height_m=height_m,
            ground_z_m=ground_z_m,
            bump_start_s=start_time_s if bump_start_s is None else bump_start_s,
        )

    @property
    def end_time_s(self) -> float:
        return self.start_time_s + self.duration_s

    @property
    def horizontal_duration_s(self) -> float:
        """How long the horizontal quintic runs from `start_time_s` (the whole swing here)."""
        return self.duration_s

    def horizontal(self, t_s: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(x, y, yaw) and its rate at time t_s (clamped to the horizontal motion)."""
        tau = min(max(t_s - self.start_time_s, 0.0), self.horizontal_duration_s)
        powers = np.array([1.0, tau, tau**2, tau**3, tau**4, tau**5])
        dpowers = np.array([0.0, 1.0, 2 * tau, 3 * tau**2, 4 * tau**3, 5 * tau**4])
        return powers @ self.coefficients, dpowers @ self.coefficients

    def horizontal_acceleration(self, t_s: float) -> NDArray[np.float64]:
        """(x, y, yaw) acceleration at time t_s (clamped to the horizontal motion)."""
        tau = min(max(t_s - self.start_time_s, 0.0), self.horizontal_duration_s)
        ddpowers = np.array([0.0, 0.0, 2.0, 6.0 * tau, 12.0 * tau**2, 20.0 * tau**3])
        return ddpowers @ self.coefficients

    def height(self, t_s: float) -> tuple[float, float]:
        """Sole height above ground [m] and its rate: h * 64 s^3 (1-s)^3, at rest at both ends."""
        span = self.end_time_s - self.bump_start_s
        if span <= 0.0:
            return self.ground_z_m, 0.0
        s = min(max((t_s - self.bump_start_s) / span, 0.0), 1.0)
        z = self.height_m * 64.0 * s**3 * (1.0 - s) ** 3
        dz = self.height_m * 64.0 * (3 * s**2 * (1 - s) ** 3 - 3 * s**3 * (1 - s) ** 2) / span
        return self.ground_z_m + z, dz

    def height_acceleration(self, t_s: float) -> float:
        """Second time derivative of the sole height [m/s²]: h 64 d²/dt² [s³ (1 − s)³]."""
        span = self.end_time_s - self.bump_start_s
        if span <= 0.0 or not (self.bump_start_s < t_s < self.end_time_s):
            return 0.0
        s = (t_s - self.bump_start_s) / span
        f2 = 6 * s * (1 - s) ** 3 - 18 * s**2 * (1 - s) ** 2 + 6 * s**3 * (1 - s)
        return self.height_m * 64.0 * f2 / span**2
