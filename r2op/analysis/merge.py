"""Merging the constraints of one stack, and how two constraints on one frame and base relate.

Within one stack (fixed + path + goal, which all hold at the goal) a constraint the same as a
kept one is dropped (``R201``), one that contains a tighter kept one is redundant (``R202``),
one disjoint from a kept one conflicts (``R203``), and a frame bounded twice where neither
constraint contains the other, or fixed and bounded again, is over-constrained (``R204``).
Volumes are compared on the same frame and base only, and boxes and cylinder axes turn with
the target, so containment is decided when the two targets have the same rotation.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Literal

from r2op import codes
from r2op.analysis.entries import ConstraintEntry
from r2op.analysis.geometry import pose_transform, quat_matrix, rotate, rpy_matrix, transpose
from r2op.analysis.volumes import disjoint, inside, solid
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.language.models import Pose

__all__ = ["merge"]


def merge(
    kept: Sequence[ConstraintEntry],
    entries: Iterable[ConstraintEntry],
    diagnostics: list[Diagnostic],
) -> list[ConstraintEntry]:
    """``kept`` with ``entries`` merged in, in order; the problems found go to ``diagnostics``."""
    merged = list(kept)
    for e in entries:
        _add(merged, e, diagnostics)
    return merged


def _add(kept: list[ConstraintEntry], e: ConstraintEntry, diagnostics: list[Diagnostic]) -> None:
    for i, k in enumerate(kept):
        if k.frame != e.frame:
            continue
        if k.base != e.base:
            if "fixed" in (k.origin, e.origin):
                _over(k, e, f"is fixed and also bounded relative to `{e.base}`", diagnostics)
                return
            continue
        relation = _relation(k, e)
        if relation == "equal":
            _report(
                diagnostics,
                codes.DUPLICATE_CONSTRAINT,
                Severity.WARNING,
                f"{e.label()} repeats {k.label()}{_at(k, e)}",
                e.span,
                "remove one of them; the constraint is kept once",
            )
            return
        if relation == "first_inside":  # k precedes e, so k holds wherever e must
            _report(
                diagnostics,
                codes.REDUNDANT_CONSTRAINT,
                Severity.WARNING,
                f"{e.label()} is redundant: {k.label()}{_at(k, e)} is tighter and holds "
                "wherever it does",
                e.span,
                "remove it; the tighter constraint is kept",
            )
            return
        if relation == "second_inside":
            if e.origin == k.origin:
                _report(
                    diagnostics,
                    codes.REDUNDANT_CONSTRAINT,
                    Severity.WARNING,
                    f"{k.label()} is redundant: {e.label()}{_at(e, k)} is tighter",
                    k.span,
                    "remove it; the tighter constraint is kept",
                )
                kept[i] = e
                return
            if k.origin == "fixed":
                _over(k, e, f"is fixed and also bounded by {e.label()}", diagnostics)
                return
            continue  # a goal tighter than a path constraint: both hold
        if relation == "disjoint":
            _report(
                diagnostics,
                codes.CONFLICTING_CONSTRAINTS,
                Severity.ERROR,
                f"{e.label()} conflicts with {k.label()}{_at(k, e)}: their volumes do "
                "not overlap, so no pose satisfies both",
                e.span,
                "move the targets or widen the volumes so that they overlap",
            )
            return
        if relation == "overlap":
            if k.origin == "fixed":
                _over(k, e, f"is fixed and also bounded by {e.label()}", diagnostics)
                return
            if k.origin == e.origin:
                _over(
                    k,
                    e,
                    f"is bounded twice relative to `{e.base}` in one stack, by {k.label()} "
                    f"and {e.label()}, and neither contains the other",
                    diagnostics,
                )
                return
    kept.append(e)


def _over(k: ConstraintEntry, e: ConstraintEntry, what: str, diagnostics: list[Diagnostic]) -> None:
    hint = (
        f"drop `{e.frame}` from `fixed:` or drop the other constraint"
        if "fixed" in (k.origin, e.origin)
        else "merge them into one constraint"
    )
    _report(
        diagnostics,
        codes.OVER_CONSTRAINED_FRAME,
        Severity.ERROR,
        f"frame `{e.frame}` is over-constrained: it {what}{_at(k, e)}",
        e.span,
        hint,
    )


def _report(
    diagnostics: list[Diagnostic],
    code: str,
    severity: Severity,
    message: str,
    span: Span | None,
    hint: str | None,
) -> None:
    diagnostics.append(Diagnostic(code, severity, message, span, hint))


def _at(first: ConstraintEntry, second: ConstraintEntry) -> str:
    """`` (at LINE:COL)`` pointing at ``first`` when it is written elsewhere than ``second``."""
    if first.span is None or first.span == second.span:
        return ""
    return f" (at {first.span.line}:{first.span.column})"


def _target_rotation(target: Pose | Literal["current"]) -> object:
    if target == "current":
        return "current"
    assert isinstance(target, Pose)
    if target.quat is not None:
        return tuple(round(x, 9) for x in quat_matrix(target.quat))
    if target.rpy is not None:
        return tuple(round(x, 9) for x in rpy_matrix(target.rpy))
    return (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)


_Part = Literal["equal", "first_inside", "second_inside", "disjoint", "overlap", "free"]


def _position_relation(k: ConstraintEntry, e: ConstraintEntry) -> _Part:
    a, b = k.position, e.position
    if a is None and b is None:
        return "free"
    if a is None:
        return "second_inside"
    if b is None:
        return "first_inside"
    same_target = k.target == e.target
    if a == b and same_target:
        return "equal"
    sa, sb = solid(a), solid(b)
    if sa is None or sb is None:
        return "overlap"
    if k.target == "current" or e.target == "current":
        if not same_target:
            return "overlap"
        d: tuple[float, float, float] = (0.0, 0.0, 0.0)
    else:
        assert isinstance(k.target, Pose) and isinstance(e.target, Pose)
        if _target_rotation(k.target) != _target_rotation(e.target):
            return "overlap"
        rot = pose_transform(e.target)[0]
        delta = tuple(x - y for x, y in zip(k.target.xyz, e.target.xyz, strict=True))
        d = rotate(transpose(rot), delta)  # type: ignore[arg-type]
    if disjoint(sb, sa, d):
        return "disjoint"
    first = inside(sa, sb, d)
    second = inside(sb, sa, (-d[0], -d[1], -d[2]))
    if first and second:
        return "equal"
    return "first_inside" if first else "second_inside" if second else "overlap"


def _orientation_relation(k: ConstraintEntry, e: ConstraintEntry) -> _Part:
    a, b = k.orientation, e.orientation
    if a is None and b is None:
        return "free"
    if a is None:
        return "second_inside"
    if b is None:
        return "first_inside"
    if _target_rotation(k.target) != _target_rotation(e.target) or (
        "current"
        in (
            k.target,
            e.target,
        )
        and k.target != e.target
    ):
        return "overlap"
    first = all(x <= y for x, y in zip(a, b, strict=True))
    second = all(y <= x for x, y in zip(a, b, strict=True))
    if first and second:
        return "equal"
    return "first_inside" if first else "second_inside" if second else "overlap"


def _relation(k: ConstraintEntry, e: ConstraintEntry) -> str:
    """How the pose sets of two constraints on one frame and base relate.

    ``equal``, ``first_inside`` (k's set within e's: k is tighter), ``second_inside``,
    ``disjoint``, ``overlap`` (both bound a common part and neither contains the other, or
    it cannot be decided), or ``independent`` (one bounds only position, the other only
    orientation).
    """
    parts = (_position_relation(k, e), _orientation_relation(k, e))
    if "disjoint" in parts:
        return "disjoint"
    bounded = [p for p in parts if p != "free"]
    if all(p == "equal" for p in bounded):
        return "equal"
    if all(p in ("equal", "first_inside") for p in bounded):
        return "first_inside"
    if all(p in ("equal", "second_inside") for p in bounded):
        return "second_inside"
    both_bound = (k.position is not None and e.position is not None) or (
        k.orientation is not None and e.orientation is not None
    )
    return "overlap" if both_bound else "independent"
