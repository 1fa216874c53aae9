"""A robot loaded into pinocchio: a free-flyer root plus the URDF's joints.

Configuration vectors ``q`` are pinocchio's: base position [m] and unit quaternion
``(x, y, z, w)`` of the base link in the world, then one angle [rad] per moving joint in
model order (``Robot.joint_names``). Velocities ``v`` have six base components (linear,
angular, in the base frame) then one per joint.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import cached_property
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from r2op.errors import FrameNotFound, JointNotFound, NameNotFoundError, RobotDescriptionError
from r2op.robot.folder import RobotFolder

FloatArray = npt.NDArray[np.float64]
BASE_NQ = 7
BASE_NV = 6


class PoseNotFound(NameNotFoundError):  # noqa: N818
    """A named pose the robot does not have."""

    kind = "pose"


class GroupNotFound(NameNotFoundError):  # noqa: N818
    """A planning group the robot does not have."""

    kind = "group"


class Robot:
    """A robot model: pinocchio model, names, limits, groups and poses.

    Build one with :meth:`Robot.load`. The object is read-only; kinematic computations use a
    :class:`r2op.robot.kinematics.Kinematics` workspace of their own.
    """

    def __init__(self, folder: RobotFolder) -> None:
        self.folder = folder
        self.description = folder.description
        try:
            self.model: pin.Model = pin.buildModelFromUrdf(
                str(folder.urdf_path), pin.JointModelFreeFlyer()
            )
        except (RuntimeError, ValueError) as error:
            raise RobotDescriptionError(
                f"pinocchio cannot load {folder.urdf_path}: {error}"
            ) from error
        self.model.name = folder.name
        names = [self.model.names[i] for i in range(2, self.model.njoints)]
        self.joint_names: tuple[str, ...] = tuple(names)
        self._joint_index = {name: i for i, name in enumerate(names)}
        self._frame_id = {
            f.name: i for i, f in enumerate(self.model.frames) if f.type == pin.FrameType.BODY
        }
        self.lower: FloatArray = np.array(self.model.lowerPositionLimit[BASE_NQ:], dtype=float)
        self.upper: FloatArray = np.array(self.model.upperPositionLimit[BASE_NQ:], dtype=float)
        self.velocity_limit: FloatArray = np.array(
            [folder.joint_limit("velocity", n) for n in names], dtype=float
        )
        self.acceleration_limit: FloatArray = np.array(
            [folder.joint_limit("acceleration", n) for n in names], dtype=float
        )

    @classmethod
    def load(cls, name_or_path: str, base_dir: Path | None = None) -> Robot:
        """Load robot ``name_or_path`` (see :func:`r2op.robot.folder.find_robot_folder`)."""
        return cls(RobotFolder.read(name_or_path, base_dir))

    @property
    def name(self) -> str:
        """The robot's name."""
        return self.folder.name

    @property
    def nq(self) -> int:
        """Size of a configuration vector."""
        return int(self.model.nq)

    @property
    def nv(self) -> int:
        """Size of a velocity vector (the robot's degrees of freedom)."""
        return int(self.model.nv)

    @property
    def frame_names(self) -> tuple[str, ...]:
        """Every link frame, in model order."""
        return tuple(self._frame_id)

    def frame_id(self, name: str) -> int:
        """Pinocchio's id of link frame ``name``.

        Raises:
            FrameNotFound: with the closest names as suggestions.
        """
        try:
            return self._frame_id[name]
        except KeyError:
            raise FrameNotFound(name, self._frame_id) from None

    def joint_index(self, name: str) -> int:
        """Index of joint ``name`` among the moving joints (0-based, without the base)."""
        try:
            return self._joint_index[name]
        except KeyError:
            raise JointNotFound(name, self._joint_index) from None

    def q_index(self, joint: str) -> int:
        """Index of joint ``joint`` in a configuration vector."""
        return BASE_NQ + self.joint_index(joint)

    def v_index(self, joint: str) -> int:
        """Index of joint ``joint`` in a velocity vector."""
        return BASE_NV + self.joint_index(joint)

    def group(self, name: str) -> tuple[str, ...]:
        """Joint names of planning group ``name``."""
        try:
            return self.folder.groups[name]
        except KeyError:
            raise GroupNotFound(name, self.folder.groups) from None

    def group_floats_base(self, name: str) -> bool:
        """True when group ``name`` (or a group it joins) moves the floating base."""
        self.group(name)
        groups = self.description.groups
        pending, seen = [name], set()
        while pending:
            current = pending.pop()
            if current in seen:
                continue
            seen.add(current)
            if groups[current].floating_base:
                return True
            pending.extend(groups[current].groups)
        return False

    def pose(self, name: str) -> dict[str, float]:
        """Joint values [rad] of named pose ``name``."""
        try:
            return dict(self.description.poses[name])
        except KeyError:
            raise PoseNotFound(name, self.description.poses) from None

    @cached_property
    def _neutral(self) -> FloatArray:
        q: FloatArray = pin.neutral(self.model)
        return q

    def configuration(
        self,
        joints: Mapping[str, float] | None = None,
        base: pin.SE3 | None = None,
        *,
        pose: str | None = None,
    ) -> FloatArray:
        """A configuration vector.

        Args:
            joints: joint values [rad]; joints not given are 0, or from ``pose``.
            base: placement of the base link in the world (identity by default).
            pose: a named pose to start from.
        """
        q = self._neutral.copy()
        values = dict(self.pose(pose)) if pose is not None else {}
        values.update(joints or {})
        for name, value in values.items():
            q[self.q_index(name)] = value
        if base is not None:
            q[:BASE_NQ] = pin.SE3ToXYZQUAT(base)
        return q

    def joints_of(self, q: FloatArray) -> FloatArray:
        """The joint part of configuration ``q`` [rad]."""
        return q[BASE_NQ:]

    def base_of(self, q: FloatArray) -> pin.SE3:
        """The base placement of configuration ``q``."""
        return pin.XYZQUATToSE3(q[:BASE_NQ])

    def within_limits(self, q: FloatArray, tolerance: float = 0.0) -> bool:
        """True when every joint of ``q`` is within its limits (± ``tolerance`` [rad])."""
        joints = self.joints_of(q)
        return bool(
            np.all(joints >= self.lower - tolerance) and np.all(joints <= self.upper + tolerance)
        )

    def random_configuration(
        self, rng: np.random.Generator, base: pin.SE3 | None = None
    ) -> FloatArray:
        """Joints uniform within their limits, the base at ``base`` (identity by default)."""
        q = self.configuration(base=base)
        q[BASE_NQ:] = rng.uniform(self.lower, self.upper)
        return q
