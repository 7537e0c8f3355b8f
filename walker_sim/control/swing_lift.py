"""A swing foot carried down by a leaning robot is lifted back toward its reference height.

The whole-body IK runs on its own (reference) configuration, in which the pelvis is upright and the
stance sole flat on the ground. When the real robot leans (its stance ankle gives under the
servo's finite stiffness, or its stance sole rolls onto an edge), the swing leg, at the IK's joint
angles, carries the swing foot down with it. In four of the held-out walks that stepping lost
against fixed footholds, the swing foot struck the ground in mid swing, 2-5 cm before its
re-planned reference came down (docs/step_adjustment.md, "A swing foot lifted by its shortfall").

The lift raises the swing foot's IK target by the measured shortfall of its sole below the
reference, times a gain, one-sided and fading out as the reference comes down::

    lift = min(max(k (z_ref - z_sole), 0), lift_max) * min(1, z_ref / z_clear)

``z_sole`` is the estimated height of the swing sole's lowest corner above the stance sole's
lowest corner (IMU and joint encoders), ``z_ref`` the reference's height of the sole above the
ground, and ``z_clear`` the clearance of a re-planned swing (60 % of the swing height). A foot
that follows its target with a steady shortfall d is left d / (1 + k) short. A foot above its
reference is never pushed down: the two-sided corrections of the swing target for the lean
tried at stops 38 and 39 fed back through the lean they corrected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from walker_sim.errors import InputError


@dataclass(frozen=True)
class SwingLiftParams:
    gain: float = 2.0
    max_m: float = 0.05

    def __post_init__(self) -> None:
        for name in ("gain", "max_m"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise InputError(
                    f"SwingLiftParams.{name} = {value!r} is invalid: expected a finite number > 0"
                )


def swing_lift_m(
    params: SwingLiftParams,
    reference_height_m: float,
    sole_height_m: float,
    clearance_m: float,
) -> float:
    """How far [m] to raise the swing foot's IK target above its reference (module docstring):
    ``reference_height_m`` and ``sole_height_m`` are z_ref and z_sole, ``clearance_m`` z_clear."""
    if reference_height_m <= 0.0:
        return 0.0
    lift = min(max(params.gain * (reference_height_m - sole_height_m), 0.0), params.max_m)
    return lift * min(1.0, reference_height_m / clearance_m)
