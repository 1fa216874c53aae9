"""An ACM pattern (subtask `acm:`, or a waypoint set's `allow:`) that matches no link or object.

A typo in an `allow` leaves a contact forbidden (planning fails); in a `forbid` it leaves a
contact allowed (unsafe), so this is an error. Patterns use `*`, `?` and `[...]`, matched
case-sensitively against the robot's links and the scene's objects.

Passing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      handrail_2: {pose: {xyz: [0.45, 0, 0]}}
    subtasks:
      - name: turn
        fixed: [r2/left_leg/gripper/tip]
        goal: {joints: {r2/waist/joint0: 0.3}}
        acm: {allow: [[r2/right_leg/gripper/*, handrail_2]]}

Failing:

    version: 1
    name: demo
    robot: r2c6
    objects:
      handrail_2: {pose: {xyz: [0.45, 0, 0]}}
    subtasks:
      - name: turn
        fixed: [r2/left_leg/gripper/tip]
        goal: {joints: {r2/waist/joint0: 0.3}}
        acm: {allow: [[r2/right_leg/griper/*, handrail_3]]}
"""

from __future__ import annotations

import fnmatch
from collections.abc import Iterator

from r2op import codes
from r2op.check.context import Context, object_path
from r2op.diagnostics import Diagnostic, Severity
from r2op.errors import did_you_mean
from r2op.language.source import PathElement

CODE = codes.ACM_PATTERN_UNMATCHED
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True


def _patterns(ctx: Context) -> Iterator[tuple[str, tuple[PathElement, ...]]]:
    for i, subtask in enumerate(ctx.operation.subtasks):
        if subtask.acm is None:
            continue
        for key, pairs in (("allow", subtask.acm.allow), ("forbid", subtask.acm.forbid)):
            for k, pair in enumerate(pairs):
                for j, pattern in enumerate(pair):
                    yield pattern, ("subtasks", i, "acm", key, k, j)
    for name, obj in ctx.objects.items():
        for set_name, wset in obj.waypoints.items():
            for k, pattern in enumerate(wset.allow):
                yield pattern, (*object_path(ctx, name), "waypoints", set_name, "allow", k)


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Patterns that match nothing."""
    bodies = sorted({*ctx.links, *ctx.objects})
    for pattern, path in _patterns(ctx):
        if any(fnmatch.fnmatchcase(body, pattern) for body in bodies):
            continue
        hint = did_you_mean(pattern, bodies) or "patterns match robot links and scene objects"
        yield ctx.diagnostic(
            CODE, SEVERITY, f"ACM pattern `{pattern}` matches no link or object", path, hint
        )
