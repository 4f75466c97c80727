"""Run-time values that are not plain numbers: arrays, references, AML monitors; and how PRINT shows values.

Scalars are floats, vectors (3,) arrays, rotations (3, 3), frames and transes (4, 4), AML
aggregates tuples, all SI. PRINT shows them in the CLI's convention: millimetres, degrees,
seconds, newtons (and the SI unit of anything else).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from robolang.ir import types as t
from robolang.spatial.rotation import axis_angle
from robolang.units import ANGLE, DIMENSIONLESS, FORCE, LENGTH, TIME, TORQUE, Dim

Value = Any


class ArrayValue:
    """An AL array: bounds per index (inclusive) and the elements."""

    def __init__(self, name: str, bounds: tuple[tuple[int, int], ...], fill: Value) -> None:
        self.name = name
        self.bounds = bounds
        self.items: dict[tuple[int, ...], Value] = {}
        self.fill = fill

    def _check(self, index: tuple[int, ...]) -> str | None:
        for k, (lo, hi) in zip(index, self.bounds, strict=True):
            if not lo <= k <= hi:
                shape = ",".join(f"{a}:{b}" for a, b in self.bounds)
                return f"index {k} is outside {self.name}[{shape}]"
        return None

    def get(self, index: tuple[int, ...]) -> Value:
        """The element at ``index``; raises ``IndexError`` (message) outside the bounds."""
        problem = self._check(index)
        if problem:
            raise IndexError(problem)
        if index not in self.items:
            if self.fill is None:
                raise KeyError(f"{self.name}[{','.join(map(str, index))}] has no value yet")
            return copy_value(self.fill)
        return self.items[index]

    def set(self, index: tuple[int, ...], value: Value) -> None:
        """Store an element; raises ``IndexError`` outside the bounds."""
        problem = self._check(index)
        if problem:
            raise IndexError(problem)
        self.items[index] = value

    def copy(self) -> ArrayValue:
        """A deep copy (arrays are passed by value)."""
        other = ArrayValue(self.name, self.bounds, self.fill)
        other.items = {k: copy_value(v) for k, v in self.items.items()}
        return other


@dataclass(frozen=True, slots=True)
class Slot:
    """Where a variable (or array element) lives: an activation's store and the uid (+ index)."""

    store: dict[int, Value] = field(compare=False, hash=False)
    uid: int
    name: str
    index: tuple[int, ...] = ()
    store_id: int = 0

    @property
    def key(self) -> tuple[int, int, tuple[int, ...]]:
        """Identity of the place (used by the affixment tree and events)."""
        return (self.store_id, self.uid, self.index)

    @property
    def label(self) -> str:
        """The name as the program writes it."""
        return f"{self.name}[{','.join(map(str, self.index))}]" if self.index else self.name


@dataclass(frozen=True, slots=True)
class Ref:
    """A REFERENCE parameter: the caller's slot."""

    slot: Slot


@dataclass(slots=True)
class MonitorValue:
    """An AML monitor: sensors, trip type (1 outside the range, 0 inside), range, and its state."""

    sensors: tuple[str, ...]
    kind: int
    low: float
    high: float
    tripped: bool = False

    def trips(self, reading: float) -> bool:
        """Whether a reading (in the sensor's AML unit) trips it."""
        inside = self.low <= reading <= self.high
        return not inside if self.kind == 1 else inside


def copy_value(v: Value) -> Value:
    """A copy safe to store (numpy arrays and AL arrays are mutable)."""
    if isinstance(v, np.ndarray):
        return v.copy()
    if isinstance(v, ArrayValue):
        return v.copy()
    return v


def initial_value(ty: t.Type) -> Value:
    """What a declared variable holds before its first assignment (None: no value yet)."""
    if isinstance(ty, t.EventType):
        return 0
    return None


def _num(x: float) -> str:
    if abs(x) < 5e-10:
        x = 0.0
    text = f"{x:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


_SHOWN: dict[Dim, tuple[float, str]] = {
    LENGTH: (1000.0, " mm"),
    ANGLE: (180.0 / math.pi, "°"),
    TIME: (1.0, " s"),
    FORCE: (1.0, " N"),
    TORQUE: (1.0, " N·m"),
    DIMENSIONLESS: (1.0, ""),
}


def _unit(dim: Dim | None) -> tuple[float, str]:
    if dim is None:
        return 1.0, ""
    shown = _SHOWN.get(dim)
    if shown is not None:
        return shown
    return 1.0, f" ({dim.name}, SI units)"


def format_value(v: Value, ty: t.Type | None = None) -> str:
    """How PRINT shows a value of type ``ty`` (mm, degrees, s, N; see the module doc)."""
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return "TRUE" if v else "FALSE"
    if isinstance(v, tuple):
        return "<" + ", ".join(format_value(x) for x in v) + ">"
    if isinstance(v, MonitorValue):
        return f"MONITOR(<{', '.join(v.sensors)}>, {v.kind}, {_num(v.low)}, {_num(v.high)})"
    if isinstance(v, ArrayValue):
        return f"{v.name}[{','.join(f'{a}:{b}' for a, b in v.bounds)}]"
    if isinstance(v, int | float):
        scale, unit = _unit(ty.dim if isinstance(ty, t.ScalarType) else DIMENSIONLESS)
        return _num(float(v) * scale) + unit
    a = np.asarray(v, dtype=float)
    if a.shape == (3,):
        scale, unit = _unit(ty.dim if isinstance(ty, t.VectorType) else DIMENSIONLESS)
        return "(" + ", ".join(_num(x * scale) for x in a) + ")" + unit
    if a.shape == (3, 3):
        return _rot_text(a)
    if a.shape == (4, 4):
        kind = "TRANS" if isinstance(ty, t.TransType) else "FRAME"
        p = ", ".join(_num(x * 1000.0) for x in a[:3, 3])
        return f"{kind}({_rot_text(a[:3, :3])}, ({p}) mm)"
    return repr(v)


def _rot_text(r: np.ndarray) -> str:
    axis, angle = axis_angle(r)
    if angle < 1e-9:
        return "nilrot"
    return f"ROT(({', '.join(_num(x) for x in axis)}), {_num(math.degrees(angle))}°)"
