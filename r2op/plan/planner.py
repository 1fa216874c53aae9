"""The subtask planner: start check, goal sampling, constrained search, finishing.

Section IV-C of the r2op paper. A subtask is a start configuration, a sorted *path stack*
(constraints every waypoint satisfies) and a sorted *goal stack* (the path stack plus the goal
constraints). :func:`plan` runs four steps, each returning its result or a failure:

1. **start** — checks the start against the limits, the workspace, the path stack (a
   violation within ``start_tolerance`` is removed by projecting the start: a tiny first
   move; beyond it the status is ``start_invalid``) and collisions (naming the pairs);
2. **goals** — samples goal configurations by projecting local and global seeds onto the goal
   stack (:mod:`r2op.plan.goals`);
3. **search** — RRTConnect over one of OMPL's constrained state spaces: the CBiRRT2 planner
   of Berenson, Srinivasa & Kuffner (2011) as OMPL's constrained planning framework
   (Kingston, Moll & Kavraki 2018) realises it (:mod:`r2op.plan.ompl_bridge`). When every
   path constraint the subtask moves is *tight* (a volume within ``EQUALITY_POSITION`` and
   tolerances within ``EQUALITY_ORIENTATION``: fixed links, ARGOS, a gripper held level) it is
   planned as the equation "stay as at the start" in the tangent-bundle space (measured 6–10×
   faster on such manifolds, docs/performance.md); otherwise the projected space calls r2op's
   sorted hierarchical projection;
4. **finish** — shortcuts, densifies, times and checks the path (:mod:`r2op.plan.finish`);
   a path whose densification or samples fail is searched again (``searches_after_gaps``).

The ambient coordinates are :class:`r2op.plan.space.AmbientSpace`'s; constraints are
evaluated by the compiled kernel (:mod:`r2op.plan.stack`). The work is bounded by counts
(goal attempts, search iterations, refinements), so a plan depends only on the problem and its
seed — not on how busy the machine is, nor on what ran before in the process: numpy's
generator and OMPL's are seeded from ``seed`` for every plan. ``time_limit`` is a safety net
on the search that the result reports when it fires. Infeasible problems return a status with
a message, details and, where one helps, a hint; they never raise.
"""

from __future__ import annotations

import math
import time
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
import numpy.typing as npt

from r2op.plan import ompl_bridge
from r2op.plan.constraints import BoundConstraint, PoseConstraint, PositionVolume
from r2op.plan.finish import Finished, FinishOptions, finish
from r2op.plan.goals import GoalSampling, sample_goals
from r2op.plan.ompl_bridge import SpaceKind
from r2op.plan.projection import ProjectionOptions
from r2op.plan.space import AmbientSpace
from r2op.plan.stack import BoundStack, Ordering
from r2op.plan.timing import TimingMethod
from r2op.plan.trajectory import Trajectory
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot

if TYPE_CHECKING:
    from r2op.robot.collision import Contact

FloatArray = npt.NDArray[np.float64]
Status = Literal["ok", "start_invalid", "no_goal", "timeout", "failed"]
PlannerSpace = Literal["auto", "projected", "newton", "tangent_bundle", "atlas"]

EQUALITY_POSITION = 0.01
"""A path constraint whose position volume is within this [m] of its centre (sphere radius,
box half-edge) is *tight*: it can be planned as the equation "stay as at the start"."""
EQUALITY_ORIENTATION = 0.01
"""The same [rad] for each bounded orientation axis."""


