"""What ``r2op view`` draws, as plain data: no viser, no browser (:class:`ViewScene`).

An operation, a plan file and a run log all become one :class:`ViewScene`: the bodies to draw
(robot links and scene objects, each a list of primitives in its frame), a :class:`Timeline`
of the world pose of every frame at every sample, the subtasks on that timeline, the
constraint volumes of each subtask (:class:`Volume`, placed in their base frame), and what
the input says besides (diagnostics, faults, the ARGOS tilt). Poses are 4 × 4 homogeneous
transforms [m]; times are seconds on the plan's or the run's clock.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt

from r2op.robot.graph import WORLD

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
Colour = tuple[float, float, float, float]
GeometryKind = Literal["box", "sphere", "cylinder", "mesh"]
InputKind = Literal["operation", "plan", "log"]


@dataclass(frozen=True)
class Geometry:
    """One primitive of a body, in the body's frame.

    Attributes:
        kind: ``box`` (size: x, y, z edge lengths), ``sphere`` (size: radius), ``cylinder``
            (size: radius, length along its z axis, centred on its pose) or ``mesh``.
        size: dimensions [m], as above (empty for a mesh).
        pose: its pose in the body frame (4 × 4).
        colour: r, g, b, a in [0, 1].
        vertices: a mesh's vertices [m] in the primitive's frame (n × 3).
        triangles: a mesh's triangles as vertex indices (m × 3).
    """

    kind: GeometryKind
    size: tuple[float, ...]
    pose: FloatArray = field(compare=False)
    colour: Colour
    vertices: FloatArray | None = field(default=None, compare=False)
    triangles: IntArray | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Body:
    """Shapes drawn in one frame: a robot link's collision model, or a scene object.

    Attributes:
        name: what clicking it names (the link or the object).
        frame: the frame the geometry is expressed in (a :class:`Timeline` frame).
        kind: ``robot`` or ``object``.
        geometry: its primitives.
    """

    name: str
    frame: str
    kind: Literal["robot", "object"]
    geometry: tuple[Geometry, ...]


@dataclass(frozen=True)
class Timeline:
    """World poses of every frame at every sample.

    Attributes:
        times: sample times [s], non-decreasing (n,).
        frames: frame names: robot links, scene objects and their ``object/frame`` frames.
        poses: ``T_world_frame`` of each frame at each sample (n, frames, 4, 4).
    """

    times: FloatArray
    frames: tuple[str, ...]
    poses: FloatArray = field(repr=False)
    _slots: dict[str, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        n, count = len(self.times), len(self.frames)
        if n == 0 or self.poses.shape != (n, count, 4, 4):
            raise ValueError(f"poses of shape {self.poses.shape} for {n} samples of {count} frames")
        object.__setattr__(self, "_slots", {name: k for k, name in enumerate(self.frames)})

    def slot(self, frame: str) -> int | None:
        """The index of ``frame`` in :attr:`frames`, or ``None`` when it has none."""
        return self._slots.get(frame)

    def sample(self, time: float) -> int:
        """The last sample at or before ``time`` [s] (the first one before the start)."""
        index = int(np.searchsorted(self.times, time, side="right")) - 1
        return min(max(index, 0), len(self.times) - 1)

    def pose(self, frame: str, sample: int) -> FloatArray | None:
        """``T_world_frame`` of ``frame`` at ``sample`` (identity for ``world``)."""
        if frame == WORLD:
            return np.eye(4)
        slot = self.slot(frame)
        return None if slot is None else np.asarray(self.poses[sample, slot])

    @property
    def start(self) -> float:
        """The first sample's time [s]."""
        return float(self.times[0])

    @property
    def end(self) -> float:
        """The last sample's time [s]."""
        return float(self.times[-1])


@dataclass(frozen=True)
class SubtaskSpan:
    """A subtask on the timeline.

    Attributes:
        index: its position in the operation, from 0.
        name: its name.
        kind: ``motion`` or ``action``.
        status: ``ok``, ``failed``, ``skipped``, ``fault``, ``violated``, … .
        start: when it starts [s].
        end: when it ends [s] (an action that moves nothing: its start).
        root: the frame rooting its motion (``None`` for an action).
        message: why it failed, when it did.
    """

    index: int
    name: str
    kind: str
    status: str
    start: float
    end: float
    root: str | None
    message: str = ""


VolumeShape = Literal["box", "sphere", "cylinder", "mesh", "cone", "fixed"]


