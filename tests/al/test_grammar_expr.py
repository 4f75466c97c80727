"""The expression rules of grammars/al.lark, parsed from the ``expr`` start rule.

Precedence, lowest to highest: OR < AND < NOT < relations < + - < * / . WRT -> < unary minus < ^.
"""

from __future__ import annotations

import pytest

from robolang.al.nodes import Binary, Call, Current, Index, Magnitude, Name, Number, String, Unary
from tests.al.util import parse_expr, syntax_error

a, b, c, d, f = (Name(x) for x in "abcdf")


def num(text: str) -> Number:
    return Number(float(text), text)


def bi(op: str, left: object, right: object) -> Binary:
    return Binary(op, left, right)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("a OR b AND c", bi("OR", a, bi("AND", b, c))),
        ("a AND b OR c", bi("OR", bi("AND", a, b), c)),
        ("a OR b OR c", bi("OR", bi("OR", a, b), c)),
        ("NOT a AND b", bi("AND", Unary("NOT", a), b)),
        ("NOT a OR NOT b", bi("OR", Unary("NOT", a), Unary("NOT", b))),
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
        ("a / b / c", bi("/", bi("/", a, b), c)),
        ("a + b WRT f", bi("+", a, bi("WRT", b, f))),
        ("a * b WRT f", bi("WRT", bi("*", a, b), f)),
        ("a WRT b WRT f", bi("WRT", bi("WRT", a, b), f)),
        ("a -> b * c", bi("*", bi("->", a, b), c)),
        ("a . b + c", bi("+", bi(".", a, b), c)),
        ("a . b * c", bi("*", bi(".", a, b), c)),
        ("-a * b", bi("*", Unary("-", a), b)),
        ("a * -b", bi("*", a, Unary("-", b))),
        ("a + -b", bi("+", a, Unary("-", b))),
        ("-a ^ 2", Unary("-", bi("^", a, num("2")))),
        ("a ^ -b", bi("^", a, Unary("-", b))),
        ("a ^ b ^ c", bi("^", a, bi("^", b, c))),
        ("a * b ^ 2", bi("*", a, bi("^", b, num("2")))),
        ("--a", Unary("-", Unary("-", a))),
        ("+a", Unary("+", a)),
        ("(a + b) * c", bi("*", bi("+", a, b), c)),
        ("a * (b + c)", bi("*", a, bi("+", b, c))),
        ("(a OR b) AND c", bi("AND", bi("OR", a, b), c)),
        ("|a + b| * c", bi("*", Magnitude(bi("+", a, b)), c)),
        ("((a))", a),
        ("a - 1*Z*inches", bi("-", a, bi("*", bi("*", num("1"), Name("Z")), Name("inches")))),
    ],
)
def test_precedence_and_associativity(text: str, tree: object) -> None:
    assert parse_expr(text) == tree


@pytest.mark.parametrize(
    ("spellings", "tree"),
    [
        (("a ≤ b", "a <= b"), bi("<=", a, b)),
        (("a ≥ b", "a >= b"), bi(">=", a, b)),
        (("a ≠ b", "a <> b", "a # b"), bi("<>", a, b)),
        (("a = b",), bi("=", a, b)),
        (("a < b",), bi("<", a, b)),
        (("a > b",), bi(">", a, b)),
        (("a → b", "a -> b", "a->b"), bi("->", a, b)),
        (("a ↑ 2", "a ^ 2", "a^2"), bi("^", a, num("2"))),
        (("¬a", "~a", "NOT a", "not a", "Not a"), Unary("NOT", a)),
        (("a ∧ b", "a & b", "a AND b", "a and b"), bi("AND", a, b)),
        (("a ∨ b", "a OR b", "a or b", "a oR b"), bi("OR", a, b)),
        (("a WRT b", "a wrt b", "a Wrt b"), bi("WRT", a, b)),
        (("a . b", "a.b"), bi(".", a, b)),
        (("⊗", "@"), Current()),
    ],
)
def test_operator_aliases_are_one_operator(spellings: tuple[str, ...], tree: object) -> None:
    for text in spellings:
        assert parse_expr(text) == tree, text


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("3", 3.0),
        ("2.5", 2.5),
        ("5.", 5.0),
        ("0", 0.0),
        ("1.5E-3", 0.0015),
        ("1.5e-3", 0.0015),
        ("2e3", 2000.0),
        ("1E+2", 100.0),
        ("12.25e1", 122.5),
        (".5", 0.5),
        (".25e2", 25.0),
    ],
)
def test_numbers(text: str, value: float) -> None:
    assert parse_expr(text) == Number(value, text)


