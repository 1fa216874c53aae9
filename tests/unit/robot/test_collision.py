"""The collision world: robot geometry, scene objects, the ACM, attached objects."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from r2op.robot.acm import AllowedCollisionMatrix
from r2op.robot.collision import (
    Box,
    Capsule,
    CollisionObject,
    CollisionWorld,
    CollisionWorldError,
    Cylinder,
    Mesh,
    Sphere,
    padded,
)
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot

HAND = "r2/left_*"  # every left-arm link name starts like this; used to allow the whole hand


@pytest.fixture(scope="module")
def r2() -> Robot:
    return Robot.load("r2c6")


@pytest.fixture(scope="module")
def ready(r2: Robot) -> np.ndarray:
    return r2.configuration(pose="ready")


def _palm_pose(r2: Robot, q: np.ndarray) -> np.ndarray:
    kinematics = Kinematics(r2)
    kinematics.update(q)
    return kinematics.pose("r2/left_palm")


def _at(position: np.ndarray) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, 3] = position
    return pose


def _palm_centre(r2: Robot, q: np.ndarray) -> np.ndarray:
    """World position of the centre of the left palm's collision geometry."""
    shape = r2.description.collision["r2/left_palm"][0]
    local = (
        (np.array(shape.capsule.a) + np.array(shape.capsule.b)) / 2
        if shape.capsule is not None
        else np.array(shape.sphere.center)  # type: ignore[union-attr]
    )
    pose = _palm_pose(r2, q)
    centre: np.ndarray = pose[:3, :3] @ local + pose[:3, 3]
    return centre


def _box_at(name: str, position: np.ndarray, side: float = 0.04) -> CollisionObject:
    return CollisionObject(name, _at(position), (Box((side, side, side)),))


@pytest.mark.parametrize("pose", ["stow", "ready"])
def test_named_poses_are_collision_free(r2: Robot, pose: str) -> None:
    world = CollisionWorld(r2)
    q = r2.configuration(pose=pose)
    assert world.contacts(q) == []
    assert not world.in_collision(q)


def test_a_box_on_the_palm_collides_and_one_far_away_does_not(r2: Robot, ready: np.ndarray) -> None:
    centre = _palm_centre(r2, ready)
    near = CollisionWorld(r2, [_box_at("box", centre)])
    far = CollisionWorld(r2, [_box_at("box", centre + np.array([0.0, 0.0, 5.0]))])
    assert near.in_collision(ready)
    pairs = {(c.a, c.b) for c in near.contacts(ready)}
    assert ("box", "r2/left_palm") in pairs
    assert all(c.depth > 0.0 for c in near.contacts(ready))
    assert not far.in_collision(ready)
    assert far.contacts(ready) == []


def test_the_acm_can_allow_the_box_to_touch_the_hand(r2: Robot, ready: np.ndarray) -> None:
    world = CollisionWorld(r2, [_box_at("box", _palm_centre(r2, ready))])
    world.set_acm(world.acm.allow("box", HAND))
    assert not world.in_collision(ready)
    world.set_acm(world.acm.forbid("box", "r2/left_palm"))
    assert world.in_collision(ready)
    assert {(c.a, c.b) for c in world.contacts(ready)} == {("box", "r2/left_palm")}


def test_broad_phase_and_all_pairs_agree(r2: Robot, ready: np.ndarray) -> None:
    rng = np.random.default_rng(7)
    objects = [_box_at("crate", _palm_centre(r2, ready) + np.array([0.0, 0.0, 0.15]), side=0.1)]
    tree = CollisionWorld(r2, objects)
    naive = CollisionWorld(r2, objects, broad_phase=False)
    verdicts = []
    for _ in range(150):
        q = ready.copy()
        q[7:] = np.clip(q[7:] + rng.uniform(-0.5, 0.5, r2.nv - 6), r2.lower, r2.upper)
        verdicts.append(tree.in_collision(q))
        assert verdicts[-1] == naive.in_collision(q) == bool(tree.contacts(q))
    assert 0 < sum(verdicts) < len(verdicts)


