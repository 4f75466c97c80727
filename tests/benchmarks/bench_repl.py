"""REPL benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_repl.py``.

Targets (issue "REPL"): a non-motion statement round-trips in ≤ 50 ms; the REPL is ready in
≤ 3 s with the PyBullet backend. The round trip is Session.submit (parse, check on a copy of
the session's checker, run) after 50 declarations, the median of 50; "ready" is the wall time
from starting ``robolang repl`` on a pseudo-terminal to its first prompt, the median of 3.
"""

from __future__ import annotations

import os
import statistics
import sys
import time

import pexpect

from robolang.session.session import Session


def round_trip(backend: str) -> tuple[float, float]:
    session = Session("al", "default", backend)
    try:
        for i in range(50):  # a session that has been used for a while
            session.submit(f"FRAME f{i}; f{i} ← barm*TRANS(nilrot, VECTOR({i}, 0, 0)*mm);")
        times = []
        for i in range(50):
            t0 = time.perf_counter()
            out = session.submit(f"DISTANCE SCALAR d; d ← {i}*mm + 2*inches; PRINT(d, POS(f{i}));")
            times.append(time.perf_counter() - t0)
            assert out.exit_code == 0
        return statistics.median(times), max(times)
    finally:
        session.close()


def ready(backend: str) -> float:
    env = dict(os.environ, PROMPT_TOOLKIT_NO_CPR="1", ROBOLANG_HISTORY="/tmp/robolang_bench_history")
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        child = pexpect.spawn(sys.executable, ["-m", "robolang", "repl", "--backend", backend], env=env,
                              encoding="utf-8", timeout=60)
        child.expect("al>")
        times.append(time.perf_counter() - t0)
        child.sendeof()
        child.expect(pexpect.EOF)
    return statistics.median(times)


if __name__ == "__main__":
    for backend in ("kinematic", "bullet"):
        median, worst = round_trip(backend)
        line = (f"{backend:9s} non-motion statement round trip: median {median * 1000:.1f} ms, "
                f"max {worst * 1000:.1f} ms (target ≤ 50 ms)")
        print(line)  # noqa: T201
    for backend in ("bullet", "kinematic"):
        print(f"{backend:9s} REPL ready in {ready(backend):.2f} s (target ≤ 3 s with bullet)")  # noqa: T201