@dataclass(frozen=True)
class PlanningProblem:
    """One subtask.

    Attributes:
        robot: the robot.
        start: the start configuration (nq,).
        joints: the moving joints; the others stay as in ``start``.
        floating_base: the base moves (a held gripper roots the robot).
        path_globals, path_relatives: the sorted path stack.
        goal_globals, goal_relatives: the sorted goal stack (path stack + goal constraints).
        joint_goal: joint angles [rad] the goal must have, instead of or besides pose goals.
        is_valid: collision check of a configuration (ACM, attached objects); ``None`` = none.
        collisions: the same check of many configurations (N × nq → N verdicts, True = in
            collision), for the trajectory samples; ``None`` = ``is_valid`` one at a time.
        contacts: the pairs in contact at a configuration, deepest first (for diagnostics).
        workspace: base position bounds (lower, upper) in the world [m].
        name: the subtask, for messages.
    """

    robot: Robot
    start: FloatArray
    joints: tuple[str, ...]
    floating_base: bool
    path_globals: tuple[PoseConstraint, ...] = ()
    path_relatives: tuple[PoseConstraint, ...] = ()
    goal_globals: tuple[PoseConstraint, ...] = ()
    goal_relatives: tuple[PoseConstraint, ...] = ()
    joint_goal: Mapping[str, float] | None = None
    is_valid: Callable[[FloatArray], bool] | None = None
    collisions: Callable[[FloatArray], npt.NDArray[np.bool_]] | None = None
    contacts: Callable[[FloatArray], Sequence[Contact]] | None = None
    workspace: tuple[FloatArray, FloatArray] | None = None
    name: str = ""


@dataclass(frozen=True)
class PlanningOptions:
    """Options of :func:`plan`.

    Attributes:
        time_limit: safety net on the search [s]: it stops a search that its iteration
            budget did not (the result says so). Work is bounded by the counts below.
        seed: seeds numpy's generator and OMPL's, for this plan alone.
        goal_samples: goal configurations planned to (a goal set).
        goal_attempts: seeds projected at most to find them.
        goal_sigma: standard deviation [rad] of the wide goal seeds about the start.
        goal_restarts: random restarts of one goal seed's projection; few, since the next
            seed is itself a fresh start.
        goal_inset: each goal found is moved, where it can be, inside its goal volumes
            inset to this fraction of their size (1 = left where the projection ends, on
            the edge of a tolerance; :mod:`r2op.plan.goals`).
        search_iterations: RRTConnect iterations of one search at most (its budget).
        searches_after_gaps: searches run again when a found path cannot be densified or
            timed (the search checks its edges every ``delta``; the densification and the
            timed samples are finer and may collide where it did not).
        delta: step of OMPL's discrete geodesic, also the edge check resolution [rad, m].
        range: longest tree extension of RRTConnect in ambient units (0 = OMPL's default,
            a fifth of the space's extent).
        intermediate_states: keep the states along each extension in the trees.
        resolution: largest joint / base-rotation change between final waypoints [rad].
        base_resolution: largest base translation between final waypoints [m].
        shortcut_attempts: connections tried by shortcutting (0 = none).
        detour_attempts: random shortcuts tried when the densified path is still a detour
            (longer than 1.3 × the straight distance between its ends; 0 = none).
        controller_rate: sampling rate of the trajectory [Hz].
        sample_spacing: every trajectory sample is within this joint / base-rotation
            change [rad] of one checked for collisions (half ``resolution``: the spline
            passes through the checked waypoints, so the checks fall between them; 0 =
            every sample). All samples are checked against the path stack.
        projection: options of the projections (path and goal stacks).
        start_tolerance: start violations (m, rad) removed by a tiny projected first move.
        check_tolerance: violations (m, rad) of the path stack tolerated on the samples.
        max_refinements: rounds of local refinement when samples fail the check.
        timing: ``toppra`` or ``ruckig``.
        gridpoints: toppra grid points (``None`` = automatic).
        base_velocity: base limits (linear [m/s], angular [rad/s]).
        base_acceleration: base limits (linear [m/s²], angular [rad/s²]).
        space: the constrained state space: ``auto`` (tight path stacks as equations in the
            tangent bundle, others projected), ``projected`` (ours), or for comparison
            ``newton`` (OMPL's projection on one stacked constraint), ``tangent_bundle`` /
            ``atlas`` (the path stack as equations at its start values).
        ordering: ``sorted`` (the paper's) or ``single_level`` (ablation: one level, reversed).
        clearance: scene objects are grown by this [m] while a motion is planned (not while
            what was executed is checked), so that a path does not graze them: the sample
            checks leave gaps, and execution strays from the plan (a mesh checked by its
            triangles has no inside to grow and is checked as it is). Waived for a motion
            whose start is within it, or that cannot be planned with it: that motion is then
            planned again without it, up to twice the work; ``detail["clearance_waived"]``
            says why (:class:`r2op.plan.operation.SubtaskPlanner`).
    """

    time_limit: float = 30.0
    seed: int = 0
    goal_samples: int = 4
    goal_attempts: int = 120
    goal_sigma: float = 0.5
    goal_restarts: int = 1
    goal_inset: float = 0.5
    search_iterations: int = 20_000
    searches_after_gaps: int = 2
    delta: float = 0.05
    range: float = 0.0
    intermediate_states: bool = False
    resolution: float = 0.02
    base_resolution: float = 0.005
    shortcut_attempts: int = 12
    detour_attempts: int = 30
    controller_rate: float = 500.0
    sample_spacing: float = 0.01
    projection: ProjectionOptions = field(default_factory=ProjectionOptions)
    start_tolerance: tuple[float, float] = (1e-3, 1e-3)
    check_tolerance: tuple[float, float] = (1e-4, 1e-4)
    max_refinements: int = 3
    timing: TimingMethod = "toppra"
    gridpoints: int | None = None
    base_velocity: tuple[float, float] = (0.25, 0.5)
    base_acceleration: tuple[float, float] = (0.5, 1.0)
    space: PlannerSpace = "auto"
    ordering: Ordering = "sorted"
    clearance: float = 0.002


