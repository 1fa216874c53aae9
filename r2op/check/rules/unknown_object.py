"""A name used as an object that the scene and `objects:` do not define.

Checked: bare frame names (`relative_to: ctb`), the objects of `grasp`, `release` and `dock`
actions, and the object of a `waypoints:` goal. A constraint relative to an object absent
from the scene is reported here; in an operation without a `scene:`, by `missing-scene`
(R109) instead.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb: {pose: {xyz: [1, 0, 0.5]}}
    subtasks:
      - {name: take, action: {grasp: r2/right_palm, object: ctb}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb: {pose: {xyz: [1, 0, 0.5]}}
    subtasks:
      - {name: take, action: {grasp: r2/right_palm, object: cbt}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context, frame_references
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean
from r2op.language.models import DockAction, GraspAction, ReleaseAction, WaypointsGoal
from r2op.language.source import PathElement
from r2op.robot.graph import WORLD

CODE = codes.UNKNOWN_OBJECT
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def _uses(ctx: Context) -> Iterator[tuple[str, tuple[PathElement, ...]]]:
    for name, path, link_only in frame_references(ctx):
        bare = not link_only and "/" not in name and name not in ctx.robot_prefixes
        if bare and not ctx.frame_known(name):
            yield name, path
    yield from action_uses(ctx)


def action_uses(ctx: Context) -> Iterator[tuple[str, tuple[PathElement, ...]]]:
    """The objects actions and `waypoints:` goals name, with their paths."""
    for i, subtask in enumerate(ctx.operation.subtasks):
        action, at = subtask.action, ("subtasks", i, "action")
        if isinstance(action, GraspAction):
            yield action.object, (*at, "object")
        elif isinstance(action, ReleaseAction):
            yield action.release, (*at, "release")
        elif isinstance(action, DockAction):
            yield action.onto, (*at, "onto")
        if isinstance(subtask.goal, WaypointsGoal):
            yield subtask.goal.object_name, ("subtasks", i, "goal", "waypoints")


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Unknown objects, each with the closest known object."""
    for name, path in _uses(ctx):
        if name in ctx.objects:
            continue
        if name == WORLD or ctx.scene_missing(name):
            continue
        listed = ", ".join(f"`{o}`" for o in sorted(ctx.objects)) or "none"
        hint = did_you_mean(name, ctx.objects) or f"objects in the scene: {listed}"
        yield ctx.diagnostic(CODE, SEVERITY, f"object `{name}` is not in the scene", path, hint)
