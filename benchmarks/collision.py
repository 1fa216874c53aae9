"""Self-collision check timings: r2op's capsule model, all pairs vs broad phase.

Prints median times over many repeats for collision-free configurations (the case a planner
meets most and the one with no early exit): the named poses and random collision-free
configurations. When the third-party reference (``$R2OP_SHARED`` or ``../shared``) is
present, the reference sphere model (with its SRDF's disabled pairs) is timed in the same
process for comparison. Also times building the world (ACM resolution included) and the
disabled-pair generator.

Run: ``PYTHONPATH=. python benchmarks/collision.py [--repeats N]``
"""

from __future__ import annotations

import argparse
import importlib
import statistics
import sys
import time
from collections.abc import Callable
from functools import partial
from pathlib import Path

import numpy as np
import pinocchio as pin

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
sys.path.insert(0, str(REPO / "tests" / "reference"))

from r2op.robot.collision import CollisionWorld  # noqa: E402
from r2op.robot.disabled_pairs import generate_disabled_pairs  # noqa: E402
from r2op.robot.model import BASE_NQ, Robot  # noqa: E402

# The reference loader lives with the tests that use it (tests/reference/sphere_reference.py).
_reference = importlib.import_module("sphere_reference")


def median_us(call: Callable[[], object], repeats: int) -> float:
    """Median wall time of ``call`` [µs] over ``repeats`` runs (after a warm-up)."""
    for _ in range(min(50, repeats)):
        call()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return statistics.median(times) * 1e6


def free_configurations(robot: Robot, world: CollisionWorld, count: int) -> list[np.ndarray]:
    """Named poses plus random collision-free configurations (joints near the poses)."""
    rng = np.random.default_rng(0)
    out = [robot.configuration(pose=name) for name in robot.description.poses]
    while len(out) < count:
        q = robot.configuration(pose="ready")
        q[BASE_NQ:] = np.clip(
            q[BASE_NQ:] + rng.uniform(-0.6, 0.6, robot.nv - 6), robot.lower, robot.upper
        )
        if not world.in_collision(q):
            out.append(q)
    return out


def reference_timings(folder: Path, configurations: list[np.ndarray], repeats: int) -> None:
    """Time the reference sphere model: all pairs and broad phase, SRDF pairs removed."""
    reference = _reference.SphereReference(folder)
    model = reference.model
    geom_model = reference.geom_model.copy()
    geom_model.removeAllCollisionPairs()
    for a, b in zip(reference.first.tolist(), reference.second.tolist(), strict=True):
        geom_model.addCollisionPair(pin.CollisionPair(a, b))
    data = model.createData()
    geom_data = geom_model.createData()
    manager = pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(model, geom_model, geom_data)
    joints = [np.array(q[BASE_NQ:]) for q in configurations]
    free = [q for q in joints if reference.max_depth(q[None])[0] <= 0.0]
    check = pin.computeCollisions
    all_pairs = statistics.median(
        median_us(partial(check, model, data, geom_model, geom_data, q, True), repeats)
        for q in free
    )
    broad = statistics.median(
        median_us(partial(check, model, data, manager, q, True), repeats) for q in free
    )
    print(
        f"reference spheres ({geom_model.ngeoms} spheres, {len(geom_model.collisionPairs)} "
        f"pairs; {len(free)} of the configurations are free there too):"
    )
    print(f"  all pairs   {all_pairs:8.1f} µs")
    print(f"  broad phase {broad:8.1f} µs")


def batch_timings(robot: Robot, world: CollisionWorld, configurations: list[np.ndarray]) -> None:
    """A trajectory's worth of samples (3,000 small steps about free configurations): one at
    a time against one threaded batch (:meth:`CollisionWorld.collisions`), same process."""
    rng = np.random.default_rng(2)
    rows = []
    for q in configurations[:3]:
        steps = rng.normal(0.0, 0.002, (3000, robot.nq - BASE_NQ))
        samples = np.repeat(q[None, :], 3000, axis=0)
        samples[:, BASE_NQ:] = np.clip(samples[:, BASE_NQ:] + steps, robot.lower, robot.upper)
        rows.append(samples)
    fresh = CollisionWorld(robot)
    start = time.perf_counter()
    fresh.collisions(rows[0])  # builds the world's thread pool
    first_ms = (time.perf_counter() - start) * 1e3
    one, batch = [], []
    for samples in rows:
        start = time.perf_counter()
        expected = [world.in_collision(q) for q in samples]
        one.append((time.perf_counter() - start) * 1e3)
        start = time.perf_counter()
        assert fresh.collisions(samples).tolist() == expected
        batch.append((time.perf_counter() - start) * 1e3)
    a, b = statistics.median(one), statistics.median(batch)
    print(
        f"  3,000 samples: one at a time {a:.1f} ms, one threaded batch {b:.1f} ms "
        f"(ratio {b / a:.2f}; the first batch of a world, building its pool: {first_ms:.1f} ms)"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=2000, help="timed calls per config")
    parser.add_argument("--configurations", type=int, default=20)
    parser.add_argument("--samples", type=int, default=10_000, help="for the generator")
    args = parser.parse_args()

    robot = Robot.load("r2c6")
    start = time.perf_counter()
    world = CollisionWorld(robot)
    build_ms = (time.perf_counter() - start) * 1e3
    naive = CollisionWorld(robot, broad_phase=False)
    configurations = free_configurations(robot, world, args.configurations)
    primitives = sum(len(s) for s in robot.description.collision.values())
    print(
        f"r2op capsules ({primitives} primitives on {len(world.links)} links, "
        f"{world.pair_count} primitive pairs checked; median over {len(configurations)} "
        f"collision-free configurations of the median of {args.repeats} calls):"
    )
    for name, w in (("all pairs  ", naive), ("broad phase", world)):
        value = statistics.median(
            median_us(partial(w.in_collision, q), args.repeats) for q in configurations
        )
        print(f"  {name} {value:8.1f} µs")
    stow = robot.configuration(pose="stow")
    print(
        f"  contacts() (diagnostics, all pairs) {median_us(lambda: world.contacts(stow), 200):.1f}"
        " µs"
    )
    print(
        f"  world build incl. ACM resolution {build_ms:.1f} ms; set_acm "
        f"{median_us(lambda: world.set_acm(world.acm), 20) / 1e3:.1f} ms"
    )

    batch_timings(robot, world, configurations)

    start = time.perf_counter()
    generate_disabled_pairs(robot, args.samples, seed=0)
    elapsed = time.perf_counter() - start
    print(
        f"disabled-pair generator: {args.samples} samples in {elapsed:.1f} s "
        f"({args.samples / elapsed:,.0f} samples/s)"
    )

    folder = _reference.reference_folder()
    if folder is None:
        print("reference model not found (set R2OP_SHARED); skipping the comparison")
    else:
        reference_timings(folder, configurations, args.repeats)


if __name__ == "__main__":
    main()
