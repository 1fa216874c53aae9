"""The same constraint twice in one subtask's stack; it is kept once.

A name listed twice, an inline copy of a named constraint, or a goal equal to a path
constraint (which holds at the goal anyway). Found by `r2op.analysis.stacks`.

Passing:

    version: 1
    name: demo
    robot: r2c6
    constraints:
      level: {frame: r2/waist_center, orientation: {tolerance: [0.01, 0.01, .inf]}}
    subtasks:
      - name: turn
        fixed: [r2/left_leg/gripper/tip]
        path: [level]
        goal: {joints: {r2/waist/joint0: 0.3}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    constraints:
      level: {frame: r2/waist_center, orientation: {tolerance: [0.01, 0.01, .inf]}}
    subtasks:
      - name: turn
        fixed: [r2/left_leg/gripper/tip]
        path: [level, level]
        goal: {joints: {r2/waist/joint0: 0.3}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.DUPLICATE_CONSTRAINT
SEVERITY = Severity.WARNING
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
