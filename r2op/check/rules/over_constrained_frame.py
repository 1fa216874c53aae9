"""A frame bounded twice in one stack: fixed and also bounded, or twice relative to one base.

A fixed link has all six dimensions held, so any other constraint on it (which is not merely
redundant with it) over-constrains it — for instance a goal that moves a fixed or docked
gripper. Two constraints of the same list on one frame and base, neither containing the
other, over-constrain it too. Found by `r2op.analysis.stacks`.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: step
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/right_leg/gripper/tip, target: {xyz: [0.45, 0, 0]}, position: {sphere: 0.01}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: step
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/left_leg/gripper/tip, target: {xyz: [0.45, 0, 0]}, position: {sphere: 0.01}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.OVER_CONSTRAINED_FRAME
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
