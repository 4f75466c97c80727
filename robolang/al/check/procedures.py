"""Procedures: their bodies, calls as statements and as values (arguments), and RETURN."""

from __future__ import annotations

import difflib
from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.assignments import check_assignable
from robolang.al.check.dims import a_kind, err_t, unify
from robolang.al.check.dispatch import handles
from robolang.al.check.names import unknown
from robolang.al.check.symbols import ProcSym
from robolang.al.keywords import KEYWORDS
from robolang.al.prelude import FUNCTIONS
from robolang.checking import VarSym
from robolang.ir import nodes as ir, types as t

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker


@handles(n.ProcDecl)
def _stmt_procdecl(chk: Checker, stmt: n.ProcDecl) -> list[ir.Stmt]:
    sym = chk.lookup(stmt.name.key)
    if not isinstance(sym, ProcSym) or sym.span != stmt.name.span:
        return []
    with chk.scope("procedure") as scope, chk.procedure(sym):
        params = []
        for (name, ty, by_ref), p in zip(sym.params, stmt.params, strict=True):
            var = VarSym(name, chk.uid(), ty, p.name.span, sym.uid)
            chk.declare(scope, p.name, var)
            params.append(ir.Param(var.ref(p.name.span), by_ref))
        body = chk.stmts(stmt.body)
        declares = scope.implicit_declares()
    chk.procedures.append(
        ir.Procedure(sym.uid, sym.name, tuple(params), sym.result, declares + body, stmt.span)
    )
    return []


@handles(n.Return)
def _stmt_return(chk: Checker, stmt: n.Return) -> list[ir.Stmt]:
    if not chk.proc_stack:
        chk.error("E413", "RETURN outside a procedure", stmt.span, hint="use ABORT to end the program")
        return []
    proc = chk.proc_stack[-1]
    if stmt.value is None:
        if proc.result is not None:
            chk.error("E413", f"'{proc.name}' returns {a_kind(proc.result)}: write RETURN(value)", stmt.span)
        return [ir.Return(None, stmt.span)]
    value = chk.expr(stmt.value)
    if proc.result is None:
        chk.error(
            "E413",
            f"'{proc.name}' has no result type, so RETURN takes no value",
            stmt.value.span,
            hint=f"declare it as e.g. SCALAR PROCEDURE {proc.name}",
        )
    elif not err_t(value.type) and not fits(proc.result, value.type):
        chk.error(
            "E305",
            f"'{proc.name}' returns {a_kind(proc.result)}, not {a_kind(value.type)}",
            stmt.value.span,
        )
    return [ir.Return(value, stmt.span)]


def fits(want: t.Type, got: t.Type) -> bool:
    """A value of type ``got`` can be passed or returned where ``want`` is declared."""
    if err_t(want) or err_t(got):
        return True
    if (isinstance(want, t.ScalarType) and isinstance(got, t.ScalarType)) or (
        isinstance(want, t.VectorType) and isinstance(got, t.VectorType)
    ):
        return unify(want.dim, got.dim)[0]
    if t.is_pose(want) and t.is_pose(got):
        return True
    return type(want) is type(got) and want == got


@handles(n.CallStmt)
def _stmt_callstmt(chk: Checker, stmt: n.CallStmt) -> list[ir.Stmt]:
    call = stmt.call
    sym = chk.lookup(call.name.lower())
    if isinstance(sym, ProcSym):
        args = proc_args(chk, sym, call)
        if sym.result is not None:
            chk.warn("W404", f"the value returned by '{sym.name}' is not used", call.span)
        return [ir.CallProc(sym.uid, sym.name, args, stmt.span)]
    if stmt.bare and _bare_name(chk, call, sym):
        return []
    if call.name.upper() in FUNCTIONS:
        chk.error(
            "E414",
            f"{call.name.upper()}(…) computes a value; a statement cannot throw it away",
            call.span,
            hint="assign it: x ← " + call.name.upper() + "(…)",
        )
        return []
    unknown(chk, call.name, call.name_span, "procedure")
    return []


def _bare_name(chk: Checker, call: n.Call, sym: object) -> bool:
    """E134 for a name alone as a statement (unless it looks like a misspelt procedure)."""
    if sym is None and chk.did_you_mean(call.name, chk.names.names_of(ProcSym)) is None:
        close = difflib.get_close_matches(call.name.upper(), sorted(KEYWORDS), n=1, cutoff=0.75)
        chk.error(
            "E134",
            f"'{call.name}' alone is not a statement",
            call.name_span,
            hint=f"did you mean {close[0]}?" if close else "assign it (x ← value) or call a procedure",
        )
        return True
    if sym is not None:
        chk.error(
            "E134",
            f"'{call.name}' is not a procedure; a name alone is not a statement",
            call.name_span,
            hint="assign it (x ← value) or call a procedure",
        )
        return True
    return False


def proc_args(chk: Checker, sym: ProcSym, call: n.Call) -> tuple[ir.Expr, ...]:
    """The checked arguments of a call of ``sym`` (REFERENCE parameters take variables)."""
    chk.argument_count(sym.name, len(sym.params), len(call.args), call.span, (sym.span, "declared here"))
    out = []
    for (pname, ptype, by_ref), arg in zip(sym.params, call.args, strict=False):
        value = chk.expr(arg)
        if by_ref and not isinstance(value, ir.Var | ir.Element):
            chk.error("E314", f"parameter '{pname}' is REFERENCE: pass a variable", arg.span)
        elif (
            by_ref
            and isinstance(arg, n.Name | n.Index)
            and isinstance(var := chk.lookup(arg.name.lower()), VarSym)
        ):
            # The procedure may assign the parameter: the variable must be able to hold it.
            target = var.type.element if isinstance(var.type, t.ArrayType) else var.type
            check_assignable(chk, target, ptype, arg.span, var, update=True)
        elif not fits(ptype, value.type):
            chk.error(
                "E305",
                f"argument '{pname}' of '{sym.name}' must be {a_kind(ptype)}, not {a_kind(value.type)}",
                arg.span,
            )
        out.append(value)
    return tuple(out)
