"""The :class:`~r2op.view.model.ViewScene` of an operation and of its plan.

An operation is shown with its plan: subtask after subtask, each subtask's trajectories
back to back on one clock (an action that moves nothing takes no time), the world state
carried across as :class:`~r2op.plan.operation.SubtaskPlanner` carries it when planning
(a ``grasp`` attaches the object where the hand holds it, a ``release`` leaves it). A plan
that failed ends at the failed subtask, which is shown at its start with its volumes and
the planner's message. A plan file (``r2op plan -o``) is read back into the same
:class:`PlannedSubtask` records (:func:`planned_of_file`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from r2op.errors import R2opError
from r2op.view.model import FloatArray, Note, SubtaskSpan, Trace, ViewScene
from r2op.view.notes import named_frames, notes_of
from r2op.view.poses import SAMPLE_RATE, Piece, timeline_of_states
from r2op.view.shapes import bodies_of
from r2op.view.volumes import acm_changes, key_frames, subtask_volumes

if TYPE_CHECKING:
    from r2op.compile.compiler import CompiledOperation
    from r2op.diagnostics import Diagnostic
    from r2op.language.load import LoadResult
    from r2op.plan.operation import OperationPlan
    from r2op.plan.trajectory import Trajectory
    from r2op.robot.model import Robot


@dataclass(frozen=True)
class PlannedSubtask:
    """What the view needs of one subtask's plan.

    Attributes:
        index: the subtask's position in the operation.
        name: its name.
        outcome: ``ok``, ``failed`` or ``skipped``.
        trajectories: its segments' trajectories, in order (none for most actions).
        message: why it failed.
        hint: what to change, when the planner can tell.
    """

    index: int
    name: str
    outcome: str
    trajectories: tuple[Trajectory, ...]
    message: str | None = None
    hint: str | None = None


class PlanFileError(R2opError):
    """A plan file that cannot be shown: not JSON, not a plan, or not of this operation."""


def planned_of(plan: OperationPlan) -> tuple[PlannedSubtask, ...]:
    """The records of a plan made in this process."""
    return tuple(
        PlannedSubtask(
            s.index,
            s.name,
            s.outcome,
            tuple(r.trajectory for r in s.segments if r.trajectory is not None),
            s.message,
            s.hint,
        )
        for s in plan.subtasks
    )


def planned_of_file(
    data: Mapping[str, Any], compiled: CompiledOperation
) -> tuple[PlannedSubtask, ...]:
    """The records of a plan file's data (:func:`r2op.plan.operation.plan_data`), checked
    against the operation it was made from.

    Raises:
        PlanFileError: it is not a plan, or its subtasks are not the operation's.
    """
    from r2op.plan.trajectory import Trajectory, TrajectoryError

    if not isinstance(data, Mapping) or not isinstance(data.get("subtasks"), list):
        raise PlanFileError("it is not a plan file: no `subtasks` list")
    if data.get("operation") != compiled.name:
        raise PlanFileError(
            f"it is a plan of {data.get('operation')!r}, not of the operation {compiled.name!r}"
        )
    names = {s.index: s.name for s in compiled.subtasks}
    out = []
    for entry in data["subtasks"]:
        try:
            index, name = int(entry["index"]), str(entry["name"])
            trajectories = tuple(
                Trajectory.from_dict(segment["trajectory"])
                for segment in entry["segments"]
                if segment.get("trajectory") is not None
            )
            outcome = str(entry["outcome"])
        except (KeyError, TypeError, ValueError, TrajectoryError) as error:
            raise PlanFileError(f"a subtask of the plan cannot be read: {error}") from error
        if names.get(index) != name:
            raise PlanFileError(f"its subtask {index + 1} is {name!r}, the operation's is not")
        hint = next((s.get("hint") for s in entry["segments"] if s.get("hint")), None)
        out.append(PlannedSubtask(index, name, outcome, trajectories, entry.get("message"), hint))
    return tuple(out)


def _samples(trajectory: Trajectory) -> tuple[FloatArray, FloatArray]:
    """Times [s] from the trajectory's start at :data:`SAMPLE_RATE`, its end included,
    and the configurations there."""
    duration = trajectory.duration
    times = np.append(np.arange(0.0, duration, 1.0 / SAMPLE_RATE), duration)
    return times, trajectory.samples(times)


def _tips(robot: Robot) -> tuple[str, ...]:
    return tuple(dict.fromkeys(e.tip for e in robot.description.end_effectors.values()))


def traces_of(
    timeline_frames: Sequence[str], poses: FloatArray, tips: Iterable[str]
) -> tuple[Trace, ...]:
    """The path of each tip's origin over every sample (world points [m])."""
    slot = {name: k for k, name in enumerate(timeline_frames)}
    return tuple(Trace(tip, poses[:, slot[tip], :3, 3].copy()) for tip in tips if tip in slot)


