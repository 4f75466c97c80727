"""The checker: dimension algebra, operation typing, scopes, strict mode, procedures, CASE, monitors.

Expressions are checked as the value of a fresh implicit variable (``result__ ← expr``) and the
type is read off the IR's Assign; errors are asserted on codes, messages and positions.
"""

from __future__ import annotations

import itertools
from fractions import Fraction

import pytest

from robolang.al import check_text
from robolang.ir import nodes as ir, types as t
from robolang.units import (
    ACCELERATION,
    ANGLE,
    AREA,
    DIMENSIONLESS,
    FORCE,
    FREQUENCY,
    LENGTH,
    STIFFNESS,
    TIME,
    TORQUE,
    VELOCITY,
    Dim,
)
from tests.al.util import check_ok, codes, errors_of, report, type_of, value_of, walk

S = t.ScalarType
V = t.VectorType

# ---- dimension algebra --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("expr", "ty"),
    [
        ("3*inches", S(LENGTH)),
        ("2*pulgadas + 1*mm - 3*cm", S(LENGTH)),
        ("1*feet + 2*m", S(LENGTH)),
        ("3*inches/seconds", S(VELOCITY)),
        ("9.80665*m/s^2", S(ACCELERATION)),
        ("1/seconds", S(FREQUENCY)),
        ("2*ounces*3*inches", S(TORQUE)),
        ("1*N*m + 2*in_lbs + 3*in_oz", S(TORQUE)),
        ("10*ounces/(2*inches)", S(STIFFNESS)),
        ("(2*inches)^2", S(AREA)),
        ("(2*inches)↑2 / (1*mm)", S(LENGTH)),
        ("(4*inches)^0.5", S(Dim(length=Fraction(1, 2)))),
        ("(2*seconds)^-1", S(FREQUENCY)),
        ("SQRT(4*inches*inches)", S(LENGTH)),
        ("SQRT(9)", S(DIMENSIONLESS)),
        ("1.5*lbs + 4*ounces + 1*onzas + 2*libras", S(FORCE)),
        ("1*minutes + 3*seconds + 5*segundos + 20*ms", S(TIME)),
        ("30*grad + 1*rad + 2*degrees", S(ANGLE)),
        ("5*kg/(2*g)", S(DIMENSIONLESS)),
        ("SIN(30*deg)", S(DIMENSIONLESS)),
        ("COS(1*rad) + TAN(10*grad)", S(DIMENSIONLESS)),
        ("ASIN(0.5) + ACOS(0.5)", S(ANGLE)),
        ("ATAN2(3*inches, 4*inches)", S(ANGLE)),
        ("ATAN2(1, 0)", S(ANGLE)),
        ("ABS(-3*seconds)", S(TIME)),
        ("MIN(1*inches, 2*mm, 3*cm)", S(LENGTH)),
        ("MAX(2, 3)", S(DIMENSIONLESS)),
        ("MAX(0, 2*seconds)", S(TIME)),
        ("INT(2.5) + EXP(1) + LOG(2)", S(DIMENSIONLESS)),
        ("|-2*inches|", S(LENGTH)),
        ("-(3*inches)", S(LENGTH)),
        ("2*inches < 3*inches", S(DIMENSIONLESS)),
        ("2*inches ≤ 3*mm AND 1*deg ≠ 2*deg", S(DIMENSIONLESS)),
        ("NOT (1 < 2) OR TRUE", S(DIMENSIONLESS)),
        ("bhand", S(LENGTH)),
        ("bhand < 0.5*inches", S(DIMENSIONLESS)),
        ("0", S(None)),
        ("0*inches", S(LENGTH)),
        ("0 + 2*inches", S(LENGTH)),
        ("2*inches - 0", S(LENGTH)),
        ("pi", S(DIMENSIONLESS)),
        ("TRUE", S(DIMENSIONLESS)),
        ("SPEED_FACTOR", S(DIMENSIONLESS)),
        ("FORCE(zhat)", S(FORCE)),
        ("TORQUE(xhat) / (1*inches)", S(FORCE)),
        ("FORCE(Z) > 10*ounces", S(DIMENSIONLESS)),
    ],
)
def test_scalar_dimensions(expr: str, ty: t.Type) -> None:
    assert type_of(expr) == ty


@pytest.mark.parametrize(
    ("expr", "ty"),
    [
        ("VECTOR(1, 2, 3)", V(DIMENSIONLESS)),
        ("VECTOR(1, 2, 3)*inches", V(LENGTH)),
        ("inches*VECTOR(1, 2, 3)", V(LENGTH)),
        ("VECTOR(1*inches, 0, 2*mm)", V(LENGTH)),
        ("VECTOR(0, 0, 0)", V(None)),
        ("3*zhat*inches", V(LENGTH)),
        ("2*Z*inches/seconds", V(VELOCITY)),
        ("Z", V(DIMENSIONLESS)),
        ("xhat + yhat + X + Y", V(DIMENSIONLESS)),
        ("-Z", V(DIMENSIONLESS)),
        ("nilvect", V(None)),
        ("nilvect + 2*Z*inches", V(LENGTH)),
        ("VECTOR(1, 2, 3)*inches / (2*seconds)", V(VELOCITY)),
        ("Z * X", V(DIMENSIONLESS)),
        ("(VECTOR(1, 2, 3)*inches) * (VECTOR(1, 0, 0)*ounces)", V(TORQUE)),
        ("VECTOR(1, 2, 3)*inches . VECTOR(0, 0, 1)*ounces", S(TORQUE)),
        ("Z . X", S(DIMENSIONLESS)),
        ("|VECTOR(3, 4, 0)*inches|", S(LENGTH)),
        ("XCOMP(VECTOR(1, 2, 3)*inches) + YCOMP(Z*mm) + ZCOMP(X*cm)", S(LENGTH)),
        ("UNIT(VECTOR(1, 2, 3)*inches)", V(DIMENSIONLESS)),
        ("Z = X", S(DIMENSIONLESS)),
        ("3*Z*inches <> nilvect", S(DIMENSIONLESS)),
    ],
)
def test_vector_dimensions(expr: str, ty: t.Type) -> None:
    assert type_of(expr) == ty


