"""CONSTRAINTSORT: the order in which a subtask's constraints are solved.

An implementation of the procedure of Baker et al., "Robonaut 2 and You", Sec. IV-A and
Fig. 3, with the choices the figure leaves open made explicit (see ``docs/concepts.md``,
"Constraint sorting"):

1. K_B: the kinematic graph with every edge also reversed.
2. D_fR: breadth-first distance of every frame from the root frame f_R in K_B.
3. The global constraints C_G, ascending by D_fR of their constrained frame
   (ties: constrained frame name, base frame name, source order).
4. K_R: K_B plus an edge base—frame for every relative constraint.
5. D_R(f) = min over the sorted C_G (index k) of dist_K_R(constrained frame, f) + k.
   The figure says "distance from f_i" (the base frame); for a global constraint that is
   ``world`` or a free scene object, which is not connected to the robot, so every distance
   would be infinite. The constrained frame j is used instead.
6. The relative constraints C_R, ascending by D_R of their base frame (ties: constrained
   frame name, base frame name, source order), then a stable topological pass so that a
   constraint is solved after every relative constraint whose constrained frame is on the
   rigid body of its base frame. Frames at D = ∞ sort last.

The sort knows nothing of the YAML models: it needs only ``frame``, ``base``, ``relative`` and
``order`` from each constraint (the :class:`Sortable` protocol).
"""

from __future__ import annotations

import heapq
import itertools
import math
from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Generic, Protocol, TypeVar

from r2op.errors import FrameNotFound, R2opError
from r2op.robot.graph import WORLD, Edge, KinematicGraph

_SortKey = tuple[float, str, str, int]


class Sortable(Protocol):
    """What the sort reads from a constraint c_i^j."""

    @property
    def frame(self) -> str:
        """The constrained frame j."""
        ...

    @property
    def base(self) -> str:
        """The base frame i: ``world``, a scene object, or a robot frame."""
        ...

    @property
    def relative(self) -> bool:
        """True when the base moves with the robot (a robot frame or an attached object)."""
        ...

    @property
    def order(self) -> int:
        """Source order; the last tie-break. Should be unique within one sort."""
        ...


T = TypeVar("T", bound=Sortable)


@dataclass(frozen=True, slots=True)
class SortItem:
    """A plain :class:`Sortable`, for callers without a constraint model of their own.

    Attributes:
        frame: the constrained frame j.
        base: the base frame i (``world``, a scene object, or a robot frame).
        relative: the base moves with the robot (a robot frame or an attached object).
        order: source order, for ties.
        name: shown in :class:`CyclicConstraintsError` messages when set.
    """

    frame: str
    base: str
    relative: bool
    order: int
    name: str | None = None


def _label(constraint: Sortable) -> str:
    name = getattr(constraint, "name", None)
    if isinstance(name, str) and name:
        return f'"{name}"'
    return f"({constraint.frame} relative to {constraint.base})"


class CyclicConstraintsError(R2opError):
    """Relative constraints that depend on each other in a cycle, so none can be solved first.

    The validator rejects these before compiling; the sort raises rather than guess.

    Attributes:
        cycle: the constraints of one cycle, each one's frame on the rigid body of the next
            one's base frame, starting with the one that sorts first.
    """

    def __init__(self, cycle: Sequence[Sortable]) -> None:
        self.cycle: tuple[Sortable, ...] = tuple(cycle)
        super().__init__(str(self))

    def __str__(self) -> str:
        steps = [_label(c) for c in (*self.cycle, self.cycle[0])]
        return "cyclic relative constraints: " + " → ".join(steps)


@dataclass(frozen=True)
class ConstraintOrder(Generic[T]):
    """The result of the sort, with the distances that decided it.

    Attributes:
        constraints: C_G followed by C_R, in solving order.
        keys: for each entry of ``constraints``, its sort distance: D_fR of the constrained
            frame for a global constraint, D_R of the base frame for a relative one; ``None``
            for ∞ (unreachable).
        n_global: how many leading entries of ``constraints`` are global.
        root_distance: D_fR, frame → distance from the root in K_B (unreachable frames absent).
        global_distance: D_R, frame → distance in K_R (unreachable frames absent).
    """

    constraints: tuple[T, ...]
    keys: tuple[int | None, ...]
    n_global: int
    root_distance: Mapping[str, int]
    global_distance: Mapping[str, int]


