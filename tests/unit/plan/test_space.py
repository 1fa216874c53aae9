"""Ambient coordinates ↔ configurations: round trips, bounds, velocities, angle wrapping."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from r2op.plan.space import AmbientSpace
from r2op.robot.model import BASE_NQ, Robot


@pytest.fixture(scope="module")
def planar3() -> Robot:
    return Robot.load("planar3")


@pytest.fixture(scope="module")
def r2() -> Robot:
    return Robot.load("r2c6")


def _tilted_start(r2: Robot) -> np.ndarray:
    base = pin.SE3(pin.exp3(np.array([0.3, -0.2, 1.1])), np.array([0.4, -0.1, 1.2]))
    return r2.configuration(base=base, pose="ready")


def test_fixed_base_round_trip(planar3: Robot) -> None:
    start = planar3.configuration(pose="folded")
    space = AmbientSpace(planar3, start, ("joint3", "joint1"), floating_base=False)
    assert space.joint_names == ("joint1", "joint3") and space.dimension == 2
    np.testing.assert_array_equal(space.to_x(start), [0.5, -2.0])
    q = space.to_q(np.array([0.1, 0.2]))
    np.testing.assert_array_equal(q[BASE_NQ:], [0.1, 2.0, 0.2])  # joint2 stays as in start
    np.testing.assert_array_equal(space.lower, [-3.0, -2.5])


def test_floating_base_round_trip(r2: Robot) -> None:
    start = _tilted_start(r2)
    space = AmbientSpace(r2, start, r2.group("left_leg"), floating_base=True)
    assert space.dimension == 6 + 7
    x0 = space.to_x(start)
    np.testing.assert_allclose(x0[3:6], 0.0, atol=1e-12)  # rotation about the start
    rng = np.random.default_rng(0)
    for _ in range(20):
        x = x0 + rng.normal(0, 0.5, space.dimension)
        x[space.offset :] = np.clip(x[space.offset :], space.lower[6:], space.upper[6:])
        q = space.to_q(x)
        assert np.linalg.norm(q[3:7]) == pytest.approx(1.0)
        np.testing.assert_allclose(space.to_x(q), x, atol=1e-9)
    base = space.to_q(x0 + np.r_[0, 0, 0, 0, 0, 0.5, np.zeros(7)])
    rotation = pin.Quaternion(base[3:7]).matrix()
    start_rotation = pin.Quaternion(start[3:7]).matrix()
    # the rotation vector is in the start base frame's axes: R = R0 exp(w)
    np.testing.assert_allclose(
        start_rotation.T @ rotation, pin.exp3(np.array([0, 0, 0.5])), atol=1e-12
    )


def test_workspace_bounds(r2: Robot) -> None:
    start = r2.configuration(pose="ready")
    box = (np.array([-1.0, -1.0, -0.5]), np.array([1.0, 1.0, 0.5]))
    space = AmbientSpace(r2, start, ("r2/waist/joint0",), floating_base=True, workspace=box)
    np.testing.assert_array_equal(space.lower[:3], box[0])
    np.testing.assert_array_equal(space.upper[3:6], np.full(3, math.pi))
    x = space.to_x(start)
    assert space.contains(x)
    x[2] = 0.6
    assert not space.contains(x)
    with pytest.raises(ValueError):
        AmbientSpace(r2, start, (), True, workspace=(box[1], box[0]))
    with pytest.raises(ValueError):
        AmbientSpace(r2, start[:-1], (), False)


def test_velocity_matches_the_configuration_derivative(r2: Robot) -> None:
    start = _tilted_start(r2)
    space = AmbientSpace(r2, start, r2.group("right_leg"), floating_base=True)
    rng = np.random.default_rng(1)
    x = space.to_x(start) + np.r_[rng.normal(0, 0.1, 6), np.zeros(7)]
    xdot = rng.normal(0, 1.0, space.dimension)
    h = 1e-6
    numeric = pin.difference(r2.model, space.to_q(x), space.to_q(x + h * xdot)) / h
    (velocity,) = space.velocities(x[None, :], xdot[None, :])
    np.testing.assert_allclose(velocity, numeric, atol=1e-5)


def test_nearest_equivalent_angle(r2: Robot) -> None:
    start = r2.configuration(pose="ready")
    joints = ("r2/left_leg/joint0", "r2/left_leg/joint1")  # ±π and a narrower range
    space = AmbientSpace(r2, start, joints, floating_base=False)
    kept = space.nearest_equivalent(np.array([-3.0, 0.5]), np.array([3.0, 0.0]))
    np.testing.assert_array_equal(kept, [-3.0, 0.5])  # -3 + 2π is beyond the ±π limit
    space.lower = np.array([-2 * math.pi, -1.0])  # a joint with more than one turn
    space.upper = np.array([2 * math.pi, 1.0])
    wide = space.nearest_equivalent(np.array([-3.0, 0.0]), np.array([3.0, 0.0]))
    assert wide[0] == pytest.approx(-3.0 + 2 * math.pi)
    far = space.nearest_equivalent(np.array([5.5, 0.0]), np.array([-6.0, 0.0]))
    assert far[0] == pytest.approx(5.5 - 4 * math.pi + 2 * math.pi)
