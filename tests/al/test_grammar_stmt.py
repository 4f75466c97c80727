"""The statement and program rules of grammars/al.lark: every statement form, comments, layout."""

from __future__ import annotations

import pytest

from robolang.al.nodes import (
    Abort,
    Affix,
    ArrayDecl,
    ArrayItem,
    Assign,
    Binary,
    Block,
    Call,
    CallStmt,
    Case,
    CaseItem,
    Center,
    Cobegin,
    Current,
    DimensionDecl,
    Directly,
    Disable,
    DoUntil,
    Enable,
    EventDecl,
    For,
    Hand,
    Ident,
    If,
    Index,
    Labelled,
    Monitor,
    Move,
    Name,
    Number,
    OnClause,
    Param,
    Pause,
    Print,
    ProcDecl,
    Prompt,
    Require,
    Return,
    Signal,
    Stop,
    String,
    TypeSpec,
    Unary,
    Unfix,
    VarDecl,
    Via,
    ViaPoint,
    Wait,
    While,
    With,
)
from tests.al.util import parse, parse_stmt, parse_warnings, syntax_error

a, b, c, e, f, i, s, t, v = (Name(x) for x in "abcefistv")
barm, bhand, bpark = Name("barm"), Name("bhand"), Name("bpark")


def num(text: str) -> Number:
    return Number(float(text), text)


def bi(op: str, left: object, right: object) -> Binary:
    return Binary(op, left, right)  # type: ignore[arg-type]


def times(value: str, unit: str) -> Binary:
    return bi("*", num(value), Name(unit))


def ids(*names: str) -> tuple[Ident, ...]:
    return tuple(Ident(x) for x in names)


def assign(target: str, value: object) -> Assign:
    return Assign(Name(target), value)  # type: ignore[arg-type]


DECLARATIONS = [
    ("SCALAR s", VarDecl(TypeSpec("SCALAR"), ids("s"))),
    ("scalar s", VarDecl(TypeSpec("SCALAR"), ids("s"))),
    ("DISTANCE SCALAR d1, d2", VarDecl(TypeSpec("SCALAR", Ident("DISTANCE")), ids("d1", "d2"))),
    ("force VECTOR fv", VarDecl(TypeSpec("VECTOR", Ident("force")), ids("fv"))),
    ("VECTOR v", VarDecl(TypeSpec("VECTOR"), ids("v"))),
    ("ROT r", VarDecl(TypeSpec("ROT"), ids("r"))),
    ("FRAME beam, feeder, bolt_grasp", VarDecl(TypeSpec("FRAME"), ids("beam", "feeder", "bolt_grasp"))),
    ("Trans t", VarDecl(TypeSpec("TRANS"), ids("t"))),
    (
        "SCALAR ARRAY a[1:3]",
        ArrayDecl(TypeSpec("SCALAR"), (ArrayItem(Ident("a"), ((num("1"), num("3")),)),)),
    ),
    (
        "DISTANCE VECTOR ARRAY grid[0:2, 1:n + 1]",
        ArrayDecl(
            TypeSpec("VECTOR", Ident("DISTANCE")),
            (ArrayItem(Ident("grid"), ((num("0"), num("2")), (num("1"), bi("+", Name("n"), num("1"))))),),
        ),
    ),
    (
        "FRAME ARRAY fa[1:3], fb[-1:1]",
        ArrayDecl(
            TypeSpec("FRAME"),
            (
                ArrayItem(Ident("fa"), ((num("1"), num("3")),)),
                ArrayItem(Ident("fb"), ((Unary("-", num("1")), num("1")),)),
            ),
        ),
    ),
    ("EVENT e1, e2", EventDecl(ids("e1", "e2"))),
    ("EVENT ARRAY ea[1:4]", ArrayDecl(TypeSpec("EVENT"), (ArrayItem(Ident("ea"), ((num("1"), num("4")),)),))),
    (
        "DIMENSION accel = distance/time^2",
        DimensionDecl(Ident("accel"), bi("/", Name("distance"), bi("^", Name("time"), num("2")))),
    ),
    ('PROCEDURE p; PRINT("x")', ProcDecl(None, Ident("p"), (), Print((String("x"),)))),
    (
        "SCALAR PROCEDURE f(VALUE SCALAR a, b; REFERENCE FRAME c, DISTANCE SCALAR d); RETURN(a)",
        ProcDecl(
            TypeSpec("SCALAR"),
            Ident("f"),
            (
                Param("VALUE", TypeSpec("SCALAR"), Ident("a")),
                Param("VALUE", TypeSpec("SCALAR"), Ident("b")),
                Param("REFERENCE", TypeSpec("FRAME"), Ident("c")),
                Param(None, TypeSpec("SCALAR", Ident("DISTANCE")), Ident("d")),
            ),
            Return(a),
        ),
    ),
    (
        "DISTANCE SCALAR PROCEDURE half(DISTANCE SCALAR x); BEGIN RETURN(x/2) END",
        ProcDecl(
            TypeSpec("SCALAR", Ident("DISTANCE")),
            Ident("half"),
            (Param(None, TypeSpec("SCALAR", Ident("DISTANCE")), Ident("x")),),
            Block((Return(bi("/", Name("x"), num("2"))),)),
        ),
    ),
    (
        "FRAME PROCEDURE above(FRAME f, SCALAR h); RETURN(f)",
        ProcDecl(
            TypeSpec("FRAME"),
            Ident("above"),
            (Param(None, TypeSpec("FRAME"), Ident("f")), Param(None, TypeSpec("SCALAR"), Ident("h"))),
            Return(f),
        ),
    ),
    (
        "PROCEDURE untyped(q); PRINT(q)",
        ProcDecl(None, Ident("untyped"), (Param(None, TypeSpec(None), Ident("q")),), Print((Name("q"),))),
    ),
]

