"""``r2op robot import``: a robot folder from a MoveIt/pinocchio robot (URDF + SRDF).

What comes from where:

* the URDF is copied as it is (kinematics, inertias); a ``continuous`` joint becomes a
  ``revolute`` one limited to [−π, π] (r2op's configurations hold one angle per joint);
* ``collision:`` from the URDF's ``<collision>`` elements: boxes, cylinders and spheres as
  they are, meshes copied into ``meshes/`` (their ``package://``, ``file://`` or relative
  paths resolved) and checked by their convex hull (``mesh="convex"``) or their triangles
  (``mesh="bvh"``);
* from the SRDF: groups (joints, links as their parent joints, chains, subgroups; the
  floating virtual joint as ``floating_base``), end effectors, group states as named poses
  (joints a state leaves out take the robot's neutral value, clipped into its limits) and
  ``disable_collisions`` with their reasons;
* a group ``whole_body`` (every moving joint with the floating base) unless one exists;
* limits: the URDF's velocity limits times ``velocity_scale``, accelerations
  ``acceleration_ratio`` times the velocity [1/s] (a URDF has no acceleration limit).

The ARGOS gimbal and the handrail grippers are R2's: an imported robot has neither unless
asked for (``argos_frame``). What cannot be taken over becomes a warning naming it.
"""

from __future__ import annotations

import glob
import math
import os
import shutil
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, get_args

from r2op import yaml_text
from r2op.errors import RobotDescriptionError
from r2op.robot.description import DisabledReason
from r2op.robot.folder import DESCRIPTION_FILE
from r2op.robot.graph import KinematicGraph
from r2op.robot.srdf import Srdf, SrdfGroup, read_srdf
from r2op.robot.urdf import UrdfTree, parse_urdf, urdf_tree

MeshMode = Literal["convex", "bvh"]
MESH_FOLDER = "meshes"
WHOLE_BODY = "whole_body"


@dataclass
class ImportReport:
    """What an import made, and what it could not take over.

    Attributes:
        folder: the robot folder written.
        name: the robot's name.
        shapes: collision shapes by kind (``box``, ``mesh``, …).
        meshes: mesh files copied.
        groups, poses, end_effectors, disabled_pairs: counts written to ``robot.yaml``.
        warnings: one sentence per thing not taken over, naming it.
    """

    folder: Path
    name: str
    shapes: dict[str, int] = field(default_factory=dict)
    meshes: int = 0
    groups: int = 0
    poses: int = 0
    end_effectors: int = 0
    disabled_pairs: int = 0
    warnings: list[str] = field(default_factory=list)


def _vector(text: str | None, default: tuple[float, float, float]) -> list[float]:
    if text is None:
        return list(default)
    values = [float(v) for v in text.split()]
    if len(values) == 1:
        values *= 3
    if len(values) != 3:
        raise ValueError(f"expected 3 numbers, got {text!r}")
    return values


class _MeshResolver:
    """Resolves URDF mesh file names and copies each file once into the robot folder."""

    def __init__(self, urdf: Path, package_dirs: Sequence[Path], out: Path) -> None:
        self.urdf = urdf
        self.roots = [Path(p) for p in package_dirs]
        self.roots += [Path(p) for p in os.environ.get("ROS_PACKAGE_PATH", "").split(":") if p]
        self.out = out
        self.copied: dict[Path, str] = {}

    def _package(self, package: str, rest: str) -> Path | None:
        """``package://package/rest``: under a package folder (``DIR/package``, or ``DIR``
        itself when it is the package), else in the package that holds the URDF."""
        for root in self.roots:
            folder = root if root.name == package else root / package
            if (folder / rest).is_file():
                return folder / rest
        for ancestor in self.urdf.resolve().parents:  # the URDF inside its own package
            if ancestor.name == package and (ancestor / rest).is_file():
                return ancestor / rest
        return None

    def source(self, filename: str) -> Path | None:
        """The file ``filename`` names (``None`` if it cannot be found)."""
        if filename.startswith("package://"):
            package, _, rest = filename[len("package://") :].partition("/")
            return self._package(package, rest)
        if filename.startswith("file://"):
            path = Path(filename[len("file://") :])
        else:
            path = Path(filename)
            if not path.is_absolute():
                path = self.urdf.parent / path
        return path if path.is_file() else None

    def copy(self, source: Path) -> str:
        """Copy ``source`` under ``meshes/`` (once); its path relative to the robot folder."""
        source = source.resolve()
        if source in self.copied:
            return self.copied[source]
        relative = Path(MESH_FOLDER) / source.parent.name / source.name
        stem, suffix, k = relative.stem, relative.suffix, 1
        while (self.out / relative).exists():
            k += 1
            relative = relative.with_name(f"{stem}_{k}{suffix}")
        (self.out / relative).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, self.out / relative)
        self.copied[source] = relative.as_posix()
        return relative.as_posix()