@pytest.mark.parametrize(
    ("expr", "ty", "fn"),
    [
        ("bpark", t.FRAME, None),
        ("barm", t.FRAME, None),
        ("station", t.FRAME, None),
        ("niltrans", t.TRANS, None),
        ("nilrot", t.ROT, None),
        ("ROT(Z, 90*deg)", t.ROT, "rot"),
        ("ROT(VECTOR(1, 1, 0), 1*rad)", t.ROT, "rot"),
        ("FRAME(nilrot, VECTOR(1, 2, 3)*inches)", t.FRAME, "frame"),
        ("FRAME(ROT(X, 180*deg), nilvect)", t.FRAME, "frame"),
        ("TRANS(nilrot, 2*Z*mm)", t.TRANS, "trans"),
        ("POS(bpark)", V(LENGTH), "pos"),
        ("POS(niltrans)", V(LENGTH), "pos"),
        ("ORIENT(bpark)", t.ROT, "orient"),
        ("AXIS(ROT(X, 30*deg))", V(DIMENSIONLESS), "rot_axis"),
        ("ANGLE(ROT(X, 30*deg))", S(ANGLE), "rot_angle"),
        ("|ROT(X, 30*deg)|", S(ANGLE), "rot_angle"),
        ("INV(bpark)", t.TRANS, "pose_inv"),
        ("INV(niltrans)", t.TRANS, "pose_inv"),
        ("INV(nilrot)", t.ROT, "rot_inv"),
        ("bpark * niltrans", t.FRAME, "pose_mul_pose"),
        ("niltrans * bpark", t.FRAME, "pose_mul_pose"),
        ("niltrans * niltrans", t.TRANS, "pose_mul_pose"),
        ("bpark → ypark", t.TRANS, "arrow"),
        ("bpark -> niltrans", t.TRANS, "arrow"),
        ("nilrot * ROT(Z, 1*deg)", t.ROT, "rot_mul_rot"),
        ("nilrot * (3*Z*inches)", V(LENGTH), "rot_mul_v"),
        ("ROT(Z, 1*deg) * X", V(DIMENSIONLESS), "rot_mul_v"),
        ("bpark * (VECTOR(1, 2, 3)*inches)", V(LENGTH), "pose_mul_v"),
        ("bpark + VECTOR(1, 2, 3)*inches", t.FRAME, "pose_add_v"),
        ("bpark - 2*Z*inches", t.FRAME, "pose_sub_v"),
        ("VECTOR(1, 2, 3)*inches + bpark", t.FRAME, "v_add_pose"),
        ("niltrans + 2*Z*inches", t.TRANS, "pose_add_v"),
        ("bpark + nilvect", t.FRAME, "pose_add_v"),
        ("Z WRT bpark", V(DIMENSIONLESS), "v_wrt"),
        ("(3*Z*inches) WRT bpark", V(LENGTH), "v_wrt"),
        ("-3*zhat*inches WRT bpark", V(LENGTH), "v_wrt"),
        ("nilrot WRT bpark", t.ROT, "rot_wrt"),
        ("bpark WRT ypark", t.FRAME, "pose_wrt"),
    ],
)
def test_frame_trans_rot_vector_typing(expr: str, ty: t.Type, fn: str | None) -> None:
    value = value_of(expr)
    assert value.type == ty
    if fn is not None:
        assert isinstance(value, ir.Apply) and value.fn == fn


@pytest.mark.parametrize(
    ("expr", "fn"),
    [
        ("2*inches + 1*mm", "add"),
        ("2*inches - 1*mm", "sub"),
        ("2*inches * 3", "mul"),
        ("2*inches / 3", "div"),
        ("Z + X", "add_v"),
        ("Z - X", "sub_v"),
        ("2 * Z", "mul_sv"),
        ("Z * 2", "mul_vs"),
        ("Z / 2", "div_vs"),
        ("Z * X", "cross"),
        ("Z . X", "dot"),
        ("-(2*inches)", "neg"),
        ("-Z", "neg_v"),
        ("|Z|", "norm"),
        ("|-2*inches|", "abs"),
        ("1 < 2", "lt"),
        ("1 > 2", "gt"),
        ("1 ≤ 2", "le"),
        ("1 >= 2", "ge"),
        ("1 = 2", "eq"),
        ("1 # 2", "ne"),
        ("Z = X", "eq_v"),
        ("Z <> X", "ne_v"),
        ("TRUE AND FALSE", "and"),
        ("TRUE ∨ FALSE", "or"),
        ("¬TRUE", "not"),
        ("2 ^ 3", "pow"),
        ("SIN(30*deg)", "sin"),
        ("FORCE(zhat)", "force"),
        ("VECTOR(1, 2, 3)", "vector"),
    ],
)
def test_operations_resolve_to_named_ir_functions(expr: str, fn: str) -> None:
    value = value_of(expr)
    assert isinstance(value, ir.Apply) and value.fn == fn


def test_constants_units_and_literals_in_the_ir() -> None:
    assert value_of("-3") == ir.Const(-3.0, S(DIMENSIONLESS), "-3")
    assert value_of("0") == ir.Const(0.0, S(None), "0")
    inches = value_of("inches")
    assert isinstance(inches, ir.Const) and inches.value == pytest.approx(0.0254) and inches.type == S(LENGTH)
    assert value_of("pi") == ir.Const(pytest.approx(3.141592653589793), S(DIMENSIONLESS), "pi")  # type: ignore[arg-type]
    assert value_of("nilrot") == ir.Global("nilrot", t.ROT)
    assert value_of("Z") == ir.Global("zhat", V(DIMENSIONLESS))
    assert value_of("barm") == ir.Device("barm", "arm", t.FRAME)
    assert value_of("bhand") == ir.Device("bhand", "hand", S(LENGTH))


# ---- type and dimension errors ----------------------------------------------------------


