"""The ``r2op`` command line: parse arguments, call the API, render, map to exit codes.

Exit codes are decided here, from the registry (:class:`r2op.codes.ExitCode`, ``RUN_EXITS``).
"""

from __future__ import annotations

import dataclasses
import enum
import gc
import json
import os
import signal
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, NoReturn

import typer
from rich.console import Console
from rich.markup import escape

from r2op.codes import NOTHING_LEFT, RUN_EXITS, SUBTASK_NOT_PLANNED, ExitCode
from r2op.errors import R2opError

if TYPE_CHECKING:
    from r2op.check.validate import ValidationReport
    from r2op.compile.compiler import CompiledOperation, CompiledSubtask
    from r2op.diagnostics import Span
    from r2op.language.load import LoadResult
    from r2op.plan.operation import SubtaskPlan
    from r2op.progress import SubtaskProgress


app = typer.Typer(
    name="r2op",
    help="Specify, validate, compile, plan and run constrained operations for Robonaut 2.",
    no_args_is_help=True,
    add_completion=True,  # --install-completion, --show-completion (docs/cli.md)
    pretty_exceptions_enable=False,
)
robot_app = typer.Typer(
    help="Inspect robot models and generate their collision data.", no_args_is_help=True
)
app.add_typer(robot_app, name="robot")


def _print_version(value: bool) -> None:
    if value:
        import r2op

        console.print(f"r2op {r2op.__version__}")
        raise typer.Exit()


@dataclass
class _Invocation:
    """What the global options chose for this invocation (set by :func:`_options`).

    Attributes:
        quiet: ``-q``: only errors and the results (files written, output asked for).
        verbose: ``-v``: also per-subtask progress lines, timings and the files used.
        stdin_taken: ``-`` (standard input) was already given as an operation.
    """

    quiet: bool = False
    verbose: bool = False
    stdin_taken: bool = False


_state = _Invocation()


@app.callback()
def _options(
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_print_version, is_eager=True, help="Print the version."
        ),
    ] = False,
    quiet: Annotated[
        bool,
        typer.Option(
            "-q", "--quiet", help="Only errors and the results: no progress, summaries or notes."
        ),
    ] = False,
    verbose: Annotated[
        bool,
        typer.Option(
            "-v", "--verbose", help="Also per-subtask progress lines, timings and the files used."
        ),
    ] = False,
) -> None:
    """Specify, validate, compile, plan and run constrained operations for Robonaut 2."""
    global _state
    if quiet and verbose:
        errors.print("[bold red]error:[/] -q/--quiet and -v/--verbose exclude each other")
        _exit(ExitCode.USAGE)
    _state = _Invocation(quiet=quiet, verbose=verbose)


def _note(message: str) -> None:
    """An informational line on standard error (``wrote FILE``, ``run log: ...``), left out
    with ``-q``; ``message`` is rich markup."""
    if not _state.quiet:
        errors.print(message, soft_wrap=True)


def _detail(message: str) -> None:
    """A line on standard error only with ``-v``; ``message`` is rich markup."""
    if _state.verbose:
        errors.print(message, soft_wrap=True)


console = Console(highlight=False)
errors = Console(stderr=True, highlight=False, soft_wrap=True)


def _show_diagnostics(report: ValidationReport) -> None:
    """A report's diagnostics on stderr (``full`` on a terminal, else ``concise``); with
    ``-q`` only its errors."""
    from r2op.check.render import render
    from r2op.diagnostics import Severity

    shown = tuple(d for d in report.diagnostics if not _state.quiet or d.severity is Severity.ERROR)
    if shown:
        render(
            [dataclasses.replace(report, diagnostics=shown)],
            "full" if errors.is_terminal else "concise",
            errors,
        )


def _print_json(data: object) -> None:
    """A command's ``--format json`` output on stdout (indented, UTF-8 as it is)."""
    console.file.write(json.dumps(data, indent=2, ensure_ascii=False) + "\n")


def _exit(code: ExitCode) -> NoReturn:
    raise typer.Exit(int(code))


@contextmanager
def _user_errors(kind: type[R2opError] = R2opError) -> Iterator[None]:
    """Turn r2op's runtime errors of ``kind`` into a one-line message and the usage exit
    code."""
    try:
        yield
    except kind as error:
        errors.print(f"[bold red]error:[/] {escape(str(error))}")
        _exit(ExitCode.USAGE)


SIGTERM_MESSAGE = "terminated (SIGTERM)"
"""What a SIGTERM's :class:`KeyboardInterrupt` says (:func:`_sigterm_interrupts`)."""


@contextmanager
def _sigterm_interrupts() -> Iterator[list[int]]:
    """SIGTERM as Ctrl-C while inside: the first raises :class:`KeyboardInterrupt`
    (:data:`SIGTERM_MESSAGE`) and is appended to the yielded list, later ones are ignored (so that
    what it stops can close its log or children); the previous handler is restored after."""
    terminated: list[int] = []

    def stop(signum: int, frame: object) -> None:
        terminated.append(signum)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        raise KeyboardInterrupt(SIGTERM_MESSAGE)

    previous = signal.signal(signal.SIGTERM, stop)
    try:
        yield terminated
    finally:
        signal.signal(signal.SIGTERM, previous)


def _readable_or_exit(path: Path, what: str = "file", *, stdin: bool = True) -> None:
    """Exit with a usage error when input ``path`` is not a readable regular file (a
    missing file, a folder, a device or FIFO, whose reading would hang or never end).

    With ``stdin``, an operation (``what`` is ``file``) given as ``-`` is read from standard
    input, once per command."""
    from r2op.language.load import STDIN
    from r2op.language.paths import file_problem

    if stdin and what == "file" and path == STDIN:
        if _state.stdin_taken:
            errors.print("[bold red]error:[/] `-` (standard input) can be given only once")
            _exit(ExitCode.USAGE)
        _state.stdin_taken = True
        if sys.stdin is not None and sys.stdin.isatty():
            _note("reading the operation from standard input (end it with Ctrl-D)")
        return
    problem = file_problem(path)
    if problem is not None:
        message = f"no such {what}: {path}" if problem == "does not exist" else f"{path} {problem}"
        errors.print(f"[bold red]error:[/] {escape(message)}")
        _exit(ExitCode.USAGE)


def _writable_or_exit(path: Path | None) -> None:
    """Exit with a usage error, before any work, when output ``path`` cannot be written."""
    from r2op.outputs import OutputError, check_output

    if path is not None:
        with _user_errors(OutputError):
            check_output(path)


