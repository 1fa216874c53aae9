"""A `dock` before any motion subtask: nothing brought the gripper to its handrail.

A dock is the last short step of a handrail rendezvous: from the stance the motion before it
reached (its root and path constraints), the gripper descends straight onto the handrail
and closes. With no motion subtask before it, there is no stance to descend from, and
planning stops there. Bring the gripper above the handrail first (a goal on its tip
relative to the handrail, or the handrail's `above` frame where the scene has one).

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      handrail_2: {pose: {xyz: [0.45, 0, 0]}, frames: {above: {xyz: [0, 0, 0.06]}}}
    subtasks:
      - name: step
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/right_leg/gripper/tip, relative_to: handrail_2/above,
             target: {xyz: [0, 0, 0]}, position: {sphere: 0.01}}
      - {name: dock, action: {dock: r2/right_leg/gripper, onto: handrail_2}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      handrail_2: {pose: {xyz: [0.45, 0, 0]}, frames: {above: {xyz: [0, 0, 0.06]}}}
    subtasks:
      - {name: dock, action: {dock: r2/right_leg/gripper, onto: handrail_2}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.analysis.sequencing import docks_before_motion
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.DOCK_FIRST
SEVERITY = Severity.ERROR
NEEDS_ROBOT = False


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Docks that no motion subtask precedes."""
    subtasks = ctx.operation.subtasks
    for i, action in docks_before_motion(subtasks):
        obj = ctx.objects.get(action.onto)
        above = f"`{action.onto}/above`" if obj is not None and "above" in obj.frames else None
        where = above or f"a frame just above `{action.onto}`"
        yield ctx.diagnostic(
            CODE,
            SEVERITY,
            f"dock `{subtasks[i].name}` comes before any motion subtask: there is no stance for "
            "its descent onto the handrail",
            ("subtasks", i, "action", "dock"),
            f"add a motion subtask before it that brings `{action.dock}` to {where}",
        )
