"""A constrained frame that does not move with the robot: `world`, or an object not held.

Only robot frames, and objects while a link holds them, can be constrained. Found by
`r2op.analysis.stacks`.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb: {pose: {xyz: [0.6, -0.3, 0.3]}}
    subtasks:
      - {name: take, action: {grasp: r2/right_palm, object: ctb}}
      - name: lift
        goal: [{frame: ctb, target: {xyz: [0.6, -0.3, 0.4]}, position: {sphere: 0.02}}]

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb: {pose: {xyz: [0.6, -0.3, 0.3]}}
    subtasks:
      - name: lift
        goal: [{frame: ctb, target: {xyz: [0.6, -0.3, 0.4]}, position: {sphere: 0.02}}]
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.STATIC_FRAME
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
