"""An operation kept on view: validated, compiled, planned and drawn again after each edit.

:meth:`OperationSession.update` reads the file as it is now. When it has errors, the scene
drawn before is kept and shows the new diagnostics (linked to its frames); otherwise the
operation is planned again (:class:`~r2op.view.planning.IncrementalPlanner`: only what the
edit changed) and drawn anew.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING

from r2op.view.model import ViewScene
from r2op.view.notes import notes_of
from r2op.view.operation import operation_scene, planned_of
from r2op.view.planning import IncrementalPlanner

if TYPE_CHECKING:
    from r2op.check.validate import ValidationReport
    from r2op.diagnostics import Diagnostic
    from r2op.plan.operation import SubtaskPlan
    from r2op.robot.model import Robot


@dataclass(frozen=True)
class Update:
    """What one :meth:`OperationSession.update` found.

    Attributes:
        scene: the scene to show (the previous one with the new diagnostics when the file
            has errors; ``None`` when it has errors and nothing was drawn before).
        report: the validator's report of the file.
        diagnostics: every diagnostic found (validation and compilation).
        compiled: whether the operation compiled.
        planned: the subtasks planned anew.
        reused: the subtasks whose previous plan was kept.
        failure: the subtask that could not be planned, if one could not.
        files: the files the operation was read from (itself, its scene file).
    """

    scene: ViewScene | None
    report: ValidationReport | None
    diagnostics: tuple[Diagnostic, ...]
    compiled: bool
    planned: tuple[str, ...] = ()
    reused: tuple[str, ...] = ()
    failure: SubtaskPlan | None = None
    files: tuple[Path, ...] = ()


@dataclass
class OperationSession:
    """One operation file on view (see the module docstring).

    Attributes:
        path: the operation file.
        allow_outside: allow scene, mesh and robot paths outside its folder.
        seed: one planner seed for every subtask instead of the operation's.
    """

    path: Path
    allow_outside: bool = False
    seed: int | None = None
    _planner: IncrementalPlanner = field(init=False, repr=False)
    _robots: dict[Path, Robot] = field(default_factory=dict, init=False, repr=False)
    _last: ViewScene | None = field(default=None, init=False, repr=False)

    def __post_init__(self) -> None:
        self._planner = IncrementalPlanner(self.seed)

    def update(self) -> Update:
        """Validate, compile, plan and draw the file as it is now."""
        from r2op.compile.compiler import compile_file
        from r2op.robot.model import Robot

        result = compile_file(self.path, allow_outside=self.allow_outside)
        report = result.report
        files = [self.path]
        if report is not None and report.load.scene_source is not None:
            files.append(Path(report.load.scene_source.file))
        if result.compiled is None or report is None:
            scene = self._last
            if scene is not None:
                scene = replace(scene, notes=notes_of(result.diagnostics, scene.timeline.frames))
            return Update(scene, report, result.diagnostics, False, files=tuple(files))
        compiled = result.compiled
        robot = self._robots.get(compiled.robot.path)
        if robot is None or robot.description != compiled.robot.description:
            robot = self._robots[compiled.robot.path] = Robot(compiled.robot)
        plan = self._planner.plan(compiled, report.load, robot)
        scene = operation_scene(compiled, report.load, robot, planned_of(plan), result.diagnostics)
        self._last = scene
        return Update(
            scene,
            report,
            result.diagnostics,
            True,
            tuple(self._planner.planned),
            tuple(self._planner.reused),
            plan.failure,
            tuple(files),
        )
