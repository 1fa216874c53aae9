"""Triangle meshes of the view's primitives and volumes, for the browser (no viser here).

Triangles wind counter-clockwise seen from outside (their normals point out), as a viewer
culling back faces expects.

Each body becomes one mesh in its frame (its primitives merged), so that one click names it
and a scrub moves it with one transform; a cone (an orientation tolerance) is built here,
its apex at the origin and its axis along +z.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence

import numpy as np

from r2op.view.model import FloatArray, Geometry, IntArray

SEGMENTS = 20
"""Facets around a cylinder or cone."""


def _box() -> tuple[FloatArray, IntArray]:
    """A unit cube about the origin: 8 corners, 12 outward-facing triangles."""
    corners = np.array([[x, y, z] for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)])
    faces = []
    for axis in range(3):
        for side in (0, 1):
            quad = [k for k in range(8) if (k >> (2 - axis)) & 1 == side]
            a, b, c, d = quad  # corners of one face, in bit order: a b / c d
            normal = np.zeros(3)
            normal[axis] = 1.0 if side else -1.0
            first = [a, b, d]
            turn = np.cross(corners[b] - corners[a], corners[d] - corners[a]) @ normal
            faces += [first, [a, d, c]] if turn > 0 else [[a, d, b], [a, c, d]]
    return corners, np.array(faces, dtype=np.int64)


def _sphere(rings: int = 8) -> tuple[FloatArray, IntArray]:
    """A unit sphere: ``rings`` bands of latitude, :data:`SEGMENTS` of longitude."""
    theta = np.linspace(0.0, math.pi, rings + 1)[1:-1]
    phi = np.linspace(0.0, 2 * math.pi, SEGMENTS, endpoint=False)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    band = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    vertices = np.vstack([[0.0, 0.0, 1.0], band, [0.0, 0.0, -1.0]])
    bottom = len(vertices) - 1
    ring = np.arange(SEGMENTS)
    after = (ring + 1) % SEGMENTS
    faces = [np.stack([np.zeros(SEGMENTS, dtype=np.int64), 1 + ring, 1 + after], 1)]
    for k in range(rings - 2):
        top, low = 1 + k * SEGMENTS, 1 + (k + 1) * SEGMENTS
        faces.append(np.stack([top + ring, low + ring, low + after], 1))
        faces.append(np.stack([top + ring, low + after, top + after], 1))
    last = 1 + (rings - 2) * SEGMENTS
    faces.append(np.stack([np.full(SEGMENTS, bottom), last + after, last + ring], 1))
    return vertices, np.vstack(faces).astype(np.int64)


def _cylinder() -> tuple[FloatArray, IntArray]:
    """A cylinder of radius 1 and length 1 along z, centred, closed at both ends."""
    angles = np.linspace(0.0, 2 * math.pi, SEGMENTS, endpoint=False)
    circle = np.stack([np.cos(angles), np.sin(angles)], 1)
    low = np.hstack([circle, np.full((SEGMENTS, 1), -0.5)])
    high = np.hstack([circle, np.full((SEGMENTS, 1), 0.5)])
    vertices = np.vstack([low, high, [[0.0, 0.0, -0.5], [0.0, 0.0, 0.5]]])
    ring = np.arange(SEGMENTS)
    after = (ring + 1) % SEGMENTS
    bottom, top = 2 * SEGMENTS, 2 * SEGMENTS + 1
    faces = [
        np.stack([ring, after, SEGMENTS + after], 1),
        np.stack([ring, SEGMENTS + after, SEGMENTS + ring], 1),
        np.stack([np.full(SEGMENTS, bottom), after, ring], 1),
        np.stack([np.full(SEGMENTS, top), SEGMENTS + ring, SEGMENTS + after], 1),
    ]
    return vertices, np.vstack(faces).astype(np.int64)


_UNITS = {"box": _box, "sphere": _sphere, "cylinder": _cylinder}


@functools.cache
def _unit(kind: str) -> tuple[FloatArray, IntArray]:
    """Vertices and triangles of a unit primitive (built once, then scaled)."""
    return _UNITS[kind]()


def _primitive(geometry: Geometry) -> tuple[FloatArray, IntArray]:
    """One primitive's vertices (in its own frame) and triangles."""
    if geometry.kind == "mesh":
        assert geometry.vertices is not None and geometry.triangles is not None
        return geometry.vertices, geometry.triangles
    vertices, triangles = _unit(geometry.kind)
    if geometry.kind == "box":
        scale = np.asarray(geometry.size)
    elif geometry.kind == "sphere":
        scale = np.full(3, geometry.size[0])
    else:
        radius, length = geometry.size
        scale = np.array([radius, radius, length])
    return vertices * scale, triangles


def merged(geometry: Sequence[Geometry]) -> tuple[FloatArray, IntArray]:
    """Vertices [m] (n × 3) and triangles (m × 3) of ``geometry``, each primitive placed by
    its pose, in the body frame."""
    vertices, triangles, offset = [], [], 0
    for item in geometry:
        points, faces = _primitive(item)
        vertices.append(points @ item.pose[:3, :3].T + item.pose[:3, 3])
        triangles.append(faces + offset)
        offset += len(points)
    if not vertices:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    return np.concatenate(vertices), np.concatenate(triangles)


def cone(half_angle: float, length: float) -> tuple[FloatArray, IntArray]:
    """A cone's surface: apex at the origin, opening along +z to a rim at ``length`` [m]
    of radius ``length · tan(half_angle)``, closed by a disc."""
    radius = length * math.tan(min(half_angle, math.radians(89.0)))
    angles = np.linspace(0.0, 2 * math.pi, SEGMENTS, endpoint=False)
    rim = np.stack([radius * np.cos(angles), radius * np.sin(angles), np.full(SEGMENTS, length)], 1)
    vertices = np.vstack([np.zeros(3), rim, [0.0, 0.0, length]])
    ring = np.arange(SEGMENTS)
    following = (ring + 1) % SEGMENTS
    side = np.stack([np.zeros(SEGMENTS, dtype=np.int64), following + 1, ring + 1], 1)
    cap = np.stack([np.full(SEGMENTS, SEGMENTS + 1), ring + 1, following + 1], 1)
    return vertices, np.vstack([side, cap]).astype(np.int64)
