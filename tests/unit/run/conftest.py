"""Fixtures of the run tests: R2 hanging upright in ARGOS."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from r2op.robot.model import Robot


@pytest.fixture(scope="session")
def r2c6() -> Robot:
    return Robot.load("r2c6")


@pytest.fixture(scope="session")
def upright(r2c6: Robot) -> np.ndarray:
    """The ready pose, head up (R2's base z axis points down), torso 1.5 m above the floor."""
    base = pin.SE3(pin.rpy.rpyToMatrix(np.pi, 0.0, 0.0), np.array([0.0, 0.0, 1.5]))
    q = r2c6.configuration(pose="ready", base=base)
    q.setflags(write=False)
    return q
