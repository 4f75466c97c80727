"""PyBullet workcell benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_bullet.py``.

Targets (issue "PyBullet workcell"): ``tornillo.al`` in the ``tornillo`` cell at 240 Hz,
without recording, ≥ 50× real time; the interpreter and monitors ≤ 30 % of the raw PyBullet
stepping cost measured in the same run. Prints the median of 3 runs (the check and the cell
set-up are not timed: the set-up is reported separately).
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import pybullet as p

from robolang.al import check_file
from robolang.backends import bullet
from robolang.runtime.executor import Executor
from robolang.workcell.cell import load_cell

REPO = Path(__file__).resolve().parents[2]


def main() -> None:
    checked = check_file(REPO / "programs" / "al" / "tornillo.al")
    assert checked.program is not None
    cell = load_cell("tornillo")
    walls, steps_share, setups, sims = [], [], [], []
    for _ in range(3):
        t0 = time.perf_counter()
        world = bullet.BulletBackend(cell)
        setups.append(time.perf_counter() - t0)
        spent = [0.0]
        raw_step = p.stepSimulation

        def timed_step(*args: object, spent: list[float] = spent, raw_step: object = raw_step,
                       **kwargs: object) -> None:
            s = time.perf_counter()
            raw_step(*args, **kwargs)  # type: ignore[operator]
            spent[0] += time.perf_counter() - s

        bullet.p.stepSimulation = timed_step  # type: ignore[assignment]
        try:
            t0 = time.perf_counter()
            result = Executor(checked.program, world, cell).run()
            wall = time.perf_counter() - t0
        finally:
            bullet.p.stepSimulation = raw_step
            world.close()
        assert result.status == "ok", result.message
        walls.append(wall)
        sims.append(result.sim_time)
        steps_share.append(spent[0])
    wall = statistics.median(walls)
    stepping = statistics.median(steps_share)
    sim = sims[0]
    print(f"tornillo.al: {sim:.1f} s simulated in {wall:.2f} s = {sim / wall:.0f}x real time "  # noqa: T201
          f"(target >= 50x); cell set-up {statistics.median(setups) * 1e3:.0f} ms")
    print(f"raw PyBullet stepping {stepping:.2f} s, everything else {wall - stepping:.2f} s = "  # noqa: T201
          f"{(wall - stepping) / stepping * 100:.0f} % of the stepping (target <= 30 %)")


if __name__ == "__main__":
    main()
