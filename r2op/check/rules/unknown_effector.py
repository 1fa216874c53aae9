"""An action on a link or gripper the robot does not have.

`grasp:` names a robot link; `gripper:` and `dock:` name an end effector: its name
(`right_foot`, or `r2/right_foot`), its tip link, or a frame prefix of its tip
(`r2/right_leg/gripper`); `gripper:` also accepts any link.

Passing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - {name: close, action: {gripper: r2/right_leg/gripper, command: close}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - {name: close, action: {gripper: r2/right_leg/griper, command: close}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.analysis.sequencing import resolve_effector
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean
from r2op.language.models import DockAction, GraspAction, GripperAction

CODE = codes.UNKNOWN_EFFECTOR
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Unknown links and end effectors in actions."""
    assert ctx.robot is not None
    effectors = ctx.robot.description.end_effectors
    names = [*effectors, *(e.tip for e in effectors.values())]
    for i, subtask in enumerate(ctx.operation.subtasks):
        action = subtask.action
        if isinstance(action, GraspAction) and action.grasp not in ctx.links:
            yield ctx.diagnostic(
                CODE,
                SEVERITY,
                f"unknown link `{action.grasp}`",
                ("subtasks", i, "action", "grasp"),
                did_you_mean(action.grasp, ctx.links) or "grasp with a robot link",
            )
        elif isinstance(action, GripperAction | DockAction):
            key = "gripper" if isinstance(action, GripperAction) else "dock"
            name = action.gripper if isinstance(action, GripperAction) else action.dock
            if resolve_effector(ctx.robot, name) is not None:
                continue
            if key == "gripper" and name in ctx.links:
                continue
            listed = ", ".join(f"`{n}`" for n in effectors)
            yield ctx.diagnostic(
                CODE,
                SEVERITY,
                f"`{name}` is not an end effector of {ctx.robot.name}",
                ("subtasks", i, "action", key),
                did_you_mean(name, names) or f"end effectors: {listed}",
            )
