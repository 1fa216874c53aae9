"""The per-subtask analysis shared by the checker and the compiler: which frame roots each
subtask and what moves (:mod:`root`), the constraint sort (Baker et al., "Robonaut 2 and You",
Sec. IV-A, Fig. 3; :mod:`sort`), the constraint stacks of each subtask (:mod:`entries`),
collected by :mod:`stacks`, merged by :mod:`merge` and sequenced by :mod:`sequencing`,
position volumes (:mod:`volumes`) and the small rigid-body maths the checks need without
numpy (:mod:`geometry`).
"""

from r2op.analysis.sort import (
    ConstraintOrder,
    CyclicConstraintsError,
    Sortable,
    SortItem,
    constraint_sort,
    frame_graph,
    sort_constraints,
)

__all__ = [
    "ConstraintOrder",
    "CyclicConstraintsError",
    "SortItem",
    "Sortable",
    "constraint_sort",
    "frame_graph",
    "sort_constraints",
]
