"""The robot folder's ``robot.yaml``: what a URDF cannot say.

A robot folder holds a URDF (kinematics and mass properties) and ``robot.yaml``: planning
groups, end effectors and their tip frames, named poses, trajectory limits, collision
geometry per link (r2op's own capsules and spheres, or the boxes, cylinders and meshes
``r2op robot import`` takes from a URDF), the disabled collision pairs found by ``r2op robot
gen-acm``, and the ARGOS gimbal when the robot hangs in one. Lengths are in metres, angles
in radians.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    GetJsonSchemaHandler,
    field_validator,
    model_validator,
)
from pydantic.json_schema import JsonSchemaValue
from pydantic_core import CoreSchema

Vector3 = tuple[float, float, float]
PositiveLength = Annotated[float, Field(gt=0.0, allow_inf_nan=False)]


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class CapsuleGeometry(_Model):
    """A capsule: all points within ``radius`` of the segment from ``a`` to ``b``.

    ``a`` and ``b`` are in the link frame [m].
    """

    a: Vector3
    b: Vector3
    radius: PositiveLength


class SphereGeometry(_Model):
    """A sphere of ``radius`` about ``center`` (link frame) [m]."""

    center: Vector3
    radius: PositiveLength


class _Placed(_Model):
    """A shape placed in its link frame by ``xyz`` [m] and fixed-axis ``rpy`` [rad], as a
    URDF ``<origin>``."""

    xyz: Vector3 = (0.0, 0.0, 0.0)
    rpy: Vector3 = (0.0, 0.0, 0.0)


class BoxGeometry(_Placed):
    """A box of edge lengths ``size`` [m], centred on its origin."""

    size: tuple[PositiveLength, PositiveLength, PositiveLength]


class CylinderGeometry(_Placed):
    """A cylinder of ``radius`` and ``length`` [m] along its z axis, centred on its origin."""

    radius: PositiveLength
    length: PositiveLength


class MeshGeometry(_Placed):
    """A triangle mesh file (STL, OBJ, DAE: what coal's loader reads).

    Attributes:
        file: the mesh, relative to the robot folder.
        scale: factors on the file's coordinates (0.001 for millimetres).
        convex: check the mesh's convex hull (fast, conservative) rather than its triangles.
    """

    file: str
    scale: Vector3 = (1.0, 1.0, 1.0)
    convex: bool = True


SHAPE_KINDS = ("capsule", "sphere", "box", "cylinder", "mesh")


def padded_radius(radius: float, margin: float) -> float:
    """A radius grown by a ``collision_margin`` of ``margin`` [m]: by the margin."""
    return radius + margin


def padded_extent(extent: float, margin: float) -> float:
    """A box's side or a cylinder's length grown by a ``collision_margin`` of ``margin``
    [m]: by twice the margin, one at each end."""
    return extent + 2 * margin


class CollisionShape(_Model):
    """One collision primitive of a link: exactly one of ``capsule``, ``sphere``, ``box``,
    ``cylinder`` or ``mesh``."""

    capsule: CapsuleGeometry | None = None
    sphere: SphereGeometry | None = None
    box: BoxGeometry | None = None
    cylinder: CylinderGeometry | None = None
    mesh: MeshGeometry | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> CollisionShape:
        if sum(getattr(self, kind) is not None for kind in SHAPE_KINDS) != 1:
            raise ValueError(f"give exactly one of {', '.join(SHAPE_KINDS)}")
        return self

    @property
    def kind(self) -> str:
        """Which of :data:`SHAPE_KINDS` this shape is."""
        return next(kind for kind in SHAPE_KINDS if getattr(self, kind) is not None)


class Group(_Model):
    """A planning group: its joints, given directly, as a chain, or as a union of groups.

    Attributes:
        joints: joint names.
        chain: ``[base_link, tip_link]``: every moving joint on the path between them.
        groups: names of other groups whose joints this one joins (in order).
        floating_base: the free-flyer base moves with this group.
    """

    joints: tuple[str, ...] = ()
    chain: tuple[str, str] | None = None
    groups: tuple[str, ...] = ()
    floating_base: bool = False


class EndEffector(_Model):
    """An end effector: the tip frame operators constrain, and the links that touch things.

    Attributes:
        tip: the frame goals are usually given for (e.g. ``r2/left_palm``).
        group: the planning group that moves it.
        links: link-name patterns of the effector itself (fingers, jaws), for the ACM.
        gripper: true for a leg gripper that can hold a handrail (and so root the robot).
    """

    tip: str
    group: str
    links: tuple[str, ...] = ()
    gripper: bool = False


class Limits(_Model):
    """Trajectory-generation limits per joint, keyed by joint-name glob patterns.

    The first pattern (in file order) that matches a joint gives its limit. Every joint must
    be matched.

    Attributes:
        velocity: [rad/s] per pattern.
        acceleration: [rad/s²] per pattern.
    """

    velocity: dict[str, PositiveLength]
    acceleration: dict[str, PositiveLength]


DisabledReason = Literal["adjacent", "never", "always", "default", "user"]
"""Why a pair is disabled: MoveIt's reasons (``default``: in contact in the default pose)."""


class Argos(_Model):
    """The ARGOS gravity-offload gimbal that carries the robot (R2's test rig).

    Attributes:
        frame: the torso frame the gimbal holds level.
    """

    frame: str


class DisabledPair(_Model):
    """A pair of links never checked against each other, and why."""

    a: str
    b: str
    reason: DisabledReason

    @model_validator(mode="before")
    @classmethod
    def _from_list(cls, value: object) -> object:
        if isinstance(value, list | tuple) and len(value) == 3:
            return {"a": value[0], "b": value[1], "reason": value[2]}
        return value

    @classmethod
    def __get_pydantic_json_schema__(
        cls, core_schema: CoreSchema, handler: GetJsonSchemaHandler
    ) -> JsonSchemaValue:
        """Either form ``robot.yaml`` uses: ``{a, b, reason}`` or ``[a, b, reason]`` (what
        ``gen-acm`` writes). ``prefixItems`` types each place for 2020-12 validators; the
        length and ``items`` alone still hold for draft-07 ones (VS Code's YAML extension)."""
        mapping = handler.resolve_ref_schema(handler(core_schema))
        reason = mapping["properties"]["reason"]
        listed = {
            "type": "array",
            "minItems": 3,
            "maxItems": 3,
            "items": {"type": "string"},
            "prefixItems": [{"type": "string"}, {"type": "string"}, reason],
        }
        return {
            "title": mapping.get("title", cls.__name__),
            "description": mapping.get("description", ""),
            "anyOf": [
                {k: v for k, v in mapping.items() if k not in ("title", "description")},
                listed,
            ],
        }


class RobotDescription(_Model):
    """The contents of a robot folder's ``robot.yaml``.

    Attributes:
        name: robot name, as operations refer to it.
        urdf: the URDF file, relative to the robot folder.
        base: the link carrying the free-flyer joint (the URDF root).
        torso: the frame that roots upper-body motions (default: ``base``).
        free_floating: subtasks may plan with no grounded (tightly held) frame.
        groups: planning groups by name.
        end_effectors: end effectors by name.
        poses: named poses: a value [rad] for every moving joint.
        limits: trajectory-generation limits.
        collision: collision primitives per link (link frame).
        collision_margin: padding added to every primitive radius [m].
        disabled_collisions: link pairs never checked (adjacent, never or always in contact).
        argos: the gravity-offload gimbal the simulator models (none: no gimbal).
    """

    name: str
    urdf: str
    base: str
    torso: str | None = None
    free_floating: bool = False
    groups: dict[str, Group]
    end_effectors: dict[str, EndEffector] = {}
    poses: dict[str, dict[str, float]] = {}
    limits: Limits
    collision: dict[str, tuple[CollisionShape, ...]] = {}
    collision_margin: Annotated[float, Field(ge=0.0, allow_inf_nan=False)] = 0.0
    disabled_collisions: tuple[DisabledPair, ...] = ()
    argos: Argos | None = None

    @field_validator("poses")
    @classmethod
    def _finite_poses(cls, poses: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
        for pose, joints in poses.items():
            for joint, value in joints.items():
                if not math.isfinite(value):
                    raise ValueError(f"pose {pose}: {joint} must be finite, got {value}")
        return poses


def read_description(path: Path) -> RobotDescription:
    """Parse ``robot.yaml`` at ``path`` (raises pydantic's ValidationError or OSError)."""
    import yaml

    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    with path.open(encoding="utf-8") as stream:
        data = yaml.load(stream, Loader=loader)
    return RobotDescription.model_validate(data)
