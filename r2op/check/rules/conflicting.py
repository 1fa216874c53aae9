"""Two constraints on the same frame and base whose volumes do not overlap.

No pose satisfies both. Found by `r2op.analysis.stacks`.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/left_palm, target: {xyz: [0.5, 0.3, 0.2]}, position: {box: [0.1, 0.1, 0.1]}}
          - {frame: r2/left_palm, orientation: {tolerance: 0.1}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        path:
          - {frame: r2/left_palm, target: {xyz: [0.5, 0.3, 0.2]}, position: {box: [0.1, 0.1, 0.1]}}
        goal:
          - {frame: r2/left_palm, target: {xyz: [0.8, 0.3, 0.2]}, position: {sphere: 0.02}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.CONFLICTING_CONSTRAINTS
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
