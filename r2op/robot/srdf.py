"""MoveIt's SRDF: read one (for ``r2op robot import``) and write one (``export-srdf``).

An SRDF names what a URDF cannot: planning groups (links, joints, chains and subgroups),
group states (named joint values [rad or m]), end effectors, virtual joints (the base's joint
to the world), passive joints and the link pairs a self-collision check skips, with a
reason (``Adjacent``, ``Never``, ``Always``, ``Default``, ``User``).
"""

from __future__ import annotations

import fnmatch
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from r2op.errors import RobotDescriptionError
from r2op.robot.folder import RobotFolder
from r2op.robot.graph import WORLD

VIRTUAL_JOINT = "world_joint"
"""The name ``export-srdf`` gives the floating virtual joint from ``world`` to the base."""


@dataclass(frozen=True)
class SrdfGroup:
    """A planning group as the SRDF lists it (names in file order)."""

    name: str
    links: tuple[str, ...] = ()
    joints: tuple[str, ...] = ()
    chains: tuple[tuple[str, str], ...] = ()
    subgroups: tuple[str, ...] = ()


@dataclass(frozen=True)
class SrdfGroupState:
    """Named joint values of a group: one value per 1-DoF joint, several for a multi-DoF one."""

    name: str
    group: str
    values: dict[str, tuple[float, ...]]


@dataclass(frozen=True)
class SrdfEndEffector:
    """An end effector: ``group`` holds its links (or, in some files, the arm that moves it),
    ``parent_link`` is where it is mounted, ``parent_group`` the arm."""

    name: str
    group: str
    parent_link: str
    parent_group: str | None = None


@dataclass(frozen=True)
class SrdfVirtualJoint:
    """The joint between the world and the robot's root (``fixed``, ``planar`` or
    ``floating``)."""

    name: str
    type: str
    parent_frame: str
    child_link: str


@dataclass(frozen=True)
class SrdfDisabledPair:
    """A link pair a self-collision check skips, and MoveIt's reason as written."""

    a: str
    b: str
    reason: str


@dataclass(frozen=True)
class Srdf:
    """The contents of an SRDF file."""

    name: str
    groups: tuple[SrdfGroup, ...]
    group_states: tuple[SrdfGroupState, ...]
    end_effectors: tuple[SrdfEndEffector, ...]
    virtual_joints: tuple[SrdfVirtualJoint, ...]
    passive_joints: tuple[str, ...]
    disabled: tuple[SrdfDisabledPair, ...]


def _names(element: ET.Element, tag: str) -> tuple[str, ...]:
    return tuple(child.attrib["name"] for child in element.findall(tag))


def read_srdf(path: Path) -> Srdf:
    """Read the SRDF at ``path``.

    Raises:
        RobotDescriptionError: the file is missing, not XML, or an element lacks a name.
    """
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as error:
        raise RobotDescriptionError(f"cannot read SRDF {path}: {error}") from error
    try:
        groups = tuple(
            SrdfGroup(
                name=g.attrib["name"],
                links=_names(g, "link"),
                joints=_names(g, "joint"),
                chains=tuple(
                    (c.attrib["base_link"], c.attrib["tip_link"]) for c in g.findall("chain")
                ),
                subgroups=_names(g, "group"),
            )
            for g in root.findall("group")
        )
        states = tuple(
            SrdfGroupState(
                name=s.attrib["name"],
                group=s.attrib["group"],
                values={
                    j.attrib["name"]: tuple(float(v) for v in j.attrib["value"].split())
                    for j in s.findall("joint")
                },
            )
            for s in root.findall("group_state")
        )
        effectors = tuple(
            SrdfEndEffector(
                name=e.attrib["name"],
                group=e.attrib["group"],
                parent_link=e.attrib["parent_link"],
                parent_group=e.attrib.get("parent_group"),
            )
            for e in root.findall("end_effector")
        )
        virtual = tuple(
            SrdfVirtualJoint(
                name=v.attrib["name"],
                type=v.attrib["type"],
                parent_frame=v.attrib["parent_frame"],
                child_link=v.attrib["child_link"],
            )
            for v in root.findall("virtual_joint")
        )
        disabled = tuple(
            SrdfDisabledPair(d.attrib["link1"], d.attrib["link2"], d.attrib.get("reason", "User"))
            for d in root.findall("disable_collisions")
        )
        passive = _names(root, "passive_joint")
    except (KeyError, ValueError) as error:
        raise RobotDescriptionError(
            f"malformed SRDF {path}: {error!r} missing or invalid"
        ) from error
    return Srdf(
        name=root.attrib.get("name", path.stem),
        groups=groups,
        group_states=states,
        end_effectors=effectors,
        virtual_joints=virtual,
        passive_joints=passive,
        disabled=disabled,
    )