def operation_scene(
    compiled: CompiledOperation,
    load: LoadResult,
    robot: Robot,
    planned: Sequence[PlannedSubtask],
    diagnostics: Iterable[Diagnostic] = (),
    *,
    kind: str = "operation",
) -> ViewScene:
    """The scene of ``compiled`` with its plan ``planned`` (possibly partial, or empty: the
    start state alone) and ``diagnostics`` (``validate``'s), for ``kind`` ``operation`` or
    ``plan``."""
    from r2op.plan.operation import SubtaskPlanner
    from r2op.run.runner import scene_entities
    from r2op.scene.world import initial_state

    folder = Path(compiled.file).resolve().parent
    planner = SubtaskPlanner(compiled, robot)
    state = initial_state(robot, compiled.operation, load.objects())
    missing: list[str] = []
    by_index = {p.index: p for p in planned}
    first = min(by_index, default=0)
    if first > 0 and by_index[first].trajectories:  # a plan made with --from
        state = state.with_q(np.array(by_index[first].trajectories[0].q[0]))
        missing.append(
            f"the plan starts at subtask {first + 1} (--from): objects are drawn as the "
            "operation's start places them"
        )
    bodies = bodies_of(e.message(0.0) for e in scene_entities(robot, state, folder))
    pieces = [Piece(np.zeros(1), state.q[None], state)]
    spans: list[SubtaskSpan] = []
    failures: list[Note] = []
    clock = 0.0
    for subtask in compiled.subtasks:
        record = by_index.get(subtask.index)
        if record is None:
            continue
        start = clock
        for trajectory in record.trajectories:
            times, qs = _samples(trajectory)
            pieces.append(Piece(clock + times, qs, state))
            clock += trajectory.duration
            state = state.with_q(qs[-1])
        root = None if subtask.root is None else subtask.root.root
        spans.append(
            SubtaskSpan(
                subtask.index,
                subtask.name,
                subtask.kind,
                record.outcome,
                start,
                clock,
                root,
                record.message or "",
            )
        )
        if record.outcome == "failed":
            span = subtask.span
            where = f"{span}: " if span is not None else ""
            text = f"{where}subtask {subtask.name!r} could not be planned: {record.message or ''}"
            failures.append(Note("error", "P201", text, record.hint, ()))
            break
        if record.outcome == "ok":
            state = planner.apply(subtask, state, state.q)
    timeline = timeline_of_states(robot, pieces)
    known = set(timeline.frames)
    failures = [
        Note(n.severity, n.code, n.text, n.hint, named_frames(f"{n.text} {n.hint or ''}", known))
        for n in failures
    ]
    data = compiled.to_data()
    volumes, unknown = subtask_volumes(data, spans, timeline, folder)
    tips = _tips(robot)
    return ViewScene(
        title=f"{compiled.name} ({compiled.file})",
        kind="plan" if kind == "plan" else "operation",
        robot=robot.name,
        root_link=robot.description.base,
        bodies=bodies,
        timeline=timeline,
        subtasks=tuple(spans),
        volumes=tuple(volumes),
        acm=acm_changes(data),
        key_frames=tuple(dict.fromkeys((*tips, *key_frames(data)))),
        notes=(*notes_of(diagnostics, known), *failures),
        traces=traces_of(timeline.frames, timeline.poses, tips),
        missing=(*missing, *unknown),
    )
