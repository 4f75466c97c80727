"""Declarations seen again in their block, blocks, and control flow: IF … CASE, COBEGIN."""

from __future__ import annotations

from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.assignments import assign_target
from robolang.al.check.dims import (
    a_kind,
    constant_int,
    dim_of,
    dim_phrase,
    err_t,
    is_plain_number,
    is_scalar,
    unify,
)
from robolang.al.check.dispatch import DECLARATIONS, handles
from robolang.al.check.symbols import declared_here
from robolang.checking import VarSym
from robolang.ir import nodes as ir, types as t
from robolang.source import Span
from robolang.units import Dim

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker


@handles(n.VarDecl, n.ArrayDecl, n.EventDecl, n.DimensionDecl, n.Empty, n.Require, n.Included)
def _stmt_nothing(chk: Checker, stmt: n.Stmt) -> list[ir.Stmt]:
    """Nothing: declarations are hoisted by their block, REQUIREd files flattened into it."""
    return []  # (and a REQUIRE that could not be loaded was reported by the loader)


@handles(n.Block)
def _stmt_block(chk: Checker, stmt: n.Block) -> list[ir.Stmt]:
    with chk.scope("block") as scope:
        body = chk.block_body(stmt.body, scope)
    return [ir.Block(body, stmt.name, stmt.span)]


@handles(n.If)
def _stmt_if(chk: Checker, stmt: n.If) -> list[ir.Stmt]:
    cond = chk.condition(stmt.condition, "IF")
    then = chk.stmts(stmt.then)
    else_ = chk.stmts(stmt.else_) if stmt.else_ is not None else ()
    return [ir.If(cond, then, else_, stmt.span)]


@handles(n.While)
def _stmt_while(chk: Checker, stmt: n.While) -> list[ir.Stmt]:
    cond = chk.condition(stmt.condition, "WHILE")
    return [ir.While(cond, chk.stmts(stmt.body), stmt.span)]


@handles(n.DoUntil)
def _stmt_dountil(chk: Checker, stmt: n.DoUntil) -> list[ir.Stmt]:
    body: list[ir.Stmt] = []
    for s in stmt.body:
        body.extend(chk.statement(s))
    cond = chk.condition(stmt.condition, "UNTIL")
    return [ir.DoUntil(tuple(body), cond, stmt.span)]


@handles(n.For)
def _stmt_for(chk: Checker, stmt: n.For) -> list[ir.Stmt]:
    start = chk.expr(stmt.start)
    step = chk.expr(stmt.step)
    until = chk.expr(stmt.until)
    dim = _for_dimension(chk, ((start, "start"), (step, "STEP"), (until, "UNTIL")))
    declared = chk.lookup(stmt.var.key)
    if isinstance(declared, VarSym) and not isinstance(declared.type, t.ScalarType | t.ErrorType):
        chk.error(
            "E309",
            f"the FOR variable '{stmt.var.name}' must be a SCALAR, not {a_kind(declared.type)}",
            stmt.var.span,
            notes=declared_here(declared),
        )
        return []
    var = assign_target(chk, n.Name(stmt.var.name, stmt.var.span), t.ScalarType(dim), stmt.var.span)
    if not isinstance(var, ir.Var):
        return []
    body = chk.stmts(stmt.body)
    return [ir.For(var, start, step, until, body, stmt.span)]


def _for_dimension(chk: Checker, parts: tuple[tuple[ir.Expr, str], ...]) -> Dim | None:
    """The one dimension of a FOR's start, STEP and UNTIL (E301/E309 when they disagree)."""
    dim: Dim | None = None
    fixed_by = "start"
    for part, what in parts:
        if err_t(part.type):
            continue
        if not is_scalar(part.type):
            chk.error("E309", f"the {what} of a FOR must be a scalar, not {a_kind(part.type)}", part.span)
            continue
        before = dim
        ok, dim = unify(dim, dim_of(part.type))
        if not ok:
            chk.error(
                "E301",
                f"the {what} of this FOR is {a_kind(part.type)}, but its {fixed_by} is {dim_phrase(dim)}",
                part.span,
            )
        elif before is None and dim is not None:
            fixed_by = what
    return dim


@handles(n.Case)
def _stmt_case(chk: Checker, stmt: n.Case) -> list[ir.Stmt]:
    selector = chk.expr(stmt.selector)
    if not err_t(selector.type) and not is_plain_number(selector.type):
        chk.error(
            "E309",
            f"a CASE selector must be a plain number, not {a_kind(selector.type)}",
            stmt.selector.span,
        )
    arms: list[ir.CaseArm] = []
    seen: dict[int, Span] = {}
    next_label = 0
    for item in stmt.items:
        labels = _case_labels(chk, item, next_label, seen)
        if labels:
            next_label = max(labels) + 1
        arms.append(ir.CaseArm(tuple(labels), chk.stmts(item.body), item.span))
    return [ir.Case(selector, tuple(arms), stmt.span)]


def _case_labels(chk: Checker, item: n.CaseItem, next_label: int, seen: dict[int, Span]) -> list[int]:
    """The labels of one CASE arm (unlabelled arms count on from the previous one)."""
    labels: list[int] = []
    if item.labels is None:
        labels = [next_label]
    else:
        for lab in item.labels:
            value = constant_int(lab)
            if value is None:
                chk.error("E310", "a CASE label must be an integer constant", lab.span)
                continue
            labels.append(value)
    for value in labels:
        if value in seen:
            chk.error(
                "E310", f"CASE label {value} appears twice", item.span, notes=((seen[value], "first here"),)
            )
        seen[value] = item.span
    return labels


@handles(n.Cobegin)
def _stmt_cobegin(chk: Checker, stmt: n.Cobegin) -> list[ir.Stmt]:
    for b in stmt.branches:
        if isinstance(b, DECLARATIONS) and not isinstance(b, n.Empty):
            chk.error(
                "E419",
                "a declaration cannot be a COBEGIN branch",
                b.span,
                hint="declare before COBEGIN, or make the branch a BEGIN … END block",
            )
    branches = [b for b in stmt.branches if not isinstance(b, DECLARATIONS)]
    return [ir.Cobegin(tuple(chk.stmts(b) for b in branches), stmt.span)]
