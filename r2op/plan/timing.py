"""Time parameterisation of a dense geometric path under velocity and acceleration limits.

Two generators, neither written by hand:

* ``toppra`` (default) — time-optimal path parameterisation by reachability analysis (Pham &
  Pham 2018, "A new approach to time-optimal path parameterization based on reachability
  analysis", IEEE T-RO) over a cubic spline through the waypoints, parameterised by
  normalised chord length. It keeps the geometric path: with waypoints a resolution apart the
  spline cannot leave the constraint set by more than the refinement check allows. toppra
  enforces limits only at its grid points (overshoot of a few % between them with automatic
  grid points, up to 40 % with 200): the sampled trajectory is checked and, when a limit is
  exceeded, uniformly slowed down (``t → k t`` divides velocities by ``k`` and accelerations
  by ``k²``), so the limits hold at every controller sample.
* ``ruckig`` — jerk-limited rest-to-rest motion per segment with phase synchronisation
  (Berscheid & Kröger 2021): straight segments exactly, but the community version has no
  intermediate waypoints, so it stops at every waypoint and is far slower on a dense path.

Coordinates are the planner's ambient coordinates (:mod:`r2op.plan.space`); limits per
coordinate. The floating base gets the caller's (generous) limits: it follows the joints
through the constraints, so joint limits are what normally binds.
"""

from __future__ import annotations

import functools
import itertools
import logging
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt
import toppra  # imported with the planner (0.6 s once), not inside the first subtask's time
import toppra.algorithm
import toppra.constraint

FloatArray = npt.NDArray[np.float64]
TimingMethod = Literal["toppra", "ruckig"]

logging.getLogger("toppra").setLevel(logging.WARNING)


@dataclass(frozen=True)
class TimedPath:
    """A path sampled at a fixed rate.

    Attributes:
        times: sample times [s] from 0, one every ``1 / rate`` and the exact end.
        x: positions (n × d).
        xdot: velocities (n × d) [units/s].
        xddot: accelerations (n × d) [units/s²].
        slowdown: the uniform time scaling applied to meet the limits (1 = none).
        waypoints: the path's waypoints, consecutive duplicates removed (m × d).
        segment: for each sample, the index ``k`` of the waypoints ``k, k + 1`` it lies
            between (n,).
    """

    times: FloatArray
    x: FloatArray
    xdot: FloatArray
    xddot: FloatArray
    slowdown: float
    waypoints: FloatArray
    segment: npt.NDArray[np.intp]

    @property
    def duration(self) -> float:
        """Duration [s]."""
        return float(self.times[-1])


def _distinct(points: FloatArray) -> FloatArray:
    """``points`` without consecutive duplicates."""
    keep = np.ones(len(points), dtype=bool)
    keep[1:] = np.any(np.diff(points, axis=0) != 0.0, axis=1)
    return points[keep]


_SLOWDOWN_MARGIN = 1.002


def _sample_times(duration: float, rate: float) -> FloatArray:
    times = np.arange(0.0, duration, 1.0 / rate)
    if duration - times[-1] > 1e-9:
        times = np.append(times, duration)
    else:
        times[-1] = duration
    return times


@functools.lru_cache(maxsize=16)
def _limits(
    velocity: tuple[float, ...], acceleration: tuple[float, ...]
) -> tuple[toppra.constraint.Constraint, ...]:
    """toppra's constraints for these limits: they keep no state of a path, and building
    them formats a string per coordinate (~0.6 ms), so one pair serves every path."""
    v = np.array(velocity)
    a = np.array(acceleration)
    return (
        toppra.constraint.JointVelocityConstraint(np.column_stack([-v, v])),
        toppra.constraint.JointAccelerationConstraint(
            np.column_stack([-a, a]),
            discretization_scheme=toppra.constraint.DiscretizationType.Interpolation,
        ),
    )


