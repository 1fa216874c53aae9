"""Run logs: MCAP files that Foxglove plays back and ``r2op inspect`` summarises.

Channels carry JSON messages; their schemas (:mod:`r2op.run.schemas`, encoding
``jsonschema``) use Foxglove's type names where Foxglove has one:

- ``/tf`` (``foxglove.FrameTransforms``): the moving links (parent link → link; the root link
  from ``world``) and every object (an attached one from its link);
- ``/tf_static`` (``foxglove.FrameTransforms``): links on fixed joints, written once;
- ``/joint_states`` (``foxglove.JointStates``): joint positions [rad] and velocities [rad/s];
- ``/scene`` (``foxglove.SceneUpdate``): handrails, rack, bags, collision shapes;
- ``/log`` (``foxglove.Log``): events, faults and the reason the run stopped;
- ``/r2op/subtask`` (``r2op.SubtaskEvent``): subtask start and end with status, ``run_end``;
- ``/r2op/plan`` (``r2op.Plan``): the planned trajectory of each subtask;
- ``/r2op/constraints`` (``r2op.ConstraintErrors``): constraint errors per sample;
- ``/r2op/fault`` (``r2op.Fault``): faults.

Attachments hold the operation YAML, the compiled operation and the robot description;
metadata record ``r2op.run`` holds the r2op version, seed, operation, robot and the wall-clock
start time. Every other time is the simulation clock [s] (log time in ns), so two runs with one
seed write the same messages.

Interruption. The file is written through an unbuffered stream, so each chunk reaches the
operating system as soon as it is complete: a killed writer (SIGKILL; a power cut also needs
an fsync) loses only the open chunk (< ``chunk_size`` bytes of messages), and nothing written
before the last :meth:`RunLogWriter.flush`, which runs at every subtask end, fault and run
end. A killed file has no summary or footer, which ``mcap.reader.make_reader`` needs for
indexed reads; :func:`iter_messages` and :func:`read_log` then read the data section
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
import math
import os
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import IO, TYPE_CHECKING, Any, Literal, cast

import numpy as np
import numpy.typing as npt
from mcap.reader import make_reader
from mcap.records import Attachment as McapAttachment
from mcap.records import Channel, Chunk, Footer, Message, Metadata, Schema
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.writer import CompressionType, Writer
from scipy.spatial.transform import Rotation

import r2op
from r2op.run import schemas

if TYPE_CHECKING:
    from rich.console import RenderableType

    from r2op.robot.model import Robot
    from r2op.run.backend import ExecutionResult, Fault, MeasuredState
    from r2op.run.trajectory import Trajectory

FloatArray = npt.NDArray[np.float64]
Level = Literal["debug", "info", "warning", "error", "fatal"]
LEVELS: dict[str, int] = {"debug": 1, "info": 2, "warning": 3, "error": 4, "fatal": 5}
DEFAULT_CHUNK_SIZE = 128 * 1024
WORLD = "world"

TOPICS: dict[str, str] = {
    "/tf": "foxglove.FrameTransforms",
    "/tf_static": "foxglove.FrameTransforms",
    "/joint_states": "foxglove.JointStates",
    "/scene": "foxglove.SceneUpdate",
    "/log": "foxglove.Log",
    "/r2op/subtask": "r2op.SubtaskEvent",
    "/r2op/plan": "r2op.Plan",
    "/r2op/constraints": "r2op.ConstraintErrors",
    "/r2op/fault": "r2op.Fault",
    "/r2op/checkpoint": "r2op.Checkpoint",
}
"""Every channel of a run log and its schema name."""


def to_ns(time: float) -> int:
    """Simulation time [s] as integer nanoseconds (negative times clamp to 0)."""
    return max(0, round(time * 1e9))


def timestamp(time: float) -> dict[str, int]:
    """Foxglove ``{sec, nsec}`` of time [s]."""
    sec, nsec = divmod(to_ns(time), 1_000_000_000)
    return {"sec": sec, "nsec": nsec}


def _quaternions(rotations: FloatArray) -> FloatArray:
    """Unit quaternions ``(x, y, z, w)``, w ≥ 0, of rotation matrices (..., 3, 3) → (..., 4)."""
    m = np.asarray(rotations, dtype=np.float64)
    flat = Rotation.from_matrix(m.reshape(-1, 3, 3)).as_quat(canonical=True)
    return np.asarray(flat.reshape(*m.shape[:-2], 4), dtype=np.float64)


def _quaternion(rotation: FloatArray) -> dict[str, float]:
    """Unit quaternion of a rotation matrix, w ≥ 0, rounded to :data:`DIGITS`."""
    x, y, z, w = _quaternions(rotation).tolist()
    return {
        "x": round(x, DIGITS),
        "y": round(y, DIGITS),
        "z": round(z, DIGITS),
        "w": round(w, DIGITS),
    }


DIGITS = 9
"""Decimals kept in poses (1 nm, 1e-9 of a quaternion): smaller, better-compressing logs."""


def _vector(v: Sequence[float] | FloatArray) -> dict[str, float]:
    return {
        "x": round(float(v[0]), DIGITS),
        "y": round(float(v[1]), DIGITS),
        "z": round(float(v[2]), DIGITS),
    }


def _pose(pose: FloatArray) -> dict[str, dict[str, float]]:
    return {"position": _vector(pose[:3, 3]), "orientation": _quaternion(pose[:3, :3])}


# --------------------------------------------------------------------------- message data


@dataclass(frozen=True)
class Transform:
    """The pose of frame ``child`` in frame ``parent`` (4 × 4), for ``/tf``."""

    parent: str
    child: str
    pose: FloatArray = field(compare=False)

    def message(self, time: float) -> dict[str, Any]:
        """The ``foxglove.FrameTransform`` at time [s]."""
        return {
            "timestamp": timestamp(time),
            "parent_frame_id": self.parent,
            "child_frame_id": self.child,
            "translation": _vector(self.pose[:3, 3]),
            "rotation": _quaternion(self.pose[:3, :3]),
        }


ShapeKind = Literal["box", "sphere", "cylinder", "capsule", "mesh"]
_GREY = (0.7, 0.7, 0.7, 1.0)


@dataclass(frozen=True)
class Shape:
    """A primitive to draw, in its entity's frame.

    Attributes:
        kind: ``box`` (size = x, y, z [m]), ``sphere`` (size = radius), ``cylinder`` or
            ``capsule`` (size = radius, length [m]; axis z, centred at the pose), ``mesh``
            (no size; ``vertices`` and ``triangles``). Capsules are drawn as a cylinder and
            two spheres, meshes as a triangle list.
        size: dimensions [m], as above.
        pose: pose in the entity frame (4 × 4; identity by default).
        color: r, g, b, a in [0, 1].
        vertices: a mesh's vertices in the shape frame [m] (n × 3).
        triangles: a mesh's triangles as vertex indices (m × 3).
    """

    kind: ShapeKind
    size: tuple[float, ...]
    pose: FloatArray = field(default_factory=lambda: np.eye(4), compare=False)
    color: tuple[float, float, float, float] = _GREY
    vertices: FloatArray | None = field(default=None, compare=False)
    triangles: npt.NDArray[np.int64] | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        if self.kind == "mesh":
            if self.vertices is None or self.triangles is None or self.size:
                raise ValueError("a mesh needs vertices and triangles, and no size")
            return
        expected = {"box": 3, "sphere": 1, "cylinder": 2, "capsule": 2}[self.kind]
        if len(self.size) != expected or min(self.size) < 0.0:
            raise ValueError(f"{self.kind} needs {expected} non-negative size(s), got {self.size}")

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Shape:
        """A shape from a generic dict.

        Keys: ``type`` (a :data:`ShapeKind`); ``size`` [x, y, z] for a box, ``radius`` (and
        ``length`` for cylinders and capsules), or ``vertices`` and ``triangles`` for a mesh;
        ``pose`` (4 × 4) or ``position`` [x, y, z] and ``orientation`` [x, y, z, w];
        ``color`` [r, g, b, a].
        """
        kind = cast(ShapeKind, data["type"])
        vertices = triangles = None
        if kind == "mesh":
            size: tuple[float, ...] = ()
            vertices = np.array(data["vertices"], dtype=np.float64)
            triangles = np.array(data["triangles"], dtype=np.int64)
        elif kind == "box":
            size = tuple(float(s) for s in data["size"])
        elif kind == "sphere":
            size = (float(data["radius"]),)
        else:
            size = (float(data["radius"]), float(data["length"]))
        if "pose" in data:
            pose = np.array(data["pose"], dtype=np.float64)
        else:
            pose = np.eye(4)
            pose[:3, 3] = data.get("position", (0.0, 0.0, 0.0))
            x, y, z, w = data.get("orientation", (0.0, 0.0, 0.0, 1.0))
            pose[:3, :3] = _rotation_of(float(x), float(y), float(z), float(w))
        color = tuple(float(c) for c in data.get("color", _GREY))
        rgba = cast(tuple[float, float, float, float], color)
        return cls(kind, size, pose, rgba, vertices, triangles)


def _rotation_of(x: float, y: float, z: float, w: float) -> FloatArray:
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


@dataclass(frozen=True)
class SceneEntity:
    """Shapes drawn in one frame (a link, an object, or ``world``).

    Attributes:
        id: unique id on ``/scene`` (an update with the same id replaces the entity).
        frame_id: frame the shapes are expressed in.
        shapes: :class:`Shape` objects or generic shape dicts (see :meth:`Shape.from_dict`).
        metadata: key-value strings shown by Foxglove.
        frame_locked: whether the entity follows its frame as ``/tf`` moves it.
    """

    id: str
    frame_id: str
    shapes: Sequence[Shape | Mapping[str, Any]]
    metadata: Mapping[str, str] = field(default_factory=dict)
    frame_locked: bool = True

    def message(self, time: float) -> dict[str, Any]:
        """The ``foxglove.SceneEntity`` at time [s]."""
        cubes: list[dict[str, Any]] = []
        spheres: list[dict[str, Any]] = []
        cylinders: list[dict[str, Any]] = []
        triangles: list[dict[str, Any]] = []
        for item in self.shapes:
            shape = item if isinstance(item, Shape) else Shape.from_dict(item)
            color = dict(zip("rgba", (float(c) for c in shape.color), strict=True))
            if shape.kind == "mesh":
                assert shape.vertices is not None and shape.triangles is not None
                triangles.append(
                    {
                        "pose": _pose(shape.pose),
                        "points": [_vector(v) for v in shape.vertices.tolist()],
                        "color": color,
                        "colors": [],
                        "indices": [int(i) for i in shape.triangles.reshape(-1)],
                    }
                )
            elif shape.kind == "box":
                cubes.append(
                    {"pose": _pose(shape.pose), "size": _vector(shape.size), "color": color}
                )
            elif shape.kind == "sphere":
                d = 2.0 * shape.size[0]
                spheres.append(
                    {"pose": _pose(shape.pose), "size": _vector((d, d, d)), "color": color}
                )
            else:
                radius, length = shape.size
                cylinders.append(
                    {
                        "pose": _pose(shape.pose),
                        "size": _vector((2 * radius, 2 * radius, length)),
                        "bottom_scale": 1.0,
                        "top_scale": 1.0,
                        "color": color,
                    }
                )
                if shape.kind == "capsule":
                    for end in (-0.5 * length, 0.5 * length):
                        offset = np.eye(4)
                        offset[2, 3] = end
                        d = 2.0 * radius
                        spheres.append(
                            {
                                "pose": _pose(shape.pose @ offset),
                                "size": _vector((d, d, d)),
                                "color": color,
                            }
                        )
        return {
            "timestamp": timestamp(time),
            "frame_id": self.frame_id,
            "id": self.id,
            "lifetime": {"sec": 0, "nsec": 0},
            "frame_locked": self.frame_locked,
            "metadata": [{"key": k, "value": str(v)} for k, v in self.metadata.items()],
            "arrows": [],
            "cubes": cubes,
            "spheres": spheres,
            "cylinders": cylinders,
            "lines": [],
            "triangles": triangles,
            "texts": [],
            "models": [],
        }


@dataclass(frozen=True)
class ConstraintError:
    """One constraint's error at a sample (for ``/r2op/constraints``).

    Attributes:
        name: the constraint.
        value: its error, in ``unit``.
        tolerance: the largest allowed error, if known.
        unit: ``m``, ``rad``, … .
    """

    name: str
    value: float
    tolerance: float | None = None
    unit: str = ""


class FrameTree:
    """The link tree of a robot for Foxglove: each link relative to its parent link.

    The root link's parent is ``world``. Links rigidly fixed to their parent (URDF fixed
    joints) are :meth:`static_transforms`, written once on ``/tf_static``; the others are
    :meth:`transforms`, written on ``/tf`` at every logged sample.
    """

    def __init__(self, robot: Robot) -> None:
        import pinocchio as pin

        from r2op.robot.kinematics import Kinematics

        self._kin = Kinematics(robot)
        frames = robot.model.frames
        self.links: tuple[str, ...] = robot.frame_names
        static: list[tuple[int, int]] = []
        moving: list[tuple[int, int | None]] = []
        for name in self.links:
            frame_id = robot.frame_id(name)
            parent = frames[frame_id].parentFrame
            while parent != 0 and frames[parent].type != pin.FrameType.BODY:
                parent = frames[parent].parentFrame
            if parent == 0:
                moving.append((frame_id, None))
            elif frames[parent].parentJoint == frames[frame_id].parentJoint:
                static.append((frame_id, int(parent)))
            else:
                moving.append((frame_id, int(parent)))
        self._static, self._moving = static, moving
        self._neutral = pin.neutral(robot.model)
        self.moving: tuple[tuple[str, str], ...] = tuple(
            (WORLD if parent is None else frames[parent].name, frames[child].name)
            for child, parent in moving
        )
        """``(parent, child)`` of every link in :meth:`transforms`, in their order."""
        needed = sorted({f for pair in moving for f in pair if f is not None})
        self._needed = needed
        slot = {f: k for k, f in enumerate(needed)}
        self._children = np.array([slot[child] for child, _ in moving], dtype=np.intp)
        self._parents = np.array(
            [-1 if parent is None else slot[parent] for _, parent in moving], dtype=np.intp
        )

    def static_transforms(self) -> list[Transform]:
        """Links fixed to their parent link (independent of the configuration)."""
        self._kin.update(self._neutral)
        data, frames = self._kin.data, self._kin.model.frames
        return [
            Transform(
                frames[parent].name,
                frames[child].name,
                np.asarray(data.oMf[parent].actInv(data.oMf[child]).homogeneous),
            )
            for child, parent in self._static
        ]

    def transforms(
        self,
        q: FloatArray,
        objects: Mapping[str, tuple[str, FloatArray]] | None = None,
    ) -> list[Transform]:
        """Moving links at configuration ``q`` and every ``object → (parent frame, pose)``."""
        poses = self.link_poses(np.asarray(q)[None])[0]
        out = [Transform(p, c, pose) for (p, c), pose in zip(self.moving, poses, strict=True)]
        for name, (parent_frame, pose) in (objects or {}).items():
            out.append(Transform(parent_frame, name, np.asarray(pose)))
        return out

    def link_poses(self, qs: FloatArray) -> FloatArray:
        """Pose of each moving link in its parent (:attr:`moving`) at each configuration:
        shape (n, nq) → (n, links, 4, 4)."""
        kin, needed = self._kin, self._needed
        placements = np.empty((len(qs), len(needed), 4, 4))
        for i, q in enumerate(qs):
            kin.update(q)
            world = kin.data.oMf
            for k, frame_id in enumerate(needed):
                placements[i, k] = world[frame_id].homogeneous
        child = placements[:, self._children]
        rooted = self._parents < 0
        parent = placements[:, np.where(rooted, 0, self._parents)]
        rotation_t = np.swapaxes(parent[..., :3, :3], -1, -2)
        out = np.empty_like(child)
        out[..., :3, :3] = rotation_t @ child[..., :3, :3]
        out[..., :3, 3] = (rotation_t @ (child[..., :3, 3] - parent[..., :3, 3])[..., None])[..., 0]
        out[..., 3, :] = (0.0, 0.0, 0.0, 1.0)
        out[:, rooted] = child[:, rooted]
        return out


def state_objects(state: MeasuredState) -> dict[str, tuple[str, FloatArray]]:
    """Objects of a measured state for :meth:`FrameTree.transforms`: an attached object
    relative to its link, the others in the world."""
    attached = {a.object: (a.link, a.link_to_object) for a in state.attached}
    return {name: attached.get(name, (WORLD, pose)) for name, pose in state.object_poses.items()}


# --------------------------------------------------------------------------------- writing


class _DirectFile:
    """An unbuffered binary file: every ``write`` reaches the operating system at once.

    ``mcap.writer.Writer`` wraps raw streams in a ``BufferedWriter``; this object is not a
    ``RawIOBase``, so it is used as is.
    """

    def __init__(self, path: Path) -> None:
        self._fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        self._position = 0

    def write(self, data: bytes) -> int:
        view = memoryview(data)
        while view:
            written = os.write(self._fd, view)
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


def _json(message: Mapping[str, Any] | Sequence[Any]) -> bytes:
    return json.dumps(message, separators=(",", ":"), allow_nan=False).encode()


_STAMP = "\x00"
"""Stands for a message's timestamp in the templates (JSON text never holds a raw NUL)."""


