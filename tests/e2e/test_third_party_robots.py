"""Robots nobody here described: the kernel and the planner on example-robot-data's Panda
arm and Talos humanoid, used through the installed package (its URDFs and SRDF).

Each robot folder holds only a ``robot.yaml`` written here (groups, limits) naming the
installed URDF, so these plan constrained motions in the planner's API without collision
checks; ``test_robot_import.py`` imports the same robots with their collision models through
the CLI and validates, plans and runs an operation on Talos.
"""

from __future__ import annotations

import sysconfig
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from r2op.plan.constraints import FrameRef, PoseConstraint, PositionVolume, violations
from r2op.plan.planner import PlanningOptions, PlanningProblem, plan
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot
from tests.unit.plan.test_kernel import frames_agree

ROBOTS = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix/share/example-robot-data/robots"
PANDA = ROBOTS / "panda_description/urdf/panda.urdf"
TALOS = ROBOTS / "talos_data/robots/talos_reduced.urdf"
TALOS_SRDF = ROBOTS / "talos_data/srdf/talos.srdf"
INF = float("inf")

pytestmark = pytest.mark.skipif(
    not PANDA.is_file() or not TALOS.is_file(),
    reason="example-robot-data is not installed (pip install example-robot-data)",
)

PANDA_YAML = """\
name: panda
urdf: {urdf}
base: panda_link0
groups:
  arm: {{chain: [panda_link0, panda_link8]}}
limits:
  velocity: {{"*": 1.0}}
  acceleration: {{"*": 2.0}}
"""

TALOS_YAML = """\
name: talos
urdf: {urdf}
base: base_link
torso: torso_2_link
groups:
  left_leg: {{chain: [base_link, left_sole_link]}}
  right_leg: {{chain: [base_link, right_sole_link]}}
  torso: {{chain: [base_link, torso_2_link]}}
  right_arm: {{chain: [torso_2_link, gripper_right_base_link]}}
  reach: {{groups: [left_leg, right_leg, torso, right_arm], floating_base: true}}
limits:
  velocity: {{"*": 1.0}}
  acceleration: {{"*": 2.0}}
"""


def _robot(folder: Path, text: str, urdf: Path) -> Robot:
    folder.mkdir()
    (folder / "robot.yaml").write_text(text.format(urdf=urdf))
    return Robot.load(str(folder))


@pytest.fixture(scope="module")
def panda(tmp_path_factory: pytest.TempPathFactory) -> Robot:
    return _robot(tmp_path_factory.mktemp("robots") / "panda", PANDA_YAML, PANDA)


@pytest.fixture(scope="module")
def talos(tmp_path_factory: pytest.TempPathFactory) -> Robot:
    return _robot(tmp_path_factory.mktemp("robots") / "talos", TALOS_YAML, TALOS)


def _held(kin: Kinematics, link: str, position: float, orientation: float) -> PoseConstraint:
    return PoseConstraint(
        f"held {link}",
        FrameRef(link),
        FrameRef.world(),
        kin.pose(link),
        PositionVolume.of_sphere(position),
        np.full(3, orientation),
    )


def _moved(kin: Kinematics, link: str, shift: list[float]) -> PoseConstraint:
    target = kin.pose(link).copy()
    target[:3, 3] += shift
    return PoseConstraint(
        f"{link} goal", FrameRef(link), FrameRef.world(), target, PositionVolume.of_box((0.02,) * 3)
    )


def _check(problem: PlanningProblem, options: PlanningOptions) -> None:
    """It plans; every sample keeps the path stack (reference maths), the end meets the goal."""
    result = plan(problem, options)
    assert result.status == "ok", result.message
    trajectory = result.trajectory
    assert trajectory is not None and trajectory.duration > 0
    kin = Kinematics(problem.robot)
    for q in trajectory.q[:: max(1, len(trajectory.q) // 200)]:
        assert problem.robot.within_limits(q, 1e-9)
        kin.update(q)
        for constraint in (*problem.path_globals, *problem.path_relatives):
            position, orientation = violations(kin, constraint)
            assert position <= 1e-4 and orientation <= 1e-4, constraint.name
    kin.update(trajectory.q[-1])
    for constraint in (*problem.goal_globals, *problem.goal_relatives):
        position, orientation = violations(kin, constraint)
        assert position <= 1e-4 and orientation <= 1e-4, constraint.name


@pytest.mark.parametrize("which", ["panda", "talos"])
def test_the_kernel_places_third_party_frames_as_pinocchio_does(
    which: str, panda: Robot, talos: Robot
) -> None:
    robot = panda if which == "panda" else talos
    frames_agree(
        robot, robot.frame_names[:: max(1, len(robot.frame_names) // 12)], np.random.default_rng(0)
    )


def test_panda_moves_its_hand_sideways_holding_it_level(panda: Robot) -> None:
    """The hand's orientation held within 0.02 rad (our projection), 25 cm sideways."""
    ready = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785, 0.02, 0.02]  # Franka's ready pose
    start = panda.configuration(dict(zip(panda.joint_names, ready, strict=True)))
    kin = Kinematics(panda)
    kin.update(start)
    level = PoseConstraint(
        "hand level",
        FrameRef("panda_hand"),
        FrameRef.world(),
        kin.pose("panda_hand"),
        None,
        [0.02] * 3,
    )
    problem = PlanningProblem(
        robot=panda,
        start=start,
        joints=panda.group("arm"),
        floating_base=False,
        path_globals=(level,),
        goal_globals=(level, _moved(kin, "panda_hand", [0.0, 0.25, 0.0])),
        name="panda sideways",
    )
    _check(problem, PlanningOptions(seed=3))


def test_talos_reaches_forward_on_both_soles_with_its_torso_upright(talos: Robot) -> None:
    """Both soles fixed, the torso upright (tilt within 0.01 rad, yaw free), the right hand
    15 cm forward: the legs, torso and arm move with the floating base, from half-sitting
    (the SRDF's group state, read by pinocchio)."""
    model = talos.model.copy()
    pin.loadReferenceConfigurations(model, str(TALOS_SRDF), False)
    start = np.array(model.referenceConfigurations["half_sitting"])
    assert talos.within_limits(start)
    kin = Kinematics(talos)
    kin.update(start)
    soles = (
        _held(kin, "left_sole_link", 0.001, 0.005),
        _held(kin, "right_sole_link", 0.001, 0.005),
    )
    upright = PoseConstraint(
        "torso upright",
        FrameRef("torso_2_link"),
        FrameRef.world(),
        kin.pose("torso_2_link"),
        None,
        [0.01, 0.01, INF],
    )
    problem = PlanningProblem(
        robot=talos,
        start=start,
        joints=talos.group("reach"),
        floating_base=True,
        path_globals=(*soles, upright),
        goal_globals=(*soles, upright, _moved(kin, "gripper_right_base_link", [0.15, 0.0, 0.0])),
        name="talos reach",
    )
    _check(problem, PlanningOptions(seed=2))
