"""A sorted constraint stack bound to one subtask's ambient space, evaluated by the kernel.

The planner works on ambient points ``x`` (:mod:`r2op.plan.space`). A :class:`BoundStack` holds
one sorted stack (global constraints, then relative ones) as the kernel's ``Stack`` over the
subtask's space and answers what the planner asks of it: project a point onto the stack, the
violations at a point or at many, and the stacked residual and its Jacobian that OMPL's
constrained spaces call (as residuals for projection, as coordinates for equations).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from r2op.plan import kernel
from r2op.plan.constraints import PoseConstraint
from r2op.plan.projection import SEED_BOUND, ProjectionOptions, failure_reason, stages_of
from r2op.plan.space import AmbientSpace

FloatArray = npt.NDArray[np.float64]
Ordering = Literal["sorted", "single_level"]


@dataclass(frozen=True)
class StackProjection:
    """A projection onto a :class:`BoundStack`.

    Attributes:
        x: the projected point (on failure: the best one found).
        success: every constraint holds within the projection tolerances.
        iterations: IK iterations spent.
        failed_level: the first level still violated (``None`` on success).
        reason: why it failed, for people (``None`` on success).
    """

    x: FloatArray
    success: bool
    iterations: int
    failed_level: int | None
    reason: str | None


class BoundStack:
    """A sorted stack on one ambient space.

    Args:
        space: the subtask's ambient space (its bounds bound the projection).
        globals_, relatives: the stack in sorted order.
        options: projection options.
        ordering: ``sorted`` (the paper's: each global a level, solved together, then one
            relative at a time) or ``single_level`` (ablation: one level, in reverse order).
        bounds: (lower, upper) bounds of the projection instead of the space's; equal bounds
            hold a coordinate (a joint-space goal's joints).
    """

    def __init__(
        self,
        space: AmbientSpace,
        globals_: Sequence[PoseConstraint],
        relatives: Sequence[PoseConstraint],
        options: ProjectionOptions,
        ordering: Ordering = "sorted",
        bounds: tuple[FloatArray, FloatArray] | None = None,
    ) -> None:
        self.space = space
        lower, upper = bounds if bounds is not None else (space.lower, space.upper)
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self.globals_ = tuple(globals_)
        self.relatives = tuple(relatives)
        self.constraints = (*self.globals_, *self.relatives)
        self.options = options
        robot = space.robot
        if ordering == "single_level":
            order = list(reversed(range(len(self.constraints))))
            levels = [order] if order else []
            stages = [1] if order else []
        else:
            levels = [[k] for k in range(len(self.constraints))]
            stages = stages_of(len(self.globals_), len(self.relatives))
        self.level_names = [", ".join(self.constraints[k].name for k in lv) for lv in levels]
        self._levels = levels
        bound = [kernel.constraint(robot, c) for c in self.constraints]
        self.row_counts: tuple[int, ...] = tuple(int(b.rows) for b in bound)
        """Rows of each constraint, in stack order."""
        self._stack = kernel.Stack(
            space.kernel,
            bound,
            levels,
            stages,
            self.lower,
            self.upper,
        )
        self._stack.options = options.to_kernel()
        self.rows: int = int(self._stack.rows)

    def project(self, x: FloatArray, rng: np.random.Generator) -> StackProjection:
        """Project ``x`` onto the stack, within the space's bounds."""
        x = np.asarray(x, dtype=float)
        if not self.constraints:
            return StackProjection(np.clip(x, self.lower, self.upper), True, 0, None, None)
        result = self._stack.project(x, int(rng.integers(SEED_BOUND)))
        if result.success:
            return StackProjection(np.asarray(result.x), True, result.iterations, None, None)
        return StackProjection(
            np.asarray(result.x),
            False,
            result.iterations,
            result.failed_level,
            failure_reason(self.level_names, result),
        )

    def violations(self, x: FloatArray) -> list[tuple[str, float, float]]:
        """Per constraint: (name, position violation [m], orientation violation [rad])."""
        if not self.constraints:
            return []
        position, orientation = self._stack.violations(np.asarray(x, dtype=float))
        return [
            (c.name, float(p), float(o))
            for c, p, o in zip(self.constraints, position, orientation, strict=True)
        ]

    def level_violations(self, x: FloatArray) -> list[tuple[float, float]]:
        """Per level: the largest (position [m], orientation [rad]) violation at ``x``."""
        items = self.violations(x)
        return [
            (max(items[k][1] for k in level), max(items[k][2] for k in level))
            for level in self._levels
        ]

    def worst(self, x: FloatArray) -> tuple[float, float]:
        """Largest (position [m], orientation [rad]) violation at ``x``."""
        items = self.violations(x)
        return max((p for _, p, _ in items), default=0.0), max(
            (o for _, _, o in items), default=0.0
        )

    def worst_many(self, xs: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Largest position [m] and orientation [rad] violation at each of ``xs`` (N × dim)."""
        n = len(xs)
        if not self.constraints or not n:
            return np.zeros(n), np.zeros(n)
        position, orientation = self._stack.worst_many(np.asarray(xs, dtype=float))
        return np.asarray(position), np.asarray(orientation)

    def satisfied(self, x: FloatArray, tolerance: tuple[float, float]) -> bool:
        """True when every constraint holds at ``x`` within ``tolerance`` (m, rad)."""
        if not self.constraints:
            return True
        return bool(self._stack.satisfied(np.asarray(x, dtype=float), *tolerance))

    def residual_into(self, x: FloatArray, out: FloatArray, equality: bool) -> None:
        """Write the stacked residuals (``equality``: the coordinates) at ``x`` into ``out``;
        with fewer outputs than rows, ``out[0]`` is the norm and the rest zero."""
        self._stack.function_into(x, out, equality)

    def jacobian_into(self, x: FloatArray, out: FloatArray, equality: bool) -> None:
        """Write ``∂residual/∂x`` (``equality``: ``∂coordinates/∂x``) into ``out``."""
        self._stack.jacobian_into(x, out, equality)

    def residual(self, x: FloatArray, equality: bool = False) -> FloatArray:
        """The stacked residuals (or coordinates) at ``x``."""
        value: FloatArray = self._stack.function(np.asarray(x, dtype=float), equality)
        return value

    def jacobian(self, x: FloatArray, equality: bool = False) -> FloatArray:
        """``∂residual/∂x`` (rows × dimension), or ``∂coordinates/∂x``."""
        value: FloatArray = self._stack.jacobian(np.asarray(x, dtype=float), equality)
        return value
