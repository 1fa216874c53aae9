"""The messages of a run log's channels, built from r2op's data.

Foxglove's types (``foxglove.FrameTransforms``, ``SceneUpdate``, ``JointStates``): frame
transforms of links and objects (:class:`Transform`, :class:`FrameTree`), drawn shapes
(:class:`Shape`, :class:`SceneEntity`); r2op's: constraint errors (:class:`ConstraintError`).
For whole executions, :func:`transforms_template`, :func:`joint_states_template` and
:func:`number_texts` give message text that :class:`~r2op.run.log.RunLogWriter` fills in
per sample. Poses are 4 × 4 transforms [m]; times the simulation clock [s].
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal, cast

import numpy as np
import numpy.typing as npt
from scipy.spatial.transform import Rotation

from r2op.robot.graph import WORLD

if TYPE_CHECKING:
    from r2op.robot.model import Robot
    from r2op.run.backend import MeasuredState

FloatArray = npt.NDArray[np.float64]

SubtaskEvent = Literal["start", "end", "run_end"]
"""The events of ``/r2op/subtask``: a subtask's start and end, and the end of the run."""
SubtaskStatus = Literal[
    "running", "ok", "violated", "planning_failed", "fault", "skipped", "interrupted", "error"
]
"""The statuses of ``/r2op/subtask``: ``running`` at a start, the outcome at an end."""


def to_ns(time: float) -> int:
    """Simulation time [s] as integer nanoseconds (negative times clamp to 0)."""
    return max(0, round(time * 1e9))


def timestamp(time: float) -> dict[str, int]:
    """Foxglove ``{sec, nsec}`` of time [s]."""
    sec, nsec = divmod(to_ns(time), 1_000_000_000)
    return {"sec": sec, "nsec": nsec}


def quaternions(rotations: FloatArray) -> FloatArray:
    """Unit quaternions ``(x, y, z, w)``, w ≥ 0, of rotation matrices (..., 3, 3) → (..., 4)."""
    m = np.asarray(rotations, dtype=np.float64)
    flat = Rotation.from_matrix(m.reshape(-1, 3, 3)).as_quat(canonical=True)
    return np.asarray(flat.reshape(*m.shape[:-2], 4), dtype=np.float64)


def _quaternion(rotation: FloatArray) -> dict[str, float]:
    """Unit quaternion of a rotation matrix, w ≥ 0, rounded to :data:`DIGITS`."""
    x, y, z, w = quaternions(rotation).tolist()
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
            pose[:3, :3] = Rotation.from_quat([float(x), float(y), float(z), float(w)]).as_matrix()
        color = tuple(float(c) for c in data.get("color", _GREY))
        rgba = cast(tuple[float, float, float, float], color)
        return cls(kind, size, pose, rgba, vertices, triangles)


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
        placed = self._kin.placements(qs, self._needed)
        rotations = np.stack([placed[f][0] for f in self._needed], axis=1)  # (n, k, 3, 3)
        positions = np.stack([placed[f][1] for f in self._needed], axis=1)  # (n, k, 3)
        rooted = self._parents < 0
        parents = np.where(rooted, 0, self._parents)
        rotation_t = np.swapaxes(rotations[:, parents], -1, -2)
        rotation_t[:, rooted] = np.eye(3)  # links on the world: their world pose
        origin = np.where(rooted[None, :, None], 0.0, positions[:, parents])
        out = np.zeros((len(qs), len(self._children), 4, 4))
        out[..., :3, :3] = rotation_t @ rotations[:, self._children]
        out[..., :3, 3] = (rotation_t @ (positions[:, self._children] - origin)[..., None])[..., 0]
        out[..., 3, 3] = 1.0
        return out


def state_objects(state: MeasuredState) -> dict[str, tuple[str, FloatArray]]:
    """Objects of a measured state for :meth:`FrameTree.transforms`: an attached object
    relative to its link, the others in the world."""
    attached = {a.object: (a.link, a.link_to_object) for a in state.attached}
    return {name: attached.get(name, (WORLD, pose)) for name, pose in state.object_poses.items()}


# --------------------------------------------------------------------------------- writing


def json_bytes(message: Mapping[str, Any] | Sequence[Any]) -> bytes:
    return json.dumps(message, separators=(",", ":"), allow_nan=False).encode()


STAMP = "\x00"
"""Stands for a message's timestamp in the templates (JSON text never holds a raw NUL)."""


def _name(text: str) -> str:
    """A JSON string for a printf-style template (``%`` doubled)."""
    return json.dumps(text).replace("%", "%%")


def transforms_template(
    links: Sequence[tuple[str, str]], objects: Mapping[str, tuple[str, FloatArray]]
) -> str:
    """The ``/tf`` message text with :data:`STAMP` for its timestamp and a placeholder for
    each link's translation and rotation (x, y, z, then x, y, z, w); objects written in full.

    Link values are printed with :data:`DIGITS` decimals (``%.9f``): the correctly rounded
    decimal that ``round(value, DIGITS)`` stands for, so the JSON numbers are those of
    :meth:`Transform.message`, at a third of the cost (trailing zeros are kept).
    """
    number = f"%.{DIGITS}f"
    parts = [
        f'{{"timestamp":{STAMP},"parent_frame_id":{_name(parent)},'
        f'"child_frame_id":{_name(child)},"translation":{{"x":{number},"y":{number},'
        f'"z":{number}}},"rotation":{{"x":{number},"y":{number},"z":{number},"w":{number}}}}}'
        for parent, child in links
    ]
    for name, (parent, pose) in objects.items():
        message = Transform(parent, name, np.asarray(pose)).message(0.0)
        message["timestamp"] = STAMP
        text = json_bytes(message).decode().replace(json.dumps(STAMP), STAMP)
        parts.append(text.replace("%", "%%"))
    return '{"transforms":[' + ",".join(parts) + "]}"


def number_texts(values: FloatArray) -> list[list[str]]:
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


def array_json(values: FloatArray) -> str:
    """A 1-D or 2-D array of finite floats as JSON text, byte for byte as ``json.dumps`` of
    ``values.tolist()`` with compact separators."""
    if values.ndim == 1:
        return "[" + ",".join(row[0] for row in number_texts(values[:, None])) + "]"
    return "[" + ",".join("[" + ",".join(row) + "]" for row in number_texts(values)) + "]"


def joint_states_template(names: Sequence[str], velocities: bool) -> str:
    """The ``/joint_states`` message text with ``%d`` for sec and nsec, then ``%s`` for each
    joint's position (and velocity), JSON numbers from :func:`number_texts`."""
    field = ',"velocity":%s' if velocities else ""
    joints = ",".join(f'{{"name":{_name(n)},"position":%s{field}}}' for n in names)
    return '{"timestamp":{"sec":%d,"nsec":%d},"joints":[' + joints + "]}"
