"""From compiled stacks to the planner's constraints, in the world as it is now.

A compiled stack names frames and holds ``current`` targets; the planner needs numbers.
Resolving a :class:`~r2op.compile.compiler.StackEntry` against a
:class:`~r2op.scene.world.WorldState` gives a :class:`~r2op.plan.constraints.PoseConstraint`:

* robot links stay links; a held object (or a frame on it) becomes its holding link with the
  object's offset; ``world``, a free object or a frame on one becomes a fixed world pose;
* a ``current`` target (every fixed link) is captured from the state: ``T_base_frame`` now —
  this is why the runner resolves each subtask from the *measured* state, so fixed links and
  the ARGOS constraint follow the robot's drift;
* volumes and tolerances are converted as they are (metres, radians).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from r2op.compile.compiler import StackEntry
from r2op.language import models as spec
from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume
from r2op.robot.collision import Mesh
from r2op.robot.graph import WORLD
from r2op.robot.kinematics import Kinematics
from r2op.scene.world import WorldState, pose_matrix


def frame_ref(name: str, state: WorldState, kin: Kinematics) -> FrameRef:
    """The planner's reference to frame ``name`` in ``state``."""
    if name in kin.robot.frame_names:
        return FrameRef(name)
    link, offset = state.link_and_offset(name)
    return FrameRef(link, offset) if link is not None else FrameRef.world(offset)


def volume(position: spec.Volume, folder: Path) -> PositionVolume:
    """The planner's position volume of a language volume (mesh files relative to ``folder``)."""
    if isinstance(position, spec.BoxVolume):
        return PositionVolume.of_box(tuple(position.box))  # type: ignore[arg-type]
    if isinstance(position, spec.SphereVolume):
        return PositionVolume.of_sphere(position.sphere)
    if isinstance(position, spec.CylinderVolume):
        return PositionVolume.of_cylinder(position.cylinder.radius, position.cylinder.length)
    mesh = Mesh.from_file(folder / position.mesh.file, position.mesh.scale)
    return PositionVolume.of_mesh(mesh.vertices, mesh.triangles)


def _pose_of(ref: FrameRef, kin: Kinematics) -> np.ndarray:
    if ref.link is None:
        return np.asarray(ref.offset)
    return kin.pose(ref.link) @ ref.offset


def resolve(entry: StackEntry, state: WorldState, kin: Kinematics, folder: Path) -> PoseConstraint:
    """The planner's constraint for one stack entry; ``kin`` must be updated at ``state.q``."""
    e = entry.entry
    frame = frame_ref(e.frame, state, kin)
    base = frame_ref(e.base, state, kin)
    if e.target == "current":
        target = np.linalg.inv(_pose_of(base, kin)) @ _pose_of(frame, kin)
    else:
        target = pose_matrix(e.target)
    return PoseConstraint(
        name=e.name or f"{e.origin} {e.frame}" + ("" if e.base == WORLD else f" in {e.base}"),
        frame=frame,
        base=base,
        target=target,
        position=None if e.position is None else volume(e.position, folder),
        orientation=None if e.orientation is None else np.array(e.orientation, dtype=float),
    )


def resolve_stack(
    stack: Sequence[StackEntry], state: WorldState, kin: Kinematics, folder: Path
) -> tuple[tuple[PoseConstraint, ...], tuple[PoseConstraint, ...]]:
    """``(globals, relatives)`` of a sorted stack, each in stack order."""
    resolved = [(item.kind, resolve(item, state, kin, folder)) for item in stack]
    globals_ = tuple(c for kind, c in resolved if kind == "global")
    relatives = tuple(c for kind, c in resolved if kind == "relative")
    return globals_, relatives
