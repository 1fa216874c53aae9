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


STREAMS = frozenset({os.devnull, "/dev/stdout", "/dev/stderr"})
"""Devices an output may name: they are written directly, never replaced."""


def check_output(path: Path) -> None:
    """Check that ``path`` can be created or overwritten as a regular file (or is one of
    :data:`STREAMS`).

    Raises:
        OutputError: its folder does not exist or is not writable, or the path is a folder,
            another device, a FIFO, or a file that may not be written.
    """
    if str(path) in STREAMS:
        return
    try:
        _check(path)
    except OSError as error:  # a folder it cannot enter, a name too long, ...
        raise OutputError(f"cannot write {path}: {error.strerror or error}") from None


def _check(path: Path) -> None:
    folder = path.parent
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
    place once complete. A symbolic link is followed (its target is replaced, the link
    kept); an existing file keeps its permissions, a new one gets the umask's. The
    :data:`STREAMS` are written directly.

    Raises:
        OSError: the temporary file could not be written or renamed; it is removed.
    """
    if str(path) in STREAMS:
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(text)
        return
    target = path.resolve() if path.is_symlink() else path
    descriptor, temporary = tempfile.mkstemp(
        prefix=f".{target.name}.", suffix=".tmp", dir=target.parent
    )
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8") as file:
            file.write(text)
            file.flush()
            os.fsync(file.fileno())
        os.chmod(temporary, _mode_for(target))
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def _mode_for(target: Path) -> int:
    """The permissions ``target`` has, or a new file's under the current umask."""
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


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