def _write_or_exit(path: Path, text: str) -> None:
    """Write a finished result to ``path``; when that fails, say where it was kept and exit
    with the I/O error code."""
    from r2op.outputs import OutputError, write_or_keep

    try:
        write_or_keep(path, text)
    except OutputError as error:
        errors.print(f"[bold red]error:[/] {escape(str(error))}")
        _exit(ExitCode.IO_ERROR)
    _note(f"wrote {escape(str(path))}")


def _complete_robot(incomplete: str) -> list[str]:
    """Shell completion of a robot argument: the robots on the search path."""
    from r2op.robot.folder import available_robots

    return [name for name in available_robots() if name.startswith(incomplete)]


RobotArg = Annotated[
    str,
    typer.Argument(
        help="Robot name (a folder under robots/) or path.", autocompletion=_complete_robot
    ),
]


class Format(enum.StrEnum):
    """Output formats of diagnostics."""

    full = "full"
    concise = "concise"
    json = "json"
    github = "github"
    sarif = "sarif"


@app.command()
def validate(
    files: Annotated[list[Path], typer.Argument(help="Operation files.", show_default=False)],
    output: Annotated[
        Format | None,
        typer.Option(
            "--format", help="full (default on a terminal) or concise, json, github, sarif."
        ),
    ] = None,
    strict: Annotated[bool, typer.Option(help="Warnings fail the check too.")] = False,
    allow_outside: Annotated[
        bool, typer.Option(help="Allow scene, mesh and robot paths outside the operation's folder.")
    ] = False,
) -> None:
    """Check operations before anything moves: every problem, located, with a hint."""
    from r2op.check.render import render
    from r2op.check.validate import validate_files
    from r2op.language.load import STDIN, STDIN_NAME
    from r2op.language.paths import file_problem

    readable, unreadable = [], []  # every file given is checked; the unreadable ones last
    for file in files:
        problem = None if file == STDIN else file_problem(file)
        if problem is None:
            _readable_or_exit(file)  # (`-`: standard input, once)
            readable.append(file)
        else:
            missing = problem == "does not exist"
            unreadable.append(f"no such file: {file}" if missing else f"{file} {problem}")
    if not readable:
        for message in unreadable:
            errors.print(f"[bold red]error:[/] {escape(message)}")
        _exit(ExitCode.USAGE)
    reports = validate_files(readable, allow_outside=allow_outside)
    chosen = output or (Format.full if console.is_terminal else Format.concise)
    if chosen is Format.sarif:
        from r2op.sarif import to_sarif

        _print_json(to_sarif(reports))
    elif not (_state.quiet and chosen is Format.full and not any(r.diagnostics for r in reports)):
        # (-q, nothing found: full's "All checks passed" is left out)
        render(reports, chosen.value, console if chosen is Format.full else None)
    for report in reports:
        found = f"robot {report.robot.name} ({report.robot.path})" if report.robot else "no robot"
        name = STDIN_NAME if Path(report.file) == STDIN else report.file
        _detail(f"checked {escape(name)}: {escape(found)}, {len(report.diagnostics)} found")
    if unreadable:
        console.file.flush()  # the others' diagnostics first, then what could not be read
    for message in unreadable:
        errors.print(f"[bold red]error:[/] {escape(message)}")
    failed = any(r.has_errors or (strict and r.has_warnings) for r in reports)
    _exit(ExitCode.USAGE if unreadable else ExitCode.INVALID if failed else ExitCode.OK)


class CompiledFormat(enum.StrEnum):
    """Output formats of ``r2op compile``."""

    yaml = "yaml"
    json = "json"
    table = "table"


@app.command("compile")
def compile_(
    file: Annotated[Path, typer.Argument(help="The operation file.", show_default=False)],
    out: Annotated[
        Path | None, typer.Option("-o", "--output", help="Write the compiled operation here.")
    ] = None,
    output: Annotated[
        CompiledFormat | None,
        typer.Option("--format", help="yaml or json (default: table on a terminal, else yaml)."),
    ] = None,
    allow_outside: Annotated[
        bool, typer.Option(help="Allow scene, mesh and robot paths outside the operation's folder.")
    ] = False,
) -> None:
    """Sort each subtask's constraints into ordered stacks: the planner's input."""
    from r2op.compile.output import render_compiled, to_json, to_yaml

    _writable_or_exit(out)
    compiled, _ = _compiled_or_exit(file, allow_outside)
    if output is CompiledFormat.table and out is not None:
        errors.print("[bold red]error:[/] --format table is for a terminal; -o writes yaml or json")
        _exit(ExitCode.USAGE)
    chosen = output or (
        CompiledFormat.table if console.is_terminal and out is None else CompiledFormat.yaml
    )
    if chosen is CompiledFormat.table:
        console.print(render_compiled(compiled))
        return
    text = to_json(compiled) if chosen is CompiledFormat.json else to_yaml(compiled)
    if out is None:
        console.file.write(text)
    else:
        _write_or_exit(out, text)
    _LEAVE_UNFREED.append(True)  # nothing is left to do but free the operation


def _compiled_or_exit(file: Path, allow_outside: bool) -> tuple[CompiledOperation, LoadResult]:
    """Validate and compile ``file`` and print its diagnostics; exit 2 when it does not
    exist, 1 when it has errors (with ``-q`` only errors are shown). ``-`` reads standard
    input: the operation is called ``<stdin>``, its folder is the current one."""
    from dataclasses import replace

    from r2op.check.validate import ValidationReport
    from r2op.compile.compiler import compile_file
    from r2op.language.load import STDIN, STDIN_NAME

    _readable_or_exit(file)
    result = compile_file(file, allow_outside=allow_outside)
    name = STDIN_NAME if file == STDIN else None
    if result.report is not None:
        report = result.report
        kept = ValidationReport(name or report.file, result.diagnostics, report.load, report.robot)
        _show_diagnostics(kept)
    if result.compiled is None or result.report is None:
        _exit(ExitCode.INVALID)
    compiled = result.compiled if name is None else replace(result.compiled, file=name)
    load = result.report.load
    _detail(f"robot {escape(compiled.robot.name)} from {escape(str(compiled.robot.path))}")
    if load.scene_source is not None:
        _detail(f"scene {escape(load.scene_source.file)}")
    return compiled, load


