"""Linear inverted pendulum model (LIPM), eqs. (1)-(7) of Tian & Zhao.

Notation (shared by the whole ``walker_sim.core`` package):

==========  ==========================================================  ======
symbol      meaning                                                     unit
==========  ==========================================================  ======
``z0``      constant CoM height above the ground                        m
``omega``   ω = sqrt(g / z0), natural frequency of the pendulum           1/s
``x``       horizontal CoM position (x or y axis, world frame)           m
``xi``      ξ = x + ẋ/ω, capture point (eq. 4)                           m
``p``       zero moment point (ZMP)                                      m
``F``       horizontal external force on the CoM                         N
==========  ==========================================================  ======

The dynamics with an external force ``F`` on the CoM of mass ``m`` are
ẍ = ω² (x − p) + F/m = ω² (x − p_eff) with the *effective ZMP* p_eff = p − F/(m ω²), so every closed
form below holds with ``p`` replaced by ``p_eff`` while the force is constant.

All functions accept floats or numpy arrays (broadcast elementwise).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TypeVar

import numpy as np
from numpy.typing import NDArray

from walker_sim.errors import InputError

ArrayOrFloat = TypeVar("ArrayOrFloat", float, NDArray[np.float64])

#: CoM height of the paper's LIPM simulation (Sec. IV.A) [m].
PAPER_LIPM_COM_HEIGHT_M = 0.8
#: Gravity used throughout [m/s²].
STANDARD_GRAVITY_M_S2 = 9.81


def lipm_omega_per_s(
    com_height_m: float = PAPER_LIPM_COM_HEIGHT_M, gravity_m_s2: float = STANDARD_GRAVITY_M_S2
) -> float:
    """ω = sqrt(g / z0) of eq. (1) [1/s]."""
    if not (com_height_m > 0.0 and math.isfinite(com_height_m)):
        raise InputError(f"com_height_m must be a positive finite number, got {com_height_m!r}")
    if not (gravity_m_s2 > 0.0 and math.isfinite(gravity_m_s2)):
        raise InputError(f"gravity_m_s2 must be a positive finite number, got {gravity_m_s2!r}")
    return math.sqrt(gravity_m_s2 / com_height_m)


def effective_zmp_m(
    zmp_m: ArrayOrFloat, force_n: ArrayOrFloat, mass_kg: float, omega_per_s: float
) -> ArrayOrFloat:
    """p_eff = p − F / (m ω²): the ZMP that gives the same CoM acceleration without the force."""
    return zmp_m - force_n / (mass_kg * omega_per_s**2)


def com_state_after(
    com_m: ArrayOrFloat,
    com_vel_m_s: ArrayOrFloat,
    zmp_m: ArrayOrFloat,
    omega_per_s: float,
    duration_s: float,
) -> tuple[ArrayOrFloat, ArrayOrFloat]:
    """CoM position and velocity after ``duration_s`` with a constant ZMP, eqs. (2) and (3).

    Eq. (2) corrected (PAPER_NOTES): x(t) = (x_i − p) cosh(ωt) + ẋ_i sinh(ωt)/ω + p;
    eq. (3): ẋ(t) = ω (x_i − p) sinh(ωt) + ẋ_i cosh(ωt).
    """
    wt = omega_per_s * duration_s
    ch, sh = math.cosh(wt), math.sinh(wt)
    com_new = (com_m - zmp_m) * ch + com_vel_m_s * sh / omega_per_s + zmp_m
    vel_new = omega_per_s * (com_m - zmp_m) * sh + com_vel_m_s * ch
    return com_new, vel_new


def capture_point_m(
    com_m: ArrayOrFloat, com_vel_m_s: ArrayOrFloat, omega_per_s: float
) -> ArrayOrFloat:
    """ξ = x + ẋ/ω, eq. (4)."""
    return com_m + com_vel_m_s / omega_per_s


def com_velocity_from_cp_m_s(
    com_m: ArrayOrFloat, cp_m: ArrayOrFloat, omega_per_s: float
) -> ArrayOrFloat:
    """ẋ = −ω (x − ξ), eq. (5)."""
    return -omega_per_s * (com_m - cp_m)


def cp_velocity_m_s(cp_m: ArrayOrFloat, zmp_m: ArrayOrFloat, omega_per_s: float) -> ArrayOrFloat:
    """ξ̇ = ω (ξ − p), eq. (6)."""
    return omega_per_s * (cp_m - zmp_m)


def cp_after(
    cp_m: ArrayOrFloat, zmp_m: ArrayOrFloat, omega_per_s: float, duration_s: float
) -> ArrayOrFloat:
    """ξ(t) = p + e^{ωt} (ξ_0 − p), eq. (7) (and the enhanced CP of eq. (10) for t > T_step)."""
    return zmp_m + np.exp(omega_per_s * duration_s) * (cp_m - zmp_m)


@dataclass(frozen=True)
class LipmTick:
    """Coefficients of the exact one-tick map of the LIPM in (x, ξ) coordinates, constant ZMP.

    Over a tick of ``h`` seconds with constant (effective) ZMP ``p``, eqs. (5)-(7) integrate to
    ξ' = p + e^{ωh} (ξ − p) and x' = p + e^{−ωh} (x − p) + sinh(ωh) (ξ − p); written as
    ξ' = cp_gain ξ + cp_zmp_gain p and x' = com_gain x + com_cp_gain ξ + com_zmp_gain p.
    """

    omega_per_s: float
    period_s: float
    cp_gain: float
    cp_zmp_gain: float
    com_gain: float
    com_cp_gain: float
    com_zmp_gain: float

    @classmethod
    def build(cls, omega_per_s: float, period_s: float) -> LipmTick:
        if not (period_s > 0.0 and math.isfinite(period_s)):
            raise InputError(
                f"control period must be a positive finite number of seconds, got {period_s!r}"
            )
        wh = omega_per_s * period_s
        up, down, sh = math.exp(wh), math.exp(-wh), math.sinh(wh)
        return cls(
            omega_per_s=omega_per_s,
            period_s=period_s,
            cp_gain=up,
            cp_zmp_gain=1.0 - up,
            com_gain=down,
            com_cp_gain=sh,
            com_zmp_gain=1.0 - down - sh,
        )

    def step(
        self, com_m: ArrayOrFloat, cp_m: ArrayOrFloat, zmp_m: ArrayOrFloat
    ) -> tuple[ArrayOrFloat, ArrayOrFloat]:
        """(x, ξ) one tick later with the (effective) ZMP held at ``zmp_m`` over the tick."""
        com_new = self.com_gain * com_m + self.com_cp_gain * cp_m + self.com_zmp_gain * zmp_m
        cp_new = self.cp_gain * cp_m + self.cp_zmp_gain * zmp_m
        return com_new, cp_new
