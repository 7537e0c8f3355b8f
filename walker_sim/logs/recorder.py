"""The MCAP recorder every run writes through (LIPM and full body alike).

Timestamps are simulation time in integer nanoseconds. JSON channels carry a JSON Schema so that
Foxglove's plot panel offers their fields; field names carry units (``com_x_m``). The recorder
flushes at least once per simulated second and on every event, so a process killed with SIGKILL
leaves a file from which everything up to the last flush can be recovered
(``walker-sim log recover``). On a normal exit, an exception or Ctrl-C (or SIGTERM, which the CLI
raises as a KeyboardInterrupt) it finishes the file with a ``verdict`` metadata record; a log
without one was cut short.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

import foxglove
import orjson
from foxglove.mcap import MCAPWriteOptions

from walker_sim import __version__
from walker_sim.errors import SimulationDiverged

NS_PER_S = 1_000_000_000
METADATA_RUN = "walker_sim.run"
METADATA_VERDICT = "walker_sim.verdict"
EVENTS_TOPIC = "/events"
LOG_TOPIC = "/log"
#: The capture-point channel, written alike by LIPM and walker runs (plots and videos read it).
CP_TOPIC = "/cp"
CP_FIELDS = (
    "ref_x_m",
    "ref_y_m",
    "target_x_m",
    "target_y_m",
    "est_x_m",
    "est_y_m",
    "true_x_m",
    "true_y_m",
)

_EVENT_SCHEMA: dict[str, Any] = {
    "type": "object",
    "properties": {
        "kind": {"type": "string"},
        "message": {"type": "string"},
        "t_s": {"type": "number"},
    },
    "additionalProperties": True,
}

_LOG_LEVEL = {
    "debug": foxglove.messages.LogLevel.Debug,
    "info": foxglove.messages.LogLevel.Info,
    "warning": foxglove.messages.LogLevel.Warning,
    "error": foxglove.messages.LogLevel.Error,
    "fatal": foxglove.messages.LogLevel.Fatal,
}


def seconds_to_ns(t_s: float) -> int:
    """Simulation time [s] to integer nanoseconds (rounded, so 1 ms ticks stay exact)."""
    return round(t_s * NS_PER_S)


def object_schema(fields: Mapping[str, str] | Sequence[str]) -> dict[str, Any]:
    """A JSON Schema for a flat message; `fields` maps name to JSON type (default number)."""
    items = fields.items() if isinstance(fields, Mapping) else ((f, "number") for f in fields)
    return {
        "type": "object",
        "properties": {name: {"type": kind} for name, kind in items},
        "additionalProperties": False,
    }


def _raise_on_non_finite(message: Mapping[str, Any], topic: str) -> None:
    """SimulationDiverged naming the first NaN or infinite float of the message, if any."""
    for key, value in message.items():
        if isinstance(value, float) and not math.isfinite(value):
            raise SimulationDiverged(f"non-finite value {value} for {topic}.{key}")
        if isinstance(value, list | tuple):
            for item in value:
                if isinstance(item, float) and not math.isfinite(item):
                    raise SimulationDiverged(f"non-finite value {item} in {topic}.{key}")


def _json_bytes(message: Mapping[str, Any], topic: str) -> bytes:
    """The message as compact JSON (orjson), NaN and inf refused with the field named.

    orjson writes floats in their shortest round-trip form, as ``json`` does, about 15 times
    faster (0.8 µs against 12 µs for a 15-field message here), and writes NaN and inf as
    ``null``. Only a ``null`` in the output sends the message through the search that names the
    culprit (a field that is None on purpose passes it).
    """
    data = orjson.dumps(message, option=orjson.OPT_SERIALIZE_NUMPY)
    if b"null" in data:
        _raise_on_non_finite(message, topic)
    return data


def interruption_reason(exc: KeyboardInterrupt) -> str:
    """``Ctrl-C`` for Python's own KeyboardInterrupt, else its text (the CLI's SIGTERM one says
    ``SIGTERM``)."""
    return str(exc) or "Ctrl-C"


class Recorder:
    """Writes one run to an MCAP file; use as a context manager.

    `run_metadata` (string values) is written first, as the ``walker_sim.run`` metadata record.
    """

    def __init__(
        self,
        path: Path,
        run_metadata: Mapping[str, str],
        flush_period_s: float = 1.0,
    ) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._context = foxglove.Context()
        # One compression thread: the bytes of a log must not depend on thread timing.
        options = MCAPWriteOptions(compression_threads=0, chunk_size=1 << 20)
        self._writer = foxglove.open_mcap(
            self.path, allow_overwrite=True, context=self._context, writer_options=options
        )
        self._channels: dict[str, foxglove.Channel] = {}
        self._flush_period_ns = seconds_to_ns(flush_period_s)
        self._last_flush_ns = 0
        self._closed = False
        meta = {"walker_sim_version": __version__, **{k: str(v) for k, v in run_metadata.items()}}
        self._writer.write_metadata(METADATA_RUN, meta)
        self._log_channel = foxglove.channels.LogChannel(LOG_TOPIC, context=self._context)
        self.add_channel(EVENTS_TOPIC, _EVENT_SCHEMA)

    @property
    def context(self) -> foxglove.Context:
        """The foxglove context, for typed channels (scene, transforms) created by callers."""
        return self._context

    def add_channel(self, topic: str, schema: Mapping[str, Any]) -> foxglove.Channel:
        """Register a JSON channel with its JSON Schema (idempotent)."""
        channel = self._channels.get(topic)
        if channel is None:
            schema_name = "walker_sim" + topic.replace("/", ".")
            channel = foxglove.Channel(
                topic,
                message_encoding="json",
                schema=foxglove.Schema(
                    name=schema_name,
                    encoding="jsonschema",
                    data=json.dumps(dict(schema), sort_keys=True).encode(),
                ),
                context=self._context,
            )
            self._channels[topic] = channel
        return channel

    def log(self, topic: str, t_ns: int, message: Mapping[str, Any]) -> None:
        """Log a JSON message on a registered channel at simulation time `t_ns`.

        Raises SimulationDiverged, naming the field, for a NaN or infinite value; nothing is
        logged then.
        """
        self._channels[topic].log(_json_bytes(message, topic), log_time=t_ns)
        self.maybe_flush(t_ns)

    def maybe_flush(self, t_ns: int) -> None:
        """Flush when a simulated flush period has passed since the last flush."""
        if t_ns - self._last_flush_ns >= self._flush_period_ns:
            self.flush(t_ns)

    def flush(self, t_ns: int) -> None:
        self._writer.flush()
        self._last_flush_ns = t_ns

    def event(self, t_ns: int, kind: str, message: str, level: str = "info", **fields: Any) -> None:
        """An event (push, touchdown, fall, ...): on ``/events`` and the log panel; flushed."""
        payload = {"kind": kind, "message": message, "t_s": t_ns / NS_PER_S, **fields}
        self._channels[EVENTS_TOPIC].log(_json_bytes(payload, EVENTS_TOPIC), log_time=t_ns)
        sec, nsec = divmod(t_ns, NS_PER_S)
        self._log_channel.log(
            foxglove.messages.Log(
                timestamp=foxglove.messages.Timestamp(sec=sec, nsec=nsec),
                level=_LOG_LEVEL.get(level, foxglove.messages.LogLevel.Info),
                message=f"{kind}: {message}",
                name="walker_sim",
            ),
            log_time=t_ns,
        )
        self.flush(t_ns)

    def finish(self, verdict: Mapping[str, Any]) -> None:
        """Write the verdict and close the file."""
        if self._closed:
            return
        self._writer.write_metadata(METADATA_VERDICT, {k: str(v) for k, v in verdict.items()})
        self._writer.close()
        self._closed = True

    def __enter__(self) -> Recorder:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self._closed:
            return
        if exc is None:
            self.finish({"status": "incomplete", "reason": "recorder closed without a verdict"})
        elif isinstance(exc, KeyboardInterrupt):
            self.finish({"status": "interrupted", "reason": interruption_reason(exc)})
        else:
            self.finish({"status": "error", "reason": f"{type(exc).__name__}: {exc}"})
