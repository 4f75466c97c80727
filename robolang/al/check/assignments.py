"""Assignment: targets, declaration by first assignment, and which values a variable can hold."""

from __future__ import annotations

from typing import TYPE_CHECKING

from robolang.al import nodes as n
from robolang.al.check.dims import a_kind, err_t, kind, unify
from robolang.al.check.dispatch import handles
from robolang.al.check.names import element, unknown
from robolang.al.check.scopes import soft
from robolang.al.check.symbols import ConstSym, DeviceSym, LabelSym, ProcSym, Symbol, UnitSym, declared_here
from robolang.checking import VarSym
from robolang.ir import nodes as ir, types as t
from robolang.source import Span
from robolang.units import DIMENSIONLESS

if TYPE_CHECKING:
    from robolang.al.check.checker import Checker

_NOT_ASSIGNABLE = {
    ConstSym: "a predeclared constant",
    UnitSym: "a unit",
    ProcSym: "a procedure",
    LabelSym: "a monitor label",
}


@handles(n.Assign)
def _stmt_assign(chk: Checker, stmt: n.Assign) -> list[ir.Stmt]:
    value = chk.expr(stmt.value)
    target = assign_target(chk, stmt.target, value.type, stmt.span)
    if target is None:
        return []
    return [ir.Assign(target, value, stmt.span)]


def assign_target(
    chk: Checker, target: n.Name | n.Index, value_type: t.Type, span: Span
) -> ir.Var | ir.Element | None:
    """The variable or element assigned a value of ``value_type`` (declared now if it is new)."""
    key = target.name.lower()
    sym = chk.lookup(key)
    if isinstance(target, n.Index):
        if not isinstance(sym, VarSym) or not isinstance(sym.type, t.ArrayType):
            unknown(chk, target.name, target.span, "array")
            return None
        elem = element(chk, sym, target)
        if elem is not None:
            check_assignable(chk, sym.type.element, value_type, target.span, sym, update=True)
        return elem
    if sym is None or (soft(key, sym) and not chk.strict):
        if sym is not None:
            _warn_hidden(chk, target, sym)
        return _implicit(chk, target, value_type)
    if isinstance(sym, VarSym):
        if isinstance(sym.type, t.ArrayType | t.EventType):
            chk.error(
                "E305", f"cannot assign to the {kind(sym.type)} '{target.name}' as a whole", target.span
            )
            return None
        check_assignable(chk, sym.type, value_type, target.span, sym, update=True)
        return sym.ref(target.span)
    _not_a_variable(chk, target, sym)
    return None


def _warn_hidden(chk: Checker, target: n.Name, sym: Symbol) -> None:
    """W203 when a new variable hides a predeclared axis or a (longer) unit name."""
    if isinstance(sym, ConstSym):
        chk.warn(
            "W203",
            f"the new variable '{target.name}' hides the predeclared axis {sym.const.name}",
            target.span,
            hint=f"from here on '{target.name}' is this variable; the axis is {sym.const.name}",
        )
    elif isinstance(sym, UnitSym) and len(target.name) > 3:  # n, s, m, g, min … are common names
        chk.warn(
            "W203",
            f"the new variable '{target.name}' hides the unit {target.name}",
            target.span,
            hint="pick another name if you meant the unit",
        )


def _not_a_variable(chk: Checker, target: n.Name, sym: Symbol) -> None:
    """E203/E204: ``target`` names a device, a constant, a unit, a procedure or a label."""
    if isinstance(sym, DeviceSym):
        hint = (
            "move it: MOVE " + sym.info.name + " TO destination"
            if sym.info.kind == "arm"
            else "open or close it: OPEN " + sym.info.name + " TO width"
        )
        chk.error("E204", f"'{target.name}' is a device and cannot be assigned", target.span, hint)
        return
    if isinstance(sym, ConstSym):
        what = f"the predeclared {kind(sym.const.type)} {sym.const.name}"
    else:
        what = _NOT_ASSIGNABLE[type(sym)]
    chk.error("E203", f"cannot assign to '{target.name}': it is {what}", target.span)


def _implicit(chk: Checker, target: n.Name, value_type: t.Type) -> ir.Var | None:
    """A variable declared by its first assignment (an error with ``strict``)."""
    if chk.strict:
        _new_variable(chk, target, value_type)  # declared anyway, so that its uses do not report it again
        chk.error(
            "E201",
            f"'{target.name}' is not declared (--strict forbids declaring by assignment)",
            target.span,
            hint=f"declare it first, e.g. {_decl_hint(chk, value_type)} {target.name}",
        )
        return None
    if isinstance(value_type, t.StringType | t.ArrayType | t.EventType):
        chk.error("E305", f"{a_kind(value_type)} cannot be assigned to a variable", target.span)
        return None
    close = chk.names.typo_of(target.name.lower())
    if close:
        chk.warn("W202", f"'{target.name}' is a new variable; did you mean '{close}'?", target.span)
    sym = _new_variable(chk, target, value_type)
    chk.names.implicit_scope().implicit.append(sym)
    chk.names.index_name(target.name.lower())
    return sym.ref(target.span)


def _new_variable(chk: Checker, target: n.Name, value_type: t.Type) -> VarSym:
    scope = chk.names.implicit_scope()
    sym = VarSym(target.name, chk.uid(), value_type, target.span, chk.owner(), implicit=True)
    scope.names[target.name.lower()] = sym
    return sym


def _decl_hint(chk: Checker, ty: t.Type) -> str:
    """How to declare a variable of type ``ty`` (``DISTANCE SCALAR``, ``FRAME``, …)."""
    if isinstance(ty, t.ScalarType | t.VectorType):
        word_kind = "SCALAR" if isinstance(ty, t.ScalarType) else "VECTOR"
        if ty.dim not in (None, DIMENSIONLESS):
            word = next((w for w, d in chk.dimensions.items() if d == ty.dim), None)
            if word is not None:
                return f"{word.upper()} {word_kind}"
        return word_kind
    return "SCALAR" if err_t(ty) else str(ty)


def check_assignable(
    chk: Checker, target: t.Type, value: t.Type, span: Span, sym: VarSym, update: bool
) -> None:
    """E301/E305 unless ``sym`` (of type ``target``) can hold ``value``; may fix an open dimension."""
    if err_t(target) or err_t(value):
        return
    if (isinstance(target, t.ScalarType) and isinstance(value, t.ScalarType)) or (
        isinstance(target, t.VectorType) and isinstance(value, t.VectorType)
    ):
        ok, dim = unify(target.dim, value.dim)
        if not ok:
            chk.error(
                "E301",
                f"'{sym.name}' is {a_kind(target)}; the value is {a_kind(value)}",
                span,
                notes=declared_here(sym),
            )
        elif update and target.dim is None and dim is not None:
            refined: t.Type = type(target)(dim)
            if isinstance(sym.type, t.ArrayType):
                refined = t.ArrayType(refined, sym.type.rank)
            sym.type = refined
            chk.refined[sym.uid] = sym
        return
    if t.is_pose(target) and t.is_pose(value):
        return  # FRAME and TRANS are both homogeneous transforms; the variable keeps its kind
    if type(target) is type(value):
        return
    chk.error(
        "E305",
        f"cannot assign {a_kind(value)} to '{sym.name}', {a_kind(target)}",
        span,
        notes=declared_here(sym),
    )