@pytest.mark.parametrize(
    ("expr", "code", "message"),
    [
        ("2*inches + 3*deg", "E301", "cannot add a distance and an angle"),
        ("2*inches - 3*seconds", "E301", "cannot subtract a time from a distance"),
        ("2*inches + 3", "E301", "cannot add a distance and a plain number"),
        ("Z + 2*Z*inches", "E301", None),
        ("bpark + ypark", "E303", "cannot add a FRAME and a FRAME"),
        ("bpark + 3*inches", "E303", None),
        ("bpark + Z", "E301", "a frame moves by a distance vector, not a dimensionless vector"),
        ("bpark * (Z*deg)", "E301", None),
        ("3 WRT bpark", "E303", None),
        ("Z WRT 3", "E303", None),
        ("bpark * nilrot", "E303", None),
        ("Z + 3", "E303", None),
        ("Z . 3", "E303", None),
        ("Z < X", "E303", None),
        ("Z / X", "E303", None),
        ("Z ^ 2", "E303", None),
        ("bpark < ypark", "E303", None),
        ("2 ^ (3*inches)", "E301", "an exponent must be a plain number, not a distance"),
        ("(2*inches)^0.3", "E301", "a distance can only be raised to a constant whole or half power"),
        ("SIN(30)", "E301", "SIN takes an angle, not a plain number"),
        ("COS(30*inches)", "E301", "COS takes an angle, not a distance"),
        ("ASIN(1*deg)", "E301", "ASIN takes a plain number, not an angle"),
        ("EXP(1*seconds)", "E301", None),
        ("ATAN2(3*inches, 4*deg)", "E301", None),
        ("MAX(1*inches, 2*deg)", "E301", None),
        ("MIN(1)", "E313", None),
        ("SIN(1*deg, 2*deg)", "E313", None),
        ("ATAN2(1)", "E313", None),
        ("VECTOR(1, 2)", "E313", None),
        ("VECTOR(1, 2, 5, 3)", "E313", None),
        ("SQRT(bpark)", "E302", None),
        ("VECTOR(1*inches, 2*deg, 0)", "E301", None),
        ("VECTOR(1, 2, bpark)", "E302", None),
        ("ROT(Z, 90)", "E301", "the angle of ROT needs a unit"),
        ("ROT(Z, 90*inches)", "E302", None),
        ("ROT(3, 90*deg)", "E302", None),
        ("FRAME(nilrot, VECTOR(1, 2, 3))", "E301", None),
        ("FRAME(nilrot, VECTOR(1, 2, 3)*deg)", "E301", None),
        ("TRANS(Z, nilvect)", "E302", None),
        ("FRAME(nilrot, 3*inches)", "E302", None),
        ("POS(Z)", "E302", None),
        ("ORIENT(nilrot)", "E302", None),
        ("AXIS(bpark)", "E302", None),
        ("INV(Z)", "E302", None),
        ("UNIT(3)", "E302", None),
        ("XCOMP(3)", "E302", None),
        ("FORCE(3)", "E302", None),
        ("-bpark", "E303", "cannot negate a FRAME"),
        ("NOT bpark", "E306", "NOT needs a truth value, not a FRAME"),
        ("NOT 3*inches", "E306", None),
        ("|bpark|", "E303", None),
        ('1 + "s"', "E315", "a string can only be printed (PRINT, PROMPT, ABORT)"),
        ("2*inches < 3*deg", "E301", "cannot compare a distance with an angle"),
        ("FORCE(Z) > 3", "E301", "cannot compare a force with a plain number"),
        ("TRUE AND 3*inches", "E306", None),
        ("3*inches OR FALSE", "E306", None),
        ("SINE(3*deg)", "E202", "unknown function or procedure 'SINE'"),
        ("nosuch(3)", "E202", None),
        ("nosuch", "E202", "unknown name 'nosuch'"),
        ("nosuch[1]", "E202", None),
        ("⊗", "E410", "⊗ (the current location) only has a meaning inside a MOVE"),
    ],
)
def test_expression_errors(expr: str, code: str, message: str | None) -> None:
    [d] = errors_of(f"result__ ← {expr}")
    assert d.code == code, d
    if message is not None:
        assert d.message == message


def test_error_spans_point_at_the_operator_or_the_argument() -> None:
    [d] = errors_of("result__ ← 2*inches + 3*deg")
    assert (d.span.column, d.span.end_column) == (21, 22)
    [d] = errors_of("result__ ← SIN(30)")
    assert (d.span.column, d.span.end_column) == (16, 18)
    assert d.hint is not None and "30*deg" in d.hint
    [d] = errors_of("result__ ← ROT(Z, 90)")
    assert (d.span.column, d.span.end_column) == (19, 21)
    assert d.hint is not None and "deg" in d.hint
    [d] = errors_of("result__ ← FRAME(nilrot, VECTOR(1, 2, 3))")
    assert (d.span.column, d.span.end_column) == (26, 41)
    assert d.hint == "write VECTOR(x, y, z)*inches"


def test_messages_use_articles_and_no_bare_dimension_adjectives() -> None:
    texts = [
        "result__ ← 2*inches + 3*deg",
        "result__ ← 3*deg + 2*inches",
        "PAUSE 3",
        "OPEN bhand TO 3*deg",
        "OPEN barm",
        "CENTER bpark",
        "MOVE barm TO bpark WITH STIFFNESS = 1, 2, 3, 4",
        "ANGLE SCALAR a; a ← 3*inches",
        "FOR d ← 0*inches STEP 1*inches UNTIL 3*deg DO STOP",
        "result__ ← FORCE(Z) > 3",
    ]
    for text in texts:
        for d in check_text(text).diagnostics:
            words = d.message.split()
            for first, second in itertools.pairwise(words):
                if first == "a":
                    assert second[0].lower() not in "aeiou", d.message
                if first == "an":
                    assert second[0].lower() in "aeiou", d.message
            assert not d.message.endswith(("a dimensionless", "a angle")), d.message
            assert "needs hand" not in d.message and "needs arm" not in d.message, d.message


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("PAUSE 3", "E301"),
        ("PAUSE bpark", "E302"),
        ("OPEN bhand TO 3*deg", "E301"),
        ("CLOSE bhand TO 1", "E301"),
        ("OPEN barm", "E415"),
        ("CLOSE bpark", "E415"),
        ("CENTER bpark", "E415"),
        ("STOP bpark", "E415"),
        ("SIGNAL 3", "E311"),
        ("WAIT bpark", "E311"),
        ("IF bpark THEN STOP", "E306"),
        ("IF 3*inches THEN STOP", "E306"),
        ("WHILE 3*inches DO STOP", "E306"),
        ("DO STOP UNTIL bpark", "E306"),
        ("ON 3*inches DO STOP", "E306"),
        ("FOR i ← bpark STEP 1 UNTIL 3 DO STOP", "E309"),
        ("FOR i ← 1 STEP Z UNTIL 3 DO STOP", "E309"),
        ("FOR d ← 0*inches STEP 1*inches UNTIL 3*deg DO STOP", "E301"),
        ("CASE 2*inches OF BEGIN STOP END", "E309"),
        ("EVENT ARRAY ea[1:2]; PRINT(ea)", "E312"),
        ("EVENT e; ABORT(e)", "E312"),
        ("SIN(3*deg)", "E414"),
        ('PRINT(nosuch, "x")', "E202"),
        ("SCALAR ARRAY a[1:2*inches]", "E307"),
        ("SCALAR ARRAY a[1:3]; a[1*inches] ← 2", "E307"),
        ("SCALAR ARRAY a[1:3]; a[1, 2] ← 2", "E308"),
        ("SCALAR ARRAY a[1:3]; result__ ← a[1, 2]", "E308"),
        ("SCALAR s; s[1] ← 2", "E202"),
    ],
)
def test_statement_errors(text: str, code: str) -> None:
    assert [d.code for d in errors_of(text)] == [code]


# ---- assignments ----------------------------------------------------------------------------


def test_declared_dimension_is_enforced_with_a_note() -> None:
    [d] = errors_of("DISTANCE SCALAR d;\nd ← 3*deg")
    assert (d.code, d.span.line, d.span.column) == ("E301", 2, 1)
    assert d.message == "'d' is a distance SCALAR; the value is an angle SCALAR"
    [(note_span, note)] = d.notes
    assert (note_span.line, note_span.column, note) == (1, 17, "'d' declared here")


def test_plain_scalar_takes_its_dimension_from_the_first_assignment() -> None:
    program = check_ok("SCALAR s; s ← 3*inches; s ← s + 1*mm")
    assert [a.target.type for a in program.body if isinstance(a, ir.Assign)] == [S(LENGTH), S(LENGTH)]
    [d] = errors_of("SCALAR s; s ← 3*inches; s ← 2*deg")
    assert d.code == "E301" and "distance" in d.message and "angle" in d.message
    [d] = errors_of("VECTOR w; w ← nilvect; w ← Z*inches; w ← Z")
    assert d.code == "E301" and d.span.column == 38


