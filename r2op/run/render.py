"""Rich output of ``r2op run`` (the final summary table) and ``r2op inspect``."""

from __future__ import annotations

from typing import TYPE_CHECKING

from rich.markup import escape
from rich.table import Table

if TYPE_CHECKING:
    from rich.console import RenderableType

    from r2op.run.log_reader import RunLog
    from r2op.run.runner import RunResult


def run_table(result: RunResult) -> Table:
    """Per subtask: status, planning time and its split into goal sampling, search,
    densification and timing [s, wall], robot time, worst measured path-stack violation.

    The title gives the wall time of planning and of execution (with its checks and logging)
    and how much faster than real time execution ran.
    """
    execution = result.execution_seconds
    speed = result.robot_seconds / execution if execution > 0 else 0.0
    factor = f"{speed:.0f}" if speed >= 10 else f"{speed:.1f}"
    table = Table(
        title=f"run: {result.status} — {result.robot_seconds:.1f} s of robot time: planning "
        f"{result.planning_seconds:.1f} s, execution {execution:.1f} s ({factor}× real time)",
        title_justify="left",
    )
    for column in (
        "#",
        "subtask",
        "status",
        "planning \\[s]",
        "goals/search/dens./timing \\[s]",
        "executed \\[s]",
        "worst measured \\[mm, mrad]",
        "message",
    ):
        table.add_column(
            column, justify="left" if column in ("subtask", "status", "message") else "right"
        )
    colours = {"ok": "green", "violated": "yellow", "skipped": "dim"}
    for r in result.records:
        colour = colours.get(r.status, "red")
        table.add_row(
            str(r.index + 1),
            r.name,
            f"[{colour}]{r.status}[/]",
            f"{r.plan_seconds:.2f}" if r.status != "skipped" else "",
            (
                f"{r.planning.goals:.2f}/{r.planning.search:.2f}/"
                f"{r.planning.densification:.2f}/{r.planning.timing:.2f}"
                if r.status != "skipped" and r.plan_seconds > 0
                else ""
            ),
            f"{r.executed_seconds:.1f}" if r.status != "skipped" else "",
            f"{r.worst_position * 1e3:.2f}, {r.worst_orientation * 1e3:.2f}"
            if r.status not in ("skipped", "planning_failed")
            else "",
            escape(r.message or ""),
        )
    return table


_STATUS_STYLE = {
    "ok": "green",
    "violated": "yellow",
    "fault": "red",
    "error": "red",
    "interrupted": "yellow",
}


def render_summary(log: RunLog, *, worst: int = 10) -> RenderableType:
    """A rich renderable of :func:`read_log`'s summary (for ``r2op inspect``)."""
    from rich.console import Group
    from rich.table import Table
    from rich.text import Text

    run = log.run
    head = Text()
    head.append(f"{log.path.name}", style="bold")
    head.append(
        f"  operation {run.get('operation') or '?'} · robot {run.get('robot') or '?'} · "
        f"seed {run.get('seed') or '?'} · r2op {run.get('r2op_version') or '?'} · "
        f"started {run.get('start_time') or '?'}\n"
    )
    head.append(
        f"{log.message_count} messages, {log.end_time - log.start_time:.3f} s of simulation"
    )
    if not log.complete:
        head.append(f"\nincomplete file (no footer): {log.problem or 'truncated'}", style="yellow")
    if log.stop is not None:
        status = str(log.stop["status"])
        head.append(f"\nstopped: {log.stop['message']} ", style=_STATUS_STYLE.get(status, ""))
        head.append(f"[{status}]", style=_STATUS_STYLE.get(status, ""))
    parts: list[RenderableType] = [head]

    subtasks = Table(title="subtasks", title_justify="left")
    for column in ("#", "subtask", "status", "start [s]", "duration [s]", "message"):
        subtasks.add_column(column)
    for o in log.subtasks:
        duration = "—" if o.duration is None else f"{o.duration:.3f}"
        subtasks.add_row(
            str(o.index),
            o.name,
            Text(o.status, style=_STATUS_STYLE.get(o.status, "")),
            f"{o.start:.3f}",
            duration,
            o.message,
        )
    parts.append(subtasks)

    if log.faults:
        table = Table(title="faults", title_justify="left")
        for column in ("time [s]", "subtask", "kind", "message"):
            table.add_column(column)
        for f in log.faults:
            table.add_row(
                f"{f['time']:.3f}", f["subtask"], Text(f["kind"], style="red"), f["message"]
            )
        parts.append(table)
    if log.worst:
        table = Table(title="worst constraint errors", title_justify="left")
        for column in ("constraint", "error", "tolerance", "subtask", "time [s]"):
            table.add_column(column)
        for v in log.worst[:worst]:
            over = v.tolerance is not None and abs(v.value) > v.tolerance
            tolerance = "—" if v.tolerance is None else f"{v.tolerance:.4g} {v.unit}"
            table.add_row(
                v.constraint,
                Text(f"{v.value:.4g} {v.unit}", style="red" if over else ""),
                tolerance,
                v.subtask,
                f"{v.time:.3f}",
            )
        parts.append(table)
    if log.attachments:
        table = Table(title="attachments", title_justify="left")
        for column in ("name", "media type", "bytes"):
            table.add_column(column)
        for a in log.attachments:
            table.add_row(a.name, a.media_type, str(len(a.data)))
        parts.append(table)
    return Group(*parts)
