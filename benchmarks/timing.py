"""Timing helpers for the benchmark scripts: medians over repeated batches."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def median_us(call: Callable[[], object], *, batch: int = 200, repeats: int = 31) -> float:
    """Median wall time of one ``call()`` [µs], over ``repeats`` batches of ``batch`` calls."""
    for _ in range(batch):  # warm-up
        call()
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(batch):
            call()
        samples.append((time.perf_counter() - start) / batch * 1e6)
    return statistics.median(samples)


def report(rows: list[tuple[str, float, str]]) -> None:
    """Print ``(name, median µs, note)`` rows as an aligned table."""
    width = max(len(name) for name, _, _ in rows)
    print(f"{'measurement':<{width}}  {'median µs':>10}  note")
    for name, value, note in rows:
        print(f"{name:<{width}}  {value:>10.2f}  {note}")