def _name(text: str) -> str:
    """A JSON string for a printf-style template (``%`` doubled)."""
    return json.dumps(text).replace("%", "%%")


def _transforms_template(
    links: Sequence[tuple[str, str]], objects: Mapping[str, tuple[str, FloatArray]]
) -> str:
    """The ``/tf`` message text with :data:`_STAMP` for its timestamp and a placeholder for
    each link's translation and rotation (x, y, z, then x, y, z, w); objects written in full.

    Link values are printed with :data:`DIGITS` decimals (``%.9f``): the correctly rounded
    decimal that ``round(value, DIGITS)`` stands for, so the JSON numbers are those of
    :meth:`Transform.message`, at a third of the cost (trailing zeros are kept).
    """
    number = f"%.{DIGITS}f"
    parts = [
        f'{{"timestamp":{_STAMP},"parent_frame_id":{_name(parent)},'
        f'"child_frame_id":{_name(child)},"translation":{{"x":{number},"y":{number},'
        f'"z":{number}}},"rotation":{{"x":{number},"y":{number},"z":{number},"w":{number}}}}}'
        for parent, child in links
    ]
    for name, (parent, pose) in objects.items():
        message = Transform(parent, name, np.asarray(pose)).message(0.0)
        message["timestamp"] = _STAMP
        parts.append(_json(message).decode().replace(json.dumps(_STAMP), _STAMP).replace("%", "%%"))
    return '{"transforms":[' + ",".join(parts) + "]}"


