"""A motion subtask whose goal is where the robot already is: it neither moves nor acts.

A goal of constraints that all have `target: current` (the default) is satisfied at the
subtask's start. (A subtask with neither `goal` nor `action` is refused by the language
itself, S004.)

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/left_palm, target: {xyz: [0.5, 0.3, 0.2]}, position: {sphere: 0.01}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/left_palm, position: {sphere: 0.01}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity
from r2op.language.models import Constraint

CODE = codes.NO_MOTION
SEVERITY = Severity.WARNING
NEEDS_ROBOT = False


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Goals satisfied at the start."""
    for i, subtask in enumerate(ctx.operation.subtasks):
        if not isinstance(subtask.goal, tuple):
            continue
        resolved = [
            ctx.operation.constraints.get(item) if isinstance(item, str) else item
            for item in subtask.goal
        ]
        constraints = [c for c in resolved if isinstance(c, Constraint)]
        if len(constraints) == len(resolved) and all(c.target == "current" for c in constraints):
            yield ctx.diagnostic(
                CODE,
                SEVERITY,
                f"subtask `{subtask.name}` does not move: every goal constraint has "
                "`target: current`, so the start already satisfies it",
                ("subtasks", i, "goal"),
                "give a goal a `target:` pose, or make the subtask an `action:`",
            )
