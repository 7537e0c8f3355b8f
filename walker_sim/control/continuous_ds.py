"""Capture-point reference with a continuous double support (the ZMP moves during double support).

The paper's plan keeps the reference ZMP piecewise constant: at touchdown it jumps to the new foot.
A real robot moves its ZMP there only as fast as it can shift its weight (50-100 ms on the Walker),
and with T_step = 1.2 s the plan puts the CP within millimetres of the new foot at touchdown, so
that lag opens a CP error of several centimetres at every step. Here the reference ZMP moves
linearly from the old stance foot to the new one over the double support (Englsberger et al.
2015, "CDS"), then stays on the stance foot. The same closed forms hold piece by piece: for a ZMP
p(τ) = p_0 + ṗ τ, ξ(τ) = p(τ) + ṗ/ω + e^{ωτ}(ξ_0 − p_0 − ṗ/ω) and
x(τ) = p(τ) + c_1 e^{ωτ} + c_2 e^{−ωτ}, c_1 = (ξ_0 − p_0 − ṗ/ω)/2, c_2 = x_0 − p_0 − c_1.
The end-of-step CPs follow by backward recursion from the final rest point, as in the plan.

With a planned ξ_0 and exact laws, eqs. (8), (14) and (17) are p = p_ref + E/(E − 1) (ξ − ξ_ref),
E = e^{ω dT} (identical algebra for a constant reference ZMP); that feedback form is what the
controller applies on this reference.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from walker_sim.core.footsteps import FootstepPlan


@dataclass(frozen=True)
class ZmpPiece:
    """A piece of reference ZMP p(τ) = start + rate τ for τ in [0, duration), in the world."""

    start_time_s: float
    duration_s: float
    zmp_start_xy_m: tuple[float, float]
    zmp_rate_xy_m_s: tuple[float, float]
    cp_start_xy_m: tuple[float, float]
    com_start_xy_m: tuple[float, float]


class ContinuousDsReference:
    """Piecewise-linear reference ZMP, planned CP and planned CoM for a footstep plan."""

    def __init__(self, plan: FootstepPlan, ramp_s: float) -> None:
        self.plan = plan
        self.omega = plan.omega_per_s
        w = self.omega
        segments = plan.segments
        targets = [np.asarray(s.zmp_ref_xy_m, dtype=float) for s in segments]
        # Pieces per segment: segment 0 (initial stand) is constant; each later segment ramps from
        # the previous segment's ZMP over `ramp_s` (its double support), then holds.
        # (A step with its own double support, the end-of-walk extra steps, ramps over it.)
        ramps = [0.0] + [
            min(s.double_support_s if s.kind == "step" else ramp_s, s.duration_s)
            for s in segments[1:]
        ]
        rest_start = np.asarray(segments[0].cp_start_xy_m, dtype=float)
        rest_end = np.asarray(plan.final_rest_xy_m, dtype=float)
        initial = targets[0].copy()
        # The initial stand's constant ZMP must carry the CP from rest onto the walking reference;
        # it depends on the first ramp, which starts from it: a contraction, solved by iteration.
        for _ in range(8):
            targets[0] = initial
            cp_starts = self._backward(targets, ramps, segments, rest_end)
            growth = math.exp(w * segments[0].duration_s)
            initial = (cp_starts[1] - growth * rest_start) / (1.0 - growth)
        targets[0] = initial
        cp_starts = self._backward(targets, ramps, segments, rest_end)
        pieces: list[ZmpPiece] = []
        com = np.asarray(plan.start_com_xy_m, dtype=float).copy()
        for i, segment in enumerate(segments):
            previous = targets[i - 1] if i > 0 else targets[0]
            xi = cp_starts[i]
            t = segment.start_time_s
            parts = []
            if ramps[i] > 0.0:
                parts.append((ramps[i], previous, (targets[i] - previous) / ramps[i]))
            if segment.duration_s - ramps[i] > 0.0:
                parts.append((segment.duration_s - ramps[i], targets[i], np.zeros(2)))
            for duration, p0, rate in parts:
                pieces.append(ZmpPiece(t, duration, _xy(p0), _xy(rate), _xy(xi), _xy(com)))
                xi, com = _advance(w, p0, rate, xi, com, duration)
                t += duration
        self.pieces = tuple(pieces)
        self._starts = [p.start_time_s for p in pieces]

    def _backward(
        self,
        targets: list[NDArray[np.float64]],
        ramps: list[float],
        segments: tuple,  # type: ignore[type-arg]
        rest_end: NDArray[np.float64],
    ) -> list[NDArray[np.float64]]:
        """CP at the start of each segment, from the final rest point backwards."""
        w = self.omega
        n = len(segments)
        starts: list[NDArray[np.float64]] = [np.zeros(2)] * n
        xi_end = rest_end
        for i in range(n - 1, -1, -1):
            segment = segments[i]
            hold = segment.duration_s - ramps[i]
            # Constant part at the segment's target, backwards over `hold`.
            xi = targets[i] + math.exp(-w * hold) * (xi_end - targets[i])
            if ramps[i] > 0.0:
                p0 = targets[i - 1]
                rate = (targets[i] - p0) / ramps[i]
                p1 = targets[i]
                # ξ(τ) = p + ṗ/ω + e^{ωτ}(ξ0 − p0 − ṗ/ω) ⇒ ξ0 from ξ(ramp).
                xi = p0 + rate / w + math.exp(-w * ramps[i]) * (xi - p1 - rate / w)
            starts[i] = xi
            xi_end = xi
        return starts

    def piece_at(self, time_s: float) -> ZmpPiece:
        index = max(bisect.bisect_right(self._starts, time_s) - 1, 0)
        return self.pieces[index]

    def sample(
        self,
        time_s: float,
        zmp_xy_m: NDArray[np.float64],
        cp_xy_m: NDArray[np.float64],
        com_xy_m: NDArray[np.float64],
        com_vel_xy_m_s: NDArray[np.float64],
    ) -> None:
        """Reference ZMP, CP, CoM and CoM velocity at `time_s`, written into the given arrays."""
        piece = self.piece_at(time_s)
        w = self.omega
        tau = min(max(time_s - piece.start_time_s, 0.0), piece.duration_s)
        up, down = math.exp(w * tau), math.exp(-w * tau)
        for axis in range(2):
            p0 = piece.zmp_start_xy_m[axis]
            rate = piece.zmp_rate_xy_m_s[axis]
            p = p0 + rate * tau
            c1 = 0.5 * (piece.cp_start_xy_m[axis] - p0 - rate / w)
            c2 = piece.com_start_xy_m[axis] - p0 - c1
            zmp_xy_m[axis] = p
            cp_xy_m[axis] = p + rate / w + 2.0 * c1 * up
            com_xy_m[axis] = p + c1 * up + c2 * down
            com_vel_xy_m_s[axis] = rate + w * (c1 * up - c2 * down)


def _xy(v: NDArray[np.float64]) -> tuple[float, float]:
    return float(v[0]), float(v[1])


def _advance(
    w: float,
    p0: NDArray[np.float64],
    rate: NDArray[np.float64],
    xi0: NDArray[np.float64],
    x0: NDArray[np.float64],
    tau: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    up, down = math.exp(w * tau), math.exp(-w * tau)
    c1 = 0.5 * (xi0 - p0 - rate / w)
    c2 = x0 - p0 - c1
    p = p0 + rate * tau
    return p + rate / w + 2.0 * c1 * up, p + c1 * up + c2 * down