def _number_texts(values: FloatArray) -> list[list[str]]:
    """JSON numbers of a 2-D array of finite floats, as ``json.dumps`` writes them (``repr``),
    row by row. Each run of equal values down a column is formatted once: trajectories and
    joint states repeat most values (joints that do not move, zero velocities), and ``repr``
    is the cost."""
    rows, columns = values.shape
    if values.size == 0:
        return [[] for _ in range(rows)]
    flat = np.ascontiguousarray(values.T, dtype=np.float64).reshape(-1)
    bits = flat.view(np.int64)  # bitwise: 0.0 and -0.0 are written differently
    head = np.empty(flat.shape, dtype=bool)
    head[0] = True
    np.not_equal(bits[1:], bits[:-1], out=head[1:])
    head[::rows] = True  # each column starts a run
    texts = np.array(list(map(repr, flat[head].tolist())), dtype=object)
    cells: list[list[str]] = texts[np.cumsum(head) - 1].reshape(columns, rows).T.tolist()
    return cells


def _array_json(values: FloatArray) -> str:
    """A 1-D or 2-D array of finite floats as JSON text, byte for byte as ``json.dumps`` of
    ``values.tolist()`` with compact separators."""
    if values.ndim == 1:
        return "[" + ",".join(row[0] for row in _number_texts(values[:, None])) + "]"
    return "[" + ",".join("[" + ",".join(row) + "]" for row in _number_texts(values)) + "]"


