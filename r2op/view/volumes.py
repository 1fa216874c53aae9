"""Each subtask's constraint volumes, placed where they act, and its ACM changes in words.

The input is the compiled operation's data (:meth:`CompiledOperation.to_data`, which a run
log also stores as ``compiled.json``), so operations, plans and logs share this code. Per
motion subtask: every entry of its path stack and the goal entries of its goal stack (or of
each waypoint's), as :class:`~r2op.view.model.Volume` objects in their base frame:

- a position volume (box, sphere, cylinder, mesh) is centred on the target, in the target
  frame's axes (as the planner reads it, :mod:`r2op.plan.constraints`);
- an orientation tolerance becomes a cone per held axis of the target frame: rotations
  about the other two axes tilt that axis, so its half-angle is the larger of their two
  tolerances (an axis both of whose neighbours are free is not held: no cone);
- a fixed link is a marker at its pose.

A target ``captured at subtask start`` (fixed links, ``current``) is the frame's pose in its
base at the subtask's first sample of the :class:`~r2op.view.model.Timeline`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from viser.transforms import SO3

from r2op.robot.graph import WORLD
from r2op.view.model import FloatArray, SubtaskSpan, Timeline, Volume

CAPTURED = "captured at subtask start"
CONE_LENGTH = 0.12
"""How long an orientation cone is drawn [m]."""
FIXED_MARKER = 0.03
"""The radius of a fixed link's marker [m]."""


def _tolerance(value: Any) -> float:
    """A tolerance of compiled data: a number, or ``"inf"`` (JSON has no infinity)."""
    return math.inf if value in ("inf", math.inf) else float(value)


def _target(data: Mapping[str, Any]) -> FloatArray:
    """The 4 × 4 pose of a compiled ``{xyz, rpy | quat}`` target."""
    pose = np.eye(4)
    pose[:3, 3] = data["xyz"]
    if "quat" in data:
        pose[:3, :3] = SO3.from_quaternion_xyzw(np.asarray(data["quat"], dtype=float)).as_matrix()
    elif "rpy" in data:
        pose[:3, :3] = SO3.from_rpy_radians(*data["rpy"]).as_matrix()
    return pose


def _cones(tolerances: Sequence[float]) -> list[tuple[int, float]]:
    """``(axis, half-angle [rad])`` of each axis an orientation tolerance holds."""
    out = []
    for axis in range(3):
        others = [tolerances[k] for k in range(3) if k != axis]
        angle = max(others)
        if math.isfinite(angle) and angle < math.pi:
            out.append((axis, angle))
    return out


_AXIS_TO_Z = {
    0: SO3.from_rpy_radians(0.0, math.pi / 2, 0.0).as_matrix(),  # z onto x
    1: SO3.from_rpy_radians(-math.pi / 2, 0.0, 0.0).as_matrix(),  # z onto y
    2: np.eye(3),
}


def _label(entry: Mapping[str, Any]) -> str:
    base = entry["relative_to"]
    name = entry.get("name") or entry["origin"]
    return f"{name} {entry['frame']}" + ("" if base == WORLD else f" in {base}")


