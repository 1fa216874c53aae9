"""The kinematic graph: edges, distances, paths and chains."""

from __future__ import annotations

import pytest

from r2op.errors import FrameNotFound
from r2op.robot.folder import RobotFolder
from r2op.robot.graph import Edge, KinematicGraph


@pytest.fixture(scope="module")
def r2_graph() -> KinematicGraph:
    return RobotFolder.read("r2c6").graph


def test_planar_graph_is_a_chain() -> None:
    graph = RobotFolder.read("planar3").graph
    assert graph.distances("base") == {"base": 0, "link1": 1, "link2": 2, "link3": 3, "tip": 4}
    assert graph.moving_joints_between("tip", "base") == ["joint3", "joint2", "joint1"]
    assert graph.moving_joints_between("base", "tip") == ["joint1", "joint2", "joint3"]
    assert graph.ancestors("link2") == ["link2", "link1", "base"]


def test_r2_leg_and_arm_chains_have_seven_joints(r2_graph: KinematicGraph) -> None:
    assert len(r2_graph.moving_joints_between("r2/pelvis", "r2/left_leg/gripper/tip")) == 7
    between_feet = r2_graph.moving_joints_between(
        "r2/left_leg/gripper/tip", "r2/right_leg/gripper/tip"
    )
    assert len(between_feet) == 14 and between_feet[0] == "r2/left_leg/joint6"
    assert len(r2_graph.moving_joints_between("r2/left_palm", "r2/right_palm")) == 14
    foot_to_palm = r2_graph.moving_joints_between("r2/left_leg/gripper/tip", "r2/left_palm")
    assert len(foot_to_palm) == 15 and "r2/waist/joint0" in foot_to_palm


def test_distances_are_symmetric_and_extra_edges_shorten_them(
    r2_graph: KinematicGraph,
) -> None:
    a, b = "r2/left_palm", "r2/right_palm"
    assert r2_graph.distances(a)[b] == r2_graph.distances(b)[a]
    assert r2_graph.distances(a, extra=[(a, b)])[b] == 1


def test_extending_a_copy_leaves_the_original(r2_graph: KinematicGraph) -> None:
    graph = r2_graph.copy()
    graph.add_edge(Edge("r2/right_palm", "ctb"))
    assert "ctb" in graph and "ctb" not in r2_graph
    assert graph.subtree("r2/right_palm")[-1] == "ctb"


def test_unknown_frames_are_reported_with_suggestions(r2_graph: KinematicGraph) -> None:
    with pytest.raises(FrameNotFound, match="r2/left_palm"):
        r2_graph.distances("r2/left_plam")


def test_frames_in_different_trees_have_no_path() -> None:
    graph = KinematicGraph()
    graph.add_edge(Edge("a", "b"))
    graph.add_frame("c")
    with pytest.raises(ValueError, match="not connected"):
        graph.path("b", "c")


def test_cached_queries_follow_changes_of_the_graph() -> None:
    from r2op.robot.graph import Edge, KinematicGraph

    graph = KinematicGraph()
    graph.add_edge(Edge("a", "b", "j1", True))
    assert graph.distances("a") == {"a": 0, "b": 1}
    assert graph.subtree("a") == ["a", "b"] and graph.moving_joints_between("a", "b") == ["j1"]
    graph.add_edge(Edge("b", "c", "j2", True))  # every cached answer is stale now
    assert graph.distances("a") == {"a": 0, "b": 1, "c": 2}
    assert graph.subtree("a") == ["a", "b", "c"] and "c" in graph.subtree_set("a")
    assert graph.moving_joints_between("a", "c") == ["j1", "j2"]
    assert graph.adjacency()["b"] == ["a", "c"]
    copy = graph.copy()
    copy.add_frame("d")
    assert "d" not in graph.adjacency() and "d" in copy.adjacency()
    assert graph.cached(("k",), lambda: 1) == 1 and graph.cached(("k",), lambda: 2) == 1
