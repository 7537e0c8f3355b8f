"""`walker-sim paper`: threshold search semantics, physics bound, output structure."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.core.footsteps import plan_footsteps
from walker_sim.paper.experiment import (
    PaperConfig,
    _Case,
    _law,
    _run_cases,
    max_survivable_force,
    zmp_only_force_bound_n,
)


def test_threshold_is_the_edge_between_captured_and_not() -> None:
    cfg = PaperConfig(resolution_n=0.5)
    plan = plan_footsteps(cfg.gait, cfg.lipm.omega_per_s)
    cases = [_Case(_law("cps"), "x", 0.2), _Case(_law("ecpt"), "y", 0.5)]
    rows = max_survivable_force(cfg, plan, cases)
    for case, row in zip(cases, rows, strict=True):
        lo, hi = row["max_force_n"], row["first_failing_force_n"]
        assert lo is not None and hi is not None
        assert 0.0 < hi - lo <= 0.5
        res = _run_cases(cfg, plan, [case, case], np.array([lo, hi]))
        assert res.captured.tolist() == [True, False]


def test_no_law_beats_the_zmp_only_bound() -> None:
    cfg = PaperConfig(resolution_n=1.0)
    plan = plan_footsteps(cfg.gait, cfg.lipm.omega_per_s)
    omega = plan.omega_per_s
    bound = zmp_only_force_bound_n(40.0, omega, 0.095, 0.2)
    assert bound == pytest.approx(40.0 * omega**2 * 0.095 / (1.0 - np.exp(-omega * 0.2)))
    rows = max_survivable_force(cfg, plan, [_Case(_law(c), "x", 0.2) for c in ("cps", "cpt")])
    for row in rows:
        assert row["max_force_n"] is not None and row["max_force_n"] <= bound


def test_paper_command_writes_report_plots_and_json(tmp_path: Path) -> None:
    out = tmp_path / "out"
    json_path = tmp_path / "results.json"
    result = CliRunner().invoke(app, ["paper", "--json", str(json_path), "--out", str(out)])
    assert result.exit_code == 0, result.output
    data = json.loads(json_path.read_text())
    assert {
        "thresholds",
        "table1",
        "controllable_region",
        "paper_cases",
        "zmp_effort",
    } <= data.keys()
    assert len(data["thresholds"]) == 4 * 2 * 5
    row = data["thresholds"][0]
    assert {"controller", "axis", "onset_phase", "max_force_n"} <= row.keys()
    assert {r["controller"] for r in data["thresholds"]} == {"cps", "cpt", "ecps", "ecpt"}
    t1 = {(r["params"], r["k"]): r for r in data["table1"]}
    assert t1[("robot", 2)]["paper_xi_es_m"] == 9.8 and t1[("robot", 2)]["paper_ratio"] == 38
    assert t1[("robot", 2)]["xi_es_m"] != pytest.approx(9.8, rel=0.1)
    assert {"controller", "phase", "area_ratio"} <= data["controllable_region"][0].keys()
    cases = {(c["controller"], c["force_n"]) for c in data["paper_cases"]}
    assert {("cps", 180.0), ("cps", 200.0), ("ecps", 180.0), ("ecps", 200.0)} <= cases
    assert all(c["reproduced"] in (True, False) and c["evidence"] for c in data["claims"])
    assert (out / "report.md").read_text().startswith("# Tian & Zhao")
    for name in ("thresholds.png", "paper_cases.png", "controllable_region.png", "zmp_effort.png"):
        assert (out / name).stat().st_size > 1000
