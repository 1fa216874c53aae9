"""Planning a whole operation: subtask after subtask, each from the previous one's end.

For a motion subtask the compiled stacks are resolved in the current world (fixed links and
``current`` targets captured there, :mod:`r2op.plan.resolve`), a collision world is set up
with the ACM in force and the held objects, the workspace is re-centred, and
:func:`r2op.plan.planner.plan` plans it. Actions change the world: ``grasp`` attaches an object
where the link holds it, ``release`` leaves it where it is, ``dock`` plans the gripper's short
descent onto the handrail's ``grasp`` frame (the handrail rendezvous: only that leg moves,
under the previous motion's path constraints). ``gripper`` commands move nothing here; the
runner sends them.

:class:`SubtaskPlanner` keeps the robot model and does one subtask at a time, so the runner can
plan from the *measured* state instead of the planned one.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from r2op.analysis.sequencing import resolve_effector
from r2op.compile.compiler import CompiledOperation, CompiledSubtask, StackEntry
from r2op.language.load import LoadResult
from r2op.language.models import DockAction, GraspAction, GripperAction, ReleaseAction
from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume
from r2op.plan.planner import PlanningOptions, PlanningProblem, PlanResult, plan
from r2op.plan.resolve import resolve_stack
from r2op.robot.acm import AllowedCollisionMatrix
from r2op.robot.collision import CollisionWorld
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot
from r2op.scene.world import WorldState, initial_state

FloatArray = npt.NDArray[np.float64]
Outcome = Literal["ok", "failed", "skipped"]

DOCK_POSITION_TOLERANCE = 0.002
"""How close [m] the docking gripper's tip must come to the handrail's grasp frame."""
DOCK_ORIENTATION_TOLERANCE = 0.02
"""How well [rad] the docking gripper must line up with the handrail's grasp frame."""


@dataclass(frozen=True)
class PlanningTime:
    """Where a subtask's planning time went [s, wall clock], summed over its segments.

    Attributes:
        goals: goal sampling.
        search: the constrained search.
        densification: shortcutting and densifying the searched path.
        timing: time parameterisation, the sample checks and refinements.
    """

    goals: float = 0.0
    search: float = 0.0
    densification: float = 0.0
    timing: float = 0.0

    def as_dict(self) -> dict[str, float]:
        """The four parts by name."""
        return asdict(self)


@dataclass(frozen=True)
class SubtaskPlan:
    """The plan of one subtask.

    Attributes:
        index: position in the operation.
        name: the subtask's name.
        kind: ``motion`` or ``action``.
        outcome: ``ok``, ``failed`` or ``skipped`` (outside ``--from``/``--until``).
        segments: the planner's results, one per goal (several for a waypoint sequence, one
            for a dock's descent, none for other actions).
        start: the configuration it starts from.
        end: the configuration it ends in.
        seconds: wall time spent planning it [s].
        message: why it failed.
        hint: what the user could change, when the planner can tell (a failure's).
    """

    index: int
    name: str
    kind: Literal["motion", "action"]
    outcome: Outcome
    segments: tuple[PlanResult, ...]
    start: FloatArray
    end: FloatArray
    seconds: float
    message: str | None = None
    hint: str | None = None

    @property
    def time_split(self) -> PlanningTime:
        """Its planning time by step (the rest of ``seconds``: resolving the world, checks)."""
        stats = [r.stats for r in self.segments]
        return PlanningTime(
            sum(x.seconds_goals for x in stats),
            sum(x.seconds_search for x in stats),
            sum(x.seconds_densification for x in stats),
            sum(x.seconds_timing for x in stats),
        )

    @property
    def worst_violation(self) -> tuple[float, float]:
        """The worst (position [m], orientation [rad]) path-stack violation over the samples."""
        if not self.segments:
            return 0.0, 0.0
        return (
            max(s.stats.worst_position_violation for s in self.segments),
            max(s.stats.worst_orientation_violation for s in self.segments),
        )


@dataclass(frozen=True)
class OperationPlan:
    """The plans of an operation's subtasks, in order."""

    name: str
    subtasks: tuple[SubtaskPlan, ...]

    @property
    def ok(self) -> bool:
        """True when no subtask failed."""
        return all(s.outcome != "failed" for s in self.subtasks)

    @property
    def failure(self) -> SubtaskPlan | None:
        """The first failed subtask, if any."""
        return next((s for s in self.subtasks if s.outcome == "failed"), None)


