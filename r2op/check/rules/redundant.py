"""A constraint contained in another on the same frame and base; the tighter is kept.

Containment is decided for boxes, spheres and cylinders and for orientation tolerances when
the two targets have the same rotation. A path constraint tighter than a goal makes the goal
redundant; a goal tighter than a path constraint is not redundant (the path holds all along,
the goal only at the end). Found by `r2op.analysis.stacks`.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        path:
          - {frame: r2/left_palm, target: {xyz: [0.5, 0.3, 0.2]}, position: {sphere: 0.5}}
        goal:
          - {frame: r2/left_palm, target: {xyz: [0.5, 0.3, 0.2]}, position: {sphere: 0.01}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/left_palm, target: {xyz: [0.5, 0.3, 0.2]}, position: {sphere: 0.5}}
          - {frame: r2/left_palm, target: {xyz: [0.5, 0.3, 0.2]}, position: {sphere: 0.01}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.REDUNDANT_CONSTRAINT
SEVERITY = Severity.WARNING
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
