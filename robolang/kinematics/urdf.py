"""DH table → URDF, with the one-joint shift that makes URDF agree with the DH product.

Standard DH is "move, then fixed part": ``A_i = V_i(q_i) · F_i`` with ``V_i`` = Rz(q) for a
revolute joint or Tz(q) for a prismatic one, and ``F_i = Tz(d_f) · Rz(θ_f) · Tx(a) · Rx(α)``
the constant rest of the row. A URDF joint is "fixed origin, then move". So joint 1's
origin is the identity, joint i's origin is ``F_{i−1}``, every axis is z, and a fixed
``flange_joint`` carries ``F_n``; a fixed ``tool_joint`` carries the tool transform. (Putting
row i's own F_i on joint i, the "obvious" mapping, is wrong by metres; see the feasibility
notes.) Consequently URDF ``link_i`` is DH frame {i−1} moved by q_i, and only ``flange`` is
DH frame {n}.

Geometry is primitive: a cylinder along each link's z offset and a box along its x offset,
with a solid-cylinder inertia of the link's mass (always physically valid, so PyBullet's
``URDF_USE_INERTIA_FROM_FILE`` keeps it). Floats are written with ``repr`` so that π/2
survives exactly.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from robolang.kinematics.dh import DHRow
from robolang.spatial.types import FloatArray

if TYPE_CHECKING:
    from robolang.kinematics.robot import Robot

LINK_RADIUS = 0.04  # m; display and collision thickness of the generated links
_MIN_INERTIA = 1e-6


def _f(x: float) -> str:
    return repr(float(x)) if x != 0 else "0"


def _vec(v: tuple[float, float, float] | FloatArray) -> str:
    return " ".join(_f(float(c)) for c in v)


def fixed_part(row: DHRow) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """URDF ``(xyz, rpy)`` of ``F = Tz(d_f)·Rz(θ_f)·Tx(a)·Rx(α)``.

    URDF's rpy means ``Rz(y)·Ry(p)·Rx(r)``, so ``Rz(θ_f)·Rx(α)`` is ``rpy = (α, 0, θ_f)``.
    """
    theta_f, d_f = row.fixed_theta_d()
    xyz = (row.a * math.cos(theta_f), row.a * math.sin(theta_f), d_f)
    return xyz, (row.alpha, 0.0, theta_f)


def matrix_to_xyz_rpy(t: FloatArray) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """URDF ``(xyz, rpy)`` of a rigid 4x4 (rpy as URDF defines it: R = Rz(y)·Ry(p)·Rx(r))."""
    r = t[:3, :3]
    pitch = math.atan2(-r[2, 0], math.hypot(r[0, 0], r[1, 0]))
    if math.hypot(r[0, 0], r[1, 0]) > 1e-12:
        roll, yaw = math.atan2(r[2, 1], r[2, 2]), math.atan2(r[1, 0], r[0, 0])
    else:  # gimbal lock: put everything in roll
        roll, yaw = math.atan2(-r[1, 2], r[1, 1]), 0.0
    p = t[:3, 3]
    return (float(p[0]), float(p[1]), float(p[2])), (roll, pitch, yaw)


def _inertial(mass: float, xyz: tuple[float, float, float], rpy: tuple[float, float, float],
              length: float, radius: float) -> str:
    # solid cylinder along its local z: axial m r²/2, transverse m (3r² + L²)/12
    axial = max(mass * radius**2 / 2, _MIN_INERTIA)
    transverse = max(mass * (3 * radius**2 + length**2) / 12, _MIN_INERTIA)
    return (
        f'    <inertial>\n      <origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>\n'
        f'      <mass value="{_f(mass)}"/>\n'
        f'      <inertia ixx="{_f(transverse)}" ixy="0" ixz="0" iyy="{_f(transverse)}" iyz="0" '
        f'izz="{_f(axial)}"/>\n    </inertial>\n'
    )


def _shape(kind: str, xyz: tuple[float, float, float], rpy: tuple[float, float, float],
           geometry: str) -> str:
    return (
        f'    <{kind}>\n      <origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>\n'
        f"      <geometry>{geometry}</geometry>\n    </{kind}>\n"
    )


def _link(name: str, row: DHRow | None, mass: float, radius: float) -> str:
    parts = [f'  <link name="{name}">\n']
    if row is None:
        parts.append(_inertial(mass, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), radius, radius))
        parts.append("  </link>\n")
        return "".join(parts)
    theta_f, d_f = row.fixed_theta_d()
    pieces: list[tuple[tuple[float, float, float], tuple[float, float, float], str]] = []
    if abs(d_f) > 1e-9:
        pieces.append(((0.0, 0.0, d_f / 2), (0.0, 0.0, 0.0),
                       f'<cylinder radius="{_f(radius)}" length="{_f(abs(d_f))}"/>'))
    if abs(row.a) > 1e-9:
        mid = (row.a / 2 * math.cos(theta_f), row.a / 2 * math.sin(theta_f), d_f)
        pieces.append((mid, (0.0, 0.0, theta_f),
                       f'<box size="{_f(abs(row.a))} {_f(2 * radius)} {_f(2 * radius)}"/>'))
    if not pieces:  # a joint with no offsets: a knuckle
        pieces.append(((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), f'<sphere radius="{_f(radius)}"/>'))
    # inertia of the longest piece's cylinder, at the middle of the link
    length = max(abs(d_f), abs(row.a), 2 * radius)
    along_x = abs(row.a) > abs(d_f)
    com = (row.a / 2 * math.cos(theta_f), row.a / 2 * math.sin(theta_f), d_f / 2)
    rpy = (0.0, math.pi / 2, theta_f) if along_x else (0.0, 0.0, 0.0)
    parts.append(_inertial(mass, com, rpy, length, radius))
    for xyz, prpy, geom in pieces:
        parts.append(_shape("visual", xyz, prpy, geom))
        parts.append(_shape("collision", xyz, prpy, geom))
    parts.append("  </link>\n")
    return "".join(parts)


def _joint(name: str, kind: str, parent: str, child: str,
           xyz: tuple[float, float, float], rpy: tuple[float, float, float],
           limits: tuple[float, float, float, float] | None = None) -> str:
    text = (
        f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n'
        f'    <child link="{child}"/>\n    <origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>\n'
    )
    if limits is not None:
        lo, hi, effort, velocity = limits
        text += (
            '    <axis xyz="0 0 1"/>\n'
            f'    <limit lower="{_f(lo)}" upper="{_f(hi)}" effort="{_f(effort)}" '
            f'velocity="{_f(velocity)}"/>\n'
        )
    return text + "  </joint>\n"


def to_urdf(robot: Robot, radius: float = LINK_RADIUS) -> str:
    """The URDF of ``robot``: links ``base_link``, ``link1`` … ``link{n}``, ``flange``, ``tool``.

    The root ``base_link`` is DH frame 0 (the robot's base placement is not included).
    """
    out = [f'<?xml version="1.0"?>\n<robot name="{robot.name}">\n']
    out.append(
        '  <link name="base_link">\n'
        + _inertial(10.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 2 * radius, 2 * radius)
        + _shape("visual", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0),
                 f'<cylinder radius="{_f(2 * radius)}" length="{_f(2 * radius)}"/>')
        + "  </link>\n"
    )
    parent = "base_link"
    origin: tuple[tuple[float, float, float], tuple[float, float, float]] = (
        (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    for i, (row, joint) in enumerate(zip(robot.rows, robot.joints, strict=True), start=1):
        child = f"link{i}"
        out.append(_link(child, row, max(joint.mass, 0.01), radius))
        kind = "revolute" if row.is_revolute else "prismatic"
        effort = 200.0  # N·m or N; the simulator's motor limit (a documented choice)
        out.append(_joint(f"joint{i}", kind, parent, child, origin[0], origin[1],
                          (joint.lower, joint.upper, effort, joint.max_velocity)))
        origin = fixed_part(row)
        parent = child
    out.append(_link("flange", None, 0.01, radius / 2))
    out.append(_joint("flange_joint", "fixed", parent, "flange", origin[0], origin[1]))
    out.append(_link("tool", None, 0.001, radius / 4))
    xyz, rpy = matrix_to_xyz_rpy(np.array(robot.tool_matrix))
    out.append(_joint("tool_joint", "fixed", "flange", "tool", xyz, rpy))
    out.append("</robot>\n")
    return "".join(out)
