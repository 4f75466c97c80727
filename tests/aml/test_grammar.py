"""The rules of grammars/aml.lark, parsed from the ``expr``, ``stmt`` and ``start`` start rules.

Trees are compared without positions (spans are left out of node equality); a few tests check
the positions the transformer records. Precedence, lowest to highest: IF-expression < OR < AND <
NOT < relations (not associative) < + - < * / < unary sign.
"""

from __future__ import annotations

import pytest

from robolang.aml.nodes import (
    Aggregate,
    Assign,
    AssignItem,
    Binary,
    Block,
    Call,
    CallStmt,
    Empty,
    Ident,
    If,
    IfExpr,
    Name,
    NewDecl,
    Number,
    Program,
    Quoted,
    Repeat,
    Return,
    String,
    Subr,
    Unary,
    While,
)
from tests.aml.util import parse, parse_expr, parse_stmt, syntax_error, where

a, b, c, d, f, x, y = (Name(v) for v in "abcdfxy")


def num(text: str) -> Number:
    return Number(float(text), text)


def bi(op: str, left: object, right: object) -> Binary:
    return Binary(op, left, right)  # type: ignore[arg-type]


def agg(*items: object) -> Aggregate:
    return Aggregate(tuple(items))  # type: ignore[arg-type]


def call(name: str, *args: object) -> Call:
    return Call(name, tuple(args))  # type: ignore[arg-type]


def assign(name: str, value: object) -> Assign:
    return Assign(Name(name), value)  # type: ignore[arg-type]


# ---- expressions: precedence and associativity ---------------------------------------------


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("a OR b AND c", bi("OR", a, bi("AND", b, c))),
        ("a AND b OR c", bi("OR", bi("AND", a, b), c)),
        ("a OR b OR c", bi("OR", bi("OR", a, b), c)),
        ("a AND b AND c", bi("AND", bi("AND", a, b), c)),
        ("NOT a AND b", bi("AND", Unary("NOT", a), b)),
        ("a AND NOT b OR c", bi("OR", bi("AND", a, Unary("NOT", b)), c)),
        ("NOT a = b", Unary("NOT", bi("=", a, b))),
        ("NOT NOT a", Unary("NOT", Unary("NOT", a))),
        ("a < b AND c > d", bi("AND", bi("<", a, b), bi(">", c, d))),
        ("a = b + c", bi("=", a, bi("+", b, c))),
        ("a + b < c * d", bi("<", bi("+", a, b), bi("*", c, d))),
        ("a + b * c", bi("+", a, bi("*", b, c))),
        ("a * b + c", bi("+", bi("*", a, b), c)),
        ("a - b - c", bi("-", bi("-", a, b), c)),
        ("a - b + c", bi("+", bi("-", a, b), c)),
        ("a / b * c", bi("*", bi("/", a, b), c)),
        ("a * b / c - d + f", bi("+", bi("-", bi("/", bi("*", a, b), c), d), f)),
        ("-a * b", bi("*", Unary("-", a), b)),
        ("a * -b", bi("*", a, Unary("-", b))),
        ("a - -b", bi("-", a, Unary("-", b))),
        ("- -a", Unary("-", Unary("-", a))),
        ("+a", Unary("+", a)),
        ("(a + b) * c", bi("*", bi("+", a, b), c)),
        ("(a OR b) AND c", bi("AND", bi("OR", a, b), c)),
        ("((a))", a),
        ("a + F(b, c) * 2", bi("+", a, bi("*", call("F", b, c), num("2")))),
        ("-F(a)", Unary("-", call("F", a))),
    ],
)
def test_precedence_and_associativity(text: str, tree: object) -> None:
    assert parse_expr(text) == tree


@pytest.mark.parametrize(
    ("spellings", "op"),
    [
        (("a < b", "a LT b", "a lt b", "a Lt b"), "<"),
        (("a <= b", "a LE b", "a le b"), "<="),
        (("a > b", "a GT b", "a gt b"), ">"),
        (("a >= b", "a GE b", "a ge b"), ">="),
        (("a = b", "a EQ b", "a eq b"), "="),
        (("a <> b", "a ~= b", "a # b", "a NE b", "a ne b"), "<>"),
    ],
)
def test_relations_in_symbols_and_keywords(spellings: tuple[str, ...], op: str) -> None:
    for text in spellings:
        assert parse_expr(text) == bi(op, a, b), text


