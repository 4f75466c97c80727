"""Validation helpers for rotations and rigid transforms, used at API boundaries."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from robolang.spatial.types import FloatArray

#: Default tolerance: generous enough for values typed with 6 significant digits.
DEFAULT_TOL = 1e-6


def _rotation_problem(r: FloatArray, tol: float) -> str | None:
    if r.shape != (3, 3):
        return f"a rotation is 3x3, got shape {r.shape}"
    if not np.all(np.isfinite(r)):
        return "a rotation must have finite entries"
    err = float(np.max(np.abs(r.T @ r - np.eye(3))))
    if err > tol:
        return f"the rotation is not orthonormal (max |RᵀR − I| = {err:.3g}, tolerance {tol:g})"
    det = float(np.linalg.det(r))
    if det < 0:
        return "the matrix is a reflection (det R = −1), not a rotation"
    return None


def _transform_problem(t: FloatArray, tol: float) -> str | None:
    if t.shape != (4, 4):
        return f"a homogeneous transform is 4x4, got shape {t.shape}"
    problem = _rotation_problem(t[:3, :3], tol)
    if problem is not None:
        return problem
    if not np.all(np.isfinite(t[:3, 3])):
        return "the position must be finite"
    bottom = t[3]
    if float(np.max(np.abs(bottom - np.array([0.0, 0.0, 0.0, 1.0])))) > tol:
        return f"the bottom row must be 0 0 0 1 for a rigid transform, got {bottom.tolist()}"
    return None


def is_rotation(r: FloatArray, tol: float = DEFAULT_TOL) -> bool:
    """True for a 3x3 orthonormal matrix with det +1 (within ``tol``)."""
    return _rotation_problem(np.asarray(r, dtype=float), tol) is None


def is_rigid_transform(t: FloatArray, tol: float = DEFAULT_TOL) -> bool:
    """True for a 4x4 ``[[R, p], [0 0 0 1]]`` with R a rotation (within ``tol``)."""
    return _transform_problem(np.asarray(t, dtype=float), tol) is None


def require_rotation(r: FloatArray, tol: float = DEFAULT_TOL) -> FloatArray:
    """Return ``r`` as a float array, or raise ``ValueError`` saying what is wrong with it."""
    return _required(_rotation_problem, r, tol)


def require_rigid_transform(t: FloatArray, tol: float = DEFAULT_TOL) -> FloatArray:
    """Return ``t`` as a float array, or raise ``ValueError`` saying what is wrong with it."""
    return _required(_transform_problem, t, tol)


def _required(problem_of: Callable[[FloatArray, float], str | None], m: FloatArray, tol: float) -> FloatArray:
    arr = np.asarray(m, dtype=float)
    problem = problem_of(arr, tol)
    if problem is not None:
        raise ValueError(problem)
    return arr
