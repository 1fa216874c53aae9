"""Which frame roots a subtask, and which joints move in it.

The root frame is the frame a subtask's motion is planned from (Baker et al., Sec. IV-A: "the
constrained frame becomes the root frame of the kinematic tree"):

* When every frame a goal moves lies strictly inside the torso's subtree (hands, arms), and
  every robot frame a goal is relative to lies in that subtree too (the torso, a palm), the
  torso roots the motion: only the joints between it and the constrained upper-body frames
  move (the goal's, and every other upper-body frame a constraint names, such as the other
  palm of a bimanual hold), so whatever holds the robot (fixed grippers, and the path
  constraints on the lower body) stays as it was. A goal relative to a frame outside it (a
  palm in a foot's frame) relates the two ends of the body: the legs move too.
* Otherwise the root is the tightly held frame (normally a fixed gripper) nearest the torso,
  and every joint on the paths from it to the constrained frames moves, together with the
  floating base (which follows from the root being held).
* With nothing held, a free-floating robot is rooted at its torso with the floating base
  free; any other robot cannot move such a subtask (the validator reports it).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Literal

from r2op.robot.graph import KinematicGraph

RootReason = Literal["upper-body", "held", "free-floating", "ungrounded"]


@dataclass(frozen=True)
class RootChoice:
    """The root of a subtask and what moves.

    Attributes:
        root: the root frame.
        reason: why (see the module docstring); ``ungrounded`` means no valid choice.
        joints: the moving joints, in graph order from the root.
        floating_base: the free-flyer base moves.
    """

    root: str
    reason: RootReason
    joints: tuple[str, ...]
    floating_base: bool


def choose_root(
    graph: KinematicGraph,
    torso: str,
    *,
    moved: Sequence[str],
    constrained: Iterable[str],
    held: Sequence[str],
    spanned: Iterable[str] = (),
    free_floating: bool = False,
) -> RootChoice:
    """Choose the root frame and the moving joints of one subtask.

    Args:
        graph: the robot's kinematic graph (robot frames only).
        torso: the frame that roots upper-body motions.
        moved: robot frames the subtask's goal moves (goal constraints' constrained frames,
            the child links of a joint-space or named-pose goal's joints), in source order.
        constrained: every robot frame of the subtask's constraints (path, goal, fixed).
        held: frames of tight global constraints (fixed links), in source order.
        spanned: robot frames the goal constraints are relative to.
        free_floating: the robot may move with nothing held.

    The choice depends on the graph and the arguments only, so it is memoised in the graph
    (:meth:`KinematicGraph.cached`, until the graph changes): the subtasks of an operation
    repeat a few stances.
    """
    moved, constrained, held = tuple(moved), tuple(constrained), tuple(held)
    spanned = frozenset(spanned)  # only tested for membership
    key = ("choose_root", torso, moved, constrained, held, spanned, free_floating)
    return graph.cached(
        key, lambda: _choose(graph, torso, moved, constrained, held, spanned, free_floating)
    )


def _choose(
    graph: KinematicGraph,
    torso: str,
    moved: tuple[str, ...],
    constrained: tuple[str, ...],
    held: tuple[str, ...],
    spanned: frozenset[str],
    free_floating: bool,
) -> RootChoice:
    subtree = graph.subtree_set(torso)
    if (
        moved
        and all(f != torso and f in subtree for f in moved)
        and all(f in subtree for f in spanned)
    ):
        targets = [*moved, *(f for f in constrained if f != torso and f in subtree)]
        return RootChoice(torso, "upper-body", _joints_towards(graph, torso, targets), False)
    if held:
        distance = graph.distances(torso)
        root = min(held, key=lambda frame: (distance.get(frame, 1 << 30), held.index(frame)))
        targets = [f for f in (*moved, *constrained, *held) if f != root]
        return RootChoice(root, "held", _joints_towards(graph, root, targets), True)
    reason: RootReason = "free-floating" if free_floating else "ungrounded"
    targets = [*moved, *constrained]
    return RootChoice(torso, reason, _joints_towards(graph, torso, targets), free_floating)


def _joints_towards(graph: KinematicGraph, root: str, frames: Iterable[str]) -> tuple[str, ...]:
    """Moving joints on the paths from ``root`` to each frame, each once, in path order."""
    joints: dict[str, None] = {}
    for frame in frames:
        for joint in graph.moving_joints_between(root, frame):
            joints.setdefault(joint, None)
    return tuple(joints)
