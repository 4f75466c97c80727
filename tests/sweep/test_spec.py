"""--vary and --set specs: ranges, lists and distributions in the user's units, and their mistakes."""

from __future__ import annotations

import pytest

from robolang import units
from robolang.sweep.spec import SpecError, draw, parse_spec, parse_value, split_assignment


@pytest.mark.parametrize(
    ("text", "unit", "shown"),
    [
        ("-3mm:3mm:1mm", "mm", [-3, -2, -1, 0, 1, 2, 3]),
        ("-3:3:1.5mm", "mm", [-3, -1.5, 0, 1.5, 3]),  # a bare number takes the spec's unit
        ("0:0.3mm:0.1mm", "mm", [0, 0.1, 0.2, 0.3]),  # no 0.30000000000000004
        ("3mm:-3mm:-2mm", "mm", [3, 1, -1, -3]),
        ("0:1in:0.4in", "in", [0, 0.4, 0.8]),  # TO is not reached: not included
        ("0.3,0.6,1.0", "", [0.3, 0.6, 1.0]),
        ("20g, 30g,40", "g", [20, 30, 40]),
        ("−1mm:1mm:1mm", "mm", [-1, 0, 1]),  # the Unicode minus
        ("1N/mm,2N/mm", "N/mm", [1, 2]),
    ],
)
def test_grids_list_their_values_in_the_written_unit(text: str, unit: str, shown: list[float]) -> None:
    spec = parse_spec("x", text)
    assert spec.kind == "grid" and spec.unit == unit
    assert [spec.shown(v) for v in spec.values] == shown


def test_values_are_si_with_the_units_dimension() -> None:
    spec = parse_spec("bloque.at.x", "-1in:1in:1in")
    assert spec.values == pytest.approx((-0.0254, 0.0, 0.0254), abs=1e-15)
    assert spec.dim == units.LENGTH and spec.column == "bloque.at.x [in]"
    assert parse_spec("f", "10oz").values == pytest.approx((10 * units.OUNCE_FORCE,))
    assert parse_spec("k", "20N/mm").values == (20000.0,)
    assert parse_spec("friction", "0.3,0.6").dim == units.DIMENSIONLESS


def test_distributions_keep_their_parameters_in_si() -> None:
    normal = parse_spec("x", "normal(0, 1mm)")
    assert (normal.kind, normal.params, normal.unit, normal.sampled) == ("normal", (0.0, 0.001), "mm", True)
    uniform = parse_spec("m", "uniform(20g, 40g)")
    assert uniform.params == pytest.approx((0.02, 0.04)) and uniform.dim == units.MASS


def test_draws_depend_only_on_the_seed_and_the_variable() -> None:
    spec = parse_spec("x", "normal(0, 1mm)")
    a = draw(spec, 50, 7, 0)
    assert a == draw(spec, 50, 7, 0) and len(a) == 50
    assert a != draw(spec, 50, 8, 0) and a != draw(spec, 50, 7, 1)
    assert draw(spec, 20, 7, 0) == a[:20]  # more samples extend, not reshuffle
    lo, hi = parse_spec("y", "uniform(1mm, 2mm)").params
    assert all(lo <= v < hi for v in draw(parse_spec("y", "uniform(1mm, 2mm)"), 200, 0, 3))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("1mm:2mm:0", "--vary x=1mm:2mm:0: the STEP is zero"),
        ("1mm:2mm:-1mm", "--vary x=1mm:2mm:-1mm: a STEP of -1 never goes from 1 to 2"),
        ("1mm:2s:1mm", "--vary x=1mm:2s:1mm: mm (length) and s (time) do not measure the same thing"),
        ("abc", "--vary x=abc: 'abc' is not a number with an optional unit (e.g. -3mm)"),
        ("1 furlong", "--vary x=1 furlong: unknown unit 'furlong'"),
        ("3 milimetros,4 mn", "--vary x=3 milimetros,4 mn: unknown unit 'mn' (did you mean min, n, m?)"),
        ("normal(0)", "--vary x=normal(0): write normal(MEAN, SD)"),
        ("normal(0, -1mm)", "--vary x=normal(0, -1mm): the standard deviation must be positive"),
        ("uniform(2, 1)", "--vary x=uniform(2, 1): uniform(LOW, HIGH) needs LOW < HIGH"),
        ("1,,2", "--vary x=1,,2: an empty value in the list (write A,B,C)"),
        ("1,2,1", "--vary x=1,2,1: a value is listed twice"),
        ("1:2", "--vary x=1:2: a range is FROM:TO:STEP (e.g. -3mm:3mm:1mm)"),
        ("0:1km:1um", "--vary x=0:1km:1um: unknown unit 'km' (did you mean m?)"),
        ("0:1000m:0.0001mm", "--vary x=0:1000m:0.0001mm: 10000000001 values; a sweep has at most 1000000"),
        ("inf", "--vary x=inf: 'inf' is not a number with an optional unit (e.g. -3mm)"),
    ],
)
def test_bad_specs_say_what_is_wrong(text: str, message: str) -> None:
    with pytest.raises(SpecError) as caught:
        parse_spec("x", text)
    assert str(caught.value) == message
    assert caught.value.exit_code == 2


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("bloque.at.x", "--vary 'bloque.at.x': write NAME=VALUES (e.g. --vary bloque.at.x=-3mm:3mm:1mm)"),
        ("=1mm", "--vary '=1mm': write NAME=VALUES (e.g. --vary bloque.at.x=-3mm:3mm:1mm)"),
        ("bloque..x=1mm", "--vary 'bloque..x=1mm': 'bloque..x' is not a name or a dotted path (bloque.at.x)"),
    ],
)
def test_an_assignment_needs_a_name_and_values(text: str, message: str) -> None:
    with pytest.raises(SpecError) as caught:
        split_assignment(text, "--vary")
    assert str(caught.value) == message


def test_set_takes_one_value() -> None:
    assert parse_value("empuje", "10oz", "--set empuje=10oz").values == pytest.approx(
        (units.OUNCE_FORCE * 10,)
    )
    with pytest.raises(SpecError, match="--set takes one value"):
        parse_value("empuje", "1oz,2oz", "--set empuje=1oz,2oz")
