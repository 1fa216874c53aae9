"""Reading run logs: messages, attachments, the last checkpoint, a run's summary.

A log that was closed properly is read through its index (``mcap.reader``); a killed one
(no summary or footer) linearly, keeping every chunk whose CRC checks out, up to the first
torn record (see :mod:`r2op.run.log`). Nothing here imports pinocchio.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mcap.reader import make_reader
from mcap.records import Attachment as McapAttachment
from mcap.records import Channel, Chunk, Footer, Message, Metadata, Schema
from mcap.stream_reader import StreamReader, breakup_chunk


def last_checkpoint(path: str | Path) -> dict[str, Any] | None:
    """The last ``/r2op/checkpoint`` of a run log (a killed writer's file too), if any."""
    last = None
    for message in iter_messages(path, topics=["/r2op/checkpoint"]):
        last = message.data
    return last


# --------------------------------------------------------------------------------- reading


@dataclass(frozen=True)
class LogMessage:
    """A decoded message of a run log.

    Attributes:
        topic: channel topic.
        schema: schema name.
        time: log time [s].
        data: the JSON message.
    """

    topic: str
    schema: str
    time: float
    data: dict[str, Any]


@dataclass(frozen=True)
class LogAttachment:
    """A file stored in the log."""

    name: str
    media_type: str
    data: bytes = field(repr=False)


@dataclass(frozen=True)
class SubtaskOutcome:
    """How a subtask went.

    Attributes:
        name: the subtask.
        index: its position in the operation.
        status: ``ok``, ``fault``, ``skipped``, … or ``running`` when the log ends before
            the subtask did.
        start: start time [s].
        end: end time [s], if it ended.
        message: the end event's message.
    """

    name: str
    index: int
    status: str
    start: float
    end: float | None
    message: str

    @property
    def duration(self) -> float | None:
        """End minus start [s]."""
        return None if self.end is None else self.end - self.start


@dataclass(frozen=True)
class Violation:
    """The worst error of one constraint over the run.

    Attributes:
        constraint: the error's name (``argos tilt``, ``<constraint> position``, …).
        value: the error [m or rad].
        tolerance: what it is measured against, if anything.
        unit: ``m`` or ``rad``.
        subtask: the subtask it happened in.
        time: the time of the ``/r2op/constraints`` message holding it [s]: each message
            holds the worst since the previous one, so the sample was at most one log
            period (20 ms at 50 Hz) earlier.
    """

    constraint: str
    value: float
    tolerance: float | None
    unit: str
    subtask: str
    time: float


@dataclass(frozen=True)
class RunLog:
    """What a run log says (see :func:`read_log`).

    Attributes:
        path: the file.
        complete: whether the file has its summary and footer (it was closed).
        problem: why reading stopped early (a killed writer), if it did.
        metadata: metadata records by name.
        attachments: stored files.
        topics: message count per topic.
        schemas: schema name per topic.
        subtasks: outcome per subtask, in start order.
        faults: ``/r2op/fault`` messages.
        worst: worst error per constraint, largest first.
        stop: the ``run_end`` event, if written.
        start_time: first log time [s].
        end_time: last log time [s].
    """

    path: Path
    complete: bool
    problem: str | None
    metadata: dict[str, dict[str, str]]
    attachments: tuple[LogAttachment, ...]
    topics: dict[str, int]
    schemas: dict[str, str]
    subtasks: tuple[SubtaskOutcome, ...]
    faults: tuple[dict[str, Any], ...]
    worst: tuple[Violation, ...]
    stop: dict[str, Any] | None
    start_time: float
    end_time: float

    @property
    def message_count(self) -> int:
        """Messages read."""
        return sum(self.topics.values())

    @property
    def run(self) -> dict[str, str]:
        """The ``r2op.run`` metadata (empty when absent)."""
        return self.metadata.get("r2op.run", {})


@dataclass
class _Records:
    messages: list[LogMessage] = field(default_factory=list)
    counts: dict[str, int] = field(default_factory=dict)
    first: float | None = None
    last: float | None = None
    attachments: list[LogAttachment] = field(default_factory=list)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    schemas: dict[str, str] = field(default_factory=dict)
    footer: bool = False
    problem: str | None = None


def _scan(path: Path, topics: set[str] | None = None) -> _Records:
    """Read every complete record linearly, stopping at the first incomplete one; decode
    the messages of ``topics`` (all when ``None``), count and time all of them."""
    out = _Records()
    schema_names: dict[int, str] = {}
    channels: dict[int, Channel] = {}

    def message(record: Message) -> None:
        channel = channels[record.channel_id]
        time = record.log_time / 1e9
        out.counts[channel.topic] = out.counts.get(channel.topic, 0) + 1
        out.first = time if out.first is None else min(out.first, time)
        out.last = time if out.last is None else max(out.last, time)
        if topics is None or channel.topic in topics:
            name = schema_names.get(channel.schema_id, "")
            out.messages.append(LogMessage(channel.topic, name, time, json.loads(record.data)))

    def handle(record: object) -> None:
        if isinstance(record, Schema):
            schema_names[record.id] = record.name
        elif isinstance(record, Channel):
            channels[record.id] = record
            out.schemas[record.topic] = schema_names.get(record.schema_id, "")
        elif isinstance(record, Message):
            message(record)

    with path.open("rb") as stream:
        reader = StreamReader(stream, emit_chunks=True, validate_crcs=True)
        try:
            for record in reader.records:
                if isinstance(record, Chunk):
                    # A chunk is used only when it is whole (its CRC checks out).
                    for inner in breakup_chunk(record, validate_crc=True):
                        handle(inner)
                elif isinstance(record, McapAttachment):
                    out.attachments.append(
                        LogAttachment(record.name, record.media_type, bytes(record.data))
                    )
                elif isinstance(record, Metadata):
                    out.metadata[record.name] = dict(record.metadata)
                elif isinstance(record, Footer):
                    out.footer = True
                else:
                    handle(record)
        except Exception as error:  # a torn last record: McapError, struct or zstd errors
            name = type(error).__name__
            out.problem = f"{name}: {error}" if str(error) else name
    return out


def iter_messages(path: str | Path, topics: Iterable[str] | None = None) -> Iterator[LogMessage]:
    """Every message of a run log in log-time order, also from a killed writer's file.

    A closed file is read with ``mcap.reader.make_reader`` (indexed, every chunk's CRC
    checked); a file without a footer, or one whose chunks do not all check out, is read
    linearly, keeping the chunks before the first damaged one.
    """
    path = Path(path)
    wanted = None if topics is None else set(topics)
    indexed, _, _ = _indexed(path, wanted)
    if indexed is not None:
        yield from indexed
        return
    yield from sorted(_scan(path, wanted).messages, key=lambda m: m.time)


def damage(path: str | Path) -> str | None:
    """Why a *closed* log (it has its summary) does not read through, or ``None``. A killed
    writer's file has no summary: its torn end is not damage."""
    return _indexed(Path(path), None)[1]


@dataclass(frozen=True)
class ResumePoint:
    """What resuming from a run log needs (:func:`resume_point`).

    Attributes:
        checkpoint: the last ``/r2op/checkpoint`` (:func:`last_checkpoint`), if any.
        run: the ``r2op.run`` metadata (:attr:`RunLog.run`).
        damage: why a closed log does not read through (:func:`damage`), or ``None``.
    """

    checkpoint: dict[str, Any] | None
    run: dict[str, str]
    damage: str | None


def resume_point(path: str | Path) -> ResumePoint:
    """The last checkpoint, run metadata and damage of a run log, read once: through the
    index for a closed log whose chunks all check out, else linearly (a killed writer's
    file). A damaged log is read linearly up to its damaged chunk, and its checkpoints
    through the index, which may still read them all (:func:`last_checkpoint`)."""
    path = Path(path)
    topic = "/r2op/checkpoint"
    messages, damaged, metadata = _indexed(path, None)
    if messages is None:
        records = _scan(path, {topic})
        metadata = records.metadata
        if damaged is not None:
            messages = _indexed(path, {topic})[0]
        if messages is None:
            messages = sorted(records.messages, key=lambda m: m.time)
    checkpoint = next((m.data for m in reversed(messages) if m.topic == topic), None)
    return ResumePoint(checkpoint, metadata.get("r2op.run", {}), damaged)


def _indexed(
    path: Path, wanted: set[str] | None
) -> tuple[list[LogMessage] | None, str | None, dict[str, dict[str, str]]]:
    """The messages and metadata of a closed file through its index, every chunk's CRC
    checked: ``(messages, None, metadata)``; ``(None, why, {})`` when a chunk does not check
    out; ``(None, None, {})`` for a file without a summary (a killed writer's) or without
    chunks."""
    with path.open("rb") as stream:
        reader = make_reader(stream, validate_crcs=True)
        try:
            summary = reader.get_summary()
        except Exception:  # no footer: a killed writer's file
            return None, None, {}
        if summary is None or not summary.chunk_indexes:
            return None, None, {}
        try:
            messages = [
                LogMessage(
                    channel.topic,
                    "" if schema is None else schema.name,
                    record.log_time / 1e9,
                    json.loads(record.data),
                )
                for schema, channel, record in reader.iter_messages(topics=wanted)
            ]
        except Exception as error:  # a chunk whose CRC (or compression) does not check out
            why = f"{type(error).__name__}: {error}" if str(error) else type(error).__name__
            return None, why, {}
        metadata = {record.name: dict(record.metadata) for record in reader.iter_metadata()}
        return messages, None, metadata


def read_log(path: str | Path) -> RunLog:
    """Summarise a run log: what ran, per-subtask outcome and timing, faults, worst
    constraint errors, attachments and metadata. Reads killed writers' files too."""
    path = Path(path)
    records = _scan(path, {"/r2op/subtask", "/r2op/fault", "/r2op/constraints"})
    messages = sorted(records.messages, key=lambda m: m.time)
    outcomes: dict[tuple[int, str], SubtaskOutcome] = {}
    faults: list[dict[str, Any]] = []
    worst: dict[str, Violation] = {}
    stop: dict[str, Any] | None = None
    for m in messages:
        if m.topic == "/r2op/subtask":
            key = (int(m.data["index"]), str(m.data["subtask"]))
            if m.data["event"] == "start":
                outcomes[key] = SubtaskOutcome(key[1], key[0], "running", m.time, None, "")
            elif m.data["event"] == "end":
                begun = outcomes.get(key)
                start = begun.start if begun else m.time - float(m.data.get("duration", 0.0))
                outcomes[key] = SubtaskOutcome(
                    key[1], key[0], str(m.data["status"]), start, m.time, str(m.data["message"])
                )
            else:
                stop = m.data
        elif m.topic == "/r2op/fault":
            faults.append(m.data)
        elif m.topic == "/r2op/constraints":
            for e in m.data["errors"]:
                best = worst.get(e["name"])
                if best is None or abs(e["value"]) > abs(best.value):
                    worst[e["name"]] = Violation(
                        e["name"], e["value"], e["tolerance"], e["unit"], m.data["subtask"], m.time
                    )
    return RunLog(
        path=path,
        complete=records.footer,
        problem=records.problem,
        metadata=records.metadata,
        attachments=tuple(records.attachments),
        topics=records.counts,
        schemas=records.schemas,
        subtasks=tuple(sorted(outcomes.values(), key=lambda o: (o.start, o.index))),
        faults=tuple(faults),
        worst=tuple(sorted(worst.values(), key=lambda v: -abs(v.value))),
        stop=stop,
        start_time=records.first or 0.0,
        end_time=records.last or 0.0,
    )