def _check_names(compiled: CompiledOperation, first: str | None, last: str | None) -> None:
    """Exit with a usage error for an unknown ``--from``/``--until`` or a reversed pair."""
    known = [s.name for s in compiled.subtasks]
    names = (first, last)
    for name in names:
        if name is not None and name not in known:
            from r2op.errors import did_you_mean

            close = did_you_mean(name, known, quote='"')
            hint = f" — {close}" if close else f"; subtasks: {', '.join(known)}"
            errors.print(f'[bold red]error:[/] no subtask "{name}"{hint}')
            _exit(ExitCode.USAGE)
    if first is not None and last is not None and known.index(first) > known.index(last):
        errors.print(f'[bold red]error:[/] --from "{first}" comes after --until "{last}"')
        _exit(ExitCode.USAGE)


def _complete_subtask(ctx: typer.Context, incomplete: str) -> list[str]:
    """Shell completion of a subtask option: the subtask names of the operation file on the
    command line (none while it cannot be read). The file is the context's argument, else
    the first YAML file among the words the shell sent (``COMP_WORDS`` from bash, typer's
    ``_TYPER_COMPLETE_ARGS`` from the others): an option still waiting for its value leaves
    the context without its arguments."""
    import os
    import shlex

    from r2op.language.source import read_yaml

    given = ctx.params.get("file")
    raw = os.environ.get("_TYPER_COMPLETE_ARGS") or os.environ.get("COMP_WORDS") or ""
    try:
        words = shlex.split(raw)
    except ValueError:  # an open quote
        words = raw.split()
    files = [given] if isinstance(given, Path) else []
    files += [Path(w) for w in words if w.endswith((".yaml", ".yml"))]
    file = next((f for f in files if f.is_file()), None)
    if file is None:
        return []
    tree = read_yaml(file).tree
    subtasks = tree.to_data().get("subtasks") if tree is not None else None
    names = [s.get("name") for s in subtasks or [] if isinstance(s, dict)]
    return [n for n in names if isinstance(n, str) and n.startswith(incomplete)]


FromOption = Annotated[
    str | None,
    typer.Option("--from", help="Start at this subtask.", autocompletion=_complete_subtask),
]
UntilOption = Annotated[
    str | None,
    typer.Option("--until", help="Stop after this subtask.", autocompletion=_complete_subtask),
]
SeedOption = Annotated[
    int | None, typer.Option(help="One planner seed for every subtask (default: the file's).")
]


class DataFormat(enum.StrEnum):
    """The file formats of ``plan --export-trajectory`` (:mod:`r2op.plan.export`) and of
    ``sweep -o`` (:mod:`r2op.sweep.rows`)."""

    json = "json"
    csv = "csv"


@app.command()
def plan(
    file: Annotated[Path, typer.Argument(help="The operation file.", show_default=False)],
    out: Annotated[
        Path | None, typer.Option("-o", "--output", help="Write the plan (JSON) here.")
    ] = None,
    seed: SeedOption = None,
    first: FromOption = None,
    last: UntilOption = None,
    allow_outside: Annotated[bool, typer.Option(help="Allow files outside its folder.")] = False,
    timing: Annotated[
        bool,
        typer.Option(
            help="Record planning times in the plan file (--no-timing: byte-identical output)."
        ),
    ] = True,
    export: Annotated[
        Path | None,
        typer.Option(
            "--export-trajectory",
            help="Write the trajectories here, per subtask: ROS JointTrajectory-shaped "
            "joints and MultiDOFJointTrajectory-shaped base (JSON), or CSV.",
        ),
    ] = None,
    export_format: Annotated[
        DataFormat | None,
        typer.Option("--export-format", help="json (default) or csv: positions per sample."),
    ] = None,
) -> None:
    """Plan every subtask, each from the previous plan's end state; summarise the plans."""
    from r2op.plan.export import export_csv, export_json
    from r2op.plan.operation import plan_json, plan_operation
    from r2op.plan.render import plan_table
    from r2op.robot.collision import CollisionWorldError
    from r2op.robot.model import Robot
    from r2op.tables import WIDE

    _writable_or_exit(out)
    _writable_or_exit(export)
    if export_format is not None and export is None:
        errors.print("[bold red]error:[/] --export-format needs --export-trajectory FILE")
        _exit(ExitCode.USAGE)
    if export is not None and out is not None and export.resolve() == out.resolve():
        errors.print("[bold red]error:[/] --export-trajectory and -o must be different files")
        _exit(ExitCode.USAGE)
    compiled, load = _compiled_or_exit(file, allow_outside)
    _check_names(compiled, first, last)
    with _user_errors():
        robot = Robot(compiled.robot)  # the robot folder the operation was validated against
    with _progress(len(compiled.subtasks), "planning") as progress:

        def report(subtask: CompiledSubtask, planned: SubtaskPlan | None) -> None:
            if planned is None:
                progress.show(subtask.name)
                progress.line(subtask.index + 1, f"{subtask.name}: planning")
            else:
                progress.done(subtask.index + 1)
                progress.line(subtask.index + 1, f"{subtask.name}: {_planned_words(planned)}")

        with _user_errors(CollisionWorldError):  # a mesh coal's loader refuses
            planned = plan_operation(
                compiled,
                load,
                robot,
                seed=seed,
                first=first,
                last=last,
                progress=report,
            )
    if not _state.quiet:
        console.print(plan_table(planned, compact=console.width < WIDE))
    if out is not None:
        _write_or_exit(out, plan_json(planned, timing=timing))
    if export is not None:  # the subtasks planned so far, even when one failed
        exporter = export_csv if export_format is DataFormat.csv else export_json
        _write_or_exit(export, exporter(planned, robot))
    if planned.failure is not None:
        _planning_failed(compiled, planned.failure)


def _report_planning_failure(
    failure: SubtaskPlan, span: Span | None = None, then: str = ""
) -> None:
    """Report a subtask that could not be planned (P201, the planner's hint), at its line
    when ``span`` is given; ``then`` ends the message."""
    where = f"{span.file}:{span.line}:{span.column}: " if span is not None else ""
    errors.print(
        f"{escape(where)}[bold red]error\\[{SUBTASK_NOT_PLANNED}][/] subtask {failure.name!r} "
        f"could not be planned: {escape(failure.message or '')}{escape(then)}",
        soft_wrap=True,
    )
    if failure.hint is not None:
        errors.print(f"  [bold]hint:[/] {escape(failure.hint)}", soft_wrap=True)


def _planning_failed(compiled: CompiledOperation, failure: SubtaskPlan, then: str = "") -> NoReturn:
    """Report a subtask that could not be planned at its line and exit with the
    planning-failure code; ``then`` ends the message."""
    _report_planning_failure(failure, compiled.subtasks[failure.index].span, then)
    _exit(ExitCode.PLANNING_FAILED)


