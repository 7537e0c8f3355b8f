"""The paper's figures from a run's log, LIPM and full body alike (same topics and fields).

* :func:`axis_figure`: x or y over time of CoM, CP and ZMP with the support polygon's extent
  along that axis and push intervals shaded (Figs. 10-12, 14, 15 of Tian & Zhao).
* :func:`top_view_figure`: footsteps, CoM and CP paths seen from above (Fig. 9).
* :func:`push_zmp_figure`: desired against applied ZMP around each push, interval shaded.

Figures are ``matplotlib.figure.Figure`` objects drawn on the Agg canvas (no pyplot state), so the
library is safe to call from threads and headless. Measured quantities are solid lines, planned
(reference) ones dashed in the same colour (:mod:`walker_sim.plots.palette`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from walker_sim.errors import InputError, LogFileError
from walker_sim.logs.reader import Series, read_log, read_series
from walker_sim.outputs import output_folder
from walker_sim.plots import palette

TOPICS = {"/com", "/cp", "/zmp", "/support"}
AXES = ("x", "y")
AXIS_NAME = {"x": "x (sagittal)", "y": "y (lateral)"}
DPI = 130
WIDE_IN = (11.0, 4.6)  # figure size (width, height) [in] of the time series


@dataclass
class Push:
    """One push from the log's events: interval [s] and force [N] in the world."""

    start_s: float
    end_s: float
    force_n: tuple[float, ...]


@dataclass
class RunLog:
    """What the figures need from one log."""

    path: Path
    name: str
    model: str
    series: dict[str, Series]
    segments: list[tuple[float, str]] = field(default_factory=list)  # (start [s], message)
    pushes: list[Push] = field(default_factory=list)
    fall_s: float | None = None
    truncated: bool = False

    @property
    def end_s(self) -> float:
        return max((float(s.t_s[-1]) for s in self.series.values() if len(s)), default=0.0)


def load_run(path: Path | str) -> RunLog:
    """Read the series and events the figures draw; a cut log gives what it holds.

    Raises LogFileError when the log has none of the /com, /cp, /zmp topics.
    """
    path = Path(path)
    summary = read_log(path)
    series = read_series(path, TOPICS)
    if not {"/com", "/cp", "/zmp"} & set(series):
        raise LogFileError(f"{path}: nothing to plot (no /com, /cp or /zmp messages)")
    run = RunLog(
        path=path,
        name=summary.run.get("scenario_name", path.stem),
        model=summary.run.get("model", "?"),
        series=series,
        truncated=summary.truncated,
    )
    open_push: dict[str, Any] | None = None
    for event in summary.events:
        kind, t_s = event.get("kind"), float(event.get("t_s", 0.0))
        if kind == "segment":
            run.segments.append((t_s, str(event.get("message", ""))))
        elif kind == "push_start":
            open_push = event
        elif kind == "push_end" and open_push is not None:
            run.pushes.append(_push(open_push, t_s))
            open_push = None
        elif kind == "fall":
            run.fall_s = t_s
    if open_push is not None:  # the run ended (fell) during the push
        run.pushes.append(_push(open_push, run.end_s))
    return run


def _push(start: dict[str, Any], end_s: float) -> Push:
    force = start.get("force_n", [])
    return Push(
        start_s=float(start.get("t_s", 0.0)),
        end_s=end_s,
        force_n=tuple(float(f) for f in force) if isinstance(force, list) else (),
    )


