"""Start-up benchmark (not run by CI). Run: ``.venv/bin/python tests/benchmarks/bench_startup.py``.

Targets (issue "Speed"): ``robolang run`` of a one-statement program on the kinematic
backend, the whole command, ≤ 0.3 s; ``robolang --help`` and ``robolang check`` of a small
file well under it. The processes run with bytecode caches written (as after an install) and
without ``PYTHONDONTWRITEBYTECODE``. Prints the medians of 7 processes, the floors measured in
the same run (``python -c pass``, ``import numpy``, ``import lark``), and the ten robolang
modules with the most import self time (``python -X importtime``). Exits 1 when the run target
is missed by more than 20 %.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SLACK = 0.2
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def _wall(args: list[str], repeats: int = 7) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run(args, check=True, capture_output=True, env=ENV)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _import_self_times(args: list[str]) -> list[tuple[int, str]]:
    done = subprocess.run([sys.executable, "-X", "importtime", *args], capture_output=True, text=True,
                          env=ENV, check=True)
    rows = []
    for line in done.stderr.splitlines():
        if not line.startswith("import time:") or "|" not in line:
            continue
        own, _, name = line.removeprefix("import time:").split("|")
        if own.strip().isdigit():
            rows.append((int(own), name.strip()))
    return sorted(rows, reverse=True)


def main() -> int:
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        program = Path(tmp) / "one.al"
        program.write_text('PRINT("hi");\n', encoding="utf-8")
        run = [sys.executable, "-m", "robolang", "run", str(program), "--backend", "kinematic", "--quiet"]
        check = [sys.executable, "-m", "robolang", "check", str(program)]
        _wall(run, 1)  # caches: bytecode, the parse tables
        figures = {
            "python -c pass": _wall([sys.executable, "-c", "pass"]),
            "python -c 'import numpy'": _wall([sys.executable, "-c", "import numpy"]),
            "python -c 'import lark'": _wall([sys.executable, "-c", "import lark"]),
            "robolang --help": _wall([sys.executable, "-m", "robolang", "--help"]),
            "robolang check one.al": _wall(check),
            "robolang run one.al --backend kinematic": _wall(run),
        }
        heavy = _import_self_times(["-m", "robolang", "run", str(program), "--backend", "kinematic",
                                    "--quiet"])
    print(f"load {load:.2f}")  # noqa: T201
    print(f"{'command (median of 7 processes)':44} {'target':>8} {'measured':>10}")  # noqa: T201
    for name, seconds in figures.items():
        target = "<= 0.3 s" if name.startswith("robolang run") else ""
        print(f"{name:44} {target:>8} {seconds:>8.3f} s")  # noqa: T201
    total = sum(us for us, _ in heavy)
    print(f"imports of the run: {total / 1e3:.0f} ms self time in all; the most expensive:")  # noqa: T201
    for us, name in heavy[:12]:
        print(f"  {us / 1e3:6.1f} ms  {name}")  # noqa: T201
    missed = figures["robolang run one.al --backend kinematic"] > 0.3 * (1 + SLACK)
    if missed:
        print("missed: start-up")  # noqa: T201
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
