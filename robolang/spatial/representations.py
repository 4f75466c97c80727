"""Position and orientation representations, both directions, with deterministic singular cases.

Orientation: the seed's ``[n, s, a]`` (normal, sliding, approach columns of ``⁰T₆``), Euler
ZYZ ``[φ, θ, ψ]`` and roll-pitch-yaw ``[R, P, Y]``. Position: Cartesian, cylindrical
``(r cos α, r sin α, d)`` and spherical ``(r cos α sin β, r sin α sin β, r cos β)``.
``⁰T₆ = T_pos · T_orient``.

Conventions (documented choices, as in Fu, González & Lee, the seed's source):

* **Euler ZYZ**: ``R = R_z,φ · R_y,θ · R_z,ψ`` (about the moving axes z, y', z'').
  The inverse returns θ ∈ [0, π]. Gimbal lock (sin θ = 0) leaves only φ ± ψ defined;
  the inverse then returns **φ = 0** and puts the whole rotation into ψ.
* **Roll-pitch-yaw**: ``R = R_z,roll · R_y,pitch · R_x,yaw`` — yaw about the reference x axis
  first, then pitch about y, then roll about z (fixed axes, Paul's and FGL's naming: *roll is
  about z*). This is the same matrix as the aerospace/ROS ``Rz(yaw)·Ry(pitch)·Rx(roll)``
  with the names roll and yaw exchanged. The inverse returns pitch ∈ [−π/2, π/2]; at
  pitch = ±π/2 only roll ∓ yaw is defined and the inverse returns **roll = 0**.
* **Cylindrical** ``(r, α, d)`` returns r ≥ 0 and α ∈ (−π, π]; exactly on the axis (r = 0)
  α = 0 (whatever the signs of the zeros).
* **Spherical** ``(r, α, β)`` returns r ≥ 0, α ∈ (−π, π], β ∈ [0, π]; at the origin
  α = β = 0, exactly on the z axis α = 0.
"""

from __future__ import annotations

import math

import numpy as np

from robolang.spatial.homogeneous import homogeneous
from robolang.spatial.rotation import rot_x, rot_y, rot_z
from robolang.spatial.types import FloatArray

#: Below this |sin| (or radius) a conversion takes its documented singular branch.
SINGULAR_EPS = 1e-12


def nsa_to_transform(
    n: FloatArray, s: FloatArray, a: FloatArray, p: FloatArray | None = None
) -> FloatArray:
    """``[[n s a p], [0 0 0 1]]`` from the hand's normal, sliding and approach vectors."""
    r = np.column_stack([np.asarray(n, float), np.asarray(s, float), np.asarray(a, float)])
    return homogeneous(r, (0.0, 0.0, 0.0) if p is None else p)


def transform_to_nsa(t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """``(n, s, a, p)``: the columns of a 4x4 transform."""
    return t[:3, 0].copy(), t[:3, 1].copy(), t[:3, 2].copy(), t[:3, 3].copy()


def euler_zyz_to_rot(phi: float, theta: float, psi: float) -> FloatArray:
    """``R_z,φ · R_y,θ · R_z,ψ``."""
    return rot_z(phi) @ rot_y(theta) @ rot_z(psi)


def rot_to_euler_zyz(r: FloatArray) -> tuple[float, float, float]:
    """``(φ, θ, ψ)`` with θ ∈ [0, π]; at gimbal lock φ = 0 (see the module docstring)."""
    sin_theta = math.hypot(r[0, 2], r[1, 2])
    theta = math.atan2(sin_theta, r[2, 2])
    if sin_theta > SINGULAR_EPS:
        return math.atan2(r[1, 2], r[0, 2]), theta, math.atan2(r[2, 1], -r[2, 0])
    if r[2, 2] > 0:  # θ = 0: R = R_z(φ + ψ)
        return 0.0, 0.0, math.atan2(r[1, 0], r[0, 0])
    # θ = π: R = R_z(φ) · diag(-1, 1, -1) · R_z(ψ); with φ = 0, r21 = sin ψ, r22 = cos ψ
    return 0.0, math.pi, math.atan2(r[1, 0], r[1, 1])


def rpy_to_rot(roll: float, pitch: float, yaw: float) -> FloatArray:
    """``R_z,roll · R_y,pitch · R_x,yaw`` (roll about z; see the module docstring)."""
    return rot_z(roll) @ rot_y(pitch) @ rot_x(yaw)


def rot_to_rpy(r: FloatArray) -> tuple[float, float, float]:
    """``(roll, pitch, yaw)`` with pitch ∈ [−π/2, π/2]; at pitch = ±π/2 roll = 0."""
    cos_pitch = math.hypot(r[0, 0], r[1, 0])
    pitch = math.atan2(-r[2, 0], cos_pitch)
    if cos_pitch > SINGULAR_EPS:
        return math.atan2(r[1, 0], r[0, 0]), pitch, math.atan2(r[2, 1], r[2, 2])
    if r[2, 0] < 0:  # pitch = +π/2: R = R_y(π/2) R_x(yaw) → r01 = sin yaw, r11 = cos yaw
        return 0.0, math.pi / 2, math.atan2(r[0, 1], r[1, 1])
    return 0.0, -math.pi / 2, math.atan2(-r[0, 1], r[1, 1])


def cylindrical_to_position(r: float, alpha: float, d: float) -> FloatArray:
    """``(r cos α, r sin α, d)``."""
    return np.array([r * math.cos(alpha), r * math.sin(alpha), d])


def position_to_cylindrical(p: FloatArray) -> tuple[float, float, float]:
    """``(r, α, d)`` with r ≥ 0; α = 0 on the z axis."""
    r = math.hypot(p[0], p[1])
    # exactly on the axis only (atan2 of ±0 would give 0 or π): a tiny r keeps its angle
    alpha = math.atan2(p[1], p[0]) if r > 0.0 else 0.0
    return r, alpha, float(p[2])


def spherical_to_position(r: float, alpha: float, beta: float) -> FloatArray:
    """``(r cos α sin β, r sin α sin β, r cos β)``."""
    sb = math.sin(beta)
    return np.array([r * math.cos(alpha) * sb, r * math.sin(alpha) * sb, r * math.cos(beta)])


def position_to_spherical(p: FloatArray) -> tuple[float, float, float]:
    """``(r, α, β)`` with β ∈ [0, π]; α = 0 on the z axis, α = β = 0 at the origin."""
    r = float(np.linalg.norm(p))
    if r == 0.0:
        return 0.0, 0.0, 0.0
    rho = math.hypot(p[0], p[1])
    alpha = math.atan2(p[1], p[0]) if rho > 0.0 else 0.0
    return r, alpha, math.atan2(rho, p[2])
