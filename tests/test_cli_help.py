"""`--help` texts: what the source says reaches the terminal; the figures they quote hold."""

from __future__ import annotations

import inspect
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import typer
from rich.text import Text
from typer.testing import CliRunner

from walker_sim.cli.app import app

REPO = Path(__file__).resolve().parents[1]


def _help(*command: str) -> str:
    result = CliRunner().invoke(app, [*command, "--help"], env={"COLUMNS": "200"})
    assert result.exit_code == 0, result.output
    return result.stdout


def test_held_out_names_the_seed_sets_the_docs_use() -> None:
    text = _help("held-out")
    named = re.search(r"docs/step_adjustment\.md uses 2026-2027 and 2031-(\d{4})", text)
    assert named is not None, text
    last = int(named.group(1))
    assert last >= 2074  # the fresh set of stop 36
    docs = (REPO / "docs" / "step_adjustment.md").read_text()
    for seed in [2026, 2027, *range(2031, last + 1)]:  # every seed the help names
        assert re.search(rf"\b{seed}\b", docs), seed


def _commands() -> Iterator[tuple[str, Any]]:
    """Every command and group of the CLI, by its full name."""

    def walk(command: Any, name: str) -> Iterator[tuple[str, Any]]:
        yield name, command
        for sub_name, sub in getattr(command, "commands", {}).items():
            yield from walk(sub, f"{name} {sub_name}".strip())

    yield from walk(typer.main.get_command(app), "")


COMMANDS = dict(_commands())


def test_square_brackets_reach_the_terminal() -> None:
    text = _help("render")
    assert "pip install 'walker-sim[video]'" in text
    assert "Frame width [px], a multiple of 16." in text


@pytest.mark.parametrize("name", COMMANDS, ids=lambda n: n or "walker-sim")
def test_rich_markup_eats_no_help_text(name: str) -> None:
    """Help is rich markup: a `[word]` is a style tag unless written `\\[word]`."""
    command = COMMANDS[name]
    texts = [command.help or "", *(getattr(p, "help", None) or "" for p in command.params)]
    for text in texts:
        assert Text.from_markup(text).plain == text.replace("\\[", "["), text


@pytest.mark.parametrize("name", COMMANDS, ids=lambda n: n or "walker-sim")
def test_help_paragraphs_are_single_lines(name: str) -> None:
    """Typer's rich help keeps a paragraph's line breaks (and the command list shows the first
    paragraph whole), so a docstring wrapped in the source breaks lines mid-sentence."""
    paragraphs = inspect.cleandoc(COMMANDS[name].help or "").split("\n\n")
    assert [p for p in paragraphs if "\n" in p] == []