def test_logic_keywords_are_case_insensitive_and_spelt_in_upper_case_in_the_tree() -> None:
    assert parse_expr("not a and b or c") == bi("OR", bi("AND", Unary("NOT", a), b), c)
    assert parse_expr("Not a Or b") == bi("OR", Unary("NOT", a), b)


def test_relations_do_not_chain() -> None:
    d = syntax_error("a < b < c", "expr")
    assert (d.code, d.span.column) == ("E100", 7)


def test_relation_binds_looser_than_arithmetic_on_both_sides() -> None:
    assert parse_expr("a + 1 LE b * 2") == bi("<=", bi("+", a, num("1")), bi("*", b, num("2")))


# ---- atoms: numbers, names, strings, comments ------------------------------------------------


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("1", 1.0),
        ("2.5", 2.5),
        (".25", 0.25),
        ("2.", 2.0),
        ("1e3", 1000.0),
        ("1E-3", 0.001),
        ("1.5e+2", 150.0),
    ],
)
def test_numbers_keep_their_text(text: str, value: float) -> None:
    assert parse_expr(text) == Number(value, text)


def test_names_that_contain_keywords_are_names() -> None:
    tree = parse_expr("ENDX + IFFY + DONE + newt + DOT")
    assert tree == bi(
        "+", bi("+", bi("+", bi("+", Name("ENDX"), Name("IFFY")), Name("DONE")), Name("newt")), Name("DOT")
    )


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("'abc'", "abc"),
        ("'it''s'", "it's"),
        ("''", ""),
        ("''''", "'"),
        ("'-- not a comment'", "-- not a comment"),
        ("'NO PART'", "NO PART"),
        ("'a \"b\"'", 'a "b"'),
    ],
)
def test_single_quoted_strings(text: str, value: str) -> None:
    assert parse_expr(text) == String(value)


def test_a_double_quoted_string_is_e103() -> None:
    d = syntax_error('PRINT("hola");')
    assert (d.code, where(d.span), d.message, d.hint) == (
        "E103",
        (1, 7, 1, 8),
        "AML strings use single quotes",
        "write 'text'",
    )


@pytest.mark.parametrize(
    ("text", "column"), [("PRINT('abc);", 7), ("x = 'ab\ncd';", 5), ("x = 'it''s;", 9), ("x = 'a' + 'b;", 11)]
)
def test_an_unclosed_string_is_e105(text: str, column: int) -> None:
    d = syntax_error(text)
    assert (d.code, d.span.line, d.span.column) == ("E105", 1, column)
    assert d.message == "a string that is never closed"
    assert d.hint is not None and "''" in d.hint


def test_braces_are_not_comments_in_aml() -> None:
    d = syntax_error("x = {1};")
    assert (d.code, d.span.column, d.hint) == ("E103", 5, "AML comments start with --")


def test_comments_run_to_the_end_of_the_line() -> None:
    program = parse(
        "-- head\nx = 1; -- one\n  -- only a comment\ny = 2 -- inside\n + 3;\n-- last, no newline"
    )
    assert program == Program("<t>", (assign("x", num("1")), assign("y", bi("+", num("2"), num("3")))))
    assert parse_expr("3 -- comment") == num("3")


def test_double_minus_starts_a_comment_so_an_operand_is_missing() -> None:
    d = syntax_error("x = --a;")
    assert (d.code, d.span.line) == ("E117", 1)


