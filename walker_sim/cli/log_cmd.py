"""`walker-sim log info | doctor | recover | layout`: look into, check, mend and view run logs.

`walker-sim inspect` is `log info` under its older, top-level name.

Exit codes: 0 done (doctor: no problem found), 1 doctor found problems, 2 a file that is not a log
(or cannot be read or written) or bad input.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer

from walker_sim.errors import InputError
from walker_sim.logs.reader import (
    LogSummary,
    check_log,
    read_json_fields,
    read_log,
    recover_log,
    truncation_cause,
)
from walker_sim.logs.recorder import NS_PER_S

EXIT_OK, EXIT_PROBLEMS, EXIT_INPUT = 0, 1, 2
DEFAULT_EVENTS_SHOWN = 20

T = TypeVar("T")


def _guarded(path: Path, read: Callable[[], T]) -> T:
    """Run `read`; a file that is not a readable log ends the command with one line, exit 2."""
    try:
        return read()
    except InputError as exc:
        typer.echo(f"error: {exc}", err=True)
        raise typer.Exit(EXIT_INPUT) from None
    except Exception as exc:  # a log so damaged that the MCAP library itself gives up
        typer.echo(f"error: {path}: unreadable log ({type(exc).__name__}: {exc})", err=True)
        raise typer.Exit(EXIT_INPUT) from None


def info_lines(summary: LogSummary, events_shown: int | None) -> list[str]:
    """What `log info` prints; `events_shown` None prints every event."""
    run = summary.run
    lines = [f"log: {summary.path}"]
    if run:
        lines.append(
            f"scenario: {run.get('scenario_name', '?')} (model {run.get('model', '?')}, "
            f"seed {run.get('seed', '?')})"
        )
    else:
        lines.append("scenario: unknown (no walker_sim.run metadata)")
    lines.append(
        f"duration: {summary.duration_s:.3f} s, {summary.message_count} messages on "
        f"{_count(len(summary.channels), 'channel')}"
    )
    if summary.truncated:
        last = max(
            (c.last_ns for c in summary.channels.values() if c.last_ns is not None), default=0
        )
        lines.append(
            f"TRUNCATED: the file ends before its footer "
            f"({truncation_cause(summary.truncation_reason)}); it holds "
            f"{summary.message_count} messages up to {last / NS_PER_S:.3f} s (everything up to "
            "the last flush); `walker-sim log recover` rewrites them into a whole file"
        )
    lines.extend(_verdict_lines(summary.verdict))
    lines.append("channels:")
    width = max((len(c.topic) for c in summary.channels.values()), default=5)
    schema_width = max((len(c.schema_name) for c in summary.channels.values()), default=6)
    lines.append(
        f"  {'topic':<{width}}  {'schema':<{schema_width}}  {'messages':>8}  {'from [s]':>9}  "
        f"{'to [s]':>9}"
    )
    for c in sorted(summary.channels.values(), key=lambda c: c.topic):
        first = f"{c.first_ns / NS_PER_S:9.3f}" if c.first_ns is not None else f"{'-':>9}"
        last_s = f"{c.last_ns / NS_PER_S:9.3f}" if c.last_ns is not None else f"{'-':>9}"
        order = "" if c.monotonic else "  (timestamps go backwards)"
        lines.append(
            f"  {c.topic:<{width}}  {c.schema_name:<{schema_width}}  {c.count:>8}  {first}  "
            f"{last_s}{order}"
        )
    events = summary.events
    shown = events if events_shown is None else events[:events_shown]
    kinds = Counter(str(e.get("kind", "?")) for e in events)
    tally = ", ".join(f"{n} {kind}" for kind, n in sorted(kinds.items(), key=lambda kv: -kv[1]))
    if not events:
        lines.append("events: none")
    elif not shown:
        lines.append(f"events ({tally}; --all-events to list them)")
    elif len(shown) < len(events):
        lines.append(f"events ({tally}; the first {len(shown)}, --all-events for all):")
    else:
        lines.append(f"events ({tally}):")
    kind_width = max((len(str(e.get("kind", ""))) for e in shown), default=4)
    for event in shown:
        t_s = event.get("t_s")
        when = f"{t_s:9.3f} s" if isinstance(t_s, int | float) else f"{'?':>9} s"
        lines.append(
            f"  {when}  {event.get('kind', '?'):<{kind_width}}  {event.get('message', '')}"
        )
    return lines


def _verdict_lines(verdict: dict[str, str] | None) -> list[str]:
    if verdict is None:
        return ["verdict: none (the run did not finish)"]
    status = verdict.get("status", "?")
    line = f"verdict: {status}"
    if verdict.get("fell") == "true":
        when = f" at {float(verdict['fall_time_s']):.3f} s" if verdict.get("fall_time_s") else ""
        line += f", fell{when}"
        if verdict.get("fall_reason"):
            line += f" ({verdict['fall_reason']})"
    elif verdict.get("fell") == "false":
        line += ", walked"
    if verdict.get("reason"):
        line += f" ({verdict['reason']})"
    if verdict.get("mismatches"):
        line += f"; expected otherwise: {verdict['mismatches']}"
    lines = [line]
    metrics = {k.removeprefix("metric."): v for k, v in verdict.items() if k.startswith("metric.")}
    if metrics:
        lines.append(
            "metrics: " + ", ".join(f"{k} {_short(v)}" for k, v in sorted(metrics.items()))
        )
    return lines


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" if n == 1 else f"{n} {noun}s"


def _short(value: str) -> str:
    try:
        return f"{float(value):.4g}"
    except ValueError:
        return value


def register(app: typer.Typer) -> None:
    log_app = typer.Typer(
        name="log", help="Look into, check, mend and view run logs (MCAP).", no_args_is_help=True
    )

    @log_app.command("info")
    def info(
        log: Annotated[Path, typer.Argument(help="An MCAP log.")],
        events: Annotated[
            int, typer.Option(min=0, help="How many events to list.")
        ] = DEFAULT_EVENTS_SHOWN,
        all_events: Annotated[bool, typer.Option("--all-events", help="List every event.")] = False,
    ) -> None:
        """Channels, counts, duration, scenario, verdict and events (says TRUNCATED when cut)."""
        summary = _guarded(log, lambda: read_log(log))
        for line in info_lines(summary, None if all_events else events):
            typer.echo(line)

    app.command("inspect", help=f"{info.__doc__} The same as `walker-sim log info`.")(info)

    @log_app.command("doctor")
    def doctor(log: Annotated[Path, typer.Argument(help="An MCAP log.")]) -> None:
        """Structural checks; exit 1 with the list of problems when there are any."""
        check = _guarded(log, lambda: check_log(log))
        if check.ok:
            typer.echo(
                f"{log}: ok ({check.messages} messages on {_count(check.channels, 'channel')}; "
                "magic, footer, summary, CRCs, timestamps, schemas, JSON and verdict checked)"
            )
            return
        typer.echo(f"{log}: {len(check.problems)} problem(s):")
        for problem in check.problems:
            typer.echo(f"  - {problem}")
        raise typer.Exit(EXIT_PROBLEMS)

    @log_app.command("recover")
    def recover(
        log: Annotated[Path, typer.Argument(help="A log, whole or cut short.")],
        out: Annotated[Path, typer.Option("--out", "-o", help="The new MCAP file.")],
    ) -> None:
        """Rewrite everything readable of LOG into a whole MCAP file (marked truncated)."""
        summary = _guarded(log, lambda: recover_log(log, out))
        verdict = summary.verdict or {}
        typer.echo(
            f"recovered {summary.message_count} messages on "
            f"{_count(len(summary.channels), 'channel')} "
            f"({summary.duration_s:.3f} s) from {log} into {out}; verdict: "
            f"{verdict.get('status', 'none')}"
        )

    @log_app.command("layout")
    def layout(
        log: Annotated[
            Path | None, typer.Argument(help="Fit the layout to this log and write it beside it.")
        ] = None,
        out: Annotated[
            Path | None,
            typer.Option(
                "--out", "-o", help="Layout file (default: LOG's name with .layout.json)."
            ),
        ] = None,
    ) -> None:
        """Write the Foxglove layout (3D follows the pelvis, x/y plots, log panel).

        Without LOG and -o it goes to standard output. In Foxglove: Layouts, Import from file.
        """
        from walker_sim.logs.layout import (
            default_layout_path,
            layout_for_log,
            load_layout,
            write_layout,
        )

        document: dict[str, Any] = load_layout()
        if log is not None:
            summary = _guarded(log, lambda: read_log(log, decode_events=False))
            fields = _guarded(log, lambda: read_json_fields(log))
            topics = {c.topic for c in summary.channels.values()}
            document = layout_for_log(document, topics, fields)
        target = out if out is not None else (default_layout_path(log) if log else None)
        if target is None:
            typer.echo(json.dumps(document, indent=2))
            return
        _guarded(target, lambda: write_layout(document, target))
        typer.echo(f"wrote {target} (Foxglove: Layouts, Import from file)")

    app.add_typer(log_app)
