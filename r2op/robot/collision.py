"""The collision world: the robot's own geometry, scene objects and attached objects.

Robot geometry comes from ``robot.yaml``'s ``collision:`` block: capsules, spheres, boxes,
cylinders and meshes in each link's frame, padded by ``collision_margin`` (radii grow by it,
box and cylinder sides by twice it, a convex mesh hull is swept by a sphere of it; a mesh
checked by its triangles is not padded). Scene objects are plain data
(:class:`CollisionObject`, :class:`Shape` types) placed in the world frame; an attached object
moves rigidly with a robot link. All of it goes into one pinocchio ``GeometryModel`` holding
every pair of distinct bodies; the active ones are exactly the pairs the
:class:`~r2op.robot.acm.AllowedCollisionMatrix` leaves enabled, checked through pinocchio's
broad phase (a coal dynamic AABB tree). Changing the ACM or attaching only re-activates pairs.

Poses are 4 × 4 homogeneous transforms ``T_a_b`` (frame b in frame a) in metres. Robot
configurations ``q`` are :class:`~r2op.robot.model.Robot`'s (free-flyer base first).

Pairs between two static (world) objects are never checked: they cannot change.
"""

from __future__ import annotations

import dataclasses
import functools
import os
import weakref
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import coal
import numpy as np
import numpy.typing as npt
import pinocchio as pin

from r2op.errors import R2opError
from r2op.robot.acm import AllowedCollisionMatrix
from r2op.robot.description import CollisionShape, padded_extent, padded_radius
from r2op.robot.model import Robot

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


BATCH_THREADS = 4
"""Most threads a batch check (:meth:`CollisionWorld.collisions`) uses."""
POOL_WORTH = 1000
"""Batches smaller than this are checked one at a time until the world has its thread pool:
building the pool costs about as much as 900 checks of R2 (~34 ms)."""


