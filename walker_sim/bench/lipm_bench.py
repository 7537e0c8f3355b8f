"""The LIPM's cost: one scenario run (after imports), and a batch of pushed walks in one call."""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from walker_sim.errors import InputError
from walker_sim.lipm.scenario_run import lipm_params
from walker_sim.lipm.simulator import LipmPush, simulate
from walker_sim.runner import run_scenario
from walker_sim.scenario import LoadedScenario
from walker_sim.scenario_convert import gait_params, law_spec

#: Seed of the batch's random pushes (the benchmark is the same work every time).
BATCH_SEED = 7


@dataclass(frozen=True)
class LipmBench:
    scenario_name: str
    single_run_s: tuple[float, ...]
    """Wall time of `run_scenario` (no log), per repetition."""
    batch_cases: int
    batch_s: float

    def to_json(self) -> dict[str, Any]:
        return {
            "scenario": self.scenario_name,
            "single_run_s": statistics.median(self.single_run_s),
            "single_run_all_s": list(self.single_run_s),
            "batch_cases": self.batch_cases,
            "batch_s": self.batch_s,
            "batch_cases_per_s": self.batch_cases / self.batch_s,
        }


def bench_lipm(loaded: LoadedScenario, repeats: int = 3, batch_cases: int = 10_000) -> LipmBench:
    """Time `repeats` runs of `loaded` and one batch of `batch_cases` randomly pushed walks.

    The batch walks the scenario's gait with its laws; each case gets a push of 0-300 N in a
    random horizontal direction for 0.1 s at a random time of the middle step.
    """
    scenario = loaded.scenario
    if scenario.model != "lipm":
        raise InputError(f"{scenario.name}: expected a model: lipm scenario, got {scenario.model}")
    if batch_cases < 1:
        raise InputError(f"batch cases must be >= 1, got {batch_cases}")
    run_scenario(loaded, None)  # imports and the simulator's table caches
    single = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        run_scenario(loaded, None)
        single.append(time.perf_counter() - t0)
    params = lipm_params(scenario)
    gait = gait_params(scenario.gait, scenario.lipm.foot_length_m, scenario.lipm.foot_width_m)
    rng = np.random.default_rng(BATCH_SEED)
    n = batch_cases
    angle = rng.uniform(0.0, 2.0 * np.pi, n)
    force = rng.uniform(0.0, 300.0, n)[:, None] * np.stack([np.cos(angle), np.sin(angle)], axis=1)
    step_period = scenario.gait.step_period_s
    middle = scenario.gait.initial_double_support_s + step_period * (scenario.gait.steps // 2)
    start = np.round(middle + rng.uniform(0.0, step_period, n), 3)
    t0 = time.perf_counter()
    simulate(
        gait,
        params,
        law_spec(scenario.controller.sagittal),
        law_spec(scenario.controller.lateral),
        [LipmPush(force_xy_n=force, duration_s=np.full(n, 0.1), start_time_s=start)],
        n_runs=n,
    )
    batch_s = time.perf_counter() - t0
    return LipmBench(scenario.name, tuple(single), n, batch_s)
