"""YAML text of plain data: the one writer of every YAML file r2op makes (compiled operations,
imported operations, imported robots).

The data is dicts, lists, strings, integers, floats, booleans and ``None``. Mappings are
blocks and lists are block sequences, except where the caller's :data:`Flow` rule puts a
list or mapping on one line (``[0.1, 0, 0.2]``, ``{xyz: [0, 0, 1]}``). Keys keep their order
and equal values are written out each time, never as ``&anchors``.

The text is what libyaml's emitter (PyYAML's ``CSafeDumper``) writes for the same data and
styles, character for character:

* a string is plain unless it would read back as something else (``'true'``, ``'1.5'``,
  ``''``) or holds what a plain scalar cannot (``': '``, a leading ``-``, a line break, …);
  then single-quoted, or double-quoted with escapes when it holds characters libyaml does
  not print (control characters, the byte-order mark, characters beyond U+FFFD, and with
  ``allow_unicode=False`` every non-ASCII one);
* floats are Python's shortest ``repr`` with a ``.0`` before a bare exponent
  (``1.0e-06``), infinities ``.inf`` and ``-.inf``, NaN ``.nan``;
* lines break where libyaml breaks them: after the comma of a flow item that ends past the
  width, and at a single space of a string past the width;
* a key longer than 128 bytes or holding a line break is written ``? key`` / ``: value``.

PyYAML's pure-Python emitter (``SafeDumper``), which the importers used before, writes the
same text but at a few edges (keys of about 128 bytes, empty ones or ones holding a carriage
return; U+0085 and characters beyond U+FFFD; where a long double-quoted string breaks), which
``tests/unit/test_yaml_text.py`` lists.

It is written directly, without PyYAML's node graph and event stream (for a compiled
operation of 4,800 subtasks, 2.6 s of a 4 s ``r2op compile``).
"""

from __future__ import annotations

import re
import sys
from collections.abc import Callable
from typing import Any

import yaml

__all__ = ["Flow", "dump", "flow_text"]

Flow = Callable[[dict[Any, Any] | list[Any]], bool]
"""Whether a non-empty mapping or list met in block context is written in flow style (on
one line, wrapped at the width). Everything inside a flow collection is flow too."""

MAX_SIMPLE_KEY = 128
"""Longest key, in UTF-8 bytes, written as ``key: value`` (libyaml's limit)."""

_WORD = re.compile(r"[\w./+-][\w./+:-]*", re.ASCII)
"""Text whose only indicators can be a ``:`` inside and a leading ``-``."""
_BREAKS = frozenset("\r\n\x85\u2028\u2029")
_BLANKZ = _BREAKS | frozenset(" \t\0")
_LEADING_INDICATORS = frozenset("#,[]{}&*!|>'\"%@`")
_FLOW_INDICATORS = frozenset(",?[]{}")
_ESCAPES = {
    "\0": "0",
    "\x07": "a",
    "\x08": "b",
    "\t": "t",
    "\n": "n",
    "\x0b": "v",
    "\x0c": "f",
    "\r": "r",
    "\x1b": "e",
    '"': '"',
    "\\": "\\",
    "\x85": "N",
    "\xa0": "_",
    "\u2028": "L",
    "\u2029": "P",
}
_STR_TAG = "tag:yaml.org,2002:str"
_RESOLVER = yaml.resolver.Resolver()


def _printable(ch: str) -> bool:
    """A character libyaml writes as it is inside quotes."""
    return (
        ch == "\n"
        or " " <= ch <= "~"
        or "\xa0" <= ch <= "\ud7ff"
        or ("\ue000" <= ch <= "\ufffd" and ch != "\ufeff")
    )


def _escape(ch: str, unicode: bool) -> str:
    """``ch`` inside double quotes."""
    if _printable(ch) and (unicode or ch < "\x80") and ch not in '\n\u2028\u2029"\\':
        return ch
    if ch in _ESCAPES:
        return "\\" + _ESCAPES[ch]
    code = ord(ch)
    letter, digits = ("x", 2) if code <= 0xFF else ("u", 4) if code <= 0xFFFF else ("U", 8)
    return f"\\{letter}{code:0{digits}X}"