def _threads() -> int:
    """Threads for batch checks: the cores this process may use, at most BATCH_THREADS."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    return max(1, min(BATCH_THREADS, cores))


class CollisionWorldError(R2opError):
    """An inconsistent collision-world request (unknown or duplicate object, bad shape)."""


def _pose(value: FloatArray | Sequence[Sequence[float]] | None) -> FloatArray:
    """A read-only 4 × 4 float copy of ``value`` (identity for ``None``), checked rigid."""
    matrix = np.eye(4) if value is None else np.array(value, dtype=float)
    if matrix.shape != (4, 4) or not np.all(np.isfinite(matrix)):
        raise CollisionWorldError(f"a pose must be a finite 4 × 4 matrix, got {matrix.shape}")
    rotation = matrix[:3, :3]
    if (
        not np.allclose(rotation.T @ rotation, np.eye(3), atol=1e-6)
        or not np.allclose(matrix[3], (0.0, 0.0, 0.0, 1.0))
        or np.linalg.det(rotation) < 0.0
    ):
        raise CollisionWorldError("a pose must be a rigid transform (rotation, translation)")
    matrix.setflags(write=False)
    return matrix


def _positive(name: str, value: float) -> None:
    if not (np.isfinite(value) and value > 0.0):
        raise CollisionWorldError(f"{name} must be positive and finite, got {value}")


@dataclass(frozen=True, eq=False)
class Box:
    """A box of full side lengths ``size`` [m], centred on its frame.

    Attributes:
        size: side lengths along x, y, z [m].
        pose: ``T_object_shape``, the shape frame in the object frame (identity if omitted).
    """

    size: tuple[float, float, float]
    pose: FloatArray = field(default_factory=lambda: _pose(None))

    def __post_init__(self) -> None:
        for value in self.size:
            _positive("box size", value)
        object.__setattr__(self, "pose", _pose(self.pose))


@dataclass(frozen=True, eq=False)
class Sphere:
    """A sphere of ``radius`` [m] about its frame origin.

    Attributes:
        radius: [m].
        pose: ``T_object_shape`` (identity if omitted).
    """

    radius: float
    pose: FloatArray = field(default_factory=lambda: _pose(None))

    def __post_init__(self) -> None:
        _positive("sphere radius", self.radius)
        object.__setattr__(self, "pose", _pose(self.pose))


@dataclass(frozen=True, eq=False)
class Cylinder:
    """A cylinder along its frame's z axis, centred on the origin.

    Attributes:
        radius: [m].
        length: full length along z [m].
        pose: ``T_object_shape`` (identity if omitted).
    """

    radius: float
    length: float
    pose: FloatArray = field(default_factory=lambda: _pose(None))

    def __post_init__(self) -> None:
        _positive("cylinder radius", self.radius)
        _positive("cylinder length", self.length)
        object.__setattr__(self, "pose", _pose(self.pose))


@dataclass(frozen=True, eq=False)
class Capsule:
    """A capsule: points within ``radius`` of a segment of ``length`` along z, centred.

    Attributes:
        radius: [m].
        length: length of the core segment (without the end caps) [m].
        pose: ``T_object_shape`` (identity if omitted).
    """

    radius: float
    length: float
    pose: FloatArray = field(default_factory=lambda: _pose(None))

    def __post_init__(self) -> None:
        _positive("capsule radius", self.radius)
        if not (np.isfinite(self.length) and self.length >= 0.0):
            raise CollisionWorldError(f"capsule length must be ≥ 0, got {self.length}")
        object.__setattr__(self, "pose", _pose(self.pose))


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh: its surface (a body fully inside it is not a contact) or, when
    ``convex``, the solid convex hull of its vertices.

    Attributes:
        vertices: n × 3 vertex positions in the shape frame [m].
        triangles: m × 3 vertex indices.
        pose: ``T_object_shape`` (identity if omitted).
        convex: the shape is the convex hull (then ``triangles`` are the hull's).
        padding: a convex hull's sweep radius [m] (Minkowski sum with a sphere).
    """

    vertices: FloatArray
    triangles: IntArray
    pose: FloatArray = field(default_factory=lambda: _pose(None))
    convex: bool = False
    padding: float = 0.0

    def __post_init__(self) -> None:
        vertices = np.array(self.vertices, dtype=float)
        triangles = np.array(self.triangles, dtype=np.int64)
        if vertices.ndim != 2 or vertices.shape[1] != 3 or len(vertices) < 3:
            raise CollisionWorldError(f"mesh vertices must be n × 3, got {vertices.shape}")
        if triangles.ndim != 2 or triangles.shape[1] != 3 or len(triangles) < 1:
            raise CollisionWorldError(f"mesh triangles must be m × 3, got {triangles.shape}")
        if triangles.min() < 0 or triangles.max() >= len(vertices):
            raise CollisionWorldError("mesh triangle indices out of range")
        vertices.setflags(write=False)
        triangles.setflags(write=False)
        object.__setattr__(self, "vertices", vertices)
        object.__setattr__(self, "triangles", triangles)
        object.__setattr__(self, "pose", _pose(self.pose))

    @classmethod
    def from_file(
        cls,
        path: Path | str,
        scale: float | tuple[float, float, float] = 1.0,
        pose: FloatArray | None = None,
    ) -> Mesh:
        """Load a mesh file (STL; also OBJ, DAE and others coal's assimp loader reads).

        Args:
            path: the file.
            scale: factor(s) applied to the file's coordinates (e.g. 0.001 for millimetres).
            pose: ``T_object_shape``.

        Raises:
            CollisionWorldError: the file is missing or unreadable.
        """
        path = Path(path)
        if not path.is_file():
            raise CollisionWorldError(f"mesh file {path} does not exist")
        factors = np.broadcast_to(np.asarray(scale, dtype=float), (3,)).copy()
        try:
            bvh = coal.MeshLoader().load(str(path), factors)
        except (RuntimeError, ValueError) as error:
            raise CollisionWorldError(f"cannot load mesh {path}: {error}") from error
        vertices = np.array(bvh.vertices(), dtype=float)
        triangles = np.array(
            [[t[0], t[1], t[2]] for t in (bvh.tri_indices(i) for i in range(bvh.num_tris))],
            dtype=np.int64,
        )
        return cls(vertices, triangles, _pose(pose))

    def hull(self, padding: float = 0.0) -> Mesh:
        """The solid convex hull of the vertices, swept by a sphere of ``padding`` [m].

        Raises:
            CollisionWorldError: the vertices are flat (no volume).
        """
        from scipy.spatial import ConvexHull, QhullError

        try:
            hull = ConvexHull(self.vertices)
        except (QhullError, ValueError) as error:
            raise CollisionWorldError(f"a flat mesh has no convex hull: {error}") from error
        used = np.unique(hull.simplices)
        index = np.full(len(self.vertices), -1, dtype=np.int64)
        index[used] = np.arange(len(used))
        return Mesh(self.vertices[used], index[hull.simplices], self.pose, True, padding)


