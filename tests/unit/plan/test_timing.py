"""Time parameterisation: limits hold at the controller rate, the path is followed."""

from __future__ import annotations

import numpy as np
import pytest

from r2op.plan.timing import parameterize

RATE = 500.0


def _path(dof: int = 6, n: int = 40) -> np.ndarray:
    rng = np.random.default_rng(3)
    return np.cumsum(rng.normal(0.0, 0.03, (n, dof)), axis=0)


def _check(timed, points, velocity, acceleration) -> None:  # type: ignore[no-untyped-def]
    np.testing.assert_allclose(timed.x[0], points[0], atol=1e-9)
    np.testing.assert_allclose(timed.x[-1], points[-1], atol=1e-12)
    dt = np.diff(timed.times)
    assert dt.max() == pytest.approx(1 / RATE) and dt.min() > 0
    assert np.all(np.abs(timed.xdot) <= velocity * (1 + 1e-6))
    assert np.all(np.abs(timed.xddot) <= acceleration * (1 + 1e-6))
    fd_velocity = np.diff(timed.x, axis=0) / dt[:, None]
    assert np.all(np.abs(fd_velocity) <= velocity * 1.01)
    np.testing.assert_allclose(timed.xdot[[0, -1]], 0.0, atol=1e-12)


@pytest.mark.parametrize("gridpoints", [None, 60])
def test_toppra_respects_limits_at_every_sample(gridpoints: int | None) -> None:
    points = _path()
    velocity = np.array([0.3, 0.3, 0.6, 0.6, 1.0, 1.0])
    acceleration = 2 * velocity
    timed = parameterize(points, velocity, acceleration, rate=RATE, gridpoints=gridpoints)
    _check(timed, points, velocity, acceleration)
    if gridpoints == 60:
        assert timed.slowdown > 1.0  # a coarse grid overshoots; the check slows it down
    # some coordinate runs at a limit: the timing is not needlessly slow
    assert (
        np.max(np.abs(timed.xdot) / velocity) > 0.9
        or np.max(np.abs(timed.xddot) / acceleration) > 0.9
    )


def test_toppra_follows_the_waypoints() -> None:
    points = _path(3, 30)
    timed = parameterize(points, np.ones(3), np.ones(3), rate=RATE)
    for point in points:  # every waypoint is passed within a sample's travel
        nearest = np.min(np.max(np.abs(timed.x - point), axis=1))
        assert nearest < 1.0 / RATE * 1.01


def test_ruckig_moves_straight_between_waypoints() -> None:
    points = _path(4, 5)
    velocity, acceleration = np.full(4, 0.5), np.full(4, 1.0)
    timed = parameterize(points, velocity, acceleration, rate=RATE, method="ruckig")
    _check(timed, points, velocity, acceleration)
    a, b = points[0], points[1]
    first = timed.x[: int(len(timed.x) / 5)]
    along = (first - a) @ (b - a) / ((b - a) @ (b - a))
    np.testing.assert_allclose(first, a + along[:, None] * (b - a), atol=1e-6)


def test_a_single_point_is_a_hold() -> None:
    timed = parameterize(np.zeros((3, 2)), np.ones(2), np.ones(2))
    assert timed.duration == 0.0 and len(timed.x) == 1


def test_limits_must_be_positive() -> None:
    with pytest.raises(ValueError):
        parameterize(_path(2, 3), np.array([1.0, 0.0]), np.ones(2))


def test_the_constant_acceleration_profile_is_toppras() -> None:
    """Our vectorised evaluation of the profile gives toppra's ``ParametrizeConstAccel``."""
    import toppra
    import toppra.algorithm

    from r2op.plan.timing import _ConstantAcceleration, _limits

    points = _path()
    velocity = np.array([0.3, 0.3, 0.6, 0.6, 1.0, 1.0])
    path = toppra.SplineInterpolator(np.linspace(0.0, 1.0, len(points)), points)
    constraints = list(_limits(tuple(velocity), tuple(2 * velocity)))
    instance = toppra.algorithm.TOPPRA(constraints, path, parametrizer="ParametrizeConstAccel")
    reference = instance.compute_trajectory(0.0, 0.0)
    assert reference is not None
    data = instance.problem_data
    profile = _ConstantAcceleration.of(np.asarray(data.gridpoints), data.sd_vec)
    assert profile.duration == reference.duration
    times = np.linspace(0.0, profile.duration, 777)
    s, sdot, sddot = profile.at(times)
    np.testing.assert_array_equal(path(s), reference(times))
    np.testing.assert_allclose(path(s, 1) * sdot[:, None], reference(times, 1), atol=1e-12)
    np.testing.assert_allclose(
        path(s, 2) * sdot[:, None] ** 2 + path(s, 1) * sddot[:, None],
        reference(times, 2),
        atol=1e-9,
    )
