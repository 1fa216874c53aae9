"""Pose constraints: semantics of the volumes and tolerances, and finite-difference Jacobians."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pinocchio as pin
import pytest

from r2op.plan import constraints as cs
from r2op.plan.constraints import (
    BoundConstraint,
    FrameRef,
    PoseConstraint,
    PositionVolume,
)
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot

EPS = 1e-7
INF = np.inf


@pytest.fixture(scope="module")
def planar3() -> Robot:
    return Robot.load("planar3")


@pytest.fixture(scope="module")
def r2() -> Robot:
    return Robot.load("r2c6")


def _pose(xyz: tuple[float, float, float], rotvec: tuple[float, float, float]) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = pin.exp3(np.array(rotvec, dtype=float))
    t[:3, 3] = xyz
    return t


def cube(half: float) -> PositionVolume:
    """A closed cube mesh of half-size ``half``, outward-facing triangles."""
    v = half * np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    faces = [
        (0, 1, 3, 2),  # x = −h
        (4, 6, 7, 5),  # x = +h
        (0, 4, 5, 1),  # y = −h
        (2, 3, 7, 6),  # y = +h
        (0, 2, 6, 4),  # z = −h
        (1, 5, 7, 3),  # z = +h
    ]
    triangles = [t for a, b, c, d in faces for t in ((a, b, c), (a, c, d))]
    return PositionVolume.of_mesh(v, triangles)


def _random_state(robot: Robot, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    base = pin.SE3(pin.exp3(rng.normal(size=3)), rng.normal(size=3))
    return robot.random_configuration(rng, base=base)


def _finite_difference(
    kin: Kinematics, q: np.ndarray, value: Callable[[], np.ndarray]
) -> np.ndarray:
    kin.update(q)
    f0 = value()
    columns = []
    for k in range(kin.robot.nv):
        dv = np.zeros(kin.robot.nv)
        dv[k] = EPS
        kin.update(pin.integrate(kin.robot.model, q, dv))
        columns.append((value() - f0) / EPS)
    kin.update(q)
    return np.array(columns).T


def _constraint_at(
    kin: Kinematics,
    frame: FrameRef,
    base: FrameRef,
    displacement: np.ndarray,
    position: PositionVolume | None,
    orientation: np.ndarray | None,
) -> PoseConstraint:
    """A constraint whose target is the current pose ∘ displacement: ``x_p = −R_Dᵀ d``."""
    probe = PoseConstraint("probe", frame, base, np.eye(4))
    rotation, position_now = BoundConstraint(kin.robot, probe).relative_pose(kin)
    current = np.eye(4)
    current[:3, :3], current[:3, 3] = rotation, position_now
    return PoseConstraint("c", frame, base, current @ displacement, position, orientation)


# Displacements D of the target from the current pose, chosen so that every coordinate sits at
# least 5 mm / 5 mrad away from a kink of the residual (checked in the test).
TILTED = _pose((0.1, -0.08, 0.12), (0.3, -0.2, 0.25))
CASES: dict[str, tuple[np.ndarray, PositionVolume | None, np.ndarray | None]] = {
    "box": (TILTED, PositionVolume.of_box((0.05, 0.05, 0.05)), None),
    "box-partly-inside": (TILTED, PositionVolume.of_box((0.05, 0.6, 0.05)), None),
    "sphere": (TILTED, PositionVolume.of_sphere(0.03), None),
    "cylinder": (TILTED, PositionVolume.of_cylinder(0.02, 0.05), None),
    "mesh-vertex": (_pose((-0.1, 0.08, -0.12), (0, 0, 0)), cube(0.03), None),
    "mesh-edge": (_pose((-0.1, -0.1, 0.0), (0, 0, 0)), cube(0.03), None),
    "mesh-face": (_pose((-0.1, -0.01, 0.005), (0, 0, 0)), cube(0.03), None),
    "orientation": (TILTED, None, np.array([0.05, 0.04, 0.03])),
    "orientation-free-z": (TILTED, None, np.array([0.05, 0.05, INF])),
    "orientation-free-x": (TILTED, None, np.array([INF, 0.05, 0.05])),
    "orientation-only-y": (TILTED, None, np.array([INF, 0.05, INF])),
    "combined": (TILTED, PositionVolume.of_box((0.05, 0.05, 0.05)), np.array([0.05, 0.05, 0.1])),
}

OFFSET_A = _pose((0.05, -0.02, 0.1), (0.4, 0.1, -0.3))
OFFSET_B = _pose((-0.3, 0.2, 0.5), (-0.2, 0.5, 0.1))
PAIRS = {
    "planar3": {
        "global": (FrameRef("tip"), FrameRef.world()),
        "relative": (FrameRef("tip"), FrameRef("link1")),
        "offsets-global": (FrameRef("tip", OFFSET_A), FrameRef.world(OFFSET_B)),
        "offsets-relative": (FrameRef("link2", OFFSET_A), FrameRef("link1", OFFSET_B)),
    },
    "r2c6": {
        "global": (FrameRef("r2/right_palm"), FrameRef.world()),
        "relative": (FrameRef("r2/left_palm"), FrameRef("r2/right_palm")),
        "offsets-global": (FrameRef("r2/right_palm", OFFSET_A), FrameRef.world(OFFSET_B)),
        "offsets-relative": (
            FrameRef("r2/waist_center", OFFSET_A),
            FrameRef("r2/left_leg/gripper/tip", OFFSET_B),
        ),
    },
}


def _kink_margin(bound: BoundConstraint, x: np.ndarray) -> float:
    """Distance of coordinates ``x`` from the kinks of the residual (tolerance edges)."""
    margins = [np.inf]
    tolerances = bound._tolerances
    for value, tol in zip(x[bound.n_position :], tolerances, strict=True):
        margins.append(abs(abs(value) - tol))
    volume = bound.volume
    if volume is not None:
        xp = x[:3]
        if volume.kind == "box":
            assert volume.box is not None
            margins += list(np.abs(np.abs(xp) - np.array(volume.box) / 2))
        elif volume.kind == "sphere":
            assert volume.radius is not None
            margins.append(abs(float(np.linalg.norm(xp)) - volume.radius))
        elif volume.kind == "cylinder":
            assert volume.radius is not None and volume.length is not None
            margins += [abs(np.hypot(*xp[:2]) - volume.radius), abs(abs(xp[2]) - volume.length / 2)]
    return float(min(margins))


@pytest.mark.parametrize("robot_name", ["planar3", "r2c6"])
@pytest.mark.parametrize("pair", ["global", "relative", "offsets-global", "offsets-relative"])
@pytest.mark.parametrize("case", list(CASES))
def test_jacobians_match_finite_differences(
    robot_name: str, pair: str, case: str, planar3: Robot, r2: Robot
) -> None:
    robot = planar3 if robot_name == "planar3" else r2
    kin = Kinematics(robot)
    q = _random_state(robot, seed=len(case) + 7 * len(pair))
    kin.update(q)
    frame, base = PAIRS[robot_name][pair]
    displacement, volume, tolerance = CASES[case]
    constraint = _constraint_at(kin, frame, base, displacement, volume, tolerance)
    assert constraint.relative == (base.link is not None)
    bound = BoundConstraint(robot, constraint)
    kin.update_jacobians(q)
    evaluation = bound.evaluate(kin)
    assert _kink_margin(bound, evaluation.coordinates) > 5e-3
    assert evaluation.jacobian is not None
    assert evaluation.jacobian.shape == (bound.rows, robot.nv)

    numeric = _finite_difference(kin, q, lambda: cs.coordinates(kin, constraint))
    np.testing.assert_allclose(evaluation.jacobian, numeric, atol=2e-5)

    kin.update_jacobians(q)
    analytic_residual = cs.jacobian(kin, constraint)
    numeric_residual = _finite_difference(kin, q, lambda: cs.residual(kin, constraint))
    np.testing.assert_allclose(analytic_residual, numeric_residual, atol=2e-5)
    assert np.any(cs.residual(kin, constraint) != 0)  # the test exercises a violated state


def test_column_selection_matches_full_jacobian(r2: Robot) -> None:
    kin = Kinematics(r2)
    q = _random_state(r2, 3)
    kin.update_jacobians(q)
    frame, base = PAIRS["r2c6"]["offsets-relative"]
    constraint = _constraint_at(kin, frame, base, TILTED, cube(0.03), np.array([0.1, 0.1, INF]))
    bound = BoundConstraint(r2, constraint)
    columns = np.array([0, 3, 7, 20, 34])
    full = bound.evaluate(kin).jacobian
    part = bound.evaluate(kin, columns=columns).jacobian
    assert full is not None and part is not None
    np.testing.assert_array_equal(part, full[:, columns])


# ---------------------------------------------------------------------- semantics


class _Pose:
    """A fake robot state: the planar3 tip placed at an arbitrary world pose."""

    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self.kin = Kinematics(robot)

    def at(self, pose: np.ndarray) -> Kinematics:
        """Place the free-flyer so that the ``base`` link sits at ``pose`` (joints zero)."""
        q = self.robot.configuration(base=pin.SE3(pose[:3, :3], pose[:3, 3]))
        self.kin.update(q)
        return self.kin


def _world(volume: PositionVolume | None, tolerance: object = None) -> PoseConstraint:
    orientation = None if tolerance is None else np.asarray(tolerance, dtype=float)
    return PoseConstraint("c", FrameRef("base"), FrameRef.world(), np.eye(4), volume, orientation)


@pytest.mark.parametrize(
    ("xyz", "inside"),
    [((0.01, -0.02, 0.029), True), ((0.011, 0.0, 0.0), False), ((0.0, 0.0, -0.031), False)],
)
def test_box_uses_full_edge_lengths(
    planar3: Robot, xyz: tuple[float, float, float], inside: bool
) -> None:
    kin = _Pose(planar3).at(_pose(xyz, (0, 0, 0)))
    box = _world(PositionVolume.of_box((0.02, 0.05, 0.06)))
    assert cs.is_satisfied(kin, box) == inside
    assert (np.linalg.norm(cs.residual(kin, box)) == 0) == inside


def test_box_distance_is_euclidean_distance_outside(planar3: Robot) -> None:
    kin = _Pose(planar3).at(_pose((0.04, -0.05, 0.0), (0, 0, 0)))
    box = _world(PositionVolume.of_box((0.02, 0.02, 0.02)))
    np.testing.assert_allclose(cs.residual(kin, box)[:3], [0.03, -0.04, 0.0])
    assert cs.violation(kin, box) == pytest.approx(0.05)
    assert cs.violations(kin, box) == pytest.approx((0.05, 0.0))


def test_sphere_and_cylinder_distances(planar3: Robot) -> None:
    kin = _Pose(planar3).at(_pose((0.3, 0.4, 0.5), (0, 0, 0)))
    assert cs.violation(kin, _world(PositionVolume.of_sphere(0.5))) == pytest.approx(
        np.sqrt(0.5) - 0.5
    )
    cylinder = _world(PositionVolume.of_cylinder(0.3, 0.6))  # radial 0.2 out, axial 0.2 out
    assert cs.violation(kin, cylinder) == pytest.approx(np.hypot(0.2, 0.2))
    np.testing.assert_allclose(cs.residual(kin, cylinder)[:3], [0.12, 0.16, 0.2])
    long = _world(PositionVolume.of_cylinder(0.5, 2.0))
    assert cs.is_satisfied(kin, long)


@pytest.mark.parametrize(
    ("xyz", "inside", "distance"),
    [
        ((0.0, 0.0, 0.0), True, 0.0),
        ((0.029, -0.029, 0.029), True, 0.0),
        ((0.05, 0.0, 0.01), False, 0.02),  # nearest feature: a face
        ((0.05, 0.05, 0.0), False, np.hypot(0.02, 0.02)),  # an edge
        ((-0.05, 0.05, 0.06), False, np.sqrt(0.02**2 + 0.02**2 + 0.03**2)),  # a vertex
    ],
)
def test_mesh_inside_and_distance(
    planar3: Robot, xyz: tuple[float, float, float], inside: bool, distance: float
) -> None:
    kin = _Pose(planar3).at(_pose(xyz, (0, 0, 0)))
    mesh = _world(cube(0.03))
    assert cs.is_satisfied(kin, mesh) == inside
    assert cs.violation(kin, mesh) == pytest.approx(distance)


def test_volume_axes_turn_with_the_target(planar3: Robot) -> None:
    """The box is aligned with the target frame: a long box turned 90° about z."""
    target = _pose((0, 0, 0), (0, 0, np.pi / 2))
    box = PoseConstraint(
        "c",
        FrameRef("base"),
        FrameRef.world(),
        target,
        PositionVolume.of_box((1.0, 0.02, 0.02)),
    )
    along_target_x = _Pose(planar3).at(_pose((0.0, 0.4, 0.0), (0, 0, 0)))
    assert cs.is_satisfied(along_target_x, box)
    along_world_x = _Pose(planar3).at(_pose((0.4, 0.0, 0.0), (0, 0, 0)))
    assert not cs.is_satisfied(along_world_x, box)


def test_world_base_offset_is_a_scene_object(planar3: Robot) -> None:
    obj = _pose((1.0, 2.0, 0.5), (0, 0, np.pi / 2))
    c = PoseConstraint(
        "c",
        FrameRef("base"),
        FrameRef.world(obj),
        _pose((0.1, 0, 0), (0, 0, 0)),
        PositionVolume.of_sphere(0.001),
    )
    kin = _Pose(planar3).at(_pose((1.0, 2.1, 0.5), (0, 0, 0)))  # object x = world y
    assert cs.is_satisfied(kin, c)
    assert not c.relative


def _rz(angle: float) -> np.ndarray:
    return np.asarray(pin.exp3(np.array([0.0, 0.0, angle])))


def _rx(angle: float) -> np.ndarray:
    return np.asarray(pin.exp3(np.array([angle, 0.0, 0.0])))


def _at_rotation(planar3: Robot, rotation: np.ndarray) -> Kinematics:
    pose = np.eye(4)
    pose[:3, :3] = rotation
    return _Pose(planar3).at(pose)


@pytest.mark.parametrize("yaw", [0.0, 1.0, 2.8, -3.1])
def test_argos_large_yaw_with_small_tilt_is_satisfied(planar3: Robot, yaw: float) -> None:
    """``[0.005, 0.005, inf]``: any yaw, tilt within 5 mrad (swing–twist, not a rotvec)."""
    argos = _world(None, [0.005, 0.005, INF])
    kin = _at_rotation(planar3, _rz(yaw) @ _rx(0.0045))
    assert cs.is_satisfied(kin, argos)
    kin = _at_rotation(planar3, _rx(0.0045) @ _rz(yaw))
    assert cs.is_satisfied(kin, argos)
    kin = _at_rotation(planar3, _rx(0.0055) @ _rz(yaw))  # tilt about the target's x
    assert not cs.is_satisfied(kin, argos)
    assert cs.violation(kin, argos) == pytest.approx(0.0005, abs=1e-4)


def test_rotation_vector_test_would_reject_what_argos_allows(planar3: Robot) -> None:
    rotation = _rz(2.8) @ _rx(0.0045)
    rotation_vector = pin.log3(rotation)
    assert abs(rotation_vector[0]) > 0.005 or abs(rotation_vector[1]) > 0.005
    assert cs.is_satisfied(_at_rotation(planar3, rotation), _world(None, [0.005, 0.005, INF]))


def test_tolerance_of_pi_or_more_frees_its_axis(planar3: Robot) -> None:
    kin = _at_rotation(planar3, _rz(3.0) @ _rx(0.001))
    assert cs.is_satisfied(kin, _world(None, [0.005, 0.005, np.pi]))
    assert BoundConstraint(planar3, _world(None, [0.005, 0.005, 4.0])).n_orientation == 2


def test_two_free_axes_bound_the_twist_about_the_third(planar3: Robot) -> None:
    only_x = _world(None, [0.01, INF, INF])
    swing = pin.exp3(1.2 * np.array([0.0, 0.6, 0.8]))  # moves the x axis anywhere: free
    assert cs.is_satisfied(_at_rotation(planar3, swing @ _rx(0.009)), only_x)
    assert not cs.is_satisfied(_at_rotation(planar3, swing @ _rx(0.011)), only_x)
    assert cs.violation(_at_rotation(planar3, swing @ _rx(0.011)), only_x) == pytest.approx(0.001)
    assert BoundConstraint(planar3, only_x).n_orientation == 1


def test_all_finite_tolerances_per_axis(planar3: Robot) -> None:
    c = _world(None, [0.01, 0.02, 0.3])
    assert cs.is_satisfied(_at_rotation(planar3, _rz(0.29) @ _rx(0.009)), c)
    assert not cs.is_satisfied(_at_rotation(planar3, _rz(0.31)), c)
    assert not cs.is_satisfied(_at_rotation(planar3, _rx(0.011)), c)
    assert cs.is_satisfied(_at_rotation(planar3, pin.exp3(np.array([0, 0.019, 0]))), c)
    assert cs.is_satisfied(_at_rotation(planar3, _rz(1.0)), _world(None, [0.01, 0.01, INF]))
    assert cs.is_satisfied(_at_rotation(planar3, _rz(1.0)), _world(None, None))
    scalar = PoseConstraint(
        "c", FrameRef("base"), FrameRef.world(), np.eye(4), None, np.array(0.02)
    )
    assert scalar.orientation is not None and list(scalar.orientation) == [0.02] * 3


def test_residual_is_zero_exactly_when_satisfied(planar3: Robot) -> None:
    rng = np.random.default_rng(0)
    c = _world(PositionVolume.of_box((0.1, 0.2, 0.1)), [0.1, 0.2, 0.3])
    probe = _Pose(planar3)
    for _ in range(200):
        kin = probe.at(_pose(tuple(rng.uniform(-0.1, 0.1, 3)), tuple(rng.uniform(-0.3, 0.3, 3))))
        satisfied = cs.is_satisfied(kin, c)
        assert satisfied == (not np.any(cs.residual(kin, c)))
        assert satisfied == (cs.violation(kin, c) == 0.0)


@pytest.mark.parametrize("margin", [1.0, 0.5, 0.0])
def test_task_error_aims_inside_the_volume(planar3: Robot, margin: float) -> None:
    pose = _pose((0.04, 0.001, -0.05), (0, 0, 0.2))
    kin = _Pose(planar3).at(pose)
    kin.update_jacobians(planar3.configuration(base=pin.SE3(pose[:3, :3], pose[:3, 3])))
    c = _world(PositionVolume.of_box((0.02, 0.02, 0.02)), [0.01, 0.01, 0.1])
    error, jac = cs.task_error(kin, c, margin=margin)
    assert jac.shape == (6, planar3.nv)
    x = cs.coordinates(kin, c)
    goal = x + error
    np.testing.assert_allclose(goal[:3], [(1 - margin) * 0.01, 0.001, -(1 - margin) * 0.01])
    assert error[1] == 0.0  # a satisfied row is held
    assert goal[-1] == pytest.approx((1 - margin) * 0.1)  # the twist about z aims inside


def test_task_error_is_zero_when_satisfied(planar3: Robot) -> None:
    kin = _Pose(planar3).at(_pose((0.001, 0.0, 0.0), (0, 0, 0.01)))
    error, _ = cs.task_error(kin, _world(PositionVolume.of_sphere(0.01), [0.02] * 3))
    assert not np.any(error)


@pytest.mark.parametrize(
    "make",
    [
        lambda: PositionVolume.of_box((0.1, -0.1, 0.1)),
        lambda: PositionVolume.of_sphere(-1.0),
        lambda: PositionVolume("cylinder", radius=0.1),
        lambda: PositionVolume.of_mesh(np.zeros((3, 3)), [[0, 1, 2]]),
        lambda: PositionVolume("torus"),  # type: ignore[arg-type]
        lambda: FrameRef("x", np.zeros((4, 4))),
        lambda: _world(None, [0.1, -0.1, 0.1]),
        lambda: _world(None, [0.1, 0.1]),
    ],
)
def test_invalid_definitions_raise(make: Callable[[], object]) -> None:
    with pytest.raises(ValueError):
        make()


def test_poses_are_read_only() -> None:
    c = _world(PositionVolume.of_sphere(0.1), [0.1] * 3)
    with pytest.raises(ValueError):
        c.target[0, 3] = 1.0
    assert c.orientation is not None
    with pytest.raises(ValueError):
        c.orientation[0] = 1.0


def test_unknown_link_raises_frame_not_found(planar3: Robot) -> None:
    from r2op.errors import FrameNotFound

    c = PoseConstraint("c", FrameRef("tipp"), FrameRef.world(), np.eye(4))
    with pytest.raises(FrameNotFound, match="tip"):
        cs.bind(planar3, c)


@pytest.mark.parametrize("robot_name", ["planar3", "r2c6"])
@pytest.mark.parametrize("pair", ["global", "relative", "offsets-global", "offsets-relative"])
@pytest.mark.parametrize("case", list(CASES))
def test_batched_violations_equal_one_at_a_time(
    robot_name: str, pair: str, case: str, planar3: Robot, r2: Robot
) -> None:
    """``violations_many`` on n configurations gives ``evaluate``'s violations, in and out."""
    robot = planar3 if robot_name == "planar3" else r2
    kin = Kinematics(robot)
    q0 = _random_state(robot, seed=3 + len(case))
    kin.update(q0)
    frame, base = PAIRS[robot_name][pair]
    _, volume, tolerance = CASES[case]
    # Half the states near the target (satisfied or barely violated), half far from it.
    constraint = _constraint_at(kin, frame, base, np.eye(4), volume, tolerance)
    bound = BoundConstraint(robot, constraint)
    rng = np.random.default_rng(len(pair))
    qs = []
    for k in range(40):
        dv = rng.normal(0.0, 0.02 if k % 2 else 0.6, robot.nv)
        qs.append(pin.integrate(robot.model, q0, dv))
    ids = [f for f in (bound.frame_id, bound.base_id) if f is not None]
    position, orientation = bound.violations_many(kin.placements(np.array(qs), ids), len(qs))
    expected = []
    for q in qs:
        kin.update(q)
        e = bound.evaluate(kin, jacobian=False)
        expected.append((e.position_violation, e.orientation_violation))
    np.testing.assert_allclose(position, [p for p, _ in expected], rtol=0, atol=1e-12)
    np.testing.assert_allclose(orientation, [o for _, o in expected], rtol=0, atol=1e-12)
    if robot_name == "r2c6":  # (a planar arm never tilts out of its plane)
        assert any(p + o == 0 for p, o in expected) and any(p + o > 0 for p, o in expected)


