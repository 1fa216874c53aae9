"""Random reachable whole-body reaches on R2, planned through the real operation pipeline.

Run: ``python benchmarks/reach_suite.py [--problems 100] [--seed 0] [--jobs 2] [--baseline]``.

Each problem is generated from its own seed (``[seed, index]``), in our own model, so that its
goal is reachable:

1. the joints of the left leg, the waist and one arm (right and left in turn) are drawn
   uniformly within their limits, the other joints stay at ``stow``;
2. the base is placed so that the left foot sits on the handrail's ``grasp`` frame, and the
   configuration is projected onto the ARGOS manifold (the torso's roll and pitch relative to
   the foot equal to ``stow``'s; the left foot held);
3. it is kept only when it is free of self-collision and of the handrail in our collision
   model; otherwise step 1 is drawn again.

The problem is then an operation (:func:`operation_text`): start at ``stow`` with the left
foot on the handrail, the left foot fixed and ARGOS as path constraints, the goal that palm's
position in the foot frame (a sphere of 2 cm). It is validated, compiled and planned by
r2op's own pipeline. A plan depends only on its operation and seed, so the problems run in
worker processes that each plan many. With ``--baseline`` every problem is also planned, in
the same process, by the plain-OMPL baseline of ``benchmarks/plain_ompl.py``.

Prints per problem the outcome and planning time, then success, median and p90 [s], and the
medians of the split into goal sampling, search, densification and timing.
Results: docs/performance.md.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from r2op.compile.compiler import compile_file
from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume
from r2op.plan.operation import SubtaskPlanner, plan_operation
from r2op.plan.projection import ProjectionOptions, Projector
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plain_ompl import baseline

FOOT = "r2/left_leg/gripper/tip"
WAIST = "r2/waist_center"
PALMS = ("r2/right_palm", "r2/left_palm")
ARMS = ("right_arm", "left_arm")
INF = float("inf")

OPERATION = """\
version: 1
name: reach-{index}
robot: r2c6
scene:
  objects:
    handrail:
      shapes:
        - cylinder: {{radius: 0.0125, length: 0.5}}
          pose: {{rpy_deg: [0, 90, 0]}}
        - box: [0.03, 0.03, 0.09]
          pose: {{xyz: [0.22, 0.0, -0.055]}}
        - box: [0.03, 0.03, 0.09]
          pose: {{xyz: [-0.22, 0.0, -0.055]}}
      frames:
        grasp: {{rpy_deg: [180, 0, 90]}}
start:
  pose: stow
  attach: {{link: {foot}, to: handrail/grasp}}
defaults:
  planner: {{time_limit: 10.0, seed: 1}}
constraints:
  argos:
    frame: {waist}
    relative_to: {foot}
    orientation: {{tolerance: [0.005, 0.005, .inf]}}
subtasks:
  - name: reach
    fixed: [{foot}]
    path: [argos]
    goal:
      - frame: {palm}
        relative_to: {foot}
        target: {{xyz: [{x:.4f}, {y:.4f}, {z:.4f}]}}
        position: {{sphere: 0.02}}
