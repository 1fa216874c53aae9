"""A MoveIt MotionPlanRequest, in robowflex's YAML, as an r2op operation of one motion.

The mapping (docs/cli.md has the table):

* ``start_state``: ``joint_state`` names and positions become ``start.joints`` (the robot's
  moving joints; the others are left out with a warning); the transform of the virtual joint
  in ``multi_dof_joint_state`` places MoveIt's root link in the world, and r2op's root link
  sits under it as :mod:`r2op.importers.anchor` finds: that pose is ``start.base``.
* ``goal_constraints[0]`` becomes the subtask's ``goal``, ``path_constraints`` its ``path``:
  a position constraint's first region primitive (sphere, box, cylinder at its primitive
  pose) and an orientation constraint (quaternion, absolute per-axis tolerances, in the
  target's axes as in MoveIt) on the same link and frame make one r2op constraint;
  ``header.frame_id`` becomes ``relative_to`` (empty or ``world``: the world). Goal joint
  constraints become a joint-space goal.
* A link the path holds in the world (position region and full orientation, satisfied at the
  start) becomes a ``fixed`` link, held within the region's margin about its start pose, so
  that every pose it may take lies inside the request's bounds (r2op roots a motion at a
  fixed link).
* ``allowed_planning_time`` → ``defaults.planner.time_limit``, ``num_planning_attempts`` →
  ``attempts``, ``workspace_parameters`` → ``defaults.workspace`` about a world frame at the
  box's centre; ``group_name`` is matched to a group of the robot and checked against the
  joints r2op will move.
* Link pairs in contact at the start in r2op's collision model are allowed (``acm``).

Every field that is not translated, or only approximately, is a warning naming its path; a
file that is not YAML or not a request, or a field of the wrong type, is an error and gives
no operation. Lengths are in metres, angles in radians, poses 4 × 4 matrices.
"""

from __future__ import annotations

import hashlib
import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final, Literal

import numpy as np
import numpy.typing as npt
import pinocchio as pin

import r2op
from r2op import codes
from r2op.analysis.root import RootChoice, choose_root
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.errors import did_you_mean
from r2op.importers.anchor import Anchor, anchor_for
from r2op.importers.bounds import (
    Bound,
    Region,
    constraints_of,
    is_identity,
    pose_of,
    quaternion,
    rotation_matrix,
)
from r2op.importers.emit import operation_yaml
from r2op.importers.fields import MalformedError, Reader, Record, dotted
from r2op.language.source import SourceTree, parse_yaml
from r2op.robot.collision import CollisionWorld
from r2op.robot.graph import WORLD
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot

if TYPE_CHECKING:
    from r2op.check.validate import ValidationReport

__all__ = ["ImportResult", "import_request", "import_text"]

FloatArray = npt.NDArray[np.float64]
WORLD_NAMES: Final = frozenset({"", "world", "/world"})
"""Frame ids of MoveIt's planning frame (robowflex writes ``world`` when none is given)."""
SUBTASK: Final = "motion"
WORKSPACE_FRAME: Final = "request_workspace"
"""The world frame (an object with only a pose) the imported workspace is centred on."""
REQUEST_FIELDS: Final = (
    "workspace_parameters",
    "start_state",
    "goal_constraints",
    "path_constraints",
    "trajectory_constraints",
    "reference_trajectories",
    "pipeline_id",
    "planner_id",
    "group_name",
    "num_planning_attempts",
    "allowed_planning_time",
    "max_velocity_scaling_factor",
    "max_acceleration_scaling_factor",
    "cartesian_speed_end_effector_link",
    "max_cartesian_speed",
)
"""The fields of moveit_msgs/MotionPlanRequest (ROS 1 and 2)."""
REASONS: Final[dict[str, str]] = {
    "visibility_constraints": "r2op has no visibility constraints",
    "trajectory_constraints": "r2op has no trajectory constraints (give one subtask per "
    "waypoint instead)",
    "reference_trajectories": "r2op plans without a reference trajectory",
    "pipeline_id": "r2op has one planning pipeline",
    "cartesian_speed_end_effector_link": "r2op's speeds are the robot's joint limits",
    "max_cartesian_speed": "r2op's speeds are the robot's joint limits",
    "attached_collision_objects": "attach objects with a scene object and a `grasp` action",
    "meshes": "r2op's mesh volumes are files: write the mesh as STL and use "
    "`position: {mesh: {file: ...}}`",
    "mesh_poses": "r2op's mesh volumes are files",
    "weight": "r2op does not weigh constraints: each one holds",
    "parameterization": "r2op bounds the rotation about each axis of the target",
}
"""Why a field is not translated, by its key (other fields: not a field r2op translates)."""
PI_FREE: Final = math.pi
"""An orientation tolerance of π or more leaves that axis free (``.inf``)."""
MARGIN_STEP: Final = 1e-6
"""Held-link tolerances are rounded down to this step [m, rad]."""


