"""Push-recovery thresholds: the largest push each law survives, full body and LIPM side by side.

For a forward (+x) and a lateral (+y) push of `duration_s` at `phase` of step `step`'s single
support, the threshold [N] is the largest force F such that every push on a `resolution_n` grid up
to F is survived, for each law (in x, with eCPT in y as in the nominal walks) and ground, with the
paper's fixed footholds ("ankle only") and with online step adjustment ("ankle and stepping",
walker_sim.control.step_adjustment). The LIPM column uses the same robot figures (mass, CoM height,
foot, gait) with the law on both axes and fixed footholds.

Survival is "did not fall" (a walk that ends off its stop point survived). Survival is not monotone
in the force on the full-body model (eCPS on rigid ground, ankle only: 115 N fell, 120 N walked),
so the forces are scanned upward from `start_n` until the first fall (`scan_force`), not bisected:
a bisection can report a force above one that falls.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from ruamel.yaml import YAML

from walker_sim.core.capture_point import LawSpec
from walker_sim.core.footsteps import plan_footsteps
from walker_sim.lipm.simulator import LipmParams, LipmPush, simulate
from walker_sim.runner import prepare_run
from walker_sim.scenario import LoadedScenario, parse_scenario
from walker_sim.scenario_convert import gait_params, push_start_time_s

LAWS = ("cps", "cpt", "ecps", "ecpt")
DIRECTIONS = {"forward": (1.0, 0.0), "lateral": (0.0, 1.0)}


@dataclass(frozen=True)
class PushCase:
    law: str
    ground: str
    direction: str
    step: int = 3
    phase: float = 0.5
    duration_s: float = 0.2
    stepping: bool = False


def _scenario_text(base_text: str, case: PushCase, force_n: float) -> str:
    yaml = YAML(typ="safe")
    doc: dict[str, Any] = yaml.load(base_text)
    dx, dy = DIRECTIONS[case.direction]
    stepping = "_stepping" if case.stepping else ""
    doc["name"] = f"push_{case.direction}_{case.law}_{case.ground}{stepping}_{force_n:g}n"
    controller = doc.setdefault("controller", {})
    controller["sagittal"] = {"law": case.law}
    controller.setdefault("step_adjustment", {})["enabled"] = case.stepping
    doc.setdefault("walker", {}).setdefault("ground", {})["kind"] = case.ground
    doc["pushes"] = [
        {
            "force_n": [force_n * dx, force_n * dy, 0.0],
            "duration_s": case.duration_s,
            "start": {"step": case.step, "phase": case.phase},
            "body": "pelvis",
        }
    ]
    doc["expect"] = {"fall": False}
    stream = io.StringIO()
    yaml.dump(doc, stream)
    return stream.getvalue()


def walker_survives(base_text: str, case: PushCase, force_n: float) -> bool:
    text = _scenario_text(base_text, case, force_n)
    scenario = parse_scenario(text, "<push table>", "push")
    outcome = prepare_run(LoadedScenario(scenario, None, text)).run(None)
    return not outcome.fell


def bisect_force(survives: Callable[[float], bool], hi_n: float, resolution_n: float) -> float:
    """Largest force in [0, hi_n] that survives, to `resolution_n` (assumes monotonicity)."""
    lo = 0.0
    if survives(hi_n):
        return hi_n
    while hi_n - lo > resolution_n:
        mid = 0.5 * (lo + hi_n)
        if survives(mid):
            lo = mid
        else:
            hi_n = mid
    return lo


def scan_force(
    survives: Callable[[float], bool], start_n: float, step_n: float, hi_n: float
) -> float:
    """Largest force F on the grid start_n, start_n + step_n, ... (<= hi_n) such that every grid
    force up to F survives; below `start_n` (when it falls) the bisection's answer to `step_n`."""
    if not survives(start_n):
        return bisect_force(survives, start_n, step_n)
    force = start_n
    while force + step_n <= hi_n + 1e-9:
        if not survives(force + step_n):
            return force
        force += step_n
    return force


