"""What a rule reads: the loaded operation, its robot, the names they define, and the shared
constraint analysis of :mod:`r2op.analysis.stacks` (computed once, on first use)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cached_property

from r2op.analysis.entries import SubtaskConstraints
from r2op.analysis.geometry import (
    IDENTITY,
    ForwardKinematics,
    Transform,
    compose,
    inverse,
    pose_transform,
)
from r2op.analysis.stacks import collect
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.errors import did_you_mean
from r2op.language.load import LoadResult
from r2op.language.models import Constraint, Operation, SceneObject
from r2op.language.source import PathElement
from r2op.robot.folder import RobotFolder
from r2op.robot.graph import WORLD
from r2op.robot.urdf import UrdfJoint

__all__ = ["ConstraintUse", "Context"]


@dataclass(frozen=True)
class ConstraintUse:
    """A constraint as written somewhere: named (under ``constraints:``) or inline.

    Attributes:
        constraint: The constraint.
        path: Its model path (a named one: under ``constraints:``).
    """

    constraint: Constraint
    path: tuple[PathElement, ...]


@dataclass
class Context:
    """The input of every rule.

    Attributes:
        load: The loaded operation (its model is present: rules run only on a model).
        robot: The robot, or None when it could not be read.
        robot_diagnostic: Why the robot could not be read, when it could not.
    """

    load: LoadResult
    robot: RobotFolder | None
    robot_diagnostic: Diagnostic | None = None
    _stacks: tuple[list[SubtaskConstraints], list[Diagnostic]] | None = field(
        default=None, repr=False
    )

    @property
    def operation(self) -> Operation:
        """The operation's model."""
        assert self.load.operation is not None
        return self.load.operation

    def span(self, path: tuple[PathElement, ...], *, key: bool = False) -> Span | None:
        """The source span of a model path (see :meth:`LoadResult.span_of`)."""
        return self.load.span_of(path, key=key)

    def diagnostic(
        self,
        code: str,
        severity: Severity,
        message: str,
        path: tuple[PathElement, ...] | Span | None,
        hint: str | None = None,
    ) -> Diagnostic:
        """A diagnostic located at a model path (or a span)."""
        span = path if isinstance(path, Span) or path is None else self.span(path)
        return Diagnostic(code, severity, message, span, hint)

    # --- names ---

    @cached_property
    def objects(self) -> dict[str, SceneObject]:
        """Every object: the scene's, then the operation's own."""
        return self.load.objects()

    @cached_property
    def links(self) -> frozenset[str]:
        """The robot's links (empty without a robot)."""
        return frozenset(self.robot.tree.links) if self.robot is not None else frozenset()

    @cached_property
    def joints(self) -> dict[str, UrdfJoint]:
        """The robot's moving joints by name."""
        if self.robot is None:
            return {}
        return {j.name: j for j in self.robot.tree.joints if j.moves}

    @cached_property
    def object_frames(self) -> frozenset[str]:
        """Every ``object/frame`` name."""
        return frozenset(f"{o}/{f}" for o, obj in self.objects.items() for f in obj.frames)

    @cached_property
    def robot_prefixes(self) -> frozenset[str]:
        """First path segments of the robot's link names (``r2``)."""
        return frozenset(link.split("/", 1)[0] for link in self.links if "/" in link)

    def frame_known(self, name: str) -> bool:
        """Whether a frame name refers to anything (a link, ``world``, an object or its frame)."""
        return (
            name == WORLD
            or name in self.links
            or name in self.objects
            or name in self.object_frames
        )

    def scene_missing(self, name: str) -> bool:
        """Whether ``name`` names an object that only a scene could define: the operation has
        no ``scene:``, and ``name`` (its part before ``/`` for ``object/frame``) is not a robot
        frame, not ``world``, not an object under ``objects:`` nor a misspelling of one."""
        if self.operation.scene is not None or name in self.links or name == WORLD:
            return False
        head = name.partition("/")[0]
        if head in self.objects or head in self.robot_prefixes or head == WORLD:
            return False
        return did_you_mean(head, self.objects) is None  # a typo of a known object is not

    def object_of(self, name: str) -> str | None:
        """The object a frame name is, or is a frame of, if it is known."""
        if name in self.objects:
            return name
        head = name.split("/", 1)[0]
        return head if name in self.object_frames else None

    @cached_property
    def constraint_uses(self) -> list[ConstraintUse]:
        """Every constraint written: named ones, then inline ones in subtasks, in order."""
        uses = [ConstraintUse(c, ("constraints", n)) for n, c in self.operation.constraints.items()]
        for i, subtask in enumerate(self.operation.subtasks):
            lists = [("path", subtask.path)]
            if isinstance(subtask.goal, tuple):
                lists.append(("goal", subtask.goal))
            for key, items in lists:
                for k, item in enumerate(items):
                    if isinstance(item, Constraint):
                        uses.append(ConstraintUse(item, ("subtasks", i, key, k)))
        return uses

    def references(self) -> Iterator[tuple[str, tuple[PathElement, ...]]]:
        """Every constraint name a subtask refers to, with its path."""
        for i, subtask in enumerate(self.operation.subtasks):
            lists = [("path", subtask.path)]
            if isinstance(subtask.goal, tuple):
                lists.append(("goal", subtask.goal))
            for key, items in lists:
                for k, item in enumerate(items):
                    if isinstance(item, str):
                        yield item, ("subtasks", i, key, k)

    # --- world poses ---

    def world_pose(self, name: str) -> Transform | None:
        """The pose in the world of ``world``, an object or an object frame; None otherwise."""
        if name == WORLD:
            return IDENTITY
        obj_name = self.object_of(name)
        if obj_name is None:
            return None
        obj = self.objects[obj_name]
        placed = pose_transform(obj.pose)
        if name == obj_name:
            return placed
        return compose(placed, pose_transform(obj.frames[name.split("/", 1)[1]]))

    # --- the shared analysis ---

    def stacks(self) -> tuple[list[SubtaskConstraints], list[Diagnostic]]:
        """The constraint stacks of every subtask and their diagnostics (needs a robot)."""
        if self._stacks is None:
            assert self.robot is not None
            self._stacks = collect(self.load, self.robot)
        return self._stacks

    def stack_diagnostics(self, code: str) -> Iterator[Diagnostic]:
        """The shared analysis's diagnostics of one code."""
        for d in self.stacks()[1]:
            if d.code == code:
                yield d