@dataclass(frozen=True)
class PlanStats:
    """Where the time went and what the plan looks like.

    Attributes:
        seconds_total, seconds_goals, seconds_search, seconds_densification, seconds_timing:
            wall time [s] of the whole plan and of its steps (densification includes
            shortcutting; timing includes the sample checks and refinements).
        tree_states: vertices of the search trees.
        search_iterations: RRTConnect iterations over the searches.
        projections: projections onto the path stack during the search.
        goals: goal configurations sampled.
        goal_attempts: goal seeds projected.
        goals_centred: goals moved inside their inset volumes (``goal_inset``).
        search_waypoints: waypoints of the search's path.
        waypoints: final waypoints.
        path_length: Euclidean length of the final waypoints in ambient coordinates.
        worst_position_violation, worst_orientation_violation: largest path-stack
            violation over the trajectory samples [m], [rad].
        samples_checked: trajectory samples checked against the path stack.
        collision_checks: trajectory samples checked for collisions.
        refinements: refinement rounds after failed sample checks.
        duration: trajectory duration [s].
        space: the constrained state space searched.
    """

    seconds_total: float = 0.0
    seconds_goals: float = 0.0
    seconds_search: float = 0.0
    seconds_densification: float = 0.0
    seconds_timing: float = 0.0
    tree_states: int = 0
    search_iterations: int = 0
    projections: int = 0
    goals: int = 0
    goal_attempts: int = 0
    goals_centred: int = 0
    search_waypoints: int = 0
    waypoints: int = 0
    path_length: float = 0.0
    worst_position_violation: float = 0.0
    worst_orientation_violation: float = 0.0
    samples_checked: int = 0
    collision_checks: int = 0
    refinements: int = 0
    duration: float = 0.0
    space: str = ""


@dataclass(frozen=True)
class PlanResult:
    """The outcome of :func:`plan`.

    Attributes:
        status: ``ok``, ``start_invalid``, ``no_goal``, ``timeout`` or ``failed``.
        trajectory: the timed trajectory at the controller rate (``ok`` only).
        waypoints: the final waypoints (n × nq); empty when not ``ok``.
        stats: timings and sizes.
        message: what went wrong, for people.
        detail: machine-readable particulars (violations, failed levels, tree sizes).
        hint: what the user could change, when the planner can tell.
    """

    status: Status
    trajectory: Trajectory | None
    waypoints: FloatArray
    stats: PlanStats
    message: str | None = None
    detail: dict[str, Any] = field(default_factory=dict)
    hint: str | None = None

    @property
    def ok(self) -> bool:
        """True when a trajectory was planned."""
        return self.status == "ok"


# --------------------------------------------------------------------------- the subtask