# ---- aggregates ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("<1>", agg(num("1"))),
        ("<1, 2, 3>", agg(num("1"), num("2"), num("3"))),
        ("<a + 1, -b, c*2>", agg(bi("+", a, num("1")), Unary("-", b), bi("*", c, num("2")))),
        ("<<1, 2>, 3>", agg(agg(num("1"), num("2")), num("3"))),
        ("<<<a>>>", agg(agg(agg(a)))),
        ("<>", agg()),
        ("<<>, <1>>", agg(agg(), agg(num("1")))),
        ("<(a > b), c>", agg(bi(">", a, b), c)),
        ("<'x', F(a), $ G>", agg(String("x"), call("F", a), Quoted("G"))),
        (
            "<<20,0,15>, EULERROT(<0,0,90>)>",
            agg(agg(num("20"), num("0"), num("15")), call("EULERROT", agg(num("0"), num("0"), num("90")))),
        ),
    ],
)
def test_aggregates(text: str, tree: object) -> None:
    assert parse_expr(text) == tree


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("a <> b", bi("<>", a, b)),
        ("a = <>", bi("=", a, agg())),
        ("<> <> a", bi("<>", agg(), a)),
        ("F(<>)", call("F", agg())),
        ("<1, 2> > <0>", bi(">", agg(num("1"), num("2")), agg(num("0")))),
        ("<1,2>><0>", bi(">", agg(num("1"), num("2")), agg(num("0")))),
        ("a + <1, 2>", bi("+", a, agg(num("1"), num("2")))),
    ],
)
def test_empty_aggregate_and_not_equal(text: str, tree: object) -> None:
    assert parse_expr(text) == tree


@pytest.mark.parametrize(
    ("text", "code", "column"),
    [
        ("x = <1, 2;", "E136", 10),
        ("x = <1, 2 3>;", "E136", 11),
        ("x = <a = b>;", "E136", 8),  # a comparison inside an aggregate needs parentheses
        ("x = <;", "E117", 6),
    ],
)
def test_aggregate_syntax_errors(text: str, code: str, column: int) -> None:
    d = syntax_error(text)
    assert (d.code, d.span.line, d.span.column) == (code, 1, column)


def test_e136_message_and_hint() -> None:
    d = syntax_error("x = <1, 2;")
    assert (d.message, d.hint) == ("an aggregate '<' without its closing '>'", "write <a, b, c>")


def test_aggregate_positions() -> None:
    tree = parse_expr("<<1, 2>, 33>")
    assert where(tree.span) == (1, 1, 1, 13)
    assert where(tree.items[0].span) == (1, 2, 1, 8)
    assert where(tree.items[1].span) == (1, 10, 1, 12)
    assert where(parse_expr("  <>").span) == (1, 3, 1, 5)


# ---- calls, quoting, the IF expression ------------------------------------------------------


def test_calls() -> None:
    assert parse_expr("F()") == call("F")
    assert parse_expr("F(1, <2>)") == call("F", num("1"), agg(num("2")))
    assert parse_expr("x(1, 2)") == call("x", num("1"), num("2"))  # element access looks like a call
    tree = parse_expr("a + SQRT( 4 )")
    assert where(tree.right.span) == (1, 5, 1, 14)
    assert where(tree.right.name_span) == (1, 5, 1, 9)
    assert where(tree.op_span) == (1, 3, 1, 4)


def test_quoted_routine_name() -> None:
    assert parse_expr("$ MONITOR") == Quoted("MONITOR")
    assert parse_expr("$F") == Quoted("F")
    assert parse_expr("APPLY($ MONITOR, P)") == call("APPLY", Quoted("MONITOR"), Name("P"))


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("IF a THEN b ELSE c", IfExpr(a, b, c)),
        ("if a then b else c + 1", IfExpr(a, b, bi("+", c, num("1")))),
        ("IF a THEN b ELSE c OR d", IfExpr(a, b, bi("OR", c, d))),
        ("IF a LE b THEN 'x' ELSE 'y'", IfExpr(bi("<=", a, b), String("x"), String("y"))),
        ("IF a THEN IF b THEN 1 ELSE 2 ELSE 3", IfExpr(a, IfExpr(b, num("1"), num("2")), num("3"))),
        ("IF a THEN 1 ELSE IF b THEN 2 ELSE 3", IfExpr(a, num("1"), IfExpr(b, num("2"), num("3")))),
        ("(IF a THEN 1 ELSE 2) * 3", bi("*", IfExpr(a, num("1"), num("2")), num("3"))),
        ("F(IF a THEN 1 ELSE 2)", call("F", IfExpr(a, num("1"), num("2")))),
    ],
)
def test_if_expression(text: str, tree: object) -> None:
    assert parse_expr(text) == tree


