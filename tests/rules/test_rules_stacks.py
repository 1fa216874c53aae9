"""The shared constraint analysis (r2op.analysis.stacks): entries, merging, sequencing state."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from r2op.analysis.entries import SubtaskConstraints
from r2op.analysis.stacks import collect
from r2op.analysis.volumes import Solid, disjoint, inside, point_outside
from r2op.language.load import load_operation
from r2op.language.models import SphereVolume
from r2op.robot.folder import RobotFolder

CORPUS = Path(__file__).resolve().parents[1] / "corpus" / "valid"


@pytest.fixture(scope="module")
def robot() -> RobotFolder:
    return RobotFolder.read("r2c6")


@pytest.fixture(scope="module")
def ctb(robot: RobotFolder) -> list[SubtaskConstraints]:
    load = load_operation(CORPUS / "ctb_retrieval.yaml")
    assert load.operation is not None
    found, diagnostics = collect(load, robot)
    assert diagnostics == []
    return found


def test_one_entry_list_per_subtask(ctb: list[SubtaskConstraints]) -> None:
    names = [s.name for s in ctb]
    assert names[:3] == ["approach-rack", "dock-right", "grab-strap"]
    assert [s.action for s in ctb] == [False, True, False, True, True, False, True, False, False]


def test_fixed_links_are_tight_global_constraints(ctb: list[SubtaskConstraints]) -> None:
    (fixed,) = ctb[0].fixed
    assert (fixed.frame, fixed.base, fixed.relative, fixed.origin) == (
        "r2/left_leg/gripper/tip",
        "world",
        False,
        "fixed",
    )
    assert fixed.target == "current"
    assert fixed.position == SphereVolume(sphere=0.001)
    assert fixed.orientation == (0.005, 0.005, 0.005)
    assert ctb[0].root == "r2/left_leg/gripper/tip"


def test_named_and_inline_entries(ctb: list[SubtaskConstraints]) -> None:
    (argos,) = ctb[0].path
    assert argos.name == "argos" and argos.relative
    assert argos.orientation == (0.005, 0.005, math.inf)
    assert [g.base for g in ctb[0].goal] == ["ctb", "handrail_2"]
    assert all(not g.relative for g in ctb[0].goal)
    orders = [e.order for e in (*ctb[0].fixed, *ctb[0].path, *ctb[0].goal)]
    assert orders == sorted(set(orders))
    assert argos.span is not None and argos.span.line > 1


def test_docked_gripper_becomes_fixed_and_grasp_makes_relative(
    ctb: list[SubtaskConstraints],
) -> None:
    grab = ctb[2]
    assert grab.docked == frozenset({"r2/right_leg/gripper/tip"})
    assert [f.frame for f in grab.fixed] == ["r2/left_leg/gripper/tip", "r2/right_leg/gripper/tip"]
    pull = ctb[5]
    assert pull.held == frozenset({"ctb"}) and dict(pull.attachments) == {"ctb": "r2/right_palm"}
    ctb_entry = next(e for e in pull.path if e.frame == "ctb")
    assert ctb_entry.relative
    assert ctb[7].held == frozenset()


def test_waypoint_goals_carry_contact_allowances(ctb: list[SubtaskConstraints]) -> None:
    grab = ctb[2]
    assert grab.goal == ()
    assert [w.index for w in grab.waypoint_goals] == [0, 1]
    first, second = grab.waypoint_goals
    assert not first.contact and first.allow == ()
    assert second.contact and ("r2/right_index_*", "ctb") in second.allow
    assert first.goal[0].base == "ctb/strap_front" and first.goal[0].frame == "r2/right_palm"
    assert len(grab.goal_stacks()) == 2


def test_collect_on_a_failed_load_is_empty(robot: RobotFolder, tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("version: 1\n")
    assert collect(load_operation(path), robot) == ([], [])


BOX = Solid("box", (0.1, 0.1, 0.1))
BALL = Solid("sphere", (0.05, 0.05, 0.05))
CYL = Solid("cylinder", (0.05, 0.05, 0.2))


@pytest.mark.parametrize(
    ("inner", "outer", "d", "expected"),
    [
        (BALL, BOX, (0.0, 0.0, 0.0), True),
        (BALL, BOX, (0.06, 0.0, 0.0), False),
        (BOX, BALL, (0.0, 0.0, 0.0), False),
        (BALL, CYL, (0.0, 0.0, 0.15), True),
        (BALL, CYL, (0.0, 0.0, 0.16), False),
        (CYL, BOX, (0.0, 0.0, 0.0), False),
        (BOX, Solid("sphere", (0.18, 0.18, 0.18)), (0.0, 0.0, 0.0), True),
    ],
)
def test_inside(inner: Solid, outer: Solid, d: tuple[float, float, float], expected: bool) -> None:
    assert inside(inner, outer, d) is expected


@pytest.mark.parametrize(
    ("a", "b", "d", "expected"),
    [
        (BOX, BALL, (0.15, 0.0, 0.0), False),
        (BOX, BALL, (0.16, 0.0, 0.0), True),
        (BOX, BALL, (0.14, 0.14, 0.0), True),  # beyond the corner's rounding
        (CYL, BALL, (0.0, 0.0, 0.26), True),
        (CYL, CYL, (0.09, 0.0, 0.0), False),
        (BOX, CYL, (0.0, 0.0, 0.31), True),
    ],
)
def test_disjoint(a: Solid, b: Solid, d: tuple[float, float, float], expected: bool) -> None:
    assert disjoint(a, b, d) is expected
    assert disjoint(b, a, (-d[0], -d[1], -d[2])) is expected


def test_point_outside() -> None:
    assert point_outside(SphereVolume(sphere=0.1), (0.3, 0.0, 0.0)) == pytest.approx(0.2)
    assert point_outside(SphereVolume(sphere=0.1), (0.05, 0.0, 0.0)) == 0.0


def test_opening_the_hand_that_holds_an_object_lets_go_of_it() -> None:
    from r2op.analysis.stacks import collect
    from r2op.language.load import load_operation_text
    from r2op.robot.folder import RobotFolder

    text = """\
version: 1
name: let-go
robot: r2c6
objects:
  box: {pose: {xyz: [0.5, 0, 0]}, shapes: [{box: [0.1, 0.1, 0.1]}]}
subtasks:
  - name: take
    action: {grasp: r2/right_palm, object: box}
  - name: open
    action: {gripper: r2/right_palm, command: open}
  - name: take-again
    action: {grasp: r2/right_palm, object: box}
"""
    load = load_operation_text(text, "let-go.yaml")
    assert load.operation is not None, load.diagnostics
    stacks, diagnostics = collect(load, RobotFolder.read("r2c6"))
    assert [s.held for s in stacks] == [frozenset(), {"box"}, frozenset()]
    assert not [d for d in diagnostics if d.code == "R302"]
