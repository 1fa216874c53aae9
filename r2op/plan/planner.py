"""The subtask planner: start check, goal sampling, constrained search, smoothing, timing.

Section IV-C of the r2op paper. A subtask is a start configuration, a sorted *path stack*
(constraints every waypoint satisfies) and a sorted *goal stack* (the path stack plus the goal
constraints). :func:`plan`:

1. checks the start against the path stack (a violation within ``start_tolerance`` is removed
   by projecting the start — a tiny first move; beyond it the status is ``start_invalid``);
2. samples goal configurations by projecting seeds onto the goal stack (:mod:`r2op.plan.goals`);
3. searches with RRTConnect over OMPL's ``ProjectedStateSpace`` whose projection is r2op's
   sorted hierarchical projection onto the path stack: the CBiRRT2 planner of Berenson,
   Srinivasa & Kuffner (2011) as OMPL's constrained planning framework (Kingston, Moll &
   Kavraki 2018) realises it (:mod:`r2op.plan.ompl_bridge`);
4. shortcuts and interpolates with projection (:mod:`r2op.plan.interpolate`) so consecutive
   waypoints are within ``resolution`` and every waypoint is on the path stack;
5. times the path with toppra (Pham & Pham 2018) under the joint limits
   (:mod:`r2op.plan.timing`), samples it at the controller rate, checks every sample against the
   path stack and ``is_valid``, and refines the path where a sample fails (bounded).

The ambient coordinates are :class:`r2op.plan.space.AmbientSpace`'s. The floating base is timed
with the joints under generous limits of its own (``base_velocity``, ``base_acceleration``): it
follows the joints through the constraints, so the joint limits bind. Infeasible problems
return a status with a message and details; they never raise. The same problem and seed give
the same plan in a fresh process (OMPL's generator is seeded once per process; the call
sequence is deterministic unless the time limit is what stops the search).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from r2op.plan import ompl_bridge
from r2op.plan.constraints import BoundConstraint, PoseConstraint, PositionVolume
from r2op.plan.goals import sample_goals
from r2op.plan.interpolate import densify, distance, path_length, shortcut
from r2op.plan.ompl_bridge import SpaceKind
from r2op.plan.projection import Level, ProjectionOptions, ProjectionResult, Projector
from r2op.plan.space import AmbientSpace
from r2op.plan.timing import TimingMethod, parameterize
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import BASE_NQ, Robot
from r2op.run.trajectory import Trajectory

FloatArray = npt.NDArray[np.float64]
Status = Literal["ok", "start_invalid", "no_goal", "timeout", "failed"]
Ordering = Literal["sorted", "single_level"]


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
    workspace: tuple[FloatArray, FloatArray] | None = None
    name: str = ""


@dataclass(frozen=True)
class PlannerOptions:
    """Options of :func:`plan`.

    Attributes:
        time_limit: budget of the search [s].
        seed: seeds numpy's generator, and OMPL's on the first plan of a process.
        goal_samples: goal configurations planned to (a goal set).
        goal_attempts: seeds projected at most to find them.
        goal_sigma: Gaussian noise [rad] of the goal seeds about the start.
        searches_after_gaps: searches run again, within ``time_limit``, when a found path
            cannot be densified or timed (the search checks its edges every ``delta``; the
            densification and the timed samples are finer and may collide where it did not).
        goal_restarts: random restarts of one goal seed's projection; few, since the next
            seed is itself a fresh random start (a stalled seed costs ~30 iterations a
            restart).
        delta: step of OMPL's discrete geodesic, also the edge check resolution [rad, m].
        range: longest tree extension of RRTConnect in ambient units (0 = OMPL's default,
            a fifth of the space's extent).
        intermediate_states: keep the states along each extension in the trees.
        resolution: largest joint / base-rotation change between final waypoints [rad].
        base_resolution: largest base translation between final waypoints [m].
        shortcut_attempts: connections tried by shortcutting (0 = none).
        controller_rate: sampling rate of the trajectory [Hz].
        projection: options of the projections (path and goal stacks).
        start_tolerance: start violations (m, rad) removed by a tiny projected first move.
        check_tolerance: violations (m, rad) of the path stack tolerated on the samples.
        max_refinements: rounds of local refinement when samples fail the check.
        timing: ``toppra`` or ``ruckig``.
        gridpoints: toppra grid points (``None`` = automatic).
        base_velocity: base limits (linear [m/s], angular [rad/s]).
        base_acceleration: base limits (linear [m/s²], angular [rad/s²]).
        space: the constrained state space (``projected`` = ours; the others are for
            comparison: ``newton`` = OMPL's projection on one stacked constraint,
            ``tangent_bundle`` / ``atlas`` = the path stack as equations at the targets).
        ordering: ``sorted`` (the paper's) or ``single_level`` (ablation: one level, reversed).
    """

    time_limit: float = 5.0
    seed: int = 0
    goal_samples: int = 4
    goal_attempts: int = 40
    goal_sigma: float = 0.5
    goal_restarts: int = 1
    searches_after_gaps: int = 2
    delta: float = 0.05
    range: float = 0.0
    intermediate_states: bool = False
    resolution: float = 0.02
    base_resolution: float = 0.005
    shortcut_attempts: int = 12
    controller_rate: float = 500.0
    projection: ProjectionOptions = field(default_factory=ProjectionOptions)
    start_tolerance: tuple[float, float] = (1e-3, 1e-3)
    check_tolerance: tuple[float, float] = (1e-4, 1e-4)
    max_refinements: int = 3
    timing: TimingMethod = "toppra"
    gridpoints: int | None = None
    base_velocity: tuple[float, float] = (0.25, 0.5)
    base_acceleration: tuple[float, float] = (0.5, 1.0)
    space: SpaceKind = "projected"
    ordering: Ordering = "sorted"


@dataclass(frozen=True)
class PlanStats:
    """Where the time went and what the plan looks like.

    Attributes:
        seconds_total, seconds_goals, seconds_search, seconds_smoothing, seconds_timing:
            wall time [s] (timing includes the sample checks and refinements).
        tree_states: vertices of the search trees.
        projections: projections onto the path stack during the search.
        goals: goal configurations sampled.
        search_waypoints: waypoints of the search's path.
        waypoints: final waypoints.
        path_length: Euclidean length of the final waypoints in ambient coordinates.
        worst_position_violation, worst_orientation_violation: largest path-stack
            violation over the trajectory samples [m], [rad].
        samples_checked: trajectory samples checked.
        refinements: refinement rounds after failed sample checks.
        duration: trajectory duration [s].
    """

    seconds_total: float = 0.0
    seconds_goals: float = 0.0
    seconds_search: float = 0.0
    seconds_smoothing: float = 0.0
    seconds_timing: float = 0.0
    tree_states: int = 0
    projections: int = 0
    goals: int = 0
    search_waypoints: int = 0
    waypoints: int = 0
    path_length: float = 0.0
    worst_position_violation: float = 0.0
    worst_orientation_violation: float = 0.0
    samples_checked: int = 0
    refinements: int = 0
    duration: float = 0.0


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
    """

    status: Status
    trajectory: Trajectory | None
    waypoints: FloatArray
    stats: PlanStats
    message: str | None = None
    detail: dict[str, Any] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """True when a trajectory was planned."""
        return self.status == "ok"


class _BoundProjector(Projector):
    """A :class:`Projector` that binds each level once per subtask, not once per call."""

    def __init__(
        self,
        robot: Robot,
        active: Sequence[str],
        *,
        floating_base: bool,
        options: ProjectionOptions,
    ) -> None:
        super().__init__(robot, active, floating_base=floating_base, options=options)
        self._bound: dict[int, tuple[Level, list[BoundConstraint]]] = {}

    def _bind_level(self, level: Level) -> list[BoundConstraint]:
        hit = self._bound.get(id(level))
        if hit is None or hit[0] is not level:
            hit = (level, super()._bind_level(level))
            self._bound[id(level)] = hit
        return hit[1]


class _Stack:
    """A sorted stack bound to a projector: projection, violations, satisfaction."""

    def __init__(
        self,
        projector: Projector,
        globals_: Sequence[PoseConstraint],
        relatives: Sequence[PoseConstraint],
        ordering: Ordering,
    ) -> None:
        self.projector = projector
        self.kin = projector.kin
        self.globals_ = tuple(globals_)
        self.relatives = tuple(relatives)
        self.constraints = (*self.globals_, *self.relatives)
        self.bound = [BoundConstraint(projector.robot, c) for c in self.constraints]
        self.ordering = ordering
        self._single: list[Level] = [list(reversed(self.constraints))]
        self.rows = sum(b.rows for b in self.bound)

    def project(self, q: FloatArray, rng: np.random.Generator) -> ProjectionResult:
        if not self.constraints:
            return ProjectionResult(q.copy(), True, 0, 0, None, 0.0, None)
        if self.ordering == "single_level":
            return self.projector.solve(q, self._single, rng)
        return self.projector.project(q, self.globals_, self.relatives, rng)

    def violations(self, q: FloatArray) -> list[tuple[str, float, float]]:
        """Per constraint: (name, position violation [m], orientation violation [rad])."""
        self.kin.update(q)
        out = []
        for bound in self.bound:
            e = bound.evaluate(self.kin, jacobian=False)
            out.append((bound.name, e.position_violation, e.orientation_violation))
        return out

    def worst(self, q: FloatArray) -> tuple[float, float]:
        """Largest (position [m], orientation [rad]) violation at ``q``."""
        items = self.violations(q)
        return max((p for _, p, _ in items), default=0.0), max(
            (o for _, _, o in items), default=0.0
        )

    def worst_many(self, qs: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Largest position [m] and orientation [rad] violation at each of ``qs`` (N × nq)."""
        n = len(qs)
        position, orientation = np.zeros(n), np.zeros(n)
        if not self.bound:
            return position, orientation
        ids = [f for b in self.bound for f in (b.frame_id, b.base_id) if f is not None]
        placements = self.kin.placements(qs, ids)
        for bound in self.bound:
            p, o = bound.violations_many(placements, n)
            np.maximum(position, p, out=position)
            np.maximum(orientation, o, out=orientation)
        return position, orientation

    def satisfied(self, q: FloatArray, tolerance: tuple[float, float]) -> bool:
        position, orientation = self.worst(q)
        return position <= tolerance[0] and orientation <= tolerance[1]

    def residual(self, q: FloatArray, equality: bool = False) -> FloatArray:
        """Stacked residuals (distance outside), or with ``equality`` the coordinates."""
        self.kin.update(q)
        if not self.bound:
            return np.zeros(1)
        evaluations = [b.evaluate(self.kin, jacobian=False) for b in self.bound]
        return np.concatenate([e.coordinates if equality else e.residual for e in evaluations])

    def residual_jacobian(
        self, q: FloatArray, space: AmbientSpace, x: FloatArray, equality: bool = False
    ) -> FloatArray:
        """``∂residual/∂x`` (rows × ambient dimension); with ``equality`` ``∂coordinates/∂x``."""
        self.kin.update_jacobians(q)
        rows = []
        for bound in self.bound:
            e = bound.evaluate(self.kin)
            assert e.jacobian is not None
            rows.append(
                e.jacobian if equality else bound.residual_derivative(e.coordinates) @ e.jacobian
            )
        if not rows:
            return np.zeros((1, space.dimension))
        full = np.vstack(rows)[:, space.velocity_columns]
        out: FloatArray = full @ space.ambient_jacobian(x)
        return out


def _affected(
    robot: Robot, constraints: Sequence[PoseConstraint], space: AmbientSpace
) -> tuple[PoseConstraint, ...]:
    """The constraints that the moving coordinates can change (the others are constant)."""
    kin = Kinematics(robot)
    kin.update_jacobians(space.start)
    out = []
    for constraint in constraints:
        evaluation = BoundConstraint(robot, constraint).evaluate(kin)
        assert evaluation.jacobian is not None
        if np.any(evaluation.jacobian[:, space.velocity_columns] != 0.0):
            out.append(constraint)
    return tuple(out)


def _as_equality(constraint: PoseConstraint) -> PoseConstraint:
    """``constraint`` with its volume shrunk to the target (an equation on the bounded rows)."""
    position = None if constraint.position is None else PositionVolume.of_sphere(0.0)
    orientation = None
    if constraint.orientation is not None:
        tol = np.asarray(constraint.orientation)
        orientation = np.where(np.isfinite(tol) & (tol < math.pi), 0.0, np.inf)
    return PoseConstraint(
        constraint.name, constraint.frame, constraint.base, constraint.target, position, orientation
    )


def _result(
    status: Status,
    robot: Robot,
    began: float,
    message: str | None,
    detail: dict[str, Any],
    **stats: Any,
) -> PlanResult:
    return PlanResult(
        status,
        None,
        np.zeros((0, robot.nq)),
        PlanStats(seconds_total=time.perf_counter() - began, **stats),
        message,
        detail,
    )


def _limit_message(robot: Robot, q: FloatArray) -> str | None:
    joints = robot.joints_of(q)
    over = np.maximum(robot.lower - joints, joints - robot.upper)
    k = int(np.argmax(over))
    if over[k] > 1e-9:
        return f"joint '{robot.joint_names[k]}' is {over[k]:.3g} rad outside its limits"
    return None


def plan(problem: PlanningProblem, options: PlannerOptions | None = None) -> PlanResult:
    """Plan one subtask (see the module docstring).

    Raises:
        ValueError: for a malformed problem (wrong start size, unknown joints); infeasible
            problems are reported in the result's status instead.
    """
    options = options or PlannerOptions()
    began = time.perf_counter()
    robot = problem.robot
    ompl_bridge.seed_once(options.seed)
    rng = np.random.default_rng(options.seed)
    space = AmbientSpace(
        robot, problem.start, problem.joints, problem.floating_base, problem.workspace
    )
    user_valid = problem.is_valid
    is_valid_q: Callable[[FloatArray], bool] = (
        (lambda q: bool(user_valid(q))) if user_valid is not None else (lambda q: True)
    )
    tolerance = (
        options.projection.position_tolerance,
        options.projection.orientation_tolerance,
    )
    equality = options.space in ("tangent_bundle", "atlas")
    path_g = _affected(robot, problem.path_globals, space)
    path_r = _affected(robot, problem.path_relatives, space)
    if equality:
        path_g = tuple(_as_equality(c) for c in path_g)
        path_r = tuple(_as_equality(c) for c in path_r)
    projector = _BoundProjector(
        robot, space.joint_names, floating_base=problem.floating_base, options=options.projection
    )
    path = _Stack(projector, path_g, path_r, options.ordering)
    checked = _Stack(projector, problem.path_globals, problem.path_relatives, "sorted")
    # On the trajectory's samples only the constraints the moving coordinates change can
    # change; the others keep their value at the start, checked once here.
    sampled = _Stack(
        projector,
        _affected(robot, problem.path_globals, space),
        _affected(robot, problem.path_relatives, space),
        "sorted",
    )

    # ---------------------------------------------------------------- 1. the start
    start = space.start.copy()
    limits = _limit_message(robot, start)
    if limits is not None:
        return _result("start_invalid", robot, began, f"start: {limits}", {"limits": limits})
    if not space.contains(space.to_x(start)):
        return _result(
            "start_invalid",
            robot,
            began,
            "start base position is outside the workspace",
            {"workspace": True},
        )
    violations = checked.violations(start)
    worst_name, worst_p, worst_o = max(
        violations, key=lambda item: max(item[1], item[2]), default=("", 0.0, 0.0)
    )
    start_detail: dict[str, Any] = {
        "start_violations": {n: (p, o) for n, p, o in violations if p > 0 or o > 0}
    }
    allowance = (
        max(options.check_tolerance[0], worst_p),
        max(options.check_tolerance[1], worst_o),
    )
    if worst_p > tolerance[0] or worst_o > tolerance[1] or (equality and path.rows):
        if worst_p > options.start_tolerance[0] or worst_o > options.start_tolerance[1]:
            amount = f"{worst_p:.3g} m" if worst_p >= worst_o else f"{worst_o:.3g} rad"
            return _result(
                "start_invalid",
                robot,
                began,
                f"start violates path constraint '{worst_name}' by {amount}",
                {
                    **start_detail,
                    "constraint": worst_name,
                    "position": worst_p,
                    "orientation": worst_o,
                },
            )
        projected = path.project(start, rng)
        if not projected.success:
            return _result(
                "start_invalid",
                robot,
                began,
                f"start cannot be projected onto the path stack: {projected.reason}",
                start_detail,
            )
        start_detail["start_projected"] = float(
            np.max(np.abs(space.to_x(projected.q) - space.to_x(start)))
        )
        start = projected.q
    if not is_valid_q(space.start):
        return _result("start_invalid", robot, began, "start is in collision", start_detail)

    # ---------------------------------------------------------------- 2. goals
    joint_goal = {robot.q_index(n): float(v) for n, v in (problem.joint_goal or {}).items()}
    goal_g = problem.goal_globals
    goal_r = problem.goal_relatives
    if equality:
        names = {c.name for c in problem.path_globals + problem.path_relatives}
        goal_g = tuple(_as_equality(c) if c.name in names else c for c in goal_g)
        goal_r = tuple(_as_equality(c) if c.name in names else c for c in goal_r)
    goal_joints = tuple(n for n in space.joint_names if robot.q_index(n) not in joint_goal)
    goal_projector = _BoundProjector(
        robot,
        goal_joints,
        floating_base=problem.floating_base,
        options=replace(options.projection, max_restarts=options.goal_restarts),
    )
    goal_stack = _Stack(goal_projector, goal_g, goal_r, options.ordering)
    trivial = goal_stack.satisfied(start, tolerance) and all(
        abs(start[i] - v) <= 1e-9 for i, v in joint_goal.items()
    )
    if trivial:
        return _finish(
            problem,
            options,
            space,
            path,
            (sampled, checked.worst(start)),
            [space.to_x(start)],
            began,
            start_detail,
            allowance,
            rng,
            {},
        )

    def goal_check(q: FloatArray) -> str | None:
        if not robot.within_limits(q, 1e-9):
            return "joint limits"
        if not space.contains(space.to_x(q)):
            return "workspace"
        if not checked.satisfied(q, tolerance):
            return "path stack"
        if not is_valid_q(q):
            return "collision"
        return None

    sampling = sample_goals(
        space,
        goal_stack.project,
        goal_check,
        rng,
        samples=options.goal_samples,
        attempts=options.goal_attempts,
        sigma=options.goal_sigma,
        seed_joints=np.array([robot.q_index(n) for n in goal_joints], dtype=np.int64),
        joint_goal=joint_goal,
    )
    level_names = [c.name for c in (*goal_g, *goal_r)]
    if not sampling.goals:
        failed = {level_names[k]: n for k, n in sampling.failed_levels.items()}
        return _result(
            "no_goal",
            robot,
            began,
            f"no goal configuration found in {sampling.attempts} attempts"
            + (f"; last: {sampling.last_reason}" if sampling.last_reason else ""),
            {
                **start_detail,
                "attempts": sampling.attempts,
                "failures": sampling.failures,
                "failed_levels": failed,
                "last_reason": sampling.last_reason,
            },
            seconds_goals=sampling.seconds,
        )

    # ---------------------------------------------------------------- 3. search
    x_start = space.to_x(start)
    x_goals = [space.to_x(g) for g in sampling.goals]
    counter = [0]
    last: list[FloatArray] = [x_start]

    def project_x(x: FloatArray) -> bool:
        counter[0] += 1
        result = path.project(space.to_q(x), rng)
        if not result.success:
            return False
        y = space.to_x(result.q)
        if not space.contains(y):
            return False
        x[:] = y
        last[0] = y
        return True

    def valid_x(x: FloatArray) -> bool:
        if not space.contains(x):
            return False
        q = space.to_q(x)
        if (
            space_kind == "projected"
            and not np.array_equal(x, last[0])
            and not path.satisfied(q, tolerance)
        ):
            return False
        return is_valid_q(q)

    def function(x: FloatArray) -> FloatArray:
        return path.residual(space.to_q(x), equality)

    def jacobian(x: FloatArray) -> FloatArray:
        return path.residual_jacobian(space.to_q(x), space, x, equality)

    # with no constraint the moving joints can change, every space is the plain one
    space_kind: SpaceKind = options.space if path.rows else "projected"
    searched = 0.0  # [s] over the searches
    result: PlanResult | None = None
    for _ in range(1 + options.searches_after_gaps):
        remaining = options.time_limit - searched
        if result is not None and remaining <= 0.0:
            break
        try:
            found = ompl_bridge.search(
                space.lower,
                space.upper,
                x_start,
                x_goals,
                function=function,
                codimension=path.rows,
                is_valid=valid_x,
                options=ompl_bridge.SearchOptions(
                    time_limit=remaining,
                    delta=options.delta,
                    range=options.range,
                    space=space_kind,
                    intermediate_states=options.intermediate_states,
                ),
                project=project_x,
                jacobian=None if space_kind == "projected" else jacobian,
            )
        except ValueError as error:  # e.g. more equations than coordinates for OMPL's spaces
            return _result(
                "failed",
                robot,
                began,
                f"search not possible: {error}",
                start_detail,
                seconds_goals=sampling.seconds,
            )
        searched += found.seconds
        search_stats = {
            "seconds_goals": sampling.seconds,
            "seconds_search": searched,
            "tree_states": found.tree_states,
            "projections": counter[0],
            "goals": len(sampling.goals),
        }
        if not found.solved:
            if result is not None:
                break  # keep the earlier, more telling failure
            timed_out = found.seconds >= remaining * 0.99 or "imeout" in found.status
            return _result(
                "timeout" if timed_out else "failed",
                robot,
                began,
                f"no path found in {found.seconds:.3g} s ({found.status}; "
                f"{found.tree_states} tree states, {len(sampling.goals)} goals)",
                {
                    **start_detail,
                    "ompl_status": found.status,
                    "tree_states": found.tree_states,
                    "goals": len(sampling.goals),
                },
                **search_stats,
            )
        points = list(found.path)
        if start_detail.get("start_projected") is not None:
            points.insert(0, space.to_x(space.start))
        result = _finish(
            problem,
            options,
            space,
            path,
            (sampled, checked.worst(space.to_q(points[0]))),
            points,
            began,
            start_detail,
            allowance,
            rng,
            search_stats,
        )
        if result.status == "ok":
            return result
        # The search checks its edges every `delta`: the finer densification, or the timed
        # samples between waypoints, found a collision or a constraint it missed. Another
        # search finds another path.
    assert result is not None
    return result


def _finish(
    problem: PlanningProblem,
    options: PlannerOptions,
    space: AmbientSpace,
    path: _Stack,
    sampled: tuple[_Stack, tuple[float, float]],
    points: list[FloatArray],
    began: float,
    detail: dict[str, Any],
    allowance: tuple[float, float],
    rng: np.random.Generator,
    stats: dict[str, Any],
) -> PlanResult:
    """Shortcut, interpolate, time, check and refine ``points`` (ambient coordinates).

    Every sample is checked for collisions and against ``sampled``: the path constraints
    the moving coordinates can change, and the worst violation of the whole path stack at
    the start (the rest keep that value along the whole trajectory)."""
    changing, at_start = sampled
    robot = problem.robot
    user_valid = problem.is_valid
    scales = space.scales(options.resolution, options.base_resolution)

    def project(x: FloatArray) -> FloatArray | None:
        result = path.project(space.to_q(x), rng)
        if not result.success:
            return None
        y = space.to_x(result.q)
        return y if space.contains(y) else None

    def valid(x: FloatArray) -> bool:
        return user_valid is None or bool(user_valid(space.to_q(x)))

    smoothing_began = time.perf_counter()
    search_waypoints = len(points)
    fixed_head = points[:1] if detail.get("start_projected") is not None else []
    body = points[len(fixed_head) :]
    # Shortcuts are checked at the search's coarse step; where the densification finds a
    # collision inside one, they are made again at its resolution (then, failing that, the
    # search's own path is densified).
    steps = (options.delta / options.resolution, 1.0) if options.shortcut_attempts > 0 else ()
    dense = None
    for step in steps if len(body) > 2 else ():
        shortened, _ = shortcut(
            body, project, valid, scales, step=step, max_attempts=options.shortcut_attempts
        )
        dense = densify([*fixed_head, *shortened], project, valid, scales)
        if dense.success:
            break
    if dense is None or not dense.success:
        dense = densify(points, project, valid, scales)
    stats = {**stats, "search_waypoints": search_waypoints}
    stats["seconds_smoothing"] = time.perf_counter() - smoothing_began
    if not dense.success:
        return _result(
            "failed",
            robot,
            began,
            f"interpolation could not keep the path stack on segment {dense.failed_segment}",
            {**detail, "failed_segment": dense.failed_segment},
            **stats,
        )
    waypoints = list(dense.points)

    timing_began = time.perf_counter()
    velocity = np.empty(space.dimension)
    acceleration = np.empty(space.dimension)
    if space.offset:
        velocity[:3], velocity[3:6] = options.base_velocity[0], options.base_velocity[1]
        acceleration[:3] = options.base_acceleration[0]
        acceleration[3:6] = options.base_acceleration[1]
    joint_index = space.joint_q - BASE_NQ
    velocity[space.offset :] = robot.velocity_limit[joint_index]
    acceleration[space.offset :] = robot.acceleration_limit[joint_index]
    refinements = 0
    samples_checked = 0
    worst_p = worst_o = 0.0
    failure: str | None = None
    while True:
        try:
            timed = parameterize(
                np.asarray(waypoints),
                velocity,
                acceleration,
                rate=options.controller_rate,
                method=options.timing,
                gridpoints=options.gridpoints,
            )
        except (RuntimeError, ValueError) as error:
            failure = f"time parameterisation failed: {error}"
            break
        xs = np.clip(timed.x, space.lower, space.upper)
        qs = np.array([space.to_q(x) for x in xs])
        positions, orientations = changing.worst_many(qs)
        worst_p = max(at_start[0], float(positions.max(initial=0.0)))
        worst_o = max(at_start[1], float(orientations.max(initial=0.0)))
        collides = np.array([user_valid is not None and not user_valid(q) for q in qs], bool)
        violated = (positions > allowance[0]) | (orientations > allowance[1]) | collides
        bad = np.flatnonzero(violated).tolist()
        collision = int(np.argmax(collides)) if collides.any() else None
        samples_checked += len(xs)
        if not bad:
            failure = None
            break
        failure = (
            f"{len(bad)} of {len(xs)} trajectory samples violate the path stack or collide "
            f"(worst {worst_p:.3g} m / {worst_o:.3g} rad"
            + (
                f", first collision at {timed.times[collision]:.3f} s"
                if collision is not None
                else ""
            )
            + ")"
        )
        if refinements >= options.max_refinements:
            break
        refinements += 1
        refined = _refine(waypoints, xs[bad], project, valid, scales, 0.5**refinements)
        if refined is None:
            break
        waypoints = refined
    stats.update(
        seconds_timing=time.perf_counter() - timing_began,
        waypoints=len(waypoints),
        path_length=path_length(waypoints),
        worst_position_violation=worst_p,
        worst_orientation_violation=worst_o,
        samples_checked=samples_checked,
        refinements=refinements,
    )
    if failure is not None:
        return _result("failed", robot, began, failure, detail, **stats)
    q_samples = qs
    v_samples = np.array([space.velocity(x, xd) for x, xd in zip(xs, timed.xdot, strict=True)])
    trajectory = Trajectory(timed.times, q_samples, v_samples, robot.joint_names)
    q_waypoints = np.array([space.to_q(x) for x in waypoints])
    stats["duration"] = trajectory.duration
    return PlanResult(
        "ok",
        trajectory,
        q_waypoints,
        PlanStats(seconds_total=time.perf_counter() - began, **stats),
        None,
        detail,
    )


def _refine(
    waypoints: list[FloatArray],
    bad: FloatArray,
    project: Callable[[FloatArray], FloatArray | None],
    valid: Callable[[FloatArray], bool],
    scales: FloatArray,
    resolution: float,
) -> list[FloatArray] | None:
    """Waypoints with the segments next to each failing sample refined to ``resolution``."""
    array = np.asarray(waypoints)
    marked: set[int] = set()
    for x in bad:
        k = int(np.argmin(np.max(np.abs(array - x) / scales, axis=1)))
        marked.update(i for i in (k - 1, k) if 0 <= i < len(waypoints) - 1)
    out = [waypoints[0]]
    for i in range(len(waypoints) - 1):
        if i not in marked:
            out.append(waypoints[i + 1])
            continue
        if distance(waypoints[i], waypoints[i + 1], scales) <= resolution:
            out.append(waypoints[i + 1])
            continue
        segment = densify(
            [waypoints[i], waypoints[i + 1]], project, valid, scales, resolution=resolution
        )
        if not segment.success:
            return None
        out.extend(segment.points[1:])
    return out if len(out) > len(waypoints) else None