def _staggered_bfs(
    adjacency: Mapping[str, list[str]],
    sources: Sequence[str],
    extra: Iterable[tuple[str, str]] = (),
) -> dict[str, int]:
    """min over k of (distance from ``sources[k]``) + k, for every reachable frame, in
    ``adjacency`` plus the undirected ``extra`` edges.

    Fig. 3 lines 6–9 run one BFS per global constraint; this is the same map in one pass: a
    breadth-first search in which source k joins the queue when the search reaches level k.
    The queue then still holds frames in nondecreasing distance, so each frame is settled at
    its smallest value, as in Dijkstra's algorithm with unit weights.
    """
    added: dict[str, list[str]] = {}
    for a, b in extra:
        added.setdefault(a, []).append(b)
        added.setdefault(b, []).append(a)
    distance: dict[str, int] = {}
    queue: deque[str] = deque()
    k = 0
    while queue or k < len(sources):
        if k < len(sources) and (not queue or k <= distance[queue[0]]):
            if sources[k] not in distance:  # else it was reached at a distance ≤ k
                distance[sources[k]] = k
                queue.append(sources[k])
            k += 1
            continue
        frame = queue.popleft()
        step = distance[frame] + 1
        for other in itertools.chain(adjacency[frame], added.get(frame, ())):
            if other not in distance:
                distance[other] = step
                queue.append(other)
    return distance


def _rigid_body(graph: KinematicGraph, frame: str) -> str:
    """The topmost frame reached from ``frame`` through parent edges that do not move."""
    for _ in range(len(graph.frames)):
        edge = graph.edges.get(frame)
        if edge is None or edge.moves:
            return frame
        frame = edge.parent
    raise ValueError(f"the kinematic graph has a cycle through {frame}")


def _key(distance: Mapping[str, int], keyed: str, constraint: Sortable) -> _SortKey:
    return (
        distance.get(keyed, math.inf),
        constraint.frame,
        constraint.base,
        constraint.order,
    )


def _dependency_order(graph: KinematicGraph, ranked: Sequence[T]) -> list[T]:
    """Stable topological pass: ``ranked`` reordered so that dependencies come first.

    b depends on a (a ≠ b) when a's constrained frame and b's base frame are on the same rigid
    body (joined by non-moving edges). Among the constraints whose dependencies are placed,
    the one earliest in ``ranked`` goes next, so an order that already respects every
    dependency is returned unchanged.

    Raises:
        CyclicConstraintsError: the dependencies have a cycle.
    """
    bodies = [(_rigid_body(graph, c.frame), _rigid_body(graph, c.base)) for c in ranked]
    by_frame_body: dict[str, list[int]] = {}
    for index, (frame_body, base_body) in enumerate(bodies):
        if frame_body != base_body:  # a constraint within one rigid body moves nothing
            by_frame_body.setdefault(frame_body, []).append(index)
    preds = [
        [p for p in by_frame_body.get(base_body, ()) if p != index]
        for index, (_, base_body) in enumerate(bodies)
    ]
    if not any(preds):
        return list(ranked)
    succs: list[list[int]] = [[] for _ in ranked]
    for index, before in enumerate(preds):
        for p in before:
            succs[p].append(index)
    waiting = [len(before) for before in preds]
    ready = [index for index, count in enumerate(waiting) if count == 0]
    heapq.heapify(ready)
    placed: list[int] = []
    while ready:
        index = heapq.heappop(ready)
        placed.append(index)
        for s in succs[index]:
            waiting[s] -= 1
            if waiting[s] == 0:
                heapq.heappush(ready, s)
    if len(placed) < len(ranked):
        raise CyclicConstraintsError([ranked[i] for i in _cycle(preds, set(placed))])
    return [ranked[i] for i in placed]


def _cycle(preds: Sequence[Sequence[int]], placed: set[int]) -> list[int]:
    """One dependency cycle among the unplaced indices, in dependency order, smallest first.

    Every unplaced index has an unplaced predecessor, so walking back from the smallest one
    (always to the smallest unplaced predecessor) must revisit an index.
    """
    remaining = [i for i in range(len(preds)) if i not in placed]
    index = remaining[0]
    seen: dict[int, int] = {}
    walk: list[int] = []
    while index not in seen:
        seen[index] = len(walk)
        walk.append(index)
        index = min(p for p in preds[index] if p not in placed)
    cycle = walk[seen[index] :][::-1]
    start = cycle.index(min(cycle))
    return cycle[start:] + cycle[:start]


