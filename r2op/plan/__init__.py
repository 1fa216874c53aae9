"""Planning: constraint maths and projection onto sorted constraint stacks (Section IV).

``constraints`` defines pose constraints c(i, j) with their residuals, task errors and exact
Jacobians; ``projection`` moves configurations onto a stack by hierarchical damped-least-squares
IK with relative constraints added incrementally. Both import pinocchio.
"""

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

__all__ = [
    "BoundConstraint",
    "Evaluation",
    "FrameRef",
    "PoseConstraint",
    "PositionVolume",
    "ProjectionOptions",
    "ProjectionResult",
    "Projector",
    "hierarchical_dls",
]