MOTION = [
    ("MOVE barm TO bpark", Move(barm, bpark)),
    ("move barm to bpark", Move(barm, bpark)),
    (
        "MOVE barm TO ⊗ - 1*Z*inches",
        Move(barm, bi("-", Current(), bi("*", bi("*", num("1"), Name("Z")), Name("inches")))),
    ),
    (
        "MOVE barm TO a VIA b WHERE DURATION = 1*s, c",
        Move(barm, a, (Via((ViaPoint(b, (bi("=", Name("DURATION"), times("1", "s")),)), ViaPoint(c))),)),
    ),
    (
        "MOVE barm TO a VIA b WHERE DURATION = 1*s WHERE VELOCITY = v",
        Move(
            barm,
            a,
            (
                Via(
                    (ViaPoint(b, (bi("=", Name("DURATION"), times("1", "s")), bi("=", Name("VELOCITY"), v))),)
                ),
            ),
        ),
    ),
    (
        "MOVE barm TO a WITH APPROACH = 3*Z",
        Move(barm, a, (With((bi("=", Name("APPROACH"), bi("*", num("3"), Name("Z"))),)),)),
    ),
    (
        "MOVE barm TO a WITH DURATION >= 3*s",
        Move(barm, a, (With((bi(">=", Name("DURATION"), times("3", "s")),)),)),
    ),
    (
        "MOVE barm TO a WITH FORCE_FRAME = station IN HAND",
        Move(barm, a, (With((bi("=", Name("FORCE_FRAME"), Name("station")),), Ident("HAND")),)),
    ),
    (
        "MOVE barm TO a WITH FORCE(Z) = -10*oz",
        Move(
            barm,
            a,
            (With((bi("=", Call("FORCE", (Name("Z"),)), bi("*", Unary("-", num("10")), Name("oz"))),)),),
        ),
    ),
    (
        "MOVE barm TO a WITH STIFFNESS = 1, 2, 3",
        Move(barm, a, (With((bi("=", Name("STIFFNESS"), num("1")), num("2"), num("3"))),)),
    ),
    ("MOVE barm TO a WITH STRAIGHT", Move(barm, a, (With((Name("STRAIGHT"),)),))),
    ("MOVE barm TO a DIRECTLY", Move(barm, a, (Directly(),))),
    (
        "MOVE barm TO a ON FORCE(Z) > 3*oz DO STOP",
        Move(barm, a, (OnClause(bi(">", Call("FORCE", (Name("Z"),)), times("3", "oz")), Stop()),)),
    ),
    (
        'MOVE yarm TO a VIA b DIRECTLY WITH DURATION = 2*s ON c DO ABORT("x") WITH SPEED_FACTOR = 2',
        Move(
            Name("yarm"),
            a,
            (
                Via((ViaPoint(b),)),
                Directly(),
                With((bi("=", Name("DURATION"), times("2", "s")),)),
                OnClause(c, Abort((String("x"),))),
                With((bi("=", Name("SPEED_FACTOR"), num("2")),)),
            ),
        ),
    ),
    ("OPEN bhand TO 2*inches", Hand("OPEN", bhand, times("2", "inches"))),
    ("open bhand", Hand("OPEN", bhand)),
    ("CLOSE yhand TO 0", Hand("CLOSE", Name("yhand"), num("0"))),
    ("CLOSE bhand", Hand("CLOSE", bhand)),
    ("CENTER barm", Center(barm)),
    ("AFFIX a TO b", Affix(a, b)),
    ("AFFIX a TO b AT t RIGIDLY", Affix(a, b, t, "RIGIDLY")),
    ("affix a to barm nonrigidly", Affix(a, barm, None, "NONRIGIDLY")),
    ("AFFIX a TO b AT t", Affix(a, b, t)),
    ("UNFIX a FROM b", Unfix(a, b)),
    ("STOP", Stop()),
    ("STOP barm", Stop(barm)),
]

