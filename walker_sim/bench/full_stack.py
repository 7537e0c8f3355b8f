"""What the walking stack costs on top of bare MuJoCo, measured in one process.

Three ways to simulate the same scenario, model and timestep for the same simulated duration:

(a) bare MuJoCo: the scene's model from the ``walk_ready`` keyframe with its constant controls,
    ``mj_step`` only;
(b) the full stack (estimator, gait reference, CP/ZMP control, IK, physics), no log;
(c) the full stack logging at the scenario's ``log.rate_hz`` to a temporary MCAP file.

Two figures say what the physics costs inside the stack: ``mj_step`` timed one call at a time
inside a run of (b), and the same run's states, each set with ``mj_setState`` and stepped once
in a tight loop (the walk's own states, without the controller's work between the steps).

The three are interleaved per repetition so that they share the machine's noise; the figures are
medians over the repetitions. A separate ``profile=True`` run of (c) gives the per-stage times;
its timers are not in (b) or (c). Medians over ticks hide the stages that run every n-th tick
(logging, metrics); the means show them. Only the tick loop is timed (not building the controller,
nor imports).
"""

from __future__ import annotations

import statistics
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from walker_sim.control.scenario_run import STAGES, WalkerRun
from walker_sim.errors import InputError
from walker_sim.logs.recorder import Recorder
from walker_sim.robot import names
from walker_sim.robot.walker import WalkerModel, load_walker
from walker_sim.runner import run_metadata
from walker_sim.scenario import LoadedScenario
from walker_sim.sim.ground import ground_preset
from walker_sim.sim.scene import Scene, build_scene

#: Ticks of the untimed warm-up run before the repetitions.
WARMUP_TICKS = 200


@dataclass(frozen=True)
class StackBench:
    """Timings of (a), (b), (c) [s per repetition] and the per-stage breakdown [µs per tick]."""

    scenario_name: str
    ground: str
    ticks: int
    """Control ticks per repetition (each ``physics_steps_per_tick`` MuJoCo steps)."""
    physics_steps_per_tick: int
    control_period_s: float
    ik_every_ticks: int
    """Control ticks per IK solve (1: the IK every tick, the default of every scenario)."""
    bare_s: tuple[float, ...]
    full_s: tuple[float, ...]
    logged_s: tuple[float, ...]
    stages_median_us: dict[str, float]
    stages_mean_us: dict[str, float]
    profiled_ticks: int
    profiled_tick_mean_us: float
    """Wall time of the profiled run per tick [µs] (timers included)."""
    in_loop_step_us: tuple[float, float]
    """``mj_step`` inside a run of (b), one call at a time: (median, mean) [µs]."""
    replayed_step_us: tuple[float, float]
    """The same run's states replayed one ``mj_step`` each in a tight loop: (median, mean) [µs]."""

    @property
    def simulated_s(self) -> float:
        return self.ticks * self.control_period_s

    @property
    def bare_ticks_per_s(self) -> float:
        return self.ticks / statistics.median(self.bare_s)

    @property
    def full_ticks_per_s(self) -> float:
        return self.ticks / statistics.median(self.full_s)

    @property
    def logged_ticks_per_s(self) -> float:
        return self.ticks / statistics.median(self.logged_s)

    @property
    def ratio_full_vs_bare(self) -> float:
        """b/a: tick rate of the full stack over bare MuJoCo's (1: as fast; 0.25: 4x slower)."""
        return self.full_ticks_per_s / self.bare_ticks_per_s

    @property
    def ratio_logged_vs_bare(self) -> float:
        """c/a: tick rate of the full stack with the scenario's logging over bare MuJoCo's."""
        return self.logged_ticks_per_s / self.bare_ticks_per_s

    @property
    def unaccounted_us(self) -> float:
        """Profiled tick minus the sum of its mean stage times: loop bookkeeping, fall checks."""
        return self.profiled_tick_mean_us - sum(self.stages_mean_us.values())

    def to_json(self) -> dict[str, Any]:
        return {
            "scenario": self.scenario_name,
            "ground": self.ground,
            "simulated_s": self.simulated_s,
            "ticks": self.ticks,
            "physics_steps_per_tick": self.physics_steps_per_tick,
            "ik_every_ticks": self.ik_every_ticks,
            "repeats": len(self.full_s),
            "bare_s": list(self.bare_s),
            "full_s": list(self.full_s),
            "logged_s": list(self.logged_s),
            "bare_ticks_per_s": self.bare_ticks_per_s,
            "full_ticks_per_s": self.full_ticks_per_s,
            "logged_ticks_per_s": self.logged_ticks_per_s,
            "ratio_full_vs_bare": self.ratio_full_vs_bare,
            "ratio_logged_vs_bare": self.ratio_logged_vs_bare,
            "stages_us": self.stages_median_us,
            "stages_mean_us": self.stages_mean_us,
            "unaccounted_mean_us": self.unaccounted_us,
            "profiled_ticks": self.profiled_ticks,
            "profiled_tick_mean_us": self.profiled_tick_mean_us,
            "in_loop_step_median_us": self.in_loop_step_us[0],
            "in_loop_step_mean_us": self.in_loop_step_us[1],
            "replayed_step_median_us": self.replayed_step_us[0],
            "replayed_step_mean_us": self.replayed_step_us[1],
        }


