"""Planning: constraint maths, projection onto sorted stacks, and the subtask planner.

``constraints`` defines pose constraints c(i, j) with their residuals, task errors and exact
Jacobians; ``projection`` moves configurations onto a stack by hierarchical damped-least-squares
IK with relative constraints added incrementally. Both import pinocchio. The planner
(:func:`plan`, :class:`PlanningProblem`, :class:`PlanningOptions`, :class:`PlanResult`) is
loaded lazily on first use, so importing this package does not import OMPL.
"""

from typing import TYPE_CHECKING, Any

from r2op.plan.constraints import (
    BoundConstraint,
    Evaluation,
    FrameRef,
    PoseConstraint,
    PositionVolume,
)
from r2op.plan.projection import (
    ProjectionOptions,
    ProjectionResult,
    Projector,
    hierarchical_dls,
)

if TYPE_CHECKING:
    from r2op.plan.planner import PlanningOptions, PlanningProblem, PlanResult, PlanStats, plan

_LAZY = {"PlanningOptions", "PlanningProblem", "PlanResult", "PlanStats", "plan"}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        from r2op.plan import planner

        return getattr(planner, name)
    raise AttributeError(f"module 'r2op.plan' has no attribute {name!r}")


__all__ = [
    "BoundConstraint",
    "Evaluation",
    "FrameRef",
    "PlanResult",
    "PlanStats",
    "PlanningOptions",
    "PlanningProblem",
    "PoseConstraint",
    "PositionVolume",
    "ProjectionOptions",
    "ProjectionResult",
    "Projector",
    "hierarchical_dls",
    "plan",
]
