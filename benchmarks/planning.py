"""Subtask planning benchmark on R2: success and planning time over seeds, with baselines.

Run: ``python benchmarks/planning.py [--seeds N] [--problems a,b,c] [--variants ...]``.
Each seed runs in the same process (each plan seeds its own generators, so a plan depends
only on its problem and seed), on the problems of :data:`PROBLEMS` (a list of named
builders: add a builder to extend it, e.g. one per compiled example subtask):

* ``argos-step`` — left foot fixed (1 mm, 0.005 rad), ARGOS (waist tilt in the left foot's
  frame held to 0.005 rad, yaw free), the waist moved 15 cm forward (10 cm box); left leg +
  waist, floating base;
* ``right-palm`` — both feet fixed, the right palm to a 2 cm box 12 cm away; right arm only;
* ``carry`` — both feet fixed, the left palm held relative to the right palm (5 mm, 0.01 rad),
  the right palm 10 cm away (2 cm box); upper body;
* ``closed-chain`` — both feet fixed + ARGOS, the waist 8 cm forward; legs + waist, floating
  base: every path constraint is tight, so OMPL's tangent bundle can treat them as equations.

Variants (same problems, same seeds): ``ours`` (r2op as it plans: a tight path stack as
equations in OMPL's ``TangentBundleStateSpace``, any other through our sorted hierarchical
projection in ``ProjectedStateSpace``), ``projected`` (always our projection), ``newton``
(baseline: OMPL's own Newton projection on one stacked, unsorted constraint, as a
MoveIt-style pipeline does), ``unsorted`` (ablation: our projection with the constraints in
reversed order in one level), ``tangent`` (always the tangent bundle, the path stack as
equations at the start). ``--timing`` compares toppra and ruckig on a 30-DoF, 50-waypoint
path. Prints success %, median and p90 planning time [s] (goal sampling + search +
densification + timing), and the search time alone. Results: docs/performance.md.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume
from r2op.plan.planner import PlanningOptions, PlanningProblem, PlanResult, plan
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot

LF, RF = "r2/left_leg/gripper/tip", "r2/right_leg/gripper/tip"
LP, RP, WAIST = "r2/left_palm", "r2/right_palm", "r2/waist_center"
INF = float("inf")


def fixed(kin: Kinematics, link: str) -> PoseConstraint:
    """``link`` held at its current world pose: 1 mm sphere, 0.005 rad."""
    return PoseConstraint(
        f"fixed {link}",
        FrameRef(link),
        FrameRef.world(),
        kin.pose(link),
        PositionVolume.of_sphere(0.001),
        np.full(3, 0.005),
    )


def argos(kin: Kinematics) -> PoseConstraint:
    """The ARGOS gimbal: the waist's tilt in the left foot's frame held (0.005 rad), yaw free."""
    return PoseConstraint(
        "argos",
        FrameRef(WAIST),
        FrameRef(LF),
        kin.pose(WAIST, LF),
        None,
        np.array([0.005, 0.005, INF]),
    )


def bimanual_hold(kin: Kinematics) -> PoseConstraint:
    """The left palm held where it is relative to the right one (5 mm, 0.01 rad)."""
    return PoseConstraint(
        "hold",
        FrameRef(LP),
        FrameRef(RP),
        kin.pose(LP, RP),
        PositionVolume.of_sphere(0.005),
        np.full(3, 0.01),
    )


def moved(kin: Kinematics, link: str, shift: list[float], box: float, name: str) -> PoseConstraint:
    """``link``'s position moved by ``shift`` [m] in the world, in a box of edge ``box``."""
    target = kin.pose(link).copy()
    target[:3, 3] += shift
    return PoseConstraint(
        name, FrameRef(link), FrameRef.world(), target, PositionVolume.of_box((box, box, box))
    )