def test_declaration_records_the_inferred_dimension() -> None:
    program = check_ok("SCALAR s; s ← 3*inches")
    [declare] = [x for x in program.body if isinstance(x, ir.Declare)]
    assert declare.var.type == S(LENGTH)


def test_zero_and_nilvect_take_any_dimension() -> None:
    check_ok("DISTANCE SCALAR d; TIME SCALAR tt; d ← 0; tt ← 0; d ← d + 0")
    check_ok("DISTANCE VECTOR dv; FORCE VECTOR fv; dv ← nilvect; fv ← nilvect; dv ← VECTOR(0, 0, 1)*inches")


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("ROT r; r ← bpark", "E305"),
        ("FRAME f; f ← nilrot", "E305"),
        ("FRAME f; f ← 3", "E305"),
        ("SCALAR s; s ← Z", "E305"),
        ("v1 ← 1; v1 ← bpark", "E305"),
        ("EVENT e; e ← 1", "E305"),
        ("SCALAR ARRAY a[1:2]; a ← 3", "E305"),
        ("EVENT e; v1 ← e", "E305"),
        ('v1 ← "s"', "E315"),
        ("pi ← 3", "E203"),
        ("TRUE ← 0", "E203"),
        ("nilrot ← ROT(Z, 1*deg)", "E203"),
        ("bpark ← ypark", "E203"),
        ("bhand ← 1*inches", "E204"),
        ("barm ← bpark", "E204"),
        ("PROCEDURE p; STOP; p ← 1", "E203"),
        ("m: ON TRUE DO STOP; m ← 1", "E203"),
        ("SPEED_FACTOR ← 2*inches", "E301"),
    ],
)
def test_bad_assignments(text: str, code: str) -> None:
    assert [d.code for d in errors_of(text)] == [code]


def test_assignment_messages() -> None:
    [d] = errors_of("ROT r; r ← bpark")
    assert d.message == "cannot assign a FRAME to 'r', a ROT"
    [d] = errors_of("bhand ← 1*inches")
    assert d.message == "'bhand' is a device and cannot be assigned"
    assert d.hint == "open or close it: OPEN bhand TO width"
    [d] = errors_of("barm ← bpark")
    assert d.hint == "move it: MOVE barm TO destination"
    [d] = errors_of("pi ← 3")
    assert d.message.startswith("cannot assign to 'pi': it is ")


def test_frame_and_trans_are_interchangeable_in_assignment() -> None:
    check_ok("FRAME f; TRANS tr; f ← niltrans; tr ← bpark; f ← f * tr")


def test_a_predeclared_variable_has_no_declaration_note() -> None:
    [d] = errors_of("SPEED_FACTOR ← 2*inches")
    assert all(span.line >= 1 and span.file == "<input>" for span, _ in d.notes), d.notes


def test_implicit_variable_may_hide_a_unit_or_an_axis_with_a_warning() -> None:
    # Units with short names (g, s, m, n, min …) are common variable names: hidden silently.
    checked = check_text("g ← 3; x ← 1; PRINT(g + x); pulgadas ← 2")
    assert checked.ok
    assert [(d.code, d.span.column) for d in checked.diagnostics] == [("W203", 8), ("W203", 29)]
    assert checked.program is not None
    [p] = [s for s in checked.program.body if isinstance(s, ir.Print)]
    assert isinstance(p.items[0], ir.Apply) and [type(a) for a in p.items[0].args] == [ir.Var, ir.Var]


def test_speed_factor_is_an_assignable_predeclared_variable() -> None:
    [a] = [s for s in check_ok("SPEED_FACTOR ← 0.5").body if isinstance(s, ir.Assign)]
    assert isinstance(a.target, ir.Var) and a.target.name == "SPEED_FACTOR"


def test_arrays() -> None:
    program = check_ok("DISTANCE SCALAR ARRAY a[1:3], b[0:2, 1:4]; a[1] ← 3*inches; b[0, 1] ← a[2]")
    declares = [s for s in program.body if isinstance(s, ir.Declare)]
    assert [(d.var.name, d.var.type, len(d.bounds)) for d in declares] == [
        ("a", t.ArrayType(S(LENGTH), 1), 1),
        ("b", t.ArrayType(S(LENGTH), 2), 2),
    ]
    first, second = (s for s in program.body if isinstance(s, ir.Assign))
    assert isinstance(first.target, ir.Element) and first.target.type == S(LENGTH)
    assert isinstance(second.value, ir.Element) and second.value.array.name == "a"
    [d] = errors_of("DISTANCE VECTOR ARRAY dva[1:2]; dva[1] ← Z")
    assert d.code == "E301"


# ---- scopes -----------------------------------------------------------------------------------


def test_declarations_are_hoisted_to_the_top_of_their_block() -> None:
    program = check_ok("q ← 3*inches; DISTANCE SCALAR q")
    assert [type(s) for s in program.body] == [ir.Declare, ir.Assign]
    declare, assign = program.body
    assert isinstance(declare, ir.Declare) and isinstance(assign, ir.Assign)
    assert isinstance(assign.target, ir.Var) and assign.target.uid == declare.var.uid


def test_procedures_and_labels_can_be_used_before_they_are_declared() -> None:
    program = check_ok('p(); ENABLE m; PROCEDURE p; PRINT("x"); m: DEFER ON TRUE DO STOP')
    [proc] = program.procedures
    call, enable = (s for s in program.body if isinstance(s, ir.CallProc | ir.Enable))
    assert isinstance(call, ir.CallProc) and call.proc == proc.uid
    [arm] = [s for s in program.body if isinstance(s, ir.ArmMonitor)]
    assert isinstance(enable, ir.Enable) and enable.monitor == arm.monitor.uid


def test_inner_block_declaration_shadows_the_outer_one() -> None:
    program = check_ok("SCALAR a; BEGIN FRAME a; a ← bpark END; a ← 3*inches")
    outer = next(s for s in program.body if isinstance(s, ir.Assign))
    [block] = [s for s in program.body if isinstance(s, ir.Block)]
    inner = next(s for s in block.body if isinstance(s, ir.Assign))
    assert isinstance(outer.target, ir.Var) and isinstance(inner.target, ir.Var)
    assert outer.target.uid != inner.target.uid
    assert (outer.target.type, inner.target.type) == (S(LENGTH), t.FRAME)


def test_block_variables_are_not_visible_outside() -> None:
    [d] = errors_of("BEGIN SCALAR q END;\nr1 ← q")
    assert (d.code, d.message, d.span.line) == ("E202", "unknown name 'q'", 2)


