"""The planner's one collision world, brought to each subtask's state, equals a fresh one."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from r2op.compile.compiler import compile_file
from r2op.plan.operation import SubtaskPlanner, acm_of
from r2op.robot.collision import CollisionWorld
from r2op.robot.model import Robot
from r2op.scene.world import WorldState

CTB = Path(__file__).resolve().parents[3] / "operations" / "ctb_retrieval.yaml"


def _fresh(planner: SubtaskPlanner, state: WorldState, acm_subtask: int) -> CollisionWorld:
    subtask = planner.compiled.subtasks[acm_subtask]
    planner.kin.update(state.q)
    world = CollisionWorld(
        planner.robot,
        state.collision_objects(planner.folder, planner.kin),
        acm_of(planner.robot, subtask),
    )
    for name, held in state.held.items():
        world.attach(name, held.link, state.q)
    return world


def test_the_reused_world_agrees_with_a_fresh_one_as_objects_are_held_and_moved() -> None:
    result = compile_file(CTB)
    assert result.compiled is not None
    robot = Robot.load(result.compiled.robot.name)
    planner = SubtaskPlanner(result.compiled, robot)
    state = planner.initial_state(result.report.load)
    rng = np.random.default_rng(11)

    def moved(q: np.ndarray, sigma: float) -> np.ndarray:
        out = q.copy()
        out[7:] = np.clip(out[7:] + rng.normal(0.0, sigma, robot.nq - 7), robot.lower, robot.upper)
        return out

    # Free, then the bag held by the right palm, then the bag let go somewhere else.
    planner.kin.update(state.q)
    held = state.grasp("ctb", "r2/right_palm", planner.kin)
    elsewhere = held.with_q(moved(held.q, 0.3))
    planner.kin.update(elsewhere.q)
    released = elsewhere.release("ctb", planner.kin)
    first = None
    verdicts = []
    for index, current in [(0, state), (5, held), (7, elsewhere), (2, released)]:
        subtask = planner.compiled.subtasks[index]
        world = planner.collision_world(subtask, current)
        first = first or world
        assert world is first  # one world serves them all
        fresh = _fresh(planner, current, index)
        assert world.attached == fresh.attached
        assert world.enabled_pairs() == fresh.enabled_pairs()
        for name in fresh.objects:
            pose = world.object_pose(name, current.q)
            assert np.allclose(pose, fresh.object_pose(name, current.q))
        for _ in range(40):
            q = moved(current.q, 0.3)
            verdicts.append(fresh.in_collision(q))
            assert world.in_collision(q) == verdicts[-1]
    assert any(verdicts) and not all(verdicts)
