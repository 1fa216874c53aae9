"""The planner's compiled kernel, from Python: robot trees and constraints in its terms.

``r2op.plan._kernel`` (C++ in ``kernel/``, built when the package is installed) evaluates
kinematics, pose constraints and the hierarchical projection in the ambient coordinates ``x``
of :class:`r2op.plan.space.AmbientSpace`, about 10–20× faster than the same maths in numpy
(``benchmarks/projection.py``). :mod:`r2op.plan.constraints` stays the reference statement of
that maths; the tests check the kernel against it (values and Jacobians) and against finite
differences.
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from r2op.plan._kernel import (
    Constraint,
    ProjectionOptions,
    ProjectionResult,
    Space,
    Stack,
    Tree,
    hierarchical_dls,
)
from r2op.plan.constraints import PoseConstraint
from r2op.robot.model import Robot

FloatArray = npt.NDArray[np.float64]

_KINDS = {"JointModelFreeFlyer": 1}
_REVOLUTE = {"JointModelRX": (1, 0, 0), "JointModelRY": (0, 1, 0), "JointModelRZ": (0, 0, 1)}
_PRISMATIC = {"JointModelPX": (1, 0, 0), "JointModelPY": (0, 1, 0), "JointModelPZ": (0, 0, 1)}
_VOLUMES = {None: 0, "box": 1, "sphere": 2, "cylinder": 3, "mesh": 4}
_trees: weakref.WeakKeyDictionary[Robot, Tree] = weakref.WeakKeyDictionary()

__all__ = [
    "Constraint",
    "ProjectionOptions",
    "ProjectionResult",
    "Space",
    "Stack",
    "Tree",
    "constraint",
    "hierarchical_dls",
    "space",
    "tree",
]


def tree(robot: Robot) -> Tree:
    """The kernel's copy of ``robot``'s kinematic tree (built once per robot).

    Raises:
        ValueError: for a joint type the kernel does not model (it models a free-flyer
            root, and revolute and prismatic joints about any axis).
    """
    cached = _trees.get(robot)
    if cached is not None:
        return cached
    model = robot.model
    parents, kinds, axes, placements, iq, iv = [], [], [], [], [], []
    for j in range(model.njoints):
        joint = model.joints[j]
        name = joint.shortname() if j else "universe"
        axis: tuple[float, ...] = (0.0, 0.0, 0.0)
        if j == 0:
            kind = 0
        elif name in _KINDS:
            kind = _KINDS[name]
        elif name in _REVOLUTE or name == "JointModelRevoluteUnaligned":
            kind, axis = 2, _REVOLUTE.get(name) or tuple(joint.extract().axis)
        elif name in _PRISMATIC or name == "JointModelPrismaticUnaligned":
            kind, axis = 3, _PRISMATIC.get(name) or tuple(joint.extract().axis)
        else:
            raise ValueError(f"joint {model.names[j]} is a {name}, which r2op cannot plan for")
        parents.append(int(model.parents[j]))
        kinds.append(kind)
        axes.append(np.array(axis, dtype=float))
        placements.append(np.array(model.jointPlacements[j].homogeneous))
        iq.append(int(model.idx_qs[j]) if j else -1)
        iv.append(int(model.idx_vs[j]) if j else -1)
    frame_joints = [int(f.parentJoint) for f in model.frames]
    frame_placements = [np.array(f.placement.homogeneous) for f in model.frames]
    built = Tree(
        parents,
        kinds,
        axes,
        placements,
        iq,
        iv,
        frame_joints,
        frame_placements,
        int(model.nq),
        int(model.nv),
    )
    _trees[robot] = built
    return built


def constraint(robot: Robot, c: PoseConstraint) -> Constraint:
    """``c`` in the kernel's terms (frame ids of ``robot``; raises ``FrameNotFound``)."""
    volume = c.position
    kind = None if volume is None else volume.kind
    half = np.zeros(3)
    radius = half_length = 0.0
    vertices: Sequence[FloatArray] = []
    triangles: Sequence[npt.NDArray[np.int32]] = []
    if volume is not None:
        if volume.kind == "box":
            assert volume.box is not None
            half = np.array(volume.box, dtype=float) / 2
        elif volume.kind in ("sphere", "cylinder"):
            assert volume.radius is not None
            radius = float(volume.radius)
            half_length = 0.0 if volume.length is None else float(volume.length) / 2
        else:
            assert volume.vertices is not None and volume.triangles is not None
            vertices = list(np.asarray(volume.vertices, dtype=float))
            triangles = list(np.asarray(volume.triangles, dtype=np.int32))
    frame = -1 if c.frame.link is None else robot.frame_id(c.frame.link)
    base = -1 if c.base.link is None else robot.frame_id(c.base.link)
    orientation = None if c.orientation is None else np.asarray(c.orientation, dtype=float)
    return Constraint(
        frame,
        np.asarray(c.frame.offset, dtype=float),
        base,
        np.asarray(c.base.offset, dtype=float),
        np.asarray(c.target, dtype=float),
        _VOLUMES[kind],
        half,
        radius,
        half_length,
        vertices,
        triangles,
        orientation,
    )


def space(robot: Robot, start: FloatArray, joint_q: Sequence[int], floating_base: bool) -> Space:
    """The kernel's ambient space: ``start`` (nq,), moving joints by q index, the base."""
    return Space(tree(robot), np.asarray(start, dtype=float), list(joint_q), floating_base)