@dataclass(frozen=True)
class _ConstantAcceleration:
    """A path parameterisation ``s(t)`` with constant ``s̈`` between grid points, from
    toppra's grid and path velocities (toppra's ``ParametrizeConstAccel``, evaluated for
    all sample times at once: toppra's own loops in Python over the samples, ~5 µs each).

    Attributes:
        grid: path positions of the grid points (N + 1,).
        speed: path velocities ``ṡ`` at them (N + 1,), ≥ 0.
        times: time at each grid point (N + 1,) [s].
        accel: ``s̈`` on each interval (N,).
    """

    grid: FloatArray
    speed: FloatArray
    times: FloatArray
    accel: FloatArray

    @classmethod
    def of(cls, grid: FloatArray, speed: FloatArray) -> _ConstantAcceleration:
        ds = np.diff(grid)
        squared = speed**2
        accel = 0.5 * np.diff(squared) / ds
        times = np.concatenate([[0.0], np.cumsum(2.0 * ds / (speed[:-1] + speed[1:]))])
        return cls(grid, speed, times, accel)

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def at(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(s, ṡ, s̈)`` at times ``t`` [s] within ``[0, duration]``."""
        k = np.minimum(np.searchsorted(self.times, t, side="right") - 1, len(self.accel) - 1)
        dt = t - self.times[k]
        u = self.accel[k]
        return self.grid[k] + dt * self.speed[k] + 0.5 * dt**2 * u, self.speed[k] + dt * u, u


def _toppra(
    points: FloatArray,
    velocity: FloatArray,
    acceleration: FloatArray,
    rate: float,
    gridpoints: int | None,
) -> TimedPath:
    steps = np.max(np.abs(np.diff(points, axis=0)) / velocity, axis=1)
    knots = np.concatenate([[0.0], np.cumsum(steps)])
    knots /= knots[-1]
    path = toppra.SplineInterpolator(knots, points)
    constraints = list(_limits(tuple(velocity.tolist()), tuple(acceleration.tolist())))
    grid = None if gridpoints is None else np.linspace(0.0, 1.0, gridpoints)
    instance = toppra.algorithm.TOPPRA(constraints, path, gridpoints=grid)
    _, speed, _ = instance.compute_parameterization(0.0, 0.0)
    if speed is None or not np.all(np.isfinite(speed)):
        raise RuntimeError("toppra found no feasible parameterisation")
    profile = _ConstantAcceleration.of(
        np.asarray(instance.problem_data.gridpoints), np.maximum(speed, 0.0)
    )
    duration = profile.duration
    slowdown = 1.0
    for _ in range(8):  # the samples move with each slowdown: check again
        times = _sample_times(duration * slowdown, rate)
        s, sdot, sddot = profile.at(np.minimum(times / slowdown, duration))
        first = np.asarray(path(s, 1), dtype=float)
        x = np.asarray(path(s), dtype=float)
        xdot = first * sdot[:, None] / slowdown
        xddot = np.asarray(path(s, 2), dtype=float) * sdot[:, None] ** 2 + first * sddot[:, None]
        xddot /= slowdown**2
        ratio = max(
            float(np.max(np.abs(xdot) / velocity)),
            math.sqrt(float(np.max(np.abs(xddot) / acceleration))),
        )
        if ratio <= 1.0:
            break
        # A little more than the ratio: the peak sample shifts as the motion slows, and a
        # factor of exactly the ratio can creep towards 1 without reaching it.
        slowdown *= ratio * _SLOWDOWN_MARGIN
    else:
        raise RuntimeError(f"toppra's timing exceeds the limits by {ratio:.3g}× after slowing")
    x[-1] = points[-1]
    xdot[0] = xdot[-1] = 0.0
    segment = np.clip(np.searchsorted(knots, s, side="right") - 1, 0, len(points) - 2)
    return TimedPath(times, x, xdot, xddot, slowdown, points, segment)


def _ruckig(
    points: FloatArray, velocity: FloatArray, acceleration: FloatArray, rate: float, jerk: float
) -> TimedPath:
    import ruckig

    d = points.shape[1]
    generator = ruckig.Ruckig(d)
    parameters = ruckig.InputParameter(d)
    parameters.max_velocity = velocity.tolist()
    parameters.max_acceleration = acceleration.tolist()
    parameters.max_jerk = (jerk * acceleration).tolist()
    parameters.synchronization = ruckig.Synchronization.Phase
    segments = []
    for a, b in itertools.pairwise(points):
        parameters.current_position = a.tolist()
        parameters.target_position = b.tolist()
        trajectory = ruckig.Trajectory(d)
        generator.calculate(parameters, trajectory)
        segments.append(trajectory)
    ends = np.cumsum([s.duration for s in segments])
    duration = float(ends[-1])
    times = _sample_times(duration, rate)
    x = np.empty((len(times), d))
    xdot = np.empty_like(x)
    xddot = np.empty_like(x)
    index = np.minimum(np.searchsorted(ends, times, side="left"), len(segments) - 1)
    for k, (t, i) in enumerate(zip(times, index, strict=True)):
        local = t - (ends[i - 1] if i else 0.0)
        p, v, a = segments[i].at_time(float(local))
        x[k], xdot[k], xddot[k] = p, v, a
    x[-1] = points[-1]
    return TimedPath(times, x, xdot, xddot, 1.0, points, index)


def parameterize(
    points: FloatArray,
    velocity: FloatArray,
    acceleration: FloatArray,
    *,
    rate: float = 500.0,
    method: TimingMethod = "toppra",
    gridpoints: int | None = None,
    jerk: float = 20.0,
) -> TimedPath:
    """A rest-to-rest timing of the path through ``points``, sampled at ``rate``.

    Args:
        points: waypoints (n × d), dense enough that a spline through them stays on the
            constraint set.
        velocity, acceleration: symmetric limits per coordinate (d,), positive.
        rate: sampling rate [Hz] (the controller rate).
        method: ``toppra`` or ``ruckig`` (see the module docstring).
        gridpoints: toppra grid points (``None`` = toppra's automatic choice).
        jerk: ruckig's jerk limit as a multiple of the acceleration limit [1/s].

    Raises:
        RuntimeError: when toppra finds no parameterisation (a numerical failure).
    """
    points = _distinct(np.asarray(points, dtype=float))
    velocity = np.asarray(velocity, dtype=float)
    acceleration = np.asarray(acceleration, dtype=float)
    if np.any(velocity <= 0) or np.any(acceleration <= 0):
        raise ValueError("velocity and acceleration limits must be positive")
    if len(points) < 2:
        zero = np.zeros((1, points.shape[1]))
        return TimedPath(
            np.zeros(1),
            points[:1].copy(),
            zero,
            zero.copy(),
            1.0,
            points[:1].copy(),
            np.zeros(1, dtype=np.intp),
        )
    if method == "ruckig":
        return _ruckig(points, velocity, acceleration, rate, jerk)
    return _toppra(points, velocity, acceleration, rate, gridpoints)
