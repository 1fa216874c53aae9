"""Goal sampling on planar3 and R2: goals on the stack, seed kinds, failures that explain."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume
from r2op.plan.goals import GoalSampling, sample_goals
from r2op.plan.projection import ProjectionOptions
from r2op.plan.space import AmbientSpace
from r2op.plan.stack import BoundStack, StackProjection
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot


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


def _space(robot: Robot, joints: tuple[str, ...] = ("joint1", "joint2", "joint3")) -> AmbientSpace:
    return AmbientSpace(robot, robot.configuration(pose="home"), joints, floating_base=False)


def _stack(space: AmbientSpace, goal: PoseConstraint) -> BoundStack:
    return BoundStack(space, [goal], [], ProjectionOptions())


def _columns(space: AmbientSpace) -> np.ndarray:
    return np.arange(space.offset, space.dimension, dtype=np.int64)


def test_goals_are_distinct_on_the_stack_and_nearest_first(planar3: Robot) -> None:
    space = _space(planar3)
    stack = _stack(space, _tip_goal(planar3, [1.0, 0.5, 0.3]))
    sampling = sample_goals(
        space,
        stack.project,
        lambda x: None,
        np.random.default_rng(0),
        samples=4,
        attempts=40,
        sigma=0.5,
        seed_columns=_columns(space),
    )
    assert len(sampling.goals) == 4 and sampling.attempts >= 4 and sampling.projections > 0
    start = space.to_x(space.start)
    distances = [float(np.max(np.abs(g - start))) for g in sampling.goals]
    assert distances == sorted(distances)
    for x in sampling.goals:
        assert stack.satisfied(x, (1e-5, 1e-5)) and space.contains(x)
    assert len({tuple(np.round(x, 6)) for x in sampling.goals}) == 4


def test_failures_say_how_close_each_level_came(planar3: Robot) -> None:
    space = _space(planar3)
    target = np.eye(4)
    target[0, 3] = 3.0  # the arm reaches 1.2 m
    far = PoseConstraint(
        "too far", FrameRef("tip"), FrameRef.world(), target, PositionVolume.of_sphere(0.01)
    )
    stack = _stack(space, far)
    sampling = sample_goals(
        space,
        stack.project,
        lambda x: None,
        np.random.default_rng(0),
        samples=2,
        attempts=3,
        sigma=0.5,
        seed_columns=_columns(space),
        level_violations=stack.level_violations,
    )
    assert sampling.goals == () and sampling.attempts == 3
    assert sampling.failed_levels == {0: 3}
    assert sampling.last_reason is not None and "too far" in sampling.last_reason
    ((position, orientation),) = sampling.closest
    assert position == pytest.approx(3.0 - 1.2 - 0.01, abs=1e-3) and orientation == 0.0


def test_collisions_are_counted_with_their_pairs_and_reseeded_nearby(planar3: Robot) -> None:
    space = _space(planar3)
    stack = _stack(space, _tip_goal(planar3, [1, 0, 0]))
    seeds: list[np.ndarray] = []

    def project(x: np.ndarray, rng: np.random.Generator) -> StackProjection:
        seeds.append(x.copy())
        return stack.project(x, rng)

    rejected = sample_goals(
        space,
        project,
        lambda x: "collision",
        np.random.default_rng(0),
        samples=2,
        attempts=3,
        sigma=0.5,
        seed_columns=_columns(space),
        colliding_pairs=lambda x: [("link1", "link3")],
    )
    assert rejected.goals == () and rejected.failures == {"collision": 3}
    assert rejected.pairs == {("link1", "link3"): 3}
    # after a colliding solution, the next seed is drawn near that solution, not the start
    assert np.max(np.abs(seeds[1] - space.to_x(space.start))) > 0.3


def test_joint_goal_is_kept(planar3: Robot) -> None:
    space = _space(planar3)
    goal = _tip_goal(planar3, [0.7, 0.4, -0.2], size=0.01)
    lower, upper = space.lower.copy(), space.upper.copy()
    lower[0] = upper[0] = 0.7  # joint1 is held by the bounds: a joint goal
    stack = BoundStack(space, [goal], [], ProjectionOptions(), bounds=(lower, upper))
    sampling = sample_goals(
        space,
        stack.project,
        lambda x: None,
        np.random.default_rng(1),
        samples=2,
        attempts=30,
        sigma=0.5,
        seed_columns=np.array([1, 2], dtype=np.int64),
        joint_goal={0: 0.7},
    )
    assert sampling.goals
    for x in sampling.goals:
        assert x[0] == 0.7 and stack.satisfied(x, (1e-5, 1e-5))


def test_seed_kinds_take_turns_near_wide_and_uniform(planar3: Robot) -> None:
    """After the start: near (``near`` × σ), wide (σ), uniform within the limits, in turn."""
    space = _space(planar3)
    seeds: list[np.ndarray] = []

    def record(x: np.ndarray, rng: np.random.Generator) -> StackProjection:
        seeds.append(x.copy())
        return StackProjection(x, False, 1, 0, "no")

    sampling = sample_goals(
        space,
        record,
        lambda x: None,
        np.random.default_rng(1),
        samples=1,
        attempts=601,
        sigma=0.2,
        seed_columns=_columns(space),
        near=0.25,
    )
    assert sampling.attempts == 601 and not sampling.goals
    offsets = np.array(seeds) - space.to_x(space.start)
    assert np.all(offsets[0] == 0)
    near, wide, uniform = offsets[1::3], offsets[2::3], np.array(seeds)[3::3]
    assert np.std(near) == pytest.approx(0.05, rel=0.15)
    assert np.std(wide) == pytest.approx(0.2, rel=0.15)
    span = space.upper - space.lower
    spread = (uniform - space.lower) / span
    assert np.all((spread >= 0) & (spread <= 1))
    assert np.std(spread) == pytest.approx(np.sqrt(1 / 12), rel=0.15)  # uniform on [0, 1]


def test_goals_are_centred_into_the_inset_volumes_where_they_stay_valid(planar3: Robot) -> None:
    """Left alone, a projection stops on the edge of the goal box; with ``centre`` each goal
    is moved inside the box inset to half its size, unless the moved point is not valid,
    when the goal stays where the projection left it."""
    space = _space(planar3)
    goal = _tip_goal(planar3, [1.0, 0.5, 0.3], size=0.04)
    stack, inner = _stack(space, goal), _stack(space, goal.inset(0.5))
    local = BoundStack(space, [goal.inset(0.5)], [], ProjectionOptions(max_restarts=0, max_kicks=0))

    def sample(check: Callable[[np.ndarray], str | None], centre: bool) -> GoalSampling:
        return sample_goals(
            space,
            stack.project,
            check,
            np.random.default_rng(3),
            samples=4,
            attempts=40,
            sigma=0.5,
            seed_columns=_columns(space),
            centre=local.project if centre else None,
        )

    edge = sample(lambda x: None, centre=False)
    assert edge.centred == 0 and len(edge.goals) == 4
    assert not all(inner.satisfied(x, (1e-5, 1e-5)) for x in edge.goals)
    centred = sample(lambda x: None, centre=True)
    assert centred.centred >= 1 and len(centred.goals) == 4  # some were inside already
    for x in centred.goals:
        assert inner.satisfied(x, (1e-5, 1e-5)) and space.contains(x)

    def not_inside(x: np.ndarray) -> str | None:  # as if the inset box were an obstacle
        return "collision" if inner.satisfied(x, (1e-5, 1e-5)) else None

    kept = sample(not_inside, centre=True)
    assert kept.centred == 0 and kept.goals
    for x in kept.goals:
        assert stack.satisfied(x, (1e-5, 1e-5)) and not inner.satisfied(x, (1e-5, 1e-5))
