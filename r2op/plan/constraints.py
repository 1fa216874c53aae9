"""Pose constraints c(i, j): coordinates, residuals, task errors and their exact Jacobians.

A constraint bounds the pose of a frame j (a robot link, possibly with an offset: an attached
object or an object frame) expressed in a base frame i (the world, a scene object, or another
robot frame for a *relative* constraint) by a position volume and per-axis orientation
tolerances (Section IV of the r2op paper; ``docs`` operation language, "Constraints").

Conventions (the "target frame" t is the constraint's target pose ``T_i_t`` in the base frame):

* **Volume axes.** Position volumes and orientation tolerances are expressed in the *target
  frame's* axes (as MoveIt does). The operation language says "in the base frame": with an
  identity target rotation — every ``target: {xyz: ...}`` — both agree. With a rotated target
  (``target: current`` of a tilted link) the box, the cylinder axis, the mesh and the X/Y/Z
  tolerance axes turn with the target.
* **Coordinates** ``x`` of a constraint are its position offset ``x_p = R_tᵀ (p_i_j − p_i_t)``
  [m] (3 rows, when the position is bounded) followed by orientation coordinates of
  ``R_err = R_tᵀ R_i_j`` [rad] (0–3 rows, see below). :meth:`BoundConstraint.evaluate`
  returns ``x`` and its exact Jacobian ``∂x/∂v`` (rows × nv).
* **Orientation coordinates**: a swing–twist decomposition ``R_err = R_swing · R_twist(a)``
  about one axis ``a`` of the target frame, where the twist is a rotation about ``e_a`` and
  the swing the minimal rotation taking ``e_a`` to ``R_err e_a`` (swing vector ⟂ ``e_a``).
  A tolerance that is ``inf`` or ≥ π leaves its axis free.

  - one free axis ``a`` (ARGOS ``[0.005, 0.005, .inf]``): the two swing components about the
    other axes (the tilt of the frame's ``a`` axis), the twist is free — so any yaw with a
    small tilt is satisfied;
  - two free axes: the twist about the one constrained axis ``a``;
  - no free axis: the swing components about the two tighter axes and the twist about the
    loosest axis ``a`` (ties: the later axis). To first order this is the rotation vector.

* **Residual** ``r``: the "distance outside" per row — for the position, the vector from the
  nearest point of the volume to the frame origin (target axes); for each orientation row,
  ``sign(x) · max(|x| − tol, 0)``. Zero exactly when the constraint holds. Its Jacobian is
  ``D(x) · ∂x/∂v`` with ``D`` the derivative of the nearest-point map (exact away from the
  volume's edges and the tolerance kinks).
* **Task error** (for IK): the change of coordinates ``goal(x) − x`` that the projection
  follows, with Jacobian ``∂x/∂v``. Satisfied rows have zero error (they are held); a violated
  row aims inside its bound by ``margin`` × its half-width (``margin = 1`` aims at the centre,
  the paper's "twist towards the centre of the constraint volume").
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Literal, NamedTuple

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from r2op.robot.kinematics import Kinematics, skew
from r2op.robot.model import Robot

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
VolumeKind = Literal["box", "sphere", "cylinder", "mesh"]

_WORLD = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
_SMALL_ANGLE = 1e-4
_EYE3 = np.eye(3)
_ZERO3 = np.zeros(3)
_Offset = tuple[FloatArray, FloatArray] | None
_Placed = tuple[FloatArray, FloatArray, FloatArray]


def _frozen_array(value: npt.ArrayLike, shape: tuple[int, ...], what: str) -> FloatArray:
    array = np.array(value, dtype=float)
    if array.shape != shape:
        raise ValueError(f"{what} must have shape {shape}, not {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{what} must be finite")
    array.flags.writeable = False
    return array


def _homogeneous(value: npt.ArrayLike, what: str) -> FloatArray:
    array = _frozen_array(value, (4, 4), what)
    rotation = array[:3, :3]
    if not np.allclose(rotation.T @ rotation, _EYE3, atol=1e-6) or np.linalg.det(rotation) < 0:
        raise ValueError(f"{what} must have a rotation matrix in its upper-left 3 × 3 block")
    return array


@dataclass(frozen=True, eq=False)
class FrameRef:
    """A frame: a robot link (or the world) and a fixed offset from it.

    Attributes:
        link: name of a robot link or URDF frame, or ``None`` for the world.
        offset: ``T_link_frame`` (4 × 4 homogeneous transform [m]): the pose of the frame in
            the link — an attached object's frame, a scene object's pose in the world.
    """

    link: str | None
    offset: FloatArray = field(default_factory=lambda: np.eye(4))

    def __post_init__(self) -> None:
        object.__setattr__(self, "offset", _homogeneous(self.offset, "FrameRef.offset"))

    @classmethod
    def world(cls, pose: npt.ArrayLike | None = None) -> FrameRef:
        """The world frame, or a fixed world frame at ``pose`` (``T_world_frame``)."""
        return cls(None, np.eye(4) if pose is None else np.asarray(pose, dtype=float))


@dataclass(frozen=True, eq=False)
class PositionVolume:
    """A position volume centred on the target position, in the target frame's axes.

    Attributes:
        kind: ``box``, ``sphere``, ``cylinder`` or ``mesh``.
        box: full edge lengths [m] along the target frame's x, y, z.
        radius: sphere or cylinder radius [m].
        length: cylinder length [m] along the target frame's z, centred on the target.
        vertices: mesh vertices [m] in the target frame (V × 3).
        triangles: mesh triangles as vertex indices (T × 3); a closed surface.
    """

    kind: VolumeKind
    box: tuple[float, float, float] | None = None
    radius: float | None = None
    length: float | None = None
    vertices: FloatArray | None = None
    triangles: IntArray | None = None

    def __post_init__(self) -> None:
        if self.kind == "box":
            if self.box is None or len(self.box) != 3 or min(self.box) < 0:
                raise ValueError("a box needs three non-negative edge lengths")
            object.__setattr__(self, "box", tuple(float(v) for v in self.box))
        elif self.kind == "sphere":
            if self.radius is None or not self.radius >= 0:
                raise ValueError("a sphere needs a non-negative radius")
        elif self.kind == "cylinder":
            if self.radius is None or self.length is None or min(self.radius, self.length) < 0:
                raise ValueError("a cylinder needs a non-negative radius and length")
        elif self.kind == "mesh":
            if self.vertices is None or self.triangles is None:
                raise ValueError("a mesh needs vertices and triangles")
            vertices = np.array(self.vertices, dtype=float)
            triangles = np.array(self.triangles, dtype=np.int64)
            if vertices.ndim != 2 or vertices.shape[1] != 3 or not np.all(np.isfinite(vertices)):
                raise ValueError("mesh vertices must be a finite V × 3 array")
            if triangles.ndim != 2 or triangles.shape[1] != 3 or len(triangles) < 4:
                raise ValueError("mesh triangles must be a T × 3 array of at least 4 triangles")
            if triangles.min() < 0 or triangles.max() >= len(vertices):
                raise ValueError("mesh triangles index vertices that do not exist")
            vertices.flags.writeable = False
            triangles.flags.writeable = False
            object.__setattr__(self, "vertices", vertices)
            object.__setattr__(self, "triangles", triangles)
        else:
            raise ValueError(f"unknown position volume kind {self.kind!r}")

    def inset(self, fraction: float) -> PositionVolume:
        """This volume shrunk about its centre to ``fraction`` of its size (a box's edges, a
        sphere's radius, a cylinder's radius and length); a mesh is kept as it is, since its
        target need not lie inside it."""
        if self.kind == "box":
            assert self.box is not None
            x, y, z = self.box
            return replace(self, box=(fraction * x, fraction * y, fraction * z))
        if self.kind == "mesh":
            return self
        length = None if self.length is None else fraction * self.length
        assert self.radius is not None
        return replace(self, radius=fraction * self.radius, length=length)

    @classmethod
    def of_box(cls, size: tuple[float, float, float]) -> PositionVolume:
        """A box of full edge lengths ``size`` [m]."""
        return cls("box", box=size)

    @classmethod
    def of_sphere(cls, radius: float) -> PositionVolume:
        """A ball of ``radius`` [m]."""
        return cls("sphere", radius=radius)

    @classmethod
    def of_cylinder(cls, radius: float, length: float) -> PositionVolume:
        """A solid cylinder of ``radius`` and ``length`` [m] along the target z axis."""
        return cls("cylinder", radius=radius, length=length)

    @classmethod
    def of_mesh(cls, vertices: npt.ArrayLike, triangles: npt.ArrayLike) -> PositionVolume:
        """The solid bounded by a closed triangle mesh (target frame, [m])."""
        return cls(
            "mesh",
            vertices=np.asarray(vertices, dtype=float),
            triangles=np.asarray(triangles, dtype=np.int64),
        )


@dataclass(frozen=True, eq=False)
class PoseConstraint:
    """Constraint c(i, j): frame j's pose in base frame i within a volume about ``target``.

    Attributes:
        name: for diagnostics.
        frame: the constrained frame j.
        base: the base frame i; ``FrameRef(None, T_world_base)`` for the world or a scene
            object, a robot link for a relative constraint.
        target: ``T_i_t`` (4 × 4): the centre and axes of the volumes, in the base frame.
        position: the position volume, or ``None`` when the position is free.
        orientation: tolerances [rad] about the target frame's x, y, z (``inf`` = free), or
            ``None`` when the orientation is free.
    """

    name: str
    frame: FrameRef
    base: FrameRef
    target: FloatArray
    position: PositionVolume | None = None
    orientation: FloatArray | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "target", _homogeneous(self.target, "PoseConstraint.target"))
        if self.orientation is not None:
            tolerance = np.array(self.orientation, dtype=float).reshape(-1)
            if tolerance.shape == (1,):
                tolerance = np.repeat(tolerance, 3)
            if tolerance.shape != (3,) or np.any(np.isnan(tolerance)) or np.any(tolerance < 0):
                raise ValueError("orientation tolerances must be three non-negative angles")
            tolerance.flags.writeable = False
            object.__setattr__(self, "orientation", tolerance)

    @property
    def relative(self) -> bool:
        """True when the base frame is on the robot (its meaning moves with the robot)."""
        return self.base.link is not None

    def inset(self, fraction: float) -> PoseConstraint:
        """This constraint with its position volume and orientation tolerances shrunk to
        ``fraction`` of their size about the target (free axes stay free)."""
        position = None if self.position is None else self.position.inset(fraction)
        orientation = None if self.orientation is None else fraction * self.orientation
        return replace(self, position=position, orientation=orientation)


class _Mesh:
    """Closest-point and inside queries on a closed triangle mesh (vectorised over faces)."""

    def __init__(self, vertices: FloatArray, triangles: IntArray) -> None:
        self.a = vertices[triangles[:, 0]]
        self.b = vertices[triangles[:, 1]]
        self.c = vertices[triangles[:, 2]]
        self.ab = self.b - self.a
        self.ac = self.c - self.a
        normal = np.cross(self.ab, self.ac)
        norm = np.linalg.norm(normal, axis=1)
        if np.any(norm < 1e-12):
            raise ValueError("mesh has degenerate triangles")
        self.normal = normal / norm[:, None]
        self.d00 = np.einsum("ij,ij->i", self.ab, self.ab)
        self.d01 = np.einsum("ij,ij->i", self.ab, self.ac)
        self.d11 = np.einsum("ij,ij->i", self.ac, self.ac)
        self.denominator = self.d00 * self.d11 - self.d01**2
        self.starts = np.concatenate([self.a, self.b, self.c])
        self.edges = np.concatenate([self.ab, self.c - self.b, self.a - self.c])
        self.edge_sq = np.einsum("ij,ij->i", self.edges, self.edges)
        half_extent = (vertices.max(axis=0) - vertices.min(axis=0)) / 2
        self.scale = float(half_extent.min())

    def contains(self, point: FloatArray) -> bool:
        """Generalised winding number (Van Oosterom–Strackee solid angles) above 1/2."""
        a, b, c = self.a - point, self.b - point, self.c - point
        la, lb, lc = (np.linalg.norm(v, axis=1) for v in (a, b, c))
        numerator = np.einsum("ij,ij->i", a, np.cross(b, c))
        denominator = (
            la * lb * lc
            + np.einsum("ij,ij->i", a, b) * lc
            + np.einsum("ij,ij->i", b, c) * la
            + np.einsum("ij,ij->i", c, a) * lb
        )
        winding = np.sum(np.arctan2(numerator, denominator)) / (2 * np.pi)
        return bool(abs(winding) > 0.5)

    def closest(self, point: FloatArray) -> tuple[FloatArray, FloatArray]:
        """The nearest surface point and ``D``, the Jacobian of ``point − nearest``."""
        ap = point - self.a
        height = np.einsum("ij,ij->i", ap, self.normal)
        d20 = np.einsum("ij,ij->i", ap, self.ab)
        d21 = np.einsum("ij,ij->i", ap, self.ac)
        v = (self.d11 * d20 - self.d01 * d21) / self.denominator
        w = (self.d00 * d21 - self.d01 * d20) / self.denominator
        on_face = (v >= 0) & (w >= 0) & (v + w <= 1)
        face_sq = np.where(on_face, height**2, np.inf)
        s = np.einsum("ij,ij->i", point - self.starts, self.edges) / self.edge_sq
        s = np.clip(s, 0.0, 1.0)
        edge_points = self.starts + s[:, None] * self.edges
        edge_sq = np.einsum("ij,ij->i", point - edge_points, point - edge_points)
        face = int(np.argmin(face_sq))
        edge = int(np.argmin(edge_sq))
        if face_sq[face] <= edge_sq[edge]:
            n = self.normal[face]
            return point - height[face] * n, np.outer(n, n)
        nearest = edge_points[edge]
        if 0.0 < s[edge] < 1.0:
            direction = self.edges[edge] / math.sqrt(self.edge_sq[edge])
            return nearest, _EYE3 - np.outer(direction, direction)
        return nearest, _EYE3.copy()


def _swing(r_err: FloatArray, axis: int) -> tuple[FloatArray, FloatArray]:
    """Swing vector ``s`` (⟂ ``e_axis``) of ``R_err`` and ``∂s/∂ω`` (3 × 3).

    ``ω`` is the angular velocity of ``R_err`` in the target axes (``Ṙ = [ω]× R``). With
    ``u = R e_a``, ``c = e_a × u``, ``θ = atan2(|c|, u_a)``: ``s = θ / sin θ · c``, and
    ``∂s/∂ω = f(θ) (u_a I − u e_aᵀ) + g(θ) c cᵀ`` with ``f = θ / sin θ`` and
    ``g = (sin θ − θ cos θ) / sin³ θ``.
    """
    i, j = (axis + 1) % 3, (axis + 2) % 3
    u = r_err[:, axis]
    c = np.zeros(3)
    c[i], c[j] = -u[j], u[i]
    sigma = math.hypot(c[i], c[j])
    cos_t = float(u[axis])
    if sigma < 1e-12 and cos_t < 0:  # flipped axis: the swing direction is undefined
        return np.pi * _EYE3[i], np.zeros((3, 3))
    theta = math.atan2(sigma, cos_t)
    if theta < _SMALL_ANGLE:
        f = 1.0 + theta * theta / 6
        g = 1.0 / 3 + 2 * theta * theta / 15
    else:
        f = theta / sigma
        g = (sigma - theta * cos_t) / sigma**3
    jac = np.outer(c, g * c)
    jac.flat[::4] += f * cos_t
    jac[:, axis] -= f * u
    return f * c, jac


def _twist(r_err: FloatArray, axis: int) -> tuple[float, FloatArray]:
    """Twist angle ``τ ∈ [−π, π]`` of ``R_err`` about ``e_axis`` and ``∂τ/∂ω`` (3,).

    From the unit quaternion ``(w, v)``, ``w ≥ 0``: ``τ = 2 atan2(v_a, w)`` and
    ``∂τ/∂ω = (w (w e_a + v × e_a) + v_a v) / (w² + v_a²)``.
    """
    xyzw = pin.Quaternion(r_err).coeffs()
    if xyzw[3] < 0:
        xyzw = -xyzw
    w = float(xyzw[3])
    va = float(xyzw[axis])
    norm_sq = w * w + va * va
    if norm_sq < 1e-18:  # a half-turn swing: the twist is undefined
        return 0.0, np.zeros(3)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    gradient = va * np.asarray(xyzw[:3])
    gradient[axis] += w * w
    gradient[i] += w * xyzw[j]
    gradient[j] -= w * xyzw[i]
    return 2.0 * math.atan2(va, w), gradient / norm_sq


def _swing_many(r_err: FloatArray, axis: int, rows: Sequence[int]) -> list[FloatArray]:
    """Components ``rows`` of the swing vectors of n rotations ``r_err`` (n × 3 × 3)."""
    i, j = (axis + 1) % 3, (axis + 2) % 3
    u = r_err[:, :, axis]
    c = np.zeros((len(r_err), 3))
    c[:, i], c[:, j] = -u[:, j], u[:, i]
    sigma = np.hypot(c[:, i], c[:, j])
    cos_t = u[:, axis]
    theta = np.arctan2(sigma, cos_t)
    f = np.where(theta < _SMALL_ANGLE, 1.0 + theta * theta / 6, theta / np.maximum(sigma, 1e-300))
    swing = f[:, None] * c
    flipped = (sigma < 1e-12) & (cos_t < 0)  # the swing direction is undefined: as _swing
    swing[flipped] = np.pi * _EYE3[i]
    return [swing[:, k] for k in rows]


def _twist_size_many(r_err: FloatArray, axis: int) -> FloatArray:
    """``|τ|`` [rad], the size of the twist about ``e_axis`` of n rotations (as :func:`_twist`).

    With the unit quaternion ``(w, v)``, ``w ≥ 0``: ``4w² = 1 + tr R``, ``4v_a² = 1 + 2R_aa − tr R``
    and ``4 w v_a = R_kj − R_jk``; the larger of ``w``, ``|v_a|`` is taken from its square and
    the other from the product, which keeps both accurate.
    """
    i, j = (axis + 1) % 3, (axis + 2) % 3
    trace = np.einsum("nii->n", r_err)
    w_sq = np.maximum(1.0 + trace, 0.0) / 4
    va_sq = np.maximum(1.0 + 2 * r_err[:, axis, axis] - trace, 0.0) / 4
    product = np.abs(r_err[:, j, i] - r_err[:, i, j]) / 4
    w_big = w_sq >= va_sq
    with np.errstate(divide="ignore", invalid="ignore"):
        w = np.where(w_big, np.sqrt(w_sq), product / np.sqrt(va_sq))
        va = np.where(w_big, product / np.sqrt(w_sq), np.sqrt(va_sq))
    undefined = w_sq + va_sq < 1e-18  # a half-turn swing: the twist is undefined, as _twist
    out: FloatArray = np.where(undefined, 0.0, 2.0 * np.arctan2(va, w))
    return out


def _transform(matrix: FloatArray) -> tuple[FloatArray, FloatArray] | None:
    """``(R, p)`` of a 4 × 4 transform, or ``None`` for the identity."""
    if np.array_equal(matrix, np.eye(4)):
        return None
    return np.array(matrix[:3, :3]), np.array(matrix[:3, 3])


class Evaluation(NamedTuple):
    """A constraint at one configuration.

    Attributes:
        coordinates: ``x`` (rows,): position offset [m] then orientation coordinates [rad].
        jacobian: ``∂x/∂v`` (rows × columns), or ``None`` when not requested.
        residual: distance outside per row (rows,), zero when satisfied.
        error: task error ``goal(x) − x`` (rows,): zero on satisfied rows.
        position_violation: distance [m] of the frame origin outside the position volume.
        orientation_violation: largest orientation excess [rad] over its tolerance.
        n_position: number of position rows (3, or 0 when the position is free).
    """

    coordinates: FloatArray
    jacobian: FloatArray | None
    residual: FloatArray
    error: FloatArray
    position_violation: float
    orientation_violation: float
    n_position: int


class BoundConstraint:
    """A :class:`PoseConstraint` bound to a robot: frame ids resolved, tolerances prepared.

    Args:
        robot: the robot whose links the constraint names.
        constraint: the constraint.
    """

    def __init__(self, robot: Robot, constraint: PoseConstraint) -> None:
        self.constraint = constraint
        self.model = robot.model
        self.frame_id = (
            None if constraint.frame.link is None else robot.frame_id(constraint.frame.link)
        )
        self.base_id = (
            None if constraint.base.link is None else robot.frame_id(constraint.base.link)
        )
        self._frame_offset = _transform(constraint.frame.offset)
        self._base_offset = _transform(constraint.base.offset)
        self._target_rotation_t = np.array(constraint.target[:3, :3]).T
        self._target_shift = self._target_rotation_t @ constraint.target[:3, 3]
        volume = constraint.position
        self.volume = volume
        self._mesh = (
            None
            if volume is None or volume.kind != "mesh"
            else _Mesh(np.asarray(volume.vertices), np.asarray(volume.triangles))
        )
        if volume is not None and volume.kind == "box":
            assert volume.box is not None
            self._half = [v / 2 for v in volume.box]
        self._mode: Literal["swing", "twist", "full", "free"] = "free"
        self._axis = 2
        self._swing_axes: list[int] = []
        tolerances: list[float] = []
        if constraint.orientation is not None:
            tol = np.asarray(constraint.orientation)
            free = ~np.isfinite(tol) | (tol >= np.pi)
            bounded = [k for k in range(3) if not free[k]]
            if len(bounded) == 2:  # one free axis: the tilt of that axis
                self._mode, self._axis = "swing", int(np.flatnonzero(free)[0])
                self._swing_axes = bounded
            elif len(bounded) == 1:  # one constrained axis: the twist about it
                self._mode, self._axis = "twist", bounded[0]
            elif len(bounded) == 3:  # the twist about the loosest axis, the swing about others
                self._mode, self._axis = "full", int(2 - np.argmax(tol[::-1]))
                self._swing_axes = [k for k in range(3) if k != self._axis]
            axes = self._swing_axes + ([] if self._mode == "swing" else [self._axis])
            tolerances = [float(tol[k]) for k in axes] if self._mode != "free" else []
        self._tolerances = tolerances
        self.n_position = 0 if volume is None else 3
        self.n_orientation = len(tolerances)
        self.rows = self.n_position + self.n_orientation

    @property
    def name(self) -> str:
        """The constraint's name."""
        return self.constraint.name

    def _link(self, kin: Kinematics, frame_id: int | None, offset: _Offset) -> _Placed:
        """World rotation, position and lever ``R_link p_offset`` of a frame (after FK)."""
        if frame_id is None:
            return (_EYE3, _ZERO3, _ZERO3) if offset is None else (offset[0], offset[1], _ZERO3)
        placement = kin.data.oMf[frame_id]
        rotation, position = placement.rotation, placement.translation
        if offset is None:
            return rotation, position, _ZERO3
        lever = rotation @ offset[1]
        return rotation @ offset[0], position + lever, lever

    def relative_pose(self, kin: Kinematics) -> tuple[FloatArray, FloatArray]:
        """``(R_i_j, p_i_j)``: the constrained frame in the base frame (after ``update``)."""
        rb, pb, _ = self._link(kin, self.base_id, self._base_offset)
        rf, pf, _ = self._link(kin, self.frame_id, self._frame_offset)
        return rb.T @ rf, rb.T @ (pf - pb)

    def evaluate(
        self,
        kin: Kinematics,
        *,
        jacobian: bool = True,
        columns: IntArray | None = None,
        margin: float = 1.0,
    ) -> Evaluation:
        """Coordinates, residual, task error and (optionally) ``∂x/∂v`` at ``kin``'s state.

        Args:
            kin: updated with :meth:`Kinematics.update` (or ``update_jacobians`` when
                ``jacobian`` is true).
            jacobian: also compute ``∂x/∂v``.
            columns: velocity indices to keep in the Jacobian (all when ``None``).
            margin: where violated rows aim, as a fraction of the half-width inside the
                bound: 1 = the centre, 0 = the boundary.
        """
        rf, pf, lever_f = self._link(kin, self.frame_id, self._frame_offset)
        rb, pb, lever_b = self._link(kin, self.base_id, self._base_offset)
        world_to_target = self._target_rotation_t @ rb.T  # (R_b R_t)ᵀ
        n_pos, rows = self.n_position, self.rows
        x = np.empty(rows)
        residual = np.zeros(rows)
        error = np.zeros(rows)
        position_violation = orientation_violation = 0.0
        if n_pos:
            xp = world_to_target @ (pf - pb) - self._target_shift
            x[:3] = xp
            position_violation = self._position_terms(xp, margin, residual, error)
        rot_jac: FloatArray | None = None
        if self.n_orientation:
            r_err = world_to_target @ rf
            rot_jac = np.empty((self.n_orientation, 3))
            row = n_pos
            if self._mode != "twist":
                swing, swing_jac = _swing(r_err, self._axis)
                for axis in self._swing_axes:
                    x[row] = swing[axis]
                    rot_jac[row - n_pos] = swing_jac[axis]
                    row += 1
            if self._mode != "swing":
                x[row], rot_jac[row - n_pos] = _twist(r_err, self._axis)
            keep = 1.0 - margin
            for row, tol in enumerate(self._tolerances, start=n_pos):
                value = float(x[row])
                excess = abs(value) - tol
                if excess > 0:
                    sign = math.copysign(1.0, value)
                    residual[row] = sign * excess
                    error[row] = sign * keep * tol - value
                    orientation_violation = max(orientation_violation, excess)
        jac: FloatArray | None = None
        if jacobian:
            weights = np.empty((rows, 6))  # maps a relative twist (base axes) to ẋ
            if n_pos:
                weights[:3, :3] = world_to_target
                weights[:3, 3:] = 0.0
            if rot_jac is not None:
                weights[n_pos:, :3] = 0.0
                weights[n_pos:, 3:] = rot_jac @ world_to_target
            jac = self._jacobian(kin, weights, lever_f, pf - pb + lever_b, columns)
        return Evaluation(x, jac, residual, error, position_violation, orientation_violation, n_pos)

    def violations_many(
        self, placements: Mapping[int, tuple[FloatArray, FloatArray]], n: int
    ) -> tuple[FloatArray, FloatArray]:
        """Position [m] and orientation [rad] violations (each (n,)) at n configurations.

        ``placements`` holds the world rotations (n × 3 × 3) and positions (n × 3) of the
        constraint's links (:meth:`Kinematics.placements`); the values are those of
        :meth:`evaluate`'s ``position_violation`` and ``orientation_violation``, computed
        for all configurations at once.
        """
        rf, pf = self._placed_many(placements, self.frame_id, self._frame_offset, n)
        rb, pb = self._placed_many(placements, self.base_id, self._base_offset, n)
        world_to_target = self._target_rotation_t @ np.swapaxes(rb, 1, 2)
        position = np.zeros(n)
        orientation = np.zeros(n)
        if self.n_position:
            xp = np.einsum("nij,nj->ni", world_to_target, pf - pb) - self._target_shift
            position = self._outside_many(xp)
        if self.n_orientation:
            r_err = world_to_target @ rf
            rows: list[FloatArray] = []
            if self._mode != "twist":
                rows += _swing_many(r_err, self._axis, self._swing_axes)
            if self._mode != "swing":
                rows.append(_twist_size_many(r_err, self._axis))
            excess = np.abs(np.array(rows)) - np.array(self._tolerances)[:, None]
            orientation = np.maximum(excess.max(axis=0), 0.0)
        return position, orientation

    @staticmethod
    def _placed_many(
        placements: Mapping[int, tuple[FloatArray, FloatArray]],
        frame_id: int | None,
        offset: _Offset,
        n: int,
    ) -> tuple[FloatArray, FloatArray]:
        """World rotations and positions of a frame (a link and an offset) at n states."""
        if frame_id is None:
            if offset is None:
                return np.broadcast_to(_EYE3, (n, 3, 3)), np.zeros((n, 3))
            return np.broadcast_to(offset[0], (n, 3, 3)), np.broadcast_to(offset[1], (n, 3))
        rotation, position = placements[frame_id]
        if offset is None:
            return rotation, position
        return rotation @ offset[0], position + rotation @ offset[1]

    def _outside_many(self, x: FloatArray) -> FloatArray:
        """Distance [m] of each offset ``x`` (n × 3, target axes) outside the volume."""
        volume = self.volume
        assert volume is not None
        if volume.kind == "box":
            excess = np.maximum(np.abs(x) - np.array(self._half), 0.0)
            out: FloatArray = np.sqrt(np.einsum("ni,ni->n", excess, excess))
            return out
        if volume.kind == "sphere":
            assert volume.radius is not None
            outside: FloatArray = np.maximum(np.linalg.norm(x, axis=1) - volume.radius, 0.0)
            return outside
        if volume.kind == "cylinder":
            assert volume.radius is not None and volume.length is not None
            radial = np.maximum(np.hypot(x[:, 0], x[:, 1]) - volume.radius, 0.0)
            axial = np.maximum(np.abs(x[:, 2]) - volume.length / 2, 0.0)
            return np.hypot(radial, axial)
        scratch = np.zeros(3)
        return np.array([self._position_terms(xk, 1.0, scratch, scratch.copy()) for xk in x])

    def _jacobian(
        self,
        kin: Kinematics,
        weights: FloatArray,
        lever_f: FloatArray,
        lever_b: FloatArray,
        columns: IntArray | None,
    ) -> FloatArray:
        """``weights · (J_j − J_i)`` with the relative twist of j in i (world axes).

        A frame's world Jacobian from its link's: ``v = v_link − [r]× ω_link`` for a lever
        ``r``; relative to i: ``v_j − v_i + [p_j − p_i]× ω_i``, ``ω_j − ω_i``.
        """
        out: FloatArray
        if self.frame_id is None:
            out = np.zeros((self.rows, self.model.nv))
        else:
            jf = pin.getFrameJacobian(self.model, kin.data, self.frame_id, _WORLD)
            lever = weights if self._frame_offset is None else _lever(weights, lever_f)
            out = lever @ jf
        if self.base_id is not None:
            jb = pin.getFrameJacobian(self.model, kin.data, self.base_id, _WORLD)
            out -= _lever(weights, lever_b) @ jb
        return out if columns is None else out[:, columns]

    def residual_derivative(self, x: FloatArray) -> FloatArray:
        """``∂r/∂x`` (rows × rows): block-diagonal derivative of the residual map."""
        out = np.zeros((self.rows, self.rows))
        if self.n_position:
            out[:3, :3] = self.position_derivative(x[:3])
        for row, tol in enumerate(self._tolerances, start=self.n_position):
            out[row, row] = 0.0 if abs(x[row]) <= tol else 1.0
        return out

    def _position_terms(
        self, x: FloatArray, margin: float, residual: FloatArray, error: FloatArray
    ) -> float:
        """Fill rows 0–2 of ``residual`` (``x − nearest(x)``) and ``error``; the distance [m]."""
        volume = self.volume
        assert volume is not None
        kind = volume.kind
        keep = 1.0 - margin
        if kind == "box":
            distance_sq = 0.0
            for k, (value, half) in enumerate(zip(x.tolist(), self._half, strict=True)):
                excess = abs(value) - half
                if excess > 0:
                    sign = math.copysign(1.0, value)
                    residual[k] = sign * excess
                    error[k] = sign * keep * half - value
                    distance_sq += excess * excess
            return math.sqrt(distance_sq)
        if kind == "sphere":
            assert volume.radius is not None
            radius = volume.radius
            norm = math.sqrt(float(x @ x))
            if norm <= radius:
                return 0.0
            unit = x / norm
            residual[:3] = x - radius * unit
            error[:3] = keep * radius * unit - x
            return norm - radius
        if kind == "cylinder":
            assert volume.radius is not None and volume.length is not None
            radius, half_length = volume.radius, volume.length / 2
            radial = axial = 0.0
            rho = math.hypot(x[0], x[1])
            if rho > radius:
                unit = x[:2] / rho
                residual[:2] = x[:2] - radius * unit
                error[:2] = keep * radius * unit - x[:2]
                radial = rho - radius
            if abs(x[2]) > half_length:
                sign = math.copysign(1.0, x[2])
                residual[2] = x[2] - sign * half_length
                error[2] = sign * keep * half_length - x[2]
                axial = abs(x[2]) - half_length
            return math.hypot(radial, axial)
        mesh = self._mesh
        assert mesh is not None
        if mesh.contains(x):
            return 0.0
        nearest, _ = mesh.closest(x)
        offset = x - nearest
        distance = math.sqrt(float(offset @ offset))
        residual[:3] = offset
        inward = -offset / distance if distance > 0 else _ZERO3
        error[:3] = nearest + margin * mesh.scale * inward - x
        return distance

    def position_derivative(self, x: FloatArray) -> FloatArray:
        """``D = ∂(x − nearest(x))/∂x`` (3 × 3) of the position volume at offset ``x``."""
        volume = self.volume
        assert volume is not None
        if volume.kind == "box":
            return np.diag((np.abs(x) > self._half).astype(float))
        if volume.kind == "sphere":
            assert volume.radius is not None
            norm = float(np.linalg.norm(x))
            if norm <= volume.radius:
                return np.zeros((3, 3))
            unit = x / norm
            ratio = volume.radius / norm
            return (1 - ratio) * _EYE3 + ratio * np.outer(unit, unit)
        if volume.kind == "cylinder":
            assert volume.radius is not None and volume.length is not None
            d = np.zeros((3, 3))
            rho = math.hypot(x[0], x[1])
            if rho > volume.radius:
                unit = x[:2] / rho
                ratio = volume.radius / rho
                d[:2, :2] = (1 - ratio) * np.eye(2) + ratio * np.outer(unit, unit)
            d[2, 2] = 1.0 if abs(x[2]) > volume.length / 2 else 0.0
            return d
        assert self._mesh is not None
        if self._mesh.contains(x):
            return np.zeros((3, 3))
        return self._mesh.closest(x)[1]


