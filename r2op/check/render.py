"""Output formats of validation reports, chosen in one place.

* ``full`` (the default on a terminal), in the style of ruff: ``file:line:col:
  severity[CODE] message``, the source line with a caret under the span, ``help: hint``, and
  a summary line;
* ``concise``: one ``file:line:col: severity[CODE] message`` line per diagnostic;
* ``json``: a list of objects with stable keys (see :func:`to_json`);
* ``github``: GitHub Actions workflow commands (``::error file=…,line=…,col=…,title=CODE::…``).

Only ``full`` uses rich, imported when it is used.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any, Final, Literal, TextIO

from r2op import codes
from r2op.diagnostics import Diagnostic, Severity

if TYPE_CHECKING:
    from rich.console import Console

    from r2op.check.validate import ValidationReport

__all__ = ["FORMATS", "Format", "concise_line", "render", "to_json"]

Format = Literal["full", "concise", "json", "github"]
FORMATS: Final[tuple[str, ...]] = ("full", "concise", "json", "github")

_STYLE = {Severity.ERROR: "bold red", Severity.WARNING: "bold yellow", Severity.INFO: "bold cyan"}
_GITHUB = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.INFO: "notice"}
_TAB = "\u2192"  # a tab in a quoted source line, shown as → so that the caret stays under it


def _names() -> dict[str, str]:
    from r2op.check.rules import RULES

    internal = codes.INTERNAL_ERROR
    return {**{r.code: r.name for r in RULES}, internal: codes.NAMES[internal]}


def _where(report: ValidationReport, d: Diagnostic) -> str:
    return str(d.span) if d.span is not None else report.file


def concise_line(report: ValidationReport, d: Diagnostic) -> str:
    """``file:line:col: severity[CODE] message``."""
    return f"{_where(report, d)}: {d.severity.value}[{d.code}] {d.message}"


def to_json(reports: Iterable[ValidationReport]) -> list[dict[str, Any]]:
    """Every diagnostic as a plain object, in report order, then sorted within each report.

    Keys: ``file``, ``line``, ``column``, ``end_line``, ``end_column`` (1-based; null without
    a place), ``severity``, ``code``, ``name`` (the rule's name, or null), ``message``,
    ``hint``.
    """
    names = _names()
    out = []
    for report in reports:
        for d in report.diagnostics:
            span = d.span
            out.append(
                {
                    "file": span.file if span is not None else report.file,
                    "line": span.line if span is not None else None,
                    "column": span.column if span is not None else None,
                    "end_line": span.end_line if span is not None else None,
                    "end_column": span.end_column if span is not None else None,
                    "severity": d.severity.value,
                    "code": d.code,
                    "name": names.get(d.code),
                    "message": d.message,
                    "hint": d.hint,
                }
            )
    return out


def _escape_data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _escape_property(text: str) -> str:
    return _escape_data(text).replace(":", "%3A").replace(",", "%2C")


def _github_line(report: ValidationReport, d: Diagnostic) -> str:
    props = [f"file={_escape_property(d.span.file if d.span else report.file)}"]
    if d.span is not None:
        props += [
            f"line={d.span.line}",
            f"col={d.span.column}",
            f"endLine={d.span.end_line}",
            f"endColumn={d.span.end_column}",
        ]
    props.append(f"title={_escape_property(d.code)}")
    message = d.message if d.hint is None else f"{d.message}\nhelp: {d.hint}"
    return f"::{_GITHUB[d.severity]} {','.join(props)}::{_escape_data(message)}"


def _write(console: Console | TextIO | None, lines: Sequence[str]) -> None:
    if not lines:
        return
    if console is None:
        sys.stdout.write("\n".join(lines) + "\n")
    elif hasattr(console, "print") and hasattr(console, "width"):  # a rich Console
        for line in lines:
            console.print(line, markup=False, highlight=False, soft_wrap=True)
    else:
        console.write("\n".join(lines) + "\n")


def _full(reports: Sequence[ValidationReport], console: Console | None) -> None:
    from rich.console import Console
    from rich.text import Text

    out = console if console is not None else Console(highlight=False)
    counts = {s: 0 for s in Severity}
    for report in reports:
        sources = {name: text.splitlines() for name, text in report.sources().items()}
        for d in report.diagnostics:
            counts[d.severity] += 1
            head = Text()
            head.append(f"{_where(report, d)}: ", style="bold")
            head.append(f"{d.severity.value}[{d.code}]", style=_STYLE[d.severity])
            head.append(f" {d.message}")
            out.print(head, soft_wrap=True)
            lines = sources.get(d.span.file, []) if d.span is not None else []
            if d.span is not None and 1 <= d.span.line <= len(lines):
                source = lines[d.span.line - 1]
                gutter = str(d.span.line)
                end = d.span.end_column if d.span.end_line == d.span.line else len(source) + 1
                width = max(1, min(end, len(source) + 1) - d.span.column)
                out.print(Text(f"{' ' * len(gutter)} |", style="blue"))
                line = Text(f"{gutter} | ", style="blue")
                line.append(source.replace("\t", _TAB))  # one column each, as spans count
                out.print(line, soft_wrap=True)
                caret = Text(f"{' ' * len(gutter)} | ", style="blue")
                caret.append(" " * (d.span.column - 1) + "^" * width, style=_STYLE[d.severity])
                out.print(caret, soft_wrap=True)
            if d.hint:
                help_line = Text("  help: ", style="bold cyan")
                help_line.append(d.hint)
                out.print(help_line, soft_wrap=True)
            out.print()
    errors, warnings = counts[Severity.ERROR], counts[Severity.WARNING]
    if errors or warnings:
        out.print(
            f"Found {errors} error{'s' * (errors != 1)} and "
            f"{warnings} warning{'s' * (warnings != 1)} in {len(reports)} "
            f"file{'s' * (len(reports) != 1)}."
        )
    else:
        out.print(f"All checks passed ({len(reports)} file{'s' * (len(reports) != 1)}).")


def render(
    reports: Sequence[ValidationReport],
    format: Format | str = "full",
    console: Console | TextIO | None = None,
) -> None:
    """Writes reports in one of :data:`FORMATS`.

    Args:
        reports: The reports, in the order the files were given.
        format: ``full``, ``concise``, ``json`` or ``github``.
        console: A rich Console, or a text stream; standard output when None.

    Raises:
        ValueError: an unknown format.
    """
    if format == "full":
        if console is not None and not hasattr(console, "width"):
            from rich.console import Console as RichConsole

            console = RichConsole(file=console, highlight=False, no_color=True)
        _full(reports, console)  # type: ignore[arg-type]
    elif format == "concise":
        _write(console, [concise_line(r, d) for r in reports for d in r.diagnostics])
    elif format == "json":
        _write(console, [json.dumps(to_json(reports), indent=2)])
    elif format == "github":
        _write(console, [_github_line(r, d) for r in reports for d in r.diagnostics])
    else:
        raise ValueError(f"unknown format {format!r}; choose one of {', '.join(FORMATS)}")