def _new_figure(size_in: tuple[float, float]) -> Figure:
    fig = Figure(figsize=size_in, dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def support_extent(support: Series, axis: str) -> tuple[np.ndarray, np.ndarray]:
    """Lowest and highest support-polygon coordinate along `axis` per sample (NaN: none) [m]."""
    polygons = support.lists.get(f"polygon_{axis}_m", [])
    low = np.array([min(p) if p else np.nan for p in polygons], dtype=float)
    high = np.array([max(p) if p else np.nan for p in polygons], dtype=float)
    return low, high


def _shade_pushes(ax: Axes, run: RunLog, label: bool = True) -> None:
    for i, push in enumerate(run.pushes):
        force = ", ".join(f"{f:g}" for f in push.force_n)
        ax.axvspan(
            push.start_s,
            push.end_s,
            color=palette.PUSH_SPAN_RGB,
            alpha=0.6,
            lw=0,
            zorder=1.5,  # over the support band, under the lines
            label=f"push [{force}] N" if label and i == 0 else None,
        )


def _mark_fall(ax: Axes, run: RunLog) -> None:
    if run.fall_s is not None:
        ax.axvline(run.fall_s, color=palette.PUSH_RGB, lw=1.0, ls=":", zorder=1)
        ax.annotate(
            "fall",
            (run.fall_s, 1.0),
            xycoords=("data", "axes fraction"),
            xytext=(-3, -12),
            textcoords="offset points",
            ha="right",
            color=palette.PUSH_RGB,
            fontsize=8,
        )


def _mark_steps(ax: Axes, run: RunLog) -> None:
    for t_s, _ in run.segments[1:]:
        ax.axvline(t_s, color="0.88", lw=0.6, zorder=0)


def _line(
    ax: Axes,
    series: Series | None,
    name: str,
    color: palette.RGB,
    label: str,
    dashed: bool = False,
    width: float = 1.5,
    alpha: float = 1.0,
    zorder: float = 3,
) -> None:
    if series is None or not series.has(name):
        return
    ax.plot(
        series.t_s,
        series[name],
        color=color,
        lw=width,
        ls=(0, (5, 2.5)) if dashed else "-",
        label=label,
        alpha=alpha,
        zorder=zorder,
    )


def support_label(model: str) -> str:
    """What the logged /support polygon is: on the Walker the soles less the controller's ZMP
    margin (where it lets the desired ZMP go), not the soles; on the LIPM the foot itself."""
    return "support polygon (soles less ZMP margin)" if model == "walker" else "support polygon"


def _support_band(ax: Axes, support: Series | None, axis: str, model: str) -> None:
    if support is None or f"polygon_{axis}_m" not in support.lists:
        return
    low, high = support_extent(support, axis)
    ax.fill_between(
        support.t_s,
        low,
        high,
        step="post",
        color="0.93",
        lw=0,
        zorder=1,
        label=support_label(model),
    )
    for edge in (low, high):
        ax.step(support.t_s, edge, where="post", color=palette.SUPPORT_EDGE_PLOT_RGB, lw=0.9)


def _zmp_lines(ax: Axes, zmp: Series | None, axis: str) -> None:
    """Desired ZMP wide and light under the applied one: both show where they coincide."""
    desired, applied = f"desired_{axis}_m", f"applied_{axis}_m"
    _line(ax, zmp, desired, palette.ZMP_DESIRED_RGB, "ZMP desired", width=3.2, alpha=0.55, zorder=2)
    _line(ax, zmp, applied, palette.ZMP_APPLIED_RGB, "ZMP applied", width=1.2, zorder=3)


def axis_figure(run: RunLog, axis: str) -> Figure:
    """CoM, CP and ZMP along `axis` ("x" or "y") over time, over the support polygon's extent."""
    if axis not in AXES:
        raise InputError(f"axis must be one of {AXES}, got {axis!r}")
    s = run.series
    com, cp, zmp = s.get("/com"), s.get("/cp"), s.get("/zmp")
    fig = _new_figure(WIDE_IN)
    ax = fig.add_subplot()
    _mark_steps(ax, run)
    _shade_pushes(ax, run)
    _support_band(ax, s.get("/support"), axis, run.model)
    a = axis
    _zmp_lines(ax, zmp, a)
    _line(
        ax, zmp, f"measured_{a}_m", palette.ZMP_MEASURED_RGB, "ZMP measured", width=0.8, alpha=0.75
    )
    _line(ax, com, f"ref_{a}_m", palette.COM_RGB, "CoM planned", dashed=True)
    _line(ax, com, f"est_{a}_m", palette.COM_RGB, "CoM measured")
    _line(ax, cp, f"ref_{a}_m", palette.CP_RGB, "CP planned", dashed=True)
    _line(ax, cp, f"est_{a}_m", palette.CP_RGB, "CP measured")
    _mark_fall(ax, run)
    _finish_time_axes(ax, run, f"{AXIS_NAME[a]} [m]")
    fig.suptitle(_title(run, f"{AXIS_NAME[a]} of CoM, capture point and ZMP"), fontsize=11)
    return fig


def _finish_time_axes(ax: Axes, run: RunLog, ylabel: str) -> None:
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_xlim(0.0, max(run.end_s, 1e-3))
    ax.grid(True, color="0.9", lw=0.5)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8, frameon=False)