def _progress(total: int, verb: str) -> SubtaskProgress:
    """The progress display of ``plan``, ``run`` and ``where`` on standard error: none
    with ``-q``, permanent lines too with ``-v``."""
    from r2op.progress import SubtaskProgress

    return SubtaskProgress(errors, total, verb, quiet=_state.quiet, verbose=_state.verbose)


def _planned_words(planned: SubtaskPlan) -> str:
    """``ok, 0.02 s (goals 0.00 s, search 0.01 s, ...)``: a plan's outcome and wall time."""
    split = planned.time_split
    parts = ", ".join(f"{k} {v:.2f} s" for k, v in split.as_dict().items())
    return f"{planned.outcome}, {planned.seconds:.2f} s ({parts})"


class SummaryFormat(enum.StrEnum):
    """Formats of the summaries of ``r2op run``, ``r2op inspect`` and ``r2op where``."""

    table = "table"
    json = "json"


SummaryFormatOption = Annotated[
    SummaryFormat,
    typer.Option("--format", help="table, or json on standard output (keys: docs/cli.md)."),
]


class ViolationChoice(enum.StrEnum):
    """What a path constraint exceeded on the measured samples does (``RunOptions``)."""

    stop_held = "stop-held"
    stop = "stop"
    warn = "warn"


def _write_stop(operation: str, status: str, message: str) -> None:
    """``run --format json`` when no subtask ran: the status and why, no log, no subtasks."""
    from r2op.run.render import JSON_VERSION

    data = {
        "version": JSON_VERSION,
        "operation": operation,
        "status": status,
        "message": message,
        "log": None,
        "subtasks": [],
    }
    _print_json(data)


@app.command()
def run(
    file: Annotated[Path, typer.Argument(help="The operation file.", show_default=False)],
    log: Annotated[Path, typer.Option(help="The MCAP run log to write.")] = Path("run.mcap"),
    seed: SeedOption = None,
    first: FromOption = None,
    last: UntilOption = None,
    resume: Annotated[
        Path | None, typer.Option(help="Continue after the last completed subtask of this log.")
    ] = None,
    realtime: Annotated[bool, typer.Option(help="Pace execution at the robot's speed.")] = False,
    allow_outside: Annotated[bool, typer.Option(help="Allow files outside its folder.")] = False,
    force: Annotated[
        bool, typer.Option(help="Resume even when the operation changed since the log.")
    ] = False,
    on_violation: Annotated[
        ViolationChoice,
        typer.Option(
            help="A path constraint exceeded on the measured samples: stop-held stops for "
            "fixed links and ARGOS and warns for the others, stop stops for any, warn goes on."
        ),
    ] = ViolationChoice.stop_held,
    output: SummaryFormatOption = SummaryFormat.table,
) -> None:
    """Plan and execute every subtask on the simulated R2, each from the measured state."""
    from r2op.language.load import STDIN
    from r2op.robot.collision import CollisionWorldError
    from r2op.robot.model import Robot
    from r2op.run.log import LogWriteError
    from r2op.run.render import run_data, run_table
    from r2op.run.runner import NothingLeftError, ResumeError, Runner, RunOptions
    from r2op.tables import WIDE

    _writable_or_exit(log)
    compiled, load = _compiled_or_exit(file, allow_outside)
    _check_names(compiled, first, last)
    if resume is not None:
        _readable_or_exit(resume, "run log")
    if resume is not None and resume.resolve() == log.resolve():
        errors.print("[bold red]error:[/] --resume and --log must be different files")
        _exit(ExitCode.USAGE)
    with _user_errors():
        robot = Robot(compiled.robot)  # the robot folder the operation was validated against
    options = RunOptions(
        seed=seed,
        first=first,
        last=last,
        realtime=realtime,
        force=force,
        on_violation=on_violation.value,
    )
    with _progress(len(compiled.subtasks), "running") as progress:

        def report(subtask: CompiledSubtask, phase: str) -> None:
            if phase == "done":
                progress.done(subtask.index + 1)
            else:
                progress.show(f"{subtask.name}: {phase}")
            progress.line(subtask.index + 1, f"{subtask.name}: {phase}")

        with _user_errors(CollisionWorldError):  # a mesh coal's loader refuses
            runner = Runner(compiled, load, robot, options, log=log, progress=report)
        with _sigterm_interrupts() as terminated:  # stop the robot, close the log
            try:
                outcome = runner.run(resume=resume)
            except NothingLeftError as nothing:
                errors.print(escape(str(nothing)))
                if output is SummaryFormat.json:
                    _write_stop(compiled.name, NOTHING_LEFT, str(nothing))
                _exit(ExitCode.OK)
            except ResumeError as error:
                errors.print(f"[bold red]error:[/] {escape(str(error))}")
                _exit(ExitCode.USAGE)
            except LogWriteError as error:  # the log could not even be created
                errors.print(f"[bold red]error:[/] cannot write {log}: {error.strerror or error}")
                _exit(ExitCode.IO_ERROR)
            except KeyboardInterrupt as interrupt:  # before the run and its log got going
                why = str(interrupt) or "interrupted (Ctrl-C)"
                errors.print(f"[bold red]stopped:[/] {escape(why)} before the first subtask")
                if output is SummaryFormat.json:
                    _write_stop(compiled.name, "interrupted", f"{why} before the first subtask")
                _exit(ExitCode.TERMINATED if terminated else ExitCode.INTERRUPTED)
    if output is SummaryFormat.json:
        _print_json(run_data(outcome, compiled))
    elif not _state.quiet:
        console.print(run_table(outcome, compact=console.width < WIDE))
    _note(f"run log: {escape(str(log))} (r2op inspect {escape(str(log))})")
    for record in outcome.records:
        if record.status == "violated":
            _note(
                f"[bold yellow]warning:[/] subtask {record.name!r}: {escape(record.message or '')}"
            )
    if outcome.status == "ok":
        return
    done = outcome.last_completed
    again = "".join(
        f" {flag} {value}"
        for flag, value in (("--seed", seed), ("--until", last))
        if value is not None
    ) + (" --allow-outside" if allow_outside else "")
    resume_with = f"r2op run {file} --resume {log} --log NEW.mcap{again}"
    if file == STDIN:
        resume_with += " (with the operation on standard input again)"
    errors.print(f"[bold red]stopped:[/] {escape(outcome.message or '')}")
    planner_hint = next((r.hint for r in outcome.records if r.hint), None)
    if planner_hint is not None:
        errors.print(f"  [bold]hint:[/] {escape(planner_hint)}", soft_wrap=True)
    if done is not None:
        errors.print(f"completed up to {done.name!r}; to continue: {resume_with}")
    if terminated and outcome.status == "interrupted":
        _exit(ExitCode.TERMINATED)
    _exit(RUN_EXITS[outcome.status].exit)


