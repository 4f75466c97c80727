"""Timing helper shared by the benchmark scripts: the median of repeated wall-clock runs."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def best_and_median_seconds(fn: Callable[[], object], repeats: int = 15) -> tuple[float, float]:
    """The best and the median wall time of ``repeats`` runs of ``fn`` (s).

    This VM's speed wanders by ±40 % from one second to the next (other guests), so the best
    run is the figure that measures the code, and the median shows what a user may see.
    """
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times), statistics.median(times)


def median_seconds(fn: Callable[[], object], repeats: int = 7) -> float:
    """Run ``fn`` ``repeats`` times and return the median wall time in seconds."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)
