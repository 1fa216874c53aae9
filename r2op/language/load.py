"""Loading an operation file, and its scene file, into models and located diagnostics.

This is the language layer's one entry point: text → located YAML (:mod:`r2op.language.source`)
→ models (:mod:`r2op.language.models`) with every problem a Diagnostic, never an exception. A
``scene:`` given as a path is read relative to the operation file, and its diagnostics point
into the scene file. Scene and mesh paths follow :mod:`r2op.language.paths`: relative to the file
that names them, inside the operation's folder unless allowed, regular files.
"""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Final, Literal

from r2op import codes
from r2op.diagnostics import Diagnostic, Severity, Span, has_errors
from r2op.language.mesh_files import problem as mesh_problem
from r2op.language.models import MeshShape, Operation, Scene, SceneObject
from r2op.language.paths import Refusal, referenced
from r2op.language.source import (
    LocatedEntry,
    LocatedMapping,
    LocatedNode,
    LocatedScalar,
    LocatedSequence,
    ParseResult,
    PathElement,
    SourceTree,
    YamlLimits,
    child_of,
    parse_yaml,
    read_yaml,
)
from r2op.language.validation import validate_tree

__all__ = [
    "STDIN",
    "STDIN_NAME",
    "LoadResult",
    "is_scene",
    "load_operation",
    "load_operation_text",
]

STDIN: Final = Path("-")
"""The operation path that stands for standard input (``r2op validate -``): read from
``sys.stdin``, named :data:`STDIN_NAME` in diagnostics, its paths relative to the current
folder (``Path("-").parent``)."""
STDIN_NAME: Final = "<stdin>"

_DEGREE_KEYS = {"rpy": "rpy_deg", "tolerance": "tolerance_deg", "joints": "joints_deg"}


@dataclass(frozen=True)
class LoadResult:
    """An operation as loaded: the model (only when there is no error) and what was found.

    Attributes:
        operation: The validated operation, or None when any error was found.
        diagnostics: All problems found, sorted by file, line, column and code.
        source: The operation file's located tree (None when it could not be parsed).
        scene: The scene (from its file, or inline), when valid.
        scene_source: The scene file's located tree, when the scene is a file.
        text: The file's text when it could not be parsed (to quote a syntax error's line).
        kind: ``scene`` for a scene file loaded on its own (:func:`is_scene`): its tree is
            ``source``, its model ``scene``, and ``operation`` is None.
    """

    operation: Operation | None
    diagnostics: list[Diagnostic]
    source: SourceTree | None = None
    scene: Scene | None = None
    scene_source: SourceTree | None = field(default=None)
    text: str | None = None
    kind: Literal["operation", "scene"] = "operation"

    @property
    def ok(self) -> bool:
        """Whether no error was found (warnings allowed)."""
        return not has_errors(self.diagnostics)

    def objects(self) -> dict[str, SceneObject]:
        """All objects: the scene's, then those under the operation's ``objects:``."""
        merged = dict(self.scene.objects) if self.scene is not None else {}
        if self.operation is not None:
            merged.update(self.operation.objects)
        return merged

    def span_of(self, path: tuple[PathElement, ...], *, key: bool = False) -> Span | None:
        """The source span of a place in the model, or of its nearest ancestor.

        Paths are model paths such as ``("subtasks", 3, "goal", 0, "position", "box")``.
        ``("scene", ...)`` continues into the scene file when the scene is a file; a field
        converted from degrees (``rpy``, ``tolerance``, ``joints``) finds its ``*_deg`` key.

        Args:
            path: Keys and indices from the top of the operation.
            key: Point at the mapping key of the last element instead of its value.
        """
        tree = self.source
        if path[:1] == ("scene",) and self.scene_source is not None:
            tree, path = self.scene_source, path[1:]
        if tree is None:
            return None
        return tree.span_at(_with_degree_keys(tree, path), key=key)

    def object_span(self, name: str) -> Span | None:
        """Where an object is defined: under the operation's ``objects:`` or in the scene."""
        if self.source is not None and self.source.node_at(("objects", name)) is not None:
            return self.source.span_at(("objects", name), key=True)
        if self.scene_source is not None and self.scene_source.node_at(("objects", name)):
            return self.scene_source.span_at(("objects", name), key=True)
        if self.source is not None and self.source.node_at(("scene", "objects", name)):
            return self.source.span_at(("scene", "objects", name), key=True)
        return None


