"""How late each swing foot carries weight after its planned touchdown.

The plan is a clock: a step's double support begins at its planned touchdown whether the swing
foot is down or not. A foot that is still in the air then leaves the double support with one foot
(the reference ZMP moves onto a foot that carries nothing). On the Walker every swing foot lands
about 0.1 s late, more at faster gaits (docs/gait_envelope.md); this measures it.

A landing is the first tick from the planned touchdown on at which the foot that swung is in
contact (the run's touchdown hysteresis: above 50 N, until below 15 N). A foot already in contact
at its planned touchdown (an early landing) counts 0; one still in the air when the next segment
begins counts the time until then (at least that late); a run that ends first does not count it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field


@dataclass
class TouchdownDelays:
    """Delays [s] of the landings seen so far; feed it every control tick."""

    delays_s: list[float] = field(default_factory=list)
    _swing_foot: int = -1  # the foot that swung in the current segment (-1: none yet)
    _pending_foot: int = -1  # the foot whose landing is awaited (-1: none)
    _planned_s: float = 0.0  # its planned touchdown [s]

    def segment_began(self, time_s: float, previous_was_step: bool) -> None:
        """A new segment begins at `time_s`: the planned touchdown of the previous step's swing
        foot, if the previous segment was a step whose foot swung."""
        if self._pending_foot >= 0:
            # Still not down a whole segment later: at least this late.
            self.delays_s.append(time_s - self._planned_s)
            self._pending_foot = -1
        if previous_was_step and self._swing_foot >= 0:
            self._pending_foot = self._swing_foot
            self._planned_s = time_s
        self._swing_foot = -1

    def tick(self, time_s: float, swing_foot: int, in_contact: Sequence[bool]) -> None:
        """One tick: `swing_foot` as the gait reference has it (-1 in double support), and
        whether each foot (left, right) is in contact after this tick's touchdown check."""
        if swing_foot >= 0:
            self._swing_foot = swing_foot
        foot = self._pending_foot
        if foot >= 0 and foot != swing_foot and in_contact[foot]:
            self.delays_s.append(time_s - self._planned_s)
            self._pending_foot = -1
        elif foot >= 0 and foot == swing_foot:
            self._pending_foot = -1  # it swings again (a re-planned walk): no landing to time
