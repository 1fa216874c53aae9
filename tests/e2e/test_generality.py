"""Problems nobody here wrote or tuned for, through the real pipeline: random reachable
whole-body reaches (generated in our model, with a seed the benchmark does not use) and the
six public robowflex R2 walking steps (restated from their own figures)."""

from __future__ import annotations

from pathlib import Path

import pytest

from benchmarks.reach_suite import operation_text
from benchmarks.robowflex_r2 import STEPS, write_operations
from r2op.compile.compiler import compile_file
from r2op.plan.operation import plan_operation
from r2op.robot.model import Robot

SEED = 2026  # the benchmark's problems use seed 0


@pytest.fixture(scope="module")
def r2() -> Robot:
    return Robot.load("r2c6")


def _plan(path: Path, robot: Robot, seed: int | None = None) -> tuple[str, str | None]:
    result = compile_file(path)
    assert result.compiled is not None, result.report.diagnostics
    planned = plan_operation(result.compiled, result.report.load, robot, seed=seed)
    (subtask,) = planned.subtasks
    return subtask.outcome, subtask.message


@pytest.mark.parametrize("index", range(8))
def test_random_reachable_reaches_plan(tmp_path: Path, r2: Robot, index: int) -> None:
    path = tmp_path / f"reach_{index}.yaml"
    path.write_text(operation_text(index, SEED))
    outcome, message = _plan(path, r2)
    assert outcome == "ok", message


@pytest.mark.parametrize("number", range(1, len(STEPS) + 1))
def test_robowflex_walking_steps_plan(tmp_path: Path, r2: Robot, number: int) -> None:
    path = write_operations(r2, tmp_path)[number - 1]
    outcome, message = _plan(path, r2, seed=SEED)
    assert outcome == "ok", message


@pytest.mark.parametrize("number", range(1, len(STEPS) + 1))
def test_the_restated_start_meets_the_request_s_stance_target(
    tmp_path: Path, r2: Robot, number: int
) -> None:
    """The operation holds the stance foot about its start (`fixed`); the request holds it
    about its own target: the start sits inside that target's volume (1 cm, 0.01 rad), so
    the restatement plans the request's problem (our model's FK, the request's figures)."""
    import numpy as np
    import pinocchio as pin

    from r2op.plan.operation import SubtaskPlanner
    from r2op.robot.kinematics import Kinematics

    step = STEPS[number - 1]
    result = compile_file(write_operations(r2, tmp_path)[number - 1])
    assert result.compiled is not None
    state = SubtaskPlanner(result.compiled, r2).initial_state(result.report.load)
    kin = Kinematics(r2)
    kin.update(state.q)
    foot = kin.pose(step.stance)
    assert np.linalg.norm(foot[:3, 3] - np.array(step.stance_xyz)) < 0.01
    x, y, z, w = step.stance_quat
    target = pin.Quaternion(w, x, y, z).normalized().matrix()
    assert np.max(np.abs(pin.log3(target.T @ foot[:3, :3]))) < 0.01
