"""Physical dimensions and unit names (English and Spanish), SI internally; knows no language.

A dimension is an exponent vector over the base quantities length, angle, time and mass.
Angle is a base dimension on purpose (unlike SI, where the radian is dimensionless): it is
what lets a checker reject ``MOVE barm TO ⊗ + 10*deg*Z`` where a distance was meant.
The bend this costs is documented where it happens: trigonometric functions take an angle
and return a plain number, and an arc length is ``radius * angle / rad``.

Every unit is a :class:`Unit` with an SI scale and a dimension. Force units follow AL: the
classic system measured force in ounces, so ``ounces``/``onzas`` and ``lbs``/``libras`` are
ounce-force and pound-force (mass units are ``kg`` and ``g``). The Spanish ``grad`` of the
seed course is the degree (``grados``), not the gradian.
"""

from __future__ import annotations

import difflib
import functools
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from fractions import Fraction

_BASES = ("length", "angle", "time", "mass")


@dataclass(frozen=True, slots=True)
class Dim:
    """A physical dimension: integer or fractional exponents of the four base quantities."""

    length: Fraction = Fraction(0)
    angle: Fraction = Fraction(0)
    time: Fraction = Fraction(0)
    mass: Fraction = Fraction(0)

    def _exponents(self) -> tuple[Fraction, Fraction, Fraction, Fraction]:
        return (self.length, self.angle, self.time, self.mass)

    @staticmethod
    def _of(values: tuple[Fraction, ...]) -> Dim:
        return Dim(*values)

    # Fraction arithmetic is slow and a checker combines the same few dimensions over and over,
    # so the three operations are memoised (Dim is immutable and hashable).
    def __mul__(self, other: Dim) -> Dim:
        return _mul(self, other)

    def __truediv__(self, other: Dim) -> Dim:
        return _div(self, other)

    def __pow__(self, n: int | Fraction) -> Dim:
        return _pow(self, Fraction(n))

    def sqrt(self) -> Dim:
        """Halve every exponent (the dimension of a square root)."""
        return self ** Fraction(1, 2)

    @property
    def is_dimensionless(self) -> bool:
        """True for a plain number."""
        return self == DIMENSIONLESS

    @property
    def name(self) -> str:
        """The dimension's name: a named one (``force``) or a formula (``length·time⁻³``)."""
        named = _DIM_NAMES.get(self)
        if named is not None:
            return named
        parts = []
        for base, exp in zip(_BASES, self._exponents(), strict=True):
            if exp == 0:
                continue
            parts.append(base if exp == 1 else f"{base}^{exp}")
        return "·".join(parts)

    def __str__(self) -> str:
        return self.name


@functools.lru_cache(maxsize=4096)
def _mul(a: Dim, b: Dim) -> Dim:
    return Dim._of(tuple(x + y for x, y in zip(a._exponents(), b._exponents(), strict=True)))


@functools.lru_cache(maxsize=4096)
def _div(a: Dim, b: Dim) -> Dim:
    return Dim._of(tuple(x - y for x, y in zip(a._exponents(), b._exponents(), strict=True)))


@functools.lru_cache(maxsize=4096)
def _pow(a: Dim, k: Fraction) -> Dim:
    return Dim._of(tuple(x * k for x in a._exponents()))


DIMENSIONLESS = Dim()
LENGTH = Dim(length=Fraction(1))
ANGLE = Dim(angle=Fraction(1))
TIME = Dim(time=Fraction(1))
MASS = Dim(mass=Fraction(1))
VELOCITY = LENGTH / TIME
ANGULAR_VELOCITY = ANGLE / TIME
ACCELERATION = LENGTH / TIME**2
ANGULAR_ACCELERATION = ANGLE / TIME**2
FORCE = MASS * LENGTH / TIME**2
TORQUE = FORCE * LENGTH
STIFFNESS = FORCE / LENGTH
ANGULAR_STIFFNESS = TORQUE / ANGLE
AREA = LENGTH**2
FREQUENCY = DIMENSIONLESS / TIME

#: Names of dimensions as AL spells its dimension words (lower case).
NAMED_DIMENSIONS: Mapping[str, Dim] = {
    "dimensionless": DIMENSIONLESS,
    "distance": LENGTH,
    "length": LENGTH,
    "angle": ANGLE,
    "time": TIME,
    "mass": MASS,
    "velocity": VELOCITY,
    "angular_velocity": ANGULAR_VELOCITY,
    "acceleration": ACCELERATION,
    "angular_acceleration": ANGULAR_ACCELERATION,
    "force": FORCE,
    "torque": TORQUE,
    "stiffness": STIFFNESS,
    "angular_stiffness": ANGULAR_STIFFNESS,
    "area": AREA,
    "frequency": FREQUENCY,
}

