"""Unit slips: numbers that read as degrees where radians are meant, or below resolution.

The language takes metres and radians, and degrees only under explicit ``*_deg`` keys. A
number that makes sense only in another unit is almost always a slip, so these checks read
the YAML as written (operation and scene files, each value once however often an alias
repeats it) and warn with the fix:

* :func:`large_tolerances`: a finite orientation tolerance above π/2 rad;
* :func:`large_angles`: an ``rpy`` component beyond a full turn (|value| > 2π);
* :func:`below_resolution`: a tolerance or a position volume smaller than
  :data:`RESOLUTION`, which the projection cannot tell from zero.

They need no robot and no model, so ``r2op validate`` runs them on scene files too.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterator
from dataclasses import dataclass

from r2op import codes
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.language.source import (
    LocatedMapping,
    LocatedNode,
    LocatedScalar,
    LocatedSequence,
    SourceTree,
)

__all__ = [
    "RESOLUTION",
    "below_resolution",
    "large_angles",
    "large_tolerances",
]

RESOLUTION = 1e-6
"""Smallest tolerance or volume size [m or rad] that means something: the projection counts a
constraint as met within 1e-5 of its bound (``r2op.plan.projection``), so anything below
1e-6 is indistinguishable from zero there."""

_NEAR_PI = 0.05  # [rad]: a tolerance this close to π is π written out (a free axis), no slip
_AXES = ("X", "Y", "Z")
_VOLUME_PARTS = {
    "sphere": "sphere radius",
    "box": "box edge",
    "radius": "cylinder radius",
    "length": "cylinder length",
}


@dataclass(frozen=True, slots=True)
class _Value:
    """A mapping entry of a source tree: the keys above it, its key and its value."""

    keys: tuple[str, ...]
    key: str
    value: LocatedNode
    key_span: Span


_KEYS = frozenset({"tolerance", "tolerance_deg", "rpy", "orientation", "position", *_VOLUME_PARTS})


@functools.lru_cache(maxsize=4)
def _values(tree: SourceTree) -> tuple[_Value, ...]:
    """The entries of ``tree`` these checks read, each node once (an alias repeats none);
    computed once per tree for the three checks."""
    found = []
    seen: set[int] = set()
    stack: list[tuple[tuple[str, ...], LocatedNode]] = [((), tree.root)]
    while stack:
        keys, node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, LocatedMapping):
            for entry in node.entries:
                key = str(entry.key.value)
                if key in _KEYS:
                    found.append(_Value(keys, key, entry.value, entry.key.span))
                if not isinstance(entry.value, LocatedScalar):
                    stack.append(((*keys, key), entry.value))
        elif isinstance(node, LocatedSequence):
            stack.extend((keys, item) for item in node.items if not isinstance(item, LocatedScalar))
    return tuple(found)


def _entries(tree: SourceTree) -> Iterator[_Value]:
    return iter(_values(tree))


def _numbers(node: LocatedNode) -> list[tuple[float, Span]] | None:
    """The numbers of a scalar or a list of scalars (None for anything else)."""
    items = node.items if isinstance(node, LocatedSequence) else (node,)
    found = []
    for item in items:
        if not isinstance(item, LocatedScalar) or isinstance(item.value, bool):
            return None
        if not isinstance(item.value, int | float):
            return None
        found.append((float(item.value), item.span))
    return found


def _show(x: float) -> str:
    return ".inf" if math.isinf(x) else f"{x:g}"


def _written(node: LocatedNode, numbers: list[tuple[float, Span]]) -> str:
    shown = [_show(x) for x, _ in numbers]
    return f"[{', '.join(shown)}]" if isinstance(node, LocatedSequence) else shown[0]


def _axes(node: LocatedNode, indices: list[int]) -> str:
    if not isinstance(node, LocatedSequence):
        return "every axis"
    return " and ".join(_AXES[i] for i in indices if i < 3)


def _trees(*trees: SourceTree | None) -> Iterator[SourceTree]:
    yield from (t for t in trees if t is not None)


def large_tolerances(*trees: SourceTree | None) -> Iterator[Diagnostic]:
    """Orientation tolerances above π/2 rad (``R601``): degrees written as radians."""
    for tree in _trees(*trees):
        for v in _entries(tree):
            fixed = v.keys[-1:] == ("fixed_tolerance",) and v.key == "orientation"
            if v.key != "tolerance" and not fixed:
                continue
            numbers = _numbers(v.value)
            if numbers is None:
                continue
            slips = [
                i
                for i, (x, _) in enumerate(numbers)
                if math.isfinite(x) and x > math.pi / 2 and abs(x - math.pi) > _NEAR_PI
            ]
            if not slips:
                continue
            x = numbers[slips[0]][0]
            amount = f"{_show(x)} rad ({math.degrees(x):.0f}°)"
            freedom = "nearly free" if x < math.pi else "free"
            if fixed:
                yield Diagnostic(
                    codes.TOLERANCE_IN_DEGREES,
                    Severity.WARNING,
                    f"a fixed-link tolerance of {amount} leaves fixed links {freedom} to "
                    f"turn: did you mean {math.radians(x):.4g} rad ({_show(x)}°)?",
                    v.value.span,
                    f"`fixed_tolerance.orientation` is in radians: for {_show(x)}° write "
                    f"`orientation: {math.radians(x):.4g}`",
                )
                continue
            many = isinstance(v.value, LocatedSequence) and len(slips) > 1
            yield Diagnostic(
                codes.TOLERANCE_IN_DEGREES,
                Severity.WARNING,
                f"{amount} about {_axes(v.value, slips)} leaves {'those axes' if many else 'it'}"
                f" {freedom}: did you mean `tolerance_deg`?",
                v.value.span,
                f"`tolerance_deg: {_written(v.value, numbers)}` reads these numbers as degrees; "
                "an axis meant to be free is `.inf`",
            )


def large_angles(*trees: SourceTree | None) -> Iterator[Diagnostic]:
    """``rpy`` components beyond a full turn (``R602``): degrees written as radians."""
    for tree in _trees(*trees):
        for v in _entries(tree):
            if v.key != "rpy":
                continue
            numbers = _numbers(v.value)
            if numbers is None:
                continue
            slips = [i for i, (x, _) in enumerate(numbers) if abs(x) > 2 * math.pi]
            if not slips:
                continue
            x = numbers[slips[0]][0]
            radians = ", ".join(f"{math.radians(y):.4g}" for y, _ in numbers)
            yield Diagnostic(
                codes.RPY_IN_DEGREES,
                Severity.WARNING,
                f"rpy {_show(x)} rad is {abs(x) / (2 * math.pi):.1f} turns: did you mean "
                "`rpy_deg`?",
                v.value.span,
                f"`rpy_deg: {_written(v.value, numbers)}` reads these numbers as degrees "
                f"(`rpy: [{radians}]` in radians)",
            )


def below_resolution(*trees: SourceTree | None) -> Iterator[Diagnostic]:
    """Tolerances and position volumes below :data:`RESOLUTION` (``R603``)."""
    for tree in _trees(*trees):
        for v in _entries(tree):
            what, unit, scale = _resolved(v)
            if what is None:
                continue
            numbers = _numbers(v.value)
            if numbers is None:
                continue
            for x, span in numbers:
                if x * scale < RESOLUTION:
                    yield Diagnostic(
                        codes.BELOW_RESOLUTION,
                        Severity.WARNING,
                        f"{what} of {_show(x)}{unit} is below what the projection resolves "
                        f"({RESOLUTION:g})",
                        span,
                        "the planner counts a bound as met within 1e-05 m or rad of it: "
                        "write at least that, or drop the bound",
                    )
                    break


def _resolved(v: _Value) -> tuple[str | None, str, float]:
    """What a value bounds, its unit and its factor to metres or radians (None: no bound)."""
    parent = v.keys[-1] if v.keys else ""
    if parent == "fixed_tolerance" and v.key in ("position", "orientation"):
        unit = " m" if v.key == "position" else " rad"
        return f"a fixed-link {v.key} tolerance", unit, 1.0
    if v.key == "tolerance":
        return "an orientation tolerance", " rad", 1.0
    if v.key == "tolerance_deg":
        return "an orientation tolerance", "°", math.pi / 180
    in_volume = parent == "position" or v.keys[-2:] == ("position", "cylinder")
    if in_volume and v.key in _VOLUME_PARTS:
        return f"a {_VOLUME_PARTS[v.key]}", " m", 1.0
    return None, "", 1.0
