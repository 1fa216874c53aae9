"""An `rpy` angle beyond a full turn (|value| > 2π): most likely degrees written under `rpy`.

`rpy: [180, 0, 0]` is 180 rad, some 28.6 turns, and means the same as about 1.1 rad; an
operator who writes it means 180°, which is `rpy_deg: [180, 0, 0]`. Every pose is checked:
targets, objects, their frames and shapes, `start.base`, in the operation and its scene.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      rail: {pose: {xyz: [0.5, 0, 0], rpy_deg: [0, 90, 0]}}
    subtasks:
      - {name: ready, fixed: [r2/left_leg/gripper/tip], goal: {pose: ready}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      rail: {pose: {xyz: [0.5, 0, 0], rpy: [0, 90, 0]}}
    subtasks:
      - {name: ready, fixed: [r2/left_leg/gripper/tip], goal: {pose: ready}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check import units
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.RPY_IN_DEGREES
SEVERITY = Severity.WARNING
NEEDS_ROBOT = False
SOURCE_CHECK = units.large_angles


def check(ctx: Context) -> Iterator[Diagnostic]:
    """`rpy` angles beyond a full turn, in the operation and its scene file."""
    return SOURCE_CHECK(ctx.load.source, ctx.load.scene_source)
