"""Sweep benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_sweep.py [--quick]``.

Targets (issue #20, "Sweeps"), on this 2-core machine:

* speed-up: with 2 workers the runs of a sweep take ≥ 1.7× less wall time than the same runs one
  after another in one process (the local cluster already started: its start, ~5 s, is printed
  apart);
* overhead: the sweep machinery (the cell built from its varied data, the row, Dask's scheduling
  and transfer) costs ≤ 10 % of a run: (wall × workers / runs − a plain ``run_program`` of the
  same program) / that plain run;
* memory: a 1000-run kinematic sweep finishes with the client's RSS flat: its growth over the
  sweep ≤ 60 MB, measured after a 20-run sweep has loaded pyarrow, matplotlib and the
  scheduler (the journal's rows and the table are kept: a few hundred bytes a run).

Prints target and measured figures, and exits 1 when one is missed by more than its slack
(speed-up 1.7× − 0.1, overhead 10 % + 5 points: the VM's speed wanders, see timing.py).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from robolang.sweep.case import run_case  # noqa: E402
from robolang.sweep.cluster import Where, run_cases  # noqa: E402
from robolang.sweep.driver import run_sweep  # noqa: E402
from robolang.sweep.plan import Entry, Study, plan  # noqa: E402

PROGRAM = REPO / "programs" / "al" / "palletize.al"  # 64 s of motion: about a second a run
LIGHT = REPO / "tests" / "sweep" / "sube.al"  # a fraction of a second a run
SPEEDUP, SPEEDUP_SLACK = 1.7, 0.1
OVERHEAD, OVERHEAD_SLACK = 0.10, 0.05
MEMORY_MB = 60.0


def say(text: str) -> None:
    """A line of the benchmark's output."""
    sys.stdout.write(text + "\n")


def rss_mb() -> float:
    """The process's resident memory now (MB), from /proc."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return float(line.split()[1]) / 1024
    return float("nan")


def plain_run_s(repeats: int) -> float:
    """The median wall time of ``run_program`` on the program as shipped (no sweep at all)."""
    from robolang.app.running import RunRequest, run_program
    from robolang.sweep.case import _Collect

    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        run_program(RunRequest(file=str(PROGRAM), cell="default", backend="kinematic"), _Collect())
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _loop(_: int) -> int:
    total = 0
    for i in range(4_000_000):
        total += i * i
    return total


def machine_speedup() -> float:
    """The machine's own: four pure-Python loops one after another against two processes.

    The peer of the sweep's figure, measured in the same run: a 2-core VM whose other guests
    take CPU time cannot give two processes twice the speed of one, whatever runs in them.
    """
    import multiprocessing

    t0 = time.perf_counter()
    for _ in range(4):
        _loop(0)
    sequential = time.perf_counter() - t0
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(_loop, [0, 0])
        t0 = time.perf_counter()
        pool.map(_loop, [0] * 4)
        parallel = time.perf_counter() - t0
    return sequential / parallel


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer runs (a smoke test of the script)")
    args = parser.parse_args()
    import logging

    from distributed import LocalCluster

    runs = 8 if args.quick else 20
    study = Study(
        programs=(str(PROGRAM),),
        cell="default",
        backend="kinematic",
        vary=(Entry("barm.base.z", f"0mm:{runs - 1}mm:1mm", "--vary"),),
    )
    cases = plan(study).cases
    say(f"load: {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f} (1, 5, 15 min)")
    plain = plain_run_s(3)
    t0 = time.perf_counter()
    sequential_rows = [run_case(c) for c in cases]
    sequential = time.perf_counter() - t0
    assert {r["outcome"] for r in sequential_rows} == {"ok"}, sequential_rows[0]
    t0 = time.perf_counter()
    with LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.CRITICAL,
        memory_limit=0,
    ) as cluster:
        start = time.perf_counter() - t0
        where = Where(scheduler=cluster.scheduler_address)
        run_cases(cases[:2], where, lambda row: None, key="warm-up")  # the workers import robolang
        rows: list[dict[str, object]] = []
        t0 = time.perf_counter()
        run_cases(cases, where, rows.append, key="timed")
        parallel = time.perf_counter() - t0
        assert sorted(r["case"] for r in rows) == list(range(len(cases)))
        speedup = sequential / parallel
        overhead = (parallel * 2 / len(cases) - plain) / plain
        say(
            f"{len(cases)} runs of {PROGRAM.name} (kinematic): a plain run {plain:.3f} s; one after another "
            f"{sequential:.2f} s; on 2 workers {parallel:.2f} s (the cluster started in {start:.1f} s)"
        )
        say(f"speed-up: target >= {SPEEDUP}x, measured {speedup:.2f}x (the machine's own, pure-Python "
            f"loops on 2 processes: {machine_speedup():.2f}x)")
        say(
            f"overhead per run: target <= {OVERHEAD:.0%} of a run, measured {overhead:+.1%} "
            f"({(parallel * 2 / len(cases) - plain) * 1000:+.0f} ms on a {plain * 1000:.0f} ms run)"
        )
        count = 100 if args.quick else 1000
        big = plan(
            Study(
                programs=(str(LIGHT),),
                cell="default",
                backend="kinematic",
                vary=(
                    Entry("alto", f"5in:{5 + (count - 1) * 0.001:.3f}in:0.001in", "--vary"),
                    Entry("barm.base.z", "500mm", "--vary"),
                ),
            )
        )
        with tempfile.TemporaryDirectory() as folder:
            # a small sweep first: pyarrow, matplotlib and the scheduler's own state are loaded
            # once; the figure is what the 1000 runs add to the client
            run_sweep(
                plan(replace(big.study, vary=(Entry("alto", "5in:5.019in:0.001in", "--vary"),))),
                where,
                Path(folder) / "warm",
            )
            before = rss_mb()
            t0 = time.perf_counter()
            done = run_sweep(big, where, Path(folder) / "out")
            wall = time.perf_counter() - t0
            after = rss_mb()
        say(
            f"{len(big.cases)}-run kinematic sweep: {wall:.1f} s, {done.counts}; client RSS {before:.0f} MB "
            f"at the start, {after:.0f} MB at the end (target: growth <= {MEMORY_MB:.0f} MB, measured "
            f"{after - before:+.0f} MB)"
        )
    missed = []
    if speedup < SPEEDUP - SPEEDUP_SLACK:
        missed.append("speed-up")
    if overhead > OVERHEAD + OVERHEAD_SLACK:
        missed.append("overhead")
    if after - before > MEMORY_MB or len(done.rows) != count:
        missed.append("memory")
    if missed:
        say(f"MISSED: {', '.join(missed)}")
        return 1
    say("all targets met")
    return 0


if __name__ == "__main__":
    sys.exit(main())