CONTROL = [
    ("IF a THEN s ← 1", If(a, assign("s", num("1")))),
    ("IF a THEN s ← 1 ELSE s ← 2", If(a, assign("s", num("1")), assign("s", num("2")))),
    ("IF a THEN IF b THEN s ← 1 ELSE s ← 2", If(a, If(b, assign("s", num("1")), assign("s", num("2"))))),
    ("FOR i ← 1 STEP 1 UNTIL 3 DO s ← i", For(Ident("i"), num("1"), num("1"), num("3"), assign("s", i))),
    ("for i := 1 step 2 until n do s <- i", For(Ident("i"), num("1"), num("2"), Name("n"), assign("s", i))),
    ("WHILE a DO s ← 1", While(a, assign("s", num("1")))),
    ("DO s ← 1; t ← 2 UNTIL c", DoUntil((assign("s", num("1")), assign("t", num("2"))), c)),
    ("DO s ← 1 UNTIL c", DoUntil((assign("s", num("1")),), c)),
    (
        "CASE i OF BEGIN s ← 1; [3, 4] s ← 2; END",
        Case(
            i, (CaseItem(None, assign("s", num("1"))), CaseItem((num("3"), num("4")), assign("s", num("2"))))
        ),
    ),
    ('CASE i OF BEGIN [0] PRINT("z") END', Case(i, (CaseItem((num("0"),), Print((String("z"),))),))),
    ("COBEGIN s ← 1; t ← 2 COEND", Cobegin((assign("s", num("1")), assign("t", num("2"))))),
    ("COBEGIN MOVE barm TO a; MOVE yarm TO b; COEND", Cobegin((Move(barm, a), Move(Name("yarm"), b)))),
    ("BEGIN s ← 1 END", Block((assign("s", num("1")),))),
    ("BEGIN END", Block(())),
    ('BEGIN "insert" s ← 1; END "insert"', Block((assign("s", num("1")),), "insert", "insert")),
    ('BEGIN "a ""b""" END', Block((), 'a "b"')),
    ("ON a DO STOP", Monitor(a, Stop())),
    ("DEFER ON a DO STOP", Monitor(a, Stop(), True)),
    ("m: DEFER ON a DO STOP barm", Labelled(Ident("m"), Monitor(a, Stop(barm), True))),
    (
        "guard: ON a > 1 DO BEGIN STOP END",
        Labelled(Ident("guard"), Monitor(bi(">", a, num("1")), Block((Stop(),)))),
    ),
    ("ENABLE m", Enable(Ident("m"))),
    ("disable m", Disable(Ident("m"))),
    ("SIGNAL e", Signal(e)),
    ("WAIT e[2]", Wait(Index("e", (num("2"),)))),
    ("PAUSE 1*s", Pause(times("1", "s"))),
    ("ABORT", Abort()),
    ("ABORT()", Abort()),
    ('ABORT("no hole", a)', Abort((String("no hole"), a))),
    ("PRINT()", Print()),
    ('PRINT("x = ", a)', Print((String("x = "), a))),
    ("PROMPT", Prompt()),
    ('PROMPT("go on")', Prompt((String("go on"),))),
    ("RETURN", Return()),
    ("RETURN(a + 1)", Return(bi("+", a, num("1")))),
    ('REQUIRE "lib.al"', Require("lib.al")),
    ("p()", CallStmt(Call("p", ()))),
    ("grasp(a, 2*inches)", CallStmt(Call("grasp", (a, times("2", "inches"))))),
    ("s ← 1", assign("s", num("1"))),
    ("s <- 1", assign("s", num("1"))),
    ("s := 1", assign("s", num("1"))),
    ("a[1, i] ← 3", Assign(Index("a", (num("1"), i)), num("3"))),
]


