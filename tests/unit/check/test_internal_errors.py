"""A rule that crashes becomes an X001 diagnostic (the production path), not a traceback."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from pathlib import Path

import pytest
from typer.testing import CliRunner

import r2op.check.rules as rules
from r2op.check.validate import validate_file
from r2op.cli import app

REPO = Path(__file__).resolve().parents[3]
OPERATION = REPO / "tests" / "corpus" / "invalid" / "unknown_names.yaml"


def _crash(ctx: object) -> Iterator[object]:
    raise ZeroDivisionError("a rule's bug")
    yield  # a generator, as rules are


@pytest.fixture
def crashing_rule(monkeypatch: pytest.MonkeyPatch) -> str:
    """The first rule crashes; R2OP_RAISE_INTERNAL is unset, as for a user."""
    monkeypatch.delenv("R2OP_RAISE_INTERNAL", raising=False)
    first = rules.RULES[0]
    monkeypatch.setattr(
        rules, "RULES", (dataclasses.replace(first, check=_crash), *rules.RULES[1:])
    )
    return first.code


def test_a_crashing_rule_is_x001_and_the_other_rules_still_run(crashing_rule: str) -> None:
    report = validate_file(OPERATION)
    internal = [d for d in report.diagnostics if d.code == "X001"]
    assert len(internal) == 1
    assert f"internal error in rule {crashing_rule}" in internal[0].message
    assert "ZeroDivisionError: a rule's bug" in internal[0].message
    assert internal[0].hint is not None and "bug of r2op" in internal[0].hint
    assert any(d.code != "X001" for d in report.diagnostics)  # the others reported


def test_the_command_line_reports_it_as_a_diagnostic(crashing_rule: str) -> None:
    result = CliRunner().invoke(app, ["validate", str(OPERATION), "--format", "concise"])
    assert result.exit_code == 1
    assert "error[X001]" in result.output and "Traceback" not in result.output
