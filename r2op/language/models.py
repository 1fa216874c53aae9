"""The operation language as pydantic models: what an operator may write, and what it means.

Units are metres and radians; degrees only through explicit ``*_deg`` keys, converted to
radians here (the degrees are kept, excluded from dumps, for diagnostics). All models are
frozen and refuse unknown keys. Where the YAML has a distinguishing key (``box:`` or
``sphere:``, ``grasp:`` or ``release:``) the union is tagged by that key, so that an error names
the form the operator meant. Field descriptions become the JSON Schema's hover help.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Annotated, Any, Literal, TypeAlias

from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    StrictBool,
    StrictInt,
    StringConstraints,
    Tag,
    model_validator,
)
from pydantic_core import PydanticCustomError

from r2op.language.types import (
    Angle,
    AngleTolerance,
    AngleTolerance3,
    AngleToleranceDeg3,
    FrameName,
    JointMap,
    Length,
    LinkPattern,
    Name,
    PositiveLength,
    Scale3,
    Seconds,
    Size3,
    Vec3,
)
from r2op.robot.graph import WORLD

__all__ = [
    "AcmChange",
    "Action",
    "Attach",
    "BoxShape",
    "BoxVolume",
    "CapsuleShape",
    "Constraint",
    "ConstraintItem",
    "CylinderShape",
    "CylinderSize",
    "CylinderVolume",
    "Defaults",
    "DockAction",
    "FixedTolerance",
    "Goal",
    "GraspAction",
    "GripperAction",
    "JointsGoal",
    "MeshFile",
    "MeshShape",
    "MeshVolume",
    "Operation",
    "OrientationTolerance",
    "PlannerOptions",
    "Pose",
    "PoseGoal",
    "ReleaseAction",
    "Scene",
    "SceneObject",
    "Shape",
    "SphereShape",
    "SphereVolume",
    "Start",
    "Subtask",
    "Target",
    "Volume",
    "Waypoint",
    "WaypointSet",
    "WaypointsGoal",
    "Workspace",
]


class Model(BaseModel):
    """Base of every model of the language: frozen, no unknown keys."""

    model_config = ConfigDict(frozen=True, extra="forbid", validate_default=False)


def _conflict(keys: list[str], at: str) -> PydanticCustomError:
    listed = " and ".join(f"`{k}`" for k in keys)
    return PydanticCustomError(
        "conflicting_keys", "give only one of {keys}", {"keys": listed, "at_key": at}
    )


def _exactly_one(data: Any, keys: tuple[str, ...]) -> None:
    """Refuses a mapping that gives more than one of ``keys`` (the error points at the second)."""
    if isinstance(data, dict):
        present = [k for k in keys if data.get(k) is not None]
        if len(present) > 1:
            raise _conflict(present, present[1])


def _as_radians(values: Any, valid: Callable[[float], bool]) -> Any:
    """Degrees to radians for a number, a list or a mapping of valid numbers; else None.

    Invalid degrees are left alone, so that only the ``*_deg`` field reports them.
    """

    def ok(x: Any) -> bool:
        if not isinstance(x, int | float) or isinstance(x, bool):
            return False
        try:
            return valid(float(x))
        except OverflowError:  # an integer beyond the range of floats
            return False

    if ok(values):
        return math.radians(values)
    if isinstance(values, list | tuple) and all(ok(x) for x in values):
        return tuple(math.radians(x) for x in values)
    if isinstance(values, dict) and all(ok(x) for x in values.values()):
        return {k: math.radians(x) for k, x in values.items()}
    return None


def _tolerance_ok(x: float) -> bool:
    return x >= 0  # False for NaN


def _keyed(forms: Mapping[str, type[BaseModel]]) -> Callable[[Any], str | None]:
    """A discriminator that picks the form whose key is present (exactly one must be)."""
    by_type = {model: tag for tag, model in forms.items()}

    def pick(value: Any) -> str | None:
        if isinstance(value, BaseModel):
            return by_type.get(type(value))
        if isinstance(value, dict):
            present = [tag for tag in forms if tag in value]
            return present[0] if len(present) == 1 else None
        return None

    return pick


def _form_error(what: str, keys: tuple[str, ...]) -> dict[str, str]:
    listed = ", ".join(f"`{k}`" for k in keys)
    return {
        "custom_error_type": "unknown_form",
        "custom_error_message": f"{what} needs exactly one of {listed}",
    }


# --- poses -----------------------------------------------------------------------------------


class Pose(Model):
    """A rigid transform: a translation in metres and a rotation; identity when empty.

    The rotation is ``rpy`` (fixed-axis roll, pitch, yaw about X, Y, Z, in radians), or
    ``rpy_deg`` (the same in degrees), or ``quat`` ([x, y, z, w], unit length).
    """

    xyz: Vec3 = Field(default=(0.0, 0.0, 0.0), description="Translation [x, y, z] in metres.")
    rpy: tuple[Angle, Angle, Angle] | None = Field(
        default=None, description="Roll, pitch, yaw in radians, about the fixed X, Y, Z axes."
    )
    rpy_deg: tuple[Angle, Angle, Angle] | None = Field(
        default=None,
        exclude=True,
        description="Roll, pitch, yaw in degrees (instead of `rpy`); converted to radians.",
    )
    quat: tuple[Length, Length, Length, Length] | None = Field(
        default=None, description="Unit quaternion [x, y, z, w] (instead of `rpy`)."
    )

    @model_validator(mode="before")
    @classmethod
    def _degrees(cls, data: Any) -> Any:
        _exactly_one(data, ("rpy", "rpy_deg", "quat"))
        if isinstance(data, dict) and "rpy_deg" in data:
            radians = _as_radians(data["rpy_deg"], math.isfinite)
            if radians is not None:
                return {**data, "rpy": radians}
        return data

    @model_validator(mode="after")
    def _unit_quaternion(self) -> Pose:
        if self.quat is not None:
            norm = math.sqrt(sum(q * q for q in self.quat))
            if abs(norm - 1.0) > 1e-3:
                raise PydanticCustomError(
                    "quat_norm",
                    "a quaternion must have unit length, |q| = {norm}",
                    {"norm": f"{norm:.4g}", "at": "quat"},
                )
        return self


Target: TypeAlias = Annotated[
    Annotated[Literal["current"], Tag("current")] | Annotated[Pose, Tag("pose")],
    Discriminator(
        lambda v: "current" if v == "current" else "pose" if isinstance(v, dict | Pose) else None,
        custom_error_type="unknown_form",
        custom_error_message="target must be `current` or a pose {xyz: [...], rpy: [...]}",
    ),
]
"""The centre of a constraint's volumes, in its base frame: ``current`` or a pose."""


