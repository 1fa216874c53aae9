"""The compiler: a validated operation → per-subtask ordered constraint stacks.

For every subtask it takes the root frame and the moving joints the analysis chose
(:mod:`r2op.analysis.root`, through :mod:`r2op.analysis.stacks`), sorts the fixed links and
path constraints into the *path stack* and those plus the goal constraints into the *goal
stack* (:func:`r2op.analysis.sort.sort_constraints`, the paper's Fig. 3), and records what
the planner needs besides: the ACM in force, the attached objects, the workspace and the
planner options. The constraints themselves come, already merged, from the analysis the
validator ran (:mod:`r2op.analysis.stacks`), so the two never disagree.

The result is plain data (:meth:`CompiledOperation.to_data`) with a stable order, so that
``r2op compile`` output is byte-identical across runs and machines and reads well in a diff.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from r2op import codes
from r2op.analysis.entries import ConstraintEntry, SubtaskConstraints, WaypointGoal
from r2op.analysis.root import RootChoice
from r2op.analysis.sequencing import resolve_effector
from r2op.analysis.sort import ConstraintOrder, frame_graph, sort_constraints
from r2op.check.validate import ValidationReport, validate_file
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.language.models import (
    Action,
    DockAction,
    GraspAction,
    JointsGoal,
    Operation,
    PlannerOptions,
    Pose,
    PoseGoal,
    SceneObject,
    Subtask,
)
from r2op.robot.folder import RobotFolder
from r2op.robot.graph import KinematicGraph

__all__ = [
    "CAPTURED",
    "CompileResult",
    "CompiledOperation",
    "CompiledSubtask",
    "StackEntry",
    "WaypointStep",
    "compile_file",
    "compile_report",
]

CAPTURED = "captured at subtask start"
"""How a ``current`` target (and every fixed link) appears in the output."""

AcmRule = tuple[Literal["allow", "forbid"], str, str, str]
"""(verdict, pattern, pattern, why): one change of the ACM, in the order applied."""


@dataclass(frozen=True)
class StackEntry:
    """One level of a compiled constraint stack.

    Attributes:
        level: position in the stack, from 0 (solved first).
        key: the sort key: D_fR of the frame for a global, D_R of the base for a relative
            constraint (``None``: unreachable, sorted last).
        entry: the merged constraint.
    """

    level: int
    key: int | None
    entry: ConstraintEntry

    @property
    def kind(self) -> Literal["global", "relative"]:
        """``global`` (base is world or a free object) or ``relative``."""
        return "relative" if self.entry.relative else "global"


@dataclass(frozen=True)
class WaypointStep:
    """One goal of an expanded waypoint sequence.

    Attributes:
        index: position in the sequence, from 0.
        contact: the set's ``allow`` links may touch the object from this waypoint on.
        goal_stack: the path stack plus this waypoint's goal, sorted.
        acm: the ACM in force while moving to this waypoint: the subtask's, plus the
            contact allowances of this and every earlier contact waypoint.
    """

    index: int
    contact: bool
    goal_stack: tuple[StackEntry, ...]
    acm: tuple[AcmRule, ...] = ()


@dataclass(frozen=True)
class CompiledSubtask:
    """Everything the planner and the runner need for one subtask.

    Attributes:
        index: position in ``subtasks:``, from 0.
        name: the subtask's name.
        kind: ``motion`` or ``action``.
        root: the root frame and moving joints (``None`` for an action).
        path_stack: fixed links and path constraints, sorted.
        goal_stack: the path stack plus the goal constraints, sorted.
        waypoints: a waypoint-set goal, one goal stack per waypoint.
        joint_goal: joint targets [rad] of a joint-space or named-pose goal.
        pose_goal: the named pose of a ``{pose: NAME}`` goal.
        acm: every ACM change in force during this subtask, in the order applied.
        attached: held object → the link holding it.
        workspace: centre frame and size [m] of the planning workspace, if set.
        planner: the planner options: ``defaults.planner`` overridden by the subtask's.
        action: the action, as written (``None`` for a motion).
        span: where the subtask is written.
    """

    index: int
    name: str
    kind: Literal["motion", "action"]
    root: RootChoice | None
    path_stack: tuple[StackEntry, ...]
    goal_stack: tuple[StackEntry, ...]
    waypoints: tuple[WaypointStep, ...]
    joint_goal: Mapping[str, float] | None
    pose_goal: str | None
    acm: tuple[AcmRule, ...]
    attached: Mapping[str, str]
    workspace: tuple[str, tuple[float, float, float]] | None
    planner: PlannerOptions
    action: Action | None
    span: Span | None


@dataclass(frozen=True)
class CompiledOperation:
    """A compiled operation: one :class:`CompiledSubtask` per subtask, in order."""

    name: str
    file: str
    robot: RobotFolder
    operation: Operation
    subtasks: tuple[CompiledSubtask, ...]

    def subtask(self, name: str) -> CompiledSubtask:
        """The compiled subtask called ``name`` (KeyError when absent)."""
        for subtask in self.subtasks:
            if subtask.name == name:
                return subtask
        raise KeyError(name)

    def to_data(self) -> dict[str, Any]:
        """Plain, ordered data for YAML or JSON output (stable across runs and machines)."""
        return {
            "operation": self.name,
            "file": self.file,
            "robot": self.robot.name,
            "subtasks": [_subtask_data(s) for s in self.subtasks],
        }


@dataclass(frozen=True)
class CompileResult:
    """What compiling found: the compiled operation (only without errors) and diagnostics."""

    compiled: CompiledOperation | None
    diagnostics: tuple[Diagnostic, ...]
    report: ValidationReport | None = field(default=None, repr=False)

    @property
    def ok(self) -> bool:
        """True when the operation compiled."""
        return self.compiled is not None


def compile_file(path: Path | str, *, allow_outside: bool = False) -> CompileResult:
    """Validate and compile the operation file at ``path``."""
    return compile_report(validate_file(path, allow_outside=allow_outside))


def compile_report(report: ValidationReport) -> CompileResult:
    """Compile an operation the validator has read and analysed.

    Nothing is compiled when the report has errors. Every static problem is the
    validator's (a motion that nothing holds is its ``R208``, :data:`r2op.codes.UNGROUNDED`): an
    operation that validates compiles.
    """
    load, robot = report.load, report.robot
    if report.is_scene and not report.has_errors:
        scene = Diagnostic(
            codes.SCENE_NOT_OPERATION,
            Severity.ERROR,
            "this is a scene file, not an operation",
            Span.point(report.file, 1, 1) if load.source is None else load.span_of(()),
            "give the operation that names it under `scene:`; `r2op validate` checks a "
            "scene file on its own",
        )
        return CompileResult(None, (*report.diagnostics, scene), report)
    if report.has_errors or load.operation is None or robot is None:
        return CompileResult(None, report.diagnostics, report)
    operation = load.operation
    objects = load.objects()
    diagnostics = list(report.diagnostics)
    compiled: list[CompiledSubtask] = []
    acm: list[AcmRule] = _start_allowances(robot, operation)
    for stacks, subtask in zip(report.stacks, operation.subtasks, strict=True):
        acm = _extended(acm, _acm_changes(subtask))
        span = load.span_of(("subtasks", stacks.index))
        if stacks.action:
            acm = _extended(acm, _action_allowances(robot, subtask))  # the action's contact
            compiled.append(_compile_action(operation, stacks, subtask, tuple(acm), span))
            continue
        item = _compile_motion(operation, robot, objects, stacks, subtask, tuple(acm), span)
        if item.waypoints:  # contact allowances stay in force after the sequence
            acm = list(item.waypoints[-1].acm)
        compiled.append(item)
    ordered = tuple(sorted(dict.fromkeys(diagnostics)))
    if any(d.severity is Severity.ERROR for d in ordered):
        return CompileResult(None, ordered, report)
    result = CompiledOperation(operation.name, report.file, robot, operation, tuple(compiled))
    return CompileResult(result, ordered, report)


# --- one subtask ------------------------------------------------------------------------------


def _compile_action(
    operation: Operation,
    stacks: SubtaskConstraints,
    subtask: Subtask,
    acm: tuple[AcmRule, ...],
    span: Span | None,
) -> CompiledSubtask:
    assert subtask.action is not None
    return CompiledSubtask(
        index=stacks.index,
        name=subtask.name,
        kind="action",
        root=None,
        path_stack=(),
        goal_stack=(),
        waypoints=(),
        joint_goal=None,
        pose_goal=None,
        acm=acm,
        attached=dict(stacks.attachments),
        workspace=_workspace(operation),
        planner=_planner(operation, subtask),
        action=subtask.action,
        span=span,
    )


def _compile_motion(
    operation: Operation,
    robot: RobotFolder,
    objects: Mapping[str, SceneObject],
    stacks: SubtaskConstraints,
    subtask: Subtask,
    acm: tuple[AcmRule, ...],
    span: Span | None,
) -> CompiledSubtask:
    attached = dict(stacks.attachments)
    parents: dict[str, str | None] = {name: attached.get(name) for name in objects}
    for name, obj in objects.items():
        for frame in obj.frames:
            parents[f"{name}/{frame}"] = name
    graph = frame_graph(robot.graph, parents)
    joint_goal, pose_goal = _joint_goal(robot, subtask)
    root = stacks.choice
    assert root is not None  # a motion of an operation without errors
    path = (*stacks.fixed, *stacks.path)
    path_stack = _stack(graph, root.root, path)
    goal_stack = _stack(graph, root.root, (*path, *stacks.goal)) if stacks.goal else path_stack
    waypoints = tuple(
        WaypointStep(
            w.index,
            w.contact,
            _stack(graph, root.root, (*path, *w.goal)),
            tuple(_extended(acm, _waypoint_allowances(stacks.name, w))),
        )
        for w in stacks.waypoint_goals
    )
    return CompiledSubtask(
        index=stacks.index,
        name=subtask.name,
        kind="motion",
        root=root,
        path_stack=path_stack,
        goal_stack=goal_stack,
        waypoints=waypoints,
        joint_goal=joint_goal,
        pose_goal=pose_goal,
        acm=acm,
        attached=attached,
        workspace=_workspace(operation),
        planner=_planner(operation, subtask),
        action=None,
        span=span,
    )


def _stack(
    graph: KinematicGraph, root: str, entries: Sequence[ConstraintEntry]
) -> tuple[StackEntry, ...]:
    order: ConstraintOrder[ConstraintEntry] = sort_constraints(graph, root, entries)
    return tuple(
        StackEntry(level, key, entry)
        for level, (key, entry) in enumerate(zip(order.keys, order.constraints, strict=True))
    )


def _joint_goal(robot: RobotFolder, subtask: Subtask) -> tuple[dict[str, float] | None, str | None]:
    goal = subtask.goal
    if isinstance(goal, PoseGoal):
        return dict(robot.description.poses[goal.pose]), goal.pose
    if isinstance(goal, JointsGoal):
        return dict(goal.joints), None
    return None, None


def _workspace(operation: Operation) -> tuple[str, tuple[float, float, float]] | None:
    workspace = operation.defaults.workspace
    if workspace is None:
        return None
    return workspace.center, tuple(workspace.size)  # type: ignore[return-value]


def _planner(operation: Operation, subtask: Subtask) -> PlannerOptions:
    defaults = operation.defaults.planner
    return defaults if subtask.planner is None else subtask.planner.over(defaults)


# --- the ACM ----------------------------------------------------------------------------------


def _acm_changes(subtask: Subtask) -> list[AcmRule]:
    if subtask.acm is None:
        return []
    why = f"subtask {subtask.name}"
    changes: list[AcmRule] = [("allow", a, b, why) for a, b in subtask.acm.allow]
    changes += [("forbid", a, b, why) for a, b in subtask.acm.forbid]
    return changes


def _action_allowances(robot: RobotFolder, subtask: Subtask) -> list[AcmRule]:
    """A grasp lets the holding effector touch its object; a dock, the gripper its handrail."""
    action = subtask.action
    if isinstance(action, GraspAction):
        link, target, verb = action.grasp, action.object, "grasp"
    elif isinstance(action, DockAction):
        link, target, verb = action.dock, action.onto, "dock"
    else:
        return []
    effector = resolve_effector(robot, link)
    patterns = effector[1].links if effector is not None and effector[1].links else (link,)
    why = f"{verb} in subtask {subtask.name}"
    return [("allow", pattern, target, why) for pattern in patterns]


def _start_allowances(robot: RobotFolder, operation: Operation) -> list[AcmRule]:
    """``start.attach`` puts a gripper on an object: they may touch until a subtask forbids it."""
    attach = operation.start.attach
    if attach is None:
        return []
    target = attach.to.partition("/")[0]
    effector = resolve_effector(robot, attach.link)
    patterns = effector[1].links if effector is not None and effector[1].links else (attach.link,)
    return [("allow", pattern, target, "start attach") for pattern in patterns]


def _extended(acm: Sequence[AcmRule], rules: Iterable[AcmRule]) -> list[AcmRule]:
    """``acm`` followed by ``rules``, each rule replacing any earlier one over the same two
    patterns (in either order): the last rule that matches a pair decides, so the earlier
    one never would. The ACM in force then stays as long as its distinct pattern pairs,
    where it grew with every subtask (a 4,800-subtask compile wrote 100 MB of rules)."""
    out = list(acm)
    for rule in rules:
        same = {(rule[1], rule[2]), (rule[2], rule[1])}
        out = [r for r in out if (r[1], r[2]) not in same]
        out.append(rule)
    return out


def _waypoint_allowances(subtask: str, step: WaypointGoal) -> tuple[AcmRule, ...]:
    why = f"contact waypoints of subtask {subtask}"
    return tuple(("allow", link, obj, why) for link, obj in step.allow)


# --- output -----------------------------------------------------------------------------------


def _pose_data(pose: Pose) -> dict[str, Any]:
    data: dict[str, Any] = {"xyz": list(pose.xyz)}
    if pose.rpy is not None:
        data["rpy"] = list(pose.rpy)
    if pose.quat is not None:
        data["quat"] = list(pose.quat)
    return data


def _entry_data(item: StackEntry) -> dict[str, Any]:
    e = item.entry
    data: dict[str, Any] = {
        "level": item.level,
        "kind": item.kind,
        "origin": e.origin,
        "name": e.name,
        "frame": e.frame,
        "relative_to": e.base,
        "sort_key": item.key,
        "target": CAPTURED if e.target == "current" else _pose_data(e.target),
    }
    if e.position is not None:
        data["position"] = e.position.model_dump(mode="json", exclude_none=True)
    if e.orientation is not None:
        data["orientation"] = list(e.orientation)
    data["source"] = _span_text(e.span)
    return data


def _span_text(span: Span | None) -> str | None:
    return None if span is None else f"{span.file}:{span.line}:{span.column}"


def _subtask_data(s: CompiledSubtask) -> dict[str, Any]:
    data: dict[str, Any] = {"name": s.name, "index": s.index, "kind": s.kind}
    if s.root is not None:
        data["root"] = {"frame": s.root.root, "reason": s.root.reason}
        data["moving_joints"] = list(s.root.joints)
        data["floating_base"] = s.root.floating_base
        data["path_stack"] = [_entry_data(e) for e in s.path_stack]
        if s.waypoints:
            data["waypoints"] = [
                {
                    "index": w.index,
                    "contact": w.contact,
                    "goal_stack": [_entry_data(e) for e in w.goal_stack],
                }
                for w in s.waypoints
            ]
        else:
            data["goal_stack"] = [_entry_data(e) for e in s.goal_stack]
        if s.joint_goal is not None:
            data["joint_goal"] = dict(sorted(s.joint_goal.items()))
        if s.pose_goal is not None:
            data["pose_goal"] = s.pose_goal
        data["planner"] = dict(sorted(s.planner.model_dump(exclude_none=True).items()))
    if s.action is not None:
        data["action"] = s.action.model_dump(mode="json", exclude_none=True)
    data["attached"] = dict(sorted(s.attached.items()))
    data["acm"] = [list(rule) for rule in s.acm]
    if s.workspace is not None:
        data["workspace"] = {"center": s.workspace[0], "size": list(s.workspace[1])}
    data["source"] = _span_text(s.span)
    return data
