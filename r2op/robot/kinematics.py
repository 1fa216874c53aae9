"""Forward kinematics and frame Jacobians.

Poses are homogeneous transforms ``T_a_b`` (the pose of frame b in frame a). Jacobians map
velocity vectors ``v`` to twists ``[linear; angular]`` (6 × nv):

* world: the linear velocity of the frame origin and the angular velocity of the frame, both
  in world axes (pinocchio's LOCAL_WORLD_ALIGNED);
* relative to frame i: the velocity of frame j's origin relative to frame i and the angular
  velocity of j relative to i, both in frame i's axes — what a constraint c(i, j) needs.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from r2op.robot.model import Robot

FloatArray = npt.NDArray[np.float64]
_WORLD = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def skew(vector: FloatArray) -> FloatArray:
    """The 3 × 3 matrix ``[v]×`` with ``[v]× w = v × w``."""
    x, y, z = vector
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


class Kinematics:
    """A kinematic workspace of one robot: pinocchio data for one configuration at a time.

    Call :meth:`update` (placements) or :meth:`update_jacobians` (placements and joint
    Jacobians) with a configuration, then query frames. Not thread-safe: one per thread.
    """

    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self.model = robot.model
        self.data = robot.model.createData()
        self._j = np.zeros((6, robot.nv))

    def update(self, q: FloatArray) -> None:
        """Compute the world placement of every frame at configuration ``q``."""
        pin.framesForwardKinematics(self.model, self.data, q)

    def update_jacobians(self, q: FloatArray) -> None:
        """Compute placements and joint Jacobians at ``q`` (then query :meth:`jacobian`)."""
        pin.computeJointJacobians(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)

    def placements(
        self, qs: FloatArray, frame_ids: Sequence[int]
    ) -> dict[int, tuple[FloatArray, FloatArray]]:
        """World rotations (N × 3 × 3) and positions (N × 3 [m]) of ``frame_ids`` at each
        of the N configurations ``qs`` (N × nq); only those frames are placed."""
        n = len(qs)
        ids = list(dict.fromkeys(frame_ids))
        out = {f: (np.empty((n, 3, 3)), np.empty((n, 3))) for f in ids}
        model, data = self.model, self.data
        for k, q in enumerate(qs):
            pin.forwardKinematics(model, data, q)
            for f in ids:
                placement = pin.updateFramePlacement(model, data, f)
                rotations, positions = out[f]
                rotations[k] = placement.rotation
                positions[k] = placement.translation
        return out

    def placement(self, frame_id: int) -> pin.SE3:
        """World placement of frame ``frame_id`` (after :meth:`update`)."""
        return self.data.oMf[frame_id]

    def pose(self, frame: str, relative_to: str | None = None) -> FloatArray:
        """``T_i_j``: the pose of ``frame`` in ``relative_to`` (world when ``None``), 4 × 4."""
        j = self.data.oMf[self.robot.frame_id(frame)]
        if relative_to is None:
            return np.asarray(j.homogeneous)
        i = self.data.oMf[self.robot.frame_id(relative_to)]
        return np.asarray(i.actInv(j).homogeneous)

    def world_jacobian(self, frame_id: int) -> FloatArray:
        """6 × nv world Jacobian of frame ``frame_id`` (after :meth:`update_jacobians`)."""
        return np.asarray(pin.getFrameJacobian(self.model, self.data, frame_id, _WORLD))

    def jacobian(self, frame: str, relative_to: str | None = None) -> FloatArray:
        """6 × nv Jacobian of ``frame`` in world or relative to frame ``relative_to``.

        Must follow :meth:`update_jacobians` at the configuration of interest.
        """
        j_id = self.robot.frame_id(frame)
        jj = self.world_jacobian(j_id)
        if relative_to is None:
            return jj
        return self.relative_jacobian(self.robot.frame_id(relative_to), j_id, jj)

    def relative_jacobian(
        self, base_id: int, frame_id: int, frame_jacobian: FloatArray | None = None
    ) -> FloatArray:
        """6 × nv Jacobian of frame ``frame_id`` relative to frame ``base_id``, in its axes.

        With ``p`` the position of j in i (world axes) and ``R_i`` the rotation of frame i:
        ``v = R_iᵀ (v_j − v_i − ω_i × p)``, ``ω = R_iᵀ (ω_j − ω_i)``.
        """
        ji = self.world_jacobian(base_id)
        jj = self.world_jacobian(frame_id) if frame_jacobian is None else frame_jacobian
        oi, oj = self.data.oMf[base_id], self.data.oMf[frame_id]
        rt = oi.rotation.T
        out = np.empty_like(jj)
        p = oj.translation - oi.translation
        out[:3] = rt @ (jj[:3] - ji[:3] + skew(p) @ ji[3:])
        out[3:] = rt @ (jj[3:] - ji[3:])
        return out
