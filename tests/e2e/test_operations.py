"""The example operations, end to end on the simulated R2 (drift on), checked on what the
robot measured, not on what was planned."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import pytest

from r2op.compile.compiler import compile_file
from r2op.robot.model import Robot
from r2op.run.log_reader import iter_messages, read_log
from r2op.run.runner import Runner, RunOptions, RunResult

pytestmark = pytest.mark.slow

REPO = Path(__file__).resolve().parents[2]
OPERATIONS = REPO / "operations"
SAFETY_BAND = math.radians(3.0)


def _run(path: Path, log: Path, options: RunOptions | None = None) -> RunResult:
    result = compile_file(path)
    assert result.compiled is not None and result.report is not None, [
        str(d) for d in result.diagnostics
    ]
    robot = Robot.load(result.compiled.robot.name)
    return Runner(result.compiled, result.report.load, robot, options, log=log).run()


def _worst_errors(log: Path) -> dict[tuple[str, str], float]:
    """(subtask, constraint) → the worst measured error in the log."""
    worst: dict[tuple[str, str], float] = defaultdict(float)
    for message in iter_messages(log, ["/r2op/constraints"]):
        for error in message.data["errors"]:
            key = (message.data["subtask"], error["name"])
            worst[key] = max(worst[key], error["value"])
    return worst


@pytest.fixture(scope="module")
def ctb_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[RunResult, Path]:
    log = tmp_path_factory.mktemp("ctb") / "run.mcap"
    return _run(OPERATIONS / "ctb_retrieval.yaml", log), log


def test_ctb_retrieval_completes_on_the_drifting_robot(ctb_run: tuple[RunResult, Path]) -> None:
    result, log = ctb_run
    assert result.status == "ok", result.message
    assert all(r.status == "ok" for r in result.records)
    summary = read_log(log)
    assert summary.complete and not summary.faults
    assert [s.name for s in summary.subtasks] == [r.name for r in result.records]


def test_the_fixed_feet_stay_within_their_tolerance(ctb_run: tuple[RunResult, Path]) -> None:
    _, log = ctb_run
    fixed = {k: v for k, v in _worst_errors(log).items() if k[1].startswith("fixed")}
    assert fixed, "no fixed-link errors were logged"
    assert max(fixed.values()) == 0.0, {k: v for k, v in fixed.items() if v > 0}


def test_the_torso_stays_in_the_argos_band_and_drifts(ctb_run: tuple[RunResult, Path]) -> None:
    _, log = ctb_run
    tilts = [
        e["value"]
        for m in iter_messages(log, ["/r2op/constraints"])
        for e in m.data["errors"]
        if e["name"] == "argos tilt"
    ]
    assert max(tilts) < SAFETY_BAND
    assert max(tilts) > 0.001, "the simulated gimbal should make the torso drift"
    argos = {k: v for k, v in _worst_errors(log).items() if k[1].startswith("argos orientation")}
    assert argos and max(argos.values()) == 0.0


def test_the_palms_keep_their_relative_pose_during_the_carry(
    ctb_run: tuple[RunResult, Path],
) -> None:
    _, log = ctb_run
    worst = _worst_errors(log)
    hold = {k: v for k, v in worst.items() if k[0] == "carry-bag" and k[1].startswith("hold_ctb")}
    assert set(n for _, n in hold) == {"hold_ctb position", "hold_ctb orientation"}
    assert max(hold.values()) == 0.0


def test_a_torso_locked_to_the_world_fails_after_drift(tmp_path: Path) -> None:
    """The paper's lesson: the same limit written against the world instead of the stance
    foot is violated by the drift. Measured during the approach, it stops the run there with
    a constraint fault (ARGOS is held: the default policy stops); when only warned about,
    the next subtask cannot start."""
    shutil.copytree(OPERATIONS / "scenes", tmp_path / "scenes")
    text = (OPERATIONS / "ctb_retrieval.yaml").read_text(encoding="utf-8")
    relative = "    relative_to: r2/left_leg/gripper/tip\n    orientation: {tolerance: [0.005"
    assert relative in text
    text = text.replace(
        relative,
        "    relative_to: world\n    target: {rpy_deg: [180, 0, 0]}\n"
        "    orientation: {tolerance: [0.005",
    )
    path = tmp_path / "ctb_global_argos.yaml"
    path.write_text(text, encoding="utf-8")
    result = _run(path, tmp_path / "run.mcap")
    assert result.status == "fault"
    assert result.message is not None
    assert "constraint fault: argos orientation exceeded by" in result.message
    assert result.records[0].status == "fault"  # it worked until the robot had drifted
    warned = _run(path, tmp_path / "warned.mcap", RunOptions(on_violation="warn"))
    assert warned.status == "planning_failed"
    assert warned.message is not None
    assert "start violates path constraint 'argos' by" in warned.message
    assert warned.records[0].status == "violated"


def test_handrail_walk_completes(tmp_path: Path) -> None:
    result = _run(OPERATIONS / "handrail_walk.yaml", tmp_path / "walk.mcap")
    assert result.status == "ok", result.message
    fixed = {k: v for k, v in _worst_errors(tmp_path / "walk.mcap").items() if "fixed" in k[1]}
    assert fixed and max(fixed.values()) == 0.0


def test_a_seeded_run_is_reproducible(tmp_path: Path) -> None:
    """Two runs in fresh processes: the same messages, timestamps included (robot clock)."""
    logs = []
    for k in range(2):
        log = tmp_path / f"run{k}.mcap"
        subprocess.run(
            [
                sys.executable,
                "-m",
                "r2op.cli",
                "run",
                str(OPERATIONS / "ctb_retrieval.yaml"),
                "--log",
                str(log),
                "--until",
                "grab-front-strap",
            ],
            check=True,
            capture_output=True,
            cwd=REPO,
            timeout=300,
        )
        logs.append([(m.topic, m.time, m.data) for m in iter_messages(log)])
    assert len(logs[0]) > 100
    assert logs[0] == logs[1]
