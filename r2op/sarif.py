"""``r2op validate --format sarif``: validation reports as a SARIF 2.1.0 log, for code
scanning (GitHub's ``upload-sarif``, editors' SARIF viewers).

One run, whose ``tool.driver`` lists every code ``r2op validate`` can report as a rule: the
validator's rules (:data:`r2op.check.rules.RULES`, with their names and summaries, as in
``docs/rules.md``), the internal-error code, and the language layer's reading, model and file
codes (:data:`r2op.codes.LANGUAGE`). Each diagnostic is one result with its ``ruleId`` and
``ruleIndex``, a ``level`` (``error``, ``warning`` or ``note``), its message (and ``help:``
hint), and one physical location: the file as given (a relative path stays relative, against
``%SRCROOT%``, the current folder; ``<stdin>`` for standard input) and the span, whose
columns count Unicode code points (``columnKind``). A diagnostic that belongs to no place in
its file is placed at line 1, column 1.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final
from urllib.parse import quote

from r2op.diagnostics import Diagnostic, Severity

if TYPE_CHECKING:
    from r2op.check.validate import ValidationReport

__all__ = ["SARIF_SCHEMA", "SARIF_VERSION", "rules", "to_sarif"]

SARIF_VERSION: Final = "2.1.0"
SARIF_SCHEMA: Final = (
    "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json"
)
"""The ``$schema`` of the log: the OASIS standard's SARIF 2.1.0 schema (errata 01)."""

SRCROOT: Final = "%SRCROOT%"
"""The base of relative artifact URIs: the folder ``r2op validate`` ran in."""

_LEVEL = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.INFO: "note"}


def _stage(code: str) -> str:
    return {"Y": "yaml", "S": "language", "F": "file"}.get(code[:1], "rule")


def rules() -> list[dict[str, Any]]:
    """Every code ``r2op validate`` reports, as SARIF ``reportingDescriptor`` objects: the
    validator's rules in code order, the internal error, then the language layer's codes."""
    from r2op import codes
    from r2op.check.rules import RULES

    out: list[dict[str, Any]] = []
    for rule in RULES:
        descriptor: dict[str, Any] = {
            "id": rule.code,
            "name": rule.name,
            "shortDescription": {"text": rule.summary},
            "defaultConfiguration": {"level": _LEVEL[rule.severity]},
            "properties": {"tags": ["rule"]},
        }
        if rule.description:
            descriptor["fullDescription"] = {"text": " ".join(rule.description.split())}
        out.append(descriptor)
    out.append(
        {
            "id": codes.INTERNAL_ERROR,
            "name": codes.NAMES[codes.INTERNAL_ERROR],
            "shortDescription": {"text": "A rule crashed: a bug of r2op, please report it."},
            "defaultConfiguration": {"level": "error"},
            "properties": {"tags": ["internal"]},
        }
    )
    for code, meaning in sorted(codes.LANGUAGE.items()):
        out.append(
            {
                "id": code,
                "name": codes.NAMES[code],
                "shortDescription": {"text": meaning[:1].upper() + meaning[1:] + "."},
                "defaultConfiguration": {"level": "error"},
                "properties": {"tags": [_stage(code)]},
            }
        )
    return out


def _uri(file: str) -> tuple[str, str | None]:
    """The artifact URI of a file name as given, and its base id (``None``: absolute)."""
    path = Path(file)
    if path.is_absolute():
        return path.as_uri(), None
    return quote(path.as_posix(), safe="/"), SRCROOT


def _location(file: str, d: Diagnostic) -> dict[str, Any]:
    uri, base = _uri(file)
    artifact: dict[str, Any] = {"uri": uri}
    if base is not None:
        artifact["uriBaseId"] = base
    span = d.span
    if span is None:
        region = {"startLine": 1, "startColumn": 1}
    else:
        region = {
            "startLine": span.line,
            "startColumn": span.column,
            "endLine": span.end_line,
            "endColumn": span.end_column,
        }
    return {"physicalLocation": {"artifactLocation": artifact, "region": region}}


def _result(report: ValidationReport, d: Diagnostic, index: dict[str, int]) -> dict[str, Any]:
    text = d.message if d.hint is None else f"{d.message}\nhelp: {d.hint}"
    result: dict[str, Any] = {
        "ruleId": d.code,
        "level": _LEVEL[d.severity],
        "message": {"text": text},
        "locations": [_location(d.span.file if d.span is not None else report.file, d)],
    }
    if d.code in index:
        result["ruleIndex"] = index[d.code]
    return result


def to_sarif(reports: Iterable[ValidationReport], *, version: str | None = None) -> dict[str, Any]:
    """A SARIF 2.1.0 log of ``reports`` (one run, every diagnostic in report order).

    Args:
        reports: the validation reports, in the order the files were given.
        version: the tool's version (r2op's when None).
    """
    import r2op

    descriptors = rules()
    index = {d["id"]: i for i, d in enumerate(descriptors)}
    given: Sequence[ValidationReport] = list(reports)
    results = [_result(r, d, index) for r in given for d in r.diagnostics]
    tool_version = version or r2op.__version__
    return {
        "$schema": SARIF_SCHEMA,
        "version": SARIF_VERSION,
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "r2op",
                        "version": tool_version,
                        "semanticVersion": tool_version,
                        "rules": descriptors,
                    }
                },
                "originalUriBaseIds": {SRCROOT: {"uri": Path.cwd().as_uri() + "/"}},
                "columnKind": "unicodeCodePoints",
                "invocations": [{"executionSuccessful": True}],  # findings are not failures
                "results": results,
            }
        ],
    }
