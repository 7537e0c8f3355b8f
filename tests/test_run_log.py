"""The walker run's log in batches: the same file as tick by tick, nothing lost on an error."""

from __future__ import annotations

from pathlib import Path

import orjson
import pytest

from walker_sim.control import run_log
from walker_sim.control.run_log import BatchedLog, take_sample
from walker_sim.control.scenario_run import prepare_walker_run
from walker_sim.control.walking import WalkingController
from walker_sim.errors import SimulationDiverged
from walker_sim.logs.reader import iter_messages, read_log
from walker_sim.logs.recorder import Recorder, seconds_to_ns
from walker_sim.runner import run_scenario
from walker_sim.scenario import LoadedScenario, parse_scenario

# One step, a push in it: touchdowns, lift-offs, segments and push events between the samples.
PUSHED_STEP = """\
model: walker
gait: {steps: 1, step_period_s: 1.2, double_support_s: 0.36, initial_double_support_s: 0.6,
       final_stand_s: 0.5}
walker: {ground: {kind: rigid}}
pushes: [{force_n: [30, 15, 0], duration_s: 0.1, start: {step: 1, phase: 0.5}}]
log: {rate_hz: 100}
expect: {fall: false}
"""


def _loaded(text: str = PUSHED_STEP) -> LoadedScenario:
    return LoadedScenario(parse_scenario(text, "step.yaml", "step"), None, text)


@pytest.mark.slow
def test_batches_write_the_same_file_as_tick_by_tick(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    outcome, verdict = run_scenario(_loaded(), tmp_path / "batched.mcap")
    assert verdict.passed, verdict.mismatches
    assert any("push_start" in e for e in outcome.events)
    assert sum("touchdown" in e for e in outcome.events) >= 1
    # A span of 0 writes each sample (and the events before it) as soon as it is taken.
    monkeypatch.setattr(run_log, "BATCH_SPAN_S", 0.0)
    run_scenario(_loaded(), tmp_path / "each_tick.mcap")
    batched = (tmp_path / "batched.mcap").read_bytes()
    assert batched == (tmp_path / "each_tick.mcap").read_bytes()
    # In file order, log times never go back: events sit between the samples of their ticks.
    times = [t for _, t, _ in iter_messages(tmp_path / "batched.mcap")]
    assert times == sorted(times)
    assert len(times) > 1000


@pytest.mark.slow
def test_an_error_mid_run_keeps_every_sample_and_event_before_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    tick = WalkingController.tick

    def failing_tick(self: WalkingController, time_s: float, state: object) -> object:
        if time_s >= 1.2:
            raise RuntimeError("controller bug")
        return tick(self, time_s, state)  # type: ignore[arg-type]

    monkeypatch.setattr(WalkingController, "tick", failing_tick)
    path = tmp_path / "crash.mcap"
    with pytest.raises(RuntimeError, match="controller bug"):
        run_scenario(_loaded(), path)
    summary = read_log(path)
    assert summary.verdict is not None and summary.verdict["status"] == "error"
    com_times = [t for topic, t, _ in iter_messages(path, {"/com"})]
    # Samples every 10 ms from 0 to the last tick before the error, none lost in the queue.
    assert com_times == [seconds_to_ns(0.01 * i) for i in range(120)]
    events = [orjson.loads(m)["kind"] for _, _, m in iter_messages(path, {"/events"})]
    assert "segment" in events and "liftoff" in events


def test_a_sample_with_a_nan_is_refused_by_name_and_the_others_are_kept(tmp_path: Path) -> None:
    run = prepare_walker_run(_loaded())
    est = run.estimator.update(run.data)
    truth = run.truth.update(run.model, run.data)
    run.controller.tick(0.0, est)
    path = tmp_path / "nan.mcap"
    with Recorder(path, {}) as rec:
        log = BatchedLog(rec, run.model, run.robot)
        samples = [
            take_sample(
                seconds_to_ns(0.01 * i), run.controller, est, truth, run.data, run.robot, []
            )
            for i in range(3)
        ]
        samples[1].com_est_m[0] = float("nan")
        for sample in samples:
            log.add(sample)  # 20 ms: less than a batch, nothing written yet
        with pytest.raises(SimulationDiverged, match=r"/com\.est_x_m"):
            log.drain()
        log.drain_after_error()
        rec.finish({"status": "error"})
    assert [t for _, t, _ in iter_messages(path, {"/com"})] == [0, seconds_to_ns(0.02)]
