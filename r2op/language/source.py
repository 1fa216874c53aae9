"""Reading YAML text into a tree of located nodes, safely, with diagnostics instead of exceptions.

Only PyYAML's event parser is used (libyaml's ``CSafeLoader`` when available, else the pure
Python ``SafeLoader``): this module composes the nodes itself, so that it can

- keep the span of every node (mapping keys and values, sequence items), 1-based;
- report duplicate keys, explicit tags other than the plain data tags, complex keys;
- bound alias expansion (billion laughs) and nesting depth *before* building anything large,
  without recursion, so that no input can exhaust memory or the stack.

Plain scalars resolve as in the YAML 1.2 core schema (``yes``/``no``/``on``/``off`` stay strings,
``1e-3`` is a number, no timestamps), with ``.inf`` and ``.nan``; merge keys (``<<: *base``) are
supported. A file is read as UTF-8 (an optional BOM is dropped).
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final, Protocol, TypeAlias

import yaml

from r2op import codes
from r2op.diagnostics import Diagnostic, Severity, Span

__all__ = [
    "LocatedEntry",
    "LocatedMapping",
    "LocatedNode",
    "LocatedScalar",
    "LocatedSequence",
    "ParseResult",
    "PathElement",
    "ScalarValue",
    "SourceTree",
    "YamlLimits",
    "node_data",
    "parse_yaml",
    "read_yaml",
]

ScalarValue: TypeAlias = str | int | float | bool | None
PathElement: TypeAlias = str | int

_Loader: type[yaml.SafeLoader] | type[yaml.CSafeLoader]
try:
    _Loader = yaml.CSafeLoader
except AttributeError:  # pragma: no cover - PyYAML built without libyaml
    _Loader = yaml.SafeLoader

_TAG: Final = "tag:yaml.org,2002:"
_STR, _INT, _FLOAT, _BOOL, _NULL = (_TAG + t for t in ("str", "int", "float", "bool", "null"))
_SEQ, _MAP, _MERGE = _TAG + "seq", _TAG + "map", _TAG + "merge"
_SCALAR_TAGS: Final = frozenset({_STR, _INT, _FLOAT, _BOOL, _NULL})

_NULL_RE = re.compile(r"~|null|Null|NULL|")
_BOOL_RE = re.compile(r"true|True|TRUE|false|False|FALSE")
_INT_RE = re.compile(r"[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+")
_FLOAT_RE = re.compile(
    r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?"
    r"|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN)"
)
# Characters YAML 1.2 allows in a stream (c-printable), plus the BOM.
_NOT_PRINTABLE = re.compile(
    "[^\x09\x0a\x0d\x20-\x7e\x85\xa0-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]"
)


@dataclass(frozen=True, slots=True)
class YamlLimits:
    """Bounds on what a document may expand to.

    Attributes:
        max_alias_nodes: Most nodes that aliases may add in all (each ``*name`` adds its
            anchor's whole content): the guard against alias bombs. A document without
            aliases is bounded by ``max_bytes`` alone, so 10,000 subtasks are fine.
        max_depth: Deepest nesting of mappings and sequences (the top mapping is depth 1).
        max_bytes: Largest file read, in bytes.
    """

    max_alias_nodes: int = 100_000
    max_depth: int = 64
    max_bytes: int = 8 * 1024 * 1024


@dataclass(frozen=True, slots=True, eq=False)
class LocatedScalar:
    """A scalar with its resolved value, its tag, and where it is."""

    value: ScalarValue
    tag: str
    span: Span


@dataclass(frozen=True, slots=True, eq=False)
class LocatedSequence:
    """A sequence of located nodes."""

    items: tuple[LocatedNode, ...]
    span: Span


@dataclass(frozen=True, slots=True, eq=False)
class LocatedEntry:
    """One key/value pair of a mapping; the key is always a scalar."""

    key: LocatedScalar
    value: LocatedNode


@dataclass(frozen=True, slots=True, eq=False)
class LocatedMapping:
    """A mapping of located entries, in source order, without duplicate keys."""

    entries: tuple[LocatedEntry, ...]
    span: Span
    _index: dict[object, LocatedEntry] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_index", {_key_id(e.key.value): e for e in self.entries})

    def get(self, key: ScalarValue) -> LocatedEntry | None:
        """The entry with this key, or None."""
        return self._index.get(_key_id(key))


LocatedNode: TypeAlias = LocatedScalar | LocatedSequence | LocatedMapping


def _key_id(value: ScalarValue) -> object:
    # True == 1 == 1.0 in Python; in YAML they are different keys.
    return (type(value).__name__, value)


def node_data(node: LocatedNode) -> Any:
    """A located node as plain Python data (dicts, lists, scalars), aliases expanded."""
    if isinstance(node, LocatedScalar):
        return node.value
    if isinstance(node, LocatedSequence):
        return [node_data(item) for item in node.items]
    return {entry.key.value: node_data(entry.value) for entry in node.entries}


@dataclass(frozen=True, slots=True)
class SourceTree:
    """A parsed file: its text and its located top-level mapping.

    Attributes:
        file: The file name used in spans.
        text: The decoded text.
        root: The top-level mapping.
    """

    file: str
    text: str
    root: LocatedMapping

    def to_data(self) -> dict[str, Any]:
        """The document as plain Python data (dicts, lists, scalars), aliases expanded."""
        data: dict[str, Any] = node_data(self.root)
        return data

    def locate(self, path: Sequence[PathElement]) -> tuple[LocatedNode, int]:
        """The deepest node along ``path`` and how many elements of ``path`` it consumed."""
        node: LocatedNode = self.root
        for depth, element in enumerate(path):
            child = child_of(node, element)
            if child is None:
                return node, depth
            node = child.value if isinstance(child, LocatedEntry) else child
        return node, len(path)

    def node_at(self, path: Sequence[PathElement]) -> LocatedNode | None:
        """The node at exactly ``path``, or None when the path leaves the document."""
        node, consumed = self.locate(path)
        return node if consumed == len(path) else None

    def span_at(self, path: Sequence[PathElement], *, key: bool = False) -> Span:
        """The span of the node at ``path``, or of its deepest existing ancestor.

        Args:
            path: Keys and indices from the top mapping, e.g. ``("subtasks", 3, "goal", 0)``.
            key: Point at the mapping key of the last element instead of its value.
        """
        if key and path:
            parent, consumed = self.locate(path[:-1])
            if consumed == len(path) - 1:
                entry = child_of(parent, path[-1])
                if isinstance(entry, LocatedEntry):
                    return entry.key.span
        return self.locate(path)[0].span


def child_of(node: LocatedNode, element: PathElement) -> LocatedEntry | LocatedNode | None:
    """The entry of a mapping under key ``element``, or the item of a sequence at index
    ``element``; ``None`` when there is none."""
    if isinstance(node, LocatedMapping):
        return node.get(element)
    is_index = isinstance(element, int) and not isinstance(element, bool)
    if isinstance(node, LocatedSequence) and is_index and 0 <= int(element) < len(node.items):
        return node.items[int(element)]
    return None


@dataclass(frozen=True, slots=True)
class ParseResult:
    """What reading a file gave: a tree (None when unusable) and diagnostics.

    A tree may come with errors (duplicate keys, refused tags): it is then usable for finding
    further problems, but not for running. ``text`` is the decoded text, kept also when no
    tree could be built (a syntax error), so that diagnostics can quote their line.
    """

    tree: SourceTree | None
    diagnostics: tuple[Diagnostic, ...]
    text: str | None = None


class _AbortError(Exception):
    """Stops composing; the diagnostic has been recorded."""


class _Mark(Protocol):
    """A position in the text, 0-based, as both PyYAML parsers report it."""

    line: int
    column: int


@dataclass(slots=True)
class _Frame:
    """An open collection while composing."""

    is_mapping: bool
    start: _Mark | None
    tag: str | None
    anchor: str | None
    children: list[LocatedNode] = field(default_factory=list)
    nodes: int = 1
    height: int = 1


@dataclass(slots=True)
class _Composer:
    """Builds located nodes from parser events, enforcing the limits as it goes."""

    file: str
    limits: YamlLimits
    diagnostics: list[Diagnostic] = field(default_factory=list)
    anchors: dict[str, LocatedNode | None] = field(default_factory=dict)
    weights: dict[int, tuple[int, int]] = field(default_factory=dict)
    total: int = 0

    def span(self, start: _Mark | None, end: _Mark | None) -> Span:
        line, column = (start.line, start.column) if start is not None else (0, 0)
        end_line, end_column = (end.line, end.column) if end is not None else (line, column)
        return Span(self.file, line + 1, column + 1, end_line + 1, end_column + 1)

    def error(self, code: str, message: str, span: Span | None, hint: str | None = None) -> None:
        self.diagnostics.append(Diagnostic(code, Severity.ERROR, message, span, hint))

    def compose(self, events: Iterator[yaml.Event]) -> LocatedNode | None:
        """Composes the single document of a stream; None when there is none."""
        root: LocatedNode | None = None
        documents = 0
        stack: list[_Frame] = []
        for event in events:
            if isinstance(event, yaml.DocumentStartEvent):
                documents += 1
                if documents > 1:
                    self.error(
                        codes.MULTIPLE_DOCUMENTS,
                        "more than one YAML document in this file",
                        self.span(event.start_mark, event.end_mark),
                        "keep one operation or scene per file; remove the extra `---`",
                    )
                    raise _AbortError
                continue
            node: LocatedNode | None = None
            if isinstance(event, yaml.ScalarEvent):
                node = self.scalar(event)
            elif isinstance(event, yaml.AliasEvent):
                node = self.alias(event, len(stack))
            elif isinstance(event, yaml.SequenceStartEvent | yaml.MappingStartEvent):
                if len(stack) + 1 > self.limits.max_depth:
                    self.error(
                        codes.TOO_DEEP,
                        f"nesting deeper than {self.limits.max_depth} levels",
                        self.span(event.start_mark, event.end_mark),
                    )
                    raise _AbortError
                tag = None if event.tag in (None, "!") else event.tag
                stack.append(
                    _Frame(
                        isinstance(event, yaml.MappingStartEvent),
                        event.start_mark,
                        tag,
                        event.anchor,
                    )
                )
                if event.anchor is not None:
                    self.anchors[event.anchor] = None  # open: an alias to it is recursive
                continue
            elif isinstance(event, yaml.SequenceEndEvent | yaml.MappingEndEvent):
                frame = stack.pop()
                node = self.close(frame, event.end_mark)
                self.weights[id(node)] = (frame.nodes, frame.height)
                if frame.anchor is not None:
                    self.anchors[frame.anchor] = node
            if node is None:
                continue
            if stack:
                nodes, height = self.weights.get(id(node), (1, 0))
                parent = stack[-1]
                parent.children.append(node)
                parent.nodes += nodes
                parent.height = max(parent.height, height + 1)
            else:
                root = node
        return root

    def bump(self, nodes: int, event: yaml.Event) -> None:
        """Count ``nodes`` added by an alias against the limit."""
        self.total += nodes
        if self.total > self.limits.max_alias_nodes:
            self.error(
                codes.TOO_LARGE,
                f"the document's aliases expand to more than {self.limits.max_alias_nodes} nodes",
                self.span(event.start_mark, event.end_mark),
                "aliases (`*name`) repeat their anchor's whole content; use fewer",
            )
            raise _AbortError

    def alias(self, event: yaml.AliasEvent, depth: int) -> LocatedNode:
        span = self.span(event.start_mark, event.end_mark)
        if event.anchor not in self.anchors:
            self.error(
                codes.YAML_SYNTAX,
                f"alias `*{event.anchor}` has no anchor",
                span,
                f"define `&{event.anchor}` before using `*{event.anchor}`",
            )
            raise _AbortError
        target = self.anchors[event.anchor]
        if target is None:
            self.error(
                codes.TOO_LARGE,
                f"alias `*{event.anchor}` refers to its own content",
                span,
                "recursive structures are not allowed",
            )
            raise _AbortError
        nodes, height = self.weights.get(id(target), (1, 0))
        if depth + height > self.limits.max_depth:
            self.error(
                codes.TOO_DEEP,
                f"nesting deeper than {self.limits.max_depth} levels "
                f"through alias `*{event.anchor}`",
                span,
            )
            raise _AbortError
        self.bump(nodes, event)
        return target

    def scalar(self, event: yaml.ScalarEvent) -> LocatedScalar:
        span = self.span(event.start_mark, event.end_mark)
        text: str = event.value
        tag = event.tag
        value: ScalarValue
        if tag in (None, "!"):
            plain = event.style in (None, "") and bool(event.implicit[0])
            tag, value = _resolve(text) if plain else (_STR, text)
        elif tag in _SCALAR_TAGS:
            try:
                value = _construct(tag, text)
            except ValueError:
                self.error(codes.UNSUPPORTED_TAG, f"`{text}` cannot be read as {_short(tag)}", span)
                value = text
        else:
            self.error(
                codes.UNSUPPORTED_TAG,
                f"tag `{_short(tag)}` is not allowed",
                span,
                "only plain YAML data is read: remove the tag",
            )
            value = text
        node = LocatedScalar(value, tag, span)
        if event.anchor is not None:
            self.anchors[event.anchor] = node
        return node

    def close(self, frame: _Frame, end: _Mark | None) -> LocatedNode:
        span = self.span(frame.start, end)
        expected = _MAP if frame.is_mapping else _SEQ
        if frame.tag is not None and frame.tag != expected:
            self.error(
                codes.UNSUPPORTED_TAG,
                f"tag `{_short(frame.tag)}` is not allowed",
                Span(span.file, span.line, span.column, span.line, span.column + 1),
                "only plain YAML data is read: remove the tag",
            )
        if not frame.is_mapping:
            return LocatedSequence(tuple(frame.children), span)
        return LocatedMapping(self.entries(frame.children), span)

    def entries(self, children: list[LocatedNode]) -> tuple[LocatedEntry, ...]:
        explicit: dict[object, LocatedEntry] = {}
        merged: list[LocatedMapping] = []
        for key, value in zip(children[0::2], children[1::2], strict=True):
            if not isinstance(key, LocatedScalar):
                self.error(
                    codes.COMPLEX_KEY,
                    "a mapping key must be a plain scalar",
                    key.span,
                    "write the key as a string",
                )
                continue
            if key.tag == _MERGE:
                merged.extend(self.merge_sources(value))
                continue
            previous = explicit.get(_key_id(key.value))
            if previous is not None:
                first = previous.key.span
                self.error(
                    codes.DUPLICATE_KEY,
                    f"duplicate key `{key.value}` (first at line {first.line}, "
                    f"column {first.column})",
                    key.span,
                    "each key may appear once in a mapping; the first one is kept",
                )
                continue
            explicit[_key_id(key.value)] = LocatedEntry(key, value)
        result = dict(explicit)
        for source in merged:
            for entry in source.entries:
                result.setdefault(_key_id(entry.key.value), entry)
        return tuple(result.values())

    def merge_sources(self, value: LocatedNode) -> list[LocatedMapping]:
        if isinstance(value, LocatedMapping):
            return [value]
        if isinstance(value, LocatedSequence) and all(
            isinstance(item, LocatedMapping) for item in value.items
        ):
            return [item for item in value.items if isinstance(item, LocatedMapping)]
        self.error(
            codes.YAML_SYNTAX, "a merge key `<<` needs a mapping or a list of mappings", value.span
        )
        return []


def _short(tag: str) -> str:
    return "!!" + tag[len(_TAG) :] if tag.startswith(_TAG) else tag


def _resolve(text: str) -> tuple[str, ScalarValue]:
    if _NULL_RE.fullmatch(text):
        return _NULL, None
    if _BOOL_RE.fullmatch(text):
        return _BOOL, text.lower() == "true"
    if _INT_RE.fullmatch(text):
        return _INT, _construct(_INT, text)
    if _FLOAT_RE.fullmatch(text):
        return _FLOAT, _construct(_FLOAT, text)
    if text == "<<":
        return _MERGE, text
    return _STR, text


def _construct(tag: str, text: str) -> ScalarValue:
    """Builds the value of a scalar with a known tag; raises ValueError when it cannot."""
    if tag == _STR:
        return text
    if tag == _NULL:
        if not _NULL_RE.fullmatch(text):
            raise ValueError(text)
        return None
    if tag == _BOOL:
        if not _BOOL_RE.fullmatch(text):
            raise ValueError(text)
        return text.lower() == "true"
    if tag == _INT:
        if text.startswith("0o"):
            return int(text[2:], 8)
        return int(text, 16) if text.startswith("0x") else int(text, 10)
    lowered = text.lower()
    if lowered.endswith(".inf"):
        return -math.inf if lowered.startswith("-") else math.inf
    if lowered == ".nan":
        return math.nan
    return float(text)


def _decode(data: str | bytes, file: str) -> tuple[str | None, Diagnostic | None]:
    if isinstance(data, str):
        text = data
    else:
        if b"\x00" in data[:8192]:
            return None, Diagnostic(
                codes.NOT_TEXT,
                Severity.ERROR,
                "this is a binary file",
                Span.point(file, 1, 1),
                "operations and scenes are YAML text",
            )
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = data.count(b"\n", 0, exc.start) + 1
            column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
            return None, Diagnostic(
                codes.NOT_TEXT,
                Severity.ERROR,
                f"this file is not UTF-8 text (byte {data[exc.start]:#04x})",
                Span.point(file, line, column),
                "save the file as UTF-8",
            )
    text = text.removeprefix("\ufeff")
    bad = _NOT_PRINTABLE.search(text)
    if bad is not None:
        line = text.count("\n", 0, bad.start()) + 1
        column = bad.start() - (text.rfind("\n", 0, bad.start()) + 1) + 1
        char = ord(bad.group())
        what = "this is a binary file" if char == 0 else f"character U+{char:04X} is not allowed"
        return None, Diagnostic(
            codes.NOT_TEXT,
            Severity.ERROR,
            what,
            Span.point(file, line, column),
            "YAML files may hold printable characters, tabs and newlines only",
        )
    return text, None


def _events(text: str) -> Iterator[yaml.Event]:
    loader = _Loader(text)
    try:
        while loader.check_event():
            event = loader.get_event()
            if event is not None:
                yield event
    finally:
        loader.dispose()


def _syntax_diagnostic(exc: yaml.YAMLError, file: str, text: str = "") -> Diagnostic:
    if isinstance(exc, yaml.MarkedYAMLError) and exc.problem_mark is not None:
        mark = exc.problem_mark
        tab = _tab_at(text, mark.line, mark.column)
        if tab is not None:
            return Diagnostic(
                codes.YAML_SYNTAX,
                Severity.ERROR,
                "a tab character: YAML indents with spaces only",
                Span.point(file, mark.line + 1, tab + 1),
                "replace the tab with spaces",
            )
        hint = None
        if exc.context is not None:
            hint = exc.context
            if exc.context_mark is not None:
                hint += (
                    f" at line {exc.context_mark.line + 1}, column {exc.context_mark.column + 1}"
                )
        problem = str(exc.problem or "invalid YAML")
        return Diagnostic(
            codes.TOO_DEEP if "nesting depth" in problem else codes.YAML_SYNTAX,
            Severity.ERROR,
            problem,
            Span.point(file, mark.line + 1, mark.column + 1),
            hint,
        )
    return Diagnostic(
        codes.YAML_SYNTAX, Severity.ERROR, f"invalid YAML: {exc}", Span.point(file, 1, 1)
    )


def _tab_at(text: str, line: int, column: int) -> int | None:
    """The column (0-based) of the tab that a syntax error at ``line``:``column`` (0-based)
    is about: the character there, or a tab in the indentation before it; else None."""
    lines = text.split("\n")
    if not 0 <= line < len(lines):
        return None
    row = lines[line]
    if column < len(row) and row[column] == "\t":
        return column
    indent = row[: len(row) - len(row.lstrip(" \t"))]
    return indent.index("\t") if "\t" in indent and column <= len(indent) else None


def parse_yaml(data: str | bytes, file: str, *, limits: YamlLimits | None = None) -> ParseResult:
    """Parses one YAML document whose top level must be a mapping.

    Args:
        data: The file's content, as bytes (decoded as UTF-8) or text.
        file: The name spans carry.
        limits: Bounds on size and nesting; the defaults when None.

    Returns:
        The located tree (None when the document is unusable) and the diagnostics found. Never
        raises for any input.
    """
    limits = limits or YamlLimits()
    if len(data) > limits.max_bytes:
        return ParseResult(
            None,
            (
                Diagnostic(
                    codes.TOO_LARGE,
                    Severity.ERROR,
                    f"the file is larger than {limits.max_bytes} bytes",
                    Span.point(file, 1, 1),
                ),
            ),
        )
    text, problem = _decode(data, file)
    if text is None:
        return ParseResult(None, (problem,) if problem is not None else ())
    composer = _Composer(file, limits)
    try:
        root = composer.compose(_events(text))
    except _AbortError:
        return ParseResult(None, tuple(composer.diagnostics), text)
    except yaml.YAMLError as exc:
        return ParseResult(None, (*composer.diagnostics, _syntax_diagnostic(exc, file, text)), text)
    diagnostics = composer.diagnostics
    if root is None or (isinstance(root, LocatedScalar) and root.value is None):
        span = root.span if root is not None else Span.point(file, 1, 1)
        diagnostics.append(
            Diagnostic(
                codes.EMPTY_DOCUMENT,
                Severity.ERROR,
                "the file is empty",
                span,
                "an operation starts with `version: 1`",
            )
        )
        return ParseResult(None, tuple(diagnostics))
    if not isinstance(root, LocatedMapping):
        kind = "a list" if isinstance(root, LocatedSequence) else f"the scalar `{root.value}`"
        diagnostics.append(
            Diagnostic(
                codes.NOT_A_MAPPING,
                Severity.ERROR,
                f"the top level is {kind}, not a mapping of keys",
                root.span,
                "start the file with `version: 1`",
            )
        )
        return ParseResult(None, tuple(diagnostics))
    return ParseResult(SourceTree(file, text, root), tuple(diagnostics))


def read_yaml(
    path: Path, *, file: str | None = None, limits: YamlLimits | None = None
) -> ParseResult:
    """Reads and parses a YAML file; an unreadable file is a diagnostic (F001).

    Args:
        path: The file to read.
        file: The name spans carry; ``str(path)`` when None.
        limits: Bounds on size and nesting; the defaults when None.
    """
    name = str(path) if file is None else file
    limits = limits or YamlLimits()
    try:
        with path.open("rb") as stream:
            data = stream.read(limits.max_bytes + 1)
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        return ParseResult(
            None,
            (
                Diagnostic(
                    codes.FILE_NOT_FOUND, Severity.ERROR, f"cannot read `{name}`: {reason}", None
                ),
            ),
        )
    return parse_yaml(data, name, limits=limits)
