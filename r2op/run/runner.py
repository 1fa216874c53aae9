"""The runner: plan and execute each subtask on a backend, starting from the measured state.

For every subtask the runner reads the backend's state, re-captures fixed links and
``current`` targets there (the robot drifts: ARGOS, leg compliance), re-centres the
workspace, plans (:class:`r2op.plan.operation.SubtaskPlanner`), executes, checks the path
stack on the measured samples, applies the action (grippers, grasps, docking) and goes on.
Everything goes into an MCAP run log (:mod:`r2op.run.log`) that is valid at every moment:
a planning failure, a fault or Ctrl-C closes it with the reason, and ``--resume`` continues
from its last checkpoint.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from r2op.analysis.sequencing import resolve_effector
from r2op.codes import RunStatus
from r2op.compile.compiler import CompiledOperation, CompiledSubtask
from r2op.compile.output import changed_subtasks, fingerprint, subtask_fingerprints, to_json
from r2op.errors import R2opError
from r2op.language import models as spec
from r2op.language.load import LoadResult
from r2op.plan.constraints import bind
from r2op.plan.operation import PlanningTime, SubtaskPlan, SubtaskPlanner, acm_of
from r2op.plan.planner import PlanningOptions
from r2op.plan.resolve import resolve
from r2op.robot.collision import Box, Capsule, Cylinder, Sphere, robot_shape
from r2op.robot.collision import Shape as CollisionShapeType
from r2op.robot.model import Robot
from r2op.robot.visual_urdf import visual_urdf
from r2op.run.backend import Backend, ExecutionResult, Fault
from r2op.run.log import LogWriteError, RunLogWriter
from r2op.run.log_reader import resume_point
from r2op.run.messages import ConstraintError, FrameTree, SceneEntity, Shape, state_objects
from r2op.run.simulator import SimObject, SimulatedR2, SimulationOptions, roll_pitches
from r2op.scene.world import Held, WorldState, collision_shape, pose_matrix

FloatArray = npt.NDArray[np.float64]
RecordStatus = Literal["ok", "violated", "planning_failed", "fault", "skipped"]
ViolationPolicy = Literal["stop-held", "stop", "warn"]


VIOLATION_ALLOWANCE = (1e-3, 1e-3)
"""Measured excess [m, rad] tolerated beyond a path constraint's own volume by default."""


@dataclass(frozen=True)
class RunOptions:
    """Options of a run.

    Attributes:
        seed: one planner seed for every subtask instead of the operation's.
        first: start executing at this subtask (earlier ones are skipped).
        last: stop after this subtask.
        realtime: pace execution at the speed of the robot's clock.
        simulation: options of the simulated R2 (drift, contact, faults).
        log_rate: rate [Hz] at which measured states are logged and checked.
        planner: planner options (time limit and seed come from the operation).
        force: resume from a log of a changed operation (its fingerprints differ), or from
            the last readable checkpoint of a damaged one.
        on_violation: what a path constraint exceeded on the measured samples (by more than
            ``violation_allowance``) does: ``stop-held`` (default) stops the run with a
            ``constraint`` fault when it is a fixed link or a constraint on the frame the
            gimbal holds (ARGOS), and marks the subtask ``violated`` otherwise; ``stop``
            stops for any; ``warn`` marks the subtask ``violated`` and goes on.
        violation_allowance: measured excess tolerated beyond each constraint's own volume
            and tolerance (position [m], orientation [rad]): the simulator's sensing and
            compliance, not the constraint's margin.
    """

    seed: int | None = None
    first: str | None = None
    last: str | None = None
    realtime: bool = False
    simulation: SimulationOptions = field(default_factory=SimulationOptions)
    log_rate: float = 50.0
    planner: PlanningOptions = field(default_factory=PlanningOptions)
    force: bool = False
    on_violation: ViolationPolicy = "stop-held"
    violation_allowance: tuple[float, float] = VIOLATION_ALLOWANCE


