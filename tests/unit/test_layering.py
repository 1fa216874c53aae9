"""The packages read one way: each imports only from the layers below it (lazy imports
inside functions included), so there is no import cycle between packages."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "r2op"
LAYERS = (
    ("errors", "codes"),
    ("diagnostics", "outputs", "tables", "progress", "yaml_text"),
    ("robot",),
    ("language",),
    ("scene", "analysis"),
    ("check",),
    ("compile", "sarif"),
    ("plan",),
    ("run",),
    ("importers", "sweep", "view"),
    ("cli", "__init__"),
)
"""Lowest first: a unit imports only from lower layers (and within itself)."""
RANK = {unit: rank for rank, units in enumerate(LAYERS) for unit in units}


def _unit(path: Path) -> str:
    """The package or top-level module a file of r2op belongs to."""
    relative = path.relative_to(PACKAGE)
    return relative.parts[0] if len(relative.parts) > 1 else relative.stem


def _imports() -> set[tuple[str, str, str]]:
    """(importing unit, imported unit, where) for every import of r2op inside r2op."""
    found = set()
    for path in PACKAGE.rglob("*.py"):
        source = _unit(path)
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = []
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names = [node.module]
                if node.module == "r2op":
                    names = [f"r2op.{alias.name}" for alias in node.names]
            elif isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            for name in names:
                parts = name.split(".")
                if parts[0] == "r2op" and len(parts) > 1 and parts[1] != source:
                    found.add((source, parts[1], f"{path.relative_to(PACKAGE)}:{node.lineno}"))
    return found


def test_every_unit_has_a_layer() -> None:
    units = {_unit(p) for p in PACKAGE.rglob("*.py")} - {"_kernel"}
    assert units <= set(RANK), sorted(units - set(RANK))


def test_imports_go_down_the_layers_only() -> None:
    upward = sorted(
        f"{where}: {a} imports {b}"
        for a, b, where in _imports()
        if b in RANK and RANK[b] >= RANK[a]
    )
    assert not upward, "\n".join(upward)
