"""Projection benchmark on R2: the kernel's cost in the search, and the staged hierarchy.

Run: ``python benchmarks/projection.py [--trials N]``.

**In the search** (the planner's hot loop): the path stacks of an ARGOS stance (left foot
fixed, torso tilt held: two levels) and of a bimanual carry (both feet fixed, the left palm
held relative to the right: three levels), each bound to its subtask's ambient space
(:class:`r2op.plan.stack.BoundStack`), projected from the points a search projects: a state
on the manifold moved by Gaussian noise of 0.05 rad (one geodesic step of ``delta``) and
states drawn uniformly in the ambient box (the sampler's). The baseline, in the same process
on the same points: the same stack as one level, projected by a damped Newton loop in numpy
over :mod:`r2op.plan.constraints`' reference maths (what the planner did before the kernel).

**Staged against one level**: for each goal-type stack, N problems are built
around a known solution (the ``ready`` pose with 0.1 rad of noise; targets measured there, the
right-palm goal moved by up to 3 cm) and projected from seeds that perturb the solution's joints
by Gaussian noise σ. Each problem is solved twice in the same process, with the same seeds:

* **staged** — :meth:`Projector.project`: the global constraints as the top levels in their
  sorted order, then the relative ones added one at a time (Section IV-B of the r2op paper);
* **one level** — :meth:`Projector.solve` with every constraint in ONE level: no hierarchy,
  no incremental relatives, the same damped-least-squares solver and options.

Prints success rate, how often the global constraints hold at the returned configuration
(what the priority buys when a lower constraint cannot be met: ``ctb-unreach`` asks the left
palm to be 1.5 m from the right one), median and 90th-percentile wall time [ms], mean
iterations and restarts.
Results: docs/performance.md.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from r2op.plan.constraints import BoundConstraint, FrameRef, PoseConstraint, PositionVolume
from r2op.plan.projection import ProjectionOptions, ProjectionResult, Projector
from r2op.plan.space import AmbientSpace
from r2op.plan.stack import BoundStack
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import BASE_NQ, Robot

sys.path.insert(0, str(Path(__file__).resolve().parent))
from planning import argos as argos_gimbal
from planning import bimanual_hold, fixed

LF, RF = "r2/left_leg/gripper/tip", "r2/right_leg/gripper/tip"
LP, RP, WAIST = "r2/left_palm", "r2/right_palm", "r2/waist_center"
Stack = tuple[list[PoseConstraint], list[PoseConstraint]]


@dataclass(frozen=True)
class Problem:
    """One projection problem: a seed and a sorted stack (globals, relatives)."""

    seed: np.ndarray
    globals_: list[PoseConstraint]
    relatives: list[PoseConstraint]


def _palm_goal(kin: Kinematics, rng: np.random.Generator) -> PoseConstraint:
    """The right palm to a 2 cm box (0.05 rad) up to 3 cm from where it is."""
    target = kin.pose(RP).copy()
    target[:3, 3] += rng.uniform(-0.03, 0.03, 3)
    return PoseConstraint(
        "right palm goal",
        FrameRef(RP),
        FrameRef.world(),
        target,
        PositionVolume.of_box((0.02, 0.02, 0.02)),
        np.full(3, 0.05),
    )


def ctb(kin: Kinematics, rng: np.random.Generator) -> Stack:
    """Bimanual CTB goal: both feet fixed, right palm goal, left palm held relative to it."""
    hold = PoseConstraint(
        "hold ctb",
        FrameRef(LP),
        FrameRef(RP),
        kin.pose(LP, RP),
        PositionVolume.of_sphere(0.005),
        np.full(3, 0.01),
    )
    return [fixed(kin, LF), fixed(kin, RF), _palm_goal(kin, rng)], [hold]


def ctb_unreachable(kin: Kinematics, rng: np.random.Generator) -> Stack:
    """The CTB stack with the left palm asked to sit 3 m from the right one: beyond the
    reach of both arms together (about 2 m), so infeasible."""
    globals_, (hold,) = ctb(kin, rng)
    target = hold.target.copy()
    target[:3, 3] += [0.0, 3.0, 0.0]
    return globals_, [
        PoseConstraint("hold ctb (3 m)", hold.frame, hold.base, target, hold.position)
    ]


def argos(kin: Kinematics, rng: np.random.Generator) -> Stack:
    """ARGOS: left foot fixed, right palm goal, torso roll/pitch held relative to the foot."""
    gimbal = PoseConstraint(
        "argos",
        FrameRef(WAIST),
        FrameRef(LF),
        kin.pose(WAIST, LF),
        None,
        np.array([0.005, 0.005, np.inf]),
    )
    return [fixed(kin, LF), _palm_goal(kin, rng)], [gimbal]


def problems(
    robot: Robot,
    make: Callable[[Kinematics, np.random.Generator], Stack],
    sigma: float,
    trials: int,
    seed: int,
) -> list[Problem]:
    """``trials`` problems of one stack kind, seeds perturbed by σ [rad] on every joint."""
    rng = np.random.default_rng(seed)
    kin = Kinematics(robot)
    out = []
    joints = slice(BASE_NQ, None)
    for _ in range(trials):
        solution = robot.configuration(pose="ready")
        noise = rng.normal(0.0, 0.1, len(robot.joint_names))
        solution[joints] = np.clip(solution[joints] + noise, robot.lower, robot.upper)
        kin.update(solution)
        globals_, relatives = make(kin, rng)
        q0 = solution.copy()
        noise = rng.normal(0.0, sigma, len(robot.joint_names))
        q0[joints] = np.clip(solution[joints] + noise, robot.lower, robot.upper)
        out.append(Problem(q0, globals_, relatives))
    return out


def measure(
    projector: Projector, cases: list[Problem], staged: bool
) -> tuple[list[ProjectionResult], list[float]]:
    """Solve every case; results and wall times [ms]."""
    results, times = [], []
    rng = np.random.default_rng(0)
    for case in cases:
        start = time.perf_counter()
        if staged:
            result = projector.project(case.seed, case.globals_, case.relatives, rng)
        else:
            result = projector.solve(case.seed, [[*case.globals_, *case.relatives]], rng)
        times.append((time.perf_counter() - start) * 1e3)
        if result.success:
            assert projector.satisfies(result.q, [*case.globals_, *case.relatives])
        results.append(result)
    return results, times


def globals_held(
    projector: Projector, cases: list[Problem], results: list[ProjectionResult]
) -> float:
    """Percentage of results whose configuration satisfies every global constraint."""
    held = sum(projector.satisfies(r.q, c.globals_) for c, r in zip(cases, results, strict=True))
    return 100.0 * held / len(cases)


def _numpy_project(
    robot: Robot, space: AmbientSpace, stack: list[PoseConstraint], x: np.ndarray
) -> tuple[bool, np.ndarray]:
    """The baseline: damped Newton on the stacked residual, reference maths in numpy."""
    kin = Kinematics(robot)
    bound = [BoundConstraint(robot, c) for c in stack]
    for _ in range(60):
        q = space.to_q(x)
        kin.update_jacobians(q)
        evaluations = [b.evaluate(kin) for b in bound]
        if all(
            e.position_violation <= 1e-5 and e.orientation_violation <= 1e-5 for e in evaluations
        ):
            return True, x
        error = np.concatenate([e.error for e in evaluations])
        jac = np.vstack([e.jacobian for e in evaluations if e.jacobian is not None])
        jac = jac[:, space.velocity_columns] @ space.ambient_jacobian(x)
        step = jac.T @ np.linalg.solve(jac @ jac.T + 1e-6 * np.eye(len(error)), error)
        peak = float(np.max(np.abs(step)))
        x = np.clip(x + step * min(1.0, 0.5 / peak), space.lower, space.upper)
    return False, x


def search_rows(robot: Robot, trials: int) -> None:
    """The kernel's projection where the search makes it, against the numpy baseline."""
    start = robot.configuration(pose="ready")
    kin = Kinematics(robot)
    kin.update(start)
    gimbal = argos_gimbal(kin)
    hold = bimanual_hold(kin)
    cases = {
        "ARGOS stance (2 levels)": (
            robot.group("left_leg") + robot.group("torso"),
            True,
            [fixed(kin, LF)],
            [gimbal],
        ),
        "bimanual carry (3 levels)": (
            robot.group("upper_body"),
            False,
            [fixed(kin, LF), fixed(kin, RF)],
            [hold],
        ),
    }
    print(f"\nprojection in the search, {trials} points per row (median and p90 [ms])")
    header = f"{'path stack':<26} {'from':<9} {'kernel':>16} {'numpy baseline':>16} {'ratio':>6}"
    print(header)
    print("-" * len(header))
    rng = np.random.default_rng(5)
    for name, (joints, floating, globals_, relatives) in cases.items():
        space = AmbientSpace(robot, start, joints, floating)
        stack = BoundStack(space, globals_, relatives, ProjectionOptions())
        x0 = space.to_x(start)
        joint = slice(space.offset, space.dimension)
        near = [
            x0 + np.r_[np.zeros(space.offset), rng.normal(0, 0.05, space.dimension - space.offset)]
            for _ in range(trials)
        ]
        far = []
        for _ in range(trials):
            x = x0.copy()
            x[joint] = rng.uniform(space.lower[joint], space.upper[joint])
            far.append(x)
        for label, points in (("near", near), ("uniform", far)):
            points = [np.clip(p, space.lower, space.upper) for p in points]
            mine, theirs, ok_mine, ok_theirs = [], [], 0, 0
            for x in points:
                began = time.perf_counter()
                ok_mine += stack.project(x, rng).success
                mine.append((time.perf_counter() - began) * 1e3)
            for x in points[: max(trials // 4, 10)]:
                began = time.perf_counter()
                ok_theirs += _numpy_project(robot, space, [*globals_, *relatives], x)[0]
                theirs.append((time.perf_counter() - began) * 1e3)
            a, b = statistics.median(mine), statistics.median(theirs)
            success = f"{100 * ok_mine / len(mine):.0f} % / {100 * ok_theirs / len(theirs):.0f} %"
            print(
                f"{name:<26} {label:<9} {a:>7.3f} / {np.percentile(mine, 90):>6.3f} "
                f"{b:>7.2f} / {np.percentile(theirs, 90):>6.2f} {a / b:>6.3f}   success {success}"
            )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=200)
    args = parser.parse_args()
    robot = Robot.load("r2c6")
    search_rows(robot, max(args.trials, 100) * 5)
    projector = Projector.for_group(robot, "whole_body")
    warm = problems(robot, ctb, 0.1, 5, seed=99)
    measure(projector, warm, staged=True)

    header = (
        f"{'stack':<11} {'σ rad':>5}  {'solver':<9} {'success %':>9} {'globals %':>9} "
        f"{'median ms':>9} {'p90 ms':>7} {'mean it':>7} {'restarts':>8}"
    )
    print(f"R2C6 whole body + floating base (35 DoF), {args.trials} trials per row")
    print(header)
    print("-" * len(header))
    rows = [("ctb", ctb, s) for s in (0.1, 0.3, 0.5)] + [("argos", argos, s) for s in (0.1, 0.3)]
    rows.append(("ctb-unreach", ctb_unreachable, 0.1))
    for name, make, sigma in rows:
        trials = args.trials if make is not ctb_unreachable else max(args.trials // 10, 5)
        cases = problems(robot, make, sigma, trials, seed=int(sigma * 100))
        for solver, staged in (("staged", True), ("one level", False)):
            results, times = measure(projector, cases, staged)
            success = 100.0 * sum(r.success for r in results) / len(results)
            iterations = statistics.fmean(r.iterations for r in results)
            restarts = statistics.fmean(r.restarts for r in results)
            held = globals_held(projector, cases, results)
            print(
                f"{name:<11} {sigma:>5.1f}  {solver:<9} {success:>9.1f} {held:>9.1f} "
                f"{statistics.median(times):>9.2f} {np.percentile(times, 90):>7.2f} "
                f"{iterations:>7.1f} {restarts:>8.2f}"
            )


if __name__ == "__main__":
    main()