@pytest.mark.parametrize(
    ("text", "column", "first"),
    [
        ("SCALAR a; SCALAR a", 18, 8),
        ("SCALAR a, a", 11, 8),
        ("FRAME f; EVENT f", 16, 7),
        ("SCALAR p; PROCEDURE p; STOP", 21, 8),
        ("m: ON TRUE DO STOP; m: ON FALSE DO STOP", 21, 1),
        ("SCALAR ARRAY a[1:2]; ROT a", 26, 14),
    ],
)
def test_redeclaration_in_one_block(text: str, column: int, first: int) -> None:
    [d] = errors_of(text)
    assert d.code == "E209"
    assert d.span.column == column
    assert [(s.column, m) for s, m in d.notes] == [(first, "first declared here")]


def test_same_name_in_a_nested_block_is_not_a_redeclaration() -> None:
    check_ok("SCALAR a; BEGIN SCALAR a; a ← 1 END; a ← 2")


def test_implicit_variables_land_at_program_level() -> None:
    program = check_ok("BEGIN BEGIN b1 ← 2*inches END END;\nc1 ← b1")
    first = program.body[0]
    assert isinstance(first, ir.Declare) and first.var.name == "b1" and first.var.owner == 0
    assert first.var.type == S(LENGTH)
    [c1] = [a for a in program.body if isinstance(a, ir.Assign)]
    assert isinstance(c1.value, ir.Var) and c1.value.uid == first.var.uid


def test_implicit_variables_in_a_procedure_belong_to_it() -> None:
    program = check_ok("PROCEDURE p; BEGIN BEGIN q1 ← 3*inches END END; p()")
    [proc] = program.procedures
    assert isinstance(proc.body[0], ir.Declare)
    assert proc.body[0].var.name == "q1" and proc.body[0].var.owner == proc.uid
    [d] = errors_of("PROCEDURE p; q1 ← 3*inches; p(); PRINT(q1)")
    assert (d.code, d.span.column) == ("E202", 40)


def test_procedures_see_program_variables_and_their_parameters() -> None:
    program = check_ok("DISTANCE SCALAR w; PROCEDURE p(DISTANCE SCALAR h); w ← w + h; p(1*inches)")
    [proc] = program.procedures
    [assign] = [s for s in walk(proc) if isinstance(s, ir.Assign)]
    assert isinstance(assign.target, ir.Var) and assign.target.owner == 0
    assert isinstance(assign.value, ir.Apply)
    h = assign.value.args[1]
    assert isinstance(h, ir.Var) and h.owner == proc.uid and h.uid == proc.params[0].var.uid


def test_for_variable_is_implicit_and_a_scalar_of_the_bounds_dimension() -> None:
    program = check_ok("FOR d ← 0*inches STEP 1*inches UNTIL 3*inches DO PRINT(d)")
    [loop] = [s for s in program.body if isinstance(s, ir.For)]
    assert loop.var.type == S(LENGTH)
    assert isinstance(program.body[0], ir.Declare) and program.body[0].var.uid == loop.var.uid


def test_new_variable_close_to_an_existing_one_warns() -> None:
    checked = check_text("SCALAR speed; spede ← 3")
    assert checked.ok
    [d] = checked.diagnostics
    assert (d.code, d.message) == ("W202", "'spede' is a new variable; did you mean 'speed'?")


def test_an_error_in_a_first_assignment_does_not_cascade() -> None:
    # The first assignment fails; the variable should still exist (with the error type) so its
    # later uses are not reported as unknown names.
    checked = check_text("v1 ← SIN(3);\nw1 ← v1 + 1;\nPRINT(v1)")
    assert codes(checked) == ["E301"], report(checked)


def test_an_error_does_not_cascade_through_an_expression() -> None:
    checked = check_text("DISTANCE SCALAR d; d ← (nosuch + 1*inches) * 2 + 3*deg")
    assert codes(checked) == ["E202"]


# ---- did you mean -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "code", "hint"),
    [
        ("DISTANCE SCALAR width; OPEN bhand TO widht", "E202", "did you mean 'width'?"),
        ("result__ ← SINE(3*deg)", "E202", "did you mean 'sin' or 'asin'?"),
        ("PROCEDURE grasp; STOP; grsp()", "E202", "grasp"),
        ("result__ ← 3*inchs", "E202", "did you mean 'inches' or 'inch'?"),
        ("guard: ON TRUE DO STOP; ENABLE gaurd", "E210", "did you mean 'guard'?"),
        ("DISTNCE SCALAR d", "E205", "did you mean 'distance'?"),
        ("MOVE barm TO bpark WITH DURATON = 1*seconds", "E403", "did you mean 'duration'?"),
        ("MOVE barm TO bpark WITH CONFIG = lefti", "E417", "did you mean 'lefty'?"),
    ],
)
def test_did_you_mean(text: str, code: str, hint: str) -> None:
    [d] = errors_of(text)
    assert d.code == code
    assert d.hint is not None and hint in d.hint, d.hint


def test_did_you_mean_for_a_procedure_suggests_only_procedures() -> None:
    [d] = errors_of("PROCEDURE grab; STOP; grap()")
    assert d.hint == "did you mean 'grab'?"


def test_unknown_procedure_hint_does_not_suggest_assigning_it() -> None:
    [d] = errors_of("nothing_like_it()")
    assert d.code == "E202" and "assign" not in (d.hint or "")


def test_unknown_dimension_lists_the_dimension_words() -> None:
    [d] = errors_of("FOO SCALAR s")
    assert d.code == "E205" and d.message == "unknown dimension 'FOO'"
    assert d.hint is not None and d.hint.startswith("dimensions: ") and "distance" in d.hint


# ---- strict mode ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "hint"),
    [
        ("v1 ← 1", "declare it first, e.g. SCALAR v1"),
        ("d1 ← 1*inches", "declare it first, e.g. DISTANCE SCALAR d1"),
        ("f1 ← bpark", "declare it first, e.g. FRAME f1"),
        ("w1 ← Z*inches", "declare it first, e.g. DISTANCE VECTOR w1"),
        ("s1 ← 2*inches/seconds", "declare it first, e.g. VELOCITY SCALAR s1"),
        ("FOR i ← 1 STEP 1 UNTIL 2 DO STOP", "declare it first, e.g. SCALAR i"),
    ],
)
def test_strict_mode_forbids_implicit_variables(text: str, hint: str) -> None:
    [d] = errors_of(text, strict=True)
    assert d.code == "E201"
    assert d.message.endswith("is not declared (--strict forbids declaring by assignment)")
    assert d.hint == hint
    assert check_text(text).ok


def test_strict_hint_names_only_declarable_dimensions() -> None:
    [d] = errors_of("j1 ← 1*inches/seconds^3", strict=True)
    assert d.hint is not None and "·" not in d.hint and "^" not in d.hint, d.hint


def test_strict_mode_accepts_declared_variables() -> None:
    check_ok(
        "DISTANCE SCALAR d; FRAME f; SCALAR i; d ← 1*inches; f ← bpark; FOR i ← 1 STEP 1 UNTIL 2 DO STOP",
        strict=True,
    )


def test_strict_mode_does_not_let_a_variable_hide_a_unit() -> None:
    [d] = errors_of("inches ← 3", strict=True)
    assert d.code == "E203"