# --- constraints -----------------------------------------------------------------------------


class CylinderSize(Model):
    """A cylinder or capsule: its radius and its length along the local z axis, in metres."""

    radius: PositiveLength = Field(description="Radius in metres.")
    length: PositiveLength = Field(
        description="Length along z in metres (a capsule's: between "
        "the centres of its end spheres)."
    )


class MeshFile(Model):
    """A mesh file (STL, OBJ, DAE), relative to the YAML file that names it."""

    file: Annotated[str, StringConstraints(min_length=1)] = Field(
        description="Path of the mesh, relative to this YAML file."
    )
    scale: Scale3 = Field(
        default=(1.0, 1.0, 1.0), description="Scale per axis, or one number for all."
    )


class BoxVolume(Model):
    """A box of full edge lengths [x, y, z] in metres, centred on the target."""

    box: Size3 = Field(description="Full edge lengths [x, y, z] in metres, in the base frame.")


class SphereVolume(Model):
    """A ball about the target."""

    sphere: PositiveLength = Field(description="Radius in metres.")


class CylinderVolume(Model):
    """A cylinder about the target, its axis along the base frame's z."""

    cylinder: CylinderSize = Field(description="Radius and length in metres.")


class MeshVolume(Model):
    """An arbitrary closed mesh, expressed in the base frame."""

    mesh: MeshFile = Field(description="The mesh file and its scale.")