@dataclass
class _Subtask:
    """A problem bound to its ambient space and stacks: what every step works with."""

    problem: PlanningProblem
    options: PlanningOptions
    space: AmbientSpace
    rng: np.random.Generator
    began: float
    checked: BoundStack  # the whole path stack, as written
    sampled: BoundStack  # the path constraints the moving coordinates change, as written
    kind: SpaceKind = "projected"
    path: BoundStack | None = None  # what the search holds (equations in an equality space)
    start: FloatArray = field(default_factory=lambda: np.zeros(0))  # ambient, maybe projected
    start_projected: bool = False
    detail: dict[str, Any] = field(default_factory=dict)
    allowance: tuple[float, float] = (0.0, 0.0)
    at_start: tuple[float, float] = (0.0, 0.0)
    stats: dict[str, Any] = field(default_factory=dict)

    @property
    def tolerance(self) -> tuple[float, float]:
        projection = self.options.projection
        return projection.position_tolerance, projection.orientation_tolerance

    @property
    def equality(self) -> bool:
        return self.kind in ("tangent_bundle", "atlas")

    def valid_q(self, q: FloatArray) -> bool:
        return self.problem.is_valid is None or bool(self.problem.is_valid(q))

    def result(
        self, status: Status, message: str | None, hint: str | None = None, **detail: Any
    ) -> PlanResult:
        """A failure (or, with ``status`` ok, nothing planned) with the stats so far."""
        stats = PlanStats(
            seconds_total=time.perf_counter() - self.began, space=self.kind, **self.stats
        )
        return PlanResult(
            status,
            None,
            np.zeros((0, self.problem.robot.nq)),
            stats,
            message,
            {**self.detail, **detail},
            hint,
        )


def plan(problem: PlanningProblem, options: PlanningOptions | None = None) -> PlanResult:
    """Plan one subtask (see the module docstring).

    Raises:
        ValueError: for a malformed problem (wrong start size, unknown joints); infeasible
            problems are reported in the result's status instead.
    """
    options = options or PlanningOptions()
    subtask = _bind(problem, options)
    failure = _check_start(subtask)
    if failure is not None:
        return failure
    goals = _sample_goals(subtask)
    if isinstance(goals, PlanResult):
        return goals
    return _search(subtask, goals)


def _bind(problem: PlanningProblem, options: PlanningOptions) -> _Subtask:
    robot = problem.robot
    began = time.perf_counter()
    space = AmbientSpace(
        robot, problem.start, problem.joints, problem.floating_base, problem.workspace
    )
    changing_g = _affected(robot, problem.path_globals, space)
    changing_r = _affected(robot, problem.path_relatives, space)
    projection = options.projection
    return _Subtask(
        problem=problem,
        options=options,
        space=space,
        rng=np.random.default_rng(options.seed),
        began=began,
        checked=BoundStack(space, problem.path_globals, problem.path_relatives, projection),
        sampled=BoundStack(space, changing_g, changing_r, projection, options.ordering),
    )


# --------------------------------------------------------------------------- 1. the start


def _check_start(subtask: _Subtask) -> PlanResult | None:
    """Check the start; project a slightly violating one. ``None`` when the start is fine."""
    problem, options, space = subtask.problem, subtask.options, subtask.space
    robot = problem.robot
    start_q = np.array(space.start)
    limits = _limit_message(robot, start_q)
    if limits is not None:
        return subtask.result("start_invalid", f"start: {limits}", limits=limits)
    x_start = space.to_x(start_q)
    if not space.contains(x_start):
        return subtask.result(
            "start_invalid", "start base position is outside the workspace", workspace=True
        )
    violations = subtask.checked.violations(x_start)
    worst_name, worst_p, worst_o = max(
        violations, key=lambda item: max(item[1], item[2]), default=("", 0.0, 0.0)
    )
    subtask.detail["start_violations"] = {n: (p, o) for n, p, o in violations if p > 0 or o > 0}
    subtask.allowance = (
        max(options.check_tolerance[0], worst_p),
        max(options.check_tolerance[1], worst_o),
    )
    tolerance = subtask.tolerance
    changing = subtask.sampled
    if worst_p > tolerance[0] or worst_o > tolerance[1]:
        if worst_p > options.start_tolerance[0] or worst_o > options.start_tolerance[1]:
            amount = f"{worst_p:.3g} m" if worst_p >= worst_o else f"{worst_o:.3g} rad"
            return subtask.result(
                "start_invalid",
                f"start violates path constraint '{worst_name}' by {amount}",
                constraint=worst_name,
                position=worst_p,
                orientation=worst_o,
            )
        projected = changing.project(x_start, subtask.rng)
        if not projected.success:
            return subtask.result(
                "start_invalid",
                f"start cannot be projected onto the path stack: {projected.reason}",
            )
        subtask.detail["start_projected"] = float(np.max(np.abs(projected.x - x_start)))
        subtask.start_projected = True
        x_start = projected.x
    if not subtask.valid_q(start_q):
        message, hint, pairs = _collision_report(subtask, start_q, "start")
        return subtask.result("start_invalid", message, hint, collisions=pairs)
    subtask.start = x_start
    subtask.at_start = subtask.checked.worst(x_start)
    kind = _space_kind(options.space, changing)
    subtask.kind = kind
    if kind in ("tangent_bundle", "atlas"):
        at = Kinematics(robot)
        at.update(space.to_q(x_start))
        changing = BoundStack(
            space,
            [_as_equality(c, at) for c in changing.globals_],
            [_as_equality(c, at) for c in changing.relatives],
            options.projection,
            options.ordering,
        )
    subtask.path = changing
    return None


