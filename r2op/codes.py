"""Every code r2op reports, and how its commands and runs end: one registry.

A diagnostic's code says which stage found it:

- ``Y`` reading YAML (:mod:`r2op.language.source`), ``S`` checking the data against the
  language's models (:mod:`r2op.language.validation`), ``F`` finding files
  (:mod:`r2op.language.load`);
- ``R`` the validator's rules, one module each under :mod:`r2op.check.rules`, whose docstring
  documents it (the analysis codes ``R2xx``, ``R301``, ``R302`` are reported by
  :mod:`r2op.analysis.stacks` and shown by their rules);
- ``X`` a rule that crashed, a bug of r2op;
- ``P`` planning (``r2op plan``, ``run``, ``where``);
- ``M`` the MoveIt importer (:mod:`r2op.importers`).

A code's name is its constant's, in kebab case (``UNKNOWN_FRAME`` is ``unknown-frame``).
Codes are stable: never reuse one for a different meaning (:data:`RETIRED` keeps the
retired ones). A run ends with a :data:`RunStatus`, every command with an :class:`ExitCode`.
``docs/rules.md`` lists them all (``python -m r2op.check.docs``).
"""

from __future__ import annotations

import enum
import re
from typing import Final, Literal, NamedTuple

__all__ = [
    "EXIT_CODES",
    "IMPORTER",
    "INTERNAL_ERRORS",
    "LANGUAGE",
    "NAMES",
    "NOTHING_LEFT",
    "PLANNING",
    "RETIRED",
    "RULE_CODES",
    "RUN_EXITS",
    "ExitCode",
    "RunExit",
    "RunStatus",
]

# --- Y, S, F: the language layer --------------------------------------------------------------

YAML_SYNTAX: Final = "Y001"
DUPLICATE_KEY: Final = "Y002"
UNSUPPORTED_TAG: Final = "Y003"
TOO_LARGE: Final = "Y004"
TOO_DEEP: Final = "Y005"
EMPTY_DOCUMENT: Final = "Y006"
NOT_TEXT: Final = "Y007"
NOT_A_MAPPING: Final = "Y008"
MULTIPLE_DOCUMENTS: Final = "Y009"
COMPLEX_KEY: Final = "Y010"

WRONG_TYPE: Final = "S001"
UNKNOWN_KEY: Final = "S002"
MISSING_KEY: Final = "S003"
INVALID_VALUE: Final = "S004"
UNKNOWN_FORM: Final = "S005"
DUPLICATE_OBJECT: Final = "S006"
SCENE_NOT_OPERATION: Final = "S007"

FILE_NOT_FOUND: Final = "F001"
OUTSIDE_FOLDER: Final = "F002"
BAD_MESH: Final = "F003"

LANGUAGE: Final[dict[str, str]] = {
    YAML_SYNTAX: "YAML syntax error, or an alias to an undefined anchor",
    DUPLICATE_KEY: "the same key appears twice in one mapping",
    UNSUPPORTED_TAG: "an explicit YAML tag other than the plain data tags (e.g. !!python/object)",
    TOO_LARGE: "the document expands (through aliases) to too many nodes, or an alias is recursive",
    TOO_DEEP: "the document nests deeper than the limit",
    EMPTY_DOCUMENT: "the file holds no YAML document, or only null",
    NOT_TEXT: "the file is not UTF-8 text (binary, or another encoding)",
    NOT_A_MAPPING: "the top level of the document is not a mapping",
    MULTIPLE_DOCUMENTS: "more than one YAML document in one file",
    COMPLEX_KEY: "a mapping key that is itself a mapping or a sequence",
    WRONG_TYPE: "a value of the wrong type or shape (a string for a number, 2 numbers for 3)",
    UNKNOWN_KEY: "a key the language does not define at that place",
    MISSING_KEY: "a required key is missing",
    INVALID_VALUE: "a value of the right type outside its allowed range (negative, NaN, ...)",
    UNKNOWN_FORM: "a mapping that matches none of the forms allowed at that place",
    DUPLICATE_OBJECT: "an object defined both in the scene and under `objects:`",
    SCENE_NOT_OPERATION: "a scene file given where an operation is needed (compile, plan, run)",
    FILE_NOT_FOUND: "a referenced file does not exist or cannot be read",
    OUTSIDE_FOLDER: "a referenced file lies outside the operation's folder",
    BAD_MESH: "a mesh file that is not a mesh of its format, holds no triangles, or (as a "
    "position volume) is not closed",
}
"""The language layer's codes and their meanings."""

