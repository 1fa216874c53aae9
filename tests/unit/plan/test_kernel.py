"""The compiled kernel against the reference maths: kinematics, constraints, Jacobians, stub."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from r2op.plan import kernel
from r2op.plan.constraints import BoundConstraint, FrameRef, PoseConstraint, PositionVolume
from r2op.plan.space import AmbientSpace
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot

ROOT = Path(__file__).resolve().parents[3]
FRAMES = ("r2/right_palm", "r2/left_leg/gripper/tip", "r2/waist_center", "r2/left_palm")
JOINTS = ("left_leg", "torso", "right_arm")
TETRAHEDRON = (
    np.array([[0.0, 0, 0], [0.3, 0, 0], [0, 0.3, 0], [0, 0, 0.3]]) - 0.05,
    np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]),
)
VOLUMES = (
    None,
    PositionVolume.of_box((0.1, 0.05, 0.2)),
    PositionVolume.of_sphere(0.05),
    PositionVolume.of_cylinder(0.05, 0.3),
    PositionVolume.of_mesh(*TETRAHEDRON),
)
TOLERANCES = (
    None,
    np.array([0.01, 0.02, np.inf]),  # the tilt of z (swing)
    np.array([np.inf, 0.1, np.inf]),  # the twist about y
    np.array([0.01, 0.02, 0.03]),  # all three
)


@pytest.fixture(scope="module")
def r2() -> Robot:
    return Robot.load("r2c6")


def _random_case(r2: Robot, seed: int) -> tuple[AmbientSpace, np.ndarray, PoseConstraint]:
    rng = np.random.default_rng(seed)
    pin.seed(seed)
    start = r2.random_configuration(rng, pin.SE3.Random())
    joints = tuple(j for group in JOINTS for j in r2.group(group))
    space = AmbientSpace(r2, start, joints, floating_base=True)
    x = np.clip(space.to_x(start) + rng.normal(0, 0.3, space.dimension), space.lower, space.upper)
    frame = FRAMES[rng.integers(len(FRAMES))]
    base = [f for f in (*FRAMES, None) if f != frame][rng.integers(len(FRAMES))]
    offset = pin.SE3.Random().homogeneous if rng.random() < 0.5 else np.eye(4)
    base_offset = pin.SE3.Random().homogeneous if rng.random() < 0.5 else np.eye(4)
    volume = VOLUMES[rng.integers(len(VOLUMES))]
    tolerance = TOLERANCES[rng.integers(len(TOLERANCES))]
    if volume is None and tolerance is None:
        tolerance = TOLERANCES[3]
    constraint = PoseConstraint(
        "c",
        FrameRef(frame, offset),
        FrameRef(base, base_offset) if base else FrameRef.world(base_offset),
        pin.SE3.Random().homogeneous,
        volume,
        tolerance,
    )
    return space, x, constraint


@settings(max_examples=150, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), margin=st.sampled_from([0.0, 0.5, 1.0]))
def test_constraints_equal_the_reference_maths(r2: Robot, seed: int, margin: float) -> None:
    """Coordinates, residual, task error, violations and the Jacobian in x (the reference's
    velocity Jacobian through the ambient chart) agree with r2op.plan.constraints."""
    space, x, constraint = _random_case(r2, seed)
    kin = Kinematics(r2)
    kin.update_jacobians(space.to_q(x))
    reference = BoundConstraint(r2, constraint).evaluate(kin, margin=margin)
    stack = kernel.Stack(
        space.kernel, [kernel.constraint(r2, constraint)], [[0]], [1], space.lower, space.upper
    )
    coordinates, residual, error, jacobian, position, orientation = stack.evaluate(
        x, 0, True, margin
    )
    np.testing.assert_allclose(coordinates, reference.coordinates, atol=1e-12)
    np.testing.assert_allclose(residual, reference.residual, atol=1e-12)
    np.testing.assert_allclose(error, reference.error, atol=1e-12)
    assert position == pytest.approx(reference.position_violation, abs=1e-12)
    assert orientation == pytest.approx(reference.orientation_violation, abs=1e-12)
    assert reference.jacobian is not None
    expected = reference.jacobian[:, space.velocity_columns] @ space.ambient_jacobian(x)
    np.testing.assert_allclose(jacobian, expected, atol=1e-10)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**31 - 1))
def test_constraint_jacobians_match_finite_differences(r2: Robot, seed: int) -> None:
    space, x, constraint = _random_case(r2, seed)
    bound = kernel.constraint(r2, constraint)
    stack = kernel.Stack(space.kernel, [bound], [[0]], [1], space.lower, space.upper)
    if np.any(np.abs(stack.evaluate(x, 0, False)[0][bound.n_position :]) > np.pi - 0.01):
        return  # a twist at ±π wraps: no derivative there
    jacobian = stack.evaluate(x, 0, True, 1.0)[3]
    step = 1e-6
    numeric = np.empty_like(jacobian)
    for k in range(len(x)):
        plus, minus = x.copy(), x.copy()
        plus[k] += step
        minus[k] -= step
        numeric[:, k] = (stack.evaluate(plus, 0, False)[0] - stack.evaluate(minus, 0, False)[0]) / (
            2 * step
        )
    np.testing.assert_allclose(jacobian, numeric, atol=1e-6)


def test_stack_residual_and_its_jacobian_match_finite_differences(r2: Robot) -> None:
    """The stacked residual OMPL sees (distance outside each volume) and its Jacobian."""
    for seed in range(20):
        space, x, constraint = _random_case(r2, seed)
        stack = kernel.Stack(
            space.kernel, [kernel.constraint(r2, constraint)], [[0]], [1], space.lower, space.upper
        )
        jacobian = stack.jacobian(x, False)
        step = 1e-7
        for k in range(len(x)):
            plus, minus = x.copy(), x.copy()
            plus[k] += step
            minus[k] -= step
            numeric = (stack.function(plus, False) - stack.function(minus, False)) / (2 * step)
            np.testing.assert_allclose(jacobian[:, k], numeric, atol=1e-5)


def frames_agree(robot: Robot, names: Sequence[str], rng: np.random.Generator) -> None:
    """At random configurations (every joint and the base moving), the kernel's frame
    poses and Jacobians in x equal pinocchio's through the ambient chart."""
    kin = Kinematics(robot)
    for _ in range(10):
        start = robot.random_configuration(rng, pin.SE3.Random())
        space = AmbientSpace(robot, start, robot.joint_names, floating_base=True)
        x = space.to_x(start) + rng.normal(0, 0.2, space.dimension)
        kin.update_jacobians(space.to_q(x))
        for name in names:
            frame = robot.frame_id(name)
            np.testing.assert_allclose(
                space.kernel.frame_pose(x, frame), kin.pose(name), atol=1e-12
            )
            expected = kin.world_jacobian(frame)[:, space.velocity_columns] @ (
                space.ambient_jacobian(x)
            )
            np.testing.assert_allclose(space.kernel.frame_jacobian(x, frame), expected, atol=1e-11)


