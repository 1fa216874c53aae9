"""A goal beyond the reach of its chain from the root frame: no configuration reaches it.

The reach of a chain is the sum of the distances between the origins of its moving joints
(from the URDF joint origins; each distance is the same in every configuration, since each
joint turns about its own origin), an upper bound of how far its end can be from its start.
Checked where both ends are known:

* relative to a robot link with a `target:` pose: the target's distance from that link;
* relative to `world`, an object or an object frame: when `start.attach` places a link on a
  known frame and every motion subtask so far (this one included) keeps that link fixed, the
  distance between the attach frame and the target.

The goal volume's extent is subtracted first, so only a goal wholly out of reach is refused.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      handrail_1: {pose: {xyz: [0, 0, 0]}}
    start: {pose: stow, attach: {link: r2/left_leg/gripper/tip, to: handrail_1}}
    subtasks:
      - name: reach
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/right_palm, target: {xyz: [0.5, 0, 0.8]}, position: {sphere: 0.01}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      handrail_1: {pose: {xyz: [0, 0, 0]}}
    start: {pose: stow, attach: {link: r2/left_leg/gripper/tip, to: handrail_1}}
    subtasks:
      - name: reach
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/right_palm, target: {xyz: [5.0, 0, 0.8]}, position: {sphere: 0.01}}
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator
from functools import cache

from r2op.check.context import Context
from r2op.check.diagnostics import Diagnostic, Severity
from r2op.check.geometry import ForwardKinematics, Transform, compose, norm, pose_transform
from r2op.compile.stacks import ConstraintEntry
from r2op.compile.volumes import bounding_radius
from r2op.errors import R2opError
from r2op.spec.models import Pose

CODE = "R501"
NAME = "unreachable-goal"
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True
_TOLERANCE = 1e-6  # [m]


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Goals out of reach."""
    assert ctx.robot is not None
    robot = ctx.robot
    kinds = {j.name: j.type for j in robot.tree.joints}
    zero = ForwardKinematics(robot.tree, {name: 0.0 for name in ctx.joints})

    def origin(link: str) -> tuple[float, float, float]:
        placed = zero.from_root(link)
        return placed[1] if placed is not None else (0.0, 0.0, 0.0)

    @cache
    def reach(a: str, b: str) -> float | None:
        try:
            edges = robot.graph.path(a, b)
        except (R2opError, ValueError):
            return None
        if any(kinds.get(e.joint or "") == "prismatic" for e in edges):
            return None  # a sliding joint: distances along the chain are not fixed
        points = [origin(a), *(origin(e.child) for e in edges if e.moves), origin(b)]
        return sum(math.dist(p, q) for p, q in itertools.pairwise(points))

    attach = ctx.operation.start.attach
    anchor = ctx.world_pose(attach.to) if attach is not None else None
    root = attach.link if attach is not None and anchor is not None else None
    subtasks, _ = ctx.stacks()
    for s in subtasks:
        if s.action:
            continue
        if root is not None and root not in {e.frame for e in s.fixed}:
            root = None  # the attached link moves: its world pose is no longer known
        goals = [*s.goal, *(e for w in s.waypoint_goals for e in w.goal)]
        for e in goals:
            found = _unreachable(ctx, e, root, anchor, reach, s.held)
            if found is not None:
                yield found


def _unreachable(
    ctx: Context,
    e: ConstraintEntry,
    root: str | None,
    anchor: Transform | None,
    reach: Callable[[str, str], float | None],
    held: frozenset[str],
) -> Diagnostic | None:
    if not isinstance(e.target, Pose) or e.position is None or e.frame not in ctx.links:
        return None
    slack = bounding_radius(e.position)
    if slack is None:
        return None
    target = pose_transform(e.target)
    if e.base in ctx.links:
        start, distance = e.base, norm(target[1])
    else:
        base = ctx.world_pose(e.base)
        obj = ctx.object_of(e.base)
        if root is None or base is None or anchor is None or (obj is not None and obj in held):
            return None
        point = compose(base, target)[1]
        origin = anchor[1]
        start = root
        distance = norm((point[0] - origin[0], point[1] - origin[1], point[2] - origin[2]))
    length = reach(start, e.frame)
    if length is None or distance - slack <= length + _TOLERANCE:
        return None
    return Diagnostic(
        CODE,
        SEVERITY,
        f"{e.label()} is out of reach: its target is {distance:.3f} m from `{start}`, "
        f"but the chain from `{start}` to `{e.frame}` reaches at most {length:.3f} m",
        e.span,
        "move the target closer, or move the robot (its root) nearer in an earlier subtask",
    )