def _lever(weights: FloatArray, lever: FloatArray) -> FloatArray:
    """``weights · [[I, −[r]×], [0, I]]``: moves a Jacobian's reference point by ``r``."""
    out = weights.copy()
    out[:, 3:] -= weights[:, :3] @ skew(lever)
    return out


def bind(robot: Robot, constraint: PoseConstraint) -> BoundConstraint:
    """Bind ``constraint`` to ``robot`` (resolves link names; raises ``FrameNotFound``)."""
    return BoundConstraint(robot, constraint)


def coordinates(kin: Kinematics, constraint: PoseConstraint) -> FloatArray:
    """Constraint coordinates ``x`` (see the module docstring) after ``kin.update(q)``."""
    return bind(kin.robot, constraint).evaluate(kin, jacobian=False).coordinates


def coordinate_jacobian(kin: Kinematics, constraint: PoseConstraint) -> FloatArray:
    """``∂x/∂v`` (rows × nv) after ``kin.update_jacobians(q)``."""
    jac = bind(kin.robot, constraint).evaluate(kin).jacobian
    assert jac is not None
    return jac


def residual(kin: Kinematics, constraint: PoseConstraint) -> FloatArray:
    """Distance-outside vector (rows,): zero exactly when ``constraint`` holds."""
    return bind(kin.robot, constraint).evaluate(kin, jacobian=False).residual