def _space_kind(requested: PlannerSpace, path: BoundStack) -> SpaceKind:
    """The space to search: with no constraint the moving coordinates change, the plain one."""
    if not path.rows:
        return "projected"
    if requested == "auto":
        return "tangent_bundle" if all(_tight(c) for c in path.constraints) else "projected"
    return requested


def _tight(constraint: PoseConstraint) -> bool:
    """Whether ``constraint`` bounds its frame so closely that "stay as at the start" (on the
    axes it bounds) is a sound way to plan it: the start satisfies it, so do all states that
    keep the start's values."""
    volume = constraint.position
    if volume is not None:
        if volume.kind == "sphere":
            assert volume.radius is not None
            if volume.radius > EQUALITY_POSITION:
                return False
        elif volume.kind == "box":
            assert volume.box is not None
            if max(volume.box) > 2 * EQUALITY_POSITION:
                return False
        else:
            return False
    if constraint.orientation is not None:
        tolerance = np.asarray(constraint.orientation)
        bounded = tolerance[np.isfinite(tolerance) & (tolerance < math.pi)]
        if np.any(bounded > EQUALITY_ORIENTATION):
            return False
    return volume is not None or constraint.orientation is not None


def _as_equality(constraint: PoseConstraint, kin: Kinematics) -> PoseConstraint:
    """``constraint`` as the equation "stay as at ``kin``'s state" on the rows it bounds: its
    target moved to the frame's pose there, its volume shrunk to that point."""
    rotation, position = BoundConstraint(kin.robot, constraint).relative_pose(kin)
    here = np.eye(4)
    here[:3, :3], here[:3, 3] = rotation, position
    volume = None if constraint.position is None else PositionVolume.of_sphere(0.0)
    orientation = None
    if constraint.orientation is not None:
        tol = np.asarray(constraint.orientation)
        orientation = np.where(np.isfinite(tol) & (tol < math.pi), 0.0, np.inf)
    return PoseConstraint(
        constraint.name, constraint.frame, constraint.base, here, volume, orientation
    )


def _collision_report(
    subtask: _Subtask, q: FloatArray, what: str
) -> tuple[str, str | None, list[tuple[str, str, float]]]:
    """``what is in collision: a–b 4.8 cm, ...``, a hint with the ACM line that would allow
    the pairs, and the pairs."""
    contacts = subtask.problem.contacts
    if contacts is None:
        return f"{what} is in collision", None, []
    found = list(contacts(q))
    if not found:
        return f"{what} is in collision", None, []
    pairs = [(c.a, c.b, c.depth) for c in found]
    listed = ", ".join(f"{a}–{b} {depth * 100:.1f} cm" for a, b, depth in pairs[:6])
    more = f" and {len(pairs) - 6} more" if len(pairs) > 6 else ""
    allow = ", ".join(f"[{a}, {b}]" for a, b, _ in pairs[:6])
    hint = (
        f"if these contacts are meant (a model that overlaps there, a grasp), allow them in "
        f"the subtask: `acm: {{allow: [{allow}]}}`"
    )
    return f"{what} is in collision: {listed}{more}", hint, pairs


