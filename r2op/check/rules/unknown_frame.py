"""A frame name that is neither a robot link, `world`, nor an object's frame.

Constrained frames, base frames (`relative_to`), fixed links, the workspace centre, the
`start.attach` link and frame, and waypoint-set frames are checked. A bare name that is not a
robot link is left to `unknown-object` (R106), and so is an object named by an operation
without a scene (`missing-scene`, R109). A waypoint's `relative_to` names a frame of its own
object, bare (`strap_front`) or qualified (`ctb/strap_front`); another object's frame is
reported here too.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb: {pose: {xyz: [1, 0, 0.5]}, frames: {strap_front: {xyz: [-0.2, 0, 0]}}}
    subtasks:
      - name: reach
        goal:
          - {frame: r2/left_palm, relative_to: ctb/strap_front, target: {xyz: [-0.1, 0, 0]},
             position: {sphere: 0.01}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      ctb: {pose: {xyz: [1, 0, 0.5]}, frames: {strap_front: {xyz: [-0.2, 0, 0]}}}
    subtasks:
      - name: reach
        goal:
          - {frame: r2/left_plam, relative_to: ctb/strap_frnt, target: {xyz: [-0.1, 0, 0]},
             position: {sphere: 0.01}}
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping

from r2op import codes
from r2op.check.context import Context, frame_references, object_path
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean
from r2op.language.load import LoadResult
from r2op.language.models import SceneObject
from r2op.language.source import PathElement
from r2op.robot.graph import WORLD

CODE = codes.UNKNOWN_FRAME
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Unknown frames, each with the closest known name."""
    yield from waypoint_frames(ctx.load, ctx.objects, lambda name: object_path(ctx, name))
    for name, path, link_only in frame_references(ctx):
        if name in ctx.links or (not link_only and ctx.frame_known(name)):
            continue
        if not link_only and ctx.scene_missing(name):
            continue  # missing-scene (R109)
        head, slash, rest = name.partition("/")
        if not link_only and slash and head in ctx.objects:
            frames = ctx.objects[head].frames
            hint = did_you_mean(rest, frames) or (
                f"object `{head}` has frames: {', '.join(sorted(frames))}"
                if frames
                else f"object `{head}` defines no `frames:`"
            )
            message = f"object `{head}` has no frame `{rest}`"
        elif link_only or slash or head in ctx.robot_prefixes:
            pool = ctx.links if link_only else {*ctx.links, WORLD, *ctx.objects, *ctx.object_frames}
            robot = ctx.robot.name if ctx.robot is not None else "the robot"
            hint = did_you_mean(name, pool) or f"`r2op robot frames {robot}` lists the frames"
            message = f"unknown {'link' if link_only else 'frame'} `{name}`"
        else:
            continue  # a bare name: unknown-object (R106)
        yield ctx.diagnostic(CODE, SEVERITY, message, path, hint)


def waypoint_frames(
    load: LoadResult,
    objects: Mapping[str, SceneObject],
    path_of: Callable[[str], tuple[PathElement, ...]],
) -> Iterator[Diagnostic]:
    """Waypoints relative to a frame their object does not have (also run on a scene file).

    Args:
        load: The loaded file (for spans).
        objects: The objects, by name.
        path_of: The model path of an object.
    """
    for name, obj in objects.items():
        for set_name, wset in obj.waypoints.items():
            for k, waypoint in enumerate(wset.sequence):
                written = waypoint.relative_to
                if written is None:
                    continue
                head, slash, rest = written.partition("/")
                frame = rest if slash else written
                if (slash and head == name) or not slash:
                    if frame in obj.frames:
                        continue
                    hint = did_you_mean(frame, obj.frames) or (
                        f"object `{name}` has frames: {', '.join(sorted(obj.frames))}"
                        if obj.frames
                        else f"object `{name}` defines no `frames:`"
                    )
                    message = f"object `{name}` has no frame `{frame}`"
                else:
                    message = (
                        f"a waypoint of `{name}` is relative to `{written}`, which is not a "
                        f"frame of `{name}`"
                    )
                    hint = (
                        "a waypoint set is relative to its own object: name one of its frames "
                        f"(`{name}/FRAME`, or `FRAME`), or define the set under `{head}`"
                    )
                at = (*path_of(name), "waypoints", set_name, "sequence", k, "relative_to")
                yield Diagnostic(CODE, SEVERITY, message, load.span_of(at), hint)