def jacobian(kin: Kinematics, constraint: PoseConstraint) -> FloatArray:
    """``∂r/∂v`` (rows × nv) of :func:`residual` after ``kin.update_jacobians(q)``."""
    bound = bind(kin.robot, constraint)
    evaluation = bound.evaluate(kin)
    assert evaluation.jacobian is not None
    return bound.residual_derivative(evaluation.coordinates) @ evaluation.jacobian


def task_error(
    kin: Kinematics, constraint: PoseConstraint, margin: float = 1.0
) -> tuple[FloatArray, FloatArray]:
    """IK task ``(goal(x) − x, ∂x/∂v)`` after ``kin.update_jacobians(q)``."""
    evaluation = bind(kin.robot, constraint).evaluate(kin, margin=margin)
    assert evaluation.jacobian is not None
    return evaluation.error, evaluation.jacobian


def violations(kin: Kinematics, constraint: PoseConstraint) -> tuple[float, float]:
    """``(position [m], orientation [rad])`` violation after ``kin.update(q)``."""
    evaluation = bind(kin.robot, constraint).evaluate(kin, jacobian=False)
    return evaluation.position_violation, evaluation.orientation_violation


def violation(kin: Kinematics, constraint: PoseConstraint) -> float:
    """``max(position distance outside [m], largest orientation excess [rad])``.

    Mixes units on purpose (1 mm counts like 1 mrad): a single "how far from satisfied".
    """
    return max(violations(kin, constraint))


def is_satisfied(
    kin: Kinematics, constraint: PoseConstraint, tolerance: float | tuple[float, float] = 0.0
) -> bool:
    """True when the violations are within ``tolerance`` (one value, or (m, rad))."""
    position_tol, orientation_tol = (
        (tolerance, tolerance) if isinstance(tolerance, int | float) else tolerance
    )
    position, orientation = violations(kin, constraint)
    return position <= position_tol and orientation <= orientation_tol