_VOLUMES: dict[str, type[BaseModel]] = {
    "box": BoxVolume,
    "sphere": SphereVolume,
    "cylinder": CylinderVolume,
    "mesh": MeshVolume,
}
Volume: TypeAlias = Annotated[
    Annotated[BoxVolume, Tag("box")]
    | Annotated[SphereVolume, Tag("sphere")]
    | Annotated[CylinderVolume, Tag("cylinder")]
    | Annotated[MeshVolume, Tag("mesh")],
    Discriminator(_keyed(_VOLUMES), **_form_error("a position volume", tuple(_VOLUMES))),
]
"""Where the constrained frame's origin may be: one of ``box``, ``sphere``, ``cylinder``,
``mesh``."""


class OrientationTolerance(Model):
    """Bounds on rotation: tolerances about the base frame's X, Y, Z axes.

    Give ``tolerance`` in radians or ``tolerance_deg`` in degrees; a single number stands for
    all three axes and ``.inf`` leaves an axis free.
    """

    tolerance: AngleTolerance3 | None = Field(
        default=None,
        description="Tolerance in radians about X, Y, Z, or one number for all three; "
        "`.inf` = free about that axis.",
    )
    tolerance_deg: AngleToleranceDeg3 | None = Field(
        default=None,
        exclude=True,
        description="Tolerance in degrees (instead of `tolerance`); converted to radians.",
    )

    @model_validator(mode="before")
    @classmethod
    def _degrees(cls, data: Any) -> Any:
        _exactly_one(data, ("tolerance", "tolerance_deg"))
        if isinstance(data, dict) and "tolerance_deg" in data:
            radians = _as_radians(data["tolerance_deg"], _tolerance_ok)
            if radians is not None:
                return {**data, "tolerance": radians}
        return data

    @model_validator(mode="after")
    def _given(self) -> OrientationTolerance:
        if self.tolerance is None:
            raise PydanticCustomError(
                "missing_tolerance", "an orientation bound needs `tolerance` or `tolerance_deg`"
            )
        return self


def _target() -> Any:
    return Field(
        default="current",
        description="Centre of the volumes, in the base frame: `current` (the pose at the start "
        "of the subtask) or a pose.",
    )


def _position() -> Any:
    return Field(
        default=None, description="Where the frame's origin may be; omitted = position free."
    )


def _orientation() -> Any:
    return Field(
        default=None, description="How far the frame may rotate from the target; omitted = free."
    )


class Constraint(Model):
    """A constraint c(i, j): bounds on the pose of `frame` (j) expressed in `relative_to` (i).

    It is global when `relative_to` is `world` or a free scene object, relative when it is a
    robot frame or an object attached to the robot.
    """

    frame: FrameName = Field(description="The constrained frame (j): a robot link or frame.")
    relative_to: FrameName = Field(
        default=WORLD,
        description="The base frame (i): `world`, a robot frame, an object or an object "
        "frame such as `ctb/strap_front`.",
    )
    target: Target = _target()
    position: Volume | None = _position()
    orientation: OrientationTolerance | None = _orientation()


ConstraintItem: TypeAlias = Annotated[
    Annotated[Name, Tag("name")] | Annotated[Constraint, Tag("inline")],
    Discriminator(
        lambda v: (
            "name" if isinstance(v, str) else "inline" if isinstance(v, dict | Constraint) else None
        ),
        custom_error_type="unknown_form",
        custom_error_message="expected the name of a constraint or an inline constraint mapping",
    ),
]
"""A constraint given by its name under ``constraints:``, or inline."""


# --- objects ---------------------------------------------------------------------------------