def test_strict_mode_reports_every_implicit_variable() -> None:
    checked = check_text("a1 ← 1;\nb1 ← 2;\nc1 ← a1 + b1", strict=True)
    assert [(d.code, d.span.line) for d in checked.diagnostics if d.code == "E201"] == [
        ("E201", 1),
        ("E201", 2),
        ("E201", 3),
    ]


# ---- every diagnostic is collected ------------------------------------------------------------


def test_all_diagnostics_are_collected_in_source_order() -> None:
    text = (
        "DISTANCE SCALAR d;\n"
        "d ← 3*deg;\n"
        "PAUSE 3;\n"
        "MOVE barm TO bpark WITH DURATON = 2*seconds;\n"
        "ABORT(nosuch);\n"
        "PRINT(1);\n"
        "RETURN\n"
    )
    checked = check_text(text)
    assert [(d.code, d.span.line) for d in checked.diagnostics] == [
        ("E301", 2),
        ("E301", 3),
        ("E403", 4),
        ("E202", 5),
        ("W401", 6),
        ("E413", 7),
    ]
    assert checked.program is None and not checked.ok


def test_warnings_alone_keep_the_program() -> None:
    checked = check_text('ABORT("x"); PRINT("never")')
    assert checked.ok and checked.program is not None
    [d] = checked.diagnostics
    assert (d.code, d.message, d.span.column) == (
        "W401",
        "unreachable: the ABORT before this ends the program",
        13,
    )


def test_only_the_first_unreachable_statement_warns() -> None:
    checked = check_text('ABORT("x"); PRINT("a"); PRINT("b"); PRINT("c")')
    assert codes(checked) == ["W401"]


# ---- procedures ------------------------------------------------------------------------------------


def test_procedure_ir() -> None:
    program = check_ok(
        "DISTANCE SCALAR PROCEDURE longer(REFERENCE DISTANCE SCALAR a; VALUE DISTANCE SCALAR b);\n"
        "BEGIN a ← a + b; RETURN(a) END;\n"
        "DISTANCE SCALAR w; w ← longer(w, 2*inches)"
    )
    [proc] = program.procedures
    assert proc.name == "longer" and proc.result == S(LENGTH)
    assert [(p.var.name, p.var.type, p.by_reference) for p in proc.params] == [
        ("a", S(LENGTH), True),
        ("b", S(LENGTH), False),
    ]
    assert all(p.var.owner == proc.uid for p in proc.params)
    [ret] = [s for s in walk(proc) if isinstance(s, ir.Return)]
    assert isinstance(ret.value, ir.Var) and ret.value.uid == proc.params[0].var.uid
    [call] = [s for s in walk(program.body) if isinstance(s, ir.CallValue)]
    assert (call.proc, call.name, call.type, len(call.args)) == (proc.uid, "longer", S(LENGTH), 2)


def test_parameter_type_carries_to_the_next_parameter() -> None:
    program = check_ok("PROCEDURE p(REFERENCE FRAME f, g; SCALAR s); STOP")
    [proc] = program.procedures
    assert [(q.var.name, q.var.type, q.by_reference) for q in proc.params] == [
        ("f", t.FRAME, True),
        ("g", t.FRAME, True),
        ("s", S(DIMENSIONLESS), False),
    ]


def test_recursion_is_allowed() -> None:
    program = check_ok(
        "SCALAR PROCEDURE f(SCALAR n); BEGIN IF n > 0 THEN RETURN(n * f(n - 1)); RETURN(1) END; r1 ← f(3)"
    )
    [proc] = program.procedures
    inner = [c for c in walk(proc) if isinstance(c, ir.CallValue)]
    assert [c.proc for c in inner] == [proc.uid]


def test_reference_parameter_needs_a_variable() -> None:
    ok = "SCALAR q; SCALAR ARRAY arr[1:2]; PROCEDURE p(REFERENCE SCALAR a); a ← 1;"
    check_ok(ok + " p(q); p(arr[1])")
    errors = errors_of(ok + " p(q + 1); p(pi); p(3)")
    assert [d.code for d in errors] == ["E314", "E314", "E314"]
    assert errors[0].message == "parameter 'a' is REFERENCE: pass a variable"


def test_wrong_arity_and_argument_types() -> None:
    [d] = errors_of("PROCEDURE p(SCALAR a; FRAME b); STOP;\np(1)")
    assert (d.code, d.message, d.span.line) == ("E313", "'p' takes 2 argument(s), got 1", 2)
    assert [(s.line, s.column, m) for s, m in d.notes] == [(1, 11, "declared here")]
    [d] = errors_of("PROCEDURE p(DISTANCE SCALAR a); STOP; p(3)")
    assert d.code == "E305"
    assert d.message == "argument 'a' of 'p' must be a distance SCALAR, not a dimensionless SCALAR"
    [d] = errors_of("PROCEDURE p(FRAME f); STOP; p(nilrot)")
    assert d.code == "E305"


@pytest.mark.parametrize(
    ("text", "code", "message"),
    [
        ("RETURN", "E413", "RETURN outside a procedure"),
        ("BEGIN RETURN(1) END", "E413", "RETURN outside a procedure"),
        ("PROCEDURE p; RETURN(3)", "E413", "'p' has no result type, so RETURN takes no value"),
        ("FRAME PROCEDURE p; RETURN", "E413", "'p' returns a FRAME: write RETURN(value)"),
        ("FRAME PROCEDURE p; RETURN(3)", "E305", None),
        ("DISTANCE SCALAR PROCEDURE f; RETURN(1*deg)", "E305", None),
        ("PROCEDURE w; STOP; result__ ← w", "E414", None),
        ("PROCEDURE w; STOP; result__ ← w() + 1", "E414", None),
        ("PROCEDURE w(SCALAR a); STOP; result__ ← w", "E313", None),
    ],
)
def test_return_and_call_errors(text: str, code: str, message: str | None) -> None:
    [d] = errors_of(text)
    assert d.code == code
    if message is not None:
        assert d.message == message


def test_typed_procedure_results() -> None:
    program = check_ok(
        "FRAME PROCEDURE above(FRAME f); RETURN(f + 2*Z*inches); SCALAR PROCEDURE k; RETURN(2);"
        " result__ ← above(bpark); r2 ← k + k"
    )
    values = {
        a.target.name: a.value
        for a in program.body
        if isinstance(a, ir.Assign) and isinstance(a.target, ir.Var)
    }
    assert values["result__"].type == t.FRAME
    assert isinstance(values["r2"], ir.Apply)
    assert [type(x) for x in values["r2"].args] == [ir.CallValue, ir.CallValue]


def test_discarding_a_result_warns() -> None:
    checked = check_text("SCALAR PROCEDURE sq(SCALAR a); RETURN(a*a); sq(2)")
    assert checked.ok
    assert [(d.code, d.message) for d in checked.diagnostics] == [
        ("W404", "the value returned by 'sq' is not used")
    ]


