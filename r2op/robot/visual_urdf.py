"""A URDF that draws r2op's collision model: what ``/robot_description`` carries to Foxglove.

Our robots' URDFs hold kinematics and mass properties only; the collision geometry lives in
``robot.yaml`` (:mod:`r2op.robot.description`). :func:`visual_urdf` returns the robot's URDF
with that geometry added to each link as ``<visual>`` and ``<collision>`` elements, so that
a viewer that reads URDF (Foxglove's URDF layer, RViz) draws the robot the planner checks.
Links, joints, inertials and everything else are copied unchanged: the kinematics, and every
link and joint name, are those of the original.

URDF has spheres, boxes, cylinders and meshes, and no capsule, so each ``robot.yaml`` shape
becomes these :class:`Primitive` objects, in the link frame:

- ``capsule`` (``a``, ``b``, ``radius``): a cylinder of the radius from ``a`` to ``b`` (its
  z axis along ``b - a``, centred between them) and a sphere at each end: three visuals (a
  capsule whose ends coincide is one sphere);
- ``sphere`` (``center``, ``radius``): a sphere;
- ``box`` (``size``, ``xyz``, ``rpy``) and ``cylinder`` (``radius``, ``length`` along z,
  ``xyz``, ``rpy``): the same URDF primitive;
- ``mesh`` (``file`` relative to the robot folder, ``scale``, ``xyz``, ``rpy``): a
  ``<mesh>`` whose ``filename`` is the file's absolute ``file://`` URI. A viewer draws it
  only if it can read that path (Foxglove's desktop app on the machine that has the robot
  folder); a ``convex`` mesh is drawn as the mesh, not as the hull the planner checks.

Sizes are padded by ``collision_margin`` by the collision world's rules
(:func:`r2op.robot.description.padded_radius`, :func:`~r2op.robot.description.padded_extent`:
radii grow by it, box sides and cylinder lengths by twice it; meshes are drawn unpadded),
unless ``padded=False``.

A URDF that already has ``<visual>`` elements (an imported robot with meshes) keeps them:
such a link is drawn by its own visuals and r2op's shapes are only added as its
``<collision>`` elements (Foxglove's *Collision* display mode shows them); ``own_visuals=False``
replaces them with r2op's. The URDF's own ``<collision>`` elements are always replaced by
r2op's collision model, which is what r2op checks. Relative mesh paths in kept visuals are
made absolute ``file://`` URIs (relative to the URDF's folder); ``package://`` and other URIs
are kept as they are.

Only the standard library is used (no pinocchio), so the function is cheap to call.
"""

from __future__ import annotations

import contextlib
import io
import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Literal

from r2op.robot.description import padded_extent, padded_radius
from r2op.robot.folder import RobotFolder

if TYPE_CHECKING:
    from r2op.robot.description import CollisionShape, RobotDescription
    from r2op.robot.model import Robot

Vector3 = tuple[float, float, float]
Colour = tuple[float, float, float, float]
PrimitiveKind = Literal["sphere", "cylinder", "box", "mesh"]

COLOUR: Colour = (0.6, 0.7, 0.9, 0.6)
"""The colour of r2op's shapes (that of the robot's shapes on ``/scene``)."""
MATERIAL = "r2op_collision"
"""The name of the material of r2op's visuals."""
_ZERO: Vector3 = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Primitive:
    """One URDF geometry in a link frame.

    Attributes:
        kind: ``sphere``, ``cylinder`` (along its z axis), ``box`` or ``mesh``.
        xyz: origin [m] in the link frame.
        rpy: fixed-axis roll, pitch, yaw [rad] of the origin, as in a URDF ``<origin>``.
        size: ``(radius,)``, ``(radius, length)``, ``(x, y, z)`` edge lengths [m], or a
            mesh's scale factors.
        filename: a mesh's URI.
        part: what of the ``robot.yaml`` shape it draws (``sphere``, ``cylinder``, ``end-a``,
            ``end-b``, ``box``, ``mesh``), for the element's name.
    """

    kind: PrimitiveKind
    xyz: Vector3
    rpy: Vector3
    size: tuple[float, ...]
    filename: str = ""
    part: str = ""

    def geometry(self) -> ET.Element:
        """The URDF ``<geometry>`` element."""
        geometry = ET.Element("geometry")
        if self.kind == "sphere":
            ET.SubElement(geometry, "sphere", radius=_number(self.size[0]))
        elif self.kind == "cylinder":
            radius, length = self.size
            ET.SubElement(geometry, "cylinder", radius=_number(radius), length=_number(length))
        elif self.kind == "box":
            ET.SubElement(geometry, "box", size=_numbers(self.size))
        else:
            ET.SubElement(geometry, "mesh", filename=self.filename, scale=_numbers(self.size))
        return geometry