def _with_degree_keys(tree: SourceTree, path: tuple[PathElement, ...]) -> tuple[PathElement, ...]:
    """Replaces ``rpy`` by ``rpy_deg`` (and alike) where only the latter is in the source
    (one walk down the tree: spans are asked for thousands of times in a large operation)."""
    result: list[PathElement] = []
    node: LocatedNode | None = tree.root
    for element in path:
        child = None if node is None else child_of(node, element)
        if child is None and node is not None and isinstance(element, str):
            alias = _DEGREE_KEYS.get(element)
            found = None if alias is None else child_of(node, alias)
            if alias is not None and found is not None:
                element, child = alias, found
        result.append(element)
        node = child.value if isinstance(child, LocatedEntry) else child
    return tuple(result)


def load_operation(
    path: Path,
    *,
    allow_outside: bool = False,
    limits: YamlLimits | None = None,
    scenes: bool = False,
) -> LoadResult:
    """Loads and validates an operation file, and its scene file if it names one.

    Args:
        path: The operation file; spans name it as given. :data:`STDIN` reads standard
            input, with the current folder as the operation's folder.
        allow_outside: Allow scene, mesh and robot paths outside the operation's folder.
        limits: Bounds on size and nesting of each file; the defaults when None.
        scenes: Load a file that is a scene (:func:`is_scene`) as a scene
            (``kind == "scene"``) instead of reporting what an operation lacks.

    Returns:
        The result; problems are diagnostics, never exceptions.
    """
    parsed = _read_stdin(limits) if path == STDIN else read_yaml(path, limits=limits)
    if scenes and parsed.tree is not None and is_scene(parsed.tree):
        return _load_scene(parsed, path.parent, allow_outside=allow_outside)
    return _load(parsed, path.parent, allow_outside=allow_outside, limits=limits)


def _read_stdin(limits: YamlLimits | None) -> ParseResult:
    """Standard input, read to its end (at most one byte past the size limit), parsed."""
    limit = (limits or YamlLimits()).max_bytes
    try:
        stream = getattr(sys.stdin, "buffer", None)
        if stream is None:
            raise OSError("standard input is closed")
        data = stream.read(limit + 1)
    except (OSError, ValueError) as exc:  # closed, or not readable (a test's capture)
        reason = getattr(exc, "strerror", None) or str(exc) or type(exc).__name__
        diagnostic = Diagnostic(
            codes.FILE_NOT_FOUND,
            Severity.ERROR,
            f"cannot read `{STDIN_NAME}`: {reason}",
            Span.point(STDIN_NAME, 1, 1),
        )
        return ParseResult(None, (diagnostic,))
    return parse_yaml(data, STDIN_NAME, limits=limits)


def load_operation_text(
    text: str | bytes,
    filename: str = "<operation>",
    *,
    base_dir: Path | None = None,
    allow_outside: bool = False,
    limits: YamlLimits | None = None,
) -> LoadResult:
    """Loads and validates an operation given as text.

    Args:
        text: The operation's YAML.
        filename: The name spans carry.
        base_dir: The folder a scene path is relative to; the folder of ``filename`` when None.
        allow_outside: Allow scene and mesh files outside ``base_dir``.
        limits: Bounds on size and nesting; the defaults when None.
    """
    parsed = parse_yaml(text, filename, limits=limits)
    folder = base_dir if base_dir is not None else Path(filename).parent
    return _load(parsed, folder, allow_outside=allow_outside, limits=limits)


