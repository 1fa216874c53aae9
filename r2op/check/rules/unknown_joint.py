"""A joint name (in `start.joints` or a joint goal) that is not a moving joint of the robot.

Passing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stow, joints: {r2/waist/joint0: 0.1}}
    subtasks:
      - {name: turn, fixed: [r2/left_leg/gripper/tip], goal: {joints: {r2/waist/joint0: 0.3}}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stow, joints: {r2/waist/joint: 0.1}}
    subtasks:
      - {name: turn, fixed: [r2/left_leg/gripper/tip], goal: {joints: {r2/wiast/joint0: 0.3}}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean
from r2op.language.models import JointsGoal
from r2op.language.source import PathElement

CODE = codes.UNKNOWN_JOINT
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def joint_values(ctx: Context) -> Iterator[tuple[str, float, tuple[PathElement, ...]]]:
    """Every joint value written: the start's, then each joint goal's, with its path."""
    for name, value in ctx.operation.start.joints.items():
        yield name, value, ("start", "joints", name)
    for i, subtask in enumerate(ctx.operation.subtasks):
        if isinstance(subtask.goal, JointsGoal):
            for name, value in subtask.goal.joints.items():
                yield name, value, ("subtasks", i, "goal", "joints", name)


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Unknown joint names."""
    for name, _, path in joint_values(ctx):
        if name not in ctx.joints:
            hint = did_you_mean(name, ctx.joints) or "`r2op robot show` lists the joints"
            yield ctx.diagnostic(
                CODE, SEVERITY, f"unknown joint `{name}`", ctx.span(path, key=True), hint
            )
