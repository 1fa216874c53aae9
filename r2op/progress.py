"""A transient progress display for commands that go through an operation subtask by
subtask (``r2op plan``, ``r2op run``): subtask n of N, what is happening, elapsed time."""

from __future__ import annotations

from types import TracebackType

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn


class SubtaskProgress:
    """``with SubtaskProgress(console, total, "planning") as p: p.show(...); p.done(n)``."""

    def __init__(self, console: Console, total: int, verb: str) -> None:
        self._progress = Progress(
            TextColumn(f"[bold]{verb}[/]"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.description}"),
            TimeElapsedColumn(),
            console=console,
            transient=True,
        )
        self._task = self._progress.add_task("", total=total)

    def __enter__(self) -> SubtaskProgress:
        self._progress.start()
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        self._progress.stop()

    def show(self, description: str) -> None:
        """What is happening now."""
        self._progress.update(self._task, description=description)

    def done(self, count: int) -> None:
        """``count`` subtasks are finished."""
        self._progress.update(self._task, completed=count)