@dataclass(frozen=True)
class Volume:
    """One constraint volume of a subtask, placed in its base frame.

    Attributes:
        subtask: the subtask's index.
        origin: ``fixed``, ``path`` or ``goal``.
        label: what it constrains (``goal r2/right_palm in r2/waist_center``).
        frame: the constrained frame.
        base: the frame it is relative to (a :class:`Timeline` frame, or ``world``).
        shape: ``box``, ``sphere``, ``cylinder``, ``mesh`` (position volumes), ``cone`` (an
            orientation tolerance: the constrained frame's axis stays inside it) or
            ``fixed`` (a fixed link's marker).
        size: box edge lengths; sphere radius; cylinder radius and length; a cone's
            half-angle [rad] and length [m]; a fixed marker's radius [m].
        pose: its pose in the base frame (4 × 4); a cone's z axis is the held axis, its
            apex at the target.
        vertices: a mesh volume's vertices in the base frame [m] (n × 3).
        triangles: a mesh volume's triangles (m × 3).
    """

    subtask: int
    origin: str
    label: str
    frame: str
    base: str
    shape: VolumeShape
    size: tuple[float, ...]
    pose: FloatArray = field(compare=False)
    vertices: FloatArray | None = field(default=None, compare=False)
    triangles: IntArray | None = field(default=None, compare=False)


@dataclass(frozen=True)
class Note:
    """A diagnostic to show: ``validate``'s, or a planning failure.

    Attributes:
        severity: ``error``, ``warning`` or ``info``.
        code: its code (``R101``, ``P201``).
        text: the located one-line message (``file:line:col: message``).
        hint: how to fix it, if known.
        frames: the frames it names that the scene has (robot links, objects, their frames).
    """

    severity: str
    code: str
    text: str
    hint: str | None
    frames: tuple[str, ...]


@dataclass(frozen=True)
class Event:
    """A moment of a run worth a marker: a fault.

    Attributes:
        time: when it happened [s].
        kind: the fault's kind (``collision``, ``constraint``, ...).
        text: what happened, in words.
    """

    time: float
    kind: str
    text: str


@dataclass(frozen=True)
class Series:
    """A measured value over the run and the band it must stay in (the ARGOS tilt).

    Attributes:
        name: what it is (``argos tilt``).
        times: sample times [s] (n,).
        values: the values (n,) [rad].
        band: the largest allowed value [rad], if any.
    """

    name: str
    times: FloatArray
    values: FloatArray
    band: float | None


@dataclass(frozen=True)
class Trace:
    """The path a frame's origin follows over the timeline (a tip's measured or planned
    trajectory), as world points [m] (n × 3)."""

    frame: str
    points: FloatArray


@dataclass(frozen=True)
class ViewScene:
    """Everything ``r2op view`` shows of one input.

    Attributes:
        title: what is shown (the operation's name and the file).
        kind: ``operation``, ``plan`` or ``log``.
        robot: the robot's name.
        root_link: the robot's root link (the base of its kinematic tree).
        bodies: robot links and scene objects.
        timeline: poses over time.
        subtasks: the subtasks on the timeline, in order.
        volumes: every subtask's constraint volumes.
        acm: per subtask index, its ACM changes in words (``allow a ↔ b (why)``).
        key_frames: frames worth axes in the view (tips, fixed links, constrained frames).
        notes: diagnostics.
        events: faults.
        tilt: the ARGOS tilt of a run.
        traces: paths of the key tips.
        missing: what could not be drawn, and why.
    """

    title: str
    kind: InputKind
    robot: str
    root_link: str
    bodies: tuple[Body, ...]
    timeline: Timeline
    subtasks: tuple[SubtaskSpan, ...]
    volumes: tuple[Volume, ...] = ()
    acm: dict[int, tuple[str, ...]] = field(default_factory=dict)
    key_frames: tuple[str, ...] = ()
    notes: tuple[Note, ...] = ()
    events: tuple[Event, ...] = ()
    tilt: Series | None = None
    traces: tuple[Trace, ...] = ()
    missing: tuple[str, ...] = ()

    def subtask_at(self, time: float) -> SubtaskSpan | None:
        """The subtask running at ``time`` [s]: the last one started at or before it."""
        started = [s for s in self.subtasks if s.start <= time + 1e-9]
        return started[-1] if started else (self.subtasks[0] if self.subtasks else None)

    def framing(self) -> tuple[FloatArray, FloatArray]:
        """Where the camera opens: ``(position, look_at)`` [m, world], looking at the
        middle of the robot and the scene objects from the left, a little ahead and above,
        far enough back to see all of them at the first sample (a 75° field of view)."""
        points = [
            self.timeline.poses[0, slot, :3, 3]
            for body in self.bodies
            if (slot := self.timeline.slot(body.frame)) is not None
        ]
        cloud = np.array(points) if points else np.zeros((1, 3))
        low, high = cloud.min(axis=0), cloud.max(axis=0)
        centre = (low + high) / 2
        radius = max(float(np.linalg.norm(high - low)) / 2, 0.5)
        direction = np.array([0.25, 1.0, 0.55])
        direction /= np.linalg.norm(direction)
        distance = 1.2 * radius / np.tan(np.radians(75.0) / 2)
        return centre + direction * distance, centre
