"""The subtask planner: planar3 mechanics (obstacle, limits, determinism) and R2 subtasks."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from benchmarks.planning import WAIST, argos_step, carry, right_palm, tilted
from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume
from r2op.plan.planner import PlanningOptions, PlanningProblem, PlanResult, plan
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import BASE_NQ, Robot

INF = np.inf
LINKS = (0.5, 0.4, 0.3)
BOX = (np.array([0.55, -0.15]), np.array([0.95, 0.35]))  # an obstacle in the arm's plane


@pytest.fixture(scope="module")
def planar3() -> Robot:
    return Robot.load("planar3")


@pytest.fixture(scope="module")
def r2() -> Robot:
    return Robot.load("r2c6")


def _points(q: np.ndarray) -> np.ndarray:
    """Points every 2.5 cm along planar3's links (world xy)."""
    angle, origin, out = 0.0, np.zeros(2), []
    for length, joint in zip(LINKS, q[BASE_NQ:], strict=True):
        angle += joint
        direction = np.array([np.cos(angle), np.sin(angle)])
        out.append(origin + np.linspace(0, length, 13)[:, None] * direction)
        origin = origin + length * direction
    return np.vstack(out)


def _free(q: np.ndarray) -> bool:
    points = _points(q)
    inside = np.all((points >= BOX[0]) & (points <= BOX[1]), axis=1)
    return not bool(inside.any())


def _planar_problem(robot: Robot, heading: bool = True) -> PlanningProblem:
    """From below the box to above it, the tip heading held within 0.05 rad."""
    start = robot.configuration({"joint1": -0.9, "joint2": 0.3, "joint3": 1.7})
    goal_q = robot.configuration({"joint1": 1.2, "joint2": -1.0, "joint3": 0.9})
    kin = Kinematics(robot)
    kin.update(start)
    hold = PoseConstraint(
        "heading",
        FrameRef("tip"),
        FrameRef.world(),
        kin.pose("tip"),
        None,
        np.array([INF, INF, 0.05]),
    )
    kin.update(goal_q)
    goal = PoseConstraint(
        "tip goal",
        FrameRef("tip"),
        FrameRef.world(),
        kin.pose("tip"),
        PositionVolume.of_box((0.02, 0.02, 0.02)),
    )
    path = (hold,) if heading else ()
    return PlanningProblem(
        robot=robot,
        start=start,
        joints=("joint1", "joint2", "joint3"),
        floating_base=False,
        path_globals=path,
        goal_globals=(*path, goal),
        is_valid=_free,
        name="around the box",
    )


def _check_trajectory(
    problem: PlanningProblem, result: PlanResult, rate: float = 500.0, *, every: bool = True
) -> None:
    """Every sample on the path stack (within the check tolerance), within limits, and (with
    ``every``: when the plan checked every sample) valid.

    A plan that checks samples ``sample_spacing`` apart promises no more than that: against
    planar3's box, tested by points 2.5 cm apart along the links (a verdict a 0.005 rad move
    can flip), 4 of 40 seeds of the heading problem left a colliding sample at 0.01 rad.
    """
    assert result.status == "ok", result.message
    trajectory = result.trajectory
    assert trajectory is not None
    robot = problem.robot
    np.testing.assert_allclose(trajectory.q[0], problem.start, atol=1e-9)
    np.testing.assert_allclose(np.diff(trajectory.times).max(), 1 / rate)
    kin = Kinematics(robot)
    stack = [*problem.path_globals, *problem.path_relatives]
    from r2op.plan.constraints import violations

    for q in trajectory.q:
        assert robot.within_limits(q, 1e-9)
        assert not every or problem.is_valid is None or problem.is_valid(q)
        kin.update(q)
        for constraint in stack:
            position, orientation = violations(kin, constraint)
            assert position <= 1e-4 and orientation <= 1e-4, constraint.name
    moving = [robot.joint_index(n) for n in problem.joints]
    rates = np.abs(trajectory.joint_rates())
    assert np.all(rates <= robot.velocity_limit * 1.001)
    fixed = np.setdiff1d(np.arange(robot.nq - BASE_NQ), moving)
    assert np.all(trajectory.q[:, BASE_NQ + fixed] == problem.start[BASE_NQ + fixed])
    if not problem.floating_base:
        assert np.all(trajectory.q[:, :BASE_NQ] == problem.start[:BASE_NQ])
    assert result.stats.worst_position_violation <= 1e-4
    assert result.stats.samples_checked >= len(trajectory)


