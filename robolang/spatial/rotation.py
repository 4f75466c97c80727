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
