"""The robot named by `robot:` cannot be found or read.

A robot is a folder under `robots/` (found from the operation's folder and its parents) or a
path to a robot folder. Without it, only the rules that need no robot run.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - {name: stow, fixed: [r2/left_leg/gripper/tip], goal: {pose: stow}}

Failing:

    version: 1
    name: demo
    robot: r2c7
    subtasks:
      - {name: stow, fixed: [r2/left_leg/gripper/tip], goal: {pose: stow}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.UNKNOWN_ROBOT
SEVERITY = Severity.ERROR
NEEDS_ROBOT = False


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The diagnostic of reading the robot, when it failed."""
    if ctx.robot_diagnostic is not None:
        yield ctx.robot_diagnostic