def _joint_states_template(names: Sequence[str], velocities: bool) -> str:
    """The ``/joint_states`` message text with ``%d`` for sec and nsec, then ``%s`` for each
    joint's position (and velocity), JSON numbers from :func:`_number_texts`."""
    field = ',"velocity":%s' if velocities else ""
    joints = ",".join(f'{{"name":{_name(n)},"position":%s{field}}}' for n in names)
    return '{"timestamp":{"sec":%d,"nsec":%d},"joints":[' + joints + "]}"


class RunLogWriter:
    """Writes a run log (use as a context manager; see the module docstring).

    Args:
        path: the ``.mcap`` file to (over)write.
        operation: name of the operation run.
        seed: the run's seed.
        robot: the robot's name.
        start_time: wall-clock start (UTC now by default); only stored as metadata.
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
        for topic, schema_name in TOPICS.items():
            schema_id = self._writer.register_schema(
                schema_name, "jsonschema", schemas.schema_text(schema_name)
            )
            self._channels[topic] = self._writer.register_channel(topic, "json", schema_id)
        start = start_time or dt.datetime.now(dt.UTC)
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
        self._write_json(topic, time, _json(message))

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
        values = np.concatenate([poses[..., :3, 3], _quaternions(poses[..., :3, :3])], axis=-1)
        joints = np.asarray(qs)[:, 7:]
        if velocities is not None:
            joints = np.stack([joints, np.asarray(velocities)], axis=-1)
        if not (np.isfinite(values).all() and np.isfinite(joints).all()):
            raise ValueError("Out of range float values are not JSON compliant")
        tf = _transforms_template(tree.moving, objects or {})
        states = _joint_states_template(joint_names, velocities is not None)
        rows = values.reshape(len(stamps), -1).tolist()
        joint_rows = _number_texts(joints.reshape(len(stamps), -1))
        for time, row, joint_row in zip(stamps, rows, joint_rows, strict=True):
            sec, nsec = divmod(to_ns(time), 1_000_000_000)
            stamp = f'{{"sec":{sec},"nsec":{nsec}}}'
            text = tf.replace(_STAMP, stamp) % tuple(row)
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
        event: Literal["start", "end", "run_end"],
        status: Literal["running", "ok", "fault", "skipped", "interrupted", "error"],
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
        (the numbers written by :func:`_array_json`)."""
        v = "null" if trajectory.v is None else _array_json(trajectory.v)
        text = (
            f'{{"timestamp":{_json(timestamp(time)).decode()},"subtask":{json.dumps(subtask)},'
            f'"times":{_array_json(trajectory.times)},"q":{_array_json(trajectory.q)},'
            f'"v":{v},"joint_names":{_json(list(trajectory.joint_names)).decode()}}}'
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
    """The worst error of one constraint over the run."""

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
    attachments: list[LogAttachment] = field(default_factory=list)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    schemas: dict[str, str] = field(default_factory=dict)
    footer: bool = False
    problem: str | None = None


def _scan(path: Path) -> _Records:
    """Read every complete record linearly, stopping at the first incomplete one."""
    out = _Records()
    schema_names: dict[int, str] = {}
    channels: dict[int, Channel] = {}

    def message(record: Message) -> None:
        channel = channels[record.channel_id]
        name = schema_names.get(channel.schema_id, "")
        out.messages.append(
            LogMessage(channel.topic, name, record.log_time / 1e9, json.loads(record.data))
        )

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

    A closed file is read with ``mcap.reader.make_reader`` (indexed); a file without a
    footer is read linearly up to its last complete chunk.
    """
    path = Path(path)
    wanted = None if topics is None else set(topics)
    with path.open("rb") as stream:
        reader = make_reader(stream)
        try:
            summary = reader.get_summary()
        except Exception:  # no footer: a killed writer's file
            summary = None
        if summary is not None and summary.chunk_indexes:
            for schema, channel, record in reader.iter_messages(topics=wanted):
                yield LogMessage(
                    channel.topic,
                    "" if schema is None else schema.name,
                    record.log_time / 1e9,
                    json.loads(record.data),
                )
            return
    messages = [m for m in _scan(path).messages if wanted is None or m.topic in wanted]
    yield from sorted(messages, key=lambda m: m.time)


def read_log(path: str | Path) -> RunLog:
    """Summarise a run log: what ran, per-subtask outcome and timing, faults, worst
    constraint errors, attachments and metadata. Reads killed writers' files too."""
    path = Path(path)
    records = _scan(path)
    messages = sorted(records.messages, key=lambda m: m.time)
    topics: dict[str, int] = {}
    outcomes: dict[tuple[int, str], SubtaskOutcome] = {}
    faults: list[dict[str, Any]] = []
    worst: dict[str, Violation] = {}
    stop: dict[str, Any] | None = None
    for m in messages:
        topics[m.topic] = topics.get(m.topic, 0) + 1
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
        topics=topics,
        schemas=records.schemas,
        subtasks=tuple(sorted(outcomes.values(), key=lambda o: (o.start, o.index))),
        faults=tuple(faults),
        worst=tuple(sorted(worst.values(), key=lambda v: -abs(v.value))),
        stop=stop,
        start_time=messages[0].time if messages else 0.0,
        end_time=messages[-1].time if messages else 0.0,
    )


