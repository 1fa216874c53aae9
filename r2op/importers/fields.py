"""Reading a located YAML document field by field: typed values, where each field is, and
which fields were never read.

A :class:`Record` wraps one mapping of the document. Reading a key marks it read; a value of
the wrong type or shape raises :class:`MalformedError` with a located diagnostic. When the
translation is done, :meth:`Reader.unread` lists every non-empty field nobody read, so that
each one can become a warning naming its path (``goal_constraints[0].visibility_constraints``).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

from r2op import codes
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.language.source import (
    LocatedEntry,
    LocatedMapping,
    LocatedNode,
    LocatedScalar,
    LocatedSequence,
)

__all__ = ["FieldPath", "MalformedError", "Reader", "Record", "dotted"]

FieldPath = tuple[str | int, ...]
"""Keys and list indices from the top of the document."""


def dotted(path: FieldPath) -> str:
    """``("goal_constraints", 0, "link_name")`` as ``goal_constraints[0].link_name``."""
    out = ""
    for element in path:
        if isinstance(element, int):
            out += f"[{element}]"
        else:
            out += f".{element}" if out else element
    return out


class MalformedError(Exception):
    """A field of the wrong type or shape: the document cannot be translated."""

    def __init__(self, diagnostic: Diagnostic) -> None:
        super().__init__(diagnostic.message)
        self.diagnostic = diagnostic


def _kind(node: LocatedNode) -> str:
    if isinstance(node, LocatedMapping):
        return "a mapping"
    if isinstance(node, LocatedSequence):
        return "a list"
    value = node.value
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"the boolean `{value}`"
    if isinstance(value, int | float):
        return f"the number `{value}`"
    return f"the string `{value}`"


def _empty(node: LocatedNode) -> bool:
    if isinstance(node, LocatedScalar):
        return node.value is None or node.value == ""
    if isinstance(node, LocatedSequence):
        return not node.items
    return not node.entries


def _number_of(node: LocatedNode, allow_inf: bool = False) -> float | None:
    """The finite number ``node`` holds (``±.inf`` too when ``allow_inf``), else None."""
    if isinstance(node, LocatedScalar):
        value = node.value
        if isinstance(value, int | float) and not isinstance(value, bool):
            number = float(value)
            if math.isfinite(number) or (allow_inf and math.isinf(number)):
                return number
    return None


@dataclass
class Reader:
    """One document being read: its records and the diagnostics found so far.

    Attributes:
        file: the file name spans carry.
        diagnostics: warnings and notes found while translating (errors are raised).
    """

    file: str
    diagnostics: list[Diagnostic] = field(default_factory=list)
    _records: list[Record] = field(default_factory=list)

    def record(
        self, node: LocatedMapping, path: FieldPath = (), place: Span | None = None
    ) -> Record:
        """A record of mapping ``node`` at ``path``, whose key (or item) is at ``place``."""
        made = Record(self, node, path, place)
        self._records.append(made)
        return made

    def add(
        self,
        code: str,
        message: str,
        span: Span | None,
        hint: str | None = None,
        severity: Severity = Severity.WARNING,
    ) -> None:
        """Record a warning (or another severity) at ``span``."""
        self.diagnostics.append(Diagnostic(code, severity, message, span, hint))

    def malformed(self, path: FieldPath, span: Span, message: str) -> MalformedError:
        """The error to raise for a malformed field at ``path``."""
        return MalformedError(
            Diagnostic(codes.MALFORMED, Severity.ERROR, f"{dotted(path)}: {message}", span)
        )

    def unread(self) -> Iterator[tuple[FieldPath, LocatedEntry]]:
        """Every field that holds something and was never read, in document order."""
        found = [
            ((*record.path, str(e.key.value)), e)
            for record in self._records
            for e in record.node.entries
            if str(e.key.value) not in record.read and not _empty(e.value)
        ]
        found.sort(key=lambda item: (item[1].key.span.line, item[1].key.span.column))
        yield from found


class Record:
    """One mapping of the document, read key by key (see the module docstring)."""

    def __init__(
        self, reader: Reader, node: LocatedMapping, path: FieldPath, place: Span | None = None
    ) -> None:
        self.reader = reader
        self.node = node
        self.path = path
        self.read: set[str] = set()
        self.place = place or node.span
        """Where messages about the whole mapping point: its key, or its list item."""

    @property
    def span(self) -> Span:
        """Where the mapping is."""
        return self.node.span

    def has(self, key: str) -> bool:
        """Whether ``key`` is present with a value (does not mark it read)."""
        entry = self.node.get(key)
        return entry is not None and not _empty(entry.value)

    def fields(self) -> list[str]:
        """The keys, in document order."""
        return [str(e.key.value) for e in self.node.entries]

    def where(self, key: str | None = None) -> str:
        """The dotted path of ``key`` (of the record itself when None)."""
        return dotted(self.path if key is None else (*self.path, key))

    def key_span(self, key: str) -> Span:
        """The span of ``key``, or of the record when the key is absent."""
        entry = self.node.get(key)
        return entry.key.span if entry is not None else self.node.span

    def skip(self, *keys: str) -> None:
        """Mark ``keys`` read without using them (they mean nothing to r2op)."""
        self.read.update(keys)

    def entry(self, key: str) -> LocatedEntry | None:
        """The entry of ``key`` (marked read), or None when absent or null."""
        self.read.add(key)
        entry = self.node.get(key)
        if entry is None:
            return None
        if isinstance(entry.value, LocatedScalar) and entry.value.value is None:
            return None
        return entry

    def _bad(self, key: str | int, node: LocatedNode, expected: str) -> MalformedError:
        path = (*self.path, key)
        return self.reader.malformed(path, node.span, f"expected {expected}, got {_kind(node)}")

    def require(self, key: str) -> LocatedEntry:
        """The entry of ``key``; a missing one is malformed."""
        entry = self.entry(key)
        if entry is None:
            raise self.reader.malformed(self.path, self.node.span, f"`{key}` is missing")
        return entry

    def number(self, key: str, *, allow_inf: bool = False) -> float | None:
        """A finite number (an integer is accepted; ``±.inf`` too when ``allow_inf``), or
        None when absent."""
        entry = self.entry(key)
        if entry is None:
            return None
        value = _number_of(entry.value, allow_inf)
        if value is None:
            raise self._bad(key, entry.value, "a finite number")
        return value

    def integer(self, key: str) -> int | None:
        """An integer, or None when absent."""
        entry = self.entry(key)
        if entry is None:
            return None
        node = entry.value
        if (
            not isinstance(node, LocatedScalar)
            or not isinstance(node.value, int)
            or isinstance(node.value, bool)
        ):
            raise self._bad(key, node, "an integer")
        return node.value

    def text(self, key: str) -> str | None:
        """A string, or None when absent."""
        entry = self.entry(key)
        if entry is None:
            return None
        node = entry.value
        if not isinstance(node, LocatedScalar) or not isinstance(node.value, str):
            raise self._bad(key, node, "a string")
        return node.value

    def boolean(self, key: str) -> bool | None:
        """A boolean (``true``/``false``, any case), or None when absent."""
        entry = self.entry(key)
        if entry is None:
            return None
        node = entry.value
        if isinstance(node, LocatedScalar) and isinstance(node.value, bool):
            return node.value
        if isinstance(node, LocatedScalar) and str(node.value).lower() in ("true", "false"):
            return str(node.value).lower() == "true"
        raise self._bad(key, node, "true or false")

    def vector(self, key: str, names: Sequence[str]) -> tuple[float, ...] | None:
        """A fixed-size vector: a list of ``len(names)`` numbers, or a mapping with the keys
        ``names`` (``{x: …, y: …, z: …}``, as ROS messages are written); None when absent."""
        entry = self.entry(key)
        if entry is None:
            return None
        node = entry.value
        expected = f"a list of {len(names)} finite numbers [{', '.join(names)}]"
        if isinstance(node, LocatedSequence):
            values = [_number_of(item) for item in node.items]
            if len(values) != len(names) or any(v is None for v in values):
                raise self._bad(key, node, expected)
            return tuple(float(v) for v in values if v is not None)
        if isinstance(node, LocatedMapping):
            inner = Record(self.reader, node, (*self.path, key))
            out = []
            for name in names:
                value = inner.number(name)
                if value is None:
                    raise self._bad(key, node, expected)
                out.append(value)
            extra = [k for k in inner.fields() if k not in names]
            if extra:
                raise self._bad(key, node, expected)
            return tuple(out)
        raise self._bad(key, node, expected)

    def numbers(self, key: str) -> list[float] | None:
        """A list of numbers of any length, or None when absent."""
        entry = self.entry(key)
        if entry is None:
            return None
        node = entry.value
        if not isinstance(node, LocatedSequence):
            raise self._bad(key, node, "a list of numbers")
        out = []
        for index, item in enumerate(node.items):
            value = _number_of(item)
            if value is None:
                raise self.reader.malformed(
                    (*self.path, key, index),
                    item.span,
                    f"expected a finite number, got {_kind(item)}",
                )
            out.append(value)
        return out

    def texts(self, key: str) -> list[str] | None:
        """A list of strings, or None when absent."""
        entry = self.entry(key)
        if entry is None:
            return None
        node = entry.value
        if not isinstance(node, LocatedSequence):
            raise self._bad(key, node, "a list of strings")
        out = []
        for index, item in enumerate(node.items):
            if not isinstance(item, LocatedScalar) or not isinstance(item.value, str):
                raise self.reader.malformed(
                    (*self.path, key, index), item.span, f"expected a string, got {_kind(item)}"
                )
            out.append(item.value)
        return out

    def record(self, key: str) -> Record | None:
        """The mapping under ``key`` as a record, or None when absent."""
        entry = self.entry(key)
        if entry is None:
            return None
        if not isinstance(entry.value, LocatedMapping):
            raise self._bad(key, entry.value, "a mapping")
        return self.reader.record(entry.value, (*self.path, key), entry.key.span)

    def records(self, key: str) -> list[Record]:
        """The list of mappings under ``key`` as records (empty when absent)."""
        entry = self.entry(key)
        if entry is None:
            return []
        node = entry.value
        if not isinstance(node, LocatedSequence):
            raise self._bad(key, node, "a list of mappings")
        out = []
        for index, item in enumerate(node.items):
            if not isinstance(item, LocatedMapping):
                raise self.reader.malformed(
                    (*self.path, key, index), item.span, f"expected a mapping, got {_kind(item)}"
                )
            out.append(self.reader.record(item, (*self.path, key, index), item.span))
        return out
