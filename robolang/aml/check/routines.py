"""AML routines in expressions: SUBR calls, element access, and the built-ins with a value."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from robolang.aml import nodes as n
from robolang.aml.prelude import ROUTINES, SENSORS, STATEMENT_ROUTINES
from robolang.ir import nodes as ir, types as t
from robolang.source import NO_SPAN

if TYPE_CHECKING:
    from robolang.aml.check.checker import AmlChecker


def call(chk: AmlChecker, node: n.Call) -> ir.Expr:
    """A SUBR call, an element ``A(i)`` of an aggregate (1-based), or a routine with a value."""
    name = node.name.upper()
    key = node.name.lower()
    if key in chk.subrs:
        sub = chk.subrs[key]
        return ir.CallValue(sub.uid, sub.name, chk.subr_args(sub, node), t.DYNAMIC, node.span)
    sym = chk.lookup(key)
    if sym is not None:  # A(i): an element of an aggregate, 1-based
        indices = tuple(chk.expr(a) for a in node.args)
        if not indices:
            return chk.error("E308", f"'{node.name}()' needs an index: {node.name}(1)", node.span)
        return ir.Apply("aml.item", (sym.ref(node.name_span), *indices), t.DYNAMIC, node.span)
    if name not in ROUTINES:
        hint = chk.did_you_mean(node.name, chk.routine_names())
        return chk.error("E202", f"unknown routine '{node.name}'", node.name_span, hint)
    if name in STATEMENT_ROUTINES:
        return chk.error("E414", f"{name}(…) is a statement; it has no value", node.span)
    if not chk.arity(node):
        return ir.Const(0.0, t.ERROR, "", node.span)
    special = _ROUTINES.get(name)
    if special is not None:
        return special(chk, node)
    # plain numeric routines (angles in degrees, as everywhere in AML)
    values = tuple(chk.expr(a) for a in node.args)
    return ir.Apply("aml." + name.lower(), values, t.DYNAMIC, node.span)


def _eulerrot(chk: AmlChecker, node: n.Call) -> ir.Expr:
    angles = node.args[0]
    if isinstance(angles, n.Aggregate) and len(angles.items) != 3:
        chk.error("E605", "EULERROT takes three angles <about x, about y, about z> in degrees", angles.span)
    return ir.Apply("aml.eulerrot", (chk.expr(angles),), t.ROT, node.span)


def _dot(chk: AmlChecker, node: n.Call) -> ir.Expr:
    a, b = chk.expr(node.args[0]), chk.expr(node.args[1])
    poses = t.is_pose(a.type) and t.is_pose(b.type)
    return ir.Apply("aml.dot", (a, b), t.FRAME if poses else t.DYNAMIC, node.span)


def _monitor(chk: AmlChecker, node: n.Call) -> ir.Expr:
    args = node.args
    sensors = _sensors(chk, args[0])
    rest = tuple(chk.expr(a) for a in args[1:])
    kind = rest[0]
    if isinstance(kind, ir.Const) and isinstance(kind.value, float) and kind.value not in (0.0, 1.0):
        chk.error(
            "E609",
            "the type of a MONITOR is 1 (trip outside the range) or 0 (trip inside it)",
            args[1].span,
        )
    return ir.Apply("aml.monitor", (sensors, *rest), t.MONITOR, node.span)


def _qmonitor(chk: AmlChecker, node: n.Call) -> ir.Expr:
    return ir.Apply("aml.qmonitor", (chk.expr(node.args[0]),), t.TRUTH, node.span)


def _position(chk: AmlChecker, node: n.Call) -> ir.Expr:
    """QPOSITION(selector), WHERE(selector) or WHERE(): joint values, or the hand's frame."""
    args = node.args
    if node.name.upper() == "WHERE" and not args:
        return ir.Apply("aml.where", (), t.AggregateType(chk.info.dof), node.span)
    sel = chk.selection(args[0])
    if sel.arm:
        return ir.Apply("aml.where_frame", (), t.FRAME, node.span)
    selected: list[ir.Expr] = [ir.Const(float(j), t.TRUTH, str(j), args[0].span) for j in sel.joints]
    if sel.gripper:
        selected.append(ir.Const("GRIPPER", t.STRING, "", args[0].span))
    ty: t.Type = t.TRUTH if len(selected) == 1 else t.AggregateType(len(selected))
    return ir.Apply("aml.qposition", tuple(selected), ty, node.span)


