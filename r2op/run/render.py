"""Rich output of ``r2op run``: progress (subtask n of N, planning / executing, elapsed) and
a final summary table."""

from __future__ import annotations

from types import TracebackType

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from r2op.compile.compiler import CompiledSubtask
from r2op.run.runner import RunResult


class RunProgress:
    """A transient progress display of a run on ``console``."""

    def __init__(self, console: Console, total: int) -> None:
        self._progress = Progress(
            TextColumn("[bold]running[/]"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.description}"),
            TimeElapsedColumn(),
            console=console,
            transient=True,
        )
        self._task = self._progress.add_task("", total=total)

    def __enter__(self) -> RunProgress:
        self._progress.start()
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        self._progress.stop()

    def update(self, subtask: CompiledSubtask, phase: str) -> None:
        """Called as a subtask goes through ``planning``, ``executing``, ``acting``, ``done``."""
        if phase == "done":
            self._progress.update(self._task, completed=subtask.index + 1)
        else:
            self._progress.update(self._task, description=f"{subtask.name}: {phase}")


def run_table(result: RunResult) -> Table:
    """Per subtask: status, planning time, robot time, worst measured path-stack violation."""
    speed = result.robot_seconds / result.wall_seconds if result.wall_seconds > 0 else 0.0
    table = Table(
        title=f"run: {result.status} — {result.robot_seconds:.1f} s of robot time in "
        f"{result.wall_seconds:.1f} s ({speed:.1f}× real time)",
        title_justify="left",
    )
    for column in (
        "#",
        "subtask",
        "status",
        "planning [s]",
        "executed [s]",
        "worst measured [mm, mrad]",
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
            r.message or "",
        )
    return table