def _title(run: RunLog, what: str) -> str:
    cut = " (log cut short)" if run.truncated else ""
    return f"{run.name} ({run.model}): {what}{cut}"


def footsteps(support: Series) -> list[np.ndarray]:
    """One polygon (n, 2) per single-support segment: the stance foot, mid-segment [m]."""
    xs, ys = support.lists.get("polygon_x_m", []), support.lists.get("polygon_y_m", [])
    segments = support.fields.get("segment")
    double = support.fields.get("double_support")
    if segments is None or not xs:
        return []
    out = []
    for seg in np.unique(segments[np.isfinite(segments)]):
        rows = np.flatnonzero(
            (segments == seg) & ((double == 0) if double is not None else np.True_)
        )
        drawn = [int(r) for r in rows if xs[r]]
        if drawn:
            r = drawn[len(drawn) // 2]
            out.append(np.column_stack([xs[r], ys[r]]))
    return out


def top_view_figure(run: RunLog) -> Figure:
    """Footsteps, CoM and CP (planned and measured) seen from above, equal scales (Fig. 9)."""
    s = run.series
    fig = _new_figure((11.0, 4.8))
    ax = fig.add_subplot()
    support = s.get("/support")
    if support is not None:
        for i, foot in enumerate(footsteps(support)):
            ax.add_patch(
                Polygon(
                    foot,
                    closed=True,
                    facecolor="0.92",
                    edgecolor=palette.FOOTPRINT_PLOT_RGB,
                    lw=1.0,
                    zorder=1,
                    label=(
                        "stance support (sole less ZMP margin)"
                        if run.model == "walker"
                        else "footsteps (stance foot)"
                    )
                    if i == 0
                    else None,
                )
            )
        _stand_polygons(ax, support)
    for topic, color, what in (("/com", palette.COM_RGB, "CoM"), ("/cp", palette.CP_RGB, "CP")):
        series = s.get(topic)
        if series is None:
            continue
        if series.has("ref_x_m"):
            ax.plot(
                series["ref_x_m"],
                series["ref_y_m"],
                color=color,
                ls=(0, (5, 2.5)),
                lw=1.3,
                label=f"{what} planned",
                zorder=3,
            )
        if series.has("est_x_m"):
            ax.plot(
                series["est_x_m"], series["est_y_m"], color=color, lw=1.5, label=f"{what} measured"
            )
    zmp = s.get("/zmp")
    if zmp is not None and zmp.has("applied_x_m"):
        ax.plot(
            zmp["applied_x_m"],
            zmp["applied_y_m"],
            color=palette.ZMP_APPLIED_RGB,
            lw=0.8,
            alpha=0.8,
            label="ZMP applied",
            zorder=2,
        )
    _mark_push_points(ax, run)
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, color="0.9", lw=0.5)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8, frameon=False)
    fig.suptitle(_title(run, "footsteps, CoM and capture point from above"), fontsize=11)
    return fig


def _stand_polygons(ax: Axes, support: Series) -> None:
    """The first and last support polygons (both feet), dashed."""
    xs, ys = support.lists.get("polygon_x_m", []), support.lists.get("polygon_y_m", [])
    rows = [i for i, p in enumerate(xs) if p]
    if not rows:
        return
    for k, (row, what) in enumerate(((rows[0], "initial"), (rows[-1], "final"))):
        if k == 1 and xs[row] == xs[rows[0]] and ys[row] == ys[rows[0]]:
            continue
        ax.add_patch(
            Polygon(
                np.column_stack([xs[row], ys[row]]),
                closed=True,
                fill=False,
                edgecolor=palette.SUPPORT_EDGE_PLOT_RGB,
                ls="--" if k == 0 else ":",
                lw=0.9,
                zorder=1,
                label=f"{what} support polygon",
            )
        )