@dataclass(frozen=True)
class Exceeded:
    """A path constraint exceeded on the measured samples of an execution.

    Attributes:
        constraint: its name (``fixed r2/left_leg/gripper/tip``, ``argos``, ...).
        value: the worst excess beyond its volume or tolerance [m or rad].
        unit: ``m`` (position) or ``rad`` (orientation).
        time: when the excess first passed the allowance [s].
        held: a fixed link, or a constraint on the frame the gimbal holds (ARGOS).
        q: the measured configuration then.
    """

    constraint: str
    value: float
    unit: str
    time: float
    held: bool
    q: FloatArray

    def __str__(self) -> str:
        shown = self.value * 1e3
        unit = "mm" if self.unit == "m" else "mrad"
        kind = "position" if self.unit == "m" else "orientation"
        return f"{self.constraint} {kind} exceeded by {shown:.2f} {unit} (measured)"

    def fault(self, subtask: str) -> Fault:
        """The ``constraint`` fault that stops a run for it."""
        return Fault("constraint", str(self), self.time, subtask, value=self.value, q=self.q)


@dataclass(frozen=True)
class SubtaskRecord:
    """What happened to one subtask.

    Attributes:
        index: position in the operation.
        name: the subtask.
        kind: ``motion`` or ``action``.
        status: ``ok``, ``violated`` (completed, a path constraint exceeded on the measured
            samples: see :attr:`RunOptions.on_violation`), ``planning_failed``, ``fault`` or
            ``skipped``.
        plan_seconds: wall time planning it [s].
        executed_seconds: robot time executing it [s].
        execution_wall_seconds: wall time from the end of its planning to its end [s]:
            execution, checks, actions and logging.
        worst_position: worst path-stack position violation on the measured samples [m].
        worst_orientation: the same for orientation [rad].
        message: why it failed, or which path constraints it exceeded.
        planning: where the planning time went (goal sampling, search, densification,
            timing).
        hint: what the user could change, for a planning failure the planner could explain.
        fault: the fault that stopped it (status ``fault``).
    """

    index: int
    name: str
    kind: str
    status: RecordStatus
    plan_seconds: float = 0.0
    executed_seconds: float = 0.0
    worst_position: float = 0.0
    worst_orientation: float = 0.0
    message: str | None = None
    execution_wall_seconds: float = 0.0
    planning: PlanningTime = field(default_factory=PlanningTime)
    hint: str | None = None
    fault: Fault | None = None


@dataclass(frozen=True)
class RunResult:
    """The outcome of a run.

    Attributes:
        status: ``ok``, ``planning_failed``, ``fault``, ``interrupted``, ``io_error`` (the
            log could not be written, a full disk for one: what was written still reads and
            resumes) or ``error`` (a bug of r2op, reported with the log closed).
        records: one per subtask, in order.
        log: the run log written, if any.
        wall_seconds: wall time of the whole run [s].
        robot_seconds: robot time it covered [s].
        message: why it stopped, when it did not complete.
        start_fault: the fault of closing the start gripper, if it faulted.
    """

    status: RunStatus
    records: tuple[SubtaskRecord, ...]
    log: Path | None
    wall_seconds: float
    robot_seconds: float
    message: str | None = None
    start_fault: Fault | None = None

    @property
    def faults(self) -> tuple[Fault, ...]:
        """Every fault of the run, in order: the start's, then the subtasks'."""
        start = () if self.start_fault is None else (self.start_fault,)
        return start + tuple(r.fault for r in self.records if r.fault is not None)

    @property
    def planning_seconds(self) -> float:
        """Wall time spent planning [s]."""
        return sum(r.plan_seconds for r in self.records)

    @property
    def execution_seconds(self) -> float:
        """Wall time spent executing, checking, acting and logging [s] (no planning)."""
        return sum(r.execution_wall_seconds for r in self.records)

    @property
    def last_completed(self) -> SubtaskRecord | None:
        """The last subtask that completed (``ok`` or ``violated``: its checkpoint is logged)."""
        done = [r for r in self.records if r.status in ("ok", "violated")]
        return done[-1] if done else None


Progress = Callable[[CompiledSubtask, str], None]
"""Called with a subtask and a phase: ``planning``, ``executing``, ``acting`` or ``done``."""


