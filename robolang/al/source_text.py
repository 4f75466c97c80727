"""Values written back as AL source: what ``:save`` and ``:teach save`` emit, and synthesised frames.

Numbers are written with 12 significant digits (:func:`robolang.checking.source_text.number`)
in the seed's units (millimetres, degrees), so that a saved frame read back agrees with the
original to far better than a micrometre. AML's writer is :mod:`robolang.aml.source_text`: the
two dialects share only the number rule, so each sits next to its own front end.
"""

from __future__ import annotations

import math

import numpy as np

from robolang.checking.source_text import number
from robolang.ir import types as t
from robolang.spatial.rotation import axis_angle
from robolang.spatial.types import FloatArray
from robolang.units import ANGLE, DIMENSIONLESS, FORCE, LENGTH, TIME, TORQUE, Dim

#: The AL unit name each dimension is written in, with its size in SI.
_AL_UNITS: dict[Dim, tuple[str, float]] = {
    LENGTH: ("mm", 1e-3),
    ANGLE: ("deg", math.pi / 180),
    TIME: ("seconds", 1.0),
    FORCE: ("newtons", 1.0),
    TORQUE: ("newton_meters", 1.0),
}


def al_scalar(value: float, dim: Dim | None) -> str | None:
    """An AL scalar literal with its unit (None if the dimension has no unit name)."""
    if dim is None or dim == DIMENSIONLESS:
        return number(value)
    unit = _AL_UNITS.get(dim)
    if unit is None:
        return None
    return f"{number(value / unit[1])}*{unit[0]}"


def al_vector(v: FloatArray, dim: Dim | None) -> str | None:
    """``VECTOR(x, y, z)*unit``."""
    if dim is None or dim == DIMENSIONLESS:
        return "VECTOR(" + ", ".join(number(x) for x in v) + ")"
    unit = _AL_UNITS.get(dim)
    if unit is None:
        return None
    return "VECTOR(" + ", ".join(number(x / unit[1]) for x in v) + f")*{unit[0]}"


def al_rot(r: FloatArray) -> str:
    """``ROT(VECTOR(ax, ay, az), angle*deg)`` (``nilrot`` for the identity)."""
    axis, angle = axis_angle(np.asarray(r, dtype=float))
    if angle < 1e-12:
        return "nilrot"
    return f"ROT({al_vector(axis, DIMENSIONLESS)}, {number(math.degrees(angle))}*deg)"


def al_pose(m: FloatArray, kind: str = "FRAME") -> str:
    """``FRAME(ROT(…), VECTOR(…)*mm)`` (or TRANS)."""
    a = np.asarray(m, dtype=float)
    return f"{kind}({al_rot(a[:3, :3])}, {al_vector(a[:3, 3], LENGTH)})"


def al_value(value: object, ty: t.Type) -> str | None:
    """An AL expression for ``value`` of type ``ty``, or None when AL cannot write it."""
    if isinstance(ty, t.ScalarType) and isinstance(value, int | float):
        return al_scalar(float(value), ty.dim)
    if isinstance(value, np.ndarray):
        if isinstance(ty, t.VectorType) and value.shape == (3,):
            return al_vector(value, ty.dim)
        if isinstance(ty, t.RotType) and value.shape == (3, 3):
            return al_rot(value)
        if value.shape == (4, 4):
            return al_pose(value, "TRANS" if isinstance(ty, t.TransType) else "FRAME")
    return None


def al_type(ty: t.Type) -> str | None:
    """The declaration word for ``ty`` (``DISTANCE SCALAR``, ``FRAME``, …), None if it has none."""
    from robolang.ir.types import dim_text

    if isinstance(ty, t.ScalarType):
        if ty.dim is None or ty.dim == DIMENSIONLESS:
            return "SCALAR"
        word = dim_text(ty.dim).upper()
        return f"{word} SCALAR" if word.isalpha() else None
    if isinstance(ty, t.VectorType):
        if ty.dim is None or ty.dim == DIMENSIONLESS:
            return "VECTOR"
        word = dim_text(ty.dim).upper()
        return f"{word} VECTOR" if word.isalpha() else None
    if isinstance(ty, t.RotType):
        return "ROT"
    if isinstance(ty, t.TransType):
        return "TRANS"
    if ty == t.FRAME:
        return "FRAME"
    return None
