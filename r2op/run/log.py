"""Writing run logs: MCAP files that Foxglove plays back and ``r2op inspect`` summarises
(reading: :mod:`r2op.run.log_reader`; the messages: :mod:`r2op.run.messages`).

Channels carry JSON messages; their schemas (:mod:`r2op.run.schemas`, encoding
``jsonschema``, each stored once however many channels use it) use Foxglove's type names
where Foxglove has one:

- ``/tf`` (``foxglove.FrameTransforms``): the moving links (parent link → link; the root link
  from ``world``) and every object (an attached one from its link);
- ``/tf_static`` (``foxglove.FrameTransforms``): links on fixed joints, written once;
- ``/joint_states`` (``foxglove.JointStates``): joint positions [rad] and velocities [rad/s];
- ``/scene`` (``foxglove.SceneUpdate``): handrails, rack, bags, collision shapes;
- ``/robot_description`` (``std_msgs/String``): ``{"data": URDF}``, the robot's URDF with its
  collision model as ``<visual>`` elements (:mod:`r2op.robot.visual_urdf`), written once at
  the log's first message, for Foxglove's URDF layer;
- ``/log`` (``foxglove.Log``): events, faults and the reason the run stopped;
- ``/r2op/subtask`` (``r2op.SubtaskEvent``): subtask start and end with status, ``run_end``;
- ``/r2op/plan`` (``r2op.Plan``): the planned trajectory of each subtask;
- ``/r2op/constraints`` (``r2op.ConstraintErrors``): constraint errors per sample;
- ``/r2op/fault`` (``r2op.Fault``): faults.

Attachments hold the operation YAML, the compiled operation and the robot description;
metadata record ``r2op.run`` holds the r2op version, seed, operation, robot, the compiled
operation's fingerprints (``compiled_sha256``, and ``subtask_sha256`` per subtask: what
``--resume`` compares) and the wall-clock start time (``SOURCE_DATE_EPOCH`` when set). Every
other time is the simulation clock [s] (log time in ns), so two runs with one seed write the
same messages, and with ``SOURCE_DATE_EPOCH`` set the same bytes.

Interruption. The file is written through an unbuffered stream, so each chunk reaches the
operating system as soon as it is complete: a killed writer (SIGKILL; a power cut also needs
an fsync) loses only the open chunk (< ``chunk_size`` bytes of messages), and nothing written
before the last :meth:`RunLogWriter.flush`, which runs at every subtask end, fault and run
end. A killed file has no summary or footer, which ``mcap.reader.make_reader`` needs for
indexed reads; ``iter_messages`` and ``read_log`` then read the data section
linearly, keep every chunk whose CRC checks out and stop at the first torn record. The
context manager closes the file on every exit path and, on an exception (including
``KeyboardInterrupt``), first writes a ``/log`` message and a ``run_end`` subtask event
saying why it stopped.

Chunk size trade-off, measured on a 10 s r2c6 execution logged at 50 Hz (1018 messages,
4.7 MB of JSON, about 460 kB per simulated second), zstd: 16 KiB chunks 531 kB, 32 KiB
347 kB, 64 KiB 257 kB, 128 KiB 212 kB, 256 KiB 186 kB, 1 MiB 170 kB; unchunked writing
(``use_chunking=False``) loses nothing on a kill but stores 4.7 MB (no compression) without
a chunk index. The default, 128 KiB, costs 25 % more than 1 MiB chunks and bounds the loss
to about 0.3 s of logged motion.
"""

from __future__ import annotations

import datetime as dt
import json
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import IO, TYPE_CHECKING, Any, Literal, cast

import numpy as np
import numpy.typing as npt
from mcap.writer import CompressionType, Writer

import r2op
from r2op.run import schemas
from r2op.run.messages import (
    STAMP,
    ConstraintError,
    FrameTree,
    SceneEntity,
    SubtaskEvent,
    SubtaskStatus,
    Transform,
    array_json,
    joint_states_template,
    json_bytes,
    number_texts,
    quaternions,
    state_objects,
    timestamp,
    to_ns,
    transforms_template,
)

if TYPE_CHECKING:
    from r2op.plan.trajectory import Trajectory
    from r2op.robot.model import Robot
    from r2op.run.backend import ExecutionResult, Fault, MeasuredState