DEFAULT_ATTEMPTS = 3  # plans of one motion when `planner.attempts` is not given


def acm_of(
    robot: Robot, subtask: CompiledSubtask, step: int | None = None
) -> AllowedCollisionMatrix:
    """The robot's disabled pairs with the subtask's ACM changes applied in order (those of
    waypoint ``step`` of a waypoint sequence, contact allowances included)."""
    acm = AllowedCollisionMatrix.from_pairs(robot.description.disabled_collisions)
    rules = subtask.waypoints[step].acm if step is not None else subtask.acm
    for verdict, a, b, _ in rules:
        acm = acm.allow(a, b) if verdict == "allow" else acm.forbid(a, b)
    return acm


@dataclass
class SubtaskPlanner:
    """Plans the subtasks of one compiled operation, one at a time, from a given world.

    Attributes:
        compiled: the compiled operation.
        robot: its robot model.
        options: planner options applied to every subtask (time limit and seed are
            overridden by the subtask's compiled planner options unless ``seed`` is given).
        seed: a seed for every subtask instead of the operation's.
    """

    compiled: CompiledOperation
    robot: Robot
    options: PlanningOptions = field(default_factory=PlanningOptions)
    seed: int | None = None

    def __post_init__(self) -> None:
        self.kin = Kinematics(self.robot)
        self.folder = Path(self.compiled.file).resolve().parent
        self._worlds: dict[float, tuple[tuple[tuple[str, object], ...], CollisionWorld]] = {}

    def initial_state(self, load: LoadResult) -> WorldState:
        """The world at the operation's start; its collision world is built here, with the
        operation's setup, not inside the first subtask's planning time."""
        state = initial_state(self.robot, self.compiled.operation, load.objects())
        self._world_for(state)
        if self.options.clearance > 0.0:
            self._world_for(state, self.options.clearance)
        return state

    # ----------------------------------------------------------------- one subtask

    def plan_subtask(self, subtask: CompiledSubtask, state: WorldState) -> SubtaskPlan:
        """Plan ``subtask`` from ``state`` (actions that move nothing return at once)."""
        began = time.perf_counter()
        if subtask.kind == "action":
            segments, message = self._plan_action(subtask, state)
        else:
            segments, message = self._plan_motion(subtask, state)
        end = state.q
        ok = message is None
        if segments and ok:
            trajectory = segments[-1].trajectory
            assert trajectory is not None
            end = np.array(trajectory.q[-1])
        return SubtaskPlan(
            index=subtask.index,
            name=subtask.name,
            kind=subtask.kind,
            outcome="ok" if ok else "failed",
            segments=tuple(segments),
            start=np.array(state.q),
            end=end,
            seconds=time.perf_counter() - began,
            message=message,
            hint=None if ok else next((r.hint for r in reversed(segments) if r.hint), None),
        )

    def apply(self, subtask: CompiledSubtask, state: WorldState, q: FloatArray) -> WorldState:
        """The world after ``subtask`` ended with the robot at ``q`` (grasps and releases)."""
        state = state.with_q(q)
        self.kin.update(state.q)
        match subtask.action:
            case GraspAction(grasp=link, object=obj):
                return state.grasp(obj, link, self.kin)
            case ReleaseAction(release=obj):
                return state.release(obj, self.kin)
            case GripperAction(gripper=gripper, command="open"):  # it lets go of what it held
                effector = resolve_effector(self.robot.folder, gripper)
                opened = {gripper, *(() if effector is None else (effector[1].tip,))}
                for name in [n for n, held in state.held.items() if held.link in opened]:
                    state = state.release(name, self.kin)
        return state

    def _options(self, subtask: CompiledSubtask) -> PlanningOptions:
        chosen = subtask.planner
        seed = self.seed if self.seed is not None else chosen.seed
        time_limit = chosen.time_limit
        return replace(
            self.options,
            time_limit=self.options.time_limit if time_limit is None else float(time_limit),
            seed=(self.options.seed if seed is None else seed) + subtask.index,
        )

    def collision_world(
        self,
        subtask: CompiledSubtask,
        state: WorldState,
        step: int | None = None,
        *,
        padding: float = 0.0,
    ) -> CollisionWorld:
        """The robot and objects of ``state`` (grown by ``padding`` [m]) with the subtask's
        ACM (of waypoint ``step``) and the held objects attached.

        One world per padding serves every subtask (:meth:`_world_for`): while the same
        objects exist, it is brought to ``state`` by moving them and re-activating pairs, so
        a world returned earlier changes too.
        """
        world = self._world_for(state, padding)
        for name in world.attached:
            world.detach(name, state.q)
        self.kin.update(state.q)
        for name, obj in state.objects.items():
            if obj.shapes:
                world.move_object(name, state.object_pose(name, self.kin))
        world.set_acm(acm_of(self.robot, subtask, step))
        for name, held in state.held.items():
            if name in world.objects:
                world.attach(name, held.link, state.q)
        return world

    def _world_for(self, state: WorldState, padding: float = 0.0) -> CollisionWorld:
        """A collision world with ``state``'s objects grown by ``padding`` [m]: the one built
        before while the same objects exist, else a new one (~15 ms for R2 alone, more with
        meshes)."""
        objects = tuple((name, obj) for name, obj in state.objects.items() if obj.shapes)
        built = self._worlds.get(padding)
        if built is None or built[0] != objects:
            self.kin.update(state.q)
            scene = state.collision_objects(self.folder, self.kin)
            if padding:
                scene = [obj.padded(padding) for obj in scene]
            built = objects, CollisionWorld(self.robot, scene)
            self._worlds[padding] = built
        return built[1]

    def _workspace(
        self, subtask: CompiledSubtask, state: WorldState
    ) -> tuple[FloatArray, FloatArray] | None:
        if subtask.workspace is None:
            return None
        center_name, size = subtask.workspace
        self.kin.update(state.q)
        center = state.world_pose(center_name, self.kin)[:3, 3]
        half = np.asarray(size, dtype=float) / 2
        return center - half, center + half

    def _problem(
        self,
        subtask: CompiledSubtask,
        state: WorldState,
        goal_stack: Sequence[StackEntry],
        world: CollisionWorld,
        extra_goal: Iterable[PoseConstraint] = (),
        joints: Sequence[str] | None = None,
        floating_base: bool | None = None,
        captured: WorldState | None = None,
    ) -> PlanningProblem:
        """The planning problem of one goal of ``subtask`` from ``state``; ``current``
        targets (fixed links, ARGOS) are captured in ``captured``, the subtask's start."""
        assert subtask.root is not None
        capture = captured or state
        self.kin.update(capture.q)
        path_g, path_r = resolve_stack(subtask.path_stack, capture, self.kin, self.folder)
        goal_g, goal_r = resolve_stack(goal_stack, capture, self.kin, self.folder)
        return PlanningProblem(
            robot=self.robot,
            start=np.array(state.q),
            joints=tuple(joints if joints is not None else subtask.root.joints),
            floating_base=(subtask.root.floating_base if floating_base is None else floating_base),
            path_globals=path_g,
            path_relatives=path_r,
            goal_globals=(*goal_g, *extra_goal),
            goal_relatives=goal_r,
            joint_goal=subtask.joint_goal,
            is_valid=lambda q: not world.in_collision(q),
            collisions=world.collisions,
            contacts=world.contacts,
            workspace=self._workspace(subtask, state),
            name=subtask.name,
        )

    def _plan_motion(
        self, subtask: CompiledSubtask, state: WorldState
    ) -> tuple[list[PlanResult], str | None]:
        options = self._options(subtask)
        stacks = [w.goal_stack for w in subtask.waypoints] or [subtask.goal_stack]
        results: list[PlanResult] = []
        start = state  # every waypoint's `current` targets are those of the subtask's start
        for k, stack in enumerate(stacks):
            step = k if subtask.waypoints else None
            result = None
            waived = "off"
            if options.clearance > 0.0:  # with clearance where the start has it
                world = self.collision_world(subtask, state, step, padding=options.clearance)
                waived = "the start is within it"
                if not world.in_collision(state.q):
                    problem = self._problem(subtask, state, stack, world, captured=start)
                    result = self._attempts(subtask, problem, options)
                    waived = "no plan with it"
            if result is None or result.status != "ok":  # planned again: up to twice the work
                world = self.collision_world(subtask, state, step)
                problem = self._problem(subtask, state, stack, world, captured=start)
                result = self._attempts(subtask, problem, options)
                if options.clearance > 0.0:
                    result = replace(result, detail={**result.detail, "clearance_waived": waived})
            results.append(result)
            if result.status != "ok" or result.trajectory is None:
                where = f" (waypoint {k})" if subtask.waypoints else ""
                return results, f"{result.status}{where}: {result.message}"
            state = state.with_q(np.array(result.trajectory.q[-1]))
        return results, None

    @staticmethod
    def _attempts(
        subtask: CompiledSubtask, problem: PlanningProblem, options: PlanningOptions
    ) -> PlanResult:
        """Plan up to ``planner.attempts`` times (default :data:`DEFAULT_ATTEMPTS`), each
        with another seed and an equal share of the time limit.

        A search stuck in a narrow passage, or with an unlucky goal set, is better restarted
        with new goals than continued: on seed 19 of the CTB grab-side-strap one 10 s search
        found no path where a second seed found one in 2.4 s.
        """
        attempts = subtask.planner.attempts or DEFAULT_ATTEMPTS
        share = replace(options, time_limit=options.time_limit / attempts)
        result = plan(problem, share)
        attempt = 1
        while attempt < attempts and result.status not in ("ok", "start_invalid"):
            result = plan(problem, replace(share, seed=options.seed + 1000 * attempt))
            attempt += 1
        if result.status != "ok" and attempt > 1:
            result = replace(result, message=f"{result.message} (attempt {attempt} of {attempts})")
        return result

    def _plan_action(
        self, subtask: CompiledSubtask, state: WorldState
    ) -> tuple[list[PlanResult], str | None]:
        match subtask.action:
            case DockAction(dock=gripper, onto=onto):
                return self._plan_dock(subtask, state, gripper, onto)
            case _:
                return [], None

    def _plan_dock(
        self, subtask: CompiledSubtask, state: WorldState, gripper: str, onto: str
    ) -> tuple[list[PlanResult], str | None]:
        """The handrail rendezvous: the gripper tip onto ``onto``'s grasp frame."""
        effector = resolve_effector(self.robot.folder, gripper)
        if effector is None:
            return [], f"{gripper} is not an end effector"
        tip = effector[1].tip
        previous = self._previous_motion(subtask.index)
        if previous is None or previous.root is None:
            return [], "a dock needs a motion subtask before it (for the stance and path)"
        grasp = f"{onto}/grasp" if "grasp" in state.objects[onto].frames else onto
        self.kin.update(state.q)
        target = PoseConstraint(
            name=f"dock {tip} onto {grasp}",
            frame=FrameRef(tip),
            base=FrameRef.world(state.world_pose(grasp, self.kin)),
            target=np.eye(4),
            position=PositionVolume.of_sphere(DOCK_POSITION_TOLERANCE),
            orientation=np.full(3, DOCK_ORIENTATION_TOLERANCE),
        )
        # Only the docking leg moves: whatever holds the robot, and the torso, stay put.
        joints = self.robot.folder.graph.moving_joints_between(self.robot.folder.tree.root, tip)
        docking = replace(subtask, root=previous.root, path_stack=previous.path_stack)
        world = self.collision_world(docking, state)
        problem = self._problem(
            docking, state, previous.path_stack, world, [target], joints, floating_base=False
        )
        options = self._options(subtask)
        result = self._attempts(subtask, problem, options)
        if result.status != "ok":
            return [result], f"dock {result.status}: {result.message}"
        return [result], None

    def path_source(self, subtask: CompiledSubtask) -> CompiledSubtask | None:
        """The subtask whose path stack holds while ``subtask`` moves: itself for a motion,
        the previous motion for a dock, ``None`` for an action that does not move."""
        match subtask.action:
            case None:
                return subtask
            case DockAction():
                return self._previous_motion(subtask.index)
            case _:
                return None

    def _previous_motion(self, index: int) -> CompiledSubtask | None:
        for subtask in reversed(self.compiled.subtasks[:index]):
            if subtask.kind == "motion":
                return subtask
        return None


