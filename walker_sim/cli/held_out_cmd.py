"""`walker-sim held-out`: seeded random pushes, fixed footholds against stepping.

Exit codes as `walker-sim sweep`: 0 every case has a row, 2 bad input, 3 some cases failed with
an internal error (rerun to retry them), 130 interrupted by Ctrl-C, 143 by SIGTERM (rerun to
resume).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from walker_sim.cli.case_runs import (
    EXIT_INPUT,
    DaskOption,
    WorkersOption,
    exit_on_failures,
    make_executor,
    resolve_workers,
    run_with_progress,
)
from walker_sim.cli.paths import out_folder
from walker_sim.errors import InputError

SUMMARY_FILE = "summary.md"


def register(app: typer.Typer) -> None:
    @app.command("held-out")
    def held_out(
        seed: Annotated[
            list[int],
            typer.Option(
                help="Seed of a set (repeat for several; docs/step_adjustment.md uses 2026-2027 "
                "and 2031-2074)."
            ),
        ],
        out: Annotated[Path, typer.Option(help="Output folder (results.csv, cases/, summary.md).")],
        count: Annotated[int, typer.Option(min=1, help="Pushes per seed.")] = 40,
        stepping: Annotated[
            list[str] | None,
            typer.Option(
                metavar="KEY=VALUE",
                help="A controller.step_adjustment setting for the stepping walks only (repeat; "
                "e.g. tilt_clearance=true). The fixed-foothold walks are unchanged and reused.",
            ),
        ] = None,
        controller: Annotated[
            list[str] | None,
            typer.Option(
                metavar="KEY=VALUE",
                help="A controller setting for both walks of every push (repeat; e.g. "
                "zmp_saturation_anti_windup=true, zmp_stiffness_per_s2=8); the laws and the step "
                "adjustment are the set's own.",
            ),
        ] = None,
        force_scale: Annotated[
            list[float] | None,
            typer.Option(
                help="Run every push with its drawn force times this (repeat for several, e.g. "
                "0.95, 1 and 1.05; default 1, the drawn push). With several, the summary adds a "
                "table per scale and the saves and losses that hold at every scale.",
            ),
        ] = None,
        push: Annotated[
            list[str] | None,
            typer.Option(
                metavar="SEED_hNN",
                help="Run only this push of the sets (repeat; e.g. 2080_h13, push 13 of seed "
                "2080, which must be among --seed). The summary covers the chosen pushes.",
            ),
        ] = None,
        workers: WorkersOption = None,
        dask: DaskOption = None,
    ) -> None:
        """Run the held-out push sets of the given seeds with fixed footholds and with stepping.

        Two walks per push, resumable; tabulates what stepping saves and loses.

        walker_sim/analysis/held_out.py; about 4 minutes per 40 pushes on 2 cores.
        """
        from walker_sim.analysis.held_out import (
            draw_pushes,
            held_out_cases,
            parse_controller_options,
            parse_stepping_options,
            select_pushes,
            summary_markdown,
        )
        from walker_sim.sweep.execute import run_cases

        workers = resolve_workers(workers, dask)
        scales = sorted(force_scale or [1.0])
        for flag, values in (("--seed", seed), ("--force-scale", scales)):
            if len(set(values)) != len(values):
                typer.echo(f"error: {flag} repeats a value: {sorted(values)}", err=True)
                raise typer.Exit(EXIT_INPUT)
        try:
            drawn = [p for s in seed for p in draw_pushes(s, count)]
            if push:
                drawn = select_pushes(drawn, push)
            pushes = [p.scaled(f) for f in scales for p in drawn]  # at 1: the drawn push
            options = parse_stepping_options(stepping or [])
            controller_options = parse_controller_options(controller or [])
        except InputError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(EXIT_INPUT) from None
        out_folder(out)
        cases = held_out_cases(pushes, options, controller_options)
        summary = run_with_progress(
            "held-out " + ",".join(str(s) for s in seed),
            out,
            lambda progress: run_cases(
                cases, out, make_executor(workers, dask), progress=progress, heatmaps=False
            ),
        )
        from walker_sim.sweep.results import read_rows

        table = summary_markdown(pushes, read_rows(summary.results_path))
        (out / SUMMARY_FILE).write_text(table, encoding="utf-8")
        typer.echo(table, nl=False)
        typer.echo(
            f"{summary.total} cases: {summary.ran} run, {summary.reused} reused; "
            f"table in {summary.results_path}, summary in {out / SUMMARY_FILE}"
        )
        exit_on_failures(summary)
