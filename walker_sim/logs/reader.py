"""Reading walker_sim MCAP logs, whole or cut short (a killed run), and recovering them.

The reader streams records front to back, so it reads everything up to the point where a file was
cut (the last flushed chunk) and says that it was cut, rather than failing on the missing summary.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

from mcap import records as mcap_records
from mcap.exceptions import McapError
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer

from walker_sim.errors import LogFileError
from walker_sim.logs.recorder import EVENTS_TOPIC, METADATA_RUN, METADATA_VERDICT, NS_PER_S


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
    except (McapError, EOFError, ValueError, OSError) as exc:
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
    except (McapError, EOFError, ValueError, OSError):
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
    summary = read_log(path, decode_events=False)
    schemas: dict[int, mcap_records.Schema] = {}
    channels: dict[int, mcap_records.Channel] = {}
    out_path.parent.mkdir(parents=True, exist_ok=True)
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
    except (McapError, EOFError, ValueError, OSError):
        return