"""


def operation_text(index: int, seed: int = 0) -> str:
    """The operation of problem ``index`` (its goal drawn from ``[seed, index]``)."""
    rng = np.random.default_rng([seed, index])
    arm = index % 2
    palm = PALMS[arm]
    robot = Robot.load("r2c6")
    with tempfile.TemporaryDirectory() as folder:
        template = Path(folder) / "template.yaml"
        template.write_text(
            OPERATION.format(index=index, foot=FOOT, waist=WAIST, palm=palm, x=0, y=0, z=0)
        )
        result = compile_file(template)
        assert result.compiled is not None, result.report
        planner = SubtaskPlanner(result.compiled, robot)
        state = planner.initial_state(result.report.load)
        world = planner.collision_world(result.compiled.subtasks[0], state)
    start = np.array(state.q)
    kin = Kinematics(robot)
    kin.update(start)
    foot_pose = kin.pose(FOOT)
    held = PoseConstraint(
        "foot",
        FrameRef(FOOT),
        FrameRef.world(),
        foot_pose,
        PositionVolume.of_sphere(0.0005),
        np.full(3, 0.002),
    )
    argos = PoseConstraint(
        "argos", FrameRef(WAIST), FrameRef(FOOT), kin.pose(WAIST, FOOT), None, [0.005, 0.005, INF]
    )
    joints = robot.group("left_leg") + robot.group("torso") + robot.group(ARMS[arm])
    projector = Projector(robot, joints, floating_base=True, options=ProjectionOptions())
    columns = [robot.q_index(j) for j in joints]
    lower = robot.lower[[robot.joint_index(j) for j in joints]]
    upper = robot.upper[[robot.joint_index(j) for j in joints]]
    while True:
        q = start.copy()
        q[columns] = rng.uniform(lower, upper)
        kin.update(q)
        base = foot_pose @ np.linalg.inv(kin.pose(FOOT)) @ robot.base_of(q).homogeneous
        q[:7] = pin.SE3ToXYZQUAT(pin.SE3(base))
        projected = projector.project(q, [held], [argos], rng)
        if not projected.success or world.in_collision(projected.q):
            continue
        kin.update(projected.q)
        x, y, z = kin.pose(palm, FOOT)[:3, 3]
        return OPERATION.format(index=index, foot=FOOT, waist=WAIST, palm=palm, x=x, y=y, z=z)


@dataclass(frozen=True)
class Row:
    """One problem's outcome: r2op's, and the baseline's when asked for."""

    name: str
    outcome: str
    seconds: float
    split: tuple[float, float, float, float]  # goals, search, densification, timing [s]
    message: str | None
    baseline: tuple[bool, float] | None = None


def plan_file(path: Path, with_baseline: bool = False) -> Row:
    """Plan the operation at ``path`` with r2op (and the baseline)."""
    robot = Robot.load("r2c6")
    result = compile_file(path)
    assert result.compiled is not None, result.report
    planned = plan_operation(result.compiled, result.report.load, robot)
    subtask = planned.subtasks[0]
    split = subtask.time_split
    other = None
    if with_baseline:
        planner = SubtaskPlanner(result.compiled, robot)
        state = planner.initial_state(result.report.load)
        compiled = result.compiled.subtasks[0]
        world = planner.collision_world(compiled, state)
        problem = planner._problem(compiled, state, compiled.goal_stack, world)
        other = baseline(problem, seed=1, time_limit=20.0)
    return Row(
        path.name,
        subtask.outcome,
        subtask.seconds,
        (split.goals, split.search, split.densification, split.timing),
        subtask.message,
        other,
    )


def _quantile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else float("nan")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--baseline", action="store_true", help="also plan with plain OMPL")
    parser.add_argument("--keep", type=Path, default=None, help="write the operations here")
    args = parser.parse_args()
    folder = args.keep or Path(tempfile.mkdtemp(prefix="reach-suite-"))
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for index in range(args.problems):
        path = folder / f"reach_{index:03d}.yaml"
        path.write_text(operation_text(index, args.seed))
        paths.append(path)
    with ProcessPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(plan_file, paths, [args.baseline] * len(paths)))
    for row in rows:
        other = "" if row.baseline is None else f"  baseline {row.baseline}"
        print(f"{row.name}: {row.outcome:<7} {row.seconds:6.2f} s{other}  {row.message or ''}")
    ok = [r for r in rows if r.outcome == "ok"]
    times = [r.seconds for r in ok]
    median = statistics.median(times) if times else float("nan")
    print(
        f"\nr2op: planned {len(ok)}/{len(rows)} ({100 * len(ok) / len(rows):.0f} %); "
        f"median {median:.2f} s, p90 {_quantile(times, 0.9):.2f} s"
    )
    if ok:
        parts = [statistics.median(r.split[k] for r in ok) for k in range(4)]
        print(
            "  median split [s]: goals {:.3f}, search {:.3f}, densification {:.3f}, "
            "timing {:.3f}".format(*parts)
        )
    if args.baseline:
        good = [r.baseline[1] for r in rows if r.baseline is not None and r.baseline[0]]
        other = statistics.median(good) if good else float("nan")
        part = statistics.median(r.split[0] + r.split[1] for r in ok) if ok else float("nan")
        print(
            f"plain OMPL: planned {len(good)}/{len(rows)}; median {other:.2f} s, "
            f"p90 {_quantile(good, 0.9):.2f} s (goal sampling + search only)\n"
            f"r2op / plain OMPL medians: {median / other:.2f} in all, "
            f"{part / other:.3f} on goal sampling + search ({part:.3f} s)"
        )


if __name__ == "__main__":
    main()
