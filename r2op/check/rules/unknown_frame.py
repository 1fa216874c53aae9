"""A frame name that is neither a robot link, `world`, nor an object's frame.

Constrained frames, base frames (`relative_to`), fixed links, the workspace centre, the
`start.attach` link and frame, and waypoint-set frames are checked. A bare name that is not a
robot link is left to `unknown-object` (R106).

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

from collections.abc import Iterator

from r2op.check.context import WORLD, Context, frame_references, suggestion
from r2op.check.diagnostics import Diagnostic, Severity

CODE = "R101"
NAME = "unknown-frame"
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Unknown frames, each with the closest known name."""
    for name, path, link_only in frame_references(ctx):
        if name in ctx.links or (not link_only and ctx.frame_known(name)):
            continue
        head, slash, rest = name.partition("/")
        if not link_only and slash and head in ctx.objects:
            frames = ctx.objects[head].frames
            hint = suggestion(rest, frames) or (
                f"object `{head}` has frames: {', '.join(sorted(frames))}"
                if frames
                else f"object `{head}` defines no `frames:`"
            )
            message = f"object `{head}` has no frame `{rest}`"
        elif link_only or slash or head in ctx.robot_prefixes:
            pool = ctx.links if link_only else {*ctx.links, WORLD, *ctx.objects, *ctx.object_frames}
            robot = ctx.robot.name if ctx.robot is not None else "the robot"
            hint = suggestion(name, pool) or f"`r2op robot frames {robot}` lists the frames"
            message = f"unknown {'link' if link_only else 'frame'} `{name}`"
        else:
            continue  # a bare name: unknown-object (R106)
        yield ctx.diagnostic(CODE, SEVERITY, message, path, hint)