def _number(value: float) -> str:
    """A URDF number: the shortest text that reads back as ``value`` to 1e-12."""
    rounded = round(float(value), 12)
    return repr(rounded if rounded != 0.0 else 0.0)


def _numbers(values: Sequence[float]) -> str:
    return " ".join(_number(v) for v in values)


def _vector(values: Sequence[float]) -> Vector3:
    return (float(values[0]), float(values[1]), float(values[2]))


def _z_to(direction: Vector3) -> Vector3:
    """``rpy`` of a rotation taking the z axis to the unit vector ``direction``: a pitch of
    the angle from z, then a yaw to its azimuth (``R = Rz(yaw) Ry(pitch)``)."""
    x, y, z = direction
    pitch = math.acos(max(-1.0, min(1.0, z)))
    yaw = math.atan2(y, x) if math.hypot(x, y) > 1e-12 else 0.0
    return (0.0, pitch, yaw)


def primitives(
    shape: CollisionShape, margin: float = 0.0, folder: Path | None = None
) -> list[Primitive]:
    """The URDF primitives that draw one ``robot.yaml`` shape (see the module docstring),
    padded by ``margin`` [m]; mesh files are relative to the robot ``folder``.

    """
    capsule = shape.capsule
    if capsule is not None:
        a, b = _vector(capsule.a), _vector(capsule.b)
        radius = padded_radius(float(capsule.radius), margin)
        axis = (b[0] - a[0], b[1] - a[1], b[2] - a[2])
        length = math.sqrt(sum(c * c for c in axis))
        if length < 1e-9:
            return [Primitive("sphere", a, _ZERO, (radius,), part="sphere")]
        middle = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2)
        direction = (axis[0] / length, axis[1] / length, axis[2] / length)
        return [
            Primitive("cylinder", middle, _z_to(direction), (radius, length), part="cylinder"),
            Primitive("sphere", a, _ZERO, (radius,), part="end-a"),
            Primitive("sphere", b, _ZERO, (radius,), part="end-b"),
        ]
    sphere = shape.sphere
    if sphere is not None:
        radius = padded_radius(float(sphere.radius), margin)
        return [Primitive("sphere", _vector(sphere.center), _ZERO, (radius,), part="sphere")]
    box = shape.box
    if box is not None:
        size = tuple(padded_extent(float(s), margin) for s in box.size)
        return [Primitive("box", _vector(box.xyz), _vector(box.rpy), size, part="box")]
    cylinder = shape.cylinder
    if cylinder is not None:
        radius = padded_radius(float(cylinder.radius), margin)
        size = (radius, padded_extent(float(cylinder.length), margin))
        xyz, rpy = _vector(cylinder.xyz), _vector(cylinder.rpy)
        return [Primitive("cylinder", xyz, rpy, size, part="cylinder")]
    mesh = shape.mesh
    if mesh is not None:
        path = Path(str(mesh.file))
        if not path.is_absolute():
            path = (folder or Path.cwd()) / path
        uri = path.resolve().as_uri()
        scale = _vector(mesh.scale)
        return [Primitive("mesh", _vector(mesh.xyz), _vector(mesh.rpy), scale, uri, "mesh")]
    raise AssertionError(f"a collision shape of no kind: {shape!r}")  # the model forbids it