@app.command()
def inspect(
    log: Annotated[Path, typer.Argument(help="An MCAP run log.", show_default=False)],
    output: SummaryFormatOption = SummaryFormat.table,
) -> None:
    """What a run log says: what ran, per-subtask outcome and timings, faults, violations."""
    from r2op.run.log_reader import read_log
    from r2op.run.render import log_data, render_summary

    _readable_or_exit(log, stdin=False)
    try:
        summary = read_log(log)
    except Exception as error:  # a file that is not an MCAP log at all
        errors.print(f"[bold red]error:[/] {log} is not a readable r2op run log: {error}")
        _exit(ExitCode.USAGE)
    if "r2op.run" not in summary.metadata:  # every r2op log starts with it, even a killed one
        why = f" ({summary.problem})" if summary.problem else ""
        errors.print(
            f"[bold red]error:[/] {escape(str(log))} is not an r2op run log: it has no "
            f"r2op.run metadata{escape(why)}"
        )
        _exit(ExitCode.USAGE)
    if output is SummaryFormat.json:
        _print_json(log_data(summary))
    elif _state.verbose:  # every constraint's worst error, and the messages per topic
        console.print(render_summary(summary, worst=len(summary.worst), topics=True))
    else:
        console.print(render_summary(summary))


@app.command()
def where(
    file: Annotated[Path, typer.Argument(help="The operation file.", show_default=False)],
    subtask: Annotated[
        str | None,
        typer.Option(
            help="At the start of this subtask (default: the first).",
            autocompletion=_complete_subtask,
        ),
    ] = None,
    seed: SeedOption = None,
    allow_outside: Annotated[bool, typer.Option(help="Allow files outside its folder.")] = False,
    output: SummaryFormatOption = SummaryFormat.table,
) -> None:
    """World positions and orientations of the robot's key frames and the scene's frames at
    a subtask's start (a later subtask's: where the plan of the earlier ones ends)."""
    from r2op.plan.where import heading, where_data, where_tables
    from r2op.plan.where import where as where_at
    from r2op.robot.collision import CollisionWorldError
    from r2op.robot.model import Robot
    from r2op.tables import WIDE

    compiled, load = _compiled_or_exit(file, allow_outside)
    _check_names(compiled, subtask, None)
    with _user_errors():
        robot = Robot(compiled.robot)
    index = compiled.subtask(subtask).index if subtask is not None else 0
    with _progress(index, "planning the subtasks before it") as progress:

        def report(earlier: CompiledSubtask, planned: SubtaskPlan | None) -> None:
            if planned is None:
                progress.show(earlier.name)
                progress.line(earlier.index + 1, f"{earlier.name}: planning")
            else:
                progress.done(earlier.index + 1)
                progress.line(earlier.index + 1, f"{earlier.name}: {_planned_words(planned)}")

        with _user_errors(CollisionWorldError):
            result = where_at(compiled, load, robot, subtask, seed=seed, progress=report)
    if result.failure is not None:
        why = f"; so where subtask {result.subtask.name!r} starts is not known"
        _planning_failed(compiled, result.failure, why)
    if output is SummaryFormat.json:
        data = where_data(compiled, result)
        _print_json(data)
        return
    console.print(escape(heading(compiled, result)))
    for part in where_tables(result, compact=console.width < WIDE):
        console.print(part)


class HideChoice(enum.StrEnum):
    """What ``r2op view --hide`` leaves out of the drawing (:data:`r2op.view.server.HIDEABLE`)."""

    robot = "robot"
    scene = "scene"
    volumes = "volumes"


@app.command()
def view(
    file: Annotated[
        Path,
        typer.Argument(
            help="An operation, a plan file (r2op plan -o) or a run log (.mcap).",
            show_default=False,
        ),
    ],
    port: Annotated[
        int, typer.Option(min=0, max=65535, help="The port to serve on (0: any free one).")
    ] = 8080,
    browser: Annotated[bool, typer.Option(help="Open the view in a web browser.")] = True,
    watch: Annotated[
        bool, typer.Option(help="Validate and re-plan the operation each time it is saved.")
    ] = False,
    operation: Annotated[
        Path | None,
        typer.Option(
            help="A plan file's operation (default: the one of its name found beside it)."
        ),
    ] = None,
    hide: Annotated[
        list[HideChoice] | None,
        typer.Option(help="Leave out of the drawing: robot, scene or volumes (repeatable)."),
    ] = None,
    at: Annotated[
        float | None, typer.Option("--time", help="Open at this time of the timeline [s].")
    ] = None,
    seed: SeedOption = None,
    allow_outside: Annotated[bool, typer.Option(help="Allow files outside its folder.")] = False,
) -> None:
    """A 3D view in the browser of an operation (planned), a plan or a run: the robot, the
    scene, each subtask's constraint volumes, a timeline to scrub, and the diagnostics."""
    import threading
    import time
    import webbrowser

    from r2op.check.validate import ValidationReport
    from r2op.robot.collision import CollisionWorldError
    from r2op.view.inputs import InputError, input_kind, operation_of_plan, read_plan_file
    from r2op.view.log import LogInputError, log_scene
    from r2op.view.model import ViewScene
    from r2op.view.operation import PlanFileError, operation_scene, planned_of_file
    from r2op.view.session import OperationSession, Update

    began = time.perf_counter()
    _readable_or_exit(file, stdin=False)
    try:
        kind = input_kind(file)
    except OSError as error:
        errors.print(f"[bold red]error:[/] cannot read {escape(str(file))}: {error.strerror}")
        _exit(ExitCode.USAGE)
    usage = None
    if watch and kind != "operation":
        what = "run log" if kind == "log" else "plan file"
        usage = f"--watch follows an operation file; {file} is a {what}"
    elif operation is not None and kind != "plan":
        usage = "--operation is for a plan file"
    elif seed is not None and kind != "operation":
        usage = "--seed plans an operation; a plan file or run log is shown as it is"
    if usage is not None:
        errors.print(f"[bold red]error:[/] {escape(usage)}")
        _exit(ExitCode.USAGE)
    session: OperationSession | None = None

    def shown(update: Update) -> None:
        """Print an update's diagnostics and what was planned."""
        if update.report is not None:
            report = update.report
            _show_diagnostics(
                ValidationReport(report.file, update.diagnostics, report.load, report.robot)
            )
        if update.failure is not None:
            _report_planning_failure(update.failure)
        if update.compiled:
            kept = f"; kept {', '.join(update.reused)}" if update.reused else ""
            _detail(f"planned {', '.join(update.planned) or 'nothing'}{escape(kept)}")

    scene: ViewScene
    if kind == "log":
        with _user_errors(LogInputError):
            scene = log_scene(file)
    elif kind == "plan":
        with _user_errors(InputError):
            data, name = read_plan_file(file)
            if operation is None:
                operation = operation_of_plan(file, name)
                _note(f"the operation of {escape(str(file))}: {escape(str(operation))}")
        assert operation is not None
        compiled, load = _compiled_or_exit(operation, allow_outside)
        from r2op.robot.model import Robot

        with _user_errors():
            robot = Robot(compiled.robot)
        with _user_errors(PlanFileError):
            planned = planned_of_file(data, compiled)
        with _user_errors(CollisionWorldError):
            scene = operation_scene(compiled, load, robot, planned, kind="plan")
    else:
        session = OperationSession(file, allow_outside, seed)
        with _user_errors(CollisionWorldError):
            update = session.update()
        shown(update)
        if update.scene is None:
            _exit(ExitCode.INVALID)
        scene = update.scene
        files = list(update.files) or [file]
    from r2op.view.server import View

    try:
        shown_view = View(port, {h.value for h in hide or ()})
    except OSError as error:
        errors.print(f"[bold red]error:[/] cannot serve on port {port}: {error.strerror or error}")
        _exit(ExitCode.USAGE)
    shown_view.show(scene)
    if at is not None:
        shown_view.seek(at)
    url = f"http://localhost:{shown_view.port}"
    _detail(f"opened in {time.perf_counter() - began:.2f} s")
    stop = threading.Event()

    def changed() -> None:
        """Show the operation again after a save (``--watch``)."""
        assert session is not None
        try:
            update = session.update()
            files[:] = update.files or [file]
            _note(
                f"{escape(str(file))} changed: validated" + (", planned" if update.compiled else "")
            )
            shown(update)
            if update.scene is not None:
                shown_view.show(update.scene, frame_camera=False)
        except Exception as error:  # a mesh coal refuses, a bug: the view and watch stay up
            errors.print(
                f"[bold red]error:[/] {escape(type(error).__name__)}: {escape(str(error))}"
            )

    try:
        with _sigterm_interrupts():  # from the URL on, a SIGTERM stops the view cleanly
            console.print(f"r2op view: {url} (Ctrl-C stops it)", soft_wrap=True)
            if browser:
                webbrowser.open(url)
            if session is not None and watch:
                from r2op.view.watch import watch as watch_files

                threading.Thread(
                    target=watch_files, args=(lambda: files, changed, stop), daemon=True
                ).start()
            while not stop.wait(3600):
                pass
    except KeyboardInterrupt:
        pass
    finally:
        stop.set()
        shown_view.stop()