def test_if_expression_needs_else() -> None:
    d = syntax_error("x = IF a THEN 1;")
    assert (d.code, d.span.column, d.message) == ("E100", 16, "unexpected ';'; expected ELSE")


def test_if_expression_in_a_return_and_an_assignment() -> None:
    assert parse_stmt("RETURN( IF QPOSITION(GRIPPER) LE WIDTH/2 THEN 'NO PART' ELSE 'PART' );") == Return(
        IfExpr(
            bi("<=", call("QPOSITION", Name("GRIPPER")), bi("/", Name("WIDTH"), num("2"))),
            String("NO PART"),
            String("PART"),
        )
    )
    assert parse_stmt("x = IF a THEN 1 ELSE 2;") == assign("x", IfExpr(a, num("1"), num("2")))


# ---- statements -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("x: NEW 1;", NewDecl(Ident("x"), num("1"))),
        ("x:NEW 1;", NewDecl(Ident("x"), num("1"))),
        ("x: new <1, 2>;", NewDecl(Ident("x"), agg(num("1"), num("2")))),
        ("x: STATIC 0;", NewDecl(Ident("x"), num("0"), static=True)),
        ("x: static a + 1;", NewDecl(Ident("x"), bi("+", a, num("1")), static=True)),
        (
            "FMONS: NEW APPLY($ MONITOR, P);",
            NewDecl(Ident("FMONS"), call("APPLY", Quoted("MONITOR"), Name("P"))),
        ),
        ("x = 1;", assign("x", num("1"))),
        ("x = <>;", assign("x", agg())),
        ("x(2) = 3;", AssignItem(Name("x"), (num("2"),), num("3"))),
        ("x(1, 2) = a;", AssignItem(Name("x"), (num("1"), num("2")), a)),
        ("MOVE(1, 2);", CallStmt(call("MOVE", num("1"), num("2")))),
        ("F();", CallStmt(call("F"))),
        ("WHILE a DO x = 1;", While(a, assign("x", num("1")))),
        ("while a < 3 do begin end;", While(bi("<", a, num("3")), Block(()))),
        ("REPEAT x = 1; y = 2; UNTIL a;", Repeat((assign("x", num("1")), assign("y", num("2"))), a)),
        ("REPEAT UNTIL a;", Repeat((), a)),
        ("repeat ; x = 1; until a OR b;", Repeat((assign("x", num("1")),), bi("OR", a, b))),
        ("BEGIN x = 1; ; y = 2; END;", Block((assign("x", num("1")), assign("y", num("2"))))),
        ("BEGIN END;", Block(())),
        ("RETURN;", Return(None)),
        ("RETURN();", Return(None)),
        ("RETURN(1);", Return(num("1"))),
        ("RETURN('PART');", Return(String("PART"))),
        (";", Empty()),
    ],
)
def test_statements(text: str, tree: object) -> None:
    assert parse_stmt(text) == tree


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("F: SUBR(A, B); x = A; END;", Subr(Ident("F"), (Ident("A"), Ident("B")), (assign("x", Name("A")),))),
        ("F: SUBR; END;", Subr(Ident("F"), (), ())),
        ("F: SUBR(); ; END;", Subr(Ident("F"), (), ())),
        ("f: subr(a); End;", Subr(Ident("f"), (Ident("a"),), ())),
        (
            "DIAMETER: SUBR(P); RETURN(P(1)); END;",
            Subr(Ident("DIAMETER"), (Ident("P"),), (Return(call("P", num("1"))),)),
        ),
        (
            "F: SUBR(N); IF N LE 1 THEN RETURN(1); RETURN(N * F(N - 1)); END;",
            Subr(
                Ident("F"),
                (Ident("N"),),
                (
                    If(bi("<=", Name("N"), num("1")), Return(num("1"))),
                    Return(bi("*", Name("N"), call("F", bi("-", Name("N"), num("1"))))),
                ),
            ),
        ),
    ],
)
def test_subr(text: str, tree: object) -> None:
    assert parse_stmt(text) == tree


