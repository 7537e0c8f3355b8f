"""`walker-sim bench`: the walking stack against bare MuJoCo (walker_sim.bench), and the LIPM."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any

import typer

from walker_sim.errors import InputError
from walker_sim.shipped import shipped_file

EXIT_INPUT = 2
WALKER_SCENARIOS = (
    Path("scenarios/walker/nominal_ecps_lawn.yaml"),
    Path("scenarios/walker/nominal_ecps_rigid.yaml"),
)
LIPM_SCENARIO = Path("scenarios/lipm/nominal_ecps.yaml")


def _default_scenario() -> Path:
    for path in WALKER_SCENARIOS:
        found = shipped_file(path)
        if found.exists():
            return found
    return WALKER_SCENARIOS[-1]


def register(app: typer.Typer) -> None:
    @app.command()
    def bench(
        scenario: Annotated[
            Path | None,
            typer.Argument(help="A model: walker scenario (default: nominal_ecps_lawn or _rigid)."),
        ] = None,
        json_path: Annotated[
            Path | None, typer.Option("--json", help="Also write the figures to this JSON file.")
        ] = None,
        repeats: Annotated[
            int, typer.Option(help="Repetitions (the median is reported; two may be disturbed).")
        ] = 5,
        duration: Annotated[
            float | None, typer.Option(help="Simulated seconds per repetition (default: all).")
        ] = None,
        lipm: Annotated[
            Path | None,
            typer.Option(help="LIPM scenario for the LIPM section (default: if it exists)."),
        ] = None,
        lipm_cases: Annotated[int, typer.Option(help="Cases in the LIPM batch.")] = 10_000,
    ) -> None:
        """Ticks per second of bare MuJoCo, the full stack, and the stack with logging."""
        from rich.console import Console
        from rich.table import Table

        from walker_sim.bench.full_stack import bench_full_stack
        from walker_sim.bench.lipm_bench import bench_lipm
        from walker_sim.scenario import load_scenario

        console = Console()
        path = scenario if scenario is not None else _default_scenario()
        lipm_path = lipm
        if lipm_path is None and (shipped_lipm := shipped_file(LIPM_SCENARIO)).exists():
            lipm_path = shipped_lipm
        try:
            loaded = load_scenario(path)
            loaded_lipm = load_scenario(lipm_path) if lipm_path is not None else None
            console.print(
                f"benchmarking {path}: {repeats} repetitions"
                + (f" of {duration:g} s" if duration is not None else "")
            )
            result = bench_full_stack(loaded, repeats=repeats, duration_s=duration)
            lipm_result = (
                bench_lipm(loaded_lipm, repeats=repeats, batch_cases=lipm_cases)
                if loaded_lipm is not None
                else None
            )
        except InputError as exc:
            typer.echo(f"error: {exc}", err=True)
            raise typer.Exit(EXIT_INPUT) from None

        table = Table(
            title=f"{result.scenario_name} on {result.ground}: "
            f"{result.simulated_s:.3f} s simulated, {result.ticks} ticks of "
            f"{result.control_period_s * 1e3:g} ms, "
            f"{result.physics_steps_per_tick} physics step(s) per tick"
            + ("" if result.ik_every_ticks == 1 else f", IK every {result.ik_every_ticks} ticks")
        )
        for column in ("", "ticks/s", "µs/tick", "rate / bare"):
            table.add_column(column, justify="right" if column else "left")
        for label, rate in (
            ("(a) bare MuJoCo", result.bare_ticks_per_s),
            ("(b) full stack", result.full_ticks_per_s),
            ("(c) full stack + log", result.logged_ticks_per_s),
        ):
            table.add_row(
                label, f"{rate:,.0f}", f"{1e6 / rate:.1f}", f"{rate / result.bare_ticks_per_s:.3f}"
            )
        console.print(table)
        overhead = 100.0 * (result.full_ticks_per_s / result.logged_ticks_per_s - 1.0)
        console.print(
            f"b/a = {result.ratio_full_vs_bare:.3f}, c/a = {result.ratio_logged_vs_bare:.3f}; "
            f"logging costs {overhead:.1f} % more wall time than (b)"
        )
        stages = Table(title=f"per stage, profiled run of {result.profiled_ticks} ticks")
        for column in ("stage", "median µs/tick", "mean µs/tick"):
            stages.add_column(column, justify="left" if column == "stage" else "right")
        for name, median in result.stages_median_us.items():
            stages.add_row(name, f"{median:.1f}", f"{result.stages_mean_us[name]:.1f}")
        stages.add_row("(rest of the tick)", "", f"{result.unaccounted_us:.1f}")
        stages.add_row("whole tick", "", f"{result.profiled_tick_mean_us:.1f}")
        console.print(stages)
        loop_med, loop_mean = result.in_loop_step_us
        replay_med, replay_mean = result.replayed_step_us
        bare_us = 1e6 / result.bare_ticks_per_s / result.physics_steps_per_tick
        console.print(
            f"mj_step inside (b), one call at a time: {loop_med:.1f} µs median "
            f"({loop_mean:.1f} mean); the same states replayed in a tight loop: "
            f"{replay_med:.1f} µs ({replay_mean:.1f}); bare: {bare_us:.1f} µs per step"
        )
        payload: dict[str, Any] = result.to_json()
        if lipm_result is not None:
            payload["lipm"] = lipm_result.to_json()
            lj = payload["lipm"]
            console.print(
                f"LIPM {lj['scenario']}: one run {lj['single_run_s'] * 1e3:.1f} ms; "
                f"a batch of {lj['batch_cases']:,} pushed walks {lj['batch_s']:.2f} s "
                f"({lj['batch_cases_per_s']:,.0f} cases/s)"
            )
        if json_path is not None:
            json_path.parent.mkdir(parents=True, exist_ok=True)
            json_path.write_text(json.dumps(payload, indent=2, sort_keys=True) + "\n")
            console.print(f"wrote {json_path}")
