"""Property tests: random and mutated operations give diagnostics through every rule, never
an exception (R2OP_RAISE_INTERNAL=1 is set, so a crashing rule fails the test)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from r2op.check.validate import ValidationReport, validate_files
from tests.fuzz_paths import data_paths

CTB = Path(__file__).resolve().parents[1] / "corpus" / "valid" / "ctb_retrieval.yaml"
DATA: dict[str, Any] = yaml.safe_load(CTB.read_text(encoding="utf-8"))
FUZZ = settings(
    max_examples=int(os.environ.get("R2OP_FUZZ_EXAMPLES", "60")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
NAMES = [
    "world", "ctb", "ctb/strap_front", "ctb/right_grasp", "handrail_1", "handrail_2",
    "handrail_1/grasp", "r2/left_palm", "r2/right_palm", "r2/waist_center", "r2/pelvis",
    "r2/left_leg/gripper/tip", "r2/right_leg/gripper/tip", "r2/right_leg/gripper", "argos",
    "hold_ctb", "stow", "ready", "current", "right_hand", "left_foot", "r2/*", "*",
]  # fmt: skip


def validate(text: str) -> ValidationReport:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "op.yaml"
        path.write_text(text, encoding="utf-8")
        (report,) = validate_files([path])
    return report


def check(report: ValidationReport) -> None:
    assert list(report.diagnostics) == sorted(report.diagnostics)
    for d in report.diagnostics:
        assert d.code[0] != "X", d
        assert d.message and d.span is not None, d


PATHS = data_paths(DATA)
scalars = st.one_of(
    st.sampled_from(NAMES),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-3, 3),
    st.none(),
    st.booleans(),
)
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3),
        st.dictionaries(
            st.sampled_from(["frame", "relative_to", "target", "position", "sphere", "box",
                             "orientation", "tolerance", "xyz", "grasp", "object", "release",
                             "dock", "onto", "joints", "pose", "waypoints"]),
            inner,
            max_size=3,
        ),
    ),
    max_leaves=6,
)  # fmt: skip


def _mutate(data: Any, path: tuple[Any, ...], kind: str, value: Any) -> None:
    parent: Any = data
    try:
        for element in path[:-1]:
            parent = parent[element]
        last = path[-1]
        if kind == "set":
            parent[last] = value
        elif kind == "delete":
            del parent[last]
        elif kind == "copy" and isinstance(parent, list):
            parent.append(yaml.safe_load(yaml.safe_dump(parent[last])))
        elif isinstance(parent, dict):
            parent[f"extra_{len(parent)}"] = value
    except (AttributeError, KeyError, IndexError, TypeError):
        pass


@FUZZ
@given(
    st.lists(
        st.tuples(
            st.sampled_from(PATHS), st.sampled_from(["set", "delete", "add", "copy"]), values
        ),
        min_size=1,
        max_size=4,
    )
)
def test_structural_mutations(mutations: list[tuple[tuple[Any, ...], str, Any]]) -> None:
    data = yaml.safe_load(yaml.safe_dump(DATA))
    for path, kind, value in mutations:
        _mutate(data, path, kind, value)
    check(validate(yaml.safe_dump(data, sort_keys=False)))


@FUZZ
@given(st.permutations(range(len(DATA["subtasks"]))), st.data())
def test_reordered_and_renamed_subtasks(order: list[int], draw: st.DataObject) -> None:
    data = yaml.safe_load(yaml.safe_dump(DATA))
    data["subtasks"] = [data["subtasks"][i] for i in order]
    for subtask in data["subtasks"]:
        for key in ("fixed", "path"):
            if key in subtask and draw.draw(st.booleans()):
                subtask[key] = draw.draw(st.lists(st.sampled_from(NAMES), max_size=3))
    check(validate(yaml.safe_dump(data, sort_keys=False)))


@FUZZ
@given(st.text(max_size=200))
def test_random_text(text: str) -> None:
    check(validate(text))
