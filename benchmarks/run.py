"""Execution speed of ``r2op run``: the CTB operation in process through the Runner.

Run: ``python benchmarks/run.py [--repeats 3] [OPERATION]`` (default
``operations/ctb_retrieval.yaml``). Each repeat runs the whole operation (planning and
execution, drift on, logged at 50 Hz to a temporary MCAP file); the baseline in the same
process is the same run with logging off. Prints medians over the repeats: robot time,
planning wall, execution wall (everything after planning: simulator, collision and path
checks, actions, logging) and its real-time factor, with the execution wall split into the
simulator (``SimulatedR2.execute``, collision checks included), the log writer and the rest.
Results: docs/performance.md.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from r2op.compile.compiler import compile_file
from r2op.robot.model import Robot
from r2op.run.log import RunLogWriter
from r2op.run.runner import Runner
from r2op.run.simulator import SimulatedR2

REPO = Path(__file__).resolve().parents[1]
WRITES = (
    "write_plan",
    "write_execution",
    "write_state",
    "write_constraints",
    "write_subtask",
    "write_checkpoint",
    "write_log",
    "write_fault",
    "write_scene",
)


@contextmanager
def timed(spent: dict[str, float]) -> Iterator[None]:
    """Add the wall time [s] of the simulator and of the log writer to ``spent`` (outermost
    calls only: a writer method calling another is counted once)."""
    originals: list[tuple[type, str, Callable[..., Any]]] = []
    depth = {"sim": 0, "log": 0}

    def wrap(owner: type, name: str, key: str) -> None:
        original = getattr(owner, name)

        def timed_call(*args: Any, **kwargs: Any) -> Any:
            depth[key] += 1
            began = time.perf_counter()
            try:
                return original(*args, **kwargs)
            finally:
                depth[key] -= 1
                if depth[key] == 0:
                    spent[key] = spent.get(key, 0.0) + time.perf_counter() - began

        originals.append((owner, name, original))
        setattr(owner, name, timed_call)

    wrap(SimulatedR2, "execute", "sim")
    for name in WRITES:
        wrap(RunLogWriter, name, "log")
    try:
        yield
    finally:
        for owner, name, original in originals:
            setattr(owner, name, original)


def one_run(operation: Path, robot: Robot, log: Path | None) -> dict[str, float]:
    """Robot time, planning and execution wall of one run, and the simulator and log parts."""
    result = compile_file(operation)
    assert result.compiled is not None and result.report is not None, result.diagnostics
    spent: dict[str, float] = {}
    with timed(spent):
        outcome = Runner(result.compiled, result.report.load, robot, log=log).run()
    assert outcome.status == "ok", outcome.message
    execution = outcome.execution_seconds
    return {
        "robot": outcome.robot_seconds,
        "planning": outcome.planning_seconds,
        "execution": execution,
        "factor": outcome.robot_seconds / execution,
        "sim": spent.get("sim", 0.0),
        "log": spent.get("log", 0.0),
        "rest": execution - spent.get("sim", 0.0) - spent.get("log", 0.0),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("operation", nargs="?", type=Path)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    operation = args.operation or REPO / "operations" / "ctb_retrieval.yaml"
    result = compile_file(operation)
    assert result.compiled is not None, result.diagnostics
    robot = Robot.load(result.compiled.robot.name)
    rows: dict[str, list[dict[str, float]]] = {"logged (50 Hz MCAP)": [], "logging off": []}
    with tempfile.TemporaryDirectory() as folder:
        for k in range(args.repeats):
            rows["logged (50 Hz MCAP)"].append(
                one_run(operation, robot, Path(folder) / f"{k}.mcap")
            )
            rows["logging off"].append(one_run(operation, robot, None))
    print(f"{operation.name}: median of {args.repeats} runs in one process")
    columns = ("robot", "planning", "execution", "factor", "sim", "log", "rest")
    print(f"  {'':<22}" + "".join(f"{c:>11}" for c in columns))
    for label, runs in rows.items():
        medians = [statistics.median(r[c] for r in runs) for c in columns]
        cells = "".join(
            f"{m:>10.1f}×" if c == "factor" else f"{m:>9.3f} s"
            for c, m in zip(columns, medians, strict=True)
        )
        print(f"  {label:<22}{cells}")


if __name__ == "__main__":
    main()