def _load(
    parsed: ParseResult, folder: Path, *, allow_outside: bool, limits: YamlLimits | None
) -> LoadResult:
    diagnostics = list(parsed.diagnostics)
    tree = parsed.tree
    if tree is None:
        return LoadResult(None, sorted(diagnostics), text=parsed.text)
    operation, found = validate_tree(Operation, tree)
    diagnostics += found
    scene: Scene | None = None
    scene_source: SourceTree | None = None
    scene_node = tree.node_at(("scene",))
    if isinstance(scene_node, LocatedScalar) and isinstance(scene_node.value, str):
        scene_node = scene_node if scene_node.value.strip() else None  # the model reports it
    if isinstance(scene_node, LocatedScalar) and isinstance(scene_node.value, str):
        scene_source, scene, found = _load_scene_file(
            scene_node, folder, allow_outside=allow_outside, limits=limits
        )
        diagnostics += found
        if scene_source is not None:
            diagnostics += _duplicate_objects(tree, scene_source)
    elif operation is not None and isinstance(operation.scene, Scene):
        scene = operation.scene
        diagnostics += _duplicate_objects(tree, tree, ("scene", "objects"))
    diagnostics += _mesh_refusals(tree, folder, folder, allow_outside=allow_outside)
    ok = not has_errors(diagnostics)
    return LoadResult(
        operation if ok else None, sorted(diagnostics), tree, scene if ok else None, scene_source
    )


def _load_scene_file(
    node: LocatedScalar, folder: Path, *, allow_outside: bool, limits: YamlLimits | None
) -> tuple[SourceTree | None, Scene | None, list[Diagnostic]]:
    name = str(node.value)

    def refuse(code: str, message: str, hint: str | None) -> list[Diagnostic]:
        return [Diagnostic(code, Severity.ERROR, message, node.span, hint)]

    target, refusal = referenced(
        name, folder, folder, allow_outside=allow_outside, what="scene file"
    )
    if refusal is not None:
        return None, None, refuse(refusal.code, refusal.message, refusal.hint)
    parsed = read_yaml(target, file=str(target), limits=limits)
    diagnostics = [
        d if d.span is not None else Diagnostic(d.code, d.severity, d.message, node.span, d.hint)
        for d in parsed.diagnostics
    ]
    if parsed.tree is None:
        return None, None, diagnostics
    scene, found = validate_tree(Scene, parsed.tree)
    found += _mesh_refusals(parsed.tree, target.parent, folder, allow_outside=allow_outside)
    if scene is not None:
        scene = _meshes_from(scene, target.parent, folder)
    return parsed.tree, scene, diagnostics + found


def _mesh_refusals(
    tree: SourceTree, relative_to: Path, folder: Path, *, allow_outside: bool
) -> list[Diagnostic]:
    """An error at every ``mesh: {file: ...}`` of ``tree`` that names a file outside
    ``folder`` (unless allowed), one that is missing, special or unreadable, or one that
    is not a mesh (:mod:`r2op.language.mesh_files`); a position volume's must be closed."""
    found = []
    problems: dict[tuple[Path, bool], Refusal | None] = {}  # each file read once
    for node, volume in _mesh_files(tree.root, set()):
        name = str(node.value)
        target, refusal = referenced(
            name, relative_to, folder, allow_outside=allow_outside, what="mesh file"
        )
        if refusal is None:
            if (target, volume) not in problems:
                problems[target, volume] = _mesh_problem(name, target, volume)
            refusal = problems[target, volume]
        if refusal is not None:
            found.append(
                Diagnostic(refusal.code, Severity.ERROR, refusal.message, node.span, refusal.hint)
            )
    return found


def _mesh_problem(name: str, path: Path, volume: bool) -> Refusal | None:
    try:
        found = mesh_problem(path, volume=volume)
    except OSError as error:
        found = f"cannot be read: {error.strerror or error}"
    if found is None:
        return None
    what = "mesh volume" if volume else "mesh file"
    hint = None
    if "not closed" in found:
        hint = "a position volume must enclose space: close the mesh, or use a box or sphere"
    return Refusal(codes.BAD_MESH, f"{what} `{name}` {found}", hint)


