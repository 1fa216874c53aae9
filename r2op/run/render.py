"""Rich output of ``r2op run``: the final summary table."""

from __future__ import annotations

from rich.markup import escape
from rich.table import Table

from r2op.run.runner import RunResult


def run_table(result: RunResult) -> Table:
    """Per subtask: status, planning time, robot time, worst measured path-stack violation.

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
        "executed \\[s]",
        "worst measured \\[mm, mrad]",
        "message",
    ):
        table.add_column(
            column, justify="left" if column in ("subtask", "status", "message") else "right"
        )
    colours = {"ok": "green", "skipped": "dim"}
    for r in result.records:
        colour = colours.get(r.status, "red")
        table.add_row(
            str(r.index + 1),
            r.name,
            f"[{colour}]{r.status}[/]",
            f"{r.plan_seconds:.2f}" if r.status != "skipped" else "",
            f"{r.executed_seconds:.1f}" if r.status != "skipped" else "",
            f"{r.worst_position * 1e3:.2f}, {r.worst_orientation * 1e3:.2f}"
            if r.status not in ("skipped", "planning_failed")
            else "",
            escape(r.message or ""),
        )
    return table