class Waypoint(Model):
    """One end-effector goal of a waypoint set, relative to the object."""

    relative_to: FrameName | None = Field(
        default=None,
        description="A frame of the object, bare (`strap_front`) or qualified as everywhere "
        "else (`ctb/strap_front`); omitted = the object's origin.",
    )
    target: Target = _target()
    position: Volume | None = _position()
    orientation: OrientationTolerance | None = _orientation()
    contact: StrictBool = Field(
        default=False,
        description="From this waypoint on, the set's `allow` links may touch the object.",
    )

    def base_frame(self, object_name: str) -> str:
        """The frame this waypoint of object ``object_name`` is relative to, as named
        everywhere else: the object (no ``relative_to``), ``object/frame`` for a bare frame
        name, or ``relative_to`` itself when qualified (the validator checks that it is one
        of the object's own frames)."""
        if self.relative_to is None:
            return object_name
        if "/" in self.relative_to:
            return self.relative_to
        return f"{object_name}/{self.relative_to}"


class WaypointSet(Model):
    """An affordance template: a sequence of goals for one end-effector, with allowed contacts."""

    frame: FrameName = Field(description="The end-effector frame that follows the sequence.")
    allow: tuple[LinkPattern, ...] = Field(
        default=(),
        description="Robot links (patterns allowed) that may touch the object once a "
        "waypoint with `contact: true` is reached.",
    )
    sequence: tuple[Waypoint, ...] = Field(
        min_length=1, description="The waypoints, in the order they are reached."
    )


class _ShapeBase(Model):
    pose: Pose = Field(default=Pose(), description="Pose of the shape in the object frame.")


class BoxShape(_ShapeBase):
    """A box, centred on its pose."""

    box: Size3 = Field(description="Full edge lengths [x, y, z] in metres.")


class SphereShape(_ShapeBase):
    """A sphere, centred on its pose."""

    sphere: PositiveLength = Field(description="Radius in metres.")


class CylinderShape(_ShapeBase):
    """A cylinder along its local z axis, centred on its pose."""

    cylinder: CylinderSize = Field(description="Radius and length in metres.")


class CapsuleShape(_ShapeBase):
    """A capsule (a cylinder with hemispherical ends) along its local z axis."""

    capsule: CylinderSize = Field(description="Radius and length in metres.")


class MeshShape(_ShapeBase):
    """A mesh."""

    mesh: MeshFile = Field(description="The mesh file and its scale.")


_SHAPES: dict[str, type[BaseModel]] = {
    "box": BoxShape,
    "sphere": SphereShape,
    "cylinder": CylinderShape,
    "capsule": CapsuleShape,
    "mesh": MeshShape,
}
Shape: TypeAlias = Annotated[
    Annotated[BoxShape, Tag("box")]
    | Annotated[SphereShape, Tag("sphere")]
    | Annotated[CylinderShape, Tag("cylinder")]
    | Annotated[CapsuleShape, Tag("capsule")]
    | Annotated[MeshShape, Tag("mesh")],
    Discriminator(_keyed(_SHAPES), **_form_error("a shape", tuple(_SHAPES))),
]
"""A collision shape of an object: ``box``, ``sphere``, ``cylinder``, ``capsule`` or ``mesh``."""


class SceneObject(Model):
    """An object of the scene: a pose in the world, collision shapes, frames and waypoints.

    An object with only a pose is a named frame in the world (a foothold, a target).
    """

    pose: Pose = Field(default=Pose(), description="Pose of the object in the world.")
    shapes: tuple[Shape, ...] = Field(
        default=(), description="Collision shapes, in the object frame."
    )
    frames: dict[Name, Pose] = Field(
        default_factory=dict,
        description="Named frames on the object, in the object frame; used as `object/frame`.",
    )
    waypoints: dict[Name, WaypointSet] = Field(
        default_factory=dict,
        description="Waypoint sets (affordance templates), used as `goal: {waypoints: "
        "object/set}`.",
    )

    @property
    def movable(self) -> bool:
        """Whether the robot can move it (a bag): it has waypoint sets. An object without
        them is fixed (a handrail), and can hold the robot."""
        return bool(self.waypoints)


class Scene(Model):
    """A set of objects, in a scene file or inline under ``scene:``."""

    version: Literal[1] = Field(default=1, description="Version of the language: 1.")
    description: str | None = Field(default=None, description="What this scene is.")
    objects: dict[Name, SceneObject] = Field(
        default_factory=dict, description="The objects, by name."
    )


