"""Array aliases shared by the spatial-math and kinematics modules."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

#: Any float64 array; the comment at each use says its shape (3,), (3, 3), (4, 4), (N, 4, 4) …
FloatArray = NDArray[np.float64]
