"""A motion subtask that nothing holds: no fixed link, and a goal not on the upper body alone.

A goal that moves the torso, the legs or the floating base needs a root: a fixed link (a
gripper on a handrail, under `fixed:` or docked earlier) from which the planner moves the
body. Only a goal on the upper body alone (the hands, relative to the torso or the world)
is rooted at the torso without one. A robot whose robot.yaml says `free_floating: true` may
move with nothing held. Found by `r2op.analysis.stacks`, which chooses every motion's root
for the compiler too.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: lean
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/waist_center, target: {xyz: [0.1, 0, 0]}, position: {sphere: 0.01}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: lean
        goal:
          - {frame: r2/waist_center, target: {xyz: [0.1, 0, 0]}, position: {sphere: 0.01}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.UNGROUNDED
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
