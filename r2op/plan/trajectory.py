"""A timed whole-robot trajectory: what the planner produces and a backend executes.

Configurations use pinocchio's layout (see :mod:`r2op.robot.model`): ``q = [base position
(m), base quaternion (x, y, z, w), joint angles (rad)]`` with the base placement given in the
world frame. Velocities, when present, use pinocchio's tangent layout ``v = [base linear,
base angular (base frame), joint rates (rad/s)]``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from r2op.errors import R2opError
from r2op.robot.model import BASE_NQ

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.intp]


class TrajectoryError(R2opError, ValueError):
    """A trajectory whose arrays are inconsistent (shapes, times, quaternions)."""


def _frozen(array: npt.ArrayLike, name: str, ndim: int) -> FloatArray:
    out = np.array(array, dtype=np.float64)
    if out.ndim != ndim:
        raise TrajectoryError(f"{name} must have {ndim} dimension(s), got shape {out.shape}")
    if not np.all(np.isfinite(out)):
        raise TrajectoryError(f"{name} has non-finite values")
    out.setflags(write=False)
    return out


def slerp(q0: npt.ArrayLike, q1: npt.ArrayLike, alpha: npt.ArrayLike) -> FloatArray:
    """Spherical linear interpolation of unit quaternions ``(x, y, z, w)``, shortest arc.

    Vectorised: ``q0`` and ``q1`` have shape (..., 4) and ``alpha`` broadcasts against (...);
    nearly parallel pairs (``|q0 · q1| > 0.9995``) are interpolated linearly and normalised.
    """
    a, b = np.asarray(q0, dtype=np.float64), np.asarray(q1, dtype=np.float64)
    u = np.asarray(alpha, dtype=np.float64)[..., None]
    dot = np.sum(a * b, axis=-1, keepdims=True)
    b = np.where(dot < 0.0, -b, b)
    dot = np.abs(dot)
    near = dot > 0.9995
    linear = a + u * (b - a)
    linear = linear / np.linalg.norm(linear, axis=-1, keepdims=True)
    theta = np.arccos(np.where(near, 0.5, dot))  # 0.5: any angle away from 0 where unused
    sine = np.sin(theta)
    arc = (np.sin((1.0 - u) * theta) / sine) * a + (np.sin(u * theta) / sine) * b
    return np.asarray(np.where(near, linear, arc), dtype=np.float64)


@dataclass(frozen=True, eq=False)
class Trajectory:
    """A timed trajectory of the whole robot (floating base plus joints).

    Attributes:
        times: sample times [s], shape (n,), starting at 0 and strictly increasing.
        q: configurations, shape (n, nq), pinocchio layout, base placement in the world.
        v: optional velocities, shape (n, nv), pinocchio tangent layout.
        joint_names: optional names of the joints (nq - 7 of them), for export.

    The arrays are copied and made read-only. Between samples, :meth:`sample` interpolates
    joints linearly, the base position linearly and the base orientation by slerp;
    :meth:`samples` does the same for many times at once.
    """

    times: FloatArray
    q: FloatArray
    v: FloatArray | None = None
    joint_names: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        times = _frozen(self.times, "times", 1)
        q = _frozen(self.q, "q", 2)
        n = times.shape[0]
        if n < 1:
            raise TrajectoryError("a trajectory needs at least one sample")
        if times[0] != 0.0:
            raise TrajectoryError(f"times must start at 0 s, got {times[0]!r}")
        if n > 1 and not np.all(np.diff(times) > 0.0):
            k = int(np.argmin(np.diff(times)))
            raise TrajectoryError(
                f"times must be strictly increasing: t[{k}]={times[k]!r}, "
                f"t[{k + 1}]={times[k + 1]!r}"
            )
        if q.shape[0] != n or q.shape[1] < BASE_NQ:
            raise TrajectoryError(f"q must have shape ({n}, nq ≥ {BASE_NQ}), got {q.shape}")
        norms = np.linalg.norm(q[:, 3:BASE_NQ], axis=1)
        if not np.allclose(norms, 1.0, atol=1e-6):
            k = int(np.argmax(np.abs(norms - 1.0)))
            raise TrajectoryError(f"base quaternion of sample {k} has norm {norms[k]:.6g}")
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "q", q)
        if self.v is not None:
            v = _frozen(self.v, "v", 2)
            if v.shape != (n, q.shape[1] - 1):
                raise TrajectoryError(f"v must have shape ({n}, {q.shape[1] - 1}), got {v.shape}")
            object.__setattr__(self, "v", v)
        names = tuple(self.joint_names)
        if names and len(names) != q.shape[1] - BASE_NQ:
            raise TrajectoryError(
                f"{len(names)} joint names for {q.shape[1] - BASE_NQ} joints in q"
            )
        object.__setattr__(self, "joint_names", names)

    @classmethod
    def hold(cls, q: npt.ArrayLike, duration: float = 0.0, **kwargs: Any) -> Trajectory:
        """A trajectory that stays at configuration ``q`` for ``duration`` [s]."""
        row = np.asarray(q, dtype=np.float64)
        if duration <= 0.0:
            return cls(np.zeros(1), row[None, :], **kwargs)
        return cls(np.array([0.0, duration]), np.stack([row, row]), **kwargs)

    @property
    def duration(self) -> float:
        """Time of the last sample [s]."""
        return float(self.times[-1])

    @property
    def nq(self) -> int:
        """Size of a configuration vector."""
        return int(self.q.shape[1])

    def __len__(self) -> int:
        return int(self.times.shape[0])

    def segments(self, times: npt.ArrayLike) -> tuple[IntArray, FloatArray]:
        """Indices ``k`` and fractions ``alpha`` in [0, 1] with each time between samples k
        and k + 1 (times [s] outside [0, duration] are clamped); arrays of the shape of
        ``times``."""
        t = np.asarray(times, dtype=np.float64)
        n = len(self)
        if n == 1:
            return np.zeros(t.shape, dtype=np.intp), np.zeros(t.shape)
        k = np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, n - 2)
        t0, t1 = self.times[k], self.times[k + 1]
        alpha = (t - t0) / (t1 - t0)
        alpha = np.where(t <= 0.0, 0.0, np.where(t >= self.duration, 1.0, alpha))
        return k, np.asarray(alpha, dtype=np.float64)

    def sample(self, t: float) -> FloatArray:
        """Configuration at time ``t`` [s] (clamped to [0, duration])."""
        return np.asarray(self.samples(np.array([t]))[0], dtype=np.float64)

    def samples(self, times: npt.ArrayLike) -> FloatArray:
        """Configurations at ``times`` [s], shape (m,) → (m, nq), as :meth:`sample` at each."""
        t = np.asarray(times, dtype=np.float64).reshape(-1)
        if len(self) == 1:
            return np.repeat(self.q[:1], t.shape[0], axis=0)
        k, alpha = self.segments(t)
        q0, q1 = self.q[k], self.q[k + 1]
        out = q0 + alpha[:, None] * (q1 - q0)
        out[:, 3:BASE_NQ] = slerp(q0[:, 3:BASE_NQ], q1[:, 3:BASE_NQ], alpha)
        return np.asarray(out, dtype=np.float64)

    def joint_rates(self) -> FloatArray:
        """Joint rates [rad/s] of each segment, shape (n - 1, nq - 7): what linear
        interpolation commands between samples."""
        if len(self) == 1:
            return np.zeros((0, self.nq - BASE_NQ))
        dq = np.diff(self.q[:, BASE_NQ:], axis=0)
        return np.asarray(dq / np.diff(self.times)[:, None], dtype=np.float64)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-friendly dict (lists of floats) that :meth:`from_dict` reads back."""
        return {
            "times": self.times.tolist(),
            "q": self.q.tolist(),
            "v": None if self.v is None else self.v.tolist(),
            "joint_names": list(self.joint_names),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Trajectory:
        """The trajectory that :meth:`to_dict` wrote."""
        v = data.get("v")
        names: Sequence[str] = data.get("joint_names") or ()
        return cls(
            np.asarray(data["times"], dtype=np.float64),
            np.asarray(data["q"], dtype=np.float64),
            None if v is None else np.asarray(v, dtype=np.float64),
            tuple(names),
        )