_STATUS_STYLE = {"ok": "green", "fault": "red", "error": "red", "interrupted": "yellow"}


def render_summary(log: RunLog, *, worst: int = 10) -> RenderableType:
    """A rich renderable of :func:`read_log`'s summary (for ``r2op inspect``)."""
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    run = log.run
    head = Text()
    head.append(f"{log.path.name}", style="bold")
    head.append(
        f"  operation {run.get('operation') or '?'} · robot {run.get('robot') or '?'} · "
        f"seed {run.get('seed') or '?'} · r2op {run.get('r2op_version') or '?'} · "
        f"started {run.get('start_time') or '?'}\n"
    )
    head.append(
        f"{log.message_count} messages, {log.end_time - log.start_time:.3f} s of simulation"
    )
    if not log.complete:
        head.append(f"\nincomplete file (no footer): {log.problem or 'truncated'}", style="yellow")
    if log.stop is not None:
        status = str(log.stop["status"])
        head.append(f"\nstopped: {log.stop['message']} ", style=_STATUS_STYLE.get(status, ""))
        head.append(f"[{status}]", style=_STATUS_STYLE.get(status, ""))
    parts: list[RenderableType] = [head]

    subtasks = Table(title="subtasks", title_justify="left")
    for column in ("#", "subtask", "status", "start [s]", "duration [s]", "message"):
        subtasks.add_column(column)
    for o in log.subtasks:
        duration = "—" if o.duration is None else f"{o.duration:.3f}"
        subtasks.add_row(
            str(o.index),
            o.name,
            Text(o.status, style=_STATUS_STYLE.get(o.status, "")),
            f"{o.start:.3f}",
            duration,
            o.message,
        )
    parts.append(subtasks)

    if log.faults:
        table = Table(title="faults", title_justify="left")
        for column in ("time [s]", "subtask", "kind", "message"):
            table.add_column(column)
        for f in log.faults:
            table.add_row(
                f"{f['time']:.3f}", f["subtask"], Text(f["kind"], style="red"), f["message"]
            )
        parts.append(table)
    if log.worst:
        table = Table(title="worst constraint errors", title_justify="left")
        for column in ("constraint", "error", "tolerance", "subtask", "time [s]"):
            table.add_column(column)
        for v in log.worst[:worst]:
            over = v.tolerance is not None and abs(v.value) > v.tolerance
            tolerance = "—" if v.tolerance is None else f"{v.tolerance:.4g} {v.unit}"
            table.add_row(
                v.constraint,
                Text(f"{v.value:.4g} {v.unit}", style="red" if over else ""),
                tolerance,
                v.subtask,
                f"{v.time:.3f}",
            )
        parts.append(table)
    if log.attachments:
        table = Table(title="attachments", title_justify="left")
        for column in ("name", "media type", "bytes"):
            table.add_column(column)
        for a in log.attachments:
            table.add_row(a.name, a.media_type, str(len(a.data)))
        parts.append(table)
    return Group(*parts)


__all__ = [
    "DEFAULT_CHUNK_SIZE",
    "TOPICS",
    "ConstraintError",
    "FrameTree",
    "LogAttachment",
    "LogMessage",
    "RunLog",
    "RunLogWriter",
    "SceneEntity",
    "Shape",
    "SubtaskOutcome",
    "Transform",
    "Violation",
    "iter_messages",
    "read_log",
    "render_summary",
    "state_objects",
    "timestamp",
    "to_ns",
]