# --- goals and actions -----------------------------------------------------------------------


class _JointValues(Model):
    joints: JointMap = Field(
        default_factory=dict,
        description="Joint positions by joint name, in radians (metres for prismatic joints).",
    )
    joints_deg: JointMap | None = Field(
        default=None,
        exclude=True,
        description="Joint angles in degrees; converted to radians and merged into `joints`.",
    )

    @model_validator(mode="before")
    @classmethod
    def _degrees(cls, data: Any) -> Any:
        if not isinstance(data, dict) or "joints_deg" not in data:
            return data
        radians = _as_radians(data["joints_deg"], math.isfinite)
        joints = data.get("joints", {})
        if not isinstance(radians, dict) or not isinstance(joints, dict):
            return data
        both = sorted(set(radians) & set(joints))
        if both:
            raise PydanticCustomError(
                "conflicting_keys",
                "joint `{joint}` is given in both `joints` and `joints_deg`",
                {"joint": both[0], "at_key": "joints_deg"},
            )
        return {**data, "joints": {**joints, **radians}}


class JointsGoal(_JointValues):
    """A joint-space goal: the listed joints reach these positions."""

    @model_validator(mode="after")
    def _not_empty(self) -> JointsGoal:
        if not self.joints:
            raise PydanticCustomError("empty_goal", "a joint goal needs at least one joint")
        return self


class PoseGoal(Model):
    """A joint-space goal: a named pose of the robot."""

    pose: Name = Field(description="A named pose of the robot (an SRDF group state).")


class WaypointsGoal(Model):
    """Follow a waypoint set of an object, one goal after another."""

    waypoints: Annotated[
        str,
        StringConstraints(
            pattern=r"^[A-Za-z0-9_][A-Za-z0-9_.\-]*/"
            r"[A-Za-z0-9_][A-Za-z0-9_.\-]*$"
        ),
    ] = Field(description="`object/set`, e.g. `ctb/right_grasp`.")

    @property
    def object_name(self) -> str:
        """The object that holds the set."""
        return self.waypoints.split("/", 1)[0]

    @property
    def set_name(self) -> str:
        """The set's name within its object."""
        return self.waypoints.split("/", 1)[1]


def _goal_form(value: Any) -> str | None:
    if isinstance(value, list | tuple):
        return "constraints"
    if isinstance(value, JointsGoal | PoseGoal | WaypointsGoal):
        return {JointsGoal: "joints", PoseGoal: "pose", WaypointsGoal: "waypoints"}[type(value)]
    if isinstance(value, dict):
        present = [k for k in ("waypoints", "joints", "pose") if k in value]
        if not present and "joints_deg" in value:
            present = ["joints"]
        return present[0] if len(present) == 1 else None
    return None


Goal: TypeAlias = Annotated[
    Annotated[tuple[ConstraintItem, ...], Field(min_length=1), Tag("constraints")]
    | Annotated[WaypointsGoal, Tag("waypoints")]
    | Annotated[JointsGoal, Tag("joints")]
    | Annotated[PoseGoal, Tag("pose")],
    Discriminator(
        _goal_form,
        custom_error_type="unknown_form",
        custom_error_message="a goal is a list of constraints, or a mapping with exactly one of "
        "`waypoints`, `joints`, `pose`",
    ),
]
"""What a motion subtask must reach."""


class GraspAction(Model):
    """Attach an object to a link: it then moves with the robot."""

    grasp: FrameName = Field(description="The link that holds the object, e.g. `r2/right_palm`.")
    object: Name = Field(description="The object grasped.")


class ReleaseAction(Model):
    """Detach a held object: it stays where it is in the world."""

    release: Name = Field(description="The object released.")


class GripperAction(Model):
    """Open or close a gripper."""

    gripper: FrameName = Field(description="The gripper, e.g. `r2/right_leg/gripper`.")
    command: Literal["open", "close"] = Field(description="`open` or `close`.")


