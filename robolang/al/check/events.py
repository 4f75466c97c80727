"""Monitors and their labels, ENABLE/DISABLE, SIGNAL/WAIT/PAUSE, and PRINT/PROMPT/ABORT."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.dims import a_kind, err_t, kind
from robolang.al.check.dispatch import handles
from robolang.al.check.symbols import LabelSym
from robolang.ir import nodes as ir, types as t
from robolang.source import Span
from robolang.units import TIME

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker


@handles(n.Labelled)
def _stmt_labelled(chk: Checker, stmt: n.Labelled) -> list[ir.Stmt]:
    if not isinstance(stmt.stmt, n.Monitor):
        chk.error(
            "E411",
            f"only a monitor (ON … DO …) can carry a label; '{stmt.label.name}:' labels something else",
            stmt.label.span,
            hint="AL has no GOTO; remove the label",
        )
        return chk.statement(stmt.stmt)
    sym = chk.lookup(stmt.label.key)
    uid = sym.uid if isinstance(sym, LabelSym) else next(chk.monitor_uids)
    checked = monitor(
        chk, stmt.stmt.condition, stmt.stmt.action, stmt.label.name, stmt.stmt.deferred, stmt.span, uid
    )
    return [ir.ArmMonitor(checked, stmt.span)]


@handles(n.Monitor)
def _stmt_monitor(chk: Checker, stmt: n.Monitor) -> list[ir.Stmt]:
    checked = monitor(chk, stmt.condition, stmt.action, None, stmt.deferred, stmt.span)
    if stmt.deferred:
        chk.warn(
            "W403",
            "a DEFERred monitor without a label can never be enabled",
            stmt.span,
            hint="label it: name: DEFER ON … DO …, then ENABLE name",
        )
    return [ir.ArmMonitor(checked, stmt.span)]


def monitor(
    chk: Checker,
    cond_node: n.Expr,
    action_node: n.Stmt,
    label: str | None,
    deferred: bool,
    span: Span,
    uid: int | None = None,
) -> ir.Monitor:
    """A monitor (a statement's, or a MOVE's own ON clause): its condition and action."""
    with chk.monitor_condition():
        cond = chk.condition(cond_node, "ON")
    action = chk.stmts(action_node)
    if isinstance(action_node, n.Empty):
        chk.error("E412", "an ON monitor needs an action after DO", span)
    return ir.Monitor(uid if uid is not None else next(chk.monitor_uids), label, cond, action, deferred, span)


def _label(chk: Checker, ident: n.Ident, what: str) -> int | None:
    sym = chk.lookup(ident.key)
    if isinstance(sym, LabelSym):
        return sym.uid
    labels = [s.name for sc in chk.scopes for s in sc.names.values() if isinstance(s, LabelSym)]
    chk.error(
        "E210",
        f"{what} names '{ident.name}', which is not a monitor label in scope",
        ident.span,
        chk.did_you_mean(ident.name, labels) or "label a monitor: name: ON … DO …",
    )
    return None


@handles(n.Enable)
def _stmt_enable(chk: Checker, stmt: n.Enable) -> list[ir.Stmt]:
    uid = _label(chk, stmt.label, "ENABLE")
    return [] if uid is None else [ir.Enable(uid, stmt.label.name, stmt.span)]


@handles(n.Disable)
def _stmt_disable(chk: Checker, stmt: n.Disable) -> list[ir.Stmt]:
    uid = _label(chk, stmt.label, "DISABLE")
    return [] if uid is None else [ir.Disable(uid, stmt.label.name, stmt.span)]


def _event(chk: Checker, expr: n.Expr, what: str) -> ir.Expr:
    value = chk.expr(expr)
    if not err_t(value.type) and not isinstance(value.type, t.EventType):
        return chk.error(
            "E311", f"{what} needs an EVENT, not {a_kind(value.type)}", expr.span, "declare one: EVENT name"
        )
    return value


#: The statements that take an EVENT, and the IR they become.
_EVENT_STATEMENTS: dict[type, tuple[Callable[[ir.Expr, Span], ir.Stmt], str]] = {
    n.Signal: (ir.Signal, "SIGNAL"),
    n.Wait: (ir.Wait, "WAIT"),
}
#: The statements that show values, and the IR they become.
_SHOWING_STATEMENTS: dict[type, tuple[Callable[[tuple[ir.Expr, ...], Span], ir.Stmt], str]] = {
    n.Abort: (ir.Abort, "ABORT"),
    n.Print: (ir.Print, "PRINT"),
    n.Prompt: (ir.Prompt, "PROMPT"),
}


@handles(*_EVENT_STATEMENTS)
def _stmt_signal_wait(chk: Checker, stmt: n.Signal | n.Wait) -> list[ir.Stmt]:
    make, word = _EVENT_STATEMENTS[type(stmt)]
    return [make(_event(chk, stmt.event, word), stmt.span)]


@handles(n.Pause)
def _stmt_pause(chk: Checker, stmt: n.Pause) -> list[ir.Stmt]:
    return [ir.Pause(chk.expect_scalar(stmt.duration, TIME, "PAUSE"), stmt.span)]


@handles(*_SHOWING_STATEMENTS)
def _stmt_show(chk: Checker, stmt: n.Abort | n.Print | n.Prompt) -> list[ir.Stmt]:
    """ABORT, PRINT and PROMPT: strings and values, but no whole array or EVENT."""
    make, word = _SHOWING_STATEMENTS[type(stmt)]
    out = []
    for a in stmt.args:
        value = chk.expr(a, allow_string=True)
        if isinstance(value.type, t.ArrayType | t.EventType):
            chk.error("E312", f"{word} cannot show a whole {kind(value.type)}", a.span)
        out.append(value)
    return [make(tuple(out), stmt.span)]