def _time_bare(scene: Scene, n_steps: int) -> float:
    model = scene.mj_model
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, names.KEYFRAME_WALK_READY)
    mujoco.mj_resetDataKeyframe(model, data, key)
    data.ctrl[:] = model.key_ctrl[key]
    mujoco.mj_forward(model, data)
    step = mujoco.mj_step
    t0 = time.perf_counter()
    for _ in range(n_steps):
        step(model, data)
    return time.perf_counter() - t0


def _walker_run(
    loaded: LoadedScenario, robot: WalkerModel, scene: Scene, ticks: int, profile: bool = False
) -> WalkerRun:
    run = WalkerRun(loaded.scenario, robot, scene, profile=profile)
    run.n_ticks = min(run.n_ticks, ticks)
    return run


def _time_full(loaded: LoadedScenario, robot: WalkerModel, scene: Scene, ticks: int) -> float:
    run = _walker_run(loaded, robot, scene, ticks)
    t0 = time.perf_counter()
    run.run(None)
    elapsed = time.perf_counter() - t0
    return elapsed * ticks / max(run.ticks_run, 1)


def _time_logged(
    loaded: LoadedScenario, robot: WalkerModel, scene: Scene, ticks: int, folder: Path
) -> float:
    run = _walker_run(loaded, robot, scene, ticks)
    with Recorder(folder / "bench.mcap", run_metadata(loaded)) as recorder:
        t0 = time.perf_counter()
        run.run(recorder)
        recorder.finish({"status": "benchmark"})
        elapsed = time.perf_counter() - t0
    return elapsed * ticks / max(run.ticks_run, 1)


def _time_physics_in_loop(
    loaded: LoadedScenario, robot: WalkerModel, scene: Scene, ticks: int
) -> tuple[tuple[float, float], tuple[float, float]]:
    """(median, mean) [µs] of ``mj_step`` inside a run of (b), and of the same states replayed."""
    run = _walker_run(loaded, robot, scene, ticks)
    model = scene.mj_model
    spec = mujoco.mjtState.mjSTATE_INTEGRATION
    size = mujoco.mj_stateSize(model, spec)
    states = np.zeros((ticks * run.substeps, size))
    in_loop_s = np.zeros(ticks * run.substeps)
    count = 0
    step, get_state, clock = mujoco.mj_step, mujoco.mj_getState, time.perf_counter

    def timed_step(m: mujoco.MjModel, d: mujoco.MjData) -> None:
        nonlocal count
        if count < states.shape[0]:
            get_state(m, d, states[count], spec)
            t0 = clock()
            step(m, d)
            in_loop_s[count] = clock() - t0
            count += 1
        else:
            step(m, d)

    run.physics_step = timed_step
    run.run(None)
    if count == 0:
        return (0.0, 0.0), (0.0, 0.0)
    data = mujoco.MjData(model)
    replayed_s = np.zeros(count)
    for k in range(count):
        mujoco.mj_setState(model, data, states[k], spec)
        t0 = clock()
        step(model, data)
        replayed_s[k] = clock() - t0
    loop_us, replay_us = in_loop_s[:count] * 1e6, replayed_s * 1e6
    return (
        (float(np.median(loop_us)), float(np.mean(loop_us))),
        (float(np.median(replay_us)), float(np.mean(replay_us))),
    )


