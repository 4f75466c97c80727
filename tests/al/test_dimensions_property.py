"""Property: the checker's dimension of a product/quotient of units is what robolang.units computes."""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import given, strategies as st

from robolang.al import check_text
from robolang.ir import nodes as ir, types as t
from robolang.units import DIMENSIONLESS, Dim, unit

UNIT_NAMES = (
    "inches",
    "pulgadas",
    "mm",
    "feet",
    "seconds",
    "segundos",
    "minutes",
    "ounces",
    "onzas",
    "lbs",
    "deg",
    "grad",
    "rad",
    "kg",
    "newtons",
)


@dataclass(frozen=True)
class Expr:
    text: str
    dim: Dim


leaves = st.one_of(
    st.sampled_from(UNIT_NAMES).map(lambda name: Expr(name, unit(name).dim)),
    st.integers(1, 99).map(lambda k: Expr(str(k), DIMENSIONLESS)),
    st.floats(0.5, 50, allow_nan=False).map(lambda x: Expr(f"{x:.3f}", DIMENSIONLESS)),
)


@st.composite
def exprs(draw: st.DrawFn) -> Expr:
    """A product/quotient over 1 to 8 leaves: adjacent items are joined at random until one is left."""
    items: list[Expr] = draw(st.lists(leaves, min_size=1, max_size=8))
    while len(items) > 1:
        i = draw(st.integers(0, len(items) - 2))
        a, b = items[i], items[i + 1]
        op = draw(st.sampled_from("*/"))
        items[i : i + 2] = [Expr(f"({a.text} {op} {b.text})", a.dim * b.dim if op == "*" else a.dim / b.dim)]
    return items[0]


def _value_type(text: str) -> t.Type:
    checked = check_text(f"result__ ← {text}")
    assert checked.ok and not checked.diagnostics, [d.message for d in checked.diagnostics]
    assert checked.program is not None
    [assign] = [s for s in checked.program.body if isinstance(s, ir.Assign)]
    return assign.value.type


@given(exprs())
def test_scalar_dimension_matches_the_units_module(e: Expr) -> None:
    assert _value_type(e.text) == t.ScalarType(e.dim)


@given(exprs())
def test_unparenthesised_left_to_right_products(e: Expr) -> None:
    # The same leaves written without parentheses group left to right: a * b / c = (a * b) / c.
    flat = e.text.replace("(", "").replace(")", "")
    tokens = flat.split()
    dim = unit(tokens[0]).dim if tokens[0] in UNIT_NAMES else DIMENSIONLESS
    for op, leaf in zip(tokens[1::2], tokens[2::2], strict=True):
        d = unit(leaf).dim if leaf in UNIT_NAMES else DIMENSIONLESS
        dim = dim * d if op == "*" else dim / d
    assert _value_type(flat) == t.ScalarType(dim)


@given(exprs(), exprs(), st.sampled_from("+-"))
def test_adding_different_dimensions_is_E301(a: Expr, b: Expr, op: str) -> None:
    checked = check_text(f"result__ ← {a.text} {op} {b.text}")
    if a.dim == b.dim:
        assert checked.ok and not checked.diagnostics
    else:
        [d] = checked.diagnostics
        assert d.code == "E301" and d.is_error and not checked.ok
        assert d.message.startswith("cannot add " if op == "+" else "cannot subtract ")


@given(exprs(), exprs())
def test_comparing_different_dimensions_is_E301(a: Expr, b: Expr) -> None:
    codes = [d.code for d in check_text(f"result__ ← {a.text} < {b.text}").diagnostics]
    assert codes == ([] if a.dim == b.dim else ["E301"])
