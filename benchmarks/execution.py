"""What execution makes of the plans: runs of an operation on the simulated R2, per seed,
with the planner's execution margins against a baseline without them, in the same process.

A plan can satisfy every constraint and still fail when it runs: a goal on the edge of its
tolerance leaves nothing for the gimbal's drift and the tracking lag, and a path that grazes
an object between its checked samples touches it once execution strays from it. The
variants:

* ``baseline``: goals left where the projection ends (``goal_inset`` 1) and no clearance
  from scene objects (today's planner with both margins off);
* ``ours``: the defaults (goals centred into half their tolerances, 2 mm clearance);
* ``no-inset``, ``no-clearance``: ours without one of the two margins;
* ``every``: ours with every trajectory sample checked for collisions (``sample_spacing``
  0), to price checking every one.

Each run is ``r2op run OP --seed SEED``'s (the simulator seeded alike). Reported per variant:
runs that completed, the faults by subtask and kind, and the median planning time [s] per
run (summed over its subtasks).

Usage: ``python benchmarks/execution.py [--seeds 20] [--variants baseline,ours,every]
[OPERATION]`` (default: ``operations/ctb_retrieval.yaml``).
"""

from __future__ import annotations

import argparse
import os
import statistics
from collections import Counter
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from r2op.compile.compiler import compile_file
from r2op.plan.planner import PlanningOptions
from r2op.robot.model import Robot
from r2op.run.runner import Runner, RunOptions

REPO = Path(__file__).resolve().parents[1]
VARIANTS = {
    "baseline": PlanningOptions(goal_inset=1.0, clearance=0.0),
    "ours": PlanningOptions(),
    "no-inset": PlanningOptions(goal_inset=1.0),
    "no-clearance": PlanningOptions(clearance=0.0),
    "every": PlanningOptions(sample_spacing=0.0),
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "operation", nargs="?", type=Path, default=REPO / "operations/ctb_retrieval.yaml"
    )
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--variants", default="baseline,ours,every")
    args = parser.parse_args()
    result = compile_file(args.operation)
    assert result.compiled is not None and result.report is not None, "the operation is invalid"
    compiled, load = result.compiled, result.report.load
    robot = Robot(compiled.robot)
    names = args.variants.split(",")
    completed: Counter[str] = Counter()
    faults: dict[str, Counter[str]] = {name: Counter() for name in names}
    planning: dict[str, list[float]] = {name: [] for name in names}
    for seed in range(1, args.seeds + 1):
        for name in names:  # interleaved, so that the machine's load falls on each alike
            options = RunOptions(seed=seed, planner=VARIANTS[name])
            run = Runner(compiled, load, robot, options).run()
            planning[name].append(sum(r.plan_seconds for r in run.records))
            bad = [r for r in run.records if r.status != "ok"]
            if run.status == "ok":
                completed[name] += 1
            for record in bad[:1]:
                kind = record.fault.kind if record.fault is not None else record.status
                faults[name][f"{record.name}: {kind}"] += 1
    print(f"{compiled.name}, {args.seeds} seeds (seeds 1-{args.seeds})")
    print(f"{'variant':12} {'completed':>10} {'planning p50 s':>15}  faults")
    base = statistics.median(planning[names[0]])
    for name in names:
        p50 = statistics.median(planning[name])
        listed = ", ".join(f"{k} ×{n}" for k, n in sorted(faults[name].items())) or "none"
        print(
            f"{name:12} {completed[name]:>4} / {args.seeds:<4} {p50:>9.2f} ({p50 / base:.2f}×)"
            f"  {listed}"
        )


if __name__ == "__main__":
    main()
