"""A light reader of the kinematic part of a URDF: links, joints, origins, axes and limits.

It needs only the standard library, so that commands which only need names and chain
structure (``r2op validate``) do not pay for importing pinocchio.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from r2op.errors import RobotDescriptionError

Vector3 = tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class UrdfJoint:
    """One URDF joint.

    Attributes:
        name: joint name.
        type: ``revolute``, ``continuous``, ``prismatic`` or ``fixed``.
        parent: parent link name.
        child: child link name.
        xyz: origin translation in the parent link frame [m].
        rpy: origin rotation (fixed-axis roll, pitch, yaw) in the parent link frame [rad].
        axis: joint axis in the child link frame (unit vector).
        lower: lower position limit [rad or m] (``-inf`` when unlimited).
        upper: upper position limit [rad or m] (``inf`` when unlimited).
        velocity: URDF velocity limit [rad/s or m/s] (``inf`` when absent).
    """

    name: str
    type: str
    parent: str
    child: str
    xyz: Vector3
    rpy: Vector3
    axis: Vector3
    lower: float
    upper: float
    velocity: float

    @property
    def moves(self) -> bool:
        """True for a joint with a degree of freedom."""
        return self.type != "fixed"


@dataclass(frozen=True, slots=True)
class UrdfTree:
    """The link tree of a URDF: every link once, joints in file order."""

    name: str
    root: str
    links: tuple[str, ...]
    joints: tuple[UrdfJoint, ...]

    def joint_to(self, link: str) -> UrdfJoint | None:
        """The joint whose child is ``link`` (``None`` for the root)."""
        for joint in self.joints:
            if joint.child == link:
                return joint
        return None


def _vector(text: str | None, default: Vector3) -> Vector3:
    if text is None:
        return default
    values = [float(v) for v in text.split()]
    if len(values) != 3:
        raise ValueError(f"expected 3 numbers, got {text!r}")
    return (values[0], values[1], values[2])


def _float(text: str | None, default: float) -> float:
    return default if text is None else float(text)


def read_urdf(path: Path) -> UrdfTree:
    """Read the kinematic tree of the URDF at ``path``.

    Raises:
        RobotDescriptionError: the file is missing, not XML, or not a single tree.
    """
    return urdf_tree(parse_urdf(path), path)


def parse_urdf(path: Path) -> ET.Element:
    """The ``<robot>`` element of the URDF at ``path``.

    Raises:
        RobotDescriptionError: the file is missing or not XML.
    """
    try:
        return ET.parse(path).getroot()
    except (OSError, ET.ParseError) as error:
        raise RobotDescriptionError(f"cannot read URDF {path}: {error}") from error


def urdf_tree(root: ET.Element, path: Path) -> UrdfTree:
    """The kinematic tree of a URDF's ``<robot>`` element, read from ``path`` (named in
    errors, and the robot's name when the element has none).

    Raises:
        RobotDescriptionError: it is not a single tree.
    """
    try:
        # the robot's own links and joints: a <transmission> also holds <joint> elements
        links = tuple(link.attrib["name"] for link in root.findall("link"))
        joints = tuple(_joint(element) for element in root.findall("joint"))
    except (KeyError, ValueError, AttributeError) as error:
        raise RobotDescriptionError(f"malformed URDF {path}: {error}") from error
    children = {joint.child for joint in joints}
    roots = [link for link in links if link not in children]
    if len(roots) != 1:
        raise RobotDescriptionError(f"URDF {path} must have exactly one root link, has {roots}")
    return UrdfTree(
        name=root.attrib.get("name", path.stem), root=roots[0], links=links, joints=joints
    )


def _joint(element: ET.Element) -> UrdfJoint:
    origin = element.find("origin")
    axis = element.find("axis")
    limit = element.find("limit")
    parent = element.find("parent")
    child = element.find("child")
    if parent is None or child is None:
        raise ValueError(f"joint {element.attrib.get('name')} lacks a parent or child")
    joint_type = element.attrib["type"]
    lower, upper = -float("inf"), float("inf")
    if limit is not None and joint_type not in ("continuous", "fixed"):
        lower = _float(limit.attrib.get("lower"), 0.0)
        upper = _float(limit.attrib.get("upper"), 0.0)
    return UrdfJoint(
        name=element.attrib["name"],
        type=joint_type,
        parent=parent.attrib["link"],
        child=child.attrib["link"],
        xyz=_vector(origin.attrib.get("xyz") if origin is not None else None, (0.0, 0.0, 0.0)),
        rpy=_vector(origin.attrib.get("rpy") if origin is not None else None, (0.0, 0.0, 0.0)),
        axis=_vector(axis.attrib.get("xyz") if axis is not None else None, (1.0, 0.0, 0.0)),
        lower=lower,
        upper=upper,
        velocity=_float(limit.attrib.get("velocity") if limit is not None else None, float("inf")),
    )