def sort_constraints(
    graph: KinematicGraph, root: str, constraints: Sequence[T]
) -> ConstraintOrder[T]:
    """CONSTRAINTSORT (Baker et al., "Robonaut 2 and You", Fig. 3), with its distances.

    Args:
        graph: the frame graph K: robot links plus ``world`` and scene objects (see
            :func:`frame_graph`).
        root: the root frame f_R (the fixed gripper, or the torso for upper-body motion).
        constraints: global and relative constraints in any order.

    Returns:
        The global constraints, then the relative ones, in solving order, with their keys.
        The result does not depend on the order of ``constraints`` (given unique ``order``).

    Raises:
        FrameNotFound: the root, a constrained frame, or a relative base is not in ``graph``.
        CyclicConstraintsError: relative constraints depend on each other in a cycle.
    """
    graph.require(root)
    global_cs = [c for c in constraints if not c.relative]
    relative_cs = [c for c in constraints if c.relative]
    for c in constraints:
        graph.require(c.frame)
    for c in relative_cs:
        graph.require(c.base)

    d_root = graph.distances(root)  # steps 1-2: K_B and a breadth-first search (cached)
    global_cs.sort(key=lambda c: _key(d_root, c.frame, c))  # step 3

    # Steps 4-5: K_R is K_B plus an edge per relative constraint; the staggered search
    # depends only on the global frames and those edges, so it is cached on the graph too
    # (operations repeat the same stances: a compile of 3,000 motions makes a few dozen).
    sources = tuple(c.frame for c in global_cs)
    relative_edges = tuple(sorted({(c.base, c.frame) for c in relative_cs}))
    d_r = graph.cached(
        ("staggered", sources, relative_edges),
        lambda: _staggered_bfs(graph.adjacency(), sources, relative_edges),
    )

    relative_cs.sort(key=lambda c: _key(d_r, c.base, c))  # step 6
    relative_cs = _dependency_order(graph, relative_cs)

    keys = [d_root.get(c.frame) for c in global_cs] + [d_r.get(c.base) for c in relative_cs]
    return ConstraintOrder(
        constraints=(*global_cs, *relative_cs),
        keys=tuple(keys),
        n_global=len(global_cs),
        root_distance=d_root,
        global_distance=d_r,
    )


def constraint_sort(graph: KinematicGraph, root: str, constraints: Sequence[T]) -> list[T]:
    """CONSTRAINTSORT (Baker et al., "Robonaut 2 and You", Fig. 3): C_G followed by C_R.

    See :func:`sort_constraints` for the arguments and errors.
    """
    return list(sort_constraints(graph, root, constraints).constraints)


def frame_graph(robot: KinematicGraph, objects: Mapping[str, str | None]) -> KinematicGraph:
    """The robot graph plus ``world`` and scene objects as frames: the K the sort takes.

    Args:
        robot: the robot's link graph (not changed).
        objects: object (or named object frame, e.g. ``ctb/strap_front``) → its parent: the
            link it is attached to, another object (or ``world``) it is fixed to, or ``None``
            for a free object, which stays a root of its own, as ``world`` does. An attachment
            is a rigid edge parent → object.

    Raises:
        ValueError: an object is named like a robot frame or ``world``, or objects are
            attached to each other in a cycle.
        FrameNotFound: a parent is neither a robot frame, ``world``, nor an object.

    The graph is built once per ``robot`` graph and ``objects`` and shared (with the
    searches cached on it): do not change it.
    """
    return robot.cached(
        ("frame_graph", tuple(objects.items())), lambda: _frame_graph(robot, objects)
    )


def _frame_graph(robot: KinematicGraph, objects: Mapping[str, str | None]) -> KinematicGraph:
    graph = robot.copy()
    graph.add_frame(WORLD)
    for name in objects:
        if name in robot or name == WORLD:
            raise ValueError(f'scene object "{name}" has the name of a robot frame or world')
        graph.add_frame(name)
    for name, parent in objects.items():
        if parent is None:
            continue
        if parent not in graph:
            raise FrameNotFound(parent, graph.frames)
        graph.add_edge(Edge(parent, name))
    for name in objects:
        chain = [name]
        while (parent := objects.get(chain[-1])) is not None and parent in objects:
            if parent in chain:
                raise ValueError(
                    "scene objects attached in a cycle: " + " → ".join([*chain, parent])
                )
            chain.append(parent)
    return graph