def entry_volumes(
    subtask: int,
    entry: Mapping[str, Any],
    timeline: Timeline,
    sample: int,
    folder: Path | None,
) -> tuple[list[Volume], str | None]:
    """The volumes of one compiled stack entry, and why it could not be drawn (its base
    or frame has no pose on the timeline, a mesh file cannot be read)."""
    frame, base, origin = str(entry["frame"]), str(entry["relative_to"]), str(entry["origin"])
    label = _label(entry)
    world_base = timeline.pose(base, sample)
    world_frame = timeline.pose(frame, sample)
    if world_base is None or world_frame is None:
        missing = base if world_base is None else frame
        return [], f"{label}: the frame {missing} is not known here"
    target = entry["target"]
    pose = np.linalg.inv(world_base) @ world_frame if target == CAPTURED else _target(target)
    out: list[Volume] = []
    if origin == "fixed":
        out.append(Volume(subtask, origin, label, frame, base, "fixed", (FIXED_MARKER,), pose))
        return out, None
    position = entry.get("position")
    if position is not None:
        ((kind, size),) = position.items()
        if kind == "sphere":
            out.append(Volume(subtask, origin, label, frame, base, "sphere", (float(size),), pose))
        elif kind == "box":
            dims = tuple(float(s) for s in size)
            out.append(Volume(subtask, origin, label, frame, base, "box", dims, pose))
        elif kind == "cylinder":
            dims = (float(size["radius"]), float(size["length"]))
            out.append(Volume(subtask, origin, label, frame, base, "cylinder", dims, pose))
        else:
            mesh = _mesh(size, folder)
            if mesh is None:
                return out, f"{label}: the mesh {size['file']} cannot be read here"
            vertices, triangles = mesh
            out.append(
                Volume(subtask, origin, label, frame, base, "mesh", (), pose, vertices, triangles)
            )
    orientation = entry.get("orientation")
    if orientation is not None:
        for axis, angle in _cones([_tolerance(t) for t in orientation]):
            cone = pose.copy()
            cone[:3, :3] = pose[:3, :3] @ _AXIS_TO_Z[axis]
            text = f"{label}: {'xyz'[axis]} axis within {angle:.4g} rad"
            size_ = (angle, CONE_LENGTH)
            out.append(Volume(subtask, origin, text, frame, base, "cone", size_, cone))
    return out, None


def _mesh(data: Mapping[str, Any], folder: Path | None) -> tuple[FloatArray, Any] | None:
    """A mesh volume's vertices [m] and triangles, read from its file (relative to the
    operation's ``folder``), or ``None`` when it cannot be read."""
    from r2op.errors import R2opError
    from r2op.robot.collision import Mesh

    if folder is None:
        return None
    scale = tuple(float(s) for s in data.get("scale", (1.0, 1.0, 1.0)))
    try:
        mesh = Mesh.from_file(folder / str(data["file"]), scale)  # type: ignore[arg-type]
    except (OSError, ValueError, R2opError):
        return None
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.triangles)


def _entries(subtask: Mapping[str, Any]) -> Iterable[Mapping[str, Any]]:
    """The path stack, then the goal entries of the goal stack or of each waypoint."""
    yield from subtask.get("path_stack", ())
    stacks = [w["goal_stack"] for w in subtask.get("waypoints", ())]
    for stack in stacks or [subtask.get("goal_stack", ())]:
        yield from (e for e in stack if e["origin"] == "goal")


def subtask_volumes(
    compiled: Mapping[str, Any],
    spans: Sequence[SubtaskSpan],
    timeline: Timeline,
    folder: Path | None,
) -> tuple[list[Volume], list[str]]:
    """Every volume of every subtask on the timeline (``compiled`` is
    :meth:`CompiledOperation.to_data`), and what could not be drawn."""
    by_index = {int(s["index"]): s for s in compiled["subtasks"]}
    volumes: list[Volume] = []
    missing: list[str] = []
    for span in spans:
        data = by_index.get(span.index)
        if data is None:
            continue
        sample = timeline.sample(span.start)
        for entry in _entries(data):
            found, why = entry_volumes(span.index, entry, timeline, sample, folder)
            volumes += found
            if why is not None:
                missing.append(f"{span.name}: {why}")
    return volumes, missing


def acm_changes(compiled: Mapping[str, Any]) -> dict[int, tuple[str, ...]]:
    """Per subtask index, the ACM changes in force, in words: ``allow a ↔ b (why)``."""
    return {
        int(s["index"]): tuple(f"{verdict} {a} ↔ {b} ({why})" for verdict, a, b, why in s["acm"])
        for s in compiled["subtasks"]
    }


def key_frames(compiled: Mapping[str, Any]) -> tuple[str, ...]:
    """The frames the compiled operation constrains or is relative to, and its roots."""
    names: dict[str, None] = {}
    for subtask in compiled["subtasks"]:
        root = subtask.get("root")
        if root is not None:
            names[str(root["frame"])] = None
        for entry in _entries(subtask):
            names[str(entry["frame"])] = None
            names[str(entry["relative_to"])] = None
    names.pop(WORLD, None)
    return tuple(names)
