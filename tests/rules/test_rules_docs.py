"""Every rule documents a passing and a failing operation, and docs/rules.md is current."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from r2op.check.docs import RULES_MD, render_rules
from r2op.check.rules import RULES, Rule, rule
from r2op.check.validate import ValidationReport


def test_codes_and_names_are_unique_and_sorted() -> None:
    codes = [r.code for r in RULES]
    assert codes == sorted(codes)
    assert len(set(codes)) == len(codes)
    assert len({r.name for r in RULES}) == len(RULES)
    assert rule("R101") is rule("unknown-frame")


@pytest.mark.parametrize("r", RULES, ids=lambda r: r.code)
def test_rule_is_documented(r: Rule) -> None:
    assert r.summary and r.summary.endswith(".")
    assert "version: 1" in r.passing and "version: 1" in r.failing


@pytest.mark.parametrize("r", RULES, ids=lambda r: r.code)
def test_passing_example_passes(r: Rule, validate: Callable[[str], ValidationReport]) -> None:
    report = validate(r.passing)
    assert [d for d in report.diagnostics if d.code == r.code] == []
    assert not report.has_errors, [str(d) for d in report.diagnostics]


@pytest.mark.parametrize("r", RULES, ids=lambda r: r.code)
def test_failing_example_fails(r: Rule, validate: Callable[[str], ValidationReport]) -> None:
    report = validate(r.failing)
    mine = [d for d in report.diagnostics if d.code == r.code]
    assert mine, [str(d) for d in report.diagnostics]
    for d in mine:
        assert d.severity is r.severity
        assert d.span is not None and d.hint


def test_rules_md_is_current() -> None:
    assert RULES_MD.read_text(encoding="utf-8") == render_rules(), (
        "docs/rules.md is stale: run `python -m r2op.check.docs`"
    )
