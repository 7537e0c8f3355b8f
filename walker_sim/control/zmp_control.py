"""Position-based ZMP control, eq. (9) of Tian & Zhao: the inner loop of Fig. 8.

ẍ_d = k_f F_z / z_c (p − p_d): the error between the measured ZMP p and the desired ZMP p_d
accelerates a shift of the CoM reference; the shift and its rate are integrated. With
k_f = `gain` / m the law reads ẍ_d = gain · (F_z / (m z_c)) · (p − p_d), so `gain` = 1 gives
ẍ_d ≈ ω² (p − p_d) when the robot carries its weight. The sign: a measured ZMP behind the desired
one needs the CoM to accelerate backwards, which a position-controlled robot turns into more ankle
torque and so a ZMP further forward.

On its own this loop is unstable (the LIPM's ZMP-to-CoM map has an unstable pole); closed with the
CP law of the outer loop it is stable, since p_d then moves with the CP error (WALKING_NOTES).

Not in the paper: a damping term, ẍ_d = … − D ẋ_d. Without it the double integrator rang at every
support exchange (the reference ZMP jumps to the new foot, the measured one follows 50-100 ms
later) and the Walker fell in step 3 or 4 under every law; with D = 8 /s eCPS and eCPT walk.
An axis whose law is open loop has no ZMP control either (pure playback of the plan).

Also not in the paper: a saturation anti-windup (:func:`saturation_target_xy_m`,
``controller.zmp_saturation_anti_windup``; by default on with step adjustment, on each axis
whose law is not CPT, and off with fixed footholds, so the paper's experiments keep eq. (9) as
it is). The desired ZMP is the law's ZMP projected inside each sole's edges less the ZMP margin.
When the law asks for more than the projection gives, a robot rolling on its toe has its
measured ZMP at the sole's edge, beyond the projected one, and eq. (9) reads that as an error:
it shifts the CoM reference towards the fall, to bring the ZMP back inside the margin, and winds
up to its clamp. While the measured CP is outside the controller's polygon, where only a ZMP at
the edge slows the fall, the option counts a measured ZMP between the projected ZMP and the
law's own as on target (the conditional integration of control anti-windup). Traced on the
0.7-swing forward CPS push with stepping: the shift sat at its +0.1 m clamp for the last three
steps, the CoM reference 10 cm ahead of the plan, and the robot fell in the final stand; with
the option it walks. (Applied whenever the ZMP saturates, CP inside or not, it cost CPT walks,
whose gain of about 5 saturates the ZMP on small errors; on CPT walks with stepping it costs
walks even in this form: docs/step_adjustment.md.)

Also not in the paper, and off by default: a stiffness on the shift, ẍ_d = … − K x_d
(``stiffness_per_s2``). Without it the shift is a pure integral of the ZMP error and keeps
whatever a push wound into it: while a foot rolls on a sole edge, or a landed foot carries
nothing, the measured ZMP cannot follow the desired one, the shift runs to its clamp, and it is
still there after the foot is flat again, holding the CoM reference centimetres to one side
(traced on a held-out eCPT walk: −7 cm laterally from a double support with the landed foot
unloaded, −10 cm in the step after the next, then the fall). With K the shift forgets at about K/D
per second and a steady ZMP error e holds it at k e / K. The same remedy as the leaky integrator
of the CoM offset in mc_rtc's ZMP compensation control (mc_tasks lipm_stabilizer ZMPCC, after
Nagasaka 1999), there with a 0.1 /s leak and a 5 cm clamp.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def saturation_target_xy_m(
    zmp_measured_xy_m: NDArray[np.float64],
    zmp_applied_xy_m: NDArray[np.float64],
    zmp_wanted_xy_m: NDArray[np.float64],
    out: NDArray[np.float64],
    axes: tuple[bool, bool] = (True, True),
) -> NDArray[np.float64]:
    """The desired ZMP of eq. (9) with the saturation anti-windup, written into `out` [m].

    Per axis, the measured ZMP clamped to the interval between the applied ZMP (the law's,
    projected into the controller's polygon) and the law's own `zmp_wanted_xy_m`: a measured ZMP
    between the two is where the law wanted it, or nearer, and leaves no error to integrate; one
    beyond the law's is driven back to the law's, one on the inner side of the projection back
    to the projection, as without the option. Without a projection (applied = wanted) it is the
    applied ZMP itself. On an axis whose entry of `axes` is False, the applied ZMP (no
    anti-windup there).
    """
    np.minimum(zmp_applied_xy_m, zmp_wanted_xy_m, out=out)
    np.maximum(out, zmp_measured_xy_m, out=out)
    np.minimum(out, np.maximum(zmp_applied_xy_m, zmp_wanted_xy_m), out=out)
    for axis in (0, 1):
        if not axes[axis]:
            out[axis] = zmp_applied_xy_m[axis]
    return out


class ZmpController:
    """Integrates the CoM-reference shift of eq. (9), per horizontal axis."""

    def __init__(
        self,
        gain: float,
        mass_kg: float,
        com_height_m: float,
        period_s: float,
        max_shift_m: float = 0.1,
        damping_per_s: float = 0.0,
        stiffness_per_s2: float = 0.0,
        active_axes: tuple[bool, bool] = (True, True),
    ) -> None:
        self.gain = gain
        self._k = gain / (mass_kg * com_height_m)
        self._dt = period_s
        self._max_shift_m = max_shift_m
        self.shift_xy_m = np.zeros(2)
        self.shift_vel_xy_m_s = np.zeros(2)
        self.shift_acc_xy_m_s2 = np.zeros(2)
        self._damping = damping_per_s
        self._stiffness = stiffness_per_s2
        self._axis_mask = np.array(active_axes, dtype=float)

    def reset(self) -> None:
        self.shift_xy_m[:] = 0.0
        self.shift_vel_xy_m_s[:] = 0.0
        self.shift_acc_xy_m_s2[:] = 0.0

    def update(
        self,
        zmp_measured_xy_m: NDArray[np.float64],
        zmp_desired_xy_m: NDArray[np.float64],
        force_z_n: float,
    ) -> NDArray[np.float64]:
        """One control period; returns the CoM-reference shift [m] (world x, y)."""
        k = self._k * force_z_n
        acc = self.shift_acc_xy_m_s2
        np.subtract(zmp_measured_xy_m, zmp_desired_xy_m, out=acc)
        acc *= k
        acc -= self._damping * self.shift_vel_xy_m_s
        if self._stiffness:
            acc -= self._stiffness * self.shift_xy_m
        acc *= self._axis_mask
        # Semi-implicit Euler: velocity first, then position with the new velocity.
        self.shift_vel_xy_m_s += acc * self._dt
        self.shift_xy_m += self.shift_vel_xy_m_s * self._dt
        np.clip(self.shift_xy_m, -self._max_shift_m, self._max_shift_m, out=self.shift_xy_m)
        return self.shift_xy_m
