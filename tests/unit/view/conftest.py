"""Fixtures of the view tests: the tutorial's operation compiled, planned and run."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest

from r2op.compile.compiler import CompiledOperation, compile_file
from r2op.language.load import LoadResult
from r2op.plan.operation import OperationPlan, plan_operation
from r2op.robot.model import Robot

REPO = Path(__file__).resolve().parents[3]
FIRST_REACH = REPO / "operations" / "first_reach.yaml"


@dataclass(frozen=True)
class Planned:
    """An operation compiled and planned."""

    compiled: CompiledOperation
    load: LoadResult
    robot: Robot
    plan: OperationPlan


@pytest.fixture(scope="session")
def first_reach() -> Planned:
    result = compile_file(FIRST_REACH)
    assert result.compiled is not None and result.report is not None
    robot = Robot(result.compiled.robot)
    plan = plan_operation(result.compiled, result.report.load, robot)
    assert plan.ok
    return Planned(result.compiled, result.report.load, robot, plan)


@pytest.fixture(scope="session")
def first_reach_log(first_reach: Planned, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A run log of the tutorial's operation (run in this process)."""
    from r2op.run.runner import Runner, RunOptions

    log = tmp_path_factory.mktemp("view-log") / "first.mcap"
    runner = Runner(
        first_reach.compiled, first_reach.load, first_reach.robot, RunOptions(), log=log
    )
    assert runner.run().status == "ok"
    return log
