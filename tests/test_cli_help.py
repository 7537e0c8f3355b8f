"""`--help` texts: what the source says reaches the terminal; the figures they quote hold."""

from __future__ import annotations

import re
from pathlib import Path

from typer.testing import CliRunner

from walker_sim.cli.app import app

REPO = Path(__file__).resolve().parents[1]


def _help(*command: str) -> str:
    result = CliRunner().invoke(app, [*command, "--help"], env={"COLUMNS": "200"})
    assert result.exit_code == 0, result.output
    return result.stdout


def test_held_out_names_the_seed_sets_the_docs_use() -> None:
    text = _help("held-out")
    assert "docs/step_adjustment.md uses 2026-2027 and 2031-2040" in text
    docs = (REPO / "docs" / "step_adjustment.md").read_text()
    for seed in [2026, 2027, *range(2031, 2041)]:
        assert re.search(rf"\b{seed}\b", docs), seed
