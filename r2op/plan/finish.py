"""Finishing a searched path: shortcut, densify, time, check the samples, refine.

Section IV-C of the r2op paper: the trajectory generator does not know the constraints, so the
search's coarse path is refined *before* timing until consecutive waypoints are within the
resolution, every waypoint projected onto the path stack and checked for collisions
(:mod:`r2op.plan.interpolate`); then toppra (Pham & Pham 2018) times it under the limits
(:mod:`r2op.plan.timing`). Every sample at the controller rate is checked against the path
stack; for collisions, every sample is within ``sample_spacing`` of a checked configuration
(a waypoint beside it, or a sample checked here). The segments next to failing samples are
refined and timed again (a bounded number of rounds).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from r2op.plan.interpolate import (
    Densified,
    densify,
    distance,
    path_length,
    shortcut,
    shortcut_random,
    uncrowded,
)
from r2op.plan.space import AmbientSpace
from r2op.plan.stack import BoundStack
from r2op.plan.timing import TimedPath, TimingMethod, parameterize
from r2op.plan.trajectory import Trajectory
from r2op.robot.model import BASE_NQ

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
DETOUR = 1.3
"""A densified path longer than this × the straight distance between its ends gets random
shortcuts (on the CTB approach, seed 1: length 4.49 → 2.96, robot time 12.4 → 6.3 s)."""
Project = Callable[[FloatArray], FloatArray | None]
ValidQ = Callable[[FloatArray], bool]


@dataclass(frozen=True)
class FinishOptions:
    """How a path is finished (the planner's options of the same names).

    Attributes:
        delta: the search's edge resolution (the shortcuts' first, coarse step) [rad, m].
        resolution: largest joint / base-rotation change between final waypoints [rad].
        base_resolution: largest base translation between final waypoints [m].
        shortcut_attempts: connections tried by shortcutting (0 = none).
        detour_attempts: random shortcuts tried on a path that is a detour (0 = none).
        controller_rate: sampling rate of the trajectory [Hz].
        sample_spacing: largest joint / base-rotation change [rad] from any sample to a
            configuration checked for collisions: a waypoint beside it (checked when the
            path was densified) or a sample checked here (base translation in proportion
            to ``base_resolution``; 0 = every sample is checked). Every sample is checked
            against the path stack.
        max_refinements: rounds of local refinement when samples fail the check.
        timing: ``toppra`` or ``ruckig``.
        gridpoints: toppra grid points (``None`` = automatic).
        base_velocity: base limits (linear [m/s], angular [rad/s]).
        base_acceleration: base limits (linear [m/s²], angular [rad/s²]).
    """

    delta: float
    resolution: float
    base_resolution: float
    shortcut_attempts: int
    detour_attempts: int
    controller_rate: float
    sample_spacing: float
    max_refinements: int
    timing: TimingMethod
    gridpoints: int | None
    base_velocity: tuple[float, float]
    base_acceleration: tuple[float, float]


@dataclass(frozen=True)
class Finished:
    """A finished path, or why it could not be finished.

    Attributes:
        trajectory: the timed, checked trajectory (``None`` on failure).
        waypoints: the final waypoints (ambient coordinates).
        failure: why finishing failed, or ``None``.
        failed_segment: the search path's segment that could not be densified, if that failed.
        seconds_densification: shortcutting and densification [s].
        seconds_timing: timing, sample checks and refinements [s].
        samples_checked: trajectory samples checked against the path stack (all of them).
        collision_checks: trajectory samples checked for collisions.
        refinements: refinement rounds after failed sample checks.
        worst_position, worst_orientation: largest path-stack violation over the samples
            [m], [rad].
    """

    trajectory: Trajectory | None
    waypoints: tuple[FloatArray, ...]
    failure: str | None
    failed_segment: int | None
    seconds_densification: float
    seconds_timing: float
    samples_checked: int = 0
    collision_checks: int = 0
    refinements: int = 0
    worst_position: float = 0.0
    worst_orientation: float = 0.0

    @property
    def path_length(self) -> float:
        """Euclidean length of the final waypoints in ambient coordinates."""
        return path_length(self.waypoints)


def finish(
    points: list[FloatArray],
    *,
    space: AmbientSpace,
    project: Project,
    is_valid: ValidQ | None,
    sampled: BoundStack,
    collisions: Callable[[FloatArray], npt.NDArray[np.bool_]] | None = None,
    at_start: tuple[float, float],
    allowance: tuple[float, float],
    keep_first: bool,
    options: FinishOptions,
    rng: np.random.Generator,
) -> Finished:
    """Shortcut, interpolate, time, check and refine ``points`` (ambient coordinates).

    Args:
        points: the search's path, start first.
        space: the subtask's ambient space.
        project: a point on the path stack near ``x``, or ``None``.
        is_valid: the collision check of a configuration ``q`` (``None`` = none).
        collisions: the batch form of the check for the samples (N × nq → True where in
            collision); ``None`` = ``is_valid`` sample by sample.
        sampled: the path constraints the moving coordinates can change; every sample is
            checked against them.
        at_start: the worst (position, orientation) violation of the whole path stack at the
            start (the constraints not in ``sampled`` keep it along the trajectory).
        allowance: the (position, orientation) violation tolerated on a sample.
        keep_first: the first point is a projected start's original state: keep the segment
            from it as it is.
        options: how to finish.
        rng: randomness of the shortcuts that remove detours.
    """
    robot = space.robot
    scales = space.scales(options.resolution, options.base_resolution)

    def valid_x(x: FloatArray) -> bool:
        return is_valid is None or bool(is_valid(space.to_q(x)))

    began = time.perf_counter()
    head = points[:1] if keep_first else []
    body = points[len(head) :]
    # Shortcuts are checked at the search's coarse step; where the densification finds a
    # collision inside one, they are made again at its resolution (then, failing that, the
    # search's own path is densified).
    steps = (options.delta / options.resolution, 1.0) if options.shortcut_attempts > 0 else ()
    dense = None
    for step in steps if len(body) > 2 else ():
        shortened, _ = shortcut(
            body, project, valid_x, scales, step=step, max_attempts=options.shortcut_attempts
        )
        dense = densify([*head, *shortened], project, valid_x, scales)
        if dense.success:
            break
    if dense is None or not dense.success:
        dense = densify(points, project, valid_x, scales)
    if dense.success and len(body) > 2 and options.detour_attempts > 0:
        dense = _without_detours(dense, head, project, valid_x, scales, rng, options)
    seconds_densification = time.perf_counter() - began
    if not dense.success:
        return Finished(
            None,
            dense.points,
            f"interpolation could not keep the path stack on segment {dense.failed_segment}",
            dense.failed_segment,
            seconds_densification,
            0.0,
        )
    waypoints = uncrowded(dense.points, scales, keep=1 + len(head))

    began = time.perf_counter()
    velocity = np.empty(space.dimension)
    acceleration = np.empty(space.dimension)
    if space.offset:
        velocity[:3], velocity[3:6] = options.base_velocity
        acceleration[:3], acceleration[3:6] = options.base_acceleration
    joint_index = space.joint_q - BASE_NQ
    velocity[space.offset :] = robot.velocity_limit[joint_index]
    acceleration[space.offset :] = robot.acceleration_limit[joint_index]
    refinements = samples_checked = collision_checks = 0
    spacing = space.scales(
        options.sample_spacing,
        options.base_resolution * options.sample_spacing / options.resolution,
    )
    worst_p = worst_o = 0.0
    failure: str | None = None
    while True:
        try:
            timed = parameterize(
                np.asarray(waypoints),
                velocity,
                acceleration,
                rate=options.controller_rate,
                method=options.timing,
                gridpoints=options.gridpoints,
            )
        except (RuntimeError, ValueError) as error:
            failure = f"time parameterisation failed: {error}"
            break
        xs = np.clip(timed.x, space.lower, space.upper)
        qs = space.to_q_many(xs)
        positions, orientations = sampled.worst_many(xs)
        worst_p = max(at_start[0], float(positions.max(initial=0.0)))
        worst_o = max(at_start[1], float(orientations.max(initial=0.0)))
        collides = np.zeros(len(qs), dtype=bool)
        if options.sample_spacing > 0:
            checked = _spaced(xs, spacing, _near_waypoints(timed, xs, spacing))
        else:
            checked = np.arange(len(xs))
        if collisions is not None:
            collides[checked] = np.asarray(collisions(qs[checked]), dtype=bool)
        elif is_valid is not None:
            collides[checked] = [not is_valid(q) for q in qs[checked]]
        collision_checks += len(checked)
        violated = (positions > allowance[0]) | (orientations > allowance[1]) | collides
        bad = np.flatnonzero(violated)
        samples_checked += len(xs)
        if not len(bad):
            failure = None
            break
        first_collision = int(np.argmax(collides)) if collides.any() else None
        failure = (
            f"{len(bad)} of {len(xs)} trajectory samples violate the path stack or collide "
            f"(worst {worst_p:.3g} m / {worst_o:.3g} rad"
            + (
                f", first collision at {timed.times[first_collision]:.3f} s"
                if first_collision is not None
                else ""
            )
            + ")"
        )
        if refinements >= options.max_refinements:
            break
        refinements += 1
        refined = _refine(waypoints, xs[bad], project, valid_x, scales, 0.5**refinements)
        if refined is None:
            break
        waypoints = refined
    seconds_timing = time.perf_counter() - began
    trajectory = None
    if failure is None:
        velocities = space.velocities(xs, timed.xdot)
        trajectory = Trajectory(timed.times, qs, velocities, robot.joint_names)
    return Finished(
        trajectory,
        tuple(waypoints),
        failure,
        None,
        seconds_densification,
        seconds_timing,
        samples_checked,
        collision_checks,
        refinements,
        worst_p,
        worst_o,
    )


def _near_waypoints(timed: TimedPath, xs: FloatArray, spacing: FloatArray) -> BoolArray:
    """Which samples are within ``spacing`` (per coordinate) of a waypoint next to them:
    the waypoints were checked for collisions when the path was densified."""
    near = np.zeros(len(xs), dtype=bool)
    last = len(timed.waypoints) - 1
    for side in (timed.segment, np.minimum(timed.segment + 1, last)):
        near |= np.max(np.abs(xs - timed.waypoints[side]) / spacing, axis=1) <= 1.0
    return near


def _spaced(xs: FloatArray, spacing: FloatArray, covered: BoolArray) -> npt.NDArray[np.intp]:
    """Indices of samples such that every sample of ``xs`` not already ``covered`` is
    within ``spacing`` (per coordinate) of one of them: the first uncovered sample of each
    ``spacing`` of travel (the travel along the samples bounds the distance between them)."""
    steps = np.max(np.abs(np.diff(xs, axis=0)) / spacing, axis=1)
    travelled = np.floor(np.concatenate([[0.0], np.cumsum(steps)]))
    candidates = np.flatnonzero(~covered)
    buckets = travelled[candidates]
    first: npt.NDArray[np.intp] = candidates[np.diff(buckets, prepend=-1.0) != 0.0]
    return first


def _without_detours(
    dense: Densified,
    head: list[FloatArray],
    project: Project,
    valid: Callable[[FloatArray], bool],
    scales: FloatArray,
    rng: np.random.Generator,
    options: FinishOptions,
) -> Densified:
    """``dense`` with random shortcuts when it is a detour: longer than ``DETOUR`` × the
    straight distance between its ends (the greedy shortcut could not join them). The
    result is densified again; where that fails, ``dense`` is kept."""
    points = list(dense.points)
    body = points[len(head) :]
    straight = path_length([body[0], body[-1]], scales)
    if path_length(body, scales) <= DETOUR * straight:
        return dense
    step = options.delta / options.resolution
    shorter = shortcut_random(
        body, project, valid, scales, rng, step=step, max_attempts=options.detour_attempts
    )
    again = densify([*head, *shorter], project, valid, scales)
    if again.success and path_length(again.points) < path_length(points):
        return again
    return dense


def _refine(
    waypoints: list[FloatArray],
    bad: FloatArray,
    project: Project,
    valid: Callable[[FloatArray], bool],
    scales: FloatArray,
    resolution: float,
) -> list[FloatArray] | None:
    """Waypoints with the segments next to each failing sample refined to ``resolution``."""
    array = np.asarray(waypoints)
    marked: set[int] = set()
    for x in bad:
        k = int(np.argmin(np.max(np.abs(array - x) / scales, axis=1)))
        marked.update(i for i in (k - 1, k) if 0 <= i < len(waypoints) - 1)
    out = [waypoints[0]]
    for i in range(len(waypoints) - 1):
        if i not in marked:
            out.append(waypoints[i + 1])
            continue
        if distance(waypoints[i], waypoints[i + 1], scales) <= resolution:
            out.append(waypoints[i + 1])
            continue
        segment = densify(
            [waypoints[i], waypoints[i + 1]], project, valid, scales, resolution=resolution
        )
        if not segment.success:
            return None
        out.extend(segment.points[1:])
    return out if len(out) > len(waypoints) else None
