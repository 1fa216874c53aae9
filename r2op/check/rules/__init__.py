"""The validator's rules: one module each, with a stable code, a name and a generator.

Every rule module defines ``CODE`` (a code of :mod:`r2op.codes`, which also gives its name),
``SEVERITY``, ``NEEDS_ROBOT`` and ``check(ctx) -> Iterator[Diagnostic]``, and a rule that
reads only the YAML as written also ``SOURCE_CHECK(*trees)`` (a check of
:mod:`r2op.check.units`, which ``r2op validate`` runs on scene files too); its docstring's
first line is its summary, and its ``Passing:`` and ``Failing:`` blocks are complete
operations that ``docs/rules.md`` shows and ``tests/rules/test_rules_docs.py`` runs. The
constraint rules (``R2xx``, ``R301``, ``R302``) only show the diagnostics of
:mod:`r2op.analysis.stacks`, the analysis the compiler uses too (the grounding rule ``R208``
among them: what the compiler would refuse, validate reports).

A rule that raises is a bug of r2op: :func:`run_rules` turns the exception into an ``X001``
diagnostic asking for a report, unless ``R2OP_RAISE_INTERNAL=1`` is set (the test suite sets
it, so that no crash is hidden) or ``raise_internal=True`` is passed.
"""

from __future__ import annotations

import inspect
import os
import textwrap
import traceback
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from types import ModuleType

from r2op import codes
from r2op.check.context import Context
from r2op.check.rules import (
    acm_unmatched,
    below_resolution,
    conflicting,
    cyclic,
    dock_first,
    dock_not_gripper,
    duplicate,
    empty_constraint,
    goal_joint_limits,
    grasp_held,
    missing_scene,
    no_motion,
    over_constrained_chain,
    over_constrained_frame,
    redundant,
    release_not_held,
    rpy_in_degrees,
    start_attach_movable,
    start_attach_unholdable,
    start_joint_limits,
    start_path,
    static_frame,
    tolerance_in_degrees,
    ungrounded,
    unknown_constraint,
    unknown_effector,
    unknown_frame,
    unknown_joint,
    unknown_object,
    unknown_pose,
    unknown_robot,
    unknown_waypoints,
    unreachable_goal,
)
from r2op.diagnostics import Diagnostic, Severity
from r2op.language.source import SourceTree

__all__ = ["RULES", "Rule", "rule", "run_rules"]


@dataclass(frozen=True)
class Rule:
    """A rule of the validator.

    Attributes:
        code: Stable code, e.g. ``R101``.
        name: Stable kebab-case name, e.g. ``unknown-frame``.
        severity: The severity of its diagnostics.
        needs_robot: Whether it runs only when the robot could be read.
        summary: One line: what it reports.
        description: The rest of the docstring before the examples.
        passing: A complete operation it accepts.
        failing: A complete operation it reports.
        check: The generator of its diagnostics.
        source_check: Its check of source trees alone, for a rule that reads only the YAML
            as written (run on scene files too); None for the others.
    """

    code: str
    name: str
    severity: Severity
    needs_robot: bool
    summary: str
    description: str
    passing: str
    failing: str
    check: Callable[[Context], Iterable[Diagnostic]]
    source_check: Callable[[SourceTree | None], Iterable[Diagnostic]] | None = None

    @classmethod
    def from_module(cls, module: ModuleType) -> Rule:
        """Reads a rule module (see the package docstring)."""
        doc = inspect.getdoc(module) or ""
        head, _, rest = doc.partition("Passing:")
        passing, _, failing = rest.partition("Failing:")
        summary, _, description = head.strip().partition("\n")
        return cls(
            code=module.CODE,
            name=codes.NAMES[module.CODE],
            severity=module.SEVERITY,
            needs_robot=module.NEEDS_ROBOT,
            summary=summary.strip(),
            description=description.strip(),
            passing=textwrap.dedent(passing.strip("\n")).strip() + "\n",
            failing=textwrap.dedent(failing.strip("\n")).strip() + "\n",
            check=module.check,
            source_check=getattr(module, "SOURCE_CHECK", None),
        )


RULES: tuple[Rule, ...] = tuple(
    Rule.from_module(m)
    for m in (
        unknown_robot,
        unknown_frame,
        unknown_constraint,
        unknown_pose,
        unknown_joint,
        unknown_waypoints,
        unknown_object,
        unknown_effector,
        acm_unmatched,
        missing_scene,
        duplicate,
        redundant,
        conflicting,
        over_constrained_frame,
        over_constrained_chain,
        cyclic,
        static_frame,
        ungrounded,
        release_not_held,
        grasp_held,
        no_motion,
        dock_not_gripper,
        empty_constraint,
        start_attach_movable,
        start_attach_unholdable,
        dock_first,
        start_joint_limits,
        goal_joint_limits,
        start_path,
        unreachable_goal,
        tolerance_in_degrees,
        rpy_in_degrees,
        below_resolution,
    )
)
"""Every rule, in code order."""


def rule(code_or_name: str) -> Rule:
    """The rule of a code or name.

    Raises:
        KeyError: no such rule.
    """
    for r in RULES:
        if code_or_name in (r.code, r.name):
            return r
    raise KeyError(code_or_name)


def run_rules(ctx: Context, *, raise_internal: bool | None = None) -> list[Diagnostic]:
    """Runs every rule that can run on ``ctx``; the diagnostics, unsorted.

    Args:
        ctx: The operation, its robot (or None) and the shared analysis.
        raise_internal: Re-raise a rule's exception instead of reporting ``X001``; by
            default, when the environment sets ``R2OP_RAISE_INTERNAL=1``.
    """
    if raise_internal is None:
        raise_internal = os.environ.get("R2OP_RAISE_INTERNAL") == "1"
    found: list[Diagnostic] = []
    for r in RULES:
        if r.needs_robot and ctx.robot is None:
            continue
        try:
            found.extend(r.check(ctx))
        except Exception as error:
            if raise_internal:
                raise
            where = traceback.extract_tb(error.__traceback__)[-1]
            found.append(
                Diagnostic(
                    codes.INTERNAL_ERROR,
                    Severity.ERROR,
                    f"internal error in rule {r.code} ({r.name}): {type(error).__name__}: {error}",
                    ctx.span(()) if ctx.load.source is not None else None,
                    f"this is a bug of r2op, please report it with the operation file "
                    f"(at {where.filename}:{where.lineno}); the other rules still ran",
                )
            )
    return found
