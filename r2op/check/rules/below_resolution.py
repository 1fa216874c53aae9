"""A tolerance or a position volume below 1e-6: smaller than the projection resolves.

The planner's projection counts a constraint as met within 1e-5 m (or rad) of its bound, so
a sphere of 1e-300 m or an orientation tolerance of 0 behaves as one of about 1e-5: the
number promises a precision nothing delivers. Checked: position volumes (sphere radius, box
edges, cylinder radius and length), orientation tolerances (`tolerance`, `tolerance_deg`)
and `defaults.fixed_tolerance`.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/right_palm, relative_to: r2/waist_center, target: {xyz: [0.5, 0.3, -0.3]},
             position: {sphere: 0.001}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        goal:
          - {frame: r2/right_palm, relative_to: r2/waist_center, target: {xyz: [0.5, 0.3, -0.3]},
             position: {sphere: 1e-300}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check import units
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.BELOW_RESOLUTION
SEVERITY = Severity.WARNING
NEEDS_ROBOT = False
SOURCE_CHECK = units.below_resolution


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Tolerances and volumes below the projection's resolution."""
    return SOURCE_CHECK(ctx.load.source, ctx.load.scene_source)