def bench_full_stack(
    loaded: LoadedScenario, repeats: int = 3, duration_s: float | None = None
) -> StackBench:
    """Time (a), (b), (c) of the module docstring over `duration_s` of the scenario (None: all).

    A run that falls before the end is scaled to the full tick count (its ticks per second).
    """
    scenario = loaded.scenario
    if scenario.model != "walker":
        raise InputError(
            f"{scenario.name}: the full-stack benchmark needs a model: walker scenario, "
            f"got model: {scenario.model}"
        )
    if repeats < 1:
        raise InputError(f"repeats must be >= 1, got {repeats}")
    cfg = scenario.walker
    mjcf = loaded.mjcf_path()
    robot = load_walker(mjcf)
    ground = ground_preset(cfg.ground.kind, cfg.ground.roughness_m, scenario.seed)
    scene = build_scene(ground, mjcf, cfg.physics_timestep_s)
    plan_ticks = _walker_run(loaded, robot, scene, 1 << 62).n_ticks
    ticks = plan_ticks
    if duration_s is not None:
        if not duration_s > 0.0:
            raise InputError(f"duration must be > 0 s, got {duration_s}")
        ticks = max(1, min(plan_ticks, round(duration_s / cfg.control_period_s)))
    substeps = round(cfg.control_period_s / cfg.physics_timestep_s)
    # Warm-up: the first run of a process pays for first-call costs (allocations, caches).
    _time_bare(scene, min(ticks, WARMUP_TICKS) * substeps)
    _time_full(loaded, robot, scene, min(ticks, WARMUP_TICKS))
    bare, full, logged = [], [], []
    with tempfile.TemporaryDirectory(prefix="walker_sim_bench_") as tmp:
        for _ in range(repeats):
            bare.append(_time_bare(scene, ticks * substeps))
            full.append(_time_full(loaded, robot, scene, ticks))
            logged.append(_time_logged(loaded, robot, scene, ticks, Path(tmp)))
        # With the recorder, so that the logging stage is measured too (every log tick).
        profiled = _walker_run(loaded, robot, scene, ticks, profile=True)
        with Recorder(Path(tmp) / "profile.mcap", run_metadata(loaded)) as recorder:
            t0 = time.perf_counter()
            profiled.run(recorder)
            profiled_s = time.perf_counter() - t0
            recorder.finish({"status": "benchmark"})
    in_loop, replayed = _time_physics_in_loop(loaded, robot, scene, ticks)
    stage_s = profiled.stage_s[: profiled.ticks_run]
    if stage_s.shape[0] == 0:
        stage_s = np.zeros((1, len(STAGES)))
    return StackBench(
        scenario_name=scenario.name,
        ground=cfg.ground.kind,
        ticks=ticks,
        physics_steps_per_tick=substeps,
        control_period_s=cfg.control_period_s,
        ik_every_ticks=cfg.ik_every_ticks,
        bare_s=tuple(bare),
        full_s=tuple(full),
        logged_s=tuple(logged),
        stages_median_us={s: float(np.median(stage_s[:, i])) * 1e6 for i, s in enumerate(STAGES)},
        stages_mean_us={s: float(np.mean(stage_s[:, i])) * 1e6 for i, s in enumerate(STAGES)},
        profiled_ticks=int(profiled.ticks_run),
        profiled_tick_mean_us=profiled_s / max(profiled.ticks_run, 1) * 1e6,
        in_loop_step_us=in_loop,
        replayed_step_us=replayed,
    )