def _walker_threshold(args: tuple[str, PushCase, float, float, float]) -> float:
    base_text, case, start_n, hi_n, resolution_n = args
    return scan_force(lambda f: walker_survives(base_text, case, f), start_n, resolution_n, hi_n)


def walker_thresholds(
    base_text: str,
    cases: Sequence[PushCase],
    hi_n: float = 320.0,
    resolution_n: float = 5.0,
    workers: int = 2,
    start_n: float = 40.0,
) -> list[float]:
    jobs = [(base_text, case, start_n, hi_n, resolution_n) for case in cases]
    if workers <= 1:
        return [_walker_threshold(job) for job in jobs]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(_walker_threshold, jobs))


def lipm_thresholds(
    base_text: str,
    cases: Sequence[PushCase],
    mass_kg: float,
    com_height_m: float,
    foot_length_m: float,
    foot_width_m: float,
    hi_n: float = 320.0,
    resolution_n: float = 0.25,
) -> list[float]:
    """The same pushes on the LIPM with the robot's figures, the law on both axes."""
    base = parse_scenario(base_text, "<push table>", "push")
    gait = gait_params(base.gait, foot_length_m, foot_width_m)
    params = LipmParams(mass_kg=mass_kg, com_height_m=com_height_m)
    out = []
    for case in cases:
        law = LawSpec(kind=case.law)  # type: ignore[arg-type]
        probe = parse_scenario(_scenario_text(base_text, case, 1.0), "<push table>", "push")
        plan = plan_footsteps(gait, params.omega_per_s)
        start = push_start_time_s(probe.pushes[0].start, plan)
        dx, dy = DIRECTIONS[case.direction]
        forces = np.arange(0.0, hi_n + resolution_n, resolution_n)
        result = simulate(
            gait,
            params,
            law,
            law,
            [LipmPush(np.outer(forces, [dx, dy]), case.duration_s, start)],
            plan=plan,
        )
        # As for the Walker: the largest force below the first fall.
        falls = np.flatnonzero(result.fell)
        first = int(falls[0]) if falls.size else forces.size
        out.append(float(forces[first - 1]) if first > 0 else 0.0)
    return out


def markdown_table(
    cases: Sequence[PushCase],
    walker: Sequence[float],
    walker_stepping: Sequence[float],
    lipm: Sequence[float],
) -> str:
    """Rows per fixed-footstep case; `walker_stepping` is the same case with stepping on."""
    lines = [
        "| push | law (x; eCPT in y) | ground | Walker, ankle only [N] "
        "| Walker, ankle and stepping [N] | stepping gain [N s] | LIPM [N] |",
        "|---|---|---|---|---|---|---|",
    ]
    for case, w, ws, lp in zip(cases, walker, walker_stepping, lipm, strict=True):
        gain = (ws - w) * case.duration_s
        lines.append(
            f"| {case.direction}, {case.duration_s} s at {case.phase:.0%} of step {case.step} "
            f"| {case.law} | {case.ground} | {w:.0f} | {ws:.0f} | {gain:+.1f} | {lp:.2f} |"
        )
    return "\n".join(lines) + "\n"


def default_cases() -> list[PushCase]:
    return [
        PushCase(law=law, ground=ground, direction=direction)
        for direction in DIRECTIONS
        for ground in ("rigid", "lawn")
        for law in LAWS
    ]


def with_stepping(case: PushCase) -> PushCase:
    return PushCase(
        case.law, case.ground, case.direction, case.step, case.phase, case.duration_s, True
    )


def write_table(base_path: Path, out_path: Path, workers: int = 2) -> str:
    from walker_sim.robot.walker import load_walker

    base_text = base_path.read_text()
    cases = default_cases()
    robot = load_walker()
    foot = 2.0 * robot.left_foot.sole_half_size_m
    both = walker_thresholds(
        base_text, [*cases, *(with_stepping(c) for c in cases)], workers=workers
    )
    walker, stepping = both[: len(cases)], both[len(cases) :]
    lipm = lipm_thresholds(
        base_text, cases, robot.total_mass_kg, 0.668, float(foot[0]), float(foot[1])
    )
    table = markdown_table(cases, walker, stepping, lipm)
    out_path.write_text(table)
    return table
