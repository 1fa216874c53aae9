"""``import r2op`` is cheap, and offers the public face lazily: each name resolves to the
object of its home module and is in ``__all__``."""

from __future__ import annotations

import subprocess
import sys

import pytest

import r2op
from r2op.check.validate import validate_file
from r2op.compile.compiler import compile_file
from r2op.diagnostics import Diagnostic
from r2op.plan.operation import plan_operation
from r2op.run.backend import Backend
from r2op.run.runner import Runner

PUBLIC = {
    "validate_file": validate_file,
    "compile_file": compile_file,
    "plan_operation": plan_operation,
    "Runner": Runner,
    "Backend": Backend,
    "Diagnostic": Diagnostic,
}


def test_import_r2op_does_not_import_pinocchio_ompl_or_coal() -> None:
    heavy = ("pinocchio", "ompl", "coal")
    code = f"import sys, r2op; print([m for m in {heavy!r} if m in sys.modules])"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stderr


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_each_public_name_resolves_and_is_in_all(name: str) -> None:
    assert name in r2op.__all__
    assert getattr(r2op, name) is PUBLIC[name]
    assert name in dir(r2op)


def test_an_unknown_name_is_an_attribute_error() -> None:
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        r2op.nothing  # type: ignore[attr-defined]  # noqa: B018


def test_all_names_exactly_the_public_face() -> None:
    assert set(r2op.__all__) - {"__version__"} == set(PUBLIC)
