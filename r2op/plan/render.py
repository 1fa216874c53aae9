"""Rich output of ``r2op plan``: a progress display while planning, a summary table after."""

from __future__ import annotations

from types import TracebackType

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from r2op.compile.compiler import CompiledSubtask
from r2op.plan.operation import OperationPlan, SubtaskPlan


class PlanProgress:
    """Subtask n of N, what is being planned, elapsed time (on ``console``, transient)."""

    def __init__(self, console: Console, total: int) -> None:
        self._progress = Progress(
            TextColumn("[bold]planning[/]"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.description}"),
            TimeElapsedColumn(),
            console=console,
            transient=True,
        )
        self._task = self._progress.add_task("", total=total)

    def __enter__(self) -> PlanProgress:
        self._progress.start()
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        self._progress.stop()

    def update(self, subtask: CompiledSubtask, result: SubtaskPlan | None) -> None:
        """Called before (``result`` None) and after each subtask is planned."""
        if result is None:
            self._progress.update(self._task, description=subtask.name)
        else:
            self._progress.update(self._task, completed=subtask.index + 1)


def plan_table(plan: OperationPlan) -> Table:
    """Per subtask: outcome, time, tree states, projections, path length, duration and the
    worst path-stack violation over the sampled trajectory."""
    table = Table(title=f"plan of {plan.name}", title_justify="left")
    for column in (
        "#",
        "subtask",
        "outcome",
        "time [s]",
        "states",
        "projections",
        "path",
        "duration [s]",
        "worst [mm, mrad]",
    ):
        table.add_column(column, justify="left" if column in ("subtask", "outcome") else "right")
    for s in plan.subtasks:
        stats = [r.stats for r in s.segments]
        outcome = {"ok": "[green]ok[/]", "failed": "[red]failed[/]"}.get(s.outcome, s.outcome)
        if not stats:
            table.add_row(str(s.index + 1), s.name, outcome, f"{s.seconds:.2f}", "", "", "", "", "")
            continue
        position, orientation = s.worst_violation
        table.add_row(
            str(s.index + 1),
            s.name,
            outcome,
            f"{s.seconds:.2f}",
            str(sum(x.tree_states for x in stats)),
            str(sum(x.projections for x in stats)),
            f"{sum(x.path_length for x in stats):.2f}",
            f"{sum(x.duration for x in stats):.1f}",
            f"{position * 1e3:.2f}, {orientation * 1e3:.2f}",
        )
    return table
