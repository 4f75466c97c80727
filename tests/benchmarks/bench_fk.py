"""FK benchmark (not run by CI): single FK through the public API and a batch of 100k.

Run: ``.venv/bin/python tests/benchmarks/bench_fk.py``. Targets: batch ≥ 1 M configurations/s
for the PUMA, single ≤ 10 µs. Prints the median of 7 repeats.
"""

from __future__ import annotations

import numpy as np
from timing import median_seconds  # sibling module: run as a script

import robolang


def main() -> None:
    puma = robolang.robot("puma560")
    rng = np.random.default_rng(0)
    qs = puma.lower + rng.random((100_000, 6)) * (puma.upper - puma.lower)
    puma.fk(qs[0])  # build the Pinocchio model once
    batch = median_seconds(lambda: puma.fk(qs))
    print(f"batch FK, 100k PUMA configurations: {batch * 1e3:.1f} ms = "  # noqa: T201
          f"{100_000 / batch / 1e6:.2f} M configs/s")
    singles = qs[:20_000]

    def run_single() -> None:
        for q in singles:
            puma.fk(q)

    single = median_seconds(run_single) / len(singles)
    print(f"single FK (public API, Pinocchio): {single * 1e6:.2f} µs")  # noqa: T201


if __name__ == "__main__":
    main()