def test_unreachable_after_return() -> None:
    checked = check_text('PROCEDURE p; BEGIN RETURN; PRINT("x") END')
    assert checked.ok
    [d] = checked.diagnostics
    assert (d.code, d.message) == ("W401", "unreachable: the RETURN before this leaves the procedure")


# ---- CASE ------------------------------------------------------------------------------------------


def test_case_labels_count_on_from_the_last_label() -> None:
    program = check_ok(
        'CASE 2 OF BEGIN PRINT("0"); PRINT("1"); [5] PRINT("5"); PRINT("6"); [8, 9] PRINT("8");'
        ' PRINT("10"); [-1] PRINT("-1") END'
    )
    [case] = [s for s in program.body if isinstance(s, ir.Case)]
    assert [arm.labels for arm in case.arms] == [(0,), (1,), (5,), (6,), (8, 9), (10,), (-1,)]
    assert all(len(arm.body) == 1 and isinstance(arm.body[0], ir.Print) for arm in case.arms)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('CASE 1 OF BEGIN PRINT("0"); [0] PRINT("again") END', "CASE label 0 appears twice"),
        ('CASE 1 OF BEGIN [1, 1] PRINT("x") END', "CASE label 1 appears twice"),
        ("CASE 1 OF BEGIN [1.5] STOP END", "a CASE label must be an integer constant"),
        ("SCALAR n1; CASE 1 OF BEGIN [n1] STOP END", "a CASE label must be an integer constant"),
        ("CASE 1 OF BEGIN [1*inches] STOP END", "a CASE label must be an integer constant"),
    ],
)
def test_bad_case_labels(text: str, message: str) -> None:
    [d] = errors_of(text)
    assert (d.code, d.message) == ("E310", message)


def test_duplicate_case_label_points_at_the_first_arm() -> None:
    [d] = errors_of('CASE 1 OF BEGIN\n  PRINT("0");\n  PRINT("1");\n  [1] PRINT("x")\nEND')
    assert d.span.line == 4
    assert [(s.line, m) for s, m in d.notes] == [(3, "first here")]


# ---- monitors and labels -------------------------------------------------------------------------


def test_labelled_monitors_and_enable_disable() -> None:
    program = check_ok(
        "ENABLE m; m: DEFER ON FORCE(Z) > 3*oz DO STOP; ON bhand < 1*inches DO STOP; DISABLE m"
    )
    enable, labelled, plain, disable = program.body
    assert isinstance(labelled, ir.ArmMonitor) and isinstance(plain, ir.ArmMonitor)
    assert (labelled.monitor.label, labelled.monitor.deferred) == ("m", True)
    assert (plain.monitor.label, plain.monitor.deferred) == (None, False)
    assert labelled.monitor.uid != plain.monitor.uid
    assert isinstance(enable, ir.Enable) and isinstance(disable, ir.Disable)
    assert enable.monitor == disable.monitor == labelled.monitor.uid
    assert (enable.label, disable.label) == ("m", "m")
    assert isinstance(labelled.monitor.condition, ir.Apply) and labelled.monitor.condition.fn == "gt"
    assert [type(s) for s in labelled.monitor.action] == [ir.Stop]


def test_monitor_uids_are_unique_across_blocks_and_moves() -> None:
    program = check_ok(
        "a1: ON TRUE DO STOP; BEGIN a1: ON TRUE DO STOP; ON FALSE DO STOP END;"
        " MOVE barm TO bpark ON TRUE DO STOP ON FALSE DO STOP; b1: DEFER ON TRUE DO STOP; ENABLE b1"
    )
    uids = [m.uid for m in walk(program) if isinstance(m, ir.Monitor)]
    assert len(uids) == 6 and len(set(uids)) == 6


@pytest.mark.parametrize(
    ("text", "code", "message"),
    [
        ('l: PRINT("x")', "E411", "only a monitor (ON … DO …) can carry a label; 'l:' labels something else"),
        ("ON TRUE DO ;", "E412", "an ON monitor needs an action after DO"),
        ("ENABLE foo", "E210", "ENABLE names 'foo', which is not a monitor label in scope"),
        ("DISABLE foo", "E210", "DISABLE names 'foo', which is not a monitor label in scope"),
        ("BEGIN m: ON TRUE DO STOP END; ENABLE m", "E210", None),
        ("SCALAR s; ENABLE s", "E210", None),
        ("m: ON TRUE DO STOP; PRINT(m)", "E202", "'m' is a monitor label, not a value"),
        ("MOVE barm TO bpark ON TRUE DO ;", "E412", None),
    ],
)
def test_monitor_errors(text: str, code: str, message: str | None) -> None:
    [d] = errors_of(text)
    assert d.code == code
    if message is not None:
        assert d.message == message


def test_a_labelled_monitor_in_an_if_branch_is_declared_in_the_enclosing_block() -> None:
    checked = check_text("IF TRUE THEN m: DEFER ON TRUE DO STOP;\nENABLE m")
    assert checked.ok, [d.message for d in checked.diagnostics]


def test_unlabelled_deferred_monitor_warns() -> None:
    checked = check_text("DEFER ON TRUE DO STOP")
    assert checked.ok
    [d] = checked.diagnostics
    assert d.code == "W403" and d.hint == "label it: name: DEFER ON … DO …, then ENABLE name"


def test_affix_without_mode_warns_and_defaults_to_nonrigid() -> None:
    checked = check_text("FRAME f; AFFIX f TO barm")
    assert checked.ok and codes(checked) == ["W301"]
    assert checked.program is not None
    [affix] = [s for s in checked.program.body if isinstance(s, ir.Affix)]
    assert affix.rigid is False and isinstance(affix.parent, ir.Device)


def test_affixment_ir_and_errors() -> None:
    program = check_ok(
        "FRAME f, g; AFFIX f TO g AT niltrans RIGIDLY; UNFIX f FROM g; AFFIX g TO barm NONRIGIDLY"
    )
    affix, unfix, affix2 = (s for s in program.body if isinstance(s, ir.Affix | ir.Unfix))
    assert isinstance(affix, ir.Affix) and affix.rigid and affix.at == ir.Global("niltrans", t.TRANS)
    assert isinstance(unfix, ir.Unfix) and (unfix.child.name, unfix.parent.name) == ("f", "g")
    assert (
        isinstance(affix2, ir.Affix)
        and not affix2.rigid
        and affix2.parent == ir.Device("barm", "arm", t.FRAME)
    )
    assert [d.code for d in errors_of("FRAME f, g; AFFIX f TO g AT 3 RIGIDLY")] == ["E304"]
    assert [d.code for d in errors_of("FRAME f; AFFIX barm TO f RIGIDLY")] == ["E416"]
    assert [d.code for d in errors_of("FRAME f; AFFIX f TO bpark RIGIDLY")] == ["E416"]
    assert [d.code for d in errors_of("AFFIX nosuch TO barm RIGIDLY")] == ["E202"]


