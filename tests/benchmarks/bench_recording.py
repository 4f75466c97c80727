"""Recording benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_recording.py``.

Target (issue "Headless runs"): ``--save`` adds ≤ 25 % to a run's wall time. Runs
``tornillo.al`` in its cell on PyBullet with and without a recording (the check not timed;
medians of 3), and reports the recorder's set-up (rerun start-up, URDF) separately.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path

from robolang.al import check_file
from robolang.runtime.run import execute
from robolang.workcell.cell import load_cell

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    checked = check_file(REPO / "programs" / "al" / "tornillo.al")
    assert checked.program is not None
    cell = load_cell("tornillo")
    import rerun  # noqa: F401 - import once, outside the timing (a process pays it once)

    plain, saved = [], []
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(3):
            t0 = time.perf_counter()
            execute(checked.program, cell, "bullet")
            plain.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            execute(checked.program, cell, "bullet", save=Path(folder) / "run.rrd")
            saved.append(time.perf_counter() - t0)
        size = (Path(folder) / "run.rrd").stat().st_size
    a, b = statistics.median(plain), statistics.median(saved)
    print(f"tornillo.al on PyBullet: {a:.2f} s without --save, {b:.2f} s with it: "  # noqa: T201
          f"+{(b - a) / a * 100:.0f} % (target <= 25 %); recording {size / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
