"""Hoisting a block's declarations: variables, arrays, events, procedures, labels, DIMENSIONs."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.dims import constant_number, power
from robolang.al.check.names import index_value
from robolang.al.check.symbols import AlScope, LabelSym, ProcSym
from robolang.al.prelude import DIMENSION_WORDS
from robolang.checking import VarSym
from robolang.ir import nodes as ir, types as t
from robolang.source import NO_SPAN, Span
from robolang.units import DIMENSIONLESS, Dim

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker

#: A hoisted variable: its symbol, its array bounds and the declaration's span.
Hoisted = tuple[VarSym, tuple[tuple[ir.Expr, ir.Expr], ...], Span]

_NO_DIMENSION: dict[str, t.Type] = {"ROT": t.ROT, "FRAME": t.FRAME, "TRANS": t.TRANS, "EVENT": t.EVENT}


def hoist_all(chk: Checker, stmts: Sequence[n.Stmt], scope: AlScope) -> list[Hoisted]:
    """Declare everything ``stmts`` declares in ``scope``; the variables, for their Declare."""
    # Dimensions first: a declaration may use a dimension declared further down.
    for stmt in stmts:
        if isinstance(stmt, n.DimensionDecl):
            _declare_dimension(chk, stmt)
    hoisted: list[Hoisted] = []
    for stmt in stmts:
        hoisted.extend(_hoist(chk, stmt, scope))
    return hoisted


def type_of_spec(chk: Checker, spec: n.TypeSpec, what: str, open_dim: bool = True) -> t.Type:
    """The type a declaration names.

    A bare SCALAR/VECTOR has an open dimension (``open_dim``) in a variable declaration and
    is dimensionless for parameters and results.
    """
    dim: Dim | None = None if open_dim else DIMENSIONLESS
    if spec.dim_word is not None:
        dim = _named_dimension(chk, spec.dim_word)
        if dim is None:
            return t.ERROR
    word = spec.type_word
    if word in _NO_DIMENSION and spec.dim_word is not None:
        chk.error("E206", f"a {word} has no dimension; drop '{spec.dim_word.name}'", spec.dim_word.span)
        return t.ERROR
    if word == "SCALAR":
        return t.ScalarType(dim)
    if word == "VECTOR":
        return t.VectorType(dim)
    if word in _NO_DIMENSION:
        return _NO_DIMENSION[word]
    if spec.dim_word is not None:
        return t.ScalarType(dim)
    chk.error("E207", f"{what} needs a type (SCALAR, VECTOR, ROT, FRAME or TRANS)", spec.span)
    return t.ERROR


def _named_dimension(chk: Checker, word: n.Ident) -> Dim | None:
    """The dimension ``word`` names; None (reported unless already reported) if there is none."""
    dim = chk.dimensions.get(word.key)
    if dim is None and word.key not in chk.bad_dimensions:
        hint = chk.did_you_mean(word.name, chk.dimensions)
        chk.error(
            "E205",
            f"unknown dimension '{word.name}'",
            word.span,
            hint or "dimensions: " + ", ".join(sorted(chk.dimensions)),
        )
    return dim


def _hoist(chk: Checker, stmt: n.Stmt, scope: AlScope) -> list[Hoisted]:
    out: list[Hoisted] = []
    if isinstance(stmt, n.VarDecl | n.EventDecl):
        ty = t.EVENT if isinstance(stmt, n.EventDecl) else type_of_spec(chk, stmt.type, "a declaration")
        for ident in stmt.names:
            sym = VarSym(ident.name, chk.uid(), ty, ident.span, chk.owner())
            chk.declare(scope, ident, sym)
            out.append((sym, (), stmt.span))
    elif isinstance(stmt, n.ArrayDecl):
        elem = type_of_spec(chk, stmt.type, "an array declaration")
        for item in stmt.items:
            bounds = tuple((index_value(chk, lo), index_value(chk, hi)) for lo, hi in item.bounds)
            array_t = t.ArrayType(elem, len(item.bounds))
            sym = VarSym(item.name.name, chk.uid(), array_t, item.name.span, chk.owner())
            chk.declare(scope, item.name, sym)
            out.append((sym, bounds, item.span))
    elif isinstance(stmt, n.ProcDecl):
        _declare_procedure(chk, stmt, scope)
    for labelled in labelled_monitors(stmt):
        label = labelled.label
        chk.declare(scope, label, LabelSym(label.name, next(chk.monitor_uids), label.span))
    return out


def _declare_procedure(chk: Checker, stmt: n.ProcDecl, scope: AlScope) -> None:
    result = type_of_spec(chk, stmt.result, "a typed procedure", False) if stmt.result else None
    params = []
    for p in stmt.params:
        ty = type_of_spec(chk, p.type, f"parameter '{p.name.name}'", open_dim=False)
        params.append((p.name.name, ty, p.mode == "REFERENCE"))
    chk.declare(scope, stmt.name, ProcSym(stmt.name.name, chk.uid(), params, result, stmt.name.span))


def labelled_monitors(stmt: n.Stmt) -> Iterable[n.Labelled]:
    """Labelled monitors in ``stmt`` that belong to the enclosing block (not to an inner block).

    The checker declares them in that block; the language server resolves their labels alike.
    """
    if isinstance(stmt, n.Labelled):
        if isinstance(stmt.stmt, n.Monitor):
            yield stmt
    elif isinstance(stmt, n.If):
        yield from labelled_monitors(stmt.then)
        if stmt.else_ is not None:
            yield from labelled_monitors(stmt.else_)
    elif isinstance(stmt, n.While | n.For):
        yield from labelled_monitors(stmt.body)
    elif isinstance(stmt, n.DoUntil):
        for s in stmt.body:
            yield from labelled_monitors(s)
    elif isinstance(stmt, n.Case):
        for item in stmt.items:
            yield from labelled_monitors(item.body)
    elif isinstance(stmt, n.Cobegin):
        for s in stmt.branches:
            yield from labelled_monitors(s)


def _declare_dimension(chk: Checker, stmt: n.DimensionDecl) -> None:
    dim = _dimension_expr(chk, stmt.value)
    if dim is None:
        chk.bad_dimensions.add(stmt.name.key)  # already reported: no "unknown dimension" later
        return
    key = stmt.name.key
    if key in DIMENSION_WORDS:
        chk.error("E209", f"'{stmt.name.name}' is a predefined dimension", stmt.name.span)
    elif key in chk.dimension_spans:
        chk.error(
            "E209",
            f"the dimension '{stmt.name.name}' is declared twice",
            stmt.name.span,
            notes=((chk.dimension_spans[key], "first declared here"),),
        )
    else:
        chk.dimensions[key] = dim
        chk.dimension_spans[key] = stmt.name.span


def _dimension_expr(chk: Checker, expr: n.Expr) -> Dim | None:
    if isinstance(expr, n.Name):
        dim = chk.dimensions.get(expr.name.lower())
        if dim is None:
            chk.error(
                "E205",
                f"unknown dimension '{expr.name}'",
                expr.span,
                chk.did_you_mean(expr.name, chk.dimensions),
            )
        return dim
    if isinstance(expr, n.Number) and expr.value == 1:
        return DIMENSIONLESS
    if isinstance(expr, n.Binary) and expr.op in ("*", "/"):
        a, b = _dimension_expr(chk, expr.left), _dimension_expr(chk, expr.right)
        if a is None or b is None:
            return None
        return a * b if expr.op == "*" else a / b
    if isinstance(expr, n.Binary) and expr.op == "^":
        a = _dimension_expr(chk, expr.left)
        k = constant_number(expr.right)
        if a is None:
            return None
        if k is None or not (2 * k).is_integer():
            chk.error(
                "E208",
                "a dimension can only be raised to a whole or half constant power",
                expr.right.span if hasattr(expr.right, "span") else expr.span,
            )
            return None
        return power(a, k)
    chk.error(
        "E208",
        "a DIMENSION is built from dimension names with *, / and ^ (whole or half powers)",
        getattr(expr, "span", NO_SPAN),
    )
    return None