def _collision_shapes(
    root: ET.Element, meshes: _MeshResolver, mode: MeshMode, report: ImportReport
) -> dict[str, list[dict[str, Any]]]:
    """``robot.yaml``'s ``collision:`` from the ``<collision>`` elements of a URDF's root."""
    collision: dict[str, list[dict[str, Any]]] = {}
    for link in root.findall("link"):
        name = link.attrib["name"]
        for k, element in enumerate(link.findall("collision")):
            where = f"link {name} <collision> {k + 1}"
            origin = element.find("origin")
            placed = {
                key: value
                for key in ("xyz", "rpy")
                if (value := _vector(origin.get(key) if origin is not None else None, (0, 0, 0)))
                != [0, 0, 0]
            }
            geometry = element.find("geometry")
            shape = None if geometry is None or len(geometry) == 0 else geometry[0]
            if shape is None:
                report.warnings.append(f"{where}: no geometry, left out")
                continue
            entry: dict[str, Any]
            if shape.tag == "box":
                entry = {"box": {"size": _vector(shape.attrib["size"], (0, 0, 0)), **placed}}
            elif shape.tag == "cylinder":
                entry = {
                    "cylinder": {
                        "radius": float(shape.attrib["radius"]),
                        "length": float(shape.attrib["length"]),
                        **placed,
                    }
                }
            elif shape.tag == "sphere":
                center = placed.get("xyz", [0.0, 0.0, 0.0])  # a sphere does not turn
                entry = {"sphere": {"center": center, "radius": float(shape.attrib["radius"])}}
            elif shape.tag == "mesh":
                filename = shape.attrib.get("filename", "")
                source = meshes.source(filename)
                if source is None:
                    report.warnings.append(
                        f"{where}: mesh {filename} not found (give --package-dir), left out"
                    )
                    continue
                scale = _vector(shape.attrib.get("scale"), (1, 1, 1))
                entry = {
                    "mesh": {
                        "file": meshes.copy(source),
                        **({"scale": scale} if scale != [1, 1, 1] else {}),
                        **placed,
                        "convex": mode == "convex",
                    }
                }
            else:
                report.warnings.append(f"{where}: <{shape.tag}> is not a URDF shape, left out")
                continue
            collision.setdefault(name, []).append(entry)
            kind = next(iter(entry))
            report.shapes[kind] = report.shapes.get(kind, 0) + 1
    report.meshes = len(meshes.copied)
    return collision


def _continuous_as_revolute(root: ET.Element, urdf: Path, out: Path, report: ImportReport) -> None:
    """Copy the URDF ``urdf`` (its parsed ``root``) to ``out``, each ``continuous`` joint
    made revolute in [−π, π], in ``root`` too."""
    changed = []
    for joint in root.findall("joint"):
        kind = joint.attrib.get("type")
        if kind in ("planar", "floating"):
            raise RobotDescriptionError(
                f"joint {joint.attrib.get('name')} is {kind}: r2op robots have one free-flyer "
                "root and 1-DoF joints below it"
            )
        if kind == "continuous":
            joint.attrib["type"] = "revolute"
            limit = joint.find("limit")
            if limit is None:
                limit = ET.SubElement(joint, "limit", effort="0", velocity="1")
            limit.attrib["lower"] = repr(-math.pi)
            limit.attrib["upper"] = repr(math.pi)
            changed.append(joint.attrib["name"])
    if not changed:
        shutil.copyfile(urdf, out)
        return
    ET.ElementTree(root).write(out, encoding="unicode", xml_declaration=True)
    report.warnings.append(f"continuous joints made revolute in [-pi, pi]: {', '.join(changed)}")


