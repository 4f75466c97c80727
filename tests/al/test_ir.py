"""Every IR class that AL produces comes out of the checker and is printed by format_program."""

from __future__ import annotations

import re

from robolang.ir import nodes as ir, types as t
from robolang.ir.format import expr_text, format_program
from robolang.units import LENGTH
from tests.al.util import check_ok, ir_classes, walk

EVERYTHING = """BEGIN "everything"
  FRAME f; SCALAR ARRAY a[1:3]; EVENT e;
  SCALAR PROCEDURE sq(SCALAR q); RETURN(q*q);
  PROCEDURE one(REFERENCE SCALAR r); r ← 1;
  f ← bpark;
  a[1] ← sq(2);
  one(a[2]);
  IF a[1] > 1 THEN PRINT("big") ELSE PROMPT("small");
  WHILE a[1] < 3 DO a[1] ← a[1] + 1;
  DO a[2] ← a[2] + 1 UNTIL a[2] > 3;
  FOR i ← 1 STEP 1 UNTIL 3 DO a[3] ← i;
  CASE 1 OF BEGIN PRINT("zero"); [1] PRINT("one") END;
  COBEGIN SIGNAL e; WAIT e COEND;
  OPEN bhand TO 2*inches; CENTER barm; STOP barm;
  AFFIX f TO barm RIGIDLY; UNFIX f FROM barm;
  m: DEFER ON FORCE(zhat) > 10*ounces DO STOP;
  ENABLE m; DISABLE m;
  PAUSE 1*seconds;
  MOVE barm TO ⊗ - 1*zhat*inches VIA bpark WHERE DURATION = 1*seconds
    WITH APPROACH = 3*zhat*inches WITH DURATION = 3*seconds WITH FORCE(zhat) = -10*ounces
    ON FORCE(zhat) > 20*ounces DO ABORT("crash");
  ABORT("done")
END "everything"
"""


def test_every_ir_class_is_produced_by_the_checker() -> None:
    program = check_ok(EVERYTHING)
    seen = {type(x) for x in walk(program)}
    # JointTarget and the AML-only nodes come from the AML front end (tests/aml).
    aml_only = {ir.JointTarget, ir.Aggregate, ir.Conditional, ir.MotionProfile, ir.Effect}
    assert seen == ir_classes() - aml_only


def test_the_ir_class_list_is_not_empty() -> None:
    names = {c.__name__ for c in ir_classes()}
    assert {"Program", "Move", "Apply", "JointTarget", "Procedure", "Param", "CaseArm"} <= names
    assert len(names) >= 40


def test_format_program_prints_every_statement() -> None:
    text = format_program(check_ok(EVERYTHING, strict=False))
    # declarations and calls carry the uid of their variable or procedure (name#12): drop it here
    lines = [re.sub(r"(?<=\w)#\d+", "", line.strip()) for line in text.splitlines()]
    assert lines[0] == "program (al) from <input>"
    expected = [
        "procedure sq #",
        "return mul(q, q)",
        "procedure one #",
        "assign r: dimensionless SCALAR ← 1",
        "main",
        'block "everything"',
        "declare f: FRAME",
        "declare a[1:3]: dimensionless SCALAR ARRAY[:]",
        "declare e: EVENT",
        "assign f: FRAME ← bpark",
        "assign a[1]: dimensionless SCALAR ← call sq(2)",
        "call one(a[2])",
        "if gt(a[1], 1)",
        "then",
        'print("big")',
        "else",
        'prompt("small")',
        "while lt(a[1], 3)",
        "do",
        "until gt(a[2], 3)",
        "for i ← 1 step 1 until 3",
        "case 1",
        "[0]",
        "[1]",
        "cobegin",
        "branch 1",
        "signal e",
        "branch 2",
        "wait e",
        "open bhand to mul(2, inches)",
        "center barm",
        "stop barm",
        "affix f to barm rigidly",
        "unfix f from barm",
        "monitor #",
        "enable m (#",
        "disable m (#",
        "pause mul(1, seconds)",
        "move barm",
        "to pose_sub_v(⊗, mul_vs(mul_sv(1, zhat), inches))",
        "via bpark duration mul(1, seconds)",
        "approach offset mul_vs(mul_sv(3, zhat), inches)",
        "duration exactly mul(3, seconds)",
        "force(zhat) = mul(-10, ounces)",
        'abort("crash")',
        'abort("done")',
    ]
    position = 0
    for fragment in expected:
        found = [i for i, line in enumerate(lines) if i >= position and line.startswith(fragment)]
        assert found, f"{fragment!r} not printed after line {position}:\n{text}"
        position = found[0]
    assert any(" m: deferred on gt(force(zhat), mul(10, ounces)) do" in line for line in lines)


def test_statements_are_printed_with_their_positions() -> None:
    text = format_program(check_ok("\nMOVE barm TO bpark;\n\nPRINT(1)", strict=False))
    assert "move barm  @<input>:2:1" in text
    assert "print(1)  @<input>:4:1" in text


def test_joint_target_by_hand() -> None:
    scalar = t.ScalarType(LENGTH)
    move = ir.Move(
        ir.Device("barm", "arm", t.FRAME),
        ir.JointTarget((1, 3), (ir.Const(0.5, scalar, "0.5"), ir.Const(-1.0, scalar, "-1")), relative=True),
    )
    absolute = ir.Move(
        ir.Device("barm", "arm", t.FRAME), ir.JointTarget((2,), (ir.Const(0.25, scalar, "0.25"),))
    )
    program = ir.Program("aml", (ir.MoveStmt(move), ir.MoveStmt(absolute)), files=("x.aml",))
    lines = format_program(program).splitlines()
    assert lines[0] == "program (aml) from x.aml"
    assert [line.strip() for line in lines if "joints" in line] == [
        "joints by j1=0.5, j3=-1",
        "joints to j2=0.25",
    ]


def test_expression_text() -> None:
    assert expr_text(ir.Const('say "hi"', t.STRING)) == '"say ""hi"""'
    assert expr_text(ir.Const(2.0, t.ScalarType(), "2")) == "2"
    assert expr_text(ir.Const(0.0254, t.ScalarType(LENGTH), "inches")) == "inches"
    assert expr_text(ir.CurrentLocation(t.FRAME)) == "⊗"
    assert (
        expr_text(ir.CallValue(3, "sq", (ir.Const(2.0, t.ScalarType(), "2"),), t.ScalarType()))
        == "call sq#3(2)"
    )


def test_printing_is_stable() -> None:
    program = check_ok(EVERYTHING)
    assert format_program(program) == format_program(check_ok(EVERYTHING))
    assert format_program(program).endswith("\n")
