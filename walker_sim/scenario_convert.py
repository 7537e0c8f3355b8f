"""Scenario configuration → the capture-point core's types (one place for both models)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from walker_sim.core.capture_point import LawSpec
from walker_sim.core.footsteps import FootstepPlan, GaitParams
from walker_sim.scenario import GaitConfig, LawConfig, PushConfig, PushStart


def law_spec(config: LawConfig) -> LawSpec:
    return LawSpec(
        kind=config.law,
        k=config.k,
        dt_step_fraction=config.dt_step_fraction,
        form=config.form,
        xi0=config.xi0,
    )


def gait_params(config: GaitConfig, foot_length_m: float, foot_width_m: float) -> GaitParams:
    return GaitParams(
        steps=config.steps,
        step_length_m=config.step_length_m,
        step_width_m=config.step_width_m,
        step_period_s=config.step_period_s,
        double_support_s=config.double_support_s,
        initial_double_support_s=config.initial_double_support_s,
        final_stand_s=config.final_stand_s,
        first_support=config.first_support,
        foot_length_m=foot_length_m,
        foot_width_m=foot_width_m,
        origin_xy_m=config.origin_xy_m,
    )


def push_start_time_s(start: PushStart, plan: FootstepPlan) -> float:
    """A push start as a time [s]: given, or step `step` (1-based) at `phase` of its single support.

    With no double support (the LIPM experiment) the phase is that of the whole step.
    """
    if start.time_s is not None:
        return start.time_s
    if start.step is None or start.phase is None:  # excluded by PushStart's validator
        raise ValueError("a push start needs time_s, or step and phase")
    segment = plan.step_segment(start.step)
    single_support_s = segment.duration_s - segment.double_support_s
    return segment.start_time_s + segment.double_support_s + start.phase * single_support_s


def push_force_world_n(push: PushConfig, seed: int, index: int) -> NDArray[np.float64]:
    """The push's force [N] in the world frame; with `random_direction`, its horizontal part turned
    to an angle drawn from (seed, index), the same on every run and machine (numpy's PCG64)."""
    force = np.array(push.force_n, dtype=float)
    if push.random_direction:
        angle = float(np.random.default_rng([seed, index]).uniform(0.0, 2.0 * math.pi))
        size = math.hypot(force[0], force[1])
        force[0], force[1] = size * math.cos(angle), size * math.sin(angle)
    return force
