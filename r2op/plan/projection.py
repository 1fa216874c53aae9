"""Projection onto the constraint manifold: hierarchical damped-least-squares IK.

Implements Section IV-B of the r2op paper. A configuration is moved until every constraint of a
sorted stack holds, by Jacobian IK that follows, for each violated constraint, the twist
towards its volume (:class:`~r2op.plan.constraints.BoundConstraint` task errors):

* **Task priority** (Nakamura, Hanafusa & Yoshikawa 1987; Siciliano & Slotine 1991; Sentis &
  Khatib 2005): level k's velocity is solved in the null space of levels 1 … k−1,
  ``v_k = v_{k−1} + Ĵ_kᵀ (Ĵ_k Ĵ_kᵀ + λ² I)⁻¹ (e_k − J_k v_{k−1})``, ``Ĵ_k = J_k N_{k−1}``,
  ``N_k = N_{k−1} − Ĵ_kᵀ (Ĵ_k Ĵ_kᵀ + μ² I)⁻¹ Ĵ_k`` with μ ≪ λ (see :func:`hierarchical_dls`).
* **Singularity robustness**: damped least squares (Nakamura & Hanafusa 1986; Wampler 1986)
  with a constant damping λ; each level costs two small Cholesky solves (rows × rows).
* **Relative constraints incrementally**: the global constraints are solved together first
  (as the top levels, in their sorted order); then relative constraints are added one at a
  time as the next lower level, each stage starting from the previous stage's solution.
* **Local minima**: when the merit (summed violations) stops falling, random velocities are
  projected into the null space of the satisfied levels; if that does not help, the stage
  restarts from its start configuration with Gaussian noise on the active joints (growing
  with each restart). Attempts are compared level by level in priority order, so a failure
  returns the configuration that keeps the most important levels.
* **Joint limits**: joints that a step would carry past a limit are moved exactly to it and
  removed from the active set for the rest of that step (the other joints are re-solved for
  the remaining error); finally the configuration is clamped.

Only active velocity coordinates move (a planning group's joints, plus the six free-flyer
coordinates when the group floats the base). Randomness comes only from the
``numpy.random.Generator`` passed in. Unsolvable stacks return a failed
:class:`ProjectionResult` with a reason; nothing raises.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import eigenpy  # type: ignore[import-untyped]
import numpy as np
import numpy.typing as npt
import pinocchio as pin

from r2op.plan.constraints import BoundConstraint, Evaluation, PoseConstraint
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import BASE_NQ, BASE_NV, Robot

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]
Level = PoseConstraint | Sequence[PoseConstraint]


@dataclass(frozen=True)
class ProjectionOptions:
    """Options of :class:`Projector`.

    Attributes:
        position_tolerance: slack [m] on the position violation counted as satisfied.
        orientation_tolerance: slack [rad] on the orientation violation.
        max_iterations: IK iterations per attempt (one attempt per stage and restart).
        damping: λ of the damped least squares [m or rad].
        nullspace_damping: damping of the null-space projectors; must be far below
            ``damping`` or conflicting lower levels leak into higher ones.
        margin: where a violated row aims, as a fraction of its half-width inside the bound:
            1 = the volume's centre (the paper's choice), 0 = its boundary.
        max_step: largest change of one velocity coordinate per iteration [rad or m].
        max_position_error: largest position task error followed per iteration [m].
        max_orientation_error: largest orientation task error per iteration [rad].
        limits: ``saturate`` (joints reaching a limit leave the active set for the step, the
            others are re-solved) or ``clamp`` (plain clamping after the step).
        stall_iterations: iterations without enough progress that count as a stall.
        stall_ratio: progress means the best merit fell below ``stall_ratio`` × its value
            ``stall_iterations`` ago.
        max_kicks: random null-space velocities tried per attempt before a restart.
        kick_size: standard deviation of a random null-space velocity [rad or m].
        max_restarts: random restarts per projection (over all stages).
        restart_sigma: standard deviation [rad] of the Gaussian perturbation of the active
            joints at the first restart of a stage; restart k uses ``k × restart_sigma``, so
            restarts search further from the seed as they fail.
        time_limit: wall-time budget of one projection [s], or ``None``. Results are
            deterministic for a seed unless this budget is what stops the search.
    """

    position_tolerance: float = 1e-5
    orientation_tolerance: float = 1e-5
    max_iterations: int = 60
    damping: float = 1e-3
    nullspace_damping: float = 1e-6
    margin: float = 1.0
    max_step: float = 0.5
    max_position_error: float = 0.3
    max_orientation_error: float = 1.0
    limits: Literal["saturate", "clamp"] = "saturate"
    stall_iterations: int = 5
    stall_ratio: float = 0.95
    max_kicks: int = 2
    kick_size: float = 0.2
    max_restarts: int = 8
    restart_sigma: float = 0.5
    time_limit: float | None = None

    def __post_init__(self) -> None:
        if not 0.0 <= self.margin <= 1.0:
            raise ValueError("margin must be within [0, 1]")
        if self.max_iterations < 1 or self.max_restarts < 0 or self.max_kicks < 0:
            raise ValueError("iteration, restart and kick counts must be non-negative")
        if not self.damping > 0 or not self.max_step > 0:
            raise ValueError("damping and max_step must be positive")
        if not 0 < self.nullspace_damping <= self.damping:
            raise ValueError("nullspace_damping must be positive and at most damping")


@dataclass(frozen=True)
class ProjectionResult:
    """The outcome of a projection.

    Attributes:
        q: the projected configuration (on failure: the best one found).
        success: every constraint holds within the tolerances.
        iterations: IK iterations spent, over all stages and restarts.
        restarts: random restarts spent.
        failed_level: index (in the full hierarchy: globals, then relatives) of the first
            level still violated, or ``None`` on success.
        worst_violation: largest violation at ``q`` (max of [m] and [rad], see
            :func:`r2op.plan.constraints.violation`).
        reason: why the projection failed, or ``None``.
    """

    q: FloatArray
    success: bool
    iterations: int
    restarts: int
    failed_level: int | None
    worst_violation: float
    reason: str | None


def _solve_spd(system: FloatArray, rhs: FloatArray) -> FloatArray:
    """``system⁻¹ rhs`` for a small symmetric positive-definite ``system``.

    Eigen's LLT through eigenpy costs 2–3 µs against 7 µs for ``np.linalg.solve`` at 6 × 6.
    """
    if system.shape[0] == 1:  # eigenpy returns 1 × 1 and 1 × n results with odd shapes
        scalar: FloatArray = rhs / float(system[0, 0])
        return scalar
    out: FloatArray = eigenpy.LLT(system).solve(rhs)
    return out


def hierarchical_dls(
    tasks: Sequence[tuple[FloatArray, FloatArray]],
    damping: float,
    n: int,
    nullspace_damping: float | None = None,
) -> tuple[FloatArray, list[FloatArray | None]]:
    """Prioritised damped-least-squares velocity for ``tasks`` = [(J_k, e_k), ...].

    The projectors are damped far less than the tasks (``nullspace_damping`` ≪ ``damping``):
    with equal damping a lower level that conflicts exactly with a higher one leaks through
    the near-zero directions of the projected Jacobian at O(1) (ε/λ² with ε ≈ λ²).

    Args:
        tasks: per level, a Jacobian (m_k × n) and the task velocity wanted (m_k,).
        damping: λ of the task solutions [same units as e].
        n: number of velocity coordinates.
        nullspace_damping: damping of the null-space projectors (default ``damping × 1e-3``).

    Returns:
        ``v`` (n,) and the null-space projectors ``N_k`` *before* each level (``None`` =
        identity), so ``projectors[k]`` keeps levels 0 … k−1 unchanged to first order.
    """
    v = np.zeros(n)
    projector: FloatArray | None = None
    projectors: list[FloatArray | None] = []
    damping_sq = damping * damping
    null_sq = (damping * 1e-3 if nullspace_damping is None else nullspace_damping) ** 2
    last = len(tasks) - 1
    for k, (jac, err) in enumerate(tasks):
        projectors.append(projector)
        projected = jac if projector is None else jac @ projector
        gram = projected @ projected.T
        system = gram.copy()
        system.flat[:: system.shape[0] + 1] += damping_sq
        rhs = err - jac @ v if k else err
        v += projected.T @ _solve_spd(system, rhs)
        if k == last:
            break
        gram.flat[:: gram.shape[0] + 1] += null_sq
        reduction = projected.T @ _solve_spd(gram, projected)
        projector = np.eye(n) - reduction if projector is None else projector - reduction
    return v, projectors


@dataclass
class _Attempt:
    """A configuration and its evaluations; ``rank`` orders attempts lexicographically."""

    q: FloatArray
    rank: tuple[float, ...]
    evaluations: list[list[Evaluation]]


class Projector:
    """Projects configurations onto sorted constraint stacks (Section IV-B).

    Args:
        robot: the robot.
        active: the velocity coordinates that may move: a boolean mask over ``v``
            (length ``robot.nv``), or joint names (then ``floating_base`` adds the six base
            coordinates).
        floating_base: with joint names, also move the free-flyer base.
        options: solver options.
    """

    def __init__(
        self,
        robot: Robot,
        active: BoolArray | Sequence[str],
        *,
        floating_base: bool = False,
        options: ProjectionOptions | None = None,
    ) -> None:
        self.robot = robot
        self.options = options or ProjectionOptions()
        self.kin = Kinematics(robot)
        if isinstance(active, np.ndarray):
            mask = np.asarray(active, dtype=bool)
            if mask.shape != (robot.nv,):
                raise ValueError(f"the active mask must have {robot.nv} entries")
        else:
            mask = np.zeros(robot.nv, dtype=bool)
            mask[[robot.v_index(name) for name in active]] = True
            mask[:BASE_NV] = floating_base
        self.active = mask
        self.columns: IntArray = np.flatnonzero(mask).astype(np.int64)
        self._jacobian_columns = None if mask.all() else self.columns
        joint_columns = self.columns[self.columns >= BASE_NV]
        self._joint_q = joint_columns - BASE_NV + BASE_NQ  # q index of each active joint
        self._joint_pos = np.flatnonzero(self.columns >= BASE_NV)  # their place in columns
        self._lower = robot.lower[joint_columns - BASE_NV]
        self._upper = robot.upper[joint_columns - BASE_NV]

    @classmethod
    def for_group(
        cls, robot: Robot, group: str, options: ProjectionOptions | None = None
    ) -> Projector:
        """A projector moving planning group ``group`` (and the base when the group floats it)."""
        return cls(
            robot,
            robot.group(group),
            floating_base=robot.group_floats_base(group),
            options=options,
        )

    # ------------------------------------------------------------------ public API

    def project(
        self,
        q0: FloatArray,
        globals_: Sequence[Level],
        relatives: Sequence[Level],
        rng: np.random.Generator,
    ) -> ProjectionResult:
        """Project ``q0``: the global levels together, then one relative level at a time.

        Args:
            q0: the seed configuration (nq,).
            globals_: global constraints in sorted order; each item is a level (a constraint,
                or a group of constraints solved together at one priority).
            relatives: relative constraints in sorted order, each item a level added as the
                lowest priority of its own stage.
            rng: the only source of randomness (null-space kicks, restarts).
        """
        levels = [self._bind_level(level) for level in [*globals_, *relatives]]
        n_globals = len(globals_)
        stages = [n_globals] if n_globals else []
        stages += list(range(n_globals + 1, len(levels) + 1))
        return self._run(q0, levels, stages, rng)

    def solve(
        self, q0: FloatArray, levels: Sequence[Level], rng: np.random.Generator
    ) -> ProjectionResult:
        """Project ``q0`` onto one hierarchy of ``levels`` at once (no incremental stages)."""
        bound = [self._bind_level(level) for level in levels]
        return self._run(q0, bound, [len(bound)] if bound else [], rng)

    def satisfies(
        self,
        q: FloatArray,
        constraints: Sequence[PoseConstraint],
        tolerance: tuple[float, float] | None = None,
    ) -> bool:
        """True when every constraint holds at ``q`` within ``tolerance`` ((m, rad))."""
        position_tol, orientation_tol = tolerance or (
            self.options.position_tolerance,
            self.options.orientation_tolerance,
        )
        self.kin.update(q)
        for constraint in constraints:
            evaluation = BoundConstraint(self.robot, constraint).evaluate(self.kin, jacobian=False)
            if (
                evaluation.position_violation > position_tol
                or evaluation.orientation_violation > orientation_tol
            ):
                return False
        return True

    # ------------------------------------------------------------------ internals

    def _bind_level(self, level: Level) -> list[BoundConstraint]:
        items = [level] if isinstance(level, PoseConstraint) else list(level)
        return [BoundConstraint(self.robot, c) for c in items]

    def _violated(self, evaluation: Evaluation) -> bool:
        return (
            evaluation.position_violation > self.options.position_tolerance
            or evaluation.orientation_violation > self.options.orientation_tolerance
        )

    def _evaluate(
        self, q: FloatArray, levels: Sequence[Sequence[BoundConstraint]], jacobian: bool
    ) -> list[list[Evaluation]]:
        kin = self.kin
        if jacobian:
            kin.update_jacobians(q)
        else:
            kin.update(q)
        margin, columns = self.options.margin, self._jacobian_columns
        return [
            [c.evaluate(kin, jacobian=jacobian, columns=columns, margin=margin) for c in level]
            for level in levels
        ]

    def _evaluate_level(self, level: Sequence[BoundConstraint]) -> list[Evaluation]:
        margin, columns = self.options.margin, self._jacobian_columns
        return [c.evaluate(self.kin, columns=columns, margin=margin) for c in level]

    def _rank(self, evaluations: list[list[Evaluation]]) -> tuple[float, ...]:
        """Per level, the summed violations (0 when the level holds): compared in priority
        order, so a configuration that keeps the higher levels is always preferred."""
        return tuple(
            sum(e.position_violation + e.orientation_violation for e in level)
            if any(self._violated(e) for e in level)
            else 0.0
            for level in evaluations
        )

    def _first_violated(self, evaluations: list[list[Evaluation]]) -> int | None:
        for k, level in enumerate(evaluations):
            if any(self._violated(e) for e in level):
                return k
        return None

    def _tasks(self, evaluations: list[list[Evaluation]]) -> list[tuple[FloatArray, FloatArray]]:
        options = self.options
        tasks = []
        for level in evaluations:
            jacobians, errors = [], []
            for evaluation in level:
                if evaluation.jacobian is None or not len(evaluation.error):
                    continue
                error = evaluation.error
                n_pos = evaluation.n_position
                scale = 1.0
                if n_pos:
                    norm = float(np.linalg.norm(error[:3]))
                    if norm > options.max_position_error:
                        scale = options.max_position_error / norm
                if len(error) > n_pos:
                    peak = float(np.max(np.abs(error[n_pos:])))
                    if peak > options.max_orientation_error:
                        scale = min(scale, options.max_orientation_error / peak)
                jacobians.append(evaluation.jacobian)
                errors.append(error * scale if scale < 1.0 else error)
            if jacobians:
                tasks.append((np.vstack(jacobians), np.concatenate(errors)))
        return tasks

    def _step(
        self, q: FloatArray, tasks: list[tuple[FloatArray, FloatArray]]
    ) -> tuple[FloatArray, list[FloatArray | None]]:
        """One limited IK step from ``q``: the new configuration and the level projectors."""
        options = self.options
        n = len(self.columns)
        v, projectors = hierarchical_dls(tasks, options.damping, n, options.nullspace_damping)
        v = self._limit_step(v)
        if options.limits == "saturate" and len(self._joint_q):
            joints = q[self._joint_q]
            for _ in range(2):
                target = joints + v[self._joint_pos]
                over = (target > self._upper) | (target < self._lower)
                if not over.any():
                    break
                fixed_pos = self._joint_pos[over]
                fixed_v = np.clip(target[over], self._lower[over], self._upper[over]) - joints[over]
                keep = np.ones(n, dtype=bool)
                keep[fixed_pos] = False
                reduced = [(jac[:, keep], err - jac[:, fixed_pos] @ fixed_v) for jac, err in tasks]
                v_free, _ = hierarchical_dls(
                    reduced, options.damping, int(keep.sum()), options.nullspace_damping
                )
                v = np.zeros(n)
                v[keep] = v_free
                v[fixed_pos] = fixed_v
                v = self._limit_step(v)
        return self._integrate(q, v), projectors

    def _limit_step(self, v: FloatArray) -> FloatArray:
        peak = float(np.max(np.abs(v))) if len(v) else 0.0
        if peak > self.options.max_step:
            return v * (self.options.max_step / peak)
        return v

    def _integrate(self, q: FloatArray, v: FloatArray) -> FloatArray:
        full = np.zeros(self.robot.nv)
        full[self.columns] = v
        out: FloatArray = pin.integrate(self.robot.model, q, full)
        if len(self._joint_q):
            out[self._joint_q] = np.clip(out[self._joint_q], self._lower, self._upper)
        return out

    def _perturb(self, q: FloatArray, rng: np.random.Generator, restart: int) -> FloatArray:
        """``q`` with Gaussian noise of ``restart × restart_sigma`` on the active joints."""
        out = q.copy()
        if len(self._joint_q):
            sigma = self.options.restart_sigma * restart
            noise = rng.normal(0.0, sigma, len(self._joint_q))
            out[self._joint_q] = np.clip(q[self._joint_q] + noise, self._lower, self._upper)
        return out

    def _run(
        self,
        q0: FloatArray,
        levels: list[list[BoundConstraint]],
        stages: list[int],
        rng: np.random.Generator,
    ) -> ProjectionResult:
        options = self.options
        q = np.array(q0, dtype=float)
        if len(self._joint_q):
            q[self._joint_q] = np.clip(q[self._joint_q], self._lower, self._upper)
        deadline = None if options.time_limit is None else time.perf_counter() + options.time_limit
        iterations = 0
        restarts = 0
        known: list[list[Evaluation]] = []  # evaluations of the levels solved so far, at q
        for depth in stages:
            stage_levels = levels[:depth]
            start = q
            best: _Attempt | None = None
            solved = False
            while True:
                initial = None
                if start is q and known:
                    self.kin.update_jacobians(q)
                    initial = known + [
                        self._evaluate_level(level) for level in stage_levels[len(known) :]
                    ]
                attempt, spent, timed_out = self._descend(
                    start, stage_levels, rng, deadline, initial
                )
                iterations += spent
                if best is None or attempt.rank < best.rank:
                    best = attempt
                if self._first_violated(attempt.evaluations) is None:
                    solved = True
                    break
                if timed_out or restarts >= options.max_restarts:
                    break
                restarts += 1
                start = self._perturb(q, rng, restarts)
            assert best is not None
            if not solved:
                return self._failure(best, levels, depth, iterations, restarts, timed_out)
            q, known = best.q, best.evaluations
        worst = max(
            (max(e.position_violation, e.orientation_violation) for lv in known for e in lv),
            default=0.0,
        )
        return ProjectionResult(q, True, iterations, restarts, None, worst, None)

    def _descend(
        self,
        q: FloatArray,
        levels: list[list[BoundConstraint]],
        rng: np.random.Generator,
        deadline: float | None,
        initial: list[list[Evaluation]] | None = None,
    ) -> tuple[_Attempt, int, bool]:
        """Descent from ``q`` with null-space kicks: (best attempt, iterations, timed out).

        ``initial``, when given, holds the evaluations of ``levels`` at ``q`` (with Jacobians).
        """
        options = self.options
        history: list[float] = []  # lowest merit (summed violations) so far, per iteration
        lowest = np.inf
        kicks = 0
        best: _Attempt | None = None
        for iteration in range(options.max_iterations + 1):
            if iteration == 0 and initial is not None:
                evaluations = initial
            else:
                evaluations = self._evaluate(q, levels, jacobian=True)
            rank = self._rank(evaluations)
            merit = sum(rank)
            lowest = min(lowest, merit)
            if best is None or rank < best.rank:
                best = _Attempt(q, rank, evaluations)
            first = self._first_violated(evaluations)
            if first is None:
                return _Attempt(q, rank, evaluations), iteration, False
            if iteration == options.max_iterations:
                break
            if deadline is not None and time.perf_counter() > deadline:
                return best, iteration, True
            tasks = self._tasks(evaluations)
            history.append(lowest)
            stalled = (
                len(history) > options.stall_iterations
                and history[-1] > options.stall_ratio * history[-1 - options.stall_iterations]
            )
            if stalled:
                if kicks >= options.max_kicks:
                    return best, iteration, False
                kicks += 1
                history.clear()
                q = self._kick(best.q, levels[:first], rng)
                continue
            q, _ = self._step(q, tasks)
        assert best is not None
        return best, options.max_iterations, False

    def _kick(
        self, q: FloatArray, satisfied: list[list[BoundConstraint]], rng: np.random.Generator
    ) -> FloatArray:
        """``q`` moved by a random velocity in the null space of the satisfied levels."""
        n = len(self.columns)
        v = rng.normal(0.0, self.options.kick_size, n)
        if satisfied:
            evaluations = self._evaluate(q, satisfied, jacobian=True)
            jac = np.vstack(
                [e.jacobian for level in evaluations for e in level if e.jacobian is not None]
            )
            if len(jac):
                system = jac @ jac.T
                system.flat[:: system.shape[0] + 1] += self.options.nullspace_damping**2
                v = v - jac.T @ _solve_spd(system, jac @ v)
        return self._integrate(q, self._limit_step(v))

    def _failure(
        self,
        best: _Attempt,
        levels: list[list[BoundConstraint]],
        depth: int,
        iterations: int,
        restarts: int,
        timed_out: bool,
    ) -> ProjectionResult:
        first = self._first_violated(best.evaluations)
        assert first is not None
        level = best.evaluations[first]
        names = ", ".join(c.name for c in levels[first])
        position = max(e.position_violation for e in level)
        orientation = max(e.orientation_violation for e in level)
        worst = max(
            max(e.position_violation, e.orientation_violation)
            for stage_level in best.evaluations
            for e in stage_level
        )
        why = "time limit reached" if timed_out else "no progress"
        reason = (
            f"level {first} ({names}) still {position:.3g} m / {orientation:.3g} rad outside "
            f"its volume ({why} after {iterations} iterations, {restarts} restarts; "
            f"stage with {depth} levels)"
        )
        return ProjectionResult(best.q, False, iterations, restarts, first, worst, reason)