def argos_step(robot: Robot) -> PlanningProblem:
    """(a) Left foot fixed + ARGOS; the waist 15 cm forward; left leg + waist, floating base."""
    start = robot.configuration(pose="ready")
    kin = Kinematics(robot)
    kin.update(start)
    foot, gimbal = fixed(kin, LF), argos(kin)
    goal = moved(kin, WAIST, [0.15, 0.0, 0.0], 0.10, "waist forward")
    return PlanningProblem(
        robot=robot,
        start=start,
        joints=robot.group("left_leg") + robot.group("torso"),
        floating_base=True,
        path_globals=(foot,),
        path_relatives=(gimbal,),
        goal_globals=(foot, goal),
        goal_relatives=(gimbal,),
        name="argos-step",
    )


def right_palm(robot: Robot) -> PlanningProblem:
    """(b) Both feet fixed; the right palm to a 2 cm box; right arm only, no floating base."""
    start = robot.configuration(pose="ready")
    kin = Kinematics(robot)
    kin.update(start)
    feet = (fixed(kin, LF), fixed(kin, RF))
    goal = moved(kin, RP, [0.08, -0.05, 0.07], 0.02, "right palm")
    return PlanningProblem(
        robot=robot,
        start=start,
        joints=robot.group("right_arm"),
        floating_base=False,
        path_globals=feet,
        goal_globals=(*feet, goal),
        name="right-palm",
    )


def carry(robot: Robot) -> PlanningProblem:
    """(c) Bimanual carry: both feet fixed, left palm held to the right; right palm goal."""
    start = robot.configuration(pose="ready")
    start[robot.q_index("r2/left_arm/joint0")] = 0.3
    kin = Kinematics(robot)
    kin.update(start)
    feet = (fixed(kin, LF), fixed(kin, RF))
    hold = bimanual_hold(kin)
    goal = moved(kin, RP, [0.06, 0.0, 0.08], 0.02, "right palm")
    return PlanningProblem(
        robot=robot,
        start=start,
        joints=robot.group("upper_body"),
        floating_base=False,
        path_globals=feet,
        path_relatives=(hold,),
        goal_globals=(*feet, goal),
        goal_relatives=(hold,),
        name="carry",
    )


def closed_chain(robot: Robot) -> PlanningProblem:
    """(d) Both feet fixed + ARGOS (tight: equality-like); the waist 8 cm forward (10 cm box);
    legs + waist, floating base. For comparing OMPL's tangent-bundle space."""
    start = robot.configuration(pose="ready")
    kin = Kinematics(robot)
    kin.update(start)
    feet, gimbal = (fixed(kin, LF), fixed(kin, RF)), argos(kin)
    goal = moved(kin, WAIST, [0.08, 0.0, 0.0], 0.10, "waist forward")
    return PlanningProblem(
        robot=robot,
        start=start,
        joints=robot.group("legs") + robot.group("torso"),
        floating_base=True,
        path_globals=feet,
        path_relatives=(gimbal,),
        goal_globals=(*feet, goal),
        goal_relatives=(gimbal,),
        name="closed-chain",
    )


def tilted(problem: PlanningProblem, angle: float = 0.02) -> PlanningProblem:
    """``problem`` whose ARGOS target is pitched by ``angle`` [rad]: the start is tilted by
    ``angle`` against the gimbal (what a drifting gimbal does to a captured target)."""
    import pinocchio as pin

    def tilt(constraint: PoseConstraint) -> PoseConstraint:
        if constraint.name != "argos":
            return constraint
        target = constraint.target.copy()
        target[:3, :3] = target[:3, :3] @ pin.exp3(np.array([0.0, angle, 0.0]))
        return replace(constraint, target=target)

    return replace(
        problem,
        path_relatives=tuple(tilt(c) for c in problem.path_relatives),
        goal_relatives=tuple(tilt(c) for c in problem.goal_relatives),
    )


PROBLEMS: dict[str, Callable[[Robot], PlanningProblem]] = {
    "argos-step": argos_step,
    "right-palm": right_palm,
    "carry": carry,
    "closed-chain": closed_chain,
}
VARIANTS: dict[str, dict[str, object]] = {
    "ours": {},
    "projected": {"space": "projected"},
    "newton": {"space": "newton"},
    "unsorted": {"space": "projected", "ordering": "single_level"},
    "tangent": {"space": "tangent_bundle"},
}


