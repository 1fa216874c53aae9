"""An operation without a `scene:` that names objects: the scene file was left out.

Every object a name refers to (`ctb/strap_front`, `relative_to: handrail_1`, the objects of
actions and of `waypoints:` goals) must be defined by the scene or under `objects:`. With no
`scene:` at all, an unknown object most likely lives in a scene file the operation forgot
to name, so this is reported once per object, where it is first used, instead of as an
unknown frame or object. The hint names a scene file beside the operation (or in its
`scenes/` folder) that defines the object, when there is one.

Passing:

    version: 1
    name: demo
    robot: r2c6
    scene:
      objects:
        ctb: {pose: {xyz: [1, 0, 0.5]}, frames: {strap_front: {xyz: [-0.2, 0, 0]}}}
    subtasks:
      - name: reach
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/right_palm, relative_to: ctb/strap_front, target: {xyz: [-0.1, 0, 0]},
             position: {sphere: 0.01}}

Failing:

    version: 1
    name: demo
    robot: r2c6
    subtasks:
      - name: reach
        fixed: [r2/left_leg/gripper/tip]
        goal:
          - {frame: r2/right_palm, relative_to: ctb/strap_front, target: {xyz: [-0.1, 0, 0]},
             position: {sphere: 0.01}}
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

from r2op import codes
from r2op.check.context import Context, frame_references
from r2op.check.rules.unknown_object import action_uses
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.language.load import is_scene
from r2op.language.source import LocatedMapping, YamlLimits, read_yaml

CODE = codes.MISSING_SCENE
SEVERITY = Severity.ERROR
NEEDS_ROBOT = True

_MOST_FILES = 40  # scene files looked at for the hint
_LIMITS = YamlLimits(max_bytes=1024 * 1024)


def check(ctx: Context) -> Iterator[Diagnostic]:
    """Objects named by an operation that has no scene, once each, at their first use."""
    if ctx.operation.scene is not None:
        return
    uses = [(n, p) for n, p, link_only in frame_references(ctx) if not link_only]
    uses += list(action_uses(ctx))
    first: dict[str, Span | None] = {}
    for name, path in uses:
        if not ctx.scene_missing(name):
            continue
        head, span = name.partition("/")[0], ctx.span(path)
        known = first.get(head)
        if head not in first or (span is not None and (known is None or span < known)):
            first[head] = span
    if not first:
        return
    folder = Path(ctx.load.source.file).parent if ctx.load.source is not None else Path()
    scenes = _scene_files(folder)
    for name, span in first.items():
        defining = [rel for rel, objects in scenes if name in objects]
        hint = (
            f"add `scene: {defining[0]}`, a scene file that defines `{name}`"
            if defining
            else f"add `scene: FILE`, a scene file that defines `{name}`, or define "
            f"`{name}` under `objects:`"
        )
        yield ctx.diagnostic(
            CODE,
            SEVERITY,
            f"object `{name}` is not defined: this operation has no `scene:`",
            span,
            hint,
        )


def _scene_files(folder: Path) -> list[tuple[str, frozenset[str]]]:
    """Scene files beside the operation and in its ``scenes/`` folder, with their objects."""
    found: list[tuple[str, frozenset[str]]] = []
    try:
        candidates = sorted(folder.glob("*.yaml")) + sorted(folder.glob("scenes/*.yaml"))
    except OSError:
        return found
    for path in candidates[:_MOST_FILES]:
        if not path.is_file():
            continue
        tree = read_yaml(path, limits=_LIMITS).tree
        if tree is None or not is_scene(tree):
            continue
        node = tree.root.get("objects")
        if node is not None and isinstance(node.value, LocatedMapping):
            names = frozenset(str(e.key.value) for e in node.value.entries)
            found.append((os.path.relpath(path, folder), names))
    return found
