"""The simulated R2 in ARGOS: :class:`SimulatedR2`, a :class:`~r2op.run.backend.Backend`.

Frames: poses are 4 × 4 homogeneous transforms in the world frame unless named otherwise; the
world's vertical is +z (gravity along −z).

The simulator (:class:`SimulatedR2`) is kinematic. Per control tick of ``dt = 1 / rate``:

1. Joints follow the linearly interpolated command through a first-order lag,
   ``q ← q + (1 − e^(−dt/τ)) (q_cmd − q)``.
2. The *nominal* base follows from the joints and the stance gripper (the first link holding a
   handrail): ``T_world_base = T_world_stance · T_base_stance(q)⁻¹``. With no handrail held the
   base follows the planned base through the same lag (ARGOS carries the robot).
3. ARGOS drift (robots whose ``robot.yaml`` has ``argos``). The gimbal point ``g`` is fixed in
   the gimbal frame (``argos.frame``, R2's ``r2/waist_center``) where the centre of mass was
   when the simulator was built (ARGOS balanced). A horizontal offset ``d`` of the centre of
   mass ``c`` from ``g`` (``d = P_xy (c − g)``) loads the gimbal with the torque ``m g ẑ × d``;
   its rotational stiffness ``k`` turns it into the tilt ``θ* = clip((m g / k) ẑ × d + n,
   θ_max)`` with seeded noise ``n ~ N(0, σ²)`` per axis drawn once per execution. The drift
   ``θ`` approaches ``θ*`` with time constant ``τ_argos`` and is applied as a rotation of the
   base about the stance gripper (about ``g`` with no handrail held), so the stance foot stays
   put. With two or more handrails held the applied drift is scaled by
   ``double_support_drift_scale``.
4. Leg compliance. With exactly one handrail held the stance leg sags along gravity by
   ``δ* = clip(c_leg |P_xy (c − p_stance)| + n_leg, 0, δ_max)`` (seeded ``n_leg`` per
   execution), approached with ``τ_argos``; otherwise the deflection stays as it is. The
   sag translates the whole robot (the leg bends outside its joints), so the stance gripper's
   kinematic pose sits up to ``δ_max`` off its handrail: fixed-link tolerances must allow it.
5. Safety: the roll and pitch of the gimbal frame relative to its level orientation (its
   orientation at start-up, or the ``level`` given; yaw is free) must stay within
   ``safety_band``: a tilt that grows outside
   it is a ``safety`` fault that stops the motion and latches until
   :meth:`SimulatedR2.reset_fault` (motions back towards level are then allowed).

Drift and deflection are re-based whenever the set of held handrails changes (the measured
base is continuous), so the state after one execution is the start of the next.

The simulation is causal and open loop (the command does not depend on the measured state),
so :meth:`SimulatedR2.execute` computes a whole execution at once: the lags over all ticks,
forward kinematics and the centre of mass in one loop over the ticks, the base composition,
drift and roll/pitch vectorised; then the checks run in tick order and the motion is cut at
the first fault, as if the ticks had been stepped one by one.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt
import pinocchio as pin
from scipy.spatial.transform import Rotation

from r2op.plan.trajectory import Trajectory
from r2op.robot.kinematics import Kinematics
from r2op.robot.model import BASE_NQ, Robot
from r2op.run.backend import (
    Attachment,
    BackendError,
    BackendEvent,
    CollisionCheck,
    ExecutionResult,
    ExecutionSample,
    Fault,
    GripperCommand,
    GripperResult,
    Hold,
    MeasuredState,
    Monitor,
    ObjectNotFound,
)

FloatArray = npt.NDArray[np.float64]
_UP = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class SimObject:
    """An object of the simulated world.

    Attributes:
        name: unique name (also its frame id in logs).
        pose: world pose (4 × 4) at start.
        grasps: grasp frames in the object frame (4 × 4 each); list both orientations of a
            symmetric grasp.
        fixed: True for a world-fixed object (a handrail: closing on it fixes the link to the
            world); False for a movable one (a strap of a bag: closing attaches the object).
    """

    name: str
    pose: FloatArray = field(compare=False)
    grasps: Mapping[str, FloatArray] = field(default_factory=dict, compare=False)
    fixed: bool = False


@dataclass(frozen=True)
class SimulationOptions:
    """Options of :class:`SimulatedR2` (see the module docstring for the models).

    Attributes:
        seed: seed of every random draw.
        rate: controller rate [Hz].
        time_constant: first-order tracking lag τ [s].
        settle_time: time tracked after the trajectory's end [s].
        limit_tolerance: slack on position limits [rad] and, relative, on velocity limits.
        start_tolerance: largest joint difference [rad] between the trajectory's start and
            the measured state.
        argos: simulate the ARGOS gimbal (drift and safety band) of a robot whose
            ``robot.yaml`` has one (its ``argos.frame`` is the torso frame it holds).
        argos_stiffness: rotational stiffness k of the gimbal about x and y [N·m/rad].
        argos_max_drift: cap θ_max on the drift angle [rad].
        argos_noise: σ of the drift noise per axis [rad].
        argos_time_constant: time constant of drift and leg deflection [s].
        double_support_drift_scale: factor on the drift with two or more handrails held.
        safety_band: largest roll or pitch of the gimbal frame from level [rad].
        gravity: gravitational acceleration g [m/s²].
        leg_compliance: sag c_leg of the stance leg per metre of CoM lever arm [m/m].
        leg_deflection_max: cap δ_max on the sag [m].
        leg_noise: σ of the sag noise [m].
        capture_position: largest gripper-to-grasp-frame distance for a grasp [m].
        capture_angle: largest gripper-to-grasp-frame rotation for a grasp [rad].
        hold_position_tolerance: largest drift of a non-stance held gripper [m].
        hold_angle_tolerance: largest rotation of a non-stance held gripper [rad].
        collision_period: period of collision and hold checks [s].
        gripper_time: time a gripper command takes [s].
    """

    seed: int = 0
    rate: float = 500.0
    time_constant: float = 0.02
    settle_time: float = 0.1
    limit_tolerance: float = 1e-6
    start_tolerance: float = 0.02
    argos: bool = True
    argos_stiffness: float = 1.0e4
    argos_max_drift: float = math.radians(0.5)
    argos_noise: float = math.radians(0.02)
    argos_time_constant: float = 0.3
    double_support_drift_scale: float = 0.1
    safety_band: float = math.radians(3.0)
    gravity: float = 9.81
    leg_compliance: float = 0.005
    leg_deflection_max: float = 0.0008
    leg_noise: float = 2e-4
    capture_position: float = 0.02
    capture_angle: float = 0.15
    hold_position_tolerance: float = 0.01
    hold_angle_tolerance: float = 0.05
    collision_period: float = 0.02
    gripper_time: float = 0.5

    def __post_init__(self) -> None:
        positive = ("rate", "time_constant", "argos_stiffness", "argos_time_constant")
        for name in positive:
            if not getattr(self, name) > 0.0:
                raise ValueError(f"SimulationOptions.{name} must be > 0, got {getattr(self, name)}")
        for name, value in vars(self).items():
            if isinstance(value, float) and value < 0.0:
                raise ValueError(f"SimulationOptions.{name} must be ≥ 0, got {value}")


def roll_pitch(rotation: FloatArray, level: FloatArray) -> tuple[float, float]:
    """Roll and pitch [rad] of ``rotation`` from ``level`` (world x and y components).

    The swing of the world vertical, ``ẑ → R Rₗᵀ ẑ``, as a rotation vector; yaw is ignored.
    """
    roll, pitch = roll_pitches(np.asarray(rotation)[None], level)[0]
    return float(roll), float(pitch)


def roll_pitches(rotations: FloatArray, level: FloatArray) -> FloatArray:
    """:func:`roll_pitch` of many rotations: shape (m, 3, 3) → (m, 2) [rad]."""
    up = (rotations @ level.T)[:, :, 2]
    sine = np.hypot(up[:, 0], up[:, 1])  # |ẑ × up|, with ẑ × up = (−up_y, up_x, 0)
    angle = np.arctan2(sine, up[:, 2])
    level_enough = sine >= 1e-15
    scale = np.divide(angle, sine, out=np.zeros_like(sine), where=level_enough)
    swing = np.stack([-up[:, 1] * scale, up[:, 0] * scale], axis=1)
    return np.where(level_enough[:, None], swing, 0.0)


def _tilts(roll_pitch: FloatArray) -> FloatArray:
    """The larger of |roll| and |pitch| [rad], shape (m, 2) → (m,)."""
    return np.asarray(np.abs(roll_pitch).max(axis=1), dtype=np.float64)


def _lag(targets: FloatArray, start: FloatArray, gain: float) -> FloatArray:
    """The first-order lag ``x_k = x_(k−1) + gain (target_k − x_(k−1))`` from ``x_0 = start``
    over the rows of ``targets`` (m, n): rows x_1 … x_m.

    A loop over the ticks (~1.5 µs a tick): ``scipy.signal.lfilter`` gives the same numbers
    bit for bit, faster, but importing scipy.signal adds 0.36 s to every ``r2op run``.
    """
    out = np.empty_like(targets)
    x = np.array(start, dtype=np.float64)
    keep = 1.0 - gain
    for k, target in enumerate(targets):
        x = keep * x + gain * target
        out[k] = x
    return out


def _apply(rotations: FloatArray, vectors: FloatArray) -> FloatArray:
    """``R_k v_k`` for rotations (m, 3, 3) and vectors (m, 3) or one vector (3,): (m, 3)."""
    if vectors.ndim == 1:
        return np.asarray(rotations @ vectors)
    return np.asarray((rotations @ vectors[:, :, None])[:, :, 0])


def _clip_norms(vectors: FloatArray, limit: float) -> FloatArray:
    """Rows of ``vectors`` (m, 3) scaled down to a norm of at most ``limit``."""
    norm = np.linalg.norm(vectors, axis=1)
    scale = np.divide(limit, norm, out=np.ones_like(norm), where=norm > limit)
    return np.asarray(vectors * scale[:, None])


def _pose_error(a: pin.SE3, b: pin.SE3) -> tuple[float, float]:
    distance = float(np.linalg.norm(a.translation - b.translation))
    angle = float(np.linalg.norm(pin.log3(a.rotation.T @ b.rotation)))
    return distance, angle


@dataclass(frozen=True, eq=False)
class _SimulatedMotion:
    """Ticks 1 … m of one execution, simulated at once (row k − 1 holds tick k).

    Attributes:
        joints: joint angles [rad], (m, nq − 7).
        q: measured configurations, (m, nq).
        nominals: the nominal base per tick with nothing held (else empty).
        theta: ARGOS drift state θ [rad], (m, 3).
        delta: leg deflection state δ [m], (m, 3).
        roll_pitch: gimbal frame roll and pitch from level [rad], (m, 2).
        held: at the check ticks k, placements of the non-stance held links relative to the
            base, by k.
    """

    joints: FloatArray
    q: FloatArray
    nominals: list[pin.SE3]
    theta: FloatArray
    delta: FloatArray
    roll_pitch: FloatArray
    held: dict[int, list[pin.SE3]]


class SimulatedR2:
    """A kinematic simulation of R2 in ARGOS (see the module docstring).

    Args:
        robot: the robot model.
        q: initial configuration (nothing held).
        objects: the world's objects (handrails, bags).
        options: simulation options.
        level: world rotation (3 × 3) of the gimbal frame when ARGOS holds it level; by
            default its rotation at ``q`` (the robot hangs level). A simulator resumed from
            a drifted state passes the level of the run's start.
        time: the clock at ``q`` [s] (a resumed run's goes on from its checkpoint).
    """

    def __init__(
        self,
        robot: Robot,
        q: npt.ArrayLike,
        objects: Iterable[SimObject] = (),
        options: SimulationOptions | None = None,
        *,
        level: npt.ArrayLike | None = None,
        time: float = 0.0,
    ) -> None:
        self.robot = robot
        self.options = options or SimulationOptions()
        self._kin = Kinematics(robot)
        self._rng = np.random.default_rng(self.options.seed)
        q0 = np.array(q, dtype=np.float64)
        if q0.shape != (robot.nq,):
            raise BackendError(f"q must have {robot.nq} values, got shape {q0.shape}")
        self._objects = {o.name: o for o in objects}
        self._object_pose = {o.name: np.array(o.pose, dtype=np.float64) for o in objects}
        self._qj = q0[BASE_NQ:].copy()
        self._base_nominal = robot.base_of(q0)
        self._anchor: tuple[int, pin.SE3] | None = None
        self._theta = np.zeros(3)
        self._theta_bias = np.zeros(3)
        self._delta = np.zeros(3)
        self._delta_bias = np.zeros(3)
        self._drift_gain = 1.0
        self._holds: dict[str, Hold] = {}
        self._grips: dict[str, tuple[str, str]] = {}
        self._attached: dict[str, Attachment] = {}
        self._events: list[BackendEvent] = []
        self._time = float(time)
        self._fault: Fault | None = None
        self._mass = float(pin.computeTotalMass(robot.model))
        self._noise_theta = np.zeros(3)
        self._noise_delta = 0.0
        gimbal = robot.description.argos
        self._argos = self.options.argos and gimbal is not None
        self._gimbal_frame = gimbal.frame if gimbal is not None else robot.description.base
        self._gimbal_id = robot.frame_id(self._gimbal_frame) if self._argos else 0
        com_b = self._base_kinematics(self._qj)
        gimbal_b = self._kin.data.oMf[self._gimbal_id]
        self._gimbal_point = gimbal_b.actInv(com_b) if self._mass > 0.0 else np.zeros(3)
        self._level = (
            self._base_nominal.rotation @ gimbal_b.rotation
            if level is None
            else np.array(level, dtype=np.float64)
        )
        if self._level.shape != (3, 3):
            raise BackendError(f"level must be a 3 × 3 rotation, got shape {self._level.shape}")
        self._q = q0
        self._roll_pitch = roll_pitch(self._base_nominal.rotation @ gimbal_b.rotation, self._level)

    # ----------------------------------------------------------------------------- queries

    def state(self) -> MeasuredState:
        """The current measured state."""
        return self._state()

    def events(self) -> list[BackendEvent]:
        """Events since the last call (the queue is emptied)."""
        events, self._events = self._events, []
        return events

    def reset_fault(self) -> None:
        """Clear a latched safety fault (as an operator does after inspecting the robot)."""
        self._fault = None

    # --------------------------------------------------------------------------- execution

    def execute(
        self,
        trajectory: Trajectory,
        *,
        subtask: str = "",
        monitor: Monitor | None = None,
        collision_check: CollisionCheck | None = None,
    ) -> ExecutionResult:
        """Track ``trajectory`` at the controller rate, then settle for ``settle_time``.

        The trajectory is refused before moving (``start`` or ``limit`` fault) when it does
        not begin at the measured joints or breaks a joint position or velocity limit. While
        moving, a ``safety`` fault (ARGOS band), a ``collision`` (from ``collision_check``,
        every ``collision_period``), a ``hold`` fault (a held gripper other than the stance
        moved off its handrail) or a fault returned by ``monitor`` stops the robot where it
        is. The base placement in ``trajectory`` is followed only while no handrail is held.
        """
        opts = self.options
        if trajectory.nq != self.robot.nq:
            raise BackendError(f"trajectory has nq={trajectory.nq}, the robot {self.robot.nq}")
        start_q = self._q.copy()
        refusal = self._fault or self._refusal(trajectory, subtask)
        if refusal is not None:
            if refusal is self._fault:
                refusal = Fault(
                    "safety",
                    f"safety fault latched ({self._fault.message}); reset before moving",
                    self._time,
                    subtask,
                    q=start_q,
                )
            return self._finish(subtask, [self._time], [start_q], [start_q], refusal)

        self._noise_theta = np.array([*self._rng.normal(0.0, opts.argos_noise, 2), 0.0])
        self._noise_delta = float(self._rng.normal(0.0, opts.leg_noise))
        self._event("execute", f"executing {trajectory.duration:.3f} s trajectory", subtask)
        dt = 1.0 / opts.rate
        steps = math.ceil((trajectory.duration + opts.settle_time) / dt - 1e-9)
        check_every = max(1, round(opts.collision_period / dt))
        t0 = self._time
        ticks = np.arange(steps + 1) * dt
        times = np.asarray(t0 + ticks, dtype=np.float64)
        commanded = trajectory.samples(ticks)
        motion = self._simulate(commanded[1:], check_every, collision_check is not None)
        end, fault = self._first_fault(
            motion, times, commanded, subtask, check_every, monitor, collision_check
        )
        if end > 0:
            self._commit(motion, end - 1)
        self._time = float(times[end])
        if fault is not None and fault.kind == "safety":
            self._fault = fault
        measured = np.concatenate([start_q[None], motion.q[:end]])
        return self._finish(subtask, times[: end + 1], measured, commanded[: end + 1], fault)

    def _simulate(
        self, commands: FloatArray, check_every: int, hold_check: bool
    ) -> _SimulatedMotion:
        """Ticks 1 … m following ``commands`` (m, nq) from the current state (unchanged).

        ``hold_check``: keep the placements of the non-stance held links at every
        ``check_every``-th tick for the hold check.
        """
        opts = self.options
        m = commands.shape[0]
        dt = 1.0 / opts.rate
        alpha = 1.0 - math.exp(-dt / opts.time_constant)
        beta = 1.0 - math.exp(-dt / opts.argos_time_constant)
        joints = _lag(commands[:, BASE_NQ:], self._qj, alpha)
        com_b, gimbal_b, anchor_b, held = self._base_kinematics_of(joints, check_every, hold_check)
        nominals: list[pin.SE3] = []
        if self._anchor is None:
            nominals = self._follow_base(commands, alpha)
            rot_n = np.array([n.rotation for n in nominals]).reshape(m, 3, 3)
            pos_n = np.array([n.translation for n in nominals]).reshape(m, 3)
        else:
            assert anchor_b is not None
            anchor = self._anchor[1]
            rot_n = anchor.rotation @ np.swapaxes(anchor_b[:, :3, :3], 1, 2)
            pos_n = anchor.translation - _apply(rot_n, anchor_b[:, :3, 3])
        gimbal_b_point = _apply(gimbal_b[:, :3, :3], self._gimbal_point) + gimbal_b[:, :3, 3]
        gimbal_point = _apply(rot_n, gimbal_b_point) + pos_n
        com = _apply(rot_n, com_b) + pos_n
        if self._argos and self._mass > 0.0:
            d = com - gimbal_point
            gain = self._mass * opts.gravity / opts.argos_stiffness
            torque = np.stack([-d[:, 1], d[:, 0], np.zeros(m)], axis=1)
            target = _clip_norms(gain * torque + self._noise_theta, opts.argos_max_drift)
            theta = _lag(target, self._theta, beta)
        else:
            theta = np.repeat(self._theta[None], m, axis=0)
        pivot = gimbal_point if self._anchor is None else self._anchor[1].translation[None]
        if len(self._holds) == 1 and opts.leg_compliance > 0.0:
            lever = com - pivot
            sag = opts.leg_compliance * np.hypot(lever[:, 0], lever[:, 1]) + self._noise_delta
            target = np.zeros((m, 3))
            target[:, 2] = -np.clip(sag, 0.0, opts.leg_deflection_max)
            delta = _lag(target, self._delta, beta)
        else:
            delta = np.repeat(self._delta[None], m, axis=0)
        rot_d = Rotation.from_rotvec(self._drift_gain * (theta - self._theta_bias)).as_matrix()
        shift = pivot - _apply(rot_d, pivot) + (delta - self._delta_bias)
        rotation = rot_d @ rot_n
        q = np.empty((m, self.robot.nq))
        q[:, :3] = _apply(rot_d, pos_n) + shift
        q[:, 3:BASE_NQ] = Rotation.from_matrix(rotation).as_quat(canonical=True)
        q[:, BASE_NQ:] = joints
        if self._argos:
            tilt = roll_pitches(rotation @ gimbal_b[:, :3, :3], self._level)
        else:
            tilt = np.repeat(np.array([self._roll_pitch]), m, axis=0)
        return _SimulatedMotion(joints, q, nominals, theta, delta, tilt, held)

    def _base_kinematics_of(
        self, joints: FloatArray, check_every: int, hold_check: bool
    ) -> tuple[FloatArray, FloatArray, FloatArray | None, dict[int, list[pin.SE3]]]:
        """Per tick, with the base at the origin: the centre of mass (m, 3), the gimbal
        frame (m, 4, 4), the stance link (m, 4, 4; ``None`` with nothing held), and at every
        ``check_every``-th tick k the non-stance held links (``hold_check``), by k."""
        model, data = self._kin.model, self._kin.data
        m = joints.shape[0]
        q = np.zeros(self.robot.nq)
        q[BASE_NQ - 1] = 1.0
        com = np.zeros((m, 3))
        gimbal = np.empty((m, 4, 4))
        anchor = None if self._anchor is None else np.empty((m, 4, 4))
        anchor_id = 0 if self._anchor is None else self._anchor[0]
        others = [self.robot.frame_id(link) for link in list(self._holds)[1:]]
        held: dict[int, list[pin.SE3]] = {}
        with_mass, gimbal_id = self._mass > 0.0, self._gimbal_id
        for i in range(m):
            q[BASE_NQ:] = joints[i]
            if with_mass:
                com[i] = pin.centerOfMass(model, data, q)
            else:
                pin.forwardKinematics(model, data, q)
            gimbal[i] = pin.updateFramePlacement(model, data, gimbal_id).homogeneous
            if anchor is not None:
                anchor[i] = pin.updateFramePlacement(model, data, anchor_id).homogeneous
            if hold_check and others and (i + 1) % check_every == 0:
                held[i + 1] = [pin.updateFramePlacement(model, data, f) for f in others]
        return com, gimbal, anchor, held

    def _follow_base(self, commands: FloatArray, alpha: float) -> list[pin.SE3]:
        """With nothing held: the nominal base through the lag towards the commanded base
        placements, one per tick (the lag on SE(3), ``T ← T exp(α log(T⁻¹ T_cmd))``)."""
        nominal, out = self._base_nominal, []
        for command in commands:
            target = self.robot.base_of(command)
            nominal = nominal * pin.exp6(pin.log6(nominal.actInv(target)) * alpha)
            out.append(nominal)
        return out

    def _first_fault(
        self,
        motion: _SimulatedMotion,
        times: FloatArray,
        commanded: FloatArray,
        subtask: str,
        check_every: int,
        monitor: Monitor | None,
        collision_check: CollisionCheck | None,
    ) -> tuple[int, Fault | None]:
        """The tick the motion stops at and why (the last tick and ``None`` without a fault).

        In tick order, as a controller checks: the safety band every tick (a tilt outside the
        band that is growing; motions back towards level are allowed), then the held grippers
        and ``collision_check`` every ``check_every``-th tick, then ``monitor``.
        """
        opts = self.options
        steps = motion.q.shape[0]
        tilt = _tilts(motion.roll_pitch)
        previous = np.concatenate([[max(abs(a) for a in self._roll_pitch)], tilt[:-1]])
        unsafe = np.flatnonzero((tilt > opts.safety_band) & (tilt > previous))
        end = int(unsafe[0]) + 1 if self._argos and unsafe.size else steps + 1
        if monitor is not None:
            ticks: Iterable[int] = range(1, end)
        else:
            ticks = range(check_every, end, check_every) if collision_check is not None else ()
        for k in ticks:
            time, q = float(times[k]), motion.q[k - 1].copy()
            if collision_check is not None and k % check_every == 0:
                fault = self._hold_fault(q, motion.held.get(k, []), time, subtask)
                if fault is None:
                    collision = collision_check(q)
                    if collision is not None:
                        fault = Fault("collision", collision, time, subtask, q=q)
                if fault is not None:
                    return k, fault
            if monitor is not None:
                rp = motion.roll_pitch[k - 1]
                sample = ExecutionSample(
                    time, q, commanded[k].copy(), (float(rp[0]), float(rp[1])), subtask
                )
                fault = monitor(sample)
                if fault is not None:
                    return k, fault
        if end > steps:
            return steps, None
        roll, pitch = (float(x) for x in motion.roll_pitch[end - 1])
        axis, value = ("roll", roll) if abs(roll) >= abs(pitch) else ("pitch", pitch)
        return end, Fault(
            "safety",
            f"ARGOS gimbal {axis} {math.degrees(value):.2f}° of {self._gimbal_frame} "
            f"left the ±{math.degrees(opts.safety_band):.2f}° band",
            float(times[end]),
            subtask,
            value=value,
            limit=opts.safety_band,
            q=motion.q[end - 1].copy(),
        )

    def _hold_fault(
        self, q: FloatArray, placements: list[pin.SE3], time: float, subtask: str
    ) -> Fault | None:
        """A ``hold`` fault when a held gripper other than the stance moved off its handrail
        (``placements``: those grippers relative to the base at ``q``)."""
        opts = self.options
        base = self.robot.base_of(q)
        for hold, placement in zip(list(self._holds.values())[1:], placements, strict=True):
            distance, angle = _pose_error(base * placement, pin.SE3(hold.pose))
            if distance > opts.hold_position_tolerance or angle > opts.hold_angle_tolerance:
                return Fault(
                    "hold",
                    f"{hold.link} moved {distance * 1000:.1f} mm / "
                    f"{math.degrees(angle):.2f}° off handrail {hold.object}",
                    time,
                    subtask,
                    value=distance,
                    limit=opts.hold_position_tolerance,
                    q=q,
                )
        return None

    def _commit(self, motion: _SimulatedMotion, i: int) -> None:
        """Make row ``i`` of ``motion`` the current state."""
        self._qj = motion.joints[i].copy()
        self._theta = motion.theta[i].copy()
        self._delta = motion.delta[i].copy()
        self._q = motion.q[i].copy()
        self._roll_pitch = (float(motion.roll_pitch[i, 0]), float(motion.roll_pitch[i, 1]))
        if motion.nominals:
            self._base_nominal = motion.nominals[i]

    def _finish(
        self,
        subtask: str,
        times: npt.ArrayLike,
        measured: npt.ArrayLike,
        commanded: npt.ArrayLike,
        fault: Fault | None,
    ) -> ExecutionResult:
        if fault is not None:
            self._event("fault", str(fault), subtask, "error")
        return ExecutionResult(
            subtask,
            "ok" if fault is None else "fault",
            np.array(times),
            np.array(measured),
            np.array(commanded),
            fault,
            self._state(),
        )

    def _refusal(self, trajectory: Trajectory, subtask: str) -> Fault | None:
        """The first reason not to start ``trajectory``, checked before moving."""
        robot, opts, now = self.robot, self.options, self._time
        names = robot.joint_names
        joints = trajectory.q[:, BASE_NQ:]
        gap = np.abs(joints[0] - self._qj)
        if gap.max(initial=0.0) > opts.start_tolerance:
            j = int(np.argmax(gap))
            return Fault(
                "start",
                f"trajectory starts {gap[j]:.4f} rad from the measured {names[j]} "
                f"(tolerance {opts.start_tolerance} rad)",
                now,
                subtask,
                names[j],
                float(joints[0, j]),
                opts.start_tolerance,
                self._q.copy(),
            )
        candidates: list[tuple[float, Fault]] = []
        tol = opts.limit_tolerance
        outside = (joints < robot.lower - tol) | (joints > robot.upper + tol)
        if outside.any():
            i, j = (int(x) for x in np.argwhere(outside)[0])
            value = float(joints[i, j])
            limit = float(robot.lower[j] if value < robot.lower[j] else robot.upper[j])
            candidates.append(
                (
                    float(trajectory.times[i]),
                    Fault(
                        "limit",
                        f"{names[j]} position {value:.4f} rad at t={trajectory.times[i]:.3f} s "
                        f"is outside [{robot.lower[j]:.4f}, {robot.upper[j]:.4f}] rad",
                        now,
                        subtask,
                        names[j],
                        value,
                        limit,
                        self._q.copy(),
                    ),
                )
            )
        rates = [(trajectory.times[:-1], trajectory.joint_rates())]
        if trajectory.v is not None:
            rates.append((trajectory.times, trajectory.v[:, BASE_NQ - 1 :]))
        for rate_times, rate in rates:
            fast = np.abs(rate) > robot.velocity_limit * (1.0 + tol)
            if fast.any():
                i, j = (int(x) for x in np.argwhere(fast)[0])
                value = float(rate[i, j])
                candidates.append(
                    (
                        float(rate_times[i]),
                        Fault(
                            "limit",
                            f"{names[j]} velocity {value:.4f} rad/s at t={rate_times[i]:.3f} s "
                            f"exceeds its limit {robot.velocity_limit[j]:.4f} rad/s",
                            now,
                            subtask,
                            names[j],
                            value,
                            float(robot.velocity_limit[j]),
                            self._q.copy(),
                        ),
                    )
                )
        return min(candidates, key=lambda c: c[0])[1] if candidates else None

    def _base_kinematics(self, joints: FloatArray) -> FloatArray:
        """Frame placements relative to the base at ``joints``; returns the CoM in the base."""
        q = np.concatenate([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], joints])
        model, data = self._kin.model, self._kin.data
        if self._mass > 0.0:
            com = np.array(pin.centerOfMass(model, data, q))
        else:
            pin.forwardKinematics(model, data, q)
            com = np.zeros(3)
        pin.updateFramePlacements(model, data)
        return com

    # ------------------------------------------------------------------------ the grippers

    def gripper(self, link: str, command: GripperCommand, *, subtask: str = "") -> GripperResult:
        """Close (capture the nearest grasp frame within the capture tolerance) or open.

        Closing on a handrail (a fixed :class:`SimObject`) fixes the link to the world;
        closing on a movable object attaches it to the link. A capture outside the tolerance
        is a ``grasp`` fault (nothing changes). Opening releases what the link held; a
        released movable object stays in the world unless another gripper holds it.
        """
        frame_id = self.robot.frame_id(link)
        if command not in ("open", "close"):
            raise BackendError(f'gripper command must be "open" or "close", got {command!r}')
        if self._fault is not None:
            fault = Fault(
                "safety", f"safety fault latched ({self._fault.message})", self._time, subtask
            )
            return self._gripper_result(link, command, None, None, fault)
        self._time += self.options.gripper_time
        link_pose = self._frame_pose(frame_id)
        poses = self._poses()
        if command == "open":
            return self._open(link, link_pose, subtask)
        if link in self._grips:
            held, grasp = self._grips[link]
            return self._gripper_result(link, command, held, grasp, None)
        best: tuple[float, float, str, str] | None = None
        for candidate in self._objects.values():
            object_pose = pin.SE3(poses[candidate.name])
            for grasp, local in candidate.grasps.items():
                distance, angle = _pose_error(link_pose, object_pose * pin.SE3(local))
                if best is None or (distance, angle) < best[:2]:
                    best = (distance, angle, candidate.name, grasp)
        opts = self.options
        if best is None or best[0] > opts.capture_position or best[1] > opts.capture_angle:
            if best is None:
                message = f"{link} closed on nothing: the world has no grasp frames"
            else:
                message = (
                    f"{link} is {best[0] * 1000:.1f} mm / {math.degrees(best[1]):.1f}° from the "
                    f"nearest grasp frame {best[2]}/{best[3]} (capture tolerance "
                    f"{opts.capture_position * 1000:.1f} mm / "
                    f"{math.degrees(opts.capture_angle):.1f}°)"
                )
            nearest = None if best is None else best[0]
            limit = opts.capture_position
            fault = Fault("grasp", message, self._time, subtask, None, nearest, limit, self._q)
            self._event("fault", str(fault), subtask, "error")
            return self._gripper_result(link, command, None, None, fault)
        _, _, name, grasp = best
        self._grips[link] = (name, grasp)
        if self._objects[name].fixed:
            self._holds[link] = Hold(link, name, grasp, np.array(link_pose.homogeneous))
            self._reanchor()
            self._event("grasp", f"{link} holds handrail {name} ({grasp})", subtask)
        else:
            if name not in self._attached:
                relative = link_pose.actInv(pin.SE3(poses[name]))
                self._attached[name] = Attachment(name, link, np.array(relative.homogeneous))
            self._event("grasp", f"{link} grasped {name} ({grasp})", subtask)
        return self._gripper_result(link, command, name, grasp, None)

    def _open(self, link: str, link_pose: pin.SE3, subtask: str) -> GripperResult:
        if link not in self._grips:
            return self._gripper_result(link, "open", None, None, None)
        name, grasp = self._grips.pop(link)
        if link in self._holds:
            del self._holds[link]
            self._reanchor()
        attachment = self._attached.get(name)
        if attachment is not None and attachment.link == link:
            object_pose = link_pose * pin.SE3(attachment.link_to_object)
            others = [other for other, (obj, _) in self._grips.items() if obj == name]
            del self._attached[name]
            if others:
                other_pose = self._frame_pose(self.robot.frame_id(others[0]))
                relative = other_pose.actInv(object_pose)
                self._attached[name] = Attachment(name, others[0], np.array(relative.homogeneous))
            else:
                self._object_pose[name] = np.array(object_pose.homogeneous)
        self._event("release", f"{link} released {name}", subtask)
        return self._gripper_result(link, "open", name, grasp, None)

    def _gripper_result(
        self,
        link: str,
        command: GripperCommand,
        obj: str | None,
        grasp: str | None,
        fault: Fault | None,
    ) -> GripperResult:
        return GripperResult(link, command, fault is None, obj, grasp, fault, self._state())

    def attach(self, object_name: str, link: str) -> None:
        """Make movable object ``object_name`` follow ``link`` from where both are now."""
        obj = self._object(object_name)
        if obj.fixed:
            raise BackendError(f"{object_name} is fixed to the world and cannot be attached")
        link_pose = self._frame_pose(self.robot.frame_id(link))
        object_pose = pin.SE3(self._poses()[object_name])
        relative = link_pose.actInv(object_pose)
        self._attached[object_name] = Attachment(object_name, link, np.array(relative.homogeneous))
        self._event("attach", f"{object_name} attached to {link}")

    def detach(self, object_name: str) -> None:
        """Leave ``object_name`` at its current world pose (grips on it are dropped)."""
        self._object(object_name)
        pose = self._poses()[object_name]
        self._attached.pop(object_name, None)
        for link in [k for k, (obj, _) in self._grips.items() if obj == object_name]:
            del self._grips[link]
        self._object_pose[object_name] = pose
        self._event("detach", f"{object_name} detached")

    # --------------------------------------------------------------------------- internals

    def _object(self, name: str) -> SimObject:
        try:
            return self._objects[name]
        except KeyError:
            raise ObjectNotFound(name, self._objects) from None

    def _frame_pose(self, frame_id: int) -> pin.SE3:
        """World pose of a frame at the measured configuration."""
        self._kin.update(self._q)
        return self._kin.data.oMf[frame_id].copy()

    def _poses(self) -> dict[str, FloatArray]:
        """World poses of every object and of every link gripping or carrying one."""
        self._kin.update(self._q)
        data, robot = self._kin.data, self.robot
        out: dict[str, FloatArray] = {}
        for name, pose in self._object_pose.items():
            attachment = self._attached.get(name)
            if attachment is None:
                out[name] = pose.copy()
            else:
                link = data.oMf[robot.frame_id(attachment.link)]
                out[name] = np.asarray(link.homogeneous @ attachment.link_to_object)
        for link in self._grips:
            out.setdefault(link, np.asarray(data.oMf[robot.frame_id(link)].homogeneous))
        return out

    def _reanchor(self) -> None:
        """Re-base after the hold set changed, keeping the measured base where it is."""
        base = self.robot.base_of(self._q)
        self._base_kinematics(self._qj)
        if self._holds:
            stance = next(iter(self._holds))
            frame_id = self.robot.frame_id(stance)
            self._anchor = (frame_id, base * self._kin.data.oMf[frame_id])
        else:
            self._anchor = None
            self._base_nominal = base
        self._theta_bias = self._theta.copy()
        self._delta_bias = self._delta.copy()
        self._drift_gain = 1.0 if len(self._holds) <= 1 else self.options.double_support_drift_scale

    def _state(self) -> MeasuredState:
        poses = self._poses()
        q = self._q.copy()
        q.setflags(write=False)
        return MeasuredState(
            time=self._time,
            q=q,
            holds=tuple(self._holds.values()),
            grips=dict(self._grips),
            attached=tuple(self._attached.values()),
            object_poses={name: poses[name] for name in self._object_pose},
            roll_pitch=self._roll_pitch,
            drift=self._drift_gain * (self._theta - self._theta_bias),
            deflection=self._delta - self._delta_bias,
            fault=self._fault,
        )

    def _event(
        self,
        kind: str,
        message: str,
        subtask: str = "",
        level: Literal["info", "warning", "error"] = "info",
    ) -> None:
        self._events.append(BackendEvent(self._time, kind, message, subtask, level))
