"""A `release` of an object that is not held at that point of the sequence.

The sequencing state is tracked subtask by subtask: `grasp` attaches, `release` detaches.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb: {pose: {xyz: [0.6, -0.3, 0.3]}}
    subtasks:
      - {name: take, action: {grasp: r2/right_palm, object: ctb}}
      - {name: drop, action: {release: ctb}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb: {pose: {xyz: [0.6, -0.3, 0.3]}}
    subtasks:
      - {name: drop, action: {release: ctb}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.RELEASE_NOT_HELD
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
