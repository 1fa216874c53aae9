"""Loading robot folders: names, groups, poses, limits and helpful errors."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from r2op.errors import FrameNotFound, JointNotFound, RobotDescriptionError, RobotNotFound
from r2op.robot.folder import RobotFolder, available_robots
from r2op.robot.model import GroupNotFound, PoseNotFound, Robot

R2_FRAMES = [
    "r2/waist_center",
    "r2/left_palm",
    "r2/right_palm",
    "r2/left_leg/gripper/tip",
    "r2/right_leg/gripper/tip",
]


@pytest.fixture(scope="module")
def r2() -> Robot:
    return Robot.load("r2c6")


def test_r2_has_a_floating_base_and_29_joints(r2: Robot) -> None:
    assert (r2.nq, r2.nv, len(r2.joint_names)) == (36, 35, 29)
    for frame in R2_FRAMES:
        r2.frame_id(frame)
    assert "r2/left_leg/joint0" in r2.joint_names


def test_r2_groups_resolve_to_their_chains(r2: Robot) -> None:
    assert r2.group("left_leg") == tuple(f"r2/left_leg/joint{i}" for i in range(7))
    assert r2.group("torso") == ("r2/waist/joint0",)
    assert len(r2.group("left_arm")) == 7
    assert r2.group("left_arm")[-2:] == ("r2/left_arm/wrist/pitch", "r2/left_arm/wrist/yaw")
    assert set(r2.group("whole_body")) == set(r2.joint_names)
    assert r2.group_floats_base("whole_body")
    assert not r2.group_floats_base("left_arm")


@pytest.mark.parametrize("pose", ["stow", "ready"])
def test_named_poses_are_complete_and_within_limits(r2: Robot, pose: str) -> None:
    q = r2.configuration(pose=pose)
    assert r2.within_limits(q)
    assert set(r2.pose(pose)) == set(r2.joint_names)


def test_trajectory_limits_are_positive_for_every_joint(r2: Robot) -> None:
    assert r2.velocity_limit.shape == (29,)
    assert np.all(r2.velocity_limit > 0) and np.all(r2.acceleration_limit > 0)


def test_misspelt_names_get_suggestions(r2: Robot) -> None:
    with pytest.raises(FrameNotFound, match='did you mean "r2/left_palm"'):
        r2.frame_id("r2/left_plam")
    with pytest.raises(JointNotFound, match="r2/waist/joint0"):
        r2.joint_index("r2/waist/joint1")
    with pytest.raises(PoseNotFound, match='"stow"'):
        r2.pose("stowe")
    with pytest.raises(GroupNotFound, match='"left_arm"'):
        r2.group("left_amr")
    with pytest.raises(RobotNotFound, match="r2c6"):
        Robot.load("r2c7")


def test_available_robots_lists_the_shipped_folders() -> None:
    assert {"r2c6", "planar3"} <= set(available_robots())


def test_random_configurations_stay_within_limits(r2: Robot) -> None:
    rng = np.random.default_rng(0)
    for _ in range(100):
        assert r2.within_limits(r2.random_configuration(rng))


def _copy_planar(tmp_path: Path) -> Path:
    folder = tmp_path / "planar3"
    shutil.copytree(Path(__file__).resolve().parents[3] / "robots" / "planar3", folder)
    return folder


def test_inconsistent_robot_yaml_lists_every_problem(tmp_path: Path) -> None:
    folder = _copy_planar(tmp_path)
    text = (folder / "robot.yaml").read_text()
    text = text.replace("tip: tip", "tip: tipp").replace("joint3: -2.0", "joint3: -9.0")
    (folder / "robot.yaml").write_text(text)
    with pytest.raises(RobotDescriptionError) as error:
        RobotFolder.read(str(folder))
    assert "tip tipp is not a link" in str(error.value)
    assert "joint3=-9.0 outside" in str(error.value)


def test_unknown_keys_in_robot_yaml_are_refused(tmp_path: Path) -> None:
    folder = _copy_planar(tmp_path)
    (folder / "robot.yaml").write_text((folder / "robot.yaml").read_text() + "colour: red\n")
    with pytest.raises(RobotDescriptionError, match="colour"):
        RobotFolder.read(str(folder))


def test_robot_found_through_the_search_path(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    folder = _copy_planar(tmp_path)
    (folder.parent / "elsewhere").mkdir()
    monkeypatch.setenv("R2OP_ROBOT_PATH", str(folder.parent))
    assert RobotFolder.read("planar3", base_dir=folder.parent / "elsewhere").path == folder
