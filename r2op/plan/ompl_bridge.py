"""The only importer of OMPL: constrained bidirectional RRT over an ambient vector space.

The planner sees a configuration as a point ``x`` of an ambient vector space (base position
[m], base rotation vector about the start orientation [rad], moving joint angles [rad]; see
:mod:`r2op.plan.space`). ``RRTConnect`` over one of OMPL's constrained state spaces (Kingston,
Moll & Kavraki 2018, "Sampling-based methods for motion planning with constraints"; 2019,
"Exploring implicit spaces for constrained sampling-based planning") is the CBiRRT2-class
planner of Berenson, Srinivasa & Kuffner (2011) that the r2op paper builds on:

* ``projected`` — ``ProjectedStateSpace`` calling *our* projection (``project``): r2op's
  sorted hierarchical projection onto the path stack (the default);
* ``newton`` — ``ProjectedStateSpace`` with OMPL's own Newton projection on ``function`` /
  ``jacobian`` of one stacked constraint (the MoveIt-style baseline);
* ``tangent_bundle`` / ``atlas`` — OMPL's ``TangentBundleStateSpace`` / ``AtlasStateSpace``,
  which use only ``function`` / ``jacobian`` and assume *equality* constraints.

Facts measured on this stack (docs/stack-notes): a validity checker must return a Python
``bool``; ``delta`` is both the step of the discrete geodesic and the collision resolution of
an edge.

A search is reproducible on its own: OMPL gives every random generator it creates a seed
drawn from one process-wide seed generator, and ``RNG.setSeed`` re-seeds that generator
whenever it is called (OMPL logs an error after the first time; the log is off). Each search
seeds it with its own seed before it creates its state space, sampler and planner, so the
same search gives the same path whatever ran before it in the process. It stops after
``iterations`` iterations of RRTConnect (a termination condition that counts its calls);
the time limit is only a safety net, and the result says when it fired.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

FloatArray = npt.NDArray[np.float64]
Into = Callable[[FloatArray, FloatArray], None]
"""A callback that writes its value at ``x`` into ``out`` (OMPL's function and Jacobian)."""
SpaceKind = Literal["projected", "newton", "tangent_bundle", "atlas"]

ou.setLogLevel(ou.LogLevel.LOG_NONE)


def seed(value: int) -> None:
    """Re-seed OMPL's seed generator: the generators created next get seeds from ``value``."""
    ou.RNG.setSeed(int(value) % (2**31 - 1) + 1)


@dataclass(frozen=True)
class SearchOptions:
    """Options of one constrained RRTConnect search.

    Attributes:
        iterations: RRTConnect iterations at most (the budget).
        time_limit: wall-clock safety net [s]: stops a search that the budget did not.
        seed: the seed of OMPL's generators for this search.
        delta: step of the discrete geodesic between states; also the collision and
            constraint resolution of an edge [ambient units: m / rad].
        lambda_: largest ratio of a geodesic step to ``delta`` before OMPL counts the
            projection as having jumped (OMPL's ``lambda``, default 2).
        range: the maximum extension of a tree step (0 = OMPL's default).
        space: which constrained state space (see the module docstring).
        tolerance: norm of ``function`` at or below which OMPL counts a state on the
            constraint (Newton / tangent-bundle / atlas spaces).
        max_iterations: Newton iterations of OMPL's own projection.
        intermediate_states: RRTConnect keeps the states along each extension (so a blocked
            extension still grows the tree up to the obstacle).
    """

    iterations: int = 20_000
    time_limit: float = 60.0
    seed: int = 0
    delta: float = 0.05
    lambda_: float = 2.0
    range: float = 0.0
    space: SpaceKind = "projected"
    tolerance: float = 1e-4
    max_iterations: int = 50
    intermediate_states: bool = False


@dataclass(frozen=True)
class SearchResult:
    """What a search found.

    Attributes:
        path: ambient points from the start to a goal (empty when none was found).
        solved: an exact solution was found.
        status: OMPL's planner status as text.
        seconds: time spent in ``solve`` [s].
        tree_states: vertices in the two trees when the search stopped.
        iterations: RRTConnect iterations run.
        timed_out: the time limit (the safety net) stopped the search.
    """

    path: tuple[FloatArray, ...]
    solved: bool
    status: str
    seconds: float
    tree_states: int
    iterations: int = 0
    timed_out: bool = False


class _Constraint(ob.Constraint):  # type: ignore[misc]
    """OMPL's view of a constraint set: ``function`` / ``jacobian``, and optionally our
    projection (only ``ProjectedStateSpace`` calls ``project``)."""

    def __init__(
        self,
        dimension: int,
        codimension: int,
        function: Into,
        jacobian: Into | None,
        project: Callable[[FloatArray], bool] | None,
    ) -> None:
        super().__init__(dimension, codimension)
        self._function = function
        self._jacobian = jacobian
        self._project = project

    def function(self, x: FloatArray, out: FloatArray) -> None:
        self._function(x, out)

    def jacobian(self, x: FloatArray, out: FloatArray) -> None:
        if self._jacobian is None:
            raise NotImplementedError("this constraint projects with r2op's own solver")
        self._jacobian(x, out)


class _ProjectingConstraint(_Constraint):
    """A :class:`_Constraint` whose ``project`` is r2op's (in place, returns success)."""

    def project(self, x: FloatArray) -> bool:
        assert self._project is not None
        y = np.array(x, dtype=float)
        ok = bool(self._project(y))
        if ok:
            x[:] = y
        return ok


def _to_array(state: object, dimension: int) -> FloatArray:
    return np.array([state[i] for i in range(dimension)], dtype=np.float64)  # type: ignore[index]


def search(
    lower: FloatArray,
    upper: FloatArray,
    start: FloatArray,
    goals: Sequence[FloatArray],
    *,
    function: Into,
    codimension: int,
    is_valid: Callable[[FloatArray], bool],
    options: SearchOptions,
    project: Callable[[FloatArray], bool] | None = None,
    jacobian: Into | None = None,
) -> SearchResult:
    """Plan from ``start`` to any of ``goals`` with RRTConnect on a constrained state space.

    Args:
        lower, upper: bounds of the ambient space.
        start, goals: ambient points, each already on the constraint set.
        function: writes the constraint function at ``x`` into ``out`` (``codimension``
            values, zero on the set; with fewer values than rows, their norm first).
        codimension: rows of ``function``; below the ambient dimension.
        is_valid: True for a point that is collision-free and within limits (and, with our
            projection, on the constraint set).
        options: the search options.
        project: moves a point onto the constraint set in place, False when it cannot
            (required for ``space="projected"``).
        jacobian: writes ``∂function/∂x`` (codimension × dimension) into ``out``; required
            for the other spaces.
    """
    dimension = len(start)
    seed(options.seed)
    if options.space == "projected" and project is None:
        raise ValueError("the projected space needs a project callback")
    if options.space != "projected" and jacobian is None:
        raise ValueError(f"the {options.space} space needs a jacobian")
    space = ob.RealVectorStateSpace(dimension)
    bounds = ob.RealVectorBounds(dimension)
    for i in range(dimension):
        bounds.setLow(i, float(lower[i]))
        bounds.setHigh(i, float(upper[i]))
    space.setBounds(bounds)
    if options.space != "projected" and not 0 < codimension < dimension:
        raise ValueError(f"{codimension} equations cannot constrain {dimension} coordinates")
    codimension = max(1, min(codimension, dimension - 1))
    if options.space == "projected":
        constraint: _Constraint = _ProjectingConstraint(
            dimension, codimension, function, None, project
        )
    else:
        constraint = _Constraint(dimension, codimension, function, jacobian, None)
    constraint.setTolerance(options.tolerance)
    constraint.setMaxIterations(options.max_iterations)
    constrained: ob.ConstrainedStateSpace
    if options.space == "tangent_bundle":
        constrained = ob.TangentBundleStateSpace(space, constraint)
        info = ob.TangentBundleSpaceInformation(constrained)
    elif options.space == "atlas":
        constrained = ob.AtlasStateSpace(space, constraint)
        info = ob.ConstrainedSpaceInformation(constrained)
    else:
        constrained = ob.ProjectedStateSpace(space, constraint)
        info = ob.ConstrainedSpaceInformation(constrained)
    constrained.setDelta(options.delta)
    constrained.setLambda(options.lambda_)
    setup = og.SimpleSetup(info)
    setup.setStateValidityChecker(lambda s: bool(is_valid(_to_array(s, dimension))))
    start_state = constrained.allocState()
    start_state.copy([float(v) for v in start])
    goal_set = ob.GoalStates(info)
    keep = [start_state]
    for goal in goals:
        state = constrained.allocState()
        state.copy([float(v) for v in goal])
        goal_set.addState(state)
        keep.append(state)
    if options.space in ("tangent_bundle", "atlas"):
        for state in keep:
            constrained.anchorChart(state)
    setup.setStartState(start_state)
    setup.setGoal(goal_set)
    planner = og.RRTConnect(info)
    if options.range > 0:
        planner.setRange(options.range)
    planner.setIntermediateStates(options.intermediate_states)
    setup.setPlanner(planner)
    setup.setup()
    began = time.perf_counter()
    deadline = began + options.time_limit
    counted = [0]
    fired: list[bool] = []

    def stop() -> bool:
        counted[0] += 1
        if counted[0] > options.iterations:
            return True
        if time.perf_counter() > deadline:
            fired.append(True)
            return True
        return False

    status = setup.solve(ob.PlannerTerminationCondition(stop))
    seconds = time.perf_counter() - began
    data = ob.PlannerData(info)
    planner.getPlannerData(data)
    solved = bool(status) and status == ob.PlannerStatus.EXACT_SOLUTION
    path: tuple[FloatArray, ...] = ()
    if solved:
        geometric = setup.getSolutionPath()
        path = tuple(
            _to_array(geometric.getState(i), dimension) for i in range(geometric.getStateCount())
        )
    return SearchResult(
        path=path,
        solved=solved,
        status=str(status.asString()) if hasattr(status, "asString") else str(status),
        seconds=seconds,
        tree_states=int(data.numVertices()),
        iterations=min(counted[0], options.iterations),
        timed_out=bool(fired) and not solved,
    )
