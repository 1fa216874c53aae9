"""Projected interpolation, shortcutting and densification on the unit circle."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from r2op.plan.interpolate import connect, densify, distance, path_length, shortcut, uncrowded

SCALES = np.array([0.02, 0.02])


def _on_circle(x: np.ndarray) -> np.ndarray | None:
    norm = float(np.linalg.norm(x))
    return None if norm < 1e-9 else x / norm


def _point(angle: float) -> np.ndarray:
    return np.array([math.cos(angle), math.sin(angle)])


def _free(x: np.ndarray) -> bool:
    return True


def test_distance_is_normalised() -> None:
    assert distance(np.zeros(2), np.array([0.01, -0.04]), SCALES) == pytest.approx(2.0)


def test_densify_meets_the_resolution_and_stays_on_the_circle() -> None:
    path = [_point(0.0), _point(1.5), _point(2.5)]
    result = densify(path, _on_circle, _free, SCALES)
    assert result.success and result.failed_segment is None
    points = np.asarray(result.points)
    assert result.added == len(points) - 3
    np.testing.assert_allclose(np.linalg.norm(points, axis=1), 1.0)
    gaps = np.max(np.abs(np.diff(points, axis=0)) / SCALES, axis=1)
    assert gaps.max() <= 1.0
    assert gaps.max() > 0.4  # not absurdly dense
    for original in path:  # the input waypoints are kept
        assert np.min(np.linalg.norm(points - original, axis=1)) < 1e-12


def test_densify_reports_the_segment_it_cannot_refine() -> None:
    def valid(x: np.ndarray) -> bool:
        return not (0.9 < math.atan2(x[1], x[0]) < 1.0)

    result = densify([_point(0.0), _point(0.5), _point(1.5)], _on_circle, valid, SCALES)
    assert not result.success and result.failed_segment == 1
    assert len(result.points) >= 2  # the first segment was refined


def test_connect_follows_the_manifold_and_fails_on_an_obstacle() -> None:
    line = connect(_point(0.0), _point(1.0), _on_circle, _free, SCALES, step=2.0)
    assert line is not None
    np.testing.assert_allclose(np.linalg.norm(np.asarray(line), axis=1), 1.0)
    np.testing.assert_array_equal(line[-1], _point(1.0))
    blocked = connect(_point(0.0), _point(1.0), _on_circle, lambda x: x[1] < 0.5, SCALES, step=2.0)
    assert blocked is None
    assert connect(_point(0.0), _point(1.0), lambda x: None, _free, SCALES) is None


def test_shortcut_removes_a_detour() -> None:
    detour = [_point(a) for a in (0.0, 0.4, 0.2, 0.6, 0.3, 0.8)]
    before = path_length(detour)
    out, attempts = shortcut(detour, _on_circle, _free, SCALES, step=2.0, max_attempts=10)
    assert attempts == 1  # the first try connects the ends
    assert path_length(out) < before
    assert path_length(out) == pytest.approx(0.8, rel=0.01)  # the arc, not the chord
    np.testing.assert_array_equal(out[-1], detour[-1])


def test_shortcut_keeps_the_path_when_blocked() -> None:
    detour = [_point(a) for a in (0.0, 0.5, 1.0)]
    out, attempts = shortcut(detour, _on_circle, lambda x: False, SCALES, step=2.0, max_attempts=5)
    assert attempts == 1 and len(out) == 3


def test_random_shortcuts_cut_a_detour_and_keep_its_ends() -> None:
    """A path that goes the long way round the circle (0 → 2.5 → 1.0 rad) is cut short by
    random chords, every point on the circle; where a wall blocks the chords, it is not."""
    from r2op.plan.interpolate import shortcut_random

    detour = list(
        densify([_point(0.0), _point(2.5), _point(1.0)], _on_circle, _free, SCALES).points
    )
    rng = np.random.default_rng(0)
    shorter = shortcut_random(detour, _on_circle, _free, SCALES, rng, step=2.0, max_attempts=40)
    assert path_length(shorter) < 0.6 * path_length(detour)
    np.testing.assert_array_equal(shorter[0], detour[0])
    np.testing.assert_array_equal(shorter[-1], detour[-1])
    np.testing.assert_allclose(np.linalg.norm(np.asarray(shorter), axis=1), 1.0)

    def walled(x: np.ndarray) -> bool:  # the short arc from 0 to 1 rad is blocked
        return not (0.05 < math.atan2(x[1], x[0]) < 0.95)

    round_the_back = [_point(a) for a in (0.0, -1.5, -3.0, 2.5, 1.0)]
    long_way = list(densify(round_the_back, _on_circle, walled, SCALES).points)
    assert all(walled(x) for x in long_way)
    kept = shortcut_random(long_way, _on_circle, walled, SCALES, rng, step=2.0, max_attempts=40)
    assert all(walled(x) for x in kept)
    assert path_length(kept) <= path_length(long_way) + 1e-12


def test_random_shortcuts_depend_only_on_their_generator() -> None:
    from r2op.plan.interpolate import shortcut_random

    detour = list(
        densify([_point(0.0), _point(2.5), _point(1.0)], _on_circle, _free, SCALES).points
    )
    runs = [
        shortcut_random(
            detour, _on_circle, _free, SCALES, np.random.default_rng(7), step=2.0, max_attempts=10
        )
        for _ in range(2)
    ]
    assert np.array_equal(np.asarray(runs[0]), np.asarray(runs[1]))


def test_uncrowded_drops_near_duplicates_only_where_the_gap_stays_within_the_resolution() -> None:
    """A point 0.05 resolutions after its predecessor goes when the next is within one
    resolution of that predecessor, and stays when it is not; the first ``keep`` points and
    the last always stay."""
    scales = np.ones(2)
    line = [np.array([x, 0.0]) for x in (0.0, 0.5, 0.55, 1.0, 1.6, 1.65, 2.6, 2.62)]
    out = uncrowded(line, scales)
    kept = [float(p[0]) for p in out]
    # 0.55 goes (0.5 to 1.0 is 0.5), 1.65 too (1.6 to 2.6 is 1.0), and 2.6 next to the last
    # (1.6 to 2.62 is 1.02: it stays)
    assert kept == [0.0, 0.5, 1.0, 1.6, 2.6, 2.62]
    near_end = [np.array([x, 0.0]) for x in (0.0, 0.5, 0.99, 1.0)]
    assert [float(p[0]) for p in uncrowded(near_end, scales)] == [0.0, 0.5, 1.0]
    wide = [np.array([x, 0.0]) for x in (0.0, 0.95, 1.0, 2.0)]
    # 1.0 is 0.05 after 0.95, but without it 0.95 to 2.0 would be 1.05: it stays
    assert [float(p[0]) for p in uncrowded(wide, scales)] == [0.0, 0.95, 1.0, 2.0]
    start = [np.array([x, 0.0]) for x in (0.0, 0.01, 0.6)]
    assert len(uncrowded(start, scales, keep=2)) == 3  # a projected start's first step stays
    assert len(uncrowded(start, scales)) == 2
    gaps = [distance(a, b, scales) for a, b in itertools.pairwise(out)]
    assert max(gaps) <= 1.0
