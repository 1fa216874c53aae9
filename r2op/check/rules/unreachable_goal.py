"""A goal beyond the reach of its chain: no configuration reaches it.

The reach of the chain between two links is a ball fixed to one of them that holds the
other in every configuration (`r2op/check/reach.py`): centred on the chain's first joint
axis and as large as the sum of the distances between points on consecutive joint axes.
For an arm measured from the torso, that is a ball about the shoulder as large as the arm.
Checked where both ends are known:

* relative to a robot link, with a `target:` pose: the target in the ball of the chain
  from that link (a hand relative to the torso: from the shoulder);
* relative to `world`, an object or an object frame: the torso's world pose is known while
  every motion so far (this one included) moved only the upper body (the start places the
  robot: `start.base`, or `start.attach` on a known frame), so a hand goal is measured from
  the shoulder in the world; and when `start.attach` places a link that every motion so far
  keeps fixed, any goal is measured along the chain from that fixed link (whole-body goals).

Only a goal whose whole volume is out of reach is refused; goals in the world keep a margin
for the fixed links' tolerances and the ARGOS gimbal's drift.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/right_palm, relative_to: r2/waist_center, target: {xyz: [0.5, 0.3, -0.3]},
             position: {sphere: 0.01}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/right_palm, relative_to: r2/waist_center, target: {xyz: [1.4, 0, 0]},
             position: {sphere: 0.01}}
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

from r2op import codes
from r2op.analysis.entries import ConstraintEntry, SubtaskConstraints
from r2op.analysis.geometry import (
    IDENTITY_ROT,
    Transform,
    Vec,
    compose,
    inverse,
    norm,
    pose_transform,
)
from r2op.analysis.volumes import bounding_radius
from r2op.check.context import Context, start_kinematics
from r2op.check.reach import Reach, ReachBall
from r2op.diagnostics import Diagnostic, Severity
from r2op.language.models import Pose

CODE = codes.UNREACHABLE_GOAL
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True

EXACT = 1e-4
"""Slack [m] on a goal relative to a robot link: the relative pose depends only on the
joints between the two, so the ball is exact up to the projection's tolerance."""

WORLD_MARGIN = 0.02
"""Slack [m] on a goal in the world, besides the fixed links' tolerances: the ARGOS
gimbal's drift moves the robot a little at run time (0.5° at most about the gimbal)."""


@dataclass(frozen=True)
class _Anchor:
    """A link whose world pose is known, and how far it may have wandered from it."""

    link: str
    pose: Transform
    why: str
    drift: tuple[float, float]  # (position [m], rotation [rad]) it may have wandered


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Goals out of reach."""
    assert ctx.robot is not None
    reach = Reach(ctx.robot.tree, ctx.robot.graph)
    tolerance = ctx.operation.defaults.fixed_tolerance
    attach = ctx.operation.start.attach
    attached = ctx.world_pose(attach.to) if attach is not None else None
    root = attach.link if attach is not None and attached is not None else None
    torso = _torso_at_start(ctx)
    subtasks, _ = ctx.stacks()
    motions = 0
    for s in subtasks:
        if s.action:
            continue  # a dock moves one leg, a grasp nothing: the torso stays
        motions += 1
        if root is not None and root not in {e.frame for e in s.fixed}:
            root = None  # the attached link moves: its world pose is no longer known
        if s.choice is None or s.choice.reason != "upper-body":
            torso = None  # this motion may move the torso
        anchors = []
        if torso is not None:
            anchors.append(_Anchor(ctx.robot.torso, torso, "the torso", (0.0, 0.0)))
        if root is not None and attached is not None:
            drift = (motions * tolerance.position, motions * tolerance.orientation * math.sqrt(3))
            anchors.append(_Anchor(root, attached, "the fixed link", drift))
        for e in (*s.goal, *(e for w in s.waypoint_goals for e in w.goal)):
            found = _unreachable(ctx, reach, e, anchors, s)
            if found is not None:
                yield found


def _torso_at_start(ctx: Context) -> Transform | None:
    """The torso's world pose at the start, when the start places the robot."""
    assert ctx.robot is not None
    fk, placed = start_kinematics(ctx)
    torso = fk.from_root(ctx.robot.torso)
    return None if placed is None or torso is None else compose(placed, torso)


def _unreachable(
    ctx: Context,
    reach: Reach,
    e: ConstraintEntry,
    anchors: list[_Anchor],
    s: SubtaskConstraints,
) -> Diagnostic | None:
    if not isinstance(e.target, Pose) or e.position is None or e.frame not in ctx.links:
        return None
    slack = bounding_radius(e.position)
    if slack is None:
        return None
    target = pose_transform(e.target)[1]
    if e.base in ctx.links:
        ball = reach.ball(e.base, e.frame)
        if ball is None or ball.excess(target, slack + EXACT) <= 0:
            return None
        return _report(e, ball, ball.centre, target, f"`{e.base}`")
    base = ctx.world_pose(e.base)
    obj = ctx.object_of(e.base)
    if base is None or (obj is not None and obj in s.held):
        return None  # a held object moves with the robot: its world pose is not known
    point = compose(base, (IDENTITY_ROT, target))[1]
    worst: tuple[float, ReachBall, Vec, str] | None = None
    for anchor in anchors:
        ball = reach.ball(anchor.link, e.frame)
        if ball is None:
            continue
        centre = compose(anchor.pose, (IDENTITY_ROT, ball.centre))[1]
        wander = anchor.drift[0] + anchor.drift[1] * norm(ball.centre)
        excess = ball.excess(compose(inverse(anchor.pose), (IDENTITY_ROT, point))[1])
        excess -= slack + WORLD_MARGIN + wander
        if excess > 0 and (worst is None or excess > worst[0]):
            worst = (excess, ball, centre, f"{anchor.why} `{anchor.link}`")
    if worst is None:
        return None
    _, ball, centre, where = worst
    return _report(e, ball, centre, point, where, world=True)


def _report(
    e: ConstraintEntry,
    ball: ReachBall,
    centre: Vec,
    point: Vec,
    base: str,
    *,
    world: bool = False,
) -> Diagnostic:
    distance = norm((point[0] - centre[0], point[1] - centre[1], point[2] - centre[2]))
    at = ", ".join(f"{x:.2f}" for x in centre)
    frame = "the world" if world else base
    if ball.pivot is None:  # no revolute joint between the two: a rigid or sliding chain
        where = f"where `{e.frame}` sits relative to {base}"
        reaches = f"and it moves at most {ball.radius:.3f} m from there"
    else:
        where = f"joint `{ball.pivot}` (the first on the chain from {base})"
        reaches = f"but the chain from there to `{e.frame}` reaches at most {ball.radius:.3f} m"
    return Diagnostic(
        CODE,
        SEVERITY,
        f"{e.label()} is out of reach: its target is {distance:.3f} m from {where}, {reaches}",
        e.span,
        f"move the target closer: that joint is at [{at}] m in {frame}"
        if ball.pivot is not None
        else "move the target onto that frame, or constrain another frame",
    )
