"""The run report: the JSON document ``robolang run --report`` writes (mm and degrees, as the CLI)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robolang.runtime.executor import RunResult
from robolang.spatial.types import FloatArray


def _clean(x: float, digits: int = 6) -> float:
    v = round(float(x), digits)
    return 0.0 if v == 0 else v


def _frame_mm(t: FloatArray) -> list[list[float]]:
    m = np.array(t, dtype=float)
    m[:3, 3] *= 1000.0
    return [[_clean(v) for v in row] for row in m]


def _quaternion_xyzw(r: FloatArray) -> list[float]:
    """Unit quaternion (x, y, z, w) of a rotation matrix, w ≥ 0 (Shepperd's method)."""
    m = np.asarray(r, dtype=float)
    tr = float(np.trace(m))
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k]) * 2
        q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
        q[i] = 0.25 * s
        q[j] = (m[j, i] + m[i, j]) / s
        q[k] = (m[k, i] + m[i, k]) / s
    if q[3] < 0:
        q = [-v for v in q]
    return [_clean(v, 9) for v in q]


def _arm_json(arm: dict[str, Any]) -> dict[str, Any]:
    robot = arm["robot"]
    return {
        "robot": robot.name,
        "joints": [_clean(v) for v in robot.to_display(arm["joints"])],
        "joint_units": [j.unit for j in robot.joints],
        "tool_frame": _frame_mm(arm["tool_frame"]),
        "gripper_mm": _clean(arm["gripper"] * 1000.0),
    }


def report(result: RunResult, program: str, backend: str, cell: str) -> dict[str, Any]:
    """The report as a JSON-ready dict (see docs/pages/execution.md for the fields)."""
    arms = {name: _arm_json(a) for name, a in result.arms.items()}
    first = next(iter(arms.values()), None)
    return {
        "program": program,
        "backend": backend,
        "cell": cell,
        "status": result.status,
        "message": result.message,
        "exit_code": result.exit_code,
        "sim_time_s": _clean(result.sim_time),
        "statements_executed": result.statements,
        "final": first,
        "arms": arms,
        "objects": {
            name: {
                "position_mm": [_clean(v * 1000.0) for v in t[:3, 3]],
                "quaternion_xyzw": _quaternion_xyzw(t[:3, :3]),
            }
            for name, t in result.objects.items()
        },
        "events": [
            {"t_s": e.t_s, "file": e.file, "line": e.line, "kind": e.kind, "text": e.text}
            for e in result.events
        ],
        "diagnostics": [d.to_json() for d in result.diagnostics],
    }
