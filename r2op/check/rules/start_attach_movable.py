"""A `start.attach` on a movable object (one with waypoint sets, such as a bag).

The start attachment places the robot with the link on the frame and closes the link on
it: the object then holds the robot. A movable object cannot: the run would start with the
robot hanging from a bag. Attach to a fixed object, one without waypoint sets such as a
handrail.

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
    objects:
      bag:
        frames: {strap: {xyz: [0, 0, 0.1]}}
        waypoints:
          grab:
            frame: r2/right_palm
            sequence: [{relative_to: strap, position: {sphere: 0.01}}]
    start: {pose: stow, attach: {link: r2/left_leg/gripper/tip, to: bag/strap}}
    subtasks:
      - {name: stand, fixed: [r2/left_leg/gripper/tip], goal: {pose: stow}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.START_ATTACH_MOVABLE
SEVERITY = Severity.ERROR
NEEDS_ROBOT = False


def check(ctx: Context) -> Iterator[Diagnostic]:
    """A start attachment whose object has waypoint sets."""
    attach = ctx.operation.start.attach
    if attach is None:
        return
    name = attach.to.partition("/")[0]
    obj = ctx.objects.get(name)
    if obj is None or not obj.movable:
        return
    fixed = sorted(n for n, o in ctx.objects.items() if not o.movable)
    listed = ", ".join(f"`{n}`" for n in fixed[:5]) or "none in this scene"
    yield ctx.diagnostic(
        CODE,
        SEVERITY,
        f"`{name}` is a movable object (it has waypoint sets): a link attached to it at the "
        "start cannot hold the robot",
        ("start", "attach", "to"),
        f"attach to a fixed object, one without waypoint sets (a handrail): {listed}",
    )
