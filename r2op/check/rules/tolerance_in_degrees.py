"""An orientation tolerance above π/2 rad: most likely degrees written under `tolerance`.

A tolerance of 3 about an axis is 3 rad (172°), which leaves that axis nearly free; an
operator who writes it almost always means 3°, which is `tolerance_deg: 3`. A free axis is
`.inf` (a tolerance of π, or within 0.05 rad of it, is taken as a free axis written out and
not reported). `defaults.fixed_tolerance.orientation`, which has no degree form, is checked
too, and the warning gives its value in radians.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/right_palm, relative_to: r2/waist_center, target: {xyz: [0.5, 0.3, -0.3]},
             position: {sphere: 0.01}, orientation: {tolerance_deg: [3, 3, .inf]}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/right_palm, relative_to: r2/waist_center, target: {xyz: [0.5, 0.3, -0.3]},
             position: {sphere: 0.01}, orientation: {tolerance: [3, 3, .inf]}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check import units
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.TOLERANCE_IN_DEGREES
SEVERITY = Severity.WARNING
NEEDS_ROBOT = False
SOURCE_CHECK = units.large_tolerances


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Tolerances above π/2 rad, in the operation and its scene file."""
    return SOURCE_CHECK(ctx.load.source, ctx.load.scene_source)
