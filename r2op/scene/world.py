"""The world an operation runs in: object poses, held objects, and the robot's configuration.

:class:`WorldState` is what one subtask hands to the next: the robot configuration ``q``
(pinocchio layout), each scene object's world pose ``T_world_object``, and each held object's
pose relative to the link holding it. Frames are resolved here to what the planner needs: a
robot link with a fixed offset (a held object, or a frame on one) or a world pose (``world``,
a free object, a frame on one).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from r2op.errors import FrameNotFound, R2opError
from r2op.language import models as spec
from r2op.robot.collision import Box, Capsule, CollisionObject, Cylinder, Mesh, Shape, Sphere
from r2op.robot.graph import WORLD
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import BASE_NQ, Robot

FloatArray = npt.NDArray[np.float64]


def pose_matrix(pose: spec.Pose) -> FloatArray:
    """``T`` (4 × 4) of a language pose: translation [m], rpy (fixed axes) or quaternion."""
    transform = np.eye(4)
    if pose.quat is not None:
        x, y, z, w = pose.quat
        transform[:3, :3] = pin.Quaternion(w, x, y, z).normalized().matrix()
    elif pose.rpy is not None:
        transform[:3, :3] = pin.rpy.rpyToMatrix(*pose.rpy)
    transform[:3, 3] = pose.xyz
    return transform


def collision_shape(shape: spec.Shape, folder: Path) -> Shape:
    """The collision shape of a language shape (mesh files relative to ``folder``)."""
    pose = pose_matrix(shape.pose)
    if isinstance(shape, spec.BoxShape):
        return Box(tuple(shape.box), pose)  # type: ignore[arg-type]
    if isinstance(shape, spec.SphereShape):
        return Sphere(shape.sphere, pose)
    if isinstance(shape, spec.CylinderShape):
        return Cylinder(shape.cylinder.radius, shape.cylinder.length, pose)
    if isinstance(shape, spec.CapsuleShape):
        return Capsule(shape.capsule.radius, shape.capsule.length, pose)
    if isinstance(shape, spec.MeshShape):
        return Mesh.from_file(folder / shape.mesh.file, shape.mesh.scale, pose)
    raise TypeError(f"unknown shape {shape!r}")


@dataclass(frozen=True)
class Held:
    """An object held by a robot link.

    Attributes:
        link: the holding link.
        object_in_link: the object's pose in the link frame.
    """

    link: str
    object_in_link: FloatArray


@dataclass(frozen=True)
class WorldState:
    """The state between subtasks: robot configuration, object poses, held objects.

    Attributes:
        q: the robot configuration (pinocchio layout).
        objects: language objects by name (for frames and shapes).
        poses: ``T_world_object`` of every object not held.
        held: held objects by name.
    """

    q: FloatArray
    objects: Mapping[str, spec.SceneObject]
    poses: Mapping[str, FloatArray]
    held: Mapping[str, Held] = field(default_factory=dict)

    def with_q(self, q: FloatArray) -> WorldState:
        """The same world with the robot at ``q``."""
        return dataclasses.replace(self, q=np.array(q, dtype=float))

    def split(self, name: str) -> tuple[str, str | None]:
        """``(object, frame)`` of a frame name ``object`` or ``object/frame``.

        Raises:
            FrameNotFound: no such object or object frame.
        """
        obj, _, frame = name.partition("/")
        if obj not in self.objects:
            raise FrameNotFound(name, [*self.objects, WORLD])
        if frame and frame not in self.objects[obj].frames:
            raise FrameNotFound(name, [f"{obj}/{f}" for f in self.objects[obj].frames])
        return obj, frame or None

    def frame_in_object(self, name: str) -> FloatArray:
        """The pose of object frame ``name`` in its object's frame (identity for the origin)."""
        obj, frame = self.split(name)
        return pose_matrix(self.objects[obj].frames[frame]) if frame else np.eye(4)

    def world_pose(self, name: str, kin: Kinematics) -> FloatArray:
        """``T_world_frame`` of ``world``, a robot link, an object or an object frame.

        ``kin`` must be updated at ``self.q``.
        """
        if name == WORLD:
            return np.eye(4)
        if name in kin.robot.frame_names:
            return kin.pose(name)
        obj, _ = self.split(name)
        return self.object_pose(obj, kin) @ self.frame_in_object(name)

    def object_pose(self, name: str, kin: Kinematics) -> FloatArray:
        """``T_world_object`` of object ``name`` (``kin`` updated at ``self.q``)."""
        held = self.held.get(name)
        if held is not None:
            pose: FloatArray = kin.pose(held.link) @ held.object_in_link
            return pose
        return np.array(self.poses[name])

    def link_and_offset(self, name: str) -> tuple[str | None, FloatArray]:
        """``(link, T_link_frame)`` of a robot-borne frame, else ``(None, T_world_frame)``.

        A robot link is itself with no offset; a held object (or a frame on it) is its
        holding link with the object's offset; anything else is fixed in the world.
        """
        if name == WORLD:
            return None, np.eye(4)
        obj, _ = self.split(name)
        held = self.held.get(obj)
        if held is not None:
            return held.link, held.object_in_link @ self.frame_in_object(name)
        return None, np.array(self.poses[obj]) @ self.frame_in_object(name)

    def grasp(self, name: str, link: str, kin: Kinematics) -> WorldState:
        """The world after ``link`` grasps object ``name`` where it is now."""
        if name in self.held:
            raise R2opError(f"{name} is already held by {self.held[name].link}")
        object_in_link = np.linalg.inv(kin.pose(link)) @ self.object_pose(name, kin)
        held = {**self.held, name: Held(link, object_in_link)}
        poses = {k: v for k, v in self.poses.items() if k != name}
        return dataclasses.replace(self, held=held, poses=poses)

    def release(self, name: str, kin: Kinematics) -> WorldState:
        """The world after object ``name`` is let go where its link holds it now."""
        if name not in self.held:
            raise R2opError(f"{name} is not held")
        pose = self.object_pose(name, kin)
        held = {k: v for k, v in self.held.items() if k != name}
        return dataclasses.replace(self, held=held, poses={**self.poses, name: pose})

    def collision_objects(self, folder: Path, kin: Kinematics) -> list[CollisionObject]:
        """The objects with shapes, at their current world poses, for a collision world."""
        return [
            CollisionObject(
                name,
                self.object_pose(name, kin),
                tuple(collision_shape(s, folder) for s in obj.shapes),
            )
            for name, obj in self.objects.items()
            if obj.shapes
        ]


def initial_state(
    robot: Robot, operation: spec.Operation, objects: Mapping[str, spec.SceneObject]
) -> WorldState:
    """The world at the start of ``operation``: pose, joint overrides, base placement.

    ``start.attach`` places the floating base so that the link sits exactly on the frame;
    ``start.base`` gives the root link's world pose directly; with neither, the base is at the
    world origin.
    """
    start = operation.start
    q = robot.configuration(dict(start.joints), pose=start.pose)
    poses = {name: pose_matrix(obj.pose) for name, obj in objects.items()}
    state = WorldState(q, dict(objects), poses)
    if start.base is not None:
        q[:BASE_NQ] = pin.SE3ToXYZQUAT(pin.SE3(pose_matrix(start.base)))
    elif start.attach is not None:
        kin = Kinematics(robot)
        kin.update(q)
        link_in_base = kin.pose(start.attach.link, relative_to=None)  # base at identity
        frame_in_world = state.world_pose(start.attach.to, kin)
        base_in_world = frame_in_world @ np.linalg.inv(link_in_base)
        q[:BASE_NQ] = pin.SE3ToXYZQUAT(pin.SE3(base_in_world))
    return state.with_q(q)
