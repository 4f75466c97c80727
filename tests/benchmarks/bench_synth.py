"""Task-synthesis benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_synth.py``.

Target (issue "Task-level programming"): free motion around an obstacle placed between the
feeder and the block, planned in ≤ 2 s on this machine. Prints, for each task, the time
spent planning free motions (collision checks and OMPL) and the whole synthesis, median of 3.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

from robolang.source import SourceFile
from robolang.task.language import parse
from robolang.task.synth import synthesize

TASKS = Path(__file__).resolve().parents[2] / "programs" / "task"


def main() -> None:
    for name in ("tornillo_muro.task", "muro.task", "bloques.task", "torre.task", "tornillo.task"):
        task = parse(SourceFile.read(TASKS / name))
        planning, total = [], []
        method = ""
        for _ in range(3):
            t0 = time.perf_counter()
            result = synthesize(task)
            total.append(time.perf_counter() - t0)
            planning.append(result.planning_seconds)
            method = "RRT-Connect" if "RRT-Connect" in result.program else "straight"
        print(f"{name:20s} free-motion planning {statistics.median(planning) * 1000:6.0f} ms ({method}), "  # noqa: T201
              f"whole synthesis {statistics.median(total) * 1000:6.0f} ms (target: planning ≤ 2000 ms)")


if __name__ == "__main__":
    main()
