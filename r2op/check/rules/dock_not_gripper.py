"""A `dock` action on an end effector that is not a gripper (`gripper: true` in robot.yaml).

Only a gripper can close on a handrail and root the robot; after a dock its tip is a fixed
link in every later subtask until a `gripper: ..., command: open` on it.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      handrail_2: {pose: {xyz: [0.45, 0, 0]}}
    subtasks:
      - {name: stand, fixed: [r2/left_leg/gripper/tip], goal: {pose: stow}}
      - {name: dock, action: {dock: r2/right_leg/gripper, onto: handrail_2}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      handrail_2: {pose: {xyz: [0.45, 0, 0]}}
    subtasks:
      - {name: stand, fixed: [r2/left_leg/gripper/tip], goal: {pose: stow}}
      - {name: dock, action: {dock: right_hand, onto: handrail_2}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.analysis.sequencing import resolve_effector
from r2op.check.context import Context
from r2op.diagnostics import Diagnostic, Severity
from r2op.language.models import DockAction

CODE = codes.DOCK_NOT_GRIPPER
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Docks of end effectors that cannot grip a handrail."""
    assert ctx.robot is not None
    grippers = [n for n, e in ctx.robot.description.end_effectors.items() if e.gripper]
    for i, subtask in enumerate(ctx.operation.subtasks):
        if not isinstance(subtask.action, DockAction):
            continue
        found = resolve_effector(ctx.robot, subtask.action.dock)
        if found is not None and not found[1].gripper:
            listed = ", ".join(f"`{g}`" for g in grippers) or "none"
            yield ctx.diagnostic(
                CODE,
                SEVERITY,
                f"end effector `{found[0]}` is not a gripper and cannot dock",
                ("subtasks", i, "action", "dock"),
                f"grippers of {ctx.robot.name}: {listed}",
            )
