"""Finishing: the samples checked for collisions cover every sample within the spacing."""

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
    chosen = _spaced(xs, scales)
    assert chosen[0] == 0 and chosen[-1] == n - 1
    assert np.all(np.diff(chosen) > 0)
    latest = chosen[np.searchsorted(chosen, np.arange(n), side="right") - 1]
    gaps = np.max(np.abs(xs - xs[latest]) / scales, axis=1)
    assert gaps.max() <= 1.0 + 1e-9


def test_a_slow_trajectory_is_checked_sparsely_and_a_fast_one_densely() -> None:
    slow = np.linspace(0.0, 0.1, 1001)[:, None]  # 1e-4 per sample
    fast = np.linspace(0.0, 20.0, 1001)[:, None]  # 2e-2 per sample
    spacing = np.array([0.01])
    assert len(_spaced(slow, spacing)) == 11  # one per 0.01 of travel, and the last
    assert len(_spaced(fast, spacing)) == 1001
