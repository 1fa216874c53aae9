"""Planning an operation again after an edit, re-planning only what changed.

Subtasks are planned in order, each from the previous one's end, as
:func:`r2op.plan.operation.plan_operation` chains them. A subtask's plan depends on what it
asks (its fingerprint, :func:`r2op.compile.output.subtask_fingerprints`: its constraints,
ACM, root, planner options and position, not where it is written), on the world it starts
from (the robot's configuration, held objects, object poses) and on the scene and robot.
:class:`IncrementalPlanner` keeps the last plan of each subtask under those keys and reuses
it when they are unchanged: an edit of subtask k re-plans k, and the ones after it only
when k now ends elsewhere.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from r2op.compile.compiler import CompiledOperation
    from r2op.language.load import LoadResult
    from r2op.plan.operation import OperationPlan, SubtaskPlan
    from r2op.robot.model import Robot
    from r2op.scene.world import WorldState


def _state_key(state: WorldState) -> bytes:
    """What of a world state a plan depends on, as bytes: q, held objects, object poses."""
    parts = [np.asarray(state.q, dtype=np.float64).tobytes()]
    for name in sorted(state.held):
        held = state.held[name]
        parts += [name.encode(), held.link.encode(), np.asarray(held.object_in_link).tobytes()]
    for name in sorted(state.poses):
        parts += [name.encode(), np.asarray(state.poses[name]).tobytes()]
    return b"\0".join(parts)


def _world_key(compiled: CompiledOperation, load: LoadResult, seed: int | None) -> str:
    """SHA-256 of the scene's objects, the robot's description, the start and the seed."""
    data = [
        compiled.robot.description.model_dump(mode="json"),
        compiled.operation.start.model_dump(mode="json"),
        {name: obj.model_dump(mode="json") for name, obj in sorted(load.objects().items())},
        seed,
    ]
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()


@dataclass
class IncrementalPlanner:
    """Plans operations, reusing the subtask plans of the previous call where nothing they
    depend on changed (see the module docstring).

    Attributes:
        seed: one planner seed for every subtask instead of the operation's.
        reused: the subtasks the last :meth:`plan` took from the previous plan.
        planned: the subtasks it planned.
    """

    seed: int | None = None
    reused: list[str] = field(default_factory=list)
    planned: list[str] = field(default_factory=list)
    _cache: dict[tuple[str, str, bytes], SubtaskPlan] = field(default_factory=dict, repr=False)

    def plan(self, compiled: CompiledOperation, load: LoadResult, robot: Robot) -> OperationPlan:
        """Plan every subtask of ``compiled`` (up to the first that fails; the rest are
        ``skipped``)."""
        from r2op.compile.output import subtask_fingerprints
        from r2op.plan.operation import OperationPlan, SubtaskPlan, SubtaskPlanner

        planner = SubtaskPlanner(compiled, robot, seed=self.seed)
        state = planner.initial_state(load)
        world = _world_key(compiled, load, self.seed)
        prints = subtask_fingerprints(compiled)
        cache: dict[tuple[str, str, bytes], SubtaskPlan] = {}
        plans: list[SubtaskPlan] = []
        self.reused, self.planned = [], []
        failed = False
        for subtask in compiled.subtasks:
            if failed:
                q = state.q
                plans.append(
                    SubtaskPlan(subtask.index, subtask.name, subtask.kind, "skipped", (), q, q, 0.0)
                )
                continue
            key = (prints[subtask.name], world, _state_key(state))
            result = self._cache.get(key)
            if result is None:
                result = planner.plan_subtask(subtask, state)
                self.planned.append(subtask.name)
            else:
                self.reused.append(subtask.name)
            plans.append(result)
            if result.outcome == "failed":
                failed = True
                continue
            cache[key] = result
            state = planner.apply(subtask, state, result.end)
        self._cache = cache
        return OperationPlan(compiled.name, tuple(plans))
