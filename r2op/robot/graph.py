"""The kinematic graph K = (F, R): frames and the parent–child edges between them.

Nodes are frame names (robot links; scene objects and ``world`` join in the compiler); an
edge (u, v) means frame v is placed relative to frame u, through a joint that may move.
This is the input of the constraint sort and of the chain checks of the validator.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass, field
from typing import Final, TypeVar

from r2op.errors import FrameNotFound
from r2op.robot.urdf import UrdfTree

T = TypeVar("T")

WORLD: Final = "world"
"""The name of the world frame: the base of global constraints and of free frames (the
floating base, free objects), a root of its own; never a robot link."""


@dataclass(frozen=True, slots=True)
class Edge:
    """Frame ``child`` placed relative to frame ``parent``.

    Attributes:
        parent: parent frame.
        child: child frame.
        joint: the joint between them (``None`` for a rigid attachment).
        moves: the joint has a degree of freedom.
    """

    parent: str
    child: str
    joint: str | None = None
    moves: bool = False


@dataclass
class KinematicGraph:
    """A forest of frames with parent–child edges, queried as an undirected graph.

    Queries without extra edges (adjacency, distances from a frame, subtrees) are cached
    until the graph changes: a compiler sorts thousands of subtasks' constraints on one
    graph. Their results are shared: do not change them.
    """

    edges: dict[str, Edge] = field(default_factory=dict)  # keyed by child frame
    frames: dict[str, None] = field(default_factory=dict)  # insertion-ordered set
    _cache: dict[object, object] = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def from_urdf(cls, tree: UrdfTree) -> KinematicGraph:
        """The link tree of a URDF."""
        graph = cls()
        for link in tree.links:
            graph.add_frame(link)
        for joint in tree.joints:
            graph.add_edge(Edge(joint.parent, joint.child, joint.name, joint.moves))
        return graph

    def copy(self) -> KinematicGraph:
        """A copy that can be extended without changing this graph."""
        return KinematicGraph(dict(self.edges), dict(self.frames))

    def add_frame(self, name: str) -> None:
        """Add a frame with no parent (a root)."""
        if name not in self.frames:
            self.frames[name] = None
            self._cache.clear()

    def add_edge(self, edge: Edge) -> None:
        """Add (or replace) the edge that places ``edge.child``."""
        self.add_frame(edge.parent)
        self.add_frame(edge.child)
        self.edges[edge.child] = edge
        self._cache.clear()

    def __contains__(self, frame: object) -> bool:
        return frame in self.frames

    def require(self, frame: str) -> None:
        """Raise FrameNotFound (with suggestions) unless ``frame`` is in the graph."""
        if frame not in self.frames:
            raise FrameNotFound(frame, self.frames)

    def parent(self, frame: str) -> str | None:
        """The parent of ``frame`` (``None`` for a root)."""
        edge = self.edges.get(frame)
        return edge.parent if edge else None

    def neighbours(self, frame: str) -> list[str]:
        """Parent and children of ``frame``: K_B, the graph with every edge also reversed."""
        return list(self.adjacency().get(frame, ()))

    def adjacency(self, extra: Iterable[tuple[str, str]] = ()) -> dict[str, list[str]]:
        """Undirected adjacency lists, plus ``extra`` undirected edges, in a stable order
        (without ``extra``, the cached, shared lists)."""
        extra = tuple(extra)
        if not extra and "adjacency" in self._cache:
            return self._cache["adjacency"]  # type: ignore[return-value]
        adjacency: dict[str, list[str]] = {frame: [] for frame in self.frames}
        for edge in self.edges.values():
            adjacency[edge.parent].append(edge.child)
            adjacency[edge.child].append(edge.parent)
        for a, b in extra:
            adjacency.setdefault(a, []).append(b)
            adjacency.setdefault(b, []).append(a)
        if not extra:
            self._cache["adjacency"] = adjacency
        return adjacency

    def distances(self, source: str, extra: Iterable[tuple[str, str]] = ()) -> dict[str, int]:
        """Breadth-first edge counts from ``source`` to every reachable frame."""
        self.require(source)
        extra = tuple(extra)
        key = ("distances", source)
        if not extra and key in self._cache:
            return self._cache[key]  # type: ignore[return-value]
        adjacency = self.adjacency(extra)
        distance = {source: 0}
        queue = deque([source])
        while queue:
            frame = queue.popleft()
            for other in adjacency[frame]:
                if other not in distance:
                    distance[other] = distance[frame] + 1
                    queue.append(other)
        if not extra:
            self._cache[key] = distance
        return distance

    def ancestors(self, frame: str) -> list[str]:
        """``frame`` and its ancestors up to its root, nearest first."""
        self.require(frame)
        chain = [frame]
        while (parent := self.parent(chain[-1])) is not None:
            chain.append(parent)
        return chain

    def path(self, a: str, b: str) -> list[Edge]:
        """The edges on the tree path from ``a`` to ``b``, in order from ``a``.

        Raises:
            FrameNotFound: either frame is missing.
            ValueError: the frames are in different trees.
        """
        up_a, up_b = self.ancestors(a), self.ancestors(b)
        common = next((f for f in up_a if f in set(up_b)), None)
        if common is None:
            raise ValueError(f"{a} and {b} are not connected")
        rising = [self.edges[f] for f in up_a[: up_a.index(common)]]
        falling = [self.edges[f] for f in reversed(up_b[: up_b.index(common)])]
        return rising + falling

    def moving_joints_between(self, a: str, b: str) -> list[str]:
        """Names of the moving joints on the path from ``a`` to ``b``, in order from ``a``."""
        joints = self.cached(
            ("moving joints", a, b),
            lambda: tuple(e.joint for e in self.path(a, b) if e.moves and e.joint is not None),
        )
        return list(joints)

    def subtree(self, frame: str) -> list[str]:
        """``frame`` and all its descendants, depth first."""
        self.require(frame)
        return list(self.cached(("subtree", frame), lambda: tuple(self._subtree(frame))))

    def subtree_set(self, frame: str) -> frozenset[str]:
        """``frame`` and all its descendants, as a set (cached)."""
        self.require(frame)
        return self.cached(("subtree set", frame), lambda: frozenset(self._subtree(frame)))

    def _subtree(self, frame: str) -> list[str]:
        children = self._children()
        out: list[str] = []
        stack = [frame]
        while stack:
            node = stack.pop()
            out.append(node)
            stack.extend(reversed(children.get(node, [])))
        return out

    def cached(self, key: Hashable, compute: Callable[[], T]) -> T:
        """``compute()``, memoised under ``key`` until the graph changes (for queries of
        other modules that depend only on the graph and ``key``)."""
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]  # type: ignore[return-value]

    def _children(self) -> dict[str, list[str]]:
        cached = self._cache.get("children")
        if cached is None:
            children: dict[str, list[str]] = {}
            for edge in self.edges.values():
                children.setdefault(edge.parent, []).append(edge.child)
            self._cache["children"] = cached = children
        return cached  # type: ignore[return-value]
