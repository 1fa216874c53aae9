"""The compiler: roots, stacks, ACM, determinism, golden output, diagnostics."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml

from r2op.check.validate import validate_file
from r2op.codes import UNGROUNDED
from r2op.compile.compiler import CompiledOperation, compile_file
from r2op.compile.output import to_json, to_yaml

REPO = Path(__file__).resolve().parents[3]
GOLDEN = REPO / "tests" / "golden"
EXAMPLES = sorted((REPO / "tests" / "corpus" / "valid").glob("*.yaml")) + sorted(
    (REPO / "operations").glob("*.yaml")
)


def _compiled(path: Path) -> CompiledOperation:
    result = compile_file(path.relative_to(REPO) if path.is_absolute() else path)
    assert result.compiled is not None, [str(d) for d in result.diagnostics]
    return result.compiled


@pytest.fixture(autouse=True)
def _at_repo(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(REPO)  # compiled output names files relative to the repo root


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_examples_compile_to_their_golden_output(path: Path) -> None:
    text = to_yaml(_compiled(path))
    golden = GOLDEN / f"{path.parent.name}-{path.stem}.compiled.yaml"
    updating = os.environ.get("R2OP_UPDATE_GOLDEN") == "1"
    if updating and (not golden.is_file() or golden.read_text(encoding="utf-8") != text):
        golden.write_text(text, encoding="utf-8")  # never a silent pass: review the diff
        pytest.fail(f"wrote {golden.name}; review its diff, then run without the variable")
    assert golden.is_file(), f"no golden file; run with R2OP_UPDATE_GOLDEN=1 to write {golden}"
    assert text == golden.read_text(encoding="utf-8"), (
        f"{path.name} compiles differently from {golden.name}; if intended, regenerate with "
        "R2OP_UPDATE_GOLDEN=1"
    )


def test_output_is_byte_identical_across_processes() -> None:
    path = "tests/corpus/valid/ctb_retrieval.yaml"
    script = (
        "import sys; from r2op.compile.compiler import compile_file; "
        "from r2op.compile.output import to_json; "
        f"sys.stdout.write(to_json(compile_file({path!r}).compiled))"
    )
    runs = [
        subprocess.run(
            [sys.executable, "-c", script],
            capture_output=True,
            text=True,
            check=True,
            env={**os.environ, "PYTHONHASHSEED": seed},
        ).stdout
        for seed in ("1", "2")
    ]
    assert runs[0] == runs[1] == to_json(_compiled(REPO / path))


def test_the_ctb_carry_sorts_as_in_the_paper() -> None:
    """Rooted at the torso, the right palm goal (11 edges away) precedes the fixed feet (14),
    and every global precedes the relative constraint on the held bag."""
    compiled = _compiled(REPO / "tests" / "corpus" / "valid" / "ctb_retrieval.yaml")
    pull = compiled.subtask("pull-ctb")
    frames = [(e.kind, e.entry.frame, e.entry.base) for e in pull.goal_stack]
    globals_ = [f for f in frames if f[0] == "global"]
    relatives = [f for f in frames if f[0] == "relative"]
    assert frames == globals_ + relatives
    assert globals_[0] == ("global", "r2/right_palm", "world")
    assert {f[1] for f in globals_[1:]} == {"r2/left_leg/gripper/tip", "r2/right_leg/gripper/tip"}
    assert ("relative", "ctb", "r2/right_palm") in relatives
    assert pull.root is not None and pull.root.root == "r2/waist_center"


def test_roots_and_moving_joints_per_subtask() -> None:
    compiled = _compiled(REPO / "tests" / "corpus" / "valid" / "ctb_retrieval.yaml")
    approach = compiled.subtask("approach-rack")
    assert approach.root is not None
    assert approach.root.root == "r2/left_leg/gripper/tip"
    assert approach.root.floating_base
    grab = compiled.subtask("grab-strap")
    assert grab.root is not None and grab.root.reason == "upper-body"
    assert all(j.startswith("r2/right_arm/") for j in grab.root.joints)
    assert [w.contact for w in grab.waypoints] == [False, True]


def test_acm_changes_accumulate_with_grasp_and_contact_allowances() -> None:
    compiled = _compiled(REPO / "tests" / "corpus" / "valid" / "ctb_retrieval.yaml")
    pull = compiled.subtask("pull-ctb")
    rules = [(verdict, a, b) for verdict, a, b, _ in pull.acm]
    assert ("allow", "r2/right_leg/gripper/*", "handrail_2") in rules
    assert ("allow", "r2/right_index_*", "ctb") in rules  # the contact waypoint
    assert rules[-1] == ("forbid", "r2/left_leg/gripper/*", "handrail_1")
    assert pull.attached == {"ctb": "r2/right_palm"}


def test_json_has_no_infinity_and_reads_back(tmp_path: Path) -> None:
    compiled = _compiled(REPO / "tests" / "corpus" / "valid" / "ctb_retrieval.yaml")
    assert "Infinity" not in to_json(compiled)
    data = yaml.safe_load(to_yaml(compiled))
    assert data["subtasks"][0]["path_stack"][1]["orientation"][2] == float("inf")


def test_a_motion_with_nothing_holding_the_robot_is_a_diagnostic(tmp_path: Path) -> None:
    path = tmp_path / "floating.yaml"
    path.write_text(
        textwrap.dedent("""\
        version: 1
        name: floating
        robot: r2c6
        subtasks:
          - name: lean
            goal:
              - frame: r2/waist_center
                target: {xyz: [0.1, 0, 0]}
                position: {sphere: 0.05}
        """)
    )
    result = compile_file(path)
    assert result.compiled is None
    (diagnostic,) = [d for d in result.diagnostics if d.code == UNGROUNDED]
    assert diagnostic.span is not None and diagnostic.span.line == 5
    assert UNGROUNDED == "R208"  # the validator's rule: validate reports it before compiling
    assert [d for d in validate_file(path).diagnostics if d.code == UNGROUNDED] == [diagnostic]


@pytest.mark.parametrize(
    ("relative_to", "target", "root", "moves_legs"),  # targets within the right hand's reach
    [
        ("r2/waist_center", "[0.4, 0.3, -0.3]", "r2/waist_center", False),  # the torso
        ("world", "[0.3, 0.35, -0.2]", "r2/waist_center", False),
        ("r2/left_leg/gripper/tip", "[0.5, 0.0, 0.5]", "r2/left_leg/gripper/tip", True),
    ],
)
def test_a_palm_goal_relative_to_a_foot_moves_the_legs(
    tmp_path: Path, relative_to: str, target: str, root: str, moves_legs: bool
) -> None:
    """A hand goal roots the motion at the torso unless it is relative to a frame outside
    the upper body: a palm position in the foot's frame relates the two ends of the body."""
    path = tmp_path / "reach.yaml"
    path.write_text(
        textwrap.dedent(f"""\
        version: 1
        name: reach
        robot: r2c6
        start: {{pose: stow, base: {{}}}}
        subtasks:
          - name: reach
            fixed: [r2/left_leg/gripper/tip]
            goal:
              - frame: r2/right_palm
                relative_to: {relative_to}
                target: {{xyz: {target}}}
                position: {{sphere: 0.02}}
        """)
    )
    result = compile_file(path)
    assert result.compiled is not None, [str(d) for d in result.diagnostics]
    (subtask,) = result.compiled.subtasks
    assert subtask.root is not None and subtask.root.root == root
    legs = [j for j in subtask.root.joints if "/left_leg/" in j]
    assert bool(legs) == moves_legs and subtask.root.floating_base == moves_legs
    assert any(j.startswith("r2/right_arm/") for j in subtask.root.joints)