def test_batched_twist_near_a_half_turn_matches(r2: Robot) -> None:
    """The twist size stays accurate where the quaternion's w or v_a is small."""
    from r2op.plan.constraints import _twist, _twist_size_many

    rng = np.random.default_rng(5)
    rotations = [pin.exp3(rng.normal(size=3)) for _ in range(50)]
    rotations += [pin.exp3(np.array([0.0, 0.0, np.pi - d])) for d in (1e-9, 1e-6, 1e-3)]
    rotations += [pin.exp3(np.array([0.0, 0.0, d])) for d in (0.0, 1e-9, 1e-6)]
    for axis in range(3):
        sizes = _twist_size_many(np.array(rotations), axis)
        expected = [abs(_twist(r, axis)[0]) for r in rotations]
        np.testing.assert_allclose(sizes, expected, rtol=0, atol=1e-12)


def test_inset_shrinks_volumes_and_tolerances_about_the_target(planar3: Robot) -> None:
    """Box edges, sphere and cylinder radii, the cylinder's length and finite orientation
    tolerances scale by the fraction; free axes stay free; a mesh is kept; a pose inside the
    inset constraint is inside the constraint, and one inside only the constraint is not
    inside its inset."""
    box = PositionVolume.of_box((0.02, 0.04, 0.06)).inset(0.5)
    assert box.box == pytest.approx((0.01, 0.02, 0.03))
    sphere = PositionVolume.of_sphere(0.02).inset(0.25)
    assert sphere.radius == pytest.approx(0.005)
    cylinder = PositionVolume.of_cylinder(0.02, 0.1).inset(0.5)
    assert (cylinder.radius, cylinder.length) == pytest.approx((0.01, 0.05))
    cube = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    faces = [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1]]
    faces += [[2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]]
    mesh = PositionVolume.of_mesh(cube * 0.01, faces)
    assert mesh.inset(0.5) is mesh
    constraint = _world(PositionVolume.of_box((0.02, 0.02, 0.02)), [0.2, 0.2, np.inf])
    inset = constraint.inset(0.5)
    assert inset.orientation is not None
    np.testing.assert_array_equal(inset.orientation, [0.1, 0.1, np.inf])
    assert (inset.name, inset.frame, inset.base) == (
        constraint.name,
        constraint.frame,
        constraint.base,
    )
    near = _Pose(planar3).at(_pose((0.004, 0.0, 0.0), (0.09, 0.0, 2.0)))
    assert cs.is_satisfied(near, inset) and cs.is_satisfied(near, constraint)
    edge = _Pose(planar3).at(_pose((0.009, 0.0, 0.0), (0.15, 0.0, 0.0)))
    assert cs.is_satisfied(edge, constraint) and not cs.is_satisfied(edge, inset)
