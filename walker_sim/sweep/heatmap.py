"""Push-recovery maps: per controller, the largest survived impulse per direction × onset phase.

One PNG per controller; one panel per (gait, ground, push step, push duration) of the grid. A
cell holds the largest |F| T [N s] among its cases that did not fall (over the force axis), 0 if
none survived. Survival need not be monotone in the force, so a weaker push of the same cell may
have fallen (the push table's "largest below which every push survived" would be lower): such
cells are marked with an ×, and the colour bar says so. Drawn with matplotlib's object API on an
Agg canvas: no pyplot state, no backend change.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.image import AxesImage

from walker_sim.sweep.spec import BASE_GAIT

PanelKey = tuple[str, str, int, float]
"""(gait, ground, push step, push duration [s])."""

COLORBAR_LABEL = "largest survived impulse [N s]\n(a weaker push may fall)"
WEAKER_FELL_MARK = "×"
#: More directions than this: x labels turned upright, cell values smaller, panels wider.
CROWDED_DIRECTIONS = 10
PANEL_WIDTH_PER_DIRECTION_IN = 0.42
WEAKER_FELL_NOTE = f"{WEAKER_FELL_MARK}: a weaker push of that cell fell"


@dataclass(frozen=True)
class Panel:
    """One panel's cells, indexed (phase, direction)."""

    directions: list[float]
    phases: list[float]
    impulse: np.ndarray
    """Largest survived impulse [N s] (0: none survived)."""
    weaker_fell: np.ndarray
    """True where a push weaker than that impulse fell."""


def _panel(rows: Sequence[Mapping[str, str]]) -> Panel:
    directions = sorted({float(r["direction_deg"]) for r in rows})
    phases = sorted({float(r["phase"]) for r in rows})
    shape = (len(phases), len(directions))
    impulse = np.zeros(shape)
    weakest_fall = np.full(shape, math.inf)
    for r in rows:
        cell = (phases.index(float(r["phase"])), directions.index(float(r["direction_deg"])))
        value = float(r["impulse_n_s"])
        if r["fell"] == "true":
            weakest_fall[cell] = min(weakest_fall[cell], value)
        else:
            impulse[cell] = max(impulse[cell], value)
    return Panel(directions, phases, impulse, weakest_fall < impulse)


def survived_impulse_map(rows: Sequence[Mapping[str, str]]) -> dict[str, dict[PanelKey, Panel]]:
    """controller → (gait, ground, step, duration) → its panel."""
    by_panel: dict[tuple[str, PanelKey], list[Mapping[str, str]]] = {}
    for row in rows:
        key = (row["gait"], row["ground"], int(row["step"]), float(row["duration_s"]))
        by_panel.setdefault((row["controller"], key), []).append(row)
    out: dict[str, dict[PanelKey, Panel]] = {}
    for (controller, key), panel_rows in sorted(by_panel.items()):
        out.setdefault(controller, {})[key] = _panel(panel_rows)
    return out


def _draw_panel(ax: Axes, key: PanelKey, panel: Panel, vmax: float) -> AxesImage:
    gait, ground, step, duration = key
    image = ax.imshow(
        panel.impulse, origin="lower", aspect="auto", vmin=0.0, vmax=vmax, cmap="viridis"
    )
    ax.set_xticks(range(len(panel.directions)), [f"{d:g}" for d in panel.directions])
    crowded = len(panel.directions) > CROWDED_DIRECTIONS
    if crowded:  # 20 directions of 18 deg overlapped their labels
        ax.tick_params(axis="x", labelrotation=90, labelsize=8)
    ax.set_yticks(range(len(panel.phases)), [f"{p:g}" for p in panel.phases])
    ax.set_xlabel("push direction [deg] (0 = forward, 90 = left)")
    ax.set_ylabel("onset phase of single support")
    where = f"gait {gait}, " if gait != BASE_GAIT else ""
    where += f"{ground}, " if ground else ""
    ax.set_title(f"{where}step {step}, {duration:g} s push", fontsize=10)
    for (i, j), value in np.ndenumerate(panel.impulse):
        color = "black" if value > 0.6 * vmax else "white"
        ax.text(
            j,
            i,
            f"{value:.3g}",
            ha="center",
            va="center",
            fontsize=6 if crowded else 8,
            color=color,
        )
        if panel.weaker_fell[i, j]:
            ax.text(
                j + 0.45, i + 0.45, WEAKER_FELL_MARK, ha="right", va="top", fontsize=9, color="red"
            )
    return image


def heatmap_figure(controller: str, panels: Mapping[PanelKey, Panel], vmax: float) -> Figure:
    """The figure of one controller's panels, on an Agg canvas."""
    n = len(panels)
    cols = min(n, 3)
    rows_n = math.ceil(n / cols)
    directions = max(len(p.directions) for p in panels.values()) if panels else 1
    panel_width = max(4.8, PANEL_WIDTH_PER_DIRECTION_IN * directions + 1.5)
    fig = Figure(figsize=(panel_width * cols, 3.8 * rows_n), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows_n, cols, squeeze=False)
    image = None
    for ax, (key, panel) in zip(axes.flat, sorted(panels.items()), strict=False):
        image = _draw_panel(ax, key, panel, vmax)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    if image is not None:
        fig.colorbar(image, ax=axes, label=COLORBAR_LABEL)
    title = f"Push recovery: controller {controller}"
    if any(p.weaker_fell.any() for p in panels.values()):
        title += f"\n{WEAKER_FELL_NOTE}"
    fig.suptitle(title)
    return fig


def write_heatmaps(rows: Sequence[Mapping[str, str]], out_dir: Path) -> list[Path]:
    """Write ``heatmap_<controller>.png`` files into `out_dir`; returns their paths."""
    maps = survived_impulse_map(rows)
    if not maps:
        return []
    vmax = max(
        (float(p.impulse.max()) for panels in maps.values() for p in panels.values()), default=0
    )
    vmax = vmax if vmax > 0 else 1.0
    paths = []
    for controller, panels in maps.items():
        path = out_dir / f"heatmap_{controller}.png"
        heatmap_figure(controller, panels, vmax).savefig(path, dpi=100)
        paths.append(path)
    return paths
