"""`walker-sim run`, `check` and `schema` (`inspect` is `log info`, in log_cmd).

Exit codes: 0 every outcome matches its expectation, 1 one does not, 2 bad input, 3 an internal
error or a diverged simulation, 130 Ctrl-C and 143 SIGTERM (the run's log is closed with the
verdict ``interrupted``; later scenarios do not run).
"""

from __future__ import annotations

import json
import sys
import traceback
from pathlib import Path
from typing import Annotated

import typer

from walker_sim.cli.interrupts import interrupt_exit_code
from walker_sim.errors import InputError, WalkerSimError
from walker_sim.logs.recorder import interruption_reason
from walker_sim.outputs import output_folder
from walker_sim.runner import RunOutcome, Verdict, run_scenario
from walker_sim.scenario import LoadedScenario, iter_scenario_files, json_schema, load_scenario
from walker_sim.shipped import shipped_file

EXIT_OK, EXIT_MISMATCH, EXIT_INPUT, EXIT_INTERNAL = 0, 1, 2, 3

DEFAULT_SCENARIO = Path("scenarios/walker/nominal_ecpt_lawn.yaml")


def _load_all(paths: list[Path]) -> list[LoadedScenario]:
    """Validate every file before anything runs, so bad input writes no log at all."""
    files = list(iter_scenario_files(paths))
    if not files:
        raise InputError(f"no scenario files found in {', '.join(map(str, paths))}")
    loaded: list[LoadedScenario] = []
    errors: list[str] = []
    for path in files:
        try:
            loaded.append(load_scenario(path))
        except InputError as exc:
            errors.append(str(exc))
    if errors:
        raise InputError("\n".join(errors))
    _check_unique_names(loaded)
    return loaded


def _check_unique_names(loaded: list[LoadedScenario]) -> None:
    """Two scenarios of one name would write one log file: InputError naming their files."""
    files: dict[str, list[str]] = {}
    for item in loaded:
        files.setdefault(item.scenario.name, []).append(str(item.path))
    clashes = [
        f"{name!r} in {', '.join(paths)}" for name, paths in sorted(files.items()) if len(paths) > 1
    ]
    if clashes:
        raise InputError(
            "scenario names must be unique (their logs share a folder; the name is the file's "
            "unless it sets name:): " + "; ".join(clashes)
        )


def _summary_line(outcome: RunOutcome, verdict: Verdict) -> str:
    mark = "PASS" if verdict.passed else "FAIL"
    if outcome.diverged:
        what = "DIVERGED"
    elif outcome.fell:
        when = f" at {outcome.fall_time_s:.3f} s" if outcome.fall_time_s is not None else ""
        what = f"fell{when} ({outcome.fall_reason})"
    else:
        what = "walked"
        if outcome.captured is not None:
            what += ", captured" if outcome.captured else ", not captured"
        if outcome.arrived is not None:
            what += ", arrived" if outcome.arrived else ", stopped off the plan"
    parts = [f"{mark} {outcome.name}: {what}"]
    m = outcome.metrics
    shown = [
        ("final_position_error_m", "final pos err {:.3f} m"),
        ("final_com_speed_m_s", "final CoM speed {:.3f} m/s"),
        ("rms_cp_error_m", "RMS CP err {:.4f} m"),
        ("max_cp_error_m", "max CP err {:.4f} m"),
        ("peak_zmp_adjustment_m", "peak ZMP adj {:.4f} m"),
        ("rms_zmp_adjustment_m", "RMS ZMP adj {:.4f} m"),
        ("zmp_saturated_time_s", "ZMP saturated {:.3f} s"),
        ("min_zmp_margin_m", "min desired-ZMP margin {:.4f} m"),
        ("max_touchdown_delay_s", "latest touchdown {:+.3f} s"),
    ]
    details = [fmt.format(m[key]) for key, fmt in shown if key in m]
    if details:
        parts.append("; ".join(details))
    if verdict.mismatches:
        parts.append("expected otherwise: " + "; ".join(verdict.mismatches))
    return " | ".join(parts)


def _say_interrupted(name: str, log_path: Path | None, exc: KeyboardInterrupt) -> None:
    """One line: which run was cut short and where its log (closed, with a verdict) is."""
    where = f"; its partial log is {log_path}" if log_path is not None and log_path.exists() else ""
    typer.echo(f"interrupted ({interruption_reason(exc)}): {name} did not finish{where}", err=True)


def _execute(paths: list[Path], out: Path | None) -> int:
    try:
        loaded = _load_all(paths)
        if out is not None:
            output_folder(out)
    except InputError as exc:
        typer.echo(f"error: {exc}", err=True)
        return EXIT_INPUT
    passed = failed = 0
    internal = False
    for item in loaded:
        log_path = out / f"{item.scenario.name}.mcap" if out is not None else None
        try:
            outcome, verdict = run_scenario(item, log_path)
        except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM (walker_sim.cli.interrupts)
            _say_interrupted(item.scenario.name, log_path, exc)
            return interrupt_exit_code(exc)
        except InputError as exc:
            typer.echo(f"error: {item.scenario.name}: {exc}", err=True)
            return EXIT_INPUT
        except WalkerSimError as exc:
            typer.echo(f"ERROR {item.scenario.name}: {type(exc).__name__}: {exc}", err=True)
            failed += 1
            internal = True
            continue
        except Exception as exc:  # an internal error: say which scenario, keep the traceback
            traceback.print_exc(file=sys.stderr)
            typer.echo(f"ERROR {item.scenario.name}: internal error: {exc!r}", err=True)
            failed += 1
            internal = True
            continue
        line = _summary_line(outcome, verdict)
        if log_path is not None:
            line += f" | log {log_path}"
        typer.echo(line)
        if outcome.diverged:
            internal = True
        if verdict.passed:
            passed += 1
        else:
            failed += 1
    typer.echo(f"{passed} passed, {failed} failed")
    if internal:
        return EXIT_INTERNAL
    return EXIT_OK if failed == 0 else EXIT_MISMATCH


def register(app: typer.Typer) -> None:
    @app.command()
    def run(
        scenarios: Annotated[
            list[Path] | None, typer.Argument(help="Scenario files or folders.")
        ] = None,
        out: Annotated[Path, typer.Option(help="Folder for the MCAP logs.")] = Path("runs"),
    ) -> None:
        """Run scenarios, log each to MCAP, and judge each against its expectation."""
        raise typer.Exit(_execute(scenarios or [shipped_file(DEFAULT_SCENARIO)], out))

    @app.command()
    def check(
        paths: Annotated[list[Path], typer.Argument(help="Scenario folders or files.")],
        out: Annotated[
            Path | None, typer.Option(help="Write logs here (default: no logs).")
        ] = None,
    ) -> None:
        """Run a whole scenario tree and pass or fail on the expectations (for CI)."""
        raise typer.Exit(_execute(paths, out))

    @app.command()
    def schema() -> None:
        """Print the JSON Schema of scenario files."""
        typer.echo(json.dumps(json_schema(), indent=2, sort_keys=True))