def frame_references(ctx: Context) -> Iterator[tuple[str, tuple[PathElement, ...], bool]]:
    """Every frame name the operation uses: ``(name, model path, must be a robot link)``."""
    op = ctx.operation
    for use in ctx.constraint_uses:
        yield use.constraint.frame, (*use.path, "frame"), False
        yield use.constraint.relative_to, (*use.path, "relative_to"), False
    for i, subtask in enumerate(op.subtasks):
        for k, link in enumerate(subtask.fixed):
            yield link, ("subtasks", i, "fixed", k), False
    if op.defaults.workspace is not None:
        yield op.defaults.workspace.center, ("defaults", "workspace", "center"), False
    if op.start.attach is not None:
        yield op.start.attach.link, ("start", "attach", "link"), True
        yield op.start.attach.to, ("start", "attach", "to"), False
    for name, obj in ctx.objects.items():
        for set_name, wset in obj.waypoints.items():
            yield wset.frame, (*object_path(ctx, name), "waypoints", set_name, "frame"), False


def object_path(ctx: Context, name: str) -> tuple[PathElement, ...]:
    """The model path of an object: under the operation's ``objects:`` or the scene's."""
    if name in ctx.operation.objects:
        return ("objects", name)
    return ("scene", "objects", name)


def start_joint_values(ctx: Context) -> dict[str, float]:
    """The start's joint values: its named pose (if any and known) with the overrides."""
    values: dict[str, float] = {}
    start = ctx.operation.start
    if ctx.robot is not None and start.pose is not None:
        values.update(ctx.robot.description.poses.get(start.pose, {}))
    values.update(start.joints)
    return values


def start_kinematics(ctx: Context) -> tuple[ForwardKinematics, Transform | None]:
    """Forward kinematics at the start, and the URDF root's pose in the world when known.

    The root is placed by ``start.base``, or by ``start.attach`` when its frame is ``world``,
    an object or an object frame; otherwise its world pose is unknown (None).
    """
    assert ctx.robot is not None
    fk = ForwardKinematics(ctx.robot.tree, start_joint_values(ctx))
    start = ctx.operation.start
    if start.base is not None:
        return fk, pose_transform(start.base)
    if start.attach is not None:
        frame = ctx.world_pose(start.attach.to)
        link = fk.from_root(start.attach.link) if start.attach.link in ctx.links else None
        if frame is not None and link is not None:
            return fk, compose(frame, inverse(link))
    return fk, None
