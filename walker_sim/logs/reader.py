"""Reading walker_sim MCAP logs, whole or cut short (a killed run), and recovering them.

The reader streams records front to back, so it reads everything up to the point where a file was
cut (the last flushed chunk) and says that it was cut, rather than failing on the missing summary.
"""

from __future__ import annotations

import json
import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np
from mcap import records as mcap_records
from mcap.exceptions import EndOfFile, McapError, RecordLengthLimitExceeded
from mcap.reader import make_reader
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer

from walker_sim.errors import LogFileError
from walker_sim.logs.recorder import EVENTS_TOPIC, METADATA_RUN, METADATA_VERDICT, NS_PER_S
from walker_sim.outputs import output_file


@dataclass
class ChannelSummary:
    topic: str
    schema_name: str
    message_encoding: str
    count: int = 0
    first_ns: int | None = None
    last_ns: int | None = None
    monotonic: bool = True


@dataclass
class LogSummary:
    """What a log holds; `truncated` is true when the file ends before its footer."""

    path: Path
    channels: dict[int, ChannelSummary] = field(default_factory=dict)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    events: list[dict[str, Any]] = field(default_factory=list)
    truncated: bool = False
    truncation_reason: str = ""
    has_footer: bool = False

    @property
    def duration_s(self) -> float:
        firsts = [c.first_ns for c in self.channels.values() if c.first_ns is not None]
        lasts = [c.last_ns for c in self.channels.values() if c.last_ns is not None]
        if not firsts:
            return 0.0
        return (max(lasts) - min(firsts)) / NS_PER_S

    @property
    def message_count(self) -> int:
        return sum(c.count for c in self.channels.values())

    @property
    def run(self) -> dict[str, str]:
        return self.metadata.get(METADATA_RUN, {})

    @property
    def verdict(self) -> dict[str, str] | None:
        return self.metadata.get(METADATA_VERDICT)


# What the MCAP library raises where a file is cut or damaged (struct.error: a record header cut
# short inside the summary section).
_UNREADABLE = (McapError, EOFError, ValueError, OSError, struct.error)
#: The length the foxglove writer gives a chunk until it closes it [bytes].
_OPEN_CHUNK_LENGTH = 2**64 - 1


def truncation_cause(reason: str) -> str:
    """Plain words for a :attr:`LogSummary.truncation_reason`."""
    if reason == "EndOfFile" or reason.startswith("error: unpack"):
        return "the file ends mid-record"
    if f"CHUNK record has length {_OPEN_CHUNK_LENGTH}" in reason:
        return "its last chunk was never closed"
    return reason


def _is_cut(exc: Exception) -> bool:
    """Whether a read error means the file was cut short (rather than damaged)."""
    if isinstance(exc, EndOfFile | struct.error):
        return True
    return isinstance(exc, RecordLengthLimitExceeded) and str(exc).startswith(
        f"CHUNK record has length {_OPEN_CHUNK_LENGTH} "
    )


def _open(path: Path) -> BinaryIO:
    try:
        return path.open("rb")
    except FileNotFoundError as exc:
        raise LogFileError(f"{path}: no such log file") from exc
    except OSError as exc:
        raise LogFileError(f"{path}: cannot open log: {exc}") from exc


def iter_records(path: Path | str) -> Iterator[mcap_records.McapRecord]:
    """Every record of the file in order; stops quietly where the file was cut.

    Raises LogFileError when the file is not MCAP at all.
    """
    path = Path(path)
    with _open(path) as stream:
        head = stream.read(8)
        if head != b"\x89MCAP0\r\n":
            raise LogFileError(f"{path}: not an MCAP file (bad magic {head!r})")
        stream.seek(0)
        reader = StreamReader(stream, skip_magic=False, emit_chunks=False)
        yield from reader.records