def sim_objects(state: WorldState, start_grasp: str | None = None) -> list[SimObject]:
    """The simulator's objects: handrails (any object with a ``grasp`` frame and no waypoint
    sets) are fixed, the others movable, graspable where their waypoint sets make contact.

    ``start_grasp`` is what ``start.attach.to`` names (an object, or one of its frames): the
    robot starts holding it there, so it is a grasp frame too (the object's origin is called
    ``origin``), and an object without waypoint sets is then fixed, a handrail.
    """
    start: tuple[str, str, FloatArray] | None = None  # (object, grasp name, frame in it)
    if start_grasp is not None and start_grasp.partition("/")[0] in state.objects:  # not world
        start_object, start_frame = state.split(start_grasp)
        start = (start_object, start_frame or "origin", state.frame_in_object(start_grasp))
    objects = []
    for name, obj in state.objects.items():
        pose = np.array(state.poses[name]) if name in state.poses else np.eye(4)
        grasps = {start[1]: start[2]} if start is not None and start[0] == name else {}
        if ("grasp" in obj.frames or grasps) and not obj.movable:
            if "grasp" in obj.frames:
                grasps["grasp"] = pose_matrix(obj.frames["grasp"])
            objects.append(SimObject(name, pose, grasps, True))
            continue
        for set_name, waypoints in obj.waypoints.items():
            for waypoint in waypoints.sequence:
                if waypoint.contact:
                    frame = state.frame_in_object(waypoint.base_frame(name))
                    target = waypoint.target
                    local = pose_matrix(target) if isinstance(target, spec.Pose) else np.eye(4)
                    grasps[set_name] = frame @ local
                    break
        objects.append(SimObject(name, pose, grasps, False))
    return objects


_OBJECT_COLOUR = (0.55, 0.55, 0.55, 1.0)
_ROBOT_COLOUR = (0.6, 0.7, 0.9, 0.6)


def _drawn(shape: CollisionShapeType, colour: tuple[float, float, float, float]) -> Shape:
    """A collision shape as a ``/scene`` primitive."""
    if isinstance(shape, Box):
        return Shape("box", tuple(shape.size), shape.pose, colour)
    if isinstance(shape, Sphere):
        return Shape("sphere", (shape.radius,), shape.pose, colour)
    if isinstance(shape, Cylinder):
        return Shape("cylinder", (shape.radius, shape.length), shape.pose, colour)
    if isinstance(shape, Capsule):
        return Shape("capsule", (shape.radius, shape.length), shape.pose, colour)
    return Shape("mesh", (), shape.pose, colour, shape.vertices, shape.triangles)


def scene_entities(robot: Robot, state: WorldState, folder: Path) -> list[SceneEntity]:
    """The scene for ``/scene``: objects' shapes and the robot's collision shapes, each drawn
    from the collision model the planner checks (mesh files relative to ``folder``)."""
    entities = []
    for name, obj in state.objects.items():
        drawn = [_drawn(collision_shape(s, folder), _OBJECT_COLOUR) for s in obj.shapes]
        if drawn:
            entities.append(SceneEntity(name, name, drawn, {"kind": "object"}))
    margin = robot.description.collision_margin
    for link, primitives in robot.description.collision.items():
        shapes = [
            _drawn(robot_shape(p, margin, robot.folder.path), _ROBOT_COLOUR) for p in primitives
        ]
        entities.append(SceneEntity(f"collision:{link}", link, shapes, {"kind": "robot"}))
    return entities


class ResumeError(R2opError):
    """A run log that a run cannot resume from."""


class NothingLeftError(R2opError):
    """A run log whose run completed every subtask asked for: nothing is left to run."""


