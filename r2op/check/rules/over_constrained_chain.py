"""More constrained dimensions on a kinematic chain than it has joints.

Each constraint bounds 3 position dimensions (when it has a volume) and one per orientation
axis tighter than π. For each constraint, the dimensions of every constraint whose chain lies
within its chain are summed and compared with the moving joints of that chain: from the root
frame (the first fixed link; with no fixed link, the floating base adds 6) for a global
constraint, from the base frame for a relative one. Found by `r2op.analysis.stacks`.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: bend
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/left_lower_leg, target: {rpy: [0, 0.3, 0]},
             orientation: {tolerance: [.inf, 0.1, .inf]}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: bend
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/left_lower_leg, target: {xyz: [0.3, 0, 0.2]}, position: {sphere: 0.01},
             orientation: {tolerance: 0.1}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.OVER_CONSTRAINED_CHAIN
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """The shared constraint analysis's diagnostics of this code."""
    return ctx.stack_diagnostics(CODE)
