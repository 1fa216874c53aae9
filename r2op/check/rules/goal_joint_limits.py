"""A joint goal value outside the joint's URDF limits: no configuration reaches it.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - {name: turn, fixed: [r2/left_leg/gripper/tip], goal: {joints: {r2/waist/joint0: 0.3}}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - {name: turn, fixed: [r2/left_leg/gripper/tip], goal: {joints: {r2/waist/joint0: 4.0}}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.check.rules.start_joint_limits import out_of_limits
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.GOAL_JOINT_LIMITS
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Joint goals out of limits."""
    return out_of_limits(ctx, start=False)