def _apply(chk: AmlChecker, node: n.Call) -> ir.Expr:
    """``APPLY($NAME, <arguments>)``: a routine named at run time's choice of arguments."""
    target, arguments_node = node.args[0], node.args[1]
    routine = _applied_routine(chk, target)
    if not isinstance(target, n.Quoted) or isinstance(routine.type, t.ErrorType):
        return routine
    result: t.Type = t.MONITOR if target.name.upper() == "MONITOR" else t.DYNAMIC
    arguments = chk.expr(arguments_node)
    if not isinstance(arguments.type, t.AggregateType | t.DynamicType | t.ErrorType):
        return chk.error(
            "E607",
            "APPLY's second argument is an aggregate of the arguments",
            arguments_node.span,
            hint=f"APPLY($ {target.name}, <a, b>)",
        )
    sub = chk.subrs.get(target.name.lower())
    if sub is not None and isinstance(arguments, ir.Aggregate) and len(arguments.items) != len(sub.params):
        chk.error(
            "E313",
            f"'{sub.name}' takes {len(sub.params)} argument(s), APPLY gives {len(arguments.items)}",
            arguments_node.span,
            notes=((sub.span, "defined here"),),
        )
    return ir.Apply("aml.apply", (routine, arguments), result, node.span)


def _applied_routine(chk: AmlChecker, target: n.Expr) -> ir.Const:
    """The routine APPLY names, as a string constant (of the error type when it is wrong)."""
    if not isinstance(target, n.Quoted):
        return chk.error("E607", "APPLY's first argument is a quoted routine name: $NAME", target.span)
    key = target.name.lower()
    if key not in chk.subrs and target.name.upper() not in ROUTINES:
        return chk.error(
            "E202",
            f"unknown routine '{target.name}'",
            target.span,
            chk.did_you_mean(target.name, chk.routine_names()),
        )
    if target.name.upper() in STATEMENT_ROUTINES:
        return chk.error(
            "E414", f"{target.name.upper()} is a statement; APPLY needs a routine with a value", target.span
        )
    name = target.name.upper() if key not in chk.subrs else chk.subrs[key].name
    return ir.Const(name, t.STRING, "", target.span)


def _sensors(chk: AmlChecker, node: n.Expr) -> ir.Expr:
    """MONITOR's first argument: a sensor name or an aggregate of them."""
    items = node.items if isinstance(node, n.Aggregate) else (node,)
    names: list[ir.Expr] = []
    for item in items:
        if isinstance(item, n.Name) and item.name.lower() in SENSORS:
            names.append(ir.Const(SENSORS[item.name.lower()].name, t.STRING, "", item.span))
        elif isinstance(item, n.Name):
            hint = chk.did_you_mean(item.name, list(SENSORS))
            chk.error(
                "E610",
                f"unknown sensor '{item.name}'",
                item.span,
                hint or "sensors: " + ", ".join(s.name for s in SENSORS.values()),
            )
        else:
            chk.error(
                "E610",
                "MONITOR's first argument names sensors: <SLP, SLR>",
                getattr(item, "span", NO_SPAN),
            )
    return ir.Aggregate(tuple(names), t.AggregateType(len(names)), node.span)


#: Routines whose value the checker types (the others are numeric, computed at run time).
_ROUTINES: dict[str, Callable[[AmlChecker, n.Call], ir.Expr]] = {
    "EULERROT": _eulerrot,
    "DOT": _dot,
    "MONITOR": _monitor,
    "QMONITOR": _qmonitor,
    "QPOSITION": _position,
    "WHERE": _position,
    "APPLY": _apply,
}
