"""Every shipped scenario loads and runs to the outcome it states (full-body runs are slow)."""

from __future__ import annotations

from pathlib import Path

import pytest

from walker_sim.runner import run_scenario
from walker_sim.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1] / "scenarios"
FILES = sorted(ROOT.rglob("*.yaml"))


def _param(path: Path) -> object:
    loaded = load_scenario(path)
    marks = [pytest.mark.slow] if loaded.scenario.model == "walker" else []
    return pytest.param(path, marks=marks, id=str(path.relative_to(ROOT)))


@pytest.mark.parametrize("path", [_param(p) for p in FILES])
def test_scenario_meets_its_expectation(path: Path) -> None:
    outcome, verdict = run_scenario(load_scenario(path), None)
    assert verdict.passed, (
        f"{path.name}: {'; '.join(verdict.mismatches)} "
        f"(fell={outcome.fell} at {outcome.fall_time_s}: {outcome.fall_reason})"
    )
