"""Goal sampling: configurations that satisfy a subtask's goal stack, for a goal set.

Goals are found by projecting seeds onto the goal stack (the path stack plus the goal
constraints, sorted; Section IV-B of the r2op paper). Measured on R2 (docs/stack-notes): seeds
drawn as the start plus Gaussian noise (about 0.5 rad) on the moving joints beat seeds drawn
uniformly over the joint limits, which land on other leg solutions the planner cannot reach in
time; sampling several goals and planning to the set (OMPL ``GoalStates``) avoids rare
outliers. The first seed is the start itself, whose projection is the nearest goal. The base is
left where it starts: the projection moves it so the root's constraints hold.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from r2op.plan.projection import ProjectionResult
from r2op.plan.space import AmbientSpace
from r2op.robot.model import BASE_NQ

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
ProjectFn = Callable[[FloatArray, np.random.Generator], ProjectionResult]
CheckFn = Callable[[FloatArray], str | None]


@dataclass(frozen=True)
class GoalSampling:
    """The goals found and why the other attempts failed.

    Attributes:
        goals: goal configurations (nq,), each valid and on the goal stack.
        attempts: seeds projected.
        projections: IK iterations spent over all attempts.
        failures: count per reason (the failed level's message head, ``collision``, ...).
        last_reason: the message of the last failure, or ``None``.
        failed_levels: count per failed level index of the goal stack.
        seconds: time spent [s].
    """

    goals: tuple[FloatArray, ...]
    attempts: int
    projections: int
    failures: dict[str, int] = field(default_factory=dict)
    last_reason: str | None = None
    failed_levels: dict[int, int] = field(default_factory=dict)
    seconds: float = 0.0


def sample_goals(
    space: AmbientSpace,
    project: ProjectFn,
    check: CheckFn,
    rng: np.random.Generator,
    *,
    samples: int,
    attempts: int,
    sigma: float,
    seed_joints: IntArray,
    joint_goal: Mapping[int, float] | None = None,
    separation: float = 1e-3,
    near: float = 0.3,
) -> GoalSampling:
    """Project seeds onto the goal stack until ``samples`` distinct valid goals are found.

    Args:
        space: the subtask's ambient space (its start, bounds and moving joints).
        project: projects a seed configuration onto the goal stack.
        check: ``None`` for a valid goal configuration, else why it is not (collision,
            path stack, limits, workspace).
        rng: the only source of randomness.
        samples: goals wanted.
        attempts: seeds tried at most.
        sigma: standard deviation [rad] of the Gaussian noise on ``seed_joints``; when the
            first half of the attempts found no goal, the rest seed those joints uniformly
            within their limits instead.
        seed_joints: q indices of the joints the noise moves (the projector's joints).
        joint_goal: q index → angle [rad] set in every seed (a joint-space goal).
        separation: goals closer than this (largest coordinate difference) are duplicates.
        near: every other seed's noise is ``near × sigma``. Where the goals nearest the
            start collide, the wide seeds find the free ones; where wide seeds land in
            collision (arms folded against the torso), the near ones do. Measured on the
            CTB carry over five seeds: 14–27 seeds for 4 goals, against 10–40 (and once
            none in 40) with every seed wide or with the noise shrinking after collisions.
    """
    began = time.perf_counter()
    start = space.start
    lower = space.robot.lower[seed_joints - BASE_NQ]
    upper = space.robot.upper[seed_joints - BASE_NQ]
    reference = space.to_x(start)
    goals: list[FloatArray] = []
    failures: Counter[str] = Counter()
    levels: Counter[int] = Counter()
    last_reason = None
    iterations = 0
    tried = 0
    while tried < attempts and len(goals) < samples:
        seed = start.copy()
        if joint_goal:
            for index, value in joint_goal.items():
                seed[index] = value
        if tried and len(seed_joints):
            if not goals and tried >= attempts // 2:
                # The solutions near the start all failed (an arm whose nearby postures all
                # collide, say): restart from seeds anywhere within the joint limits.
                seed[seed_joints] = rng.uniform(lower, upper)
            else:
                scale = 1.0 if tried % 2 else near
                noise = rng.normal(0.0, sigma * scale, len(seed_joints))
                seed[seed_joints] = np.clip(seed[seed_joints] + noise, lower, upper)
        tried += 1
        result = project(seed, rng)
        iterations += result.iterations
        if not result.success:
            reason = result.reason or "projection failed"
            failures[reason.split(" still ")[0]] += 1
            if result.failed_level is not None:
                levels[result.failed_level] += 1
            last_reason = reason
            continue
        x = space.nearest_equivalent(space.to_x(result.q), reference)
        q = space.to_q(x)
        problem = check(q)
        if problem is not None:
            failures[problem] += 1
            last_reason = problem
            continue
        if any(np.max(np.abs(x - space.to_x(g))) < separation for g in goals):
            failures["duplicate"] += 1
            continue
        goals.append(q)
    return GoalSampling(
        tuple(goals),
        tried,
        iterations,
        dict(failures),
        last_reason,
        dict(levels),
        time.perf_counter() - began,
    )
