"""Goal sampling: configurations that satisfy a subtask's goal stack, for a goal set.

Goals are found by projecting seeds onto the goal stack (the path stack plus the goal
constraints, sorted; Section IV-B of the r2op paper), in the subtask's ambient coordinates.
The seeds mix local and global search:

* the start itself first (its projection is the nearest goal);
* then, in turn, the start plus Gaussian noise of ``near × sigma`` and of ``sigma`` on the
  moving joints (near goals are cheap to reach; measured on R2's CTB carry, where the goals
  nearest the start collide, the wide seeds find free ones), and a *global restart*: joints
  drawn uniformly within their limits (a reach far from the start, where every posture near
  the start stalls against a limit);
* after a solution that collides, a seed near that solution (another posture of the same
  reach is often free).

A goal found is then *centred* when it can be: projected again, locally, onto the goal
stack with its goal volumes inset (:meth:`PoseConstraint.inset`), and kept there when that
point is valid too. A projection stops as soon as a row is inside its bound, so a goal
otherwise ends on the edge of its tolerance, leaving nothing for what execution adds (the
gimbal's drift, the stance leg's sag, tracking lag): on R2's CTB grasp the palm ended 8.7–10°
from the strap against the gripper's 8.6° capture, with a per-axis tolerance of 0.15 rad.

Each projection is bounded by the projector's box-saturated steps (joint limits, workspace),
so seeds anywhere in the limits converge without stalling at a bound. Sampling stops when
``samples`` distinct valid goals are found or ``attempts`` seeds were tried; the goals are
returned nearest the start first (the search plans to the set, OMPL ``GoalStates``). Failures
are counted by reason, with the closest approach to the goal stack per level and the
colliding pairs hit most often, so a failure says what blocked it.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from r2op.plan.space import AmbientSpace
from r2op.plan.stack import StackProjection

FloatArray = npt.NDArray[np.float64]
ProjectFn = Callable[[FloatArray, np.random.Generator], StackProjection]
CheckFn = Callable[[FloatArray], str | None]
LevelsFn = Callable[[FloatArray], Sequence[tuple[float, float]]]
PairsFn = Callable[[FloatArray], Sequence[tuple[str, str]]]
SEED_KINDS = ("near", "wide", "uniform")
"""The seed kinds after the start, in turn (see the module docstring)."""
MAX_PAIR_REPORTS = 12
"""Colliding solutions whose pairs are listed (each costs a full contact query, ~1 ms)."""


@dataclass(frozen=True)
class GoalSampling:
    """The goals found and why the other attempts failed.

    Attributes:
        goals: goal points (ambient coordinates), each valid and on the goal stack, nearest
            the start first.
        attempts: seeds projected.
        projections: IK iterations spent over all attempts.
        failures: count per reason (the failed level's message head, ``collision``, ...).
        last_reason: the message of the last failure, or ``None``.
        failed_levels: count per failed level index of the goal stack.
        closest: per level, the (position [m], orientation [rad]) violation of the failed
            projection that came closest (compared level by level in priority order); empty
            when no projection failed.
        pairs: colliding body pairs of the colliding solutions, with counts.
        centred: goals moved inside the inset goal volumes.
        seconds: time spent [s].
    """

    goals: tuple[FloatArray, ...]
    attempts: int
    projections: int
    failures: dict[str, int] = field(default_factory=dict)
    last_reason: str | None = None
    failed_levels: dict[int, int] = field(default_factory=dict)
    closest: tuple[tuple[float, float], ...] = ()
    pairs: dict[tuple[str, str], int] = field(default_factory=dict)
    centred: int = 0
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
    seed_columns: npt.NDArray[np.int64],
    joint_goal: Mapping[int, float] | None = None,
    level_violations: LevelsFn | None = None,
    colliding_pairs: PairsFn | None = None,
    separation: float = 1e-3,
    near: float = 0.3,
    centre: ProjectFn | None = None,
) -> GoalSampling:
    """Project seeds onto the goal stack until ``samples`` distinct valid goals are found.

    Args:
        space: the subtask's ambient space (its start, bounds and moving joints).
        project: projects an ambient point onto the goal stack.
        check: ``None`` for a valid goal point, else why it is not (collision, path stack).
        rng: the only source of randomness.
        samples: goals wanted.
        attempts: seeds tried at most.
        sigma: standard deviation [rad] of the wide Gaussian seeds about the start.
        seed_columns: the ambient columns the seeds vary (joints without a joint goal).
        joint_goal: ambient column → value [rad] set in every seed (a joint-space goal).
        level_violations: per goal-stack level, the violation at a point (for ``closest``).
        colliding_pairs: the colliding body pairs at a point (for ``pairs``).
        separation: goals closer than this (largest coordinate difference) are duplicates.
        near: the near seeds' noise is ``near × sigma``.
        centre: projects a goal point locally onto the goal stack with inset goal volumes
            (``None``: goals are kept where the projection leaves them).
    """
    began = time.perf_counter()
    reference = space.to_x(space.start)
    lower, upper = space.lower[seed_columns], space.upper[seed_columns]
    goals: list[FloatArray] = []
    failures: Counter[str] = Counter()
    levels: Counter[int] = Counter()
    pairs: Counter[tuple[str, str]] = Counter()
    closest: tuple[tuple[float, float], ...] = ()
    closest_rank: tuple[float, ...] | None = None
    last_reason = None
    iterations = 0
    tried = 0
    moved = 0  # goals centred
    colliding: list[FloatArray] = []  # solutions whose pairs a failure reports
    collided: FloatArray | None = None  # a colliding solution to seed near, once
    turn = 0  # position in the cycle of seed kinds
    while tried < attempts and len(goals) < samples:
        seed = reference.copy()
        reseeded = False
        if tried and len(seed_columns):
            if collided is not None:
                reseeded = True
                noise = rng.normal(0.0, near * sigma, len(seed_columns))
                seed = collided.copy()
                seed[seed_columns] = np.clip(collided[seed_columns] + noise, lower, upper)
                collided = None
            else:
                kind = SEED_KINDS[turn % len(SEED_KINDS)]
                turn += 1
                if kind == "uniform":
                    seed[seed_columns] = rng.uniform(lower, upper)
                else:
                    scale = sigma * (near if kind == "near" else 1.0)
                    noise = rng.normal(0.0, scale, len(seed_columns))
                    seed[seed_columns] = np.clip(seed[seed_columns] + noise, lower, upper)
        for column, value in (joint_goal or {}).items():
            seed[column] = value
        tried += 1
        result = project(seed, rng)
        iterations += result.iterations
        if not result.success:
            reason = result.reason or "projection failed"
            failures[reason.split(" still ")[0]] += 1
            if result.failed_level is not None:
                levels[result.failed_level] += 1
            last_reason = reason
            if level_violations is not None:
                at = tuple(level_violations(result.x))
                rank = tuple(p + o for p, o in at)
                if closest_rank is None or rank < closest_rank:
                    closest, closest_rank = at, rank
            continue
        x = space.nearest_equivalent(result.x, reference)
        problem = check(x)
        if problem is not None:
            failures[problem] += 1
            last_reason = problem
            if problem == "collision":
                collided = None if reseeded else x
                if len(colliding) < MAX_PAIR_REPORTS:
                    colliding.append(x)
            continue
        if centre is not None:
            centred = centre(x, rng)
            iterations += centred.iterations
            if centred.success and centred.iterations:
                inner = space.nearest_equivalent(centred.x, reference)
                if check(inner) is None:
                    x = inner
                    moved += 1
        if any(np.max(np.abs(x - g)) < separation for g in goals):
            failures["duplicate"] += 1
            continue
        goals.append(x)
    if not goals and colliding_pairs is not None:  # only a failure needs the pairs
        for x in colliding:
            pairs.update(colliding_pairs(x))
    scales = space.scales(1.0, 1.0)
    goals.sort(key=lambda g: float(np.max(np.abs(g - reference) / scales)))
    return GoalSampling(
        tuple(goals),
        tried,
        iterations,
        dict(failures),
        last_reason,
        dict(levels),
        closest,
        dict(pairs),
        moved,
        time.perf_counter() - began,
    )
