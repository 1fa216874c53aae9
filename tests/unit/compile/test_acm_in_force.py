"""The ACM in force: a rule replaces earlier ones over the same patterns, deciding the same."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from r2op.compile.compiler import _extended
from r2op.robot.acm import AllowedCollisionMatrix, ContactRule

NAMES = ["r2/right_palm", "r2/right_index_1", "r2/left_palm", "ctb", "handrail_1"]
PATTERNS = ["r2/right_*", "r2/*", "ctb", "handrail_*", "r2/right_palm", "*"]
rules = st.lists(
    st.tuples(
        st.sampled_from(["allow", "forbid"]), st.sampled_from(PATTERNS), st.sampled_from(PATTERNS)
    ),
    max_size=30,
)


def _matrix(acm: list[tuple[str, str, str, str]]) -> AllowedCollisionMatrix:
    return AllowedCollisionMatrix((), [ContactRule(a, b, kind == "allow") for kind, a, b, _ in acm])


@settings(max_examples=300, deadline=None)
@given(steps=st.lists(rules, max_size=6))
def test_replacing_shadowed_rules_changes_no_pair(steps: list[list[tuple[str, str, str]]]) -> None:
    everything: list[tuple[str, str, str, str]] = []
    in_force: list[tuple[str, str, str, str]] = []
    for k, step in enumerate(steps):
        added = [(kind, a, b, f"step {k}") for kind, a, b in step]
        everything += added
        in_force = _extended(in_force, added)
        full, short = _matrix(everything), _matrix(in_force)
        for x in NAMES:
            for y in NAMES:
                assert full.allowed(x, y) == short.allowed(x, y)
        pairs = {frozenset((a, b)) for _, a, b, _ in in_force}
        assert len(in_force) == len(pairs)  # one rule per pattern pair, whatever the history
