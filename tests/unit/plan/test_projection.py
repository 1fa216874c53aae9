"""Projection onto constraint stacks: the prioritised DLS core, properties on planar3, R2 stacks."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from benchmarks.planning import fixed
from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume
from r2op.plan.projection import (
    ProjectionOptions,
    ProjectionResult,
    Projector,
    hierarchical_dls,
)
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import BASE_NQ, BASE_NV, Robot

INF = np.inf
LF, RF = "r2/left_leg/gripper/tip", "r2/right_leg/gripper/tip"
LP, RP, WAIST = "r2/left_palm", "r2/right_palm", "r2/waist_center"


@pytest.fixture(scope="module")
def planar3() -> Robot:
    return Robot.load("planar3")


@pytest.fixture(scope="module")
def r2() -> Robot:
    return Robot.load("r2c6")


# ---------------------------------------------------------------------- the prioritised solver


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), rows=st.lists(st.integers(1, 3), min_size=1, max_size=3))
def test_dls_satisfies_compatible_levels(seed: int, rows: list[int]) -> None:
    rng = np.random.default_rng(seed)
    n = sum(rows) + 2
    tasks = [(rng.normal(size=(m, n)), rng.normal(size=m)) for m in rows]
    v, projectors = hierarchical_dls(tasks, 1e-6, n)
    for jac, err in tasks:
        np.testing.assert_allclose(jac @ v, err, atol=1e-6 * (1 + np.abs(err).max()) * 1e3)
    for k, projector in enumerate(projectors[1:], start=1):
        assert projector is not None
        for jac, _ in tasks[:k]:
            np.testing.assert_allclose(jac @ projector, 0.0, atol=1e-5)


def test_dls_lower_level_cannot_disturb_a_higher_one() -> None:
    high = (np.array([[1.0, 0.0, 0.0]]), np.array([1.0]))
    conflicting = (np.array([[1.0, 1.0, 0.0], [1.0, 0.0, 0.0]]), np.array([3.0, 2.0]))
    v, _ = hierarchical_dls([high, conflicting], 1e-6, 3)
    assert v[0] == pytest.approx(1.0, abs=1e-6)
    assert v[1] == pytest.approx(2.0, abs=1e-5)  # the part of level 2 the null space allows
    one_level, _ = hierarchical_dls(
        [(np.vstack([high[0], conflicting[0]]), np.r_[1, 3, 2])], 1e-6, 3
    )
    assert abs(one_level[0] - 1.0) > 0.1  # stacking the levels instead trades them off


def test_dls_is_damped_at_singularities() -> None:
    singular = (np.array([[1.0, 0.0], [1.0, 1e-9]]), np.array([0.0, 1.0]))
    v, _ = hierarchical_dls([singular], 1e-2, 2)
    assert np.linalg.norm(v) < 100.0


# ---------------------------------------------------------------------- planar3 properties


def _tip_constraint(
    robot: Robot, q_target: np.ndarray, orientation: float | None, volume: PositionVolume
) -> PoseConstraint:
    kin = Kinematics(robot)
    kin.update(q_target)
    tolerance = None if orientation is None else np.array([INF, INF, orientation])
    return PoseConstraint(
        "tip goal", FrameRef("tip"), FrameRef.world(), kin.pose("tip"), volume, tolerance
    )


VOLUMES = [
    PositionVolume.of_box((0.01, 0.01, 1.0)),
    PositionVolume.of_box((0.1, 0.05, 0.1)),
    PositionVolume.of_cylinder(0.005, 0.5),
]


def _check(
    projector: Projector,
    result: ProjectionResult,
    q0: np.ndarray,
    stack: list[PoseConstraint],
    rng: np.random.Generator,
) -> None:
    robot = projector.robot
    assert robot.within_limits(result.q, 1e-12)
    inactive = ~projector.active
    moved = np.zeros(robot.nv, dtype=bool)
    moved[BASE_NV:] = np.abs(result.q[BASE_NQ:] - q0[BASE_NQ:]) > 0
    moved[:BASE_NV] = np.any(result.q[:BASE_NQ] != q0[:BASE_NQ])
    assert not np.any(moved & inactive)
    if result.success:
        assert result.reason is None and result.failed_level is None
        assert projector.satisfies(result.q, stack)
        again = projector.project(result.q, stack, [], rng)
        assert again.success and again.iterations == 0
        np.testing.assert_allclose(again.q, result.q, atol=1e-12)
    else:
        assert isinstance(result.reason, str) and result.failed_level is not None
        assert result.worst_violation > projector.options.position_tolerance


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    volume=st.sampled_from(VOLUMES),
    orientation=st.sampled_from([None, 0.02, 0.2]),
    sigma=st.sampled_from([0.1, 0.5, 2.0]),
)
def test_planar3_projection_properties(
    planar3: Robot, seed: int, volume: PositionVolume, orientation: float | None, sigma: float
) -> None:
    rng = np.random.default_rng(seed)
    q_target = planar3.random_configuration(rng)
    stack = [_tip_constraint(planar3, q_target, orientation, volume)]
    q0 = q_target.copy()
    q0[BASE_NQ:] = np.clip(q0[BASE_NQ:] + rng.normal(0, sigma, 3), planar3.lower, planar3.upper)
    projector = Projector.for_group(planar3, "arm")
    result = projector.project(q0, stack, [], rng)
    _check(projector, result, q0, stack, rng)
    if sigma <= 0.5:
        assert result.success, result.reason


def test_planar3_success_rate_from_random_seeds(planar3: Robot) -> None:
    projector = Projector.for_group(planar3, "arm")
    rng = np.random.default_rng(7)
    successes = 0
    for _ in range(60):
        stack = [_tip_constraint(planar3, planar3.random_configuration(rng), 0.05, VOLUMES[0])]
        result = projector.project(planar3.random_configuration(rng), stack, [], rng)
        successes += result.success
    assert successes >= 51  # ≥ 85 % from seeds drawn uniformly over the joint limits


def test_projection_is_deterministic_for_a_seed(planar3: Robot) -> None:
    projector = Projector.for_group(planar3, "arm")
    rng = np.random.default_rng(3)
    stack = [_tip_constraint(planar3, planar3.random_configuration(rng), 0.01, VOLUMES[0])]
    q0 = planar3.random_configuration(rng)
    first = projector.project(q0, stack, [], np.random.default_rng(11))
    second = projector.project(q0, stack, [], np.random.default_rng(11))
    np.testing.assert_array_equal(first.q, second.q)
    assert (first.iterations, first.restarts) == (second.iterations, second.restarts)


def test_unreachable_goal_fails_with_a_reason(planar3: Robot) -> None:
    target = np.eye(4)
    target[:3, 3] = [5.0, 0.0, 0.0]
    far = PoseConstraint(
        "too far", FrameRef("tip"), FrameRef.world(), target, PositionVolume.of_sphere(0.01)
    )
    options = ProjectionOptions(max_restarts=2, max_iterations=30)
    projector = Projector.for_group(planar3, "arm", options)
    result = projector.project(planar3.configuration(), [far], [], np.random.default_rng(0))
    assert not result.success
    assert result.failed_level == 0
    assert result.reason is not None and "too far" in result.reason
    assert result.worst_violation == pytest.approx(5.0 - 1.2 - 0.01, abs=1e-3)
    assert result.restarts == 2
    assert result.iterations <= 3 * 31


def _planar_chain(robot: Robot, q: np.ndarray) -> tuple[PoseConstraint, PoseConstraint]:
    """Global: link3's origin held (1 mm); relative: the tip's heading in link1 (0.01 rad)."""
    kin = Kinematics(robot)
    kin.update(q)
    elbow = PoseConstraint(
        "elbow",
        FrameRef("link3"),
        FrameRef.world(),
        kin.pose("link3"),
        PositionVolume.of_sphere(0.001),
    )
    heading = PoseConstraint(
        "heading",
        FrameRef("tip"),
        FrameRef("link1"),
        kin.pose("tip", "link1"),
        None,
        np.array([INF, INF, 0.01]),
    )
    return elbow, heading


def test_relative_constraints_are_added_after_the_globals(planar3: Robot) -> None:
    rng = np.random.default_rng(5)
    projector = Projector.for_group(planar3, "arm")
    for _ in range(20):
        q_target = planar3.random_configuration(rng)
        elbow, heading = _planar_chain(planar3, q_target)
        q0 = q_target.copy()
        q0[BASE_NQ:] = np.clip(q0[BASE_NQ:] + rng.normal(0, 0.3, 3), planar3.lower, planar3.upper)
        result = projector.project(q0, [elbow], [heading], rng)
        assert result.success, result.reason
        assert projector.satisfies(result.q, [elbow, heading])


def test_an_impossible_relative_constraint_names_its_level(planar3: Robot) -> None:
    q = planar3.configuration(pose="folded")
    elbow, _ = _planar_chain(planar3, q)
    target = np.eye(4)
    target[:3, 3] = [1.0, 0.0, 0.0]  # the tip is rigidly 0.3 m from link3
    rigid = PoseConstraint(
        "rigid", FrameRef("tip"), FrameRef("link3"), target, PositionVolume.of_sphere(0.01)
    )
    options = ProjectionOptions(max_restarts=1, max_iterations=20)
    result = Projector.for_group(planar3, "arm", options).project(
        q, [elbow], [rigid], np.random.default_rng(0)
    )
    assert not result.success
    assert result.failed_level == 1
    assert result.reason is not None and "rigid" in result.reason


@pytest.mark.parametrize("limits", ["saturate", "clamp"])
def test_both_limit_strategies_solve_near_seeds(planar3: Robot, limits: str) -> None:
    projector = Projector.for_group(planar3, "arm", ProjectionOptions(limits=limits))  # type: ignore[arg-type]
    rng = np.random.default_rng(1)
    for _ in range(20):
        q_target = planar3.random_configuration(rng)
        stack = [_tip_constraint(planar3, q_target, 0.05, VOLUMES[1])]
        q0 = q_target.copy()
        q0[BASE_NQ:] = np.clip(q0[BASE_NQ:] + rng.normal(0, 0.2, 3), planar3.lower, planar3.upper)
        result = projector.project(q0, stack, [], rng)
        assert result.success, result.reason
        assert planar3.within_limits(result.q)


def test_active_mask_and_options_validation(planar3: Robot) -> None:
    whole = Projector.for_group(planar3, "whole_body")
    assert whole.active.all()
    arm = Projector(planar3, ["joint1", "joint3"])
    assert list(np.flatnonzero(arm.active)) == [BASE_NV, BASE_NV + 2]
    with pytest.raises(ValueError):
        Projector(planar3, np.ones(3, dtype=bool))
    with pytest.raises(ValueError):
        ProjectionOptions(margin=1.5)
    with pytest.raises(ValueError):
        ProjectionOptions(damping=0.0)


def test_floating_base_moves_only_when_active(planar3: Robot) -> None:
    target = np.eye(4)
    target[:3, 3] = [3.0, 1.0, 0.5]  # out of the arm's reach, not of a floating robot's
    goal = PoseConstraint(
        "goal", FrameRef("tip"), FrameRef.world(), target, PositionVolume.of_sphere(0.01)
    )
    q0 = planar3.configuration()
    rng = np.random.default_rng(0)
    floating = Projector.for_group(planar3, "whole_body").project(q0, [goal], [], rng)
    assert floating.success, floating.reason
    fixed = Projector.for_group(planar3, "arm", ProjectionOptions(max_restarts=1)).project(
        q0, [goal], [], rng
    )
    assert not fixed.success
    np.testing.assert_array_equal(fixed.q[:BASE_NQ], q0[:BASE_NQ])


# ---------------------------------------------------------------------- R2 stacks


def _r2_solution(r2: Robot, rng: np.random.Generator) -> np.ndarray:
    q = r2.configuration(pose="ready")
    q[BASE_NQ:] = np.clip(q[BASE_NQ:] + rng.normal(0, 0.1, r2.nv - BASE_NV), r2.lower, r2.upper)
    return q


def _perturbed(r2: Robot, q: np.ndarray, rng: np.random.Generator, sigma: float) -> np.ndarray:
    out = q.copy()
    out[BASE_NQ:] = np.clip(q[BASE_NQ:] + rng.normal(0, sigma, r2.nv - BASE_NV), r2.lower, r2.upper)
    return out


def argos_stack(
    r2: Robot, q: np.ndarray, rng: np.random.Generator
) -> tuple[list[PoseConstraint], list[PoseConstraint]]:
    """Left foot fixed, right palm to a box a few cm away, torso roll/pitch held (ARGOS)."""
    kin = Kinematics(r2)
    kin.update(q)
    palm = kin.pose(RP).copy()
    palm[:3, 3] += rng.uniform(-0.03, 0.03, 3)
    goal = PoseConstraint(
        "right palm",
        FrameRef(RP),
        FrameRef.world(),
        palm,
        PositionVolume.of_box((0.02, 0.02, 0.02)),
        np.full(3, 0.05),
    )
    argos = PoseConstraint(
        "argos",
        FrameRef(WAIST),
        FrameRef(LF),
        kin.pose(WAIST, LF),
        None,
        np.array([0.005, 0.005, INF]),
    )
    return [fixed(kin, LF), goal], [argos]


def ctb_stack(
    r2: Robot, q: np.ndarray, rng: np.random.Generator
) -> tuple[list[PoseConstraint], list[PoseConstraint]]:
    """Both feet fixed, right palm goal (2 cm box, 0.05 rad), left palm held relative to it."""
    kin = Kinematics(r2)
    kin.update(q)
    palm = kin.pose(RP).copy()
    palm[:3, 3] += rng.uniform(-0.03, 0.03, 3)
    goal = PoseConstraint(
        "right palm",
        FrameRef(RP),
        FrameRef.world(),
        palm,
        PositionVolume.of_box((0.02, 0.02, 0.02)),
        np.full(3, 0.05),
    )
    hold = PoseConstraint(
        "hold ctb",
        FrameRef(LP),
        FrameRef(RP),
        kin.pose(LP, RP),
        PositionVolume.of_sphere(0.005),
        np.full(3, 0.01),
    )
    return [fixed(kin, LF), fixed(kin, RF), goal], [hold]


@pytest.mark.parametrize("stack", [argos_stack, ctb_stack])
@pytest.mark.parametrize("sigma", [0.1, 0.3])
def test_r2_stacks_from_perturbed_seeds(r2: Robot, stack: object, sigma: float) -> None:
    projector = Projector.for_group(r2, "whole_body")
    rng = np.random.default_rng(int(sigma * 10))
    successes = 0
    for _ in range(10):
        q_solution = _r2_solution(r2, rng)
        globals_, relatives = stack(r2, q_solution, rng)  # type: ignore[operator]
        q0 = _perturbed(r2, q_solution, rng, sigma)
        result = projector.project(q0, globals_, relatives, rng)
        successes += result.success
        if result.success:
            assert projector.satisfies(result.q, [*globals_, *relatives])
            assert r2.within_limits(result.q)
    assert successes >= 9


def test_r2_argos_allows_torso_yaw(r2: Robot) -> None:
    """The waist may yaw about its own z freely while the ARGOS tilt stays within 5 mrad."""
    rng = np.random.default_rng(2)
    q = r2.configuration(pose="ready")
    kin = Kinematics(r2)
    kin.update(q)
    argos = PoseConstraint(
        "argos",
        FrameRef(WAIST),
        FrameRef(LF),
        kin.pose(WAIST, LF),
        None,
        np.array([0.005, 0.005, INF]),
    )
    yawed = kin.pose(WAIST, LF) @ np.block(
        [[pin.exp3(np.array([0, 0, 1.0])), np.zeros((3, 1))], [np.zeros((1, 3)), np.ones((1, 1))]]
    )
    twisted = PoseConstraint(
        "yawed", FrameRef(WAIST), FrameRef(LF), yawed, None, np.array([0.005, 0.005, INF])
    )
    projector = Projector.for_group(r2, "legs")
    assert projector.satisfies(q, [argos, twisted])
    result = projector.project(_perturbed(r2, q, rng, 0.05), [], [argos], rng)
    assert result.success, result.reason


def test_r2_arm_projection_moves_only_the_arm(r2: Robot) -> None:
    rng = np.random.default_rng(4)
    q = _r2_solution(r2, rng)
    kin = Kinematics(r2)
    kin.update(q)
    palm = kin.pose(RP).copy()
    palm[:3, 3] += [0.05, -0.03, 0.04]
    goal = PoseConstraint(
        "right palm",
        FrameRef(RP),
        FrameRef.world(),
        palm,
        PositionVolume.of_sphere(0.005),
        np.full(3, 0.02),
    )
    projector = Projector.for_group(r2, "right_arm")
    result = projector.project(q, [goal], [], rng)
    assert result.success, result.reason
    _check(projector, result, q, [goal], rng)


def test_r2_single_level_baseline_solves_the_ctb_stack(r2: Robot) -> None:
    projector = Projector.for_group(r2, "whole_body")
    rng = np.random.default_rng(9)
    q_solution = _r2_solution(r2, rng)
    globals_, relatives = ctb_stack(r2, q_solution, rng)
    result = projector.solve(_perturbed(r2, q_solution, rng, 0.2), [[*globals_, *relatives]], rng)
    assert result.success, result.reason
    assert projector.satisfies(result.q, [*globals_, *relatives])


@pytest.mark.parametrize("stack", [argos_stack, ctb_stack])
def test_r2_stack_success_rate(r2: Robot, stack: object) -> None:
    projector = Projector.for_group(r2, "whole_body")
    rng = np.random.default_rng(123)
    successes = 0
    for _ in range(100):
        q_solution = _r2_solution(r2, rng)
        globals_, relatives = stack(r2, q_solution, rng)  # type: ignore[operator]
        successes += projector.project(
            _perturbed(r2, q_solution, rng, 0.3), globals_, relatives, rng
        ).success
    assert successes >= 95


def test_options_are_used(planar3: Robot) -> None:
    options = replace(ProjectionOptions(), max_iterations=1, max_restarts=0, max_kicks=0)
    rng = np.random.default_rng(0)
    stack = [
        _tip_constraint(
            planar3, planar3.configuration(pose="folded"), 0.001, PositionVolume.of_sphere(0.0)
        )
    ]
    result = Projector.for_group(planar3, "arm", options).project(
        planar3.configuration(), stack, [], rng
    )
    assert result.iterations <= 1 and result.restarts == 0
