"""Writing a compiled operation: YAML or JSON text, and a rich table view for a terminal.

Both texts are deterministic: the data has a fixed key order, floats are written as Python's
shortest round-trip representation, and infinite tolerances as ``.inf`` (YAML) or the string
``"inf"`` (JSON, which has no infinity).
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Mapping
from typing import Any

from rich import box
from rich.console import Group, RenderableType
from rich.table import Table
from rich.text import Text

from r2op import yaml_text
from r2op.compile.compiler import CompiledOperation, CompiledSubtask, StackEntry
from r2op.language.models import SceneObject


def _flow(value: dict[str, Any] | list[Any]) -> bool:
    """Lists of scalars on one line; mappings, and lists that hold collections, as blocks."""
    if not isinstance(value, list):
        return False
    for item in value:  # noqa: SIM110 - a loop: 3× faster than all() on the many short lists
        if isinstance(item, dict | list):
            return False
    return True


def to_yaml(compiled: CompiledOperation) -> str:
    """The compiled operation as YAML text."""
    header = "# compiled by r2op: ordered constraint stacks, solved level by level\n"
    return header + yaml_text.dump(compiled.to_data(), flow=_flow, width=100)


def _finite(value: Any) -> Any:
    if isinstance(value, float) and math.isinf(value):
        return "inf" if value > 0 else "-inf"
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_finite(v) for v in value]
    return value


def to_json(compiled: CompiledOperation) -> str:
    """The compiled operation as JSON text."""
    return json.dumps(_finite(compiled.to_data()), indent=2, ensure_ascii=False) + "\n"


def subtask_fingerprints(compiled: CompiledOperation) -> dict[str, str]:
    """SHA-256 of each compiled subtask (by name), of what it asks the robot to do: where it
    and its constraints are written in the file (every ``source``) is left out, so moving
    text or comments changes nothing, while a changed constraint, ACM, root or order does."""
    data = _without_sources(_finite(compiled.to_data()))
    return {subtask["name"]: _sha256(subtask) for subtask in data["subtasks"]}


def fingerprint(compiled: CompiledOperation, objects: Mapping[str, SceneObject]) -> str:
    """SHA-256 of what a run of the compiled operation depends on: its name, the robot's
    description (``robot.yaml``), the start, the scene's ``objects`` (shapes, frames,
    waypoints, poses) and :func:`subtask_fingerprints` in order; not the file's path."""
    return _sha256(
        [
            compiled.name,
            compiled.robot.description.model_dump(mode="json"),
            compiled.operation.start.model_dump(mode="json"),
            {name: obj.model_dump(mode="json") for name, obj in sorted(objects.items())},
            list(subtask_fingerprints(compiled).items()),
        ]
    )


def changed_subtasks(before: dict[str, str], after: dict[str, str]) -> list[str]:
    """What differs between two :func:`subtask_fingerprints`, in words: subtasks changed,
    added, removed or moved; when they are the same, what else :func:`fingerprint` covers."""
    out = [f"{name} changed" for name in after if name in before and before[name] != after[name]]
    out += [f"{name} added" for name in after if name not in before]
    out += [f"{name} removed" for name in before if name not in after]
    if not out and list(before) != list(after):
        out.append("subtasks reordered")
    if not out:
        out.append("the scene's objects, the start or the robot's description changed")
    return out


def _without_sources(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _without_sources(v) for k, v in value.items() if k != "source"}
    if isinstance(value, list):
        return [_without_sources(v) for v in value]
    return value


def _sha256(value: Any) -> str:
    text = json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode()).hexdigest()


def _volume(entry: StackEntry) -> str:
    e = entry.entry
    parts = []
    if e.position is not None:
        ((kind, size),) = e.position.model_dump(mode="json", exclude_none=True).items()
        if isinstance(size, dict):
            size = "×".join(f"{v:g}" for v in size.values() if isinstance(v, float | int))
        elif isinstance(size, list):
            size = "×".join(f"{v:g}" for v in size)
        parts.append(f"{kind} {size}")
    if e.orientation is not None:
        parts.append(
            "rot " + " ".join("free" if math.isinf(t) else f"{t:.3g}" for t in e.orientation)
        )
    return ", ".join(parts) or "—"


def _target(entry: StackEntry) -> str:
    target = entry.entry.target
    if target == "current":
        return "current"
    return " ".join(f"{v:+.2f}" for v in target.xyz)


def _stack_table(title: str, stack: tuple[StackEntry, ...]) -> Table:
    """One stack, two lines a level (the frame and what it is relative to; the bounds and
    the target), so that frame names are never cut and the table fits 80 columns."""
    table = Table(title=title, title_justify="left", box=box.SIMPLE_HEAD, padding=(0, 1))
    table.add_column("#", justify="right")
    table.add_column("frame (G global, R relative)\n  in frame", no_wrap=True)
    table.add_column("bounds\n  at target", min_width=20)
    for item in stack:
        e = item.entry
        kind = "R" if e.relative else "G"
        frame = Text(f"{kind} {e.frame} ")
        frame.append(f"({e.name or e.origin})", style="dim")
        frame.append(f"\n  in {e.base}")
        table.add_row(str(item.level), frame, Text(f"{_volume(item)}\n  at {_target(item)}"))
    return table


def _subtask_view(s: CompiledSubtask) -> RenderableType:
    head = Text.assemble((f"{s.index + 1}. {s.name}", "bold"), f"  [{s.kind}]")
    if s.root is None:
        action = None if s.action is None else s.action.model_dump(mode="json", exclude_none=True)
        return Group(head, Text(f"   action: {action}"))
    root = s.root
    moving = f"{len(root.joints)} joints" + (" + floating base" if root.floating_base else "")
    info = Text(f"   root {root.root} ({root.reason}); moves {moving}")
    parts: list[RenderableType] = [head, info, _stack_table("   path stack", s.path_stack)]
    if s.waypoints:
        for step in s.waypoints:
            contact = " (contact)" if step.contact else ""
            parts.append(
                _stack_table(f"   goal stack, waypoint {step.index}{contact}", step.goal_stack)
            )
    elif s.joint_goal is not None:
        parts.append(Text(f"   joint goal: {s.pose_goal or f'{len(s.joint_goal)} joints'}"))
    else:
        parts.append(_stack_table("   goal stack", s.goal_stack))
    return Group(*parts)


def render_compiled(compiled: CompiledOperation) -> RenderableType:
    """A terminal view: per subtask, the root, what moves, and the stacks as tables."""
    title = Text(
        f"{compiled.name}: {len(compiled.subtasks)} subtasks, robot {compiled.robot.name}",
        style="bold",
    )
    return Group(title, *(_subtask_view(s) for s in compiled.subtasks))
