"""A subtask names a constraint that `constraints:` does not define.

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
        path: [levle]
        goal: {joints: {r2/waist/joint0: 0.3}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean

CODE = codes.UNKNOWN_CONSTRAINT
SEVERITY = Severity.ERROR
NEEDS_ROBOT = False


def check(ctx: Context) -> Iterator[Diagnostic]:
    """References to undefined named constraints."""
    defined = ctx.operation.constraints
    for name, path in ctx.references():
        if name not in defined:
            listed = ", ".join(f"`{n}`" for n in defined) or "none are defined"
            hint = did_you_mean(name, defined) or f"named constraints: {listed}"
            yield ctx.diagnostic(CODE, SEVERITY, f"unknown constraint `{name}`", path, hint)
