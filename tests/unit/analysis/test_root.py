"""Choosing a subtask's root frame and moving joints."""

from __future__ import annotations

import pytest

from r2op.analysis.root import choose_root
from r2op.robot.folder import RobotFolder

LEFT_FOOT = "r2/left_leg/gripper/tip"
RIGHT_FOOT = "r2/right_leg/gripper/tip"
TORSO = "r2/waist_center"


@pytest.fixture(scope="module")
def r2() -> RobotFolder:
    return RobotFolder.read("r2c6")


def test_a_hand_goal_is_rooted_at_the_torso_and_moves_only_that_arm(r2: RobotFolder) -> None:
    choice = choose_root(
        r2.graph,
        TORSO,
        moved=["r2/right_palm"],
        constrained=[LEFT_FOOT, RIGHT_FOOT, TORSO],
        held=[LEFT_FOOT, RIGHT_FOOT],
    )
    assert (choice.root, choice.reason, choice.floating_base) == (TORSO, "upper-body", False)
    assert choice.joints == r2.groups["right_arm"]


def test_a_bimanual_hold_moves_both_arms_from_the_torso(r2: RobotFolder) -> None:
    choice = choose_root(
        r2.graph,
        TORSO,
        moved=["r2/right_palm"],
        constrained=["r2/left_palm", "r2/right_palm", LEFT_FOOT],
        held=[LEFT_FOOT],
    )
    assert choice.reason == "upper-body"
    assert set(choice.joints) == set(r2.groups["arms"])


def test_a_torso_goal_is_rooted_at_the_held_foot_and_moves_the_stance_leg(
    r2: RobotFolder,
) -> None:
    choice = choose_root(r2.graph, TORSO, moved=[TORSO], constrained=[TORSO], held=[LEFT_FOOT])
    assert (choice.root, choice.reason, choice.floating_base) == (LEFT_FOOT, "held", True)
    assert set(choice.joints) == {*r2.groups["left_leg"], "r2/waist/joint0"}
    assert choice.joints[0] == "r2/left_leg/joint6"  # from the root outwards


def test_with_both_feet_held_a_torso_goal_moves_both_legs(r2: RobotFolder) -> None:
    choice = choose_root(
        r2.graph, TORSO, moved=[TORSO], constrained=[], held=[RIGHT_FOOT, LEFT_FOOT]
    )
    assert choice.root == RIGHT_FOOT  # equally near the torso: the first held wins
    assert set(choice.joints) == {*r2.groups["legs"], "r2/waist/joint0"}


def test_a_swing_foot_goal_moves_the_swing_leg_from_the_stance_foot(r2: RobotFolder) -> None:
    choice = choose_root(r2.graph, TORSO, moved=[RIGHT_FOOT], constrained=[TORSO], held=[LEFT_FOOT])
    assert choice.root == LEFT_FOOT
    assert set(choice.joints) == {*r2.groups["legs"], "r2/waist/joint0"}


def test_nothing_held_is_ungrounded_unless_free_floating(r2: RobotFolder) -> None:
    assert choose_root(r2.graph, TORSO, moved=[TORSO], constrained=[], held=[]).reason == (
        "ungrounded"
    )
    free = choose_root(r2.graph, TORSO, moved=[TORSO], constrained=[], held=[], free_floating=True)
    assert (free.reason, free.floating_base) == ("free-floating", True)


def test_planar_arm_tip_goal_is_rooted_at_its_base() -> None:
    planar = RobotFolder.read("planar3")
    choice = choose_root(planar.graph, planar.torso, moved=["tip"], constrained=[], held=[])
    assert (choice.root, choice.joints) == ("base", ("joint1", "joint2", "joint3"))


def test_the_choice_is_memoised_until_the_graph_changes() -> None:
    """The same arguments give the same (shared) choice; a changed graph chooses again."""
    from r2op.robot.graph import Edge

    graph = RobotFolder.read("planar3").graph.copy()
    first = choose_root(graph, "base", moved=["tip"], constrained=(f for f in ["tip"]), held=[])
    again = choose_root(graph, "base", moved=("tip",), constrained=["tip"], held=())
    assert again is first
    assert first.joints == ("joint1", "joint2", "joint3")
    graph.add_edge(Edge("link2", "link3", "joint3", moves=False))  # joint3 now rigid
    changed = choose_root(graph, "base", moved=["tip"], constrained=["tip"], held=[])
    assert changed.joints == ("joint1", "joint2")
