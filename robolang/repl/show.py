"""How the REPL shows things: arms, variables, taught points, jog status (mm and degrees)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from robolang.runtime.values import format_value
from robolang.session.session import ArmWhere, JogState, Session, TaughtPoint, type_word
from robolang.spatial.representations import rot_to_rpy
from robolang.spatial.types import FloatArray


def joint_text(robot: object, q: FloatArray, marks: Sequence[int] = ()) -> str:
    """``J1 0.0°  J2 -30.0° …`` in the seed's units (a mark before selected joints)."""
    parts = []
    for i, (j, v) in enumerate(zip(robot.joints, q, strict=True)):  # type: ignore[attr-defined]
        unit = "°" if j.unit == "deg" else " mm"
        mark = ">" if i + 1 in marks else ""
        parts.append(f"{mark}J{i + 1} {_one_decimal(v * j.display_scale)}{unit}")
    return "  ".join(parts)


def _one_decimal(x: float, angle: bool = False) -> str:
    """``x`` to 0.1 with no "-0.0", and for angles no "-180.0" (float noise picks either side)."""
    text = f"{x:.1f}"
    if text == "-0.0":
        return "0.0"
    if angle and text == "-180.0":
        return "180.0"
    return text


def frame_text(m: FloatArray) -> str:
    """A tool frame: position (mm) and roll, pitch, yaw (degrees)."""
    p = np.asarray(m)[:3, 3] * 1000.0
    roll, pitch, yaw = (_one_decimal(math.degrees(a), True) for a in rot_to_rpy(np.asarray(m)[:3, :3]))
    x, y, z = (_one_decimal(v) for v in p)
    return f"x {x}  y {y}  z {z} mm   roll {roll}°  pitch {pitch}°  yaw {yaw}°"


def where_text(arms: Sequence[ArmWhere], current: str) -> str:
    """What ``:where`` prints: each arm's joints, tool frame and gripper."""
    lines = []
    for a in arms:
        star = " (jogging)" if a.arm == current else ""
        lines.append(f"{a.arm}: {a.robot.name}{star}")
        lines.append(f"  joints   {joint_text(a.robot, a.joints)}")
        lines.append(f"  tool     {frame_text(a.frame)}")
        lines.append(f"  gripper  {a.gripper * 1000:.1f} mm")
    return "\n".join(lines)


def vars_text(session: Session) -> str:
    """What ``:vars`` prints: name, type, value."""
    rows = session.variables()
    if not rows and not session.procedures():
        return "no variables yet"
    lines = []
    for var, value in rows:
        shown = "(no value yet)" if value is None else format_value(value, var.type)
        origin = "  [cell]" if var.from_cell else ""
        lines.append(f"{var.name:<14} {type_word(var.type):<18} {shown}{origin}")
    for name in session.procedures():
        lines.append(f"{name:<14} {'PROCEDURE' if session.dialect == 'al' else 'SUBR'}")
    return "\n".join(lines)


def taught_text(points: Sequence[TaughtPoint], session: Session) -> str:
    """What ``:teach`` prints: the taught points in order."""
    if not points:
        return "nothing taught yet (HERE name records the arm's pose)"
    lines = []
    for i, p in enumerate(points, 1):
        robot = session.cell.arms[p.arm].robot
        lines.append(f"{i:>2}. {p.name} ({p.arm})  {frame_text(p.frame)}")
        lines.append(f"    {joint_text(robot, p.joints)}")
    return "\n".join(lines)


def jog_status(session: Session, state: JogState, message: str) -> str:
    """The jog mode's screen: mode, step, every joint against its range, the tool frame."""
    spec = session.cell.arms[session.arm]
    robot = spec.robot
    q = session.executor.backend.joint_positions(session.arm)
    lines = [f"JOG {session.arm} ({robot.name})  mode: {state.mode}  "
             f"step: {state.step_deg:g}° / {state.step_mm:g} mm  speed: {state.speed:g}"]
    if state.joints:
        lines.append(f"GUIDE: joints {', '.join(map(str, state.joints))}  (Enter when done)")
    for i, (j, v) in enumerate(zip(robot.joints, q, strict=True)):
        scale = j.display_scale
        unit = "°" if j.unit == "deg" else "mm"
        width = 30
        frac = (v - j.lower) / (j.upper - j.lower) if j.upper > j.lower else 0.5
        pos = min(width - 1, max(0, round(frac * (width - 1))))
        bar = "".join("|" if k == pos else "-" for k in range(width))
        selected = state.mode == "joint" and state.axis == str(i + 1)
        lock = "" if not state.joints or i + 1 in state.joints else "  (locked)"
        lines.append(f"{'>' if selected else ' '} J{i + 1} {v * scale:8.1f} {unit:<2} "
                     f"{j.lower * scale:7.1f} [{bar}] {j.upper * scale:.1f}{lock}")
    axis = state.axis if state.mode != "joint" else ""
    lines.append(f"  tool {frame_text(robot.fk(q))}" + (f"   axis: {axis}" if axis else ""))
    lines.append("  keys: 1-9 joint  x y z / a b c axis  + - move  m mode  [ ] step  "
                 "h HERE  Enter/q done")
    if message:
        lines.append(f"  {message}")
    return "\n".join(lines)
