"""Per-subtask planning time and success of the example operations over many seeds.

Each seed plans the whole operation in a fresh process (what ``r2op plan`` costs per
subtask; the collision world is built with the operation's setup, before the first subtask;
a plan does not depend on the process's history), with
``defaults.planner.seed`` replaced by the seed, and reports per subtask the success rate,
the median and the 90th percentile of the planning time [s].

Usage: ``python benchmarks/operations.py [--seeds 30] [OPERATION ...]``
(default: every ``operations/*.yaml``).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

ONE_SEED = """
import json, sys
from r2op.compile.compiler import compile_file
from r2op.plan.operation import plan_operation
from r2op.robot.model import Robot
result = compile_file(sys.argv[1])
robot = Robot.load(result.compiled.robot.name)
plan = plan_operation(result.compiled, result.report.load, robot, seed=int(sys.argv[2]))
print(json.dumps([[s.name, s.outcome, s.seconds] for s in plan.subtasks]))
"""


def _quantile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("operations", nargs="*", type=Path)
    parser.add_argument("--seeds", type=int, default=30)
    args = parser.parse_args()
    operations = args.operations or sorted((REPO / "operations").glob("*.yaml"))
    for operation in operations:
        times: dict[str, list[float]] = defaultdict(list)
        successes: dict[str, int] = defaultdict(int)
        order: list[str] = []
        for seed in range(args.seeds):
            done = subprocess.run(
                [sys.executable, "-c", ONE_SEED, str(operation), str(seed)],
                capture_output=True,
                text=True,
                cwd=REPO,
                check=True,
            )
            for name, outcome, seconds in json.loads(done.stdout.strip().splitlines()[-1]):
                if name not in order:
                    order.append(name)
                if outcome == "ok":
                    successes[name] += 1
                    times[name].append(seconds)
        print(f"{operation.name}: {args.seeds} seeds")
        print(f"  {'subtask':<20} {'success':>8} {'median s':>9} {'p90 s':>7}")
        for name in order:
            t = times[name] or [float("nan")]
            print(
                f"  {name:<20} {successes[name]:>4}/{args.seeds:<3} "
                f"{statistics.median(t):>9.3f} {_quantile(t, 0.9):>7.3f}"
            )


if __name__ == "__main__":
    main()
