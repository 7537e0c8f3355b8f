"""CP reference by backward recursion from the final rest point (Englsberger et al. 2011).

With a piecewise-constant reference ZMP p_i held for a segment of duration T_i, eq. (7) of Tian &
Zhao links the CP at the start and end of the segment: ξ_end,i = p_i + e^{ω T_i} (ξ_start,i − p_i).
Fixing the CP at the end of the last step to the final rest point and running eq. (7) backwards,
ξ_start,i = p_i + e^{−ω T_i} (ξ_end,i − p_i), ξ_end,i−1 = ξ_start,i, gives the only CP trajectory
that neither diverges nor needs a ZMP jump. The initial stand starts from rest (ξ = CoM) and uses
the one constant ZMP that carries the CP onto the walking reference in its duration T_0:
p_0 = (ξ_start,1 − e^{ω T_0} ξ_rest,0) / (1 − e^{ω T_0}) (eq. (8) with dT = T_0).

Everything here is a pure function of the footholds' ZMP references and durations, so replanning
from modified footholds is one call.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from walker_sim.errors import InputError

XY = tuple[float, float]


@dataclass(frozen=True)
class CpReference:
    """Planned CP at the start and end of each walking step, and the initial-stand ZMP.

    ``step_cp_start_xy_m[i]`` / ``step_cp_end_xy_m[i]`` belong to step i + 1 (steps are 1-based in
    the plan). ``initial_zmp_xy_m`` is the constant ZMP of the initial stand.
    """

    step_cp_start_xy_m: tuple[XY, ...]
    step_cp_end_xy_m: tuple[XY, ...]
    initial_zmp_xy_m: XY


def backward_cp_recursion(
    step_zmp_xy_m: Sequence[XY],
    step_duration_s: Sequence[float],
    final_rest_xy_m: XY,
    start_rest_xy_m: XY,
    initial_stand_s: float,
    omega_per_s: float,
) -> CpReference:
    """CP reference for steps with constant ZMP ``step_zmp_xy_m[i]`` over ``step_duration_s[i]``.

    The CP ends the last step at ``final_rest_xy_m``; the initial stand of ``initial_stand_s``
    carries the CP from rest at ``start_rest_xy_m`` onto the start of step 1.
    """
    if len(step_zmp_xy_m) != len(step_duration_s) or not step_zmp_xy_m:
        raise InputError(
            f"need one duration per step and at least one step, got {len(step_zmp_xy_m)} ZMP "
            f"references and {len(step_duration_s)} durations"
        )
    if not initial_stand_s > 0.0:
        raise InputError(
            "initial stand must last > 0 s to move the CP off the rest point, "
            f"got {initial_stand_s!r}"
        )
    n = len(step_zmp_xy_m)
    starts: list[XY] = [(0.0, 0.0)] * n
    ends: list[XY] = [(0.0, 0.0)] * n
    end = final_rest_xy_m
    for i in range(n - 1, -1, -1):
        px, py = step_zmp_xy_m[i]
        decay = math.exp(-omega_per_s * step_duration_s[i])
        ends[i] = end
        starts[i] = (px + decay * (end[0] - px), py + decay * (end[1] - py))
        end = starts[i]
    grow = math.exp(omega_per_s * initial_stand_s)
    p0 = tuple(
        (s - grow * r) / (1.0 - grow) for s, r in zip(starts[0], start_rest_xy_m, strict=True)
    )
    return CpReference(tuple(starts), tuple(ends), (p0[0], p0[1]))
