"""Reading YAML into located nodes: spans, scalars, and every way a file can be refused."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml

from r2op.diagnostics import Span
from r2op.language import source
from r2op.language.source import (
    LocatedMapping,
    LocatedScalar,
    LocatedSequence,
    YamlLimits,
    parse_yaml,
    read_yaml,
)


@pytest.fixture(params=["libyaml", "python"], autouse=True)
def loader(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> Iterator[str]:
    """Runs every test with libyaml's parser and with the pure Python one."""
    if request.param == "python":
        monkeypatch.setattr(source, "_Loader", yaml.SafeLoader)
    elif not hasattr(yaml, "CSafeLoader"):  # pragma: no cover
        pytest.skip("PyYAML without libyaml")
    yield request.param


def problems(text: str | bytes, limits: YamlLimits | None = None) -> list[tuple[int, int, str]]:
    """(line, column, code) of every diagnostic, yamllint style."""
    result = parse_yaml(text, "t.yaml", limits=limits)
    return [
        (d.span.line, d.span.column, d.code) if d.span else (0, 0, d.code)
        for d in result.diagnostics
    ]


def test_every_key_value_and_item_is_located_1_based() -> None:
    text = "version: 1\nsubtasks:\n  - name: a\n    fixed: [x, 'y']\n"
    tree = parse_yaml(text, "t.yaml").tree
    assert tree is not None
    assert tree.span_at(("version",), key=True) == Span("t.yaml", 1, 1, 1, 8)
    assert tree.span_at(("version",)) == Span("t.yaml", 1, 10, 1, 11)
    assert tree.span_at(("subtasks", 0, "name"), key=True) == Span("t.yaml", 3, 5, 3, 9)
    assert tree.span_at(("subtasks", 0, "name")) == Span("t.yaml", 3, 11, 3, 12)
    assert tree.span_at(("subtasks", 0, "fixed")) == Span("t.yaml", 4, 12, 4, 20)
    assert tree.span_at(("subtasks", 0, "fixed", 0)) == Span("t.yaml", 4, 13, 4, 14)
    assert tree.span_at(("subtasks", 0, "fixed", 1)) == Span("t.yaml", 4, 16, 4, 19)
    assert tree.span_at(("subtasks", 0)).line == 3


def test_columns_count_characters_not_bytes() -> None:
    tree = parse_yaml("é: [ü, x]\n", "t.yaml").tree
    assert tree is not None
    assert tree.span_at(("é", 1)).column == 8


def test_missing_path_gives_the_nearest_ancestor() -> None:
    tree = parse_yaml("a:\n  b: {c: 1}\n", "t.yaml").tree
    assert tree is not None
    assert tree.span_at(("a", "b", "nope", 3)) == tree.span_at(("a", "b"))
    assert tree.node_at(("a", "b", "nope")) is None
    assert tree.node_at(("a", 0)) is None
    assert tree.locate(("a", "b", "zz")) == (tree.node_at(("a", "b")), 2)


def test_node_types_and_plain_data() -> None:
    tree = parse_yaml("m: {k: v}\ns: [1, 2]\nx: ~\n", "t.yaml").tree
    assert tree is not None
    assert isinstance(tree.node_at(("m",)), LocatedMapping)
    assert isinstance(tree.node_at(("s",)), LocatedSequence)
    scalar = tree.node_at(("x",))
    assert isinstance(scalar, LocatedScalar)
    assert scalar.value is None
    assert tree.to_data() == {"m": {"k": "v"}, "s": [1, 2], "x": None}


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("1", 1),
        ("-7", -7),
        ("0x1f", 31),
        ("0o17", 15),
        ("0.5", 0.5),
        ("1e-3", 0.001),
        ("-2.5E+2", -250.0),
        (".5", 0.5),
        (".inf", math.inf),
        ("-.Inf", -math.inf),
        ("true", True),
        ("False", False),
        ("yes", "yes"),
        ("off", "off"),
        ("~", None),
        ("null", None),
        ("'1'", "1"),
        ('"true"', "true"),
        ("2024-01-01", "2024-01-01"),
        ("!!str 12", "12"),
        ("!!float 1", 1.0),
        ("ctb/strap_front", "ctb/strap_front"),
    ],
)
def test_scalars_resolve_as_yaml_1_2_core(text: str, expected: object) -> None:
    tree = parse_yaml(f"v: {text}\n", "t.yaml").tree
    assert tree is not None
    value = tree.to_data()["v"]
    assert value == expected
    assert type(value) is type(expected)