# ---------------------------------------------------------------------- planar3


def test_plans_with_a_path_constraint(planar3: Robot) -> None:
    problem = replace(_planar_problem(planar3), is_valid=None)
    result = plan(problem, PlanningOptions(seed=1))
    _check_trajectory(problem, result)  # the heading holds on every sample
    headings = result.trajectory.q[:, BASE_NQ:].sum(axis=1)  # type: ignore[union-attr]
    assert np.all(np.abs(headings - problem.start[BASE_NQ:].sum()) <= 0.05 + 1e-4)


def test_plans_around_a_box(planar3: Robot) -> None:
    problem = _planar_problem(planar3, heading=False)
    assert _free(problem.start)
    result = plan(problem, PlanningOptions(seed=1, sample_spacing=0.0))
    _check_trajectory(problem, result)
    # the straight joint-space line hits the box: the path had to go around it
    straight = np.linspace(problem.start, result.waypoints[-1], 50)
    assert not all(_free(q) for q in straight)
    gaps = np.max(np.abs(np.diff(result.waypoints[:, BASE_NQ:], axis=0)), axis=1)
    assert gaps.max() <= 0.02 + 1e-12
    acceleration = np.diff(result.trajectory.q[:, BASE_NQ:], 2, axis=0) * 500.0**2  # type: ignore[union-attr]
    assert np.all(np.abs(acceleration) <= planar3.acceleration_limit * 1.05)
    stats = result.stats
    assert stats.goals >= 1 and stats.tree_states >= 2 and stats.projections > 0
    assert stats.seconds_total >= stats.seconds_search > 0
    assert stats.duration == pytest.approx(result.trajectory.duration)  # type: ignore[union-attr]


def test_samples_are_checked_for_collisions_at_the_spacing(planar3: Robot) -> None:
    """Every sample is checked against the path stack; for collisions, those farther than
    ``sample_spacing`` from a checked configuration (0 = every one, and then every sample is
    collision-free)."""
    problem = _planar_problem(planar3, heading=False)
    spaced = plan(problem, PlanningOptions(seed=1))
    every = plan(problem, PlanningOptions(seed=1, sample_spacing=0.0))
    _check_trajectory(problem, spaced, every=False)
    _check_trajectory(problem, every)
    assert every.stats.collision_checks == every.stats.samples_checked
    assert spaced.stats.collision_checks < spaced.stats.samples_checked / 3