def plan_operation(
    compiled: CompiledOperation,
    load: LoadResult,
    robot: Robot,
    *,
    options: PlanningOptions | None = None,
    seed: int | None = None,
    first: str | None = None,
    last: str | None = None,
    progress: Callable[[CompiledSubtask, SubtaskPlan | None], None] | None = None,
) -> OperationPlan:
    """Plan ``compiled`` subtask after subtask, each from the previous plan's end state.

    Args:
        compiled: the compiled operation.
        load: the loaded operation (for its objects).
        robot: the robot model.
        options: planner options (time limit and seed come from the operation).
        seed: one seed for every subtask instead of the operation's.
        first: report from this subtask on; the ones before are still planned, since their
            end state is where it starts, but left out of the result.
        last: stop after this subtask.
        progress: called before (with ``None``) and after planning each reported subtask.

    Planning stops at the first subtask that fails; the rest are ``skipped``.
    """
    planner = SubtaskPlanner(compiled, robot, options or PlanningOptions(), seed)
    state = planner.initial_state(load)
    names = [s.name for s in compiled.subtasks]
    begin = names.index(first) if first is not None else 0
    end = names.index(last) if last is not None else len(names) - 1
    chain = compiled.subtasks[: end + 1]

    def report(subtask: CompiledSubtask, result: SubtaskPlan | None) -> None:
        if progress is not None and subtask.index >= begin:
            progress(subtask, result)

    plans: list[SubtaskPlan] = []
    planned = 0
    for result, after in plan_chain(planner, chain, state, report):
        planned += 1
        if result.index >= begin or result.outcome == "failed":
            plans.append(result)
        state = after
    plans.extend(_skipped(subtask, state.q) for subtask in chain[planned:])
    return OperationPlan(compiled.name, tuple(plans))


