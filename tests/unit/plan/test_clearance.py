"""Planning with clearance: scene objects grown while a motion is planned, waived when the
motion's start is within the clearance."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from r2op.compile.compiler import compile_file
from r2op.plan.operation import SubtaskPlan, SubtaskPlanner
from r2op.plan.planner import PlanningOptions
from r2op.robot.collision import CollisionWorld
from r2op.robot.model import Robot
from r2op.scene.world import WorldState

CTB = Path(__file__).resolve().parents[3] / "operations" / "ctb_retrieval.yaml"
PRESS = 2  # press-buckle: the left hand reaches in under the rack's upper shelf
SEED = 5  # a seed whose press-buckle, planned without clearance, passes within 2 mm of the scene


@pytest.fixture(scope="module")
def ctb() -> tuple[SubtaskPlanner, object]:
    result = compile_file(CTB)
    assert result.compiled is not None and result.report is not None
    return SubtaskPlanner(result.compiled, Robot.load("r2c6")), result.report.load


def _press(
    ctb: tuple[SubtaskPlanner, object], clearance: float
) -> tuple[SubtaskPlan, SubtaskPlanner, WorldState]:
    """press-buckle planned with ``clearance``, after the subtasks before it."""
    planner, load = ctb
    planner = replace(planner, options=PlanningOptions(clearance=clearance), seed=SEED)
    state = planner.initial_state(load)  # type: ignore[arg-type]
    for subtask in planner.compiled.subtasks[:PRESS]:
        plan = planner.plan_subtask(subtask, state)
        assert plan.outcome == "ok", plan.message
        state = planner.apply(subtask, state, plan.end)
    return planner.plan_subtask(planner.compiled.subtasks[PRESS], state), planner, state


def _world(planner: SubtaskPlanner, state: WorldState, step: int, padding: float) -> CollisionWorld:
    """The world of waypoint segment ``step`` of press-buckle (its ACM), grown by
    ``padding``: one world serves every step, so it is asked for just before it is used."""
    return planner.collision_world(planner.compiled.subtasks[PRESS], state, step, padding=padding)


def test_every_waypoint_keeps_the_clearance_from_the_scene(
    ctb: tuple[SubtaskPlanner, object],
) -> None:
    """With 2 mm of clearance every waypoint is free of the grown scene; without it, some
    waypoint comes closer (the check can fail)."""
    for clearance, clear in ((0.002, True), (0.0, False)):
        plan, planner, state = _press(ctb, clearance)
        assert plan.outcome == "ok", plan.message
        hits = []
        for k, segment in enumerate(plan.segments):
            world = _world(planner, state, k, 0.002)
            hits.append(bool(world.collisions(segment.waypoints).any()))
        assert not any(hits) if clear else any(hits)


def test_a_start_within_the_clearance_plans_without_it(
    ctb: tuple[SubtaskPlanner, object],
) -> None:
    """Grown by 0.3 m the scene touches press-buckle's start (the feet hold handrails, the
    bag is at hand), so the motion is planned as without clearance: the same plan."""
    plan, planner, state = _press(ctb, 0.3)
    assert _world(planner, state, 0, 0.3).in_collision(state.q)
    without, _, _ = _press(ctb, 0.0)
    assert plan.outcome == without.outcome == "ok"
    for a, b in zip(plan.segments, without.segments, strict=True):
        np.testing.assert_array_equal(a.waypoints, b.waypoints)