def _analyze(text: str, unicode: bool) -> tuple[bool, bool, bool, bool]:
    """Whether ``text`` holds a line break, and which styles can write it (libyaml's
    rules): plain in block context, plain in flow context, single-quoted."""
    if not text:
        return False, True, False, True
    if _WORD.fullmatch(text) and text != "-" and not text.startswith(("---", "...")):
        # the common case, a name or a path: a ':' only bars flow context, or ends the key
        return False, not text.endswith(":"), ":" not in text, True
    block_indicators = flow_indicators = text.startswith(("---", "..."))
    special = breaks = space_break = break_space = False
    previous_space = previous_break = False
    preceded = True
    last = len(text) - 1
    for i, ch in enumerate(text):
        followed = i == last or text[i + 1] in _BLANKZ
        if i == 0:
            if ch in _LEADING_INDICATORS or (ch == "-" and followed):
                flow_indicators = block_indicators = True
            elif ch in "?:":
                flow_indicators = True
                block_indicators = block_indicators or followed
        elif ch in _FLOW_INDICATORS:
            flow_indicators = True
        elif ch == ":":
            flow_indicators = True
            block_indicators = block_indicators or followed
        elif ch == "#" and preceded:
            flow_indicators = block_indicators = True
        if not _printable(ch) or (not unicode and ch >= "\x80"):
            special = True
        if ch == " ":
            break_space = break_space or previous_break
            previous_space, previous_break = True, False
        elif ch in _BREAKS:
            breaks = True
            space_break = space_break or previous_space
            previous_space, previous_break = False, True
        else:
            previous_space = previous_break = False
        preceded = ch in _BLANKZ
    edges = text[0] == " " or text[-1] == " " or text[0] in _BREAKS or text[-1] in _BREAKS
    single = not (break_space or space_break or special)
    plain = single and not (edges or breaks)
    return breaks, plain and not block_indicators, plain and not flow_indicators, single


def _reads_as_string(text: str) -> bool:
    """Plain ``text`` reads back as a string, not a number, boolean, null, date, …"""
    tag: str = _RESOLVER.resolve(yaml.ScalarNode, text, (True, False))  # type: ignore[no-untyped-call]
    return tag == _STR_TAG


def _float(value: float) -> str:
    text = float.__repr__(value)  # a subclass (numpy.float64) writes as a plain float
    if "n" in text:  # inf, -inf, nan
        return {"inf": ".inf", "-inf": "-.inf"}.get(text, ".nan")
    if "e" in text and "." not in text:
        return text.replace("e", ".0e", 1)
    return text


