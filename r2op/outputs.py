"""Files r2op writes: checked before any work, written so that a failure loses nothing.

Every output path a command is given (``--log``, ``-o``) is checked when the command starts
(:func:`check_output`), so that a typo in a folder name is reported before a plan is
computed or the robot moves. Finished results are written to a temporary file beside the
target and renamed into place (:func:`write_atomically`): the target holds either the old
contents or all of the new ones. When even that fails (a disk that filled meanwhile), the
text goes to the system's temporary folder and the error says where (:func:`write_or_keep`).
"""

from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path

from r2op.errors import R2opError


class OutputError(R2opError):
    """An output path cannot be written; the message says which and why."""


def check_output(path: Path) -> None:
    """Check that ``path`` can be created or overwritten as a regular file.

    Raises:
        OutputError: its folder does not exist or is not writable, or the path is a folder,
            a device other than the null device, a FIFO, or a file that may not be written.
    """
    if str(path) == os.devnull:
        return
    folder = path.parent if str(path.parent) else Path(".")
    if path.is_symlink() and not path.exists():
        raise OutputError(f"cannot write {path}: it is a broken symbolic link")
    if path.exists():
        mode = path.stat().st_mode
        if stat.S_ISDIR(mode):
            raise OutputError(f"cannot write {path}: it is a folder; give a file name in it")
        if not stat.S_ISREG(mode):
            raise OutputError(
                f"cannot write {path}: it is a special file (device, FIFO or socket), not a "
                "regular file"
            )
        if not os.access(path, os.W_OK):
            raise OutputError(f"cannot write {path}: permission denied")
    if not folder.exists():
        raise OutputError(f"cannot write {path}: folder {folder} does not exist")
    if not folder.is_dir():
        raise OutputError(f"cannot write {path}: {folder} is not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise OutputError(f"cannot write {path}: folder {folder} is not writable")


def write_atomically(path: Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` through a temporary file beside it, renamed into
    place once complete (the null device is written directly).

    Raises:
        OSError: the temporary file could not be written or renamed; it is removed.
    """
    if str(path) == os.devnull:
        path.write_text(text, encoding="utf-8")
        return
    folder = path.parent if str(path.parent) else Path(".")
    descriptor, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8") as file:
            file.write(text)
            file.flush()
            os.fsync(file.fileno())
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def write_or_keep(path: Path, text: str) -> None:
    """:func:`write_atomically`, and when that fails, the text kept in the system's
    temporary folder.

    Raises:
        OutputError: ``path`` could not be written; the message names the reason and the
            file the text was kept in (or that it could not be kept either).
    """
    try:
        write_atomically(path, text)
    except OSError as error:
        reason = error.strerror or str(error)
        try:
            descriptor, kept = tempfile.mkstemp(prefix=f"r2op-{path.stem}-", suffix=path.suffix)
            with os.fdopen(descriptor, "w", encoding="utf-8") as file:
                file.write(text)
        except OSError:
            raise OutputError(f"cannot write {path}: {reason}; nothing was kept") from error
        raise OutputError(f"cannot write {path}: {reason}; the output is kept in {kept}") from error
