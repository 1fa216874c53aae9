"""Where things are in the world at the start of a subtask (``r2op where``).

For the first subtask that is the operation's start state (:func:`r2op.scene.world.initial_state`,
through :meth:`SubtaskPlanner.initial_state`). For a later one it is the state the plan
reaches before it: the earlier subtasks are planned, each from the previous plan's end, with
grasps and releases applied, exactly as ``r2op plan`` chains them (both through
:func:`r2op.plan.operation.plan_chain`). That is the *planned* state; a run starts each
subtask from the *measured* one, which the drift of the ARGOS gimbal moves by a few
millimetres.

The robot's key frames are its base (the link carrying the floating joint), its torso, the
ARGOS frame, every end effector's tip, and the frames the subtask itself names: its fixed
links, the frames its path and goal constrain, the robot frames they are relative to, and the
link an action moves or closes. The scene's are every object's origin and every frame it
defines; a held object moves with the link holding it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from r2op.analysis.sequencing import resolve_effector
from r2op.compile.compiler import CompiledOperation, CompiledSubtask, StackEntry
from r2op.language.load import LoadResult
from r2op.language.models import DockAction, GraspAction, GripperAction
from r2op.plan.operation import SubtaskPlan, SubtaskPlanner, plan_chain
from r2op.robot.model import Robot
from r2op.scene.world import WorldState

FloatArray = npt.NDArray[np.float64]

__all__ = ["Place", "Where", "where"]


@dataclass(frozen=True)
class Place:
    """A frame's pose in the world.

    Attributes:
        name: the frame (a robot frame, an object, or ``object/frame``).
        pose: ``T_world_frame`` (4 × 4).
        roles: why it is listed (robot frames): ``base``, ``torso``, ``argos``, ``tip of
            <end effector>``, ``fixed``, ``path``, ``goal``, ``reference``, ``action``.
        held_by: the robot link holding it (scene frames of a held object).
    """

    name: str
    pose: FloatArray
    roles: tuple[str, ...] = ()
    held_by: str | None = None

    @property
    def xyz(self) -> tuple[float, float, float]:
        """Position [m]."""
        x, y, z = (float(v) for v in self.pose[:3, 3])
        return x, y, z

    @property
    def rpy(self) -> tuple[float, float, float]:
        """Orientation as the language's ``rpy`` [rad]: roll, pitch, yaw about the fixed X,
        Y, Z axes."""
        r, p, y = (float(v) for v in pin.rpy.matrixToRpy(np.array(self.pose[:3, :3])))
        return r, p, y

    @property
    def rpy_deg(self) -> tuple[float, float, float]:
        """:attr:`rpy` in degrees (the language's ``rpy_deg``)."""
        r, p, y = (math.degrees(v) for v in self.rpy)
        return r, p, y

    @property
    def quat(self) -> tuple[float, float, float, float]:
        """Orientation as a unit quaternion ``[x, y, z, w]`` (the language's ``quat``)."""
        q = pin.Quaternion(np.array(self.pose[:3, :3])).normalized()
        return float(q.x), float(q.y), float(q.z), float(q.w)


@dataclass(frozen=True)
class Where:
    """The world at the start of one subtask.

    Attributes:
        subtask: the subtask.
        planned: the plans of the subtasks before it (none for the first), in order.
        failure: the earlier subtask that could not be planned (then nothing is placed).
        robot: the robot's key frames.
        scene: every object and object frame.
    """

    subtask: CompiledSubtask
    planned: tuple[SubtaskPlan, ...]
    failure: SubtaskPlan | None
    robot: tuple[Place, ...]
    scene: tuple[Place, ...]


def _stacks(subtask: CompiledSubtask) -> Iterable[StackEntry]:
    yield from subtask.goal_stack
    for step in subtask.waypoints:
        yield from step.goal_stack


def key_frames(robot: Robot, subtask: CompiledSubtask) -> dict[str, list[str]]:
    """The robot frames :func:`where` lists, in order, each with its roles."""
    frames = set(robot.frame_names)
    out: dict[str, list[str]] = {}

    def add(name: str, role: str) -> None:
        if name in frames:
            roles = out.setdefault(name, [])
            if role not in roles:
                roles.append(role)

    description = robot.folder.description
    add(description.base, "base")
    add(robot.folder.torso, "torso")
    if description.argos is not None:
        add(description.argos.frame, "argos")
    for name, effector in description.end_effectors.items():
        add(effector.tip, f"tip of {name}")
    for item in _stacks(subtask):
        entry = item.entry
        add(entry.frame, "fixed" if entry.origin == "fixed" else entry.origin)
        if entry.relative:
            add(entry.base, "reference")
    match subtask.action:  # a release names its object, not a link
        case DockAction(dock=link) | GraspAction(grasp=link) | GripperAction(gripper=link):
            acting = resolve_effector(robot.folder, link)
            add(acting[1].tip if acting is not None else link, "action")
    return out


def where(
    compiled: CompiledOperation,
    load: LoadResult,
    robot: Robot,
    name: str | None = None,
    *,
    seed: int | None = None,
    progress: Callable[[CompiledSubtask, SubtaskPlan | None], None] | None = None,
) -> Where:
    """The world at the start of subtask ``name`` (the first when None).

    Args:
        compiled: the compiled operation.
        load: the loaded operation (for its objects).
        robot: the robot model.
        name: the subtask (KeyError when absent).
        seed: one planner seed for every subtask instead of the operation's.
        progress: called before (with ``None``) and after planning each earlier subtask.
    """
    subtask = compiled.subtasks[0] if name is None else compiled.subtask(name)
    planner = SubtaskPlanner(compiled, robot, seed=seed)
    state = planner.initial_state(load)
    planned: list[SubtaskPlan] = []
    for result, after in plan_chain(planner, compiled.subtasks[: subtask.index], state, progress):
        planned.append(result)
        if result.outcome == "failed":
            return Where(subtask, tuple(planned), result, (), ())
        state = after
    return Where(subtask, tuple(planned), None, *_places(robot, subtask, state, planner))


def _places(
    robot: Robot, subtask: CompiledSubtask, state: WorldState, planner: SubtaskPlanner
) -> tuple[tuple[Place, ...], tuple[Place, ...]]:
    kin = planner.kin
    kin.update(state.q)
    robot_places = tuple(
        Place(frame, np.array(kin.pose(frame)), tuple(roles))
        for frame, roles in key_frames(robot, subtask).items()
    )
    scene: list[Place] = []
    for obj_name, obj in state.objects.items():
        held = state.held.get(obj_name)
        holder = None if held is None else held.link
        scene.append(Place(obj_name, state.world_pose(obj_name, kin), held_by=holder))
        for frame in obj.frames:
            full = f"{obj_name}/{frame}"
            scene.append(Place(full, state.world_pose(full, kin), held_by=holder))
    return robot_places, tuple(scene)


# ---------------------------------------------------------------------------------- output


def _numbers(values: Iterable[float], digits: int, *, angle: bool = False) -> str:
    """Fixed-width numbers with a sign, never ``-0.000``; an angle of -180° is +180°."""
    out = []
    for value in values:
        rounded = round(value, digits) + 0.0
        if angle and rounded == -180.0:
            rounded = 180.0
        out.append(f"{rounded:+.{digits}f}".rjust(6))
    return " ".join(out)


def _xyz(place: Place) -> str:
    return _numbers(place.xyz, 3)


def _rpy_deg(place: Place) -> str:
    return _numbers(place.rpy_deg, 1, angle=True)


def heading(compiled: CompiledOperation, result: Where) -> str:
    """What the positions are: at which subtask's start, and from which state."""
    subtask = result.subtask
    total = len(compiled.subtasks)
    at = f"{compiled.name}: at the start of subtask {subtask.index + 1}/{total} {subtask.name!r}"
    if not result.planned:
        return f"{at}, the operation's start state"
    names = ", ".join(repr(p.name) for p in result.planned)
    return (
        f"{at}, where the plan of the subtasks before it ends ({names} planned, each from "
        "the previous plan's end; a run starts from the measured state)"
    )


def where_tables(result: Where, *, compact: bool = False) -> list[object]:
    """The robot's key frames and the scene's frames, each with its world position [m]
    and orientation (roll, pitch, yaw [°]), and a robot frame's roles or the link holding an
    object. Below :data:`r2op.run.render.WIDE` columns (``compact``) the roles are a table
    of their own and the holders a line under the scene's table."""
    from rich.table import Table
    from rich.text import Text

    from r2op.tables import add_column

    tables: list[object] = []
    for title, places in (("robot", result.robot), ("scene", result.scene)):
        table = Table(title=f"{title} frames in the world", title_justify="left")
        names = [p.name for p in places]
        notes = [", ".join(p.roles) if title == "robot" else p.held_by or "" for p in places]
        positions = [_xyz(p) for p in places]
        angles = [_rpy_deg(p) for p in places]
        add_column(table, "frame", names, name=True)
        add_column(table, "x y z", positions, unit="m")
        add_column(table, "roll pitch yaw", angles, unit="°")
        column = not compact and any(notes)
        if column:
            table.add_column("roles" if title == "robot" else "held by", min_width=8)
        for name, position, angle, note in zip(names, positions, angles, notes, strict=True):
            table.add_row(Text(name), position, angle, *([Text(note)] if column else []))
        tables.append(table)
        if not compact or not any(notes):
            continue
        if title == "robot":
            roles = Table(title="robot frames' roles", title_justify="left")
            add_column(roles, "frame", names, name=True)
            roles.add_column("roles", min_width=8)
            for name, note in zip(names, notes, strict=True):
                roles.add_row(Text(name), Text(note))
            tables.append(roles)
        else:
            held = dict.fromkeys((p.name.partition("/")[0], p.held_by) for p in places if p.held_by)
            tables.append(
                Text("held: " + ", ".join(f"{o} (and its frames) by {link}" for o, link in held))
            )
    return tables


def where_data(compiled: CompiledOperation, result: Where) -> dict[str, object]:
    """``r2op where --format json``: positions [m], ``rpy`` [rad], ``rpy_deg`` [°] and
    ``quat`` [x, y, z, w] in the world, per frame."""

    def place(p: Place) -> dict[str, object]:
        entry: dict[str, object] = {"name": p.name}
        entry.update(xyz=list(p.xyz), rpy=list(p.rpy), rpy_deg=list(p.rpy_deg))
        entry["quat"] = list(p.quat)
        return entry

    return {
        "version": 1,
        "operation": compiled.name,
        "file": compiled.file,
        "robot": compiled.robot.name,
        "subtask": {
            "name": result.subtask.name,
            "index": result.subtask.index,
            "number": result.subtask.index + 1,
        },
        "state": "planned" if result.planned else "start",
        "planned": [p.name for p in result.planned],
        "robot_frames": [{**place(p), "roles": list(p.roles)} for p in result.robot],
        "scene_frames": [
            {
                **place(p),
                "object": p.name.partition("/")[0],
                "frame": p.name.partition("/")[2] or None,
                "held_by": p.held_by,
            }
            for p in result.scene
        ],
    }