def plan_chain(
    planner: SubtaskPlanner,
    subtasks: Iterable[CompiledSubtask],
    state: WorldState,
    progress: Callable[[CompiledSubtask, SubtaskPlan | None], None] | None = None,
) -> Iterator[tuple[SubtaskPlan, WorldState]]:
    """Plan ``subtasks`` in order from ``state``, each from the previous plan's end with
    grasps and releases applied; stops after the first that fails.

    Yields each plan with the world the next subtask starts from: after it, or, when it
    failed, before it. ``progress`` is called before (with ``None``) and after each plan.
    """
    for subtask in subtasks:
        if progress is not None:
            progress(subtask, None)
        result = planner.plan_subtask(subtask, state)
        if progress is not None:
            progress(subtask, result)
        if result.outcome == "failed":
            yield result, state
            return
        state = planner.apply(subtask, state, result.end)
        yield result, state


def _skipped(subtask: CompiledSubtask, q: FloatArray) -> SubtaskPlan:
    return SubtaskPlan(subtask.index, subtask.name, subtask.kind, "skipped", (), q, q, 0.0)


def plan_json(result: OperationPlan, *, timing: bool = True) -> str:
    """:func:`plan_data` as JSON text: nested objects indented, each row of numbers (a
    trajectory sample) on one line — diffable, and written by the C encoder (a CTB plan of
    20 MB took 2 s indented value by value). Without ``timing`` the text is deterministic:
    byte-identical for the same operation and seed."""
    return _json(plan_data(result, timing=timing), "") + "\n"


