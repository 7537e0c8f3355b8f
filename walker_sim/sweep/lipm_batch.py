"""`model: lipm` sweeps in batches of the LIPM simulator: thousands of cases per numpy tick loop.

Every case of a LIPM sweep shares the base scenario's model parameters and fall criterion, and a
batch shares one gait; the law pair and the push differ, and the batched simulator takes both
per run. A row agrees with ``walker-sim run cases/<id>.yaml`` on fell, fall time and captured; of
the metrics, the batch gives those the simulator reduces over the runs (``BATCH_METRICS``). The
others need the recorded series, which a batch does not keep (memory would grow with cases ×
ticks); they stay empty.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterator, Mapping, Sequence

import numpy as np

from walker_sim.core.capture_point import LawSpec
from walker_sim.core.footsteps import FootstepPlan, GaitParams, plan_footsteps
from walker_sim.lipm.scenario_run import lipm_params
from walker_sim.lipm.simulator import LipmParams, LipmPush, simulate
from walker_sim.runner import RunOutcome
from walker_sim.scenario import GaitConfig, PushStart, Scenario
from walker_sim.scenario_convert import gait_params, law_spec, push_start_time_s
from walker_sim.sweep.cases import SweepCase, push_force_n
from walker_sim.sweep.results import Row, case_row
from walker_sim.sweep.spec import ControllerChoice

BATCH_METRICS = ("max_cp_error_m", "zmp_saturated_time_s", "final_position_error_m")
#: Cases per simulator call: big enough that numpy's per-call cost is spread over many runs,
#: small enough that progress and the resumable table advance every few seconds.
BATCH_SIZE = 5000


def run_lipm_batches(
    base: Scenario,
    controllers: Sequence[ControllerChoice],
    cases: Sequence[SweepCase],
    todo: Collection[str],
    batch_size: int = BATCH_SIZE,
    gaits: Mapping[str, GaitConfig] | None = None,
) -> Iterator[list[Row]]:
    """The rows of the cases in `todo` (ids) of the sweep `cases`, one list per simulator batch.

    The batches are fixed slices of `cases` (all of the sweep's, sorted), and a batch with any
    case to do runs whole: the simulator's CoM sums are matrix products whose last bits depend on
    the batch, so a resumed sweep must batch exactly as the first attempt to give the same table.
    With a gait axis (`gaits`: choice name to its gait) each gait's cases are sliced on their own,
    since a batch shares one footstep plan.
    """
    params = lipm_params(base)
    laws: dict[str, tuple[LawSpec, LawSpec]] = {
        c.name: (law_spec(c.sagittal), law_spec(c.lateral)) for c in controllers
    }
    groups: dict[str, list[SweepCase]] = {}
    for case in cases:
        groups.setdefault(case.gait, []).append(case)
    for gait_name, group in groups.items():
        config = base.gait if gaits is None else gaits[gait_name]
        gait = gait_params(config, base.lipm.foot_length_m, base.lipm.foot_width_m)
        plan = plan_footsteps(gait, params.omega_per_s)
        starts: dict[tuple[int, float], float] = {}
        for lo in range(0, len(group), batch_size):
            batch = group[lo : lo + batch_size]
            if not any(c.case_id in todo for c in batch):
                continue
            yield _run_batch(batch, todo, gait, plan, params, laws, starts)


def _run_batch(
    batch: Sequence[SweepCase],
    todo: Collection[str],
    gait: GaitParams,
    plan: FootstepPlan,
    params: LipmParams,
    laws: Mapping[str, tuple[LawSpec, LawSpec]],
    starts: dict[tuple[int, float], float],
) -> list[Row]:
    """One simulator run of `batch` (all on `plan`); the rows of its cases in `todo`. `starts`
    caches push start times by (step, phase) across the batches of one plan."""
    n = len(batch)
    force = np.empty((n, 2))
    duration = np.empty(n)
    start = np.empty(n)
    for i, case in enumerate(batch):
        force[i] = push_force_n(case.force_n, case.direction_deg)[0:2]
        duration[i] = case.duration_s
        key = (case.step, case.phase)
        if key not in starts:
            starts[key] = push_start_time_s(PushStart(step=case.step, phase=case.phase), plan)
        start[i] = starts[key]
    result = simulate(
        gait,
        params,
        [laws[c.controller][0] for c in batch],
        [laws[c.controller][1] for c in batch],
        [LipmPush(force_xy_n=force, duration_s=duration, start_time_s=start)],
        n_runs=n,
    )
    reason = f"|xi - xi_ref| exceeded {params.fall_cp_error_m} m"
    rest_x, rest_y = plan.final_rest_xy_m
    rows = []
    for i, case in enumerate(batch):
        if case.case_id not in todo:
            continue
        fell = bool(result.fell[i])
        final = result.final_com_xy_m[i]
        metrics = {
            "max_cp_error_m": float(result.max_cp_error_m[i]),
            "zmp_saturated_time_s": float(result.saturated_time_s[i]),
        }
        if not fell:  # as the scenario runner: where a fallen walk ended means nothing
            metrics["final_position_error_m"] = math.hypot(final[0] - rest_x, final[1] - rest_y)
        outcome = RunOutcome(
            name=case.case_id,
            model="lipm",
            fell=fell,
            fall_time_s=float(result.fall_time_s[i]) if fell else None,
            fall_reason=reason if fell else "",
            captured=bool(result.captured[i]),
            metrics=metrics,
        )
        rows.append(case_row(case, outcome))
    return rows