def _mark_push_points(ax: Axes, run: RunLog) -> None:
    """An arrow at the CoM where each push starts, along the push force."""
    com = run.series.get("/com")
    if com is None or not com.has("est_x_m"):
        return
    for i, push in enumerate(run.pushes):
        k = int(np.searchsorted(com.t_s, push.start_s))
        if k >= len(com) or len(push.force_n) < 2:
            continue
        x, y = float(com["est_x_m"][k]), float(com["est_y_m"][k])
        fx, fy = push.force_n[0], push.force_n[1]
        scale = 0.15 / max(np.hypot(fx, fy), 1e-9)  # a 0.15 m arrow whatever the force
        ax.annotate(
            "",
            xy=(x + fx * scale, y + fy * scale),
            xytext=(x, y),
            arrowprops={"arrowstyle": "-|>", "color": palette.PUSH_RGB, "lw": 1.5},
            zorder=5,
        )
        ax.plot(
            [], [], color=palette.PUSH_RGB, lw=1.5, label="push (at the CoM)" if i == 0 else None
        )


def push_zmp_figure(run: RunLog, margin_s: float = 1.0) -> Figure:
    """Desired against applied ZMP in x and y around the pushes, push interval shaded."""
    if not run.pushes:
        raise InputError(f"{run.path}: the run has no pushes")
    zmp = run.series.get("/zmp")
    support = run.series.get("/support")
    start = max(0.0, min(p.start_s for p in run.pushes) - margin_s)
    end = min(run.end_s, max(p.end_s for p in run.pushes) + margin_s)
    fig = _new_figure((11.0, 6.0))
    axes: Sequence[Axes] = fig.subplots(2, 1, sharex=True)
    for ax, a in zip(axes, AXES, strict=True):
        _shade_pushes(ax, run)
        _support_band(ax, support, a, run.model)
        _zmp_lines(ax, zmp, a)
        _line(ax, zmp, f"ref_{a}_m", (0.3, 0.3, 0.3), "ZMP reference", dashed=True, width=0.9)
        _mark_fall(ax, run)
        ax.set_ylabel(f"{AXIS_NAME[a]} [m]")
        ax.grid(True, color="0.9", lw=0.5)
        if zmp is not None:
            _fit_y(ax, zmp, support, a, start, end)
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    axes[-1].set_xlabel("time [s]")
    axes[-1].set_xlim(start, end)
    fig.suptitle(_title(run, "desired vs applied ZMP around the push"), fontsize=11)
    return fig


def _fit_y(
    ax: Axes, zmp: Series, support: Series | None, axis: str, start_s: float, end_s: float
) -> None:
    """Y limits from what is visible in [start, end], ignoring a diverged desired ZMP's tail."""
    window = (zmp.t_s >= start_s) & (zmp.t_s <= end_s)
    values = [zmp[f"applied_{axis}_m"][window]] if zmp.has(f"applied_{axis}_m") else []
    if support is not None and f"polygon_{axis}_m" in support.lists:
        low, high = support_extent(support, axis)
        inside = (support.t_s >= start_s) & (support.t_s <= end_s)
        values += [low[inside], high[inside]]
    finite = np.concatenate(values) if values else np.array([])
    finite = finite[np.isfinite(finite)]
    if finite.size:
        lo, hi = float(finite.min()), float(finite.max())
        pad = max(0.15 * (hi - lo), 0.02)
        ax.set_ylim(lo - pad, hi + pad)


def write_figures(log_path: Path | str, out_dir: Path) -> list[Path]:
    """All figures for the log as PNG files in `out_dir`: ``<name>_x.png``, ``<name>_y.png``,
    ``<name>_top.png`` and, with pushes, ``<name>_push_zmp.png``."""
    run = load_run(log_path)
    output_folder(out_dir)
    stem = Path(log_path).stem
    figures = [(f"{stem}_{a}.png", axis_figure(run, a)) for a in AXES]
    figures.append((f"{stem}_top.png", top_view_figure(run)))
    if run.pushes:
        figures.append((f"{stem}_push_zmp.png", push_zmp_figure(run)))
    written = []
    for name, fig in figures:
        path = out_dir / name
        try:
            fig.savefig(path)
        except OSError as exc:
            raise InputError(f"{path}: cannot write the figure: {exc.strerror}") from exc
        written.append(path)
    return written
