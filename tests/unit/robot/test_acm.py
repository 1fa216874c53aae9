"""The allowed collision matrix: globs, precedence, symmetry, disabled pairs, speed."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from r2op.robot.acm import AllowedCollisionMatrix, ContactRule
from r2op.robot.description import DisabledPair

NAMES = ["r2/left_palm", "r2/left_index_distal", "r2/right_palm", "r2/waist_center", "box", "rail"]
PATTERNS = [*NAMES, "*", "r2/*", "r2/left_*", "r2/*_palm", "b?x", "rail*", "nothing"]


def test_pairs_are_checked_unless_something_allows_them() -> None:
    acm = AllowedCollisionMatrix()
    assert not acm.allowed("box", "r2/left_palm")


def test_disabled_pairs_are_allowed_both_ways() -> None:
    acm = AllowedCollisionMatrix.from_pairs(
        [DisabledPair(a="r2/left_palm", b="r2/left_index_distal", reason="adjacent")]
    )
    assert acm.allowed("r2/left_palm", "r2/left_index_distal")
    assert acm.allowed("r2/left_index_distal", "r2/left_palm")
    assert not acm.allowed("r2/left_palm", "r2/right_palm")


def test_glob_rules_match_both_orders() -> None:
    acm = AllowedCollisionMatrix().allow("r2/left_*", "b?x")
    assert acm.allowed("box", "r2/left_palm")
    assert acm.allowed("r2/left_index_distal", "box")
    assert not acm.allowed("box", "r2/right_palm")
    assert not acm.allowed("rail", "r2/left_palm")


def test_the_last_matching_rule_wins() -> None:
    acm = AllowedCollisionMatrix().allow("box", "*").forbid("box", "r2/left_palm")
    assert not acm.allowed("box", "r2/left_palm")
    assert acm.allowed("box", "r2/right_palm")
    again = acm.allow("*", "*")
    assert again.allowed("box", "r2/left_palm")


def test_forbid_never_re_enables_the_robots_disabled_pairs() -> None:
    acm = AllowedCollisionMatrix([("r2/left_palm", "r2/left_index_distal")]).forbid("*", "*")
    assert acm.allowed("r2/left_palm", "r2/left_index_distal")
    assert not acm.allowed("r2/left_palm", "box")


def test_matrices_are_immutable() -> None:
    base = AllowedCollisionMatrix()
    allowed = base.allow("box", "*")
    assert base.rules == ()
    assert allowed.rules == (ContactRule("box", "*", True),)
    assert not base.allowed("box", "rail")


def test_unmatched_lists_patterns_that_name_nothing_in_order() -> None:
    patterns = ["r2/left_*", "nothing", "box", "ghost?", "nothing"]
    assert AllowedCollisionMatrix.unmatched(patterns, NAMES) == ["nothing", "ghost?"]


rules = st.lists(
    st.tuples(st.sampled_from(PATTERNS), st.sampled_from(PATTERNS), st.booleans()), max_size=6
)
disabled = st.lists(st.tuples(st.sampled_from(NAMES), st.sampled_from(NAMES)), max_size=4)


def _build(dis: list[tuple[str, str]], rs: list[tuple[str, str, bool]]) -> AllowedCollisionMatrix:
    acm = AllowedCollisionMatrix(dis)
    for a, b, allow in rs:
        acm = acm.allow(a, b) if allow else acm.forbid(a, b)
    return acm


@given(disabled, rules, st.sampled_from(NAMES), st.sampled_from(NAMES))
def test_allowed_is_symmetric(
    dis: list[tuple[str, str]], rs: list[tuple[str, str, bool]], a: str, b: str
) -> None:
    acm = _build(dis, rs)
    assert acm.allowed(a, b) == acm.allowed(b, a)


@given(disabled, rules)
def test_the_matrix_equals_pairwise_queries(
    dis: list[tuple[str, str]], rs: list[tuple[str, str, bool]]
) -> None:
    acm = _build(dis, rs)
    matrix = acm.matrix(NAMES)
    assert np.array_equal(matrix, matrix.T)
    for i, a in enumerate(NAMES):
        for j, b in enumerate(NAMES):
            if i != j:
                assert matrix[i, j] == acm.allowed(a, b), (a, b)


@given(disabled, rules, st.sampled_from(NAMES), st.sampled_from(NAMES))
def test_a_final_rule_over_everything_decides_every_non_disabled_pair(
    dis: list[tuple[str, str]], rs: list[tuple[str, str, bool]], a: str, b: str
) -> None:
    acm = _build(dis, rs)
    is_disabled = {a, b} in [set(p) for p in dis]
    assert acm.allow("*", "*").allowed(a, b)
    assert acm.forbid("*", "*").allowed(a, b) == is_disabled


def test_patterns_resolve_over_a_robot_sized_world() -> None:
    names = [f"r2/link_{i}" for i in range(70)] + [f"object_{i}" for i in range(30)]
    disabled_pairs = [(names[i], names[i + 1]) for i in range(0, 68)]
    acm = (
        AllowedCollisionMatrix(disabled_pairs)
        .allow("object_1*", "r2/link_?")
        .forbid("object_12", "*")
        .allow("object_2?", "object_*")
    )
    matrix = acm.matrix(names)
    assert matrix[names.index("object_15"), names.index("r2/link_3")]
    assert not matrix[names.index("object_12"), names.index("r2/link_3")]


def test_a_pattern_matches_whole_names_only() -> None:
    """``palm`` names the body ``palm``, not every body whose name contains it."""
    from r2op.robot.acm import matches

    assert matches("palm", "palm")
    assert not matches("palm", "r2/left_palm")
    assert not matches("r2/left", "r2/left_palm")
    assert matches("*palm", "r2/left_palm") and matches("r2/left_*", "r2/left_palm")
    acm = AllowedCollisionMatrix().allow("palm", "ctb")
    assert not acm.allowed("r2/left_palm", "ctb")
