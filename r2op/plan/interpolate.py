"""Constraint-aware path post-processing: shortcutting and interpolation (Section IV-C).

The search returns a coarse path. The r2op paper stresses that the trajectory generator does
not know the constraints and may invalidate them between sparse waypoints, so the path is
refined *before* timing: waypoints are added until consecutive configurations are within a
joint-space resolution, every added waypoint projected onto the path stack and checked valid.
Shortcutting connects non-adjacent waypoints by the same projected interpolation, the
"constrained extend" of CBiRRT2 (Berenson, Srinivasa & Kuffner 2011).

Everything here works on ambient points ``x`` (:mod:`r2op.plan.space`) through two callables:
``project(x)`` (a point on the path stack near ``x``, or ``None``) and ``is_valid(x)``. Distances
are *normalised*: ``max_k |Δx_k| / scale_k``, so 1 means "one resolution step".
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
Project = Callable[[FloatArray], FloatArray | None]
Valid = Callable[[FloatArray], bool]


def distance(a: FloatArray, b: FloatArray, scales: FloatArray) -> float:
    """Normalised distance ``max_k |a_k − b_k| / scale_k`` (1 = one resolution step)."""
    return float(np.max(np.abs(b - a) / scales)) if len(a) else 0.0


def connect(
    a: FloatArray,
    b: FloatArray,
    project: Project,
    is_valid: Valid,
    scales: FloatArray,
    *,
    step: float = 1.0,
    max_steps: int = 2000,
    stretch: float = 2.0,
) -> list[FloatArray] | None:
    """A projected straight line from ``a`` to ``b`` (both on the stack), or ``None``.

    Steps of ``step`` (normalised) towards ``b``, each projected and checked valid, as OMPL's
    discrete geodesic does. Fails when a projection fails, a point is invalid, a projected
    step exceeds ``stretch × step``, or a step brings the point no closer to ``b``.

    Returns:
        the points from ``a`` to ``b`` inclusive.
    """
    points = [a]
    current = a
    remaining = distance(a, b, scales)
    for _ in range(max_steps):
        if remaining <= step:
            points.append(b)
            return points
        candidate = project(current + (b - current) * (step / remaining))
        if candidate is None or not is_valid(candidate):
            return None
        if distance(current, candidate, scales) > stretch * step:
            return None
        closer = distance(candidate, b, scales)
        if closer >= remaining:
            return None
        points.append(candidate)
        current, remaining = candidate, closer
    return None


def shortcut(
    path: Sequence[FloatArray],
    project: Project,
    is_valid: Valid,
    scales: FloatArray,
    *,
    step: float,
    max_attempts: int,
) -> tuple[list[FloatArray], int]:
    """Greedy constraint-aware shortcutting: from each kept waypoint, connect to the
    farthest later waypoint that :func:`connect` reaches (deterministic, no randomness).

    Args:
        path: ambient waypoints on the stack.
        step: normalised step of the connections (coarse; :func:`densify` refines later).
        max_attempts: connections tried in total.

    Returns:
        the new waypoints and the number of connections tried.
    """
    points = list(path)
    if len(points) < 3:
        return points, 0
    out = [points[0]]
    i, attempts = 0, 0
    while i < len(points) - 1:
        advanced = False
        for j in range(len(points) - 1, i + 1, -1):
            if attempts >= max_attempts:
                break
            attempts += 1
            segment = connect(points[i], points[j], project, is_valid, scales, step=step)
            if segment is not None:
                out.extend(segment[1:])
                i, advanced = j, True
                break
        if not advanced:
            out.append(points[i + 1])
            i += 1
    return out, attempts


def shortcut_random(
    path: Sequence[FloatArray],
    project: Project,
    is_valid: Valid,
    scales: FloatArray,
    rng: np.random.Generator,
    *,
    step: float,
    max_attempts: int,
) -> list[FloatArray]:
    """Random constraint-aware shortcutting (as OMPL's ``PathSimplifier::shortcutPath``
    does): connect two random waypoints ``i < j`` by :func:`connect` and keep the
    connection where it is shorter than the path between them. Where the greedy
    :func:`shortcut` could not join the ends, a detour often still has shorter chords.

    Args:
        path: ambient waypoints on the stack (typically densified).
        rng: the only source of randomness.
        step: normalised step of the connections.
        max_attempts: connections tried.
    """
    points = list(path)
    for _ in range(max_attempts):
        if len(points) < 3:
            break
        i, j = sorted(int(k) for k in rng.choice(len(points), size=2, replace=False))
        if j - i < 2:
            continue
        segment = connect(points[i], points[j], project, is_valid, scales, step=step)
        if segment is None:
            continue
        if path_length(segment, scales) < path_length(points[i : j + 1], scales):
            points = [*points[:i], *segment, *points[j + 1 :]]
    return points


@dataclass(frozen=True)
class Densified:
    """The outcome of :func:`densify`.

    Attributes:
        points: the refined waypoints (on success), or the waypoints refined so far.
        success: every gap is within the resolution and every added point valid.
        failed_segment: index of the input segment that could not be refined, or ``None``.
        added: points added.
    """

    points: tuple[FloatArray, ...]
    success: bool
    failed_segment: int | None
    added: int


def densify(
    path: Sequence[FloatArray],
    project: Project,
    is_valid: Valid,
    scales: FloatArray,
    *,
    resolution: float = 1.0,
    max_depth: int = 16,
) -> Densified:
    """Insert projected waypoints until consecutive points are within ``resolution``.

    Each gap wider than ``resolution`` (normalised) is bisected: its midpoint is projected
    onto the stack and checked valid, then both halves are refined in turn. A midpoint that
    fails, or that lands no nearer each end than the gap, falls back to :func:`connect`
    with steps of ``resolution``.
    """
    if not path:
        return Densified((), True, None, 0)
    out = [path[0]]
    added = 0
    for index in range(len(path) - 1):
        pending: list[tuple[FloatArray, FloatArray, int]] = [(path[index], path[index + 1], 0)]
        segment_out: list[FloatArray] = []
        ok = True
        while pending:
            a, b, depth = pending.pop()
            gap = distance(a, b, scales)
            if gap <= resolution:
                segment_out.append(b)
                continue
            middle = project(0.5 * (a + b)) if depth < max_depth else None
            if (
                middle is not None
                and is_valid(middle)
                and distance(a, middle, scales) < gap
                and distance(middle, b, scales) < gap
            ):
                pending.append((middle, b, depth + 1))
                pending.append((a, middle, depth + 1))
                continue
            line = connect(a, b, project, is_valid, scales, step=resolution)
            if line is None:
                ok = False
                break
            segment_out.extend(line[1:])
        if not ok:
            return Densified(tuple(out), False, index, added)
        added += len(segment_out) - 1
        out.extend(segment_out)
    return Densified(tuple(out), True, None, added)


def uncrowded(
    path: Sequence[FloatArray],
    scales: FloatArray,
    *,
    close: float = 0.1,
    resolution: float = 1.0,
    keep: int = 1,
) -> list[FloatArray]:
    """``path`` without the interior points closer than ``close`` × ``resolution``
    (normalised) to the point kept before them, or to the last point, where dropping one
    leaves every gap within ``resolution``; the first ``keep`` points and the last are kept.

    A near-duplicate waypoint (a projected midpoint that lands next to an end) puts a kink in
    the spline through the points; its acceleration then slows the whole timed trajectory,
    which is scaled uniformly to meet the limits (3× on seed 1 of the CTB approach).
    """
    points = list(path)
    if len(points) <= keep + 1:
        return points
    out = points[:keep]
    for index in range(keep, len(points) - 1):
        crowded = distance(out[-1], points[index], scales) < close * resolution
        if crowded and distance(out[-1], points[index + 1], scales) <= resolution:
            continue
        out.append(points[index])
    last = points[-1]
    if (
        len(out) > max(keep, 1)
        and distance(out[-1], last, scales) < close * resolution
        and distance(out[-2], last, scales) <= resolution
    ):
        out.pop()  # next to the end (the goal), where densified midpoints pile up
    out.append(last)
    return out


def path_length(path: Sequence[FloatArray], scales: FloatArray | None = None) -> float:
    """Summed Euclidean length of the (optionally scaled) segments."""
    if len(path) < 2:
        return 0.0
    array = np.asarray(path)
    steps = np.diff(array, axis=0)
    if scales is not None:
        steps = steps / scales
    return float(np.sum(np.linalg.norm(steps, axis=1)))
