"""r2op's YAML writer: the text libyaml's emitter writes, and it reads back to the data.

Hypothesis draws plain data whose strings are made to need every style (plain, single and
double quotes, escapes, line breaks, long keys, words YAML reads as something else) and
compares :func:`r2op.yaml_text.dump` with PyYAML's ``CSafeDumper`` given the same flow
styles, at widths that make lines break. The writers of imported operations and robots
used PyYAML's pure-Python emitter, whose text differs from libyaml's at a few edges
(:func:`test_where_pythons_emitter_differs`); on data away from those edges the writer is
also compared with it.
"""

from __future__ import annotations

import math
import unicodedata
from collections.abc import Callable
from typing import Any

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from r2op import yaml_text
from r2op.compile.output import _flow as compile_flow
from r2op.importers.emit import _flow as import_flow
from r2op.robot.importer import _fits as robot_flow

SEQ, MAP = "tag:yaml.org,2002:seq", "tag:yaml.org,2002:map"

TRICKY = [
    "", " ", "-", "- a", "--- x", "...", "a: b", "a:", ":a", "?", "? a", "#", "a #b", "a#b",
    "[x]", "{x}", "a, b", "'", '"', "'quoted'", "true", "False", "on", "yes", "null", "~",
    "NULL", "1", "-1", "0x1F", "0o7", "017", "1_000", "1.5", "1e3", ".5", ".inf", "-.Inf",
    ".nan", "2001-12-14", "2001-12-14 21:59:43.10 -5", "1:20", "<<", "=", "!tag", "&a",
    "*a", "|", ">", "%", "@", "`", "a\nb", "a\n\nb", "\n", "a \nb", "a\n b", " a", "a ",
    "tab\there", "nul\0", "bell\x07", "esc\x1b", "del\x7f", "nel\x85", "nbsp\xa0",
    "line\u2028sep", "para\u2029", "bom\ufeff", "\ufffe", "é", "ß", "π/2", "中文", "😀",
    "back\\slash", "cr\rlf", "a  b", "a   b",
]  # fmt: skip
"""Strings each of which needs a particular style, escape or check."""


def _fair(ch: str) -> bool:
    """A character both of PyYAML's emitters treat alike: no control or format character,
    nothing beyond U+FFFD."""
    return ch == "\n" or (unicodedata.category(ch) not in UNFAIR and ord(ch) <= 0xFFFD)


UNFAIR = {"Cs", "Cc", "Cf", "Cn", "Co"}


def _strings(fair: bool) -> st.SearchStrategy[str]:
    """Strings of any character but a lone surrogate (not UTF-8), or of :func:`_fair` ones."""
    if fair:
        alphabet = st.characters(
            blacklist_categories=tuple(UNFAIR), max_codepoint=0xFFFD
        ) | st.sampled_from(" \n")
    else:
        alphabet = st.characters(blacklist_categories=("Cs",))
    words = st.text(alphabet, max_size=12)
    sentences = st.lists(words, min_size=2, max_size=20).map(" ".join)
    tricky = [s for s in TRICKY if not fair or all(map(_fair, s))]
    strings = st.one_of(st.sampled_from(tricky), words, sentences, st.text(alphabet, max_size=150))
    # a space beside a line break makes double quotes, which the two emitters break apart
    return strings.filter(lambda s: " \n" not in s and "\n " not in s) if fair else strings


def _data(strings: st.SearchStrategy[str], key_bytes: range) -> st.SearchStrategy[dict[Any, Any]]:
    scalars = st.one_of(
        strings,
        st.integers(),
        st.floats(allow_nan=False),
        st.booleans(),
        st.none(),
    )
    names = strings.filter(lambda s: len(s.encode()) in key_bytes)
    keys = st.one_of(names, st.integers(), st.booleans())
    tree = st.recursive(
        scalars,
        lambda inner: st.lists(inner, max_size=6) | st.dictionaries(keys, inner, max_size=6),
        max_leaves=40,
    )
    return st.dictionaries(keys, tree, max_size=8)


def _by_length(value: dict[Any, Any] | list[Any]) -> bool:
    return len(value) % 2 == 1


RULES: list[Callable[[Any], bool]] = [compile_flow, import_flow, robot_flow, _by_length]
"""The project's three rules for what goes on one line, and one that mixes styles."""


def _pyyaml(
    data: dict[Any, Any],
    flow: Callable[[Any], bool],
    dumper: type[yaml.SafeDumper] | type[yaml.CSafeDumper],
    **options: Any,
) -> str:
    """PyYAML's text of ``data`` with each collection's style chosen by ``flow``."""

    class Dumper(dumper):  # type: ignore[valid-type, misc]
        def ignore_aliases(self, data: Any) -> bool:
            return True

    def sequence(dumper: yaml.SafeDumper, value: list[Any]) -> yaml.Node:
        return dumper.represent_sequence(SEQ, value, flow_style=bool(value) and flow(value))

    def mapping(dumper: yaml.SafeDumper, value: dict[Any, Any]) -> yaml.Node:
        style = bool(value) and flow(value)
        return dumper.represent_mapping(MAP, value.items(), flow_style=style)

    Dumper.add_representer(list, sequence)
    Dumper.add_representer(dict, mapping)
    text: str = yaml.dump(data, Dumper=Dumper, sort_keys=False, **options)
    return text


class _Indented(yaml.SafeDumper):
    """PyYAML's pure-Python emitter with block sequences indented under their key."""

    def increase_indent(self, flow: bool = False, indentless: bool = False) -> None:
        super().increase_indent(flow, False)


