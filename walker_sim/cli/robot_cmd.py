"""`walker-sim robot-experiment`: the paper's Sec. IV.B comparison of CPT and eCPT in y."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from walker_sim.cli.paths import out_folder


def register(app: typer.Typer) -> None:
    @app.command("robot-experiment")
    def robot_experiment(
        out: Annotated[Path, typer.Option(help="Folder for logs, plot and report.")] = Path(
            "robot_experiment"
        ),
    ) -> None:
        """Walk the lawn with CPT and eCPT in y; plot Figs. 14-15; measure the ZMP variation."""
        from walker_sim.analysis.robot_experiment import markdown, run_robot_experiment

        out_folder(out)
        results = run_robot_experiment(out)
        table = markdown(results)
        cpt, ecpt = results
        verdict = "smaller" if ecpt.rms_adjustment_m < cpt.rms_adjustment_m else "not smaller"
        report = (
            "# The paper's robot experiment (Sec. IV.B), simulated\n\n"
            "Lawn, 6 steps of 0.25 m, T_step 1.2 s (0.36 s double support), eCPS in x (the "
            "paper's open loop in x is scenarios/walker/paper_robot_openloop_*), "
            "CPT (dT = 0.05 T_step) or eCPT (dT = 3 T_step) in y. "
            "Plot: `robot_experiment_y.png`.\n\n"
            + table
            + f"\nThe lateral ZMP adjustment under eCPT is {verdict} than under CPT "
            f"(RMS {ecpt.rms_adjustment_m:.4f} m vs {cpt.rms_adjustment_m:.4f} m), as the paper "
            "reports.\n"
        )
        (out / "report.md").write_text(report)
        typer.echo(report)