class DockAction(Model):
    """The autonomous handrail rendezvous: a short straight descent, then the gripper closes and
    its link becomes a fixed link."""

    dock: FrameName = Field(description="The gripper that docks, e.g. `r2/right_leg/gripper`.")
    onto: Name = Field(description="The object docked onto, e.g. `handrail_2`.")


_ACTIONS: dict[str, type[BaseModel]] = {
    "grasp": GraspAction,
    "release": ReleaseAction,
    "gripper": GripperAction,
    "dock": DockAction,
}
Action: TypeAlias = Annotated[
    Annotated[GraspAction, Tag("grasp")]
    | Annotated[ReleaseAction, Tag("release")]
    | Annotated[GripperAction, Tag("gripper")]
    | Annotated[DockAction, Tag("dock")],
    Discriminator(_keyed(_ACTIONS), **_form_error("an action", tuple(_ACTIONS))),
]
"""A discrete step instead of a motion."""


class AcmChange(Model):
    """Changes to the Allowed Collision Matrix, applied before the subtask and kept until changed.

    Each entry is a pair of link or object names; `*` and `?` patterns match several.
    """

    allow: tuple[tuple[LinkPattern, LinkPattern], ...] = Field(
        default=(), description="Pairs that may collide from this subtask on."
    )
    forbid: tuple[tuple[LinkPattern, LinkPattern], ...] = Field(
        default=(), description="Pairs that must not collide from this subtask on."
    )


class PlannerOptions(Model):
    """Planner settings; in a subtask, only the given ones override `defaults.planner`."""

    time_limit: Seconds | None = Field(
        default=None,
        description="Wall-time safety net in seconds on the searches of one motion (of each "
        "waypoint), shared equally by its attempts. Planning stops on its iteration budgets; "
        "a failure says when this limit fired instead.",
    )
    seed: Annotated[StrictInt, Field(ge=0)] | None = Field(
        default=None, description="Seed of the planner's random numbers, for reproducible plans."
    )
    attempts: Annotated[StrictInt, Field(ge=1)] | None = Field(
        default=None,
        description="How many times to plan, each with another seed and an equal share of "
        "the time limit, before giving up (3 when not given).",
    )

    def over(self, base: PlannerOptions) -> PlannerOptions:
        """These options, with the unset ones taken from ``base``."""
        given = self.model_dump(exclude_none=True)
        return base.model_copy(update=given)


# --- subtasks and the operation --------------------------------------------------------------


class Subtask(Model):
    """One step of an operation: a motion (goal) or an action, with its constraints.

    `fixed`, `path` and `goal` make a motion; `action` makes a discrete step instead.
    """

    name: Name = Field(description="Unique name, used in diagnostics, logs and --from/--until.")
    description: str | None = Field(default=None, description="What this step is for.")
    fixed: tuple[FrameName, ...] = Field(
        default=(), description="Fixed links: each held at its pose at the start of the subtask."
    )
    path: tuple[ConstraintItem, ...] = Field(
        default=(), description="Constraints (names or inline) held on every waypoint of the path."
    )
    goal: Goal | None = Field(
        default=None,
        description="Goal constraints (a list of names or inline constraints), "
        "`{waypoints: object/set}`, `{joints: {...}}` or `{pose: name}`.",
    )
    action: Action | None = Field(
        default=None,
        description="A discrete step instead of a motion: grasp, release, gripper, dock.",
    )
    acm: AcmChange | None = Field(
        default=None, description="Allowed Collision Matrix changes, applied before this subtask."
    )
    planner: PlannerOptions | None = Field(
        default=None, description="Overrides of `defaults.planner` for this subtask."
    )

    @model_validator(mode="after")
    def _motion_or_action(self) -> Subtask:
        if self.action is not None:
            motion = [k for k in ("goal", "path", "planner") if getattr(self, k)]
            if motion:
                raise PydanticCustomError(
                    "motion_and_action",
                    "subtask `{name}` has both an `action` and `{key}`: give one or the other",
                    {"name": self.name, "key": motion[0], "at_key": "action"},
                )
        elif self.goal is None:
            raise PydanticCustomError(
                "no_motion",
                "subtask `{name}` has neither a `goal` nor an `action`",
                {"name": self.name, "at": "name"},
            )
        return self


