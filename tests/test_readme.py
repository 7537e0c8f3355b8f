"""The README's scenario example is a scenario that does what its expectation says."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from walker_sim.runner import run_scenario
from walker_sim.scenario import LoadedScenario, parse_scenario

README = Path(__file__).parents[1] / "README.md"


def _example() -> LoadedScenario:
    blocks = re.findall(r"```yaml\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    assert blocks, "the README has no YAML scenario example"
    text = blocks[0]
    return LoadedScenario(parse_scenario(text, "README.md", "readme_example"), None, text)


def test_the_readme_example_is_a_valid_scenario() -> None:
    example = _example().scenario
    assert example.model == "walker" and example.pushes


@pytest.mark.slow
def test_the_readme_example_meets_its_expectation() -> None:
    outcome, verdict = run_scenario(_example(), None)
    assert verdict.passed, verdict.mismatches
    assert not outcome.fell