def _group(
    group: SrdfGroup, tree: UrdfTree, graph: KinematicGraph, floating: set[str]
) -> tuple[dict[str, Any], list[str]]:
    """One SRDF group as a ``robot.yaml`` group, and warnings."""
    moving = {j.name for j in tree.joints if j.moves}
    warnings = []
    joints: list[str] = []
    base = False
    for joint in group.joints:
        if joint in floating:
            base = True
        elif joint in moving:
            joints.append(joint)
        elif joint not in {j.name for j in tree.joints}:
            warnings.append(f"group {group.name}: joint {joint} is not in the URDF, left out")
    for link in group.links:
        parent = tree.joint_to(link)
        if link not in tree.links:
            warnings.append(f"group {group.name}: link {link} is not in the URDF, left out")
        elif parent is not None and parent.moves:
            joints.append(parent.name)
    entry: dict[str, Any] = {}
    for k, (start, tip) in enumerate(group.chains):
        if start not in tree.links or tip not in tree.links:
            warnings.append(f"group {group.name}: chain {start} → {tip} is not in the URDF")
        elif k == 0:
            entry["chain"] = [start, tip]
        else:
            joints += graph.moving_joints_between(start, tip)
    if joints:
        entry["joints"] = list(dict.fromkeys(joints))
    if "chain" in entry and "joints" in entry:  # listed and chained: once
        chained = set(graph.moving_joints_between(*entry["chain"]))
        entry["joints"] = [j for j in entry["joints"] if j not in chained]
        if not entry["joints"]:
            del entry["joints"]
    if group.subgroups:
        entry["groups"] = list(group.subgroups)
    if base:
        entry["floating_base"] = True
    return entry, warnings


def _effector_group(
    srdf_group: str,
    parent_group: str | None,
    tip: str,
    groups: dict[str, dict[str, Any]],
    resolved: dict[str, set[str]],
    tree: UrdfTree,
) -> str | None:
    """The group that moves an end effector mounted on ``tip``."""
    if parent_group in groups:
        return parent_group
    joint = tree.joint_to(tip)
    chain_joints: set[str] = set()
    link = tip
    while joint is not None:  # the moving joints above the tip
        if joint.moves:
            chain_joints.add(joint.name)
        link = joint.parent
        joint = tree.joint_to(link)
    for name in (srdf_group, *sorted(groups, key=lambda g: len(resolved.get(g, ())))):
        if name in groups and resolved.get(name, set()) & chain_joints:
            return name
    return None


def _resolve_groups(
    groups: dict[str, dict[str, Any]], graph: KinematicGraph
) -> dict[str, set[str]]:
    resolved: dict[str, set[str]] = {}

    def members(name: str, stack: tuple[str, ...]) -> set[str]:
        if name in resolved:
            return resolved[name]
        if name in stack or name not in groups:
            return set()
        entry = groups[name]
        out = set(entry.get("joints", ()))
        if "chain" in entry:
            out |= set(graph.moving_joints_between(*entry["chain"]))
        for sub in entry.get("groups", ()):
            out |= members(sub, (*stack, name))
        resolved[name] = out
        return out

    for name in groups:
        members(name, ())
    return resolved


def _group_links(group: SrdfGroup, tree: UrdfTree, graph: KinematicGraph) -> list[str]:
    """The links of an SRDF group: listed, moved by its joints, and along its chains."""
    links = [link for link in group.links if link in tree.links]
    links += [j.child for j in tree.joints if j.name in group.joints]
    for start, tip in group.chains:
        if start in tree.links and tip in tree.links:
            links += [start, *(edge.child for edge in graph.path(start, tip))]
    return list(dict.fromkeys(links))


def _mimics(root: ET.Element) -> dict[str, tuple[str, float, float]]:
    """Mimic joints of a URDF's root: joint → (the joint it follows, multiplier, offset)."""
    out = {}
    for joint in root.findall("joint"):
        mimic = joint.find("mimic")
        if mimic is not None and "joint" in mimic.attrib:
            out[joint.attrib["name"]] = (
                mimic.attrib["joint"],
                float(mimic.attrib.get("multiplier", 1.0)),
                float(mimic.attrib.get("offset", 0.0)),
            )
    return out


