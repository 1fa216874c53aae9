"""The :class:`~r2op.view.model.Timeline`: world poses of every frame, precomputed per sample.

Scrubbing then only reads an array. Two sources:

- configurations (an operation's plan, a plan file): forward kinematics of every robot link
  at each sample, objects where the world state puts them (a held object follows its link),
  each object's frames on it (:func:`timeline_of_states`);
- a run log's ``/tf`` and ``/tf_static`` (each transform relative to its parent frame),
  chained to the world (:func:`timeline_of_transforms`); an object's frames are placed on
  it from the scene, when the scene is known.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from viser.transforms import SO3

from r2op.view.model import FloatArray, Timeline

if TYPE_CHECKING:
    from r2op.language.models import SceneObject
    from r2op.robot.model import Robot
    from r2op.scene.world import WorldState

SAMPLE_RATE = 50.0
"""Timeline samples per second of a plan [Hz] (a run log's ``/tf`` rate)."""


@dataclass(frozen=True)
class Piece:
    """A stretch of the timeline with one world state: the robot moves, the objects are
    where ``state`` has them (held ones on their links).

    Attributes:
        times: sample times [s] (n,).
        qs: robot configurations (n, nq).
        state: the world state (objects, held objects) during the stretch.
    """

    times: FloatArray
    qs: FloatArray
    state: WorldState


def object_frame_offsets(objects: Mapping[str, SceneObject]) -> dict[str, tuple[str, FloatArray]]:
    """``object/frame → (object, T_object_frame)`` of every frame the scene's objects
    define."""
    from r2op.scene.world import pose_matrix

    return {
        f"{name}/{frame}": (name, pose_matrix(pose))
        for name, obj in objects.items()
        for frame, pose in obj.frames.items()
    }


def timeline_of_states(robot: Robot, pieces: Sequence[Piece]) -> Timeline:
    """Poses of the robot's links, the objects and their frames at every sample of
    ``pieces`` (in order; at least one sample)."""
    import pinocchio as pin

    objects = pieces[0].state.objects
    offsets = object_frame_offsets(objects)
    links = robot.frame_names
    frames = (*links, *objects, *offsets)
    ids = [robot.frame_id(name) for name in links]
    model, data = robot.model, robot.model.createData()
    blocks, clock = [], []
    for piece in pieces:
        n = len(piece.times)
        poses = np.empty((n, len(frames), 4, 4))
        for k, q in enumerate(piece.qs):
            pin.framesForwardKinematics(model, data, q)
            poses[k, : len(links)] = [data.oMf[i].homogeneous for i in ids]
        slot = {name: j for j, name in enumerate(frames)}
        for name in objects:
            held = piece.state.held.get(name)
            if held is None:
                poses[:, slot[name]] = piece.state.poses[name]
            else:
                poses[:, slot[name]] = poses[:, slot[held.link]] @ held.object_in_link
        for name, (obj, offset) in offsets.items():
            poses[:, slot[name]] = poses[:, slot[obj]] @ offset
        blocks.append(poses)
        clock.append(np.asarray(piece.times, dtype=np.float64))
    return Timeline(np.concatenate(clock), frames, np.concatenate(blocks))


def _matrices(transforms: Sequence[Mapping[str, Any]]) -> FloatArray:
    """4 × 4 matrices of ``foxglove.FrameTransform`` messages (t, 4, 4)."""
    out = np.zeros((len(transforms), 4, 4))
    if not transforms:
        return out
    translations = [
        (t["translation"]["x"], t["translation"]["y"], t["translation"]["z"]) for t in transforms
    ]
    quats = [
        (t["rotation"]["x"], t["rotation"]["y"], t["rotation"]["z"], t["rotation"]["w"])
        for t in transforms
    ]
    out[:, :3, :3] = SO3.from_quaternion_xyzw(np.asarray(quats, dtype=np.float64)).as_matrix()
    out[:, :3, 3] = translations
    out[:, 3, 3] = 1.0
    return out


def _placed(
    name: str,
    edges: Mapping[str, tuple[str, FloatArray]],
    placed: dict[str, FloatArray],
    count: int,
) -> FloatArray:
    """``T_world_name`` at ``count`` samples: its edge's pose chained onto its parent's
    (memoised in ``placed``); a frame with no edge to the world is at the origin."""
    chain = []
    current = name
    while current not in placed and current in edges and current not in chain:
        chain.append(current)
        current = edges[current][0]
    pose = placed.get(current, np.broadcast_to(np.eye(4), (count, 4, 4)))
    for link in reversed(chain):
        pose = placed[link] = pose @ edges[link][1]
    return pose


def timeline_of_transforms(
    times: Sequence[float],
    messages: Sequence[Sequence[Mapping[str, Any]]],
    static: Sequence[Mapping[str, Any]],
    offsets: Mapping[str, tuple[str, FloatArray]] | None = None,
) -> Timeline:
    """World poses from a log's transforms.

    Args:
        times: each ``/tf`` message's time [s].
        messages: each ``/tf`` message's ``transforms`` (parent → child, in order).
        static: ``/tf_static``'s transforms (fixed in their parent).
        offsets: ``object/frame → (object, T_object_frame)`` to place objects' frames.

    Messages with the same parent of each child are chained as one batch, so a run's
    thousands of samples cost a few hundred batched products.
    """
    static_pose = dict(zip((t["child_frame_id"] for t in static), _matrices(static), strict=True))
    static_parent = {t["child_frame_id"]: t["parent_frame_id"] for t in static}
    groups: dict[tuple[tuple[str, str], ...], list[int]] = {}
    for k, transforms in enumerate(messages):
        key = tuple((t["parent_frame_id"], t["child_frame_id"]) for t in transforms)
        groups.setdefault(key, []).append(k)
    names: dict[str, None] = {}
    for key in groups:
        names.update((child, None) for _, child in key)
    names.update((child, None) for child in static_parent)
    names.update((name, None) for name in offsets or {})
    frames = tuple(names)
    slot = {name: j for j, name in enumerate(frames)}
    poses = np.tile(np.eye(4), (len(messages), len(frames), 1, 1))
    for key, rows in groups.items():
        index = np.array(rows)
        flat = [t for k in rows for t in messages[k]]
        local = _matrices(flat).reshape(len(rows), len(key), 4, 4)
        edges = {child: (parent, local[:, e]) for e, (parent, child) in enumerate(key)}
        for child in static_parent:
            edges.setdefault(
                child,
                (static_parent[child], np.broadcast_to(static_pose[child], (len(rows), 4, 4))),
            )
        for name, (obj, offset) in (offsets or {}).items():
            edges[name] = (obj, np.broadcast_to(offset, (len(rows), 4, 4)))
        placed: dict[str, FloatArray] = {}
        for name in frames:
            poses[index, slot[name]] = _placed(name, edges, placed, len(rows))
    return Timeline(np.asarray(times, dtype=np.float64), frames, poses)