# --- R: the validator's rules (each documented by its module) ---------------------------------

UNKNOWN_ROBOT: Final = "R001"
UNKNOWN_FRAME: Final = "R101"
UNKNOWN_CONSTRAINT: Final = "R102"
UNKNOWN_POSE: Final = "R103"
UNKNOWN_JOINT: Final = "R104"
UNKNOWN_WAYPOINTS: Final = "R105"
UNKNOWN_OBJECT: Final = "R106"
UNKNOWN_EFFECTOR: Final = "R107"
ACM_PATTERN_UNMATCHED: Final = "R108"
MISSING_SCENE: Final = "R109"
DUPLICATE_CONSTRAINT: Final = "R201"
REDUNDANT_CONSTRAINT: Final = "R202"
CONFLICTING_CONSTRAINTS: Final = "R203"
OVER_CONSTRAINED_FRAME: Final = "R204"
OVER_CONSTRAINED_CHAIN: Final = "R205"
CYCLIC_CONSTRAINTS: Final = "R206"
STATIC_FRAME: Final = "R207"
UNGROUNDED: Final = "R208"
RELEASE_NOT_HELD: Final = "R301"
GRASP_ALREADY_HELD: Final = "R302"
NO_MOTION: Final = "R303"
DOCK_NOT_GRIPPER: Final = "R304"
EMPTY_CONSTRAINT: Final = "R305"
START_ATTACH_MOVABLE: Final = "R306"
START_ATTACH_UNHOLDABLE: Final = "R307"
DOCK_FIRST: Final = "R308"
START_JOINT_LIMITS: Final = "R401"
GOAL_JOINT_LIMITS: Final = "R402"
START_VIOLATES_PATH: Final = "R403"
UNREACHABLE_GOAL: Final = "R501"
TOLERANCE_IN_DEGREES: Final = "R601"
RPY_IN_DEGREES: Final = "R602"
BELOW_RESOLUTION: Final = "R603"

# --- X, P, M: internal errors, planning, the importer ----------------------------------------

INTERNAL_ERROR: Final = "X001"

INTERNAL_ERRORS: Final[dict[str, str]] = {
    INTERNAL_ERROR: "a rule crashed: a bug of r2op, please report it (the other rules still ran)",
}
"""The codes of r2op's own faults."""

SUBTASK_NOT_PLANNED: Final = "P201"

PLANNING: Final[dict[str, str]] = {
    SUBTASK_NOT_PLANNED: "a subtask could not be planned: the planner's status, why, and its "
    "hint (plan, run, where; exit 3)",
}
"""The planning codes (reported at the subtask's line)."""

NOT_A_REQUEST: Final = "M001"
MALFORMED: Final = "M002"
NOT_TRANSLATED: Final = "M101"
UNKNOWN_NAME: Final = "M102"
GROUP_MISMATCH: Final = "M103"
START_COLLISION: Final = "M104"
TRANSLATED_AS: Final = "M201"

IMPORTER: Final[dict[str, str]] = {
    NOT_A_REQUEST: "the file is not YAML, or not a MotionPlanRequest (none of its fields)",
    MALFORMED: "a field of the wrong type or shape (a string for a number, 3 numbers for 4)",
    NOT_TRANSLATED: "a field r2op has no meaning for, or translates only approximately",
    UNKNOWN_NAME: "a link, frame or joint the robot does not have",
    GROUP_MISMATCH: "the request's group is no group of the robot, or r2op moves joints outside it",
    START_COLLISION: "the start collides in the robot's collision model: the pairs are allowed",
    TRANSLATED_AS: "how a field was translated, where r2op says it differently (a note)",
}
"""The importer's codes (``M``: MoveIt). Errors stop an import (exit 2); warnings name what
was not translated, or translated only approximately; notes say how something was translated."""

