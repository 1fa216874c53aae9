"""What ``r2op view FILE`` was given: an operation, a plan file or a run log.

A run log is told by its name (``.mcap``) or MCAP's magic bytes, a plan file by its name
(``.json``) or by being a JSON object; anything else is read as an operation. A plan file
does not name the file of its operation, only its ``operation`` name:
:func:`operation_of_plan` finds the operation whose ``name:`` it is.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

from r2op.errors import R2opError
from r2op.view.model import InputKind

MCAP_MAGIC = b"\x89MCAP0\r\n"
_NAME = re.compile(r"^name:\s*[\"']?([^\"'\s#]+)", re.MULTILINE)


class InputError(R2opError):
    """An input ``r2op view`` cannot show, said in one line."""


def input_kind(path: Path) -> InputKind:
    """``log`` (named ``.mcap``, or MCAP's magic bytes), ``plan`` (named ``.json``, or a JSON
    object) or ``operation`` (anything else)."""
    suffix = path.suffix.lower()
    if suffix in (".mcap", ".json"):
        return "log" if suffix == ".mcap" else "plan"
    with path.open("rb") as stream:
        head = stream.read(64)
    if head.startswith(MCAP_MAGIC):
        return "log"
    if head.lstrip().startswith(b"{"):
        return "plan"
    return "operation"


def _declared_name(path: Path) -> str | None:
    """The top-level ``name:`` of a YAML file, read as text (None when unreadable)."""
    try:
        match = _NAME.search(path.read_text(encoding="utf-8", errors="replace")[:100_000])
    except OSError:
        return None
    return None if match is None else match.group(1)


def operation_of_plan(plan: Path, name: str) -> Path:
    """The operation file whose ``name:`` is ``name``: the one YAML file that says so in the
    plan's folder, the current folder, or an ``operations/`` folder in either.

    Raises:
        InputError: none says so, or several do.
    """
    folders = dict.fromkeys(
        f.resolve() for base in (plan.parent, Path.cwd()) for f in (base, base / "operations")
    )
    found = [
        file
        for folder in folders
        if folder.is_dir()
        for file in sorted((*folder.glob("*.yaml"), *folder.glob("*.yml")))
        if _declared_name(file) == name
    ]
    if len(found) == 1:
        return found[0]
    where = ", ".join(str(f) for f in found)
    why = (
        f"several operations are called {name!r} ({where})"
        if found
        else (f"no operation called {name!r} was found beside it or in the current folder")
    )
    raise InputError(f"{plan}: {why}; give it with --operation FILE")


def read_plan_file(path: Path) -> tuple[dict[str, Any], str]:
    """A plan file's data and the name of its operation.

    Raises:
        InputError: it is not JSON, or names no operation.
    """
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as error:
        raise InputError(f"{path} is not a plan file: {error}") from error
    name = data.get("operation") if isinstance(data, dict) else None
    if not isinstance(name, str):
        raise InputError(f"{path} is not a plan file: it names no operation")
    return data, name
