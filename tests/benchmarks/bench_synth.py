"""Task-synthesis benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_synth.py``.

Target (issue "Task-level programming"): free motion around an obstacle placed between the
feeder and the block, planned in ≤ 2 s on this machine. Prints, for each task, the time
spent planning free motions (collision checks and OMPL) and the whole synthesis, median of 3:
wall-clock time and this process's CPU time (the CPU time is what a quiet machine's wall
clock shows; on a 2-core machine shared with other work the wall clock runs ahead of it).
Planning stops on counts of collision checks, never on time, so the program synthesised is
the same however long this takes (docs/pages/reproducibility.md); the benchmark checks that
the three runs of each task synthesise the same program.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from robolang.source import SourceFile
from robolang.task import synth
from robolang.task.language import parse
from robolang.task.synth import synthesize

TASKS = Path(__file__).resolve().parents[2] / "programs" / "task"


def _timed(plan: Callable[..., Any], cpu: list[float]) -> Callable[..., Any]:
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        c0 = time.process_time()
        try:
            return plan(*args, **kwargs)
        finally:
            cpu[0] += time.process_time() - c0

    return wrapper


def main() -> None:
    cpu = [0.0]
    vars(synth)["free_path"] = _timed(vars(synth)["free_path"], cpu)  # synth calls it by this name
    for name in ("tornillo_muro.task", "muro.task", "bloques.task", "torre.task", "tornillo.task"):
        task = parse(SourceFile.read(TASKS / name))
        planning, planning_cpu, total, total_cpu = [], [], [], []
        programs = set()
        for _ in range(3):
            cpu[0] = 0.0
            t0, c0 = time.perf_counter(), time.process_time()
            result = synthesize(task)
            total.append(time.perf_counter() - t0)
            total_cpu.append(time.process_time() - c0)
            planning.append(result.planning_seconds)
            planning_cpu.append(cpu[0])
            programs.add(result.program)
        method = "RRT-Connect" if "RRT-Connect" in programs.copy().pop() else "straight"
        same = "same program x3" if len(programs) == 1 else f"{len(programs)} DIFFERENT programs"
        ms = statistics.median
        print(f"{name:20s} free-motion planning {ms(planning) * 1000:6.0f} ms wall, "  # noqa: T201
              f"{ms(planning_cpu) * 1000:6.0f} ms CPU ({method}); whole synthesis {ms(total) * 1000:6.0f} ms "
              f"wall, {ms(total_cpu) * 1000:6.0f} ms CPU; {same} (target: planning ≤ 2000 ms)")


if __name__ == "__main__":
    main()
