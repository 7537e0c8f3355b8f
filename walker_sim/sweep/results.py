"""The results table: one CSV row per case, appended as cases finish, sorted at the end.

Every value is written as text by :func:`case_row`, in the process that ran the case, so the
table is the same whichever executor produced it. Rows are keyed by case id and
:attr:`~walker_sim.sweep.cases.SweepCase.resume_sha256` (column ``scenario_sha256``: the case's
scenario text without name and description); a row is reused on resume only if both match.
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TextIO

from walker_sim.errors import InputError
from walker_sim.runner import RunOutcome
from walker_sim.scenario import METRIC_NAMES
from walker_sim.sweep.cases import SweepCase

GRID_COLUMNS = (
    "controller",
    "gait",
    "ground",
    "step",
    "force_n",
    "direction_deg",
    "phase",
    "duration_s",
)
COLUMNS: tuple[str, ...] = (
    "case_id",
    *GRID_COLUMNS,
    "impulse_n_s",
    "fell",
    "fall_time_s",
    "fall_reason",
    "captured",
    "arrived",
    "diverged",
    *METRIC_NAMES,
    "scenario_sha256",
)
RESULTS_FILE = "results.csv"
#: Rows of cases outside the current grid, in results.csv's columns, for a later grid to reuse.
CACHE_FILE = "cached_rows.csv"

Row = dict[str, str]


def _text(value: object) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(float(value)) if math.isfinite(value) else str(value)
    return str(value)


#: Columns holding times [s]: sums of control periods, written rounded to the nanosecond so
#: that float noise (``5.9590000000000005``) does not show.
TIME_COLUMNS = (
    "fall_time_s",
    "zmp_saturated_time_s",
    "max_touchdown_delay_s",
    "mean_touchdown_delay_s",
)
TIME_DIGITS = 9


def _time_text(value: float | None) -> str:
    return _text(None if value is None else round(float(value), TIME_DIGITS) + 0.0)


def case_row(case: SweepCase, outcome: RunOutcome) -> Row:
    """The table row of `case` that ended in `outcome`."""
    row: Row = {
        "case_id": case.case_id,
        "controller": case.controller,
        "gait": case.gait,
        "ground": case.ground,
        "step": str(case.step),
        "force_n": _text(float(case.force_n)),
        "direction_deg": _text(float(case.direction_deg)),
        "phase": _text(float(case.phase)),
        "duration_s": _text(float(case.duration_s)),
        "impulse_n_s": _text(float(case.impulse_n_s)),
        "fell": _text(outcome.fell),
        "fall_time_s": _time_text(outcome.fall_time_s),
        "fall_reason": outcome.fall_reason,
        "captured": _text(outcome.captured),
        "arrived": _text(outcome.arrived),
        "diverged": _text(outcome.diverged),
        "scenario_sha256": case.resume_sha256,
    }
    for name in METRIC_NAMES:
        value = outcome.metrics.get(name)
        if name in TIME_COLUMNS:
            row[name] = _time_text(value)
        else:
            row[name] = _text(None if value is None else float(value))
    return row


class ResultsWriter:
    """Appends rows to the results CSV, flushed per row (an interrupted sweep loses no row)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        new = not path.exists() or path.stat().st_size == 0
        self._file: TextIO = path.open("a", encoding="utf-8", newline="")
        self._writer = csv.DictWriter(self._file, fieldnames=COLUMNS, lineterminator="\n")
        if new:
            self._writer.writeheader()
            self._file.flush()

    def append(self, row: Mapping[str, str]) -> None:
        self._writer.writerow(row)
        self._file.flush()

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> ResultsWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def read_rows(path: Path) -> list[Row]:
    """The complete rows of a results CSV; a torn last line (interrupted write) is dropped.

    The file is rewritten without the torn line, so appending continues on a clean row boundary.
    A file with another header is not a results table of this version: an error.
    """
    if not path.exists():
        return []
    text = path.read_text(encoding="utf-8")
    if not text:
        return []
    complete = text if text.endswith("\n") else text[: text.rfind("\n") + 1]
    if not complete:
        path.write_text("", encoding="utf-8")
        return []
    header = next(csv.reader(io.StringIO(complete)))
    if tuple(header) != COLUMNS:
        raise InputError(
            f"{path}: not a results table of this sweep version (its columns differ); "
            "use a fresh --out folder or delete the file"
        )
    rows = list(csv.DictReader(io.StringIO(complete)))
    good = [r for r in rows if None not in r and all(r.get(c) is not None for c in COLUMNS)]
    if complete != text:
        path.write_text(complete, encoding="utf-8")
    return good


def write_table(path: Path, rows: Iterable[Mapping[str, str]]) -> None:
    """Write the final table, sorted by case id, atomically (a temp file, then a rename)."""
    ordered = sorted(rows, key=lambda r: r["case_id"])
    tmp = path.with_name(path.name + ".tmp")
    with tmp.open("w", encoding="utf-8", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(ordered)
    os.replace(tmp, path)