def test_nan_scalar() -> None:
    tree = parse_yaml("v: .nan\n", "t.yaml").tree
    assert tree is not None
    assert math.isnan(tree.to_data()["v"])


def test_duplicate_keys_are_errors_and_the_first_is_kept() -> None:
    text = "a: 1\nb:\n  c: 1\n  c: 2\na: 3\n"
    result = parse_yaml(text, "t.yaml")
    assert problems(text) == [(4, 3, "Y002"), (5, 1, "Y002")]
    assert "first at line 3, column 3" in result.diagnostics[0].message
    assert result.tree is not None
    assert result.tree.to_data() == {"a": 1, "b": {"c": 1}}


def test_keys_of_different_types_are_different() -> None:
    assert problems("1: a\ntrue: b\n'1': c\n1.0: d\n") == []


def test_merge_keys_merge_without_duplicates() -> None:
    text = "base: &b {x: 1, y: 2}\nm:\n  <<: *b\n  y: 3\n"
    result = parse_yaml(text, "t.yaml")
    assert result.diagnostics == ()
    assert result.tree is not None
    assert result.tree.to_data()["m"] == {"y": 3, "x": 1}


def test_merge_of_a_scalar_is_refused() -> None:
    assert problems("m:\n  <<: 3\n") == [(2, 7, "Y001")]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("a: !!python/object:os.system {}\n", [(1, 4, "Y003")]),
        ("a: !!python/name:os.system ''\n", [(1, 4, "Y003")]),
        ("a: !!binary aGk=\n", [(1, 4, "Y003")]),
        ("a: !!set {x, y}\n", [(1, 4, "Y003")]),
        ("a: !custom 1\n", [(1, 4, "Y003")]),
        ("a: !!int abc\n", [(1, 4, "Y003")]),
        ("a: !!map [1]\n", [(1, 4, "Y003")]),
    ],
)
def test_tags_other_than_plain_data_are_refused(
    text: str, expected: list[tuple[int, int, str]]
) -> None:
    assert problems(text) == expected


def test_unsafe_tag_is_never_constructed() -> None:
    result = parse_yaml("a: !!python/object/apply:os.system ['exit 1']\n", "t.yaml")
    assert [d.code for d in result.diagnostics] == ["Y003"]
    assert result.tree is not None
    assert result.tree.to_data() == {"a": ["exit 1"]}


def test_complex_keys_are_refused() -> None:
    assert problems("? [1, 2]\n: x\n") == [(1, 3, "Y010")]


