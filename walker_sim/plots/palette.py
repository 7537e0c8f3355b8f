"""One colour per logged quantity, shared by the PNG figures and the Foxglove markers.

Okabe-Ito colours (distinguishable with the common colour-vision deficiencies), as RGB in [0, 1].
A planned (reference) quantity has its measured counterpart's colour; figures draw it dashed and
the 3D view draws it translucent.
"""

from __future__ import annotations

from typing import Final

RGB = tuple[float, float, float]

COM_RGB: Final[RGB] = (0.0, 0.447, 0.698)  # blue
CP_RGB: Final[RGB] = (0.0, 0.620, 0.451)  # bluish green
ZMP_DESIRED_RGB: Final[RGB] = (0.902, 0.624, 0.0)  # orange
ZMP_APPLIED_RGB: Final[RGB] = (0.835, 0.369, 0.0)  # vermillion
ZMP_MEASURED_RGB: Final[RGB] = (0.800, 0.475, 0.655)  # reddish purple
SUPPORT_EDGE_RGB: Final[RGB] = (0.941, 0.894, 0.259)  # yellow, on the 3D view's grey floor
SUPPORT_EDGE_PLOT_RGB: Final[RGB] = (0.35, 0.35, 0.35)  # grey, on the figures' white paper
FOOTPRINT_RGB: Final[RGB] = (0.95, 0.95, 0.95)  # near white in 3D
FOOTPRINT_PLOT_RGB: Final[RGB] = (0.55, 0.55, 0.55)
PUSH_RGB: Final[RGB] = (0.85, 0.10, 0.10)  # red
PUSH_SPAN_RGB: Final[RGB] = (0.95, 0.80, 0.80)  # shading of a push interval in figures
