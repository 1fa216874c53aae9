"""Relative constraints that depend on each other in a cycle (a bounds b, b bounds a, ...).

The constraint sort cannot solve any of them first; the message prints the cycle
`a → b → a`. Found by `r2op.analysis.stacks` through the sort itself.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: carry
        path:
          - {frame: r2/left_palm, relative_to: r2/right_palm, position: {sphere: 0.005}}
        goal:
          - {frame: r2/right_palm, target: {xyz: [0.5, -0.2, 0.3]}, position: {sphere: 0.02}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: carry
        path:
          - {frame: r2/left_palm, relative_to: r2/right_palm, position: {sphere: 0.005}}
          - {frame: r2/right_palm, relative_to: r2/left_palm, orientation: {tolerance: 0.01}}
        goal:
          - {frame: r2/right_palm, target: {xyz: [0.5, -0.2, 0.3]}, position: {sphere: 0.02}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.CYCLIC_CONSTRAINTS
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