def _neutral(tree: UrdfTree) -> dict[str, float]:
    return {
        j.name: min(max(0.0, j.lower), j.upper) if math.isfinite(j.lower) else 0.0
        for j in tree.joints
        if j.moves
    }


def _limits(
    tree: UrdfTree, velocity_scale: float, acceleration_ratio: float, report: ImportReport
) -> dict[str, dict[str, float]]:
    velocity: dict[str, float] = {}
    defaulted = []
    for joint in tree.joints:
        if not joint.moves:
            continue
        value = joint.velocity
        if not (math.isfinite(value) and value > 0.0):
            defaulted.append(joint.name)
            value = 1.0
        velocity[glob.escape(joint.name)] = round(value * velocity_scale, 6)
    if defaulted:
        report.warnings.append(
            f"no URDF velocity limit for {', '.join(defaulted)}: 1.0 used (times the scale)"
        )
    return {
        "velocity": velocity,
        "acceleration": {k: round(v * acceleration_ratio, 6) for k, v in velocity.items()},
    }


FLOW_WIDTH = 80
"""Lists and mappings that fit this many characters are written on one line."""


def _fits(data: dict[str, Any] | list[Any]) -> bool:
    """Whether ``data`` goes on one line: its flow text fits :data:`FLOW_WIDTH`."""
    return len(yaml_text.flow_text(data, allow_unicode=False)) <= FLOW_WIDTH