def test_an_attached_object_moves_with_its_link_and_can_be_detached(
    r2: Robot, ready: np.ndarray
) -> None:
    centre = _palm_centre(r2, ready)
    world = CollisionWorld(r2, [_box_at("tool", centre, side=0.03)])
    world.attach("tool", "r2/left_palm", ready, touch_links=[HAND])
    assert world.attached == {"tool": "r2/left_palm"}
    assert not world.in_collision(ready)

    moved = ready.copy()
    moved[r2.q_index("r2/left_arm/joint0")] += 0.5
    palm_before, palm_after = _palm_pose(r2, ready), _palm_pose(r2, moved)
    expected = palm_after @ np.linalg.inv(palm_before) @ world.objects["tool"].pose
    assert np.allclose(world.object_pose("tool", moved), expected)
    assert np.linalg.norm(expected[:3, 3] - centre) > 0.05

    # An obstacle where the tool will be (but clear of the hand's own geometry).
    tool_at_moved = world.object_pose("tool", moved)[:3, 3]
    world.add_object(CollisionObject("post", _at(tool_at_moved), (Sphere(0.02),)))
    world.set_acm(world.acm.allow("post", HAND))
    assert world.in_collision(moved)
    assert ("post", "tool") in {(c.a, c.b) for c in world.contacts(moved)}
    assert not world.in_collision(ready)

    world.detach("tool", moved)
    assert world.attached == {}
    assert np.allclose(world.objects["tool"].pose, expected)
    # Back in the world, the tool no longer follows the arm; the palm is checked against it.
    assert np.allclose(world.object_pose("tool", ready), expected)
    assert ("r2/left_palm", "tool") not in {(c.a, c.b) for c in world.contacts(ready)}
    assert ("r2/left_palm", "tool") in {tuple(sorted((c.a, c.b))) for c in world.contacts(moved)}


def test_attaching_twice_or_unknown_objects_is_an_error(r2: Robot, ready: np.ndarray) -> None:
    world = CollisionWorld(r2, [_box_at("box", np.array([2.0, 0.0, 0.0]))])
    with pytest.raises(CollisionWorldError, match="no scene object ghost"):
        world.attach("ghost", "r2/left_palm", ready)
    world.attach("box", "r2/left_palm", ready)
    with pytest.raises(CollisionWorldError, match="already attached"):
        world.attach("box", "r2/right_palm", ready)
    world.detach("box", ready)
    with pytest.raises(CollisionWorldError, match="not attached"):
        world.detach("box", ready)


def test_object_names_must_be_unique_and_not_links(r2: Robot) -> None:
    box = _box_at("box", np.zeros(3))
    with pytest.raises(CollisionWorldError, match="already exists"):
        CollisionWorld(r2, [box, box])
    with pytest.raises(CollisionWorldError, match="robot link"):
        CollisionWorld(r2, [_box_at("r2/left_palm", np.zeros(3))])


def test_shapes_are_validated() -> None:
    with pytest.raises(CollisionWorldError):
        Sphere(-0.1)
    with pytest.raises(CollisionWorldError):
        Box((0.1, 0.0, 0.1))
    with pytest.raises(CollisionWorldError):
        Cylinder(0.1, 0.2, pose=np.diag([1.0, 1.0, -1.0, 1.0]))  # a reflection
    with pytest.raises(CollisionWorldError):
        Mesh(np.zeros((3, 3)), np.array([[0, 1, 3]]))
    with pytest.raises(CollisionWorldError):
        CollisionObject("empty", np.eye(4), ())


def _write_cube_stl(path: Path, side: float) -> None:
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    corners = (corners - 0.5) * side
    faces = [
        (0, 1, 3),
        (0, 3, 2),
        (4, 6, 7),
        (4, 7, 5),
        (0, 4, 5),
        (0, 5, 1),
        (2, 3, 7),
        (2, 7, 6),
        (0, 2, 6),
        (0, 6, 4),
        (1, 5, 7),
        (1, 7, 3),
    ]
    with path.open("wb") as stream:
        stream.write(b"\0" * 80 + struct.pack("<I", len(faces)))
        for face in faces:
            stream.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for index in face:
                stream.write(struct.pack("<3f", *corners[index]))
            stream.write(b"\0\0")


def test_meshes_from_stl_and_from_arrays_collide_like_the_box_they_are(
    r2: Robot, ready: np.ndarray, tmp_path: Path
) -> None:
    stl = tmp_path / "cube.stl"
    _write_cube_stl(stl, 0.06)
    mesh = Mesh.from_file(stl)
    assert mesh.vertices.shape == (8, 3) and mesh.triangles.shape == (12, 3)
    centre = _palm_centre(r2, ready)
    for shape in (mesh, Mesh(mesh.vertices, mesh.triangles)):
        hit = CollisionWorld(r2, [CollisionObject("m", _at(centre), (shape,))])
        away = _at(centre + np.array([0.0, 0.0, 3.0]))
        miss = CollisionWorld(r2, [CollisionObject("m", away, (shape,))])
        assert hit.in_collision(ready)
        assert not miss.in_collision(ready)
    with pytest.raises(CollisionWorldError, match="does not exist"):
        Mesh.from_file(tmp_path / "missing.stl")


