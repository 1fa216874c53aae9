"""Where a fuzzer can mutate a document: the paths of every value in plain YAML data."""

from __future__ import annotations

from typing import Any


def data_paths(data: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """The key/index path of every value under ``data`` (mappings and lists), depth first."""
    found = [prefix] if prefix else []
    if isinstance(data, dict):
        for key, value in data.items():
            found += data_paths(value, (*prefix, key))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            found += data_paths(value, (*prefix, index))
    return found