@pytest.mark.parametrize(("text", "tree"), DECLARATIONS, ids=[x[0] for x in DECLARATIONS])
def test_declarations(text: str, tree: object) -> None:
    assert parse_stmt(text) == tree


@pytest.mark.parametrize(("text", "tree"), MOTION, ids=[x[0] for x in MOTION])
def test_motion_and_device_statements(text: str, tree: object) -> None:
    assert parse_stmt(text) == tree


@pytest.mark.parametrize(("text", "tree"), CONTROL, ids=[x[0] for x in CONTROL])
def test_control_and_other_statements(text: str, tree: object) -> None:
    assert parse_stmt(text) == tree


def test_if_with_an_empty_branch() -> None:
    node = parse_stmt("IF a THEN")
    assert isinstance(node, If) and node.condition == a and node.else_ is None
    assert type(node.then).__name__ == "Empty"


def test_with_after_a_nested_move_belongs_to_the_inner_move() -> None:
    outer = parse_stmt("MOVE barm TO a ON c DO MOVE barm TO b WITH DURATION = 1*s")
    inner = Move(barm, b, (With((bi("=", Name("DURATION"), times("1", "s")),)),))
    assert outer == Move(barm, a, (OnClause(c, inner),))


@pytest.mark.parametrize(
    ("upper", "other"),
    [
        ("MOVE barm TO bpark DIRECTLY", "move barm to bpark directly"),
        ("MOVE barm TO bpark DIRECTLY", "Move barm To bpark Directly"),
        ("IF a THEN s ← 1 ELSE STOP", "if a then s ← 1 else stop"),
        ("WHILE NOT a AND b OR c DO STOP", "while not a and b or c do stop"),
        ("AFFIX a TO b AT t RIGIDLY", "Affix a tO b aT t RiGiDlY"),
        ("m: DEFER ON a DO SIGNAL e", "m: defer on a do signal e"),
        ("SCALAR PROCEDURE p(VALUE SCALAR q); RETURN(q)", "scalar procedure p(value scalar q); return(q)"),
        ("CASE i OF BEGIN STOP END", "case i of begin stop end"),
        ("DO STOP UNTIL a", "do stop until a"),
        ("COBEGIN STOP COEND", "cobegin stop coend"),
    ],
)
def test_keywords_are_case_insensitive(upper: str, other: str) -> None:
    assert parse_stmt(other) == parse_stmt(upper)


