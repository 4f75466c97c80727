"""IK benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_ik.py``.

Targets: PUMA closed-form all solutions ≤ 30 µs per pose through the public single-pose
API, ≥ 300k poses/s batched; numeric fallback ≤ 0.5 ms per pose warm-started.
Prints the best and the median of the repeats (this VM's speed wanders; see timing.py).
"""

from __future__ import annotations

import numpy as np
from timing import best_and_median_seconds, median_seconds  # sibling module: run as a script

import robolang
from robolang.kinematics.ik.numeric import solve_numeric


def main() -> None:
    puma = robolang.robot("puma560")
    rng = np.random.default_rng(0)
    qs = puma.lower + rng.random((100_000, 6)) * (puma.upper - puma.lower)
    ts = puma.fk(qs)
    few = ts[:2000]
    puma.ik_all(ts[0])

    def singles() -> None:
        for t in few:
            puma.ik_all(t)

    best, median = best_and_median_seconds(singles)
    print(f"PUMA ik_all, one pose (all 8 solutions): best {best / len(few) * 1e6:.1f} µs, "  # noqa: T201
          f"median {median / len(few) * 1e6:.1f} µs")

    def chosen() -> None:
        for t, q in zip(few, qs[:2000], strict=True):
            puma.ik(t, near=q)

    print(f"PUMA ik (choose nearest), one pose: {median_seconds(chosen) / len(few) * 1e6:.1f} µs")  # noqa: T201
    best_b, median_b = best_and_median_seconds(lambda: puma.ik_all(ts), 7)
    print(f"PUMA ik_all batched, 100k poses: best {best_b * 1e3:.0f} ms = "  # noqa: T201
          f"{len(ts) / best_b / 1e3:.0f}k poses/s, median {len(ts) / median_b / 1e3:.0f}k poses/s")
    noise = rng.normal(0, 0.05, (200, 6))
    pairs = list(zip(ts[:200], qs[:200] + noise, strict=True))

    def numeric() -> None:
        for t, q0 in pairs:
            solve_numeric(puma, t, q0)

    print(f"numeric DLS, warm start (0.05 rad off): {median_seconds(numeric, 3) / len(pairs) * 1e3:.3f} ms"  # noqa: T201
          " per pose")


if __name__ == "__main__":
    main()