def test_billion_laughs_is_refused_at_the_node_limit() -> None:
    """The expansion stops at the 100,000-node cap (work bounded by nodes, not seconds)."""
    lines = ['l0: &l0 ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for level in range(1, 10):
        previous = ", ".join([f"*l{level - 1}"] * 9)
        lines.append(f"l{level}: &l{level} [{previous}]")
    text = "\n".join(lines) + "\n"
    found = problems(text)
    assert [code for *_, code in found] == ["Y004"]
    assert found[0][0] == 6  # the first line whose aliases cross 100,000 nodes


def test_node_limit_counts_the_nodes_aliases_add() -> None:
    text = "a: &a [1, 2, 3]\nb: [*a, *a]\n"  # each alias adds the anchor's 4 nodes
    assert problems(text, YamlLimits(max_alias_nodes=8)) == []
    assert [c for *_, c in problems(text, YamlLimits(max_alias_nodes=7))] == ["Y004"]


def test_a_large_document_without_aliases_is_limited_by_its_size_only() -> None:
    subtask = "  - {name: s%d, goal: {pose: stow}}\n"
    text = "subtasks:\n" + "".join(subtask % k for k in range(10_000))  # ~40,000 nodes
    assert problems(text, YamlLimits(max_alias_nodes=10)) == []


def test_recursive_alias_is_refused() -> None:
    assert [c for *_, c in problems("a: &a [1, *a]\n")] == ["Y004"]


def test_undefined_alias_is_a_syntax_error() -> None:
    assert problems("a: *nope\n") == [(1, 4, "Y001")]


def test_deep_flow_nesting_is_refused_without_recursion() -> None:
    text = "a: " + "[" * 100_000 + "]" * 100_000 + "\n"
    assert [code for *_, code in problems(text)] == ["Y005"]


def test_deep_block_nesting_points_at_the_first_node_too_deep() -> None:
    text = "".join(" " * depth + f"k{depth}:\n" for depth in range(80))
    assert problems(text) == [(65, 65, "Y005")]  # the 65th mapping starts on line 65


def test_nesting_within_the_limit_is_fine() -> None:
    text = "a: " + "[" * 63 + "]" * 63 + "\n"
    assert problems(text) == []


def test_depth_through_aliases_is_bounded() -> None:
    deep = "[" * 40 + "]" * 40
    text = f"a: &d {deep}\nb: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[*d]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]\n"
    assert [c for *_, c in problems(text)] == ["Y005"]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("", [(1, 1, "Y006")]),
        ("# only a comment\n", [(1, 1, "Y006")]),
        ("\n\n   \n", [(1, 1, "Y006")]),
        ("null\n", [(1, 1, "Y006")]),
        ("- a\n- b\n", [(1, 1, "Y008")]),
        ("just text\n", [(1, 1, "Y008")]),
        ("42\n", [(1, 1, "Y008")]),
        ("a: 1\n---\nb: 2\n", [(2, 1, "Y009")]),
    ],
)
def test_documents_that_are_not_one_mapping(
    text: str, expected: list[tuple[int, int, str]]
) -> None:
    result = parse_yaml(text, "t.yaml")
    assert problems(text) == expected
    assert result.tree is None


@pytest.mark.parametrize(
    ("data", "expected"),
    [
        (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", [(1, 1, "Y007")]),
        (b"a: 1\nb: caf\xe9\n", [(2, 7, "Y007")]),
        (b"\xff\xfea\x00:\x00", [(1, 1, "Y007")]),
        ("a: 1\nb: x\x07y\n", [(2, 5, "Y007")]),
        ("a: \x00\n", [(1, 4, "Y007")]),
    ],
)
def test_binary_and_non_utf8_input(data: str | bytes, expected: list[tuple[int, int, str]]) -> None:
    assert problems(data) == expected


def test_utf8_bom_is_accepted() -> None:
    result = parse_yaml(b"\xef\xbb\xbfa: 1\n", "t.yaml")
    assert result.diagnostics == ()
    assert result.tree is not None
    assert result.tree.span_at(("a",)) == Span("t.yaml", 1, 4, 1, 5)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("a: [1, 2\n", [(2, 1, "Y001")]),
        ("a: 1\n b: 2\n", [(2, 3, "Y001")]),
        ("a: 'open\n", [(2, 1, "Y001")]),
        ("a:\n\t- 1\n", [(2, 1, "Y001")]),
        ("a: b: c\n", [(1, 5, "Y001")]),
    ],
)
def test_syntax_errors_point_at_the_problem(
    text: str, expected: list[tuple[int, int, str]]
) -> None:
    assert problems(text) == expected


def test_syntax_error_hint_names_the_context() -> None:
    result = parse_yaml("a:\n  b: [1, 2\nc: 3\n", "t.yaml")
    (diagnostic,) = result.diagnostics
    assert diagnostic.code == "Y001"
    assert diagnostic.hint is not None
    assert "line 2" in diagnostic.hint


def test_byte_limit() -> None:
    assert problems("a: 1\n" * 10, YamlLimits(max_bytes=20)) == [(1, 1, "Y004")]


def test_read_yaml_reads_files_and_reports_unreadable_ones(tmp_path: Path) -> None:
    path = tmp_path / "op.yaml"
    path.write_bytes(b"a: [1]\n")
    result = read_yaml(path, file="ops/op.yaml")
    assert result.tree is not None
    assert result.tree.span_at(("a", 0)).file == "ops/op.yaml"
    missing = read_yaml(tmp_path / "nope.yaml")
    assert [d.code for d in missing.diagnostics] == ["F001"]
    assert read_yaml(tmp_path).diagnostics[0].code == "F001"
