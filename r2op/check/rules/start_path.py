"""The start configuration violates a path constraint of the first motion subtask.

Decided without pinocchio where it can be: a path constraint with a `target:` pose and a
box, sphere or cylinder volume, on a robot link, relative to a robot link (always), or to
`world`, an object or an object frame when the start places the robot in the world
(`start.base`, or `start.attach` onto a known frame), with every joint on the way given by
`start.pose`/`start.joints`. Orientation bounds, meshes and held objects are left to the
planner, which reports a start outside its constraints before planning.

Passing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stow, base: {xyz: [0, 0, 0]}}
    subtasks:
      - name: turn
        fixed: [r2/left_leg/gripper/tip]
        path:
          - {frame: r2/waist_center, target: {xyz: [0, 0, 0]}, position: {sphere: 0.01}}
        goal: {joints: {r2/waist/joint0: 0.3}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    start: {pose: stow, base: {xyz: [0, 0, 0]}}
    subtasks:
      - name: turn
        fixed: [r2/left_leg/gripper/tip]
        path:
          - {frame: r2/waist_center, target: {xyz: [1, 0, 0]}, position: {sphere: 0.01}}
        goal: {joints: {r2/waist/joint0: 0.3}}
"""

from __future__ import annotations

from collections.abc import Iterator

from r2op import codes
from r2op.analysis.geometry import Transform, compose, inverse, pose_transform, rotate, transpose
from r2op.analysis.volumes import point_outside
from r2op.check.context import Context, start_kinematics
from r2op.diagnostics import Diagnostic, Severity
from r2op.language.models import Pose

CODE = codes.START_VIOLATES_PATH
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True
_TOLERANCE = 1e-6  # [m]


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Path constraints of the first motion that the start does not satisfy."""
    subtasks, _ = ctx.stacks()
    first = next((s for s in subtasks if not s.action), None)
    if first is None:
        return
    fk, world_root = start_kinematics(ctx)
    for e in first.path:
        if not isinstance(e.target, Pose) or e.position is None or e.frame not in ctx.links:
            continue
        placed: Transform | None
        if e.base in ctx.links:
            placed = fk.between(e.base, e.frame)
        else:
            base = ctx.world_pose(e.base)
            link = fk.from_root(e.frame)
            if base is None or link is None or world_root is None or e.base in first.held:
                continue
            placed = compose(inverse(base), compose(world_root, link))
        if placed is None:
            continue
        target = pose_transform(e.target)
        offset = tuple(p - t for p, t in zip(placed[1], target[1], strict=True))
        local = rotate(transpose(target[0]), offset)  # type: ignore[arg-type]
        outside = point_outside(e.position, local)
        if outside is not None and outside > _TOLERANCE:
            where = ", ".join(f"{x:.3f}" for x in placed[1])
            yield Diagnostic(
                CODE,
                SEVERITY,
                f"the start violates {e.label()} of subtask `{first.name}`: `{e.frame}` is "
                f"{outside:.3f} m outside its volume (at [{where}] in `{e.base}`)",
                e.span,
                "change the start (`start.pose`, `start.joints`) or the constraint's target, "
                "or add a subtask before it that reaches the constraint",
            )