def test_a_shortcut_through_the_box_is_made_again_at_the_fine_step(
    planar3: Robot, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Shortcuts are checked at the search's coarse step: when the fine densification finds
    one in collision, shortcutting is done again at the fine step and the plan succeeds."""
    import r2op.plan.finish as finish_module

    real = finish_module.shortcut
    steps: list[float] = []

    def coarse_misses_the_box(path, project, valid, scales, *, step, max_attempts):  # type: ignore[no-untyped-def]
        steps.append(step)
        if step > 1.0:  # a coarse check that misses the box: start to goal in one segment
            return [path[0], path[-1]], 1
        return real(path, project, valid, scales, step=step, max_attempts=max_attempts)

    monkeypatch.setattr(finish_module, "shortcut", coarse_misses_the_box)
    problem = _planar_problem(planar3, heading=False)
    result = plan(problem, PlanningOptions(seed=1))
    _check_trajectory(problem, result)
    assert steps == [2.5, 1.0]
    straight = np.linspace(problem.start, result.waypoints[-1], 50)
    assert not all(_free(q) for q in straight)


def test_a_path_that_cannot_be_densified_is_searched_again(
    planar3: Robot, monkeypatch: pytest.MonkeyPatch
) -> None:
    """When every densification of the first search's path fails (a collision inside an
    edge), the planner searches again instead of failing; with no search left, it fails."""
    import r2op.plan.finish as finish_module
    import r2op.plan.planner as planner_module
    from r2op.plan.interpolate import Densified

    real_densify, real_search = finish_module.densify, planner_module.ompl_bridge.search
    searches: list[int] = []

    def counted_search(*args, **kwargs):  # type: ignore[no-untyped-def]
        searches.append(1)
        return real_search(*args, **kwargs)

    def first_path_fails(path, *args, **kwargs):  # type: ignore[no-untyped-def]
        if len(searches) == 1:  # every densification of the first search's path
            return Densified(tuple(path[:1]), False, 0, 0)
        return real_densify(path, *args, **kwargs)

    monkeypatch.setattr(planner_module.ompl_bridge, "search", counted_search)
    monkeypatch.setattr(finish_module, "densify", first_path_fails)
    problem = _planar_problem(planar3, heading=False)
    result = plan(problem, PlanningOptions(seed=1))
    _check_trajectory(problem, result)
    assert len(searches) == 2
    searches.clear()
    failed = plan(problem, PlanningOptions(seed=1, searches_after_gaps=0))
    assert failed.status == "failed" and "interpolation" in (failed.message or "")
    assert len(searches) == 1


def test_start_in_collision_and_unreachable_goals_are_data(planar3: Robot) -> None:
    problem = _planar_problem(planar3, heading=False)
    blocked = replace(problem, start=planar3.configuration({"joint1": 0.1}))
    result = plan(blocked, PlanningOptions())
    assert result.status == "start_invalid" and "collision" in (result.message or "")
    assert result.trajectory is None and result.waypoints.shape == (0, planar3.nq)
    target = np.eye(4)
    target[0, 3] = 3.0  # the arm reaches 1.2 m
    far = PoseConstraint(
        "far away", FrameRef("tip"), FrameRef.world(), target, PositionVolume.of_sphere(0.01)
    )
    unreachable = replace(problem, goal_globals=(*problem.path_globals, far))
    result = plan(unreachable, PlanningOptions(goal_attempts=4))
    assert result.status == "no_goal"
    assert result.detail["failed_levels"] == {"far away": 4}
    assert "far away" in (result.message or "")


def _walled(problem: PlanningProblem) -> PlanningProblem:
    def walled(q: np.ndarray) -> bool:  # joint1 may not cross 0.3 rad
        return _free(q) and not (0.25 < q[BASE_NQ] < 0.35)

    return replace(problem, is_valid=walled)


def test_a_walled_goal_stops_at_the_iteration_budget(planar3: Robot) -> None:
    problem = _walled(_planar_problem(planar3, heading=False))
    options = PlanningOptions(search_iterations=400, searches_after_gaps=0, time_limit=1e6)
    result = plan(problem, options)
    assert result.status == "timeout" and result.detail["tree_states"] > 2
    assert "budget of 400 iterations" in (result.message or "")
    assert result.stats.search_iterations == 400 and not result.detail["time_limit_fired"]
    again = plan(problem, options)  # the budget, not the clock, decided where it stopped
    assert again.detail["tree_states"] == result.detail["tree_states"]


def test_the_time_limit_is_a_safety_net_that_says_it_fired(planar3: Robot) -> None:
    problem = _walled(_planar_problem(planar3, heading=False))
    result = plan(problem, PlanningOptions(search_iterations=10**9, time_limit=0.0))
    assert result.status == "timeout" and result.detail["time_limit_fired"]
    assert "time limit" in (result.message or "") and "safety net" in (result.message or "")


def test_joint_goal_and_a_satisfied_goal(planar3: Robot) -> None:
    problem = _planar_problem(planar3, heading=False)
    joint_goal = replace(problem, goal_globals=(), joint_goal={"joint1": 1.2, "joint2": -1.0})
    result = plan(joint_goal, PlanningOptions(seed=2))
    _check_trajectory(joint_goal, result)
    end = result.trajectory.q[-1]  # type: ignore[union-attr]
    assert end[planar3.q_index("joint1")] == pytest.approx(1.2)
    assert end[planar3.q_index("joint2")] == pytest.approx(-1.0)
    here = replace(problem, goal_globals=problem.path_globals)
    result = plan(here, PlanningOptions())
    assert result.status == "ok" and len(result.waypoints) == 1
    assert result.trajectory is not None and result.trajectory.duration == 0.0


def _digest(result: PlanResult) -> str:
    assert result.status == "ok" and result.trajectory is not None, result.message
    data = result.waypoints.tobytes() + result.trajectory.q.tobytes()
    return hashlib.sha256(data).hexdigest()


def test_a_plan_does_not_depend_on_what_ran_before(planar3: Robot, r2: Robot) -> None:
    """Plan A, then B, then A again in one process: A's plans are byte-identical."""
    a = _planar_problem(planar3, heading=False)
    b = argos_step(r2)
    first = _digest(plan(a, PlanningOptions(seed=4)))
    _digest(plan(b, PlanningOptions(seed=9)))
    _digest(plan(a, PlanningOptions(seed=5)))
    assert _digest(plan(a, PlanningOptions(seed=4))) == first