def test_subr_positions() -> None:
    tree = parse_stmt("GRASP: SUBR(WIDTH, P);\n  RETURN(1);\nEND;")
    assert where(tree.span) == (1, 1, 3, 5)
    assert where(tree.name.span) == (1, 1, 1, 6)
    assert [where(p.span) for p in tree.params] == [(1, 13, 1, 18), (1, 20, 1, 21)]
    assert where(tree.body[0].span) == (2, 3, 2, 13)


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("IF a THEN x = 1;", If(a, assign("x", num("1")), None)),
        ("IF a THEN x = 1; ELSE x = 2;", If(a, assign("x", num("1")), assign("x", num("2")))),
        ("if a then x = 1; else y = 2;", If(a, assign("x", num("1")), assign("y", num("2")))),
        ("IF a THEN BEGIN x = 1; END; ELSE RETURN;", If(a, Block((assign("x", num("1")),)), Return(None))),
        ("IF a THEN x = 1; ELSE;", If(a, assign("x", num("1")), Empty())),
        # the dangling ELSE belongs to the nearest IF
        (
            "IF a THEN IF b THEN x = 1; ELSE y = 1;",
            If(a, If(b, assign("x", num("1")), assign("y", num("1"))), None),
        ),
        (
            "IF QMONITOR(m) = 1 THEN RETURN('NO HOLE');",
            If(bi("=", call("QMONITOR", Name("m")), num("1")), Return(String("NO HOLE"))),
        ),
    ],
)
def test_if_statement(text: str, tree: object) -> None:
    assert parse_stmt(text) == tree


def test_else_needs_the_then_statement_closed_first() -> None:
    d = syntax_error("IF a THEN x = 1 ELSE x = 2;")
    assert (d.code, d.span.column) == ("E110", 17)


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("(MOVE 1 2);", call("MOVE", num("1"), num("2"))),
        ("(F);", call("F")),
        ("(PICKUP PART_DATA 2.);", call("PICKUP", Name("PART_DATA"), num("2."))),
        (
            "(F 'a' <1, 2> x $ G (1 + 2));",
            call("F", String("a"), agg(num("1"), num("2")), x, Quoted("G"), bi("+", num("1"), num("2"))),
        ),
    ],
)
def test_command_call_form(text: str, tree: Call) -> None:
    stmt = parse_stmt(text)
    assert stmt == CallStmt(tree, command_form=True)


def test_command_call_positions() -> None:
    stmt = parse_stmt("(INSERT PEG HOLE_AT);")
    assert where(stmt.span) == (1, 1, 1, 22)  # a statement's span takes its ';'
    assert where(stmt.call.span) == (1, 1, 1, 21)  # a call's does not, in either form
    assert where(parse_stmt("INSERT(PEG, HOLE_AT);").call.span) == (1, 1, 1, 21)
    assert where(stmt.call.name_span) == (1, 2, 1, 8)
    assert [where(arg.span) for arg in stmt.call.args] == [(1, 9, 1, 12), (1, 13, 1, 20)]


def test_a_normal_call_is_not_in_command_form() -> None:
    assert parse_stmt("INSERT(PEG, HOLE_AT);").command_form is False


def test_a_program_drops_empty_statements() -> None:
    program = parse(";; x = 1;;\nBEGIN ; END;\n;")
    assert program == Program("<t>", (assign("x", num("1")), Block(())))
    assert parse("") == Program("<t>", ())
    assert parse("-- nothing but a comment\n") == Program("<t>", ())


def test_statement_positions() -> None:
    program = parse("x = 1;\n  WHILE a DO\n    x = x + 1;\nREPEAT x = 1; UNTIL a;")
    spans = [where(s.span) for s in program.body]
    assert spans == [(1, 1, 1, 7), (2, 3, 3, 15), (4, 1, 4, 23)]
    assert where(program.body[1].body.span) == (3, 5, 3, 15)


