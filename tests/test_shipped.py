"""Default scenarios found from any working directory (walker_sim.shipped)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.shipped import CHECKOUT_ROOT, shipped_file

NOMINAL = Path("scenarios/walker/nominal_ecpt_lawn.yaml")


def test_the_checkout_root_holds_the_shipped_files() -> None:
    assert (CHECKOUT_ROOT / NOMINAL).is_file()
    assert (CHECKOUT_ROOT / "assets" / "walker" / "walker.xml").is_file()


def test_a_default_is_found_from_the_checkout_or_elsewhere(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(CHECKOUT_ROOT)
    assert shipped_file(NOMINAL) == NOMINAL  # as the README runs it: the relative path itself
    monkeypatch.chdir(tmp_path)
    assert shipped_file(NOMINAL) == CHECKOUT_ROOT / NOMINAL
    missing = Path("scenarios/walker/no_such_walk.yaml")
    assert shipped_file(missing) == missing  # the error then names the path the user expects
    own = tmp_path / NOMINAL  # a file of the same path in the working directory comes first
    own.parent.mkdir(parents=True)
    own.write_text("name: mine\n")
    assert shipped_file(NOMINAL) == NOMINAL


def test_bench_runs_its_default_scenario_from_another_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    args = ["bench", "--duration", "0.05", "--repeats", "1", "--lipm-cases", "10"]
    result = CliRunner().invoke(app, [*args, "--json", "bench.json"])
    assert result.exit_code == 0, result.output
    payload = json.loads((tmp_path / "bench.json").read_text())
    assert (payload["scenario"], payload["ground"]) == ("nominal_ecps_lawn", "lawn")
    assert payload["lipm"]["batch_cases"] == 10  # the LIPM scenario was found as well
