"""Program constants (--set, --vary): the first top-level assignment takes the value, of its dimension."""

from __future__ import annotations

from pathlib import Path

import pytest

from robolang import units
from robolang.al import check_file
from robolang.ir import nodes as ir
from robolang.sweep.constants import ConstantError, resolve_constant, set_constants, top_names

PROGRAM = """BEGIN "empuje"
  FORCE SCALAR empuje;
  DISTANCE SCALAR alto;
  SCALAR veces, nunca;
  FRAME f;
  empuje ← 10*onzas;
  alto ← 2*pulgadas;
  veces ← 2;
  f ← FRAME(nilrot, VECTOR(20, 15, 5)*pulgadas);
  PRINT("empuje ", empuje, " alto ", alto, " veces ", veces);
  empuje ← empuje + 1*onzas;
  PRINT("despues ", empuje);
  IF veces > 1 THEN alto ← 3*pulgadas;
END "empuje"
"""


@pytest.fixture
def program(tmp_path: Path) -> ir.Program:
    path = tmp_path / "empuje.al"
    path.write_text(PROGRAM, encoding="utf-8")
    checked = check_file(path)
    assert checked.program is not None and not [d for d in checked.diagnostics if d.is_error]
    return checked.program


def test_the_top_level_names_are_listed_in_order(program: ir.Program) -> None:
    assert top_names(program) == ["empuje", "alto", "veces", "nunca", "f"]


def test_a_constant_has_the_variables_dimension_and_the_programs_value(program: ir.Program) -> None:
    c = resolve_constant(program, "ALTO", units.LENGTH, "--set alto=1in", "p.al")
    assert (c.name, c.dim) == ("ALTO", units.LENGTH)
    assert c.nominal == pytest.approx(2 * units.INCH)
    assert resolve_constant(program, "veces", units.DIMENSIONLESS, "--set veces=3", "p.al").nominal == 2.0


@pytest.mark.parametrize(
    ("name", "dim", "message"),
    [
        (
            "fuerza",
            units.FORCE,
            "--set x: p.al has no top-level variable of that name "
            "(its top-level names: empuje, alto, veces, nunca, f)",
        ),
        (
            "nunca",
            units.DIMENSIONLESS,
            "--set x: p.al declares it but never assigns it at its top level "
            "(its top-level names: empuje, alto, veces, nunca, f)",
        ),
        ("f", units.LENGTH, "--set x: f is a FRAME in p.al; only a SCALAR can be set"),
        ("empuje", units.LENGTH, "--set x: empuje is a force in p.al, the value is a distance"),
        ("alto", units.DIMENSIONLESS, "--set x: alto is a distance in p.al, the value is a dimensionless"),
    ],
)
def test_a_name_the_program_cannot_take_is_a_usage_error(
    program: ir.Program, name: str, dim: units.Dim, message: str
) -> None:
    with pytest.raises(ConstantError) as caught:
        resolve_constant(program, name, dim, "--set x", "p.al")
    assert str(caught.value) == message and caught.value.exit_code == 2


def _assigned(program: ir.Program, name: str) -> list[ir.Expr]:
    from robolang.sweep.constants import top_level

    return [
        s.value
        for s in top_level(program.body)
        if isinstance(s, ir.Assign) and isinstance(s.target, ir.Var) and s.target.name == name
    ]


def test_only_the_first_top_level_assignment_is_replaced(program: ir.Program) -> None:
    edited = set_constants(program, {"empuje": (1.5, units.FORCE), "alto": (0.01, units.LENGTH)})
    first, second = _assigned(edited, "empuje")
    assert isinstance(first, ir.Const) and first.value == 1.5 and first.label == "--set"
    assert not isinstance(second, ir.Const)  # empuje ← empuje + 1*onzas stays
    assert _assigned(edited, "alto")[0] == ir.Const(0.01, first.type.__class__(units.LENGTH), "--set")
    assert _assigned(program, "empuje")[0] != first  # the checked program is not changed
    with pytest.raises(ConstantError, match="has no top-level variable"):
        set_constants(program, {"nada": (1.0, units.DIMENSIONLESS)})
