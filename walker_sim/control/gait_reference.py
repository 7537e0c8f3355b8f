"""Gait reference for the full-body robot: planned CP, reference ZMP, planned CoM, feet.

Built on the footstep plan of :mod:`walker_sim.core.footsteps`. Within a segment of constant
reference ZMP p the planned CoM and CP follow the LIPM in closed form (eqs. 5-7):
ξ(τ) = p + e^{ωτ}(ξ_0 − p), x(τ) = p + e^{−ωτ}(x_0 − p) + sinh(ωτ)(ξ_0 − p), ẋ = ω(ξ − x),
chained from the CoM at rest at the mid-feet. The CoM height is constant.

Feet: step i stands on ``footholds[i]``; during its double support the other foot is still down at
``footholds[i-1]``, then it swings to ``footholds[i+1]`` (:mod:`walker_sim.control.swing`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from walker_sim.control.swing import SwingTrajectory
from walker_sim.core.footsteps import FootstepPlan, Segment

SIDE_INDEX = {"left": 0, "right": 1}


@dataclass
class GaitSample:
    """The reference at one instant (updated in place)."""

    segment_index: int = 0
    time_in_segment_s: float = 0.0
    double_support: bool = True
    support_phase_index: int = 0
    cp_ref_xy_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    zmp_ref_xy_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    com_ref_xy_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    com_vel_ref_xy_m_s: NDArray[np.float64] = field(default_factory=lambda: np.zeros(2))
    swing_foot: int = -1  # 0 left, 1 right, -1 none
    swing_position_m: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    swing_velocity_m_s: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))
    swing_yaw_rad: float = 0.0
    swing_yaw_rate_rad_s: float = 0.0
    swing_progress: float = 0.0  # 0 at lift-off, 1 at touchdown
    foot_foothold: list[int] = field(default_factory=lambda: [0, 1])  # where each foot stands


class GaitReference:
    """Samples the plan at any time; swing trajectories are planned once per step."""

    def __init__(self, plan: FootstepPlan, swing_height_m: float, ground_z_m: float = 0.0) -> None:
        self.omega = plan.omega_per_s
        self.swing_height_m = swing_height_m
        self.ground_z_m = ground_z_m
        self.replan(plan, {})
        self.sample = GaitSample()

    def replan(self, plan: FootstepPlan, swings: Mapping[int, SwingTrajectory]) -> None:
        """Follow `plan` from now on; steps in `swings` (step index → trajectory) keep the given
        swing, the others are planned from the plan's footholds (online step adjustment)."""
        self.plan = plan
        segments = plan.segments
        x0 = np.array(plan.start_com_xy_m, dtype=float)
        self._com_start = []
        for segment in segments:
            self._com_start.append(x0.copy())
            x0 = self._com_at(segment, x0, segment.duration_s)
        self._swings: dict[int, SwingTrajectory] = {}
        for segment in segments:
            if segment.kind == "step":
                given = swings.get(segment.index)
                self._swings[segment.index] = (
                    given if given is not None else self._plan_swing(segment)
                )
        self._side_of = [SIDE_INDEX[f.side] for f in plan.footholds]

    def _com_at(self, segment: Segment, x0: NDArray[np.float64], tau: float) -> NDArray[np.float64]:
        p = np.asarray(segment.zmp_ref_xy_m)
        xi0 = np.asarray(segment.cp_start_xy_m)
        return p + math.exp(-self.omega * tau) * (x0 - p) + math.sinh(self.omega * tau) * (xi0 - p)

    def _plan_swing(self, segment: Segment) -> SwingTrajectory:
        assert segment.swing_from_foothold is not None and segment.swing_to_foothold is not None
        start = self.plan.footholds[segment.swing_from_foothold]
        end = self.plan.footholds[segment.swing_to_foothold]
        return SwingTrajectory.plan(
            segment.start_time_s + segment.double_support_s,
            segment.duration_s - segment.double_support_s,
            np.array([*start.position_xy_m, start.yaw_rad]),
            np.array([*end.position_xy_m, end.yaw_rad]),
            self.swing_height_m,
            self.ground_z_m,
        )

    def swing_of(self, step_index: int) -> SwingTrajectory:
        return self._swings[step_index]

    def update(self, time_s: float) -> GaitSample:
        plan, s, w = self.plan, self.sample, self.omega
        index = plan.segment_index_at(time_s)
        segment = plan.segments[index]
        tau = min(max(time_s - segment.start_time_s, 0.0), segment.duration_s)
        s.segment_index = index
        s.time_in_segment_s = tau
        phase = segment.support_at(tau)
        s.double_support = phase.double_support
        s.support_phase_index = segment.support_phases.index(phase)
        (px, py), (cx, cy) = segment.zmp_ref_xy_m, segment.cp_start_xy_m
        g = math.exp(w * tau)
        s.zmp_ref_xy_m[0], s.zmp_ref_xy_m[1] = px, py
        s.cp_ref_xy_m[0] = px + g * (cx - px)
        s.cp_ref_xy_m[1] = py + g * (cy - py)
        x0 = self._com_start[index]
        down, sh = 1.0 / g, math.sinh(w * tau)
        s.com_ref_xy_m[0] = px + down * (x0[0] - px) + sh * (cx - px)
        s.com_ref_xy_m[1] = py + down * (x0[1] - py) + sh * (cy - py)
        s.com_vel_ref_xy_m_s[:] = w * (s.cp_ref_xy_m - s.com_ref_xy_m)
        n = plan.gait.steps
        if segment.kind == "initial_stand":
            s.foot_foothold[self._side_of[0]] = 0
            s.foot_foothold[self._side_of[1]] = 1
            s.swing_foot = -1
        elif segment.kind == "final_stand":
            s.foot_foothold[self._side_of[n]] = n
            s.foot_foothold[self._side_of[n + 1]] = n + 1
            s.swing_foot = -1
        else:
            i = segment.index
            s.foot_foothold[self._side_of[i]] = i
            s.foot_foothold[self._side_of[i - 1]] = i - 1
            if phase.double_support:
                s.swing_foot = -1
            else:
                swing = self._swings[i]
                s.swing_foot = self._side_of[i - 1]
                xy_yaw, rate = swing.horizontal(time_s)
                z, dz = swing.height(time_s)
                s.swing_position_m[0], s.swing_position_m[1], s.swing_position_m[2] = (
                    xy_yaw[0],
                    xy_yaw[1],
                    z,
                )
                s.swing_velocity_m_s[0], s.swing_velocity_m_s[1], s.swing_velocity_m_s[2] = (
                    rate[0],
                    rate[1],
                    dz,
                )
                s.swing_yaw_rad = float(xy_yaw[2])
                s.swing_yaw_rate_rad_s = float(rate[2])
                s.swing_progress = min(
                    max((time_s - swing.start_time_s) / swing.duration_s, 0.0), 1.0
                )
        return s
