"""A named pose (`start.pose`, `goal: {pose: ...}`) the robot does not define.

Passing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stow}
    subtasks:
      - {name: ready, fixed: [r2/left_leg/gripper/tip], goal: {pose: ready}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stowed}
    subtasks:
      - {name: ready, fixed: [r2/left_leg/gripper/tip], goal: {pose: raedy}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean
from r2op.language.models import PoseGoal
from r2op.language.source import PathElement

CODE = codes.UNKNOWN_POSE
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Unknown pose names."""
    assert ctx.robot is not None
    poses = ctx.robot.description.poses
    uses: list[tuple[str, tuple[PathElement, ...]]] = []
    if ctx.operation.start.pose is not None:
        uses.append((ctx.operation.start.pose, ("start", "pose")))
    for i, subtask in enumerate(ctx.operation.subtasks):
        if isinstance(subtask.goal, PoseGoal):
            uses.append((subtask.goal.pose, ("subtasks", i, "goal", "pose")))
    for name, path in uses:
        if name not in poses:
            listed = ", ".join(f"`{p}`" for p in poses) or "none"
            hint = did_you_mean(name, poses) or f"poses of {ctx.robot.name}: {listed}"
            yield ctx.diagnostic(
                CODE, SEVERITY, f"robot {ctx.robot.name} has no pose `{name}`", path, hint
            )