# --------------------------------------------------------------------------- 2. the goals


def _sample_goals(subtask: _Subtask) -> list[FloatArray] | PlanResult:
    """Goal points (nearest the start first), the start itself when it already satisfies the
    goal, or a failure that says what blocked the goals."""
    problem, options, space = subtask.problem, subtask.options, subtask.space
    robot = problem.robot
    path = subtask.path
    assert path is not None
    joint_goal = {
        space.offset + int(np.flatnonzero(space.joint_q == robot.q_index(n))[0]): float(v)
        for n, v in (problem.joint_goal or {}).items()
    }
    goal_g, goal_r = problem.goal_globals, problem.goal_relatives
    if subtask.equality:
        equations = {c.name: c for c in path.constraints}
        goal_g = tuple(equations.get(c.name, c) for c in goal_g)
        goal_r = tuple(equations.get(c.name, c) for c in goal_r)
    lower, upper = np.array(space.lower), np.array(space.upper)
    for column, value in joint_goal.items():  # the projection holds a joint goal's joints
        lower[column] = upper[column] = value
    goal_stack = BoundStack(
        space,
        goal_g,
        goal_r,
        replace(options.projection, max_restarts=options.goal_restarts),
        options.ordering,
        bounds=(lower, upper),
    )
    centre = None
    if options.goal_inset < 1.0:
        held = {c.name for c in (*problem.path_globals, *problem.path_relatives)}

        def inset(stack: Sequence[PoseConstraint]) -> tuple[PoseConstraint, ...]:
            return tuple(c if c.name in held else c.inset(options.goal_inset) for c in stack)

        local = replace(options.projection, max_restarts=0, max_kicks=0)
        inner = BoundStack(
            space, inset(goal_g), inset(goal_r), local, options.ordering, bounds=(lower, upper)
        )
        centre = inner.project
    x_start = subtask.start
    tolerance = subtask.tolerance
    if goal_stack.satisfied(x_start, tolerance) and all(
        abs(x_start[c] - v) <= 1e-9 for c, v in joint_goal.items()
    ):
        return [x_start]

    def check(x: FloatArray) -> str | None:  # the projection keeps x within the bounds
        if not subtask.checked.satisfied(x, tolerance):
            return "path stack"
        if not subtask.valid_q(space.to_q(x)):
            return "collision"
        return None

    def pairs(x: FloatArray) -> list[tuple[str, str]]:
        contacts = problem.contacts
        return [] if contacts is None else [(c.a, c.b) for c in contacts(space.to_q(x))]

    columns = np.array(
        [c for c in range(space.offset, space.dimension) if c not in joint_goal], dtype=np.int64
    )
    sampling = sample_goals(
        space,
        goal_stack.project,
        check,
        subtask.rng,
        samples=options.goal_samples,
        attempts=options.goal_attempts,
        sigma=options.goal_sigma,
        seed_columns=columns,
        joint_goal=joint_goal,
        level_violations=goal_stack.level_violations,
        colliding_pairs=pairs,
        centre=centre,
    )
    subtask.stats.update(
        seconds_goals=sampling.seconds,
        goals=len(sampling.goals),
        goal_attempts=sampling.attempts,
        goals_centred=sampling.centred,
    )
    if sampling.goals:
        return list(sampling.goals)
    message, hint = _no_goal_message(sampling, goal_stack.level_names)
    return subtask.result(
        "no_goal",
        message,
        hint,
        attempts=sampling.attempts,
        failures=sampling.failures,
        failed_levels={goal_stack.level_names[k]: n for k, n in sampling.failed_levels.items()},
        closest={goal_stack.level_names[k]: list(v) for k, v in enumerate(sampling.closest)},
        collisions={f"{a}–{b}": n for (a, b), n in sampling.pairs.items()},
        last_reason=sampling.last_reason,
    )


