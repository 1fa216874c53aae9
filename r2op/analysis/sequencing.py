"""The sequencing state of an operation: which objects are held and which grippers docked
as its subtasks run in order, and what an action's gripper name means.

``grasp`` attaches an object to a link and ``release`` detaches it: releasing an object that
is not held is ``R301``, grasping one that is already held ``R302``. ``dock`` closes a gripper
on its object, so that its tip is a fixed link of every later motion until a ``gripper: ...,
command: open`` on it, which also lets go of what that hand held. A dock descends from the
stance of the motion before it, so one that no motion precedes is ``R308``
(:func:`docks_before_motion`).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

from r2op import codes
from r2op.analysis.entries import FrameNames
from r2op.diagnostics import Diagnostic, Severity
from r2op.language.load import LoadResult
from r2op.language.models import (
    Action,
    DockAction,
    GraspAction,
    GripperAction,
    ReleaseAction,
    Subtask,
)
from r2op.robot.description import EndEffector
from r2op.robot.folder import RobotFolder

__all__ = ["act", "docks_before_motion", "resolve_effector"]


def docks_before_motion(subtasks: Sequence[Subtask]) -> Iterator[tuple[int, DockAction]]:
    """The docks (index and action) that no motion subtask precedes: with no stance to
    descend from, they cannot be planned (``R308``)."""
    for index, subtask in enumerate(subtasks):
        action = subtask.action
        if action is None:
            return  # a motion: every later dock has one before it
        if isinstance(action, DockAction):
            yield index, action


def resolve_effector(robot: RobotFolder, name: str) -> tuple[str, EndEffector] | None:
    """The end effector a gripper name means: its name (with or without the robot's link
    prefix, e.g. ``right_foot`` or ``r2/right_foot``), its tip link, or a frame prefix of its
    tip (``r2/right_leg/gripper`` for ``r2/right_leg/gripper/tip``)."""
    for ee_name, ee in robot.description.end_effectors.items():
        prefix = ee.tip.split("/", 1)[0] + "/" if "/" in ee.tip else ""
        if name in (ee_name, prefix + ee_name, ee.tip) or ee.tip.startswith(name + "/"):
            return ee_name, ee
    return None


def act(
    load: LoadResult,
    names: FrameNames,
    index: int,
    action: Action,
    held: dict[str, str],
    docked: dict[str, int],
) -> list[Diagnostic]:
    """Applies the action of subtask ``index`` to the sequencing state: ``held`` (object →
    the link holding it) and ``docked`` (gripper tip → the subtask that docked it). Returns
    the problems of an impossible action, which then changes nothing."""
    match action:
        case GraspAction(grasp=grasp, object=obj):
            if obj not in names.objects:
                return []
            if obj in held:
                return [
                    Diagnostic(
                        codes.GRASP_ALREADY_HELD,
                        Severity.ERROR,
                        f"object `{obj}` is already held by `{held[obj]}`",
                        load.span_of(("subtasks", index, "action", "object")),
                        f"release `{obj}` first, or drop this grasp",
                    )
                ]
            link = names.link_of(grasp, held)
            if link is not None:
                held[obj] = link
        case ReleaseAction(release=obj):
            if obj not in names.objects:
                return []
            if obj not in held:
                holding = ", ".join(f"`{o}`" for o in sorted(held)) or "nothing"
                return [
                    Diagnostic(
                        codes.RELEASE_NOT_HELD,
                        Severity.ERROR,
                        f"object `{obj}` is released but not held",
                        load.span_of(("subtasks", index, "action", "release")),
                        f"held at this point: {holding}; grasp it first "
                        f"(`action: {{grasp: LINK, object: {obj}}}`)",
                    )
                ]
            del held[obj]
        case DockAction(dock=gripper):
            effector = resolve_effector(names.robot, gripper)
            if effector is not None and effector[1].gripper:
                docked[effector[1].tip] = index
        case GripperAction(gripper=gripper, command="open"):
            effector = resolve_effector(names.robot, gripper)
            if effector is not None:
                docked.pop(effector[1].tip, None)
            opened = {gripper, *(() if effector is None else (effector[1].tip,))}
            for obj in [o for o, link in held.items() if link in opened]:
                del held[obj]  # an opening hand lets go of what it held, as the robot does
    return []