def test_shape_poses_place_shapes_inside_their_object(r2: Robot, ready: np.ndarray) -> None:
    centre = _palm_centre(r2, ready)
    offset = _at(np.array([0.0, 0.0, -3.0]))
    # The object's frame is 3 m away, but its capsule is shifted back onto the palm.
    obj = CollisionObject(
        "rod", _at(centre + np.array([0.0, 0.0, 3.0])), (Capsule(0.01, 0.1, offset),)
    )
    assert CollisionWorld(r2, [obj]).in_collision(ready)


def test_min_clearance_is_negative_in_contact_and_positive_apart(
    r2: Robot, ready: np.ndarray
) -> None:
    centre = _palm_centre(r2, ready)
    free = CollisionWorld(r2).min_clearance(ready)
    assert free is not None and free.distance > 0.0
    touching = CollisionWorld(r2, [_box_at("box", centre)]).min_clearance(ready)
    assert touching is not None and touching.distance < 0.0
    assert "box" in (touching.a, touching.b)


def test_only_pairs_the_acm_leaves_enabled_are_checked(r2: Robot) -> None:
    default = CollisionWorld(r2)
    disabled = {frozenset((p.a, p.b)) for p in r2.description.disabled_collisions}
    enabled = default.enabled_pairs()
    assert enabled and not any(frozenset(p) in disabled for p in enabled)
    links = len(r2.description.collision)
    assert len(enabled) == links * (links - 1) // 2 - len(disabled)
    everything = CollisionWorld(r2, acm=AllowedCollisionMatrix().allow("*", "*"))
    assert everything.pair_count == 0
    assert not everything.in_collision(r2.configuration())


def test_static_objects_are_not_checked_against_each_other(r2: Robot) -> None:
    overlapping = [_box_at("a", np.array([3.0, 0, 0])), _box_at("b", np.array([3.0, 0, 0]))]
    world = CollisionWorld(r2, overlapping)
    assert not world.in_collision(r2.configuration())


def test_forbidding_an_allowed_robot_pair_checks_it(r2: Robot) -> None:
    """A robot pair allowed by a rule when the world was built (so not among its candidate
    pairs) is checked once a later ACM forbids it, and unchecked again when allowed."""
    q = r2.configuration(pose="ready")
    a, b = "r2/backpack", "r2/waist_center"  # adjacent links, overlapping at their joint
    world = CollisionWorld(r2, acm=AllowedCollisionMatrix().allow("*", "*"))
    assert world.pair_count == 0
    world.set_acm(world.acm.forbid(a, b))
    assert world.in_collision(q)
    assert world.enabled_pairs() == [(a, b)]
    world.set_acm(world.acm.allow(a, b))
    assert not world.in_collision(q)
    assert world.pair_count == 0


def test_acm_changes_and_attachments_agree_with_a_fresh_world(r2: Robot, ready: np.ndarray) -> None:
    """Re-activating pairs in place gives the verdicts of a world built from scratch."""
    rng = np.random.default_rng(3)
    centre = _palm_centre(r2, ready)
    objects = [
        _box_at("tool", centre, side=0.03),
        _box_at("crate", centre + np.array([0.0, 0.0, 0.15]), side=0.1),
    ]
    edited = CollisionWorld(r2, objects)
    edited.attach("tool", "r2/left_palm", ready, touch_links=[HAND])
    edited.set_acm(edited.acm.allow("crate", "r2/left_palm"))
    fresh = CollisionWorld(r2, objects, edited.acm)
    fresh.attach("tool", "r2/left_palm", ready, touch_links=[HAND])
    assert edited.enabled_pairs() == fresh.enabled_pairs()
    assert edited.pair_count == fresh.pair_count
    verdicts = []
    for _ in range(60):
        q = ready.copy()
        q[7:] = np.clip(q[7:] + rng.uniform(-0.4, 0.4, r2.nv - 6), r2.lower, r2.upper)
        verdicts.append(fresh.in_collision(q))
        assert edited.in_collision(q) == verdicts[-1]
        assert edited.contacts(q) == fresh.contacts(q)
    assert any(verdicts) and not all(verdicts)
    # Detached back into the world, the tool is a static object again, as in a fresh world.
    edited.detach("tool", ready)
    static = CollisionWorld(r2, [edited.objects["tool"], objects[1]], edited.acm)
    assert edited.enabled_pairs() == static.enabled_pairs()