def test_hand_center_stop_ir() -> None:
    program = check_ok("OPEN bhand TO 2*inches; CLOSE yhand; CENTER bhand; CENTER yarm; STOP; STOP yhand")
    kinds = [(type(s).__name__, getattr(s, "op", None)) for s in program.body]
    assert kinds == [
        ("Hand", "open"),
        ("Hand", "close"),
        ("Center", None),
        ("Center", None),
        ("Stop", None),
        ("Stop", None),
    ]
    open_, close, center_b, center_y, stop_all, stop_y = program.body
    assert isinstance(open_, ir.Hand) and open_.hand.name == "bhand" and open_.width is not None
    assert isinstance(close, ir.Hand) and close.width is None
    assert isinstance(center_b, ir.Center) and center_b.arm.name == "barm"  # CENTER bhand = CENTER barm
    assert isinstance(center_y, ir.Center) and center_y.arm.name == "yarm"
    assert isinstance(stop_all, ir.Stop) and stop_all.arm is None
    assert isinstance(stop_y, ir.Stop) and stop_y.arm is not None and stop_y.arm.name == "yarm"


def test_events_and_pause() -> None:
    program = check_ok("EVENT e; EVENT ARRAY ea[1:2]; SIGNAL e; WAIT ea[2]; PAUSE 0.5*seconds")
    signal, wait, pause = (s for s in program.body if not isinstance(s, ir.Declare))
    assert isinstance(signal, ir.Signal) and signal.event.type == t.EVENT
    assert isinstance(wait, ir.Wait) and isinstance(wait.event, ir.Element) and wait.event.type == t.EVENT
    assert isinstance(pause, ir.Pause) and pause.duration.type == S(TIME)


def test_print_prompt_abort_items() -> None:
    program = check_ok('PRINT("a", 1*inches, bpark); PROMPT("go"); PROMPT; ABORT("why", 2)')
    p, q1, q2, a = program.body
    assert isinstance(p, ir.Print) and [i.type for i in p.items] == [t.STRING, S(LENGTH), t.FRAME]
    assert isinstance(q1, ir.Prompt) and q1.items == (ir.Const("go", t.STRING, ""),)
    assert isinstance(q2, ir.Prompt) and q2.items == ()
    assert isinstance(a, ir.Abort) and len(a.items) == 2


def test_dimension_declarations() -> None:
    program = check_ok("DIMENSION accel = distance/time^2; accel SCALAR a1; a1 ← 3*inches/seconds^2")
    [d] = [s for s in program.body if isinstance(s, ir.Declare)]
    assert d.var.type == S(ACCELERATION)
    assert [x.code for x in errors_of("DIMENSION distance = time")] == ["E209"]
    assert [x.code for x in errors_of("DIMENSION q = 3*time")] == ["E208"]
    assert [x.code for x in errors_of("DIMENSION q = tiem")] == ["E205"]
    assert [x.code for x in errors_of("FORCE FRAME f")] == ["E206"]


def test_dimension_declarations_are_hoisted_like_other_declarations() -> None:
    program = check_ok("accel SCALAR a1; a1 ← 1*inches/seconds^2; DIMENSION accel = distance/time^2")
    [d] = [x for x in program.body if isinstance(x, ir.Declare)]
    assert d.var.type == S(ACCELERATION)


def test_a_dimension_declared_twice_in_one_block() -> None:
    [d] = errors_of("DIMENSION q1 = distance*distance;\nDIMENSION q1 = time")
    assert (d.code, d.span.line) == ("E209", 2)


def test_a_plain_scalar_that_starts_at_zero() -> None:
    # docs: SCALAR n; n ← 0; n ← n + 1 makes n a plain number
    [d] = errors_of("SCALAR n; n ← 0; n ← n + 1; n ← 2*inches")
    assert d.code == "E301" and d.message == "'n' is a dimensionless SCALAR; the value is a distance SCALAR"


def test_a_reference_argument_fixes_the_dimension_of_a_plain_variable() -> None:
    # p stores a plain number into q, so q is a plain number from then on.
    [d] = errors_of("PROCEDURE p(REFERENCE SCALAR a); a ← 1; SCALAR q; p(q); q ← 2*inches")
    assert d.code == "E301"


@pytest.mark.parametrize(
    "text",
    [
        "SCALAR s; PRINT(s); s ← 3*inches; PRINT(s)",
        "VECTOR w; w ← nilvect; w ← Z*inches; PRINT(w)",
        "SCALAR n; n ← 0; n ← n + 1",
    ],
)
def test_a_variable_has_one_type_throughout_the_ir(text: str) -> None:
    types: dict[int, set[str]] = {}
    for x in walk(check_ok(text)):
        if isinstance(x, ir.Var):
            types.setdefault(x.uid, set()).add(str(x.type))
    assert all(len(v) == 1 for v in types.values()), types


def test_a_for_loop_over_a_frame_variable_is_one_error() -> None:
    errors = errors_of("FRAME i; FOR i ← 1 STEP 1 UNTIL 3 DO STOP")
    assert len(errors) == 1 and errors[0].code in ("E305", "E309"), [(d.code, d.message) for d in errors]


def test_branches_of_a_cobegin_are_not_unreachable_after_an_abort() -> None:
    checked = check_text('COBEGIN ABORT("x"); PRINT(1) COEND')
    assert checked.ok and not checked.diagnostics


@pytest.mark.parametrize(
    ("text", "column"),
    [
        ("SCALAR ARRAY a[1:3]; a[1] ← 2*inches; a[2] ← 3*deg", 39),
        ("VECTOR ARRAY v[1:2]; v[1] ← Z*inches; v[2] ← Z*deg", 39),
    ],
)
def test_a_plain_array_takes_the_dimension_of_its_first_element_assignment(text: str, column: int) -> None:
    # Like a plain SCALAR variable; otherwise a[1] + a[2] adds a distance and an angle unnoticed.
    [d] = errors_of(text)
    assert (d.code, d.span.column) == ("E301", column)


def test_dimension_declarations_take_half_and_negative_powers() -> None:
    program = check_ok("DIMENSION rootlen = distance^0.5; DIMENSION perlen = distance^(-1);\n"
                       "rootlen SCALAR r1; perlen SCALAR p1; r1 ← SQRT(4*inches); p1 ← 2/inches")
    declared = {s.var.name: s.var.type for s in program.body if isinstance(s, ir.Declare)}
    assert declared["r1"] == t.ScalarType(LENGTH ** Fraction(1, 2))
    assert declared["p1"] == t.ScalarType(LENGTH ** -1)


def test_a_failed_dimension_declaration_is_reported_once() -> None:
    assert codes(check_text("DIMENSION odd = distance^0.3; odd SCALAR o1;")) == ["E208"]


def test_only_source_file_may_follow_a_required_file_name() -> None:
    [d] = [d for d in check_text('REQUIRE "f.al" banana;').diagnostics if d.code == "E506"]
    assert (d.span.column, d.span.end_column) == (16, 22)
