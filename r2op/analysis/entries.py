"""What the analysis of :mod:`r2op.analysis.stacks` produces: each subtask's constraint
entries, merged into stacks, with the sequencing state it runs in; and what a frame name
refers to while it runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

from r2op.analysis.root import RootChoice
from r2op.diagnostics import Span
from r2op.language.models import Pose, SceneObject, Volume
from r2op.robot.folder import RobotFolder
from r2op.robot.graph import WORLD

__all__ = [
    "ConstraintEntry",
    "FrameNames",
    "Origin",
    "SubtaskConstraints",
    "WaypointGoal",
    "constrained_dimensions",
]

Origin = Literal["fixed", "path", "goal"]


@dataclass(frozen=True)
class ConstraintEntry:
    """One constraint c(i, j) of a subtask, resolved.

    Attributes:
        name: The named constraint it came from (None: inline, a fixed link or a waypoint).
        origin: ``fixed`` (a fixed or docked link), ``path`` or ``goal``.
        frame: The constrained frame j (a robot link, or a held object or object frame).
        base: The base frame i (``world``, an object or object frame, or a robot frame).
        relative: The base moves with the robot (a robot frame, or a held object).
        order: Source order within the subtask, unique (fixed, then path, then goal).
        target: The centre of the volumes in the base frame, or ``current`` (fixed links).
        position: The position volume, or None (free).
        orientation: Tolerances [rad] about the target's X, Y, Z (``inf`` = free), or None.
        span: Where it is written (for a named constraint: where the subtask names it).
    """

    name: str | None
    origin: Origin
    frame: str
    base: str
    relative: bool
    order: int
    target: Pose | Literal["current"]
    position: Volume | None
    orientation: tuple[float, float, float] | None
    span: Span | None

    def label(self) -> str:
        """How diagnostics name this constraint."""
        if self.name is not None:
            return f"constraint `{self.name}`"
        if self.origin == "fixed":
            return f"fixed link `{self.frame}`"
        return f"{self.origin} constraint on `{self.frame}` relative to `{self.base}`"


@dataclass(frozen=True)
class WaypointGoal:
    """One waypoint of a ``{waypoints: object/set}`` goal, in sequence order.

    Attributes:
        index: Position in the set's sequence, from 0.
        goal: The waypoint's goal entries (one, merged with the fixed and path entries).
        contact: From this waypoint on, the set's ``allow`` links may touch the object.
        allow: The (link pattern, object) pairs allowed to touch from this waypoint on
            (empty before the first ``contact: true`` waypoint).
    """

    index: int
    goal: tuple[ConstraintEntry, ...]
    contact: bool
    allow: tuple[tuple[str, str], ...]


@dataclass(frozen=True)
class SubtaskConstraints:
    """The merged constraint stacks of one subtask, and the sequencing state it runs in.

    Attributes:
        index: Position of the subtask in ``subtasks:``, from 0.
        name: The subtask's name.
        fixed: Fixed-link entries (explicit ``fixed:`` links, then docked grippers).
        path: Path entries, after merging.
        goal: Goal entries, after merging (empty for joint, pose and waypoint goals).
        held: Objects attached to the robot while this subtask runs (before its action).
        waypoint_goals: A waypoints goal, expanded; empty otherwise.
        attachments: Held object → the link holding it.
        docked: Gripper tip links docked (and so fixed) while this subtask runs.
        root: The root frame f_R of the sort: the first fixed link, else the URDF root.
        action: Whether the subtask is an action rather than a motion.
        choice: A motion's root frame and moving joints (None for an action, and for a
            motion with a name the robot or scene does not define).
    """

    index: int
    name: str
    fixed: tuple[ConstraintEntry, ...]
    path: tuple[ConstraintEntry, ...]
    goal: tuple[ConstraintEntry, ...]
    held: frozenset[str]
    waypoint_goals: tuple[WaypointGoal, ...] = ()
    attachments: tuple[tuple[str, str], ...] = ()
    docked: frozenset[str] = field(default_factory=frozenset)
    root: str = ""
    action: bool = False
    choice: RootChoice | None = None

    def goal_stacks(self) -> list[tuple[ConstraintEntry, ...]]:
        """Every set of entries that must hold together at a goal, fixed and path included."""
        base = (*self.fixed, *self.path)
        if self.waypoint_goals:
            return [(*base, *w.goal) for w in self.waypoint_goals]
        return [(*base, *self.goal)]


def constrained_dimensions(entry: ConstraintEntry) -> int:
    """Position (3 when bounded) plus orientation axes bounded tighter than π."""
    dims = 3 if entry.position is not None else 0
    if entry.orientation is not None:
        dims += sum(1 for t in entry.orientation if t < math.pi)
    return dims


class FrameNames:
    """What a frame name refers to, given the robot, the objects and what is held."""

    def __init__(self, robot: RobotFolder, objects: dict[str, SceneObject]) -> None:
        self.robot = robot
        self.links = frozenset(robot.tree.links)
        self.objects = objects

    def object_of(self, name: str) -> str | None:
        """The object a name is (``ctb``) or is a frame of (``ctb/strap_front``), if known."""
        if name in self.objects:
            return name
        head, _, rest = name.partition("/")
        if head in self.objects and rest in self.objects[head].frames:
            return head
        return None

    def known(self, name: str) -> bool:
        """True for the world, a robot link, an object and an object's frame."""
        return name == WORLD or name in self.links or self.object_of(name) is not None

    def link_of(self, name: str, held: dict[str, str]) -> str | None:
        """The robot link a frame moves with, or None when it does not move with the robot."""
        if name in self.links:
            return name
        obj = self.object_of(name)
        return held.get(obj) if obj is not None else None
