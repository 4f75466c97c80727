"""Operands as the statements need them: finite numbers, indices, vectors and frames (E705)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from robolang.runtime.errors import RuntimeFailure
from robolang.runtime.values import format_value
from robolang.source import Span
from robolang.spatial.types import FloatArray

#: One degree in radians (AML's joint units for revolute joints).
DEG = math.pi / 180


def finite(value: Any, span: Span, what: str) -> float:
    """``value`` as a float; E705 unless it is a finite number."""
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        raise RuntimeFailure("E705", f"{what} must be a number, not {format_value(value)}", span) from None
    if not math.isfinite(x):
        raise RuntimeFailure("E705", f"{what} must be a finite number, not {x:g}", span)
    return x


def index(value: Any, span: Span, what: str = "an index") -> int:
    """An index, array bound or CASE selector as an int (truncated); E705 unless finite."""
    return int(finite(value, span, what))


def finite_array(value: Any, span: Span, what: str) -> FloatArray:
    """A vector, rotation or frame as a float array; E705 if it has an infinite or nan entry."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise RuntimeFailure("E705", f"{what} must be a vector or a frame", span) from None
    if not np.isfinite(arr).all():
        raise RuntimeFailure("E705", f"{what} has an infinite or undefined (nan) coordinate", span)
    return arr


def finite_pose(value: Any, span: Span, what: str) -> FloatArray:
    """A motion point: a frame (4×4) with finite entries."""
    arr = finite_array(value, span, what)
    if arr.shape != (4, 4):
        raise RuntimeFailure("E705", f"{what} must be a frame", span)
    return arr
