"""Benchmark of one IK tick on the Walker: kinematics, QP assembly and solve, per backend.

The scripted motion is the demo's standing one at 1 ms (CoM sway and squat, feet held), so the QP
sequence is what the walking controller sees, warm starts included. Timings are wall-clock
(time.perf_counter) on whatever else the machine is doing: compare backends within one run.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass

import numpy as np
import qpsolvers

from walker_sim.ik.configuration import Configuration
from walker_sim.ik.solver import PERSISTENT_OSQP, IKSolver
from walker_sim.ik.walker_ik import WalkerIKParams, make_walker_ik
from walker_sim.robot import names
from walker_sim.robot.walker import WalkerModel, load_walker, q_pin_from_mj


@dataclass(frozen=True)
class PhaseStats:
    """Median and 95th percentile of one phase [us]."""

    median_us: float
    p95_us: float


@dataclass(frozen=True)
class BackendBench:
    """Per-tick timings of one backend, and its largest deviation from the reference solution."""

    solver: str
    ticks: int
    kinematics: PhaseStats
    assembly: PhaseStats
    solve: PhaseStats
    total: PhaseStats
    max_velocity_deviation_rad_s: float  # max |v - v_ref| over the run, v_ref from `reference`
    reference: str
    fallback_ticks: int  # ticks the backend failed and daqp re-solved (then not a pure timing)


def default_backends() -> list[str]:
    """The persistent OSQP, then every installed qpsolvers backend (OSQP via qpsolvers too)."""
    others = [s for s in ("daqp", "quadprog", "proxqp", "osqp") if s in qpsolvers.available_solvers]
    return [PERSISTENT_OSQP] + [("osqp-qpsolvers" if s == "osqp" else s) for s in others]


def _stats(samples_s: np.ndarray) -> PhaseStats:
    return PhaseStats(
        median_us=float(np.median(samples_s) * 1e6),
        p95_us=float(np.percentile(samples_s, 95) * 1e6),
    )


def _com_offset_m(t_s: float) -> np.ndarray:
    """Scripted CoM offset from its start [m]: a 3 cm lateral sway and a 3 cm squat."""
    return np.array([0.0, 0.03 * np.sin(np.pi * t_s), -0.015 * (1.0 - np.cos(np.pi * t_s))])


def bench_backend(
    walker: WalkerModel,
    solver: str,
    ticks: int = 2000,
    reference: str | None = "daqp",
) -> BackendBench:
    """Run `ticks` IK ticks with `solver` and time each phase; compare with `reference` per tick.

    The reference backend solves the same QP at the same linearisation point each tick (outside the
    timed region) to measure how far the benchmarked solution is from an exact active-set one.
    """
    q0 = q_pin_from_mj(walker.keyframe_qpos(names.KEYFRAME_WALK_READY))
    params = WalkerIKParams()
    ik, tasks = make_walker_ik(walker, q0, params, solver=solver)
    ref = ref_config = None
    if reference is not None and reference != solver:
        # Same task objects, hence the same targets every tick.
        ref = IKSolver(
            walker.pin_model,
            ik.solver.tasks,
            [*ik.solver.box_limits, *ik.solver.linear_limits],
            ik.dt,
            ik.solver.damping,
            solver=reference,
        )
        ref_config = Configuration(walker.pin_model, q0)
    com0 = ik.configuration.com_position_in_world.copy()
    kin = np.zeros(ticks)
    asm = np.zeros(ticks)
    sol = np.zeros(ticks)
    tot = np.zeros(ticks)
    deviation = 0.0
    q_lin = np.zeros_like(q0)
    dt = params.dt_s
    for k in range(ticks):
        t = k * dt
        tasks.com.set_target(com0 + _com_offset_m(t))
        if ref is not None:
            q_lin[:] = ik.q
        t0 = time.perf_counter()
        ik.step()
        tot[k] = time.perf_counter() - t0
        kin[k] = ik.timing.kinematics_s
        asm[k] = ik.timing.assembly_s
        sol[k] = ik.timing.solve_s
        if ref is not None and ref_config is not None:
            ref_config.update(q_lin)
            v_ref = ref.solve(ref_config)
            deviation = max(deviation, float(np.max(np.abs(v_ref - ik.velocity))))
    return BackendBench(
        solver=solver,
        ticks=ticks,
        kinematics=_stats(kin),
        assembly=_stats(asm),
        solve=_stats(sol),
        total=_stats(tot),
        max_velocity_deviation_rad_s=deviation,
        reference=reference if ref is not None and reference is not None else "",
        fallback_ticks=ik.solver.fallback_count,
    )


def run_bench(
    solvers: list[str] | None = None, ticks: int = 2000, reference: str = "daqp"
) -> list[BackendBench]:
    """Benchmark every backend in `solvers` (default: default_backends()) on the Walker."""
    walker = load_walker()
    return [
        bench_backend(walker, s, ticks, reference if reference != s else None)
        for s in (solvers if solvers is not None else default_backends())
    ]


def bench_as_dict(results: list[BackendBench]) -> dict[str, object]:
    """JSON-ready form of run_bench's results."""
    return {"unit": "us per IK tick", "backends": [asdict(r) for r in results]}
