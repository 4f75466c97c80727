"""Basic rotation matrices and the seed's two composition rules (fixed axes vs moving axes).

Notation of the seed (Fu, González & Lee): ``R_x,α``, ``R_y,φ``, ``R_z,θ`` rotate the moving
frame OUVW about the axes of the reference frame OXYZ; initially both coincide (``R = I₃``).

* A rotation about an axis of the *reference* frame OXYZ **pre-multiplies**: ``R ← R_new · R``.
* A rotation about an axis of the *moving* frame OUVW itself **post-multiplies**: ``R ← R · R_new``.

The seed's worked example "rotate φ about OY, then θ about OW, then α about OU" is therefore
``R = R_y,φ · I₃ · R_w,θ · R_u,α``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from enum import Enum

import numpy as np

from robolang.spatial.types import FloatArray


class Axes(Enum):
    """Which frame a rotation's axis belongs to, and so which side it multiplies on."""

    FIXED = "fixed"  # axis of the reference frame OXYZ: pre-multiply
    MOVING = "moving"  # axis of the moving frame OUVW: post-multiply


def rot_x(alpha: float) -> FloatArray:
    """``R_x,α``: rotation by ``alpha`` radians about the x axis.

    >>> rot_x(math.pi / 2).round(12).tolist()
    [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]
    """
    c, s = math.cos(alpha), math.sin(alpha)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(phi: float) -> FloatArray:
    """``R_y,φ``: rotation by ``phi`` radians about the y axis."""
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(theta: float) -> FloatArray:
    """``R_z,θ``: rotation by ``theta`` radians about the z axis."""
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_axis(axis: Iterable[float], angle: float) -> FloatArray:
    """Rotation by ``angle`` about a unit-normalised ``axis`` (Rodrigues' formula).

    Raises ``ValueError`` for a zero axis.
    """
    k = np.asarray(list(axis), dtype=float)
    if k.shape != (3,):
        raise ValueError(f"a rotation axis has 3 components, got {k.shape}")
    norm = float(np.linalg.norm(k))
    if norm < 1e-12:
        raise ValueError("a rotation axis cannot be the zero vector")
    x, y, z = k / norm
    c, s = math.cos(angle), math.sin(angle)
    v = 1.0 - c
    return np.array(
        [
            [x * x * v + c, x * y * v - z * s, x * z * v + y * s],
            [x * y * v + z * s, y * y * v + c, y * z * v - x * s],
            [x * z * v - y * s, y * z * v + x * s, z * z * v + c],
        ]
    )


def axis_angle(r: FloatArray) -> tuple[FloatArray, float]:
    """The unit axis and angle in [0, π] of a rotation (inverse of :func:`rot_axis`).

    For the identity the axis is ``z`` (any axis is right). Near π the axis comes from the
    symmetric part, where the skew part vanishes.
    """
    m = np.asarray(r, dtype=float)
    cos_angle = max(-1.0, min(1.0, (float(np.trace(m)) - 1.0) / 2.0))
    angle = math.acos(cos_angle)
    skew = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])
    if angle < 1e-12:
        return np.array([0.0, 0.0, 1.0]), 0.0
    if math.pi - angle > 1e-6:
        norm = float(np.linalg.norm(skew))
        if norm < 1e-15:  # rounding: trace says "not quite identity", the skew part says identity
            return np.array([0.0, 0.0, 1.0]), 0.0
        return skew / norm, angle
    # angle ≈ π: R = 2 k kᵀ − I, take the column of the largest diagonal entry
    b = (m + np.eye(3)) / 2.0
    i = int(np.argmax(np.diag(b)))
    k = b[:, i] / math.sqrt(max(b[i, i], 1e-300))
    if float(np.dot(k, skew)) < 0:  # keep the sign consistent with the (tiny) skew part
        k = -k
    return k / float(np.linalg.norm(k)), angle


def quaternion_xyzw(r: FloatArray) -> list[float]:
    """The unit quaternion (x, y, z, w) of a rotation matrix, with w ≥ 0 (Shepperd's method)."""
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
    return [float(v) for v in q]


def slerp(r0: FloatArray, r1: FloatArray, s: float) -> FloatArray:
    """The rotation a fraction ``s`` of the way from ``r0`` to ``r1`` along the shortest arc."""
    axis, angle = axis_angle(np.asarray(r0).T @ np.asarray(r1))
    return np.asarray(r0) @ rot_axis(axis, s * angle)


def rotate_about_fixed(r: FloatArray, r_new: FloatArray) -> FloatArray:
    """Rotate the moving frame ``r`` about an axis of the reference frame: ``r_new · r``."""
    return r_new @ r


def rotate_about_moving(r: FloatArray, r_new: FloatArray) -> FloatArray:
    """Rotate the moving frame ``r`` about one of its own axes: ``r · r_new``."""
    return r @ r_new


def compose_rotations(steps: Iterable[tuple[Axes, FloatArray]]) -> FloatArray:
    """Apply the seed's rules to a sequence of ``(Axes, R)`` steps, starting from ``I₃``.

    The seed's example (φ about OY, θ about OW, α about OU):

    >>> phi, theta, alpha = 0.3, 0.5, 0.7
    >>> r = compose_rotations([(Axes.FIXED, rot_y(phi)), (Axes.MOVING, rot_z(theta)),
    ...                        (Axes.MOVING, rot_x(alpha))])
    >>> bool(np.allclose(r, rot_y(phi) @ rot_z(theta) @ rot_x(alpha)))
    True
    """
    r = np.eye(3)
    for axes, step in steps:
        r = rotate_about_fixed(r, step) if axes is Axes.FIXED else rotate_about_moving(r, step)
    return r