RETIRED: Final[dict[str, str]] = {
    "C101": f"a motion that nothing holds, once the compiler's: now {UNGROUNDED}",
}
"""Codes no longer reported, and what reports the problem now; never reused."""

_CODE = re.compile(r"[A-Z][0-9]{3}")

NAMES: Final[dict[str, str]] = {
    value: key.lower().replace("_", "-")
    for key, value in tuple(globals().items())
    if key.isupper() and isinstance(value, str) and _CODE.fullmatch(value)
}
"""Every code reported, by code: its name (its constant's, in kebab case)."""

RULE_CODES: Final[tuple[str, ...]] = tuple(sorted(c for c in NAMES if c.startswith("R")))
"""The validator's codes, one rule each (:data:`r2op.check.rules.RULES`)."""


# --- how commands and runs end ---------------------------------------------------------------


class ExitCode(enum.IntEnum):
    """Process exit codes of every r2op command."""

    OK = 0
    INVALID = 1
    USAGE = 2
    PLANNING_FAILED = 3
    EXECUTION_FAULT = 4
    INTERNAL = 70
    IO_ERROR = 74
    INTERRUPTED = 130
    TERMINATED = 143


EXIT_CODES: Final[dict[ExitCode, str]] = {
    ExitCode.OK: "done, nothing wrong",
    ExitCode.INVALID: "the operation has errors (or, with `--strict`, warnings)",
    ExitCode.USAGE: "usage error: bad arguments, a file that does not exist, an unknown "
    "subtask, robot or pose given directly",
    ExitCode.PLANNING_FAILED: "planning failed",
    ExitCode.EXECUTION_FAULT: "an execution fault stopped the robot",
    ExitCode.INTERNAL: "a bug of r2op (reported, never a traceback); a run's log is closed",
    ExitCode.IO_ERROR: "an output could not be written (a full disk); a run's log is closed",
    ExitCode.INTERRUPTED: "interrupted with Ctrl-C: the robot stopped, the log closed",
    ExitCode.TERMINATED: "terminated by SIGTERM (a job scheduler, `kill`): as Ctrl-C",
}
"""What each exit code means (``docs/cli.md`` says more)."""

RunStatus = Literal["ok", "planning_failed", "fault", "interrupted", "io_error", "error"]
"""Why a run ended (``run --format json``'s status; the log's ``r2op.run`` stop record
says ``fault`` for ``planning_failed`` and ``error`` for ``io_error``)."""

NOTHING_LEFT: Final = "nothing_left"
"""``run --format json``'s status when a ``--resume`` finds no subtask left to run."""


class RunExit(NamedTuple):
    """How a run that ended with a status exits, and what the status means."""

    exit: ExitCode
    meaning: str


RUN_EXITS: Final[dict[str, RunExit]] = {
    "ok": RunExit(ExitCode.OK, "every subtask ran"),
    "planning_failed": RunExit(ExitCode.PLANNING_FAILED, "a subtask could not be planned"),
    "fault": RunExit(ExitCode.EXECUTION_FAULT, "an execution fault stopped the robot"),
    "interrupted": RunExit(
        ExitCode.INTERRUPTED, f"Ctrl-C, or SIGTERM (exit {int(ExitCode.TERMINATED)})"
    ),
    "io_error": RunExit(ExitCode.IO_ERROR, "the run log could not be written"),
    "error": RunExit(ExitCode.INTERNAL, "an internal error of r2op"),
    NOTHING_LEFT: RunExit(ExitCode.OK, "a `--resume` of a completed log: nothing ran"),
}
"""Every way a run ends: its exit code and meaning, by status."""