def _plain(value: object) -> str:
    """A scalar that is not a string, as YAML reads it back."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return int.__repr__(value)
    if isinstance(value, float):
        return _float(value)
    raise TypeError(f"cannot write {type(value).__name__} as YAML")


class _Emitter:
    """Writes one document into ``out``, tracking the column as libyaml does.

    ``indent`` arguments are the indentation of the collection being written, as libyaml's
    emitter holds it; a scalar's continuation lines go two columns further in.
    """

    def __init__(self, width: int, unicode: bool, flow: Flow, indentless: bool) -> None:
        self.width = width
        self.unicode = unicode
        self.is_flow = flow
        self.indentless = indentless
        self.out: list[str] = []
        # string -> (its text on one line, or None when it spans lines; quote or "")
        self._block: dict[str, tuple[str | None, str]] = {}
        self._inflow: dict[str, tuple[str | None, str]] = {}
        # string key -> its text, or "" when it is written as "? key"
        self._block_keys: dict[str, str] = {}
        self._flow_keys: dict[str, str] = {}

    # Scalars.

    def _render(self, text: str, flow: bool) -> tuple[str | None, str]:
        multiline, block_plain, flow_plain, single = _analyze(text, self.unicode)
        if (flow_plain if flow else block_plain) and _reads_as_string(text):
            return text, ""
        if single:
            return (None if multiline else "'" + text.replace("'", "''") + "'"), "'"
        return '"' + "".join(_escape(ch, self.unicode) for ch in text) + '"', '"'

    def _string(self, text: str, flow: bool) -> tuple[str | None, str]:
        cache = self._inflow if flow else self._block
        entry = cache.get(text)
        if entry is None:
            entry = cache[text] = self._render(text, flow)
        return entry

    def _text(self, value: object, flow: bool) -> str | None:
        """A scalar's text when it is one line, else None."""
        if isinstance(value, str):
            return self._string(value, flow)[0]
        return _plain(value)

    def _key(self, key: object, flow: bool) -> str:
        """A key's text, or "" when it cannot be a simple key."""
        if not isinstance(key, str):
            text = _plain(key)
            return text if len(text) <= MAX_SIMPLE_KEY else ""
        cache = self._flow_keys if flow else self._block_keys
        found = cache.get(key)
        if found is None:
            line = self._string(key, flow)[0]
            simple = len(key.encode()) <= MAX_SIMPLE_KEY and not any(ch in _BREAKS for ch in key)
            found = cache[key] = line if simple and line is not None else ""
        return found

    def _scalar(self, value: object, column: int, space: bool, indent: int, flow: bool) -> int:
        """Write a scalar (after a space when ``space``); the column after it."""
        sep = " " if space else ""
        column += len(sep)
        if not isinstance(value, str):
            text = _plain(value)
            self.out.append(sep + text)
            return column + len(text)
        line, style = self._string(value, flow)
        if line is not None and (column + len(line) <= self.width or " " not in line):
            self.out.append(sep + line)
            return column + len(line)
        if sep:
            self.out.append(sep)
        return self._wrapped(value, style, column, indent)

    def _wrapped(self, text: str, style: str, column: int, indent: int) -> int:
        """Write ``text`` in ``style`` ("", "'" or '"'), breaking lines where libyaml does:
        at a single space past the width, and at the line breaks of a single-quoted one."""
        out, width, unicode = self.out, self.width, self.unicode
        newline = "\n" + " " * indent
        last = len(text) - 1
        spaces = breaks = False
        if style:
            out.append(style)
            column += 1
        for i, ch in enumerate(text):
            escaped = _escape(ch, unicode) if style == '"' else ch
            if escaped != ch:
                out.append(escaped)
                column += len(escaped)
                spaces = False
            elif ch == " ":
                after = text[i + 1] if i < last else ""
                if style == '"':
                    can_break = 0 < i < last
                else:  # a space that starts a run of them stays on its line
                    can_break = after != " " and (not style or 0 < i < last)
                if can_break and not spaces and column > width:
                    out.append(newline)
                    column = indent
                    if after == " ":  # double quotes: the next space, escaped, starts the line
                        out.append("\\")
                        column += 1
                else:
                    out.append(" ")
                    column += 1
                spaces = True
            elif ch in _BREAKS:  # single-quoted: a break is written twice, then indented
                if not breaks and ch == "\n":
                    out.append("\n")
                out.append(ch)
                column = 0
                breaks = True
            else:
                if breaks:
                    out.append(" " * indent)
                    column = indent
                written = "''" if ch == "'" and style == "'" else ch
                out.append(written)
                column += len(written)
                spaces = breaks = False
        if breaks:
            out.append(" " * indent)
            column = indent
        if style:
            out.append(style)
            column += 1
        return column

    # Block collections.

    def block_map(self, data: dict[Any, Any], indent: int, lead: str) -> None:
        """A block mapping whose keys start at ``indent``; ``lead`` goes before the first."""
        out, width = self.out, self.width
        strings, keys, is_flow = self._block, self._block_keys, self.is_flow
        newline, inside = "\n" + " " * indent, "\n" + " " * (indent + 2)
        prefix = lead
        for key, value in data.items():
            k = keys.get(key) or self._key(key, False)
            if not k:
                out.append(prefix + "?")
                self._scalar(key, indent + 1, True, indent + 2, False)
                out.append(newline + ":")
                self._item(value, indent)
                prefix = newline
                continue
            cls = type(value)
            text = None  # the value when it goes on the key's line as it is
            if cls is str:
                line = (strings.get(value) or self._string(value, False))[0]
                if line is not None and (
                    indent + len(k) + 2 + len(line) <= width or " " not in line
                ):
                    text = line
            elif cls is float:
                text = repr(value)
                if "e" in text or "n" in text:
                    text = _float(value)
            elif cls is list:
                if value and is_flow(value):
                    line = self._line(value)
                    if line is not None and indent + len(k) + 4 + len(line) <= width:
                        text = f"[{line}]"
            elif cls is dict:
                if value and not is_flow(value):  # what _value writes, sooner
                    self.block_map(value, indent + 2, f"{prefix}{k}:{inside}")
                    prefix = newline
                    continue
            elif cls is int or cls is bool or value is None:
                text = _plain(value)
            if text is None:
                out.append(f"{prefix}{k}:")
                self._value(value, indent, indent + len(k) + 1)
            else:
                out.append(f"{prefix}{k}: {text}")
            prefix = newline

    def _seq(self, data: list[Any], indent: int, lead: str) -> None:
        """A block sequence whose dashes are at ``indent``; ``lead`` goes before the first."""
        out, width, is_flow = self.out, self.width, self.is_flow
        newline = "\n" + " " * indent
        prefix = lead
        for item in data:
            cls = type(item)
            if cls is dict and item and not is_flow(item):
                self.block_map(item, indent + 2, prefix + "- ")
            elif cls is list and item and is_flow(item):  # what _item writes, sooner
                line = self._line(item)
                if line is not None and indent + 4 + len(line) <= width:
                    out.append(f"{prefix}- [{line}]")
                else:
                    out.append(prefix + "-")
                    self.flow_collection(item, indent + 1, False, indent)
            else:
                out.append(prefix + "-")
                self._item(item, indent)
            prefix = newline

    def _value(self, value: object, indent: int, column: int) -> None:
        """The value of a ``key:`` of the block mapping at ``indent``."""
        if isinstance(value, dict | list):
            if not value:
                self.out.append(" {}" if isinstance(value, dict) else " []")
            elif self.is_flow(value):
                self.flow_collection(value, column, False, indent)
            elif isinstance(value, dict):
                self.block_map(value, indent + 2, "\n" + " " * (indent + 2))
            else:
                inner = indent if self.indentless else indent + 2
                self._seq(value, inner, "\n" + " " * inner)
        else:
            self._scalar(value, column, True, indent + 2, False)

    def _item(self, value: object, indent: int) -> None:
        """What follows a ``-`` (or the ``:`` of a ``? key``) at ``indent``."""
        if isinstance(value, dict | list):
            if not value:
                self.out.append(" {}" if isinstance(value, dict) else " []")
            elif self.is_flow(value):
                self.flow_collection(value, indent + 1, False, indent)
            elif isinstance(value, dict):
                self.block_map(value, indent + 2, " ")
            else:
                self._seq(value, indent + 2, " ")
        else:
            self._scalar(value, indent + 1, True, indent + 2, False)

    # Flow collections.

    def _line(self, data: list[Any]) -> str | None:
        """A list of one-line scalars as ``a, b, c``; None when it holds anything else."""
        texts = []
        strings = self._inflow
        for item in data:
            cls = type(item)
            if cls is float:
                text = repr(item)
                texts.append(_float(item) if "e" in text or "n" in text else text)
            elif cls is str:
                line = (strings.get(item) or self._string(item, True))[0]
                if line is None:
                    return None
                texts.append(line)
            elif isinstance(item, dict | list):
                return None
            else:
                line = self._text(item, True)
                if line is None:
                    return None
                texts.append(line)
        return ", ".join(texts)

    def flow_collection(
        self, value: dict[Any, Any] | list[Any], column: int, ws: bool, indent: int
    ) -> int:
        """A flow collection from ``column`` (after a space unless ``ws``, the column is
        after whitespace); the column after it."""
        out, width = self.out, self.width
        sep = "" if ws else " "
        if not value:
            out.append(sep + ("{}" if isinstance(value, dict) else "[]"))
            return column + len(sep) + 2
        inner = indent + 2
        newline = "\n" + " " * inner
        if isinstance(value, list):
            line = self._line(value)
            if line is not None and column + len(sep) + len(line) + 2 <= width:
                out.append(f"{sep}[{line}]")
                return column + len(sep) + len(line) + 2
            out.append(sep + "[")
            column += len(sep) + 1
            ws = True
            for i, item in enumerate(value):
                if i:
                    out.append(",")
                    column += 1
                    ws = False
                if column > width:
                    out.append(newline)
                    column, ws = inner, True
                column = self._flow_node(item, column, ws, inner)
            out.append("]")
            return column + 1
        out.append(sep + "{")
        column += len(sep) + 1
        ws = True
        for i, (key, item) in enumerate(value.items()):
            if i:
                out.append(",")
                column += 1
                ws = False
            if column > width:
                out.append(newline)
                column, ws = inner, True
            k = self._key(key, True)
            if k:
                text = ("" if ws else " ") + k + ":"
            else:
                out.append("?" if ws else " ?")
                column = self._scalar(key, column + (1 if ws else 2), True, inner + 2, True)
                text = " :"
                if column > width:
                    out.append(newline)
                    column, text = inner, ":"
            out.append(text)
            column = self._flow_node(item, column + len(text), False, inner)
        out.append("}")
        return column + 1

    def _flow_node(self, value: object, column: int, ws: bool, indent: int) -> int:
        if isinstance(value, dict | list):
            return self.flow_collection(value, column, ws, indent)
        return self._scalar(value, column, not ws, indent + 2, True)


def dump(
    data: dict[Any, Any],
    *,
    flow: Flow,
    width: int,
    allow_unicode: bool = True,
    indentless: bool = True,
) -> str:
    """``data`` as a YAML document.

    Args:
        data: the top-level mapping.
        flow: which lists and mappings go on one line (:data:`Flow`).
        width: the column past which flow items and strings break onto the next line
            (more than 4).
        allow_unicode: write non-ASCII characters as they are (else as ``\\u`` escapes in
            double quotes).
        indentless: a block sequence under a key starts at the key's column (libyaml's
            default), else two columns further in.
    """
    emitter = _Emitter(width, allow_unicode, flow, indentless)
    if data and not flow(data):
        emitter.block_map(data, 0, "")
    else:
        emitter.flow_collection(data, 0, True, 0)
    emitter.out.append("\n")
    return "".join(emitter.out)


def flow_text(data: dict[Any, Any] | list[Any], *, allow_unicode: bool = True) -> str:
    """``data`` in flow style on one line, as :func:`dump` would write it in a flow context."""
    emitter = _Emitter(sys.maxsize, allow_unicode, lambda _: True, True)
    emitter.flow_collection(data, 0, True, 0)
    return "".join(emitter.out)
