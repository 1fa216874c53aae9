"""The OMPL bridge on a toy manifold: the unit sphere with a band obstacle."""

from __future__ import annotations

import numpy as np
import pytest

from r2op.plan.ompl_bridge import SearchOptions, SearchResult, search

LOWER, UPPER = np.full(3, -2.0), np.full(3, 2.0)
SOUTH, NORTH = np.array([0.0, 0.0, -1.0]), np.array([0.0, 0.0, 1.0])


def _function(x: np.ndarray, out: np.ndarray) -> None:
    out[0] = np.linalg.norm(x) - 1.0


def _jacobian(x: np.ndarray, out: np.ndarray) -> None:
    out[0, :] = x / np.linalg.norm(x)


def _project(x: np.ndarray) -> bool:
    x[:] = x / np.linalg.norm(x)
    return True


def _valid(x: np.ndarray) -> bool:
    return not (abs(x[2]) < 0.1 and x[0] > -0.5)  # a band around the equator with one gap


@pytest.mark.parametrize("space", ["projected", "newton", "tangent_bundle", "atlas"])
def test_sphere_path_stays_on_the_manifold_and_valid(space: str) -> None:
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
        options=SearchOptions(space=space, seed=1),  # type: ignore[arg-type]
    )
    assert result.solved and result.status == "Exact solution"
    assert result.tree_states >= 2 and calls
    np.testing.assert_allclose(result.path[0], SOUTH)
    assert min(np.linalg.norm(result.path[-1] - g) for g in (NORTH, [0.0, 1.0, 0.0])) < 1e-6
    for point in result.path:
        assert abs(np.linalg.norm(point) - 1.0) < 1e-4
        assert _valid(point)


def _north(options: SearchOptions, valid: object = _valid) -> SearchResult:
    """A search from the south pole to the north pole on our projection."""
    return search(
        LOWER,
        UPPER,
        SOUTH,
        [NORTH],
        function=_function,
        codimension=1,
        is_valid=valid,  # type: ignore[arg-type]
        project=_project,
        options=options,
    )


def _walled(x: np.ndarray) -> bool:
    return abs(x[2]) > 0.1  # a band around the equator with no gap


def test_an_unreachable_goal_stops_at_the_iteration_budget() -> None:
    result = _north(SearchOptions(iterations=300, time_limit=600.0), _walled)
    assert not result.solved and result.path == ()
    assert result.iterations == 300 and not result.timed_out


def test_the_time_limit_is_a_safety_net_that_says_it_fired() -> None:
    result = _north(SearchOptions(iterations=10**9, time_limit=0.0), _walled)
    assert not result.solved and result.timed_out


def test_a_search_depends_only_on_its_seed() -> None:
    """Each search seeds OMPL itself: A, then B, then A again give A's path twice."""
    first = _north(SearchOptions(seed=3)).path
    other = _north(SearchOptions(seed=4)).path
    again = _north(SearchOptions(seed=3)).path
    assert len(first) > 2
    assert np.array_equal(np.array(first), np.array(again))
    assert len(first) != len(other) or not np.array_equal(np.array(first), np.array(other))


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