def test_number_keeps_its_spelling() -> None:
    node = parse_expr("1.50E0")
    assert isinstance(node, Number) and node.text == "1.50E0" and node.value == 1.5


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ('"hello"', "hello"),
        ('""', ""),
        ('"say ""hi"""', 'say "hi"'),
        ('""""', '"'),
        ('"{not a comment}"', "{not a comment}"),
        ('"COMMENT not one;"', "COMMENT not one;"),
        ('"ünïcödé ⊗"', "ünïcödé ⊗"),
    ],
)
def test_strings(text: str, value: str) -> None:
    assert parse_expr(text) == String(value)


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("VECTOR(1, 2, 3)", Call("VECTOR", (num("1"), num("2"), num("3")))),
        ("vector(1, 2, 3)", Call("VECTOR", (num("1"), num("2"), num("3")))),
        ("ROT(Z, 90*deg)", Call("ROT", (Name("Z"), bi("*", num("90"), Name("deg"))))),
        ("Frame(nilrot, v)", Call("FRAME", (Name("nilrot"), Name("v")))),
        ("TRANS()", Call("TRANS", ())),
        ("SIN(a)", Call("SIN", (a,))),
        ("sin(a)", Call("sin", (a,))),
        ("f()", Call("f", ())),
        ("f(g(a), b)", Call("f", (Call("g", (a,)), b))),
        ("FORCE(zhat)", Call("FORCE", (Name("zhat"),))),
        ("a[1]", Index("a", (num("1"),))),
        ("a[b, c + 1]", Index("a", (b, bi("+", c, num("1"))))),
        ("|v|", Magnitude(Name("v"))),
        ("||a||", Magnitude(Magnitude(a))),
        ("|a| * |b|", bi("*", Magnitude(a), Magnitude(b))),
        ("bolt_grasp", Name("bolt_grasp")),
        ("cañón", Name("cañón")),
        ("x2y", Name("x2y")),
    ],
)
def test_primaries(text: str, tree: object) -> None:
    assert parse_expr(text) == tree


def test_names_keep_their_spelling_and_spans() -> None:
    node = parse_expr("Bolt_Tip + 1")
    assert isinstance(node, Binary)
    assert node.left == Name("Bolt_Tip")
    assert (node.span.line, node.span.column, node.span.end_column) == (1, 1, 13)
    assert (node.op_span.column, node.op_span.end_column) == (10, 11)
    assert (node.right.span.column, node.right.span.end_column) == (12, 13)


@pytest.mark.parametrize(
    ("text", "code"),
    [
        ("2,5", "E102"),
        ('"abc', "E105"),
        ("'abc'", "E103"),
        ("a $ b", "E103"),
    ],
)
def test_invalid_expressions(text: str, code: str) -> None:
    assert syntax_error(text, "expr").code == code


def test_a_constructor_without_arguments_is_a_generic_syntax_error() -> None:
    d = syntax_error("VECTOR", "expr")
    assert d.code == "E100"
    assert d.message.startswith("unexpected ")


@pytest.mark.parametrize("text", ["f(1,)", "a[]", "VECTOR(1, 2, )"])
def test_an_empty_argument_slot_is_a_missing_expression(text: str) -> None:
    assert syntax_error(text, "expr").code == "E117"


@pytest.mark.parametrize(
    ("text", "column"), [("a = b = c", 7), ("a < b < c", 7), ("a <> b = c", 8), ("a<b>c", 4)]
)
def test_comparisons_do_not_chain(text: str, column: int) -> None:
    d = syntax_error(text, "expr")
    assert (d.code, d.message, d.hint) == ("E132", "comparisons do not chain", "write a < b AND b < c")
    assert d.span.column == column
    assert syntax_error(f"x1 ← {text}").code == "E132"


def test_a_keyword_where_an_operand_belongs() -> None:
    assert syntax_error("to + 1", "expr").code in ("E117", "E124")
