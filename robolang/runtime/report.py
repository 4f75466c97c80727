"""The run report: the JSON document ``robolang run --report`` writes (mm and degrees, as the CLI)."""

from __future__ import annotations

from typing import Any

import numpy as np

from robolang.runtime.executor import RunResult
from robolang.spatial.rotation import quaternion_xyzw
from robolang.spatial.types import FloatArray


def _clean(x: float, digits: int = 6) -> float:
    v = round(float(x), digits)
    return 0.0 if v == 0 else v


def _frame_mm(t: FloatArray) -> list[list[float]]:
    m = np.array(t, dtype=float)
    m[:3, 3] *= 1000.0
    return [[_clean(v) for v in row] for row in m]


def _quaternion_xyzw(r: FloatArray) -> list[float]:
    return [_clean(v, 9) for v in quaternion_xyzw(r)]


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
