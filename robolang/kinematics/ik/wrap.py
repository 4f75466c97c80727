"""Moving the solvers' principal joint angles into the joint ranges: the one rule every IK path keeps.

The closed-form solvers give revolute joints as principal angles, in [−π, π). A joint's value
is the 2π-equivalent within its range nearest to the reference (the current configuration,
or the ready posture) plus :data:`~robolang.kinematics.ik.closed_form.TIE_BIAS`; when no
equivalent lies in the range, the principal angle itself, marked outside. Per joint only the
shifts k·2π, k ∈ {−2 … 2}, for which [−π, π) + k·2π meets the range can apply, and most joints
need no distance at all (see :class:`JointWrap`). The single-pose paths (plain floats, the
PUMA's fused into :func:`~robolang.kinematics.ik.puma_fast.puma_solve`) and the batched one
(numpy, :meth:`JointWrap.wrap_batch`) apply the same comparisons to the same floats, so they
agree bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from robolang.spatial.types import FloatArray

if TYPE_CHECKING:
    from robolang.kinematics.robot import Joint

PI = math.pi
TWO_PI = 2 * math.pi
#: A joint value this far outside its range still counts as inside (rounding of the solvers).
LIMIT_EPS = 1e-9
#: Wrapping into a joint's range picks the 2π-equivalent nearest to the reference plus this:
#: of two equivalents exactly π either side of the reference (a tie, which rounding would break
#: either way) the one above it, reference + π, is taken, the same in every path (the decision
#: boundary moves to reference + π + TIE_BIAS, a value no natural pose lands on).
TIE_BIAS = 3e-10

#: :attr:`JointWrap.kind`: no shift but 0 (a range test); one other shift; two that never both
#: fit (a comparison picks one); every principal angle in range with ±2π possible too (the
#: reference picks); anything else (the nearest of the shifts that fit, by distance).
RANGE, ONE, TWO, AROUND, ANY = 0, 1, 2, 3, 4


@dataclass(frozen=True, slots=True)
class JointWrap:
    """How a principal angle of one joint is moved into its range (see the module docstring).

    ``lo`` and ``hi`` are the range widened by :data:`LIMIT_EPS`; ``shifts`` the k·2π (in the
    order 0, −2π, 2π, −4π, 4π) for which [−π, π) + k·2π meets it. By kind:

    * RANGE: no shift but 0 (or none at all: then never inside), or a prismatic joint: ``x``,
      inside when in range.
    * ONE: one shift ``low`` other than 0: ``x + low``.
    * TWO: two shifts ``low < high`` whose results never both fit (the range is narrower than
      their difference): ``x + high`` unless that is above the range, else ``x + low``.
    * AROUND: the shifts are 0 and ±2π and every principal angle fits unshifted: ``x + 2π``
      when x is more than π below the reference and that fits, ``x − 2π`` when x is more than
      π above it and that fits, else x; always inside.
    * ANY: the nearest to the reference of the ``x + s`` that fit, the first on a tie.
    """

    kind: int
    lo: float
    hi: float
    low: float
    high: float
    shifts: tuple[float, ...]

    @staticmethod
    def of(lower: float, upper: float, revolute: bool) -> JointWrap:
        """The rule for a joint of range [lower, upper] (SI)."""
        lo, hi = lower - LIMIT_EPS, upper + LIMIT_EPS
        if not revolute:
            return JointWrap(RANGE, lo, hi, 0.0, 0.0, (0.0,))
        s = tuple(k * TWO_PI for k in (0, -1, 1, -2, 2)
                  if k * TWO_PI - PI <= hi and k * TWO_PI + PI >= lo)
        if len(s) <= 1:
            return JointWrap(RANGE if s in ((), (0.0,)) else ONE, lo, hi, s[0] if s else 0.0, 0.0, s)
        if len(s) == 2 and hi - lo < abs(s[1] - s[0]) - 1e-9:
            return JointWrap(TWO, lo, hi, min(s), max(s), s)
        if sorted(s) == [-TWO_PI, 0.0, TWO_PI] and lo <= -PI and hi >= PI:
            return JointWrap(AROUND, lo, hi, -TWO_PI, TWO_PI, s)
        return JointWrap(ANY, lo, hi, 0.0, 0.0, s)

    def wrap(self, x: float, ref: float) -> tuple[float, bool]:
        """The principal angle ``x`` moved into range nearest ``ref``: (value, inside)."""
        kind, lo, hi = self.kind, self.lo, self.hi
        if kind == RANGE:
            return x, lo <= x <= hi
        if kind == ONE:
            v = x + self.low
            return (v, True) if lo <= v <= hi else (x, False)
        if kind == TWO:
            v = x + self.high
            if v > hi:
                v = x + self.low
            return (v, True) if lo <= v <= hi else (x, False)
        rb = ref + TIE_BIAS
        if kind == AROUND:
            if x < rb - PI:
                v = x + TWO_PI
                return (v if v <= hi else x), True
            if x > rb + PI:
                v = x - TWO_PI
                return (v if v >= lo else x), True
            return x, True
        return nearest(x, lo, hi, self.shifts, rb)

    def wrap_batch(self, x: FloatArray, ref: float) -> tuple[FloatArray, np.ndarray]:
        """:meth:`wrap` of every principal angle of ``x`` (contiguous): (values, inside).

        ``x`` is not changed; the values may be ``x`` itself (RANGE).
        """
        kind, lo, hi = self.kind, self.lo, self.hi
        if kind == RANGE:
            return x, (x >= lo) & (x <= hi)
        if kind == ONE:
            v = x + self.low
            inside = (v >= lo) & (v <= hi)
            np.copyto(v, x, where=~inside)
            return v, inside
        if kind == TWO:
            v = x + self.high
            above = v > hi
            np.add(x, self.low, out=v, where=above)
            inside = (v >= lo) & (v <= hi)
            np.copyto(v, x, where=~inside)
            return v, inside
        rb = ref + TIE_BIAS
        if kind == AROUND:
            v = x
            big = x.size >= 2048  # then a pass that may have nothing to do is tested first
            up = x < rb - PI
            if not big or up.any():  # (with the reference mid-range, rarely)
                shifted = x + TWO_PI
                up &= shifted <= hi
                v = np.where(up, shifted, x)
            down = x > rb + PI
            if not big or down.any():
                shifted = x - TWO_PI
                down &= shifted >= lo
                v = np.where(down, shifted, v)
            return v, np.ones(x.shape, dtype=bool)
        best = x.copy()
        best_d = np.full(x.shape, np.inf)
        for s in self.shifts:
            v = x + s
            d = np.abs(v - rb)
            d[(v < lo) | (v > hi)] = np.inf
            better = d < best_d
            np.copyto(best, v, where=better)
            np.copyto(best_d, d, where=better)
        return best, best_d < np.inf


def nearest(x: float, lo: float, hi: float, shifts: tuple[float, ...], rb: float) -> tuple[float, bool]:
    """ANY: of the ``x + s`` within [lo, hi], the one nearest ``rb`` (the first on a tie)."""
    best, best_d, found = x, 0.0, False
    for s in shifts:
        v = x + s
        if lo <= v <= hi:
            d = v - rb if v >= rb else rb - v
            if not found or d < best_d:
                best, best_d, found = v, d, True
    return best, found


def joint_wraps(joints: Iterable[Joint]) -> tuple[JointWrap, ...]:
    """The rule of each joint of an arm."""
    return tuple(JointWrap.of(j.lower, j.upper, j.joint_type.value == "revolute") for j in joints)


#: The rule that keeps a principal angle as it is, always inside (the solvers' raw output).
PRINCIPAL = JointWrap(RANGE, -math.inf, math.inf, 0.0, 0.0, (0.0,))