_DIM_NAMES: dict[Dim, str] = {
    DIMENSIONLESS: "dimensionless",
    LENGTH: "length",
    ANGLE: "angle",
    TIME: "time",
    MASS: "mass",
    VELOCITY: "velocity",
    ANGULAR_VELOCITY: "angular velocity",
    ACCELERATION: "acceleration",
    ANGULAR_ACCELERATION: "angular acceleration",
    FORCE: "force",
    TORQUE: "torque",
    STIFFNESS: "stiffness",
    ANGULAR_STIFFNESS: "angular stiffness",
    AREA: "area",
    FREQUENCY: "frequency",
}


class DimensionError(ValueError):
    """Two dimensions that had to agree do not; the message names both."""

    def __init__(self, expected: Dim, actual: Dim, context: str = "") -> None:
        self.expected = expected
        self.actual = actual
        where = f"{context}: " if context else ""
        super().__init__(f"{where}expected {expected.name}, got {actual.name}")


class UnknownUnitError(ValueError):
    """A unit name that is not in the table; the message suggests close names."""

    def __init__(self, name: str) -> None:
        self.unit_name = name
        self.suggestions = tuple(difflib.get_close_matches(name.lower(), UNITS.keys(), n=3))
        hint = f" (did you mean {', '.join(self.suggestions)}?)" if self.suggestions else ""
        super().__init__(f"unknown unit {name!r}{hint}")


@dataclass(frozen=True, slots=True)
class Unit:
    """A unit: multiply a number in this unit by ``scale`` to get SI (m, rad, s, kg, N)."""

    name: str
    scale: float
    dim: Dim

    def __mul__(self, other: Unit) -> Unit:
        return Unit(f"{self.name}*{other.name}", self.scale * other.scale, self.dim * other.dim)

    def __truediv__(self, other: Unit) -> Unit:
        return Unit(f"{self.name}/{other.name}", self.scale / other.scale, self.dim / other.dim)

    def __pow__(self, n: int) -> Unit:
        return Unit(f"{self.name}^{n}", self.scale**n, self.dim**n)

    def to_si(self, value: float) -> float:
        """Convert ``value`` in this unit to SI."""
        return value * self.scale

    def from_si(self, value: float) -> float:
        """Convert an SI ``value`` to this unit."""
        return value / self.scale


# Exact definitions: inch = 25.4 mm (1959), avoirdupois pound = 0.45359237 kg, standard gravity
# g0 = 9.80665 m/s² (3rd CGPM 1901), so 1 lbf = 4.4482216152605 N and 1 ozf = lbf / 16.
INCH = 0.0254
FOOT = 12 * INCH
G0 = 9.80665
POUND_FORCE = 0.45359237 * G0
OUNCE_FORCE = POUND_FORCE / 16

_TABLE: tuple[tuple[tuple[str, ...], float, Dim], ...] = (
    (("m", "meter", "meters", "metre", "metres", "metro", "metros"), 1.0, LENGTH),
    (("mm", "millimeter", "millimeters", "millimetre", "millimetres", "milimetro", "milimetros",
      "milímetro", "milímetros"), 1e-3, LENGTH),
    (("cm", "centimeter", "centimeters", "centimetre", "centimetres", "centimetro", "centimetros",
      "centímetro", "centímetros"), 1e-2, LENGTH),
    (("in", "inch", "inches", "pulgada", "pulgadas"), INCH, LENGTH),
    (("ft", "foot", "feet", "pie", "pies"), FOOT, LENGTH),
    (("rad", "radian", "radians", "radianes", "radián"), 1.0, ANGLE),
    (("deg", "degree", "degrees", "grad", "grado", "grados"), math.pi / 180, ANGLE),
    (("s", "sec", "secs", "second", "seconds", "seg", "segundo", "segundos"), 1.0, TIME),
    (("ms", "msec", "msecs", "millisecond", "milliseconds", "milisegundo", "milisegundos"),
     1e-3, TIME),
    (("min", "minute", "minutes", "minuto", "minutos"), 60.0, TIME),
    (("N", "newton", "newtons"), 1.0, FORCE),
    (("oz", "ozf", "ounce", "ounces", "onza", "onzas"), OUNCE_FORCE, FORCE),
    (("lb", "lbs", "lbf", "pound", "pounds", "libra", "libras"), POUND_FORCE, FORCE),
    (("kg", "kilogram", "kilograms", "kilogramo", "kilogramos"), 1.0, MASS),
    (("g", "gm", "gram", "grams", "gramo", "gramos"), 1e-3, MASS),
    (("N*m", "nm", "newton_meter", "newton_meters"), 1.0, TORQUE),
    (("in_lbs", "in_lb", "inch_pounds", "inch_pound"), INCH * POUND_FORCE, TORQUE),
    (("in_oz", "inch_ounces", "ounce_inches"), INCH * OUNCE_FORCE, TORQUE),
)

