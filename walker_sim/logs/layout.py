"""The Foxglove layout shipped with walker_sim, and its fit to one log.

``walker_sim/data/foxglove_layout.json`` is a layout as Foxglove exports it (``configById`` plus a
mosaic ``layout`` tree; Foxglove: Layouts, Import from file): a 3D panel that follows the
``pelvis`` frame, a plot of x and one of y with CoM, CP and ZMP from the ``/com``, ``/cp`` and
``/zmp`` JSON topics (support-polygon extent from a user script on ``/support``), and a log panel
on ``/log``. Edit it in Foxglove and export it over the file to change it.

:func:`layout_for_log` fits it to a log: without ``/tf`` (a LIPM run) the 3D panel stays in the
world frame, and plot series whose fields the log does not have are switched off.
"""

from __future__ import annotations

import copy
import json
from importlib import resources
from pathlib import Path
from typing import Any

from walker_sim.errors import InputError
from walker_sim.logs.foxglove_scene import TF_TOPIC, WORLD_FRAME

LAYOUT_RESOURCE = "foxglove_layout.json"
#: Plot series read from the outputs of the layout's user scripts, not from the log.
SCRIPT_TOPIC_PREFIX = "/foxglove_script/"


def load_layout() -> dict[str, Any]:
    """The shipped layout, as a fresh dict."""
    text = resources.files("walker_sim").joinpath("data", LAYOUT_RESOURCE).read_text("utf-8")
    layout: dict[str, Any] = json.loads(text)
    return layout


def layout_for_log(
    layout: dict[str, Any], topics: set[str], json_fields: dict[str, set[str]]
) -> dict[str, Any]:
    """A copy of `layout` fitted to a log with `topics` and these JSON fields per topic."""
    fitted = copy.deepcopy(layout)
    for panel_id, config in fitted["configById"].items():
        if panel_id.startswith("3D!") and TF_TOPIC not in topics:
            config["followTf"] = WORLD_FRAME
            config["followMode"] = "follow-none"
        if panel_id.startswith("Plot!"):
            for series in config.get("paths", []):
                topic, _, name = str(series["value"]).partition(".")
                if topic.startswith(SCRIPT_TOPIC_PREFIX):
                    continue
                if name not in json_fields.get(topic, set()):
                    series["enabled"] = False
    return fitted


def default_layout_path(log_path: Path) -> Path:
    """Where ``walker-sim log layout LOG`` writes: ``run.mcap`` -> ``run.layout.json``."""
    return log_path.with_suffix(".layout.json")


def write_layout(layout: dict[str, Any], out_path: Path) -> None:
    """Write `layout` as indented JSON (the folder must exist)."""
    try:
        out_path.write_text(json.dumps(layout, indent=2) + "\n", encoding="utf-8")
    except OSError as exc:
        raise InputError(f"{out_path}: cannot write the layout: {exc.strerror}") from exc