@dataclass(frozen=True)
class ImportResult:
    """What importing one request gave.

    Attributes:
        file: the request as named (diagnostics use this name).
        text: the operation's YAML, or None when the request could not be translated.
        operation: the operation as data (what ``text`` holds), or None.
        diagnostics: errors, warnings and notes, sorted.
        source: the request's located tree, when it parsed.
    """

    file: str
    text: str | None
    operation: dict[str, Any] | None
    diagnostics: tuple[Diagnostic, ...]
    source: SourceTree | None = None

    def report(self) -> ValidationReport:
        """The diagnostics as a validation report, for :func:`r2op.check.render.render`."""
        from r2op.check.validate import ValidationReport
        from r2op.language.load import LoadResult

        load = LoadResult(None, list(self.diagnostics), self.source)
        return ValidationReport(self.file, self.diagnostics, load)


def import_request(
    path: Path, *, robot: str = "r2c6", urdf: Path | None = None, file: str | None = None
) -> ImportResult:
    """Import the request file at ``path`` for robot ``robot`` (a name or folder).

    Args:
        path: the request (robowflex's YAML of a MotionPlanRequest).
        robot: the r2op robot the operation is for; written into the operation as given.
        urdf: MoveIt's URDF of the robot, which places r2op's root link under the frame
            the virtual joint moves (see :mod:`r2op.importers.anchor`).
        file: the name diagnostics use (``str(path)`` when None).

    Raises:
        RobotNotFound, RobotDescriptionError, AnchorError: the robot or URDF cannot be used.
    """
    model = Robot.load(robot)
    anchor = anchor_for(model.name, model.description.base, urdf)
    data = path.read_bytes()
    return import_text(data, file or str(path), model, anchor, robot=robot)


def import_text(
    data: str | bytes,
    file: str,
    model: Robot,
    anchor: Anchor | None = None,
    *,
    robot: str | None = None,
) -> ImportResult:
    """Import a request given as text (see :func:`import_request`).

    Args:
        data: the request's YAML.
        file: the request's name (diagnostics, the operation's name and header).
        model: the robot.
        anchor: where r2op's root link sits under MoveIt's root link (the robot's own
            anchor when None).
        robot: the robot as the operation names it (``model.name`` when None).
    """
    parsed = parse_yaml(data, file)
    tree = parsed.tree
    errors = [d for d in parsed.diagnostics if d.severity is Severity.ERROR]
    if tree is None or errors:
        found = tuple(sorted(_as_request_error(d) for d in parsed.diagnostics))
        return ImportResult(file, None, None, found, tree)
    reader = Reader(file)
    root = reader.record(tree.root)
    if not any(root.node.get(key) is not None for key in REQUEST_FIELDS):
        diagnostic = Diagnostic(
            codes.NOT_A_REQUEST,
            Severity.ERROR,
            "not a MotionPlanRequest: none of its fields (start_state, goal_constraints, "
            "path_constraints, group_name, …) is here",
            Span.point(file, 1, 1),
            "a robowflex request is written by robowflex's IO::toYAMLFile(MotionPlanRequest)",
        )
        return ImportResult(file, None, None, (diagnostic,), tree)
    anchor = anchor or anchor_for(model.name, model.description.base)
    digest = hashlib.sha256(data if isinstance(data, bytes) else data.encode()).hexdigest()
    translation = _Translation(reader, model, anchor, robot or model.name)
    try:
        operation, header = translation.run(root, file, digest)
    except MalformedError as error:
        found = tuple(sorted((*reader.diagnostics, error.diagnostic)))
        return ImportResult(file, None, None, found, tree)
    text = operation_yaml(operation, header)
    return ImportResult(file, text, operation, tuple(sorted(reader.diagnostics)), tree)


def _as_request_error(d: Diagnostic) -> Diagnostic:
    """A YAML reader's diagnostic, with the hint of a request instead of an operation's."""
    hint = None if d.hint and "version: 1" in d.hint else d.hint
    return Diagnostic(d.code, d.severity, d.message, d.span, hint)


# --- geometry ---------------------------------------------------------------------------------


def _unit_quat(
    q: Sequence[float], reader: Reader, span: Span, where: str, warn: bool = True
) -> list[float]:
    """``q`` ([x, y, z, w]) normalised; a zero quaternion is the identity (a warning when
    ``warn``), as MoveIt takes it; a norm far from 1 is a warning."""
    norm = math.hypot(*q)
    if norm < 1e-9:
        if warn:
            reader.add(
                codes.NOT_TRANSLATED,
                f"{where}: a zero quaternion, taken as the identity rotation",
                span,
            )
        return [0.0, 0.0, 0.0, 1.0]
    if abs(norm - 1.0) <= 1e-12:
        return [float(v) for v in q]  # the request's figures, as written
    if abs(norm - 1.0) > 1e-3:
        reader.add(
            codes.NOT_TRANSLATED,
            f"{where}: a quaternion of norm {norm:.4g}, normalised",
            span,
        )
    return [float(v) / norm for v in q]


def _round_down(value: float) -> float:
    return math.floor(value / MARGIN_STEP) * MARGIN_STEP


# --- the translation --------------------------------------------------------------------------


@dataclass
class _TranslatedMotion:
    """The translated parts of the request's motion."""

    path: list[Bound] = field(default_factory=list)
    goal: list[Bound] = field(default_factory=list)
    goal_joints: dict[str, float] = field(default_factory=dict)
    goal_name: str | None = None