def test_a_moved_object_is_checked_where_it_now_is(r2: Robot, ready: np.ndarray) -> None:
    centre = _palm_centre(r2, ready)
    world = CollisionWorld(r2, [_box_at("box", centre + np.array([2.0, 0.0, 0.0]))])
    assert not world.in_collision(ready)
    world.move_object("box", _at(centre))
    assert world.in_collision(ready)
    assert np.allclose(world.objects["box"].pose, _at(centre))
    world.attach("box", "r2/left_palm", ready, touch_links=[HAND])
    with pytest.raises(CollisionWorldError, match="attached"):
        world.move_object("box", _at(centre))


def test_batch_checks_agree_with_one_at_a_time_through_edits(r2: Robot, ready: np.ndarray) -> None:
    """The threaded batch check gives :meth:`in_collision`'s verdicts, after ACM changes,
    attaching, moving and detaching objects (its pool holds copies it must keep in step)."""
    rng = np.random.default_rng(8)
    centre = _palm_centre(r2, ready)
    world = CollisionWorld(r2, [_box_at("tool", centre, side=0.03), _box_at("crate", centre)])
    from r2op.robot.collision import POOL_WORTH

    n = POOL_WORTH  # a batch that builds the thread pool
    qs = np.repeat(ready[None, :], n, axis=0)
    qs[:, 7:] = np.clip(qs[:, 7:] + rng.uniform(-0.4, 0.4, (n, r2.nv - 6)), r2.lower, r2.upper)

    def agree() -> list[bool]:
        one_by_one = [world.in_collision(q) for q in qs]
        assert world.collisions(qs).tolist() == one_by_one
        return one_by_one

    agree()
    world.set_acm(world.acm.allow("crate", HAND))
    agree()
    world.attach("tool", "r2/left_palm", ready, touch_links=[HAND])
    attached = agree()
    kin = Kinematics(r2)
    kin.update(ready)
    world.move_object("crate", _at(kin.pose("r2/waist_center")[:3, 3]))  # into the torso
    moved = agree()
    world.detach("tool", ready)
    agree()
    assert any(attached) and not all(attached) and all(moved)
    assert world.collisions(qs[:1]).tolist() == [world.in_collision(qs[0])]


def test_padding_grows_every_shape_by_the_margin_and_finds_near_misses(
    r2: Robot, ready: np.ndarray, tmp_path: Path
) -> None:
    """``padded`` grows radii by the margin, box and cylinder sides by twice it, a convex
    hull's sweep by it; a triangle mesh has no inside and is kept. A box 1 mm clear of the
    robot is free, and in contact once padded by 2 mm."""
    margin = 0.002
    box = padded(Box((0.1, 0.2, 0.3)), margin)
    assert isinstance(box, Box) and box.size == pytest.approx((0.104, 0.204, 0.304))
    sphere = padded(Sphere(0.05), margin)
    assert isinstance(sphere, Sphere) and sphere.radius == pytest.approx(0.052)
    capsule = padded(Capsule(0.05, 0.2), margin)
    assert isinstance(capsule, Capsule) and (capsule.radius, capsule.length) == pytest.approx(
        (0.052, 0.2)
    )
    cylinder = padded(Cylinder(0.05, 0.2), margin)
    assert isinstance(cylinder, Cylinder)
    assert (cylinder.radius, cylinder.length) == pytest.approx((0.052, 0.204))
    stl = tmp_path / "cube.stl"
    _write_cube_stl(stl, 0.06)
    triangles = Mesh.from_file(stl)
    assert padded(triangles, margin) is triangles
    hull = padded(triangles.hull(), margin)
    assert isinstance(hull, Mesh) and hull.padding == pytest.approx(margin)

    robot_only = AllowedCollisionMatrix.from_pairs(r2.description.disabled_collisions).allow(
        "r2/*", "r2/*"
    )
    centre = _palm_centre(r2, ready)
    direction = np.array([0.0, 0.0, 1.0])

    def clearance(offset: float, obj: CollisionObject | None = None) -> float:
        probe = obj or _box_at("probe", centre + offset * direction)
        found = CollisionWorld(r2, [probe], robot_only).min_clearance(ready)
        assert found is not None and "probe" in (found.a, found.b)
        return found.distance

    low, high = 0.0, 1.0  # in contact at the palm, clear 1 m above it
    assert clearance(low) < 0.001 < clearance(high)
    for _ in range(40):  # bisect to the offset where the box is 1 mm clear
        mid = (low + high) / 2
        low, high = (mid, high) if clearance(mid) < 0.001 else (low, mid)
    box = _box_at("probe", centre + high * direction)
    assert clearance(high, box) == pytest.approx(0.001, abs=1e-6)
    assert not CollisionWorld(r2, [box], robot_only).in_collision(ready)
    assert CollisionWorld(r2, [box.padded(margin)], robot_only).in_collision(ready)