@settings(max_examples=200, deadline=None)
@given(
    data=_data(_strings(fair=False), range(300)),
    flow=st.sampled_from(RULES),
    width=st.sampled_from([10, 24, 40, 80, 100]),
    unicode=st.booleans(),
)
def test_the_text_is_libyamls_and_reads_back(
    data: dict[Any, Any], flow: Callable[[Any], bool], width: int, unicode: bool
) -> None:
    text = yaml_text.dump(data, flow=flow, width=width, allow_unicode=unicode)
    assert text == _pyyaml(data, flow, yaml.CSafeDumper, width=width, allow_unicode=unicode)
    assert yaml.safe_load(text) == data


@settings(max_examples=100, deadline=None)
@given(
    data=_data(_strings(fair=True), range(1, 128)),
    flow=st.sampled_from(RULES),
    # without unicode, long lines: non-ASCII is double-quoted, which breaks elsewhere
    options=st.sampled_from([(24, True), (100, True), (1 << 16, True), (1 << 16, False)]),
)
def test_away_from_the_edges_it_is_also_pythons_emitters_text(
    data: dict[Any, Any], flow: Callable[[Any], bool], options: tuple[int, bool]
) -> None:
    """As the importers wrote with PyYAML's Python emitter: the operations' lines as long
    as they come, with sequences indented; the robots' at 100 columns."""
    width, unicode = options
    text = yaml_text.dump(data, flow=flow, width=width, allow_unicode=unicode, indentless=False)
    assert text == _pyyaml(data, flow, _Indented, width=width, allow_unicode=unicode)
    text = yaml_text.dump(data, flow=flow, width=width, allow_unicode=unicode)
    assert text == _pyyaml(data, flow, yaml.SafeDumper, width=width, allow_unicode=unicode)
    assert yaml.safe_load(text) == data


@settings(max_examples=100, deadline=None)
@given(value=_data(_strings(fair=False), range(300)), unicode=st.booleans())
def test_flow_text_is_safe_dumps_flow_style(value: dict[Any, Any], unicode: bool) -> None:
    """The robot importer's rule measured PyYAML's flow text: the same length now."""
    theirs = yaml.dump(
        value,
        Dumper=yaml.CSafeDumper,
        default_flow_style=True,
        width=10**6,
        sort_keys=False,
        allow_unicode=unicode,
    )
    assert yaml_text.flow_text(value, allow_unicode=unicode) == theirs.strip()


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (1e-06, "1.0e-06"),
        (1e16, "1.0e+16"),
        (2.5e-310, "2.5e-310"),
        (math.inf, ".inf"),
        (-math.inf, "-.inf"),
        (math.nan, ".nan"),
        (-0.0, "-0.0"),
        (0.1, "0.1"),
        (True, "true"),
        (None, "null"),
        (10**30, str(10**30)),
    ],
)
def test_numbers_are_written_as_pyyaml_writes_them(value: object, text: str) -> None:
    assert yaml_text.dump({"v": value}, flow=compile_flow, width=80) == f"v: {text}\n"
    assert yaml.dump({"v": value}, Dumper=yaml.CSafeDumper) == f"v: {text}\n"


@pytest.mark.parametrize(
    ("data", "libyaml", "python"),
    [
        # a key of 128 bytes, or an empty one, is simple for libyaml, not for Python's
        ({"k" * 128: 1}, "k" * 128 + ": 1\n", "? " + "k" * 128 + "\n: 1\n"),
        ({"": 1}, "'': 1\n", "? ''\n: 1\n"),
        # a key holding a carriage return is not simple for libyaml (a line break)
        ({"a\rb": 1}, '? "a\\rb"\n: 1\n', '"a\\rb": 1\n'),
        # libyaml does not print U+0085 (NEL), nor characters beyond U+FFFD
        ({"a": "x\x85"}, 'a: "x\\N"\n', "a: 'x\x85  '\n"),
        ({"a": "😀"}, 'a: "\\U0001F600"\n', "a: 😀\n"),
        # a double-quoted line breaks at a space (Python's escapes the break, then the space)
        (
            {"a": "\t" + "x " * 30},
            'a: "\\tx x x x x x x x x x x x x x x x x x\n  x x x x x x x x x x x x "\n',
            'a: "\\tx x x x x x x x x x x x x x x x x x\\\n  \\ x x x x x x x x x x x x "\n',
        ),
    ],
)
def test_where_pythons_emitter_differs(data: dict[str, Any], libyaml: str, python: str) -> None:
    """The few texts where PyYAML's Python emitter and libyaml disagree: r2op writes
    libyaml's (the importers' output changes only there)."""
    text = yaml_text.dump(data, flow=compile_flow, width=40)
    assert text == libyaml == yaml.dump(data, Dumper=yaml.CSafeDumper, width=40, allow_unicode=True)
    theirs = yaml.dump(data, Dumper=yaml.SafeDumper, width=40, allow_unicode=True)
    assert theirs == python
    assert yaml.safe_load(text) == data


def test_equal_values_are_written_out_not_anchored() -> None:
    shared = [1, 2]
    data = {"a": {"x": shared}, "b": {"x": shared}}
    assert yaml_text.dump(data, flow=compile_flow, width=80) == "a:\n  x: [1, 2]\nb:\n  x: [1, 2]\n"


def test_what_is_not_plain_data_is_refused() -> None:
    with pytest.raises(TypeError, match="tuple"):
        yaml_text.dump({"a": (1, 2)}, flow=compile_flow, width=80)


def test_a_float_subclass_is_written_as_its_value() -> None:
    """numpy's float64 is a float whose repr is ``np.float64(1.5)``: it is written 1.5."""
    import numpy as np

    data = {"a": np.float64(1.5), "b": [np.float64(-2.0), np.float64(np.inf)]}
    text = yaml_text.dump(data, flow=lambda value: isinstance(value, list), width=80)
    assert yaml.safe_load(text) == {"a": 1.5, "b": [-2.0, math.inf]}
