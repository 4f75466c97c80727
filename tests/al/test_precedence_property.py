"""Property: a random expression tree, printed with only the parentheses precedence requires, parses back.

Levels (docs/pages/al-language.md), lowest first: OR < AND < NOT < relations (not chained) < + - <
* / . WRT -> < unary - + < ^ (right-associative; its left operand is a primary, its right one may
carry a unary minus). Operators are printed in any of their spellings (``∧``, ``&``, ``AND`` …).
"""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import given, settings, strategies as st

from robolang.al.nodes import Binary, Expr, Name, Number, Unary
from tests.al.util import parse_expr

OR, AND, NOT, REL, ADD, MUL, NEG, POW, ATOM = range(1, 10)

LEVEL = {
    "OR": OR,
    "AND": AND,
    "+": ADD,
    "-": ADD,
    "*": MUL,
    "/": MUL,
    ".": MUL,
    "WRT": MUL,
    "->": MUL,
    "^": POW,
}
LEVEL.update(dict.fromkeys(("=", "<>", "<", ">", "<=", ">="), REL))
SPELLINGS = {
    "OR": ("OR", "or", "∨"),
    "AND": ("AND", "and", "∧", "&"),
    "<>": ("<>", "≠", "#"),
    "<=": ("<=", "≤"),
    ">=": (">=", "≥"),
    "->": ("->", "→"),
    "^": ("^", "↑"),
    "WRT": ("WRT", "wrt"),
    "NOT": ("NOT", "not", "¬", "~"),
}


@dataclass(frozen=True)
class Printed:
    text: str
    level: int


def _wrap(p: Printed, at_least: int) -> str:
    return p.text if p.level >= at_least else f"({p.text})"


def _print(node: Expr, pick: st.DataObject) -> Printed:
    if isinstance(node, Name):
        return Printed(node.name, ATOM)
    if isinstance(node, Number):
        return Printed(node.text, ATOM)
    if isinstance(node, Unary):
        operand = _print(node.operand, pick)
        if node.op == "NOT":
            word = pick.draw(st.sampled_from(SPELLINGS["NOT"]))
            sep = " " if word[0].isalpha() else ""
            return Printed(f"{word}{sep}{_wrap(operand, NOT)}", NOT)
        return Printed(f"{node.op}{_wrap(operand, NEG)}", NEG)
    assert isinstance(node, Binary)
    level = LEVEL[node.op]
    left, right = _print(node.left, pick), _print(node.right, pick)
    word = pick.draw(st.sampled_from(SPELLINGS.get(node.op, (node.op,))))
    if level == POW:
        text = f"{_wrap(left, ATOM)} {word} {_wrap(right, NEG)}"
    elif level == REL:
        text = f"{_wrap(left, ADD)} {word} {_wrap(right, ADD)}"
    else:
        text = f"{_wrap(left, level)} {word} {_wrap(right, level + 1)}"
    return Printed(text, level)


leaves = st.one_of(
    st.sampled_from("abcdf").map(Name),
    st.integers(1, 9).map(lambda k: Number(float(k), str(k))),
)


# Every level is equally likely (there are six relations but one OR).
operators = st.sampled_from((OR, AND, REL, ADD, MUL, POW)).flatmap(
    lambda level: st.sampled_from(sorted(op for op, lv in LEVEL.items() if lv == level))
)


prefixes = st.sampled_from(("-", "+", "NOT"))


@st.composite
def trees(draw: st.DrawFn) -> Expr:
    """A tree over 3 to 9 leaves: adjacent items are joined at random until one is left."""
    items: list[Expr] = draw(st.lists(leaves, min_size=3, max_size=9))
    while len(items) > 1:
        i = draw(st.integers(0, len(items) - 2))
        node: Expr = Binary(draw(operators), items[i], items[i + 1])
        if draw(st.integers(0, 3)) == 0:
            node = Unary(draw(prefixes), node)
        items[i : i + 2] = [node]
    return items[0]


@settings(max_examples=300)
@given(trees(), st.data())
def test_minimal_parentheses_parse_back_to_the_tree(tree: Expr, data: st.DataObject) -> None:
    text = _print(tree, data).text
    assert parse_expr(text) == tree, text


@given(trees(), st.data())
def test_full_parentheses_parse_back_to_the_tree(tree: Expr, data: st.DataObject) -> None:
    def full(node: Expr) -> str:
        if isinstance(node, Name):
            return node.name
        if isinstance(node, Number):
            return node.text
        if isinstance(node, Unary):
            return (
                f"({node.op} {full(node.operand)})"
                if node.op == "NOT"
                else f"({node.op}{full(node.operand)})"
            )
        assert isinstance(node, Binary)
        return f"({full(node.left)} {node.op} {full(node.right)})"

    assert parse_expr(full(tree)) == tree
