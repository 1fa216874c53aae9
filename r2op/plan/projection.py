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
* **Bounds**: coordinates that a step would carry past a bound (joint limits; the workspace
  and rotation chart of a floating base) are moved exactly to it and removed from the active
  set for the rest of that step (the others are re-solved for the remaining error); finally
  the state is clamped.

The solver runs in the compiled kernel (``kernel/projection.hpp``, about 15 µs for a
three-iteration projection onto an R2 stance) in the ambient coordinates of
:mod:`r2op.plan.space`: only the active coordinates move (a planning group's joints, plus the
floating base when the group floats it). Work is bounded by iterations, restarts and kicks,
never by the clock; randomness comes only from the ``numpy.random.Generator`` passed in.
Unsolvable stacks return a failed :class:`ProjectionResult` with a reason; nothing raises.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from r2op.plan import kernel
from r2op.plan.constraints import PoseConstraint
from r2op.robot.model import BASE_NQ, BASE_NV, Robot

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]
Level = PoseConstraint | Sequence[PoseConstraint]
SEED_BOUND = 2**63
"""Kernel seeds are drawn from the caller's generator in [0, SEED_BOUND)."""


@dataclass(frozen=True)
class ProjectionOptions:
    """Options of :class:`Projector` (and of the planner's stacks).

    Attributes:
        position_tolerance: slack [m] on the position violation counted as satisfied.
        orientation_tolerance: slack [rad] on the orientation violation.
        max_iterations: IK iterations per attempt (one attempt per stage and restart).
        damping: λ of the damped least squares [m or rad].
        nullspace_damping: damping of the null-space projectors; must be far below
            ``damping`` or conflicting lower levels leak into higher ones.
        margin: where a violated row aims, as a fraction of its half-width inside the bound:
            1 = the volume's centre (the paper's choice), 0 = its boundary.
        max_step: largest change of one coordinate per iteration [rad or m].
        max_position_error: largest position task error followed per iteration [m].
        max_orientation_error: largest orientation task error per iteration [rad].
        limits: ``saturate`` (coordinates reaching a bound leave the active set for the step,
            the others are re-solved) or ``clamp`` (plain clamping after the step).
        stall_iterations: iterations without enough progress that count as a stall.
        stall_ratio: progress means the best merit fell below ``stall_ratio`` × its value
            ``stall_iterations`` ago.
        max_kicks: random null-space velocities tried per attempt before a restart.
        kick_size: standard deviation of a random null-space velocity [rad or m].
        max_restarts: random restarts per projection (over all stages).
        restart_sigma: standard deviation [rad] of the Gaussian perturbation of the active
            joints at the first restart of a stage; restart k uses ``k × restart_sigma``, so
            restarts search further from the seed as they fail.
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

    def __post_init__(self) -> None:
        if not 0.0 <= self.margin <= 1.0:
            raise ValueError("margin must be within [0, 1]")
        if self.max_iterations < 1 or self.max_restarts < 0 or self.max_kicks < 0:
            raise ValueError("iteration, restart and kick counts must be non-negative")
        if not self.damping > 0 or not self.max_step > 0:
            raise ValueError("damping and max_step must be positive")
        if not 0 < self.nullspace_damping <= self.damping:
            raise ValueError("nullspace_damping must be positive and at most damping")

    def to_kernel(self) -> kernel.ProjectionOptions:
        """The same options as the kernel's struct."""
        out = kernel.ProjectionOptions()
        for name in (
            "position_tolerance",
            "orientation_tolerance",
            "max_iterations",
            "damping",
            "nullspace_damping",
            "margin",
            "max_step",
            "max_position_error",
            "max_orientation_error",
            "stall_iterations",
            "stall_ratio",
            "max_kicks",
            "kick_size",
            "max_restarts",
            "restart_sigma",
        ):
            setattr(out, name, getattr(self, name))
        out.saturate = self.limits == "saturate"
        return out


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
    null = damping * 1e-3 if nullspace_damping is None else nullspace_damping
    jacobians = [np.asarray(j, dtype=float).reshape(-1, n) for j, _ in tasks]
    errors = [np.asarray(e, dtype=float).reshape(-1) for _, e in tasks]
    v, projectors = kernel.hierarchical_dls(jacobians, errors, damping, n, null)
    return v, [None, *projectors[1:]]


def stages_of(n_globals: int, n_relatives: int) -> list[int]:
    """The stages of a sorted stack: the globals together, then one relative at a time
    (each stage is the number of levels it solves)."""
    stages = [n_globals] if n_globals else []
    return stages + list(range(n_globals + 1, n_globals + n_relatives + 1))


def failure_reason(names: Sequence[str], result: kernel.ProjectionResult) -> str:
    """People's words for a failed kernel projection (``names``: per level, its constraints)."""
    return (
        f"level {result.failed_level} ({names[result.failed_level]}) still "
        f"{result.failed_position:.3g} m / {result.failed_orientation:.3g} rad outside its "
        f"volume (no progress after {result.iterations} iterations, {result.restarts} restarts; "
        f"stage with {result.stage_depth} levels)"
    )


