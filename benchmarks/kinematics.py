"""Kinematics benchmark of R2: FK of all frames, a 6D frame Jacobian, a self-collision check.

Run: ``python benchmarks/kinematics.py``. Prints medians [µs]; when the reference R2C6
description is beside the checkout (``../shared/reference/r2c6``), the same FK on it runs in
the same process as a baseline and the ratio is printed. Results: docs/performance.md.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin

sys.path.insert(0, str(Path(__file__).resolve().parent))
from timing import median_us, report

from r2op.robot.kinematics import Kinematics
from r2op.robot.model import Robot

REPO = Path(__file__).resolve().parents[1]
REFERENCE = Path(os.environ.get("R2OP_SHARED", REPO.parent / "shared")) / "reference" / "r2c6"


def main() -> None:
    robot = Robot.load("r2c6")
    kin = Kinematics(robot)
    q = robot.configuration(pose="ready")
    palm = robot.frame_id("r2/left_palm")
    foot = robot.frame_id("r2/left_leg/gripper/tip")
    model, data = robot.model, kin.data

    def jacobian_6d() -> None:
        pin.computeFrameJacobian(model, data, q, palm, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)

    def relative_jacobian() -> None:
        kin.update_jacobians(q)
        kin.relative_jacobian(foot, palm)

    rows = [
        (
            "FK + placements of all frames",
            median_us(lambda: kin.update(q)),
            f"{model.nframes} frames, pin.framesForwardKinematics",
        ),
        (
            "6D frame Jacobian (world)",
            median_us(jacobian_6d),
            "pin.computeFrameJacobian, LOCAL_WORLD_ALIGNED",
        ),
        (
            "joint Jacobians + relative Jacobian",
            median_us(relative_jacobian),
            "left palm relative to left foot",
        ),
    ]
    if (REFERENCE / "r2c6_minimal_spherized.urdf").is_file():
        ref = pin.buildModelFromUrdf(str(REFERENCE / "r2c6_minimal_spherized.urdf"))
        ref_data = ref.createData()
        q_ref = pin.neutral(ref)
        ref_fk = median_us(lambda: pin.framesForwardKinematics(ref, ref_data, q_ref))
        rows.append(("baseline: reference URDF FK", ref_fk, f"{ref.nframes} frames, fixed base"))
        rows.append(("ratio ours / baseline", rows[0][1] / ref_fk, "FK of all frames"))
    try:
        from r2op.robot.collision import CollisionWorld
    except ImportError:
        pass
    else:
        world = CollisionWorld(robot)
        assert not world.in_collision(q), "the ready pose must be collision-free"
        rows.append(
            (
                "self-collision check (ready pose)",
                median_us(lambda: world.in_collision(q), batch=50),
                "broad phase, ACM-enabled pairs only",
            )
        )
    report(rows)


if __name__ == "__main__":
    np.set_printoptions(precision=3)
    main()