def read_log(path: Path, decode_events: bool = True) -> LogSummary:
    """Summarise a log: channels, counts, time range, metadata, events, truncation."""
    path = Path(path)
    summary = LogSummary(path=path)
    schemas: dict[int, str] = {}
    records = iter_records(path)
    try:
        for record in records:
            if isinstance(record, mcap_records.Schema):
                schemas[record.id] = record.name
            elif isinstance(record, mcap_records.Channel):
                if record.id in summary.channels:  # repeated in the summary section
                    continue
                summary.channels[record.id] = ChannelSummary(
                    topic=record.topic,
                    schema_name=schemas.get(record.schema_id, ""),
                    message_encoding=record.message_encoding,
                )
            elif isinstance(record, mcap_records.Message):
                channel = summary.channels.get(record.channel_id)
                if channel is None:
                    continue
                t_ns = record.log_time
                if channel.last_ns is not None and t_ns < channel.last_ns:
                    channel.monotonic = False
                channel.count += 1
                channel.first_ns = t_ns if channel.first_ns is None else channel.first_ns
                channel.last_ns = t_ns
                if decode_events and channel.topic == EVENTS_TOPIC:
                    summary.events.append(json.loads(record.data))
            elif isinstance(record, mcap_records.Metadata):
                summary.metadata[record.name] = dict(record.metadata)
            elif isinstance(record, mcap_records.Footer):
                summary.has_footer = True
    except _UNREADABLE as exc:
        summary.truncated = True
        summary.truncation_reason = f"{type(exc).__name__}: {exc}".rstrip(": ")
    if not summary.has_footer and not summary.truncated:
        summary.truncated = True
        summary.truncation_reason = "no footer"
    return summary


def iter_messages(path: Path, topics: set[str] | None = None) -> Iterator[tuple[str, int, bytes]]:
    """(topic, log_time_ns, data) for each message, up to where the file was cut."""
    topic_of: dict[int, str] = {}
    try:
        for record in iter_records(path):
            if isinstance(record, mcap_records.Channel):
                topic_of[record.id] = record.topic
            elif isinstance(record, mcap_records.Message):
                topic = topic_of.get(record.channel_id)
                if topic is not None and (topics is None or topic in topics):
                    yield topic, record.log_time, record.data
    except _UNREADABLE:
        return


def read_json_series(path: Path, topic: str) -> tuple[list[int], list[dict[str, Any]]]:
    """All JSON messages of one topic: times [ns] and decoded messages."""
    times: list[int] = []
    messages: list[dict[str, Any]] = []
    for _, t_ns, data in iter_messages(path, {topic}):
        times.append(t_ns)
        messages.append(json.loads(data))
    return times, messages


def recover_log(path: Path, out_path: Path) -> LogSummary:
    """Rewrite everything readable from `path` (cut or whole) into a valid MCAP at `out_path`."""
    path, out_path = Path(path), Path(out_path)
    if path.resolve() == out_path.resolve():
        raise LogFileError(f"{out_path}: recover writes a new file; give another output path")
    output_file(out_path)
    summary = read_log(path, decode_events=False)
    schemas: dict[int, mcap_records.Schema] = {}
    channels: dict[int, mcap_records.Channel] = {}
    with out_path.open("wb") as stream:
        writer = Writer(stream, compression=CompressionType.ZSTD)
        writer.start(profile="", library="walker_sim recover")
        schema_ids: dict[int, int] = {}
        channel_ids: dict[int, int] = {}
        for record in _readable(path):
            if isinstance(record, mcap_records.Schema):
                if record.id in schemas:
                    continue
                schemas[record.id] = record
                schema_ids[record.id] = writer.register_schema(
                    record.name, record.encoding, record.data
                )
            elif isinstance(record, mcap_records.Channel):
                if record.id in channels:
                    continue
                channels[record.id] = record
                channel_ids[record.id] = writer.register_channel(
                    record.topic,
                    record.message_encoding,
                    schema_ids.get(record.schema_id, 0),
                    dict(record.metadata),
                )
            elif isinstance(record, mcap_records.Message):
                if record.channel_id in channel_ids:
                    writer.add_message(
                        channel_ids[record.channel_id],
                        record.log_time,
                        record.data,
                        record.publish_time,
                        record.sequence,
                    )
            elif isinstance(record, mcap_records.Metadata):
                writer.add_metadata(record.name, dict(record.metadata))
        if summary.verdict is None:
            writer.add_metadata(
                METADATA_VERDICT,
                {"status": "truncated", "reason": summary.truncation_reason or "no verdict"},
            )
        writer.finish()
    return read_log(out_path, decode_events=True)


def _readable(path: Path) -> Iterator[mcap_records.McapRecord]:
    try:
        yield from iter_records(path)
    except _UNREADABLE:
        return


