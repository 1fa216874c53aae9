"""A start joint value (`start.joints`) outside the joint's URDF limits.

Passing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stow, joints: {r2/left_arm/joint2: -1.0}}
    subtasks:
      - {name: ready, fixed: [r2/left_leg/gripper/tip], goal: {pose: ready}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stow, joints: {r2/left_arm/joint2: 0.0}}
    subtasks:
      - {name: ready, fixed: [r2/left_leg/gripper/tip], goal: {pose: ready}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.check.rules.unknown_joint import joint_values
from r2op.diagnostics import Diagnostic, Severity

CODE = codes.START_JOINT_LIMITS
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def out_of_limits(ctx: Context, start: bool) -> Iterator[Diagnostic]:
    """Joint values of the start (or of joint goals) outside their limits."""
    code = CODE if start else "R402"
    for name, value, path in joint_values(ctx):
        joint = ctx.joints.get(name)
        if joint is None or (path[0] == "start") != start:
            continue
        if not joint.lower <= value <= joint.upper:
            yield ctx.diagnostic(
                code,
                Severity.ERROR,
                f"joint `{name}` = {value:.4g} is outside its limits "
                f"[{joint.lower:.4g}, {joint.upper:.4g}]",
                path,
                f"give a value in [{joint.lower:.4g}, {joint.upper:.4g}] "
                "(radians; or use `joints_deg:`)",
            )


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Start joints out of limits."""
    return out_of_limits(ctx, start=True)
