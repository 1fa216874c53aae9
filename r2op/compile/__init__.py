"""The compiler: validated operations → per-subtask ordered constraint stacks.

The constraint sort (Baker et al., "Robonaut 2 and You", Sec. IV-A, Fig. 3) is in
:mod:`r2op.compile.sort`.
"""

from r2op.compile.sort import (
    WORLD,
    ConstraintOrder,
    CyclicConstraintsError,
    Sortable,
    SortItem,
    constraint_sort,
    frame_graph,
    sort_constraints,
)

__all__ = [
    "WORLD",
    "ConstraintOrder",
    "CyclicConstraintsError",
    "SortItem",
    "Sortable",
    "constraint_sort",
    "frame_graph",
    "sort_constraints",
]