@functools.lru_cache(maxsize=256)
def _mesh_file(path: Path, scale: tuple[float, float, float], convex: bool) -> Mesh:
    """A robot's mesh file, or its convex hull, read (and hulled) once per process."""
    mesh = Mesh.from_file(path, scale)
    return mesh.hull() if convex else mesh


Shape = Box | Sphere | Cylinder | Capsule | Mesh


@dataclass(frozen=True, eq=False)
class CollisionObject:
    """A rigid scene object: named shapes at a world pose.

    Attributes:
        name: unique among objects and robot links.
        pose: ``T_world_object`` (identity if omitted).
        shapes: the shapes, each at its pose in the object frame.
    """

    name: str
    pose: FloatArray = field(default_factory=lambda: _pose(None))
    shapes: tuple[Shape, ...] = ()

    def __post_init__(self) -> None:
        if not self.name:
            raise CollisionWorldError("a scene object needs a name")
        if not self.shapes:
            raise CollisionWorldError(f"scene object {self.name} has no shapes")
        object.__setattr__(self, "pose", _pose(self.pose))
        object.__setattr__(self, "shapes", tuple(self.shapes))

    def moved(self, pose: FloatArray) -> CollisionObject:
        """The same object at world pose ``pose``."""
        return dataclasses.replace(self, pose=_pose(pose))

    def padded(self, margin: float) -> CollisionObject:
        """The same object with every shape grown by ``margin`` [m] (:func:`padded`)."""
        return dataclasses.replace(self, shapes=tuple(padded(s, margin) for s in self.shapes))


def padded(shape: Shape, margin: float) -> Shape:
    """``shape`` grown by ``margin`` [m] on every side, as ``collision_margin`` grows the
    robot's: radii by it, box and cylinder sides by twice it, a convex hull swept by it. A
    mesh checked by its triangles has no inside to grow and is returned as it is."""
    match shape:
        case Box(size=(x, y, z)):
            size = (padded_extent(x, margin), padded_extent(y, margin), padded_extent(z, margin))
            return dataclasses.replace(shape, size=size)
        case Sphere() | Capsule():
            return dataclasses.replace(shape, radius=padded_radius(shape.radius, margin))
        case Cylinder():
            return dataclasses.replace(
                shape,
                radius=padded_radius(shape.radius, margin),
                length=padded_extent(shape.length, margin),
            )
        case Mesh(convex=True):
            return dataclasses.replace(shape, padding=padded_radius(shape.padding, margin))
    return shape


@dataclass(frozen=True, slots=True)
class Contact:
    """Two bodies in contact.

    Attributes:
        a: first body (link or object name).
        b: second body.
        depth: penetration depth [m] (> 0; the largest over the bodies' primitive pairs).
    """

    a: str
    b: str
    depth: float


@dataclass(frozen=True, slots=True)
class Clearance:
    """The closest pair of checked bodies.

    Attributes:
        a: first body.
        b: second body.
        distance: signed distance [m] (negative when they penetrate).
    """

    a: str
    b: str
    distance: float


@dataclass(frozen=True, slots=True)
class _Attachment:
    link: str
    object_in_link: FloatArray
    touch_links: tuple[str, ...]


