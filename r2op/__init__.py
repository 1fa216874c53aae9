"""r2op: declarative constrained operations for Robonaut 2.

The public face, one name a stage: :func:`validate_file`, :func:`compile_file`,
:func:`plan_operation`, :class:`Runner` (with a :class:`Backend`) and the :class:`Diagnostic`
every stage reports. Each is imported from its module on first use, so that ``import r2op``
stays cheap: pinocchio, OMPL and coal load only with a name that needs them. The robot core
is in :mod:`r2op.robot`.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from r2op.check.validate import validate_file
    from r2op.compile.compiler import compile_file
    from r2op.diagnostics import Diagnostic
    from r2op.plan.operation import plan_operation
    from r2op.run.backend import Backend
    from r2op.run.runner import Runner

__version__ = "0.1.0"
__all__ = [
    "Backend",
    "Diagnostic",
    "Runner",
    "__version__",
    "compile_file",
    "plan_operation",
    "validate_file",
]

_HOMES = {
    "validate_file": "r2op.check.validate",
    "compile_file": "r2op.compile.compiler",
    "plan_operation": "r2op.plan.operation",
    "Runner": "r2op.run.runner",
    "Backend": "r2op.run.backend",
    "Diagnostic": "r2op.diagnostics",
}
"""Each public name's module."""


def __getattr__(name: str) -> Any:
    """A public name, imported from its module on first use."""
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'r2op' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    """The module's names, the public ones not yet imported included."""
    return sorted({*globals(), *_HOMES})
