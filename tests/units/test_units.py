import math
from fractions import Fraction

import pytest
from hypothesis import given, strategies as st

from robolang.units import (
    ANGLE,
    DIMENSIONLESS,
    FORCE,
    LENGTH,
    TIME,
    TORQUE,
    VELOCITY,
    Dim,
    DimensionError,
    Quantity,
    UnknownUnitError,
    unit,
)

exps = st.integers(-3, 3).map(Fraction)
dims = st.builds(Dim, exps, exps, exps, exps)


@pytest.mark.parametrize(("name", "si", "dim"), [
    ("mm", 1e-3, LENGTH), ("cm", 1e-2, LENGTH), ("m", 1.0, LENGTH),
    ("inches", 0.0254, LENGTH), ("inch", 0.0254, LENGTH), ("in", 0.0254, LENGTH),
    ("pulgadas", 0.0254, LENGTH), ("pulgada", 0.0254, LENGTH), ("feet", 0.3048, LENGTH),
    ("deg", math.pi / 180, ANGLE), ("degrees", math.pi / 180, ANGLE),
    ("grad", math.pi / 180, ANGLE), ("grados", math.pi / 180, ANGLE), ("rad", 1.0, ANGLE),
    ("s", 1.0, TIME), ("sec", 1.0, TIME), ("seconds", 1.0, TIME), ("segundos", 1.0, TIME),
    ("ms", 1e-3, TIME),
    ("ounces", 0.27801385095378125, FORCE), ("oz", 0.27801385095378125, FORCE),
    ("onzas", 0.27801385095378125, FORCE), ("lbs", 4.4482216152605, FORCE),
    ("pounds", 4.4482216152605, FORCE), ("libras", 4.4482216152605, FORCE),
    ("N", 1.0, FORCE), ("kg", 1.0, Dim(mass=Fraction(1))), ("g", 1e-3, Dim(mass=Fraction(1))),
])
def test_unit_table(name: str, si: float, dim: Dim) -> None:
    u = unit(name)
    assert math.isclose(u.scale, si, rel_tol=1e-12)
    assert u.dim == dim


def test_case_insensitive() -> None:
    assert unit("PULGADAS") == unit("pulgadas").__class__("PULGADAS", 0.0254, LENGTH)
    assert unit("Segundos").dim == TIME


def test_derived_units() -> None:
    assert unit("inches/second").dim == VELOCITY
    assert math.isclose(unit("inches/second").scale, 0.0254)
    assert unit("ounce*inch").dim == TORQUE
    assert math.isclose(unit("ounce*inch").scale, 0.27801385095378125 * 0.0254)
    assert unit("m/s^2").dim == LENGTH / TIME**2
    assert unit("deg/s").dim == ANGLE / TIME
    assert unit("in_lbs").dim == TORQUE


def test_ten_ounces_is_the_seed_threshold() -> None:
    assert math.isclose(Quantity.of(10, "onzas").si, 2.7801385095378125)
    assert math.isclose(Quantity.of(2.5, "pulgadas").to("mm"), 63.5)


def test_errors_name_both_dimensions() -> None:
    with pytest.raises(DimensionError, match="expected angle, got length"):
        Quantity.of(1, "mm").to("deg")
    with pytest.raises(DimensionError, match="expected length, got angle"):
        Quantity.of(1, "mm") + Quantity.of(1, "deg")


def test_unknown_unit_suggests() -> None:
    with pytest.raises(UnknownUnitError, match="did you mean pulgadas"):
        unit("pulgads")
    with pytest.raises(ValueError, match="malformed"):
        unit("inch//s")


def test_dimension_names() -> None:
    assert FORCE.name == "force"
    assert (LENGTH / TIME**3).name == "length·time^-3"


@given(dims, dims)
def test_mul_commutes(a: Dim, b: Dim) -> None:
    assert a * b == b * a


@given(dims, dims)
def test_div_then_mul(a: Dim, b: Dim) -> None:
    assert (a / b) * b == a


@given(dims)
def test_pow_zero_and_sqrt(a: Dim) -> None:
    assert a**0 == DIMENSIONLESS
    assert (a * a).sqrt() == a