class Projector:
    """Projects configurations onto sorted constraint stacks (Section IV-B).

    Args:
        robot: the robot.
        active: the velocity coordinates that may move: a boolean mask over ``v``
            (length ``robot.nv``), or joint names (then ``floating_base`` adds the six base
            coordinates).
        floating_base: with joint names, also move the free-flyer base.
        options: solver options.

    Each constraint is bound to the kernel once per projector (a cache keyed by the
    constraint object), so projecting often onto the same stack converts nothing again.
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
        if isinstance(active, np.ndarray):
            mask = np.asarray(active, dtype=bool)
            if mask.shape != (robot.nv,):
                raise ValueError(f"the active mask must have {robot.nv} entries")
            if mask[:BASE_NV].any() and not mask[:BASE_NV].all():
                raise ValueError("the base moves with all six coordinates or none")
        else:
            mask = np.zeros(robot.nv, dtype=bool)
            mask[[robot.v_index(name) for name in active]] = True
            mask[:BASE_NV] = floating_base
        self.active = mask
        self._floating = bool(mask[:BASE_NV].all())
        self._joint_q: IntArray = np.flatnonzero(mask[BASE_NV:]).astype(np.int64) + BASE_NQ
        self._tree = kernel.tree(robot)
        self._kernel_options = self.options.to_kernel()
        self._bound: dict[int, tuple[PoseConstraint, kernel.Constraint]] = {}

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

    def bind(self, constraint: PoseConstraint) -> kernel.Constraint:
        """``constraint`` in the kernel's terms, converted once."""
        hit = self._bound.get(id(constraint))
        if hit is None or hit[0] is not constraint:
            hit = (constraint, kernel.constraint(self.robot, constraint))
            self._bound[id(constraint)] = hit
        return hit[1]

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
        levels = [*globals_, *relatives]
        return self._run(q0, levels, stages_of(len(globals_), len(relatives)), rng)

    def solve(
        self, q0: FloatArray, levels: Sequence[Level], rng: np.random.Generator
    ) -> ProjectionResult:
        """Project ``q0`` onto one hierarchy of ``levels`` at once (no incremental stages)."""
        return self._run(q0, levels, [len(levels)] if levels else [], rng)

    def satisfies(
        self,
        q: FloatArray,
        constraints: Sequence[PoseConstraint],
        tolerance: tuple[float, float] | None = None,
    ) -> bool:
        """True when every constraint holds at ``q`` within ``tolerance`` ((m, rad))."""
        if not constraints:
            return True
        position_tol, orientation_tol = tolerance or (
            self.options.position_tolerance,
            self.options.orientation_tolerance,
        )
        stack, space = self._stack(q, [list(constraints)], [1])
        return bool(stack.satisfied(space.to_x(q), position_tol, orientation_tol))

    # ------------------------------------------------------------------ internals

    def _stack(
        self, q0: FloatArray, levels: Sequence[Sequence[PoseConstraint]], stages: list[int]
    ) -> tuple[kernel.Stack, kernel.Space]:
        q0 = np.asarray(q0, dtype=float)
        space = kernel.space(self.robot, q0, self._joint_q.tolist(), self._floating)
        bound: list[kernel.Constraint] = []
        indices: list[list[int]] = []
        for level in levels:
            indices.append(list(range(len(bound), len(bound) + len(level))))
            bound.extend(self.bind(c) for c in level)
        n_base = BASE_NV if self._floating else 0
        lower = np.concatenate(
            [np.full(n_base, -math.inf), self.robot.lower[self._joint_q - BASE_NQ]]
        )
        upper = np.concatenate(
            [np.full(n_base, math.inf), self.robot.upper[self._joint_q - BASE_NQ]]
        )
        if self._floating:
            lower[3:6], upper[3:6] = -math.pi, math.pi
        stack = kernel.Stack(space, bound, indices, stages, lower, upper)
        stack.options = self._kernel_options
        return stack, space

    def _run(
        self,
        q0: FloatArray,
        levels: Sequence[Level],
        stages: list[int],
        rng: np.random.Generator,
    ) -> ProjectionResult:
        grouped = [
            [level] if isinstance(level, PoseConstraint) else list(level) for level in levels
        ]
        q_start = np.array(q0, dtype=float)
        joints = self._joint_q
        q_start[joints] = np.clip(
            q_start[joints], self.robot.lower[joints - BASE_NQ], self.robot.upper[joints - BASE_NQ]
        )
        if not any(grouped):
            return ProjectionResult(q_start, True, 0, 0, None, 0.0, None)
        stack, space = self._stack(q_start, grouped, stages)
        result = stack.project(space.to_x(q_start), int(rng.integers(SEED_BOUND)))
        q = space.to_q(result.x)
        if result.success:
            return ProjectionResult(
                q, True, result.iterations, result.restarts, None, result.worst_violation, None
            )
        names = [", ".join(c.name for c in level) for level in grouped]
        return ProjectionResult(
            q,
            False,
            result.iterations,
            result.restarts,
            result.failed_level,
            result.worst_violation,
            failure_reason(names, result),
        )
