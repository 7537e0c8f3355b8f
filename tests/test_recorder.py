"""The recorder: readable after SIGKILL, recoverable, deterministic, no NaN in JSON."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from mcap.reader import make_reader

from walker_sim.errors import LogFileError, SimulationDiverged
from walker_sim.logs.reader import read_log, recover_log
from walker_sim.logs.recorder import Recorder, object_schema

WRITER = textwrap.dedent(
    """
    import os, sys
    from pathlib import Path
    from walker_sim.logs.recorder import Recorder, object_schema
    rec = Recorder(Path(sys.argv[1]), {"scenario_name": "kill"})
    rec.add_channel("/com", object_schema(["x_m"]))
    for i in range(3500):  # 3.5 s of 1 ms ticks; flushed every simulated second
        rec.log("/com", i * 1_000_000, {"x_m": i * 1e-3})
    os.kill(os.getpid(), 9)
    """
)


def test_sigkill_leaves_a_log_recoverable_up_to_the_last_flush(tmp_path: Path) -> None:
    path = tmp_path / "killed.mcap"
    result = subprocess.run([sys.executable, "-c", WRITER, str(path)], check=False)
    assert result.returncode == -9
    summary = read_log(path)
    assert summary.truncated
    assert summary.verdict is None
    com = next(c for c in summary.channels.values() if c.topic == "/com")
    # Flushes at 0, 1, 2 and 3 s: every message up to t = 3.000 s is on disk.
    assert com.count == 3001
    recovered = recover_log(path, tmp_path / "recovered.mcap")
    assert not recovered.truncated
    assert recovered.verdict is not None and recovered.verdict["status"] == "truncated"
    with (tmp_path / "recovered.mcap").open("rb") as stream:
        messages = list(make_reader(stream).iter_messages())
    assert sum(1 for _, channel, _ in messages if channel.topic == "/com") == 3001


def _write(path: Path) -> None:
    with Recorder(path, {"scenario_name": "det"}) as rec:
        rec.add_channel("/com", object_schema(["x_m"]))
        for i in range(2000):
            rec.log("/com", i * 1_000_000, {"x_m": i * 1e-3})
        rec.event(1_500_000_000, "push", "start", force_n=[1.0, 0.0, 0.0])
        rec.finish({"status": "passed"})


def test_same_content_gives_the_same_bytes(tmp_path: Path) -> None:
    _write(tmp_path / "a.mcap")
    _write(tmp_path / "b.mcap")
    assert (tmp_path / "a.mcap").read_bytes() == (tmp_path / "b.mcap").read_bytes()


def test_finished_log_summary(tmp_path: Path) -> None:
    _write(tmp_path / "a.mcap")
    summary = read_log(tmp_path / "a.mcap")
    assert not summary.truncated
    assert summary.verdict == {"status": "passed"}
    assert summary.run["scenario_name"] == "det"
    assert summary.events == [
        {"kind": "push", "message": "start", "t_s": 1.5, "force_n": [1.0, 0.0, 0.0]}
    ]
    topics = {c.topic: c for c in summary.channels.values()}
    assert topics["/com"].count == 2000 and topics["/com"].monotonic
    assert topics["/log"].schema_name == "foxglove.Log"


def test_exception_inside_the_recorder_still_finishes_the_file(tmp_path: Path) -> None:
    path = tmp_path / "err.mcap"
    with pytest.raises(RuntimeError), Recorder(path, {"scenario_name": "err"}) as rec:
        rec.add_channel("/com", object_schema(["x_m"]))
        rec.log("/com", 0, {"x_m": 0.0})
        raise RuntimeError("boom")
    summary = read_log(path)
    assert not summary.truncated
    assert summary.verdict == {"status": "error", "reason": "RuntimeError: boom"}


def test_nan_never_reaches_a_json_message(tmp_path: Path) -> None:
    with Recorder(tmp_path / "nan.mcap", {}) as rec:
        rec.add_channel("/com", object_schema(["x_m"]))
        with pytest.raises(SimulationDiverged, match="/com.x_m"):
            rec.log("/com", 0, {"x_m": float("nan")})


@pytest.mark.parametrize(
    ("message", "where"),
    [
        ({"a": 1.0, "b": float("inf")}, "/t.b"),
        ({"a": 1.0, "v": [0.0, float("-inf"), 2.0]}, "/t.v"),
        ({"a": float("inf"), "b": float("-inf")}, "/t.a"),  # their sum is nan, the first is named
    ],
)
def test_every_non_finite_value_is_caught_and_named(
    tmp_path: Path, message: dict[str, object], where: str
) -> None:
    with Recorder(tmp_path / "inf.mcap", {}) as rec:
        rec.add_channel("/t", object_schema(list(message)))
        with pytest.raises(SimulationDiverged, match=where.replace(".", r"\.")):
            rec.log("/t", 0, message)


def test_huge_finite_values_are_logged(tmp_path: Path) -> None:
    # Their sum overflows to inf: the fast check must fall back to the exact one, not refuse.
    with Recorder(tmp_path / "big.mcap", {}) as rec:
        rec.add_channel("/t", object_schema(["a", "b", "v"]))
        rec.log("/t", 0, {"a": 1e308, "b": 1e308, "v": [1e308, 1e308]})


def test_not_an_mcap_file(tmp_path: Path) -> None:
    path = tmp_path / "x.mcap"
    path.write_bytes(b"hello world")
    with pytest.raises(LogFileError, match="not an MCAP file"):
        read_log(path)


def test_floats_come_back_to_the_bit_and_none_is_allowed(tmp_path: Path) -> None:
    values = [0.1 + 0.2, 1e-05, 2.5e-07, 1e16, -0.0, 5e-324, 1.7976931348623157e308, 1 / 3]
    with Recorder(tmp_path / "f.mcap", {}) as rec:
        rec.add_channel("/t", object_schema({"v": "array", "n": "null"}))
        rec.log("/t", 0, {"v": values, "n": None})
    with (tmp_path / "f.mcap").open("rb") as f:
        messages = [m for _, c, m in make_reader(f).iter_messages() if c.topic == "/t"]
    decoded = json.loads(messages[0].data)
    assert [v.hex() for v in decoded["v"]] == [v.hex() for v in values]
    assert decoded["n"] is None