class _Translation:
    """One request being translated (see the module docstring)."""

    def __init__(self, reader: Reader, model: Robot, anchor: Anchor, robot: str) -> None:
        self.reader = reader
        self.model = model
        self.folder = model.folder
        self.anchor = anchor
        self.robot = robot
        self.moving = set(model.joint_names)
        self.fixed_joints = {j.name for j in self.folder.tree.joints if not j.moves}

    # -- messages

    def warn(
        self, message: str, span: Span, hint: str | None = None, code: str = codes.NOT_TRANSLATED
    ) -> None:
        self.reader.add(code, message, span, hint)

    def note(self, message: str, span: Span | None) -> None:
        self.reader.add(codes.TRANSLATED_AS, message, span, severity=Severity.INFO)

    # -- the whole request

    def run(self, root: Record, file: str, digest: str) -> tuple[dict[str, Any], list[str]]:
        start_rec = root.record("start_state")
        joints, base = self.start(start_rec)
        q = self.model.configuration(joints, pin.SE3(base))
        kin = Kinematics(self.model)
        kin.update(q)
        motion = _TranslatedMotion()
        goals = root.records("goal_constraints")
        if not goals:
            span = root.key_span("goal_constraints")
            raise self.reader.malformed(
                ("goal_constraints",), span, "a request needs at least one goal"
            )
        for extra in goals[1:]:
            self.warn(
                f"{extra.where()}: not translated: MoveIt reaches any one of its goals, "
                "r2op the one it is given (goal_constraints[0]); import the others separately",
                extra.place,
            )
        goal_rec = goals[0]
        motion.goal, motion.goal_joints = self.constraints(goal_rec, goal=True)
        motion.goal_name = goal_rec.text("name")
        if not motion.goal and not motion.goal_joints:
            raise self.reader.malformed(
                goal_rec.path, goal_rec.place, "nothing of the goal can be translated"
            )
        path_rec = root.record("path_constraints")
        if path_rec is not None:
            motion.path, _ = self.constraints(path_rec, goal=False)
        fixed, tolerance, motion.path = self.held(motion.path, kin)
        planner = self.planner(root)
        workspace = self.workspace(root.record("workspace_parameters"))
        allow = self.start_collisions(q, start_rec.place if start_rec else None)
        group = self.group(root)
        root_choice = self.check_motion(motion, fixed, group, root)
        operation = self.operation(
            file, joints, base, motion, fixed, tolerance, planner, workspace, allow
        )
        for path, entry in self.reader.unread():
            key = str(path[-1])
            known = len(path) == 1 and key in REQUEST_FIELDS
            why = REASONS.get(key) or (
                "r2op does not translate it" if known else "not a field r2op knows here"
            )
            self.warn(f"{dotted(path)}: not translated: {why}", entry.key.span)
        header = self.header(file, digest, group, root_choice)
        return operation, header

    # -- start_state

    def start(self, rec: Record | None) -> tuple[dict[str, float], FloatArray]:
        """Joint values [rad] of the robot's moving joints, and the world pose of r2op's
        root link."""
        joints: dict[str, float] = {}
        link_pose = np.eye(4)  # MoveIt's root link in the world
        if rec is None:
            self.warn(
                "start_state: missing: the robot starts with every joint at 0 and MoveIt's "
                "root link at the world's origin",
                self.reader_span(),
            )
            return joints, link_pose @ self.anchor.base_in_link
        if rec.boolean("is_diff"):
            self.warn(
                "start_state.is_diff: not translated: r2op's start is absolute (the joints "
                "given, the others at 0)",
                rec.key_span("is_diff"),
            )
        state = rec.record("joint_state")
        if state is not None:
            joints = self.joint_state(state)
        else:
            self.warn("start_state.joint_state: missing: every joint starts at 0", rec.place)
        multi = rec.record("multi_dof_joint_state")
        if multi is not None:
            link_pose = self.virtual_joint(multi)
        return joints, link_pose @ self.anchor.base_in_link

    def reader_span(self) -> Span:
        """The top of the request (for what belongs to no field)."""
        return Span.point(self.reader.file, 1, 1)

    def joint_state(self, rec: Record) -> dict[str, float]:
        """``start_state.joint_state`` as values [rad, m] of the robot's moving joints."""
        rec.skip("header")
        names = rec.texts("name") or []
        positions = rec.numbers("position") or []
        if len(positions) != len(names):
            raise self.reader.malformed(
                (*rec.path, "position"),
                rec.key_span("position"),
                f"{len(positions)} positions for {len(names)} joint names",
            )
        for key in ("velocity", "effort"):
            values = rec.numbers(key) or []
            if any(v != 0.0 for v in values):
                self.warn(
                    f"{rec.where(key)}: not translated: r2op starts at rest",
                    rec.key_span(key),
                )
        joints: dict[str, float] = {}
        left_out: list[str] = []
        nonzero: list[str] = []
        unknown: list[str] = []
        for name, value in zip(names, positions, strict=True):
            if name in self.moving:
                joints[name] = value
            elif name in self.fixed_joints:
                left_out.append(name)
                if value != 0.0:
                    nonzero.append(f"{name} = {value:.6g}")
            else:
                unknown.append(name)
        span = rec.key_span("name")
        if left_out:
            lost = f"; the request moves {', '.join(nonzero)} away from 0" if nonzero else ""
            self.warn(
                f"{rec.where('name')}: {len(left_out)} joints are fixed in {self.model.name} "
                f"and left out ({_few(left_out)}){lost}",
                span,
            )
        if unknown:
            self.warn(
                f"{rec.where('name')}: {len(unknown)} joints are not joints of "
                f"{self.model.name} and are left out ({_few(unknown)})",
                span,
                code=codes.UNKNOWN_NAME,
            )
        missing = [n for n in self.model.joint_names if n not in joints]
        if missing:
            self.warn(
                f"{rec.where('name')}: {len(missing)} joints of {self.model.name} are not "
                f"given and start at 0 ({_few(missing)})",
                span,
            )
        return joints

    def virtual_joint(self, rec: Record) -> FloatArray:
        """The world pose of MoveIt's root link: the first multi-DOF joint's transform."""
        frame = self.header_frame(rec)
        names = rec.texts("joint_names") or []
        transforms = rec.records("transforms")
        for key in ("twist", "wrench"):
            if rec.has(key):
                self.warn(
                    f"{rec.where(key)}: not translated: r2op starts at rest", rec.key_span(key)
                )
                rec.skip(key)
        if not transforms:
            return np.eye(4)
        if len(names) > 1 or len(transforms) > 1:
            self.warn(
                f"{rec.where('transforms')}: only the first transform is translated (the "
                f"virtual joint{' ' + names[0] if names else ''}); r2op's robot has one "
                "floating base",
                rec.key_span("transforms"),
            )
        for extra in transforms[1:]:
            extra.read.update(extra.fields())
        first = transforms[0]
        where = first.where()
        translation = first.vector("translation", ("x", "y", "z")) or (0.0, 0.0, 0.0)
        raw = first.vector("rotation", ("x", "y", "z", "w")) or (0.0, 0.0, 0.0, 1.0)
        quat = _unit_quat(raw, self.reader, first.key_span("rotation"), f"{where}.rotation")
        if frame not in WORLD_NAMES:
            self.warn(
                f"{rec.where('header')}.frame_id: `{frame}` is taken as the world",
                rec.key_span("header"),
            )
        return pose_of(translation, rotation_matrix(quat))

    def header_frame(self, rec: Record) -> str:
        """``header.frame_id`` (``world`` when absent); ``seq`` and ``stamp`` mean nothing."""
        header = rec.record("header")
        if header is None:
            return WORLD
        header.skip("seq", "stamp")
        frame = header.text("frame_id")
        return WORLD if frame is None else frame

    # -- constraints

    def constraints(self, rec: Record, *, goal: bool) -> tuple[list[Bound], dict[str, float]]:
        """The position and orientation bounds of a moveit_msgs/Constraints, and (for a
        goal) its joint constraints."""
        if not goal:
            rec.skip("name")
        bounds: list[Bound] = []
        for item in rec.records("position_constraints"):
            bound = self.position(item)
            if bound is not None:
                bounds.append(bound)
        for item in rec.records("orientation_constraints"):
            bound = self.orientation(item)
            if bound is not None:
                bounds.append(bound)
        joints: dict[str, float] = {}
        for item in rec.records("joint_constraints"):
            joints.update(self.joint_constraint(item, goal=goal, pose_goal=bool(bounds)))
        return bounds, joints

    def weight(self, rec: Record) -> None:
        """Read a constraint's ``weight``: 1 (or none) means nothing to r2op; another value
        is left unread, so that it is reported as not translated."""
        value = rec.number("weight")
        if value is not None and value != 1.0:
            rec.read.discard("weight")

    def frame(self, name: str, rec: Record) -> tuple[str, FloatArray] | None:
        """r2op's name of request frame ``name`` and the request frame's pose in it."""
        if name in WORLD_NAMES:
            return WORLD, np.eye(4)
        if name in self.anchor.frames and name != self.anchor.base:
            return self.anchor.base, self.anchor.frames[name]
        if name in self.folder.graph:
            return name, np.eye(4)
        self.unknown_frame(name, f"{rec.where('header')}.frame_id", rec.key_span("header"))
        return None

    def unknown_frame(self, name: str, where: str, span: Span) -> None:
        """Warn that ``name`` (at field ``where``) is no frame of the robot."""
        self.warn(
            f"{where}: `{name}` is not a frame of {self.model.name}: the constraint is not "
            "translated",
            span,
            did_you_mean(name, self.model.frame_names),
            code=codes.UNKNOWN_NAME,
        )

    def link(self, rec: Record) -> str | None:
        """The constraint's ``link_name`` as a robot link, or None (warned) when it is none."""
        entry = rec.require("link_name")
        name = rec.text("link_name")
        assert name is not None, entry
        if name in self.folder.graph:
            return name
        if name in self.anchor.frames:
            self.warn(
                f"{rec.where('link_name')}: `{name}` is the link MoveIt's virtual joint "
                f"places, not a link of {self.model.name}: the constraint is not translated",
                rec.key_span("link_name"),
                f"constrain {self.anchor.base}, which sits under it",
                code=codes.UNKNOWN_NAME,
            )
            return None
        self.unknown_frame(name, rec.where("link_name"), rec.key_span("link_name"))
        return None

    def position(self, rec: Record) -> Bound | None:
        """A moveit_msgs/PositionConstraint as a bound in r2op's frames, or None (warned)."""
        frame_id = self.header_frame(rec)
        link = self.link(rec)
        offset = rec.vector("target_point_offset", ("x", "y", "z"))
        self.weight(rec)
        region_rec = rec.record("constraint_region")
        if region_rec is None:
            raise self.reader.malformed(rec.path, rec.place, "`constraint_region` is missing")
        frame = self.frame(frame_id, rec)
        if link is None or frame is None:
            region_rec.read.update(region_rec.fields())  # the constraint is reported already
            return None
        region = self.region(region_rec)
        if offset is not None and any(v != 0.0 for v in offset):
            self.warn(
                f"{rec.where('target_point_offset')}: not translated: r2op bounds the origin "
                f"of {link}, not a point offset by {list(offset)} in it",
                rec.key_span("target_point_offset"),
                "constrain a frame of the robot at that point",
            )
        if region is None:
            self.warn(
                f"{rec.where('constraint_region')}: no primitive r2op can use: the position "
                "constraint is not translated",
                rec.key_span("constraint_region"),
            )
            return None
        base, in_base = frame
        placed = Region(region.kind, in_base @ region.pose, region.size)
        return Bound(link, base, placed, None, None, rec.where(), rec.place)

    def region(self, rec: Record) -> Region | None:
        """The first primitive of a BoundingVolume r2op can use (the others: warnings)."""
        primitives = rec.records("primitives")
        poses = rec.records("primitive_poses")
        if len(poses) != len(primitives):
            raise self.reader.malformed(
                (*rec.path, "primitive_poses"),
                rec.key_span("primitive_poses"),
                f"{len(poses)} poses for {len(primitives)} primitives",
            )
        chosen: Region | None = None
        for primitive, pose in zip(primitives, poses, strict=True):
            shape = self.primitive(primitive)
            if shape is None:
                pose.read.update(pose.fields())
                continue
            kind, size = shape
            xyz = pose.vector("position", ("x", "y", "z")) or (0.0, 0.0, 0.0)
            raw = pose.vector("orientation", ("x", "y", "z", "w")) or (0.0, 0.0, 0.0, 1.0)
            if chosen is not None:
                self.warn(
                    f"{primitive.where()}: not translated: MoveIt's region is the union of its "
                    "primitives, r2op's one volume (the first is kept)",
                    primitive.place,
                )
                continue
            span = pose.key_span("orientation")
            where = pose.where("orientation")
            quat = _unit_quat(raw, self.reader, span, where, warn=kind != "sphere")
            chosen = Region(kind, pose_of(xyz, rotation_matrix(quat)), size)
        return chosen

    def primitive(
        self, rec: Record
    ) -> tuple[Literal["sphere", "box", "cylinder"], tuple[float, ...]] | None:
        """A shape_msgs/SolidPrimitive as (kind, r2op size), or None for a cone."""
        entry = rec.require("type")
        value = entry.value
        raw = getattr(value, "value", None)
        kinds = {1: "box", 2: "sphere", 3: "cylinder", 4: "cone"}
        name = kinds.get(raw) if isinstance(raw, int) and not isinstance(raw, bool) else None
        if name is None and isinstance(raw, str) and raw.lower() in kinds.values():
            name = raw.lower()
        if name is None:
            raise self.reader.malformed(
                (*rec.path, "type"),
                value.span,
                "expected box, sphere, cylinder or cone (or 1, 2, 3, 4)",
            )
        dims = rec.numbers("dimensions") or []
        need = {"box": 3, "sphere": 1, "cylinder": 2, "cone": 2}[name]
        if len(dims) < need:
            raise self.reader.malformed(
                (*rec.path, "dimensions"),
                rec.key_span("dimensions"),
                f"a {name} needs {need} dimension{'s' * (need > 1)}, got {len(dims)}",
            )
        if any(d <= 0 or not math.isfinite(d) for d in dims[:need]):
            raise self.reader.malformed(
                (*rec.path, "dimensions"),
                rec.key_span("dimensions"),
                f"a {name}'s dimensions must be positive and finite, got {dims[:need]}",
            )
        if name == "cone":
            self.warn(
                f"{rec.where()}: not translated: r2op has no cone volumes",
                rec.place,
                "bound the position with a box, sphere or cylinder",
            )
            return None
        if name == "box":
            return "box", (dims[0], dims[1], dims[2])
        if name == "sphere":
            return "sphere", (dims[0],)
        return "cylinder", (dims[1], dims[0])  # MoveIt: [height, radius]

    def orientation(self, rec: Record) -> Bound | None:
        """A moveit_msgs/OrientationConstraint as a bound in r2op's frames, or None."""
        frame_id = self.header_frame(rec)
        link = self.link(rec)
        raw = rec.vector("orientation", ("x", "y", "z", "w"))
        if raw is None:
            raise self.reader.malformed(rec.path, rec.place, "`orientation` is missing")
        tolerances = []
        for axis in "xyz":
            key = f"absolute_{axis}_axis_tolerance"
            value = rec.number(key, allow_inf=True)
            if value is None:
                raise self.reader.malformed(rec.path, rec.place, f"`{key}` is missing")
            value = abs(value)
            tolerances.append(math.inf if value >= PI_FREE else value)
        self.weight(rec)
        frame = self.frame(frame_id, rec)
        if link is None or frame is None:
            return None
        quat = _unit_quat(raw, self.reader, rec.key_span("orientation"), rec.where("orientation"))
        base, in_base = frame
        if not is_identity(in_base[:3, :3]):
            quat = quaternion(in_base[:3, :3] @ rotation_matrix(quat))
        if all(math.isinf(t) for t in tolerances):
            self.note(
                f"{rec.where()}: every tolerance is π or more: the rotation is free", rec.place
            )
            return None
        tol = (tolerances[0], tolerances[1], tolerances[2])
        return Bound(link, base, None, quat, tol, rec.where(), rec.place)

    def joint_constraint(self, rec: Record, *, goal: bool, pose_goal: bool) -> dict[str, float]:
        """A goal's moveit_msgs/JointConstraint as ``{joint: position}``; on the path, or
        beside a pose goal, a warning and nothing."""
        name = rec.text("joint_name")
        position = rec.number("position")
        if name is None or position is None:
            raise self.reader.malformed(
                rec.path, rec.place, "a joint constraint needs `joint_name` and `position`"
            )
        above, below = rec.number("tolerance_above"), rec.number("tolerance_below")
        self.weight(rec)
        if not goal:
            self.warn(
                f"{rec.where()}: not translated: r2op has no joint constraints on the path",
                rec.place,
            )
            return {}
        if pose_goal:
            self.warn(
                f"{rec.where()}: not translated: r2op's goal is either pose constraints or "
                "joint positions, and this goal has pose constraints",
                rec.place,
            )
            return {}
        if name not in self.moving:
            self.warn(
                f"{rec.where('joint_name')}: `{name}` is not a moving joint of "
                f"{self.model.name}: the constraint is not translated",
                rec.key_span("joint_name"),
                did_you_mean(name, self.model.joint_names),
                code=codes.UNKNOWN_NAME,
            )
            return {}
        band = max(abs(above or 0.0), abs(below or 0.0))
        if band > 1e-9:
            self.note(
                f"{rec.where()}: r2op reaches {name} = {position:g} exactly (inside the "
                f"request's band of {band:g})",
                rec.place,
            )
        return {name: position}

    # -- held links

    def held(
        self, path: list[Bound], kin: Kinematics
    ) -> tuple[list[str], tuple[float, float] | None, list[Bound]]:
        """Links the path holds in the world, tightly enough to root the motion: a position
        region and an orientation bounded about every axis, both satisfied at the start.

        Returns the held links, the fixed tolerance (position [m], orientation [rad]) that
        keeps every pose within the request's bounds, and the path bounds left over.
        """
        frames = list(dict.fromkeys(b.frame for b in path if b.relative_to == WORLD))
        held: list[str] = []
        position_margin, rotation_margin = math.inf, math.inf
        consumed: set[int] = set()
        for frame in frames:
            mine = [b for b in path if b.frame == frame and b.relative_to == WORLD]
            regions = [b for b in mine if b.region is not None]
            rotations = [
                b
                for b in mine
                if b.quat is not None
                and b.tolerance is not None
                and all(math.isfinite(t) for t in b.tolerance)
            ]
            if not regions or not rotations:
                continue
            pose = kin.pose(frame)
            p = min(b.region.margin(pose[:3, 3]) for b in regions if b.region is not None)
            r = min(self.rotation_margin(b, pose[:3, :3]) for b in rotations)
            p, r = _round_down(p), _round_down(r)
            if p <= 0 or r <= 0:
                self.warn(
                    f"{regions[0].where}: {frame} is outside the request's bounds at the "
                    "start: it stays a path constraint, and r2op cannot root the motion at it",
                    regions[0].span,
                )
                continue
            held.append(frame)
            position_margin, rotation_margin = min(position_margin, p), min(rotation_margin, r)
            consumed.update(id(b) for b in (*regions, *rotations))
            fields = ", ".join(b.where for b in (*regions, *rotations))
            self.note(
                f"{fields}: {frame} is held in the world: a fixed link within "
                f"{p * 1000:.4g} mm and {r * 1000:.4g} mrad of its start pose, which keeps it "
                "inside the request's bounds",
                regions[0].span,
            )
        rest = [b for b in path if id(b) not in consumed]
        tolerance = (position_margin, rotation_margin) if held else None
        return held, tolerance, rest

    @staticmethod
    def rotation_margin(bound: Bound, rotation: FloatArray) -> float:
        """How far below its tolerance the start rotation is, on the tightest axis [rad]."""
        assert bound.quat is not None and bound.tolerance is not None
        error = np.asarray(pin.log3(rotation_matrix(bound.quat).T @ rotation), dtype=float)
        return float(min(t - abs(e) for t, e in zip(bound.tolerance, error, strict=True)))

    # -- planner settings

    def planner(self, root: Record) -> dict[str, Any]:
        """``defaults.planner`` from the request's time and attempts; the rest warned."""
        planner: dict[str, Any] = {}
        seconds = root.number("allowed_planning_time")
        if seconds is not None and seconds > 0:
            planner["time_limit"] = seconds
        attempts = root.integer("num_planning_attempts")
        if attempts is not None and attempts > 0:
            planner["attempts"] = attempts
        planner_id = root.text("planner_id")
        if planner_id:
            self.warn(
                f"planner_id: not translated: r2op plans with its own constrained planner "
                f"(the request asks for {planner_id})",
                root.key_span("planner_id"),
            )
        for key in ("max_velocity_scaling_factor", "max_acceleration_scaling_factor"):
            value = root.number(key)
            if value is not None and 0 < value < 1:
                self.warn(
                    f"{key}: not translated: r2op times trajectories at the robot's limits "
                    "(robot.yaml `limits`)",
                    root.key_span(key),
                )
        return planner

    def workspace(self, rec: Record | None) -> tuple[list[float], list[float]] | None:
        """The workspace box as (centre, size) in the world [m], or None."""
        if rec is None:
            return None
        frame = self.header_frame(rec)
        low = rec.vector("min_corner", ("x", "y", "z")) or (0.0, 0.0, 0.0)
        high = rec.vector("max_corner", ("x", "y", "z")) or (0.0, 0.0, 0.0)
        if not any(low) and not any(high):
            return None
        size = [h - lo for lo, h in zip(low, high, strict=True)]
        if frame not in WORLD_NAMES or any(s <= 0 for s in size):
            why = f"in `{frame}`, not the world" if frame not in WORLD_NAMES else "an empty box"
            self.warn(
                f"workspace_parameters: not translated: {why}",
                rec.place,
            )
            return None
        center = [(lo + h) / 2 for lo, h in zip(low, high, strict=True)]
        self.note(
            "workspace_parameters: the workspace bounds the position of "
            f"{self.anchor.base} (MoveIt's: of {self.anchor.link})",
            rec.place,
        )
        return center, size

    # -- collisions at the start

    def start_collisions(self, q: FloatArray, span: Span | None) -> list[list[str]]:
        """Link pairs in contact at the start in r2op's collision model (each allowed)."""
        contacts = CollisionWorld(self.model).contacts(q)
        pairs = sorted({(min(c.a, c.b), max(c.a, c.b)): c.depth for c in contacts}.items())
        if pairs:
            listed = ", ".join(f"{a}–{b} ({depth * 100:.2g} cm)" for (a, b), depth in pairs)
            self.warn(
                f"start_state: in {self.model.name}'s collision model the start collides "
                f"({listed}); these pairs are allowed (`acm`) so that the motion can leave it",
                span or self.reader_span(),
                code=codes.START_COLLISION,
            )
        return [[a, b] for (a, b), _ in pairs]

    # -- the group

    def group(self, root: Record) -> _Group | None:
        """``group_name`` matched to a group of the robot, or groups its name is made of."""
        name = root.text("group_name")
        if not name:
            return None
        span = root.key_span("group_name")
        groups = self.folder.groups
        if name in groups:
            return _Group(name, name, groups[name], self.model.group_floats_base(name), span)
        squash = _squash(name)
        matched: list[str] = []
        rest = squash
        for candidate in sorted(groups, key=lambda g: (-len(_squash(g)), g)):
            token = _squash(candidate)
            if token and token in rest:
                matched.append(candidate)
                rest = rest.replace(token, " ", 1)
        if matched:
            joints = set().union(*(groups[g] for g in matched))
            floats = any(self.model.group_floats_base(g) for g in matched)
            for candidate in groups:  # the robot's group of exactly these joints, if any
                if set(groups[candidate]) == joints:
                    floats = floats or self.model.group_floats_base(candidate)
                    return _Group(name, candidate, groups[candidate], floats, span)
            joined = tuple(j for j in self.model.joint_names if j in joints)
            return _Group(name, " + ".join(sorted(matched)), joined, floats, span)
        self.warn(
            f"group_name: `{name}` is no group of {self.model.name} (groups: "
            f"{', '.join(groups)}): r2op chooses the moving joints from the constraints",
            span,
            did_you_mean(name, groups),
            code=codes.GROUP_MISMATCH,
        )
        return None

    def check_motion(
        self, motion: _TranslatedMotion, fixed: Sequence[str], group: _Group | None, root: Record
    ) -> RootChoice:
        """The root and moving joints r2op will choose, checked against the group."""
        graph = self.folder.graph
        goal_frames = [b.frame for b in motion.goal]
        children = {j.name: j.child for j in self.folder.tree.joints}
        moved = goal_frames + [children[j] for j in motion.goal_joints]
        bases = [b.relative_to for b in (*motion.goal, *motion.path) if b.relative_to in graph]
        constrained = [*fixed, *(b.frame for b in (*motion.goal, *motion.path)), *bases]
        spanned = [b.relative_to for b in motion.goal if b.relative_to in graph]
        choice = choose_root(
            graph,
            self.folder.torso,
            moved=moved,
            constrained=constrained,
            held=list(fixed),
            spanned=spanned,
            free_floating=self.folder.description.free_floating,
        )
        span = root.key_span("group_name") if root.has("group_name") else self.reader_span()
        if choice.reason == "ungrounded":
            self.warn(
                "path_constraints: nothing holds the robot in the world (no link with a "
                "position region and a full orientation constraint in the world, satisfied at "
                "the start): r2op cannot root this motion",
                span,
                "hold the stance link in the world on the path",
                code=codes.GROUP_MISMATCH,
            )
        if group is not None:
            outside = [j for j in choice.joints if j not in group.joints]
            if outside:
                self.warn(
                    f"group_name: r2op moves {len(outside)} joints outside group "
                    f"`{group.request}` ({_few(outside)}), which MoveIt holds still",
                    span,
                    code=codes.GROUP_MISMATCH,
                )
            if choice.floating_base and not group.floating_base:
                self.warn(
                    f"group_name: r2op moves the floating base, which group `{group.request}` "
                    "does not",
                    span,
                    code=codes.GROUP_MISMATCH,
                )
        return choice

    # -- the operation

    def operation(
        self,
        file: str,
        joints: dict[str, float],
        base: FloatArray,
        motion: _TranslatedMotion,
        fixed: list[str],
        tolerance: tuple[float, float] | None,
        planner: dict[str, Any],
        workspace: tuple[list[float], list[float]] | None,
        allow: list[list[str]],
    ) -> dict[str, Any]:
        """The operation as data, in the order it is written."""
        xyzquat = pin.SE3ToXYZQUAT(pin.SE3(base))
        stem = Path(file).stem
        operation: dict[str, Any] = {
            "version": 1,
            "name": _name(stem),
            "description": f"MoveIt MotionPlanRequest {Path(file).name} (robowflex YAML), "
            "imported by r2op import robowflex",
            "robot": self.robot,
        }
        if workspace is not None:
            operation["objects"] = {WORKSPACE_FRAME: {"pose": {"xyz": workspace[0]}}}
        operation["start"] = {
            "joints": {n: joints[n] for n in self.model.joint_names if n in joints},
            "base": {
                "xyz": [float(v) for v in xyzquat[:3]],
                "quat": [float(v) for v in xyzquat[3:]],
            },
        }
        defaults: dict[str, Any] = {}
        if planner:
            defaults["planner"] = planner
        if workspace is not None:
            defaults["workspace"] = {"center": WORKSPACE_FRAME, "size": workspace[1]}
        if tolerance is not None:
            defaults["fixed_tolerance"] = {"position": tolerance[0], "orientation": tolerance[1]}
        if defaults:
            operation["defaults"] = defaults
        subtask: dict[str, Any] = {"name": SUBTASK}
        if motion.goal_name:
            subtask["description"] = motion.goal_name
        if fixed:
            subtask["fixed"] = fixed
        if allow:
            subtask["acm"] = {"allow": allow}
        path = constraints_of(motion.path)
        if path:
            subtask["path"] = path
        if motion.goal:
            subtask["goal"] = constraints_of(motion.goal)
        else:
            subtask["goal"] = {"joints": motion.goal_joints}
        operation["subtasks"] = [subtask]
        return operation

    def header(self, file: str, digest: str, group: _Group | None, choice: RootChoice) -> list[str]:
        """The comment lines that head the operation: its source and what was left out."""
        lines = [
            f"Imported by `r2op import robowflex` (r2op {r2op.__version__}) from "
            f"{Path(file).name} (sha256 {digest[:16]}),",
            "a MoveIt MotionPlanRequest in robowflex's YAML. Lengths in metres, angles in radians.",
            f"MoveIt's root link {self.anchor.link} places {self.anchor.base} "
            f"({self.anchor.source}).",
        ]
        base = " and the floating base" if choice.floating_base else ""
        if group is not None:
            lines.append(
                f"group_name {group.request}: {self.model.name} group {group.robot} "
                f"({len(group.joints)} joints); r2op moves {len(choice.joints)} joints{base}."
            )
        untranslated = sorted(
            {
                d.message.split(":", 1)[0]
                for d in self.reader.diagnostics
                if d.code in (codes.NOT_TRANSLATED, codes.UNKNOWN_NAME)
            }
        )
        if untranslated:
            lines.append("Not translated (the import's warnings say why):")
            lines += [f"  {item}" for item in untranslated]
        return lines


@dataclass(frozen=True)
class _Group:
    """The request's group and the robot's joints it stands for."""

    request: str
    robot: str
    joints: tuple[str, ...]
    floating_base: bool
    span: Span


def _squash(name: str) -> str:
    return re.sub(r"[^a-z0-9]", "", name.lower())


def _name(stem: str) -> str:
    """An operation name (letters, digits, ``_``, ``-``, ``.``) from a file's stem."""
    name = re.sub(r"[^A-Za-z0-9_.\-]", "-", stem)
    return name if re.match(r"[A-Za-z0-9_]", name) else f"request{name}"


def _few(names: Iterable[str], n: int = 4) -> str:
    listed = list(names)
    more = f", … {len(listed) - n} more" if len(listed) > n else ""
    return ", ".join(listed[:n]) + more
