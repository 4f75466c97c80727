"""FK benchmark (not run by CI): single FK through the public API and a batch of 100k.

Run: ``.venv/bin/python tests/benchmarks/bench_fk.py``. Targets: batch ≥ 1 M configurations/s
for the PUMA, single ≤ 10 µs. Prints the median of 7 repeats.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

import robolang


def _median(fn, repeats: int = 7) -> float:  # type: ignore[no-untyped-def]
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    puma = robolang.robot("puma560")
    rng = np.random.default_rng(0)
    qs = puma.lower + rng.random((100_000, 6)) * (puma.upper - puma.lower)
    puma.fk(qs[0])  # build the Pinocchio model once
    batch = _median(lambda: puma.fk(qs))
    print(f"batch FK, 100k PUMA configurations: {batch * 1e3:.1f} ms = "  # noqa: T201
          f"{100_000 / batch / 1e6:.2f} M configs/s")
    singles = qs[:20_000]

    def run_single() -> None:
        for q in singles:
            puma.fk(q)

    single = _median(run_single) / len(singles)
    print(f"single FK (public API, Pinocchio): {single * 1e6:.2f} µs")  # noqa: T201


if __name__ == "__main__":
    main()