def _element(
    tag: Literal["visual", "collision"], name: str, primitive: Primitive, colour: Colour
) -> ET.Element:
    element = ET.Element(str(tag), name=name)
    ET.SubElement(element, "origin", xyz=_numbers(primitive.xyz), rpy=_numbers(primitive.rpy))
    element.append(primitive.geometry())
    if tag == "visual":
        material = ET.SubElement(element, "material", name=MATERIAL)
        ET.SubElement(material, "color", rgba=_numbers(colour))
    return element


def _absolute_mesh_paths(link: ET.Element, urdf_folder: Path) -> None:
    """Make the relative (and bare absolute) mesh paths of a link's visuals ``file://`` URIs."""
    for mesh in link.iterfind("visual/geometry/mesh"):
        filename = mesh.get("filename", "")
        if filename and "://" not in filename:
            path = Path(filename)
            mesh.set("filename", (path if path.is_absolute() else urdf_folder / path).as_uri())


def _parse(text: str) -> ET.Element:
    """The root of URDF ``text``, comments kept, its namespace prefixes registered so that
    they are written back as they were."""
    for _, (prefix, uri) in ET.iterparse(io.StringIO(text), events=("start-ns",)):
        if prefix:
            with contextlib.suppress(ValueError):  # a prefix like ns0: ElementTree's own
                ET.register_namespace(prefix, uri)
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
    return ET.fromstring(text, parser=parser)


def add_collision_visuals(
    urdf: str,
    description: RobotDescription,
    folder: Path,
    *,
    padded: bool = True,
    own_visuals: bool = True,
    colour: Colour = COLOUR,
) -> str:
    """URDF text ``urdf`` with the collision model of ``description`` drawn on its links.

    Args:
        urdf: the robot's URDF.
        description: its ``robot.yaml``.
        folder: the robot folder (mesh files are relative to it; the URDF is
            ``folder / description.urdf``).
        padded: pad the shapes by ``collision_margin`` as the collision world does.
        own_visuals: keep the links' own ``<visual>`` elements (and draw r2op's shapes on
            those links as ``<collision>`` only); ``False`` replaces them with r2op's.
        colour: r, g, b, a in [0, 1] of r2op's visuals.

    Raises:
        xml.etree.ElementTree.ParseError: ``urdf`` is not XML.
        ValueError: the collision model names a link the URDF does not have.
    """
    root = _parse(urdf)
    links = {link.get("name", ""): link for link in root.findall("link")}
    unknown = sorted(set(description.collision) - set(links))
    if unknown:
        raise ValueError(f"collision shapes on links the URDF does not have: {unknown}")
    urdf_folder = (folder / description.urdf).parent
    margin = description.collision_margin if padded else 0.0
    for name, link in links.items():
        for old in link.findall("collision"):
            link.remove(old)
        drawn = [
            (f"r2op/{k}/{primitive.part}", primitive)
            for k, shape in enumerate(description.collision.get(name, ()))
            for primitive in primitives(shape, margin, folder)
        ]
        keep = own_visuals and link.find("visual") is not None
        if keep:
            _absolute_mesh_paths(link, urdf_folder)
        else:
            for old in link.findall("visual"):
                link.remove(old)
            link.extend(_element("visual", n, p, colour) for n, p in drawn)
        link.extend(_element("collision", n, p, colour) for n, p in drawn)
    root.insert(
        0,
        ET.Comment(
            " r2op: the <visual> and <collision> elements draw r2op's collision model "
            "(robot.yaml); kinematics as in the robot's URDF "
        ),
    )
    ET.indent(root, space="  ")
    return '<?xml version="1.0"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def visual_urdf(
    source: Robot | RobotFolder,
    *,
    padded: bool = True,
    own_visuals: bool = True,
    colour: Colour = COLOUR,
) -> str:
    """The URDF of a robot (or robot folder) with its collision model drawn on its links:
    :func:`add_collision_visuals` of its URDF file, with the same options."""
    folder = source if isinstance(source, RobotFolder) else source.folder
    text = folder.urdf_path.read_text(encoding="utf-8")
    return add_collision_visuals(
        text, folder.description, folder.path, padded=padded, own_visuals=own_visuals, colour=colour
    )
