"""Push-recovery maps: per controller, the largest survived impulse per direction × onset phase.

One PNG per controller; one panel per (gait, ground, push step, push duration) of the grid. A
cell holds the largest |F| T [N s] among its cases that did not fall (over the force axis), 0 if
none survived. Drawn with matplotlib's object API on an Agg canvas: no pyplot state, no backend
change.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from walker_sim.sweep.spec import BASE_GAIT

PanelKey = tuple[str, str, int, float]


def survived_impulse_map(
    rows: Sequence[Mapping[str, str]],
) -> dict[str, dict[PanelKey, tuple[list[float], list[float], np.ndarray]]]:
    """controller → (gait, ground, step, duration) → (directions, phases, impulse [N s] (phase,
    dir))."""
    out: dict[str, dict[PanelKey, tuple[list[float], list[float], np.ndarray]]] = {}
    by_panel: dict[tuple[str, PanelKey], list[Mapping[str, str]]] = {}
    for row in rows:
        key = (row["gait"], row["ground"], int(row["step"]), float(row["duration_s"]))
        by_panel.setdefault((row["controller"], key), []).append(row)
    for (controller, key), panel_rows in sorted(by_panel.items()):
        directions = sorted({float(r["direction_deg"]) for r in panel_rows})
        phases = sorted({float(r["phase"]) for r in panel_rows})
        grid = np.zeros((len(phases), len(directions)))
        for r in panel_rows:
            if r["fell"] == "true":
                continue
            i = phases.index(float(r["phase"]))
            j = directions.index(float(r["direction_deg"]))
            grid[i, j] = max(grid[i, j], float(r["impulse_n_s"]))
        out.setdefault(controller, {})[key] = (directions, phases, grid)
    return out


def write_heatmaps(rows: Sequence[Mapping[str, str]], out_dir: Path) -> list[Path]:
    """Write ``heatmap_<controller>.png`` files into `out_dir`; returns their paths."""
    maps = survived_impulse_map(rows)
    if not maps:
        return []
    vmax = max(
        (float(g.max()) for panels in maps.values() for _, _, g in panels.values()), default=0
    )
    vmax = vmax if vmax > 0 else 1.0
    paths = []
    for controller, panels in maps.items():
        n = len(panels)
        cols = min(n, 3)
        rows_n = math.ceil(n / cols)
        fig = Figure(figsize=(4.8 * cols, 3.8 * rows_n), layout="constrained")
        FigureCanvasAgg(fig)
        axes = fig.subplots(rows_n, cols, squeeze=False)
        image = None
        for ax, ((gait, ground, step, duration), (dirs, phases, grid)) in zip(
            axes.flat, sorted(panels.items()), strict=False
        ):
            image = ax.imshow(
                grid, origin="lower", aspect="auto", vmin=0.0, vmax=vmax, cmap="viridis"
            )
            ax.set_xticks(range(len(dirs)), [f"{d:g}" for d in dirs])
            ax.set_yticks(range(len(phases)), [f"{p:g}" for p in phases])
            ax.set_xlabel("push direction [deg] (0 = forward, 90 = left)")
            ax.set_ylabel("onset phase of single support")
            where = f"gait {gait}, " if gait != BASE_GAIT else ""
            where += f"{ground}, " if ground else ""
            ax.set_title(f"{where}step {step}, {duration:g} s push", fontsize=10)
            for i in range(grid.shape[0]):
                for j in range(grid.shape[1]):
                    value = grid[i, j]
                    color = "black" if value > 0.6 * vmax else "white"
                    ax.text(j, i, f"{value:.3g}", ha="center", va="center", fontsize=8, color=color)
        for ax in list(axes.flat)[n:]:
            ax.set_visible(False)
        if image is not None:
            fig.colorbar(image, ax=axes, label="largest survived impulse [N s]")
        fig.suptitle(f"Push recovery: controller {controller}")
        path = out_dir / f"heatmap_{controller}.png"
        fig.savefig(path, dpi=100)
        paths.append(path)
    return paths
