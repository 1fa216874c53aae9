"""A constraint that bounds nothing: no position volume, and no orientation axis below π.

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
      level: {frame: r2/waist_center, orientation: {tolerance: .inf}}
    subtasks:
      - name: turn
        fixed: [r2/left_leg/gripper/tip]
        path: [level]
        goal: {joints: {r2/waist/joint0: 0.3}}
"""

from __future__ import annotations

import math
from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.EMPTY_CONSTRAINT
SEVERITY = Severity.WARNING
NEEDS_ROBOT = False


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Constraints with nothing bounded."""
    for use in ctx.constraint_uses:
        c = use.constraint
        bounded = c.orientation is not None and any(
            t < math.pi for t in c.orientation.tolerance or ()
        )
        if c.position is None and not bounded:
            yield ctx.diagnostic(
                CODE,
                SEVERITY,
                f"the constraint on `{c.frame}` bounds nothing: no `position` volume and no "
                "orientation tolerance below π",
                use.path,
                "add a `position:` volume or an `orientation: {tolerance: ...}`, or remove it",
            )
