"""The validation API: load an operation, read its robot, run every rule, report it all.

``validate_file`` never raises for a bad operation: every problem is a located diagnostic.
The rules run only on an operation that loaded (no error from reading or the models); the
robot is found with the operation file's folder as ``base_dir``. A scene file given on its
own (:func:`r2op.language.load.is_scene`) is checked as a scene: its YAML, its model, its mesh
files and the unit slips (:mod:`r2op.check.units`). Exit codes are the CLI's business
(:mod:`r2op.cli`).

Nothing here imports numpy, pinocchio, coal or ompl, so ``r2op validate`` starts fast.
"""

from __future__ import annotations

import os
import traceback
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from r2op.analysis.entries import SubtaskConstraints
from r2op.check.context import Context
from r2op.check.rules import RULES, run_rules
from r2op.check.rules import unknown_robot as _unknown_robot
from r2op.check.rules.unknown_frame import waypoint_frames
from r2op.codes import INTERNAL_ERROR, OUTSIDE_FOLDER
from r2op.diagnostics import Diagnostic, Severity, Span
from r2op.errors import RobotDescriptionError, RobotNotFound, did_you_mean
from r2op.language.load import LoadResult, load_operation
from r2op.language.paths import referenced
from r2op.robot.folder import RobotFolder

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

    @property
    def is_scene(self) -> bool:
        """Whether the file was checked as a scene file rather than an operation."""
        return self.load.kind == "scene"

    def sources(self) -> dict[str, str]:
        """The text of every file the diagnostics point into, by span file name: the files
        that loaded, the text of one that could not be parsed, and (for a scene file that
        could not be parsed) the file as it is on disk."""
        texts = {}
        for tree in (self.load.source, self.load.scene_source):
            if tree is not None:
                texts[tree.file] = tree.text
        for d in self.diagnostics:
            if d.span is None or d.span.file in texts:
                continue
            if self.load.text is not None and self.load.source is None:
                texts[d.span.file] = self.load.text  # the file itself did not parse
            else:
                text = _read_text(Path(d.span.file))
                if text is not None:
                    texts[d.span.file] = text
        return texts


_QUOTED_SIZE = 8 * 1024 * 1024


def _read_text(path: Path) -> str | None:
    """A file's text, to quote a line of it (None when it is not a small regular file)."""
    try:
        if not path.is_file() or path.stat().st_size > _QUOTED_SIZE:
            return None
        return path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None


_RobotKey = tuple[str, str]


def _read_robot(
    load: LoadResult,
    base_dir: Path,
    cache: dict[_RobotKey, RobotFolder | Diagnostic],
    allow_outside: bool = False,
) -> RobotFolder | Diagnostic:
    assert load.operation is not None
    name = load.operation.robot
    direct = "/" in name or Path(name).is_absolute() or (base_dir / name / "robot.yaml").exists()
    if direct and not allow_outside:  # a path, not a name on the robot search path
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
        hint = did_you_mean(error.name, error.available) or f"robots on the search path: {listed}"
        result = Diagnostic(
            _unknown_robot.CODE, Severity.ERROR, f"unknown robot `{name}`", span, hint
        )
    except (RobotDescriptionError, OSError) as error:
        reason = error.strerror if isinstance(error, OSError) and error.strerror else error
        result = Diagnostic(
            _unknown_robot.CODE,
            Severity.ERROR,
            f"robot `{name}` cannot be read: {reason}",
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
    load = load_operation(path, allow_outside=allow_outside, scenes=True)
    diagnostics = list(load.diagnostics)
    robot: RobotFolder | None = None
    stacks: tuple[SubtaskConstraints, ...] = ()
    if load.kind == "scene" and load.scene is not None:
        for rule in RULES:  # the unit slips: the rules that read only the YAML as written
            if rule.source_check is not None:
                diagnostics += rule.source_check(load.source)
        objects = load.scene.objects
        diagnostics += waypoint_frames(load, objects, lambda name: ("objects", name))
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
        INTERNAL_ERROR,
        Severity.ERROR,
        f"internal error while validating: {type(error).__name__}: {error}",
        Span.point(str(path), 1, 1),
        f"this is a bug of r2op, please report it with the operation file "
        f"(at {where.filename}:{where.lineno})",
    )
    return ValidationReport(str(path), (diagnostic,), LoadResult(None, [diagnostic]))


def validate_file(path: Path | str, *, allow_outside: bool = False) -> ValidationReport:
    """Validates one operation file (or scene file, see the module docstring).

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
