"""The bodies to draw, from ``foxglove.SceneEntity`` messages.

A run log's ``/scene`` holds every scene object and every robot link's collision shapes
(``robot.yaml``, padded by the collision margin as the planner checks them), each entity in
its frame; :func:`r2op.run.runner.scene_entities` builds the same entities for an operation.
So one reader serves both: :func:`bodies_of` turns the entities into :class:`Body` objects.
Robot entities are ids ``collision:<link>`` (metadata ``kind: robot``).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np
from viser.transforms import SO3

from r2op.view.model import Body, Colour, FloatArray, Geometry

ROBOT_PREFIX = "collision:"


def _pose(data: Mapping[str, Any]) -> FloatArray:
    """A Foxglove ``{position, orientation}`` as a 4 × 4 transform."""
    pose = np.eye(4)
    p, o = data["position"], data["orientation"]
    pose[:3, 3] = (p["x"], p["y"], p["z"])
    pose[:3, :3] = SO3.from_quaternion_xyzw(np.array([o["x"], o["y"], o["z"], o["w"]])).as_matrix()
    return pose


def _colour(data: Mapping[str, Any]) -> Colour:
    return (float(data["r"]), float(data["g"]), float(data["b"]), float(data["a"]))


def _size(data: Mapping[str, Any]) -> tuple[float, float, float]:
    return (float(data["x"]), float(data["y"]), float(data["z"]))


def geometry_of(entity: Mapping[str, Any]) -> tuple[Geometry, ...]:
    """The primitives of one ``foxglove.SceneEntity`` (cubes, spheres, cylinders, triangle
    lists), in its frame. Foxglove sizes are full extents: a sphere's is its diameter, a
    cylinder's its diameter twice and its length."""
    out: list[Geometry] = []
    for cube in entity.get("cubes", ()):
        out.append(
            Geometry("box", _size(cube["size"]), _pose(cube["pose"]), _colour(cube["color"]))
        )
    for sphere in entity.get("spheres", ()):
        radius = _size(sphere["size"])[0] / 2
        out.append(Geometry("sphere", (radius,), _pose(sphere["pose"]), _colour(sphere["color"])))
    for cylinder in entity.get("cylinders", ()):
        x, _, length = _size(cylinder["size"])
        pose, colour = _pose(cylinder["pose"]), _colour(cylinder["color"])
        out.append(Geometry("cylinder", (x / 2, length), pose, colour))
    for mesh in entity.get("triangles", ()):
        vertices = np.array([(p["x"], p["y"], p["z"]) for p in mesh["points"]], dtype=np.float64)
        triangles = np.array(mesh["indices"], dtype=np.int64).reshape(-1, 3)
        pose, colour = _pose(mesh["pose"]), _colour(mesh["color"])
        out.append(Geometry("mesh", (), pose, colour, vertices, triangles))
    return tuple(out)


def bodies_of(entities: Iterable[Mapping[str, Any]]) -> tuple[Body, ...]:
    """One :class:`Body` per entity with shapes: robot links (``collision:<link>``) named
    by their link, objects by their id."""
    bodies = []
    for entity in entities:
        geometry = geometry_of(entity)
        if not geometry:
            continue
        ident, frame = str(entity["id"]), str(entity["frame_id"])
        robot = ident.startswith(ROBOT_PREFIX)
        name = ident.removeprefix(ROBOT_PREFIX) if robot else ident
        bodies.append(Body(name, frame, "robot" if robot else "object", geometry))
    return tuple(bodies)
