"""Our R2C6 kinematics agree with the reference description, frame by frame."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from r2op.robot.model import Robot

# The reference places r2/robot_base under a fixed world anchor rotated by rpy (0, π, π); our
# model has a free-flyer there instead, so its base goes where the reference's anchor puts it.
ANCHOR_LINKS = {"r2/world_ref", "r2/robot_world"}


def test_every_frame_matches_the_reference_at_random_configurations(
    reference_r2c6: Path,
) -> None:
    ours = Robot.load("r2c6")
    ref = pin.buildModelFromUrdf(str(reference_r2c6 / "r2c6_minimal_spherized.urdf"))
    ref_data = ref.createData()
    data = ours.model.createData()

    ref_bodies = {f.name for f in ref.frames if f.type == pin.FrameType.BODY}
    assert ref_bodies - ANCHOR_LINKS == set(ours.frame_names)
    assert set(ref.names[1:]) >= set(ours.joint_names)
    for name in ours.joint_names:
        idx_q = ref.joints[ref.getJointId(name)].idx_q
        assert ref.lowerPositionLimit[idx_q] == ours.lower[ours.joint_index(name)], name
        assert ref.upperPositionLimit[idx_q] == ours.upper[ours.joint_index(name)], name

    rng = np.random.default_rng(7)
    pin.framesForwardKinematics(ref, ref_data, pin.neutral(ref))
    base = ref_data.oMf[ref.getFrameId("r2/robot_base")]
    pairs = [(ours.frame_id(n), ref.getFrameId(n)) for n in ours.frame_names]
    worst = 0.0
    for _ in range(1000):
        q = ours.random_configuration(rng, base=base)
        q_ref = np.zeros(ref.nq)
        for name in ours.joint_names:
            q_ref[ref.joints[ref.getJointId(name)].idx_q] = q[ours.q_index(name)]
        pin.framesForwardKinematics(ours.model, data, q)
        pin.framesForwardKinematics(ref, ref_data, q_ref)
        for mine, theirs in pairs:
            error = np.abs(data.oMf[mine].homogeneous - ref_data.oMf[theirs].homogeneous).max()
            worst = max(worst, float(error))
    assert worst < 1e-9, f"largest pose difference {worst:.3g}"
