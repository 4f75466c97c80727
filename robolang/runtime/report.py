"""The run report: the JSON document ``robolang run --report`` writes (mm and degrees, as the CLI).

Strict JSON has no NaN or Infinity: a non-finite number anywhere in the report (a joint or
pose after a failed run, a time) is written as ``null``, so any JSON reader takes the report.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robolang.display import clean, matrix_mm
from robolang.runtime.executor import RunResult
from robolang.spatial.rotation import quaternion_xyzw
from robolang.spatial.types import FloatArray


def _clean(x: float, digits: int = 6) -> float | None:
    return clean(x, digits)


def json_safe(value: Any) -> Any:
    """``value`` (dicts, lists, tuples, numbers, strings) with every non-finite float as None."""
    if isinstance(value, float | np.floating):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    return value


def _frame_mm(t: FloatArray) -> list[list[float | None]]:
    return matrix_mm(t, 6)


def _quaternion_xyzw(r: FloatArray) -> list[float | None]:
    if not np.isfinite(r).all():
        return [None] * 4
    return [_clean(v, 9) for v in quaternion_xyzw(r)]


def _arm_json(arm: dict[str, Any]) -> dict[str, Any]:
    robot = arm["robot"]
    return {
        "robot": robot.name,
        "joints": [_clean(v) for v in robot.to_display(arm["joints"])],
        "joint_units": [j.unit for j in robot.joints],
        "tool_frame": _frame_mm(arm["tool_frame"]),
        "gripper_mm": _clean(arm["gripper"] * 1000.0),
        # the wrist's largest force and torque magnitude over the run (the sensor's reading)
        "peak_force_N": _clean(arm["peak_wrench"][0]),
        "peak_torque_N_m": _clean(arm["peak_wrench"][1]),
    }


def report(result: RunResult, program: str, backend: str, cell: str) -> dict[str, Any]:
    """The report as a JSON-ready dict (see docs/pages/execution.md for the fields).

    Non-finite numbers are None (``null``): ``json.dumps(…, allow_nan=False)`` takes it.
    """
    arms = {name: _arm_json(a) for name, a in result.arms.items()}
    first = next(iter(arms.values()), None)
    out: dict[str, Any] = json_safe({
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
    })
    return out


def not_run_report(program: str, backend: str, cell: str | None, status: str, message: str, exit_code: int,
                   diagnostics: list[dict[str, object]]) -> dict[str, Any]:
    """The report of a run that ended before it had a result: the same fields, nothing simulated."""
    return {
        "program": program,
        "backend": backend,
        "cell": cell,
        "status": status,
        "message": message,
        "exit_code": exit_code,
        "sim_time_s": 0.0,
        "statements_executed": 0,
        "final": None,
        "arms": {},
        "objects": {},
        "events": [],
        "diagnostics": diagnostics,
    }