def test_a_start_in_collision_names_its_pairs_and_the_acm_line(r2: Robot) -> None:
    from r2op.robot.collision import Box, CollisionObject, CollisionWorld

    problem = right_palm(r2)
    kin = Kinematics(r2)
    kin.update(problem.start)
    crate = CollisionObject("crate", kin.pose(WAIST), (Box((0.2, 0.2, 0.2)),))
    world = CollisionWorld(r2, [crate])
    blocked = replace(
        problem, is_valid=lambda q: not world.in_collision(q), contacts=world.contacts
    )
    result = plan(blocked, PlanningOptions())
    assert result.status == "start_invalid"
    assert result.message is not None and result.message.startswith("start is in collision: ")
    assert "crate" in result.message and " cm" in result.message
    assert result.hint is not None and "acm: {allow: [[" in result.hint
    assert "[crate, r2/waist_center]" in result.hint
    pairs = result.detail["collisions"]
    assert pairs and all(depth > 0 for _, _, depth in pairs)


def test_goals_that_collide_name_the_pairs_hit_most(planar3: Robot) -> None:
    """Every goal posture collides (something sits on the goal): the failure counts the
    colliding solutions, names the pairs they hit and hints at the ACM line."""
    from r2op.robot.collision import Contact

    problem = _planar_problem(planar3, heading=False)
    goal = problem.goal_globals[-1].target[:3, 3]
    kin = Kinematics(planar3)

    def tip_clear(q: np.ndarray) -> bool:
        kin.update(q)
        return bool(np.linalg.norm(kin.pose("tip")[:3, 3] - goal) > 0.05)

    blocked = replace(
        problem,
        is_valid=lambda q: _free(q) and tip_clear(q),
        contacts=lambda q: [Contact("link3", "box", 0.01)],
    )
    result = plan(blocked, PlanningOptions(goal_attempts=6))
    assert result.status == "no_goal", result.message
    assert "6 solutions collided (most often link3–box ×6)" in (result.message or "")
    assert result.detail["collisions"] == {"link3–box": 6}
    assert result.hint is not None and "[link3, box]" in result.hint


def digest(seed: int) -> str:
    """Hash of the waypoints of the planar3 problem (for the determinism test)."""
    problem = _planar_problem(Robot.load("planar3"), heading=False)
    result = plan(problem, PlanningOptions(seed=seed))
    assert result.status == "ok"
    return hashlib.sha256(result.waypoints.tobytes()).hexdigest()


@pytest.mark.slow
def test_same_seed_same_plan_in_fresh_processes() -> None:
    root = Path(__file__).resolve().parents[3]
    code = (
        "import runpy; m = runpy.run_path('tests/unit/plan/test_planner.py'); print(m['digest'](7))"
    )
    outputs = [
        subprocess.run(
            [sys.executable, "-c", code],
            cwd=root,
            capture_output=True,
            text=True,
            env={**os.environ, "PYTHONPATH": str(root)},
        ).stdout.strip()
        for _ in range(2)
    ]
    assert outputs[0] == outputs[1] and len(outputs[0]) == 64


# ---------------------------------------------------------------------- R2 subtasks


@pytest.mark.parametrize("builder", [argos_step, right_palm, carry])
def test_r2_subtasks(r2: Robot, builder: object) -> None:
    problem = builder(r2)  # type: ignore[operator]
    result = plan(problem, PlanningOptions(seed=3))
    _check_trajectory(problem, result)
    kin = Kinematics(r2)
    kin.update(result.trajectory.q[-1])  # type: ignore[union-attr]
    from r2op.plan.constraints import is_satisfied

    for constraint in (*problem.goal_globals, *problem.goal_relatives):
        assert is_satisfied(kin, constraint, 1e-4), constraint.name


def test_r2_tilted_argos_start_is_invalid(r2: Robot) -> None:
    problem = tilted(argos_step(r2), 0.02)
    result = plan(problem, PlanningOptions())
    assert result.status == "start_invalid"
    assert result.message is not None and "'argos'" in result.message
    assert result.detail["constraint"] == "argos"
    assert result.detail["orientation"] == pytest.approx(0.02 - 0.005, abs=2e-3)


def test_r2_tiny_start_violation_is_projected(r2: Robot) -> None:
    problem = tilted(argos_step(r2), 0.0055)  # 0.5 mrad beyond the ARGOS tolerance
    result = plan(problem, PlanningOptions(seed=1))
    assert result.status == "ok", result.message
    assert 0 < result.detail["start_projected"] < 0.01
    assert result.trajectory is not None
    np.testing.assert_allclose(result.trajectory.q[0], problem.start, atol=1e-12)