def _no_goal_message(sampling: GoalSampling, names: Sequence[str]) -> tuple[str, str | None]:
    """What blocked the goals: the closest approach per level, the pairs hit most often."""
    parts = [f"no goal configuration found in {sampling.attempts} attempts"]
    failed = sum(sampling.failed_levels.values())
    if failed:
        approach = ", ".join(
            f"'{names[k]}' {p:.3g} m / {o:.3g} rad"
            for k, (p, o) in enumerate(sampling.closest)
            if p > 0 or o > 0
        )
        parts.append(f"{failed} projections failed (closest approach: {approach or 'none'})")
    collided = sampling.failures.get("collision", 0)
    hint = None
    if collided:
        top = Counter(sampling.pairs).most_common(3)
        listed = ", ".join(f"{a}–{b} ×{n}" for (a, b), n in top)
        parts.append(f"{collided} solutions collided" + (f" (most often {listed})" if top else ""))
        if top:
            allow = ", ".join(f"[{a}, {b}]" for (a, b), _ in top)
            hint = (
                "if those contacts are meant, allow them in the subtask "
                f"(`acm: {{allow: [{allow}]}}`); otherwise move the goal away from them"
            )
    others = {
        k: n
        for k, n in sampling.failures.items()
        if k not in ("collision",) and not k.startswith("level ")
    }
    if others:
        parts.append(", ".join(f"{n} {k}" for k, n in sorted(others.items())))
    message = "; ".join(parts)
    if sampling.last_reason and failed and not collided:
        message += f"; last: {sampling.last_reason}"
    return message, hint


# --------------------------------------------------------------------------- 3. the search


def _search(subtask: _Subtask, goals: list[FloatArray]) -> PlanResult:
    """Search from the start to the goal set and finish the path; search again (a bounded
    number of times) when a found path cannot be finished."""
    options, space = subtask.options, subtask.space
    path = subtask.path
    assert path is not None
    x_start = subtask.start
    if len(goals) == 1 and goals[0] is x_start:  # the start satisfies the goal
        head = [space.to_x(space.start)] if subtask.start_projected else []
        return _finished(subtask, [*head, x_start], 0)
    counter = [0]
    last: list[FloatArray] = [x_start]
    tolerance = subtask.tolerance
    kind = subtask.kind
    equality = subtask.equality

    def project_x(x: FloatArray) -> bool:
        counter[0] += 1
        result = path.project(x, subtask.rng)
        if not result.success:
            return False
        x[:] = result.x
        last[0] = result.x
        return True

    def valid_x(x: FloatArray) -> bool:
        if not space.contains(x):
            return False
        if (
            kind == "projected"
            and not np.array_equal(x, last[0])
            and not path.satisfied(x, tolerance)
        ):
            return False
        return subtask.valid_q(space.to_q(x))

    def function(x: FloatArray, out: FloatArray) -> None:
        path.residual_into(x, out, equality)

    def jacobian(x: FloatArray, out: FloatArray) -> None:
        path.jacobian_into(x, out, equality)

    searched = 0.0
    iterations = 0
    result: PlanResult | None = None
    for attempt in range(1 + options.searches_after_gaps):
        remaining = options.time_limit - searched
        if result is not None and remaining <= 0.0:
            break
        try:
            found = ompl_bridge.search(
                space.lower,
                space.upper,
                x_start,
                goals,
                function=function,
                codimension=path.rows,
                is_valid=valid_x,
                options=ompl_bridge.SearchOptions(
                    iterations=options.search_iterations,
                    time_limit=remaining,
                    seed=options.seed * 1_000_003 + attempt,
                    delta=options.delta,
                    range=options.range,
                    space=kind,
                    intermediate_states=options.intermediate_states,
                ),
                project=project_x,
                jacobian=None if kind == "projected" else jacobian,
            )
        except ValueError as error:  # e.g. more equations than coordinates for OMPL's spaces
            return subtask.result("failed", f"search not possible: {error}")
        searched += found.seconds
        iterations += found.iterations
        subtask.stats.update(
            seconds_search=searched,
            tree_states=found.tree_states,
            search_iterations=iterations,
            projections=counter[0],
        )
        if not found.solved:
            if result is not None:
                break  # keep the earlier, more telling failure
            stopped = (
                f"its time limit of {options.time_limit:.3g} s (the safety net) fired"
                if found.timed_out
                else f"its budget of {options.search_iterations} iterations ran out"
            )
            return subtask.result(
                "timeout",
                f"no path found in {found.seconds:.3g} s: {stopped} ({found.status}; "
                f"{found.tree_states} tree states, {len(goals)} goals)",
                ompl_status=found.status,
                tree_states=found.tree_states,
                goals=len(goals),
                time_limit_fired=found.timed_out,
            )
        points = list(found.path)
        if subtask.start_projected:
            points.insert(0, space.to_x(space.start))
        result = _finished(subtask, points, len(found.path))
        if result.status == "ok":
            return result
        # The search checks its edges every `delta`: the finer densification, or the timed
        # samples between waypoints, found a collision or a constraint it missed. Another
        # search finds another path.
    assert result is not None
    return result