class Attach(Model):
    """Places the floating base: the robot link sits exactly on the frame and holds it there
    (any frame of an object without waypoint sets, its origin included: the run starts
    with the link closed on it)."""

    link: FrameName = Field(description="The robot link, e.g. `r2/left_leg/gripper/tip`.")
    to: FrameName = Field(description="The frame it sits on, e.g. `handrail_1/grasp`.")


class Start(_JointValues):
    """The robot's state at the start: a named pose, joint overrides, where the base is."""

    pose: Name | None = Field(default=None, description="A named pose of the robot, e.g. `stow`.")
    attach: Attach | None = Field(
        default=None, description="Places the floating base so that a link sits on a frame."
    )
    base: Pose | None = Field(
        default=None,
        description="Pose of the robot's root link in the world (instead of `attach`).",
    )

    @model_validator(mode="before")
    @classmethod
    def _one_placement(cls, data: Any) -> Any:
        _exactly_one(data, ("attach", "base"))
        return data


class Workspace(Model):
    """The planning workspace: a box of this size, re-centred on a frame before each subtask."""

    center: FrameName = Field(description="The frame the workspace is centred on.")
    size: Size3 = Field(description="Edge lengths [x, y, z] in metres.")


class FixedTolerance(Model):
    """How tightly a fixed link is held."""

    position: PositiveLength = Field(
        default=0.001, description="Radius in metres about the start position."
    )
    orientation: AngleTolerance = Field(
        default=0.005, description="Tolerance in radians about each axis."
    )


class Defaults(Model):
    """Settings for every subtask."""

    planner: PlannerOptions = Field(default=PlannerOptions(), description="Planner settings.")
    workspace: Workspace | None = Field(default=None, description="The planning workspace.")
    fixed_tolerance: FixedTolerance = Field(
        default=FixedTolerance(), description="Tolerances of fixed links."
    )


def _scene_form(value: Any) -> str | None:
    if isinstance(value, str):
        return "path"
    return "inline" if isinstance(value, dict | Scene) else None


class Operation(Model):
    """An operation: a robot, a scene, a start, named constraints and an ordered list of
    subtasks. The operator plans the sequence; r2op plans each motion."""

    version: Literal[1] = Field(description="Version of the operation language: 1.")
    name: Name = Field(description="Name of the operation.")
    description: str | None = Field(default=None, description="What this operation does.")
    robot: Annotated[str, StringConstraints(min_length=1)] = Field(
        description="A folder under robots/ (e.g. `r2c6`), or a path to a robot folder."
    )
    scene: (
        Annotated[
            Annotated[Annotated[str, StringConstraints(min_length=1)], Tag("path")]
            | Annotated[Scene, Tag("inline")],
            Discriminator(
                _scene_form,
                custom_error_type="unknown_form",
                custom_error_message="scene is a path to a scene file or a mapping with `objects:`",
            ),
        ]
        | None
    ) = Field(default=None, description="A scene file, relative to this file, or an inline scene.")
    objects: dict[Name, SceneObject] = Field(
        default_factory=dict, description="More objects, merged into the scene's."
    )
    start: Start = Field(default=Start(), description="The robot's state at the start.")
    defaults: Defaults = Field(default=Defaults(), description="Settings for every subtask.")
    constraints: dict[Name, Constraint] = Field(
        default_factory=dict, description="Named constraints, toggled per subtask by name."
    )
    subtasks: tuple[Subtask, ...] = Field(min_length=1, description="The steps, in order.")

    @model_validator(mode="after")
    def _unique_subtask_names(self) -> Operation:
        seen: set[str] = set()
        for index, subtask in enumerate(self.subtasks):
            if subtask.name in seen:
                raise PydanticCustomError(
                    "duplicate_name",
                    "two subtasks are named `{name}`",
                    {"name": subtask.name, "at": ("subtasks", index, "name")},
                )
            seen.add(subtask.name)
        return self