def read_json_fields(path: Path | str) -> dict[str, set[str]]:
    """The fields each JSON topic's JSON Schema declares (``properties``), by topic."""
    schemas: dict[int, mcap_records.Schema] = {}
    fields: dict[str, set[str]] = {}
    for record in _readable(Path(path)):
        if isinstance(record, mcap_records.Schema):
            schemas[record.id] = record
        elif isinstance(record, mcap_records.Channel) and record.message_encoding == "json":
            schema = schemas.get(record.schema_id)
            if schema is None or schema.encoding != "jsonschema":
                continue
            try:
                properties = json.loads(schema.data).get("properties", {})
            except (ValueError, AttributeError):
                continue
            fields[record.topic] = set(properties) if isinstance(properties, dict) else set()
        elif isinstance(record, mcap_records.Message):
            continue
    return fields


# -- columns for plotting ------------------------------------------------------------------------


@dataclass
class Series:
    """One JSON topic as columns: log times [s] and one float array per numeric field.

    A field missing from some messages is NaN there; booleans become 0.0 / 1.0. List-valued
    fields (``polygon_x_m``) and strings are kept per message in `lists` and `strings`.
    """

    topic: str
    t_s: np.ndarray
    fields: dict[str, np.ndarray] = field(default_factory=dict)
    lists: dict[str, list[list[float]]] = field(default_factory=dict)
    strings: dict[str, list[str]] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.t_s.shape[0])

    def has(self, name: str) -> bool:
        return name in self.fields and bool(np.isfinite(self.fields[name]).any())

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.fields[name]
        except KeyError:
            known = ", ".join(sorted(self.fields)) or "none"
            raise LogFileError(
                f"{self.topic} has no numeric field {name!r} (fields: {known})"
            ) from None


def read_series(path: Path | str, topics: set[str]) -> dict[str, Series]:
    """The JSON messages of `topics`, in one pass, as :class:`Series` (topics without messages
    are left out). Reads up to where a cut file ends."""
    raw: dict[str, tuple[list[int], list[dict[str, Any]]]] = {}
    for topic, t_ns, data in iter_messages(Path(path), topics):
        try:
            message = json.loads(data)
        except ValueError:
            continue
        if isinstance(message, dict):
            times, messages = raw.setdefault(topic, ([], []))
            times.append(t_ns)
            messages.append(message)
    return {topic: _columns(topic, times, messages) for topic, (times, messages) in raw.items()}


def _columns(topic: str, times: list[int], messages: list[dict[str, Any]]) -> Series:
    series = Series(topic=topic, t_s=np.asarray(times, dtype=np.int64) / NS_PER_S)
    n = len(messages)
    names: dict[str, None] = {}
    for message in messages:
        names.update(dict.fromkeys(message))
    for name in names:
        values = [m.get(name) for m in messages]
        sample = next((v for v in values if v is not None), None)
        if isinstance(sample, bool | int | float):
            column = np.full(n, np.nan)
            for i, v in enumerate(values):
                if isinstance(v, bool | int | float):
                    column[i] = float(v)
            series.fields[name] = column
        elif isinstance(sample, list):
            series.lists[name] = [v if isinstance(v, list) else [] for v in values]
        elif isinstance(sample, str):
            series.strings[name] = [v if isinstance(v, str) else "" for v in values]
    return series


# -- structural checks ---------------------------------------------------------------------------

#: Typed (protobuf) topics a walker_sim log may carry, and the schema each must have.
TYPED_TOPIC_SCHEMAS = {
    "/log": "foxglove.Log",
    "/scene": "foxglove.SceneUpdate",
    "/tf": "foxglove.FrameTransforms",
    "/markers": "foxglove.SceneUpdate",
}

_MAGIC = b"\x89MCAP0\r\n"
_JSON_TYPES: dict[str, tuple[type, ...]] = {
    "number": (int, float),
    "integer": (int,),
    "boolean": (bool,),
    "string": (str,),
    "array": (list,),
    "object": (dict,),
}


@dataclass
class LogCheck:
    """What `walker-sim log doctor` found: `problems` is empty for a sound log."""

    path: Path
    problems: list[str]
    messages: int
    channels: int

    @property
    def ok(self) -> bool:
        return not self.problems


class _NonFinite:
    """Stands for a NaN or Infinity token while JSON is decoded, so it can be located."""


_NON_FINITE = _NonFinite()