def import_robot(
    urdf: Path,
    srdf: Path | None,
    out: Path,
    *,
    package_dirs: Iterable[Path] = (),
    name: str | None = None,
    torso: str | None = None,
    mesh: MeshMode = "convex",
    velocity_scale: float = 1.0,
    acceleration_ratio: float = 2.0,
    argos_frame: str | None = None,
) -> ImportReport:
    """Write robot folder ``out`` (an empty or new folder) from ``urdf`` and ``srdf``.

    Raises:
        RobotDescriptionError: the files are unreadable, or the robot cannot be a r2op robot
            (a planar or floating joint, an unknown ``torso``).
    """
    document = parse_urdf(urdf)  # the only reading of the URDF
    tree = urdf_tree(document, urdf)
    parsed: Srdf | None = read_srdf(srdf) if srdf is not None else None
    robot_name = name or (parsed.name if parsed is not None else tree.name)
    out.mkdir(parents=True, exist_ok=True)
    report = ImportReport(folder=out, name=robot_name)
    urdf_name = f"{robot_name}.urdf"
    _continuous_as_revolute(document, urdf, out / urdf_name, report)
    tree = urdf_tree(document, out / urdf_name)  # what the written URDF says
    graph = KinematicGraph.from_urdf(tree)
    for link, what in ((torso, "torso"), (argos_frame, "argos frame")):
        if link is not None and link not in tree.links:
            raise RobotDescriptionError(f"{what} {link} is not a link of {urdf}")
    try:
        collision = _collision_shapes(
            document, _MeshResolver(urdf, list(package_dirs), out), mesh, report
        )
    except (KeyError, ValueError) as error:
        raise RobotDescriptionError(f"malformed <collision> in {urdf}: {error!r}") from error

    groups: dict[str, dict[str, Any]] = {}
    effectors: dict[str, dict[str, Any]] = {}
    poses: dict[str, dict[str, float]] = {}
    disabled: list[list[str]] = []
    if parsed is not None:
        floating = {v.name for v in parsed.virtual_joints if v.type == "floating"}
        for v in parsed.virtual_joints:
            if v.child_link != tree.root:
                report.warnings.append(
                    f"virtual joint {v.name} holds {v.child_link}, not the root {tree.root}: "
                    "r2op's base is the root"
                )
            if v.type == "planar":
                report.warnings.append(f"virtual joint {v.name} is planar: the base moves freely")
        for group in parsed.groups:
            entry, warnings = _group(group, tree, graph, floating)
            report.warnings += warnings
            if entry:
                groups[group.name] = entry
            else:
                report.warnings.append(f"group {group.name} moves no joint, left out")
        for group_name, entry in groups.items():  # subgroups undefined or left out above
            for sub in entry.get("groups", ()):
                if sub not in groups:
                    report.warnings.append(
                        f"group {group_name}: subgroup {sub} is not defined, left out"
                    )
            if "groups" in entry:
                entry["groups"] = [g for g in entry["groups"] if g in groups]
        resolved = _resolve_groups(groups, graph)
        for effector in parsed.end_effectors:
            if effector.parent_link not in tree.links:
                report.warnings.append(
                    f"end effector {effector.name}: {effector.parent_link} is not a link"
                )
                continue
            moved_by = _effector_group(
                effector.group, effector.parent_group, effector.parent_link, groups, resolved, tree
            )
            if moved_by is None:
                report.warnings.append(
                    f"end effector {effector.name}: no group moves {effector.parent_link}"
                )
                continue
            own = next((g for g in parsed.groups if g.name == effector.group), None)
            if moved_by != effector.group and own is not None:  # MoveIt's hand group
                links = _group_links(own, tree, graph)
            else:
                links = graph.subtree(effector.parent_link)
                report.warnings.append(
                    f"end effector {effector.name}: the SRDF names no hand group; its links "
                    f"are those below {effector.parent_link}"
                )
            effectors[effector.name] = {
                "tip": effector.parent_link,
                "group": moved_by,
                "links": sorted({glob.escape(link) for link in links}),
            }
        neutral = _neutral(tree)
        mimics = _mimics(document)
        if mimics:
            report.warnings.append(
                f"mimic joints {', '.join(mimics)}: independent joints in r2op (they follow "
                "their joints in the imported poses only)"
            )
        bounds = {j.name: (j.lower, j.upper) for j in tree.joints if j.moves}
        for state in parsed.group_states:
            values = dict(neutral)
            skipped = []
            for joint, value in state.values.items():
                if joint not in bounds or len(value) != 1:
                    skipped.append(joint)
                    continue
                lower, upper = bounds[joint]
                values[joint] = min(max(value[0], lower), upper)
            for joint, (source, multiplier, offset) in mimics.items():
                if joint in bounds and source in state.values and joint not in state.values:
                    lower, upper = bounds[joint]
                    values[joint] = min(max(multiplier * values[source] + offset, lower), upper)
            if skipped:
                report.warnings.append(
                    f"group state {state.name}: {', '.join(skipped)} not a 1-DoF joint of the "
                    "URDF, left out"
                )
            poses[state.name] = values
        for pair in parsed.disabled:
            reason = pair.reason.lower()
            if reason not in get_args(DisabledReason):
                report.warnings.append(
                    f"disable_collisions {pair.a} {pair.b}: reason {pair.reason!r} kept as user"
                )
                reason = "user"
            if pair.a in tree.links and pair.b in tree.links:
                disabled.append([*sorted((pair.a, pair.b)), reason])
            else:
                report.warnings.append(
                    f"disable_collisions {pair.a} {pair.b}: not links of the URDF, left out"
                )
    if WHOLE_BODY not in groups:
        groups[WHOLE_BODY] = {
            "joints": [j.name for j in tree.joints if j.moves],
            "floating_base": True,
        }
    description: dict[str, Any] = {
        "name": robot_name,
        "urdf": urdf_name,
        "base": tree.root,
        "torso": torso,
        "argos": {"frame": argos_frame} if argos_frame is not None else None,
        "groups": groups,
        "end_effectors": effectors,
        "poses": poses,
        "limits": _limits(tree, velocity_scale, acceleration_ratio, report),
        "collision": collision,
        "disabled_collisions": sorted(disabled),
    }
    description = {k: v for k, v in description.items() if v is not None}
    report.groups, report.poses = len(groups), len(poses)
    report.end_effectors, report.disabled_pairs = len(effectors), len(disabled)
    header = (
        f"# {robot_name}: imported by r2op robot import from {urdf.name}"
        + (f" and {srdf.name}" if srdf is not None else "")
        + ".\n# Units: metres, radians, seconds. Limits: URDF velocities; accelerations "
        f"{acceleration_ratio:g}/s times them.\n"
    )
    body = yaml_text.dump(description, flow=_fits, width=100, allow_unicode=False)
    (out / DESCRIPTION_FILE).write_text(header + body, encoding="utf-8")
    return report
