"""Forward kinematics and frame Jacobians, checked against finite differences."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from r2op.robot.kinematics import Kinematics, skew
from r2op.robot.model import Robot

EPS = 1e-7


@pytest.fixture(scope="module", params=["planar3", "r2c6"])
def robot(request: pytest.FixtureRequest) -> Robot:
    return Robot.load(request.param)


def _random_state(robot: Robot, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    base = pin.SE3(pin.exp3(rng.normal(size=3)), rng.normal(size=3))
    return robot.random_configuration(rng, base=base)


def _finite_difference(
    kin: Kinematics, q: np.ndarray, frame: str, relative_to: str | None
) -> np.ndarray:
    """Columns [d position; d rotation] of T_i_j along each velocity direction."""
    kin.update(q)
    t0 = kin.pose(frame, relative_to)
    columns = []
    for k in range(kin.robot.nv):
        dv = np.zeros(kin.robot.nv)
        dv[k] = EPS
        kin.update(pin.integrate(kin.robot.model, q, dv))
        t1 = kin.pose(frame, relative_to)
        linear = (t1[:3, 3] - t0[:3, 3]) / EPS
        angular = pin.log3(t1[:3, :3] @ t0[:3, :3].T) / EPS  # in the base frame's axes
        columns.append(np.concatenate([linear, angular]))
    return np.array(columns).T


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_world_jacobian_matches_finite_differences(robot: Robot, seed: int) -> None:
    kin = Kinematics(robot)
    q = _random_state(robot, seed)
    frame = robot.frame_names[-1]
    kin.update_jacobians(q)
    analytic = kin.jacobian(frame)
    assert analytic.shape == (6, robot.nv)
    np.testing.assert_allclose(analytic, _finite_difference(kin, q, frame, None), atol=1e-5)


RELATIVE_PAIRS = {
    "planar3": [("tip", "link1"), ("link1", "tip"), ("link2", "base")],
    "r2c6": [
        ("r2/left_palm", "r2/right_palm"),
        ("r2/waist_center", "r2/left_leg/gripper/tip"),
        ("r2/right_leg/gripper/tip", "r2/left_leg/gripper/tip"),
    ],
}


@pytest.mark.parametrize("seed", [3, 4])
def test_relative_jacobian_matches_finite_differences(robot: Robot, seed: int) -> None:
    kin = Kinematics(robot)
    q = _random_state(robot, seed)
    for frame, base in RELATIVE_PAIRS[robot.name]:
        kin.update_jacobians(q)
        analytic = kin.jacobian(frame, relative_to=base)
        numeric = _finite_difference(kin, q, frame, base)
        np.testing.assert_allclose(analytic, numeric, atol=1e-5, err_msg=f"{frame} in {base}")


def test_relative_jacobian_of_a_frame_to_itself_is_zero(robot: Robot) -> None:
    kin = Kinematics(robot)
    kin.update_jacobians(_random_state(robot, 5))
    frame = robot.frame_names[-1]
    np.testing.assert_allclose(kin.jacobian(frame, relative_to=frame), 0.0, atol=1e-12)


def test_planar_tip_position_is_the_sum_of_the_links() -> None:
    robot = Robot.load("planar3")
    kin = Kinematics(robot)
    a, b, c = 0.3, -0.7, 1.1
    kin.update(robot.configuration({"joint1": a, "joint2": b, "joint3": c}))
    expected = np.array(
        [
            0.5 * np.cos(a) + 0.4 * np.cos(a + b) + 0.3 * np.cos(a + b + c),
            0.5 * np.sin(a) + 0.4 * np.sin(a + b) + 0.3 * np.sin(a + b + c),
            0.0,
        ]
    )
    np.testing.assert_allclose(kin.pose("tip")[:3, 3], expected, atol=1e-12)


def test_pose_relative_to_a_frame_composes_with_world_poses(robot: Robot) -> None:
    kin = Kinematics(robot)
    kin.update(_random_state(robot, 6))
    a, b = robot.frame_names[1], robot.frame_names[-1]
    np.testing.assert_allclose(kin.pose(a) @ kin.pose(b, relative_to=a), kin.pose(b), atol=1e-12)


def test_skew_is_the_cross_product() -> None:
    rng = np.random.default_rng(0)
    v, w = rng.normal(size=3), rng.normal(size=3)
    np.testing.assert_allclose(skew(v) @ w, np.cross(v, w))
