"""r2op's capsule model against the third-party spherized R2C6 model (211 spheres + SRDF).

Bars (from the issue): over 10,000 configurations with every joint uniform within its
limits, our self-collision verdict (with robot.yaml's disabled pairs) agrees with the
reference (with its SRDF's disabled pairs) on at least 97 %, and never says "free" where the
reference penetrates deeper than 1 cm. Pairs always in contact are dropped on both sides:
ours through the generated ``always`` pairs, the reference's found by sampling here.

Skipped when the shared reference folder is absent (``$R2OP_SHARED`` or ``../shared``).
"""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest
from sphere_reference import SphereReference, reference_folder

from r2op.robot.collision import CollisionWorld
from r2op.robot.disabled_pairs import _segment_distances
from r2op.robot.model import Robot

CONFIGURATIONS = 10_000
SEED = 20_240_601
AGREEMENT_BAR = 0.97
MISS_DEPTH = 0.01  # [m]


@pytest.fixture(scope="module")
def reference() -> SphereReference:
    folder = reference_folder()
    if folder is None:
        pytest.skip("third-party R2C6 reference not found (set R2OP_SHARED or add ../shared)")
    return SphereReference(folder)


@pytest.fixture(scope="module")
def robot() -> Robot:
    return Robot.load("r2c6")


def test_every_reference_sphere_is_inside_our_geometry_of_its_link(
    robot: Robot, reference: SphereReference
) -> None:
    frames = reference.model.frames
    worst = -np.inf
    for k, geometry in enumerate(reference.geom_model.geometryObjects):
        link = frames[geometry.parentFrame].name
        centre = frames[geometry.parentFrame].placement.actInv(geometry.placement).translation
        shapes = robot.description.collision[link]
        excess = []
        for shape in shapes:
            if shape.capsule is not None:
                a, b, radius = shape.capsule.a, shape.capsule.b, shape.capsule.radius
            else:
                assert shape.sphere is not None
                a = b = shape.sphere.center
                radius = shape.sphere.radius
            gap = _segment_distances(np.array(a, float), np.array(b, float), centre, centre)
            excess.append(float(gap) + reference.radius[k] - radius)
        worst = max(worst, min(excess))
    assert worst <= 1e-9, f"a reference sphere sticks out of our geometry by {worst:.4f} m"


@pytest.mark.slow
def test_self_collision_verdicts_agree_with_the_reference(
    robot: Robot, reference: SphereReference
) -> None:
    rng = np.random.default_rng(SEED)
    joints = rng.uniform(robot.lower, robot.upper, size=(CONFIGURATIONS, robot.nv - 6))
    counts = reference.link_pair_contact_counts(joints)
    always = {pair for pair, n in counts.items() if n == CONFIGURATIONS}
    depth = np.concatenate(
        [reference.max_depth(joints[i : i + 500], always) for i in range(0, CONFIGURATIONS, 500)]
    )
    theirs = depth > 0.0
    world = CollisionWorld(robot)
    ours = np.empty(CONFIGURATIONS, dtype=bool)
    q = robot.configuration()
    for i, row in enumerate(joints):
        q[7:] = row
        ours[i] = world.in_collision(q)
    agreement = float(np.mean(ours == theirs))
    only_ours = int(np.sum(ours & ~theirs))
    only_theirs = int(np.sum(~ours & theirs))
    misses = int(np.sum(~ours & (depth > MISS_DEPTH)))
    culprits: Counter[tuple[str, str]] = Counter()
    for i in np.flatnonzero(ours & ~theirs)[:200]:
        q[7:] = joints[i]
        culprits.update((c.a, c.b) for c in world.contacts(q))
    report = (
        f"agreement {agreement:.2%} (reference in collision {theirs.mean():.1%}, ours "
        f"{ours.mean():.1%}); only ours {only_ours}, only reference {only_theirs}, misses "
        f"deeper than 1 cm {misses}; reference always-pairs dropped {sorted(always)}; "
        f"pairs behind 'only ours' {culprits.most_common(5)}"
    )
    print(report)
    assert misses == 0, report
    assert agreement >= AGREEMENT_BAR, report


def test_the_reference_sphere_model_matches_pinocchio_on_a_few_configurations(
    robot: Robot, reference: SphereReference
) -> None:
    rng = np.random.default_rng(3)
    joints = rng.uniform(robot.lower, robot.upper, size=(20, robot.nv - 6))
    depth = reference.max_depth(joints)
    for row, d in zip(joints, depth, strict=True):
        if abs(d) > 1e-6:
            assert reference.pinocchio_in_collision(row) == (d > 0.0)