def _summary(name: str, variant: str, results: list[PlanResult], seconds: list[float]) -> str:
    ok = [r for r, _ in zip(results, seconds, strict=True) if r.ok]
    times = sorted(seconds)
    search = sorted(r.stats.seconds_search for r in results)
    p90 = times[min(len(times) - 1, round(0.9 * (len(times) - 1)))]
    statuses = {s: sum(r.status == s for r in results) for s in {r.status for r in results}}
    worst = max((r.stats.worst_position_violation for r in ok), default=0.0)
    worst_o = max((r.stats.worst_orientation_violation for r in ok), default=0.0)
    return (
        f"| {name} | {variant} | {100 * len(ok) / len(results):.0f} % | "
        f"{statistics.median(times):.3f} | {p90:.3f} | {statistics.median(search):.3f} | "
        f"{statistics.median([r.stats.waypoints for r in ok] or [0]):.0f} | "
        f"{worst * 1e3:.3f} mm / {worst_o * 1e3:.3f} mrad | {statuses} |"
    )


def run(problems: list[str], variants: list[str], seeds: int, time_limit: float) -> None:
    """Plan each problem with each variant for ``seeds`` seeds and print a Markdown table."""
    robot = Robot.load("r2c6")
    print(
        "| problem | variant | success | median [s] | p90 [s] | search median [s] | "
        "waypoints | worst violation | statuses |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    medians: dict[tuple[str, str], float] = {}
    for name in problems:
        problem = PROBLEMS[name](robot)
        for variant in variants:
            results, seconds = [], []
            for seed in range(seeds):
                options = PlanningOptions(seed=seed, time_limit=time_limit, **VARIANTS[variant])  # type: ignore[arg-type]
                began = time.perf_counter()
                results.append(plan(problem, options))
                seconds.append(time.perf_counter() - began)
            medians[name, variant] = statistics.median(seconds)
            print(_summary(name, variant, results, seconds), flush=True)
    for name in problems:
        base = medians.get((name, "ours"))
        if base:
            ratios = ", ".join(
                f"{v} {medians[name, v] / base:.1f}×" for v in variants if v != "ours"
            )
            print(f"{name}: median time relative to ours: {ratios}")


def timing_comparison() -> None:
    """toppra (automatic grid, 200 grid points) against ruckig on a 30-DoF, 50-waypoint path."""
    from r2op.plan.timing import parameterize

    rng = np.random.default_rng(0)
    points = np.cumsum(rng.normal(0.0, 0.05, (50, 30)), axis=0)
    velocity, acceleration = np.full(30, 0.6), np.full(30, 1.2)
    for method in ("toppra", "ruckig"):  # warm up: imports are not timed
        parameterize(points[:3], velocity, acceleration, method=method)  # type: ignore[arg-type]
    print("| generator | compute [ms] | duration [s] | peak v / limit | peak a / limit |")
    print("|---|---|---|---|---|")
    for label, kwargs in (
        ("toppra, automatic grid", {"method": "toppra"}),
        ("toppra, 200 grid points", {"method": "toppra", "gridpoints": 200}),
        ("ruckig, rest-to-rest per segment", {"method": "ruckig"}),
    ):
        began = time.perf_counter()
        timed = parameterize(points, velocity, acceleration, **kwargs)  # type: ignore[arg-type]
        ms = (time.perf_counter() - began) * 1e3
        fd_a = np.diff(timed.x, 2, axis=0) / np.diff(timed.times)[0] ** 2
        print(
            f"| {label} | {ms:.1f} | {timed.duration:.2f} | "
            f"{np.max(np.abs(timed.xdot) / velocity):.3f} | "
            f"{np.max(np.abs(fd_a[:-1]) / acceleration):.3f} (slowdown {timed.slowdown:.3f}) |"
        )


def main() -> None:
    """Command-line entry point."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=30)
    parser.add_argument("--problems", default="argos-step,right-palm,carry")
    parser.add_argument("--variants", default="ours,newton,unsorted")
    parser.add_argument("--time-limit", type=float, default=5.0)
    parser.add_argument("--timing", action="store_true", help="compare toppra and ruckig")
    args = parser.parse_args()
    if args.timing:
        timing_comparison()
        return
    run(args.problems.split(","), args.variants.split(","), args.seeds, args.time_limit)


if __name__ == "__main__":
    main()
