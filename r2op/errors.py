"""Runtime errors of r2op.

Operator mistakes in an operation file are collected as diagnostics, never raised. These
exceptions are for faults of the program or the world: a robot folder that cannot be read,
a frame that does not exist, a model that cannot be built.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


class R2opError(Exception):
    """Base class of every error r2op raises."""


def did_you_mean(name: str, candidates: Iterable[str], *, quote: str = "`") -> str | None:
    """``did you mean `x`?`` for the candidate closest to ``name`` (quoted with ``quote``), or
    None when none is close. The one builder of this hint, for diagnostics and errors alike."""
    close = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.6)
    return f"did you mean {quote}{close[0]}{quote}?" if close else None


class NameNotFoundError(R2opError, KeyError):
    """A name (frame, joint, group, pose, ...) that the robot does not have."""

    kind = "name"

    def __init__(self, name: str, available: Iterable[str]) -> None:
        self.name = name
        self.available = sorted(available)
        self.hint = did_you_mean(name, self.available, quote='"')
        super().__init__(name)

    def __str__(self) -> str:
        message = f'{self.kind} "{self.name}" not found'
        if self.hint is not None:
            return f"{message} — {self.hint}"
        shown = ", ".join(self.available[:12])
        more = f", … ({len(self.available)} in all)" if len(self.available) > 12 else ""
        return f"{message}; available: {shown}{more}"


class FrameNotFound(NameNotFoundError):  # noqa: N818 - the name users see in messages
    """A frame name that is not a link or frame of the robot."""

    kind = "frame"


class JointNotFound(NameNotFoundError):  # noqa: N818
    """A joint name that is not an actuated joint of the robot."""

    kind = "joint"


class RobotNotFound(NameNotFoundError):  # noqa: N818
    """A robot name that no robot folder on the search path provides."""

    kind = "robot"


class RobotDescriptionError(R2opError):
    """A robot folder whose files are missing or inconsistent."""
