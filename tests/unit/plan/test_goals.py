"""Goal sampling on planar3: goals on the stack, joint goals, failures as counts."""

from __future__ import annotations

import numpy as np
import pytest

from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume
from r2op.plan.goals import sample_goals
from r2op.plan.projection import Projector
from r2op.plan.space import AmbientSpace
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import BASE_NQ, Robot


@pytest.fixture(scope="module")
def planar3() -> Robot:
    return Robot.load("planar3")


def _tip_goal(robot: Robot, joints: list[float], size: float = 0.02) -> PoseConstraint:
    kin = Kinematics(robot)
    kin.update(robot.configuration(dict(zip(robot.joint_names, joints, strict=True))))
    return PoseConstraint(
        "tip goal",
        FrameRef("tip"),
        FrameRef.world(),
        kin.pose("tip"),
        PositionVolume.of_box((size, size, size)),
    )


def _setup(robot: Robot, joints: tuple[str, ...] = ("joint1", "joint2", "joint3")):  # type: ignore[no-untyped-def]
    start = robot.configuration(pose="home")
    space = AmbientSpace(robot, start, joints, floating_base=False)
    projector = Projector(robot, joints)
    seed_joints = np.array([robot.q_index(n) for n in joints], dtype=np.int64)
    return space, projector, seed_joints


def test_goals_are_distinct_and_on_the_stack(planar3: Robot) -> None:
    space, projector, seed_joints = _setup(planar3)
    goal = _tip_goal(planar3, [1.0, 0.5, 0.3])
    sampling = sample_goals(
        space,
        lambda q, rng: projector.project(q, [goal], [], rng),
        lambda q: None,
        np.random.default_rng(0),
        samples=4,
        attempts=20,
        sigma=0.5,
        seed_joints=seed_joints,
    )
    assert len(sampling.goals) == 4 and sampling.attempts >= 4 and sampling.projections > 0
    for q in sampling.goals:
        assert projector.satisfies(q, [goal]) and planar3.within_limits(q)
    distinct = {tuple(np.round(q[BASE_NQ:], 6)) for q in sampling.goals}
    assert len(distinct) == 4


def test_failures_are_counted_with_reasons(planar3: Robot) -> None:
    space, projector, seed_joints = _setup(planar3)
    target = np.eye(4)
    target[0, 3] = 3.0  # the arm reaches 1.2 m
    far = PoseConstraint(
        "too far", FrameRef("tip"), FrameRef.world(), target, PositionVolume.of_sphere(0.01)
    )
    sampling = sample_goals(
        space,
        lambda q, rng: projector.project(q, [far], [], rng),
        lambda q: None,
        np.random.default_rng(0),
        samples=2,
        attempts=3,
        sigma=0.5,
        seed_joints=seed_joints,
    )
    assert sampling.goals == () and sampling.attempts == 3
    assert sampling.failed_levels == {0: 3}
    assert sampling.last_reason is not None and "too far" in sampling.last_reason
    rejected = sample_goals(
        space,
        lambda q, rng: projector.project(q, [_tip_goal(planar3, [1, 0, 0])], [], rng),
        lambda q: "collision",
        np.random.default_rng(0),
        samples=2,
        attempts=3,
        sigma=0.5,
        seed_joints=seed_joints,
    )
    assert rejected.goals == () and rejected.failures == {"collision": 3}


def test_joint_goal_is_kept(planar3: Robot) -> None:
    space, _, _ = _setup(planar3)
    moving = ("joint2", "joint3")  # joint1 is set by the joint goal
    projector = Projector(planar3, moving)
    goal = _tip_goal(planar3, [0.7, 0.4, -0.2], size=0.01)
    seed_joints = np.array([planar3.q_index(n) for n in moving], dtype=np.int64)
    sampling = sample_goals(
        space,
        lambda q, rng: projector.project(q, [goal], [], rng),
        lambda q: None,
        np.random.default_rng(1),
        samples=2,
        attempts=30,
        sigma=0.5,
        seed_joints=seed_joints,
        joint_goal={planar3.q_index("joint1"): 0.7},
    )
    assert sampling.goals
    for q in sampling.goals:
        assert q[planar3.q_index("joint1")] == 0.7
        assert projector.satisfies(q, [goal])


def test_every_other_seed_is_drawn_near_the_start(planar3: Robot) -> None:
    """Seeds alternate between σ and ``near`` × σ about the start (the first is the start)."""
    from r2op.plan.projection import ProjectionResult

    space, _, seed_joints = _setup(planar3)
    seeds: list[np.ndarray] = []

    def record(q: np.ndarray, rng: np.random.Generator) -> ProjectionResult:
        seeds.append(q.copy())
        return ProjectionResult(q, False, 1, 0, 0, 1.0, "no")

    sampling = sample_goals(
        space,
        record,
        lambda q: None,
        np.random.default_rng(1),
        samples=1,
        attempts=400,
        sigma=0.2,
        seed_joints=seed_joints,
        near=0.25,
    )
    assert sampling.attempts == 400 and not sampling.goals
    offsets = np.array(seeds)[:, seed_joints] - space.start[seed_joints]
    assert np.all(offsets[0] == 0)
    wide, near = offsets[1:200:2], offsets[2:200:2]  # the first half: Gaussian seeds
    assert np.std(wide) == pytest.approx(0.2, rel=0.15)
    assert np.std(near) == pytest.approx(0.05, rel=0.15)
