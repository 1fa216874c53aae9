"""Property: every operation `validate` accepts, `compile` compiles.

The example operations and the corpus (their scene files inlined, so that a mutant stands
alone in a temporary folder) are mutated the ways an operator edits them: subtasks dropped,
reordered or repeated, fixed links dropped or swapped, goals and frames exchanged for other
known names, targets moved, the start changed. Whatever the validator lets through must
compile, with the same diagnostics and no new error (R2OP_RAISE_INTERNAL=1: no crash is
hidden).
"""

from __future__ import annotations

import copy
import os
import tempfile
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from r2op.check.validate import validate_files
from r2op.compile.compiler import compile_report
from r2op.diagnostics import Severity
from r2op.language.models import DockAction

REPO = Path(__file__).resolve().parents[2]
SOURCES = [
    *sorted((REPO / "operations").glob("*.yaml")),
    *sorted((REPO / "tests" / "corpus" / "valid").glob("*.yaml")),
    *sorted((REPO / "tests" / "corpus" / "invalid").glob("*.yaml")),
]
FUZZ = settings(
    max_examples=int(os.environ.get("R2OP_FUZZ_EXAMPLES", "60")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
LINKS = [
    "r2/left_leg/gripper/tip", "r2/right_leg/gripper/tip", "r2/waist_center", "r2/left_palm",
    "r2/right_palm", "r2/pelvis", "r2/left_knee",
]  # fmt: skip
BASES = [*LINKS, "world", "ctb", "ctb/strap_front", "handrail_3/grasp", "handrail_4/above"]


def _standalone(path: Path) -> dict[str, Any] | None:
    """The operation's data with its scene file inlined (None: not a usable operation)."""
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError:
        return None
    if not isinstance(data, dict) or not isinstance(data.get("subtasks"), list):
        return None
    scene = data.get("scene")
    if isinstance(scene, str):
        scene_path = path.parent / scene
        if not scene_path.is_file():
            return None
        data["scene"] = yaml.safe_load(scene_path.read_text(encoding="utf-8"))
    return data


OPERATIONS = [d for d in (_standalone(p) for p in SOURCES) if d is not None]


def _motions(data: dict[str, Any]) -> list[dict[str, Any]]:
    return [s for s in data["subtasks"] if isinstance(s, dict) and "action" not in s]


def _goals(data: dict[str, Any]) -> list[dict[str, Any]]:
    found = []
    for s in _motions(data):
        goal = s.get("goal")
        if isinstance(goal, list):
            found += [g for g in goal if isinstance(g, dict)]
    return found


def _mutate(data: dict[str, Any], kind: str, k: int, pick: int, x: float) -> None:
    subtasks = data["subtasks"]
    n = len(subtasks)
    motions, goals = _motions(data), _goals(data)
    if kind == "drop-subtask" and n > 1:
        del subtasks[k % n]
    elif kind == "swap-subtasks" and n > 1:
        i, j = k % n, pick % n
        subtasks[i], subtasks[j] = subtasks[j], subtasks[i]
    elif kind == "repeat-subtask":
        copied = copy.deepcopy(subtasks[k % n])
        if isinstance(copied, dict):
            copied["name"] = f"{copied.get('name', 'x')}-again-{len(subtasks)}"
        subtasks.insert(pick % (n + 1), copied)
    elif kind == "drop-fixed" and motions:
        motions[k % len(motions)].pop("fixed", None)
    elif kind == "swap-fixed" and motions:
        motions[k % len(motions)]["fixed"] = [LINKS[pick % 2]]
    elif kind == "goal-frame" and goals:
        goals[k % len(goals)]["frame"] = LINKS[pick % len(LINKS)]
    elif kind == "goal-base" and goals:
        goals[k % len(goals)]["relative_to"] = BASES[pick % len(BASES)]
    elif kind == "goal-target" and goals:
        goals[k % len(goals)]["target"] = {"xyz": [x, x / 2, -x / 3]}
    elif kind == "joint-goal" and motions:
        motions[k % len(motions)]["goal"] = (
            {"pose": "ready"} if pick % 2 else {"joints": {"r2/waist/joint0": x / 10}}
        )
    elif kind == "no-start-attach":
        start = data.get("start")
        if isinstance(start, dict):
            start.pop("attach", None)
    elif kind == "start-base":
        data["start"] = {"pose": "stow", "base": {"xyz": [0, 0, x]}}


KINDS = [
    "drop-subtask", "swap-subtasks", "repeat-subtask", "drop-fixed", "swap-fixed", "goal-frame",
    "goal-base", "goal-target", "joint-goal", "no-start-attach", "start-base",
]  # fmt: skip
MUTATIONS = st.lists(
    st.tuples(
        st.sampled_from(KINDS),
        st.integers(0, 50),
        st.integers(0, 50),
        st.floats(-1.5, 1.5, allow_nan=False),
    ),
    max_size=4,
)


@pytest.fixture(autouse=True)
def _raise_internal(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("R2OP_RAISE_INTERNAL", "1")


@FUZZ
@given(st.sampled_from(range(len(OPERATIONS))), MUTATIONS)
def test_what_validates_compiles(which: int, mutations: list[tuple[str, int, int, float]]) -> None:
    data = copy.deepcopy(OPERATIONS[which])
    for kind, k, pick, x in mutations:
        _mutate(data, kind, k, pick, x)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "op.yaml"
        path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
        (report,) = validate_files([path])
        result = compile_report(report)
    if report.has_errors:
        event("refused by validate")
        return
    event("validated")
    assert result.compiled is not None, [str(d) for d in result.diagnostics]
    assert result.diagnostics == report.diagnostics
    assert all(d.severity is not Severity.ERROR for d in result.diagnostics)
    # what the planner and the runner refuse without a search, validate refused already
    compiled = result.compiled.subtasks
    assert all(s.root is None or s.root.reason != "ungrounded" for s in compiled)  # R208
    docks = [s.index for s in compiled if isinstance(s.action, DockAction)]
    assert all(any(s.kind == "motion" for s in compiled[:i]) for i in docks)  # R308
    attach = result.compiled.operation.start.attach
    if attach is not None:  # R306, R307: the start holds on to an object without waypoints
        obj = report.load.objects().get(attach.to.partition("/")[0])
        assert obj is not None and not obj.waypoints, attach


def test_the_unmutated_examples_validate_and_compile() -> None:
    """The base of the property: every example operation and valid corpus file validates
    and compiles as it is (the mutants start from them)."""
    expected = [p for p in SOURCES if p.parent.name != "invalid"]
    for source in expected:
        data = _standalone(source)
        assert data is not None, source
        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "op.yaml"
            path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
            (report,) = validate_files([path])
        assert not report.has_errors, (source, [str(d) for d in report.diagnostics])
        assert compile_report(report).compiled is not None, source
    assert len(expected) == 5
