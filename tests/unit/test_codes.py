"""One registry of codes (r2op.codes): every code once, each rule's code in it, and
docs/rules.md lists them all, with every way a run and a command end."""

from __future__ import annotations

import re

from r2op import codes
from r2op.check.docs import render_rules
from r2op.check.rules import RULES


def _constants() -> dict[str, str]:
    return {
        key: value
        for key, value in vars(codes).items()
        if key.isupper() and isinstance(value, str) and re.fullmatch(r"[A-Z][0-9]{3}", value)
    }


def test_every_code_is_defined_once() -> None:
    constants = _constants()
    assert len(set(constants.values())) == len(constants)
    assert not set(codes.RETIRED) & set(codes.NAMES)


def test_every_rule_code_has_one_rule() -> None:
    assert tuple(r.code for r in RULES) == codes.RULE_CODES


def test_every_code_has_a_meaning_or_a_rule() -> None:
    meanings = {**codes.LANGUAGE, **codes.INTERNAL_ERRORS, **codes.PLANNING, **codes.IMPORTER}
    assert set(meanings) | set(codes.RULE_CODES) == set(codes.NAMES)


def test_rules_md_lists_every_code_status_and_exit_code() -> None:
    text = render_rules()
    for code in (*codes.NAMES, *codes.RETIRED):
        assert f"| {code} |" in text or f"| [{code}](" in text, code
    for status, (exit_code, _) in codes.RUN_EXITS.items():
        assert f"| `{status}` | {int(exit_code)} |" in text, status
    for exit_code in codes.ExitCode:
        assert f"| {int(exit_code)} | `{exit_code.name}` |" in text, exit_code
    assert set(codes.EXIT_CODES) == set(codes.ExitCode)


def test_every_run_status_has_its_exit() -> None:
    from typing import get_args

    assert set(codes.RUN_EXITS) == {*get_args(codes.RunStatus), codes.NOTHING_LEFT}