def _non_finite_keys(value: Any, prefix: str = "") -> list[str]:
    if value is _NON_FINITE:
        return [prefix or "(message)"]
    if isinstance(value, dict):
        return [k for key, v in value.items() for k in _non_finite_keys(v, f"{prefix}{key}")]
    if isinstance(value, list):
        return [k for i, v in enumerate(value) for k in _non_finite_keys(v, f"{prefix}[{i}]")]
    return []


@dataclass
class _ChannelCheck:
    topic: str
    schema_name: str
    schema_encoding: str
    message_encoding: str
    properties: dict[str, str] | None  # field -> JSON type, when the schema forbids others
    count: int = 0
    last_ns: int | None = None
    backwards: int = 0
    first_backwards_s: float = 0.0
    undecodable: int = 0
    non_finite: int = 0
    first_non_finite: str = ""
    bad_fields: dict[str, str] = field(default_factory=dict)


def _json_properties(schema_encoding: str, data: bytes) -> dict[str, str] | None:
    if schema_encoding != "jsonschema":
        return None
    try:
        schema = json.loads(data)
    except ValueError:
        return None
    if not isinstance(schema, dict) or schema.get("additionalProperties", True) is not False:
        return None
    props = schema.get("properties", {})
    return {k: str(v.get("type", "")) for k, v in props.items() if isinstance(v, dict)}


def check_log(path: Path | str) -> LogCheck:
    """Structural checks of a log: magic, footer and summary, chunk CRCs, per-channel monotonic
    timestamps, schema names of typed topics, JSON messages that decode, match their schema and
    hold no NaN, run metadata and verdict present.

    Raises LogFileError when the file is not MCAP at all (nothing to check).
    """
    path = Path(path)
    problems: list[str] = []
    with _open(path) as stream:
        head = stream.read(8)
        if head != _MAGIC:
            raise LogFileError(f"{path}: not an MCAP file (bad magic {head!r})")
        size = stream.seek(0, 2)
        stream.seek(size - 8 if size >= 16 else 0)
        ends_with_magic = size >= 16 and stream.read(8) == _MAGIC
        stream.seek(0)
        channels, metadata, footer, stream_error = _check_stream(stream)
    streamed = sum(c.count for c in channels.values())
    last_ns = max((c.last_ns for c in channels.values() if c.last_ns is not None), default=0)
    if footer is None and (stream_error is None or _is_cut(stream_error)):
        problems.append(
            f"the file ends before its footer: it was cut short after {streamed} messages "
            f"(up to {last_ns / NS_PER_S:.3f} s); `walker-sim log recover` rewrites what it holds"
        )
    elif stream_error is not None or footer is None:
        reason = f"{type(stream_error).__name__}: {stream_error}".rstrip(": ")
        problems.append(f"the records break off after {streamed} messages: {reason}")
    elif not ends_with_magic:
        problems.append("the file does not end with the MCAP magic after its footer")
    elif footer.summary_start == 0:
        problems.append("no summary section (no index: viewers must scan the whole file)")
    else:
        problems.extend(_check_summary(path, streamed))
    problems.extend(_channel_problems(channels))
    if METADATA_RUN not in metadata:
        problems.append(f"no {METADATA_RUN!r} metadata record (which scenario ran is unknown)")
    if METADATA_VERDICT not in metadata:
        problems.append(f"no {METADATA_VERDICT!r} metadata record: the run did not finish")
    elif not metadata[METADATA_VERDICT].get("status"):
        problems.append(f"the {METADATA_VERDICT!r} metadata record has no status")
    return LogCheck(
        path=path,
        problems=problems,
        messages=streamed,
        channels=len(channels),
    )


def _check_stream(
    stream: BinaryIO,
) -> tuple[
    dict[int, _ChannelCheck],
    dict[str, dict[str, str]],
    mcap_records.Footer | None,
    Exception | None,
]:
    schemas: dict[int, mcap_records.Schema] = {}
    channels: dict[int, _ChannelCheck] = {}
    metadata: dict[str, dict[str, str]] = {}
    footer: mcap_records.Footer | None = None
    error: Exception | None = None
    reader = StreamReader(stream, skip_magic=False, emit_chunks=False, validate_crcs=True)
    try:
        for record in reader.records:
            if isinstance(record, mcap_records.Schema):
                schemas[record.id] = record
            elif isinstance(record, mcap_records.Channel):
                if record.id in channels:
                    continue
                schema = schemas.get(record.schema_id)
                channels[record.id] = _ChannelCheck(
                    topic=record.topic,
                    schema_name=schema.name if schema else "",
                    schema_encoding=schema.encoding if schema else "",
                    message_encoding=record.message_encoding,
                    properties=_json_properties(schema.encoding, schema.data) if schema else None,
                )
            elif isinstance(record, mcap_records.Message):
                channel = channels.get(record.channel_id)
                if channel is not None:
                    _check_message(channel, record)
            elif isinstance(record, mcap_records.Metadata):
                metadata[record.name] = dict(record.metadata)
            elif isinstance(record, mcap_records.Footer):
                footer = record
    except _UNREADABLE as exc:
        error = exc
    return channels, metadata, footer, error


