"""The validation API: load an operation, read its robot, run every rule, report it all.

``validate_file`` never raises for a bad operation: every problem is a located diagnostic.
The rules run only on an operation that loaded (no error from reading or the models); the
robot is found with the operation file's folder as ``base_dir``. Exit codes are the CLI's
business (:mod:`r2op.cli`).

Nothing here imports numpy, pinocchio, coal or ompl, so ``r2op validate`` starts fast.
"""

from __future__ import annotations

import os
import traceback
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from r2op.check.context import Context
from r2op.check.diagnostics import Diagnostic, Severity, Span
from r2op.check.rules import INTERNAL, run_rules
from r2op.check.rules import unknown_robot as _unknown_robot
from r2op.compile.stacks import SubtaskConstraints
from r2op.errors import RobotDescriptionError, RobotNotFound
from r2op.robot.folder import RobotFolder
from r2op.spec.codes import OUTSIDE_FOLDER
from r2op.spec.load import LoadResult, load_operation
from r2op.spec.paths import referenced

__all__ = ["ValidationReport", "validate_file", "validate_files"]


@dataclass(frozen=True)
class ValidationReport:
    """What validating one operation file found.

    Attributes:
        file: The file as the caller named it (diagnostics use this name).
        diagnostics: Every problem, from loading and from the rules, sorted.
        load: The loaded operation (its model is None when loading found errors).
        robot: The robot, when the operation loaded and its robot could be read.
        stacks: The constraint analysis the rules ran on (one per subtask), when the robot
            could be read; the compiler builds on it rather than analysing again.
    """

    file: str
    diagnostics: tuple[Diagnostic, ...]
    load: LoadResult
    robot: RobotFolder | None = None
    stacks: tuple[SubtaskConstraints, ...] = ()

    @property
    def has_errors(self) -> bool:
        """Whether any diagnostic is an error."""
        return any(d.severity is Severity.ERROR for d in self.diagnostics)

    @property
    def has_warnings(self) -> bool:
        """Whether any diagnostic is a warning."""
        return any(d.severity is Severity.WARNING for d in self.diagnostics)

    def sources(self) -> dict[str, str]:
        """The text of every file the diagnostics point into, by span file name."""
        texts = {}
        for tree in (self.load.source, self.load.scene_source):
            if tree is not None:
                texts[tree.file] = tree.text
        return texts


_RobotKey = tuple[str, str]


def _read_robot(
    load: LoadResult,
    base_dir: Path,
    cache: dict[_RobotKey, RobotFolder | Diagnostic],
    allow_outside: bool = False,
) -> RobotFolder | Diagnostic:
    assert load.operation is not None
    name = load.operation.robot
    if ("/" in name or Path(name).is_absolute()) and not allow_outside:
        _, refusal = referenced(
            name, base_dir, base_dir, allow_outside=False, what="robot folder", folder=True
        )
        if refusal is not None and refusal.code == OUTSIDE_FOLDER:
            span = load.span_of(("robot",))
            return Diagnostic(refusal.code, Severity.ERROR, refusal.message, span, refusal.hint)
    key = (name, str(base_dir.resolve()))
    if key in cache:
        found = cache[key]
        if isinstance(found, Diagnostic):  # re-point at this file's `robot:` value
            return Diagnostic(
                found.code, found.severity, found.message, load.span_of(("robot",)), found.hint
            )
        return found
    span = load.span_of(("robot",))
    result: RobotFolder | Diagnostic
    try:
        result = RobotFolder.read(name, base_dir)
    except RobotNotFound as error:
        listed = ", ".join(f"`{r}`" for r in error.available) or "none found"
        hint = (
            f"did you mean `{error.suggestions[0]}`?"
            if error.suggestions
            else f"robots on the search path: {listed}"
        )
        result = Diagnostic(
            _unknown_robot.CODE, Severity.ERROR, f"unknown robot `{name}`", span, hint
        )
    except (RobotDescriptionError, OSError) as error:
        result = Diagnostic(
            _unknown_robot.CODE,
            Severity.ERROR,
            f"robot `{name}` cannot be read: {error}",
            span,
            "check the robot folder with `r2op robot show`",
        )
    cache[key] = result
    return result


def _raise_internal() -> bool:
    return os.environ.get("R2OP_RAISE_INTERNAL") == "1"


def _validate(
    path: Path, allow_outside: bool, cache: dict[_RobotKey, RobotFolder | Diagnostic]
) -> ValidationReport:
    load = load_operation(path, allow_outside=allow_outside)
    diagnostics = list(load.diagnostics)
    robot: RobotFolder | None = None
    stacks: tuple[SubtaskConstraints, ...] = ()
    if load.operation is not None:
        found = _read_robot(load, path.parent, cache, allow_outside)
        robot = found if isinstance(found, RobotFolder) else None
        ctx = Context(load, robot, found if isinstance(found, Diagnostic) else None)
        diagnostics += run_rules(ctx)
        if robot is not None:
            stacks = tuple(ctx.stacks()[0])
    unique = sorted(dict.fromkeys(diagnostics))
    return ValidationReport(str(path), tuple(unique), load, robot, stacks)


def _internal(path: Path, error: Exception) -> ValidationReport:
    where = traceback.extract_tb(error.__traceback__)[-1]
    diagnostic = Diagnostic(
        INTERNAL,
        Severity.ERROR,
        f"internal error while validating: {type(error).__name__}: {error}",
        Span.point(str(path), 1, 1),
        f"this is a bug of r2op, please report it with the operation file "
        f"(at {where.filename}:{where.lineno})",
    )
    return ValidationReport(str(path), (diagnostic,), LoadResult(None, [diagnostic]))


def validate_file(path: Path | str, *, allow_outside: bool = False) -> ValidationReport:
    """Validates one operation file.

    Args:
        path: The operation file; diagnostics name it as given.
        allow_outside: Allow scene, mesh and robot paths outside the operation's folder.

    Returns:
        The report; problems are diagnostics, never exceptions (a crash of r2op itself is an
        ``X001`` diagnostic, re-raised instead when ``R2OP_RAISE_INTERNAL=1``).
    """
    return validate_files([path], allow_outside=allow_outside)[0]


def validate_files(
    paths: Iterable[Path | str], *, allow_outside: bool = False
) -> list[ValidationReport]:
    """Validates operation files, in the order given, reading each robot once.

    Args:
        paths: The operation files.
        allow_outside: Allow scene, mesh and robot paths outside each operation's folder.
    """
    cache: dict[_RobotKey, RobotFolder | Diagnostic] = {}
    reports = []
    for given in paths:
        path = Path(given)
        try:
            reports.append(_validate(path, allow_outside, cache))
        except Exception as error:
            if _raise_internal():
                raise
            reports.append(_internal(path, error))
    return reports