@robot_app.command("show")
def robot_show(robot: RobotArg) -> None:
    """Show a robot: link tree, groups, end effectors, poses, limits and counts."""
    from r2op.robot.folder import RobotFolder
    from r2op.robot.render import render_robot

    with _user_errors():
        folder = RobotFolder.read(robot)
    console.print(render_robot(folder))


class FramesFormat(enum.StrEnum):
    """Output formats of ``r2op robot frames``."""

    table = "table"
    json = "json"


@robot_app.command("frames")
def robot_frames(
    robot: RobotArg,
    pose: Annotated[
        str | None, typer.Option(help="Named pose at which to give world positions.")
    ] = None,
    output: Annotated[FramesFormat, typer.Option("--format", help="Output format.")] = (
        FramesFormat.table
    ),
) -> None:
    """List every frame with its parent, the joint that places it and its depth."""
    from r2op.robot.folder import RobotFolder
    from r2op.robot.render import frame_rows, render_frames
    from r2op.tables import WIDE

    with _user_errors():
        folder = RobotFolder.read(robot)
        positions = _frame_positions(robot, pose) if pose is not None else None
    rows = frame_rows(folder, positions)
    if output is FramesFormat.json:
        _print_json(rows)
    else:
        console.print(render_frames(rows, pose, compact=console.width < WIDE))


def _frame_positions(robot: str, pose: str) -> dict[str, tuple[float, float, float]]:
    from r2op.robot.kinematics import Kinematics
    from r2op.robot.model import Robot

    model = Robot.load(robot)
    kin = Kinematics(model)
    kin.update(model.configuration(pose=pose))
    return {
        name: tuple(float(v) for v in kin.pose(name)[:3, 3])  # type: ignore[misc]
        for name in model.frame_names
    }


@robot_app.command("gen-acm")
def robot_gen_acm(
    robot: RobotArg,
    samples: Annotated[int, typer.Option(min=100, help="Random configurations to sample.")] = (
        100_000
    ),
    seed: Annotated[int, typer.Option(help="Seed of the sampler.")] = 0,
) -> None:
    """Generate the disabled collision pairs and write them into robot.yaml.

    Pairs are disabled when adjacent, never in collision over SAMPLES random configurations,
    or always in collision; entries marked 'user' are kept.
    """
    from rich.progress import Progress

    from r2op.robot.disabled_pairs import generate_disabled_pairs, write_disabled_pairs
    from r2op.robot.model import Robot

    with _user_errors():
        model = Robot.load(robot)
    with Progress(console=errors, transient=True, disable=_state.quiet) as progress:
        task = progress.add_task("sampling", total=samples)
        advance: Callable[[int], None] = lambda n: progress.update(task, completed=n)  # noqa: E731
        pairs = generate_disabled_pairs(model, samples, seed=seed, progress=advance)
    path = model.folder.path / "robot.yaml"
    write_disabled_pairs(path, pairs, samples=samples, seed=seed)
    counts: dict[str, int] = {}
    for pair in pairs:
        counts[pair.reason] = counts.get(pair.reason, 0) + 1
    summary = ", ".join(f"{n} {reason}" for reason, n in sorted(counts.items()))
    if not _state.quiet:
        console.print(f"wrote {len(pairs)} disabled pairs ({summary}) to {path}")


class MeshChoice(enum.StrEnum):
    """How an imported mesh is checked (``r2op robot import --mesh``)."""

    convex = "convex"
    bvh = "bvh"


