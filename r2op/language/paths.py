"""One policy for the files an operation names: scenes, meshes and robot folders.

A path resolves relative to the file that names it. It must stay inside the operation's
folder unless the user allows files outside it (``--allow-outside``), so that an operation
shared with a colleague cannot make r2op read ``../../../../etc/passwd``. It must be a
regular file (a folder for a robot): devices, FIFOs and sockets are refused with their own
message, since reading one would hang or never end.
"""

from __future__ import annotations

import os
import stat
from dataclasses import dataclass
from pathlib import Path

from r2op import codes


@dataclass(frozen=True)
class Refusal:
    """Why a referenced path is refused: a diagnostic's code, message and hint."""

    code: str
    message: str
    hint: str | None = None


def file_problem(path: Path, *, folder: bool = False) -> str | None:
    """Why ``path`` is not an existing regular file (a folder with ``folder``), in words
    that complete "``path`` ...", or ``None`` when it is one."""
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        return "is a broken symbolic link" if path.is_symlink() else "does not exist"
    except OSError as error:  # a symbolic-link loop, a permission, a name too long
        return f"cannot be read: {error.strerror or error}"
    except ValueError as error:  # a NUL character in the name
        return f"cannot be a path: {error}"
    if stat.S_ISDIR(mode):
        return None if folder else "is a folder, not a file"
    if folder:
        return "is not a folder"
    if not stat.S_ISREG(mode):
        return "is a special file (a device, FIFO or socket), not a regular file"
    if not os.access(path, os.R_OK):
        return "cannot be read: permission denied"
    return None


def is_inside(path: Path, folder: Path) -> bool:
    """Whether ``path``, symbolic links resolved, lies inside ``folder``."""
    boundary = Path(os.path.abspath(folder))
    try:
        return path.resolve().is_relative_to(folder.resolve())
    except RuntimeError:  # a symbolic-link loop: where it is written (reading it fails)
        return Path(os.path.abspath(path)).is_relative_to(boundary)
    except (OSError, ValueError):  # not provably inside
        return False


def referenced(
    name: str,
    relative_to: Path,
    root: Path,
    *,
    allow_outside: bool,
    what: str,
    folder: bool = False,
) -> tuple[Path, Refusal | None]:
    """The path an operation names, and why it is refused (or ``None``).

    Args:
        name: the path as written.
        relative_to: the folder of the file that names it.
        root: the operation's folder (the boundary).
        allow_outside: accept paths outside ``root``.
        what: what the path is, for messages (``scene file``, ``mesh file``, ``robot folder``).
        folder: the path must be a folder.
    """
    written = Path(name)
    target = written if written.is_absolute() else relative_to / written
    if "\0" in name:
        return target, Refusal(
            codes.FILE_NOT_FOUND, f"{what} `{name}` cannot be a path: it holds a NUL character"
        )
    if not allow_outside and not is_inside(target, root):
        return target, Refusal(
            codes.OUTSIDE_FOLDER,
            f"{what} `{name}` is outside the operation's folder",
            f"keep it beside the operation (it resolves to `{target}`), or allow files "
            "outside the folder explicitly (--allow-outside)",
        )
    problem = file_problem(target, folder=folder)
    if problem is not None:
        return target, Refusal(
            codes.FILE_NOT_FOUND, f"{what} `{name}` {problem}", f"looked for `{target}`"
        )
    return target, None
