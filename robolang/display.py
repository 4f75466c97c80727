"""SI values as the user reads them: millimetres and degrees, rounded, with no negative zero.

One place for the rounding that the CLI, the run report and the source writer share.
"""

from __future__ import annotations

import math

import numpy as np

from robolang.spatial.types import FloatArray


def clean(x: float, digits: int = 9) -> float | None:
    """``x`` rounded to ``digits`` decimals, with -0.0 made 0.0; None if it is not finite.

    None is JSON's ``null``: strict JSON has no NaN or Infinity.
    """
    v = float(x)
    if not math.isfinite(v):
        return None
    r = round(v, digits)
    return 0.0 if r == 0 else r


def matrix_mm(t: FloatArray, digits: int = 9) -> list[list[float | None]]:
    """A homogeneous transform (m) as rows with its translation in millimetres, rounded."""
    out = np.array(t, dtype=float)
    out[:3, 3] *= 1000.0
    return [[clean(v, digits) for v in row] for row in out]
