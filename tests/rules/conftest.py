"""Helpers of the rule tests: validate inline YAML, compare (line, column, code) triples."""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from r2op.check.validate import ValidationReport, validate_file

Found = list[tuple[int, int, str]]


@pytest.fixture(autouse=True)
def _raise_internal(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """A crashing rule fails the test instead of becoming an X001 diagnostic."""
    monkeypatch.setenv("R2OP_RAISE_INTERNAL", "1")
    yield


@pytest.fixture
def validate(tmp_path: Path) -> Callable[[str], ValidationReport]:
    """Validates dedented YAML written to ``op.yaml`` in a temporary folder."""

    def run(text: str) -> ValidationReport:
        path = tmp_path / "op.yaml"
        path.write_text(textwrap.dedent(text), encoding="utf-8")
        return validate_file(path)

    return run


@pytest.fixture
def found(validate: Callable[[str], ValidationReport]) -> Callable[..., Found]:
    """``(line, column, code)`` of every diagnostic (of the given codes, when given)."""

    def run(text: str, *codes: str) -> Found:
        report = validate(text)
        return [
            (d.span.line, d.span.column, d.code)
            for d in report.diagnostics
            if d.span is not None and (not codes or d.code in codes)
        ]

    return run
