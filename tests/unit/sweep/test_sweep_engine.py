"""The local engine: a child forked per run gives the same rows on 1 or 2 jobs; runs
report their faults; a crash or a bug in one run is a row, not the end of the sweep."""

from __future__ import annotations

import hashlib
import os
import shutil
import signal
from pathlib import Path

import numpy as np
import pytest

from r2op.compile.compiler import compile_file
from r2op.plan.operation import plan_json, plan_operation
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot
from r2op.scene.world import initial_state
from r2op.sweep.engine import Collected, run_local
from r2op.sweep.perturb import START_OFFSET, sample
from r2op.sweep.rows import Row
from r2op.sweep.summary import summarise
from r2op.sweep.task import SweepSpec, SweepTask

REPO = Path(__file__).resolve().parents[3]
FIRST_REACH = REPO / "operations" / "first_reach.yaml"


def _task(path: Path, *, run: bool = False, perturb: tuple[str, ...] = ()) -> SweepTask:
    result = compile_file(path)
    assert result.compiled is not None and result.report is not None
    spec = SweepSpec(str(path), run=run, perturb=perturb)
    task = SweepTask(spec, result.compiled, result.report.load, Robot(result.compiled.robot))
    task.warm_up()
    return task


@pytest.fixture(scope="module")
def planning() -> SweepTask:
    return _task(FIRST_REACH)


def _same(rows: list[Row]) -> list[dict[str, object]]:
    return [row.data(wall=False) for row in rows]


def test_one_or_two_jobs_give_the_same_rows_in_seed_order(planning: SweepTask) -> None:
    seeds = [3, 1, 2]
    arrived: list[int] = []
    one = run_local(planning, seeds, 1, on_row=lambda r: arrived.append(r.seed))
    two = run_local(planning, seeds, 2)
    assert [r.seed for r in one] == [r.seed for r in two] == seeds
    assert sorted(arrived) == sorted(seeds)
    assert _same(one) == _same(two)
    assert all(r.status == "ok" and r.plan_sha256 for r in one)
    assert len({r.plan_sha256 for r in one}) == 3  # each seed its own plan
    for row in one + two:
        assert row.wall.startup > 0 and row.wall.task > 0
        assert len(row.wall.planning) == len(row.subtasks) == 2


def test_an_interrupted_sweep_keeps_the_rows_so_far_in_seed_order(planning: SweepTask) -> None:
    collected = Collected(3)

    def interrupt(row: Row) -> None:
        if len(collected.rows()) == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_local(planning, [3, 1, 2], 1, on_row=interrupt, into=collected)
    assert [r.seed for r in collected.rows()] == [3, 1]


def test_rows_are_kept_in_the_order_of_the_seeds_not_of_their_arrival(
    planning: SweepTask,
) -> None:
    rows = {seed: planning.row(seed) for seed in (3, 1, 2)}
    collected = Collected(3)
    collected.add(2, rows[2])  # the third seed's row arrives first
    collected.add(0, rows[3])
    assert [r.seed for r in collected.rows()] == [3, 2]
    collected.add(1, rows[1])
    assert [r.seed for r in collected.rows()] == [3, 1, 2]


class _Crashing(SweepTask):
    def row(self, seed: int, startup: float = 0.0) -> Row:
        if seed == 2:
            os.kill(os.getpid(), signal.SIGKILL)
        if seed == 3:
            raise RuntimeError("boom")  # escapes row(): the child dies with exit code 1
        return super().row(seed, startup)

    def _row(self, seed: int) -> Row:
        if seed == 4:
            raise ValueError("a bug")
        return super()._row(seed)


def test_a_dead_child_or_a_bug_is_a_row_and_the_sweep_goes_on(planning: SweepTask) -> None:
    task = _Crashing(planning.spec, planning.compiled, planning.load, planning.robot)
    rows = run_local(task, [1, 2, 3, 4], 2)
    assert [r.status for r in rows] == ["ok", "crashed", "crashed", "error"]
    assert rows[1].message == "the worker process died (signal SIGKILL)"
    assert rows[2].message == "the worker process died (exit code 1)"
    assert rows[3].message == "internal error: ValueError: a bug"
    assert [s.outcome for s in rows[1].subtasks] == ["skipped", "skipped"]


def test_run_rows_report_the_fault_that_stopped_the_robot(tmp_path: Path) -> None:
    """Closing the right foot's gripper in the air (442 mm from the nearest handrail) is a
    grasp fault in every run."""
    shutil.copytree(REPO / "operations" / "scenes", tmp_path / "scenes")
    text = FIRST_REACH.read_text().replace(
        "  - name: back-to-stow",
        "  - name: close-right-foot\n    action: {gripper: r2/right_leg/gripper, command: close}"
        "\n\n  - name: back-to-stow",
    )
    (tmp_path / "op.yaml").write_text(text)
    (row,) = run_local(_task(tmp_path / "op.yaml", run=True), [1], 1)
    assert row.status == "fault" and row.plan_sha256
    assert [s.outcome for s in row.subtasks] == ["ok", "fault", "skipped"]
    assert row.subtasks[1].fault == "grasp"
    (fault,) = row.faults
    assert (fault.subtask, fault.kind) == ("close-right-foot", "grasp")
    assert "from the nearest grasp frame" in fault.message
    assert row.subtasks[0].worst_position == 0.0  # measured, executed
    summary = summarise("op", [row], run=True)
    assert summary.subtasks[1].faults["grasp"].count == 1


def test_perturbed_runs_are_reproducible(planning: SweepTask) -> None:
    perturbed = SweepTask(
        SweepSpec(planning.spec.file, run=True, perturb=("drift", "start", "grasp")),
        planning.compiled,
        planning.load,
        planning.robot,
    )
    first, again = run_local(perturbed, [5], 1), run_local(perturbed, [5], 1)
    assert _same(first) == _same(again)
    row = first[0]
    assert set(row.perturbation) == {"drift", "start", "grasp"}
    assert "handrail_3/grasp" in row.perturbation["grasp"]
    (plain,) = run_local(planning, [5], 1)
    assert row.plan_sha256 != plain.plan_sha256  # planned from the offset start


def test_a_start_offset_keeps_the_attached_link_on_its_frame(planning: SweepTask) -> None:
    robot, compiled = planning.robot, planning.compiled
    perturbation = sample(("start",), 11, robot)
    moved = perturbation.operation(compiled, robot)
    before = initial_state(robot, compiled.operation, planning.load.objects())
    after = initial_state(robot, moved.operation, planning.load.objects())
    joints = after.q[7:] - before.q[7:]
    assert 0 < np.abs(joints).max() <= START_OFFSET + 1e-12
    assert np.all(after.q[7:] >= robot.lower) and np.all(after.q[7:] <= robot.upper)
    kin = Kinematics(robot)
    kin.update(before.q)
    foot = kin.pose("r2/left_leg/gripper/tip")
    kin.update(after.q)
    assert np.allclose(kin.pose("r2/left_leg/gripper/tip"), foot, atol=1e-9)


def test_the_plan_hash_is_that_of_the_plan_file_of_this_process(planning: SweepTask) -> None:
    """The bytes ``r2op plan --no-timing -o`` writes, planned here (after the forks above:
    planning in the parent is what the engine avoids). The real command line is compared in
    ``tests/cli/test_sweep_cli.py`` (slow)."""
    (row,) = run_local(planning, [2], 1)
    planned = plan_operation(planning.compiled, planning.load, planning.robot, seed=2)
    text = plan_json(planned, timing=False).encode("utf-8")
    assert row.plan_sha256 == hashlib.sha256(text).hexdigest()
