"""Unknown names (E202 with "did you mean"), array elements and their indices."""

from __future__ import annotations

from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.dims import a_kind, constant_number, err_t, is_plain_number
from robolang.al.check.symbols import ProcSym
from robolang.al.keywords import KEYWORDS
from robolang.checking import VarSym
from robolang.ir import nodes as ir, types as t
from robolang.source import Span

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker


def _candidates(chk: Checker, name: str, what: str) -> tuple[list[str], str]:
    """The names that could stand where ``what`` is wanted, and the hint when none is close."""
    if what == "procedure":  # a call statement: procedures and the statements written like calls
        words = [*chk.names.names_of(ProcSym), "PRINT", "PROMPT", "ABORT"]
        return words, f"declare it: PROCEDURE {name}(…); …"
    if what == "name":
        return chk.names.visible_names(), "declare it, or assign it first"
    words = [
        k
        for sc in chk.scopes
        for k, v in sc.names.items()
        if isinstance(v, VarSym) and (what != "array" or isinstance(v.type, t.ArrayType))
    ]
    if what == "array":
        return words, f"declare it: SCALAR ARRAY {name}[1:n]"
    return words, f"declare it, e.g. {what.upper()} {name}"


def unknown(chk: Checker, name: str, span: Span, what: str) -> ir.Const:
    """E202 with a "did you mean" among the names that could stand there."""
    words, default = _candidates(chk, name, what)
    hint = chk.did_you_mean(name, words)
    if hint:
        for k in (*KEYWORDS, "PRINT", "PROMPT", "ABORT"):  # keywords in capitals: did you mean 'PRINT'?
            hint = hint.replace(f"'{k.lower()}'", f"'{k}'")
    return chk.error("E202", f"unknown {what} '{name}'", span, hint or default)


def element(chk: Checker, sym: VarSym, target: n.Index) -> ir.Element | None:
    """An element of the array ``sym``, with its indices checked."""
    assert isinstance(sym.type, t.ArrayType)
    if len(target.args) != sym.type.rank:
        chk.error(
            "E308", f"'{target.name}' has {sym.type.rank} index(es), got {len(target.args)}", target.span
        )
        return None
    indices = tuple(index_value(chk, a) for a in target.args)
    return ir.Element(sym.ref(target.span), indices, sym.type.element, target.span)


def expect_plain(chk: Checker, node: n.Expr, code: str, message: str) -> ir.Expr:
    """``node`` as a plain number (or truth value); else the error ``code``: "``message``, not …"."""
    value = chk.expr(node)
    if not err_t(value.type) and not is_plain_number(value.type):
        return chk.error(code, f"{message}, not {a_kind(value.type)}", node.span)
    return value


def index_value(chk: Checker, expr: n.Expr) -> ir.Expr:
    """An array index or bound: a plain whole number."""
    value = expect_plain(chk, expr, "E307", "an index or bound must be a plain number")
    constant = constant_number(expr)
    if constant is not None and not constant.is_integer():
        return chk.error("E307", f"an index or bound must be a whole number, not {constant:g}", expr.span)
    return value