class Runner:
    """Runs one compiled operation on the simulated R2 (:class:`SimulatedR2`).

    Args:
        compiled: the compiled operation.
        load: the loaded operation (objects, source text).
        robot: the robot model.
        options: run options.
        log: where to write the run log (``None``: no log).
        progress: called as subtasks are planned and executed.
        backend: the robot to run on instead of a :class:`SimulatedR2` built from the
            operation's start (a real robot's interface, or a simulator set up by the
            caller). It is taken as it is: its measured state starts the first subtask, no
            gripper is closed for ``start.attach``, and ``--resume`` only chooses where to
            continue.
    """

    def __init__(
        self,
        compiled: CompiledOperation,
        load: LoadResult,
        robot: Robot,
        options: RunOptions | None = None,
        *,
        log: Path | None = None,
        progress: Progress | None = None,
        backend: Backend | None = None,
    ) -> None:
        self.compiled = compiled
        self.load = load
        self.robot = robot
        self.options = options or RunOptions()
        self.log_path = log
        self.progress = progress
        self.backend = backend
        self.planner = SubtaskPlanner(compiled, robot, self.options.planner, self.options.seed)
        self.tree = FrameTree(robot)
        start = self.planner.initial_state(load)
        self.planner.kin.update(start.q)  # the gimbal is level at the operation's start
        argos = robot.description.argos if self.options.simulation.argos else None
        self._gimbal = None if argos is None else argos.frame
        self._level = self.planner.kin.pose(self._gimbal or robot.description.base)[:3, :3]
        attach = compiled.operation.start.attach
        self._start_grasp = None if attach is None else attach.to
        self._subtask_sha256 = subtask_fingerprints(compiled)
        self._sha256 = fingerprint(compiled, load.objects())

    # ------------------------------------------------------------------------ set-up

    def _simulator(
        self, state: WorldState, checkpoint: dict[str, Any] | None
    ) -> tuple[Backend, Fault | None]:
        """The simulated R2 at the start (or at a checkpoint), and the fault of closing the
        start gripper on its handrail (or, resuming, of re-closing the recorded grips)."""
        options = replace(self.options.simulation, seed=self._seed())
        if checkpoint is None:
            sim = SimulatedR2(self.robot, state.q, sim_objects(state, self._start_grasp), options)
            attach = self.compiled.operation.start.attach
            fault = None
            if attach is not None:
                fault = sim.gripper(attach.link, "close", subtask="start").fault
            sim.events()
            return sim, fault
        poses = {k: np.array(v) for k, v in checkpoint["object_poses"].items()}
        objects = [
            replace(o, pose=poses.get(o.name, o.pose))
            for o in sim_objects(state, self._start_grasp)
        ]
        q = np.array(checkpoint["q"])
        stamp = checkpoint.get("timestamp", {"sec": 0, "nsec": 0})
        clock = int(stamp["sec"]) + int(stamp["nsec"]) / 1e9  # the log's time goes on
        sim = SimulatedR2(self.robot, q, objects, options, level=self._level, time=clock)
        grips = [(h["link"], h["object"], h["grasp"]) for h in checkpoint["holds"]]
        held = {link for link, _, _ in grips}
        grips += [
            (g["link"], g["object"], g["grasp"])
            for g in checkpoint.get("grips", [])
            if g["link"] not in held
        ]
        fault = None
        for link, obj, grasp in grips:  # handrails first (stance first), then the objects
            closed = sim.gripper(link, "close", subtask="resume")
            fault = fault or closed.fault
            if fault is None and (closed.object, closed.grasp) != (obj, grasp):
                fault = Fault(
                    "grasp",
                    f"resuming, {link} closed on {closed.object}/{closed.grasp}, not on the "
                    f"recorded {obj}/{grasp}",
                    sim.state().time,
                    "resume",
                    q=q,
                )
        for item in checkpoint["attached"]:
            sim.attach(item["object"], item["link"])
        sim.events()
        return sim, fault

    def _checkpoint(self, resume: Path) -> dict[str, Any]:
        """The last checkpoint of ``resume``, checked to belong to this operation.

        Raises:
            ResumeError: the file is not a run log, has no checkpoint, or is another
                operation's.
        """
        try:
            point = resume_point(resume)
        except Exception as error:
            raise ResumeError(f"{resume} is not a readable run log: {error}") from error
        checkpoint, run, damaged = point.checkpoint, point.run, point.damage
        if checkpoint is None:
            raise ResumeError(f"{resume} has no completed subtask to resume from")
        if damaged is not None and not self.options.force:
            raise ResumeError(
                f"{resume} is damaged ({damaged}): its last readable checkpoint is after "
                f"{checkpoint['subtask']!r}, so resuming would repeat the subtasks after it "
                "that may have run. Give --force to resume from there anyway"
            )
        operation = run.get("operation")
        if operation != self.compiled.name:
            raise ResumeError(
                f"{resume} is a log of operation {operation!r}, not {self.compiled.name!r}"
            )
        recorded = run.get("compiled_sha256")
        if recorded is not None and recorded != self._sha256 and not self.options.force:
            try:
                before = json.loads(run.get("subtask_sha256", "{}"))
            except ValueError:
                before = {}
            changes = changed_subtasks(before, self._subtask_sha256)
            raise ResumeError(
                f"{resume} was run with another version of {self.compiled.name}: "
                f"{'; '.join(changes)}. Run it from the start, or give --force to resume "
                "anyway"
            )
        names = [s.name for s in self.compiled.subtasks]
        index = int(checkpoint["index"])
        if index >= len(names) or names[index] != checkpoint["subtask"]:
            raise ResumeError(
                f"{resume} ends after subtask {checkpoint['subtask']!r}, which "
                "is not where this operation has it: the file has changed"
            )
        return checkpoint

    def _seed(self) -> int:
        if self.options.seed is not None:
            return self.options.seed
        return int(self.compiled.operation.defaults.planner.seed or 0)

    def _measured(self, backend: Backend, state: WorldState) -> WorldState:
        """``state`` updated to what the backend reports (configuration, objects, holds)."""
        measured = backend.state()
        held = {a.object: Held(a.link, np.array(a.link_to_object)) for a in measured.attached}
        poses = {k: np.array(v) for k, v in measured.object_poses.items() if k not in held}
        return replace(state, q=np.array(measured.q), poses=poses, held=held)

    # --------------------------------------------------------------------------- run

    def run(self, resume: Path | None = None) -> RunResult:
        """Run every subtask (from the resume checkpoint, or ``--from``, to ``--until``).

        Raises:
            ResumeError: ``resume`` cannot be resumed from.
        """
        began = time.perf_counter()
        state = self.planner.initial_state(self.load)
        checkpoint = self._checkpoint(resume) if resume is not None else None
        start_fault: Fault | None = None
        if self.backend is not None:
            backend = self.backend
        else:
            backend, start_fault = self._simulator(state, checkpoint)
        names = [s.name for s in self.compiled.subtasks]
        begin = names.index(self.options.first) if self.options.first else 0
        if checkpoint is not None:
            begin = max(begin, int(checkpoint["index"]) + 1)
        end = names.index(self.options.last) if self.options.last else len(names) - 1
        if checkpoint is not None and begin > end:
            raise NothingLeftError(
                f"nothing left to run: {resume} completed every subtask up to "
                f"{checkpoint['subtask']!r}"
            )
        writer = (
            None
            if self.log_path is None
            else RunLogWriter(
                self.log_path,
                operation=self.compiled.name,
                seed=self._seed(),
                robot=self.robot.name,
                metadata={
                    "compiled_sha256": self._sha256,
                    "subtask_sha256": json.dumps(self._subtask_sha256),
                },
            )
        )
        records: list[SubtaskRecord] = []
        status: RunStatus = "ok"
        message: str | None = None
        try:
            if writer is not None:
                self._start_log(writer, state, backend)
            if start_fault is not None:
                status, message = "fault", f"at the start: {start_fault.kind} fault: {start_fault}"
                if writer is not None:
                    writer.write_fault(start_fault)
            for subtask in self.compiled.subtasks:
                if not begin <= subtask.index <= end or status != "ok":
                    records.append(
                        SubtaskRecord(subtask.index, subtask.name, subtask.kind, "skipped")
                    )
                    continue
                state = self._measured(backend, state)
                record, state = self._run_subtask(subtask, state, backend, writer)
                records.append(record)
                if record.status not in ("ok", "violated"):
                    status = "planning_failed" if record.status == "planning_failed" else "fault"
                    message = f"subtask {subtask.name}: {record.message}"
        except KeyboardInterrupt as stop:  # Ctrl-C, or a termination the caller turned into one
            status, message = "interrupted", str(stop) or "interrupted by the operator (Ctrl-C)"
        except LogWriteError as error:  # a full disk, a size limit: stop, keep what is written
            status, message = "io_error", f"I/O error writing the log: {error.strerror or error}"
        except Exception as error:  # a bug of r2op: stop the robot, keep the log
            status, message = "error", f"internal error: {type(error).__name__}: {error}"
        finally:
            records += [
                SubtaskRecord(s.index, s.name, s.kind, "skipped")
                for s in self.compiled.subtasks[len(records) :]
            ]
            if writer is not None:
                reason = message or "run completed"
                log_status: Any = {"ok": "ok", "interrupted": "interrupted"}.get(
                    status, "error" if status in ("error", "io_error") else "fault"
                )
                try:
                    writer.close(reason, status=log_status)
                except LogWriteError as error:  # what was written before still reads
                    status = "io_error"
                    message = f"{reason}; the log could not be closed: {error.strerror or error}"
        return RunResult(
            status,
            tuple(records),
            self.log_path,
            time.perf_counter() - began,
            backend.state().time,
            message,
            start_fault,
        )

    def _start_log(self, writer: RunLogWriter, state: WorldState, backend: Backend) -> None:
        """The log's attachments (operation, compiled operation, robot), then, at the first
        measured time, the robot description (the URDF drawing the collision model, for
        Foxglove), the scene and the first state."""
        source = self.load.source  # the text validated (an operation read from stdin too)
        if source is not None:
            name = Path(source.file).name
            unnamed = name.startswith("<")  # <stdin>, or text given to the API
            writer.attach_operation(source.text, "operation.yaml" if unnamed else name)
        writer.attach_compiled(to_json(self.compiled))
        writer.attach_robot(self.robot)
        measured = backend.state()
        writer.write_robot_description(measured.time, visual_urdf(self.robot))
        writer.write_scene(measured.time, scene_entities(self.robot, state, self.planner.folder))
        writer.write_state(
            measured.time, self.tree, measured.q, self.robot.joint_names, state_objects(measured)
        )

    # ---------------------------------------------------------------------- one subtask

    def _run_subtask(
        self,
        subtask: CompiledSubtask,
        state: WorldState,
        backend: Backend,
        writer: RunLogWriter | None,
    ) -> tuple[SubtaskRecord, WorldState]:
        clock = backend.state().time
        if writer is not None:
            writer.write_subtask(clock, subtask.name, subtask.index, "start", "running")
        self._report(subtask, "planning")
        plan = self.planner.plan_subtask(subtask, state)
        record, state = self._follow(plan, subtask, state, backend, writer, clock)
        return replace(record, planning=plan.time_split, hint=plan.hint), state

    def _follow(
        self,
        plan: SubtaskPlan,
        subtask: CompiledSubtask,
        state: WorldState,
        backend: Backend,
        writer: RunLogWriter | None,
        clock: float,
    ) -> tuple[SubtaskRecord, WorldState]:
        """Execute ``subtask``'s plan (or record why it has none, at robot time ``clock``)
        and act."""
        if plan.outcome != "ok":
            record = SubtaskRecord(
                subtask.index,
                subtask.name,
                subtask.kind,
                "planning_failed",
                plan.seconds,
                message=plan.message,
            )
            if writer is not None:
                writer.write_log(clock, f"planning {subtask.name} failed: {plan.message}", "error")
                writer.write_subtask(
                    clock,
                    subtask.name,
                    subtask.index,
                    "end",
                    "planning_failed",
                    plan.message or "",
                )
            return record, state
        self._report(subtask, "executing")
        executing = time.perf_counter()
        worst = [0.0, 0.0]
        violations: list[Exceeded] = []
        executed = 0.0
        world = self.planner.collision_world(subtask, state)
        path_subtask = self.planner.path_source(subtask)
        for k, segment in enumerate(plan.segments):
            if subtask.waypoints:
                world.set_acm(acm_of(self.robot, subtask, k))
            trajectory = segment.trajectory
            assert trajectory is not None
            if writer is not None:
                writer.write_plan(backend.state().time, subtask.name, trajectory)
            began = time.perf_counter()

            def collides(q: FloatArray) -> str | None:
                if not world.in_collision(q):
                    return None
                contacts = world.contacts(q)
                return f"{contacts[0].a} with {contacts[0].b}" if contacts else "collision"

            result = backend.execute(trajectory, subtask=subtask.name, collision_check=collides)
            moved = float(result.times[-1] - result.times[0]) if len(result.times) else 0.0
            executed += moved
            self._pace(moved, began)
            if writer is not None:
                writer.write_execution(
                    result, self.tree, self.robot.joint_names, rate=self.options.log_rate
                )
            exceeded = self._check_path(subtask.name, path_subtask, state, result, writer, worst)
            violations += exceeded
            stopping = [e for e in exceeded if self._stops(e)]
            if result.fault is None and stopping:
                result = replace(result, fault=stopping[0].fault(subtask.name))
            if result.fault is not None:
                record = self._faulted(subtask, plan.seconds, executed, worst, result.fault, writer)
                return replace(
                    record, execution_wall_seconds=time.perf_counter() - executing
                ), state
        self._report(subtask, "acting")
        fault = self._act(subtask, state, backend)
        if fault is not None:
            if writer is not None:
                writer.write_fault(fault)
            record = self._faulted(subtask, plan.seconds, executed, worst, fault, writer)
            return replace(record, execution_wall_seconds=time.perf_counter() - executing), state
        state = self._measured(backend, state)  # what is held now, as the robot reports it
        if writer is not None:
            for event in backend.events():
                writer.write_log(event.time, event.message, event.level)
        measured = backend.state()
        status: Literal["ok", "violated"] = "violated" if violations else "ok"
        message = "; ".join(str(v) for v in violations) or None
        if writer is not None:
            for violation in violations:
                writer.write_log(violation.time, f"{subtask.name}: {violation}", "warning")
            writer.write_checkpoint(subtask.index, subtask.name, measured)
            writer.write_subtask(
                measured.time,
                subtask.name,
                subtask.index,
                "end",
                status,
                message or "",
                duration=executed,
            )
        self._report(subtask, "done")
        return SubtaskRecord(
            subtask.index,
            subtask.name,
            subtask.kind,
            status,
            plan.seconds,
            executed,
            worst[0],
            worst[1],
            message,
            execution_wall_seconds=time.perf_counter() - executing,
        ), state

    def _stops(self, exceeded: Exceeded) -> bool:
        """Whether the run policy stops the run for ``exceeded``."""
        policy = self.options.on_violation
        return policy == "stop" or (policy == "stop-held" and exceeded.held)

    def _faulted(
        self,
        subtask: CompiledSubtask,
        plan_seconds: float,
        executed: float,
        worst: list[float],
        fault: Fault,
        writer: RunLogWriter | None,
    ) -> SubtaskRecord:
        if writer is not None:
            writer.write_subtask(
                fault.time, subtask.name, subtask.index, "end", "fault", fault.message, executed
            )
        return SubtaskRecord(
            subtask.index,
            subtask.name,
            subtask.kind,
            "fault",
            plan_seconds,
            executed,
            worst[0],
            worst[1],
            f"{fault.kind} fault: {fault.message}",
            fault=fault,
        )

    def _act(self, subtask: CompiledSubtask, state: WorldState, backend: Backend) -> Fault | None:
        """Send a subtask's action to the backend (a fault if it fails)."""
        match subtask.action:
            case spec.DockAction(dock=name, onto=onto):
                link = self._gripper_link(name)
                result = backend.gripper(link, "close", subtask=subtask.name)
                if result.fault is None and result.object != onto:
                    return self._wrong_catch(subtask, link, onto, result.object)
                return result.fault
            case spec.GripperAction(gripper=name, command=command):
                link = self._gripper_link(name)
                return backend.gripper(link, command, subtask=subtask.name).fault
            case spec.GraspAction(grasp=link, object=obj):
                result = backend.gripper(link, "close", subtask=subtask.name)
                if result.fault is None and result.object not in (None, obj):
                    return self._wrong_catch(subtask, link, obj, result.object)
                if result.fault is None and obj not in {a.object for a in backend.state().attached}:
                    backend.attach(obj, link)
                return result.fault
            case spec.ReleaseAction(release=obj):
                backend.detach(obj)
        return None

    def _gripper_link(self, name: str) -> str:
        """The link a gripper command acts on: the tip of end effector ``name``, else ``name``."""
        effector = resolve_effector(self.robot.folder, name)
        return effector[1].tip if effector is not None else name

    @staticmethod
    def _wrong_catch(subtask: CompiledSubtask, link: str, wanted: str, caught: str | None) -> Fault:
        return Fault(
            "grasp", f"{link} closed on {caught or 'nothing'}, not on {wanted}", 0.0, subtask.name
        )

    def _check_path(
        self,
        label: str,
        subtask: CompiledSubtask | None,
        state: WorldState,
        result: ExecutionResult,
        writer: RunLogWriter | None,
        worst: list[float],
    ) -> list[Exceeded]:
        """Path-stack violations on every measured sample (the worst kept in ``worst``),
        logged at the log rate as the worst since the previous message, so that the log's
        worst is the run's; returns the constraints exceeded by more than the allowance.

        Constraint errors are distances outside the volume [m] and beyond the tolerance
        [rad] (0 = satisfied); ``argos tilt`` is the torso's roll/pitch from level [rad]
        against the gimbal's safety band.
        """
        n = len(result.times)
        if n == 0:
            return []
        kin = self.planner.kin
        kin.update(state.q)
        simulation = self.options.simulation
        entries = subtask.path_stack if subtask is not None else ()
        bound = [bind(kin.robot, resolve(e, state, kin, self.planner.folder)) for e in entries]
        held = [e.entry.origin == "fixed" or e.entry.frame == self._gimbal for e in entries]
        gimbal = self.robot.frame_id(self._gimbal or self.robot.description.base)
        ids = [gimbal, *(f for c in bound for f in (c.frame_id, c.base_id) if f is not None)]
        placements = kin.placements(result.q, ids)
        violations = [c.violations_many(placements, n) for c in bound]
        exceeded = []
        allowance = self.options.violation_allowance
        for c, is_held, (position, orientation) in zip(bound, held, violations, strict=True):
            worst[0] = max(worst[0], float(position.max()))
            worst[1] = max(worst[1], float(orientation.max()))
            for values, unit, limit in (
                (position, "m", allowance[0]),
                (orientation, "rad", allowance[1]),
            ):
                over = np.flatnonzero(values > limit)
                if len(over):
                    first = int(over[0])
                    exceeded.append(
                        Exceeded(
                            c.name,
                            float(values.max()),
                            unit,
                            float(result.times[first]),
                            is_held,
                            np.array(result.q[first]),
                        )
                    )
        if writer is None:
            return exceeded
        step = max(1, round(simulation.rate / self.options.log_rate))
        logged = np.array(sorted({*range(0, n, step), n - 1}))
        starts = np.concatenate([[0], logged[:-1] + 1])  # each message: (previous, this]

        def since_previous(values: FloatArray) -> list[float]:
            return [float(v) for v in np.maximum.reduceat(values, starts)]

        columns = []
        if self._gimbal is not None:
            tilt = np.hypot(*roll_pitches(placements[gimbal][0], self._level).T)
            columns.append(("argos tilt", since_previous(tilt), simulation.safety_band, "rad"))
        for c, (position, orientation) in zip(bound, violations, strict=True):
            if c.constraint.position is not None:
                columns.append((f"{c.name} position", since_previous(position), 0.0, "m"))
            if c.constraint.orientation is not None:
                columns.append((f"{c.name} orientation", since_previous(orientation), 0.0, "rad"))
        for row, i in enumerate(logged.tolist()):
            errors = [ConstraintError(name, v[row], limit, u) for name, v, limit, u in columns]
            writer.write_constraints(float(result.times[i]), label, errors)
        return exceeded

    def _pace(self, duration: float, began: float) -> None:
        if self.options.realtime:
            remaining = duration - (time.perf_counter() - began)
            if remaining > 0 and math.isfinite(remaining):
                time.sleep(remaining)

    def _report(self, subtask: CompiledSubtask, phase: str) -> None:
        if self.progress is not None:
            self.progress(subtask, phase)
