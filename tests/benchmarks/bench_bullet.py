"""PyBullet run benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_bullet.py``.

Targets (issue "Speed"): ``robolang run programs/al/tornillo.al --cell tornillo`` (PyBullet,
240 Hz, no recording), the whole command, ≥ 50× real time; everything that is not
``stepSimulation`` after start-up ≤ 30 % of the stepping time. The in-process run's wall time
is split three ways with timers around PyBullet's ``stepSimulation`` and the backend's
``step`` (which holds the stepping, the hands' after-step work and the watches): PyBullet
stepping, the backend's own Python, and the rest (interpreter, planner, force control,
monitors). The peer: bare PyBullet stepping of the same scene, the arms still, as many steps.
Medians of 3 runs; prints the load. Exits 1 when a target is missed by more than its slack.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from robolang.al import check_file
from robolang.backends import bullet
from robolang.runtime.executor import Executor
from robolang.workcell.cell import load_cell

REPO = Path(__file__).resolve().parents[2]
PROGRAM = REPO / "programs" / "al" / "tornillo.al"
SLACK = 0.2  # a target missed by more than 20 % fails the script


def _in_process() -> tuple[float, float, float, float, float, int]:
    """(wall, stepping, backend Python, set-up, simulated time, steps) of one run."""
    checked = check_file(PROGRAM)
    assert checked.program is not None
    cell = load_cell("tornillo")
    t0 = time.perf_counter()
    world = bullet.BulletBackend(cell)
    setup = time.perf_counter() - t0
    spent = {"step": 0.0, "backend": 0.0, "steps": 0}
    raw_step, raw_backend_step = bullet.p.stepSimulation, world.step

    def step_simulation(*args: object, **kwargs: object) -> object:
        t = time.perf_counter()
        try:
            return raw_step(*args, **kwargs)
        finally:
            spent["step"] += time.perf_counter() - t
            spent["steps"] += 1

    def backend_step(dt: float) -> None:
        t = time.perf_counter()
        try:
            raw_backend_step(dt)
        finally:
            spent["backend"] += time.perf_counter() - t

    bullet.p.stepSimulation = step_simulation
    world.step = backend_step  # type: ignore[method-assign]
    try:
        t0 = time.perf_counter()
        result = Executor(checked.program, world, cell).run()
        wall = time.perf_counter() - t0
    finally:
        bullet.p.stepSimulation = raw_step
        world.close()
    assert result.status == "ok", result.message
    return (wall, spent["step"], spent["backend"] - spent["step"], setup, result.sim_time,
            int(spent["steps"]))


def _bare(steps: int) -> float:
    """Wall time of ``steps`` bare stepSimulation calls in the same scene, the arms still."""
    world = bullet.BulletBackend(load_cell("tornillo"))
    try:
        t0 = time.perf_counter()
        for _ in range(steps):
            bullet.p.stepSimulation(physicsClientId=world.client)
        return time.perf_counter() - t0
    finally:
        world.close()


def _command() -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "robolang", "run", str(PROGRAM), "--cell", "tornillo", "--quiet"],
                   check=True, capture_output=True)
    return time.perf_counter() - t0


def main() -> int:
    load = os.getloadavg()[0]
    rows = [_in_process() for _ in range(3)]
    wall, step, back, setup, sim = (statistics.median(r[i] for r in rows) for i in range(5))
    steps = rows[0][5]
    bare = statistics.median(_bare(steps) for _ in range(3))
    command = statistics.median(_command() for _ in range(3))
    rest = wall - step - back
    speed = sim / command
    share = (back + rest) / step
    print(f"load {load:.2f}; tornillo.al on PyBullet: {sim:.1f} s simulated, {steps} physics steps")  # noqa: T201
    print(f"{'what':48} {'target':>10} {'measured':>12}")  # noqa: T201
    print(f"{'whole command, real-time factor':48} {'>= 50x':>10} {speed:>11.1f}x")  # noqa: T201
    print(f"{'in-process run (set-up excluded)':48} {'':>10} {sim / wall:>11.1f}x")  # noqa: T201
    print(f"{'not-stepping / stepping':48} {'<= 30 %':>10} {share * 100:>11.0f}%")  # noqa: T201
    print(f"  stepSimulation in the run {step:.2f} s ({step / steps * 1e6:.0f} µs/step); bare stepping "  # noqa: T201
          f"of the same scene {bare:.2f} s ({bare / steps * 1e6:.0f} µs/step, {sim / bare:.0f}x real time)")
    print(f"  backend Python {back:.2f} s ({back / steps * 1e6:.0f} µs/step); interpreter, planner, "  # noqa: T201
          f"force control, monitors {rest:.2f} s; cell set-up {setup * 1e3:.0f} ms; whole command "
          f"{command:.2f} s")
    missed = []
    if speed < 50 * (1 - SLACK):
        missed.append("real-time factor")
    if share > 0.30 * (1 + SLACK):
        missed.append("not-stepping share")
    if missed:
        print("missed: " + ", ".join(missed))  # noqa: T201
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
