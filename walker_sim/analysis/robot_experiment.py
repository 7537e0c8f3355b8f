"""The paper's robot experiment (Sec. IV.B, Figs. 14-15): lateral CoM, CP and ZMP, CPT vs eCPT.

Runs the two shipped scenarios (lawn, eCPS closing the sagittal axis because an open-loop x axis
falls here) with logs, and measures the lateral ZMP variation of each law: the RMS and peak of
the adjusted (applied) ZMP's offset from the reference, and the mean absolute rate of change of the
adjusted and the measured ZMP (how much they oscillate) over the walk.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from walker_sim.logs.reader import Series, read_series
from walker_sim.runner import run_scenario
from walker_sim.scenario import load_scenario
from walker_sim.shipped import shipped_file

SCENARIOS = {
    "cpt": Path("scenarios/walker/paper_robot_cpt_lawn.yaml"),
    "ecpt": Path("scenarios/walker/paper_robot_ecpt_lawn.yaml"),
}


@dataclass(frozen=True)
class LateralZmpVariation:
    law: str
    fell: bool
    rms_adjustment_m: float
    peak_adjustment_m: float
    adjusted_rate_m_s: float
    measured_rate_m_s: float
    rms_cp_error_m: float


def lateral_variation(law: str, zmp: Series, cp: Series, fell: bool) -> LateralZmpVariation:
    t = zmp.t_s
    applied, ref, measured = zmp["applied_y_m"], zmp["ref_y_m"], zmp["measured_y_m"]
    offset = applied - ref
    dt = np.diff(t)
    return LateralZmpVariation(
        law=law,
        fell=fell,
        rms_adjustment_m=float(np.sqrt(np.mean(offset**2))),
        peak_adjustment_m=float(np.abs(offset).max()),
        adjusted_rate_m_s=float(np.mean(np.abs(np.diff(applied)) / dt)),
        measured_rate_m_s=float(np.mean(np.abs(np.diff(measured)) / dt)),
        rms_cp_error_m=float(np.sqrt(np.mean((cp["true_y_m"] - cp["ref_y_m"]) ** 2))),
    )


def run_robot_experiment(out_dir: Path, root: Path = Path(".")) -> list[LateralZmpVariation]:
    """Run both scenarios (logs in `out_dir`), plot Figs. 14-15, return the measured variation."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir.mkdir(parents=True, exist_ok=True)
    results = []
    fig, axes = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for ax, (law, path) in zip(axes, SCENARIOS.items(), strict=True):
        log = out_dir / f"{path.stem}.mcap"
        outcome, _ = run_scenario(load_scenario(shipped_file(root / path)), log)
        series = read_series(log, {"/com", "/cp", "/zmp"})
        com, cp, zmp = series["/com"], series["/cp"], series["/zmp"]
        results.append(lateral_variation(law, zmp, cp, outcome.fell))
        ax.plot(com.t_s, com["ref_y_m"], "k--", lw=1, label="CoM planned")
        ax.plot(com.t_s, com["est_y_m"], "k", lw=1, label="CoM measured")
        ax.plot(cp.t_s, cp["ref_y_m"], "b--", lw=1, label="CP planned")
        ax.plot(cp.t_s, cp["est_y_m"], "b", lw=1, label="CP measured")
        ax.plot(zmp.t_s, zmp["applied_y_m"], "r", lw=1, label="ZMP adjusted")
        ax.plot(zmp.t_s, zmp["measured_y_m"], "g", lw=0.8, alpha=0.8, label="ZMP measured")
        ax.set_ylabel("y [m]")
        ax.set_title(f"{law.upper()} in y on the lawn (paper Fig. {14 if law == 'cpt' else 15})")
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", fontsize=8, ncol=3)
    axes[1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out_dir / "robot_experiment_y.png", dpi=110)
    plt.close(fig)
    return results


def markdown(results: list[LateralZmpVariation]) -> str:
    lines = [
        "| law in y | fell | RMS ZMP adjustment [m] | peak ZMP adjustment [m] | "
        "adjusted ZMP rate [m/s] | measured ZMP rate [m/s] | RMS lateral CP error [m] |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in results:
        lines.append(
            f"| {r.law} | {r.fell} | {r.rms_adjustment_m:.4f} | {r.peak_adjustment_m:.4f} | "
            f"{r.adjusted_rate_m_s:.3f} | {r.measured_rate_m_s:.3f} | {r.rms_cp_error_m:.4f} |"
        )
    return "\n".join(lines) + "\n"
