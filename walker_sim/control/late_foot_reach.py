"""A late foot keeps reaching down for the ground after its swing has ended.

The whole-body IK runs on its own (reference) configuration, in which the pelvis is upright and the
stance sole flat on the ground. When the real robot leans, a swing foot whose reference has come
down to the ground can still hang above it: traced walks had the sole 1-3 cm up for 0.1-0.27 s
after the end of its swing (docs/step_adjustment.md, "A late foot reaches down"). IHMC's swing
trajectories end with the foot still moving down (``SwingTrajectoryParameters``' desired
touchdown velocity, -0.3 m/s in its iCub parameters), so that a late foot keeps going down until
touchdown is detected. This does the same for a position-controlled robot whose swing reference
ends at rest on the ground: after the swing's end, the foot's IK target goes below the ground at
``speed_m_s`` (at most ``max_depth_m``) until the foot is down, and then comes back to the ground
over ``release_s``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from walker_sim.errors import InputError


@dataclass(frozen=True)
class LateFootReachParams:
    speed_m_s: float = 0.2
    max_depth_m: float = 0.04
    release_s: float = 0.2
    # Reach only for a landing whose measured CP, when its swing ends, lies beyond the other
    # sole's centre on the side away from the landing foot (the robot falls over its stance foot,
    # away from the late foot); other late feet are left as without the reach.
    only_falling_away: bool = False

    def __post_init__(self) -> None:
        for name in ("speed_m_s", "max_depth_m", "release_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise InputError(
                    f"LateFootReachParams.{name} = {value!r} is invalid: expected a finite "
                    "number > 0"
                )


_IDLE, _REACHING, _RELEASING = 0, 1, 2


class LateFootReach:
    """Per foot: how far below the ground its stance target goes [m] (0 when on time)."""

    def __init__(self, params: LateFootReachParams, period_s: float) -> None:
        self.params = params
        self._step_m = params.speed_m_s * period_s
        self._period_s = period_s
        self.depth_m = [0.0, 0.0]
        self._state = [_IDLE, _IDLE]
        self._release_rate_m = [0.0, 0.0]
        self._segment = -1

    def update(
        self,
        segment_index: int,
        landing_foot: int,
        swing_foot: int,
        down: tuple[bool, bool],
        falling_away: bool = True,
    ) -> None:
        """One control tick. ``landing_foot``: the foot whose swing has just ended and which now
        stands on the segment's new foothold (-1 if none: single support, initial stand);
        ``swing_foot``: the foot in the air (-1 if none); ``down``: whether each foot is on the
        ground (the step adjuster's contact test); ``falling_away``: whether the measured CP lies
        beyond the other sole's centre, away from ``landing_foot`` (used with
        ``only_falling_away``)."""
        new_segment = segment_index != self._segment
        self._segment = segment_index
        for foot in range(2):
            if foot == swing_foot:
                self._state[foot] = _IDLE
                self.depth_m[foot] = 0.0
                continue
            state = self._state[foot]
            if foot == landing_foot and new_segment:
                # Its swing has just ended: late if it is not down yet (and, with
                # only_falling_away, it reaches only while the robot falls away from it).
                gated_out = self.params.only_falling_away and not falling_away
                state = _IDLE if down[foot] or gated_out else _REACHING
            if state == _REACHING:
                if down[foot]:
                    state = _RELEASING
                    self._release_rate_m[foot] = (
                        self.depth_m[foot] * self._period_s / self.params.release_s
                    )
                else:
                    self.depth_m[foot] = min(
                        self.depth_m[foot] + self._step_m, self.params.max_depth_m
                    )
            if state == _RELEASING:
                self.depth_m[foot] = max(self.depth_m[foot] - self._release_rate_m[foot], 0.0)
                if self.depth_m[foot] == 0.0:
                    state = _IDLE
            self._state[foot] = state