def _rotation_z_to(axis: FloatArray) -> FloatArray:
    """A rotation taking the z axis onto unit vector ``axis``."""
    z = np.array([0.0, 0.0, 1.0])
    c = float(z @ axis)
    if c > 1.0 - 1e-12:
        return np.eye(3)
    if c < -1.0 + 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    rotation: FloatArray = pin.Quaternion.FromTwoVectors(z, axis).matrix()
    return rotation


def _origin(xyz: Sequence[float], rpy: Sequence[float]) -> FloatArray:
    pose = np.eye(4)
    pose[:3, :3] = pin.rpy.rpyToMatrix(*rpy)
    pose[:3, 3] = xyz
    return pose


def robot_shape(shape: CollisionShape, margin: float = 0.0, folder: Path | None = None) -> Shape:
    """One ``robot.yaml`` primitive as a shape posed in its link frame, padded by ``margin``
    [m] (see the module docstring); mesh files are relative to the robot ``folder``.

    Raises:
        CollisionWorldError: a mesh file is missing or unreadable.
    """
    return padded(_unpadded(shape, folder), margin)


def _unpadded(shape: CollisionShape, folder: Path | None) -> Shape:
    if shape.box is not None:
        box = shape.box
        return Box(box.size, _origin(box.xyz, box.rpy))
    if shape.cylinder is not None:
        c = shape.cylinder
        return Cylinder(c.radius, c.length, _origin(c.xyz, c.rpy))
    if shape.mesh is not None:
        m = shape.mesh
        mesh = _mesh_file((folder or Path.cwd()) / m.file, tuple(m.scale), m.convex)
        return dataclasses.replace(mesh, pose=_origin(m.xyz, m.rpy), padding=0.0)
    if shape.sphere is not None:
        pose = np.eye(4)
        pose[:3, 3] = shape.sphere.center
        return Sphere(shape.sphere.radius, pose)
    assert shape.capsule is not None
    a = np.array(shape.capsule.a, dtype=float)
    b = np.array(shape.capsule.b, dtype=float)
    length = float(np.linalg.norm(b - a))
    pose = np.eye(4)
    pose[:3, 3] = (a + b) / 2.0
    if length >= 1e-9:
        pose[:3, :3] = _rotation_z_to((b - a) / length)
    return Capsule(shape.capsule.radius, length if length >= 1e-9 else 0.0, pose)


def _coal_shape(shape: Shape) -> coal.CollisionGeometry:
    if isinstance(shape, Box):
        return coal.Box(*shape.size)
    if isinstance(shape, Sphere):
        return coal.Sphere(shape.radius)
    if isinstance(shape, Cylinder):
        return coal.Cylinder(shape.radius, shape.length)
    if isinstance(shape, Capsule):
        if shape.length == 0.0:
            return coal.Sphere(shape.radius)
        return coal.Capsule(shape.radius, shape.length)
    if shape.convex:
        convex = coal.ConvexBase.convexHull(list(shape.vertices), True, "Qt")
        convex.setSweptSphereRadius(shape.padding)
        return convex
    bvh = coal.BVHModelOBBRSS()
    bvh.beginModel(len(shape.triangles), len(shape.vertices))
    bvh.addVertices(np.ascontiguousarray(shape.vertices))
    bvh.addTriangles(np.ascontiguousarray(shape.triangles))
    bvh.endModel()
    return bvh


def _se3(matrix: FloatArray) -> pin.SE3:
    return pin.SE3(np.array(matrix[:3, :3]), np.array(matrix[:3, 3]))


_RobotPart = tuple[str, int, int, pin.SE3, coal.CollisionGeometry]
_ROBOT_PARTS: weakref.WeakKeyDictionary[Robot, list[_RobotPart]] = weakref.WeakKeyDictionary()


