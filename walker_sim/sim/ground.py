"""Ground contact presets: ``rigid`` and ``lawn``, optionally uneven.

MuJoCo contacts are soft: a contact is a spring-damper whose stiffness comes from ``solref`` (time
constant and damping ratio) and whose impedance ramps from ``solimp`` d0 to d_width over a
penetration of ``solimp`` width. The floor geom gets ``priority`` above the robot's geoms, so its
solref, solimp and friction (not a mix with the foot's) decide the contact.

The standing sinkage quoted for each preset is the mean depth of the two sole centres below the
ground after 2 s of standing in ``walk_ready`` with the servos holding the keyframe (46 kg Walker,
1 ms implicitfast); ``tests/test_scene.py`` re-measures it and fails if it drifts out of the quoted
band.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

import numpy as np

from walker_sim.errors import InputError

GroundKind = Literal["rigid", "lawn"]
GROUND_KINDS: tuple[GroundKind, ...] = ("rigid", "lawn")


@dataclass(frozen=True)
class GroundParams:
    """Contact parameters of the floor.

    Attributes:
        kind: preset name.
        solref_timeconst_s: contact spring time constant [s]; larger is softer (sinkage grows
            roughly with its square). MuJoCo's default is 0.02.
        solref_dampratio: contact damping ratio; 1 is critical damping, above 1 over-damped.
        solimp: (d0, d_width, width [m], midpoint, power): the constraint impedance ramps from d0
            at zero penetration to d_width at ``width`` of penetration; a wider ramp is softer.
        friction: (sliding, torsional [m], rolling [m]) coefficients of the floor.
        roughness_m: peak-to-peak height [m] of a seeded random heightfield; 0 gives a flat plane.
        roughness_cell_m: horizontal size of one heightfield cell [m]; the field is smoothed over
            a few cells, so bumps are a few cells wide.
        extent_m: half side of the square heightfield [m] around the origin; beyond it there is
            no ground.
        seed: seed of the heightfield (only used when ``roughness_m > 0``).
        standing_sinkage_m: measured standing sinkage of the 46 kg Walker (see the module doc).
    """

    kind: GroundKind
    solref_timeconst_s: float
    solref_dampratio: float
    solimp: tuple[float, float, float, float, float]
    friction: tuple[float, float, float]
    roughness_m: float = 0.0
    roughness_cell_m: float = 0.05
    extent_m: float = 5.0
    seed: int = 0
    standing_sinkage_m: float = 0.0

    @property
    def is_flat(self) -> bool:
        return self.roughness_m == 0.0


# Rigid: MuJoCo's defaults (solref 0.02 s, solimp 0.9 0.95 0.001). Still slightly soft.
RIGID = GroundParams(
    kind="rigid",
    solref_timeconst_s=0.02,
    solref_dampratio=1.0,
    solimp=(0.9, 0.95, 0.001, 0.5, 2.0),
    friction=(1.0, 0.005, 0.0001),
    standing_sinkage_m=0.00044,
)

# Lawn: softer, over-damped, higher friction. MuJoCo's contact stiffness goes as
# 1 / (timeconst * dampratio)^2 and its damping as 1 / timeconst, so 0.025 s at ratio 2 sinks as
# far as 0.05 s at ratio 1 (WALKING_NOTES: about 4 mm with solimp width 0.01; beyond about 20 mm
# the robot fell) but damps twice as hard: grass and soil dissipate, and a foot standing alone
# on it rocked half as much (single-support pelvis tilt swing 0.024 rad against 0.053 rad).
LAWN = GroundParams(
    kind="lawn",
    solref_timeconst_s=0.025,
    solref_dampratio=2.0,
    solimp=(0.9, 0.95, 0.01, 0.5, 2.0),
    friction=(1.2, 0.01, 0.0002),
    standing_sinkage_m=0.0047,
)

_PRESETS: dict[str, GroundParams] = {"rigid": RIGID, "lawn": LAWN}


def ground_preset(kind: str, roughness_m: float = 0.0, seed: int = 0) -> GroundParams:
    """The preset ``kind`` (``rigid`` or ``lawn``), optionally uneven by ``roughness_m`` [m]."""
    if kind not in _PRESETS:
        raise InputError(f"unknown ground {kind!r}; valid grounds: {', '.join(_PRESETS)}")
    if not (np.isfinite(roughness_m) and 0.0 <= roughness_m <= 0.03):
        raise InputError(f"ground roughness_m must be in [0, 0.03] m, got {roughness_m!r}")
    return replace(_PRESETS[kind], roughness_m=float(roughness_m), seed=int(seed))


def heightfield_samples(params: GroundParams) -> np.ndarray:
    """Normalised heights in [0, 1], shape (n, n), row-major from -y to +y (MuJoCo's layout).

    White noise from ``params.seed`` smoothed by a separable 5-cell box filter (applied twice), so
    bumps are about ``4 * roughness_cell_m`` wide; scaled to the full [0, 1] range, so the heights
    span exactly ``roughness_m`` peak to peak.
    """
    n = 2 * int(round(params.extent_m / params.roughness_cell_m)) + 1
    rng = np.random.default_rng(params.seed)
    field = rng.standard_normal((n, n))
    kernel = np.ones(5) / 5.0
    for _ in range(2):
        for axis in (0, 1):
            field = np.apply_along_axis(np.convolve, axis, field, kernel, mode="same")
    field -= field.min()
    return field / field.max()