def _pose_group(folder: RobotFolder, joints: set[str]) -> str | None:
    """The smallest group holding every joint of a pose (``None`` if no group does)."""
    holding = [
        (len(members), name) for name, members in folder.groups.items() if joints <= set(members)
    ]
    return min(holding)[1] if holding else None


def export_srdf(folder: RobotFolder) -> str:
    """The SRDF of robot ``folder``: groups, group states, end effectors, disabled pairs.

    A group that moves the free-flyer base lists the floating virtual joint
    :data:`VIRTUAL_JOINT` (MoveIt's convention). A pose becomes a state of the smallest group
    holding all its joints; if none does, of a group ``all_joints`` added for it. An end
    effector's links become a group ``<name>_links``, its ``parent_group`` the group that
    moves it.
    """
    d = folder.description
    root = ET.Element("robot", name=d.name)
    root.append(ET.Comment(f" exported by r2op robot export-srdf from {d.name}/robot.yaml "))
    floating = any(group.floating_base for group in d.groups.values())
    if floating:
        ET.SubElement(
            root,
            "virtual_joint",
            name=VIRTUAL_JOINT,
            type="floating",
            parent_frame=WORLD,
            child_link=d.base,
        )
    groups: list[tuple[str, list[tuple[str, dict[str, str]]]]] = []
    for name, group in d.groups.items():
        items: list[tuple[str, dict[str, str]]] = []
        if group.floating_base:
            items.append(("joint", {"name": VIRTUAL_JOINT}))
        items += [("joint", {"name": joint}) for joint in group.joints]
        if group.chain is not None:
            items.append(("chain", {"base_link": group.chain[0], "tip_link": group.chain[1]}))
        items += [("group", {"name": sub}) for sub in group.groups]
        groups.append((name, items))
    effector_groups: dict[str, str] = {}
    for name, effector in d.end_effectors.items():
        links = [
            link
            for link in folder.tree.links
            if any(fnmatch.fnmatchcase(link, pattern) for pattern in effector.links)
        ]
        if links and f"{name}_links" not in d.groups:
            effector_groups[name] = f"{name}_links"
            groups.append((f"{name}_links", [("link", {"name": link}) for link in links]))
    pose_groups = {pose: _pose_group(folder, set(values)) for pose, values in d.poses.items()}
    if None in pose_groups.values() and "all_joints" not in d.groups:
        groups.append(("all_joints", [("joint", {"name": j}) for j in folder.joint_names]))
    for name, items in groups:
        element = ET.SubElement(root, "group", name=name)
        for tag, attributes in items:
            ET.SubElement(element, tag, attributes)
    for pose, values in d.poses.items():
        state = ET.SubElement(
            root, "group_state", name=pose, group=pose_groups[pose] or "all_joints"
        )
        for joint in folder.joint_names:
            if joint in values:
                ET.SubElement(state, "joint", name=joint, value=repr(values[joint]))
    for name, effector in d.end_effectors.items():
        attributes = {"name": name, "parent_link": effector.tip}
        if name in effector_groups:
            attributes |= {"group": effector_groups[name], "parent_group": effector.group}
        else:
            attributes["group"] = effector.group
        ET.SubElement(root, "end_effector", attributes)
    for pair in d.disabled_collisions:
        ET.SubElement(
            root, "disable_collisions", link1=pair.a, link2=pair.b, reason=pair.reason.title()
        )
    ET.indent(root, space="    ")
    return '<?xml version="1.0" ?>\n' + ET.tostring(root, encoding="unicode") + "\n"
