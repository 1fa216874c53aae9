"""Containment and disjointness of position volumes and orientation tolerance boxes.

Volumes are centred on a constraint's target and expressed in the target frame's axes (boxes
and cylinder axes turn with the target, as in :mod:`r2op.plan.constraints`). Two volumes can
be compared exactly when their targets have the same rotation; then the offset between their
centres, in those axes, decides. Every answer is ``True``, ``False`` or ``None`` (unknown: a
mesh, or a pair this module does not decide). Sets are closed: touching volumes overlap.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from r2op.language.models import BoxVolume, CylinderVolume, SphereVolume, Volume

_EPS = 1e-12

Vec = tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class Solid:
    """A box (half edges), a ball (radius) or a z-cylinder (radius, half length), in [m]."""

    kind: Literal["box", "sphere", "cylinder"]
    half: Vec  # box: half edges; sphere: (r, r, r); cylinder: (r, r, half length)


def solid(volume: Volume) -> Solid | None:
    """The solid of a position volume, or None for a mesh."""
    if isinstance(volume, BoxVolume):
        x, y, z = volume.box
        return Solid("box", (x / 2, y / 2, z / 2))
    if isinstance(volume, SphereVolume):
        r = volume.sphere
        return Solid("sphere", (r, r, r))
    if isinstance(volume, CylinderVolume):
        r, h = volume.cylinder.radius, volume.cylinder.length / 2
        return Solid("cylinder", (r, r, h))
    return None


def bounding_radius(volume: Volume) -> float | None:
    """The largest distance of a point of the volume from its centre [m]; None for a mesh."""
    s = solid(volume)
    if s is None:
        return None
    if s.kind == "sphere":
        return s.half[0]
    if s.kind == "cylinder":
        return math.hypot(s.half[0], s.half[2])
    return math.sqrt(sum(h * h for h in s.half))


def inside(inner: Solid, outer: Solid, d: Vec) -> bool:
    """Whether ``inner``, centred at ``d`` from ``outer``'s centre, lies within ``outer``."""
    ad = (abs(d[0]), abs(d[1]), abs(d[2]))
    radial = math.hypot(d[0], d[1])
    a, b = inner.half, outer.half
    if outer.kind == "box":
        if inner.kind == "box":
            return all(ad[k] + a[k] <= b[k] + _EPS for k in range(3))
        if inner.kind == "sphere":
            return all(ad[k] + a[0] <= b[k] + _EPS for k in range(3))
        return (
            ad[0] + a[0] <= b[0] + _EPS
            and ad[1] + a[0] <= b[1] + _EPS
            and ad[2] + a[2] <= b[2] + _EPS
        )
    if outer.kind == "sphere":
        r = b[0]
        if inner.kind == "box":
            return math.sqrt(sum((ad[k] + a[k]) ** 2 for k in range(3))) <= r + _EPS
        if inner.kind == "sphere":
            return math.sqrt(sum(x * x for x in d)) + a[0] <= r + _EPS
        return math.hypot(radial + a[0], ad[2] + a[2]) <= r + _EPS
    r, h = b[0], b[2]
    if inner.kind == "box":
        return math.hypot(ad[0] + a[0], ad[1] + a[1]) <= r + _EPS and ad[2] + a[2] <= h + _EPS
    return radial + a[0] <= r + _EPS and ad[2] + a[2] <= h + _EPS


def disjoint(first: Solid, second: Solid, d: Vec) -> bool:
    """Whether two solids, ``second`` centred at ``d`` from ``first``, share no point."""
    if first.kind > second.kind:  # order the pair: box < cylinder < sphere
        return disjoint(second, first, (-d[0], -d[1], -d[2]))
    ad = (abs(d[0]), abs(d[1]), abs(d[2]))
    a, b = first.half, second.half
    radial = math.hypot(d[0], d[1])
    if first.kind == "box" and second.kind == "box":
        return any(ad[k] > a[k] + b[k] + _EPS for k in range(3))
    if first.kind == "box" and second.kind == "sphere":
        gap = math.sqrt(sum(max(0.0, ad[k] - a[k]) ** 2 for k in range(3)))
        return gap > b[0] + _EPS
    if first.kind == "box":  # box and cylinder
        gap = math.hypot(max(0.0, ad[0] - a[0]), max(0.0, ad[1] - a[1]))
        return ad[2] > a[2] + b[2] + _EPS or gap > b[0] + _EPS
    if second.kind == "cylinder":  # two cylinders
        return ad[2] > a[2] + b[2] + _EPS or radial > a[0] + b[0] + _EPS
    if first.kind == "cylinder":  # cylinder and sphere
        gap = math.hypot(max(0.0, radial - a[0]), max(0.0, ad[2] - a[2]))
        return gap > b[0] + _EPS
    return math.sqrt(sum(x * x for x in d)) > a[0] + b[0] + _EPS


def point_outside(volume: Volume, point: Vec) -> float | None:
    """How far ``point`` (from the volume's centre, in its axes) lies outside it [m].

    Zero when inside; None for a mesh.
    """
    s = solid(volume)
    if s is None:
        return None
    ad = (abs(point[0]), abs(point[1]), abs(point[2]))
    if s.kind == "box":
        return math.sqrt(sum(max(0.0, ad[k] - s.half[k]) ** 2 for k in range(3)))
    if s.kind == "sphere":
        return max(0.0, math.sqrt(sum(x * x for x in point)) - s.half[0])
    radial = math.hypot(point[0], point[1])
    return math.hypot(max(0.0, radial - s.half[0]), max(0.0, ad[2] - s.half[2]))
