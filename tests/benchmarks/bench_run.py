"""Executor benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_run.py``.

Targets (issue "Executor"): the kinematic backend runs a program with 60 s of motion at
≥ 1000× real time; the executor's overhead per 240 Hz tick ≤ 30 µs when every tick is
processed (a monitor is active). Prints medians of 5 runs; the check is not timed.
"""

from __future__ import annotations

import time

from timing import median_seconds  # sibling module: run as a script

from robolang.al import check_text
from robolang.backends.kinematic import KinematicBackend
from robolang.runtime.executor import Executor
from robolang.workcell.cell import load_cell

MOTION = """BEGIN "sixty seconds"
  FRAME a, b;
  SCALAR i;
  a ← FRAME(ROT(xhat, 180*deg), VECTOR(25, 20, 3)*inches);
  b ← FRAME(ROT(xhat, 180*deg), VECTOR(15, 25, 6)*inches);
  FOR i ← 1 STEP 1 UNTIL 10 DO
    BEGIN
      MOVE barm TO a WITH DURATION = 3*seconds {GUARD};
      MOVE barm TO b WITH DURATION = 3*seconds {GUARD};
    END;
END
"""
GUARD = "ON FORCE(zhat) > 100*lbs DO STOP barm"


def _program(guarded: bool):  # type: ignore[no-untyped-def]
    text = MOTION.replace("{GUARD}", GUARD if guarded else "")
    checked = check_text(text, "bench.al")
    assert checked.ok and checked.program is not None
    return checked.program


class _TimedBackend(KinematicBackend):
    """The kinematic backend, timing its own calls (to subtract them from the executor's)."""

    spent = 0.0

    def step(self, dt: float) -> None:
        t0 = time.perf_counter()
        super().step(dt)
        _TimedBackend.spent += time.perf_counter() - t0

    def wrench(self, arm: str):  # type: ignore[no-untyped-def]
        t0 = time.perf_counter()
        w = super().wrench(arm)
        _TimedBackend.spent += time.perf_counter() - t0
        return w


def main() -> None:
    cell = load_cell("default")
    free = _program(False)
    guarded = _program(True)

    def run(program, backend_cls=KinematicBackend):  # type: ignore[no-untyped-def]
        result = Executor(program, backend_cls(cell), cell).run()
        assert result.status == "ok", result.message
        return result

    sim = run(free).sim_time
    wall = median_seconds(lambda: run(free), repeats=5)
    print(f"unwatched: {sim:.1f} s of motion in {wall * 1e3:.1f} ms = {sim / wall:.0f}x real time "  # noqa: T201
          "(target >= 1000x)")
    sim_g = run(guarded).sim_time
    wall_g = median_seconds(lambda: run(guarded), repeats=5)
    ticks = round(sim_g * 240)
    _TimedBackend.spent = 0.0
    t0 = time.perf_counter()
    run(guarded, _TimedBackend)
    total = time.perf_counter() - t0
    overhead = (total - _TimedBackend.spent) / ticks
    backend = _TimedBackend.spent / ticks
    print(f"watched: {sim_g:.1f} s in {wall_g * 1e3:.0f} ms = {sim_g / wall_g:.0f}x real time; "  # noqa: T201
          f"{ticks} ticks, {wall_g / ticks * 1e6:.1f} us per tick, of which the executor "
          f"{overhead * 1e6:.1f} us (target <= 30 us) and the backend {backend * 1e6:.1f} us")


if __name__ == "__main__":
    main()
