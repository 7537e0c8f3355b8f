"""PNG plots of the paper experiment (matplotlib, Agg backend)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from walker_sim.core.footsteps import FootstepPlan  # noqa: E402
from walker_sim.lipm.simulator import LipmResult  # noqa: E402

_COLORS = {"cps": "tab:blue", "cpt": "tab:orange", "ecps": "tab:green", "ecpt": "tab:red"}


def plot_thresholds(results: dict[str, Any], path: Path) -> None:
    """Largest survivable push vs onset phase, per axis and controller, with the ZMP-only bound."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=False)
    for ax, axis in zip(axes, ("x", "y"), strict=True):
        for c in _COLORS:
            rows = [r for r in results["thresholds"] if r["controller"] == c and r["axis"] == axis]
            if not rows:
                continue
            ph = [r["onset_phase"] for r in rows]
            f = [np.nan if r["max_force_n"] is None else r["max_force_n"] for r in rows]
            ax.plot(
                ph,
                f,
                "o-",
                color=_COLORS[c],
                label=c.upper() if c[0] != "e" else "e" + c[1:].upper(),
            )
        for b in results.get("force_bound", []):
            if b["axis"] == axis:
                ax.axhline(b["bound_n"], color="k", ls="--", lw=1, label="bound, any ZMP law")
        ax.set_title(
            f"+{axis} push, {results['config']['push_duration_s']} s, step "
            f"{results['config']['push_step']}"
        )
        ax.set_xlabel("push onset (phase of the step)")
        ax.set_ylabel("largest force captured [N]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _stance_x_range(plan: FootstepPlan, res: LipmResult) -> tuple[np.ndarray, np.ndarray]:
    s = res.series
    assert s is not None
    polys = [p[:, 0] for p in s.support_polygons_xy_m]
    lo = np.array([p.min() for p in polys])[s.support_polygon_index]
    hi = np.array([p.max() for p in polys])[s.support_polygon_index]
    return lo, hi


def plot_paper_cases(
    plan: FootstepPlan, res: LipmResult, cases: list[dict[str, Any]], path: Path
) -> None:
    """x-axis CP, ZMP and support range for the paper's 180 N / 200 N cases."""
    s = res.series
    assert s is not None
    n = len(cases)
    cols = 2
    rows = (n + 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(11, 3.6 * rows), squeeze=False)
    lo, hi = _stance_x_range(plan, res)
    t = s.t_s
    for i, case in enumerate(cases):
        ax = axes[i // cols][i % cols]
        end = len(t) if not case["fell"] else int(round(case["fall_time_s"] / 0.001)) + 1
        win = slice(int(1.6 / 0.001), min(end, int(5.6 / 0.001)))
        ax.fill_between(t[win], lo[win], hi[win], color="0.85", label="support polygon (x)")
        ax.plot(t[win], s.cp_ref_xy_m[win, 0], "k--", lw=1, label="CP planned")
        ax.plot(t[win], s.cp_xy_m[i, win, 0], "b", lw=1.5, label="CP measured")
        ax.plot(
            t[win],
            np.clip(s.zmp_desired_xy_m[i, win, 0], lo[win] - 0.3, hi[win] + 0.3),
            "r:",
            lw=1,
            label="ZMP desired (clipped for view)",
        )
        ax.plot(t[win], s.zmp_applied_xy_m[i, win, 0], "r", lw=1.2, label="ZMP applied")
        k0 = np.nonzero(s.push_force_xy_n[i, :, 0])[0]
        if k0.size:
            ax.axvspan(t[k0[0]], t[k0[-1]], color="gold", alpha=0.3, label="push")
        verdict = (
            "captured"
            if case["captured"]
            else (f"fell at {case['fall_time_s']:.2f} s" if case["fell"] else "not captured")
        )
        ax.set_title(
            f"{case['controller'].upper() if case['controller'][0] != 'e' else 'eCPS'} "
            f"{case['force_n']:.0f} N +x: {verdict}"
        )
        ax.set_xlabel("t [s]")
        ax.set_ylabel("x [m]")
        ax.grid(alpha=0.3)
        if i == 0:
            ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_controllable_region(results: dict[str, Any], path: Path) -> None:
    """Area of the controllable region over the footprint's, vs phase of the step."""
    fig, ax = plt.subplots(figsize=(6, 4))
    laws = dict.fromkeys(r["law"] for r in results["controllable_region"])
    for law in laws:
        rows = [r for r in results["controllable_region"] if r["law"] == law]
        ax.plot(
            [r["phase"] for r in rows],
            [r["area_ratio"] for r in rows],
            marker="o",
            ms=3,
            label=law,
            color=_COLORS.get(rows[0]["controller"], "0.4")
            if rows[0]["form"] == "exact"
            else "0.5",
            ls="-" if rows[0]["form"] == "exact" else ":",
        )
    ax.set_xlabel("phase of the step")
    ax.set_ylabel("area(S) / area(S_f)")
    ax.set_ylim(-0.02, 1.05)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_zmp_effort(effort: dict[str, LipmResult], rows: list[dict[str, Any]], path: Path) -> None:
    """Applied ZMP offset from the reference for the push every controller survives."""
    fig, axes = plt.subplots(1, len(effort), figsize=(5.5 * len(effort), 3.8), squeeze=False)
    for ax, (axis, res) in zip(axes[0], effort.items(), strict=True):
        s = res.series
        assert s is not None
        a = 0 if axis == "x" else 1
        laws = [r["controller"] for r in rows if r["axis"] == axis]
        force = next(r["force_n"] for r in rows if r["axis"] == axis)
        for i, c in enumerate(laws):
            ax.plot(
                s.t_s,
                s.zmp_applied_xy_m[i, :, a] - s.zmp_ref_xy_m[:, a],
                color=_COLORS[c],
                lw=1,
                label=c,
            )
        ax.set_title(f"applied ZMP offset, {force:.0f} N +{axis} push")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"p_{axis} - p_ref,{axis} [m]")
        ax.set_xlim(2.0, 9.6)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_plots(results: dict[str, Any], series: dict[str, Any], out_dir: Path) -> list[str]:
    """All plots into ``out_dir``; returns the file names."""
    names = []
    plot_thresholds(results, out_dir / "thresholds.png")
    names.append("thresholds.png")
    plot_paper_cases(
        series["plan"], series["paper_cases"], series["case_list"], out_dir / "paper_cases.png"
    )
    names.append("paper_cases.png")
    plot_controllable_region(results, out_dir / "controllable_region.png")
    names.append("controllable_region.png")
    if series.get("effort"):
        plot_zmp_effort(series["effort"], results["zmp_effort"], out_dir / "zmp_effort.png")
        names.append("zmp_effort.png")
    return names
