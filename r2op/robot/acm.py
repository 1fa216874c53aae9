"""The Allowed Collision Matrix (ACM): which pairs of bodies may touch.

Bodies are named by strings: robot links (``r2/left_palm``) and scene objects (``handrail``).
The matrix has two layers:

* the robot's disabled pairs (``robot.yaml``'s ``disabled_collisions``: adjacent links, pairs
  never or always in contact, user entries). They describe the collision model itself, so
  they stay allowed whatever the rules say — ``forbid("*", "*")`` re-enables everything an
  operation allowed, never the robot's adjacent links;
* an ordered list of rules over pairs of fnmatch-style patterns (``*``, ``?``, ``[seq]``).
  Rules are symmetric, and the last rule that matches a pair decides. A pair no rule matches
  is checked (not allowed to touch).

Matrices are immutable: :meth:`AllowedCollisionMatrix.allow` and
:meth:`AllowedCollisionMatrix.forbid` return new ones.
"""

from __future__ import annotations

import fnmatch
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cache
from typing import Protocol

import numpy as np
import numpy.typing as npt

BoolMatrix = npt.NDArray[np.bool_]


class NamedPair(Protocol):
    """Anything with two body names, like :class:`r2op.robot.description.DisabledPair`."""

    @property
    def a(self) -> str: ...

    @property
    def b(self) -> str: ...


@cache
def _regex(pattern: str) -> re.Pattern[str]:
    return re.compile(fnmatch.translate(pattern))


def matches(pattern: str, name: str) -> bool:
    """True when ``name`` matches fnmatch-style ``pattern`` (case-sensitive)."""
    return _regex(pattern).match(name) is not None


@dataclass(frozen=True, slots=True)
class ContactRule:
    """Allow (or forbid) contact between bodies matching ``a`` and bodies matching ``b``.

    Attributes:
        a: a name pattern.
        b: a name pattern.
        allow: True to allow contact (the pair is not checked), False to forbid it.
    """

    a: str
    b: str
    allow: bool

    def matches(self, name_a: str, name_b: str) -> bool:
        """True when the rule covers the unordered pair ``{name_a, name_b}``."""
        return (matches(self.a, name_a) and matches(self.b, name_b)) or (
            matches(self.a, name_b) and matches(self.b, name_a)
        )


class AllowedCollisionMatrix:
    """Which pairs of bodies may touch (and are therefore not collision-checked).

    Args:
        disabled: pairs of names (tuples or sets, order ignored) that are always allowed
            (the robot's disabled collision pairs).
        rules: allow/forbid rules, in order; the last matching rule wins.
    """

    __slots__ = ("_disabled", "_rules")

    def __init__(
        self, disabled: Iterable[Iterable[str]] = (), rules: Iterable[ContactRule] = ()
    ) -> None:
        self._disabled: frozenset[frozenset[str]] = frozenset(frozenset(pair) for pair in disabled)
        self._rules: tuple[ContactRule, ...] = tuple(rules)

    @classmethod
    def from_pairs(cls, pairs: Iterable[NamedPair]) -> AllowedCollisionMatrix:
        """A matrix whose disabled pairs are ``pairs`` (objects with ``a`` and ``b``).

        Typically ``robot.description.disabled_collisions``.
        """
        return cls((p.a, p.b) for p in pairs)

    @property
    def disabled(self) -> frozenset[frozenset[str]]:
        """The always-allowed pairs (unordered)."""
        return self._disabled

    @property
    def rules(self) -> tuple[ContactRule, ...]:
        """The rules, in order of application."""
        return self._rules

    def allow(self, a: str, b: str = "*") -> AllowedCollisionMatrix:
        """A matrix that also allows contact between bodies matching ``a`` and ``b``."""
        return AllowedCollisionMatrix(self._disabled, (*self._rules, ContactRule(a, b, True)))

    def forbid(self, a: str, b: str = "*") -> AllowedCollisionMatrix:
        """A matrix that checks bodies matching ``a`` against bodies matching ``b`` again."""
        return AllowedCollisionMatrix(self._disabled, (*self._rules, ContactRule(a, b, False)))

    def allowed(self, name_a: str, name_b: str) -> bool:
        """True when bodies ``name_a`` and ``name_b`` may touch (the pair is not checked)."""
        if frozenset((name_a, name_b)) in self._disabled:
            return True
        for rule in reversed(self._rules):
            if rule.matches(name_a, name_b):
                return rule.allow
        return False

    def matrix(self, names: Sequence[str]) -> BoolMatrix:
        """The symmetric n × n matrix of :meth:`allowed` over ``names`` (diagonal False).

        Each pattern is matched once per name, so resolving all pairs of ~100 bodies with a
        few rules takes well under a millisecond.
        """
        n = len(names)
        allowed = np.zeros((n, n), dtype=bool)
        for rule in self._rules:
            in_a = np.fromiter((matches(rule.a, x) for x in names), dtype=bool, count=n)
            in_b = (
                in_a
                if rule.b == rule.a
                else np.fromiter((matches(rule.b, x) for x in names), dtype=bool, count=n)
            )
            covered = np.outer(in_a, in_b)
            covered |= covered.T
            allowed[covered] = rule.allow
        index = {name: i for i, name in enumerate(names)}
        for pair in self._disabled:
            if len(pair) != 2:
                continue
            first, second = tuple(pair)
            i, j = index.get(first), index.get(second)
            if i is not None and j is not None:
                allowed[i, j] = allowed[j, i] = True
        np.fill_diagonal(allowed, False)
        return allowed

    @staticmethod
    def unmatched(patterns: Iterable[str], names: Iterable[str]) -> list[str]:
        """The patterns (in the order given, without duplicates) that match none of ``names``.

        The validator uses this to flag ACM entries that name no link or object.
        """
        pool = tuple(names)
        out: list[str] = []
        for pattern in dict.fromkeys(patterns):
            if not any(matches(pattern, name) for name in pool):
                out.append(pattern)
        return out

    def __repr__(self) -> str:
        return (
            f"AllowedCollisionMatrix({len(self._disabled)} disabled pairs, "
            f"{len(self._rules)} rules)"
        )
