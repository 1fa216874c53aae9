"""The OMPL bridge on a toy manifold: the unit sphere with a band obstacle."""

from __future__ import annotations

import numpy as np
import pytest

from r2op.plan import ompl_bridge
from r2op.plan.ompl_bridge import SearchOptions, search

LOWER, UPPER = np.full(3, -2.0), np.full(3, 2.0)
SOUTH, NORTH = np.array([0.0, 0.0, -1.0]), np.array([0.0, 0.0, 1.0])


def _function(x: np.ndarray) -> np.ndarray:
    return np.array([np.linalg.norm(x) - 1.0])


def _jacobian(x: np.ndarray) -> np.ndarray:
    return (x / np.linalg.norm(x))[None, :]


def _project(x: np.ndarray) -> bool:
    x[:] = x / np.linalg.norm(x)
    return True


def _valid(x: np.ndarray) -> bool:
    return not (abs(x[2]) < 0.1 and x[0] > -0.5)  # a band around the equator with one gap


@pytest.mark.parametrize("space", ["projected", "newton", "tangent_bundle", "atlas"])
def test_sphere_path_stays_on_the_manifold_and_valid(space: str) -> None:
    ompl_bridge.seed_once(1)
    calls = []

    def valid(x: np.ndarray) -> bool:
        calls.append(x)
        return _valid(x)

    result = search(
        LOWER,
        UPPER,
        SOUTH,
        [np.array([0.0, 1.0, 0.0]), NORTH],
        function=_function,
        codimension=1,
        is_valid=valid,
        project=_project,
        jacobian=_jacobian,
        options=SearchOptions(time_limit=5.0, space=space),  # type: ignore[arg-type]
    )
    assert result.solved and result.status == "Exact solution"
    assert result.tree_states >= 2 and calls
    np.testing.assert_allclose(result.path[0], SOUTH)
    assert min(np.linalg.norm(result.path[-1] - g) for g in (NORTH, [0.0, 1.0, 0.0])) < 1e-6
    for point in result.path:
        assert abs(np.linalg.norm(point) - 1.0) < 1e-4
        assert _valid(point)


def test_unreachable_goal_times_out() -> None:
    ompl_bridge.seed_once(1)
    result = search(
        LOWER,
        UPPER,
        SOUTH,
        [NORTH],
        function=_function,
        codimension=1,
        is_valid=lambda x: abs(x[2]) > 0.1,
        project=_project,
        options=SearchOptions(time_limit=0.2),
    )
    assert not result.solved and result.path == ()
    assert result.seconds >= 0.19


def test_seed_once_keeps_the_first_seed() -> None:
    first = ompl_bridge.seed_once(5)
    assert ompl_bridge.seed_once(first + 1) == first


def test_missing_callbacks_are_rejected() -> None:
    with pytest.raises(ValueError, match="project"):
        search(
            LOWER,
            UPPER,
            SOUTH,
            [NORTH],
            function=_function,
            codimension=1,
            is_valid=_valid,
            options=SearchOptions(),
        )
    with pytest.raises(ValueError, match="jacobian"):
        search(
            LOWER,
            UPPER,
            SOUTH,
            [NORTH],
            function=_function,
            codimension=1,
            is_valid=_valid,
            options=SearchOptions(space="newton"),
        )
