"""PyBullet workcell benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_bullet.py``.

Targets (issue "PyBullet workcell"): ``tornillo.al`` in the ``tornillo`` cell at 240 Hz,
without recording, ≥ 50× real time; the interpreter and monitors ≤ 30 % of the raw PyBullet
stepping cost measured in the same run. The run's wall time is split three ways: PyBullet's
``stepSimulation``, the backend's own Python (reading joints, sensor, contacts; commanding),
and the rest — the interpreter, the planner, force control and the monitors. Medians of 3 runs
(the check and the cell set-up are not timed; the set-up is reported).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from robolang.al import check_file
from robolang.backends import bullet
from robolang.runtime.executor import Executor
from robolang.workcell.cell import load_cell

REPO = Path(__file__).resolve().parents[2]
BACKEND_METHODS = ("joint_positions", "command", "command_gripper", "gripper", "wrench", "pinch",
                   "finger_positions", "collisions", "object_poses")


def _timed(fn: Callable[..., Any], spent: list[float]) -> Callable[..., Any]:
    def call(*args: Any, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            spent[0] += time.perf_counter() - t0

    return call


def main() -> None:
    checked = check_file(REPO / "programs" / "al" / "tornillo.al")
    assert checked.program is not None
    cell = load_cell("tornillo")
    rows = []
    for _ in range(3):
        t0 = time.perf_counter()
        world = bullet.BulletBackend(cell)
        setup = time.perf_counter() - t0
        stepping, backend = [0.0], [0.0]
        raw_step = bullet.p.stepSimulation
        bullet.p.stepSimulation = _timed(raw_step, stepping)
        for arm in world.arms.values():
            arm.after_step = _timed(arm.after_step, backend)  # type: ignore[method-assign]
        for name in BACKEND_METHODS:
            setattr(world, name, _timed(getattr(world, name), backend))
        try:
            t0 = time.perf_counter()
            result = Executor(checked.program, world, cell).run()
            wall = time.perf_counter() - t0
        finally:
            bullet.p.stepSimulation = raw_step
            world.close()
        assert result.status == "ok", result.message
        # after_step's time includes no stepping; the backend's includes no interpreter
        rows.append((wall, stepping[0], backend[0], setup, result.sim_time))
    wall, step, back, setup, sim = (statistics.median(r[i] for r in rows) for i in range(5))
    interp = wall - step - back
    print(f"tornillo.al: {sim:.1f} s simulated in {wall:.2f} s = {sim / wall:.0f}x real time "  # noqa: T201
          f"(target >= 50x); cell set-up {setup * 1e3:.0f} ms")
    print(f"PyBullet stepping {step:.2f} s ({sim / step:.0f}x real time on its own); backend Python "  # noqa: T201
          f"{back:.2f} s; interpreter, planner, force control and monitors {interp:.2f} s = "
          f"{interp / step * 100:.0f} % of the stepping (target <= 30 %)")


if __name__ == "__main__":
    main()