def _robot_parts(robot: Robot) -> list[_RobotPart]:
    """The robot's collision primitives: (link, parent joint, frame, placement in the joint,
    coal shape), built once per robot (~12 ms for R2) and shared by its worlds (queries
    only read the shapes)."""
    parts = _ROBOT_PARTS.get(robot)
    if parts is not None:
        return parts
    margin = robot.description.collision_margin
    parts = []
    for link, shapes in robot.description.collision.items():
        frame_id = robot.frame_id(link)
        frame = robot.model.frames[frame_id]
        for primitive in shapes:
            shape = robot_shape(primitive, margin, robot.folder.path)
            parts.append(
                (
                    link,
                    frame.parentJoint,
                    frame_id,
                    frame.placement * _se3(shape.pose),
                    _coal_shape(shape),
                )
            )
    _ROBOT_PARTS[robot] = parts
    return parts


class CollisionWorld:
    """The robot, scene objects and attached objects, checked pairwise through an ACM.

    The world is mutable: changing the ACM, attaching and detaching re-activate pairs
    (~0.6 ms, resolving the ACM); adding or removing an object rebuilds the geometry model and
    broad phase (~30 ms). Do either between queries, not inside a planner's inner loop.
    Queries are not thread-safe: use one world per thread.

    Args:
        robot: the robot, whose ``robot.yaml`` gives its collision geometry.
        objects: scene objects in the world.
        acm: the allowed collision matrix (the robot's disabled pairs by default).
        broad_phase: check through a dynamic AABB tree (True) or test every enabled pair.
    """

    def __init__(
        self,
        robot: Robot,
        objects: Iterable[CollisionObject] = (),
        acm: AllowedCollisionMatrix | None = None,
        *,
        broad_phase: bool = True,
    ) -> None:
        self.robot = robot
        self._model = robot.model
        self._data = robot.model.createData()
        self._kin_data = robot.model.createData()
        self._broad_phase = broad_phase
        self._acm = acm or AllowedCollisionMatrix.from_pairs(robot.description.disabled_collisions)
        self._links: tuple[str, ...] = tuple(robot.description.collision)
        self._robot_parts = _robot_parts(robot)
        self._objects: dict[str, CollisionObject] = {}
        self._attached: dict[str, _Attachment] = {}
        for obj in objects:
            self._add(obj)
        self._rebuild()

    # ---------------------------------------------------------------- building

    def _add(self, obj: CollisionObject) -> None:
        if obj.name in self._objects:
            raise CollisionWorldError(f"scene object {obj.name} already exists")
        if obj.name in self.robot.frame_names:
            raise CollisionWorldError(f"scene object {obj.name} has the name of a robot link")
        self._objects[obj.name] = obj

    def _rebuild(self) -> None:
        """Build the geometry model, its data and broad phase (after objects change).

        Every pair with a scene object and every robot pair the ACM enables becomes a
        collision pair; which of them are checked is set by :meth:`_activate`, so ACM
        changes, attaching and detaching rebuild nothing unless the ACM enables a robot pair
        that is not there (building the data of ~3,000 pairs takes ~12 ms; every robot pair
        as a candidate would cost 8 % more per check).
        """
        geom_model = pin.GeometryModel()
        owners: list[str] = []
        for k, (link, joint, frame_id, placement, geometry) in enumerate(self._robot_parts):
            geom_model.addGeometryObject(
                pin.GeometryObject(f"{link}#{k}", joint, frame_id, placement, geometry)
            )
            owners.append(link)
        self._object_geoms: dict[str, list[tuple[int, FloatArray]]] = {}
        for obj in self._objects.values():
            geoms = self._object_geoms.setdefault(obj.name, [])
            for k, shape in enumerate(obj.shapes):
                index = geom_model.addGeometryObject(
                    pin.GeometryObject(
                        f"{obj.name}#{k}", 0, 0, _se3(obj.pose @ shape.pose), _coal_shape(shape)
                    )
                )
                geoms.append((index, np.array(shape.pose)))
                owners.append(obj.name)
        bodies = list(dict.fromkeys(owners))
        body_index = {name: i for i, name in enumerate(bodies)}
        owner_ids = np.array([body_index[o] for o in owners], dtype=np.int64)
        n = len(owners)
        first, second = np.triu_indices(n, k=1)
        is_robot = np.array([o not in self._objects for o in bodies], dtype=bool)
        robot_pair = is_robot[owner_ids[first]] & is_robot[owner_ids[second]]
        enabled = ~self._acm.matrix(bodies)[owner_ids[first], owner_ids[second]]
        keep = (owner_ids[first] != owner_ids[second]) & (enabled | ~robot_pair)
        candidates = np.zeros((n, n), dtype=bool)
        candidates[first[keep], second[keep]] = True
        geom_model.setCollisionPairs(candidates, True)
        pairs = geom_model.collisionPairs
        self._pair_first = np.fromiter((p.first for p in pairs), dtype=np.int64, count=len(pairs))
        self._pair_second = np.fromiter((p.second for p in pairs), dtype=np.int64, count=len(pairs))
        candidate_bodies = np.zeros((len(bodies), len(bodies)), dtype=bool)
        candidate_bodies[owner_ids[self._pair_first], owner_ids[self._pair_second]] = True
        self._candidate_bodies = candidate_bodies | candidate_bodies.T  # body pairs with a pair
        # The manager holds raw pointers to geom_model/geom_data: keep them alive with it.
        self._geom_model = geom_model
        self._geom_data = geom_model.createData()
        self._diag_data: pin.GeometryData | None = None
        self._owners = owners
        self._bodies = bodies
        self._owner_ids = owner_ids
        self._is_robot = is_robot
        self._manager = (
            pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(
                self._model, geom_model, self._geom_data
            )
            if self._broad_phase
            else None
        )
        self._pool: pin.BroadPhaseManagerPool_DynamicAABBTreeCollisionManager | None = None
        self._pool_synced = False
        for name in self._attached:
            self._place(name)
        self._activate()

    def _place(self, name: str) -> None:
        """Put object ``name``'s geometry on its carrying link, or in the world."""
        obj = self._objects[name]
        attachment = self._attached.get(name)
        if attachment is None:
            joint, frame_id, base = 0, 0, obj.pose
        else:
            frame_id = self.robot.frame_id(attachment.link)
            frame = self._model.frames[frame_id]
            joint = frame.parentJoint
            base = frame.placement.homogeneous @ attachment.object_in_link
        for index, shape_pose in self._object_geoms[name]:
            geometry = self._geom_model.geometryObjects[index]
            geometry.parentJoint = joint
            geometry.parentFrame = frame_id
            geometry.placement = _se3(base @ shape_pose)
        self._pool_synced = False

    def _activate(self) -> None:
        """Check exactly the pairs the ACM (with attached objects' allowances) enables."""
        static = np.array(
            [o in self._objects and o not in self._attached for o in self._bodies], dtype=bool
        )
        allowed = self._effective_acm().matrix(self._bodies)
        robot_enabled = ~allowed & np.logical_and.outer(self._is_robot, self._is_robot)
        np.fill_diagonal(robot_enabled, False)
        allowed |= np.logical_and.outer(static, static)
        first, second = self._pair_first, self._pair_second
        ids = self._owner_ids
        self._active = ~allowed[ids[first], ids[second]]
        if (robot_enabled & ~self._candidate_bodies).any():
            self._rebuild()  # the ACM enables a robot pair that is not a candidate
            return
        n = len(self._owners)
        active = np.zeros((n, n), dtype=bool)
        active[first[self._active], second[self._active]] = True
        self._active_matrix = active
        self._geom_data.setActiveCollisionPairs(self._geom_model, active, True)
        self._pool_synced = False
        if self._diag_data is not None:
            self._diag_data.setActiveCollisionPairs(self._geom_model, active, True)

    def _diagnostics_data(self) -> pin.GeometryData:
        """A second data set for diagnostics, with contact (penetration) computation on."""
        if self._diag_data is None:
            data = self._geom_model.createData()
            for request in data.collisionRequests:
                request.enable_contact = True
            data.setActiveCollisionPairs(self._geom_model, self._active_matrix, True)
            self._diag_data = data
        return self._diag_data

    def _effective_acm(self) -> AllowedCollisionMatrix:
        acm = self._acm
        for name, attachment in self._attached.items():
            acm = acm.allow(name, attachment.link)
            for pattern in attachment.touch_links:
                acm = acm.allow(name, pattern)
        return acm

    # ---------------------------------------------------------------- scene editing

    @property
    def acm(self) -> AllowedCollisionMatrix:
        """The allowed collision matrix in use (without the attached objects' touch links)."""
        return self._acm

    def set_acm(self, acm: AllowedCollisionMatrix) -> None:
        """Use ``acm`` from now on."""
        self._acm = acm
        self._activate()

    @property
    def links(self) -> tuple[str, ...]:
        """The robot links that have collision geometry."""
        return self._links

    @property
    def objects(self) -> Mapping[str, CollisionObject]:
        """Scene objects by name (an attached object's pose is the one it had when attached)."""
        return dict(self._objects)

    @property
    def attached(self) -> dict[str, str]:
        """Attached object names and the links that carry them."""
        return {name: a.link for name, a in self._attached.items()}

    @property
    def body_names(self) -> tuple[str, ...]:
        """Every body the ACM can name: links with geometry, then objects."""
        return (*self._links, *self._objects)

    @property
    def pair_count(self) -> int:
        """Number of primitive pairs checked (those the ACM leaves enabled)."""
        return int(np.count_nonzero(self._active))

    def add_object(self, obj: CollisionObject) -> None:
        """Add a scene object at its world pose."""
        self._add(obj)
        self._rebuild()

    def remove_object(self, name: str) -> None:
        """Remove scene object ``name`` (attached or not)."""
        self._require(name)
        del self._objects[name]
        self._attached.pop(name, None)
        self._rebuild()

    def attach(self, name: str, link: str, q: FloatArray, touch_links: Sequence[str] = ()) -> None:
        """Attach object ``name`` to ``link``, keeping its pose relative to the link at ``q``.

        The object may touch ``link`` and any link matching a ``touch_links`` pattern (the
        fingers holding it, say); everything else is checked against it as it moves.

        Raises:
            CollisionWorldError: unknown object, or already attached.
            FrameNotFound: ``link`` is not a robot link.
        """
        obj = self._require(name)
        if name in self._attached:
            raise CollisionWorldError(f"{name} is already attached to {self._attached[name].link}")
        link_in_world = self._link_pose(link, q)
        object_in_link = np.linalg.inv(link_in_world) @ obj.pose
        self._attached[name] = _Attachment(link, object_in_link, tuple(touch_links))
        self._place(name)
        self._activate()

    def detach(self, name: str, q: FloatArray) -> None:
        """Leave attached object ``name`` in the world where its link holds it at ``q``."""
        self._require(name)
        attachment = self._attached.pop(name, None)
        if attachment is None:
            raise CollisionWorldError(f"{name} is not attached")
        object_in_world = self._link_pose(attachment.link, q) @ attachment.object_in_link
        self._objects[name] = self._objects[name].moved(object_in_world)
        self._place(name)
        self._activate()

    def move_object(self, name: str, pose: FloatArray) -> None:
        """Put scene object ``name`` (not attached) at world ``pose`` (``T_world_object``)."""
        obj = self._require(name)
        if name in self._attached:
            raise CollisionWorldError(f"{name} is attached to {self._attached[name].link}")
        self._objects[name] = obj.moved(np.asarray(pose, dtype=float))
        self._place(name)

    def object_pose(self, name: str, q: FloatArray) -> FloatArray:
        """``T_world_object`` of object ``name`` at configuration ``q`` [m]."""
        obj = self._require(name)
        attachment = self._attached.get(name)
        if attachment is None:
            return np.array(obj.pose)
        pose: FloatArray = self._link_pose(attachment.link, q) @ attachment.object_in_link
        return pose

    def _require(self, name: str) -> CollisionObject:
        try:
            return self._objects[name]
        except KeyError:
            known = ", ".join(sorted(self._objects)) or "none"
            raise CollisionWorldError(f"no scene object {name}; objects: {known}") from None

    def _link_pose(self, link: str, q: FloatArray) -> FloatArray:
        frame_id = self.robot.frame_id(link)
        pin.framesForwardKinematics(self._model, self._kin_data, np.asarray(q, dtype=float))
        pose: FloatArray = np.array(self._kin_data.oMf[frame_id].homogeneous)
        return pose

    # ---------------------------------------------------------------- queries

    def in_collision(self, q: FloatArray) -> bool:
        """True when any pair the ACM leaves enabled is in contact at configuration ``q``."""
        if self._manager is not None:
            return bool(pin.computeCollisions(self._model, self._data, self._manager, q, True))
        return bool(
            pin.computeCollisions(
                self._model, self._data, self._geom_model, self._geom_data, q, True
            )
        )

    def collisions(self, qs: FloatArray) -> npt.NDArray[np.bool_]:
        """Whether each of the N configurations ``qs`` (N × nq) is in collision, as
        :meth:`in_collision` says, checked in a batch by pinocchio's threads (one per core,
        at most :data:`BATCH_THREADS`; 2.6× faster than one at a time on two cores, once the
        world's pool is built: see :data:`POOL_WORTH`)."""
        qs = np.asarray(qs, dtype=float).reshape(-1, self._model.nq)
        small = len(qs) < 2 or (self._pool is None and len(qs) < POOL_WORTH)
        if self._manager is None or small:
            return np.array([self.in_collision(q) for q in qs], dtype=bool)
        if self._pool is None:
            self._pool = pin.BroadPhaseManagerPool_DynamicAABBTreeCollisionManager(
                self._model, self._geom_model, _threads()
            )
            self._pool_synced = False
        if not self._pool_synced:  # the pool's geometry and data are copies: bring them up
            objects = [index for geoms in self._object_geoms.values() for index, _ in geoms]
            if objects:
                self._pool.sync(self._geom_model, pin.StdVec_Index(objects))
            self._pool.update(self._geom_data)
            self._pool_synced = True
        result = pin.computeCollisionsInParallel(
            self._pool.size(), self._pool, np.asfortranarray(qs.T), True, False
        )
        return np.asarray(result, dtype=bool)

    def contacts(self, q: FloatArray) -> list[Contact]:
        """Every pair of bodies in contact at ``q``, deepest first (for diagnostics).

        Tests every enabled pair (no early exit), so it is slower than :meth:`in_collision`.
        """
        data = self._diagnostics_data()
        pin.computeCollisions(self._model, self._data, self._geom_model, data, q, False)
        deepest: dict[tuple[str, str], float] = {}
        for k in np.flatnonzero(self._active).tolist():
            result = data.collisionResults[k]
            if not result.isCollision():
                continue
            depth = (
                -float(result.getContact(0).penetration_depth) if result.numContacts() > 0 else 0.0
            )
            pair = self._geom_model.collisionPairs[k]
            a, b = self._owners[pair.first], self._owners[pair.second]
            key = (a, b) if a <= b else (b, a)
            deepest[key] = max(deepest.get(key, 0.0), depth)
        contacts = [Contact(a, b, depth) for (a, b), depth in deepest.items()]
        contacts.sort(key=lambda c: (-c.depth, c.a, c.b))
        return contacts

    def min_clearance(self, q: FloatArray) -> Clearance | None:
        """The closest enabled pair of bodies at ``q`` (``None`` when no pair is checked)."""
        if not self._active.any():
            return None
        data = self._diagnostics_data()
        pin.computeDistances(self._model, self._data, self._geom_model, data, q)
        best_k, best = -1, np.inf
        for k in np.flatnonzero(self._active).tolist():
            distance = data.distanceResults[k].min_distance
            if distance < best:
                best_k, best = k, float(distance)
        pair = self._geom_model.collisionPairs[best_k]
        return Clearance(self._owners[pair.first], self._owners[pair.second], best)

    def enabled_pairs(self) -> list[tuple[str, str]]:
        """The body pairs checked, sorted, each once (``a < b``)."""
        out = set()
        for k in np.flatnonzero(self._active).tolist():
            pair = self._geom_model.collisionPairs[k]
            a, b = self._owners[pair.first], self._owners[pair.second]
            out.add((a, b) if a <= b else (b, a))
        return sorted(out)
