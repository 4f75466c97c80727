"""IK benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_ik.py``.

Prints, side by side, the target and the measured figure of the PUMA's inverse kinematics
(issue #19) and exits 1 when one misses its target by more than SLACK:

* ``ik(T)`` (the nearest solution to a ``near``) and ``ik_all(T)`` (all 8), one pose through
  the public API: ≤ 30 µs each, and ≥ 15 times as fast as Robotics Toolbox for Python's
  analytic ``ikine_a``, timed in the same run on the same joint vectors;
* ``ik_all`` batched: ≥ 300k poses/s at N = 1000 and 10⁵ (N = 100 is shown, without a target).

Robotics Toolbox's Puma560 is Corke's DH table (d3 = 0.15 m, no flange length d6, its own joint
zero), not robolang's (Fu, González & Lee: d2 = 149.09 mm, d6 = 56.25 mm): both solve the same
closed-form problem, 6R with a spherical wrist, for the poses their own FK gives on the same
joint vectors, so only the timing is compared. ``ikine_a`` returns one solution (the
configuration asked, default "lun"), robolang's ``ik`` all eight and the nearest.

Each figure is the best of several repeats (this shared VM's speed wanders by ±40 %, see
timing.py) and the median is printed beside it; ``os.getloadavg()`` is printed before and after.
"""

from __future__ import annotations

import os
import sys

import numpy as np
from timing import best_and_median_seconds  # sibling module: run as a script

import robolang
from robolang.kinematics.robot import Robot

#: A figure may miss its target by this fraction before the script fails (the VM's noise).
SLACK = 0.20
ONE_POSE_US = 30.0
RTB_RATIO = 15.0
BATCH_PER_S = 300_000.0
POSES = 1000  # single-pose figures: the mean over this many poses


def _load() -> str:
    one, five, fifteen = os.getloadavg()
    return f"{one:.2f} {five:.2f} {fifteen:.2f}"


def _row(what: str, target: str, measured: str, ok: bool | None) -> tuple[str, bool]:
    mark = "" if ok is None else ("ok" if ok else "MISSED")
    return f"{what:<44} {target:>11} {measured:>24}  {mark}", ok is not False


def main() -> int:
    """Measure, print the table, return the exit status."""
    print(f"load average (1, 5, 15 min) at the start: {_load()}")  # noqa: T201
    puma = robolang.robot("puma560")
    rng = np.random.default_rng(0)
    qs = puma.lower + rng.random((100_000, 6)) * (puma.upper - puma.lower)
    ts = puma.fk(qs)
    few, near = list(ts[:POSES]), list(qs[:POSES] + rng.normal(0, 0.05, (POSES, 6)))
    puma.ik(few[0], near=near[0])
    puma.ik_all(few[0])

    def ik_one() -> None:
        for t, q in zip(few, near, strict=True):
            puma.ik(t, near=q)

    def ik_all_one() -> None:
        for t in few:
            puma.ik_all(t)

    ik_best, ik_median = (s / POSES * 1e6 for s in best_and_median_seconds(ik_one, 11))
    all_best, all_median = (s / POSES * 1e6 for s in best_and_median_seconds(ik_all_one, 11))
    rtb_best, rtb_median = _rtb_ikine_a(qs[:200])
    rows = [
        _row("PUMA ik(T), one pose, near given", f"≤ {ONE_POSE_US:.0f} µs",
             f"{ik_best:.1f} µs, {ik_median:.1f} µs", ik_best <= ONE_POSE_US * (1 + SLACK)),
        _row("PUMA ik_all(T), one pose, 8 solutions", f"≤ {ONE_POSE_US:.0f} µs",
             f"{all_best:.1f} µs, {all_median:.1f} µs", all_best <= ONE_POSE_US * (1 + SLACK)),
        _row("Robotics Toolbox ikine_a, one pose (peer)", "—", f"{rtb_best:.1f} µs, {rtb_median:.1f} µs",
             None),
        _row("ikine_a time / ik(T) time", f"≥ {RTB_RATIO:.0f}×", f"{rtb_best / ik_best:.1f}×",
             rtb_best / ik_best >= RTB_RATIO * (1 - SLACK)),
        _row("ikine_a time / ik_all(T) time", f"≥ {RTB_RATIO:.0f}×", f"{rtb_best / all_best:.1f}×",
             rtb_best / all_best >= RTB_RATIO * (1 - SLACK)),
    ]
    for n in (100, 1000, 100_000):
        chunk = ts[:n]
        best, median = best_and_median_seconds(lambda c=chunk: puma.ik_all(c), max(5, 200_000 // n))
        target = f"≥ {BATCH_PER_S / 1e3:.0f}k/s" if n >= 1000 else "—"
        measured = f"{n / best / 1e3:.0f}k/s, {n / median / 1e3:.0f}k/s"
        rows.append(_row(f"PUMA ik_all batched, N = {n}", target, measured,
                         n / best >= BATCH_PER_S * (1 - SLACK) if n >= 1000 else None))
    rows.append(_row("numeric DLS, warm start 0.05 rad off", "—", f"{_numeric_ms(puma, ts, qs, rng):.3f} ms",
                     None))
    print(f"{'what':<44} {'target':>11} {'measured: best, median':>24}")  # noqa: T201
    print("\n".join(text for text, _ in rows))  # noqa: T201
    print(f"a target missed by more than {SLACK:.0%} fails; load average at the end: {_load()}")  # noqa: T201
    return 0 if all(ok for _, ok in rows) else 1


def _numeric_ms(puma: Robot, ts: np.ndarray, qs: np.ndarray, rng: np.random.Generator) -> float:
    """The numeric solver (any arm) from a warm start, ms per pose (shown, no #19 target)."""
    from robolang.kinematics.ik.numeric import solve_numeric

    pairs = list(zip(ts[:100], qs[:100] + rng.normal(0, 0.05, (100, 6)), strict=True))

    def run() -> None:
        for t, q0 in pairs:
            solve_numeric(puma, t, q0)

    return float(best_and_median_seconds(run, 3)[0]) / len(pairs) * 1e3


def _rtb_ikine_a(qs: np.ndarray) -> tuple[float, float]:
    """Robotics Toolbox's analytic PUMA IK on its own FK of ``qs``: (best, median) µs per pose."""
    import roboticstoolbox as rtb  # slow to import: only here

    p560 = rtb.models.DH.Puma560()
    poses = [p560.fkine(q) for q in qs]
    assert p560.ikine_a(poses[0]).success

    def run() -> None:
        for pose in poses:
            p560.ikine_a(pose)

    best, median = best_and_median_seconds(run, 5)
    return best / len(poses) * 1e6, median / len(poses) * 1e6


if __name__ == "__main__":
    sys.exit(main())
