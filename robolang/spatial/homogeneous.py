"""4x4 homogeneous transforms: rotation, translation, scaling, perspective, fast rigid inverse.

``T = [[R, p], [f, w]]``: the 3x3 rotation ``R``, the position vector ``p``, the perspective
row ``f`` and the global scale ``w`` (the seed's "transformación perspectiva" and
"escalado"). In robotics ``f = 0`` and ``w = 1``; the general forms exist for completeness
and for the graphics-style examples of the seed. The composition rules are those of the
rotations: a motion relative to the reference frame pre-multiplies, one relative to the
moving frame post-multiplies.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from robolang.spatial.rotation import rot_x, rot_y, rot_z
from robolang.spatial.types import FloatArray


def homogeneous(r: FloatArray, p: Iterable[float] = (0.0, 0.0, 0.0)) -> FloatArray:
    """``[[R, p], [0 0 0 1]]`` from a 3x3 rotation and a position."""
    t = np.eye(4)
    t[:3, :3] = r
    t[:3, 3] = np.asarray(list(p), dtype=float)
    return t


def t_rot_x(alpha: float) -> FloatArray:
    """``T_x,α``: homogeneous rotation about x."""
    return homogeneous(rot_x(alpha))


def t_rot_y(phi: float) -> FloatArray:
    """``T_y,φ``: homogeneous rotation about y."""
    return homogeneous(rot_y(phi))


def t_rot_z(theta: float) -> FloatArray:
    """``T_z,θ``: homogeneous rotation about z."""
    return homogeneous(rot_z(theta))


def translation(dx: float, dy: float, dz: float) -> FloatArray:
    """``T_tras``: translation by (dx, dy, dz)."""
    t = np.eye(4)
    t[:3, 3] = (dx, dy, dz)
    return t


def local_scaling(a: float, b: float, c: float) -> FloatArray:
    """``T_escL``: scale x, y, z by a, b, c (``(x, y, z, 1) → (ax, by, cz, 1)``)."""
    return np.diag([a, b, c, 1.0])


def global_scaling(s: float) -> FloatArray:
    """``T_escG``: ``(x, y, z, 1) → (x, y, z, s)``, i.e. the point ``(x/s, y/s, z/s)``."""
    return np.diag([1.0, 1.0, 1.0, s])


def perspective(f: Iterable[float]) -> FloatArray:
    """Identity with the perspective row ``f = (f1, f2, f3)`` in the bottom row."""
    t = np.eye(4)
    t[3, :3] = np.asarray(list(f), dtype=float)
    return t


def apply(t: FloatArray, points: FloatArray) -> FloatArray:
    """Transform 3-D points (shape (3,) or (N, 3)) by any 4x4 ``t``, dividing by the scale ``w``.

    >>> apply(global_scaling(2.0), np.array([2.0, 4.0, 6.0])).tolist()
    [1.0, 2.0, 3.0]
    """
    pts = np.asarray(points, dtype=float)
    single = pts.ndim == 1
    hom = np.concatenate([np.atleast_2d(pts), np.ones((np.atleast_2d(pts).shape[0], 1))], axis=1)
    out = hom @ t.T
    w = out[:, 3:4]
    if np.any(np.abs(w) < 1e-15):
        raise ValueError("a point maps to infinity (homogeneous scale w = 0)")
    res = out[:, :3] / w
    return res[0] if single else res


def rigid_inverse(t: FloatArray) -> FloatArray:
    """The seed's fast inverse of a rigid transform: ``R → Rᵀ`` and ``p → (−p·n, −p·s, −p·a)``.

    Only valid for rigid transforms (orthonormal R, zero perspective, unit scale); use
    ``numpy.linalg.inv`` for the general 4x4. Works on (4, 4) and batches (N, 4, 4).
    """
    out = np.zeros_like(t)
    r = t[..., :3, :3]
    p = t[..., :3, 3]
    rt = np.swapaxes(r, -1, -2)
    out[..., :3, :3] = rt
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", rt, p)
    out[..., 3, 3] = 1.0
    return out