def _check_message(channel: _ChannelCheck, record: mcap_records.Message) -> None:
    channel.count += 1
    t_ns = record.log_time
    if channel.last_ns is not None and t_ns < channel.last_ns:
        if not channel.backwards:
            channel.first_backwards_s = t_ns / NS_PER_S
        channel.backwards += 1
    channel.last_ns = t_ns
    if channel.message_encoding != "json":
        return
    try:
        message = json.loads(record.data, parse_constant=lambda _: _NON_FINITE)
    except ValueError:
        channel.undecodable += 1
        return
    if not isinstance(message, dict):
        channel.undecodable += 1
        return
    bad = _non_finite_keys(message)
    if bad:
        if not channel.non_finite:
            channel.first_non_finite = f"{bad[0]} at {t_ns / NS_PER_S:.3f} s"
        channel.non_finite += 1
    if channel.properties is not None:
        for key, value in message.items():
            kind = channel.properties.get(key)
            if kind is None:
                channel.bad_fields.setdefault(key, "not in the schema")
            elif value is not _NON_FINITE and kind in _JSON_TYPES:
                types = _JSON_TYPES[kind]
                is_bool = isinstance(value, bool)
                if not isinstance(value, types) or (is_bool and bool not in types):
                    channel.bad_fields.setdefault(
                        key, f"{type(value).__name__} where the schema says {kind}"
                    )


def _channel_problems(channels: dict[int, _ChannelCheck]) -> list[str]:
    problems: list[str] = []
    if not channels:
        problems.append("no channels")
    elif not any(c.count for c in channels.values()):
        problems.append("no messages")
    for c in sorted(channels.values(), key=lambda c: c.topic):
        expected = TYPED_TOPIC_SCHEMAS.get(c.topic)
        if expected is not None and c.schema_name != expected:
            problems.append(f"{c.topic}: schema {c.schema_name!r}, expected {expected!r}")
        if expected is not None and (c.message_encoding, c.schema_encoding) != (
            "protobuf",
            "protobuf",
        ):
            problems.append(
                f"{c.topic}: message encoding {c.message_encoding!r} with a "
                f"{c.schema_encoding!r} schema, expected protobuf"
            )
        if c.message_encoding == "json" and c.schema_encoding != "jsonschema":
            problems.append(f"{c.topic}: JSON messages without a JSON Schema")
        if c.backwards:
            problems.append(
                f"{c.topic}: {c.backwards} message(s) earlier than the one before "
                f"(first at {c.first_backwards_s:.3f} s)"
            )
        if c.undecodable:
            problems.append(f"{c.topic}: {c.undecodable} message(s) are not JSON objects")
        if c.non_finite:
            problems.append(
                f"{c.topic}: {c.non_finite} message(s) hold NaN or Infinity "
                f"(first: {c.first_non_finite})"
            )
        for key, what in sorted(c.bad_fields.items()):
            problems.append(f"{c.topic}: field {key!r}: {what}")
    return problems


def _check_summary(path: Path, streamed: int) -> list[str]:
    """The indexed view of the file (what viewers use) must agree with the records."""
    try:
        with path.open("rb") as stream:
            summary = make_reader(stream).get_summary()
    except _UNREADABLE as exc:
        return [f"the summary section does not parse: {type(exc).__name__}: {exc}"]
    if summary is None:
        return ["no summary section (no index: viewers must scan the whole file)"]
    if summary.statistics is None:
        return ["the summary section has no statistics record"]
    if summary.statistics.message_count != streamed:
        return [
            f"the summary counts {summary.statistics.message_count} messages, the file holds "
            f"{streamed}"
        ]
    return []