def test_frames_and_jacobians_equal_pinocchio(r2: Robot) -> None:
    frames_agree(r2, FRAMES, np.random.default_rng(0))


def test_the_mappings_invert_each_other(r2: Robot) -> None:
    rng = np.random.default_rng(1)
    start = r2.random_configuration(rng, pin.SE3.Random())
    space = AmbientSpace(r2, start, r2.group("left_arm"), floating_base=True)
    xs = space.to_x(start) + rng.normal(0, 0.4, (10, space.dimension))
    qs = space.to_q_many(xs)
    for x, q in zip(xs, qs, strict=True):
        np.testing.assert_allclose(space.to_x(q), x, atol=1e-12)
        np.testing.assert_array_equal(q, space.to_q(x))
        assert np.linalg.norm(q[3:7]) == pytest.approx(1.0)


def test_a_joint_the_kernel_does_not_model_is_refused() -> None:
    model = pin.Model()
    model.addJoint(0, pin.JointModelSpherical(), pin.SE3.Identity(), "ball")
    robot = type("Fake", (), {"model": model})()
    with pytest.raises(ValueError, match="cannot plan for"):
        kernel.tree(robot)  # type: ignore[arg-type]


def test_bad_indices_are_errors_not_crashes(r2: Robot) -> None:
    start = r2.configuration(pose="ready")
    space = AmbientSpace(r2, start, r2.group("left_arm"), floating_base=False)
    goal = PoseConstraint("c", FrameRef("r2/left_palm"), FrameRef.world(), np.eye(4), None, [0.1])
    bound = [kernel.constraint(r2, goal)]
    with pytest.raises(ValueError):
        kernel.Stack(space.kernel, bound, [[1]], [1], space.lower, space.upper)
    with pytest.raises(ValueError):
        kernel.Stack(space.kernel, bound, [[0]], [2], space.lower, space.upper)
    with pytest.raises(ValueError):
        space.kernel.frame_pose(space.to_x(start), 10**6)


def test_the_committed_stub_is_the_generated_one(tmp_path: Path) -> None:
    """``r2op/plan/_kernel.pyi`` (read by mypy from the checkout) is nanobind's stub of the
    built module: regenerate it with ``python -m nanobind.stubgen -m r2op.plan._kernel -o
    r2op/plan/_kernel.pyi`` after changing the bindings."""
    pytest.importorskip("nanobind.stubgen")
    out = tmp_path / "_kernel.pyi"
    subprocess.run(
        [sys.executable, "-m", "nanobind.stubgen", "-q", "-m", "r2op.plan._kernel", "-o", str(out)],
        check=True,
    )
    assert out.read_text() == (ROOT / "r2op/plan/_kernel.pyi").read_text()


def test_velocities_are_the_chart_applied_to_the_rates(r2: Robot) -> None:
    """Pinocchio velocities of moving along ẋ: the ambient chart's Jacobian times ẋ."""
    rng = np.random.default_rng(2)
    start = r2.random_configuration(rng, pin.SE3.Random())
    space = AmbientSpace(r2, start, r2.group("right_leg"), floating_base=True)
    xs = space.to_x(start) + rng.normal(0, 0.4, (6, space.dimension))
    xdots = rng.normal(0, 1.0, xs.shape)
    for x, xdot, v in zip(xs, xdots, space.velocities(xs, xdots), strict=True):
        expected = np.zeros(r2.nv)
        expected[space.velocity_columns] = space.ambient_jacobian(x) @ xdot
        np.testing.assert_allclose(v, expected, atol=1e-12)
        step = 1e-7  # the velocity integrates to the configuration at x + ẋ dt
        moved = pin.integrate(r2.model, space.to_q(x), v * step)
        np.testing.assert_allclose(moved, space.to_q(x + xdot * step), atol=1e-11)
