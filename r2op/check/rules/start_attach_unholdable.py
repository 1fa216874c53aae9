"""A `start.attach` onto `world` or a robot link: the gripper closes on nothing it can hold.

The start attachment places the robot with the link on the frame, then closes the link on
it, so that the frame holds the robot from the first subtask on. Only an object can be held
(a handrail: an object without waypoint sets, through its origin or one of its frames);
`world` is no object, and the robot cannot hold on to itself, so the run would stop at once
with a grasp fault. To place the robot in the world without holding anything, give
`start.base` instead. (An object with waypoint sets is `start-attach-movable`, R306.)

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      rail: {frames: {grasp: {xyz: [0, 0, 0.02]}}}
    start: {pose: stow, attach: {link: r2/left_leg/gripper/tip, to: rail/grasp}}
    subtasks:
      - {name: stand, fixed: [r2/left_leg/gripper/tip], goal: {pose: stow}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stow, attach: {link: r2/left_leg/gripper/tip, to: world}}
    subtasks:
      - {name: stand, fixed: [r2/left_leg/gripper/tip], goal: {pose: stow}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity
from r2op.robot.graph import WORLD

CODE = codes.START_ATTACH_UNHOLDABLE
SEVERITY = Severity.ERROR
NEEDS_ROBOT = False


def check(ctx: Context) -> Iterator[Diagnostic]:
    """A start attachment to `world` or to a robot link."""
    attach = ctx.operation.start.attach
    if attach is None:
        return
    if attach.to == WORLD:
        what = "`world` is not an object, so the gripper closes on nothing"
    elif attach.to in ctx.links:
        what = f"`{attach.to}` is a link of the robot, which cannot hold itself"
    else:
        return
    holdable = sorted(n for n, o in ctx.objects.items() if not o.movable)
    frames = [f"`{n}/grasp`" if "grasp" in ctx.objects[n].frames else f"`{n}`" for n in holdable]
    listed = f" (here: {', '.join(frames[:4])})" if frames else ""
    yield ctx.diagnostic(
        CODE,
        SEVERITY,
        f"`start.attach` cannot hold the robot: {what}",
        ("start", "attach", "to"),
        f"attach to a frame of a handrail{listed}; to place the robot without holding "
        "anything, write `start: {base: {xyz: [x, y, z]}}` instead",
    )
