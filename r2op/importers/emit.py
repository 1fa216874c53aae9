"""Writing an imported operation as YAML: a comment header, then the keys in the order given.

The text depends only on the data: keys keep their insertion order, floats are written with
Python's shortest round-trip ``repr`` (``.inf`` for infinity), lists of scalars and small
mappings of scalars go on one line (``{xyz: [0.1, 0, 0.2], quat: [0, 0, 0, 1]}``), the rest as
indented blocks.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from r2op import yaml_text

__all__ = ["operation_yaml"]

FLOW_ITEMS = 4
"""Most entries of a mapping of scalars written on one line; longer ones are blocks."""
WIDTH = 1 << 16
"""Lines are not wrapped: a target's figures stay on its line."""


def _scalar(value: object) -> bool:
    return value is None or isinstance(value, str | int | float | bool)


def _leaf(value: object) -> bool:
    """A scalar, or a list of scalars."""
    return _scalar(value) or (isinstance(value, list) and all(_scalar(v) for v in value))


def _flow(value: dict[str, Any] | list[Any]) -> bool:
    """Lists of scalars, and mappings of at most :data:`FLOW_ITEMS` leaves, on one line."""
    if isinstance(value, dict):
        return len(value) <= FLOW_ITEMS and all(_leaf(v) for v in value.values())
    return all(_scalar(v) for v in value)


def operation_yaml(operation: Mapping[str, Any], header: Iterable[str]) -> str:
    """The operation as YAML text, after ``header``'s lines as ``#`` comments."""
    comments = "".join(f"# {line}".rstrip() + "\n" for line in header)
    return comments + yaml_text.dump(dict(operation), flow=_flow, width=WIDTH, indentless=False)
