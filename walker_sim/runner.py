"""Running a scenario on its model and judging the outcome against the scenario's expectation."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

from walker_sim.logs.recorder import Recorder
from walker_sim.scenario import ExpectConfig, LoadedScenario


@dataclass(frozen=True)
class RunOutcome:
    """What happened in one run."""

    name: str
    model: str
    fell: bool
    fall_time_s: float | None = None
    fall_reason: str = ""
    captured: bool | None = None
    arrived: bool | None = None
    """Full body: the pelvis ended within the tolerance of the planned stop (None: fell)."""
    diverged: bool = False
    metrics: Mapping[str, float] = field(default_factory=dict)
    events: tuple[str, ...] = ()


@dataclass(frozen=True)
class Verdict:
    passed: bool
    mismatches: tuple[str, ...]


def judge(outcome: RunOutcome, expect: ExpectConfig) -> Verdict:
    """Compare an outcome with the expectation; every mismatch is named."""
    mismatches: list[str] = []
    if outcome.diverged:
        mismatches.append("simulation diverged (non-finite state)")
    if outcome.fell != expect.fall:
        mismatches.append(f"expected fall={expect.fall}, got fall={outcome.fell}")
    if expect.captured is not None and outcome.captured != expect.captured:
        mismatches.append(f"expected captured={expect.captured}, got captured={outcome.captured}")
    if expect.arrived is not None and outcome.arrived != expect.arrived:
        error = outcome.metrics.get("final_position_error_m")
        where = f" (ended {error:.3f} m from the planned stop)" if error is not None else ""
        mismatches.append(
            f"expected arrived={expect.arrived}, got arrived={outcome.arrived}{where}"
        )
    for name, bound in expect.metrics.items():
        value = outcome.metrics.get(name)
        if value is None or not math.isfinite(value):
            mismatches.append(f"metric {name} not available for this run")
            continue
        if bound.min is not None and value < bound.min:
            mismatches.append(f"{name} = {value:.6g} < min {bound.min:.6g}")
        if bound.max is not None and value > bound.max:
            mismatches.append(f"{name} = {value:.6g} > max {bound.max:.6g}")
    return Verdict(passed=not mismatches, mismatches=tuple(mismatches))


class PreparedRun(Protocol):
    """A scenario set up and checked against its model, ready to run (no file written yet)."""

    def run(self, recorder: Recorder | None) -> RunOutcome: ...


def prepare_run(loaded: LoadedScenario) -> PreparedRun:
    """Load the model and check everything the scenario names (raises InputError) before any
    log is opened, so bad input never leaves a half-written file."""
    # Imported lazily: a LIPM run must not pay for importing MuJoCo and Pinocchio.
    if loaded.scenario.model == "lipm":
        from walker_sim.lipm.scenario_run import prepare_lipm_run

        return prepare_lipm_run(loaded)
    from walker_sim.control.scenario_run import prepare_walker_run

    return prepare_walker_run(loaded)


def run_metadata(loaded: LoadedScenario) -> dict[str, str]:
    scenario = loaded.scenario
    return {
        "scenario_name": scenario.name,
        "scenario_path": str(loaded.path) if loaded.path else "",
        "scenario_yaml": loaded.text,
        "model": scenario.model,
        "seed": str(scenario.seed),
    }


def verdict_metadata(outcome: RunOutcome, verdict: Verdict) -> dict[str, str]:
    meta = {
        "status": "passed" if verdict.passed else "failed",
        "fell": str(outcome.fell).lower(),
        "fall_time_s": "" if outcome.fall_time_s is None else f"{outcome.fall_time_s:.6f}",
        "fall_reason": outcome.fall_reason,
        "captured": "" if outcome.captured is None else str(outcome.captured).lower(),
        "arrived": "" if outcome.arrived is None else str(outcome.arrived).lower(),
        "diverged": str(outcome.diverged).lower(),
        "mismatches": "; ".join(verdict.mismatches),
    }
    for name, value in outcome.metrics.items():
        meta[f"metric.{name}"] = f"{value:.9g}"
    return meta


def run_scenario(loaded: LoadedScenario, log_path: Path | None) -> tuple[RunOutcome, Verdict]:
    """Run one validated scenario, logging to `log_path` when given."""
    prepared = prepare_run(loaded)
    if log_path is None:
        outcome = prepared.run(None)
        return outcome, judge(outcome, loaded.scenario.expect)
    with Recorder(log_path, run_metadata(loaded)) as recorder:
        outcome = prepared.run(recorder)
        verdict = judge(outcome, loaded.scenario.expect)
        recorder.finish(verdict_metadata(outcome, verdict))
    return outcome, verdict