def _json(value: Any, indent: str) -> str:
    inner = indent + " "
    if isinstance(value, dict) and value:
        items = (f"{inner}{json.dumps(str(k))}: {_json(v, inner)}" for k, v in value.items())
        return "{\n" + ",\n".join(items) + f"\n{indent}}}"
    if isinstance(value, list) and value and isinstance(value[0], dict | list):
        return "[\n" + ",\n".join(inner + _json(v, inner) for v in value) + f"\n{indent}]"
    return json.dumps(value, separators=(", ", ": "))


def plan_data(result: OperationPlan, *, timing: bool = True) -> dict[str, Any]:
    """The plan as JSON-ready data: per subtask, its outcome, statistics and trajectories;
    with ``timing``, also the wall time of each subtask and of each segment's steps [s]."""
    subtasks = []
    for s in result.subtasks:
        entry: dict[str, Any] = {
            "name": s.name,
            "index": s.index,
            "kind": s.kind,
            "outcome": s.outcome,
        }
        if s.message is not None:
            entry["message"] = s.message
        if timing:
            entry["seconds"] = s.seconds
        segments = []
        for r in s.segments:
            segment: dict[str, Any] = {
                "status": r.status,
                "message": r.message,
                "stats": {k: v for k, v in asdict(r.stats).items() if not k.startswith("seconds")},
            }
            if r.hint is not None:
                segment["hint"] = r.hint
            if timing:
                stats = r.stats
                segment["timing"] = {
                    "total": stats.seconds_total,
                    "goals": stats.seconds_goals,
                    "search": stats.seconds_search,
                    "densification": stats.seconds_densification,
                    "timing": stats.seconds_timing,
                }
            segment["trajectory"] = None if r.trajectory is None else r.trajectory.to_dict()
            segments.append(segment)
        entry["segments"] = segments
        subtasks.append(entry)
    return {"operation": result.name, "ok": result.ok, "subtasks": subtasks}