@robot_app.command("import")
def robot_import(
    urdf: Annotated[Path, typer.Argument(help="The robot's URDF.", show_default=False)],
    out: Annotated[
        Path, typer.Option("-o", "--output", help="The robot folder to create.", show_default=False)
    ],
    srdf: Annotated[Path | None, typer.Option(help="The robot's MoveIt SRDF.")] = None,
    package_dir: Annotated[
        list[Path] | None,
        typer.Option(help="A folder holding ROS packages, for package:// meshes (repeatable)."),
    ] = None,
    name: Annotated[str | None, typer.Option(help="Robot name (default: the SRDF's).")] = None,
    torso: Annotated[
        str | None, typer.Option(help="The link that roots upper-body motions.")
    ] = None,
    mesh: Annotated[
        MeshChoice, typer.Option(help="Check meshes by their convex hull or their triangles.")
    ] = MeshChoice.convex,
    velocity_scale: Annotated[
        float, typer.Option(min=1e-6, help="Factor on the URDF's velocity limits.")
    ] = 1.0,
    acceleration_ratio: Annotated[
        float,
        typer.Option(min=1e-6, help="Acceleration limits as this many times the velocity [1/s]."),
    ] = 2.0,
    argos_frame: Annotated[
        str | None, typer.Option(help="Hang the robot in an ARGOS gimbal holding this link.")
    ] = None,
    force: Annotated[bool, typer.Option(help="Write into a folder that is not empty.")] = False,
) -> None:
    """Create a robot folder from a URDF (and SRDF): groups, poses, end effectors, collision
    geometry and disabled pairs; the meshes are copied in."""
    from r2op.robot.collision import CollisionWorld
    from r2op.robot.importer import import_robot
    from r2op.robot.model import Robot

    _readable_or_exit(urdf, "URDF")
    if srdf is not None:
        _readable_or_exit(srdf, "SRDF")
    if out.exists() and not out.is_dir():
        errors.print(f"[bold red]error:[/] {escape(str(out))} is not a folder")
        _exit(ExitCode.USAGE)
    if out.is_dir() and any(out.iterdir()) and not force:
        errors.print(
            f"[bold red]error:[/] {escape(str(out))} is not empty\n"
            "  [bold]hint:[/] choose a new folder, or pass --force to write into it"
        )
        _exit(ExitCode.USAGE)
    with _user_errors():
        try:
            report = import_robot(
                urdf,
                srdf,
                out,
                package_dirs=package_dir or (),
                name=name,
                torso=torso,
                mesh=mesh.value,
                velocity_scale=velocity_scale,
                acceleration_ratio=acceleration_ratio,
                argos_frame=argos_frame,
            )
        except OSError as error:
            errors.print(f"[bold red]error:[/] cannot write {escape(str(out))}: {error}")
            _exit(ExitCode.IO_ERROR)
        CollisionWorld(Robot.load(str(out.resolve())))  # it loads, meshes and all
    for warning in [] if _state.quiet else report.warnings:
        errors.print(f"[yellow]warning:[/] {escape(warning)}", soft_wrap=True)
    if _state.quiet:
        return
    shapes = ", ".join(f"{n} {kind}" for kind, n in sorted(report.shapes.items())) or "none"
    console.print(
        f"wrote robot {report.name} to {out}: {report.groups} groups, {report.poses} poses, "
        f"{report.end_effectors} end effectors, collision shapes {shapes} "
        f"({report.meshes} mesh files copied), {report.disabled_pairs} disabled pairs",
        soft_wrap=True,
    )
    if report.disabled_pairs == 0:
        console.print(f"next: r2op robot gen-acm {out} (no disabled pairs yet)")


@robot_app.command("export-srdf")
def robot_export_srdf(
    robot: RobotArg,
    out: Annotated[
        Path, typer.Option("-o", "--output", help="The SRDF file to write.", show_default=False)
    ],
) -> None:
    """Write a robot's groups, poses, end effectors and disabled pairs as a MoveIt SRDF."""
    from r2op.robot.folder import RobotFolder
    from r2op.robot.srdf import export_srdf

    _writable_or_exit(out)
    with _user_errors():
        folder = RobotFolder.read(robot)
    _write_or_exit(out, export_srdf(folder))


import_app = typer.Typer(help="Turn other tools' files into r2op operations.", no_args_is_help=True)
app.add_typer(import_app, name="import")


@import_app.command("robowflex")
def import_robowflex(
    request: Annotated[
        Path,
        typer.Argument(help="A MoveIt MotionPlanRequest in robowflex's YAML.", show_default=False),
    ],
    out: Annotated[
        Path | None, typer.Option("-o", "--output", help="Write the operation here.")
    ] = None,
    robot: Annotated[str, typer.Option(help="The r2op robot (a name or folder).")] = "r2c6",
    urdf: Annotated[
        Path | None,
        typer.Option(help="MoveIt's URDF of the robot: places r2op's root link under its root."),
    ] = None,
) -> None:
    """Turn a MoveIt MotionPlanRequest (robowflex's YAML) into an operation; what cannot be
    translated is a warning naming its field."""
    from r2op.importers.robowflex import import_request

    _readable_or_exit(request, "request file")
    if urdf is not None:
        _readable_or_exit(urdf, "URDF")
    _writable_or_exit(out)
    with _user_errors():  # an unknown robot, a URDF that cannot place its root link
        try:
            result = import_request(request, robot=robot, urdf=urdf)
        except OSError as error:
            errors.print(f"[bold red]error:[/] cannot read {escape(str(request))}: {error}")
            _exit(ExitCode.USAGE)
    _show_diagnostics(result.report())
    if result.text is None:
        _exit(ExitCode.USAGE)
    if out is None:
        console.file.write(result.text)
    else:
        _write_or_exit(out, result.text)


class Engine(enum.StrEnum):
    """Where ``r2op sweep`` runs (:mod:`r2op.sweep.engine`)."""

    local = "local"
    ray = "ray"