# ---- keywords and syntax errors ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "column", "word"),
    [
        ("NEW = 1;", 1, "NEW"),
        ("end: NEW 1;", 1, "end"),
        ("then: NEW 1;", 1, "then"),
        ("Subr: NEW 1;", 1, "Subr"),
        ("F: SUBR(IF); END;", 9, "IF"),
        ("x = END;", 5, "END"),
        ("x = 1 + until;", 9, "until"),
    ],
)
def test_a_reserved_word_as_a_name_is_e124(text: str, column: int, word: str) -> None:
    d = syntax_error(text)
    assert (d.code, d.span.column, d.span.end_column) == ("E124", column, column + len(word))
    assert d.message == "a reserved word cannot be used as a name"
    assert d.hint == f"'{word}' is reserved; choose another name"


@pytest.mark.parametrize(
    ("text", "line", "column"),
    [
        ("x = 1\ny = 2;", 2, 1),
        ("x = 1", 1, 6),
        ("MOVE(1, 2)\nMOVE(3, 4);", 2, 1),
        ("x = 1 WHILE a DO x = 2;", 1, 7),
        ("F: SUBR; RETURN(1) END;", 1, 20),
    ],
)
def test_a_missing_semicolon_is_e110(text: str, line: int, column: int) -> None:
    d = syntax_error(text)
    assert (d.code, d.span.line, d.span.column) == ("E110", line, column)
    assert (d.message, d.hint) == (
        "missing ';' at the end of the statement",
        "every AML statement ends with ';'",
    )


@pytest.mark.parametrize(
    ("text", "line", "column"),
    [
        ("F: SUBR;\n x = 1;\n", 2, 8),
        ("BEGIN x = 1;", 1, 13),
        ("F: SUBR(A);\n  BEGIN\n    RETURN(A);\n  END;\n", 4, 7),
    ],
)
def test_subr_or_begin_without_end_is_e115(text: str, line: int, column: int) -> None:
    d = syntax_error(text)
    assert (d.code, d.span.line, d.span.column) == ("E115", line, column)
    assert (d.message, d.hint) == ("SUBR or BEGIN without END", "close it with END;")


@pytest.mark.parametrize(
    ("text", "column"),
    [("x = (1 + 2;", 11), ("PRINT(1;", 8), ("x = F(a, b;", 11), ("MOVE(1, SQRT(4);", 16)],
)
def test_a_missing_parenthesis_is_e116(text: str, column: int) -> None:
    d = syntax_error(text)
    assert (d.code, d.span.column, d.message) == ("E116", column, "missing ')'")


@pytest.mark.parametrize(
    ("text", "column"),
    [("x = ;", 5), ("x = 1 +;", 8), ("x == 1;", 4), ("MOVE(1, );", 9), ("x = NOT;", 8)],
)
def test_a_missing_operand_is_e117(text: str, column: int) -> None:
    d = syntax_error(text)
    assert (d.code, d.span.column, d.message) == ("E117", column, "an expression is missing here")


def test_a_missing_expression_at_the_end_of_the_file_points_at_the_end() -> None:
    d = syntax_error("x = 1 +")
    assert d.code == "E117"
    assert (d.span.line, d.span.column) == (1, 8)


def test_other_syntax_errors_list_what_was_expected() -> None:
    d = syntax_error("x := 1;")
    assert (d.code, d.span.column, d.message) == ("E100", 4, "unexpected '='; expected NEW, STATIC, SUBR")
    d = syntax_error("F: SUBR(A,); END;")
    assert (d.code, d.span.column, d.message) == ("E100", 11, "unexpected ')'; expected a name")


def test_the_three_start_rules() -> None:
    assert parse("x = 1;") == Program("<t>", (assign("x", num("1")),))
    assert parse_stmt("x = 1;") == assign("x", num("1"))
    assert parse_expr("x") == x
    assert syntax_error("x = 1;", "expr").code == "E100"


def test_an_if_expression_inside_an_operation_asks_for_parentheses() -> None:
    d = syntax_error("x = a + IF b THEN 1 ELSE 2;")
    assert (d.code, d.span.column, d.hint) == ("E137", 9, "write (IF c THEN a ELSE b)")


def test_a_negative_number_in_the_command_form_asks_for_parentheses() -> None:
    d = syntax_error("(F -1);")
    assert (d.code, d.span.column) == ("E116", 4)
    assert d.hint is not None and "(F (-1))" in d.hint
