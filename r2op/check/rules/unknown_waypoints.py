"""A `waypoints:` goal names a set its object does not define.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb:
        pose: {xyz: [0.6, -0.3, 0.3]}
        waypoints:
          grasp:
            frame: r2/right_palm
            sequence: [{target: {xyz: [-0.1, 0, 0]}, position: {sphere: 0.01}}]
    subtasks:
      - {name: grab, goal: {waypoints: ctb/grasp}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb:
        pose: {xyz: [0.6, -0.3, 0.3]}
        waypoints:
          grasp:
            frame: r2/right_palm
            sequence: [{target: {xyz: [-0.1, 0, 0]}, position: {sphere: 0.01}}]
    subtasks:
      - {name: grab, goal: {waypoints: ctb/grab}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean
from r2op.language.models import WaypointsGoal

CODE = codes.UNKNOWN_WAYPOINTS
SEVERITY = Severity.ERROR
NEEDS_ROBOT = False


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Unknown waypoint sets of known objects (unknown objects are R106)."""
    for i, subtask in enumerate(ctx.operation.subtasks):
        goal = subtask.goal
        if not isinstance(goal, WaypointsGoal) or goal.object_name not in ctx.objects:
            continue
        sets = ctx.objects[goal.object_name].waypoints
        if goal.set_name not in sets:
            listed = ", ".join(f"`{s}`" for s in sets) or "none"
            hint = did_you_mean(goal.set_name, sets) or f"its waypoint sets: {listed}"
            yield ctx.diagnostic(
                CODE,
                SEVERITY,
                f"object `{goal.object_name}` has no waypoint set `{goal.set_name}`",
                ("subtasks", i, "goal", "waypoints"),
                hint,
            )