def _mesh_files(
    node: LocatedNode, seen: set[tuple[int, object]], parent: object = None
) -> list[tuple[LocatedScalar, bool]]:
    """The ``file`` scalars of every ``mesh:`` mapping under ``node``, in source order,
    each with whether it is a position volume (under ``position:``); a node reached again
    through an alias in the same place (in ``seen``) is not walked again."""
    if (id(node), parent) in seen:
        return []
    seen.add((id(node), parent))
    out: list[tuple[LocatedScalar, bool]] = []
    if isinstance(node, LocatedSequence):
        for item in node.items:
            out += _mesh_files(item, seen, parent)
    elif isinstance(node, LocatedMapping):
        for entry in node.entries:
            value = entry.value
            if entry.key.value == "mesh" and isinstance(value, LocatedMapping):
                file = value.get("file")
                if file is not None and isinstance(file.value, LocatedScalar):
                    if isinstance(file.value.value, str) and file.value.value.strip():
                        out.append((file.value, parent == "position"))
                    continue
            out += _mesh_files(value, seen, entry.key.value)
    return out


def _meshes_from(scene: Scene, scene_folder: Path, folder: Path) -> Scene:
    """``scene`` with its mesh files (relative to the scene file, in ``scene_folder``)
    made relative to the operation's ``folder``, where everything else resolves them."""
    objects = {}
    for name, obj in scene.objects.items():
        shapes = tuple(
            shape.model_copy(
                update={
                    "mesh": shape.mesh.model_copy(
                        update={"file": os.path.relpath(scene_folder / shape.mesh.file, folder)}
                    )
                }
            )
            if isinstance(shape, MeshShape)
            else shape
            for shape in obj.shapes
        )
        objects[name] = obj.model_copy(update={"shapes": shapes})
    return scene.model_copy(update={"objects": objects})


def _duplicate_objects(
    operation: SourceTree, scene: SourceTree, scene_path: tuple[PathElement, ...] = ("objects",)
) -> list[Diagnostic]:
    """An object under the operation's ``objects:`` that the scene defines too is an error."""
    ours = operation.node_at(("objects",))
    theirs = scene.node_at(scene_path)
    if not isinstance(ours, LocatedMapping) or not isinstance(theirs, LocatedMapping):
        return []
    found = []
    for entry in ours.entries:
        other = theirs.get(entry.key.value)
        if other is not None:
            found.append(
                Diagnostic(
                    codes.DUPLICATE_OBJECT,
                    Severity.ERROR,
                    f"object `{entry.key.value}` is also defined in the scene",
                    entry.key.span,
                    f"the scene defines it at {other.key.span}; rename one of them",
                )
            )
    return found


_OPERATION_ONLY: Final = frozenset(
    {"subtasks", "robot", "name", "start", "defaults", "constraints", "scene"}
)


def is_scene(tree: SourceTree) -> bool:
    """Whether a file is a scene rather than an operation: it names the scene schema in a
    ``$schema=`` comment on its first line, or it has ``objects:`` and none of the keys only
    an operation has (``subtasks``, ``robot``, ``name``, ...)."""
    first = tree.text.lstrip("\ufeff").split("\n", 1)[0]
    if first.startswith("#") and "$schema=" in first:
        return "scene.schema" in first
    keys = {entry.key.value for entry in tree.root.entries}
    return "objects" in keys and not keys & _OPERATION_ONLY


def _load_scene(parsed: ParseResult, folder: Path, *, allow_outside: bool) -> LoadResult:
    """A scene file on its own: the model, its mesh files, with the file as ``source``."""
    assert parsed.tree is not None
    scene, found = validate_tree(Scene, parsed.tree)
    diagnostics = [*parsed.diagnostics, *found]
    diagnostics += _mesh_refusals(parsed.tree, folder, folder, allow_outside=allow_outside)
    ok = not has_errors(diagnostics)
    return LoadResult(
        None, sorted(diagnostics), parsed.tree, scene if ok else None, None, kind="scene"
    )