@pytest.mark.parametrize(
    ("text", "word", "column"),
    [
        ("To ← 3", "To", 1),
        ("SCALAR from", "from", 8),
        ("FRAME At", "At", 7),
        ("SCALAR a, Of", "Of", 11),
        ("PROCEDURE to; STOP", "to", 11),
        ("value ← 3", "value", 1),
        ("step ← 2", "step", 1),
        ("PRINT(value)", "value", 7),
        ("begin ← 1", "begin", 1),
        ("event ← 1", "event", 1),
        ("dimension ← 2", "dimension", 1),
        ("x1 ← value*2", "value", 6),
        ("x1 ← at + 1", "at", 6),
    ],
)
def test_reserved_words_in_any_case_are_not_names(text: str, word: str, column: int) -> None:
    d = syntax_error(text)
    assert (d.code, d.message) == ("E124", "a reserved word cannot be used as a name"), d
    assert (d.span.column, d.span.end_column) == (column, column + len(word))


# ---- programs -------------------------------------------------------------------------


def body(text: str) -> tuple[object, ...]:
    return parse(text).body  # type: ignore[no-any-return]


PLAIN = (assign("x1", num("1")), assign("y1", num("2")))


@pytest.mark.parametrize(
    "text",
    [
        "x1 ← 1; y1 ← 2",
        "x1 ← 1;\ny1 ← 2;",
        "x1 ← 1;; ;y1 ← 2;;",
        "{ first } x1 ← 1 { after }; { two\nlines } y1 ← 2 {end}",
        "x1 ← 1; {;;; semicolons inside} y1 ← 2",
        "COMMENT anything at all here; x1 ← 1; y1 ← 2",
        "x1 ← 1; COMMENT between the two\n statements, over two lines; y1 ← 2",
        "comment lower case; x1 ← 1; Comment Mixed; y1 ← 2",
        "x1 ← 1; COMMENT {braces} inside; y1 ← 2",
        "{ COMMENT inside braces; } x1 ← 1; y1 ← 2",
        "x1 ← 1 {no space}; y1{x}←{y}2",
    ],
)
def test_comments_and_empty_statements(text: str) -> None:
    assert body(text) == PLAIN


def test_a_name_starting_with_comment_is_a_name() -> None:
    assert body("commentary ← 1; comment_count ← 2") == (
        assign("commentary", num("1")),
        assign("comment_count", num("2")),
    )


def test_keywords_case_insensitive_in_a_whole_program() -> None:
    upper = body('BEGIN "p" SCALAR s; s ← 1; IF s > 0 THEN PRINT("y") ELSE ABORT("n") END "p"')
    lower = body('begin "p" scalar s; s <- 1; if s > 0 then print("y") else abort("n") end "p"')
    assert upper == lower
    assert parse_warnings('begin "p" stop end "P"') == []


def test_a_block_with_trailing_semicolons_and_end() -> None:
    assert body("BEGIN x1 ← 1; y1 ← 2; END;") == (Block(PLAIN),)


def test_semicolon_before_with_continues_the_move() -> None:
    text = "MOVE barm TO a;\nWITH DURATION = 5*segundos;\nOPEN bhand"
    assert body(text) == (
        Move(barm, a, (With((bi("=", Name("DURATION"), times("5", "segundos")),)),)),
        Hand("OPEN", bhand),
    )
    [w] = parse_warnings(text)
    assert (w.code, w.span.line, w.span.column, w.span.end_column) == ("W101", 1, 15, 16)
    assert "WITH" in w.message


def test_semicolon_before_via_continues_the_move() -> None:
    text = "MOVE barm TO a;\n  VIA b;\n  WITH DURATION = 1*s"
    node = body(text)[0]
    assert isinstance(node, Move) and [type(x).__name__ for x in node.clauses] == ["Via", "With"]
    assert [(w.code, w.span.line) for w in parse_warnings(text)] == [("W101", 1), ("W101", 2)]


