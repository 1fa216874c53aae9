"""Finishing: the samples checked for collisions, with the waypoints, cover every sample
within the spacing."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from r2op.plan.finish import _spaced


@settings(max_examples=200, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(2, 400),
    dof=st.integers(1, 8),
    step=st.floats(1e-4, 0.05),
    spacing=st.floats(1e-3, 0.1),
)
def test_every_sample_is_within_the_spacing_of_a_checked_one(
    seed: int, n: int, dof: int, step: float, spacing: float
) -> None:
    rng = np.random.default_rng(seed)
    xs = np.cumsum(rng.normal(0.0, step, (n, dof)), axis=0)
    scales = spacing * rng.uniform(0.5, 2.0, dof)
    nothing = np.zeros(n, dtype=bool)
    some = rng.random(n) < rng.random()  # samples a checked waypoint already covers
    for covered in (nothing, some):
        chosen = _spaced(xs, scales, covered)
        assert np.all(np.diff(chosen) > 0)
        assert not covered[chosen].any()
        need = np.flatnonzero(~covered)
        if not len(need):
            assert not len(chosen)
            continue
        assert chosen[0] == need[0]
        latest = chosen[np.searchsorted(chosen, need, side="right") - 1]
        gaps = np.max(np.abs(xs[need] - xs[latest]) / scales, axis=1)
        assert gaps.max() <= 1.0 + 1e-9


def test_a_slow_trajectory_is_checked_sparsely_and_a_fast_one_densely() -> None:
    slow = np.linspace(0.0, 0.105, 1001)[:, None]  # ~1e-4 per sample
    fast = np.linspace(0.0, 20.0, 1001)[:, None]  # 2e-2 per sample
    spacing = np.array([0.01])
    nothing = np.zeros(1001, dtype=bool)
    assert len(_spaced(slow, spacing, nothing)) == 11  # one per 0.01 of travel
    assert len(_spaced(fast, spacing, nothing)) == 1001