# -- body poses from /tf -------------------------------------------------------------------------


@dataclass
class BodyPoses:
    """Poses of named frames in ``world`` over time, from ``foxglove.FrameTransforms`` messages.

    `positions_m` is (n, frames, 3); `quats_wxyz` is (n, frames, 4) in MuJoCo's (w, x, y, z) order
    (Foxglove's (x, y, z, w) reordered). A frame missing from a message keeps NaN there.
    """

    t_s: np.ndarray
    frames: tuple[str, ...]
    positions_m: np.ndarray
    quats_wxyz: np.ndarray


def _wire_fields(buf: bytes) -> Iterator[tuple[int, int, Any]]:
    """(field number, wire type, value) of a protobuf message: varints as int, the rest bytes."""
    i, n = 0, len(buf)
    while i < n:
        key, i = _wire_varint(buf, i)
        number, wire = key >> 3, key & 7
        value: int | bytes
        if wire == 0:
            value, i = _wire_varint(buf, i)
        elif wire == 1:
            value, i = buf[i : i + 8], i + 8
        elif wire == 2:
            size, i = _wire_varint(buf, i)
            value, i = buf[i : i + size], i + size
        elif wire == 5:
            value, i = buf[i : i + 4], i + 4
        else:
            raise ValueError(f"unsupported protobuf wire type {wire}")
        yield number, wire, value


def _wire_varint(buf: bytes, i: int) -> tuple[int, int]:
    shift = value = 0
    while True:
        byte = buf[i]
        i += 1
        value |= (byte & 0x7F) << shift
        if not byte & 0x80:
            return value, i
        shift += 7


def _doubles(buf: bytes, count: int) -> list[float]:
    """A Vector3 (count 3) or Quaternion (count 4): fields 1..count, doubles, zeros omitted."""
    out = [0.0] * count
    for number, wire, value in _wire_fields(buf):
        if wire == 1 and 1 <= number <= count:
            out[number - 1] = struct.unpack("<d", value)[0]
    return out


def read_body_poses(path: Path | str, topic: str = "/tf") -> BodyPoses:
    """Every ``foxglove.FrameTransforms`` message on `topic`, decoded (no protobuf package needed:
    the fields are those of the public Foxglove schema: FrameTransforms.transforms = 1;
    FrameTransform child_frame_id = 3, translation = 4, rotation = 5; Vector3 x, y, z = 1-3;
    Quaternion x, y, z, w = 1-4).

    Raises LogFileError when the log has no such messages.
    """
    path = Path(path)
    times: list[int] = []
    samples: list[dict[str, tuple[list[float], list[float]]]] = []
    frames: dict[str, None] = {}
    for _, t_ns, data in iter_messages(path, {topic}):
        sample: dict[str, tuple[list[float], list[float]]] = {}
        try:
            for number, wire, transform in _wire_fields(data):
                if number != 1 or wire != 2:
                    continue
                child, position, quat_xyzw = "", [0.0] * 3, [0.0, 0.0, 0.0, 1.0]
                for n, w, value in _wire_fields(transform):
                    if n == 3 and w == 2:
                        child = value.decode("utf-8")
                    elif n == 4 and w == 2:
                        position = _doubles(value, 3)
                    elif n == 5 and w == 2:
                        quat_xyzw = _doubles(value, 4)
                x, y, z, qw = quat_xyzw
                sample[child] = (position, [qw, x, y, z])
                frames[child] = None
        except (ValueError, IndexError, struct.error) as exc:
            raise LogFileError(
                f"{path}: {topic} message at {t_ns / NS_PER_S:.3f} s does not decode as "
                f"foxglove.FrameTransforms: {exc}"
            ) from exc
        times.append(t_ns)
        samples.append(sample)
    if not samples:
        raise LogFileError(f"{path}: no {topic} messages (body transforms) in the log")
    names = tuple(frames)
    positions = np.full((len(samples), len(names), 3), np.nan)
    quats = np.full((len(samples), len(names), 4), np.nan)
    index = {name: k for k, name in enumerate(names)}
    for i, sample in enumerate(samples):
        for name, (position, quat) in sample.items():
            positions[i, index[name]] = position
            quats[i, index[name]] = quat
    return BodyPoses(
        t_s=np.asarray(times, dtype=np.int64) / NS_PER_S,
        frames=names,
        positions_m=positions,
        quats_wxyz=quats,
    )