# --------------------------------------------------------------------------- 4. finish


def _finished(subtask: _Subtask, points: list[FloatArray], search_waypoints: int) -> PlanResult:
    """The planned result of finishing ``points``, or why they could not be finished."""
    options, space, path = subtask.options, subtask.space, subtask.path
    assert path is not None

    def project(x: FloatArray) -> FloatArray | None:
        result = path.project(x, subtask.rng)  # within the space's bounds
        return result.x if result.success else None

    done: Finished = finish(
        points,
        space=space,
        project=project,
        is_valid=subtask.problem.is_valid,
        collisions=subtask.problem.collisions,
        sampled=subtask.sampled,
        at_start=subtask.at_start,
        allowance=subtask.allowance,
        keep_first=subtask.start_projected,
        rng=subtask.rng,
        options=FinishOptions(
            delta=options.delta,
            resolution=options.resolution,
            base_resolution=options.base_resolution,
            shortcut_attempts=options.shortcut_attempts,
            detour_attempts=options.detour_attempts,
            controller_rate=options.controller_rate,
            sample_spacing=options.sample_spacing,
            max_refinements=options.max_refinements,
            timing=options.timing,
            gridpoints=options.gridpoints,
            base_velocity=options.base_velocity,
            base_acceleration=options.base_acceleration,
        ),
    )
    subtask.stats.update(
        seconds_densification=subtask.stats.get("seconds_densification", 0.0)
        + done.seconds_densification,
        seconds_timing=subtask.stats.get("seconds_timing", 0.0) + done.seconds_timing,
        search_waypoints=search_waypoints,
        waypoints=len(done.waypoints),
        path_length=done.path_length,
        worst_position_violation=done.worst_position,
        worst_orientation_violation=done.worst_orientation,
        samples_checked=subtask.stats.get("samples_checked", 0) + done.samples_checked,
        collision_checks=subtask.stats.get("collision_checks", 0) + done.collision_checks,
        refinements=done.refinements,
    )
    if done.failure is not None or done.trajectory is None:
        detail: dict[str, Any] = {}
        if done.failed_segment is not None:
            detail["failed_segment"] = done.failed_segment
        return subtask.result("failed", done.failure, None, **detail)
    subtask.stats["duration"] = done.trajectory.duration
    stats = PlanStats(
        seconds_total=time.perf_counter() - subtask.began, space=subtask.kind, **subtask.stats
    )
    waypoints = space.to_q_many(np.asarray(done.waypoints))
    return PlanResult("ok", done.trajectory, waypoints, stats, None, dict(subtask.detail))


# --------------------------------------------------------------------------- helpers


def _affected(
    robot: Robot, constraints: Sequence[PoseConstraint], space: AmbientSpace
) -> tuple[PoseConstraint, ...]:
    """The constraints that the moving coordinates can change (the others are constant)."""
    if not constraints:
        return ()
    stack = BoundStack(space, constraints, (), ProjectionOptions())
    jac = stack.jacobian(space.to_x(space.start), equality=True)
    out, row = [], 0
    for constraint, rows in zip(constraints, stack.row_counts, strict=True):
        if np.any(jac[row : row + rows] != 0.0):
            out.append(constraint)
        row += rows
    return tuple(out)


def _limit_message(robot: Robot, q: FloatArray) -> str | None:
    joints = robot.joints_of(q)
    over = np.maximum(robot.lower - joints, joints - robot.upper)
    k = int(np.argmax(over))
    if over[k] > 1e-9:
        return f"joint '{robot.joint_names[k]}' is {over[k]:.3g} rad outside its limits"
    return None
