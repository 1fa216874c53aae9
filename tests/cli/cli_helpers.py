"""How the CLI tests run r2op: the installed console script, as a user would."""

from __future__ import annotations

import shutil
import sys


def r2op_command(*args: str) -> list[str]:
    """The command line for ``r2op ARGS`` (the script, else ``python -m r2op.cli``)."""
    script = shutil.which("r2op")
    return [script, *args] if script else [sys.executable, "-m", "r2op.cli", *args]
