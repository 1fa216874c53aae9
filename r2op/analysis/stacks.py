"""The constraints of each subtask: collected, merged, and checked for conflicts.

This is the one analysis shared by the compiler and the validator, so that the two never
disagree (Baker et al., "Robonaut 2 and You", Sec. IV-A: "over-constrained frames and
redundant constraints are found and then returned to the user"). For every subtask it builds

* the *fixed* entries: each fixed link (and each gripper docked by an earlier ``dock`` action
  and not opened since) as a tight global constraint — a sphere of
  ``defaults.fixed_tolerance.position`` about its pose at the subtask start, and
  ``defaults.fixed_tolerance.orientation`` about every axis, relative to ``world``;
* the *path* entries (held on every waypoint) and the *goal* entries (held at the end); a
  ``{waypoints: object/set}`` goal becomes one goal per waypoint, in
  :attr:`SubtaskConstraints.waypoint_goals`;
* the sequencing state: which objects are held (``grasp`` attaches an object to a link,
  ``release`` detaches it) and which grippers are docked.

Merging, within one stack (fixed + path + goal, which all hold at the goal):

* the same constraint twice (a name listed twice, an inline copy of a named one, a goal equal
  to a path constraint) is kept once: warning ``R201``;
* a constraint whose volumes contain another's on the same frame and base is redundant: the
  tighter one is kept, warning ``R202`` (a path constraint tighter than a goal makes the goal
  redundant; a goal tighter than a path constraint is not redundant, both stay);
* disjoint volumes on the same frame and base: error ``R203``;
* over-constrained frames, error ``R204``: a fixed link that is also bounded by another
  constraint (which is not merely redundant with it), or the same frame bounded twice
  relative to the same base in the same list where neither constraint contains the other;
* more constrained dimensions on a chain than it has joints, error ``R205``: for each
  constraint, the dimensions of every constraint whose chain lies within its chain are
  counted against that chain's moving joints (the chain of a global constraint runs from the
  root frame — the first fixed link, or the floating base with 6 more degrees of freedom —
  and that of a relative one from its base frame);
* cyclic relative constraints, error ``R206``, found by :func:`r2op.analysis.sort.sort_constraints`;
* a constrained frame that does not move with the robot (``world``, a free object), error
  ``R207``.

Sequencing: releasing an object that is not held is ``R301``, grasping one that is already
held ``R302``. Names the robot or scene does not have are left to the validator's name rules:
entries that use them are skipped here.

The entries and stacks are :mod:`r2op.analysis.entries`; merging is :mod:`r2op.analysis.merge`,
the sequencing state :mod:`r2op.analysis.sequencing`; this module collects them.

Grounding: every motion subtask's root frame and moving joints are chosen here, once
(:func:`r2op.analysis.root.choose_root`, kept in :attr:`SubtaskConstraints.choice`); a motion
that nothing holds — no fixed link, a goal not on the upper body alone, on a robot that is
not free-floating — is error ``R208``, which the compiler would otherwise find.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Protocol

from r2op import codes
from r2op.analysis.entries import (
    ConstraintEntry,
    FrameNames,
    Origin,
    SubtaskConstraints,
    WaypointGoal,
    constrained_dimensions,
)
from r2op.analysis.merge import merge
from r2op.analysis.root import RootChoice, choose_root
from r2op.analysis.sequencing import act, docks_before_motion
from r2op.analysis.sort import CyclicConstraintsError, frame_graph, sort_constraints
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.errors import R2opError
from r2op.language.load import LoadResult
from r2op.language.models import (
    Constraint,
    JointsGoal,
    Operation,
    OrientationTolerance,
    PoseGoal,
    SphereVolume,
    Subtask,
    WaypointsGoal,
)
from r2op.language.source import PathElement
from r2op.robot.folder import RobotFolder
from r2op.robot.graph import WORLD, KinematicGraph

__all__ = ["collect"]

FLOATING_DOF = 6
"""Degrees of freedom of the free-flyer base, when no link is fixed."""


class _HasLoad(Protocol):
    @property
    def load(self) -> LoadResult: ...


# --- the analysis ------------------------------------------------------------------------


@dataclass
class _Analysis:
    load: LoadResult
    operation: Operation
    robot: RobotFolder
    names: FrameNames
    diagnostics: list[Diagnostic] = field(default_factory=list)
    _graphs: dict[frozenset[tuple[str, str]], KinematicGraph | None] = field(default_factory=dict)
    _chains: dict[tuple[str, str], frozenset[str]] = field(default_factory=dict)

    def span(self, path: tuple[PathElement, ...]) -> Span | None:
        return self.load.span_of(path)

    def report(
        self, code: str, severity: Severity, message: str, span: Span | None, hint: str | None
    ) -> None:
        self.diagnostics.append(Diagnostic(code, severity, message, span, hint))

    # --- building entries ---

    def entry(
        self,
        constraint: Constraint,
        *,
        name: str | None,
        origin: Origin,
        order: int,
        span: Span | None,
        held: dict[str, str],
    ) -> ConstraintEntry | None:
        frame, base = constraint.frame, constraint.relative_to
        if not self.names.known(frame) or not self.names.known(base):
            return None  # the name rules report it
        if self.names.link_of(frame, held) is None:
            what = "the world frame" if frame == WORLD else f"object `{frame}`, which is not held,"
            self.report(
                codes.STATIC_FRAME,
                Severity.ERROR,
                f"the constrained frame is {what} and does not move with the robot",
                span,
                "constrain a robot frame (or a held object); to place it relative to "
                f"`{frame}`, write `relative_to: {frame}`",
            )
            return None
        orientation = constraint.orientation.tolerance if constraint.orientation else None
        return ConstraintEntry(
            name=name,
            origin=origin,
            frame=frame,
            base=base,
            relative=self.names.link_of(base, held) is not None,
            order=order,
            target=constraint.target,
            position=constraint.position,
            orientation=orientation,
            span=span,
        )

    def fixed_entry(
        self, link: str, order: int, span: Span | None, held: dict[str, str]
    ) -> ConstraintEntry | None:
        tolerance = self.operation.defaults.fixed_tolerance
        constraint = Constraint(
            frame=link,
            relative_to=WORLD,
            target="current",
            position=SphereVolume(sphere=tolerance.position),
            orientation=OrientationTolerance(tolerance=(tolerance.orientation,) * 3),
        )
        return self.entry(constraint, name=None, origin="fixed", order=order, span=span, held=held)

    def items(
        self,
        index: int,
        key: str,
        items: Iterable[str | Constraint],
        origin: Origin,
        counter: list[int],
        held: dict[str, str],
    ) -> list[ConstraintEntry]:
        found = []
        for k, item in enumerate(items):
            span = self.span(("subtasks", index, key, k))
            name = item if isinstance(item, str) else None
            constraint = self.operation.constraints.get(item) if isinstance(item, str) else item
            if not isinstance(constraint, Constraint):
                continue  # an unknown name: the name rules report it
            counter[0] += 1
            e = self.entry(
                constraint, name=name, origin=origin, order=counter[0], span=span, held=held
            )
            if e is not None:
                found.append(e)
        return found

    def waypoints(
        self, index: int, goal: WaypointsGoal, counter: list[int], held: dict[str, str]
    ) -> list[tuple[int, ConstraintEntry | None, bool, tuple[tuple[str, str], ...]]]:
        obj = self.names.objects.get(goal.object_name)
        wset = obj.waypoints.get(goal.set_name) if obj is not None else None
        if wset is None:
            return []
        span = self.span(("subtasks", index, "goal", "waypoints"))
        out: list[tuple[int, ConstraintEntry | None, bool, tuple[tuple[str, str], ...]]] = []
        allowed: tuple[tuple[str, str], ...] = ()
        for k, waypoint in enumerate(wset.sequence):
            base = waypoint.base_frame(goal.object_name)
            own = base.partition("/")[0] == goal.object_name
            if waypoint.contact:
                allowed = tuple((link, goal.object_name) for link in wset.allow)
            counter[0] += 1
            constraint = Constraint(
                frame=wset.frame,
                relative_to=base,
                target=waypoint.target,
                position=waypoint.position,
                orientation=waypoint.orientation,
            )
            e = (
                self.entry(
                    constraint,
                    name=f"{goal.waypoints}[{k}]",
                    origin="goal",
                    order=counter[0],
                    span=span,
                    held=held,
                )
                if own
                else None  # another object's frame: unknown-frame (R101) reports it
            )
            out.append((k, e, waypoint.contact, allowed))
        return out

    def chain(self, a: str, b: str) -> frozenset[str]:
        key = (a, b) if a <= b else (b, a)
        if key not in self._chains:
            try:
                self._chains[key] = frozenset(self.robot.graph.moving_joints_between(a, b))
            except (R2opError, ValueError):
                self._chains[key] = frozenset()
        return self._chains[key]

    def check_chains(self, stack: Sequence[ConstraintEntry], held: dict[str, str]) -> None:
        fixed = [e for e in stack if e.origin == "fixed"]
        root = self.names.link_of(fixed[0].frame, held) if fixed else None
        chains: list[tuple[ConstraintEntry, frozenset[str], int, str]] = []
        for e in stack:
            if fixed and e is fixed[0]:
                continue  # the root anchor: it removes the floating base's freedom
            frame_link = self.names.link_of(e.frame, held)
            if frame_link is None:
                continue
            if e.relative:
                start = self.names.link_of(e.base, held) or frame_link
                joints, extra = self.chain(start, frame_link), 0
            elif root is not None:
                start, joints, extra = root, self.chain(root, frame_link), 0
            else:
                start = self.robot.tree.root
                joints, extra = self.chain(start, frame_link), FLOATING_DOF
            dims = constrained_dimensions(e)
            if dims == 0 or (not joints and not extra and e.target == "current"):
                continue  # bounds nothing, or holds by construction (a rigid attachment)
            chains.append((e, joints, extra, start))
        for e, joints, extra, start in chains:
            family = [c for c, j, x, _ in chains if j <= joints and (x == 0 or extra > 0 or c is e)]
            total = sum(constrained_dimensions(c) for c in family)
            available = len(joints) + extra
            if total > available:
                others = ", ".join(c.label() for c in family if c is not e)
                with_others = f" (with {others})" if others else ""
                self.report(
                    codes.OVER_CONSTRAINED_CHAIN,
                    Severity.ERROR,
                    f"{total} constrained dimensions on the chain from `{start}` to `{e.frame}`"
                    f"{with_others}, which has only {available} degrees of freedom",
                    e.span,
                    "free some dimensions (an `.inf` orientation tolerance, or no position "
                    "volume), or constrain fewer frames on this chain",
                )
                return

    def graph_for(self, held: dict[str, str]) -> KinematicGraph | None:
        key = frozenset(held.items())
        if key not in self._graphs:
            parents: dict[str, str | None] = {}
            for name, obj in self.names.objects.items():
                parents[name] = held.get(name)
                for frame in obj.frames:
                    parents[f"{name}/{frame}"] = name
            try:
                self._graphs[key] = frame_graph(self.robot.graph, parents)
            except (R2opError, ValueError):
                self._graphs[key] = None
        return self._graphs[key]

    # --- grounding ---

    def choose(
        self,
        index: int,
        subtask: Subtask,
        entries: tuple[Sequence[ConstraintEntry], Sequence[ConstraintEntry]],
        held: dict[str, str],
    ) -> RootChoice | None:
        """The root and moving joints of a motion subtask (``R208`` when nothing holds it).

        ``entries`` are the fixed and path entries, and the goal entries (every waypoint's).
        The goal moves its constrained frames (not the bases they are relative to) and, for
        a joint-space or named-pose goal, every link a goal joint drives; the robot frames
        it is relative to decide whether the motion can stay in the upper body.
        """
        stack, goals = entries
        goal = subtask.goal
        joints: dict[str, float] = {}
        if isinstance(goal, PoseGoal):
            pose = self.robot.description.poses.get(goal.pose)
            if pose is None:
                return None  # unknown-pose (R103)
            joints = dict(pose)
        elif isinstance(goal, JointsGoal):
            joints = dict(goal.joints)

        def links(frames: Iterable[str]) -> list[str]:
            found: dict[str, None] = {}
            for frame in frames:
                link = None if frame == WORLD else self.names.link_of(frame, held)
                if link is not None:
                    found.setdefault(link, None)
            return list(found)

        moved = links(e.frame for e in goals)
        moved += [j.child for j in self.robot.tree.joints if j.name in joints]
        every = [*stack, *goals]
        choice = choose_root(
            self.robot.graph,
            self.robot.torso,
            moved=moved,
            constrained=links(f for e in every for f in (e.frame, e.base)),
            held=links(e.frame for e in stack if e.origin == "fixed"),
            spanned=links(e.base for e in goals),
            free_floating=self.robot.description.free_floating,
        )
        if choice.reason == "ungrounded":
            self.report(
                codes.UNGROUNDED,
                Severity.ERROR,
                f"subtask `{subtask.name}` moves the robot but nothing holds it: no fixed "
                "link, and its goal is not on the upper body alone",
                self.span(("subtasks", index)),
                "add the gripper that holds a handrail under `fixed:`, or declare the "
                "robot free-floating in its robot.yaml",
            )
        return choice

    def root_of(self, stack: Sequence[ConstraintEntry], held: dict[str, str]) -> str:
        for e in stack:
            if e.origin == "fixed":
                link = self.names.link_of(e.frame, held)
                if link is not None:
                    return link
        return self.robot.tree.root

    def check_cycles(self, stack: Sequence[ConstraintEntry], held: dict[str, str]) -> None:
        graph = self.graph_for(held)
        if graph is None or not any(e.relative for e in stack):
            return
        try:
            sort_constraints(graph, self.root_of(stack, held), stack)
        except CyclicConstraintsError as error:
            cycle = [c for c in error.cycle if isinstance(c, ConstraintEntry)]
            steps = [c.frame for c in cycle] + [cycle[0].frame] if cycle else []
            labels = ", ".join(c.label() for c in cycle)
            self.report(
                codes.CYCLIC_CONSTRAINTS,
                Severity.ERROR,
                "cyclic relative constraints: " + " → ".join(steps) + f" ({labels})",
                cycle[0].span if cycle else None,
                "no constraint of a cycle can be solved first: make one of them global "
                "(relative to `world` or an object) or drop it",
            )
        except (R2opError, ValueError):
            return


def _load_of(source: LoadResult | _HasLoad) -> LoadResult:
    return source if isinstance(source, LoadResult) else source.load


def collect(
    source: LoadResult | _HasLoad, robot: RobotFolder
) -> tuple[list[SubtaskConstraints], list[Diagnostic]]:
    """The constraints of every subtask, merged, with the problems found.

    Args:
        source: A loaded operation (or a validation report, through its ``load``); nothing is
            collected when it has no model.
        robot: The operation's robot.

    Returns:
        One :class:`SubtaskConstraints` per subtask, in order, and the diagnostics (sorted).
    """
    load = _load_of(source)
    operation = load.operation
    if operation is None:
        return [], []
    analysis = _Analysis(load, operation, robot, FrameNames(robot, load.objects()))
    held: dict[str, str] = {}
    docked: dict[str, int] = {}
    result: list[SubtaskConstraints] = []
    stanceless = {i for i, _ in docks_before_motion(operation.subtasks)}  # R308: not docked
    for index, subtask in enumerate(operation.subtasks):
        before = dict(held)
        if subtask.action is not None:
            result.append(
                SubtaskConstraints(
                    index=index,
                    name=subtask.name,
                    fixed=(),
                    path=(),
                    goal=(),
                    held=frozenset(before),
                    attachments=tuple(sorted(before.items())),
                    docked=frozenset(docked),
                    root=robot.tree.root,
                    action=True,
                )
            )
            if index not in stanceless:
                found = act(load, analysis.names, index, subtask.action, held, docked)
                analysis.diagnostics.extend(found)
            continue
        counter = [0]
        fixed: list[ConstraintEntry] = []
        explicit = set(subtask.fixed)
        for k, link in enumerate(subtask.fixed):
            counter[0] += 1
            e = analysis.fixed_entry(
                link, counter[0], analysis.span(("subtasks", index, "fixed", k)), held
            )
            if e is not None:
                fixed.append(e)
        complete = len(fixed) == len(subtask.fixed)  # else a name rule reports what is not
        for tip, at in sorted(docked.items(), key=lambda item: item[1]):
            if tip not in explicit:
                counter[0] += 1
                span = analysis.span(("subtasks", at, "action", "dock"))
                e = analysis.fixed_entry(tip, counter[0], span, held)
                if e is not None:
                    fixed.append(e)
        fixed = merge([], fixed, analysis.diagnostics)
        path = analysis.items(index, "path", subtask.path, "path", counter, held)
        complete &= len(path) == len(subtask.path)
        merged_path = merge(fixed, path, analysis.diagnostics)
        goal_entries: list[ConstraintEntry] = []
        waypoint_goals: list[WaypointGoal] = []
        goal = subtask.goal
        stacks: list[list[ConstraintEntry]] = []
        if isinstance(goal, tuple):
            goal_entries = analysis.items(index, "goal", goal, "goal", counter, held)
            complete &= len(goal_entries) == len(goal)
            stack = merge(merged_path, goal_entries, analysis.diagnostics)
            stacks.append(stack)
            goal_entries = stack[len(merged_path) :]
        elif isinstance(goal, WaypointsGoal):
            expanded = analysis.waypoints(index, goal, counter, held)
            complete &= bool(expanded) and all(e is not None for _, e, _, _ in expanded)
            for k, e, contact, allow in expanded:
                stack = merge(merged_path, [e] if e is not None else [], analysis.diagnostics)
                stacks.append(stack)
                waypoint_goals.append(
                    WaypointGoal(k, tuple(stack[len(merged_path) :]), contact, allow)
                )
        elif isinstance(goal, JointsGoal | PoseGoal) or goal is None:
            stacks.append(merged_path)
        for stack in stacks:
            analysis.check_chains(stack, held)
            analysis.check_cycles(stack, held)
        goals = [*goal_entries, *(e for w in waypoint_goals for e in w.goal)]
        choice = analysis.choose(index, subtask, (merged_path, goals), held) if complete else None
        n_fixed = sum(1 for e in merged_path if e.origin == "fixed")
        result.append(
            SubtaskConstraints(
                index=index,
                name=subtask.name,
                fixed=tuple(merged_path[:n_fixed]),
                path=tuple(merged_path[n_fixed:]),
                goal=tuple(goal_entries),
                held=frozenset(before),
                waypoint_goals=tuple(waypoint_goals),
                attachments=tuple(sorted(before.items())),
                docked=frozenset(docked),
                root=analysis.root_of(merged_path, held),
                choice=choice,
            )
        )
    unique = list(dict.fromkeys(analysis.diagnostics))
    return result, sorted(unique)
