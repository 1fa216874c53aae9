"""The planner's ambient vector space: coordinates ``x`` ↔ whole-robot configurations ``q``.

OMPL's constrained state spaces (Kingston, Moll & Kavraki 2018/2019) wrap a real vector space.
r2op plans one subtask in the coordinates that move:

* when the base floats: ``x = [p, w, θ]`` with the base position ``p`` in the world [m], the
  base rotation vector ``w`` about the *start* orientation ``R_0`` (``R = R_0 exp([w]×)``, so
  ``w`` is in the start base frame's axes [rad]) and the moving joints' angles ``θ`` [rad];
* otherwise just ``x = θ``.

Every other coordinate of ``q`` stays as in the start. A rotation vector about the start
orientation is a chart of SO(3) without singularity for ``|w| < π``, far beyond any subtask's
base rotation, so straight lines in ``x`` are sensible interpolations. The mappings run in
the compiled kernel (:attr:`AmbientSpace.kernel`), which also evaluates constraint stacks in
these coordinates (:mod:`r2op.plan.stack`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from r2op.plan import kernel
from r2op.robot.model import BASE_NQ, BASE_NV, Robot

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
TWO_PI = 2.0 * math.pi
DEFAULT_BASE_REACH = 2.0
"""Half-width [m] of the base position box about the start when no workspace is given."""


class AmbientSpace:
    """Coordinates of one subtask's moving degrees of freedom.

    Args:
        robot: the robot.
        start: the start configuration (nq,); fixes everything that does not move.
        joints: the moving joints, in any order (stored in model order).
        floating_base: the base moves (six leading coordinates).
        workspace: bounds (lower, upper) of the base position in the world [m]; default the
            start position ± :data:`DEFAULT_BASE_REACH`.
    """

    def __init__(
        self,
        robot: Robot,
        start: FloatArray,
        joints: Sequence[str],
        floating_base: bool,
        workspace: tuple[FloatArray, FloatArray] | None = None,
    ) -> None:
        start = np.array(start, dtype=float)
        if start.shape != (robot.nq,):
            raise ValueError(f"start must have {robot.nq} entries, not {start.shape}")
        self.robot = robot
        self.start = start
        self.start.flags.writeable = False
        self.floating_base = floating_base
        ordered = sorted({robot.joint_index(name) for name in joints})
        self.joint_names: tuple[str, ...] = tuple(robot.joint_names[i] for i in ordered)
        self.joint_q: IntArray = np.array(ordered, dtype=np.int64) + BASE_NQ
        self.joint_v: IntArray = np.array(ordered, dtype=np.int64) + BASE_NV
        self.offset = 6 if floating_base else 0
        self.dimension = self.offset + len(ordered)
        self._rotation0 = pin.Quaternion(start[3:7]).matrix()
        lower_j, upper_j = robot.lower[ordered], robot.upper[ordered]
        if floating_base:
            if workspace is None:
                low_p = start[:3] - DEFAULT_BASE_REACH
                high_p = start[:3] + DEFAULT_BASE_REACH
            else:
                low_p, high_p = (np.asarray(b, dtype=float) for b in workspace)
                if low_p.shape != (3,) or high_p.shape != (3,) or np.any(low_p > high_p):
                    raise ValueError("workspace must be (lower, upper) of three values each")
            self.lower = np.concatenate([low_p, np.full(3, -math.pi), lower_j])
            self.upper = np.concatenate([high_p, np.full(3, math.pi), upper_j])
        else:
            self.lower = np.array(lower_j, dtype=float)
            self.upper = np.array(upper_j, dtype=float)
        self.lower.flags.writeable = False
        self.upper.flags.writeable = False
        self.velocity_columns: IntArray = (
            np.concatenate([np.arange(BASE_NV), self.joint_v]) if floating_base else self.joint_v
        )
        """The velocity coordinates that move, in the order of ``x``."""
        self.kernel = kernel.space(robot, start, self.joint_q.tolist(), floating_base)
        """The kernel's copy of this space (the same mappings, compiled)."""

    # ----------------------------------------------------------------------------- mapping

    def to_q(self, x: FloatArray) -> FloatArray:
        """The configuration (nq,) at coordinates ``x``."""
        q: FloatArray = self.kernel.to_q(np.asarray(x, dtype=float))
        return q

    def to_q_many(self, xs: FloatArray) -> FloatArray:
        """The configurations (N × nq) at N coordinates ``xs`` (N × dimension)."""
        qs: FloatArray = self.kernel.to_q_many(
            np.asarray(xs, dtype=float).reshape(-1, self.dimension)
        )
        return qs

    def to_x(self, q: FloatArray) -> FloatArray:
        """The coordinates of configuration ``q`` (the non-moving part of ``q`` is ignored)."""
        x: FloatArray = self.kernel.to_x(np.asarray(q, dtype=float))
        return x

    def contains(self, x: FloatArray, tolerance: float = 1e-9) -> bool:
        """True when ``x`` is within the bounds (joint limits, workspace) ± ``tolerance``."""
        return bool(np.all(x >= self.lower - tolerance) and np.all(x <= self.upper + tolerance))

    def ambient_jacobian(self, x: FloatArray) -> FloatArray:
        """``∂v/∂x`` restricted to the moving velocity coordinates (n × n).

        Pinocchio's free-flyer velocity is ``[R_bᵀ ṗ, ω_b]`` (base frame); with
        ``R = R_0 exp(w)``, ``ω_b = J_r(w) ẇ`` (``J_r`` the right Jacobian of exp, Jexp3).
        Multiplying a constraint Jacobian's moving columns by this gives ``∂f/∂x``.
        """
        out = np.eye(self.dimension)
        if self.offset:
            rotation = self._rotation0 @ pin.exp3(np.asarray(x[3:6], dtype=float))
            out[:3, :3] = rotation.T
            out[3:6, 3:6] = pin.Jexp3(np.asarray(x[3:6], dtype=float))
        return out

    def velocities(self, xs: FloatArray, xdots: FloatArray) -> FloatArray:
        """The pinocchio velocities (N × nv) of moving along ``xdots`` at ``xs`` (N × dim)."""
        out: FloatArray = self.kernel.velocities(
            np.asarray(xs, dtype=float), np.asarray(xdots, dtype=float)
        )
        return out

    # ------------------------------------------------------------------------- metrics

    def scales(self, angle: float, length: float) -> FloatArray:
        """Per-coordinate resolution: ``length`` [m] for the base position, ``angle`` [rad]
        for the base rotation and the joints."""
        out = np.full(self.dimension, angle)
        if self.offset:
            out[:3] = length
        return out

    def nearest_equivalent(self, x: FloatArray, reference: FloatArray) -> FloatArray:
        """``x`` with each joint angle moved by multiples of 2π to the equivalent nearest
        ``reference`` that is within the joint's limits (joints limited to about ±π)."""
        out = np.array(x, dtype=float)
        for k in range(self.offset, self.dimension):
            low, high = self.lower[k], self.upper[k]
            if high - low < TWO_PI - 1e-3:
                continue
            turns = round((reference[k] - out[k]) / TWO_PI)
            for shift in (turns, turns - 1, turns + 1):
                candidate = out[k] + shift * TWO_PI
                if low <= candidate <= high and abs(candidate - reference[k]) < abs(
                    out[k] - reference[k]
                ):
                    out[k] = candidate
        return out
