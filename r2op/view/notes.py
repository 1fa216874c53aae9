"""``validate``'s diagnostics (and a planning failure) as :class:`~r2op.view.model.Note`
objects, each linked to the frames it names.

Messages and hints quote names in backticks (``unknown frame `r2/right_plam```, ``did you
mean `r2/right_palm`?``, ``r2/backpack–r2/right_little_distal``); every quoted name, or part
of a quoted pair, that the scene has a pose for is linked.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Iterable

from r2op.diagnostics import Diagnostic
from r2op.view.model import Note

_QUOTED = re.compile(r"`([^`]+)`|'([^']+)'|\"([^\"]+)\"")
_NAME = re.compile(r"[A-Za-z_][\w./-]*")


def named_frames(text: str, known: Collection[str]) -> tuple[str, ...]:
    """The frames of ``known`` that ``text`` names, in order of appearance: inside quotes,
    or anywhere as a whole word."""
    found: dict[str, None] = {}
    for match in _QUOTED.finditer(text):
        quoted = next(g for g in match.groups() if g is not None)
        found.update((word, None) for word in _NAME.findall(quoted) if word in known)
    found.update((word, None) for word in _NAME.findall(text) if word in known)
    return tuple(found)


def note_of(diagnostic: Diagnostic, known: Collection[str]) -> Note:
    """A diagnostic as a note: ``file:line:col: message``, linked to the frames it names."""
    where = f"{diagnostic.span}: " if diagnostic.span is not None else ""
    text = f"{where}{diagnostic.message}"
    frames = named_frames(f"{diagnostic.message} {diagnostic.hint or ''}", known)
    return Note(diagnostic.severity.value, diagnostic.code, text, diagnostic.hint, frames)


def notes_of(diagnostics: Iterable[Diagnostic], known: Collection[str]) -> tuple[Note, ...]:
    """:func:`note_of` of each diagnostic, in their order."""
    return tuple(note_of(d, known) for d in diagnostics)