@app.command()
def sweep(
    file: Annotated[Path, typer.Argument(help="The operation file.", show_default=False)],
    seeds: Annotated[
        str,
        typer.Option(help="Seeds: 1-1000, 1,5,7, 3, or a mix (one run each).", show_default=False),
    ],
    out: Annotated[
        Path | None,
        typer.Option("-o", "--output", help="Write the rows: .json (with the summary) or .csv."),
    ] = None,
    output: Annotated[
        DataFormat | None, typer.Option("--format", help="json or csv (default: -o's suffix).")
    ] = None,
    jobs: Annotated[
        int | None, typer.Option(min=1, help="Runs at a time (default: the cores; Ray: its CPUs).")
    ] = None,
    engine: Annotated[Engine, typer.Option(help="local (forked processes) or ray.")] = Engine.local,
    address: Annotated[
        str | None, typer.Option(help="The Ray cluster to connect to (default: start one here).")
    ] = None,
    execute: Annotated[
        bool, typer.Option("--run", help="Also execute each plan on the simulated R2.")
    ] = False,
    perturb: Annotated[
        str | None,
        typer.Option(help="Sample per seed: drift, start, grasp (comma-separated; docs/sweep.md)."),
    ] = None,
    allow_outside: Annotated[bool, typer.Option(help="Allow files outside its folder.")] = False,
) -> None:
    """Plan (with --run, also execute) an operation once per seed, each run in a fresh
    process: one row per run, and a summary of success and fault rates and planning times."""
    import os
    import time

    from r2op.sweep import one_blas_thread

    one_blas_thread()  # before numpy is imported
    from r2op.language.load import STDIN
    from r2op.sweep.perturb import PerturbError, parse_perturb
    from r2op.sweep.rows import Row
    from r2op.sweep.seeds import SeedsError, parse_seeds

    _writable_or_exit(out)
    with _user_errors(SeedsError):
        chosen = parse_seeds(seeds)
    with _user_errors(PerturbError):
        kinds = parse_perturb(perturb, run=execute)
    usage = None
    if address is not None and engine is not Engine.ray:
        usage = "--address is for --engine ray"
    elif engine is Engine.ray and file == STDIN:
        usage = "--engine ray reads the operation from a file, not `-`"
    fmt = output
    if fmt is None and out is not None:
        fmt = {".json": DataFormat.json, ".csv": DataFormat.csv}.get(out.suffix.lower())
        if fmt is None:
            usage = f"cannot tell the format of {out}: name it .json or .csv, or give --format"
    if usage is not None:
        errors.print(f"[bold red]error:[/] {escape(usage)}")
        _exit(ExitCode.USAGE)
    compiled, load = _compiled_or_exit(file, allow_outside)
    from r2op.compile.output import fingerprint
    from r2op.robot.collision import CollisionWorldError
    from r2op.robot.model import Robot
    from r2op.sweep import to_csv, to_json
    from r2op.sweep.engine import Collected, SweepError, run_local, run_ray
    from r2op.sweep.progress import sweep_progress
    from r2op.sweep.summary import summarise, summary_tables
    from r2op.sweep.task import SweepSpec, SweepTask

    with _user_errors():
        robot = Robot(compiled.robot)
    spec = SweepSpec(str(file.resolve()), allow_outside, execute, kinds)
    task = SweepTask(spec, compiled, load, robot)
    with _user_errors(CollisionWorldError):
        task.warm_up()  # the robot's collision shapes, built once before the children fork
    usable = getattr(os, "sched_getaffinity", None)  # the cores this process may use (Linux)
    workers = jobs or (len(usable(0)) if usable is not None else os.cpu_count() or 1)
    collected = Collected(len(chosen))  # kept when interrupted
    progress = sweep_progress(errors, len(chosen), quiet=_state.quiet)

    def arrived(row: Row) -> None:
        progress.advance(progress.task_ids[0])
        progress.refresh()

    began = time.perf_counter()
    with _sigterm_interrupts() as terminated:  # stop the children, keep the rows so far
        try:
            with progress, _user_errors(SweepError):
                if engine is Engine.ray:
                    names = [s.name for s in compiled.subtasks]
                    sha256 = fingerprint(compiled, load.objects())
                    run_ray(
                        spec, chosen, names, sha256, jobs=jobs, address=address,
                        on_row=arrived, on_tick=progress.refresh, into=collected,
                    )  # fmt: skip
                else:
                    run_local(task, chosen, workers, arrived, progress.refresh, into=collected)
        except KeyboardInterrupt:
            terminated.append(0)
    wall = time.perf_counter() - began
    rows = collected.rows()
    summary = summarise(compiled.name, rows, run=execute)
    mode = "run" if execute else "plan"
    shown_jobs = jobs or (workers if engine is Engine.local else None)  # Ray: its CPUs
    if not _state.quiet:
        console.print(
            summary_tables(
                summary,
                f"sweep of {compiled.name} ({mode}): {len(rows)} of {len(chosen)} runs, "
                f"{summary.success.count} ok\n{engine.value} engine, "
                f"{f'{shown_jobs} jobs' if shown_jobs else 'a job per cluster CPU'}: "
                f"{wall:.1f} s, {len(rows) / max(wall, 1e-9):.1f} runs/s",
            )
        )
    if out is not None:
        meta = {
            "operation": compiled.name,
            "file": compiled.file,
            "robot": compiled.robot.name,
            "mode": mode,
            "seeds": seeds,
            "perturb": list(kinds),
            "engine": engine.value,
            "jobs": shown_jobs,
            "complete": not terminated,
            "wall": {"seconds": wall, "runs": len(rows)},
        }
        text = to_csv(rows) if fmt is DataFormat.csv else to_json(meta, rows, summary)
        _write_or_exit(out, text)
    if terminated:
        why = SIGTERM_MESSAGE if terminated[0] else "interrupted (Ctrl-C)"
        errors.print(f"[bold red]stopped:[/] {why} after {len(rows)} of {len(chosen)} runs")
        _exit(ExitCode.TERMINATED if terminated[0] else ExitCode.INTERRUPTED)


GC_THRESHOLDS = (50_000, 20, 100)
"""Garbage-collector thresholds of the command line (Python's default: 700, 10, 10). A large
operation is hundreds of thousands of small objects that live until the command ends; the
default collects them over and over: r2op compile of 3,000 motions took 2.4 s, 1.4 s with
these (``benchmarks/compile.py --subtasks 4800``)."""


_LEAVE_UNFREED: list[bool] = []
"""Set by a command that has written all it will: the process then ends without freeing its
objects (:func:`main`). Freeing the ~290,000 located nodes and spans of a 4,800-subtask
operation took 0.15 s of ``r2op compile``'s 2.1 s (mypy ends its runs the same way)."""


def main() -> None:
    """Entry point of the ``r2op`` console script: no traceback reaches the user."""
    gc.set_threshold(*GC_THRESHOLDS)
    _LEAVE_UNFREED.clear()
    try:
        app(prog_name="r2op")  # also as `python -m r2op.cli`: completion uses _R2OP_COMPLETE
    except SystemExit as done:
        if _LEAVE_UNFREED and done.code in (0, None):
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(0)
        raise
    except Exception as error:  # a bug of r2op, not of the operation
        errors.print(
            f"[bold red]internal error:[/] {type(error).__name__}: {error}\n"
            "this is a bug of r2op; please report it with the command and the operation file"
        )
        raise SystemExit(int(ExitCode.INTERNAL)) from None


if __name__ == "__main__":
    main()
