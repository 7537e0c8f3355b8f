"""Table I of Tian & Zhao recomputed from eq. (12), beside the paper's printed numbers.

Eq. (12): ξ_e,s = p + e^{ω k T_step} (ξ_0 − p). Each increase of k multiplies (ξ_e,s − p) by the
same factor e^{ω T_step}; the paper's entries do not (PAPER_NOTES), so they are shown, not used.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from walker_sim.core.lipm import STANDARD_GRAVITY_M_S2, lipm_omega_per_s

#: The paper's Table I: k -> (ξ_e,s [m], ξ_e,s / ξ). Printed values, for comparison only.
PAPER_TABLE1: dict[int, tuple[float, float]] = {
    2: (9.8, 38.0),
    3: (353.8, 1377.0),
    4: (1313.4, 5112.0),
}


@dataclass(frozen=True)
class Table1Params:
    """One parameter set for eq. (12). ``zmp_m`` = p and ``xi0_m`` = ξ_0 of the paper's text."""

    name: str
    com_height_m: float
    step_period_s: float
    zmp_m: float = 0.25
    xi0_m: float = 0.2569
    gravity_m_s2: float = STANDARD_GRAVITY_M_S2


#: The robot of Sec. IV.B (CoM about 0.6 m, T_step 1.2 s) and the LIPM of Sec. IV.A (0.8 m, 0.8 s).
ROBOT_TABLE1 = Table1Params("robot", com_height_m=0.6, step_period_s=1.2)
LIPM_TABLE1 = Table1Params("lipm", com_height_m=0.8, step_period_s=0.8)


@dataclass(frozen=True)
class Table1Row:
    params: str
    k: int
    xi_es_m: float
    ratio: float
    growth_per_k: float
    paper_xi_es_m: float | None
    paper_ratio: float | None


def enhanced_cp_m(zmp_m: float, xi0_m: float, omega_per_s: float, horizon_s: float) -> float:
    """Eq. (12)/(16): ξ_e,s = p + e^{ω kT} (ξ_0 − p) with horizon_s = k T_step."""
    return zmp_m + math.exp(omega_per_s * horizon_s) * (xi0_m - zmp_m)


def table1(params: Table1Params, ks: tuple[int, ...] = (2, 3, 4)) -> list[Table1Row]:
    """Rows of Table I for ``params`` (``growth_per_k`` = e^{ω T_step})."""
    omega = lipm_omega_per_s(params.com_height_m, params.gravity_m_s2)
    rows = []
    for k in ks:
        xi_es = enhanced_cp_m(params.zmp_m, params.xi0_m, omega, k * params.step_period_s)
        paper = PAPER_TABLE1.get(k)
        rows.append(
            Table1Row(
                params=params.name,
                k=k,
                xi_es_m=xi_es,
                ratio=xi_es / params.xi0_m,
                growth_per_k=math.exp(omega * params.step_period_s),
                paper_xi_es_m=None if paper is None else paper[0],
                paper_ratio=None if paper is None else paper[1],
            )
        )
    return rows
