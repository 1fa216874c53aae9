"""Property test: no fuzzed operation makes validate, compile, plan or run end as "a bug of
r2op" (exit 70): each command ends with a diagnostic and one of its documented exit codes.

The operations are mutations of the tutorial's first operation that mostly stay valid, so
that plan and run get to work on them: numbers moved, frames swapped, keys dropped, values
of the wrong kind. Bounded by the number of examples (``R2OP_FUZZ_CLI_EXAMPLES``, 10 by
default); each plan is bounded by the planner's iteration budgets.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from r2op.cli import app
from tests.fuzz_paths import data_paths

REPO = Path(__file__).resolve().parents[2]
DATA: dict[str, Any] = yaml.safe_load((REPO / "operations" / "first_reach.yaml").read_text())
FRAMES = [
    "r2/right_palm", "r2/left_palm", "r2/waist_center", "r2/left_leg/gripper/tip",
    "r2/right_leg/gripper/tip", "world", "handrail_3", "handrail_3/grasp", "ctb", "nowhere",
]  # fmt: skip
DOCUMENTED = {0, 1, 2, 3, 4, 74}


PATHS = data_paths(DATA)
values = st.one_of(
    st.floats(-2.0, 2.0),
    st.sampled_from(FRAMES),
    st.sampled_from([0, -1, 1e-300, 1e300, float("inf"), None, True, "stow", [], {}]),
    st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3),
)


def _mutate(data: Any, path: tuple[Any, ...], kind: str, value: Any) -> None:
    parent: Any = data
    try:
        for element in path[:-1]:
            parent = parent[element]
        if kind == "set":
            parent[path[-1]] = value
        else:
            del parent[path[-1]]
    except (KeyError, IndexError, TypeError):
        pass


@pytest.mark.slow
@settings(
    max_examples=int(os.environ.get("R2OP_FUZZ_CLI_EXAMPLES", "10")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(
    st.lists(
        st.tuples(st.sampled_from(PATHS), st.sampled_from(["set", "set", "delete"]), values),
        min_size=1,
        max_size=3,
    )
)
def test_no_command_ends_as_a_bug(
    tmp_path_factory: pytest.TempPathFactory, mutations: list[tuple[tuple[Any, ...], str, Any]]
) -> None:
    folder = tmp_path_factory.mktemp("fuzz")
    shutil.copytree(REPO / "operations" / "scenes", folder / "scenes")
    data = yaml.safe_load(yaml.safe_dump(DATA))
    for path, kind, value in mutations:
        _mutate(data, path, kind, value)
    operation = folder / "op.yaml"
    operation.write_text(yaml.safe_dump(data, sort_keys=False))
    runner = CliRunner()
    for arguments in (
        ["validate", str(operation)],
        ["compile", str(operation), "-o", str(folder / "c.yaml")],
        ["plan", str(operation), "-o", str(folder / "p.json")],
        ["run", str(operation), "--log", str(folder / "r.mcap")],
    ):
        result = runner.invoke(app, arguments)
        unexpected = result.exception is not None and not isinstance(result.exception, SystemExit)
        assert not unexpected, (arguments[0], operation.read_text(), result.exception)
        assert result.exit_code in DOCUMENTED, (arguments[0], result.exit_code, result.output)
        assert "bug of r2op" not in result.output, (arguments[0], result.output)