#: Every unit name (lower case) → its Unit. Look names up with :func:`unit`.
UNITS: Mapping[str, Unit] = {
    alias.lower(): Unit(names[0], scale, dim) for names, scale, dim in _TABLE for alias in names
}

# How each dimension is shown to a user of the seed's conventions (mm and degrees).
DISPLAY_UNITS: Mapping[Dim, Unit] = {
    LENGTH: UNITS["mm"],
    ANGLE: UNITS["deg"],
    TIME: UNITS["s"],
    FORCE: UNITS["n"],
    TORQUE: UNITS["n*m"],
    MASS: UNITS["kg"],
}

_TOKEN = re.compile(r"\s*([*/])?\s*([A-Za-z_áéíóúÁÉÍÓÚ]+)\s*(?:(?:\^|\*\*)\s*(-?\d+))?\s*")


def unit(name: str) -> Unit:
    """Look up a unit name or a product/quotient of names, case-insensitively.

    ``unit("pulgadas")``, ``unit("inches/second")``, ``unit("ounce*inch")`` and
    ``unit("m/s^2")`` all work. Raises :class:`UnknownUnitError` (with suggestions) for
    an unknown name and ``ValueError`` for a malformed expression.

    >>> round(unit("pulgadas").scale, 4), unit("pulgadas").dim.name
    (0.0254, 'length')
    >>> unit("ounce*inch").dim == TORQUE
    True
    """
    text = name.strip()
    if not text:
        raise ValueError("empty unit name")
    result: Unit | None = None
    pos = 0
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if match is None or match.end() == pos:
            raise ValueError(f"malformed unit expression {name!r} at position {pos + 1}")
        op, word, exponent = match.groups()
        if (result is None) != (op is None):
            raise ValueError(f"malformed unit expression {name!r} at position {pos + 1}")
        base = UNITS.get(word.lower())
        if base is None:
            raise UnknownUnitError(word)
        if exponent is not None:
            base = base ** int(exponent)
        result = base if result is None else (result / base if op == "/" else result * base)
        pos = match.end()
    assert result is not None
    return Unit(text, result.scale, result.dim)


@dataclass(frozen=True, slots=True)
class Quantity:
    """A number with a dimension, stored in SI."""

    si: float
    dim: Dim

    @staticmethod
    def of(value: float, unit_name: str) -> Quantity:
        """``Quantity.of(2.5, "pulgadas")`` is 0.0635 m."""
        u = unit(unit_name)
        return Quantity(u.to_si(value), u.dim)

    def to(self, unit_name: str) -> float:
        """The value expressed in ``unit_name``; raises DimensionError if the dimensions differ."""
        u = unit(unit_name)
        if u.dim != self.dim:
            raise DimensionError(u.dim, self.dim, f"cannot express in {unit_name}")
        return u.from_si(self.si)

    def _same(self, other: Quantity, op: str) -> None:
        if self.dim != other.dim:
            raise DimensionError(self.dim, other.dim, f"operands of '{op}' differ")

    def __add__(self, other: Quantity) -> Quantity:
        self._same(other, "+")
        return Quantity(self.si + other.si, self.dim)

    def __sub__(self, other: Quantity) -> Quantity:
        self._same(other, "-")
        return Quantity(self.si - other.si, self.dim)

    def __mul__(self, other: Quantity | float) -> Quantity:
        if isinstance(other, Quantity):
            return Quantity(self.si * other.si, self.dim * other.dim)
        return Quantity(self.si * other, self.dim)

    __rmul__ = __mul__

    def __truediv__(self, other: Quantity | float) -> Quantity:
        if isinstance(other, Quantity):
            return Quantity(self.si / other.si, self.dim / other.dim)
        return Quantity(self.si / other, self.dim)

    def __neg__(self) -> Quantity:
        return Quantity(-self.si, self.dim)

    def __str__(self) -> str:
        shown = DISPLAY_UNITS.get(self.dim)
        if shown is None:
            return f"{self.si:g} (SI, {self.dim.name})"
        return f"{shown.from_si(self.si):g} {shown.name}"