def test_semicolon_before_the_do_of_an_on_monitor() -> None:
    text = 'ON FORCE(Z) > 3*oz;\nDO ABORT("x")'
    assert body(text) == (
        Monitor(bi(">", Call("FORCE", (Name("Z"),)), times("3", "oz")), Abort((String("x"),))),
    )
    [w] = parse_warnings(text)
    assert (w.code, w.span.line, w.span.column) == ("W101", 1, 19)
    assert "DO" in w.message


def test_semicolon_before_the_do_of_an_on_clause_in_a_move() -> None:
    text = "MOVE barm TO a ON c;\nDO STOP"
    assert body(text) == (Move(barm, a, (OnClause(c, Stop()),)),)
    assert [(w.code, w.span.line, w.span.column) for w in parse_warnings(text)] == [("W101", 1, 20)]


def test_other_semicolons_end_the_statement() -> None:
    text = "MOVE barm TO a;\nOPEN bhand;\nON c DO STOP;\nDO STOP UNTIL c"
    assert body(text) == (Move(barm, a), Hand("OPEN", bhand), Monitor(c, Stop()), DoUntil((Stop(),), c))
    assert parse_warnings(text) == []


def test_end_name_must_match_begin_name() -> None:
    text = 'BEGIN "one" STOP END "two"'
    assert body(text) == (Block((Stop(),), "one", "two"),)
    [w] = parse_warnings(text)
    assert (w.code, w.span.column, w.span.end_column) == ("W102", 22, 27)
    assert w.message == 'END "two" closes BEGIN "one"'


@pytest.mark.parametrize(
    ("text", "code", "column", "message"),
    [
        ("SCALAR ARRAY a[1]", "E100", 17, "unexpected ']'; expected ':'"),
        ("DIMENSION x", "E100", 12, None),
        ("REQUIRE foo", "E100", 9, "unexpected 'foo'; expected a string"),
        ("ENABLE 3", "E100", 8, "unexpected '3'; expected a name"),
        ("AFFIX a TO b RIGIDLY NONRIGIDLY", "E100", 22, None),
        ("a: b: ON c DO STOP", "E100", 5, None),
        ("PROCEDURE; STOP", "E100", 10, "unexpected ';'; expected a name"),
        ("CASE i OF s ← 1", "E100", 11, "unexpected 's'; expected BEGIN"),
        ("PRINT x", "E100", 7, "unexpected 'x'; expected '('"),
        ("OPEN bhand TO", "E117", 14, "an expression is missing here"),
    ],
)
def test_invalid_statements(text: str, code: str, column: int, message: str | None) -> None:
    d = syntax_error(text)
    assert (d.code, d.span.column) == (code, column), d
    if message is not None:
        assert d.message == message


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("x = 3", "E114"),
        ("IF a > 1 s ← 1", "E112"),
        ("WHILE a < 1 s ← 1", "E119"),
        ("MOVE barm bpark", "E111"),
        ("AFFIX a barm", "E122"),
        ("UNFIX a TO barm", "E123"),
        ("FOR i ← 1 UNTIL 3 DO s ← i", "E118"),
        ("MOVE barm TO a WITH;", "E121"),
        ("OPEN;", "E130"),
    ],
)
def test_invalid_statements_from_the_stmt_rule(text: str, code: str) -> None:
    assert syntax_error(text, "stmt").code == code


def test_affix_takes_the_mode_before_or_after_at() -> None:
    # The AL notes' own example writes RIGIDLY before AT; both orders mean the same.
    first = parse_stmt("AFFIX a TO b AT t RIGIDLY")
    second = parse_stmt("AFFIX a TO b RIGIDLY AT t")
    assert first == second == Affix(Name("a"), Name("b"), Name("t"), "RIGIDLY")
