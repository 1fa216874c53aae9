"""``--watch``: notice when the operation (or its scene file) is saved, and call back.

Files are polled (their modification time and size, every :data:`INTERVAL`), which needs
nothing from the platform and sees an editor's save-by-rename as well as a write in place.
A change is reported once the file has stayed the same for one more poll, so a save caught
half-written is read whole.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence
from pathlib import Path

INTERVAL = 0.2
"""Seconds between two looks at the files."""

Stamp = tuple[int, int, int] | None


def stamp(path: Path) -> Stamp:
    """``(modification time [ns], size [bytes], inode)`` of ``path`` (``None`` while it is
    missing): a save in place changes the first two, a save by rename the inode."""
    try:
        status = path.stat()
    except OSError:
        return None
    return (status.st_mtime_ns, status.st_size, status.st_ino)


def watch(
    files: Callable[[], Sequence[Path]],
    changed: Callable[[], None],
    stop: threading.Event,
    interval: float = INTERVAL,
) -> None:
    """Call ``changed`` after each save of one of ``files()`` until ``stop`` is set.

    ``files`` is asked again after each call (an edit can name another scene file).
    """
    seen = {path: stamp(path) for path in files()}
    pending: dict[Path, Stamp] | None = None
    while not stop.wait(interval):
        now = {path: stamp(path) for path in seen}
        if now == seen:
            if pending is not None and pending == now:
                pending = None
                changed()
                # a save made while ``changed`` ran still differs from ``now``: it is seen next
                seen = {path: now.get(path, stamp(path)) for path in files()}
            continue
        seen, pending = now, now