FloatArray = npt.NDArray[np.float64]
Level = Literal["debug", "info", "warning", "error", "fatal"]
LEVELS: dict[str, int] = {"debug": 1, "info": 2, "warning": 3, "error": 4, "fatal": 5}
DEFAULT_CHUNK_SIZE = 128 * 1024
TOPICS: dict[str, str] = {
    "/tf": "foxglove.FrameTransforms",
    "/tf_static": "foxglove.FrameTransforms",
    "/joint_states": "foxglove.JointStates",
    "/scene": "foxglove.SceneUpdate",
    "/robot_description": "std_msgs/String",
    "/log": "foxglove.Log",
    "/r2op/subtask": "r2op.SubtaskEvent",
    "/r2op/plan": "r2op.Plan",
    "/r2op/constraints": "r2op.ConstraintErrors",
    "/r2op/fault": "r2op.Fault",
    "/r2op/checkpoint": "r2op.Checkpoint",
}
"""Every channel of a run log and its schema name."""


def _wall_clock_start() -> dt.datetime:
    """Now (UTC), or ``SOURCE_DATE_EPOCH`` (seconds since 1970, UTC) when it is set: then
    two runs with one seed write byte-identical logs (reproducible-builds.org's variable)."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH", "").strip()
    if epoch.isdigit():
        return dt.datetime.fromtimestamp(int(epoch), dt.UTC)
    return dt.datetime.now(dt.UTC)


class LogWriteError(OSError):
    """The run log's file could not be opened or written (a full disk, a file size limit):
    what reached the file before still reads."""


class _DirectFile:
    """An unbuffered binary file: every ``write`` reaches the operating system at once.

    ``mcap.writer.Writer`` wraps raw streams in a ``BufferedWriter``; this object is not a
    ``RawIOBase``, so it is used as is.
    """

    def __init__(self, path: Path) -> None:
        self._path = path
        try:
            self._fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        except OSError as error:
            raise LogWriteError(error.errno, error.strerror, str(path)) from error
        self._position = 0

    def write(self, data: bytes) -> int:
        view = memoryview(data)
        while view:
            try:
                written = os.write(self._fd, view)
            except OSError as error:
                raise LogWriteError(error.errno, error.strerror, str(self._path)) from error
            view = view[written:]
        self._position += len(data)
        return len(data)

    def tell(self) -> int:
        return self._position

    def flush(self) -> None:
        """Nothing is buffered here."""

    def fsync(self) -> None:
        os.fsync(self._fd)

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1


_COMPRESSION = {
    "zstd": CompressionType.ZSTD,
    "lz4": CompressionType.LZ4,
    "none": CompressionType.NONE,
}


class RunLogWriter:
    """Writes a run log (use as a context manager; see the module docstring).

    Args:
        path: the ``.mcap`` file to (over)write.
        operation: name of the operation run.
        seed: the run's seed.
        robot: the robot's name.
        start_time: wall-clock start (by default UTC now, or ``SOURCE_DATE_EPOCH`` when
            set); only stored as metadata.
        chunk_size: bytes of messages per chunk (bounds what a killed writer loses).
        compression: ``zstd``, ``lz4`` or ``none``.
        metadata: more ``r2op.run`` metadata entries.
    """

    def __init__(
        self,
        path: str | Path,
        *,
        operation: str = "",
        seed: int | None = None,
        robot: str = "",
        start_time: dt.datetime | None = None,
        chunk_size: int = DEFAULT_CHUNK_SIZE,
        compression: Literal["zstd", "lz4", "none"] = "zstd",
        metadata: Mapping[str, str] | None = None,
    ) -> None:
        self.path = Path(path)
        self._file = _DirectFile(self.path)
        self._writer = Writer(
            cast(IO[Any], self._file),
            chunk_size=chunk_size,
            compression=_COMPRESSION[compression],
        )
        self._writer.start(library=f"r2op/{r2op.__version__}")
        self._channels: dict[str, int] = {}
        self._static_written: list[FrameTree] = []
        self._sequence = 0
        self._last_time = 0.0
        self._closed = False
        schema_ids: dict[str, int] = {}  # each schema once, whichever channels share it
        for topic, schema_name in TOPICS.items():
            if schema_name not in schema_ids:
                schema_ids[schema_name] = self._writer.register_schema(
                    schema_name, "jsonschema", schemas.schema_text(schema_name)
                )
            self._channels[topic] = self._writer.register_channel(
                topic, "json", schema_ids[schema_name]
            )
        start = start_time or _wall_clock_start()
        self.add_metadata(
            "r2op.run",
            {
                "r2op_version": r2op.__version__,
                "operation": operation,
                "seed": "" if seed is None else str(seed),
                "robot": robot,
                "start_time": start.isoformat(),
                **(metadata or {}),
            },
        )
        self.flush()

    # ----------------------------------------------------------------------- life cycle

    def __enter__(self) -> RunLogWriter:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        if error is None:
            self.close()
        else:
            status: Literal["interrupted", "error"] = (
                "interrupted" if isinstance(error, KeyboardInterrupt) else "error"
            )
            name = type(error).__name__
            reason = f"{name}: {error}" if str(error) else name
            self.close(f"run stopped by {reason}", status=status)

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` ran."""
        return self._closed

    def flush(self) -> None:
        """End the open chunk so that everything written so far survives a kill."""
        self._writer.flush()  # type: ignore[no-untyped-call]

    def close(
        self,
        reason: str = "run completed",
        *,
        status: Literal["ok", "fault", "interrupted", "error"] = "ok",
    ) -> None:
        """Record why the run stopped (``/log`` and a ``run_end`` subtask event, 1 ns after
        the last message), write the summary and footer, and close the file. Idempotent."""
        if self._closed:
            return
        try:
            level: Level = "info" if status == "ok" else "error"
            time = (to_ns(self._last_time) + 1) / 1e9  # 1 ns after everything else
            self.write_log(time, reason, level)
            self.write_subtask(time, "", -1, "run_end", status, reason)
            self._writer.finish()  # type: ignore[no-untyped-call]
        finally:
            self._closed = True
            self._file.close()

    # ----------------------------------------------------------------------- raw records

    def write(self, topic: str, time: float, message: Mapping[str, Any]) -> None:
        """Write ``message`` (a JSON-able dict) on ``topic`` at simulation time [s]."""
        self._write_json(topic, time, json_bytes(message))

    def _write_json(self, topic: str, time: float, data: bytes) -> None:
        """Write the JSON text ``data`` on ``topic`` at simulation time [s]."""
        if self._closed:
            raise ValueError(f"run log {self.path} is closed")
        log_time = to_ns(time)
        self._last_time = max(self._last_time, time)
        self._sequence += 1
        self._writer.add_message(self._channels[topic], log_time, data, log_time, self._sequence)

    def add_attachment(
        self, name: str, data: bytes | str, media_type: str, time: float = 0.0
    ) -> None:
        """Store a file in the log (``create_time`` 0: contents must not depend on the clock)."""
        payload = data.encode() if isinstance(data, str) else data
        self._writer.add_attachment(0, to_ns(time), name, media_type, payload)

    def add_metadata(self, name: str, data: Mapping[str, str]) -> None:
        """Add a metadata record of string key-value pairs."""
        self._writer.add_metadata(name, {str(k): str(v) for k, v in data.items()})

    def attach_operation(self, text: str, name: str = "operation.yaml") -> None:
        """Store the operation's YAML source."""
        self.add_attachment(name, text, "application/yaml")

    def attach_compiled(
        self, compiled: Mapping[str, Any] | str, name: str = "compiled.json"
    ) -> None:
        """Store the compiled operation (a JSON-able dict, or its JSON text)."""
        text = compiled if isinstance(compiled, str) else json.dumps(compiled, indent=2)
        self.add_attachment(name, text, "application/json")

    def attach_robot(self, robot: Robot) -> None:
        """Store the robot's URDF, ``robot.yaml`` and any SRDF of its folder."""
        folder = robot.folder
        self.add_attachment(folder.urdf_path.name, folder.urdf_path.read_bytes(), "application/xml")
        for path in sorted(folder.path.iterdir()):
            if path.name == "robot.yaml":
                self.add_attachment(path.name, path.read_bytes(), "application/yaml")
            elif path.suffix == ".srdf":
                self.add_attachment(path.name, path.read_bytes(), "application/xml")

    # ----------------------------------------------------------------------- typed writers

    def write_robot_description(self, time: float, urdf: str) -> None:
        """One ``/robot_description`` message, ``{"data": urdf}`` (ROS ``std_msgs/String``'s
        shape, what Foxglove's URDF layer reads from a topic), stamped ``time`` [s]: write it
        once, at the log's first message (see :func:`r2op.robot.visual_urdf.visual_urdf`)."""
        self.write("/robot_description", time, {"data": urdf})

    def write_transforms(self, time: float, transforms: Iterable[Transform]) -> None:
        """One ``/tf`` message with every transform, stamped ``time`` [s]."""
        self.write("/tf", time, {"transforms": [t.message(time) for t in transforms]})

    def write_static_transforms(self, time: float, tree: FrameTree) -> None:
        """One ``/tf_static`` message with the fixed links of ``tree``."""
        self._static_written.append(tree)
        transforms = [t.message(time) for t in tree.static_transforms()]
        self.write("/tf_static", time, {"transforms": transforms})

    def write_joint_states(
        self,
        time: float,
        names: Sequence[str],
        positions: Sequence[float] | FloatArray,
        velocities: Sequence[float] | FloatArray | None = None,
    ) -> None:
        """One ``/joint_states`` message: positions [rad], velocities [rad/s]."""
        joints: list[dict[str, Any]] = []
        for k, name in enumerate(names):
            joint: dict[str, Any] = {"name": name, "position": float(positions[k])}
            if velocities is not None:
                joint["velocity"] = float(velocities[k])
            joints.append(joint)
        self.write("/joint_states", time, {"timestamp": timestamp(time), "joints": joints})

    def write_state(
        self,
        time: float,
        tree: FrameTree,
        q: FloatArray,
        joint_names: Sequence[str],
        objects: Mapping[str, tuple[str, FloatArray]] | None = None,
        velocities: FloatArray | None = None,
    ) -> None:
        """``/tf`` (moving links and objects) and ``/joint_states`` of configuration ``q``;
        the first call for ``tree`` also writes its ``/tf_static``."""
        self.write_states(
            [time],
            tree,
            np.asarray(q)[None],
            joint_names,
            objects,
            None if velocities is None else np.asarray(velocities)[None],
        )

    def write_states(
        self,
        times: Sequence[float] | FloatArray,
        tree: FrameTree,
        qs: FloatArray,
        joint_names: Sequence[str],
        objects: Mapping[str, tuple[str, FloatArray]] | None = None,
        velocities: FloatArray | None = None,
    ) -> None:
        """:meth:`write_state` of configurations ``qs`` (n, nq) at ``times`` [s] (n,), with
        joint ``velocities`` [rad/s] (n, nq − 7) if given, computed and encoded as a batch:
        the messages are those of n :meth:`write_state` calls (objects do not move)."""
        stamps = [float(t) for t in times]
        if not stamps:
            return
        if not any(t is tree for t in self._static_written):
            self.write_static_transforms(stamps[0], tree)
        poses = tree.link_poses(qs)
        values = np.concatenate([poses[..., :3, 3], quaternions(poses[..., :3, :3])], axis=-1)
        joints = np.asarray(qs)[:, 7:]
        if velocities is not None:
            joints = np.stack([joints, np.asarray(velocities)], axis=-1)
        if not (np.isfinite(values).all() and np.isfinite(joints).all()):
            raise ValueError("Out of range float values are not JSON compliant")
        tf = transforms_template(tree.moving, objects or {})
        states = joint_states_template(joint_names, velocities is not None)
        rows = values.reshape(len(stamps), -1).tolist()
        joint_rows = number_texts(joints.reshape(len(stamps), -1))
        for time, row, joint_row in zip(stamps, rows, joint_rows, strict=True):
            sec, nsec = divmod(to_ns(time), 1_000_000_000)
            stamp = f'{{"sec":{sec},"nsec":{nsec}}}'
            text = tf.replace(STAMP, stamp) % tuple(row)
            self._write_json("/tf", time, text.encode())
            self._write_json("/joint_states", time, (states % (sec, nsec, *joint_row)).encode())

    def write_execution(
        self,
        result: ExecutionResult,
        tree: FrameTree,
        joint_names: Sequence[str],
        *,
        rate: float = 50.0,
    ) -> None:
        """The measured motion of an execution at ``rate`` [Hz] (first and last sample
        always), with ``/fault`` when it faulted. Objects are drawn at their final state."""
        times, q = result.times, result.q
        if len(times) == 0:
            return
        keep = [0]
        clock = times.tolist()
        for k in range(1, len(clock)):
            if clock[k] - clock[keep[-1]] >= 1.0 / rate - 1e-9 or k == len(clock) - 1:
                keep.append(k)
        kept = np.array(keep)
        previous = np.concatenate([kept[:1], kept[:-1]])
        span = times[kept] - times[previous]
        moved = q[kept, 7:] - q[previous, 7:]
        safe = np.where(span > 0, span, 1.0)[:, None]
        velocity = np.where(span[:, None] > 0, moved / safe, 0.0)
        objects = state_objects(result.state)
        self.write_states(times[kept], tree, q[kept], joint_names, objects, velocity)
        if result.fault is not None:
            self.write_fault(result.fault)

    def write_scene(
        self,
        time: float,
        entities: Iterable[SceneEntity],
        *,
        delete: Iterable[str] = (),
        delete_all: bool = False,
    ) -> None:
        """One ``/scene`` update: entities to add or replace, then ids to delete."""
        deletions = [{"timestamp": timestamp(time), "type": 1, "id": ""}] if delete_all else []
        deletions += [{"timestamp": timestamp(time), "type": 0, "id": i} for i in delete]
        self.write(
            "/scene",
            time,
            {"deletions": deletions, "entities": [e.message(time) for e in entities]},
        )

    def write_log(
        self, time: float, message: str, level: Level = "info", name: str = "r2op"
    ) -> None:
        """One ``/log`` message."""
        self.write(
            "/log",
            time,
            {
                "timestamp": timestamp(time),
                "level": LEVELS[level],
                "message": message,
                "name": name,
                "file": "",
                "line": 0,
            },
        )

    def write_subtask(
        self,
        time: float,
        subtask: str,
        index: int,
        event: SubtaskEvent,
        status: SubtaskStatus,
        message: str = "",
        duration: float = 0.0,
    ) -> None:
        """A subtask event (``end`` and ``run_end`` also flush the file)."""
        self.write(
            "/r2op/subtask",
            time,
            {
                "timestamp": timestamp(time),
                "subtask": subtask,
                "index": index,
                "event": event,
                "status": status,
                "message": message,
                "duration": float(duration),
            },
        )
        if event == "end":
            self.flush()

    def write_plan(self, time: float, subtask: str, trajectory: Trajectory) -> None:
        """The planned trajectory of ``subtask``: its :meth:`Trajectory.to_dict` fields
        (the numbers written by :func:`array_json`)."""
        v = "null" if trajectory.v is None else array_json(trajectory.v)
        text = (
            f'{{"timestamp":{json_bytes(timestamp(time)).decode()},"subtask":{json.dumps(subtask)},'
            f'"times":{array_json(trajectory.times)},"q":{array_json(trajectory.q)},'
            f'"v":{v},"joint_names":{json_bytes(list(trajectory.joint_names)).decode()}}}'
        )
        self._write_json("/r2op/plan", time, text.encode())

    def write_constraints(
        self, time: float, subtask: str, errors: Iterable[ConstraintError] | Mapping[str, float]
    ) -> None:
        """Constraint errors at one sample (a mapping gives unit-less errors)."""
        items = (
            [ConstraintError(k, float(v)) for k, v in errors.items()]
            if isinstance(errors, Mapping)
            else list(errors)
        )
        self.write(
            "/r2op/constraints",
            time,
            {
                "timestamp": timestamp(time),
                "subtask": subtask,
                "errors": [
                    {
                        "name": e.name,
                        "value": float(e.value),
                        "tolerance": e.tolerance,
                        "unit": e.unit,
                    }
                    for e in items
                ],
            },
        )

    def write_fault(self, fault: Fault) -> None:
        """A fault on ``/r2op/fault`` and ``/log`` (error), then flush."""
        self.write(
            "/r2op/fault", fault.time, {"timestamp": timestamp(fault.time), **fault.to_dict()}
        )
        self.write_log(fault.time, str(fault), "error")
        self.flush()

    def write_checkpoint(self, index: int, subtask: str, state: MeasuredState) -> None:
        """The measured world after subtask ``index`` completed (what ``--resume`` reads)."""
        self.write(
            "/r2op/checkpoint",
            state.time,
            {
                "timestamp": timestamp(state.time),
                "subtask": subtask,
                "index": index,
                "q": [float(v) for v in state.q],
                "holds": [
                    {
                        "link": h.link,
                        "object": h.object,
                        "grasp": h.grasp,
                        "pose": np.asarray(h.pose).tolist(),
                    }
                    for h in state.holds
                ],
                "grips": [
                    {"link": link, "object": obj, "grasp": grasp}
                    for link, (obj, grasp) in state.grips.items()
                ],
                "attached": [
                    {
                        "object": a.object,
                        "link": a.link,
                        "link_to_object": np.asarray(a.link_to_object).tolist(),
                    }
                    for a in state.attached
                ],
                "object_poses": {k: np.asarray(v).tolist() for k, v in state.object_poses.items()},
            },
        )
        self.flush()
