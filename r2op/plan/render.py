"""Rich output of ``r2op plan``: the summary table of an operation's plans."""

from __future__ import annotations

from rich.table import Table

from r2op.plan.operation import OperationPlan, SubtaskPlan


def _split(s: SubtaskPlan) -> str:
    """``goals/search/densification/timing`` [s] of a planned subtask."""
    t = s.time_split
    return f"{t.goals:.2f}/{t.search:.2f}/{t.densification:.2f}/{t.timing:.2f}"


def plan_table(plan: OperationPlan) -> Table:
    """Per subtask: outcome, wall time [s] and its split into goal sampling, search,
    densification and timing, path length, duration and the worst path-stack violation over
    the sampled trajectory (tree sizes and projections are in the plan file)."""
    table = Table(title=f"plan of {plan.name}", title_justify="left")
    for column in (
        "#",
        "subtask",
        "outcome",
        "time \\[s]",
        "goals/search/dens./timing \\[s]",
        "path",
        "duration \\[s]",
        "worst \\[mm, mrad]",
    ):
        table.add_column(column, justify="left" if column in ("subtask", "outcome") else "right")
    for s in plan.subtasks:
        stats = [r.stats for r in s.segments]
        outcome = {"ok": "[green]ok[/]", "failed": "[red]failed[/]"}.get(s.outcome, s.outcome)
        if not stats:
            table.add_row(str(s.index + 1), s.name, outcome, f"{s.seconds:.2f}", "", "", "", "")
            continue
        position, orientation = s.worst_violation
        table.add_row(
            str(s.index + 1),
            s.name,
            outcome,
            f"{s.seconds:.2f}",
            _split(s),
            f"{sum(x.path_length for x in stats):.2f}",
            f"{sum(x.duration for x in stats):.1f}",
            f"{position * 1e3:.2f}, {orientation * 1e3:.2f}",
        )
    return table
