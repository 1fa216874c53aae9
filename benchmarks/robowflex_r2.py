"""The six public robowflex R2 walking steps, planned by r2op beside a plain-OMPL baseline.

Run: ``python benchmarks/robowflex_r2.py [--seeds 10] [--steps 1,2,...] [--keep DIR]``.

The problems are KavrakiLab/robowflex's ``robowflex_library/yaml/r2_walking/r2_1.yml`` …
``r2_6.yml`` (in its history at commit 65166c77): MoveIt MotionPlanRequests for group
``legsandtorso`` (legs + waist) in which R2 walks by moving one foot while the other holds.
Each step is restated here as one r2op operation (:func:`operation_text`), from the request's
own figures:

* ``start``: the request's joint angles and base; its base is the pose of ``r2/world_ref``
  (the SRDF's virtual joint), and our root link ``r2/robot_base`` sits under it rotated by
  rpy (0, 3.14159, 3.14159), as in NASA's URDF;
* the stance foot is ``fixed`` within 1 cm and 0.01 rad (the request's path constraint: a
  1 cm sphere and 0.01 rad about its target; the start sits within 1.5 mm and 5 mrad of that
  target, so ``fixed`` holds it about the start instead);
* path: the waist's orientation within 0.005 rad (in the stance foot's frame for steps 1–3,
  in the world for 4–6), and the swing foot's orientation within 0.01 rad where the request
  holds it (steps 1, 2, 4);
* goal: the swing foot's position (sphere 0.01 m) and orientation (0.01 rad);
* ``acm``: the two upper-arm–waist pairs allowed, since both upper arms overlap the waist by
  4.5–4.8 cm in the start posture in our model (as in NASA's sphere model); for step 2 also
  the three left-leg pairs that overlap in its start posture (the knee folded at its limit:
  hip pitch–lower leg 1.6 cm, hip pitch–knee 1.1 cm, ankle pitch–knee 0.3 cm), which is what
  ``r2op plan`` names when the start collides. Nothing else.

The request's scene (world.yml) is an ISS mesh that is not public: like the baseline, r2op
checks self-collision only.

For every seed and step, in the same process, the script plans the compiled subtask twice:

* **r2op**: ``plan_operation`` (goal sampling, search, densification, timing; the reported
  time is all of it);
* **plain OMPL** (the baseline, :mod:`plain_ompl`): the same compiled problem, planned the
  straightforward way — one stacked equality constraint with Python callbacks, RRTConnect
  on OMPL's ``TangentBundleStateSpace``, five goals by damped Newton from the start plus
  Gaussian noise; its time is goal sampling plus search (no densification, no timing).

Prints per step the success over the seeds, both medians and their ratio. Results:
docs/performance.md.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from r2op.compile.compiler import compile_file
from r2op.plan.operation import SubtaskPlanner, plan_operation
from r2op.plan.planner import PlanningProblem
from r2op.robot.model import Robot

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plain_ompl import baseline

BASE_UNDER_WORLD_REF = (0.0, 3.14159, 3.14159)
"""rpy of ``r2/robot_base`` in ``r2/world_ref`` (NASA's URDF: r2/fixed/robot_world/robot_base)."""
ALLOWED = (
    ("r2/right_upper_arm", "r2/waist_center"),
    ("r2/left_upper_arm", "r2/waist_center"),
)
"""Pairs that overlap in every step's start posture in our model (and in NASA's spheres)."""
FOLDED_KNEE = (
    ("r2/left_hip_pitch", "r2/left_lower_leg"),
    ("r2/left_hip_pitch", "r2/left_knee"),
    ("r2/left_ankle_pitch", "r2/left_knee"),
)
"""Pairs that overlap in step 2's start posture (its left knee at its limit)."""


@dataclass(frozen=True)
class Step:
    """One walking request: its start and constraints (the request's figures)."""

    legs: tuple[float, ...]  # left leg joint0..6, then right leg joint0..6 [rad]
    waist: float
    arms: tuple[float, ...]  # left arm joint0..4, wrist pitch, yaw; then the right arm
    base_xyz: tuple[float, ...]  # pose of r2/world_ref in the world [m]
    base_quat: tuple[float, ...]  # [x, y, z, w]
    stance: str
    stance_xyz: tuple[float, ...]  # the request's target of the stance foot [m]
    stance_quat: tuple[float, ...]
    waist_quat: tuple[float, ...]  # the waist's target orientation
    waist_relative: bool  # in the stance foot's frame (else the world's)
    swing: str
    swing_held: tuple[float, ...] | None  # the swing foot's path orientation, if held
    goal_xyz: tuple[float, ...]
    goal_quat: tuple[float, ...]


# fmt: off
ARMS = (0.8726646259971647, -1.396263401595464, -1.832595714594046, -2.443460952792061, 1.396263401595464, 0.0, 0.0, -0.8726646259971647, -1.396263401595464, 1.832595714594046, -2.443460952792061, -1.396263401595464, 0.0, 0.0)
"""The arms of steps 2–6, tucked (the same in each request; step 1 writes them to one more digit)."""
STEPS = (
    Step(
        legs=(0.0, 0.0, 0.0, 2.5, 0.0, 2.5, 1.57079, 0.0, 0.0, 0.0, 2.5, 0.0, 2.5, 1.57079),
        waist=0.0,
        arms=(0.8726646259971647, -1.3962634015954636, -1.832595714594046, -2.4434609527920608, 1.3962634015954638, 0.0, 0.0, -0.8726646259971647, -1.3962634015954636, 1.8325957145940457, -2.443460952792061, -1.3962634015954642, 0.0, 0.0),
        base_xyz=(0.0, 0.0, 0.0),
        base_quat=(0.0, 0.0, 0.0, 1.0),
        stance="r2/left_leg/gripper/tip",
        stance_xyz=(0.388279, 0.246608, -0.777936),
        stance_quat=(-0.999999999982, 1.98040305765e-06, 5.16339177538e-06, 2.523198695e-06),
        waist_quat=(-2.52319271143e-06, 3.8366002265e-06, -6.53604813238e-07, 0.999999999989),
        waist_relative=True,
        swing="r2/right_leg/gripper/tip",
        swing_held=(-0.999999999982, 1.98040305765e-06, 5.16339177538e-06, 2.523198695e-06),
        goal_xyz=(1.45676028419, -0.248108850885, -0.777936),
        goal_quat=(-0.999999999961, 1.82668011027e-06, 7.14501707513e-06, 4.90351543079e-06),
    ),
    Step(
        legs=(0.3150107199063739, 0.01016434303504542, -1.789534399170634, 2.66080830301257, -0.6354213233384313, 2.617695702776885, 3.139814448442401, 0.8886640446250428, 0.1531110916928403, -0.04764626034104303, 1.267609088615255, -0.1847846962600641, 2.134523115415991, 1.837933549502538),
        waist=0.4214538748272297,
        arms=ARMS,
        base_xyz=(0.6565552650125388, -0.282074582641004, -0.05903521055510807),
        base_quat=(1.374084306501346e-06, -4.156496489271161e-07, 0.2067252430299855, 0.9783990361259216),
        stance="r2/right_leg/gripper/tip",
        stance_xyz=(1.45676028419, -0.246608, -0.777936),
        stance_quat=(-0.999999999982, 1.98040305765e-06, 5.16339177538e-06, 2.523198695e-06),
        waist_quat=(-2.52319271143e-06, 3.8366002265e-06, -6.53604813238e-07, 0.999999999989),
        waist_relative=True,
        swing="r2/left_leg/gripper/tip",
        swing_held=(-0.999999999982, 1.98040305765e-06, 5.16339177538e-06, 2.523198695e-06),
        goal_xyz=(1.45676028419, 0.248108850885, -0.777936),
        goal_quat=(-0.999999999961, 1.82668011027e-06, 7.14501707513e-06, 4.90351543079e-06),
    ),
    Step(
        legs=(-0.06779653911621228, -0.4539541319184948, -0.7059956951897061, 1.936643431606844, -0.3838242301182676, 2.255198786315382, 2.297914167674764, -0.07779735815178351, 0.4078467029268006, -0.9145207983647723, 2.179898470192444, -0.4672132414875558, 2.408989424483031, 2.36047174586734),
        waist=0.1851201129820991,
        arms=ARMS,
        base_xyz=(1.204884610309785, -0.4531584776395762, 0.0007254773329533893),
        base_quat=(7.018631488533952e-07, -5.1368907126094e-07, 0.0899384138942998, 0.9959473287807047),
        stance="r2/right_leg/gripper/tip",
        stance_xyz=(1.45676028419, -0.246608, -0.777936),
        stance_quat=(-0.999999999982, 1.98040305765e-06, 5.16339177538e-06, 2.523198695e-06),
        waist_quat=(-2.52319271143e-06, 3.8366002265e-06, -6.53604813238e-07, 0.999999999989),
        waist_relative=True,
        swing="r2/left_leg/gripper/tip",
        swing_held=None,
        goal_xyz=(2.55676028419, 0.9, 0.05),
        goal_quat=(-0.707, 0.0, 0.0, 0.707),
    ),
    Step(
        legs=(0.486401661837274, -1.411904559300895, -0.7698765382446124, 1.687817149644565, 0.3651928053270288, 2.188554425286977, 1.953988524121309, 0.05688679299071512, 0.3898503185120392, 1.993603685168685, 2.547192798986671, 0.1278663339779466, 2.163287337125716, -0.8680307847492952),
        waist=-0.5334267967995568,
        arms=ARMS,
        base_xyz=(1.842385728094816, 0.1378085347522105, 0.119130501594861),
        base_quat=(-1.563432249678165e-08, -3.144863783634305e-07, -0.2659731330331414, 0.9639804419719498),
        stance="r2/left_leg/gripper/tip",
        stance_xyz=(2.55676028419, 0.9, 0.05),
        stance_quat=(-0.707, 0.0, 0.0, 0.707),
        waist_quat=(0.999997, -0.0025012, -8.41525e-07, -5.79545e-07),
        waist_relative=False,
        swing="r2/right_leg/gripper/tip",
        swing_held=(-0.999999999982, 1.98040305765e-06, 5.16339177538e-06, 2.523198695e-06),
        goal_xyz=(2.55676028419, -0.6108850885, -0.777936),
        goal_quat=(-0.999999999961, 1.82668011027e-06, 7.14501707513e-06, 4.90351543079e-06),
    ),
    Step(
        legs=(0.1768725805829514, -0.8516940157465271, -1.098037782822513, 2.267163131761898, 0.4141120414852953, 1.666930006051552, 2.625268508376853, 0.2501584898739884, 0.5312281576543082, 0.728363403443903, 2.478565892193652, -0.6976243112012491, 2.167881104862656, 0.269888076250922),
        waist=-0.08061856521543011,
        arms=ARMS,
        base_xyz=(2.28980382407068, -0.1307549358985317, 0.07066580221018015),
        base_quat=(5.073074278408697e-07, -4.558231815972073e-07, -0.0427961060155445, 0.9990838269682085),
        stance="r2/right_leg/gripper/tip",
        stance_xyz=(2.55676028419, -0.6108850885, -0.777936),
        stance_quat=(-0.999999999961, 1.82668011027e-06, 7.14501707513e-06, 4.90351543079e-06),
        waist_quat=(0.999997, -0.00250122, -8.46318e-07, -5.98683e-07),
        waist_relative=False,
        swing="r2/left_leg/gripper/tip",
        swing_held=None,
        goal_xyz=(3.65676028419, 0.44, -0.777936),
        goal_quat=(-0.999999999961, 1.82668011027e-06, 7.14501707513e-06, 4.90351543079e-06),
    ),
    Step(
        legs=(-0.363509110895993, -0.6243224583626655, -0.7470837399285472, 1.305936284687461, -0.1671985497705215, 1.97658053422039, 2.016610691559502, -0.1090100174222614, 0.08774443580311099, 1.870106461966581, 2.449271334706523, 0.1857087282187019, 2.386461175648364, -0.6365291836946182),
        waist=-0.5002367828842719,
        arms=ARMS,
        base_xyz=(2.960602971077164, -0.1176463830996298, 0.03751082381011787),
        base_quat=(3.200652658986667e-08, -3.178118918093886e-07, -0.2499400173691662, 0.9682613220186991),
        stance="r2/left_leg/gripper/tip",
        stance_xyz=(3.65676028419, 0.44, -0.777936),
        stance_quat=(-0.999999999961, 1.82668011027e-06, 7.14501707513e-06, 4.90351543079e-06),
        waist_quat=(0.999997, -0.00250122, -8.46318e-07, -5.98683e-07),
        waist_relative=False,
        swing="r2/right_leg/gripper/tip",
        swing_held=None,
        goal_xyz=(4.45676028419, -0.5, -0.777936),
        goal_quat=(-1.0, 0.0, 0.0, 0.0),
    ),
)
# fmt: on


def _unit(quat: Sequence[float]) -> list[float]:
    q = np.asarray(quat, dtype=float)
    return [float(v) for v in q / np.linalg.norm(q)]


def operation_text(robot: Robot, number: int) -> str:
    """Step ``number`` (1–6) as an r2op operation."""
    step = STEPS[number - 1]
    names = [n for n in robot.joint_names if "leg" in n] + ["r2/waist/joint0"]
    names += [n for n in robot.joint_names if "arm" in n]
    values = [*step.legs, step.waist, *step.arms]
    world_ref = pin.XYZQUATToSE3(np.array([*step.base_xyz, *_unit(step.base_quat)]))
    base = world_ref * pin.SE3(pin.rpy.rpyToMatrix(*BASE_UNDER_WORLD_REF), np.zeros(3))
    xyzquat = pin.SE3ToXYZQUAT(base)
    joints = "\n".join(f"    {n}: {v!r}" for n, v in zip(names, values, strict=True))
    path = [
        f"""      - frame: r2/waist_center
        relative_to: {step.stance if step.waist_relative else "world"}
        target: {{quat: {_unit(step.waist_quat)}}}
        orientation: {{tolerance: 0.005}}"""
    ]
    if step.swing_held is not None:
        path.append(
            f"""      - frame: {step.swing}
        target: {{quat: {_unit(step.swing_held)}}}
        orientation: {{tolerance: 0.01}}"""
        )
    pairs = ALLOWED + (FOLDED_KNEE if number == 2 else ())
    allow = ", ".join(f"[{a}, {b}]" for a, b in pairs)
    return f"""version: 1
name: robowflex-r2-walk-{number}
description: robowflex r2_walking/r2_{number}.yml (65166c77), restated
robot: r2c6
start:
  joints:
{joints}
  base: {{xyz: {[float(v) for v in xyzquat[:3]]}, quat: {[float(v) for v in xyzquat[3:]]}}}
defaults:
  planner: {{time_limit: 30.0, seed: 0}}
  fixed_tolerance: {{position: 0.01, orientation: 0.01}}
subtasks:
  - name: step-{number}
    fixed: [{step.stance}]
    acm: {{allow: [{allow}]}}
    path:
{chr(10).join(path)}
    goal:
      - frame: {step.swing}
        target: {{xyz: {list(step.goal_xyz)}, quat: {_unit(step.goal_quat)}}}
        position: {{sphere: 0.01}}
        orientation: {{tolerance: 0.01}}
"""


def write_operations(robot: Robot, folder: Path) -> list[Path]:
    """The six operations as files in ``folder``."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for number in range(1, len(STEPS) + 1):
        path = folder / f"robowflex_r2_walk_{number}.yaml"
        path.write_text(operation_text(robot, number))
        paths.append(path)
    return paths


def ours(path: Path, robot: Robot, seed: int) -> tuple[bool, float, float]:
    """r2op's plan of the step: (planned, seconds in all, seconds of goal sampling and
    search: the part the baseline also does)."""
    result = compile_file(path)
    assert result.compiled is not None, result.report
    planned = plan_operation(result.compiled, result.report.load, robot, seed=seed)
    subtask = planned.subtasks[0]
    split = subtask.time_split
    return subtask.outcome == "ok", subtask.seconds, split.goals + split.search


def problem_of(path: Path, robot: Robot) -> PlanningProblem:
    """The compiled step as the planner's problem (what both planners solve)."""
    result = compile_file(path)
    assert result.compiled is not None, result.report
    planner = SubtaskPlanner(result.compiled, robot)
    state = planner.initial_state(result.report.load)
    subtask = result.compiled.subtasks[0]
    world = planner.collision_world(subtask, state)
    return planner._problem(subtask, state, subtask.goal_stack, world)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--steps", default="1,2,3,4,5,6")
    parser.add_argument("--keep", type=Path, default=None, help="write the operations here")
    parser.add_argument("--no-baseline", action="store_true")
    args = parser.parse_args()
    robot = Robot.load("r2c6")
    folder = args.keep or Path(tempfile.mkdtemp(prefix="robowflex-r2-"))
    paths = write_operations(robot, folder)
    numbers = [int(s) for s in args.steps.split(",")]
    rows = []
    for number in numbers:
        path = paths[number - 1]
        problem = problem_of(path, robot)
        mine: list[tuple[bool, float, float]] = []
        theirs: list[tuple[bool, float]] = []
        for seed in range(args.seeds):
            mine.append(ours(path, robot, seed))
            if not args.no_baseline:
                theirs.append(baseline(problem, seed))
            print(f"step {number} seed {seed}: r2op {mine[-1]}  plain OMPL {theirs[-1:] or '-'}")
        rows.append((number, mine, theirs))
    print(
        "\nmedians [s]: r2op in all, r2op's goal sampling + search, plain OMPL's (goal "
        "sampling + search); ratios to plain OMPL"
    )
    print(
        f"{'step':<6}{'r2op':>8}{'all':>7}{'g+s':>7}{'plain':>9}{'g+s':>7}"
        f"{'all/plain':>11}{'g+s/plain':>11}"
    )
    for number, mine, theirs in rows:
        ok = [(total, part) for good, total, part in mine if good]
        total = statistics.median(t for t, _ in ok) if ok else float("nan")
        part = statistics.median(p for _, p in ok) if ok else float("nan")
        line = f"{number:<6}{len(ok):>4}/{len(mine):<3}{total:>7.3f}{part:>7.3f}"
        if theirs:
            good = [s for g, s in theirs if g]
            other = statistics.median(good) if good else float("nan")
            line += f"{len(good):>5}/{len(theirs):<3}{other:>7.3f}{total / other:>11.2f}"
            line += f"{part / other:>11.3f}"
        print(line)


if __name__ == "__main__":
    main()
